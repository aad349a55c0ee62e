// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes the seed corpus of the decoder fuzzer: a few small valid streams of the shipped
// sample (levels 1-2, 2-8 frames) at several rates, cluster counts and quantization bits, so
// that every section kind and both sides of its branches (one cluster or many, weights or
// none, one residual chunk or several) start from valid bytes. Regenerated at build time
// rather than stored in the repository.
//
//   make_seed_corpus DIR     writes DIR/seed_*.msc and prints one line per stream

#include "sample_sequence.h"

#include <CGAL/Mesh_sequence_decoder.h>
#include <CGAL/Mesh_sequence_encoder.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace MSC = CGAL::Mesh_sequence_compression;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Surface_mesh<Epick::Point_3> Surface_mesh;

namespace {

struct Seed
{
  unsigned level;
  std::size_t frames;
  double bpvf;
  unsigned clusters;   // 0: the package's own segmentation with 5 clusters
  unsigned reference_bits;
  unsigned side_bits;
  int timing = 0; // 1: a PC2 timing, 2: MDD frame times (the frame_timing section)
};

Surface_mesh mesh_of(const MSC::Mesh_sequence& seq)
{
  Surface_mesh m;
  std::vector<std::array<double, 3> > points;
  for(std::size_t v = 0; v < seq.number_of_vertices(); ++v) points.push_back(seq.position(0, v));
  std::vector<std::array<std::size_t, 3> > triangles(seq.triangles().begin(), seq.triangles().end());
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, m);
  return m;
}

// K slabs of equal vertex count along x in frame 0: connected-ish patches, cheap and
// deterministic (the seeds need valid streams, not good segmentations).
std::vector<std::size_t> slab_clusters(const MSC::Mesh_sequence& seq, unsigned K)
{
  const std::size_t V = seq.number_of_vertices();
  std::vector<std::size_t> order(V), c(V);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return seq.position(0, a)[0] < seq.position(0, b)[0]; });
  for(std::size_t i = 0; i < V; ++i) c[order[i]] = i * K / V;
  return c;
}

std::string encode(const MSC::Mesh_sequence& seq, const Seed& s, double bpvf)
{
  const Surface_mesh sm = mesh_of(seq);
  std::ostringstream os;
  namespace P = MSC::parameters;
  // Our named parameters chain through their two-argument form.
  std::vector<float> times(seq.number_of_frames());
  for(std::size_t k = 0; k < times.size(); ++k) times[k] = 0.04f * float(k * k);
  const MSC::Frame_timing timing = s.timing == 1 ? MSC::Frame_timing(101.f, 0.5f)
                                   : s.timing == 2 ? MSC::Frame_timing(times) : MSC::Frame_timing();
  auto with_rate = [&](const auto& np) {
    return P::frame_timing(timing, P::target_bpvf(bpvf, P::reference_quantization_bits(
                                                          s.reference_bits, P::side_information_quantization_bits(s.side_bits, np))));
  };
  if(s.clusters == 0) {
    CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(sm, with_rate(P::number_of_clusters(5u)));
    encoder.encode(seq, os);
  } else {
    const std::vector<std::size_t> clusters = slab_clusters(seq, s.clusters);
    CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(sm, with_rate(P::vertex_cluster_map(CGAL::make_property_map(clusters))));
    encoder.encode(seq, os);
  }
  return os.str();
}

} // namespace

int main(int argc, char** argv)
{
  if(argc != 2) {
    std::cerr << "usage: make_seed_corpus DIR\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  const Seed seeds[] = {
    {1, 3, 8.0, 1, 12, 12},  // one cluster: no key vector, no weights
    {1, 2, 16.0, 2, 16, 12}, // the fewest frames a stream can have
    {1, 4, 4.0, 4, 10, 10},
    {1, 8, 2.0, 3, 12, 6},
    {2, 5, 6.0, 8, 12, 12},
    {2, 8, 3.0, 6, 8, 8},
    {2, 6, 12.0, 12, 14, 14},
    {2, 3, 6.0, 0, 12, 12},  // the package's own segmentation
    {1, 4, 8.0, 2, 12, 12, 1}, // a PC2 timing (format version 6)
    {1, 5, 8.0, 2, 12, 12, 2}, // MDD frame times
  };
  std::size_t total = 0;
  int index = 0;
  for(const Seed& s : seeds) {
    const MSC::Mesh_sequence seq = MSC::examples::make_sample_sequence(s.level, s.frames);
    std::string bytes;
    // A rate below what the stream can reach is refused by the encoder (small sequences cost
    // many bits per vertex and frame): double it until it fits.
    double bpvf = s.bpvf;
    for(; bytes.empty() && bpvf < 1024; bpvf *= 2) {
      try {
        bytes = encode(seq, s, bpvf);
      } catch(const MSC::Invalid_input_error&) {
      }
    }
    if(bytes.empty()) {
      std::cerr << "make_seed_corpus: seed " << index << " could not be encoded\n";
      return 1;
    }
    // A seed must be a valid stream, or the fuzzer would start from rejected inputs.
    CGAL::Mesh_sequence_decoder(std::vector<std::uint8_t>(bytes.begin(), bytes.end())).decode();
    char name[96];
    std::snprintf(name, sizeof(name), "seed_%d_L%u_F%zu_K%u.msc", index++, s.level, s.frames, s.clusters);
    std::ofstream out(dir / name, std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    if(!out) {
      std::cerr << "make_seed_corpus: cannot write " << (dir / name) << "\n";
      return 1;
    }
    total += bytes.size();
    std::cout << name << ": " << bytes.size() << " bytes (target " << bpvf / 2 << " bpvf)\n";
  }
  std::cout << "seed corpus: " << index << " streams, " << total << " bytes in " << dir << "\n";
  return 0;
}
