// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// mesh_sequence_codec verify IN|- [--reference-mesh REF [--triangulate]] [--json]
// Checks a compressed stream without writing anything: the header (magic, version, CRC, counts,
// the section table against the stream's size), the CRC of every section in stream order, then
// decodes every frame, which checks the CRC of every chunk of the chunked sections (transforms,
// residuals) and the consistency of every payload. A stream of encode --no-connectivity cannot
// be decoded without the receiver's mesh: give it with --reference-mesh, else only the header and
// the section CRCs are checked (and the output says so).

#ifndef MESH_SEQUENCE_CODEC_VERIFY_H
#define MESH_SEQUENCE_CODEC_VERIFY_H

#include "common.h"
#include "decode.h"

#include <CGAL/Mesh_sequence_decoder.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/stream_header.h>

#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace mesh_sequence_codec {

inline int run_verify(int argc, char** argv)
{
  CLI::App app("Checks a compressed stream: header, every section's CRC, and that every frame decodes; writes nothing",
               "mesh_sequence_codec verify");
  describe(app, "mesh_sequence_codec verify horse.msc --json");
  std::string input, reference_mesh;
  bool as_json = false, quiet = false;
  app.add_option("input", input, "the compressed file (- for standard input)")->required();
  app.add_option("--reference-mesh", reference_mesh,
                 "the receiver's mesh, for a stream of encode --no-connectivity (without it such a stream is "
                 "checked but not decoded)");
  add_quiet_flag(app, quiet);
  bool triangulate = false;
  add_triangulate_flag(app, triangulate);
  app.add_flag("--json", as_json, "print one JSON object");
  return guarded(app, argc, argv, [&]() {
    namespace MSCI = MSC::internal;
    // The decoder checks a section's CRC only when it first needs the section; verify checks
    // them all, in stream order, with the decoder's own functions, so that the message names
    // the first bad section.
    std::vector<std::uint8_t> bytes = read_compressed_bytes(input);
    const std::string name = input_name(input);
    json sections = json::array();
    try {
      const MSCI::Stream_header h = MSCI::read_stream_header(bytes.data(), bytes.size(), bytes.size());
      for(const MSCI::Section_entry& s : h.sections) {
        MSCI::check_section_crc(s, bytes.data() + s.offset);
        json entry;
        entry["name"] = MSCI::section_name(s.id);
        entry["bytes"] = s.length;
        entry["crc_bytes"] = s.checked; // the rest (chunks) is checked by decoding
        sections.push_back(entry);
      }
    } catch(const MSC::Corrupted_stream_error& e) {
      throw MSC::Corrupted_stream_error(name + ": " + e.what());
    }
    CGAL::Mesh_sequence_decoder decoder(std::move(bytes));
    try {
      decoder.encoding_target(); // the small sections' payloads, beyond their CRCs
      decoder.frame_timing();
    } catch(const MSC::Corrupted_stream_error& e) {
      throw MSC::Corrupted_stream_error(input + ": " + e.what());
    }
    if(!reference_mesh.empty()) use_reference_mesh(decoder, input, reference_mesh, triangulate);
    const bool decodable = decoder.knows_connectivity();
    if(decodable) {
      try {
        // every chunk's CRC, every payload; frame by frame (as cheap as all at once, see the
        // decoder) so that a long stream is verified in the memory of one frame
        for(std::size_t f = 0; f < decoder.number_of_frames(); ++f) decoder.decode_frames(f, f + 1);
      } catch(const MSC::Corrupted_stream_error& e) {
        throw MSC::Corrupted_stream_error(name + ": " + e.what());
      }
    }
    json out;
    out["input"] = input;
    out["sound"] = true;
    out["format_version"] = decoder.format_version();
    out["bytes"] = decoder.size_in_bytes();
    out["header_bytes"] = decoder.sections().front().bytes;
    out["sections"] = sections;
    out["decoded"] = decodable;
    if(as_json) {
      std::cout << out.dump() << std::endl;
    } else if(!quiet) {
      std::cout << name << ": sound (format version " << decoder.format_version() << ", " << decoder.size_in_bytes()
                << " bytes; header and " << sections.size() << " section CRCs checked"
                << (decodable ? ", every frame decoded" : "; not decoded: encoded with --no-connectivity, give "
                                                          "--reference-mesh to decode it")
                << ")" << std::endl;
    }
    return 0;
  });
}

} // namespace mesh_sequence_codec

#endif // MESH_SEQUENCE_CODEC_VERIFY_H
