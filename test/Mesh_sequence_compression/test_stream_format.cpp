// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the stream format: the bytes it is made of (byte I/O, varints, CRC32), the
// container (magic, version, header, section table, CRCs) and the chunk index of the
// chunked sections; every damage a reader can see must raise Corrupted_stream_error.

#include "test_support.h"

#include <CGAL/Mesh_sequence_compression/internal/reference_frame/reference_frame_coding.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/chunk_index.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/stream_header.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/trajectory_basis.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/principal_axes.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/quality_target.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/frame_timing.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace MSC = CGAL::Mesh_sequence_compression;
namespace MI = CGAL::Mesh_sequence_compression::internal;

// ------------------------------------------------------------------------ byte I/O

MSC_TEST_CASE("byte_io/known_values")
{
  const char* s = "123456789";
  MSC_CHECK(MI::crc32(reinterpret_cast<const std::uint8_t*>(s), 9) == 0xCBF43926u);
  MSC_CHECK(MI::crc32(nullptr, 0) == 0u);

  std::vector<std::uint8_t> buf;
  MI::Byte_writer w(buf);
  w.write_varint(0);
  w.write_varint(127);
  w.write_varint(128);
  w.write_varint(300);
  w.write_varint(624485);
  w.write_varint(std::numeric_limits<std::uint64_t>::max());
  const std::vector<std::uint8_t> expected = {0x00, 0x7F, 0x80, 0x01, 0xAC, 0x02, 0xE5, 0x8E, 0x26,
    0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x01};
  MSC_CHECK(buf == expected);
  w.write_u32(0x04030201u);
  w.write_u16(0xBEEF);
  w.write_f64(-1.5e-300);
  w.write_signed_varint(-3);
  w.write_signed_varint(std::numeric_limits<std::int64_t>::min());
  MSC_CHECK(buf[19] == 1 && buf[20] == 2 && buf[21] == 3 && buf[22] == 4);

  MI::Byte_reader r(buf.data(), buf.size(), "test");
  MSC_CHECK(r.read_varint() == 0);
  MSC_CHECK(r.read_varint() == 127);
  MSC_CHECK(r.read_varint() == 128);
  MSC_CHECK(r.read_varint() == 300);
  MSC_CHECK(r.read_count(1000000, "n") == 624485);
  MSC_CHECK(r.read_varint() == std::numeric_limits<std::uint64_t>::max());
  MSC_CHECK(r.read_u32() == 0x04030201u);
  MSC_CHECK(r.read_u16() == 0xBEEF);
  MSC_CHECK(r.read_f64() == -1.5e-300);
  MSC_CHECK(r.read_signed_varint() == -3);
  MSC_CHECK(r.read_signed_varint() == std::numeric_limits<std::int64_t>::min());
  MSC_CHECK(r.at_end());
  MSC_CHECK_THROWS(r.read_u8(), MSC::Corrupted_stream_error, "test: truncated");
}

MSC_TEST_CASE("byte_io/bad_input")
{
  const std::vector<std::uint8_t> longv(11, 0x80);
  MI::Byte_reader r1(longv.data(), longv.size(), "hdr");
  MSC_CHECK_THROWS(r1.read_varint(), MSC::Corrupted_stream_error, "varint");
  const std::vector<std::uint8_t> over = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x02};
  MI::Byte_reader r2(over.data(), over.size(), "hdr");
  MSC_CHECK_THROWS(r2.read_varint(), MSC::Corrupted_stream_error, "overflows");
  const std::vector<std::uint8_t> trunc = {0x80, 0x80};
  MI::Byte_reader r3(trunc.data(), trunc.size(), "hdr");
  MSC_CHECK_THROWS(r3.read_varint(), MSC::Corrupted_stream_error, "truncated");
  const std::vector<std::uint8_t> big = {0xE8, 0x07}; // 1000
  MI::Byte_reader r4(big.data(), big.size(), "hdr");
  MSC_CHECK_THROWS(r4.read_count(999, "vertex count"), MSC::Corrupted_stream_error, "vertex count");
  MI::Byte_reader r5(big.data(), big.size(), "hdr");
  MSC_CHECK_THROWS(r5.read_bytes(3), MSC::Corrupted_stream_error, "truncated");
  MSC_CHECK_THROWS(r5.read_u32(), MSC::Corrupted_stream_error, "truncated");
  MSC_CHECK(r5.read_u16() == 0x07E8);
}

// ------------------------------------------------------------------------ chunk index

