// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Boundary refinement of the Reeb-graph segmentation by concavity (eq. 2 of Hachani et
// al.): each boundary between two Reeb nodes is a level set mu = mu_c; it is moved to a
// nearby level mu' whose level curve runs along the most concave part of the surface, the
// concavity of a curve being the arc-length mean of its K_min profile (smoothed by a
// Gaussian along normalised arc length first, which leaves a mean unchanged).

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_BOUNDARY_REFINEMENT_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_BOUNDARY_REFINEMENT_H

#include <CGAL/Mesh_sequence_compression/internal/segmentation/reeb_graph_construction.h>
#include <CGAL/Mesh_sequence_compression/internal/segmentation/segmentation_defaults.h>
#include <CGAL/Mesh_sequence_compression/internal/mesh/indexed_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
namespace internal {

/// \cond SKIP_IN_MANUAL

struct Concavity_refinement_options
{
  std::size_t steps = Segmentation_defaults::number_of_refinement_steps; // candidate levels on each side of mu_c
  double window = 0.5;          // half-width of the search window, in widths of the narrower node
  double sigma = Segmentation_defaults::concavity_smoothing;            // Gaussian width, in normalised arc length
  std::size_t max_shrinks = 4;  // window halvings allowed to isolate a boundary
};

struct Concavity_refinement_result
{
  std::size_t iterations = 0;        // descent steps, summed over the boundaries
  std::size_t boundaries_moved = 0;
  std::vector<double> refined_value; // per Reeb edge: the level it ended at (mu_c if unmoved)
};

// E_concave(mu') of one boundary region: the level curve mu = mu' through the triangles
// of `region` (all three vertices in the region), the longest of its chains as the
// boundary profile c(t), t in [0, 1] its normalised arc length, K_min linearly
// interpolated along it, convolved with G_sigma(t) (circularly for a closed curve), and
// the mean of the result over t. +infinity when the level misses the region.
// The paper's "min" of eq. 2 is read as the minimisation over mu'; we also tried the
// minimum over t of the smoothed profile (one deep concave spot suffices), which made the
// motion-compensation error E worse than no refinement on Cow and Dance, whereas the mean
// (a concavity that runs around the limb) lowered it on Cow and left Dance unchanged.
class Concavity_energy
{
public:
  Concavity_energy(const Indexed_mesh& m, const std::vector<double>& mu, const std::vector<double>& kmin,
                   double sigma)
    : m_(m), mu_(mu), kmin_(kmin), sigma_(sigma), in_region_(m.number_of_vertices(), 0),
      slot_of_edge_(m.edges.size(), std::size_t(-1))
  {}

  void set_region(const std::vector<std::size_t>& region)
  {
    for(std::size_t v : region_) in_region_[v] = 0;
    region_ = region;
    for(std::size_t v : region_) in_region_[v] = 1;
    triangles_.clear();
    for(std::size_t v : region_)
      for(const std::size_t* it = m_.vertex_triangles.row_begin(v); it != m_.vertex_triangles.row_end(v); ++it) {
        const auto& t = m_.triangles[*it];
        if(in_region_[t[0]] && in_region_[t[1]] && in_region_[t[2]] && v == (std::min)({t[0], t[1], t[2]}))
          triangles_.push_back(*it);
      }
    std::sort(triangles_.begin(), triangles_.end());
  }

