// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Error and rate measures of animated meshes, defined as in the field (the KG error in its
// consensus form, see kg_error(); STED, see Sted_evaluator); tests and benchmarks depend on
// these exact definitions.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_METRICS_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_METRICS_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/support/affine_fit.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {

/// \cond SKIP_IN_MANUAL
namespace internal {
inline void check_comparable(const Mesh_sequence& a, const Mesh_sequence& b)
{
  if(a.number_of_vertices() != b.number_of_vertices() || a.number_of_frames() != b.number_of_frames())
    throw Invalid_input_error("metrics: sequences differ in size (" + std::to_string(a.number_of_vertices())
                              + " vertices x " + std::to_string(a.number_of_frames()) + " frames vs "
                              + std::to_string(b.number_of_vertices()) + " x "
                              + std::to_string(b.number_of_frames()) + ")");
  if(a.number_of_frames() == 0 || a.number_of_vertices() == 0)
    throw Invalid_input_error("metrics: the sequences have no frame or no vertex");
}
} // namespace internal
/// \endcond

/// \ingroup PkgMeshSequenceCompressionRef
/// returns the diagonal length of the axis-aligned bounding box of frame `f` of `seq`.
/// \pre `f < seq.number_of_frames()` and `seq.number_of_vertices() > 0`
inline double bounding_box_diagonal(const Mesh_sequence& seq, std::size_t f = 0)
{
  CGAL_precondition(f < seq.number_of_frames() && seq.number_of_vertices() > 0);
  std::array<double, 3> lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  const double* p = seq.frame(f);
  for(std::size_t i = 0; i < 3 * seq.number_of_vertices(); ++i) {
    lo[i % 3] = (std::min)(lo[i % 3], p[i]);
    hi[i % 3] = (std::max)(hi[i % 3], p[i]);
  }
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1])
                   + (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

/// \ingroup PkgMeshSequenceCompressionRef
/// returns the KG error (Karni and Gotsman) of `decoded` against `original`, in percent:
/// \f$ 100\,\|A-\hat A\|_F / \|A-E(A)\|_F \f$, where \f$A\f$ is the \f$3V\times F\f$ matrix of
/// original positions, \f$\hat A\f$ the decoded one, and each column of \f$E(A)\f$ holds the
/// per-axis mean of that frame of the original (its centroid). One global ratio over the
/// whole sequence, not a mean of per-frame ratios.
/// \throws Invalid_input_error if the sequences differ in size or are empty, or if the
/// original does not move away from its centroids (the denominator is zero).
inline double kg_error(const Mesh_sequence& original, const Mesh_sequence& decoded)
{
  internal::check_comparable(original, decoded);
  const std::size_t V = original.number_of_vertices(), F = original.number_of_frames();
  double num = 0, den = 0;
  for(std::size_t f = 0; f < F; ++f) {
    const double* a = original.frame(f);
    const double* b = decoded.frame(f);
    double c[3] = {0, 0, 0};
    for(std::size_t v = 0; v < V; ++v)
      for(int k = 0; k < 3; ++k) c[k] += a[3 * v + k];
    for(int k = 0; k < 3; ++k) c[k] /= double(V);
    for(std::size_t v = 0; v < V; ++v)
      for(int k = 0; k < 3; ++k) {
        const double d = a[3 * v + k] - b[3 * v + k], e = a[3 * v + k] - c[k];
        num += d * d;
        den += e * e;
      }
  }
  if(!(den > 0))
    throw Invalid_input_error("kg_error: every frame of the original is a single point");
  return 100.0 * std::sqrt(num / den);
}

/// \ingroup PkgMeshSequenceCompressionRef
/// returns, for each frame, the root mean square vertex error
/// \f$\sqrt{\frac1V\sum_v\|x_v-\hat x_v\|^2}\f$.
/// \throws Invalid_input_error if the sequences differ in size or are empty.
inline std::vector<double> rmse_per_frame(const Mesh_sequence& original, const Mesh_sequence& decoded)
{
  internal::check_comparable(original, decoded);
  const std::size_t V = original.number_of_vertices(), F = original.number_of_frames();
  std::vector<double> out(F);
  for(std::size_t f = 0; f < F; ++f) {
    const double* a = original.frame(f);
    const double* b = decoded.frame(f);
    double s = 0;
    for(std::size_t i = 0; i < 3 * V; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
    out[f] = std::sqrt(s / double(V));
  }
  return out;
}

/// \ingroup PkgMeshSequenceCompressionRef
/// returns `rmse_per_frame()` divided by the bounding-box diagonal of frame 0 of `original`.
/// \throws Invalid_input_error as `rmse_per_frame()`, or if frame 0 is a single point.
inline std::vector<double> relative_rmse_per_frame(const Mesh_sequence& original, const Mesh_sequence& decoded)
{
  std::vector<double> out = rmse_per_frame(original, decoded);
  const double d = bounding_box_diagonal(original, 0);
  if(!(d > 0))
    throw Invalid_input_error("relative_rmse_per_frame: frame 0 has an empty bounding box");
  for(double& x : out) x /= d;
  return out;
}

/// \ingroup PkgMeshSequenceCompressionRef
/// returns the root mean square vertex error over the whole sequence,
/// \f$\sqrt{\frac1{VF}\sum_{f,v}\|x_v-\hat x_v\|^2}\f$.
inline double rmse(const Mesh_sequence& original, const Mesh_sequence& decoded)
{
  const std::vector<double> r = rmse_per_frame(original, decoded);
  double s = 0;
  for(double x : r) s += x * x;
  return std::sqrt(s / double(r.size()));
}

/// \ingroup PkgMeshSequenceCompressionRef
/// returns the largest Euclidean distance between a vertex and its decoded position, over
/// all vertices and frames.
/// \throws Invalid_input_error if the sequences differ in size or are empty.
inline double max_vertex_error(const Mesh_sequence& original, const Mesh_sequence& decoded)
{
  internal::check_comparable(original, decoded);
  const std::vector<double>& a = original.coordinates();
  const std::vector<double>& b = decoded.coordinates();
  double m = 0;
  for(std::size_t i = 0; i < a.size(); i += 3) {
    const double dx = a[i] - b[i], dy = a[i + 1] - b[i + 1], dz = a[i + 2] - b[i + 2];
    m = (std::max)(m, dx * dx + dy * dy + dz * dz);
  }
  return std::sqrt(m);
}

/// \ingroup PkgMeshSequenceCompressionRef
/// returns the rate in bits per vertex per frame, `total_bits / (V*F)`, every bit of the
/// stream (connectivity and frame 0 included) counted.
/// \pre `number_of_vertices > 0` and `number_of_frames > 0`
inline double bpvf(std::uint64_t total_bits, std::size_t number_of_vertices, std::size_t number_of_frames)
{
  CGAL_precondition(number_of_vertices > 0 && number_of_frames > 0);
  return double(total_bits) / (double(number_of_vertices) * double(number_of_frames));
}

/// \ingroup PkgMeshSequenceCompressionRef
/// returns the rate of the frames after the first: `(total_bits - frame0_bits) / (V*(F-1))`,
/// where `frame0_bits` counts the reference frame (its connectivity and geometry), as some
/// published results exclude the first frame.
/// \pre `number_of_vertices > 0`, `number_of_frames > 1` and `frame0_bits <= total_bits`
inline double bpvf_without_frame0(std::uint64_t total_bits, std::uint64_t frame0_bits,
                                  std::size_t number_of_vertices, std::size_t number_of_frames)
{
  CGAL_precondition(number_of_vertices > 0 && number_of_frames > 1 && frame0_bits <= total_bits);
  return double(total_bits - frame0_bits) / (double(number_of_vertices) * double(number_of_frames - 1));
}

/// \ingroup PkgMeshSequenceCompressionRef
/// returns the fraction of vertices on which two partitions of the same vertices agree once
/// their clusters are matched one to one, greedily by decreasing overlap (a lower bound on
/// the agreement of the best matching); 1 for the same partition up to the names of the
/// clusters. Used to compare the segmentations of one mesh in two poses.
/// \throws Invalid_input_error if the partitions differ in size or are empty.
inline double partition_agreement(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b)
{
  if(a.size() != b.size() || a.empty())
    throw Invalid_input_error("partition_agreement: partitions of " + std::to_string(a.size()) + " and "
                              + std::to_string(b.size()) + " vertices");
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> overlap;
  for(std::size_t v = 0; v < a.size(); ++v) ++overlap[std::make_pair(a[v], b[v])];
  std::vector<std::pair<std::size_t, std::pair<std::size_t, std::size_t> > > pairs;
  for(const auto& o : overlap) pairs.push_back(std::make_pair(o.second, o.first));
  std::sort(pairs.rbegin(), pairs.rend()); // largest overlap first, ties by the larger labels
  std::set<std::size_t> used_a, used_b;
  std::size_t agree = 0;
  for(const auto& p : pairs) {
    if(used_a.count(p.second.first) || used_b.count(p.second.second)) continue;
    used_a.insert(p.second.first);
    used_b.insert(p.second.second);
    agree += p.first;
  }
  return double(agree) / double(a.size());
}

/// \ingroup PkgMeshSequenceCompressionRef
/// returns the motion-compensation error \f$E(\Pi)\f$ of Hachani et al. for the vertex
/// partition `cluster_of_vertex` (cluster index by vertex index):
/// \f[ E(\Pi)=\frac{1}{V\,T\,D^2}\sum_{i=1}^{T}\sum_{k}\sum_{v\in\pi_k}\|\chi_i^v-A_i^k\chi_1^v\|^2, \f]
/// over all \f$T=F\f$ frames, \f$D\f$ the bounding-box diagonal of the first frame and
/// \f$A_i^k\f$ the least-squares affine map of cluster \f$k\f$ from the first frame to frame
/// \f$i\f$, fitted here (minimum-norm for degenerate clusters). Zero when every cluster
/// moves affinely.
/// \throws Invalid_input_error if the partition does not have one entry per vertex, or the
/// sequence has no frame or a single-point first frame.
inline double motion_compensation_error(const Mesh_sequence& seq, const std::vector<std::size_t>& cluster_of_vertex)
{
  const std::size_t V = seq.number_of_vertices(), F = seq.number_of_frames();
  if(cluster_of_vertex.size() != V)
    throw Invalid_input_error("motion_compensation_error: the partition has " + std::to_string(cluster_of_vertex.size())
                              + " entries for " + std::to_string(V) + " vertices");
  if(F == 0 || V == 0)
    throw Invalid_input_error("motion_compensation_error: the sequence has no frame or no vertex");
  const double D = bounding_box_diagonal(seq, 0);
  if(!(D > 0))
    throw Invalid_input_error("motion_compensation_error: the first frame has an empty bounding box");
  const std::size_t K = *std::max_element(cluster_of_vertex.begin(), cluster_of_vertex.end()) + 1;
  std::vector<std::vector<std::size_t> > members(K);
  for(std::size_t v = 0; v < V; ++v) members[cluster_of_vertex[v]].push_back(v);
  double sum = 0;
  for(std::size_t k = 0; k < K; ++k) {
    if(members[k].empty()) continue;
    const internal::Affine_fitter fitter(seq.frame(0), std::move(members[k]));
    for(std::size_t f = 0; f < F; ++f) sum += fitter.residual(seq.frame(f));
  }
  return sum / (double(V) * double(F) * D * D);
}

/// \ingroup PkgMeshSequenceCompressionRef
/// The parameters of STED (see `Sted_evaluator`). The defaults are those of the authors' own
/// STED tool (Váša's `STED.dll`, version 1.0.0.0, which prints the TVCG 2011 reference); the
/// text of the paper could not be consulted to confirm them.
struct Sted_parameters
{
  /// the radius, in topological rings, of the vertex set whose incident edges form the
  /// neighbourhood of a vertex (0: the edges of the vertex only). Default: 1.
  std::size_t neighbourhood_width = 1;
  /// the length in time of a temporal edge, in units of the diameter of frame 0 of the
  /// original (the largest distance between two of its vertices). Must be positive. Default: 0.0003.
  double frame_distance = 0.0003;
  /// the half-width `w`, in frames, of the window over which the original temporal edge
  /// lengths of a vertex are averaged: the temporal edge ending at frame `f` is divided by the
  /// mean original length of the temporal edges ending at frames `g`, `f - w < g <= f + w`
  /// (the tool's window, one frame longer ahead than behind). Must be positive. Default: 5.
  std::size_t speed_window = 5;
  /// the weight `c` of the temporal part in
  /// \f$\mathrm{STED}=\sqrt{\mathrm{STED}_s^2+c^2\,\mathrm{STED}_t^2}\f$. Default: 9.144e-5.
  double temporal_weight = 9.144e-5;
};

/// \ingroup PkgMeshSequenceCompressionRef
/// The value of STED and of its two parts (all dimensionless), as returned by `Sted_evaluator`.
struct Sted_value
{
  double spatial = 0;  ///< \f$\mathrm{STED}_s\f$: mean local deviation of the relative edge differences
  double temporal = 0; ///< \f$\mathrm{STED}_t\f$: mean relative temporal edge difference
  double combined = 0; ///< \f$\sqrt{\mathrm{STED}_s^2+c^2\,\mathrm{STED}_t^2}\f$, the STED error
};

/// \ingroup PkgMeshSequenceCompressionRef
///
/// Computes STED, the spatio-temporal edge difference of Váša and Skala ("A perception
/// correlated comparison method for dynamic meshes", IEEE TVCG 17(2):220-230, 2011), of
/// decoded versions of one original sequence. The constructor does everything that depends
/// on the original only (edges, neighbourhoods, original lengths and speeds), so that many
/// decoded versions are evaluated cheaply, in \f$O(F(E + \sum_v |N(v)|))\f$ each.
///
/// The definition follows the authors' STED tool (see `Sted_parameters`) term by term, with
/// \f$x_v^f\f$ the original and \f$\hat x_v^f\f$ the decoded position of vertex `v` in frame `f`:
/// - <b>Spatial part.</b> For each edge `e` of the connectivity and frame `f`, the relative
///   edge difference \f$ed(e,f)=(|e^f|-|\hat e^f|)/|e^f|\f$ with \f$|e^f|\f$ its original length.
///   The neighbourhood \f$N(v)\f$ of a vertex is the set of edges incident to the vertices
///   within `neighbourhood_width` rings of `v`. The local deviation \f$\sigma(v,f)\f$ is the
///   standard deviation of `ed` over \f$N(v)\f$ weighted by the original lengths:
///   \f$\mu=\sum w\,ed/\sum w\f$, \f$\sigma^2=\sum w\,(ed-\mu)^2/\sum w\f$, \f$w=|e^f|\f$.
///   \f$\mathrm{STED}_s=\frac1{VF}\sum_{f,v}\sigma(v,f)\f$.
/// - <b>Temporal part.</b> The temporal edge of `v` ending at frame \f$f\ge1\f$ has length
///   \f$l(v,f)=\sqrt{\|x_v^f-x_v^{f-1}\|^2/D^2+d_t^2}\f$, with `D` the diameter of frame 0 of
///   the original and \f$d_t\f$ = `frame_distance`; \f$\hat l\f$ is the same for the decoded
///   positions (still divided by the original's `D`). With \f$\bar l(v,f)\f$ the mean of
///   \f$l(v,g)\f$ over \f$1\le g\le F-1\f$, \f$f-w<g\le f+w\f$ (`w` = `speed_window`),
///   \f$\mathrm{STED}_t=\frac1{V(F-1)}\sum_{f\ge1,v}|\hat l(v,f)-l(v,f)|/\bar l(v,f)\f$,
///   and 0 for a single frame.
///
/// Properties: 0 for identical sequences; dimensionless and unchanged when both sequences are
/// scaled, rotated or translated alike; the spatial part is 0 when each decoded frame is a
/// similarity (rigid motion and uniform scaling) of the original frame. It is not symmetric:
/// lengths and weights come from the original.
///
/// Degenerate edges: an edge of zero original length in a frame has weight 0 and is ignored
/// in that frame (the tool's rule); a vertex whose whole neighbourhood has zero original length
/// in a frame contributes 0 to the sum (it is still counted in \f$VF\f$), as in the tool.
///
/// Sources: the paper's text could not be consulted here. The definitions and defaults were
/// read from the authors' own tool, `STED.dll` 1.0.0.0 (built by L. Váša; it prints "computes
/// the STED error according to Váša, L., Skala, V.: A perception correlated comparison method
/// for dynamic meshes, IEEE TVCG 17(2), 2011"), as redistributed in the public repository
/// github.com/navdeeps350/Cage-based-dynamic-mesh-compression (`STED_for_Mac/`): class
/// `STEDComparer`, properties `Width` = 1, `FrameDistance` = 0.0003, `SpeedWindowSize` = 5,
/// `WeightingConstant` = 9.144e-5, zero-length penalty 0, normaliser `1/maxDiag` from the
/// largest vertex distance of frame 0. Later compression papers report STED beside KG
/// (e.g. Váša, Marras, Hormann, Brunnett, "Compressing dynamic meshes with geometric
/// Laplacians", Eurographics 2014, which measures "STED and KG"). With these defaults the
/// temporal term weighs little: on Dance coded at 4 bpvf, \f$c\,\mathrm{STED}_t\approx10^{-6}\f$
/// against \f$\mathrm{STED}_s\approx0.03\f$.
class Sted_evaluator
{
public:
  /// precomputes, for `original`, everything STED needs.
  /// \throws Invalid_input_error if `original` has no frame, no vertex or no triangle, if its
  /// frame 0 is a single point, or if `frame_distance` or `speed_window` is not positive.
  explicit Sted_evaluator(const Mesh_sequence& original, const Sted_parameters& parameters = Sted_parameters())
    : p_(parameters), V_(original.number_of_vertices()), F_(original.number_of_frames()),
      triangles_(original.triangles().size()), original_(original.coordinates())
  {
    if(V_ == 0 || F_ == 0)
      throw Invalid_input_error("sted: the original has no frame or no vertex");
    if(!(p_.frame_distance > 0) || !std::isfinite(p_.frame_distance))
      throw Invalid_input_error("sted: frame_distance must be positive");
    if(p_.speed_window == 0)
      throw Invalid_input_error("sted: speed_window must be positive");
    if(!std::isfinite(p_.temporal_weight))
      throw Invalid_input_error("sted: temporal_weight must be finite");
    edges_ = edges_of(original.triangles());
    if(edges_.empty())
      throw Invalid_input_error("sted: the original has no triangle");
    build_neighbourhoods();
    diameter_ = diameter_of(original.frame(0));
    if(!(diameter_ > 0))
      throw Invalid_input_error("sted: frame 0 of the original is a single point");
    build_mean_speeds();
  }

  /// returns STED and its parts for `decoded` against the original.
  /// \throws Invalid_input_error if `decoded` differs from the original in its number of
  /// vertices or frames, or in its edges (the order and orientation of triangles may differ).
  Sted_value operator()(const Mesh_sequence& decoded) const
  {
    check(decoded);
    Sted_value r;
    r.spatial = spatial(decoded);
    r.temporal = temporal(decoded);
    r.combined = std::sqrt(r.spatial * r.spatial + p_.temporal_weight * p_.temporal_weight * r.temporal * r.temporal);
    return r;
  }

  /// returns the parameters.
  const Sted_parameters& parameters() const { return p_; }
  /// returns the number of edges of the connectivity.
  std::size_t number_of_edges() const { return edges_.size(); }
  /// returns the diameter `D` of frame 0 of the original, the unit of the temporal edges.
  double diameter() const { return diameter_; }
  /// returns the mean number of edges in a vertex's neighbourhood.
  double mean_neighbourhood_size() const { return double(nb_edges_.size()) / double(V_); }

private:
  typedef std::pair<std::size_t, std::size_t> Edge;

  static std::vector<Edge> edges_of(const std::vector<Mesh_sequence::Triangle>& triangles)
  {
    std::vector<Edge> e;
    e.reserve(3 * triangles.size());
    for(const auto& t : triangles)
      for(int i = 0; i < 3; ++i)
        e.emplace_back((std::min)(t[i], t[(i + 1) % 3]), (std::max)(t[i], t[(i + 1) % 3]));
    std::sort(e.begin(), e.end());
    e.erase(std::unique(e.begin(), e.end()), e.end());
    return e;
  }

  // N(v): the edges incident to the vertices within `neighbourhood_width` rings of v, as CSR.
  void build_neighbourhoods()
  {
    std::vector<std::vector<std::size_t> > vertex_edges(V_), vertex_vertices(V_);
    for(std::size_t i = 0; i < edges_.size(); ++i) {
      vertex_edges[edges_[i].first].push_back(i);
      vertex_edges[edges_[i].second].push_back(i);
      vertex_vertices[edges_[i].first].push_back(edges_[i].second);
      vertex_vertices[edges_[i].second].push_back(edges_[i].first);
    }
    nb_begin_.assign(1, 0);
    std::vector<std::size_t> ring_of(V_, std::size_t(-1)), edge_mark(edges_.size(), std::size_t(-1));
    std::vector<std::size_t> reached;
    for(std::size_t v = 0; v < V_; ++v) {
      reached.assign(1, v);
      ring_of[v] = v;
      for(std::size_t r = 0, begin = 0; r < p_.neighbourhood_width; ++r) {
        const std::size_t end = reached.size();
        for(std::size_t i = begin; i < end; ++i)
          for(std::size_t u : vertex_vertices[reached[i]])
            if(ring_of[u] != v) { ring_of[u] = v; reached.push_back(u); }
        begin = end;
      }
      for(std::size_t u : reached)
        for(std::size_t e : vertex_edges[u])
          if(edge_mark[e] != v) { edge_mark[e] = v; nb_edges_.push_back(e); }
      nb_begin_.push_back(nb_edges_.size());
    }
  }

  // The largest distance between two vertices (exact, quadratic: done once).
  double diameter_of(const double* p) const
  {
    double m = 0;
    for(std::size_t i = 0; i < V_; ++i)
      for(std::size_t j = i + 1; j < V_; ++j) {
        const double dx = p[3 * i] - p[3 * j], dy = p[3 * i + 1] - p[3 * j + 1], dz = p[3 * i + 2] - p[3 * j + 2];
        m = (std::max)(m, dx * dx + dy * dy + dz * dz);
      }
    return std::sqrt(m);
  }

  double temporal_length(const double* a, const double* b, std::size_t v) const
  {
    const double dx = a[3 * v] - b[3 * v], dy = a[3 * v + 1] - b[3 * v + 1], dz = a[3 * v + 2] - b[3 * v + 2];
    return std::sqrt((dx * dx + dy * dy + dz * dz) * inv_d2_ + p_.frame_distance * p_.frame_distance);
  }

  // 1 / mean original temporal edge length over the window, per (frame f >= 1, vertex).
  void build_mean_speeds()
  {
    inv_d2_ = 1.0 / (diameter_ * diameter_);
    if(F_ < 2) return;
    const std::size_t T = F_ - 1, w = p_.speed_window;
    std::vector<double> l(T * V_); // l[(g-1) V + v]
    for(std::size_t g = 1; g < F_; ++g)
      for(std::size_t v = 0; v < V_; ++v)
        l[(g - 1) * V_ + v] = temporal_length(frame(original_, g), frame(original_, g - 1), v);
    // Prefix sums over g make each window O(1).
    std::vector<double> prefix((T + 1) * V_, 0.0);
    for(std::size_t g = 1; g <= T; ++g)
      for(std::size_t v = 0; v < V_; ++v) prefix[g * V_ + v] = prefix[(g - 1) * V_ + v] + l[(g - 1) * V_ + v];
    inv_mean_speed_.resize(T * V_);
    for(std::size_t f = 1; f <= T; ++f) {
      const std::size_t lo = f > w ? f - w : 0, hi = (std::min)(T, f + w); // g in (lo, hi]
      for(std::size_t v = 0; v < V_; ++v)
        inv_mean_speed_[(f - 1) * V_ + v] = double(hi - lo) / (prefix[hi * V_ + v] - prefix[lo * V_ + v]);
    }
  }

  const double* frame(const std::vector<double>& xyz, std::size_t f) const { return xyz.data() + 3 * V_ * f; }

  void check(const Mesh_sequence& decoded) const
  {
    if(decoded.number_of_vertices() != V_ || decoded.number_of_frames() != F_)
      throw Invalid_input_error("sted: sequences differ in size (" + std::to_string(V_) + " vertices x "
                                + std::to_string(F_) + " frames vs " + std::to_string(decoded.number_of_vertices())
                                + " x " + std::to_string(decoded.number_of_frames()) + ")");
    if(decoded.triangles().size() != triangles_ || edges_of(decoded.triangles()) != edges_)
      throw Invalid_input_error("sted: the decoded sequence's connectivity differs from the original's");
  }

  double spatial(const Mesh_sequence& decoded) const
  {
    const std::size_t E = edges_.size();
    std::vector<double> w(E), ed(E);
    double sum = 0;
    for(std::size_t f = 0; f < F_; ++f) {
      const double* a = frame(original_, f);
      const double* b = decoded.frame(f);
      for(std::size_t i = 0; i < E; ++i) {
        const std::size_t u = edges_[i].first, v = edges_[i].second;
        const double l = std::sqrt(sq(a[3 * u] - a[3 * v]) + sq(a[3 * u + 1] - a[3 * v + 1]) + sq(a[3 * u + 2] - a[3 * v + 2]));
        const double m = std::sqrt(sq(b[3 * u] - b[3 * v]) + sq(b[3 * u + 1] - b[3 * v + 1]) + sq(b[3 * u + 2] - b[3 * v + 2]));
        w[i] = l;
        ed[i] = l > 0 ? (l - m) / l : 0.0;
      }
      for(std::size_t v = 0; v < V_; ++v) {
        double sw = 0, swe = 0;
        for(std::size_t k = nb_begin_[v]; k < nb_begin_[v + 1]; ++k) {
          sw += w[nb_edges_[k]];
          swe += w[nb_edges_[k]] * ed[nb_edges_[k]];
        }
        if(!(sw > 0)) continue;
        const double mean = swe / sw;
        double var = 0;
        for(std::size_t k = nb_begin_[v]; k < nb_begin_[v + 1]; ++k) var += w[nb_edges_[k]] * sq(ed[nb_edges_[k]] - mean);
        sum += std::sqrt(var / sw);
      }
    }
    return sum / (double(V_) * double(F_));
  }

  double temporal(const Mesh_sequence& decoded) const
  {
    if(F_ < 2) return 0;
    const std::vector<double>& b = decoded.coordinates();
    double sum = 0;
    for(std::size_t f = 1; f < F_; ++f) {
      const double* s = inv_mean_speed_.data() + (f - 1) * V_;
      for(std::size_t v = 0; v < V_; ++v) {
        const double l = temporal_length(frame(original_, f), frame(original_, f - 1), v);
        const double m = temporal_length(frame(b, f), frame(b, f - 1), v);
        sum += std::abs(m - l) * s[v];
      }
    }
    return sum / (double(V_) * double(F_ - 1));
  }

  static double sq(double x) { return x * x; }

  Sted_parameters p_;
  std::size_t V_, F_, triangles_;
  std::vector<double> original_;
  std::vector<Edge> edges_;
  std::vector<std::size_t> nb_begin_, nb_edges_;
  double diameter_ = 0, inv_d2_ = 0;
  std::vector<double> inv_mean_speed_;
};

/// \ingroup PkgMeshSequenceCompressionRef
/// returns the STED error of `decoded` against `original` (the `combined` value of
/// `Sted_evaluator`), dimensionless. For many decoded versions of one original, construct a
/// `Sted_evaluator` once instead.
/// \throws Invalid_input_error as `Sted_evaluator`'s constructor and call operator.
inline double sted(const Mesh_sequence& original, const Mesh_sequence& decoded,
                   const Sted_parameters& parameters = Sted_parameters())
{
  return Sted_evaluator(original, parameters)(decoded).combined;
}

} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_METRICS_H
