// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the sub-commands of mesh_sequence_codec share: loading a sequence given as a mesh
// and PC2 or MDD caches (or mesh files, or a cache on standard input) with its frame timing,
// stopwatches, and JSON or text output.

#ifndef MESH_SEQUENCE_CODEC_COMMON_H
#define MESH_SEQUENCE_CODEC_COMMON_H

#include "reports.h"

#include <CGAL/Mesh_sequence_compression/Frame_timing.h>
#include <CGAL/Mesh_sequence_compression/IO/MDD.h>
#include <CGAL/Mesh_sequence_compression/IO/PC2.h>
#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>
#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/stream_header.h>
#include <CGAL/Mesh_sequence_compression/version.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace mesh_sequence_codec {

namespace MSC = CGAL::Mesh_sequence_compression;
using json = nlohmann::ordered_json;

/// The tool's exit codes, the same for every sub-command.
enum Exit_code { exit_success = 0, exit_failure = 1, exit_usage = 2 };

/// An error in the command line itself (a missing or contradictory option): exit code 2.
struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Wall-clock seconds since construction.
class Stopwatch
{
public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

private:
  std::chrono::steady_clock::time_point start_;
};

/// Whether a file argument is "-": standard input for an input, standard output for an output.
inline bool is_standard_stream(const std::string& file) { return file == "-"; }

/// Where a command prints its summary (or JSON object): standard output, unless an output of
/// the command goes there (-o -), then standard error, to keep the data clean.
inline std::ostream& summary_stream(bool data_on_stdout) { return data_on_stdout ? std::cerr : std::cout; }

/// Writes `bytes` to standard output, binary (POSIX streams do not translate newlines).
inline void write_to_standard_output(const std::string& bytes)
{
  std::cout.write(bytes.data(), std::streamsize(bytes.size()));
  std::cout.flush();
  if(!std::cout) throw MSC::IO_error("standard output: write error");
}

inline bool has_extension(const std::string& file, const std::string& ext)
{
  if(file.size() < ext.size()) return false;
  std::string tail = file.substr(file.size() - ext.size());
  for(char& c : tail) c = char(std::tolower(static_cast<unsigned char>(c)));
  return tail == ext;
}

/// The timing of the frames of the caches `frames` (concatenated in order): the first PC2
/// file's start frame and sample rate (the later parts continue it), or the MDD files' frame
/// times, one after the other; the default for mesh files. A list mixing PC2 and MDD, or PC2
/// parts of different sample rates, keeps the default or the first part's, with a warning.
inline MSC::Frame_timing cache_timing(const std::vector<std::string>& frames)
{
  std::size_t pc2 = 0, mdd = 0;
  for(const std::string& f : frames) {
    if(has_extension(f, ".mdd")) ++mdd;
    else if(has_extension(f, ".pc2")) ++pc2;
  }
  if(pc2 + mdd != frames.size()) return MSC::Frame_timing(); // mesh files: no timing
  if(pc2 > 0 && mdd > 0) {
    std::cerr << "mesh_sequence_codec: warning: the frames mix PC2 and MDD caches: their timing is not kept" << std::endl;
    return MSC::Frame_timing();
  }
  if(mdd > 0) {
    std::vector<float> times;
    for(const std::string& f : frames) {
      const std::vector<float> t = MSC::IO::read_MDD_header(f).frame_times;
      times.insert(times.end(), t.begin(), t.end());
    }
    return MSC::Frame_timing(std::move(times));
  }
  const MSC::IO::PC2_header first = MSC::IO::read_PC2_header(frames.front());
  for(const std::string& f : frames)
    if(MSC::IO::read_PC2_header(f).sample_rate != first.sample_rate) {
      std::cerr << "mesh_sequence_codec: warning: the PC2 parts have different sample rates: the first one's ("
                << first.sample_rate << ") is kept" << std::endl;
      break;
    }
  return MSC::Frame_timing(first.start_frame, first.sample_rate);
}

/// Reads a PC2 or MDD cache from standard input into `seq` (its vertex count set), the format
/// told by the PC2 magic number (MDD has none, and a PC2 magic read as an MDD frame count would
/// announce 1.3 billion frames); returns its timing.
inline MSC::Frame_timing read_cache_from_standard_input(MSC::Mesh_sequence& seq)
{
  const std::string name = "standard input";
  const std::string bytes = MSC::IO::internal::read_whole_stream(std::cin, name);
  std::istringstream in(bytes);
  if(bytes.size() >= 12 && std::memcmp(bytes.data(), MSC::IO::internal::PC2_magic, 12) == 0) {
    const MSC::IO::PC2_header h = MSC::IO::read_PC2(in, seq, name + " (PC2)");
    return MSC::Frame_timing(h.start_frame, h.sample_rate);
  }
  return MSC::Frame_timing(MSC::IO::read_MDD(in, seq, name + " (MDD: no PC2 magic number)").frame_times);
}

