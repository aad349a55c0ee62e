// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Boundary refinement of the segmentation by concavity (eq. 2 of Hachani et al.): a
// boundary between two clusters that is a level set mu = mu_c moves to the nearby level mu'
// whose level curve runs along a concave crease, the concavity of a curve being a low
// quantile of its K_min profile smoothed by a Gaussian along normalised arc length.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_BOUNDARY_REFINEMENT_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_BOUNDARY_REFINEMENT_H

#include <CGAL/Mesh_sequence_compression/internal/segmentation/segmentation_defaults.h>
#include <CGAL/Mesh_sequence_compression/internal/mesh/indexed_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
namespace internal {

/// \cond SKIP_IN_MANUAL

struct Concavity_refinement_options
{
  std::size_t steps = Segmentation_defaults::number_of_refinement_steps; // candidate levels on each side of mu_c
  double window = 0.5;          // half-width of the search window, in ranges of mu of the smaller cluster
  double sigma = Segmentation_defaults::concavity_smoothing;            // Gaussian width, in normalised arc length
  double quantile = 0.5;              // the profile's quantile taken as the curve's concavity (0: its minimum)
};

struct Concavity_refinement_result
{
  std::size_t boundaries = 0;        // boundaries between clusters that are level sets of mu
  std::size_t iterations = 0;        // candidate levels evaluated, over all boundaries
  std::size_t boundaries_moved = 0;
};

// The concavity of the level curve mu = level through the triangles of a region (all three
// vertices in the region): the longest chain of the level curve is the boundary profile
// c(t), t in [0, 1] its normalised arc length, K_min linearly interpolated along it and
// convolved with G_sigma(t) (circularly for a closed curve), and the arc-length weighted
// `quantile` of the result. Eq. 2 takes the minimum of the smoothed profile (`quantile` 0);
// the default, the median, asks half the curve to be that concave, which a level curve
// merely touching a crease at one end is not. Both find the crease of the test shape; on
// Dance at K = 30 the minimum moved 4 boundaries and the median 1, and two poses agreed
// on 76 % and 83 % of the vertices (user manual). +infinity when the level misses the region.
class Concavity_energy
{
public:
  Concavity_energy(const Indexed_mesh& m, const std::vector<double>& mu, const std::vector<double>& kmin,
                   double sigma, double quantile)
    : m_(m), mu_(mu), kmin_(kmin), sigma_(sigma), quantile_(quantile), in_region_(m.number_of_vertices(), 0),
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

  // the length of the profile of the last call
  double length() const { return length_; }

