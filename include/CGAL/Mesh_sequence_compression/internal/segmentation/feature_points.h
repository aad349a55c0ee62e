// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature points at the extremities of a mesh: the maxima of a vertex function (the
// diffusion eccentricity) that are prominent in the sense of topological persistence.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_FEATURE_POINTS_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_FEATURE_POINTS_H

#include <CGAL/Mesh_sequence_compression/internal/mesh/indexed_mesh.h>

#include <CGAL/Union_find.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
namespace internal {

/// \cond SKIP_IN_MANUAL

// The persistent maxima of `f` over the edge graph of `mesh`.
//
// Superlevel-set filtration: vertices are swept by decreasing f (ties by index). A vertex
// with no swept neighbour starts a peak; where two swept regions meet at vertex s, the
// region with the lower peak dies there and its peak's prominence is f(peak) - f(s) (the
// "elder rule"). The highest peak of each connected component never dies. A maximum is a
// feature point when its prominence is at least `relative_prominence` times the range of f
// over its component, so a small bump (noise, a fold of skin) is not an extremity, while
// the highest peak of every component always is (every component gets a feature point).
//
// Returns vertex indices sorted by component, then by decreasing f.
inline std::vector<std::size_t> persistent_maxima(const Indexed_mesh& mesh, const std::vector<double>& f,
                                                  double relative_prominence)
{
  const std::size_t V = mesh.number_of_vertices();
  std::vector<std::size_t> order(V);
  for(std::size_t i = 0; i < V; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return f[a] > f[b] || (f[a] == f[b] && a < b);
  });

  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cmin(mesh.number_of_components, inf), cmax(mesh.number_of_components, -inf);
  for(std::size_t v = 0; v < V; ++v) {
    cmin[mesh.component[v]] = (std::min)(cmin[mesh.component[v]], f[v]);
    cmax[mesh.component[v]] = (std::max)(cmax[mesh.component[v]], f[v]);
  }

  typedef CGAL::Union_find<std::size_t> Union_find;
  Union_find uf;                                // the swept regions
  std::vector<Union_find::handle> region(V);
  std::vector<char> swept(V, 0);
  std::vector<std::size_t> peak(V, 0);          // valid at the root of each region (by its value)
  std::vector<double> prominence(V, -1);        // valid at peaks: -1 not a peak
  auto root = [&](std::size_t i) { return *uf.find(region[i]); };
  // unites the regions of roots a and b, the result keeping peak p
  auto unite = [&](std::size_t a, std::size_t b, std::size_t p) {
    uf.unify_sets(region[a], region[b]);
    peak[root(a)] = p;
  };
  // Order of peaks: higher f first, then smaller index (the sweep order).
  auto higher = [&](std::size_t a, std::size_t b) { return f[a] > f[b] || (f[a] == f[b] && a < b); };

  for(std::size_t v : order) {
    region[v] = uf.make_set(v);
    swept[v] = 1;
    peak[v] = v;
    bool has_swept_neighbour = false;
    for(const std::uint32_t* it = mesh.vertex_vertices.begin(v); it != mesh.vertex_vertices.end(v); ++it) {
      const std::size_t u = *it;
      if(!swept[u]) continue;
      const std::size_t ru = root(u), rv = root(v);
      if(ru == rv) continue;
      if(!has_swept_neighbour) { // v joins the region of u
        has_swept_neighbour = true;
        unite(ru, rv, peak[ru]);
        continue;
      }
      // two regions meet at v: the one with the lower peak dies here
      std::size_t survivor = ru, dying = rv;
      if(higher(peak[rv], peak[ru])) std::swap(survivor, dying);
      prominence[peak[dying]] = f[peak[dying]] - f[v];
      unite(survivor, dying, peak[survivor]);
    }
    if(!has_swept_neighbour) prominence[v] = inf; // a new peak, immortal until it dies
  }

  std::vector<std::size_t> result;
  for(std::size_t v : order) {
    if(prominence[v] < 0) continue;
    const std::size_t c = mesh.component[v];
    const double range = cmax[c] - cmin[c];
    if(prominence[v] == inf || prominence[v] >= relative_prominence * range)
      result.push_back(v);
  }
  std::stable_sort(result.begin(), result.end(), [&](std::size_t a, std::size_t b) {
    return mesh.component[a] < mesh.component[b];
  });
  return result;
}

/// \endcond

} // namespace internal
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_FEATURE_POINTS_H
