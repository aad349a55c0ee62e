// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// mesh_sequence_codec encode (--mesh REF --frames A.pc2 [A2.pc2 ...] | --gltf SCENE.glb [--animation NAME|N]
//                            [--fps R] [--weld]) -o OUT
//                            (--bpvf R | --kg P | --max-error E [--relative] | --lossless) [--clusters K]
//                            [--threads N] [--no-connectivity] [--triangulate] [--quiet] [--json]
// Compresses a sequence at a target rate, to a KG error, within a guaranteed maximum vertex
// error, or losslessly (float32 coordinates bit for bit);
// --no-connectivity leaves the connectivity out, for a receiver that has the mesh
// (decode --reference-mesh). --gltf samples a glTF animation as `import` does (all mesh nodes,
// merged), for a tool built with tinygltf. The frame timing of the input (PC2 start frame and
// sample rate, MDD frame times, the glTF sampling times) is kept in the stream unless it is the
// default.

#ifndef MESH_SEQUENCE_CODEC_ENCODE_H
#define MESH_SEQUENCE_CODEC_ENCODE_H

#include "common.h"
#include "gltf_input.h"
#include "sequence_output.h"

#include <CGAL/Mesh_sequence_encoder.h>
#include <CGAL/Mesh_sequence_compression/internal/support/atomic_file.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdio>
#include <limits>
#include <sstream>