namespace {

std::vector<std::uint8_t> bytes_of(std::size_t n, std::uint8_t seed)
{
  std::vector<std::uint8_t> b(n);
  for(std::size_t i = 0; i < n; ++i) b[i] = std::uint8_t(seed + 37 * i + (i >> 3));
  return b;
}

// A chunked section: one own field (varint 42), then the index and three chunks.
MI::Section_payload three_chunks()
{
  std::vector<std::uint8_t> own;
  MI::Byte_writer w(own);
  w.write_varint(42);
  return MI::chunked_section(own, {bytes_of(10, 1), bytes_of(0, 2), bytes_of(300, 3)});
}

MI::Chunk_index read_index(const std::vector<std::uint8_t>& b, std::uint64_t expected, std::size_t checked_prefix)
{
  MI::Byte_reader r(b.data(), b.size(), "test section");
  if(r.read_varint() != 42) throw std::logic_error("own field lost");
  return MI::read_chunk_index(r, expected, checked_prefix, "test");
}

} // namespace

MSC_TEST_CASE("chunk_index/round_trip")
{
  const MI::Section_payload p = three_chunks();
  // own field (1) + count (1) + 3 x {length varint, CRC} (1+4, 1+4, 2+4), then 310 chunk bytes
  MSC_CHECK(p.checked_prefix == 1 + 1 + 5 + 5 + 6);
  MSC_CHECK(p.bytes.size() == p.checked_prefix + 310);
  const MI::Chunk_index ix = read_index(p.bytes, 3, p.checked_prefix);
  MSC_REQUIRE(ix.number_of_chunks() == 3);
  const std::size_t sizes[3] = {10, 0, 300};
  const std::uint8_t seeds[3] = {1, 2, 3};
  std::size_t at = p.checked_prefix;
  for(std::size_t c = 0; c < 3; ++c) {
    const std::vector<std::uint8_t> expected = bytes_of(sizes[c], seeds[c]);
    MSC_CHECK(ix.size[c] == sizes[c]);
    MSC_CHECK(ix.data[c] == p.bytes.data() + at); // points into the payload, no copy
    MSC_CHECK(std::vector<std::uint8_t>(ix.data[c], ix.data[c] + ix.size[c]) == expected);
    MSC_CHECK(ix.crc[c] == MI::crc32(expected));
    ix.check(c); // does not throw
    at += sizes[c];
  }
  // No chunks at all.
  const MI::Section_payload none = MI::chunked_section(std::vector<std::uint8_t>{42}, {});
  MSC_CHECK(none.checked_prefix == 2 && none.bytes.size() == 2);
  MSC_CHECK(read_index(none.bytes, 0, none.checked_prefix).number_of_chunks() == 0);
  // A whole section is checked as a whole.
  const MI::Section_payload whole = MI::whole_section(bytes_of(17, 9));
  MSC_CHECK(whole.checked_prefix == 17 && whole.bytes == bytes_of(17, 9));
}

MSC_TEST_CASE("chunk_index/damage_is_detected")
{
  const MI::Section_payload p = three_chunks();
  { // a flipped byte in a chunk: only that chunk's CRC fails
    std::vector<std::uint8_t> b = p.bytes;
    b[p.checked_prefix + 10 + 5] ^= 0x10; // inside chunk 2
    const MI::Chunk_index ix = read_index(b, 3, p.checked_prefix);
    ix.check(0);
    ix.check(1);
    MSC_CHECK_THROWS(ix.check(2), MSC::Corrupted_stream_error, "section test: chunk 2 CRC mismatch");
  }
  MSC_CHECK_THROWS(read_index(p.bytes, 4, p.checked_prefix), MSC::Corrupted_stream_error,
                   "the number of chunks (3) does not match the frames (4)");
  MSC_CHECK_THROWS(read_index(p.bytes, 2, p.checked_prefix), MSC::Corrupted_stream_error,
                   "number of chunks = 3 at offset 1 exceeds the limit 2");
  MSC_CHECK_THROWS(read_index(p.bytes, 3, p.checked_prefix + 1), MSC::Corrupted_stream_error, "does not end where");
  std::vector<std::uint8_t> longer = p.bytes;
  longer.push_back(0);
  MSC_CHECK_THROWS(read_index(longer, 3, p.checked_prefix), MSC::Corrupted_stream_error, "after the last chunk");
  std::vector<std::uint8_t> shorter = p.bytes;
  shorter.pop_back();
  MSC_CHECK_THROWS(read_index(shorter, 3, p.checked_prefix), MSC::Corrupted_stream_error, "truncated");
  // An index claiming more chunks than its bytes can describe is refused before allocating.
  std::vector<std::uint8_t> huge;
  MI::Byte_writer w(huge);
  w.write_varint(42);
  w.write_varint(1000);
  w.write_u32(0);
  MSC_CHECK_THROWS(read_index(huge, 1000, huge.size()), MSC::Corrupted_stream_error, "truncated chunk index");
}

