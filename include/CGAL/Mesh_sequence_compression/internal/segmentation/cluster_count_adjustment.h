// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Turns a vertex labelling (the refined Reeb nodes) into exactly K clusters, each a
// connected set of vertices, every mesh component holding at least one.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_CLUSTER_COUNT_ADJUSTMENT_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_CLUSTER_COUNT_ADJUSTMENT_H

#include <CGAL/Mesh_sequence_compression/internal/mesh/indexed_mesh.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
namespace internal {

/// \cond SKIP_IN_MANUAL

// Relabels so that each cluster is one connected set of vertices (a label whose vertices
// form several edge-connected pieces becomes several clusters), numbered 0, 1, ... in the
// order of their smallest vertex. Returns the number of clusters.
inline std::size_t make_clusters_connected(const Indexed_mesh& m, std::vector<std::size_t>& label)
{
  const std::size_t V = m.number_of_vertices();
  std::vector<std::size_t> out(V, std::size_t(-1));
  std::vector<std::size_t> stack;
  std::size_t n = 0;
  for(std::size_t s = 0; s < V; ++s) {
    if(out[s] != std::size_t(-1)) continue;
    out[s] = n;
    stack.assign(1, s);
    while(!stack.empty()) {
      const std::size_t v = stack.back(); stack.pop_back();
      for(const std::uint32_t* it = m.vertex_vertices.begin(v); it != m.vertex_vertices.end(v); ++it)
        if(out[*it] == std::size_t(-1) && label[*it] == label[s]) { out[*it] = n; stack.push_back(*it); }
    }
    ++n;
  }
  label.swap(out);
  return n;
}

// Renumbers labels 0, 1, ... in the order of their smallest vertex. Returns the count.
inline std::size_t renumber_clusters(std::vector<std::size_t>& label)
{
  std::map<std::size_t, std::size_t> id;
  for(std::size_t& l : label) {
    auto ins = id.emplace(l, id.size());
    l = ins.first->second;
  }
  return id.size();
}

// Splits cluster `k` (connected, at least two vertices) into `parts` slabs along level sets
// of `f`: the levels are the area-weighted quantiles j/parts of f over the cluster, so the
// slabs have about equal area; the connected pieces of each slab become clusters (the first
// keeps id k, the others get new ids from `next_id`). Returns the number of new clusters
// (0: f does not separate the cluster).
inline std::size_t split_cluster_at_quantiles(const Indexed_mesh& m, const std::vector<double>& f,
                                              const std::vector<double>& area, std::vector<std::size_t>& label,
                                              std::size_t k, std::size_t parts, std::size_t& next_id)
{
  std::vector<std::size_t> members;
  for(std::size_t v = 0; v < label.size(); ++v) if(label[v] == k) members.push_back(v);
  std::vector<std::size_t> sorted = members;
  std::sort(sorted.begin(), sorted.end(), [&](std::size_t a, std::size_t b) { return f[a] < f[b] || (f[a] == f[b] && a < b); });
  double total = 0;
  for(std::size_t v : sorted) total += area[v];
  // level j: f of the first vertex past j/parts of the area, kept if above the previous one
  std::vector<double> levels;
  double acc = 0;
  std::size_t j = 1;
  for(std::size_t v : sorted) {
    acc += area[v];
    while(j < parts && acc >= total * double(j) / double(parts)) {
      if(f[v] > f[sorted.front()] && (levels.empty() || f[v] > levels.back())) levels.push_back(f[v]);
      ++j;
    }
  }
  if(levels.empty()) {
    // more than the first part's area at the minimum: cut just above it
    auto it = std::find_if(sorted.begin(), sorted.end(), [&](std::size_t v) { return f[v] > f[sorted.front()]; });
    if(it == sorted.end()) return 0;
    levels.push_back(f[*it]);
  }
  auto slab = [&](std::size_t v) { return std::size_t(std::upper_bound(levels.begin(), levels.end(), f[v]) - levels.begin()); };
  std::vector<std::size_t> piece(label.size(), std::size_t(-1));
  std::vector<std::size_t> stack;
  std::size_t pieces = 0;
  for(std::size_t s : members) {
    if(piece[s] != std::size_t(-1)) continue;
    const std::size_t side = slab(s);
    const std::size_t id = pieces == 0 ? k : next_id++;
    ++pieces;
    piece[s] = id;
    stack.assign(1, s);
    while(!stack.empty()) {
      const std::size_t v = stack.back(); stack.pop_back();
      for(const std::uint32_t* it = m.vertex_vertices.begin(v); it != m.vertex_vertices.end(v); ++it)
        if(piece[*it] == std::size_t(-1) && label[*it] == k && slab(*it) == side) {
          piece[*it] = id; stack.push_back(*it);
        }
    }
  }
  for(std::size_t v : members) label[v] = piece[v];
  return pieces - 1;
}

// Number of hops from the vertex of largest f (smallest index among ties) within cluster k.
inline std::vector<double> hops_within_cluster(const Indexed_mesh& m, const std::vector<double>& f,
                                               const std::vector<std::size_t>& label, std::size_t k)
{
  std::vector<double> d(label.size(), std::numeric_limits<double>::infinity());
  std::size_t source = std::size_t(-1);
  for(std::size_t v = 0; v < label.size(); ++v)
    if(label[v] == k && (source == std::size_t(-1) || f[v] > f[source])) source = v;
  std::vector<std::size_t> queue(1, source);
  d[source] = 0;
  for(std::size_t i = 0; i < queue.size(); ++i)
    for(const std::uint32_t* it = m.vertex_vertices.begin(queue[i]); it != m.vertex_vertices.end(queue[i]); ++it)
      if(label[*it] == k && d[*it] == std::numeric_limits<double>::infinity()) {
        d[*it] = d[queue[i]] + 1; queue.push_back(*it);
      }
  return d;
}

// Merges the cluster of smallest area that has a neighbour (and, if `below` > 0, an area
// under `below`) into the neighbour it shares the most mesh edges with (ties: the smaller
// neighbour area, then the smaller id); ids stay in [0, n-1). Returns false if there is no
// such cluster.
inline bool merge_smallest_cluster(const Indexed_mesh& m, const std::vector<double>& area,
                                   std::vector<std::size_t>& label, std::size_t n, double below)
{
  std::vector<double> ca(n, 0.0);
  for(std::size_t v = 0; v < label.size(); ++v) ca[label[v]] += area[v];
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> shared;
  for(const auto& e : m.edges) {
    const std::size_t a = label[e[0]], b = label[e[1]];
    if(a != b) { ++shared[std::make_pair(a, b)]; ++shared[std::make_pair(b, a)]; }
  }
  std::vector<char> has_neighbour(n, 0);
  for(const auto& s : shared) has_neighbour[s.first.first] = 1;
  std::size_t smallest = std::size_t(-1);
  for(std::size_t k = 0; k < n; ++k)
    if(has_neighbour[k] && (smallest == std::size_t(-1) || ca[k] < ca[smallest])) smallest = k;
  if(smallest == std::size_t(-1) || (below > 0 && !(ca[smallest] < below))) return false;
  std::size_t into = std::size_t(-1), best = 0;
  for(auto it = shared.lower_bound(std::make_pair(smallest, std::size_t(0)));
      it != shared.end() && it->first.first == smallest; ++it) {
    const std::size_t b = it->first.second;
    if(into == std::size_t(-1) || it->second > best
       || (it->second == best && (ca[b] < ca[into] || (ca[b] == ca[into] && b < into)))) {
      into = b; best = it->second;
    }
  }
  for(std::size_t& l : label) {
    if(l == smallest) l = into;
    if(l == n - 1) l = smallest; // the freed id takes the last one
  }
  return true;
}

struct Cluster_count_statistics
{
  std::size_t initial = 0;  // connected clusters before adjustment
  std::size_t splits = 0;
  std::size_t merges = 0;
};

// Brings the labelling `label` (the Reeb arcs) to exactly max(K, number of mesh components)
// connected clusters.
//
// Too few: K is apportioned among the clusters by area (largest remainders, at least one
// part each), and a cluster of p > 1 parts is cut into p slabs of equal area along level
// sets of mu (so the cuts are level sets, like the Reeb boundaries; inside a limb they cut
// across it), or of the hop distance from its highest-mu vertex if mu is constant over it;
// the connected pieces of a slab are clusters. If that still leaves fewer than K (slabs
// that mu cannot separate), the largest cluster that can be is halved, until there are K.
// Too many: the cluster of smallest area that has a neighbour is merged into the neighbour
// it shares the most mesh edges with (ties: the smaller neighbour area, then the smaller
// id). Repeated until there are K. Clusters of different mesh components are never
// adjacent, so no merge crosses components and each component keeps at least one cluster.
// Every cluster stays connected: a split yields connected pieces, a merge joins two
// adjacent connected sets.
inline Cluster_count_statistics adjust_cluster_count(const Indexed_mesh& m, const std::vector<double>& mu,
                                                     const std::vector<double>& area, std::size_t K,
                                                     std::vector<std::size_t>& label)
{
  Cluster_count_statistics stats;
  std::size_t n = make_clusters_connected(m, label);
  stats.initial = n;
  const std::size_t V = m.number_of_vertices();
  auto cluster_areas = [&](std::size_t count) {
    std::vector<double> a(count, 0.0);
    std::vector<std::size_t> size(count, 0);
    for(std::size_t v = 0; v < V; ++v) { a[label[v]] += area[v]; ++size[label[v]]; }
    return std::make_pair(a, size);
  };

  // Too few: K is apportioned among the clusters by area (largest remainders), and each
  // cluster given p > 1 parts is cut into p slabs of equal area along level sets of mu. An
  // apportionment depends on the areas smoothly, where splitting the largest cluster again
  // and again would hinge on near-ties between similar clusters (left and right limbs).
  if(n < K) {
    const auto as = cluster_areas(n);
    double total = 0;
    for(double a : as.first) total += a;
    std::vector<double> quota(n);
    std::vector<std::size_t> parts(n);
    std::size_t sum = 0;
    for(std::size_t k = 0; k < n; ++k) {
      quota[k] = double(K) * as.first[k] / total;
      parts[k] = (std::min)(as.second[k], (std::max)(std::size_t(1), std::size_t(std::floor(quota[k]))));
      sum += parts[k];
    }
    while(sum < K) {
      std::size_t best = std::size_t(-1);
      for(std::size_t k = 0; k < n; ++k)
        if(parts[k] < as.second[k] && (best == std::size_t(-1) || quota[k] - double(parts[k]) > quota[best] - double(parts[best])))
          best = k;
      if(best == std::size_t(-1)) break;
      ++parts[best]; ++sum;
    }
    while(sum > K) {
      std::size_t best = std::size_t(-1);
      for(std::size_t k = 0; k < n; ++k)
        if(parts[k] > 1 && (best == std::size_t(-1) || quota[k] - double(parts[k]) < quota[best] - double(parts[best])))
          best = k;
      if(best == std::size_t(-1)) break;
      --parts[best]; --sum;
    }
    std::size_t next = n;
    for(std::size_t k = 0; k < n; ++k) {
      if(parts[k] < 2) continue;
      if(split_cluster_at_quantiles(m, mu, area, label, k, parts[k], next) == 0) {
        const std::vector<double> hops = hops_within_cluster(m, mu, label, k);
        split_cluster_at_quantiles(m, hops, area, label, k, parts[k], next);
      }
      ++stats.splits;
    }
    n = next;
  }
  // Still too few (mu constant over clusters, slabs merged back): halve the largest cluster.
  while(n < K) {
    const auto as = cluster_areas(n);
    std::vector<std::size_t> order(n);
    for(std::size_t k = 0; k < n; ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return as.first[a] > as.first[b] || (as.first[a] == as.first[b] && a < b);
    });
    std::size_t added = 0;
    for(std::size_t k : order) {
      if(as.second[k] < 2) continue;
      std::size_t next = n;
      added = split_cluster_at_quantiles(m, mu, area, label, k, 2, next);
      if(added == 0) {
        const std::vector<double> hops = hops_within_cluster(m, mu, label, k);
        added = split_cluster_at_quantiles(m, hops, area, label, k, 2, next);
      }
      if(added > 0) break;
    }
    if(added == 0) break; // cannot happen while K <= V: a connected 2-vertex cluster splits by hops
    n += added;
    ++stats.splits;
  }

