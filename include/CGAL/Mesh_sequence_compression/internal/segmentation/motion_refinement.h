// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Motion-aware refinement of a segmentation when the animation frames are known: boundary
// vertices move to the neighbouring cluster whose affine motion predicts them best, which
// lowers the motion-compensation error E(Pi) of the partition.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_MOTION_REFINEMENT_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_MOTION_REFINEMENT_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/internal/support/affine_fit.h>
#include <CGAL/Mesh_sequence_compression/internal/mesh/indexed_mesh.h>
#include <CGAL/Mesh_sequence_compression/internal/segmentation/segmentation_defaults.h>

#include <CGAL/Union_find.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
namespace internal {

/// \cond SKIP_IN_MANUAL

struct Motion_refinement_result
{
  std::size_t iterations = 0;  // sweeps that moved at least one vertex
  std::size_t moves = 0;       // vertex moves, over all sweeps
  bool converged = false;      // the last sweep moved nothing
};

// Whether removing v from cluster k keeps cluster k connected, by a local sufficient test:
// the neighbours of v in k must be connected through the triangles around v (two of them
// are joined when they span a triangle with v). Then any path through v can go around it.
inline bool removal_keeps_connected(const Indexed_mesh& m, const std::vector<std::size_t>& label, std::size_t v,
                                    std::size_t k, std::vector<std::size_t>& local)
{
  typedef CGAL::Union_find<std::size_t> Union_find;
  local.clear();
  for(const std::uint32_t* it = m.vertex_vertices.begin(v); it != m.vertex_vertices.end(v); ++it)
    if(label[*it] == k) local.push_back(*it);
  if(local.size() <= 1) return true;
  Union_find uf;
  std::vector<Union_find::handle> set_of(local.size());
  for(std::size_t i = 0; i < local.size(); ++i) set_of[i] = uf.make_set(i);
  auto position = [&](std::size_t u) {
    for(std::size_t i = 0; i < local.size(); ++i) if(local[i] == u) return i;
    return std::size_t(-1);
  };
  for(const std::size_t* it = m.vertex_triangles.row_begin(v); it != m.vertex_triangles.row_end(v); ++it) {
    const auto& t = m.triangles[*it];
    std::size_t p[2]; int n = 0;
    for(int i = 0; i < 3; ++i)
      if(t[i] != v && label[t[i]] == k) p[n++] = position(t[i]);
    if(n == 2) uf.unify_sets(set_of[p[0]], set_of[p[1]]);
  }
  return uf.number_of_sets() == 1;
}

// Lloyd-like descent on E(Pi) with the number of clusters fixed. Each sweep: fit the
// least-squares affine map of every cluster for every frame (eq. 3, reference = frame 0);
// then visit the vertices in index order and move a boundary vertex to the adjacent cluster
// whose maps give it the smallest error sum_i |A_i^k x_0 - x_i|^2, when that is smaller than
// its current cluster's, the current cluster keeps at least `min_cluster_size` vertices and
// stays connected (local test above). At fixed maps every move lowers the error, and
// refitting does not raise it, so E(Pi) never increases; sweeps stop when none moves or
// after `max_iterations`.
inline Motion_refinement_result refine_by_motion(const Indexed_mesh& m, const Mesh_sequence& seq,
                                                 std::vector<std::size_t>& label, std::size_t number_of_clusters,
                                                 std::size_t max_iterations = Segmentation_defaults::max_motion_iterations,
                                                 std::size_t min_cluster_size = 4)
{
  Motion_refinement_result result;
  const std::size_t V = m.number_of_vertices(), F = seq.number_of_frames(), K = number_of_clusters;
  if(F < 2 || K < 2) { result.converged = true; return result; }
  const double* x0 = seq.frame(0);
  std::vector<Affine_matrix, Eigen::aligned_allocator<Affine_matrix> > maps(K * F);
  std::vector<std::size_t> size(K, 0);
  std::vector<std::size_t> local, candidates;
  auto cost = [&](std::size_t v, std::size_t k) {
    const Eigen::Vector3d x(x0[3 * v], x0[3 * v + 1], x0[3 * v + 2]);
    double s = 0;
    for(std::size_t f = 0; f < F; ++f) {
      const Affine_matrix& a = maps[k * F + f];
      const double* y = seq.frame(f) + 3 * v;
      const Eigen::Vector3d r = a.leftCols<3>() * x + a.col(3) - Eigen::Vector3d(y[0], y[1], y[2]);
      s += r.squaredNorm();
    }
    return s;
  };
  for(std::size_t sweep = 0; sweep < max_iterations; ++sweep) {
    std::vector<std::vector<std::size_t> > members(K);
    for(std::size_t v = 0; v < V; ++v) members[label[v]].push_back(v);
    for(std::size_t k = 0; k < K; ++k) {
      size[k] = members[k].size();
      const Affine_fitter fitter(x0, members[k]);
      for(std::size_t f = 0; f < F; ++f) maps[k * F + f] = fitter.fit(seq.frame(f));
    }
    std::size_t moved = 0;
    for(std::size_t v = 0; v < V; ++v) {
      const std::size_t k = label[v];
      candidates.clear();
      for(const std::uint32_t* it = m.vertex_vertices.begin(v); it != m.vertex_vertices.end(v); ++it)
        if(label[*it] != k && std::find(candidates.begin(), candidates.end(), label[*it]) == candidates.end())
          candidates.push_back(label[*it]);
      if(candidates.empty() || size[k] <= min_cluster_size) continue;
      std::sort(candidates.begin(), candidates.end());
      const double own = cost(v, k);
      double best = own * (1 - 1e-9);
      std::size_t into = k;
      for(std::size_t c : candidates) {
        const double e = cost(v, c);
        if(e < best) { best = e; into = c; }
      }
      if(into == k || !removal_keeps_connected(m, label, v, k, local)) continue;
      label[v] = into;
      --size[k]; ++size[into];
      ++moved;
    }
    result.moves += moved;
    if(moved == 0) { result.converged = true; break; }
    ++result.iterations;
  }
  return result;
}

/// \endcond

} // namespace internal
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_MOTION_REFINEMENT_H