// ------------------------------------------------------------------------ container

namespace {

// A complete, valid container: V = 10, F = 3, K = 2, the five sections (two chunked).
struct Test_stream
{
  MI::Stream_header header;
  std::vector<MI::Section_payload> payloads;
  std::vector<std::uint8_t> bytes;
};

Test_stream test_stream(bool all_sections = true)
{
  Test_stream s;
  s.header.number_of_vertices = 10;
  s.header.number_of_frames = 3;
  s.header.number_of_triangles = 16;
  s.header.number_of_clusters = 2;
  s.header.reference_bits = 11;
  s.header.side_information_bits = 9;
  s.header.residual_coder = MI::context_rans_residual_coder;
  s.header.flags = 0;
  s.header.target_bpvf = 2.75;
  const std::uint8_t ids[5] = {MI::reference_mesh_section, MI::key_vector_section, MI::transforms_section,
                               MI::weights_section, MI::residuals_section};
  for(std::uint8_t id : ids) {
    if(!all_sections && id == MI::weights_section) continue;
    MI::Section_entry e;
    e.id = id;
    s.header.sections.push_back(e);
    if(id == MI::transforms_section || id == MI::residuals_section)
      s.payloads.push_back(MI::chunked_section(bytes_of(3, id), {bytes_of(20, id), bytes_of(7, id)}));
    else
      s.payloads.push_back(MI::whole_section(bytes_of(5 + id, id)));
  }
  std::vector<const MI::Section_payload*> p;
  for(const auto& x : s.payloads) p.push_back(&x);
  s.bytes = MI::write_stream(s.header, p);
  return s;
}

MI::Stream_header read(const std::vector<std::uint8_t>& b)
{
  return MI::read_stream_header(b.data(), b.size(), b.size());
}

// Rewrites the header CRC of `b` after an edit of the header (so that the check behind it runs).
void fix_header_crc(std::vector<std::uint8_t>& b)
{
  const std::size_t end = MI::header_size_if_known(b.data(), b.size()) - 4;
  const std::uint32_t crc = MI::crc32(b.data(), end);
  for(int i = 0; i < 4; ++i) b[end + i] = std::uint8_t(crc >> (8 * i));
}

} // namespace

MSC_TEST_CASE("container/round_trip")
{
  const Test_stream s = test_stream();
  MSC_CHECK(s.bytes[0] == 'M' && s.bytes[1] == 'S' && s.bytes[2] == 'Q' && s.bytes[3] == 'C');
  MSC_CHECK(s.bytes[4] == MI::stream_format_version && s.bytes[5] == 0);
  MSC_CHECK(MI::header_size_if_known(s.bytes.data(), 9) == 0);
  MSC_CHECK(MI::header_size_if_known(s.bytes.data(), 10) == s.header.header_bytes);
  std::size_t total = s.header.header_bytes;
  for(const auto& p : s.payloads) total += p.bytes.size();
  MSC_CHECK(s.bytes.size() == total);

  // Only the header's bytes are needed to read the header.
  const MI::Stream_header h = MI::read_stream_header(s.bytes.data(), std::size_t(s.header.header_bytes), s.bytes.size());
  MSC_CHECK(h.number_of_vertices == 10 && h.number_of_frames == 3 && h.number_of_triangles == 16);
  MSC_CHECK(h.number_of_clusters == 2 && h.reference_bits == 11 && h.side_information_bits == 9);
  MSC_CHECK(h.residual_coder == MI::context_rans_residual_coder && h.flags == 0 && h.target_bpvf == 2.75);
  MSC_CHECK(h.header_bytes == s.header.header_bytes);
  MSC_REQUIRE(h.sections.size() == 5);
  for(std::size_t i = 0; i < 5; ++i) {
    const MI::Section_entry& a = h.sections[i];
    const MI::Section_entry& b = s.header.sections[i];
    MSC_CHECK(a.id == b.id && a.length == b.length && a.checked == b.checked && a.crc == b.crc);
    MSC_CHECK(a.offset == b.offset);
    MSC_CHECK(a.length == s.payloads[i].bytes.size() && a.checked == s.payloads[i].checked_prefix);
    MSC_CHECK(std::vector<std::uint8_t>(s.bytes.begin() + std::ptrdiff_t(a.offset),
                                        s.bytes.begin() + std::ptrdiff_t(a.offset + a.length)) == s.payloads[i].bytes);
    MI::check_section_crc(a, s.bytes.data() + a.offset); // does not throw
  }
  MSC_CHECK(h.find(MI::weights_section) == &h.sections[3]);
  MSC_CHECK(h.find(9) == nullptr);
  MSC_CHECK(std::string(MI::section_name(MI::residuals_section)) == "residuals");
  MSC_CHECK(std::string(MI::section_name(200)) == "unknown");

  // The lossless flavour.
  Test_stream l = test_stream();
  l.header.residual_coder = MI::lossless_float_residual_coder;
  l.header.flags = MI::lossless_stream_flag;
  std::vector<const MI::Section_payload*> p;
  for(const auto& x : l.payloads) p.push_back(&x);
  const std::vector<std::uint8_t> lb = MI::write_stream(l.header, p);
  const MI::Stream_header lh = read(lb);
  MSC_CHECK(lh.residual_coder == MI::lossless_float_residual_coder && lh.flags == MI::lossless_stream_flag);

  // Without the connectivity (omit_connectivity), lossy and lossless.
  for(std::uint8_t flags : {std::uint8_t(MI::no_connectivity_stream_flag),
                            std::uint8_t(MI::no_connectivity_stream_flag | MI::lossless_stream_flag)}) {
    Test_stream n = test_stream();
    n.header.flags = flags;
    if(flags & MI::lossless_stream_flag) n.header.residual_coder = MI::lossless_float_residual_coder;
    std::vector<const MI::Section_payload*> q;
    for(const auto& x : n.payloads) q.push_back(&x);
    MSC_CHECK(read(MI::write_stream(n.header, q)).flags == flags);
  }
}

