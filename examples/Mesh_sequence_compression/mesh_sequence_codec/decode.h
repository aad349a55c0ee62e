// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// mesh_sequence_codec decode IN|- -o OUT.pc2|OUT.mdd|OUT.glb|OUT.gltf [--mesh-out REF.obj]
//                            [--frames I:J | --first N --last M] [--reference-mesh MESH [--triangulate]]
//                            [--fps R] [--step] [--quiet] [--json]
// Decompresses a stream into a PC2 or MDD cache (written a frame at a time as it is decoded)
// or a glTF morph-target animation (by the extension of -o), and the reference mesh;
// --frames I:J decodes frames I to J inclusive only (random access: the residuals of the
// other frames are not decoded). A
// stream of encode --no-connectivity needs the receiver's mesh, --reference-mesh (OBJ/OFF/PLY,
// the mesh given to encode --mesh: its connectivity and vertex order are checked by hash).
// The stream's frame timing (of a PC2 or MDD input) is written back: PC2 to PC2 and MDD to MDD
// bit for bit, across them converted at --fps (sequence_output.h).

#ifndef MESH_SEQUENCE_CODEC_DECODE_H
#define MESH_SEQUENCE_CODEC_DECODE_H

#include "common.h"
#include "sequence_output.h"

#include <CGAL/Mesh_sequence_decoder.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <tuple>
#include <utility>
#include <vector>

