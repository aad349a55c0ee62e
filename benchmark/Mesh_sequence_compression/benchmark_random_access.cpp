// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// benchmark_random_access [DIR] [--runs N]
//
// Random access of Mesh_sequence_decoder on Dance (under DIR, default $MESH_SEQUENCE_DATA_DIR
// or MSC_DATA_DIR; skipped when absent), coded at 6 bpvf and losslessly: the time of a full
// decode over F (the average per-frame decode time) against the time of decoding the middle
// frame alone, median of N runs (default 20). "Open" is what any frame needs and a player does
// once (header, reference mesh, key vector, weights, chunk indices); "seek" decodes one frame
// after opening, reading only that frame's transform and residual chunks; "cold" is open +
// seek with a fresh decoder. Target: seek ratio <= ~2.

#include <CGAL/Mesh_sequence_decoder.h>
#include <CGAL/Mesh_sequence_encoder.h>
#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace MSC = CGAL::Mesh_sequence_compression;
typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

void measure(const char* label, const std::vector<std::uint8_t>& bytes, std::size_t runs)
{
  std::vector<double> open, full, seek, cold, warm;
  std::size_t F = 0, V = 0;
  for(std::size_t r = 0; r < runs; ++r) {
    {
      // opening: header, reference mesh, key vector, weights and the chunk indices (what
      // every frame needs), then all frames one after the other into one buffer
      const auto t0 = std::chrono::steady_clock::now();
      const CGAL::Mesh_sequence_decoder d(bytes);
      F = d.number_of_frames();
      V = d.number_of_vertices();
      d.key_vector();
      open.push_back(seconds_since(t0));
      std::vector<double> buffer(3 * V);
      const auto t1 = std::chrono::steady_clock::now();
      for(std::size_t f = 0; f < F; ++f) d.decode_frames(f, f + 1, buffer.data());
      full.push_back(seconds_since(t1) / double(F));
    }
    {
      const CGAL::Mesh_sequence_decoder d(bytes);
      d.key_vector();
      std::vector<double> buffer(3 * V);
      const auto t = std::chrono::steady_clock::now();
      d.decode_frames(F / 2, F / 2 + 1, buffer.data()); // its transform and residual chunks only
      seek.push_back(seconds_since(t));
      d.decode_frames(1, 2, buffer.data()); // another chunk
      const auto t2 = std::chrono::steady_clock::now();
      d.decode_frames(F / 2 + 1, F / 2 + 2, buffer.data());
      warm.push_back(seconds_since(t2));
    }
    {
      std::vector<double> buffer;
      const auto t = std::chrono::steady_clock::now();
      const CGAL::Mesh_sequence_decoder d(bytes);
      buffer.resize(3 * d.number_of_vertices());
      d.decode_frames(F / 2, F / 2 + 1, buffer.data());
      cold.push_back(seconds_since(t));
    }
  }
  const double avg = median(full), o = median(open), sk = median(seek), c = median(cold), w = median(warm);
  std::cout << label << ": " << bytes.size() << " bytes, V = " << V << ", F = " << F << " (medians of " << runs << " runs)\n"
            << "  open (header, reference mesh, key vector, weights, indices): " << 1e3 * o << " ms\n"
            << "  full decode after open, per frame:                           " << 1e3 * avg << " ms\n"
            << "  seek: frame F/2 alone after open:                            " << 1e3 * sk << " ms  ratio "
            << sk / avg << "\n"
            << "  frame F/2+1 after frame 1 (another chunk loaded before):     " << 1e3 * w << " ms  ratio " << w / avg
            << "\n"
            << "  cold: fresh decoder + frame F/2 (open included):             " << 1e3 * c << " ms  ratio " << c / avg
            << " (= (open + seek) / per-frame)" << std::endl;
}

} // namespace

int main(int argc, char** argv)
{
  const char* env = std::getenv("MESH_SEQUENCE_DATA_DIR");
  std::string data = env ? env : MSC_DATA_DIR;
  std::size_t runs = 20;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--runs" && i + 1 < argc) runs = std::size_t(std::max(1, std::atoi(argv[++i])));
    else data = a;
  }
  const std::filesystem::path dir = std::filesystem::path(data) / "dance";
  const std::string obj = (dir / "dance_frame0000.obj").string();
  if(!std::filesystem::exists(obj)) {
    std::cout << "Dance not found at " << dir.string() << " (set MESH_SEQUENCE_DATA_DIR); skipped" << std::endl;
    return 0;
  }
  const MSC::Mesh_sequence seq =
    MSC::IO::read_mesh_sequence(obj, {(dir / "dance_part1.pc2").string(), (dir / "dance_part2.pc2").string()});
  Mesh sm;
  MSC::IO::read_reference_mesh(obj, sm);
  std::cout << "Dance: " << seq.number_of_vertices() << " vertices, " << seq.number_of_frames() << " frames" << std::endl;

  std::vector<std::size_t> clusters; // the default segmentation, computed once
  for(bool lossless : {false, true}) {
    std::ostringstream os;
    MSC::Mesh_sequence_encoding_statistics s;
    if(clusters.empty()) {
      CGAL::Mesh_sequence_encoder<Mesh> encoder(sm, MSC::parameters::target_bpvf(6.0).lossless(lossless));
      s = encoder.encode(seq, os);
    } else {
      CGAL::Mesh_sequence_encoder<Mesh> encoder(
        sm, MSC::parameters::target_bpvf(6.0).lossless(lossless).vertex_cluster_map(CGAL::make_property_map(clusters)));
      s = encoder.encode(seq, os);
    }
    const std::string str = os.str();
    const std::vector<std::uint8_t> bytes(str.begin(), str.end());
    if(clusters.empty()) {
      const CGAL::Mesh_sequence_decoder d(bytes);
      clusters.assign(d.key_vector().begin(), d.key_vector().end());
    }
    std::cout << (lossless ? "lossless" : "6 bpvf") << ": " << s.bpvf << " bpvf" << std::endl;
    measure(lossless ? "lossless" : "6 bpvf", bytes, runs);
  }
  return 0;
}