MSC_TEST_CASE("connectivity_hash: independent of triangle order and first vertex, not of orientation, indices, counts")
{
  typedef std::vector<std::array<std::size_t, 3> > Triangles;
  const Triangles t = {{{0, 1, 2}}, {{0, 3, 1}}, {{1, 3, 2}}, {{0, 2, 3}}};
  auto hash = [](std::size_t V, const Triangles& x) { return MI::connectivity_hash(V, MI::canonical_triangles(x)); };
  const std::uint64_t h = hash(4, t);
  MSC_CHECK(hash(4, {{{3, 1, 0}}, {{2, 0, 1}}, {{0, 2, 3}}, {{3, 2, 1}}}) == h); // permuted and rotated
  MSC_CHECK(hash(4, {{{0, 2, 1}}, {{0, 3, 1}}, {{1, 3, 2}}, {{0, 2, 3}}}) != h); // one triangle flipped
  MSC_CHECK(hash(4, {{{0, 1, 2}}, {{0, 3, 1}}, {{1, 3, 2}}, {{0, 2, 4}}}) != h); // one index changed
  MSC_CHECK(hash(5, t) != h);                                                   // another vertex count
  MSC_CHECK(hash(4, Triangles(t.begin(), t.begin() + 3)) != h);                 // one triangle fewer
  MSC_CHECK(hash(4, {{{1, 0, 2}}, {{3, 0, 1}}, {{3, 1, 2}}, {{2, 0, 3}}}) != h); // every triangle flipped
  // 64-bit FNV-1a of (V, T, the canonical indices), each as 8 little-endian bytes: a fixed value
  std::uint64_t fnv = 14695981039346656037ull;
  for(int i = 0; i < 16; ++i) fnv = (fnv ^ 0u) * 1099511628211ull;
  MSC_CHECK(MI::connectivity_hash(0, Triangles()) == fnv);
}

MSC_TEST_CASE("container/corrupted_header")
{
  const Test_stream s = test_stream();
  for(std::size_t i = 10; i < s.header.header_bytes - 4; ++i) { // any header body byte
    std::vector<std::uint8_t> b = s.bytes;
    b[i] ^= 0x01;
    MSC_CHECK_THROWS(read(b), MSC::Corrupted_stream_error, "header CRC mismatch");
  }
  std::vector<std::uint8_t> b = s.bytes;
  b[s.header.header_bytes - 1] ^= 0x80; // the CRC itself
  MSC_CHECK_THROWS(read(b), MSC::Corrupted_stream_error, "header CRC mismatch");
}