  double operator()(double level)
  {
    // segments of the level curve, one per crossed triangle, between crossed edges
    std::vector<std::size_t> crossed; // edges
    std::vector<std::array<std::size_t, 2> > segments; // slots of crossed edges
    auto slot = [&](std::size_t e) {
      if(slot_of_edge_[e] == std::size_t(-1)) { slot_of_edge_[e] = crossed.size(); crossed.push_back(e); }
      return slot_of_edge_[e];
    };
    for(std::size_t t : triangles_) {
      std::size_t ends[2]; int n = 0;
      for(int i = 0; i < 3; ++i) {
        const std::size_t e = m_.triangle_edges[t][i];
        const bool a = mu_[m_.edges[e][0]] >= level, b = mu_[m_.edges[e][1]] >= level;
        if(a != b && n < 2) ends[n++] = slot(e);
      }
      if(n == 2) segments.push_back({{ends[0], ends[1]}});
    }
    const std::size_t P = crossed.size();
    std::vector<std::array<double, 3> > point(P);
    std::vector<double> curvature(P);
    for(std::size_t i = 0; i < P; ++i) {
      const std::size_t u = m_.edges[crossed[i]][0], v = m_.edges[crossed[i]][1];
      const double s = (level - mu_[u]) / (mu_[v] - mu_[u]);
      for(int a = 0; a < 3; ++a) point[i][a] = (1 - s) * m_.points[u][a] + s * m_.points[v][a];
      curvature[i] = (1 - s) * kmin_[u] + s * kmin_[v];
    }
    for(std::size_t e : crossed) slot_of_edge_[e] = std::size_t(-1);

    // chains: each crossed edge ends at most two segments on a manifold
    std::vector<std::vector<std::size_t> > at(P);
    for(std::size_t s = 0; s < segments.size(); ++s) { at[segments[s][0]].push_back(s); at[segments[s][1]].push_back(s); }
    std::vector<char> used(segments.size(), 0);
    std::vector<std::size_t> best_chain; double best_length = 0; bool best_closed = false;
    auto walk = [&](std::size_t start_segment, std::size_t start_point) {
      std::vector<std::size_t> chain(1, start_point);
      std::size_t s = start_segment, p = start_point;
      bool closed = false;
      while(true) {
        used[s] = 1;
        p = segments[s][0] == p ? segments[s][1] : segments[s][0];
        if(p == start_point) { closed = true; break; }
        chain.push_back(p);
        std::size_t next = std::size_t(-1);
        for(std::size_t t : at[p]) if(!used[t]) { next = t; break; }
        if(next == std::size_t(-1)) break;
        s = next;
      }
      double length = 0;
      for(std::size_t i = 0; i + 1 < chain.size(); ++i) length += Indexed_mesh::distance(point[chain[i]], point[chain[i + 1]]);
      if(closed && chain.size() > 1) length += Indexed_mesh::distance(point[chain.back()], point[chain.front()]);
      if(length > best_length) { best_length = length; best_chain = chain; best_closed = closed; }
    };
    for(std::size_t p = 0; p < P; ++p) // open chains first, from an end
      if(at[p].size() == 1 && !used[at[p][0]]) walk(at[p][0], p);
    for(std::size_t s = 0; s < segments.size(); ++s)
      if(!used[s]) walk(s, segments[s][0]);
    const std::size_t n = best_chain.size();
    if(n < 3 || !(best_length > 0)) return std::numeric_limits<double>::infinity();

    // arc length positions and lengths attached to each point (half of each side)
    std::vector<double> pos(n, 0.0), weight(n, 0.0);
    for(std::size_t i = 1; i < n; ++i) {
      const double d = Indexed_mesh::distance(point[best_chain[i - 1]], point[best_chain[i]]);
      pos[i] = pos[i - 1] + d;
      weight[i - 1] += d / 2; weight[i] += d / 2;
    }
    if(best_closed) {
      const double d = Indexed_mesh::distance(point[best_chain[n - 1]], point[best_chain[0]]);
      weight[n - 1] += d / 2; weight[0] += d / 2;
    }
    double energy = 0;
    for(std::size_t i = 0; i < n; ++i) {
      double num = 0, den = 0;
      for(std::size_t j = 0; j < n; ++j) {
        double dt = std::abs(pos[i] - pos[j]) / best_length;
        if(best_closed) dt = (std::min)(dt, 1 - dt);
        const double w = std::exp(-0.5 * dt * dt / (sigma_ * sigma_)) * weight[j];
        num += w * curvature[best_chain[j]];
        den += w;
      }
      if(den > 0) energy += weight[i] * (num / den) / best_length;
    }
    return energy;
  }

private:
  const Indexed_mesh& m_;
  const std::vector<double>& mu_;
  const std::vector<double>& kmin_;
  double sigma_;
  std::vector<char> in_region_;
  std::vector<std::size_t> region_, triangles_, slot_of_edge_;
};

// Moves each boundary of `label` (initially the Reeb nodes) between the nodes of a Reeb
// edge (A below, B above, at level mu_c).
//
// The boundary region R: vertices labelled A or B, with mu within [mu_c - d, mu_c + d],
// connected to the A-B interface; d = `window` times the narrower node's interval width.
// A region touching a third label would let a move disturb another boundary: d is halved
// (up to `max_shrinks` times) and the boundary left alone if that does not isolate it.
// Candidate levels mu_c + j h, h = d / steps, |j| <= steps. Starting at j = 0, the search
// steps to the neighbouring candidate of lower energy while one is lower (a descent to
// the local minimum of E_concave nearest to mu_c, which is what the paper asks: the optimum
// near the critical value). Each step is an iteration.
// (E is the mean concavity, so lower is more concave.) The vertices of R are then
// relabelled: A below mu', B from mu' up.
inline Concavity_refinement_result
refine_boundaries_by_concavity(const Indexed_mesh& m, const std::vector<double>& mu,
                               const std::vector<double>& kmin, const Reeb_construction& graph,
                               std::vector<std::size_t>& label,
                               const Concavity_refinement_options& opt = Concavity_refinement_options())
{
  Concavity_refinement_result result;
  Concavity_energy energy(m, mu, kmin, opt.sigma);
  const std::size_t V = m.number_of_vertices();
  std::vector<std::size_t> stamp(V, std::size_t(-1));
  for(std::size_t e = 0; e < graph.edges.size(); ++e) {
    const auto& edge = graph.edges[e];
    const std::size_t A = edge.lower, B = edge.upper;
    const double c = edge.critical_value;
    result.refined_value.push_back(c);
    const double width = (std::min)(graph.nodes[A].mu_max - graph.nodes[A].mu_min,
                                     graph.nodes[B].mu_max - graph.nodes[B].mu_min);
    std::vector<std::size_t> seeds;
    for(std::size_t v = 0; v < V; ++v) {
      if(label[v] != A && label[v] != B) continue;
      const std::size_t other = label[v] == A ? B : A;
      for(const std::uint32_t* it = m.vertex_vertices.begin(v); it != m.vertex_vertices.end(v); ++it)
        if(label[*it] == other) { seeds.push_back(v); break; }
    }
    if(seeds.empty()) continue;
    double d = opt.window * width;
    std::vector<std::size_t> region;
    bool isolated = false;
    for(std::size_t shrink = 0; shrink <= opt.max_shrinks && !isolated; ++shrink, d /= 2) {
      const std::size_t tag = e * (opt.max_shrinks + 1) + shrink;
      region.clear();
      for(std::size_t v : seeds) { stamp[v] = tag; region.push_back(v); }
      for(std::size_t i = 0; i < region.size(); ++i)
        for(const std::uint32_t* it = m.vertex_vertices.begin(region[i]); it != m.vertex_vertices.end(region[i]); ++it) {
          const std::size_t u = *it;
          if(stamp[u] == tag || (label[u] != A && label[u] != B) || mu[u] < c - d || mu[u] > c + d) continue;
          stamp[u] = tag;
          region.push_back(u);
        }
      isolated = true;
      for(std::size_t v : region) {
        for(const std::uint32_t* it = m.vertex_vertices.begin(v); it != m.vertex_vertices.end(v); ++it)
          if(label[*it] != A && label[*it] != B) { isolated = false; break; }
        if(!isolated) break;
      }
      if(isolated) break;
    }
    if(!isolated || !(d > 0) || opt.steps == 0) continue; // no candidate level besides mu_c
    std::sort(region.begin(), region.end());
    energy.set_region(region);
    const double h = d / double(opt.steps);
    const long S = long(opt.steps);
    long j = 0;
    double current = energy(c);
    if(!std::isfinite(current)) continue;
    int direction = 0;
    {
      const double down = energy(c - h), up = energy(c + h);
      if(down < current && down <= up) direction = -1;
      else if(up < current) direction = 1;
    }
    if(direction != 0) {
      while(std::abs(j + direction) <= S) {
        const double next = energy(c + double(j + direction) * h);
        if(!(next < current)) break;
        current = next;
        j += direction;
        ++result.iterations;
      }
    }
    if(j == 0) continue;
    const double level = c + double(j) * h;
    result.refined_value.back() = level;
    ++result.boundaries_moved;
    for(std::size_t v : region) label[v] = mu[v] < level ? A : B;
  }
  return result;
}

/// \endcond

} // namespace internal
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_BOUNDARY_REFINEMENT_H
