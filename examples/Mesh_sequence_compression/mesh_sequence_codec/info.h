// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// mesh_sequence_codec info IN [--json]
// The header of a compressed stream: counts, parameters, frame timing, sections and their sizes.

#ifndef MESH_SEQUENCE_CODEC_INFO_H
#define MESH_SEQUENCE_CODEC_INFO_H

#include "common.h"
#include "decode.h"

#include <string>

namespace mesh_sequence_codec {

inline int run_info(int argc, char** argv)
{
  CLI::App app("Prints the header of a compressed stream", "mesh_sequence_codec info");
  describe(app, "mesh_sequence_codec info horse.msc --json");
  std::string input;
  bool as_json = false;
  app.add_option("input", input, "the compressed file (- for standard input)")->required();
  app.add_flag("--json", as_json, "print one JSON object");
  return guarded(app, argc, argv, [&]() {
    const CGAL::Mesh_sequence_decoder d = open_compressed(input);
    json out;
    out["input"] = input;
    report_stream_header(d, Json_items{out});
    const MSC::Frame_timing timing = d.frame_timing();
    out["frame_timing"] = timing_json(timing);
    const MSC::Encoding_target target = d.encoding_target();
    if(as_json) {
      std::cout << out.dump() << std::endl;
    } else {
      std::cout << input << ": " << d.size_in_bytes() << " bytes, " << d.bpvf() << " bpvf, format version "
                << d.format_version() << "\n"
                << "  " << d.number_of_vertices() << " vertices, " << d.number_of_triangles() << " triangles, "
                << d.number_of_frames() << " frames, " << d.number_of_clusters() << " clusters\n"
                << "  quantization: reference " << d.reference_quantization_bits() << " bits, side information "
                << d.side_information_quantization_bits() << " bits; residual coder " << d.residual_coder_name()
                << " (id " << d.residual_coder() << ")";
      if(d.has_trajectory_basis()) std::cout << "; trajectory basis";
      if(d.has_principal_axes()) std::cout << "; principal axes";
      if(d.lossless()) std::cout << "; lossless";
      if(target.kind == MSC::Encoding_target_kind::kg_error)
        std::cout << "; target KG error " << target.target << " %, achieved " << target.achieved << " %\n";
      else if(target.kind == MSC::Encoding_target_kind::max_vertex_error)
        std::cout << "; target max vertex error " << target.target << ", achieved " << target.achieved << "\n";
      else if(d.lossless()) std::cout << "\n";
      else std::cout << "; target " << d.target_bpvf() << " bpvf\n";
      if(d.has_connectivity()) std::cout << "  connectivity: in the stream\n";
      else
        std::cout << "  connectivity: not in the stream (hash " << hex_hash(d.connectivity_hash())
                  << "): decode needs --reference-mesh\n";
      std::cout << "  frame timing: " << timing_text(timing) << "\n";
      std::cout << "  sections:\n";
      for(const auto& s : d.sections()) std::cout << "    " << s.name << "\t" << s.bytes << " bytes\n";
      std::cout << std::flush;
    }
    return 0;
  });
}

} // namespace mesh_sequence_codec

#endif // MESH_SEQUENCE_CODEC_INFO_H