MSC_TEST_CASE("container/wrong_magic_and_version")
{
  const Test_stream s = test_stream();
  std::vector<std::uint8_t> b = s.bytes;
  b[0] = 'X';
  MSC_CHECK_THROWS(read(b), MSC::Corrupted_stream_error, "bad magic number");
  b = s.bytes;
  b[4] = MI::stream_format_version + 1;
  MSC_CHECK_THROWS(read(b), MSC::Corrupted_stream_error, "unsupported format version 7");
  b[4] = 1;
  MSC_CHECK_THROWS(read(b), MSC::Corrupted_stream_error, "unsupported format version 1");
  b = s.bytes;
  b[8] = 0x10; // header length 2^20 + ...
  MSC_CHECK_THROWS(read(b), MSC::Corrupted_stream_error, "exceeds the limit");
}

MSC_TEST_CASE("container/versions_and_the_residual_basis_section")
{
  // Version 2 (the paper's scheme, and every stream before the residual basis) still reads.
  Test_stream s = test_stream();
  s.header.format_version = 2;
  std::vector<const MI::Section_payload*> p;
  for(const auto& x : s.payloads) p.push_back(&x);
  MSC_CHECK(read(MI::write_stream(s.header, p)).format_version == 2);
  // A residual basis section is read in version 3 only, and never in a lossless stream.
  MI::Section_entry e;
  e.id = MI::residual_basis_section;
  s.header.sections.push_back(e);
  const MI::Section_payload basis = MI::write_basis_section(2, {{0}});
  p.push_back(&basis);
  MSC_CHECK_THROWS(read(MI::write_stream(s.header, p)), MSC::Corrupted_stream_error, "a residual basis in a version 2");
  s.header.format_version = 3;
  const MI::Stream_header h = read(MI::write_stream(s.header, p));
  MSC_CHECK(h.format_version == 3 && h.find(MI::residual_basis_section) != nullptr);
  MSC_CHECK(std::string(MI::section_name(MI::residual_basis_section)) == "residual_basis");
  // Principal axes are read from version 4 on, never in a lossless stream.
  Test_stream t = s;
  MI::Section_entry a;
  a.id = MI::principal_axes_section;
  t.header.sections.push_back(a);
  const MI::Section_payload axes = MI::write_principal_axes_section(MI::Principal_axes(std::array<double, 4>{{0.5, 0.5, -0.5, 0.5}}));
  std::vector<const MI::Section_payload*> pa = p;
  pa.push_back(&axes);
  MSC_CHECK_THROWS(read(MI::write_stream(t.header, pa)), MSC::Corrupted_stream_error, "principal axes in a stream of version 3");
  t.header.format_version = 4;
  MSC_CHECK(read(MI::write_stream(t.header, pa)).find(MI::principal_axes_section) != nullptr);
  MSC_CHECK(std::string(MI::section_name(MI::principal_axes_section)) == "principal_axes");
  // A quality target is read from version 5 on, lossless streams included (a bound met by the
  // lossless coder); it must be covered by its CRC, and reads back as written.
  Test_stream u = s;
  MI::Section_entry qe;
  qe.id = MI::quality_target_section;
  u.header.sections.push_back(qe);
  const MSC::Encoding_target target{MSC::Encoding_target_kind::max_vertex_error, 0.25, 0.125};
  const MI::Section_payload quality = MI::write_quality_target_section(target);
  std::vector<const MI::Section_payload*> pq = p;
  pq.push_back(&quality);
  u.header.format_version = 4;
  MSC_CHECK_THROWS(read(MI::write_stream(u.header, pq)), MSC::Corrupted_stream_error, "quality target in a stream of version 4");
  u.header.format_version = 5;
  MSC_CHECK(read(MI::write_stream(u.header, pq)).find(MI::quality_target_section) != nullptr);
  MSC_CHECK(std::string(MI::section_name(MI::quality_target_section)) == "quality_target");
  const MSC::Encoding_target back = MI::read_quality_target_section(quality.bytes.data(), quality.bytes.size());
  MSC_CHECK(back.kind == target.kind && back.target == 0.25 && back.achieved == 0.125);
  std::vector<std::uint8_t> bad = quality.bytes;
  bad[0] = 0; // a rate is never stored
  MSC_CHECK_THROWS(MI::read_quality_target_section(bad.data(), bad.size()), MSC::Corrupted_stream_error, "unknown kind");
  bad = quality.bytes;
  bad.push_back(0);
  MSC_CHECK_THROWS(MI::read_quality_target_section(bad.data(), bad.size()), MSC::Corrupted_stream_error, "bytes after");
  MSC_CHECK_THROWS(MI::read_quality_target_section(quality.bytes.data(), 9), MSC::Corrupted_stream_error, "quality_target");
  const MI::Section_payload negative =
    MI::write_quality_target_section(MSC::Encoding_target{MSC::Encoding_target_kind::kg_error, 0.5, -1});
  MSC_CHECK_THROWS(MI::read_quality_target_section(negative.bytes.data(), negative.bytes.size()),
                   MSC::Corrupted_stream_error, "not a finite");
  s.header.residual_coder = MI::lossless_float_residual_coder;
  s.header.flags = MI::lossless_stream_flag;
  MSC_CHECK_THROWS(read(MI::write_stream(s.header, p)), MSC::Corrupted_stream_error, "lossless stream");
}