  double operator()(double level)
  {
    const double none = std::numeric_limits<double>::infinity();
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
    length_ = 0;
    if(n < 3 || !(best_length > 0)) return none;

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
    // the smoothed profile, then its arc-length weighted quantile
    std::vector<std::pair<double, double> > smoothed(n); // (value, weight)
    for(std::size_t i = 0; i < n; ++i) {
      double num = 0, den = 0;
      for(std::size_t j = 0; j < n; ++j) {
        double dt = std::abs(pos[i] - pos[j]) / best_length;
        if(best_closed) dt = (std::min)(dt, 1 - dt);
        const double w = std::exp(-0.5 * dt * dt / (sigma_ * sigma_)) * weight[j];
        num += w * curvature[best_chain[j]];
        den += w;
      }
      smoothed[i] = std::make_pair(den > 0 ? num / den : curvature[best_chain[i]], weight[i]);
    }
    std::sort(smoothed.begin(), smoothed.end());
    double total = 0;
    for(const auto& s : smoothed) total += s.second;
    double acc = 0;
    for(const auto& s : smoothed) {
      acc += s.second;
      if(acc >= quantile_ * total) { length_ = best_length; return s.first; }
    }
    length_ = best_length;
    return smoothed.back().first;
  }

private:
  const Indexed_mesh& m_;
  const std::vector<double>& mu_;
  const std::vector<double>& kmin_;
  double sigma_, quantile_, length_ = 0;
  std::vector<char> in_region_;
  std::vector<std::size_t> region_, triangles_, slot_of_edge_;
};

// Moves the boundaries of the clusters `label` (connected, ids in [0, n)) to concave creases.
//
// A boundary between clusters A and B is refined when it is a level set of mu: at least
// 90 % of its mesh edges rise from the same side (A, say) to the other (boundaries drawn by
// the Reeb graph and by the slabs of the adjustment to K are; one left by a merge may not
// be). Its level mu_c is the median of the midpoints of those edges.
//
// The boundary region R: vertices of A or B with mu in [mu_c - 5d/4, mu_c + 5d/4], connected
// to the boundary; d = `window` times the smaller of the two clusters' ranges of mu. (Final
// boundaries end where three clusters meet, so R may touch a third cluster; only A and B
// are relabelled.) Candidate levels mu_c + j h, h = d / steps,
// |j| <= steps, each an iteration; the most concave one is taken (energies within 1 % of
// their spread over the candidates tie, and the nearest to mu_c wins) if it is a crease:
// more concave than mu_c by more than that tolerance, and with a concavity below -2 pi / L,
// L the length of its profile, i.e. the surface bends inwards across the curve more sharply
// than the curve turns around the limb (a cylinder of radius r has L = 2 pi r). A boundary
// with no crease within reach keeps its place: moving boundaries onto mere shallow concavities
// made E after this step alone worse on Cow and Horse, and made the partition depend on the
// pose and on the rounding of the input (see the user manual). The vertices of R are relabelled: A below mu', B from mu' up; a piece
// this cuts off a cluster is given back by restore_cluster_count().
inline Concavity_refinement_result
refine_boundaries_by_concavity(const Indexed_mesh& m, const std::vector<double>& mu, const std::vector<double>& kmin,
                               std::vector<std::size_t>& label, std::size_t n,
                               const Concavity_refinement_options& opt = Concavity_refinement_options())
{
  Concavity_refinement_result result;
  if(opt.steps == 0) return result;
  Concavity_energy energy(m, mu, kmin, opt.sigma, opt.quantile);
  const std::size_t V = m.number_of_vertices();
  std::vector<std::size_t> stamp(V, std::size_t(-1));
  std::size_t stamp_counter = 0;

  // the boundaries, as pairs of clusters in increasing order
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> pairs;
  for(const auto& e : m.edges) {
    const std::size_t a = label[e[0]], b = label[e[1]];
    if(a != b) ++pairs[std::make_pair((std::min)(a, b), (std::max)(a, b))];
  }
  std::vector<double> c_lo(n, std::numeric_limits<double>::infinity()), c_hi(n, -std::numeric_limits<double>::infinity());
  // the vertices each cluster has or had (filtered by the current label when read), so that
  // a boundary is found in time proportional to its two clusters, not to the mesh
  std::vector<std::vector<std::size_t> > members(n);
  for(std::size_t v = 0; v < V; ++v) {
    c_lo[label[v]] = (std::min)(c_lo[label[v]], mu[v]);
    c_hi[label[v]] = (std::max)(c_hi[label[v]], mu[v]);
    members[label[v]].push_back(v);
  }

  for(const auto& pair : pairs) {
    // the boundary as it is now (earlier moves may have changed it)
    std::size_t A = pair.first.first, B = pair.first.second;
    std::size_t rising = 0, falling = 0;
    std::vector<double> midpoints;
    std::vector<std::size_t> seeds;
    std::vector<std::size_t>& of_A = members[A];
    of_A.erase(std::remove_if(of_A.begin(), of_A.end(), [&](std::size_t v) { return label[v] != A; }), of_A.end());
    std::sort(of_A.begin(), of_A.end());
    of_A.erase(std::unique(of_A.begin(), of_A.end()), of_A.end());
    for(std::size_t u : of_A) {
      for(const std::uint32_t* it = m.vertex_vertices.begin(u); it != m.vertex_vertices.end(u); ++it) {
        const std::size_t w = *it; // an edge from u in A to w in B
        if(label[w] != B) continue;
        if(mu[u] < mu[w]) ++rising; else if(mu[u] > mu[w]) ++falling;
        midpoints.push_back(0.5 * (mu[u] + mu[w]));
        seeds.push_back(u); seeds.push_back(w);
      }
    }
    if(midpoints.empty()) continue;
    const std::size_t edges = midpoints.size();
    if(10 * rising >= 9 * edges) {}
    else if(10 * falling >= 9 * edges) std::swap(A, B); // A is the lower side
    else continue;
    ++result.boundaries;
    std::nth_element(midpoints.begin(), midpoints.begin() + std::ptrdiff_t(edges / 2), midpoints.end());
    const double c = midpoints[edges / 2];
    std::sort(seeds.begin(), seeds.end());
    seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());

    double d = opt.window * (std::min)(c_hi[A] - c_lo[A], c_hi[B] - c_lo[B]);
    if(!(d > 0)) continue;
    // the band of A and B around the boundary
    std::vector<std::size_t> region;
    const std::size_t tag = stamp_counter++;
    // (a margin of a quarter of d beyond the candidates keeps their level curves clear of
    // the band's edge, where the eigensolver's rounding of mu decides membership)
    const double band = 1.25 * d;
    for(std::size_t v : seeds)
      if(mu[v] >= c - band && mu[v] <= c + band) { stamp[v] = tag; region.push_back(v); }
    for(std::size_t i = 0; i < region.size(); ++i)
      for(const std::uint32_t* it = m.vertex_vertices.begin(region[i]); it != m.vertex_vertices.end(region[i]); ++it) {
        const std::size_t u = *it;
        if(stamp[u] == tag || (label[u] != A && label[u] != B) || mu[u] < c - band || mu[u] > c + band) continue;
        stamp[u] = tag;
        region.push_back(u);
      }
    std::sort(region.begin(), region.end());
    energy.set_region(region);
    const double h = d / double(opt.steps);
    const long S = long(opt.steps);
    // candidates in order of distance to mu_c: 0, -1, 1, -2, 2, ...
    struct Candidate { long j; double concavity, length; };
    std::vector<Candidate> candidates;
    double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
    for(long k = 0; k <= 2 * S; ++k) {
      const long j = (k % 2 == 0) ? k / 2 : -(k + 1) / 2;
      const double e = energy(c + double(j) * h);
      ++result.iterations;
      candidates.push_back({j, e, energy.length()});
      if(std::isfinite(e)) { lowest = (std::min)(lowest, e); highest = (std::max)(highest, e); }
    }
    if(!std::isfinite(lowest)) continue;
    // energies within 1 % of their spread are ties, won by the candidate nearest to mu_c: a
    // rounding of the input (another unit, another origin) must not flip the choice
    const double tie = 0.01 * (highest - lowest);
    const Candidate& best = *std::find_if(candidates.begin(), candidates.end(),
                                          [&](const Candidate& x) { return x.concavity <= lowest + tie; });
    if(best.j == 0 || !(best.concavity < -tie) || !(best.concavity < candidates.front().concavity - tie)
       || !(best.concavity * best.length < -2 * 3.14159265358979323846)) continue;
    const double level = c + double(best.j) * h;
    ++result.boundaries_moved;
    for(std::size_t v : region) {
      const std::size_t k = mu[v] < level ? A : B;
      if(label[v] != k) { label[v] = k; members[k].push_back(v); }
    }
  }
  return result;
}

/// \endcond

} // namespace internal
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_BOUNDARY_REFINEMENT_H