namespace mesh_sequence_codec {

/// The name of a compressed input in messages: its file name, or "standard input" for "-".
inline std::string input_name(const std::string& input)
{
  return is_standard_stream(input) ? std::string("standard input") : input;
}

/// The bytes of a compressed file, with the usual errors; "-" reads standard input to its end
/// (the decoder needs the whole stream first, so a pipe is fine).
inline std::vector<std::uint8_t> read_compressed_bytes(const std::string& input)
{
  std::ifstream file;
  if(!is_standard_stream(input)) {
    file.open(input, std::ios::binary);
    if(!file) throw MSC::IO_error(input + ": cannot open the file for reading");
  }
  std::istream& is = is_standard_stream(input) ? std::cin : file;
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  if(is.bad()) throw MSC::IO_error(input_name(input) + ": read error");
  return bytes;
}

/// Opens a compressed file (read_compressed_bytes(): "-" is standard input) for the decoder;
/// the errors name the input.
inline CGAL::Mesh_sequence_decoder open_compressed(const std::string& input)
{
  std::vector<std::uint8_t> bytes = read_compressed_bytes(input);
  try {
    return CGAL::Mesh_sequence_decoder(std::move(bytes));
  } catch(const MSC::Corrupted_stream_error& e) {
    throw MSC::Corrupted_stream_error(input_name(input) + ": " + e.what());
  }
}

/// Parses "I:J" (frames I to J, inclusive), "I" (frame I) or "I:" (I to the last frame) of a
/// sequence of `F` frames into a half-open range; an empty range or one past the end is an error.
inline std::pair<std::size_t, std::size_t> parse_frame_range(const std::string& text, std::size_t F)
{
  auto number = [&](const std::string& s) {
    if(s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 9)
      throw Usage_error("--frames " + text + ": expected I:J, I or I: with non-negative frame numbers");
    return std::size_t(std::stoul(s));
  };
  const std::size_t colon = text.find(':');
  const std::size_t i = number(text.substr(0, colon));
  const std::size_t j = colon == std::string::npos ? i
                        : colon + 1 == text.size()   ? (F == 0 ? 0 : F - 1)
                                                     : number(text.substr(colon + 1));
  if(i > j || j >= F)
    throw MSC::Invalid_input_error("--frames " + text + ": frames " + std::to_string(i) + " to " + std::to_string(j)
                                   + " (inclusive) are not within the stream's frames 0 to " + std::to_string(F - 1));
  return {i, j + 1};
}

/// Gives `decoder` the receiver's mesh `reference_mesh` (--reference-mesh), refused for a
/// stream that carries its connectivity or a mesh whose connectivity does not match.
inline void use_reference_mesh(CGAL::Mesh_sequence_decoder& decoder, const std::string& input,
                               const std::string& reference_mesh, bool triangulate)
{
  if(decoder.has_connectivity())
    throw MSC::Invalid_input_error(input + ": the stream carries its connectivity: --reference-mesh is only for "
                                           "streams of encode --no-connectivity");
  CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> sm;
  MSC::IO::read_reference_mesh(reference_mesh, sm, MSC::parameters::triangulate_faces(triangulate));
  try {
    decoder.set_reference_connectivity(sm);
  } catch(const MSC::Invalid_input_error& e) {
    throw MSC::Invalid_input_error(reference_mesh + ": " + e.what());
  }
}

inline int run_decode(int argc, char** argv)
{
  CLI::App app("Decompresses a stream of mesh_sequence_codec encode", "mesh_sequence_codec decode");
  describe(app, "mesh_sequence_codec decode horse.msc -o decoded.pc2 --mesh-out decoded.obj");
  bool quiet = false;
  add_quiet_flag(app, quiet);
  std::string input, output, mesh_out, frame_range, reference_mesh;
  std::size_t first = 0, last = 0;
  bool as_json = false;
  app.add_option("input", input, "the compressed file (- for standard input)")->required();
  app.add_option("-o,--output", output,
                 "the file to write (all frames, or --first..--last), by its extension: .pc2, .mdd, or .glb/.gltf "
                 "(frame 0 and morph targets); - for standard output (PC2, or --format mdd)")->required();
  app.add_option("--mesh-out", mesh_out, "also write the reference mesh (connectivity and frame 0) as OBJ (- for standard output)");
  CLI::Option* range_option =
    app.add_option("--frames", frame_range, "frames to decode, I:J (I to J inclusive), I (one frame) or I: (I to the end)");
  app.add_option("--first", first, "first frame to decode (default 0)")->excludes(range_option);
  app.add_option("--last", last, "one past the last frame to decode (default: the number of frames)")->excludes(range_option);
  app.add_option("--reference-mesh", reference_mesh,
                 "the receiver's mesh (OBJ/OFF/PLY), for a stream of encode --no-connectivity: the mesh given to "
                 "encode --mesh, same triangles and vertex order (checked)");
  Sequence_output_options output_options;
  add_sequence_output_options(app, output_options);
  bool triangulate = false;
  add_triangulate_flag(app, triangulate);
  app.add_flag("--json", as_json, "print one JSON object");
  return guarded(app, argc, argv, [&]() {
    const Stopwatch clock;
    const std::string format = output_format(output, output_options.stdout_format); // a wrong extension fails before decoding
    check_not_an_input(output, {input, reference_mesh});
    if(!mesh_out.empty()) check_not_an_input(mesh_out, {input, reference_mesh}, {output});
    std::ostream& summary = summary_stream(is_standard_stream(output) || is_standard_stream(mesh_out));
    CGAL::Mesh_sequence_decoder decoder = open_compressed(input);
    if(!decoder.has_connectivity() && reference_mesh.empty())
      throw MSC::Invalid_input_error(input + ": the stream was encoded with --no-connectivity: give the receiver's mesh "
                                             "with --reference-mesh FILE");
    if(!reference_mesh.empty()) use_reference_mesh(decoder, input, reference_mesh, triangulate);
    std::size_t end = last == 0 ? decoder.number_of_frames() : last;
    if(!frame_range.empty()) std::tie(first, end) = parse_frame_range(frame_range, decoder.number_of_frames());
    // a range outside the stream: the decoder's own error (it decodes nothing then)
    if(!(first < end && end <= decoder.number_of_frames())) decoder.decode_frames(first, end);
    // the stream's timing of these frames: one that the output cannot hold is refused before decoding
    try {
      output_options.timing = decoder.frame_timing().frames(first, end);
    } catch(const MSC::Corrupted_stream_error& e) {
      throw MSC::Corrupted_stream_error(input + ": " + e.what());
    }
    check_output_timing(output, format, output_options);
    const std::size_t V = decoder.number_of_vertices(), frames = end - first;
    double decode_seconds = 0;
    try {
      if(is_streamed_output(output, output_options)) {
        // PC2 and MDD: each frame decoded into one buffer and written, in memory proportional to V
        std::vector<double> frame(3 * V);
        write_frames(output, V, frames, [&](std::size_t f) {
          const Stopwatch decoding;
          decoder.decode_frames(first + f, first + f + 1, frame.data());
          decode_seconds += decoding.seconds();
          return static_cast<const double*>(frame.data());
        }, output_options);
      } else {
        const MSC::Mesh_sequence seq = decoder.decode_frames(first, end);
        decode_seconds = clock.seconds();
        write_sequence(output, seq, output_options);
      }
      if(!mesh_out.empty())
        MSC::IO::write_OBJ(is_standard_stream(mesh_out) ? std::string("/dev/stdout") : mesh_out, decoder.decode_frames(0, 1), 0);
    } catch(const MSC::Corrupted_stream_error& e) {
      throw MSC::Corrupted_stream_error(input + ": " + e.what());
    }
    json out;
    out["input"] = input;
    out["output"] = output;
    out["format"] = format;
    out["vertices"] = V;
    out["frames"] = frames;
    out["first_frame"] = first;
    out["last_frame"] = end - 1;
    out["lossless"] = decoder.lossless();
    out["connectivity"] = decoder.has_connectivity();
    out["frame_timing"] = timing_json(output_options.timing);
    out["bytes"] = decoder.size_in_bytes();
    out["bpvf"] = decoder.bpvf();
    out["decode_seconds"] = decode_seconds;
    out["seconds"] = clock.seconds();
    if(as_json) summary << out.dump() << std::endl;
    else if(!quiet)
      summary << "wrote " << output << ": " << frames << " frames of " << V << " vertices (decoded in " << decode_seconds
                << " s)" << std::endl;
    return 0;
  });
}

} // namespace mesh_sequence_codec

#endif // MESH_SEQUENCE_CODEC_DECODE_H