MSC_TEST_CASE("container/frame_timing_section: version 6 on, both forms bit for bit, malformed payloads refused")
{
  // Read from version 6 on (lossless streams included), covered by its CRC.
  Test_stream s = test_stream();
  std::vector<const MI::Section_payload*> p;
  for(const auto& x : s.payloads) p.push_back(&x);
  MI::Section_entry e;
  e.id = MI::frame_timing_section;
  s.header.sections.push_back(e);
  const MI::Section_payload pc2 = MI::write_frame_timing_section(MSC::Frame_timing(-2.5f, 0.2f));
  p.push_back(&pc2);
  s.header.format_version = 5;
  MSC_CHECK_THROWS(read(MI::write_stream(s.header, p)), MSC::Corrupted_stream_error, "frame timing in a stream of version 5");
  s.header.format_version = 6;
  MSC_CHECK(read(MI::write_stream(s.header, p)).find(MI::frame_timing_section) != nullptr);
  MSC_CHECK(std::string(MI::section_name(MI::frame_timing_section)) == "frame_timing");
  s.header.residual_coder = MI::lossless_float_residual_coder;
  s.header.flags = MI::lossless_stream_flag;
  MSC_CHECK(read(MI::write_stream(s.header, p)).find(MI::frame_timing_section) != nullptr);
  // u8 form 1, f32 start, f32 rate: 9 bytes; u8 form 2, varint F, F x f32
  MSC_CHECK(pc2.bytes.size() == 9 && pc2.bytes[0] == 1 && pc2.checked_prefix == 9);
  const MSC::Frame_timing back = MI::read_frame_timing_section(pc2.bytes.data(), pc2.bytes.size(), 3);
  MSC_CHECK(!back.has_frame_times() && back.start_frame() == -2.5f && back.sample_rate() == 0.2f);
  const std::vector<float> times = {-0.f, std::numeric_limits<float>::denorm_min(), 1e30f};
  const MI::Section_payload mdd = MI::write_frame_timing_section(MSC::Frame_timing(times));
  MSC_CHECK(mdd.bytes.size() == 2 + 12 && mdd.bytes[0] == 2 && mdd.bytes[1] == 3);
  const MSC::Frame_timing t = MI::read_frame_timing_section(mdd.bytes.data(), mdd.bytes.size(), 3);
  MSC_CHECK(t.has_frame_times() && t.frame_times().size() == 3 && std::signbit(t.frame_times()[0])
            && t.frame_times()[1] == times[1] && t.frame_times()[2] == times[2]);
  // malformed: the count, the form, non-finite values, truncation, trailing bytes
  MSC_CHECK_THROWS(MI::read_frame_timing_section(mdd.bytes.data(), mdd.bytes.size(), 4), MSC::Corrupted_stream_error,
                   "3 frame times for the stream's 4 frames");
  std::vector<std::uint8_t> bad = mdd.bytes;
  bad[1] = 100; // 100 times announced, 3 present, for a stream of 100 frames
  MSC_CHECK_THROWS(MI::read_frame_timing_section(bad.data(), bad.size(), 100), MSC::Corrupted_stream_error, "do not fit");
  bad = mdd.bytes;
  bad[2 + 4 + 3] = 0x7F; // frame 1: 0x7F800001, a NaN
  bad[2 + 4 + 2] = 0x80;
  MSC_CHECK_THROWS(MI::read_frame_timing_section(bad.data(), bad.size(), 3), MSC::Corrupted_stream_error,
                   "time of frame 1 is not finite");
  bad = pc2.bytes;
  bad[8] = 0x7F; // rate: 0x7F..., with the exponent all ones (infinite or NaN)
  bad[7] = 0x80;
  MSC_CHECK_THROWS(MI::read_frame_timing_section(bad.data(), bad.size(), 3), MSC::Corrupted_stream_error, "not finite");
  bad = pc2.bytes;
  bad[0] = 3;
  MSC_CHECK_THROWS(MI::read_frame_timing_section(bad.data(), bad.size(), 3), MSC::Corrupted_stream_error, "unknown form");
  MSC_CHECK_THROWS(MI::read_frame_timing_section(pc2.bytes.data(), 5, 3), MSC::Corrupted_stream_error, "frame_timing");
  MSC_CHECK_THROWS(MI::read_frame_timing_section(pc2.bytes.data(), 0, 3), MSC::Corrupted_stream_error, "frame_timing");
  bad = pc2.bytes;
  bad.push_back(0);
  MSC_CHECK_THROWS(MI::read_frame_timing_section(bad.data(), bad.size(), 3), MSC::Corrupted_stream_error, "bytes after");
}

