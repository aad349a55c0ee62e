// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Rate-distortion, speed and rate-control figures of Mesh_sequence_encoder / _decoder.
//
//   benchmark_codec [--data DIR] [--sequences cow,dance,...] [--rates 4,6,8] [--clusters K]
//                   [--rmse] [--sample] [--paper-scheme | --paper-scheme-only] [--thread-speedup]
//
// For each sequence (the shared data under DIR, default $MESH_SEQUENCE_DATA_DIR or
// MSC_DATA_DIR; with --sample the shipped sample too) and each target rate: the achieved
// rate (with and without frame 0), its deviation from the target, the KG error and RMSE of
// the decoded sequence (computed here from the decoder's output), the encode time per stage,
// and the decode throughput in vertex-frames per second on one core, two ways: "streaming",
// every frame decoded into one reused caller buffer (what a player does; best of 5 runs), and
// "decode()", the whole sequence into a new Mesh_sequence (which adds the first touch of
// 24 bytes per vertex-frame of fresh memory, costly on virtual machines; best of 3).
// Side information (reference mesh, key vector, weights) is decoded once before timing;
// transforms and residuals are timed (a fresh decoder each run); then the streaming decode on
// two threads sharing one decoder (each half of the frames), with its ratio to one thread.
// With --thread-speedup, the encoder again on 1 and on 2 threads (number_of_threads), the
// segmentation given: each stage's time ratio.
// With --rmse, the per-frame RMSE too. With --paper-scheme, each rate is coded a second time with trajectory_basis(false)
// (the paper's scheme), in the same run; with --paper-scheme-only, only so (the paper's Fig. 4).

#include "sample_sequence.h"

#include <CGAL/Mesh_sequence_decoder.h>
#include <CGAL/Mesh_sequence_encoder.h>
#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace MSC = CGAL::Mesh_sequence_compression;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Surface_mesh;

