// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The encoder's choice of the coding axes (internal/stream_format/principal_axes.h): the principal
// axes of the motion. Every step is equivariant under a rotation R of the input (the axes of
// R x are R times the axes of x), so a rotated animation is coded in the same axes and gives
// the same stream up to rounding; scale and translation drop out as well.
//
// - The motion's scatter: C1 = sum over frames f >= 1 and vertices v of (d - mean_f d)(...)^T,
//   with d = x_f(v) - x_0(v): the displacements, without each frame's mean translation.
// - Ties are broken by frame 0's centred scatter C0: the axes are the eigenvectors of
//   C1 / tr C1 + 2^-10 C0 / tr C0 (a static sequence: of C0). The small weight keeps the
//   motion's axes where they are well defined, and orders those the motion leaves equal.
// - Order: by decreasing eigenvalue. If the eigenvalues all agree (to 1e-6 of the largest),
//   no axis is preferred and the input's own are kept.
// - Signs: axis j points where frame 0's centred positions are skewed (third moment, when its
//   normalised value exceeds 1e-3), else towards the first vertex, in index order, whose
//   projection exceeds half the RMS; then the last axis is flipped if needed for a rotation.
// Where two eigenvalues agree, the axes within their plane are the eigensolver's choice and a
// rotated input may be coded in other axes (the codec then depends on the orientation as an
// axis-aligned codec does).

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_PRINCIPAL_AXES_FITTING_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_PRINCIPAL_AXES_FITTING_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/principal_axes.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// The unit quaternion of a rotation matrix (Shepperd's method: the largest of the four
/// candidate components is computed first, for accuracy).
inline std::array<double, 4> rotation_quaternion(const Eigen::Matrix3d& m)
{
  const double t = m.trace();
  std::array<double, 4> q;
  if(t >= m(0, 0) && t >= m(1, 1) && t >= m(2, 2)) {
    const double r = std::sqrt(1 + t), s = 0.5 / r;
    q = {{0.5 * r, (m(2, 1) - m(1, 2)) * s, (m(0, 2) - m(2, 0)) * s, (m(1, 0) - m(0, 1)) * s}};
  } else if(m(0, 0) >= m(1, 1) && m(0, 0) >= m(2, 2)) {
    const double r = std::sqrt(1 + m(0, 0) - m(1, 1) - m(2, 2)), s = 0.5 / r;
    q = {{(m(2, 1) - m(1, 2)) * s, 0.5 * r, (m(0, 1) + m(1, 0)) * s, (m(0, 2) + m(2, 0)) * s}};
  } else if(m(1, 1) >= m(2, 2)) {
    const double r = std::sqrt(1 - m(0, 0) + m(1, 1) - m(2, 2)), s = 0.5 / r;
    q = {{(m(0, 2) - m(2, 0)) * s, (m(0, 1) + m(1, 0)) * s, 0.5 * r, (m(1, 2) + m(2, 1)) * s}};
  } else {
    const double r = std::sqrt(1 - m(0, 0) - m(1, 1) + m(2, 2)), s = 0.5 / r;
    q = {{(m(1, 0) - m(0, 1)) * s, (m(0, 2) + m(2, 0)) * s, (m(1, 2) + m(2, 1)) * s, 0.5 * r}};
  }
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for(double& c : q) c /= n;
  return q;
}

/// The coding axes of `seq` (see the top of this file). \pre the coordinates are finite
inline Principal_axes fit_principal_axes(const Mesh_sequence& seq)
{
  const std::size_t V = seq.number_of_vertices(), F = seq.number_of_frames();
  const double* x0 = seq.frame(0);
  auto at = [](const double* p, std::size_t v) { return Eigen::Vector3d(p[3 * v], p[3 * v + 1], p[3 * v + 2]); };
  Eigen::Vector3d c0 = Eigen::Vector3d::Zero();
  for(std::size_t v = 0; v < V; ++v) c0 += at(x0, v);
  c0 /= double(V);
  Eigen::Matrix3d C0 = Eigen::Matrix3d::Zero(), C1 = Eigen::Matrix3d::Zero();
  for(std::size_t v = 0; v < V; ++v) {
    const Eigen::Vector3d p = at(x0, v) - c0;
    C0 += p * p.transpose();
  }
  for(std::size_t f = 1; f < F; ++f) {
    const double* x = seq.frame(f);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for(std::size_t v = 0; v < V; ++v) mean += at(x, v) - at(x0, v);
    mean /= double(V);
    for(std::size_t v = 0; v < V; ++v) {
      const Eigen::Vector3d d = at(x, v) - at(x0, v) - mean;
      C1 += d * d.transpose();
    }
  }
  const double t0 = C0.trace(), t1 = C1.trace();
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  if(t1 > 0) C += C1 / t1;
  if(t0 > 0) C += (t1 > 0 ? std::ldexp(1.0, -10) : 1.0) * C0 / t0;
  if(!C.allFinite()) return Principal_axes();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(C);
  const Eigen::Vector3d lambda = eigen.eigenvalues(); // increasing
  if(!(lambda[2] > 0) || lambda[2] - lambda[0] <= 1e-6 * lambda[2]) return Principal_axes();
  Eigen::Matrix3d M;
  for(int j = 0; j < 3; ++j) M.col(j) = eigen.eigenvectors().col(2 - j);
  for(int j = 0; j < 3; ++j) {
    const Eigen::Vector3d e = M.col(j);
    double s2 = 0, s3 = 0;
    for(std::size_t v = 0; v < V; ++v) {
      const double p = e.dot(at(x0, v) - c0);
      s2 += p * p;
      s3 += p * p * p;
    }
    double sign = 0;
    if(s2 > 0) {
      const double skew = (s3 / double(V)) / std::pow(s2 / double(V), 1.5);
      if(std::abs(skew) > 1e-3) sign = skew > 0 ? 1 : -1;
      const double half_rms = 0.5 * std::sqrt(s2 / double(V));
      for(std::size_t v = 0; v < V && sign == 0; ++v) {
        const double p = e.dot(at(x0, v) - c0);
        if(std::abs(p) > half_rms) sign = p > 0 ? 1 : -1;
      }
    }
    if(sign < 0) M.col(j) = -e;
  }
  if(M.determinant() < 0) M.col(2) = -M.col(2);
  return Principal_axes(rotation_quaternion(M));
}

/// A copy of `seq` whose frames are passed through `edit(double* xyz)` (3 V values) on the way.
template <typename EditFrame>
Mesh_sequence edited_copy(const Mesh_sequence& seq, EditFrame edit)
{
  const std::size_t V = seq.number_of_vertices(), F = seq.number_of_frames();
  Mesh_sequence out(V, seq.triangles());
  out.reserve_frames(F);
  std::vector<double> frame(3 * V);
  for(std::size_t f = 0; f < F; ++f) {
    std::copy(seq.frame(f), seq.frame(f) + 3 * V, frame.begin());
    edit(frame.data());
    out.append_frame(static_cast<const double*>(frame.data()));
  }
  return out;
}

/// `seq` in the coding axes of `axes` (y = M^T x for every position).
inline Mesh_sequence in_coding_axes(const Mesh_sequence& seq, const Principal_axes& axes)
{
  const std::size_t V = seq.number_of_vertices();
  return edited_copy(seq, [&](double* xyz) { axes.to_coding_axes(xyz, V); });
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_PRINCIPAL_AXES_FITTING_H
