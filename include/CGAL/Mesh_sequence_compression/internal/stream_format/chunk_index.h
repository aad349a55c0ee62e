// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Sections made of independent chunks (the transforms and the residuals, by groups of
// frames) so that a frame decodes from its own chunks only. The section starts with an index,
//   ... section-specific fields ..., varint C, C x { varint length, u32 CRC32 }
// followed by the C chunks. The container's CRC of such a section covers its index only (the
// "checked prefix", whose length the section table records), and every chunk carries its own
// CRC, verified when the chunk is decoded: a seek reads and checks only what it decodes.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_STREAM_FORMAT_CHUNK_INDEX_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_STREAM_FORMAT_CHUNK_INDEX_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// A section payload: its bytes and the length of the prefix the container's CRC covers.
struct Section_payload
{
  std::vector<std::uint8_t> bytes;
  std::size_t checked_prefix = 0;
};

/// A payload checked as a whole (no chunks).
inline Section_payload whole_section(std::vector<std::uint8_t> bytes)
{
  Section_payload p;
  p.checked_prefix = bytes.size();
  p.bytes = std::move(bytes);
  return p;
}

/// Appends the chunk index and the chunks to `out` (which holds the section's own fields).
inline Section_payload chunked_section(std::vector<std::uint8_t> out, const std::vector<std::vector<std::uint8_t> >& chunks)
{
  Byte_writer w(out);
  w.write_varint(chunks.size());
  for(const auto& c : chunks) {
    w.write_varint(c.size());
    w.write_u32(crc32(c));
  }
  Section_payload p;
  p.checked_prefix = out.size();
  for(const auto& c : chunks) w.write_bytes(c);
  p.bytes = std::move(out);
  return p;
}

/// Where the chunks of a section are, and their CRCs.
struct Chunk_index
{
  std::vector<const std::uint8_t*> data;
  std::vector<std::size_t> size;
  std::vector<std::uint32_t> crc;
  std::string section; // for messages

  std::size_t number_of_chunks() const { return data.size(); }

  /// throws Corrupted_stream_error if chunk `c` does not match its CRC.
  void check(std::size_t c) const
  {
    if(crc32(data[c], size[c]) != crc[c])
      throw Corrupted_stream_error("compressed mesh sequence: section " + section + ": chunk " + std::to_string(c)
                                   + " CRC mismatch (the chunk is corrupted)");
  }
};

/// Reads an index of `expected` chunks at the position of `r` (a reader over the whole section
/// payload) and locates the chunks; the index must end exactly at `checked_prefix` and the
/// chunks must fill the rest of the payload.
inline Chunk_index read_chunk_index(Byte_reader& r, std::uint64_t expected, std::size_t checked_prefix,
                                    const std::string& section)
{
  Chunk_index ix;
  ix.section = section;
  const std::uint64_t C = r.read_count(expected, "number of chunks");
  if(C != expected)
    r.fail("the number of chunks (" + std::to_string(C) + ") does not match the frames (" + std::to_string(expected) + ")");
  if(C > r.remaining() / 5) r.fail("truncated chunk index"); // each entry takes at least 5 bytes
  std::vector<std::uint64_t> lengths(C);
  ix.crc.resize(C);
  for(std::uint64_t c = 0; c < C; ++c) {
    lengths[c] = r.read_count(r.remaining(), "chunk length");
    ix.crc[c] = r.read_u32();
  }
  if(r.position() != checked_prefix) r.fail("the chunk index does not end where the section table says");
  for(std::uint64_t c = 0; c < C; ++c) {
    ix.data.push_back(r.read_bytes(std::size_t(lengths[c])));
    ix.size.push_back(std::size_t(lengths[c]));
  }
  if(!r.at_end()) r.fail("unexpected bytes after the last chunk");
  return ix;
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_STREAM_FORMAT_CHUNK_INDEX_H
