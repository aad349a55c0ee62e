// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer harness of CGAL::Mesh_sequence_decoder, driving its whole public surface. Each input
// is decoded as given and, when it looks like a container, a second time with its header,
// section and chunk CRCs recomputed: most random mutations would otherwise stop at a CRC
// check and never reach the section decoders. Each decode:
//  - reads the header twice (from the bytes and from a stream) and every info accessor;
//  - the encoding target and the connectivity hash;
//  - a stream without connectivity: refuses to decode first, and wrong triangles (one too
//    few, one repeating a vertex), then is given the connectivity of the seeds' mesh of its
//    vertex and triangle counts (the shipped sample at level 1 or 2, one component or two),
//    checked against the hash; a stream with connectivity refuses one;
//  - the reference mesh into a Surface_mesh, the key vector;
//  - a frame range chosen by the input (random access, on a copy of the decoder, before
//    anything else decoded the residuals), every frame (decode()), every frame again one call
//    at a time (the kept chunk), on an assigned decoder; an invalid range.
//
// Accepted outcomes: a successful decode, or any Mesh_sequence_compression::Mesh_sequence_error.
// Findings: any other exception (it escapes and aborts), a sanitizer report, a decoded
// sequence inconsistent with the header, a frame range or a frame-by-frame decode that fails
// or differs where the full decode succeeds, a lossless stream decoding to a value that is not a
// float32, a hang (-timeout) or a huge allocation (-malloc_limit_mb / -rss_limit_mb).
//
//   fuzz_decoder -rss_limit_mb=2048 -malloc_limit_mb=512 -timeout=10 CORPUS_DIR SEED_DIR

#include <CGAL/Mesh_sequence_decoder.h>
#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>

#include "../stream_crc_fixup.h"
#include "sample_sequence.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace MSC = CGAL::Mesh_sequence_compression;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Surface_mesh<Epick::Point_3> Surface_mesh;
typedef std::vector<MSC::Mesh_sequence::Triangle> Triangles;

[[noreturn]] void finding(const char* what)
{
  std::fprintf(stderr, "fuzz_decoder: FINDING: %s\n", what);
  std::abort();
}

bool same_bits(const double* a, const double* b, std::size_t n) { return std::memcmp(a, b, n * sizeof(double)) == 0; }

// The connectivities of the seed corpus' meshes (make_seed_corpus.cpp): the sample at levels 1
// and 2, and two copies of level 1; a stream without connectivity is decoded with the one of
// its counts.
const std::vector<std::pair<std::size_t, Triangles> >& seed_connectivities()
{
  static const std::vector<std::pair<std::size_t, Triangles> > all = [] {
    std::vector<std::pair<std::size_t, Triangles> > out;
    for(unsigned level : {1u, 2u}) {
      const MSC::Mesh_sequence s = MSC::examples::make_sample_sequence(level, 2);
      out.emplace_back(s.number_of_vertices(), s.triangles());
    }
    Triangles two = out[0].second;
    for(MSC::Mesh_sequence::Triangle t : out[0].second) {
      for(std::size_t& v : t) v += out[0].first;
      two.push_back(t);
    }
    out.emplace_back(2 * out[0].first, two);
    return out;
  }();
  return all;
}

// Runs `f`; a Mesh_sequence_error is an accepted outcome (returns false), anything else escapes.
template <typename F>
bool accepted(F f)
{
  try {
    f();
    return true;
  } catch(const MSC::Mesh_sequence_error&) {
    return false;
  }
}

// `f` must throw Invalid_input_error.
template <typename F>
void expect_invalid_input(F f, const char* what)
{
  try {
    f();
  } catch(const MSC::Invalid_input_error&) {
    return;
  } catch(const MSC::Mesh_sequence_error&) {
    // a corrupted section may be found first
    return;
  }
  finding(what);
}

void check_info(const CGAL::Mesh_sequence_decoder& d, std::size_t size)
{
  const std::size_t V = d.number_of_vertices(), F = d.number_of_frames();
  if(V == 0 || F < 2) finding("the header was accepted with V = 0 or F < 2");
  if(d.size_in_bytes() != size) finding("size_in_bytes() is not the stream's size");
  if(d.lossless() != (d.residual_coder_name() == "lossless-float32")) finding("lossless() and residual_coder_name() disagree");
  (void)d.format_version();
  (void)d.residual_coder();
  (void)d.reference_quantization_bits();
  (void)d.side_information_quantization_bits();
  (void)d.has_trajectory_basis();
  (void)d.has_principal_axes();
  (void)d.target_bpvf();
  if(!(d.bpvf() > 0)) finding("bpvf() is not positive");
  std::size_t total = 0;
  for(const CGAL::Mesh_sequence_decoder::Section& s : d.sections()) total += s.bytes;
  if(total > size) finding("the sections are longer than the stream");
  if(d.knows_connectivity() != d.has_connectivity()) finding("knows_connectivity() before set_reference_connectivity()");
}