namespace {

struct Sequence_files { std::string name, obj; std::vector<std::string> pc2; };

std::vector<std::string> split(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while(std::getline(ss, item, ',')) if(!item.empty()) out.push_back(item);
  return out;
}

std::vector<std::uint8_t> to_bytes(const std::string& s) { return std::vector<std::uint8_t>(s.begin(), s.end()); }

double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

void run(const std::string& name, const Surface_mesh& sm, const MSC::Mesh_sequence& seq, const std::vector<double>& rates,
         unsigned clusters, bool per_frame, bool paper_scheme_too, bool paper_scheme_only, bool thread_speedup)
{
  const std::size_t V = seq.number_of_vertices(), F = seq.number_of_frames();
  std::cout << "== " << name << ": " << V << " vertices, " << F << " frames, K = " << clusters << std::endl;
  // The segmentation does not depend on the rate: run it once (it is timed in the first encode).
  std::vector<std::uint32_t> clusters_of;
  for(std::size_t r = 0; r < rates.size(); ++r)
  for(bool basis : {true, false}) {
    if(!basis && !paper_scheme_too && !paper_scheme_only) continue;
    if(basis && paper_scheme_only) continue;
    std::ostringstream os;
    MSC::Mesh_sequence_encoding_statistics s;
    try {
      if(clusters_of.empty()) {
        CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
          sm, MSC::parameters::target_bpvf(rates[r]).number_of_clusters(clusters).trajectory_basis(basis));
        s = encoder.encode(seq, os);
      } else {
        // Surface_mesh vertex indices convert to std::size_t: a vector-backed map works.
        CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
          sm, MSC::parameters::target_bpvf(rates[r]).vertex_cluster_map(CGAL::make_property_map(clusters_of))
                .trajectory_basis(basis));
        s = encoder.encode(seq, os);
      }
    } catch(const MSC::Invalid_input_error& e) {
      std::cout << "target " << rates[r] << ": " << e.what() << std::endl;
      continue;
    }
    const std::string bytes = os.str();
    std::istringstream is(bytes);
    MSC::Mesh_sequence decoded;
    double decode_seconds = 1e300, stream_seconds = 1e300;
    std::vector<double> buffer(3 * V);
    for(int run = 0; run < 5; ++run) {
      CGAL::Mesh_sequence_decoder decoder(to_bytes(bytes));
      if(clusters_of.empty()) clusters_of = decoder.key_vector();
      decoder.decode_frames(0, 1); // reference mesh, key vector, weights: outside the timing
      const auto t0 = std::chrono::steady_clock::now();
      for(std::size_t f = 0; f < F; ++f) decoder.decode_frames(f, f + 1, buffer.data());
      stream_seconds = std::min(stream_seconds, seconds_since(t0));
    }
    // The same on two threads sharing one decoder, each decoding half of the frames in order
    // into its own buffer (the decoder takes concurrent calls); and the first coded frame
    // alone, on a fresh decoder: it decodes the residual basis of its group, which the
    // frames of the group share, a part that the two threads cannot split.
    double two_thread_seconds = 1e300, first_frame_seconds = 1e300;
    for(int run = 0; run < 5; ++run) {
      CGAL::Mesh_sequence_decoder decoder(to_bytes(bytes));
      decoder.decode_frames(0, 1);
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<std::thread> threads;
      for(std::size_t i = 0; i < 2; ++i)
        threads.emplace_back([&, i] {
          std::vector<double> own(3 * V);
          for(std::size_t f = F * i / 2; f < F * (i + 1) / 2; ++f) decoder.decode_frames(f, f + 1, own.data());
        });
      for(std::thread& t : threads) t.join();
      two_thread_seconds = std::min(two_thread_seconds, seconds_since(t0));
      if(F > 1) {
        CGAL::Mesh_sequence_decoder fresh(to_bytes(bytes));
        fresh.decode_frames(0, 1);
        const auto t1 = std::chrono::steady_clock::now();
        fresh.decode_frames(1, 2, buffer.data());
        first_frame_seconds = std::min(first_frame_seconds, seconds_since(t1));
      }
    }
    for(int run = 0; run < 3; ++run) {
      CGAL::Mesh_sequence_decoder decoder(to_bytes(bytes));
      decoder.decode_frames(0, 1);
      const auto t0 = std::chrono::steady_clock::now();
      MSC::Mesh_sequence all = decoder.decode();
      decode_seconds = std::min(decode_seconds, seconds_since(t0));
      decoded = std::move(all);
    }
    const double kg = MSC::kg_error(seq, decoded);
    const std::vector<double> rmse = MSC::rmse_per_frame(seq, decoded);
    double rmin = rmse[1], rmax = rmse[1];
    for(std::size_t f = 1; f < F; ++f) { rmin = std::min(rmin, rmse[f]); rmax = std::max(rmax, rmse[f]); }
    std::cout << std::setprecision(4) << "target " << rates[r] << " bpvf: " << s.bpvf << " bpvf ("
              << std::showpos << 100 * (s.bpvf / rates[r] - 1) << std::noshowpos << " %), without frame 0 "
              << s.bpvf_without_frame0 << ", min " << s.minimum_bpvf << ", KG " << kg << " %, RMSE frames 1.. ["
              << rmin << ", " << rmax << "], relative RMSE " << MSC::rmse(seq, decoded) / MSC::bounding_box_diagonal(seq)
              << ", K " << s.number_of_clusters << ", steps " << s.residual_steps[0] << " " << s.residual_steps[1] << " "
              << s.residual_steps[2] << ", " << s.rate_control_iterations << " codings, "
              << s.trajectory_basis_components << " basis trajectories" << (basis ? "" : " (the paper's scheme)")
              << std::endl;
    std::cout << "  sections:";
    for(const auto& p : s.section_bytes) std::cout << " " << p.first << " " << p.second;
    std::cout << " (reference " << s.reference_bits_per_vertex << " bits/vertex)" << std::endl;
    std::cout << "  encode " << s.total_seconds << " s:";
    for(const auto& p : s.seconds) std::cout << " " << p.first << " " << p.second;
    std::cout << std::endl;
    // Baseline in the same run: writing as many fresh bytes with no decoding at all.
    double fill_seconds = 1e300;
    for(int run = 0; run < 3; ++run) {
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<double> fresh;
      fresh.reserve(3 * V * F);
      for(std::size_t f = 0; f < F; ++f) fresh.insert(fresh.end(), buffer.begin(), buffer.end());
      fill_seconds = std::min(fill_seconds, seconds_since(t0));
      if(fresh.size() != 3 * V * F) std::abort();
    }
    std::cout << "  decode streaming " << stream_seconds << " s: " << double(V) * double(F) / stream_seconds / 1e6
              << " M vertex-frames/s; decode() " << decode_seconds << " s: "
              << double(V) * double(F) / decode_seconds / 1e6 << " M vertex-frames/s (of which filling "
              << double(3 * V * F * sizeof(double)) / 1048576.0 << " MiB of fresh memory, no decoding, alone takes "
              << fill_seconds << " s)" << std::endl;
    std::cout << "  decode streaming on 2 threads " << two_thread_seconds << " s: "
              << double(V) * double(F) / two_thread_seconds / 1e6 << " M vertex-frames/s, "
              << stream_seconds / two_thread_seconds << " x one thread; first coded frame on a fresh decoder "
              << first_frame_seconds << " s (" << 100 * first_frame_seconds / stream_seconds
              << " % of the one-thread time)" << std::endl;
    if(thread_speedup) {
      // The encoder on 1 and on 2 threads (the same stream: it does not depend on the count),
      // each stage's time and the ratio, best of 2 runs each.
      std::map<std::string, double> seconds[2];
      double total[2] = {1e300, 1e300};
      for(int run = 0; run < 2; ++run)
        for(unsigned t = 1; t <= 2; ++t) {
          std::ostringstream again;
          CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
            sm, MSC::parameters::target_bpvf(rates[r]).vertex_cluster_map(CGAL::make_property_map(clusters_of))
                  .trajectory_basis(basis).number_of_threads(t));
          const MSC::Mesh_sequence_encoding_statistics st = encoder.encode(seq, again);
          if(again.str() != bytes) std::cout << "  WARNING: the stream on " << t << " threads differs" << std::endl;
          total[t - 1] = std::min(total[t - 1], st.total_seconds);
          for(const auto& p : st.seconds) {
            auto it = seconds[t - 1].find(p.first);
            if(it == seconds[t - 1].end() || p.second < it->second) seconds[t - 1][p.first] = p.second;
          }
        }
      std::cout << "  encode on 1 -> 2 threads (segmentation given): " << total[0] << " -> " << total[1] << " s, "
                << total[0] / total[1] << " x;";
      for(const auto& p : seconds[0])
        if(seconds[1].count(p.first) && p.second > 0.01)
          std::cout << " " << p.first << " " << p.second / seconds[1][p.first] << " x";
      std::cout << std::endl;
    }
    if(per_frame) {
      std::cout << "  rmse per frame:";
      for(double x : rmse) std::cout << " " << x;
      std::cout << std::endl;
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  const char* env = std::getenv("MESH_SEQUENCE_DATA_DIR");
  std::string data = env ? env : MSC_DATA_DIR;
  std::vector<std::string> names = {"cow", "dance", "chicken_crossing", "horse_gallop", "samba"};
  std::vector<double> rates = {4, 6, 8};
  unsigned clusters = 30;
  bool per_frame = false, with_sample = false, paper_scheme_too = false, paper_scheme_only = false, thread_speedup = false;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--data" && i + 1 < argc) data = argv[++i];
    else if(a == "--sequences" && i + 1 < argc) names = split(argv[++i]);
    else if(a == "--rates" && i + 1 < argc) { rates.clear(); for(const auto& r : split(argv[++i])) rates.push_back(std::stod(r)); }
    else if(a == "--clusters" && i + 1 < argc) clusters = unsigned(std::stoul(argv[++i]));
    else if(a == "--rmse") per_frame = true;
    else if(a == "--sample") with_sample = true;
    else if(a == "--paper-scheme") paper_scheme_too = true;
    else if(a == "--paper-scheme-only") paper_scheme_only = true;
    else if(a == "--thread-speedup") thread_speedup = true;
    else { std::cerr << "unknown argument " << a << std::endl; return 2; }
  }
  try {
    if(with_sample) {
      const MSC::Mesh_sequence seq = MSC::examples::make_sample_sequence(4, 120);
      Surface_mesh sm;
      std::vector<Surface_mesh::Vertex_index> vs;
      for(std::size_t v = 0; v < seq.number_of_vertices(); ++v) vs.push_back(sm.add_vertex(seq.point<K::Point_3>(0, v)));
      for(const auto& t : seq.triangles()) sm.add_face(vs[t[0]], vs[t[1]], vs[t[2]]);
      run("sample", sm, seq, rates, clusters, per_frame, paper_scheme_too, paper_scheme_only, thread_speedup);
    }
    if(!std::filesystem::is_directory(data)) {
      std::cout << "shared data not found at " << data << " (set MESH_SEQUENCE_DATA_DIR); skipped" << std::endl;
      return 0;
    }
    for(const std::string& name : names) {
      Sequence_files files{name, data + "/" + name + "/" + name + "_frame0000.obj", {}};
      if(name == "dance") files.pc2 = {data + "/dance/dance_part1.pc2", data + "/dance/dance_part2.pc2"};
      else files.pc2 = {data + "/" + name + "/" + name + ".pc2"};
      if(!std::filesystem::exists(files.obj)) { std::cout << name << ": not found, skipped" << std::endl; continue; }
      Surface_mesh sm;
      MSC::IO::read_reference_mesh(files.obj, sm);
      const MSC::Mesh_sequence seq = MSC::IO::read_mesh_sequence(files.obj, files.pc2);
      run(name, sm, seq, rates, clusters, per_frame, paper_scheme_too, paper_scheme_only, thread_speedup);
    }
  } catch(const std::exception& e) {
    std::cerr << "benchmark_codec: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