MSC_TEST_CASE("principal_axes: the matrix is the quaternion's rotation, both ways inverse; the section refuses what is not one")
{
  // 120 degrees about (1, 1, 1): x -> y -> z -> x
  const MI::Principal_axes r(std::array<double, 4>{{0.5, 0.5, 0.5, 0.5}});
  const double expected[3][3] = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j) MSC_CHECK(std::abs(r(i, j) - expected[i][j]) < 1e-15);
  // an unnormalized quaternion is normalized: 90 degrees about z
  const MI::Principal_axes z(std::array<double, 4>{{3, 0, 0, 3}});
  std::vector<double> xyz = {1, 0, 0, 0.25, -2, 1e3};
  z.to_input_axes(xyz.data(), 2); // (1,0,0) -> (0,1,0); (0.25,-2,1e3) -> (2,0.25,1e3)
  MSC_CHECK(std::abs(xyz[0]) < 1e-15 && std::abs(xyz[1] - 1) < 1e-15 && std::abs(xyz[3] - 2) < 1e-14
            && std::abs(xyz[4] - 0.25) < 1e-14 && xyz[5] == 1e3);
  z.to_coding_axes(xyz.data(), 2);
  const double back[6] = {1, 0, 0, 0.25, -2, 1e3};
  for(int i = 0; i < 6; ++i) MSC_CHECK(std::abs(xyz[std::size_t(i)] - back[i]) < 1e-12);
  // the section: four float64 of a unit quaternion, read back exactly
  const MI::Section_payload p = MI::write_principal_axes_section(r);
  MSC_CHECK(p.bytes.size() == 32 && p.checked_prefix == 32);
  const MI::Principal_axes read_back = MI::read_principal_axes_section(p.bytes.data(), p.bytes.size());
  MSC_CHECK(read_back.quaternion() == r.quaternion());
  std::vector<std::uint8_t> b = p.bytes;
  b.pop_back();
  MSC_CHECK_THROWS(MI::read_principal_axes_section(b.data(), b.size()), MSC::Corrupted_stream_error, "principal_axes");
  b = p.bytes;
  b.push_back(0);
  MSC_CHECK_THROWS(MI::read_principal_axes_section(b.data(), b.size()), MSC::Corrupted_stream_error, "bytes after");
  const MI::Section_payload half = MI::write_principal_axes_section(MI::Principal_axes(std::array<double, 4>{{1, 0, 0, 0}}));
  b = half.bytes;
  b[7] = 0x3F; b[6] = 0xE0; // w: 1.0 -> 0.5, no longer a unit quaternion
  MSC_CHECK_THROWS(MI::read_principal_axes_section(b.data(), b.size()), MSC::Corrupted_stream_error, "not a unit quaternion");
  b[7] = 0x7F; b[6] = 0xF8; // a NaN
  MSC_CHECK_THROWS(MI::read_principal_axes_section(b.data(), b.size()), MSC::Corrupted_stream_error, "non-finite");
}

MSC_TEST_CASE("container/truncated_and_extended")
{
  const Test_stream s = test_stream();
  const std::size_t n = s.bytes.size();
  // Every strict prefix is refused, whatever it cuts.
  for(std::size_t m = 0; m < n; ++m) {
    const std::vector<std::uint8_t> b(s.bytes.begin(), s.bytes.begin() + std::ptrdiff_t(m));
    bool thrown = false;
    try { (void)MI::read_stream_header(b.data(), b.size(), b.size()); }
    catch(const MSC::Corrupted_stream_error& e) { thrown = std::string(e.what()).find("truncated") != std::string::npos; }
    if(!thrown) { MSC_CHECK(thrown); std::cerr << "  prefix of " << m << " bytes" << std::endl; break; }
  }
  std::vector<std::uint8_t> b = s.bytes;
  b.push_back(0);
  MSC_CHECK_THROWS(read(b), MSC::Corrupted_stream_error, "1 unexpected bytes after the last section");
}

