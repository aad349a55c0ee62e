// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Look-up structures over a triangle list that the static mesh coder's encoder and decoder
// both build from what they share (faces around an edge, faces around a vertex, faces sorted
// by their vertices). Plain sorted arrays and CSR lists: deterministic on both sides and
// free of per-node allocations.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_MESH_INDEXING_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_MESH_INDEXING_H

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// A triangle as three vertex indices, in the Mesh_sequence layout.
typedef std::array<std::size_t, 3> Static_mesh_triangle;

namespace static_mesh_coder_impl {

/// A face of the traversal, in traversal vertex indices.
typedef std::array<std::uint32_t, 3> Traversal_face;

/// Key of the undirected edge {a, b}.
inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b)
{
  if(a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

/// Sorted (edge key, face) list: the faces around each edge, for lookups by key.
struct Edge_face_index
{
  typedef std::pair<std::uint64_t, std::uint32_t> Entry;
  std::vector<Entry> entries;

  template <typename Faces>
  explicit Edge_face_index(const Faces& faces)
  {
    entries.reserve(3 * faces.size());
    for(std::size_t f = 0; f < faces.size(); ++f)
      for(int i = 0; i < 3; ++i)
        entries.emplace_back(edge_key(static_cast<std::uint32_t>(faces[f][i]),
                                      static_cast<std::uint32_t>(faces[f][(i + 1) % 3])),
                             static_cast<std::uint32_t>(f));
    std::sort(entries.begin(), entries.end());
  }

  /// the entries of edge `key`, as a [first, second) pointer range.
  std::pair<const Entry*, const Entry*> faces_of(std::uint64_t key) const
  {
    auto lo = std::lower_bound(entries.begin(), entries.end(), std::make_pair(key, std::uint32_t(0)));
    auto hi = lo;
    while(hi != entries.end() && hi->first == key) ++hi;
    return {entries.data() + (lo - entries.begin()), entries.data() + (hi - entries.begin())};
  }
};

/// CSR offsets of the corners around each of `V` vertices: corners of vertex v are
/// [begin[v], begin[v + 1]).
template <typename Faces>
std::vector<std::uint32_t> corner_offsets(std::size_t V, const Faces& faces)
{
  std::vector<std::uint32_t> begin(V + 1, 0);
  for(const auto& f : faces)
    for(int i = 0; i < 3; ++i) ++begin[f[i] + 1];
  for(std::size_t v = 0; v < V; ++v) begin[v + 1] += begin[v];
  return begin;
}

/// CSR of the faces around each vertex (each face listed once per corner, in face order).
inline void build_vertex_faces(std::size_t V, const std::vector<Traversal_face>& faces,
                               std::vector<std::uint32_t>& begin, std::vector<std::uint32_t>& list)
{
  begin = corner_offsets(V, faces);
  list.resize(3 * faces.size());
  std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
  for(std::size_t f = 0; f < faces.size(); ++f)
    for(int i = 0; i < 3; ++i) list[fill[faces[f][i]]++] = static_cast<std::uint32_t>(f);
}

/// The permutation listing `faces` by their sorted vertex triples (ties: face order), a
/// reference order both sides can rebuild whatever the traversal did.
inline std::vector<std::uint32_t> order_by_sorted_vertices(const std::vector<Static_mesh_triangle>& faces)
{
  const std::size_t F = faces.size();
  std::vector<Static_mesh_triangle> keys(faces);
  for(Static_mesh_triangle& k : keys) std::sort(k.begin(), k.end());
  std::vector<std::uint32_t> perm(F);
  for(std::size_t k = 0; k < F; ++k) perm[k] = static_cast<std::uint32_t>(k);
  std::stable_sort(perm.begin(), perm.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
  return perm;
}

} // namespace static_mesh_coder_impl
} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_MESH_INDEXING_H