namespace mesh_sequence_codec {

inline int run_encode(int argc, char** argv)
{
  typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;
  CLI::App app("Compresses an animated mesh at a target rate, to a KG error or within a maximum vertex error",
               "mesh_sequence_codec encode");
  describe(app, "mesh_sequence_codec encode --mesh horse.obj --frames horse.pc2 --bpvf 4 -o horse.msc");
  bool quiet = false;
  add_quiet_flag(app, quiet);
  std::string mesh, output, gltf_file;
  Gltf_arguments gltf;
  std::vector<std::string> frames;
  double rate = 0, kg = 0, max_error = 0;
  unsigned clusters = 30, reference_bits = 12, side_bits = 12;
  unsigned threads = MSC::internal::default_number_of_threads();
  bool as_json = false, lossless = false, relative = false, paper_scheme = false, no_connectivity = false, input_axes = false;
  CLI::Option* mesh_option = app.add_option("--mesh", mesh, "reference mesh (OBJ/OFF/PLY): connectivity and vertex order");
  CLI::Option* frames_option =
    app.add_option("--frames", frames, "the frames, frame 0 first: PC2 or MDD caches (concatenated; their frame timing "
                                       "is kept in the stream), - (one PC2 or MDD cache on standard input) or one mesh "
                                       "file per frame");
  CLI::Option* gltf_option = app.add_option(
    "--gltf", gltf_file, "a glTF 2.0 scene (.glb/.gltf) instead of --mesh and --frames: its animation, baked");
  gltf_option->excludes(mesh_option)->excludes(frames_option);
  add_gltf_options(app, gltf, false, gltf_option);
  app.add_option("-o,--output", output, "the compressed file to write (- for standard output)")->required();
  CLI::Option* bpvf_option = app.add_option("--bpvf", rate, "target rate in bits per vertex per frame, every bit counted");
  CLI::Option* lossless_option =
    app.add_flag("--lossless", lossless, "lossless: the decoded frames are the input's float32 coordinates bit for bit "
                                         "(no rate target)");
  CLI::Option* kg_option =
    app.add_option("--kg", kg, "target KG error in percent: the decoded KG error lies in [0.97, 1] x P, never above");
  CLI::Option* max_error_option = app.add_option(
    "--max-error", max_error, "guaranteed bound on every decoded vertex's distance to the input, in mesh units "
                              "(frame 0 included; the encoder checks what the decoder computes)");
  CLI::Option* relative_option =
    app.add_flag("--relative", relative, "--max-error is a fraction of the bounding-box diagonal of frame 0");
  relative_option->needs(max_error_option);
  for(CLI::Option* a : {bpvf_option, lossless_option, kg_option, max_error_option})
    for(CLI::Option* b : {bpvf_option, lossless_option, kg_option, max_error_option})
      if(a != b) a->excludes(b);
  app.add_flag("--paper-scheme", paper_scheme,
               "code the prediction errors frame by frame only, as the paper does (no trajectory basis, input axes)");
  app.add_flag("--input-axes", input_axes,
               "code the positions in the input's axes rather than in the principal axes of the motion");
  CLI::Option* clusters_option = app.add_option(
    "--clusters", clusters,
    "number of clusters of the segmentation (default: chosen by rate among 1, 30, 60, 120, ...)");
  CLI::Option* reference_bits_option = app.add_option(
    "--reference-bits", reference_bits,
    "quantization bits of frame 0 (default: chosen by rate; 12 with --paper-scheme)");
  app.add_option("--side-bits", side_bits, "quantization bits of transforms and weights (default 12)");
  app.add_option("--threads", threads, "number of threads (default: the hardware's; the output does not depend on it)")
    ->check(CLI::Range(1u, std::numeric_limits<unsigned>::max()));
  app.add_flag("--no-connectivity", no_connectivity,
               "leave the connectivity and vertex order out of the stream (a hash of them is kept), for a receiver "
               "that already has the mesh: decode then needs --reference-mesh with that mesh");
  bool triangulate = false;
  // a glTF scene's primitives are triangles already: --triangulate concerns mesh files only
  add_triangulate_flag(app, triangulate)->excludes(gltf_option);
  app.add_flag("--json", as_json, "print one JSON object");
  return guarded(app, argc, argv, [&]() {
    const bool quality = kg_option->count() > 0 || max_error_option->count() > 0;
    if(!lossless && !quality && bpvf_option->count() == 0)
      throw Usage_error("one of --bpvf R, --kg P, --max-error E or --lossless is required");
    if(lossless || quality) rate = 6; // recorded in a lossless stream, unused
    if(gltf_option->count() == 0 && (mesh_option->count() == 0 || frames_option->count() == 0))
      throw Usage_error("the input is --mesh REF with --frames F.pc2 ..., or --gltf SCENE.glb");
    std::vector<std::string> inputs = frames;
    inputs.push_back(mesh);
    inputs.push_back(gltf_file);
    check_not_an_input(output, inputs); // before a minute of encoding, and never over the input
    const Stopwatch clock;
    Progress_line progress("encoding", quiet);
    Mesh sm;
    MSC::Mesh_sequence seq;
    MSC::Frame_timing timing;
    if(gltf_option->count() > 0) {
#ifdef MSC_HAVE_TINYGLTF
      MSC::IO::glTF_import_result imported = import_gltf(gltf_file, gltf, progress.callback());
      timing = gltf_timing(imported);
      seq = std::move(imported.sequence);
      mesh_of_sequence(seq, gltf_file, gltf.weld, sm);
#else
      no_gltf_support();
#endif
    } else {
      MSC::IO::read_reference_mesh(mesh, sm, MSC::parameters::triangulate_faces(triangulate));
      seq = load_sequence(mesh, frames, &timing, triangulate);
    }
    const double load_seconds = clock.seconds();
    // without --clusters the encoder chooses the number of clusters (1, 30, 60, ...),
    // without --reference-bits frame 0's precision by rate;
    // the target is set after the construction: one parameter chain for all targets
    const auto np = MSC::parameters::side_information_quantization_bits(side_bits)
            .lossless(lossless)
            .trajectory_basis(!paper_scheme)
            .principal_axes(!input_axes)
            .omit_connectivity(no_connectivity)
            .number_of_threads(threads)
            .progress_callback(progress.callback());
    const auto make_encoder = [&](const auto& p) {
      return clusters_option->count() > 0 ? CGAL::Mesh_sequence_encoder<Mesh>(sm, p.number_of_clusters(clusters))
                                          : CGAL::Mesh_sequence_encoder<Mesh>(sm, p);
    };
    CGAL::Mesh_sequence_encoder<Mesh> encoder = reference_bits_option->count() > 0
      ? make_encoder(np.reference_quantization_bits(reference_bits))
      : make_encoder(np);
    encoder.set_target_bpvf(rate);
    encoder.set_frame_timing(timing);
    if(kg_option->count() > 0) encoder.set_target_kg_error(kg);
    if(max_error_option->count() > 0) {
      if(relative) encoder.set_relative_max_vertex_error(max_error);
      else encoder.set_max_vertex_error(max_error);
    }
    std::ostringstream os;
    MSC::Mesh_sequence_encoding_statistics s;
    s = encoder.encode(seq, os);
    progress.clear();
    const std::string bytes = os.str();
    if(is_standard_stream(output)) write_to_standard_output(bytes);
    else MSC::internal::write_file_atomically(output, [&](std::ostream& out) { out.write(bytes.data(), std::streamsize(bytes.size())); });
    std::ostream& summary = summary_stream(is_standard_stream(output));
    json out;
    out["output"] = output;
    report_encoding(s, lossless, !no_connectivity, Json_items{out});
    out["frame_timing"] = timing_json(timing);
    out["load_seconds"] = load_seconds;
    out["seconds"] = s.total_seconds;
    if(s.rate_below_target && !quiet)
      std::cerr << "mesh_sequence_codec: note: the stream uses " << s.bpvf << " of the " << s.target_bpvf
                << " bpvf asked for: the lossy coder's finest step uses no more (--lossless gives exact frames)"
                << std::endl;
    if(as_json) {
      summary << out.dump() << std::endl;
    } else if(!quiet) {
      summary << "wrote " << output << ": " << s.bytes << " bytes, " << s.bpvf << " bpvf (";
      if(lossless) summary << "lossless";
      else if(kg_option->count() > 0) summary << "target KG " << s.target.target << " %";
      else if(quality)
        summary << "target max vertex error " << s.target.target << (s.lossless_fallback ? ", met losslessly" : "");
      else summary << "target " << s.target_bpvf;
      summary << "; " << s.bpvf_without_frame0 << " without frame 0" << (no_connectivity ? "; no connectivity" : "") << ")\n"
                << "KG error " << s.kg_error << " %, RMSE " << s.rmse << ", max vertex error " << s.max_vertex_error << ", " << s.number_of_clusters << " clusters, "
                << s.trajectory_basis_components << " basis trajectories\n"
                << "sections:";
      for(const auto& p : s.section_bytes) summary << " " << p.first << " " << p.second;
      summary << "\nencoded in " << s.total_seconds << " s:";
      for(const auto& p : s.seconds) summary << " " << p.first << " " << p.second;
      summary << std::endl;
    }
    return 0;
  });
}

} // namespace mesh_sequence_codec

#endif // MESH_SEQUENCE_CODEC_ENCODE_H
