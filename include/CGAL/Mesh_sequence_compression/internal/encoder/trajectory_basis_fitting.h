// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The encoder's side of the residual trajectory basis (residual_coding/trajectory_basis.h):
// the principal components of the prediction errors' trajectories in each group of frames
// (computed once), and, for a coefficient step chosen by the rate control, how many of them
// to send and with what precision, the quantized basis and the least-squares coefficients.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_TRAJECTORY_BASIS_FITTING_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_TRAJECTORY_BASIS_FITTING_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/quantization.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/trajectory_basis.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// Groups hold at most this many frames: it bounds the eigenproblem (3 x 256 = 768 columns)
/// and the encoder's memory per group, and lets a basis follow a motion that changes.
constexpr std::size_t max_basis_group_frames = 256;

/// The principal components of one group's error trajectories.
struct Trajectory_components
{
  std::size_t first = 0, frames = 0; // coded frames [first, first + frames)
  Eigen::MatrixXd trajectories;      // V x 3n: row v = x errors of the n frames, then y, then z
  Eigen::MatrixXd basis;             // 3n x m, orthonormal, by decreasing energy
  Eigen::VectorXd energy;            // m: sum over the vertices of the squared coefficients
};

/// `residual`: 3 V values per coded frame; the components of frames [first, first + n).
inline Trajectory_components trajectory_components(const double* residual, std::size_t V, std::size_t first, std::size_t n)
{
  Trajectory_components c;
  c.first = first;
  c.frames = n;
  const Eigen::Index cols = Eigen::Index(3 * n);
  c.trajectories.resize(Eigen::Index(V), cols);
  for(std::size_t t = 0; t < n; ++t) {
    const double* r = residual + 3 * V * (first + t);
    for(std::size_t v = 0; v < V; ++v)
      for(std::size_t a = 0; a < 3; ++a) c.trajectories(Eigen::Index(v), Eigen::Index(a * n + t)) = r[3 * v + a];
  }
  const Eigen::MatrixXd& M = c.trajectories;
  // Eigenvalues below this fraction of the largest carry rounding noise only.
  const double negligible = 1e-12;
  if(std::size_t(cols) <= V) {
    Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(cols, cols);
    cov.selfadjointView<Eigen::Lower>().rankUpdate(M.transpose());
    cov = cov.selfadjointView<Eigen::Lower>();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(cov);
    if(es.info() != Eigen::Success) throw Mesh_sequence_error("Mesh_sequence_encoder: the trajectory basis eigensolver failed");
    const Eigen::VectorXd ev = es.eigenvalues().reverse();
    Eigen::Index m = 0;
    while(m < ev.size() && ev(m) > negligible * ev(0)) ++m;
    c.basis = es.eigenvectors().rowwise().reverse().leftCols(m);
    c.energy = ev.head(m);
  } else { // fewer vertices than columns: the V x V Gram matrix, b_j = M^T u_j / sqrt(lambda_j)
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(Eigen::Index(V), Eigen::Index(V));
    gram.selfadjointView<Eigen::Lower>().rankUpdate(M);
    gram = gram.selfadjointView<Eigen::Lower>();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(gram);
    if(es.info() != Eigen::Success) throw Mesh_sequence_error("Mesh_sequence_encoder: the trajectory basis eigensolver failed");
    const Eigen::VectorXd ev = es.eigenvalues().reverse();
    const Eigen::MatrixXd u = es.eigenvectors().rowwise().reverse();
    Eigen::Index m = 0;
    while(m < ev.size() && ev(m) > negligible * ev(0)) ++m;
    c.basis.resize(cols, m);
    for(Eigen::Index j = 0; j < m; ++j) c.basis.col(j) = M.transpose() * u.col(j) / std::sqrt(ev(j));
    c.energy = ev.head(m);
  }
  return c;
}

/// The components of every group of `coded_frames` frames.
inline std::vector<Trajectory_components> grouped_trajectory_components(const double* residual, std::size_t V,
                                                                        std::size_t coded_frames, std::size_t& group_frames)
{
  group_frames = basis_group_frames(coded_frames, max_basis_group_frames);
  std::vector<Trajectory_components> out;
  for(std::size_t f0 = 0; f0 < coded_frames; f0 += group_frames)
    out.push_back(trajectory_components(residual, V, f0, (std::min)(group_frames, coded_frames - f0)));
  return out;
}

/// The quantized basis of a group for the coefficient step `step`. A component is sent while
/// its coefficients' RMS exceeds the step (below, most would quantize to zero) and what it
/// removes is worth more than it costs (a Lagrangian test at the high-rate slope of a uniform
/// quantizer of step `step`, 2 ln 2 step^2 / 12 of squared error per bit): its energy valued at
/// that slope against its coefficients (V (log2(RMS / step) + 2.05) bits, the entropy of a
/// Gaussian at that step) and its 3n entries, coded as they will be. Its entries get the
/// precision at which one more bit per entry saves as much squared error as it costs at that
/// slope: 2^bits = sqrt(energy) / step.
inline Basis_group_levels quantize_trajectory_basis(const Trajectory_components& c, double step, double rounding)
{
  const std::size_t V = std::size_t(c.trajectories.rows()), n = c.frames, cols = 3 * n;
  Basis_group_levels q;
  q.frames = n;
  std::size_t k = 0;
  std::vector<std::int32_t> levels(cols);
  for(Eigen::Index j = 0; j < c.basis.cols(); ++j) {
    const double rms = std::sqrt(c.energy(j) / double(V));
    if(!(rms > step)) break;
    const double b = std::round(std::log2(std::sqrt(c.energy(j)) / step));
    const unsigned bits = unsigned((std::min)(double(max_basis_bits), (std::max)(1.0, b)));
    const double scale = std::ldexp(1.0, int(bits));
    for(std::size_t i = 0; i < cols; ++i)
      levels[i] = std::int32_t(std::lround((std::max)(-scale, (std::min)(scale, c.basis(Eigen::Index(i), j) * scale))));
    const double worth = c.energy(j) * 12.0 / (2.0 * std::log(2.0) * step * step);
    const double cost = double(V) * (std::log2(rms / step) + 2.05) + 8.0 * double(basis_levels_bytes(levels.data(), n));
    if(!(worth > cost)) break;
    q.bits.push_back(std::uint8_t(bits));
    q.basis.insert(q.basis.end(), levels.begin(), levels.end());
    ++k;
  }
  q.components = k;
  if(k == 0) return q;
  Eigen::MatrixXd B(static_cast<Eigen::Index>(cols), static_cast<Eigen::Index>(k));
  for(std::size_t j = 0; j < k; ++j) {
    const double unit = std::ldexp(1.0, -int(q.bits[j]));
    for(std::size_t i = 0; i < cols; ++i) B(Eigen::Index(i), Eigen::Index(j)) = double(q.basis[j * cols + i]) * unit;
  }
  // Least squares on the quantized basis (closed loop): C = M B (B^T B)^-1.
  const Eigen::MatrixXd coefficients = (B.transpose() * B).ldlt().solve((c.trajectories * B).transpose()); // k x V
  const double largest = coefficients.cwiseAbs().maxCoeff();
  q.step = (std::max)(step, largest / double(max_basis_coefficient_level / 2)); // keeps every level in range
  const double inv = 1 / q.step;
  q.coefficients.resize(V * k);
  for(std::size_t v = 0; v < V; ++v)
    for(std::size_t j = 0; j < k; ++j)
      q.coefficients[v * k + j] = quantize_residual(coefficients(Eigen::Index(j), Eigen::Index(v)), inv, rounding);
  return q;
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_TRAJECTORY_BASIS_FITTING_H
