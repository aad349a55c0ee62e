// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Least-squares affine motion of a vertex set (eq. 3 of Hachani et al.): the 3x4 matrix A
// minimising sum_v |A [x_v; 1] - y_v|^2, x the reference positions, y a frame's positions.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SUPPORT_AFFINE_FIT_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SUPPORT_AFFINE_FIT_H

#include <Eigen/Dense>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
namespace internal {

typedef Eigen::Matrix<double, 3, 4> Affine_matrix;

/// Fits affine maps from fixed reference positions of a vertex set to any frame.
/// The normal equations' 4x4 Gram matrix depends only on the reference, so its
/// pseudo-inverse is computed once and each frame costs one pass over the vertices.
///
/// Coordinates are centred on the set's reference centroid for conditioning. A
/// rank-deficient set (one vertex, collinear or coplanar vertices) gets the minimum-norm
/// solution: eigenvalues of the centred Gram matrix below `1e-10` times the largest are
/// dropped, so the map is exact on the set's affine hull and moves nothing off it.
class Affine_fitter
{
public:
  /// `reference` holds 3 coordinates per vertex; `vertices` indexes into it.
  Affine_fitter(const double* reference, std::vector<std::size_t> vertices)
    : vertices_(std::move(vertices))
  {
    centroid_.setZero();
    for(std::size_t v : vertices_)
      centroid_ += Eigen::Vector3d(reference[3 * v], reference[3 * v + 1], reference[3 * v + 2]);
    if(!vertices_.empty())
      centroid_ /= double(vertices_.size());
    Eigen::Matrix4d gram = Eigen::Matrix4d::Zero();
    for(std::size_t v : vertices_) {
      const Eigen::Vector4d x = homogeneous(reference, v);
      gram.noalias() += x * x.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(gram);
    const Eigen::Vector4d ev = eig.eigenvalues();
    const double cutoff = 1e-10 * ev.cwiseAbs().maxCoeff();
    Eigen::Vector4d inv = Eigen::Vector4d::Zero();
    for(int i = 0; i < 4; ++i)
      if(ev[i] > cutoff) inv[i] = 1.0 / ev[i];
    pseudo_inverse_ = eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
    reference_ = reference;
  }

  const std::vector<std::size_t>& vertices() const { return vertices_; }

  /// The best affine map, in original (uncentred) coordinates, from the reference to `frame`.
  Affine_matrix fit(const double* frame) const
  {
    Eigen::Matrix<double, 3, 4> cross = Eigen::Matrix<double, 3, 4>::Zero();
    for(std::size_t v : vertices_) {
      const Eigen::Vector3d y(frame[3 * v], frame[3 * v + 1], frame[3 * v + 2]);
      cross.noalias() += y * homogeneous(reference_, v).transpose();
    }
    const Affine_matrix centred = cross * pseudo_inverse_;
    Affine_matrix a;
    a.leftCols<3>() = centred.leftCols<3>();
    a.col(3) = centred.col(3) - centred.leftCols<3>() * centroid_;
    return a;
  }

  /// The sum over the set of |A x_v - y_v|^2 for the map A = fit(frame).
  double residual(const double* frame) const
  {
    const Affine_matrix a = fit(frame);
    double sum = 0;
    for(std::size_t v : vertices_) {
      const Eigen::Vector3d x(reference_[3 * v], reference_[3 * v + 1], reference_[3 * v + 2]);
      const Eigen::Vector3d y(frame[3 * v], frame[3 * v + 1], frame[3 * v + 2]);
      sum += (a.leftCols<3>() * x + a.col(3) - y).squaredNorm();
    }
    return sum;
  }

private:
  Eigen::Vector4d homogeneous(const double* xyz, std::size_t v) const
  {
    return Eigen::Vector4d(xyz[3 * v] - centroid_[0], xyz[3 * v + 1] - centroid_[1],
                           xyz[3 * v + 2] - centroid_[2], 1.0);
  }

  std::vector<std::size_t> vertices_;
  Eigen::Vector3d centroid_;
  Eigen::Matrix4d pseudo_inverse_;
  const double* reference_ = nullptr;
};

} // namespace internal
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SUPPORT_AFFINE_FIT_H
