// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The container of a compressed mesh sequence: magic number, format version, a header
// (counts and parameters) with a table of sections (id, length, checked length, CRC32), a
// CRC32 of all of that, then the section payloads in table order. Reading checks everything
// against the bytes present and sane limits before anything is allocated from a count.
// Byte layout: the manual, "Bitstream".

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_STREAM_FORMAT_STREAM_HEADER_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_STREAM_FORMAT_STREAM_HEADER_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/chunk_index.h>

#include <CGAL/assertions.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

constexpr std::uint8_t stream_magic[4] = {'M', 'S', 'Q', 'C'};
// Version 3 added the optional residual_basis section, version 4 the optional principal_axes
// section, version 5 the optional quality_target section, version 6 the optional frame_timing
// section; a stream is written with the oldest version that has its sections, so the paper's
// scheme writes the version 2 streams it always wrote.
constexpr std::uint16_t stream_format_version = 6;
constexpr std::uint16_t oldest_stream_format_version = 2;

// Limits a header must respect (far above any real animation, low enough that nothing
// allocated from them can exhaust memory before the payload proves them plausible).
constexpr std::uint64_t max_stream_vertices = std::uint64_t(1) << 26;
constexpr std::uint64_t max_stream_frames = std::uint64_t(1) << 20;
constexpr std::uint64_t max_stream_vertex_frames = std::uint64_t(1) << 32;
constexpr std::uint64_t max_stream_clusters = 4096;
constexpr std::size_t max_header_bytes = 4096;

/// Identifiers of the sections; the names are those reported in statistics and by `info`.
enum Section_id : std::uint8_t {
  reference_mesh_section = 1, ///< connectivity and frame 0 (static coder)
  key_vector_section = 2,     ///< vertex -> cluster
  transforms_section = 3,     ///< per-cluster, per-frame affine transforms
  weights_section = 4,        ///< per-vertex cluster weights
  residuals_section = 5,      ///< quantized prediction errors, chunked by groups of frames
  residual_basis_section = 6, ///< trajectory basis of the prediction errors (version 3, optional)
  principal_axes_section = 7, ///< the rotation into the axes the positions are coded in (version 4, optional)
  quality_target_section = 8, ///< the quality target encoded for and what it achieves (version 5, optional)
  frame_timing_section = 9    ///< the timing of the frames, when not the default (version 6, optional)
};

inline const char* section_name(std::uint8_t id)
{
  switch(id) {
  case reference_mesh_section: return "reference_mesh";
  case key_vector_section: return "key_vector";
  case transforms_section: return "transforms";
  case weights_section: return "weights";
  case residuals_section: return "residuals";
  case residual_basis_section: return "residual_basis";
  case principal_axes_section: return "principal_axes";
  case quality_target_section: return "quality_target";
  case frame_timing_section: return "frame_timing";
  default: return "unknown";
  }
}

/// Residual coders a stream may use (stored in the header).
enum Residual_coder_id : std::uint8_t {
  lossless_float_residual_coder = 2, ///< float32 prediction errors, exact (lossless mode)
  context_rans_residual_coder = 3    ///< spatial contexts, static distributions, rANS (lossy)
};

/// Bits of the header's flags.
enum Stream_flag : std::uint8_t {
  lossless_stream_flag = 1, ///< every coordinate decodes to the input's float32 value exactly
  no_connectivity_stream_flag = 2 ///< the reference mesh section holds frame 0 and a hash of the connectivity only
};
/// The flags this decoder knows.
constexpr std::uint8_t known_stream_flags = lossless_stream_flag | no_connectivity_stream_flag;

struct Section_entry
{
  std::uint8_t id = 0;
  std::uint64_t length = 0;
  std::uint64_t checked = 0; // the CRC covers the first `checked` bytes of the payload
  std::uint32_t crc = 0;
  std::uint64_t offset = 0; // from the start of the stream (set when reading)
};

