// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Vertex adjacency of a triangle list in compressed-row form, as both codec sides build it
// from the (decoded) connectivity: used for coding contexts and cluster adjacency.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MESH_VERTEX_ADJACENCY_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MESH_VERTEX_ADJACENCY_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// Neighbours of each vertex, sorted by index, without duplicates.
struct Vertex_adjacency
{
  std::vector<std::uint32_t> offsets;   // V + 1
  std::vector<std::uint32_t> neighbors; // all neighbours
  std::vector<std::uint32_t> earlier_end; // per vertex: end of its neighbours of smaller index

  Vertex_adjacency() = default;
  Vertex_adjacency(std::size_t V, const std::vector<Mesh_sequence::Triangle>& triangles)
  {
    std::vector<std::uint32_t> degree(V + 1, 0);
    for(const auto& t : triangles)
      for(int i = 0; i < 3; ++i) degree[t[i]] += 2;
    offsets.assign(V + 1, 0);
    for(std::size_t v = 0; v < V; ++v) offsets[v + 1] = offsets[v] + degree[v];
    std::vector<std::uint32_t> raw(offsets[V]);
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for(const auto& t : triangles)
      for(int i = 0; i < 3; ++i) {
        const std::size_t a = t[i], b = t[(i + 1) % 3], c = t[(i + 2) % 3];
        raw[fill[a]++] = std::uint32_t(b);
        raw[fill[a]++] = std::uint32_t(c);
      }
    neighbors.clear();
    neighbors.reserve(raw.size() / 2 + 1);
    std::vector<std::uint32_t> new_offsets(V + 1, 0);
    earlier_end.assign(V, 0);
    for(std::size_t v = 0; v < V; ++v) {
      auto b = raw.begin() + offsets[v], e = raw.begin() + offsets[v + 1];
      std::sort(b, e);
      e = std::unique(b, e);
      new_offsets[v] = std::uint32_t(neighbors.size());
      neighbors.insert(neighbors.end(), b, e);
      earlier_end[v] = std::uint32_t(std::lower_bound(neighbors.begin() + new_offsets[v], neighbors.end(), std::uint32_t(v))
                                     - neighbors.begin());
    }
    new_offsets[V] = std::uint32_t(neighbors.size());
    offsets.swap(new_offsets);
  }

  std::size_t number_of_vertices() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  const std::uint32_t* begin(std::size_t v) const { return neighbors.data() + offsets[v]; }
  const std::uint32_t* end(std::size_t v) const { return neighbors.data() + offsets[v + 1]; }
  const std::uint32_t* earlier_begin(std::size_t v) const { return begin(v); }
  const std::uint32_t* earlier_end_ptr(std::size_t v) const { return neighbors.data() + earlier_end[v]; }
};

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MESH_VERTEX_ADJACENCY_H
