// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What decode and convert share: writing a sequence in the format of the output's extension,
// .pc2, .mdd, or .glb / .gltf (a morph-target animation; only when the tool was built with
// TinyGLTF) with its frame timing, and refusing to write over an input.

#ifndef MESH_SEQUENCE_CODEC_SEQUENCE_OUTPUT_H
#define MESH_SEQUENCE_CODEC_SEQUENCE_OUTPUT_H

#include "common.h"

#include <CGAL/Mesh_sequence_compression/IO/MDD.h>
#include <CGAL/Mesh_sequence_compression/IO/PC2.h>
#include <CGAL/Mesh_sequence_compression/internal/support/atomic_file.h>
#ifdef MSC_HAVE_TINYGLTF
#include <CGAL/Mesh_sequence_compression/IO/glTF_writer.h>
#endif

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace mesh_sequence_codec {

struct Sequence_output_options
{
  double fps = 30;
  bool step = false;
  std::size_t gltf_max_frames = 1024;
  // the timing of the frames written (of the input, or kept in the stream): PC2 output writes
  // its start frame and sample rate, MDD output its times (Frame_timing's conversions at fps)
  MSC::Frame_timing timing;
  std::string stdout_format; // the format of -o - (--format), pc2 by default
};

inline void add_sequence_output_options(CLI::App& app, Sequence_output_options& o)
{
  app.add_option("--fps", o.fps,
                 "frames per second between frame numbers and times (default 30): the times of .mdd output of a PC2 "
                 "timing, (start + k x rate) / R, the start frame and sample rate of .pc2 output of MDD times, "
                 "the times k / R of .glb/.gltf output")
    ->check(CLI::PositiveNumber);
  app.add_flag("--step", o.step, ".glb/.gltf: STEP interpolation, each frame held until the next (default LINEAR)");
  app.add_option("--gltf-max-frames", o.gltf_max_frames,
                 ".glb/.gltf: refuse more frames than this (default 1024; each frame after the first is a morph target)")
    ->check(CLI::Range(std::size_t(1), std::size_t(1) << 20));
  app.add_option("--format", o.stdout_format, "the format of -o - (standard output; default pc2), a FIFO or a device: pc2 or mdd")
    ->check(CLI::IsMember({"pc2", "mdd"}));
}

/// The output format of `output`, from its extension, or an error naming the accepted ones.
inline std::string output_format(const std::string& output, const std::string& stdout_format = "")
{
  if(is_standard_stream(output)) return stdout_format.empty() ? "pc2" : stdout_format;
  // a device or FIFO has no extension to tell (-o /dev/null --format pc2)
  if(!stdout_format.empty() && MSC::internal::is_written_in_place(output)) return stdout_format;
  if(!stdout_format.empty())
    throw Usage_error("--format is for -o - (standard output), a FIFO or a device; a file's format is given by its extension");
  for(const char* ext : {".pc2", ".mdd", ".glb", ".gltf"})
    if(has_extension(output, ext)) {
#ifndef MSC_HAVE_TINYGLTF
      if(std::string(ext) == ".glb" || std::string(ext) == ".gltf")
        throw MSC::Invalid_input_error(output + ": glTF output needs TinyGLTF, which this build of the tool did not find "
                                                "(libtinygltf-dev); write .pc2 or .mdd");
#endif
      return std::string(ext).substr(1);
    }
  throw MSC::Invalid_input_error(output + ": unknown output format: the file name must end with .pc2, .mdd, .glb or .gltf");
}

/// Refuses, before any work, an output that cannot be written: a folder, or a file in a folder
/// that does not exist or that this user cannot write to (the atomic writer creates its
/// temporary file there: in the folder of the file a symbolic link names). Standard output
/// ("-"), FIFOs and devices are written in place: no folder is needed.
inline void check_output_writable(const std::string& output)
{
  if(is_standard_stream(output)) return; // standard output, not a file
  std::error_code ec;
  const std::filesystem::path link(output);
  if(link.filename().empty() || std::filesystem::is_directory(link, ec))
    throw MSC::IO_error(output + ": is a folder, not a file name");
  if(MSC::internal::is_written_in_place(link)) return;
  const std::filesystem::path path = MSC::internal::resolve_symbolic_links(link);
  const std::filesystem::path folder = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  if(!std::filesystem::is_directory(folder, ec))
    throw MSC::IO_error(output + ": the folder " + folder.string() + " does not exist");
  if(access(folder.c_str(), W_OK) != 0)
    throw MSC::IO_error(output + ": the folder " + folder.string() + " is not writable");
}

/// Refuses an output that is one of the inputs (the same file, by another name too), or that
/// cannot be written (check_output_writable()). "-" (standard output) is no file: it is only
/// refused if it is already an output (`outputs`: the command's other outputs).
inline void check_not_an_input(const std::string& output, const std::vector<std::string>& inputs,
                               const std::vector<std::string>& outputs = {})
{
  if(is_standard_stream(output)) {
    for(const std::string& o : outputs)
      if(is_standard_stream(o)) throw Usage_error("only one output can be standard output (-)");
    // binary data on a terminal help no one (as gzip, refuse)
    if(isatty(fileno(stdout)) != 0)
      throw Usage_error("-o -: standard output is a terminal; redirect it to a file or a pipe");
    return;
  }
  check_output_writable(output);
  std::error_code ec;
  // the same path (written differently, or a file not made yet: two outputs of one command), or
  // the same file by another name (a link)
  const std::filesystem::path out_path = std::filesystem::weakly_canonical(output, ec);
  const bool exists = std::filesystem::exists(output, ec);
  std::vector<std::string> files = inputs;
  files.insert(files.end(), outputs.begin(), outputs.end());
  for(const std::string& in : files) {
    if(in.empty() || is_standard_stream(in)) continue;
    std::error_code e1, e2;
    const bool same_path = !out_path.empty() && std::filesystem::weakly_canonical(in, e1) == out_path && !e1;
    const bool same_file = exists && std::filesystem::equivalent(output, in, e2) && !e2;
    if(same_path || same_file)
      throw MSC::Invalid_input_error(output + ": is an input (" + in + "); choose another output file");
  }
}

/// Refuses, before any work, a timing that the output format cannot hold: frame times that are
/// not evenly spaced, for PC2 output (Frame_timing::start_frame_and_sample_rate()).
inline void check_output_timing(const std::string& output, const std::string& format, const Sequence_output_options& o)
{
  if(format != "pc2") return;
  try {
    o.timing.start_frame_and_sample_rate(o.fps);
  } catch(const MSC::Invalid_input_error& e) {
    throw MSC::Invalid_input_error(output + ": " + e.what() + "; write .mdd to keep them");
  }
}

/// True if `output` is written a frame at a time (PC2, MDD), false if it needs the whole
/// sequence (glTF).
inline bool is_streamed_output(const std::string& output_argument, const Sequence_output_options& o)
{
  const std::string format = output_format(output_argument, o.stdout_format);
  return format == "pc2" || format == "mdd";
}

/// Writes F frames of V vertices to the PC2 or MDD `output` (is_streamed_output()), frame f
/// being the 3 V coordinates at frame_source(f), with the timing of `o`, without holding them.
/// "-" writes to standard output (in the format of --format), through /dev/stdout, which the
/// writers write in place.
template <typename FrameSource>
void write_frames(const std::string& output_argument, std::size_t V, std::size_t F, const FrameSource& frame_source,
                  const Sequence_output_options& o)
{
  const std::string format = output_format(output_argument, o.stdout_format);
  const std::string output = is_standard_stream(output_argument) ? std::string("/dev/stdout") : output_argument;
  if(is_standard_stream(output_argument)) std::cout.flush();
  if(format == "pc2") {
    check_output_timing(output_argument, format, o);
    const std::pair<float, float> start_and_rate = o.timing.start_frame_and_sample_rate(o.fps);
    MSC::IO::write_PC2(output, V, F, frame_source, start_and_rate.first, start_and_rate.second);
  } else {
    CGAL_precondition(format == "mdd");
    MSC::IO::write_MDD(output, V, F, frame_source, o.timing.times_in_seconds(F, o.fps));
  }
}

/// Writes `seq` to `output` in the format of its extension (output_format()), with the timing
/// of `o` (glTF output: frame k at k / fps).
/// "-" writes to standard output (in the format of --format), through /dev/stdout, which the
/// writers write in place.
inline void write_sequence(const std::string& output_argument, const MSC::Mesh_sequence& seq, const Sequence_output_options& o)
{
  const std::string output = is_standard_stream(output_argument) ? std::string("/dev/stdout") : output_argument;
  if(is_streamed_output(output_argument, o)) {
    write_frames(output_argument, seq.number_of_vertices(), seq.number_of_frames(),
                 [&seq](std::size_t f) { return seq.frame(f); }, o);
  } else {
    if(is_standard_stream(output_argument)) std::cout.flush();
#ifdef MSC_HAVE_TINYGLTF
    MSC::IO::glTF_animation_options g;
    g.frames_per_second = o.fps;
    g.step_interpolation = o.step;
    g.maximum_number_of_frames = o.gltf_max_frames;
    g.generator = "mesh_sequence_codec (CGAL Mesh_sequence_compression)";
    // WebGL 2 guarantees 256 texture-array layers, where three.js keeps morph targets
    if(seq.number_of_frames() > 257)
      std::cerr << "warning: " << output << ": " << seq.number_of_frames() - 1
                << " morph targets; some glTF viewers play at most 256 (on GPUs with the WebGL 2 minimum)" << std::endl;
    MSC::IO::write_glTF_animation(output, seq, g);
#endif
  }
}

} // namespace mesh_sequence_codec

#endif // MESH_SEQUENCE_CODEC_SEQUENCE_OUTPUT_H