MSC_TEST_CASE("container/impossible_headers")
{
  auto refused = [](void (*edit)(Test_stream&), const char* message) {
    Test_stream s = test_stream();
    edit(s);
    std::vector<const MI::Section_payload*> p;
    for(const auto& x : s.payloads) p.push_back(&x);
    const std::vector<std::uint8_t> b = MI::write_stream(s.header, p);
    MSC_CHECK_THROWS(read(b), MSC::Corrupted_stream_error, message);
  };
  refused([](Test_stream& s) { s.header.number_of_clusters = 11; }, "impossible counts");
  refused([](Test_stream& s) { s.header.number_of_clusters = 0; }, "impossible counts");
  refused([](Test_stream& s) { s.header.number_of_frames = 1; }, "impossible counts");
  refused([](Test_stream& s) { s.header.number_of_vertices = MI::max_stream_vertices + 1; }, "number of vertices");
  refused([](Test_stream& s) { s.header.number_of_triangles = 4 * 10 + 17; }, "more triangles");
  refused([](Test_stream& s) { s.header.reference_bits = 3; }, "quantization bits");
  refused([](Test_stream& s) { s.header.side_information_bits = 25; }, "quantization bits");
  refused([](Test_stream& s) { s.header.residual_coder = 1; }, "unknown residual coder id 1");
  refused([](Test_stream& s) { s.header.flags = 4; }, "unknown flags 4");
  refused([](Test_stream& s) { s.header.flags = MI::no_connectivity_stream_flag | 8; }, "unknown flags 10");
  refused([](Test_stream& s) { s.header.flags = MI::lossless_stream_flag; }, "disagree");
  refused([](Test_stream& s) { s.header.sections[1].id = MI::reference_mesh_section; }, "appears twice");
  // reference mesh, key vector and weights must be covered by their CRC entirely
  refused([](Test_stream& s) { s.payloads[0].checked_prefix -= 1; }, "section reference_mesh is not covered");
  refused([](Test_stream& s) { s.payloads[3].checked_prefix = 0; }, "section weights is not covered");
  // a missing section
  Test_stream m = test_stream(false);
  MSC_CHECK_THROWS(read(m.bytes), MSC::Corrupted_stream_error, "section weights is missing");
  // a section table entry whose checked length exceeds its length (CRC made valid)
  Test_stream s = test_stream();
  std::vector<std::uint8_t> b = s.bytes;
  const std::size_t H = MI::header_size_if_known(b.data(), b.size());
  // the last table entry ends the body: ... id, length, checked, CRC(4); bump `checked` of the
  // residuals section (1 byte varint) above its length
  const std::size_t checked_at = H - 4 - 4 - 1;
  MSC_REQUIRE(b[checked_at] == s.header.sections[4].checked);
  b[checked_at] = std::uint8_t(s.header.sections[4].length + 1);
  fix_header_crc(b);
  MSC_CHECK_THROWS(read(b), MSC::Corrupted_stream_error, "checked length beyond the section");
}

MSC_TEST_CASE("container/section_crc")
{
  const Test_stream s = test_stream();
  const MI::Stream_header h = read(s.bytes);
  for(const MI::Section_entry& e : h.sections) {
    // any byte of the checked prefix is covered ...
    for(std::size_t i = 0; i < e.checked; ++i) {
      std::vector<std::uint8_t> b = s.bytes;
      b[e.offset + i] ^= 0x04;
      MSC_CHECK_THROWS(MI::check_section_crc(e, b.data() + e.offset), MSC::Corrupted_stream_error,
                       std::string("section ") + MI::section_name(e.id) + ": CRC mismatch");
    }
    // ... the chunks after it are not (they have their own CRCs)
    for(std::size_t i = e.checked; i < e.length; ++i) {
      std::vector<std::uint8_t> b = s.bytes;
      b[e.offset + i] ^= 0x04;
      MI::check_section_crc(e, b.data() + e.offset);
    }
  }
  MSC_CHECK(h.find(MI::transforms_section)->checked < h.find(MI::transforms_section)->length);
}

MSC_TEST_CASE("container/work_bound")
{
  const std::uint64_t per_byte = std::uint64_t(1) << 18;
  MI::check_work_bound(0, 0, "x");
  MI::check_work_bound(8 * per_byte, 0, "x");
  MI::check_work_bound(108 * per_byte, 100, "x");
  MSC_CHECK_THROWS(MI::check_work_bound(108 * per_byte + 1, 100, "key vector"), MSC::Corrupted_stream_error,
                   "key vector: 28311553 values cannot be coded in 100 bytes");
}

MSC_TEST_MAIN()