struct Stream_header
{
  std::uint16_t format_version = stream_format_version;
  std::uint64_t number_of_vertices = 0;
  std::uint64_t number_of_frames = 0;
  std::uint64_t number_of_triangles = 0;
  std::uint64_t number_of_clusters = 0;
  std::uint8_t reference_bits = 12;
  std::uint8_t side_information_bits = 12;
  std::uint8_t residual_coder = context_rans_residual_coder;
  std::uint8_t flags = 0;
  double target_bpvf = 0;
  std::vector<Section_entry> sections;
  std::uint64_t header_bytes = 0; // magic .. header CRC (set when writing or reading)

  const Section_entry* find(std::uint8_t id) const
  {
    for(const Section_entry& s : sections)
      if(s.id == id) return &s;
    return nullptr;
  }
};

/// Sets the length, checked prefix and (if `with_crc`) CRC of each entry of `header.sections`
/// from its payload (given in the same order).
inline void set_section_entries(Stream_header& header, const std::vector<const Section_payload*>& payloads, bool with_crc)
{
  CGAL_precondition(payloads.size() == header.sections.size());
  for(std::size_t i = 0; i < header.sections.size(); ++i) {
    Section_entry& s = header.sections[i];
    s.length = payloads[i]->bytes.size();
    s.checked = payloads[i]->checked_prefix;
    CGAL_precondition(s.checked <= s.length);
    s.crc = with_crc ? crc32(payloads[i]->bytes.data(), std::size_t(s.checked)) : 0u;
  }
}

/// The header's body: counts, settings, then one entry per section.
inline std::vector<std::uint8_t> header_body(const Stream_header& header)
{
  std::vector<std::uint8_t> body;
  Byte_writer b(body);
  b.write_varint(header.number_of_vertices);
  b.write_varint(header.number_of_frames);
  b.write_varint(header.number_of_triangles);
  b.write_varint(header.number_of_clusters);
  b.write_u8(header.reference_bits);
  b.write_u8(header.side_information_bits);
  b.write_u8(header.residual_coder);
  b.write_u8(header.flags);
  b.write_f64(header.target_bpvf);
  b.write_varint(header.sections.size());
  for(const Section_entry& s : header.sections) {
    b.write_u8(s.id);
    b.write_varint(s.length);
    b.write_varint(s.checked);
    b.write_u32(s.crc);
  }
  return body;
}

/// Bytes around the header's body: magic (4), version (2), body length (4), CRC (4).
constexpr std::size_t header_frame_bytes = 14;

/// Writes the container: header + payloads (given in the order of `header.sections`).
inline std::vector<std::uint8_t> write_stream(Stream_header& header, const std::vector<const Section_payload*>& payloads)
{
  set_section_entries(header, payloads, true);
  const std::vector<std::uint8_t> body = header_body(header);
  std::vector<std::uint8_t> out;
  Byte_writer w(out);
  w.write_bytes(stream_magic, 4);
  CGAL_precondition(header.format_version >= oldest_stream_format_version && header.format_version <= stream_format_version);
  w.write_u16(header.format_version);
  w.write_u32(static_cast<std::uint32_t>(body.size()));
  w.write_bytes(body);
  w.write_u32(crc32(out));
  CGAL_postcondition(out.size() == header_frame_bytes + body.size());
  header.header_bytes = out.size();
  std::uint64_t offset = out.size();
  for(std::size_t i = 0; i < payloads.size(); ++i) {
    header.sections[i].offset = offset;
    offset += payloads[i]->bytes.size();
    w.write_bytes(payloads[i]->bytes);
  }
  return out;
}

/// The size in bytes of the stream write_stream() would write (the header's size depends on
/// the section lengths, which are varints), without computing CRCs or copying payloads.
inline std::size_t stream_size(Stream_header header, const std::vector<const Section_payload*>& payloads)
{
  set_section_entries(header, payloads, false);
  std::size_t size = header_frame_bytes + header_body(header).size();
  for(const Section_payload* p : payloads) size += p->bytes.size();
  return size;
}

/// Number of bytes of the container before the first payload, or 0 if `size` bytes are not
/// enough to know it yet (used to read a header from a stream without reading the rest).
inline std::size_t header_size_if_known(const std::uint8_t* data, std::size_t size)
{
  if(size < 10) return 0;
  const std::uint32_t h = std::uint32_t(data[6]) | (std::uint32_t(data[7]) << 8) | (std::uint32_t(data[8]) << 16)
                          | (std::uint32_t(data[9]) << 24);
  return header_frame_bytes + std::size_t(h);
}