/// The sequence of reference mesh `mesh` whose frames are `frames`: PC2 or MDD caches
/// (concatenated in order, formats may be mixed), "-" alone (one PC2 or MDD cache read from
/// standard input), or mesh files (OBJ/OFF/PLY, one per frame), or a folder of mesh files.
/// `mesh` gives the connectivity; mesh files must have its faces. `timing`, if given, receives
/// the timing of the caches (cache_timing()). With `triangulate` (--triangulate), the polygons
/// of `mesh` are triangulated, once: every frame gets the same triangles.
inline MSC::Mesh_sequence load_sequence(const std::string& mesh, const std::vector<std::string>& frames,
                                        MSC::Frame_timing* timing = nullptr, bool triangulate = false)
{
  if(frames.empty())
    throw Usage_error("no frames given (--frames)");
  const auto np = MSC::parameters::triangulate_faces(triangulate);
  MSC::Frame_timing ignored;
  MSC::Frame_timing& t = timing != nullptr ? *timing : ignored;
  t = MSC::Frame_timing();
  if(std::find(frames.begin(), frames.end(), "-") != frames.end()) {
    if(frames.size() != 1) throw Usage_error("--frames -: standard input is read alone, as one PC2 or MDD cache");
    const MSC::Mesh_sequence reference = MSC::IO::read_mesh_sequence(mesh, np);
    MSC::Mesh_sequence seq(reference.number_of_vertices(), reference.triangles());
    t = read_cache_from_standard_input(seq);
    return seq;
  }
  bool all_caches = true;
  for(const std::string& f : frames) all_caches = all_caches && (has_extension(f, ".pc2") || has_extension(f, ".mdd"));
  if(all_caches) {
    MSC::Mesh_sequence seq = MSC::IO::read_mesh_sequence(mesh, frames, np);
    if(timing != nullptr) t = cache_timing(frames);
    return seq;
  }
  std::vector<std::string> files;
  files.push_back(mesh);
  if(frames.size() == 1 && std::filesystem::is_directory(frames.front())) {
    const std::vector<std::string> in_folder = MSC::IO::internal::mesh_files_in_folder(frames.front());
    files.insert(files.end(), in_folder.begin(), in_folder.end());
  } else {
    files.insert(files.end(), frames.begin(), frames.end());
  }
  MSC::Mesh_sequence seq = MSC::IO::read_mesh_frames(files, np);
  // The reference mesh gave the connectivity; the frames are the files after it.
  MSC::Mesh_sequence out(seq.number_of_vertices(), seq.triangles());
  for(std::size_t f = 1; f < seq.number_of_frames(); ++f) out.append_frame(seq.frame(f));
  return out;
}

/// --triangulate, for the commands that read mesh files.
inline CLI::Option* add_triangulate_flag(CLI::App& app, bool& triangulate)
{
  return app.add_flag("--triangulate", triangulate,
               "triangulate the polygons of the mesh files (CGAL::Polygon_mesh_processing::triangulate_faces, "
               "vertices kept) instead of refusing them; frame files must have the reference's polygons");
}

/// Writes each item of report_encoding() or report_stream_header() into `out`, named values as
/// one object (in their order).
struct Json_items
{
  json& out;
  template <typename T>
  void operator()(const char* name, const T& value) const { out[name] = value; }
  template <typename T>
  void operator()(const char* name, const Named_values<T>& values) const
  {
    json object = json::object();
    for(const auto& p : values) object[p.first] = p.second;
    out[name] = object;
  }
};

/// A frame timing as JSON: {"default": b, "start_frame": S, "sample_rate": R} (PC2) or
/// {"default": b, "frame_times": [...]} (MDD), the float32 values exactly.
inline json timing_json(const MSC::Frame_timing& t)
{
  json out;
  out["default"] = t.is_default();
  if(t.has_frame_times()) {
    json times = json::array();
    for(float x : t.frame_times()) times.push_back(double(x));
    out["frame_times"] = times;
  } else {
    out["start_frame"] = double(t.start_frame());
    out["sample_rate"] = double(t.sample_rate());
  }
  return out;
}

/// A frame timing in words, for the text summaries.
inline std::string timing_text(const MSC::Frame_timing& t)
{
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(9);
  if(t.has_frame_times())
    os << t.frame_times().size() << " frame times (MDD), " << t.frame_times().front() << " to " << t.frame_times().back();
  else
    os << "start frame " << t.start_frame() << ", sample rate " << t.sample_rate() << " (PC2)";
  if(t.is_default()) os << ", the default";
  return os.str();
}

