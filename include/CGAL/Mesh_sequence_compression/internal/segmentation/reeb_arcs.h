// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The arcs of the Reeb graph: its nodes joined along regular chains, so that a branch is
// cut only at its own critical levels and not at every level where some other branch of
// the same mesh component changes the count of components. Arcs no thicker than one
// interval of the initial binning are discretisation noise (a critical value that fell into
// that interval) and are merged into a neighbour.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_REEB_ARCS_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_REEB_ARCS_H

#include <CGAL/Mesh_sequence_compression/internal/mesh/indexed_mesh.h>
#include <CGAL/Mesh_sequence_compression/internal/segmentation/cluster_count_adjustment.h>
#include <CGAL/Mesh_sequence_compression/internal/segmentation/reeb_graph_construction.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
namespace internal {

/// \cond SKIP_IN_MANUAL

struct Reeb_arcs_statistics
{
  std::size_t arcs = 0;        // connected arcs holding vertices, before the thin ones are merged
  std::size_t thin_merged = 0; // arcs merged because they span at most one initial interval
};

// Labels every vertex with its Reeb arc, connected, numbered in the order of smallest vertex.
//
// Two nodes joined by a Reeb edge lie on one arc when the lower one has no other edge up
// and the upper one no other edge down: between them the level sets of that branch neither
// split nor join. Over the whole Reeb graph this is the decomposition into arcs between
// critical nodes (a node where the branch splits, joins, begins or ends); a branch keeps
// its own boundaries whatever the other branches do, which is what makes the partition
// stable from one pose to the next (the critical levels of different limbs cross each
// other as the character moves).
//
// An arc whose vertices' values of mu span at most one interval of the initial binning
// (`bins` per component) exists because a critical value fell inside that interval, or
// next to its end: moving mu slightly
// (another pose, another tessellation) makes it appear or vanish. Such arcs, smallest area
// first, are merged into the neighbouring arc they share the most mesh edges with (ties:
// the smaller id), their range joining the neighbour's, until no thin arc is left that
// has a neighbour.
inline Reeb_arcs_statistics reeb_arc_labels(const Indexed_mesh& m, const Reeb_construction& rc,
                                            const std::vector<double>& mu, const std::vector<double>& area,
                                            std::size_t bins,
                                            std::vector<std::size_t>& label)
{
  Reeb_arcs_statistics stats;
  const std::size_t N = rc.nodes.size(), V = m.number_of_vertices();
  std::vector<std::size_t> up(N, 0), down(N, 0), parent(N);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&parent](std::size_t x) {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for(const auto& e : rc.edges) { ++up[e.lower]; ++down[e.upper]; }
  for(const auto& e : rc.edges)
    if(up[e.lower] == 1 && down[e.upper] == 1) parent[find(e.upper)] = find(e.lower);

  // each component's interval width
  std::vector<double> c_lo(m.number_of_components, std::numeric_limits<double>::infinity());
  std::vector<double> c_hi(m.number_of_components, -std::numeric_limits<double>::infinity());
  for(std::size_t n = 0; n < N; ++n) {
    const auto& node = rc.nodes[n];
    c_lo[node.component] = (std::min)(c_lo[node.component], node.mu_min);
    c_hi[node.component] = (std::max)(c_hi[node.component], node.mu_max);
  }

  label.resize(V);
  for(std::size_t v = 0; v < V; ++v) label[v] = find(rc.node_of_vertex[v]);
  // a chain can hold pieces that touch only through vertex-less nodes
  std::size_t n = make_clusters_connected(m, label);
  stats.arcs = n;
  // each arc's range of mu over its vertices
  std::vector<double> a_lo(n, std::numeric_limits<double>::infinity()), a_hi(n, -std::numeric_limits<double>::infinity());
  std::vector<double> a_area(n, 0.0), width(n);
  std::vector<std::size_t> comp(n);
  for(std::size_t v = 0; v < V; ++v) {
    const std::size_t k = label[v];
    a_area[k] += area[v]; comp[k] = m.component[v];
    a_lo[k] = (std::min)(a_lo[k], mu[v]); a_hi[k] = (std::max)(a_hi[k], mu[v]);
  }
  for(std::size_t k = 0; k < n; ++k)
    width[k] = (c_hi[comp[k]] - c_lo[comp[k]]) / double((std::max)(bins, std::size_t(1)));

  for(;;) {
    // the thin arcs, smallest area first, and the first of them that has a neighbour
    std::vector<std::size_t> thin;
    for(std::size_t k = 0; k < n; ++k)
      if(a_hi[k] - a_lo[k] <= width[k] * (1 + 1e-9)) thin.push_back(k);
    std::sort(thin.begin(), thin.end(), [&](std::size_t a, std::size_t b) {
      return a_area[a] < a_area[b] || (a_area[a] == a_area[b] && a < b);
    });
    std::size_t merged = std::size_t(-1), into = std::size_t(-1);
    for(std::size_t k : thin) {
      std::map<std::size_t, std::size_t> shared;
      for(const auto& e : m.edges) {
        const std::size_t a = label[e[0]], b = label[e[1]];
        if(a == k && b != k) ++shared[b];
        else if(b == k && a != k) ++shared[a];
      }
      if(shared.empty()) continue;
      std::size_t best = shared.begin()->first;
      for(const auto& s : shared) if(s.second > shared[best]) best = s.first; // map order: smaller id on ties
      merged = k; into = best;
      break;
    }
    if(merged == std::size_t(-1)) break;
    a_lo[into] = (std::min)(a_lo[into], a_lo[merged]);
    a_hi[into] = (std::max)(a_hi[into], a_hi[merged]);
    a_area[into] += a_area[merged];
    // the freed id takes the last arc
    const std::size_t last = n - 1;
    for(std::size_t& l : label) {
      if(l == merged) l = into;
      if(l == last) l = merged;
    }
    if(merged != last) {
      a_lo[merged] = a_lo[last]; a_hi[merged] = a_hi[last]; a_area[merged] = a_area[last];
      width[merged] = width[last]; comp[merged] = comp[last];
    }
    --n;
    a_lo.resize(n); a_hi.resize(n); a_area.resize(n); width.resize(n); comp.resize(n);
    ++stats.thin_merged;
  }
  renumber_clusters(label);
  return stats;
}

/// \endcond

} // namespace internal
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_REEB_ARCS_H