/// Reads and checks the header from the first bytes of a stream of `stream_size` bytes in all
/// (`size` >= the header's size). Checks magic, version, the header CRC, the limits, and that
/// the sections exactly fill the stream.
inline Stream_header read_stream_header(const std::uint8_t* data, std::size_t size, std::uint64_t stream_size)
{
  const std::string who = "compressed mesh sequence";
  if(stream_size < 4 || size < 4)
    throw Corrupted_stream_error(who + ": truncated stream (" + std::to_string(stream_size) + " bytes, not even a magic number)");
  for(int i = 0; i < 4; ++i)
    if(data[i] != stream_magic[i])
      throw Corrupted_stream_error(who + ": bad magic number (not a stream of this package)");
  Byte_reader r(data, size, who + " header");
  r.read_bytes(4);
  const std::uint16_t version = r.read_u16();
  if(version < oldest_stream_format_version || version > stream_format_version)
    throw Corrupted_stream_error(who + ": unsupported format version " + std::to_string(version) + " (this decoder reads versions "
                                 + std::to_string(oldest_stream_format_version) + " to "
                                 + std::to_string(stream_format_version) + ")");
  const std::uint32_t body_size = r.read_u32();
  if(body_size > max_header_bytes)
    throw Corrupted_stream_error(who + ": header length " + std::to_string(body_size) + " exceeds the limit "
                                 + std::to_string(max_header_bytes));
  if(header_frame_bytes + std::uint64_t(body_size) > stream_size)
    throw Corrupted_stream_error(who + ": truncated stream (the header alone needs "
                                 + std::to_string(header_frame_bytes + body_size)
                                 + " bytes, the stream has " + std::to_string(stream_size) + ")");
  const std::uint8_t* body = r.read_bytes(body_size);
  const std::uint32_t stored_crc = r.read_u32();
  if(crc32(data, 10 + body_size) != stored_crc)
    throw Corrupted_stream_error(who + ": header CRC mismatch (the header is corrupted)");

  Stream_header h;
  h.format_version = version;
  h.header_bytes = header_frame_bytes + body_size;
  Byte_reader b(body, body_size, who + " header");
  h.number_of_vertices = b.read_count(max_stream_vertices, "number of vertices");
  h.number_of_frames = b.read_count(max_stream_frames, "number of frames");
  h.number_of_triangles = b.read_count(4 * max_stream_vertices, "number of triangles");
  h.number_of_clusters = b.read_count(max_stream_clusters, "number of clusters");
  h.reference_bits = b.read_u8();
  h.side_information_bits = b.read_u8();
  h.residual_coder = b.read_u8();
  h.flags = b.read_u8();
  h.target_bpvf = b.read_f64();
  if(h.number_of_vertices == 0 || h.number_of_frames < 2 || h.number_of_clusters == 0
     || h.number_of_clusters > h.number_of_vertices)
    b.fail("impossible counts (V = " + std::to_string(h.number_of_vertices) + ", F = " + std::to_string(h.number_of_frames)
           + ", K = " + std::to_string(h.number_of_clusters) + ")");
  if(h.number_of_vertices * h.number_of_frames > max_stream_vertex_frames)
    b.fail("V x F = " + std::to_string(h.number_of_vertices * h.number_of_frames) + " exceeds the limit");
  if(h.number_of_triangles > 4 * h.number_of_vertices + 16)
    b.fail("more triangles (" + std::to_string(h.number_of_triangles) + ") than a mesh of "
           + std::to_string(h.number_of_vertices) + " vertices can have");
  if(h.reference_bits < 4 || h.reference_bits > 24 || h.side_information_bits < 4 || h.side_information_bits > 24)
    b.fail("quantization bits out of [4, 24]");
  // the encoder writes a positive rate, or 0 for a quality target: never NaN or infinite
  if(!std::isfinite(h.target_bpvf) || h.target_bpvf < 0) b.fail("a target rate that is not a finite non-negative number");
  if(h.residual_coder != context_rans_residual_coder && h.residual_coder != lossless_float_residual_coder)
    b.fail("unknown residual coder id " + std::to_string(h.residual_coder) + " (a newer encoder?)");
  if((h.flags & ~known_stream_flags) != 0)
    b.fail("unknown flags " + std::to_string(h.flags) + " (a newer encoder?)");
  if(((h.flags & lossless_stream_flag) != 0) != (h.residual_coder == lossless_float_residual_coder))
    b.fail("the lossless flag and the residual coder disagree");
  const std::uint64_t n = b.read_count(16, "number of sections");
  std::uint64_t offset = h.header_bytes;
  for(std::uint64_t i = 0; i < n; ++i) {
    Section_entry s;
    s.id = b.read_u8();
    s.length = b.read_varint();
    s.checked = b.read_varint();
    s.crc = b.read_u32();
    if(s.checked > s.length) b.fail("checked length beyond the section");
    s.offset = offset;
    if(h.find(s.id) != nullptr) b.fail("section " + std::string(section_name(s.id)) + " appears twice");
    if(s.id == residual_basis_section && (version < 3 || (h.flags & lossless_stream_flag) != 0))
      b.fail("a residual basis in a version 2 or lossless stream");
    if(s.id == principal_axes_section && (version < 4 || (h.flags & lossless_stream_flag) != 0))
      b.fail("principal axes in a stream of version 3 or less, or lossless");
    if(s.id == quality_target_section && version < 5) b.fail("a quality target in a stream of version 4 or less");
    if(s.id == frame_timing_section && version < 6) b.fail("a frame timing in a stream of version 5 or less");
    if(s.length > stream_size || offset + s.length > stream_size)
      throw Corrupted_stream_error(who + ": truncated stream (section " + section_name(s.id) + " ends at byte "
                                   + std::to_string(offset + s.length) + ", the stream has " + std::to_string(stream_size)
                                   + " bytes)");
    offset += s.length;
    h.sections.push_back(s);
  }
  if(!b.at_end()) b.fail("unexpected bytes at the end of the header");
  if(offset != stream_size)
    throw Corrupted_stream_error(who + ": " + std::to_string(stream_size - offset)
                                 + " unexpected bytes after the last section");
  for(std::uint8_t id : {reference_mesh_section, key_vector_section, transforms_section, weights_section, residuals_section})
    if(h.find(id) == nullptr)
      throw Corrupted_stream_error(who + ": section " + section_name(id) + " is missing");
  for(std::uint8_t id : {reference_mesh_section, key_vector_section, weights_section, principal_axes_section,
                         quality_target_section, frame_timing_section})
    if(h.find(id) != nullptr && h.find(id)->checked != h.find(id)->length)
      throw Corrupted_stream_error(who + ": section " + section_name(id) + " is not covered by its CRC");
  return h;
}

/// Checks the CRC of a section's payload (its checked prefix).
inline void check_section_crc(const Section_entry& s, const std::uint8_t* payload)
{
  if(crc32(payload, std::size_t(s.checked)) != s.crc)
    throw Corrupted_stream_error(std::string("compressed mesh sequence: section ") + section_name(s.id)
                                 + ": CRC mismatch (the section is corrupted)");
}

/// A value decoded by the range coder costs at least one binary decision of probability at
/// most 1 - 2^-15, that is at least 4.4e-5 bits, and one decoded by the rANS coder a symbol of
/// probability at most 4095/4096, so a payload of `bytes` bytes holds fewer than 2^18 values
/// per byte; a header or section claiming more is corrupted (this bounds every
/// loop and allocation of the decoder by the size of its input).
inline void check_work_bound(std::uint64_t decisions, std::uint64_t bytes, const char* what)
{
  if(decisions > (bytes + 8) * (std::uint64_t(1) << 18))
    throw Corrupted_stream_error(std::string("compressed mesh sequence: ") + what + ": "
                                 + std::to_string(decisions) + " values cannot be coded in " + std::to_string(bytes)
                                 + " bytes (corrupted counts)");
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_STREAM_FORMAT_STREAM_HEADER_H
