// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer harness of CGAL::Mesh_sequence_decoder. Each input is decoded as given (header,
// reference mesh into a Surface_mesh, key vector, a frame range, every frame), and, when it
// looks like a container, a second time with its header, section and chunk CRCs recomputed: most
// random mutations would otherwise stop at a CRC check and never reach the section decoders.
//
// Accepted outcomes: a successful decode, or any Mesh_sequence_compression::Mesh_sequence_error.
// Findings: any other exception (it escapes and aborts), a sanitizer report, a decoded
// sequence inconsistent with the header, a frame range that differs from the same frames of
// the full decode, a hang (-timeout) or a huge allocation (-malloc_limit_mb / -rss_limit_mb).
//
//   fuzz_decoder -rss_limit_mb=2048 -malloc_limit_mb=512 -timeout=10 CORPUS_DIR SEED_DIR

#include <CGAL/Mesh_sequence_decoder.h>
#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>

#include "../stream_crc_fixup.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

namespace MSC = CGAL::Mesh_sequence_compression;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Surface_mesh<Epick::Point_3> Surface_mesh;

[[noreturn]] void finding(const char* what)
{
  std::fprintf(stderr, "fuzz_decoder: FINDING: %s\n", what);
  std::abort();
}

bool same_bits(const double* a, const double* b, std::size_t n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }

void decode_all(const std::vector<std::uint8_t>& bytes)
{
  try {
    const CGAL::Mesh_sequence_decoder decoder(bytes);
    const std::size_t V = decoder.number_of_vertices(), F = decoder.number_of_frames();
    if(V == 0 || F < 2) finding("the header was accepted with V = 0 or F < 2");
    (void)decoder.bpvf();
    (void)decoder.sections();
    (void)decoder.encoding_target(); // the small sections' payloads
    (void)decoder.frame_timing();

    Surface_mesh sm;
    decoder.decode_reference_mesh(sm);
    if(num_vertices(sm) != V) finding("the reference mesh does not have V vertices");
    if(num_faces(sm) != decoder.number_of_triangles()) finding("the reference mesh does not have T faces");

    const std::vector<std::uint32_t>& keys = decoder.key_vector();
    if(keys.size() != V) finding("the key vector does not have V entries");
    for(std::uint32_t k : keys)
      if(k >= decoder.number_of_clusters()) finding("a key vector entry is not below K");

    // The last frames alone (random access), before anything else decoded the residuals.
    const std::size_t first = F > 2 ? F - 2 : 1;
    const MSC::Mesh_sequence tail = decoder.decode_frames(first, F);
    const MSC::Mesh_sequence all = decoder.decode();
    if(all.number_of_vertices() != V || all.number_of_frames() != F || tail.number_of_frames() != F - first)
      finding("a decoded sequence does not have the header's counts");
    if(all.number_of_triangles() != decoder.number_of_triangles()) finding("the decoded sequence does not have T triangles");
    if(!same_bits(tail.frame(0), all.frame(first), 3 * V * (F - first)))
      finding("decode_frames(first, F) differs from the same frames of decode()");
  } catch(const MSC::Mesh_sequence_error&) {
    // the documented outcome of a corrupted stream
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::vector<std::uint8_t> bytes(data, data + size);
  decode_all(bytes);
  if(msc_test::fix_stream_crcs(bytes)) decode_all(bytes);
  return 0;
}
