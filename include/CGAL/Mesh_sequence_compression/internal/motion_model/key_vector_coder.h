// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Lossless arithmetic coding of the key vector (vertex -> cluster). Clusters are
// connected patches, so a vertex almost always shares the cluster of an already-coded
// neighbour: one adaptive bit says "same as the predicted cluster" (the cluster of the
// neighbour of largest smaller index, else of the previous vertex), in a context telling
// whether the earlier neighbours agree; otherwise the index follows with an adaptive
// symbol model.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MOTION_MODEL_KEY_VECTOR_CODER_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MOTION_MODEL_KEY_VECTOR_CODER_H

#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Range_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/stream_header.h>
#include <CGAL/Mesh_sequence_compression/internal/mesh/vertex_adjacency.h>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

// Predicted cluster and context of vertex v from the clusters already known.
inline void key_vector_context(const Vertex_adjacency& adj, const std::vector<std::uint32_t>& cluster, std::size_t v,
                               std::uint32_t& predicted, unsigned& context)
{
  const std::uint32_t* b = adj.earlier_begin(v);
  const std::uint32_t* e = adj.earlier_end_ptr(v);
  if(b == e) {
    predicted = v > 0 ? cluster[v - 1] : 0;
    context = 0;
    return;
  }
  predicted = cluster[*(e - 1)];
  context = 1;
  for(const std::uint32_t* p = b; p != e; ++p)
    if(cluster[*p] != predicted) { context = 2; break; }
}

inline std::vector<std::uint8_t> encode_key_vector(const Vertex_adjacency& adj, const std::vector<std::uint32_t>& cluster,
                                                   std::size_t K)
{
  Range_encoder enc;
  if(K > 1) {
    Adaptive_bit_model same[3];
    Adaptive_symbol_model index(static_cast<unsigned>(K));
    for(std::size_t v = 0; v < cluster.size(); ++v) {
      std::uint32_t predicted;
      unsigned context;
      key_vector_context(adj, cluster, v, predicted, context);
      const unsigned hit = cluster[v] == predicted ? 1u : 0u;
      enc.encode_bit(same[context], hit);
      if(!hit) enc.encode_symbol(index, cluster[v]);
    }
  }
  return enc.finish();
}

inline std::vector<std::uint32_t> decode_key_vector(const Vertex_adjacency& adj, std::size_t K, const std::uint8_t* data,
                                                    std::size_t size)
{
  const std::size_t V = adj.number_of_vertices();
  std::vector<std::uint32_t> cluster(V, 0);
  if(K > 1) {
    check_work_bound(V, size, "key vector");
    Range_decoder dec(data, size);
    Adaptive_bit_model same[3];
    Adaptive_symbol_model index(static_cast<unsigned>(K));
    for(std::size_t v = 0; v < V; ++v) {
      std::uint32_t predicted;
      unsigned context;
      key_vector_context(adj, cluster, v, predicted, context);
      cluster[v] = dec.decode_bit(same[context]) ? predicted : dec.decode_symbol(index);
    }
    dec.check("key vector");
  }
  return cluster;
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MOTION_MODEL_KEY_VECTOR_CODER_H
