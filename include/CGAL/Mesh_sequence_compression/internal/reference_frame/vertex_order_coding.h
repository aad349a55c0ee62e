// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Vertex order of the static mesh coder: the traversal visits vertices in its own order, and
// the user's order is kept by coding, in traversal order, each vertex's original index as a
// delta from the previous one plus one (files usually have locality, so deltas are small).

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_VERTEX_ORDER_CODING_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_VERTEX_ORDER_CODING_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Range_coder.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {
namespace static_mesh_coder_impl {

/// Codes the permutation `original_vertex` (traversal index -> original vertex).
inline std::vector<std::uint8_t> encode_vertex_order(const std::vector<std::uint32_t>& original_vertex)
{
  const std::size_t V = original_vertex.size();
  Range_encoder enc(V / 2 + 16);
  Adaptive_integer_model m;
  std::int64_t prev = -1;
  for(std::size_t t = 0; t < V; ++t) {
    enc.encode_signed(m, static_cast<std::int32_t>(std::int64_t(original_vertex[t]) - (prev + 1)));
    prev = original_vertex[t];
  }
  return enc.finish();
}

/// Decodes what encode_vertex_order() wrote for V vertices.
/// \throws Corrupted_stream_error if it is not a permutation of [0, V) or the stream is bad.
inline std::vector<std::uint32_t> decode_vertex_order(const std::uint8_t* data, std::size_t size, std::size_t V)
{
  std::vector<std::uint32_t> original_vertex(V);
  Range_decoder dec(data, size);
  Adaptive_integer_model m;
  std::vector<char> used(V, 0);
  std::int64_t prev = -1;
  for(std::size_t t = 0; t < V; ++t) {
    const std::int64_t o = prev + 1 + dec.decode_signed(m);
    if(o < 0 || o >= static_cast<std::int64_t>(V) || used[o]) {
      dec.check("static mesh vertex order");
      throw Corrupted_stream_error("static mesh vertex order: not a permutation");
    }
    used[o] = 1;
    original_vertex[t] = static_cast<std::uint32_t>(o);
    prev = o;
  }
  dec.check("static mesh vertex order");
  return original_vertex;
}

} // namespace static_mesh_coder_impl
} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_VERTEX_ORDER_CODING_H
