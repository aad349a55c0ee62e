// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Speed and memory of Mesh_sequence_encoder / _decoder as the number of vertices V and of
// frames F grow, and meshoptimizer's decoder on the same frames in the same run.
//
//   benchmark_scaling --header
//   benchmark_scaling [--data DIR] [--bpvf B] [--clusters K] --sequence NAME [--frames F]
//   benchmark_scaling [--bpvf B] [--clusters K] --sample LEVEL [--frames F]
//   benchmark_scaling --exponents scaling.csv
//
// One measurement point per run, printed as one CSV line (--header prints the column names),
// so that the memory peak (VmHWM of /proc/self/status, the process's resident high-water mark,
// input loading included) belongs to that point alone; scripts/run_evaluation.sh runs it once
// per point. --sequence reads a shared sequence (its first F frames with --frames); --sample
// builds the shipped sample creature of 10*4^LEVEL + 2 vertices over F frames (default 120).
// Decode throughput = V F / the time of decoding every frame into one reused buffer
// (Mesh_sequence_decoder::decode_frames(f, f + 1, buffer), what a player does; best of 3 fresh
// decoders, their frame-independent data decoded before the timing); decode_all_seconds, the
// last column, is Mesh_sequence_decoder::decode() into a new Mesh_sequence (which adds the first
// touch of 24 V F bytes of fresh memory); meshopt_* columns = meshoptimizer's delta coder at 12 bits per axis
// on the same frames (its vertex decoder alone, then its whole decode with dequantization),
// empty when meshoptimizer is not available (MSC_HAVE_MESHOPTIMIZER undefined).
// --exponents reads such lines (with their header) and prints, as CSV, the growth exponent of
// the encode, segmentation, rate-control and decode times and of the memory peak: the
// least-squares slope of log(figure) against log(V) over the sample rows from 10,000 vertices
// (one frame count), and against log(F) over the dance_frames rows.

#include "sample_sequence.h"
#include "baselines/meshopt_codec.h"

#include <CGAL/Mesh_sequence_decoder.h>
#include <CGAL/Mesh_sequence_encoder.h>
#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace MSC = CGAL::Mesh_sequence_compression;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Surface_mesh;

namespace {

// The encoder's stages, in the order Mesh_sequence_encoding_statistics::seconds lists them.
const char* const stages[] = {"segmentation", "reference_frame", "key_vector", "transforms",
                              "weights",      "prediction",      "rate_control", "writing"};

double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// resident high-water mark of this process in MiB, -1 where /proc is not available
double peak_memory_mib()
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while(std::getline(in, line))
    if(line.compare(0, 6, "VmHWM:") == 0) return std::stod(line.substr(6)) / 1024.0; // kB
  return -1;
}

// the first `frames` frames of `seq` (all of them if `frames` is 0 or too large)
MSC::Mesh_sequence first_frames(const MSC::Mesh_sequence& seq, std::size_t frames)
{
  if(frames == 0 || frames >= seq.number_of_frames()) return seq;
  MSC::Mesh_sequence out(seq.number_of_vertices(), seq.triangles());
  out.reserve_frames(frames);
  for(std::size_t f = 0; f < frames; ++f) out.append_frame(seq.frame(f));
  return out;
}

void print_header()
{
  std::printf("case,V,F,target_bpvf,bpvf,kg,encode_seconds");
  for(const char* s : stages) std::printf(",%s", s);
  std::printf(",decode_seconds,decode_mvf_per_s,meshopt_bpvf,meshopt_vertex_decode_seconds,meshopt_mvf_per_s,"
              "meshopt_full_decode_seconds,meshopt_full_mvf_per_s,peak_mib,decode_all_seconds\n");
}

// --exponents: the growth exponents of the CSV lines this program printed, one run per point.
struct Csv_table
{
  std::vector<std::string> columns;
  std::vector<std::vector<std::string> > rows;
  std::size_t column(const std::string& name) const
  {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if(it == columns.end()) throw MSC::Invalid_input_error("benchmark_scaling: no column " + name + " in the CSV");
    return std::size_t(it - columns.begin());
  }
};

