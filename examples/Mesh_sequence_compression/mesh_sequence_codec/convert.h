// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// mesh_sequence_codec convert --mesh REF --frames A.pc2|A.mdd [...] -o OUT.pc2|OUT.mdd|OUT.glb|OUT.gltf
//                             [--fps R] [--step] [--gltf-max-frames N] [--triangulate] [--json]
// Writes any sequence (a mesh and PC2 or MDD caches, or mesh files) in the format of the
// output's extension. Positions are float32 in every output format, so a PC2 or MDD input is
// carried bit for bit, and so is its timing to the same format (PC2 start frame and sample
// rate, MDD frame times); across formats it is converted at --fps, and frame times that are
// not evenly spaced are refused for PC2 output. glTF output has the times k / fps.

#ifndef MESH_SEQUENCE_CODEC_CONVERT_H
#define MESH_SEQUENCE_CODEC_CONVERT_H

#include "common.h"
#include "sequence_output.h"

namespace mesh_sequence_codec {

inline int run_convert(int argc, char** argv)
{
  CLI::App app("Writes a sequence as a PC2 or MDD cache or a glTF morph-target animation", "mesh_sequence_codec convert");
  describe(app, "mesh_sequence_codec convert --mesh horse.obj --frames horse.pc2 -o horse.glb");
  bool quiet = false;
  add_quiet_flag(app, quiet);
  std::string mesh, output;
  std::vector<std::string> frames;
  bool as_json = false;
  app.add_option("--mesh", mesh, "reference mesh (OBJ/OFF/PLY): connectivity and vertex order")->required();
  app.add_option("--frames", frames, "the frames, frame 0 first: PC2 or MDD caches (concatenated), - (one cache on "
                                     "standard input) or one mesh file per frame")
    ->required();
  app.add_option("-o,--output", output, "the file to write, by its extension: .pc2, .mdd, or .glb/.gltf; - for standard output (PC2, or --format mdd)")->required();
  Sequence_output_options output_options;
  add_sequence_output_options(app, output_options);
  bool triangulate = false;
  add_triangulate_flag(app, triangulate);
  app.add_flag("--json", as_json, "print one JSON object");
  return guarded(app, argc, argv, [&]() {
    const Stopwatch clock;
    const std::string format = output_format(output, output_options.stdout_format);
    std::vector<std::string> inputs = frames;
    inputs.push_back(mesh);
    check_not_an_input(output, inputs);
    std::ostream& summary = summary_stream(is_standard_stream(output));
    const MSC::Mesh_sequence seq = load_sequence(mesh, frames, &output_options.timing, triangulate);
    write_sequence(output, seq, output_options);
    json out;
    out["output"] = output;
    out["format"] = format;
    out["vertices"] = seq.number_of_vertices();
    out["triangles"] = seq.number_of_triangles();
    out["frames"] = seq.number_of_frames();
    out["frame_timing"] = timing_json(output_options.timing);
    out["seconds"] = clock.seconds();
    if(as_json) summary << out.dump() << std::endl;
    else if(!quiet)
      summary << "wrote " << output << ": " << seq.number_of_frames() << " frames of " << seq.number_of_vertices()
                << " vertices (" << format << ")" << std::endl;
    return 0;
  });
}

} // namespace mesh_sequence_codec

#endif // MESH_SEQUENCE_CODEC_CONVERT_H