  const std::size_t target = (std::max)(K, m.number_of_components);
  while(n > target && merge_smallest_cluster(m, area, label, n, 0.0)) { --n; ++stats.merges; }
  renumber_clusters(label);
  return stats;
}

// After a relabelling of boundary bands (the concavity refinement), which can leave a
// cluster in pieces: each cluster keeps its piece of largest area (ties: the piece of
// smallest vertex), and every other piece joins the neighbouring cluster it shares the most
// edges with (a kept piece; strays that touch only strays wait for the next round), until
// each of the `n` clusters is connected again.
inline void restore_cluster_count(const Indexed_mesh& m, const std::vector<double>& area, std::size_t n,
                                  std::vector<std::size_t>& label)
{
  for(;;) {
    std::vector<std::size_t> piece = label;
    const std::size_t pieces = make_clusters_connected(m, piece);
    if(pieces <= n) break;
    std::vector<double> piece_area(pieces, 0.0);
    std::vector<std::size_t> cluster_of(pieces, 0), kept(n, std::size_t(-1));
    for(std::size_t v = 0; v < label.size(); ++v) { piece_area[piece[v]] += area[v]; cluster_of[piece[v]] = label[v]; }
    for(std::size_t p = 0; p < pieces; ++p) { // pieces are numbered by smallest vertex
      std::size_t& k = kept[cluster_of[p]];
      if(k == std::size_t(-1) || piece_area[p] > piece_area[k]) k = p;
    }
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> shared; // (stray piece, cluster)
    for(const auto& e : m.edges) {
      const std::size_t pa = piece[e[0]], pb = piece[e[1]];
      if(pa == pb) continue;
      // only towards kept pieces: two stray pieces next to each other would swap forever
      if(kept[cluster_of[pa]] != pa && kept[cluster_of[pb]] == pb) ++shared[std::make_pair(pa, label[e[1]])];
      if(kept[cluster_of[pb]] != pb && kept[cluster_of[pa]] == pa) ++shared[std::make_pair(pb, label[e[0]])];
    }
    std::vector<std::size_t> into(pieces, std::size_t(-1)), best(pieces, 0);
    for(const auto& s : shared)
      if(s.first.second != cluster_of[s.first.first] && s.second > best[s.first.first]) {
        best[s.first.first] = s.second; into[s.first.first] = s.first.second;
      }
    bool moved = false;
    for(std::size_t v = 0; v < label.size(); ++v)
      if(into[piece[v]] != std::size_t(-1)) { label[v] = into[piece[v]]; moved = true; }
    if(!moved) break; // cannot happen: on a connected component some stray piece touches a kept one
  }
}

/// \endcond

} // namespace internal
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_CLUSTER_COUNT_ADJUSTMENT_H