std::vector<std::string> split_csv_line(const std::string& line)
{
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while(std::getline(ss, cell, ',')) out.push_back(cell);
  if(!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

Csv_table read_csv_table(const std::string& file)
{
  std::ifstream in(file);
  if(!in) throw MSC::IO_error("benchmark_scaling: cannot read " + file);
  Csv_table t;
  std::string line;
  if(!std::getline(in, line)) throw MSC::IO_error("benchmark_scaling: " + file + " is empty");
  t.columns = split_csv_line(line);
  while(std::getline(in, line))
    if(!line.empty()) t.rows.push_back(split_csv_line(line));
  return t;
}

// The least-squares slope of log(y) against log(x): y grows as x^slope. NaN with fewer than
// two points or a value that is not positive.
double log_log_slope(const std::vector<double>& x, const std::vector<double>& y)
{
  if(x.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = double(x.size());
  for(std::size_t i = 0; i < x.size(); ++i) {
    if(!(x[i] > 0) || !(y[i] > 0)) return std::numeric_limits<double>::quiet_NaN();
    const double u = std::log(x[i]), v = std::log(y[i]);
    sx += u; sy += v; sxx += u * u; sxy += u * v;
  }
  const double d = n * sxx - sx * sx;
  return d > 0 ? (n * sxy - sx * sy) / d : std::numeric_limits<double>::quiet_NaN();
}

// For the sample rows with V >= 10,000 (the range: exponents in V at one frame count)
// and for the dance_frames rows (exponents in F), the exponent of each figure: the encode time,
// its segmentation and rate control, the decode time, the memory peak.
int print_exponents(const std::string& file)
{
  const Csv_table t = read_csv_table(file);
  const std::size_t c_case = t.column("case"), c_v = t.column("V"), c_f = t.column("F");
  const char* const figures[] = {"encode_seconds", "segmentation", "rate_control", "decode_seconds", "peak_mib"};
  std::printf("figure,over,from,to,points,exponent\n");
  for(int over_frames = 0; over_frames < 2; ++over_frames) {
    // the rows of one series: the samples from 10,000 vertices at the frame count of the first
    // of them, or Dance's first F frames
    std::vector<std::size_t> rows;
    std::string frames_of_series;
    for(std::size_t r = 0; r < t.rows.size(); ++r) {
      const std::vector<std::string>& row = t.rows[r];
      if(row.size() != t.columns.size()) throw MSC::Invalid_input_error("benchmark_scaling: row " + std::to_string(r + 2)
                                                                        + " of " + file + " has another number of cells");
      const std::string& name = row[c_case];
      if(over_frames) {
        if(name == "dance_frames") rows.push_back(r);
      } else if(name.compare(0, 6, "sample") == 0 && std::stod(row[c_v]) >= 10000) {
        if(frames_of_series.empty()) frames_of_series = row[c_f];
        if(row[c_f] == frames_of_series) rows.push_back(r);
      }
    }
    const std::size_t c_x = over_frames ? c_f : c_v;
    for(const char* figure : figures) {
      const std::size_t c = t.column(figure);
      std::vector<double> x, y;
      for(std::size_t r : rows) {
        if(t.rows[r][c].empty()) continue; // not measured at that point
        x.push_back(std::stod(t.rows[r][c_x]));
        y.push_back(std::stod(t.rows[r][c]));
      }
      if(x.size() < 2) continue;
      std::printf("%s,%s,%g,%g,%zu,%.3f\n", figure, over_frames ? "F" : "V", *std::min_element(x.begin(), x.end()),
                  *std::max_element(x.begin(), x.end()), x.size(), log_log_slope(x, y));
    }
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  const char* env = std::getenv("MESH_SEQUENCE_DATA_DIR");
  std::string data = env ? env : MSC_DATA_DIR;
  std::string sequence;
  int sample_level = -1;
  std::size_t frames = 0;
  double bpvf = 6;
  unsigned clusters = 30;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--header") { print_header(); return 0; }
    else if(a == "--exponents" && i + 1 < argc) {
      try {
        return print_exponents(argv[i + 1]);
      } catch(const std::exception& e) {
        std::cerr << e.what() << std::endl;
        return 1;
      }
    }
    else if(a == "--data" && i + 1 < argc) data = argv[++i];
    else if(a == "--sequence" && i + 1 < argc) sequence = argv[++i];
    else if(a == "--sample" && i + 1 < argc) sample_level = std::atoi(argv[++i]);
    else if(a == "--frames" && i + 1 < argc) frames = std::size_t(std::stoul(argv[++i]));
    else if(a == "--bpvf" && i + 1 < argc) bpvf = std::stod(argv[++i]);
    else if(a == "--clusters" && i + 1 < argc) clusters = unsigned(std::stoul(argv[++i]));
    else { std::cerr << "benchmark_scaling: unknown argument " << a << std::endl; return 2; }
  }
  if(sequence.empty() == (sample_level < 0)) {
    std::cerr << "benchmark_scaling: give exactly one of --sequence NAME and --sample LEVEL" << std::endl;
    return 2;
  }
  try {
    Surface_mesh sm;
    MSC::Mesh_sequence seq;
    std::string label;
    if(sample_level >= 0) {
      if(sample_level > 8) throw MSC::Invalid_input_error("benchmark_scaling: --sample LEVEL must be at most 8");
      seq = MSC::examples::make_sample_sequence(unsigned(sample_level), frames == 0 ? 120 : frames);
      std::vector<Surface_mesh::Vertex_index> vs;
      for(std::size_t v = 0; v < seq.number_of_vertices(); ++v) vs.push_back(sm.add_vertex(seq.point<K::Point_3>(0, v)));
      for(const auto& t : seq.triangles()) sm.add_face(vs[t[0]], vs[t[1]], vs[t[2]]);
      label = "sample" + std::to_string(sample_level);
    } else {
      const std::string obj = data + "/" + sequence + "/" + sequence + "_frame0000.obj";
      std::vector<std::string> pc2 = {data + "/" + sequence + "/" + sequence + ".pc2"};
      if(sequence == "dance") pc2 = {data + "/dance/dance_part1.pc2", data + "/dance/dance_part2.pc2"};
      if(!std::filesystem::exists(obj)) {
        std::cerr << "benchmark_scaling: " << obj << " not found (--data DIR or MESH_SEQUENCE_DATA_DIR)" << std::endl;
        return 77;
      }
      MSC::IO::read_reference_mesh(obj, sm);
      seq = first_frames(MSC::IO::read_mesh_sequence(obj, pc2), frames);
      label = sequence;
    }
    const std::size_t V = seq.number_of_vertices(), F = seq.number_of_frames();
    const double vf = double(V) * double(F) / 1e6;

    std::ostringstream os;
    CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
      sm, MSC::parameters::target_bpvf(bpvf).number_of_clusters(clusters));
    const MSC::Mesh_sequence_encoding_statistics s = encoder.encode(seq, os);
    const std::string bytes = os.str();

    double decode_seconds = 1e300;
    std::vector<double> buffer(3 * V);
    for(int run = 0; run < 3; ++run) {
      CGAL::Mesh_sequence_decoder streaming(std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
      streaming.decode_frames(0, 1); // frame-independent data, outside the timing
      const auto t = std::chrono::steady_clock::now();
      for(std::size_t f = 0; f < F; ++f) streaming.decode_frames(f, f + 1, buffer.data());
      decode_seconds = std::min(decode_seconds, seconds_since(t));
    }
    std::istringstream is(bytes);
    CGAL::Mesh_sequence_decoder decoder(is);
    decoder.decode_frames(0, 1); // side information decoded once, outside the timing
    const auto t0 = std::chrono::steady_clock::now();
    const MSC::Mesh_sequence decoded = decoder.decode();
    const double decode_all_seconds = seconds_since(t0);
    const double kg = MSC::kg_error(seq, decoded);

    std::printf("%s,%zu,%zu,%g,%.6g,%.6g,%.6g", label.c_str(), V, F, bpvf, s.bpvf, kg, s.total_seconds);
    for(const char* name : stages) {
      double t = 0;
      for(const auto& p : s.seconds) if(p.first == name) t += p.second;
      std::printf(",%.6g", t);
    }
    std::printf(",%.6g,%.6g", decode_seconds, vf / decode_seconds);
#ifdef MSC_HAVE_MESHOPTIMIZER
    const msc_baselines::Meshopt_encoding mo = msc_baselines::encode_meshopt(seq, 12);
    double vertex_seconds = 0;
    const auto t1 = std::chrono::steady_clock::now();
    const MSC::Mesh_sequence mo_decoded = msc_baselines::decode_meshopt(mo.bytes.data(), mo.bytes.size(), &vertex_seconds);
    const double full_seconds = seconds_since(t1);
    if(mo_decoded.number_of_frames() != F) throw MSC::Mesh_sequence_error("meshopt round trip lost frames");
    std::printf(",%.6g,%.6g,%.6g,%.6g,%.6g", 8.0 * double(mo.bytes.size()) / (double(V) * double(F)), vertex_seconds,
                vf / vertex_seconds, full_seconds, vf / full_seconds);
#else
    std::printf(",,,,,");
#endif
    std::printf(",%.1f,%.6g\n", peak_memory_mib(), decode_all_seconds);
  } catch(const std::exception& e) {
    std::cerr << "benchmark_scaling: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
