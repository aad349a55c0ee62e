// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Speed and memory of Mesh_sequence_encoder / _decoder as the number of vertices V and of
// frames F grow, and meshoptimizer's decoder on the same frames in the same run.
//
//   benchmark_scaling --header
//   benchmark_scaling [--data DIR] [--bpvf B] [--clusters K] --sequence NAME [--frames F]
//   benchmark_scaling [--bpvf B] [--clusters K] --sample LEVEL [--frames F]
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
