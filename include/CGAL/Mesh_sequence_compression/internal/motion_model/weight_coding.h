// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The weights section: per vertex a flag "has weights" (in contexts of the cluster boundary
// and of the neighbours' flags), then the quantized weights of its adjacent clusters.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MOTION_MODEL_WEIGHT_CODING_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MOTION_MODEL_WEIGHT_CODING_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Range_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/mesh/vertex_adjacency.h>
#include <CGAL/Mesh_sequence_compression/internal/motion_model/motion_model.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/stream_header.h>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

// Context of the "has weights" flag of vertex v: is v on a cluster boundary, and how many of
// its earlier neighbours have weights.
inline unsigned weight_flag_context(const Motion_model& m, const Vertex_adjacency& adj, std::size_t v)
{
  unsigned boundary = 0, with = 0;
  for(const std::uint32_t* p = adj.begin(v); p != adj.end(v); ++p) {
    if(m.cluster[*p] != m.cluster[v]) boundary = 1;
    if(*p < v && m.has_weights[*p]) ++with;
  }
  return boundary * 3 + (std::min)(with, 2u);
}

inline std::vector<std::uint8_t> encode_weights(const Motion_model& m, const Vertex_adjacency& adj)
{
  Range_encoder enc;
  Adaptive_bit_model flag[6];
  Adaptive_integer_model value[2];
  for(std::size_t v = 0; v < m.V; ++v) {
    const std::vector<std::uint32_t>& c = m.candidates[m.cluster[v]];
    if(c.empty()) continue;
    enc.encode_bit(flag[weight_flag_context(m, adj, v)], m.has_weights[v]);
    if(!m.has_weights[v]) continue;
    for(std::size_t j = 0; j < c.size(); ++j)
      enc.encode_signed(value[j == 0 ? 0 : 1], m.q_weights[m.weight_offset[v] + j]);
  }
  return enc.finish();
}

inline void decode_weights(Motion_model& m, const Vertex_adjacency& adj, const std::uint8_t* data, std::size_t size)
{
  std::uint64_t flags = 0; // one coded decision per vertex that has adjacent clusters
  for(std::size_t v = 0; v < m.V; ++v) flags += m.candidates[m.cluster[v]].empty() ? 0 : 1;
  check_work_bound(flags, size, "weights");
  Range_decoder dec(data, size);
  Adaptive_bit_model flag[6];
  Adaptive_integer_model value[2];
  m.has_weights.assign(m.V, 0);
  m.q_weights.clear();
  m.weight_offset.assign(m.V + 1, 0);
  for(std::size_t v = 0; v < m.V; ++v) {
    m.weight_offset[v] = std::uint32_t(m.q_weights.size());
    const std::vector<std::uint32_t>& c = m.candidates[m.cluster[v]];
    if(c.empty()) continue;
    m.has_weights[v] = static_cast<std::uint8_t>(dec.decode_bit(flag[weight_flag_context(m, adj, v)]));
    if(!m.has_weights[v]) continue;
    if(dec.failed()) dec.check("weights"); // stop early on garbage instead of looping on it
    for(std::size_t j = 0; j < c.size(); ++j) {
      const std::int32_t q = dec.decode_signed(value[j == 0 ? 0 : 1]);
      if(q < -(1 << 24) || q > (1 << 24)) {
        dec.check("weights");
        throw Corrupted_stream_error("compressed mesh sequence: section weights: weight out of range");
      }
      m.q_weights.push_back(q);
    }
  }
  m.weight_offset[m.V] = std::uint32_t(m.q_weights.size());
  dec.check("weights");
  m.dequantize_weights();
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MOTION_MODEL_WEIGHT_CODING_H
