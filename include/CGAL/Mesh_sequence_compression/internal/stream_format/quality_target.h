// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Section quality_target (format version 5, optional): the quality target a stream was encoded
// for and what it achieves; a stream encoded for a rate has none. Layout: u8 kind (1: KG error
// in percent, 2: maximum vertex error in mesh units), f64 target, f64 achieved.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_STREAM_FORMAT_QUALITY_TARGET_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_STREAM_FORMAT_QUALITY_TARGET_H

#include <CGAL/Mesh_sequence_compression/encoding_target.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/chunk_index.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// \pre `t.kind` is not `rate`
inline Section_payload write_quality_target_section(const Encoding_target& t)
{
  std::vector<std::uint8_t> out;
  Byte_writer w(out);
  w.write_u8(static_cast<std::uint8_t>(t.kind));
  w.write_f64(t.target);
  w.write_f64(t.achieved);
  return whole_section(std::move(out));
}

/// Reads the quality_target section (its CRC checked by the caller).
/// \throws Corrupted_stream_error if it is not a known kind, a positive finite target and a
/// finite achieved error >= 0.
inline Encoding_target read_quality_target_section(const std::uint8_t* data, std::size_t size)
{
  Byte_reader r(data, size, "compressed mesh sequence: section quality_target");
  Encoding_target t;
  const std::uint8_t kind = r.read_u8();
  if(kind != std::uint8_t(Encoding_target_kind::kg_error) && kind != std::uint8_t(Encoding_target_kind::max_vertex_error))
    r.fail("unknown kind of target " + std::to_string(kind) + " (a newer encoder?)");
  t.kind = static_cast<Encoding_target_kind>(kind);
  t.target = r.read_f64();
  t.achieved = r.read_f64();
  if(!std::isfinite(t.target) || !(t.target > 0) || !std::isfinite(t.achieved) || !(t.achieved >= 0))
    r.fail("a target or an achieved error that is not a finite non-negative number");
  if(!r.at_end()) r.fail("bytes after the target");
  return t;
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_STREAM_FORMAT_QUALITY_TARGET_H
