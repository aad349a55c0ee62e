// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Test support: recomputes every CRC of a (possibly damaged) compressed mesh sequence in
// place, so that tests and the fuzzer reach the section decoders behind valid CRCs: the chunk
// CRCs of the chunked sections (transforms, residuals), each section's checked-prefix CRC,
// then the header CRC. A minimal reader of the layout of internal/bitstream_format.h and
// internal/chunk_index.h, independent of the decoder's own; any byte string is safe.

#ifndef MSC_TEST_STREAM_CRC_FIXUP_H
#define MSC_TEST_STREAM_CRC_FIXUP_H

#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace msc_test {

struct Stream_cursor
{
  const std::vector<std::uint8_t>& b;
  std::size_t pos, end;
  bool ok = true;

  std::uint64_t varint()
  {
    std::uint64_t v = 0;
    for(unsigned i = 0; i < 10; ++i) {
      if(pos >= end) { ok = false; return 0; }
      const std::uint8_t c = b[pos++];
      v |= std::uint64_t(c & 0x7Fu) << (7 * i);
      if(!(c & 0x80u)) return v;
    }
    ok = false;
    return 0;
  }
  void skip(std::uint64_t n)
  {
    if(n > end - pos) { ok = false; pos = end; }
    else pos += std::size_t(n);
  }
};

inline void put_u32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v)
{
  for(int i = 0; i < 4; ++i) b[at + i] = std::uint8_t(v >> (8 * i));
}

// The chunk CRCs of the section [begin, end) with id `id`, if it is a chunked one.
inline void fix_chunk_crcs(std::vector<std::uint8_t>& b, std::uint8_t id, std::size_t begin, std::size_t end)
{
  Stream_cursor c{b, begin, end};
  if(id == 3) { c.skip(8 + 1); c.varint(); }                    // transforms: scale, order, G
  else if(id == 5) { c.skip(24); c.skip(c.varint()); c.varint(); } // residuals: steps, tables, G
  else if(id == 6) { c.varint(); }                               // residual basis: frames per group
  else return;
  const std::uint64_t n = c.varint();
  if(!c.ok || n > (end - c.pos) / 5) return;
  std::vector<std::pair<std::uint64_t, std::size_t> > entries; // length, CRC position
  for(std::uint64_t i = 0; i < n && c.ok; ++i) {
    const std::uint64_t length = c.varint();
    entries.emplace_back(length, c.pos);
    c.skip(4);
  }
  if(!c.ok) return;
  std::size_t at = c.pos;
  for(const auto& e : entries) {
    if(e.first > end - at) return;
    put_u32(b, e.second, CGAL::Mesh_sequence_compression::internal::crc32(b.data() + at, std::size_t(e.first)));
    at += std::size_t(e.first);
  }
}

/// Recomputes the CRCs of `b` in place; returns whether a byte changed.
inline bool fix_stream_crcs(std::vector<std::uint8_t>& b)
{
  if(b.size() < 14) return false;
  const std::size_t H = std::size_t(b[6]) | (std::size_t(b[7]) << 8) | (std::size_t(b[8]) << 16) | (std::size_t(b[9]) << 24);
  if(H > 4096 || 14 + H > b.size()) return false;
  const std::vector<std::uint8_t> before = b;
  Stream_cursor c{b, 10, 10 + H};
  for(int i = 0; i < 4; ++i) c.varint(); // V, F, T, K
  c.skip(4 + 8);                         // bits, coder, flags, target rate
  const std::uint64_t n = c.varint();
  std::size_t offset = 14 + H;
  for(std::uint64_t i = 0; c.ok && i < n && i < 16; ++i) {
    if(c.pos >= c.end) break;
    const std::uint8_t id = b[c.pos];
    c.skip(1);
    const std::uint64_t length = c.varint();
    const std::uint64_t checked = c.varint();
    const std::size_t crc_at = c.pos;
    c.skip(4);
    if(!c.ok || length > b.size() - offset) break;
    fix_chunk_crcs(b, id, offset, offset + std::size_t(length));
    if(checked <= length)
      put_u32(b, crc_at, CGAL::Mesh_sequence_compression::internal::crc32(b.data() + offset, std::size_t(checked)));
    offset += std::size_t(length);
  }
  put_u32(b, 10 + H, CGAL::Mesh_sequence_compression::internal::crc32(b.data(), 10 + H));
  return b != before;
}

} // namespace msc_test

#endif // MSC_TEST_STREAM_CRC_FIXUP_H
