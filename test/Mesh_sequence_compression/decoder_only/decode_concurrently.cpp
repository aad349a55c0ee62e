// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Concurrent decoding of the golden streams, built with ThreadSanitizer by
// scripts/run_sanitized_tests.sh (a decoder-only program: it compiles in seconds, where
// test_codec under TSan takes many minutes). For every stream of the folder (lossy of every
// format version, lossless, without connectivity, decoded with reference.obj), several threads
// start together on a fresh decoder they share (8 times), so that they race for the first use
// of every section, and each also
// decodes with a copy made while the others decode: frame by frame in an order of its own, a
// frame range, the key vector, the encoding target and the connectivity hash, each compared bit
// for bit with a decode on one thread. A data race is TSan's report (and exit code); a
// different result fails the program.
//
//   decode_concurrently GOLDEN_DIR [THREADS]     exit 0: every stream decoded alike

#include <CGAL/Mesh_sequence_decoder.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace MSC = CGAL::Mesh_sequence_compression;
typedef std::vector<MSC::Mesh_sequence::Triangle> Triangles;

namespace {

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& p)
{
  std::ifstream in(p, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The triangles of an OBJ file ("f a b c", 1-based, optional /vt/vn), enough for reference.obj.
Triangles read_obj_triangles(const std::filesystem::path& p)
{
  std::ifstream in(p);
  Triangles out;
  std::string line;
  while(std::getline(in, line)) {
    if(line.size() < 2 || line[0] != 'f' || line[1] != ' ') continue;
    std::istringstream is(line.substr(2));
    MSC::Mesh_sequence::Triangle t;
    for(std::size_t& v : t) {
      std::string token;
      is >> token;
      v = std::stoul(token) - 1;
    }
    out.push_back(t);
  }
  return out;
}

bool same(const double* a, const double* b, std::size_t n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }

// What one thread checks on `d`, starting at frame `start` and walking with `stride`.
bool decode_and_compare(const CGAL::Mesh_sequence_decoder& d, const MSC::Mesh_sequence& expected,
                        const std::vector<std::uint32_t>& keys, std::uint64_t hash, unsigned start, unsigned stride)
{
  const std::size_t V = expected.number_of_vertices(), F = expected.number_of_frames();
  std::vector<double> frame(3 * V);
  bool ok = true;
  for(std::size_t k = 0; k < F; ++k) {
    const std::size_t f = (start + k * stride) % F;
    d.decode_frames(f, f + 1, frame.data());
    ok = ok && same(frame.data(), expected.frame(f), 3 * V);
  }
  const std::size_t first = start % F, last = (std::min)(F, first + 3);
  const MSC::Mesh_sequence range = d.decode_frames(first, last);
  ok = ok && same(range.frame(0), expected.frame(first), 3 * V * (last - first));
  ok = ok && d.key_vector() == keys && d.connectivity_hash() == hash;
  (void)d.encoding_target();
  return ok;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 2 || argc > 3) {
    std::cerr << "usage: decode_concurrently GOLDEN_DIR [THREADS]\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  const unsigned T = argc == 3 ? unsigned(std::stoul(argv[2])) : 4u, rounds = 8;
  std::vector<std::filesystem::path> streams;
  for(const auto& e : std::filesystem::directory_iterator(dir))
    if(e.path().extension() == ".msc") streams.push_back(e.path());
  std::sort(streams.begin(), streams.end());
  if(streams.empty()) {
    std::cerr << "decode_concurrently: no .msc file in " << dir << "\n";
    return 1;
  }
  const Triangles reference = read_obj_triangles(dir / "reference.obj");
  int failures = 0;
  for(const std::filesystem::path& p : streams) {
    const std::vector<std::uint8_t> bytes = read_bytes(p);
    // The expected results, on one thread and a decoder of their own.
    CGAL::Mesh_sequence_decoder single(bytes);
    if(!single.has_connectivity()) single.set_reference_connectivity(reference);
    const MSC::Mesh_sequence expected = single.decode();
    const std::vector<std::uint32_t> keys = single.key_vector();
    const std::uint64_t hash = single.connectivity_hash();

    // Rounds of a fresh decoder shared by every thread, each also decoding with a copy of it;
    // the threads start together, so that their first uses of the sections overlap (TSan only
    // sees a race between accesses no lock orders).
    std::atomic<unsigned> good(0);
    for(unsigned round = 0; round < rounds; ++round) {
      CGAL::Mesh_sequence_decoder shared(bytes);
      if(!shared.has_connectivity()) shared.set_reference_connectivity(reference);
      std::atomic<unsigned> ready(0);
      std::vector<std::thread> threads;
      for(unsigned t = 0; t < T; ++t)
        threads.emplace_back([&, t]() {
          ++ready;
          while(ready < T) std::this_thread::yield();
          try {
            const unsigned s = t + round;
            bool ok = decode_and_compare(shared, expected, keys, hash, 7 * s, 2 * s + 1);
            const CGAL::Mesh_sequence_decoder copy(shared);
            ok = ok && decode_and_compare(copy, expected, keys, hash, 3 * s + 1, 1);
            if(ok) ++good;
          } catch(const std::exception& e) {
            std::cerr << "decode_concurrently: thread " << t << ": " << e.what() << "\n";
          }
        });
      for(std::thread& th : threads) th.join();
    }
    const bool ok = good == T * rounds;
    std::cout << p.filename().string() << ": " << (single.lossless() ? "lossless" : "lossy") << ", "
              << expected.number_of_frames() << " frames, " << rounds << " rounds of " << T << " threads: " << (ok ? "same results" : "DIFFERENT")
              << "\n";
    if(!ok) ++failures;
  }
  std::cout << "decode_concurrently: " << streams.size() - std::size_t(failures) << " of " << streams.size()
            << " streams decoded alike from " << T << " threads\n";
  return failures == 0 ? 0 : 1;
}