/// The text of --version: the tool's and the stream format's versions.
inline std::string version_text()
{
  return std::string("mesh_sequence_codec ") + CGAL_MESH_SEQUENCE_COMPRESSION_VERSION
         + " (Mesh_sequence_compression; writes stream format versions 2 to "
         + std::to_string(MSC::internal::stream_format_version) + ", reads versions "
         + std::to_string(MSC::internal::oldest_stream_format_version) + " to "
         + std::to_string(MSC::internal::stream_format_version) + ")";
}

inline const char* exit_codes_text()
{
  return "exit codes: 0 success, 1 bad input or failure (the message on standard error, or a JSON object "
         "{\"error\": ...} on standard output with --json), 2 usage error";
}

/// What every sub-command has: --version, and a footer with an example and the exit codes.
inline void describe(CLI::App& app, const std::string& example)
{
  app.set_version_flag("--version", version_text());
  app.footer("example:\n  " + example + "\n" + exit_codes_text());
}

/// --quiet: no progress line and no summary on standard output (errors are still reported, and
/// --json still prints its object).
inline void add_quiet_flag(CLI::App& app, bool& quiet)
{
  app.add_flag("-q,--quiet", quiet, "print nothing but errors (and the JSON object with --json); no progress line");
}

/// The progress of a long step, on standard error: one line updated in place, with the stage
/// and a percentage, shown only when standard error is a terminal and --quiet is not given.
class Progress_line
{
public:
  explicit Progress_line(const std::string& command, bool quiet = false)
    : command_(command), shown_(!quiet && isatty(fileno(stderr)) != 0)
  {}
  Progress_line(const Progress_line&) = delete;
  Progress_line& operator=(const Progress_line&) = delete;
  ~Progress_line() { clear(); }

  bool shown() const { return shown_; }
  /// informs of `stage` at `fraction` in [0, 1] of it; redraws at most every 1 %.
  void update(const std::string& stage, double fraction)
  {
    if(!shown_) return;
    const int percent = int(100 * (std::min)(1.0, (std::max)(0.0, fraction)) + 0.5);
    if(stage == stage_ && percent == percent_) return;
    stage_ = stage;
    percent_ = percent;
    std::fprintf(stderr, "\r  %s: %-24s %3d%%", command_.c_str(), stage.c_str(), percent);
    std::fflush(stderr);
    drawn_ = true;
  }
  /// a callback for the library's progress_callback parameter.
  std::function<void(const char*, double)> callback()
  {
    if(!shown_) return {};
    return [this](const char* stage, double fraction) { update(stage, fraction); };
  }
  /// erases the line (before the command's own output).
  void clear()
  {
    if(!drawn_) return;
    std::fprintf(stderr, "\r%*s\r", int(command_.size() + 40), "");
    std::fflush(stderr);
    drawn_ = false;
    stage_.clear();
    percent_ = -1;
  }

private:
  std::string command_, stage_;
  int percent_ = -1;
  bool shown_ = false, drawn_ = false;
};

inline bool asks_for_json(int argc, char** argv)
{
  for(int i = 1; i < argc; ++i)
    if(std::strcmp(argv[i], "--json") == 0) return true;
  return false;
}

/// Reports an error as the exit code says: on standard error, and with --json also as one
/// JSON object on standard output, so that a caller parsing the output sees it.
inline int report_error(const CLI::App& app, bool as_json, const std::string& message, int code)
{
  std::cerr << app.get_name() << ": error: " << message << std::endl;
  if(as_json) {
    json out;
    out["error"] = message;
    out["exit_code"] = code;
    std::cout << out.dump() << std::endl;
  }
  return code;
}

/// Parses the command line and runs `body`. Help and --version print and give 0; command-line
/// errors (CLI11's, and Usage_error) give 2; every other exception, a message and 1.
template <typename Body>
int guarded(CLI::App& app, int argc, char** argv, Body body)
{
  const bool as_json = asks_for_json(argc, argv);
  try {
    app.parse(argc, argv);
  } catch(const CLI::Success& e) { // --help, --version
    return app.exit(e);
  } catch(const CLI::ParseError& e) {
    return report_error(app, as_json, std::string(e.what()) + " (run with --help for the options)", exit_usage);
  }
  try {
    return body();
  } catch(const Usage_error& e) {
    return report_error(app, as_json, std::string(e.what()) + " (run with --help for the options)", exit_usage);
  } catch(const std::exception& e) {
    return report_error(app, as_json, e.what(), exit_failure);
  }
}

} // namespace mesh_sequence_codec

#endif // MESH_SEQUENCE_CODEC_COMMON_H
