// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Error and rate measures of animated meshes, defined as in the field (the KG error in its
// consensus form, see kg_error()); tests and benchmarks depend on these exact definitions.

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
#include <string>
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

} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_METRICS_H
