// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Connected components of the vertices of a triangle set (two vertices are connected when
// they share a triangle): the blocks of the Laplace–Beltrami operator.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MESH_VERTEX_COMPONENTS_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MESH_VERTEX_COMPONENTS_H

#include <array>
#include <cstddef>
#include <limits>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
namespace internal {

/// \cond SKIP_IN_MANUAL

/// Labels each of the `nv` vertices with its component, numbered in the order of their
/// smallest vertex index; returns the number of components. A vertex in no triangle is a
/// component of its own.
inline std::size_t vertex_connected_components(std::size_t nv,
                                               const std::vector<std::array<std::size_t, 3> >& triangles,
                                               std::vector<std::size_t>& component)
{
  std::vector<std::size_t> parent(nv);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&parent](std::size_t x) {
    while(parent[x] != x) { parent[x] = parent[parent[x]]; x = parent[x]; }
    return x;
  };
  auto unite = [&](std::size_t a, std::size_t b) {
    a = find(a); b = find(b);
    if(a == b) return;
    if(a < b) parent[b] = a; else parent[a] = b; // the root is the smallest index
  };
  for(const std::array<std::size_t, 3>& t : triangles) { unite(t[0], t[1]); unite(t[1], t[2]); }

  const std::size_t none = (std::numeric_limits<std::size_t>::max)();
  std::vector<std::size_t> label_of_root(nv, none);
  component.assign(nv, 0);
  std::size_t n = 0;
  for(std::size_t v = 0; v < nv; ++v)
  {
    const std::size_t r = find(v);
    if(label_of_root[r] == none) label_of_root[r] = n++;
    component[v] = label_of_root[r];
  }
  return n;
}

/// \endcond

} // namespace internal
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MESH_VERTEX_COMPONENTS_H