void decode_all(const std::vector<std::uint8_t>& bytes)
{
  std::unique_ptr<CGAL::Mesh_sequence_decoder> decoder;
  if(!accepted([&] { decoder.reset(new CGAL::Mesh_sequence_decoder(bytes)); })) return;
  {
    // The stream constructor reads the same header.
    std::istringstream is(std::string(bytes.begin(), bytes.end()));
    const CGAL::Mesh_sequence_decoder from_stream(is);
    if(from_stream.number_of_vertices() != decoder->number_of_vertices() || from_stream.sections().size() != decoder->sections().size())
      finding("the stream constructor reads another header");
  }
  CGAL::Mesh_sequence_decoder& d = *decoder;
  check_info(d, bytes.size());
  const std::size_t V = d.number_of_vertices(), F = d.number_of_frames();

  accepted([&] {
    const MSC::Encoding_target t = d.encoding_target();
    if(t.kind == MSC::Encoding_target_kind::rate) {
      if(t.target != d.target_bpvf()) finding("a rate target that is not target_bpvf()");
    } else if(!(t.target > 0) || !std::isfinite(t.achieved)) {
      finding("a quality target that is not a positive number");
    }
  });
  accepted([&] {
    const MSC::Frame_timing t = d.frame_timing();
    if(t.has_frame_times() && t.frame_times().size() != d.number_of_frames()) finding("frame times of another count");
  });
  if(!accepted([&] { (void)d.connectivity_hash(); })) return;
  if(d.has_connectivity()) {
    expect_invalid_input([&] { d.set_reference_connectivity(Triangles()); },
                         "set_reference_connectivity() accepted for a stream with its connectivity");
  } else {
    expect_invalid_input([&] { (void)d.decode_frames(0, 1); }, "a stream without connectivity decoded without it");
    const Triangles* known = nullptr;
    for(const auto& c : seed_connectivities())
      if(c.first == V && c.second.size() == d.number_of_triangles()) known = &c.second;
    if(known == nullptr) return;
    // The receiver's mistakes first: a triangle too few, a triangle repeating a vertex.
    expect_invalid_input([&] { d.set_reference_connectivity(Triangles(known->begin() + 1, known->end())); },
                         "set_reference_connectivity() accepted a triangle too few");
    Triangles bad = *known;
    bad[0][1] = bad[0][0];
    expect_invalid_input([&] { d.set_reference_connectivity(bad); },
                         "set_reference_connectivity() accepted a triangle repeating a vertex");
    if(d.knows_connectivity()) finding("a refused connectivity is known");
    if(!accepted([&] { d.set_reference_connectivity(*known); })) return;
    if(!d.knows_connectivity()) finding("the connectivity given is not known");
  }

  accepted([&] {
    Surface_mesh sm;
    d.decode_reference_mesh(sm);
    if(num_vertices(sm) != V) finding("the reference mesh does not have V vertices");
    if(num_faces(sm) != d.number_of_triangles()) finding("the reference mesh does not have T faces");
  });
  accepted([&] {
    const std::vector<std::uint32_t>& keys = d.key_vector();
    if(keys.size() != V) finding("the key vector does not have V entries");
    for(std::uint32_t k : keys)
      if(k >= d.number_of_clusters()) finding("a key vector entry is not below K");
  });

  // A range chosen by the input's last bytes, on a copy (it decodes its sections again), before
  // anything else decoded the residuals.
  std::size_t h = bytes.size();
  for(std::size_t i = bytes.size() > 8 ? bytes.size() - 8 : 0; i < bytes.size(); ++i) h = h * 131 + bytes[i];
  const std::size_t first = h % F, last = first + 1 + (h / F) % (F - first);
  MSC::Mesh_sequence range, all;
  const CGAL::Mesh_sequence_decoder copy(d);
  const bool range_ok = accepted([&] { range = copy.decode_frames(first, last); });
  if(!accepted([&] { all = d.decode(); })) {
    if(range_ok && first == 0 && last == F) finding("decode_frames(0, F) decoded, decode() did not");
    return;
  }
  if(all.number_of_vertices() != V || all.number_of_frames() != F) finding("a decoded sequence does not have the header's counts");
  if(all.number_of_triangles() != d.number_of_triangles()) finding("the decoded sequence does not have T triangles");
  if(!range_ok) finding("decode() decoded, decode_frames(first, last) did not");
  if((range.number_of_frames() != last - first || !same_bits(range.frame(0), all.frame(first), 3 * V * (last - first))))
    finding("decode_frames(first, last) differs from the same frames of decode()");
  if(d.lossless())
    for(double x : all.coordinates())
      if(std::isfinite(x) && (std::abs(x) > double(FLT_MAX) || double(float(x)) != x))
        finding("a lossless stream decoded to a value that is not a float32");

  // Frame after frame, one call each (the kept chunk), on a decoder assigned from this one.
  CGAL::Mesh_sequence_decoder assigned(bytes);
  assigned = d;
  std::vector<double> frame(3 * V);
  if(!accepted([&] {
       for(std::size_t f = 0; f < F; ++f) {
         assigned.decode_frames(f, f + 1, frame.data());
         if(!same_bits(frame.data(), all.frame(f), 3 * V)) finding("frame-by-frame decoding differs from decode()");
       }
     }))
    finding("decode() decoded, frame-by-frame decoding did not");
  expect_invalid_input([&] { (void)d.decode_frames(F, F); }, "an empty frame range was accepted");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::vector<std::uint8_t> bytes(data, data + size);
  decode_all(bytes);
  if(msc_test::fix_stream_crcs(bytes)) decode_all(bytes);
  return 0;
}
