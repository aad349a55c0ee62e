// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the benchmark programs read and write alike: the real sequences of a data folder (the
// shared data's layout), comma-separated command-line lists, numbers for a CSV file.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_BENCHMARK_BENCHMARK_IO_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_BENCHMARK_BENCHMARK_IO_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace msc_benchmark {

/// A sequence on disk: its name (the folder's), the OBJ of frame 0 and connectivity, the PC2
/// parts of its frames in sorted name order.
struct Sequence_files { std::string name, obj; std::vector<std::string> pc2; };

/// the sequences of `dir`: a folder per sequence with one OBJ and at least one PC2 file
/// (folders without them are left out), in name order.
inline std::vector<Sequence_files> discover_sequences(const std::filesystem::path& dir)
{
  namespace fs = std::filesystem;
  std::vector<Sequence_files> out;
  std::vector<fs::path> folders;
  for(const auto& e : fs::directory_iterator(dir)) if(e.is_directory()) folders.push_back(e.path());
  std::sort(folders.begin(), folders.end());
  for(const fs::path& f : folders) {
    Sequence_files s;
    s.name = f.filename().string();
    std::vector<std::string> objs;
    for(const auto& e : fs::directory_iterator(f)) {
      if(!e.is_regular_file()) continue;
      std::string ext = e.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
      if(ext == ".obj") objs.push_back(e.path().string());
      else if(ext == ".pc2") s.pc2.push_back(e.path().string());
    }
    if(objs.empty() || s.pc2.empty()) continue;
    std::sort(objs.begin(), objs.end());
    std::sort(s.pc2.begin(), s.pc2.end());
    s.obj = objs.front();
    out.push_back(s);
  }
  return out;
}

/// the non-empty items of the comma-separated list `s`.
inline std::vector<std::string> split_list(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while(std::getline(ss, item, ',')) if(!item.empty()) out.push_back(item);
  return out;
}

/// `x` with 8 significant digits; empty for a NaN or an infinity (an empty CSV cell).
inline std::string csv_number(double x)
{
  if(!std::isfinite(x)) return "";
  std::ostringstream os;
  os << std::setprecision(8) << x;
  return os.str();
}

/// writes the CSV file `path`: the line `header`, then `write_row(os, r)` for each `r` of
/// `rows` (each call writes one line). \throws CGAL::Mesh_sequence_compression::IO_error,
/// the message starting with `program`, if the file cannot be written.
template <class Rows, class WriteRow>
void write_csv_file(const std::string& program, const std::string& path, const std::string& header, const Rows& rows,
                    WriteRow write_row)
{
  std::ofstream os(path);
  if(!os) throw CGAL::Mesh_sequence_compression::IO_error(program + ": cannot write " + path);
  os << header << '\n';
  for(const auto& r : rows) write_row(os, r);
  if(!os) throw CGAL::Mesh_sequence_compression::IO_error(program + ": writing " + path + " failed");
}

} // namespace msc_benchmark

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_BENCHMARK_BENCHMARK_IO_H
