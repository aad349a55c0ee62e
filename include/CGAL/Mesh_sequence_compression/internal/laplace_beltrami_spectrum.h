// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The smallest eigenpairs of L phi = lambda M phi (L cotangent stiffness, M lumped mass),
// solved one connected component at a time: the operator is block diagonal, and each block
// has exactly one zero eigenvalue (the constant), which we set exactly instead of asking an
// iterative solver to resolve a null space of unknown dimension.
//  - a small component (or one for which most eigenpairs are wanted) gets a dense solve;
//  - a large one gets Spectra's SymGEigsShiftSolver in shift-invert mode, with one sparse
//    LDL^T factorization of L - sigma M (sigma < 0, so the matrix is positive definite)
//    reused by every iteration and by any later solve of the same component.
// Eigenpairs are shared among components so that the result is the N smallest of the whole
// mesh: a first share in proportion to area (Weyl's law), then more for a component whose
// computed eigenpairs were all selected below the global cut.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_LAPLACE_BELTRAMI_SPECTRUM_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_LAPLACE_BELTRAMI_SPECTRUM_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
namespace internal {

/// \cond SKIP_IN_MANUAL

/// Components of at most this many vertices are solved densely (all their eigenpairs).
constexpr std::size_t dense_component_size = 400;

/// Relative floor of a vertex mass, in units of the mean vertex mass: a vertex whose incident
/// triangles all have zero area still gets a positive mass, so M stays positive definite.
constexpr double mass_floor = 1e-12;

/// Spectra operator y = (L - sigma M)^{-1} x with a sparse LDL^T factorization (L - sigma M
/// is symmetric positive definite for sigma < 0). The factorization is kept across solves.
class Shift_invert_ldlt
{
public:
  typedef double Scalar;

  Shift_invert_ldlt(const Eigen::SparseMatrix<double>& stiffness, const Eigen::VectorXd& mass)
    : m_stiffness(stiffness), m_mass(mass) {}

  Eigen::Index rows() const { return m_stiffness.rows(); }
  Eigen::Index cols() const { return m_stiffness.cols(); }

  void set_shift(double sigma)
  {
    if(m_factored && sigma == m_sigma)
      return; // reuse the factorization
    Eigen::SparseMatrix<double> shifted = m_stiffness;
    for(Eigen::Index i = 0; i < shifted.rows(); ++i)
      shifted.coeffRef(i, i) -= sigma * m_mass[i];
    m_solver.compute(shifted);
    if(m_solver.info() != Eigen::Success)
      throw Mesh_sequence_error("Heat_kernel_diffusion_distance_3: the sparse factorization of "
                                "L - sigma M failed (" + std::to_string(rows()) + " vertices)");
    m_sigma = sigma;
    m_factored = true;
  }

  void perform_op(const double* x_in, double* y_out) const
  {
    Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    y.noalias() = m_solver.solve(x);
  }

private:
  const Eigen::SparseMatrix<double>& m_stiffness;
  const Eigen::VectorXd& m_mass;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > m_solver;
  double m_sigma = 0.;
  bool m_factored = false;
};

/// Spectra operator y = M x for the diagonal mass matrix.
class Diagonal_mass_product
{
public:
  typedef double Scalar;
  explicit Diagonal_mass_product(const Eigen::VectorXd& mass) : m_mass(mass) {}
  Eigen::Index rows() const { return m_mass.size(); }
  Eigen::Index cols() const { return m_mass.size(); }
  void perform_op(const double* x_in, double* y_out) const
  {
    Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    y.noalias() = m_mass.cwiseProduct(x);
  }
  Eigen::MatrixXd operator*(const Eigen::Ref<const Eigen::MatrixXd>& m) const
  {
    return m_mass.asDiagonal() * m;
  }
private:
  const Eigen::VectorXd& m_mass;
};

/// Eigenpairs of one component, ascending, M-orthonormal; `complete` when all are there.
struct Component_eigenpairs
{
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors; // component size x count
  bool complete = false;
};

/// Makes the first pair the exact constant mode (lambda = 0, phi = 1/sqrt(area)) and the
/// others exactly M-orthogonal to it, so that sum_v a_v phi_i(v) = 0 holds to rounding.
inline void set_constant_mode(Component_eigenpairs& e, const Eigen::VectorXd& mass)
{
  const double area = mass.sum();
  e.values[0] = 0.;
  e.vectors.col(0).setConstant(1. / std::sqrt(area));
  for(Eigen::Index i = 1; i < e.vectors.cols(); ++i)
  {
    auto phi = e.vectors.col(i);
    phi.array() -= mass.dot(phi) / area;
    const double norm = std::sqrt(phi.dot(mass.cwiseProduct(phi)));
    if(norm > 0.)
      phi /= norm;
  }
}

/// All eigenpairs of a small component: L phi = lambda M phi as the standard problem
/// M^{-1/2} L M^{-1/2} psi = lambda psi, phi = M^{-1/2} psi.
inline Component_eigenpairs dense_component_eigenpairs(const Eigen::SparseMatrix<double>& stiffness,
                                                       const Eigen::VectorXd& mass)
{
  const Eigen::VectorXd inv_sqrt = mass.cwiseSqrt().cwiseInverse();
  Eigen::MatrixXd s = inv_sqrt.asDiagonal() * Eigen::MatrixXd(stiffness) * inv_sqrt.asDiagonal();
  s = 0.5 * (s + s.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(s);
  if(solver.info() != Eigen::Success)
    throw Mesh_sequence_error("Heat_kernel_diffusion_distance_3: the dense eigensolver failed on a component of "
                              + std::to_string(mass.size()) + " vertices");
  Component_eigenpairs e;
  e.values = solver.eigenvalues();
  e.vectors = inv_sqrt.asDiagonal() * solver.eigenvectors();
  e.complete = true;
  set_constant_mode(e, mass);
  return e;
}

/// The smallest eigenpairs of a large component, by shift-invert Lanczos (Spectra).
class Sparse_component_solver
{
public:
  Sparse_component_solver(Eigen::SparseMatrix<double>&& stiffness, Eigen::VectorXd&& mass)
    : m_stiffness(std::move(stiffness)), m_mass(std::move(mass)),
      m_op(m_stiffness, m_mass), m_bop(m_mass)
  {
    // A small negative shift relative to the spectrum's scale (the first non-zero eigenvalue of
    // a surface of area A is of order 4 pi / A): L - sigma M is then positive definite.
    m_sigma = -1e-2 * 4. * 3.14159265358979323846 / m_mass.sum();
  }

  Eigen::Index size() const { return m_mass.size(); }

  /// the `k` smallest eigenpairs (requires 2 k + 1 <= size()).
  Component_eigenpairs solve(Eigen::Index k)
  {
    typedef Spectra::SymGEigsShiftSolver<Shift_invert_ldlt, Diagonal_mass_product,
                                         Spectra::GEigsMode::ShiftInvert> Solver;
    const Eigen::Index n = size();
    // A Krylov space of about 3k vectors usually converges without any restart; on large
    // meshes that is faster than Spectra's advice of 2k (restarts cost O(n ncv^2) each).
    Eigen::Index ncv = (std::min)(n, (std::max)(3 * k + 1, k + 30));
    Eigen::Index nconv = 0;
    for(int attempt = 0; attempt < 2; ++attempt)
    {
      Solver solver(m_op, m_bop, k, ncv, m_sigma);
      solver.init();
      nconv = solver.compute(Spectra::SortRule::LargestMagn, attempt == 0 ? 1000 : 3000, 1e-10,
                             Spectra::SortRule::SmallestAlge);
      if(solver.info() == Spectra::CompInfo::Successful)
      {
        Component_eigenpairs e;
        e.values = solver.eigenvalues();
        e.vectors = solver.eigenvectors();
        e.complete = (k == n);
        set_constant_mode(e, m_mass);
        return e;
      }
      ncv = (std::min)(n, 2 * ncv); // a wider Krylov space converges more surely
    }
    throw Mesh_sequence_error("Heat_kernel_diffusion_distance_3: the Laplace-Beltrami eigensolver (Spectra, "
                              "shift-invert) did not converge on a component of " + std::to_string(n)
                              + " vertices: " + std::to_string(nconv) + " of " + std::to_string(k)
                              + " eigenpairs converged");
  }

  const Eigen::SparseMatrix<double>& stiffness() const { return m_stiffness; }
  const Eigen::VectorXd& mass() const { return m_mass; }

private:
  Eigen::SparseMatrix<double> m_stiffness;
  Eigen::VectorXd m_mass;
  Shift_invert_ldlt m_op;
  Diagonal_mass_product m_bop;
  double m_sigma;
};

/// The N smallest eigenpairs of the whole (block diagonal) operator.
struct Laplace_beltrami_spectrum
{
  std::vector<double> eigenvalues;             // ascending; one exact 0 per component
  Eigen::MatrixXd eigenvectors;                // V x N, zero outside the pair's component
  std::vector<std::size_t> eigenpair_component;
  std::vector<char> eigenpair_is_constant;     // the constant mode of its component
  std::vector<double> vertex_mass;             // the (floored) lumped mass used
  std::vector<double> component_area;
};

/// `requested` is raised to the number of components (each one keeps its constant mode) and
/// lowered to the number of vertices.
inline Laplace_beltrami_spectrum
compute_laplace_beltrami_spectrum(const Eigen::SparseMatrix<double>& stiffness,
                                  const Eigen::VectorXd& mass_in,
                                  const std::vector<std::size_t>& component,
                                  std::size_t number_of_components,
                                  std::size_t requested)
{
  const std::size_t nv = component.size();
  const std::size_t nc = number_of_components;
  Laplace_beltrami_spectrum result;

  // mass, floored
  const double mean_mass = mass_in.sum() / double(nv);
  if(!(mean_mass > 0.) || !std::isfinite(mean_mass))
    throw Invalid_input_error("Heat_kernel_diffusion_distance_3: the mesh has zero or non-finite area");
  Eigen::VectorXd mass = mass_in.cwiseMax(mass_floor * mean_mass);
  result.vertex_mass.assign(mass.data(), mass.data() + nv);

  // vertices of each component, and local indices
  std::vector<std::vector<std::size_t> > members(nc);
  std::vector<Eigen::Index> local(nv);
  for(std::size_t v = 0; v < nv; ++v)
  {
    local[v] = static_cast<Eigen::Index>(members[component[v]].size());
    members[component[v]].push_back(v);
  }
  result.component_area.assign(nc, 0.);
  for(std::size_t v = 0; v < nv; ++v)
    result.component_area[component[v]] += mass[static_cast<Eigen::Index>(v)];
  double total_area = 0.;
  for(double a : result.component_area) total_area += a;

  const std::size_t n_total = (std::min)(nv, (std::max)(requested, nc));

  // blocks of L and M
  auto block = [&](std::size_t c, Eigen::SparseMatrix<double>& lc, Eigen::VectorXd& mc) {
    const std::vector<std::size_t>& vs = members[c];
    const Eigen::Index n = static_cast<Eigen::Index>(vs.size());
    std::vector<Eigen::Triplet<double> > triplets;
    mc.resize(n);
    for(Eigen::Index j = 0; j < n; ++j)
    {
      const Eigen::Index g = static_cast<Eigen::Index>(vs[static_cast<std::size_t>(j)]);
      mc[j] = mass[g];
      for(Eigen::SparseMatrix<double>::InnerIterator it(stiffness, g); it; ++it)
        triplets.emplace_back(local[static_cast<std::size_t>(it.row())], j, it.value());
    }
    lc.resize(n, n);
    lc.setFromTriplets(triplets.begin(), triplets.end());
    lc.makeCompressed();
  };

  std::vector<Component_eigenpairs> pairs(nc);
  std::vector<std::unique_ptr<Sparse_component_solver> > sparse(nc);
  std::vector<Eigen::Index> wanted(nc, 0);
  std::vector<bool> pending(nc, true);
  for(std::size_t c = 0; c < nc; ++c)
  {
    const std::size_t n = members[c].size();
    const double share = double(n_total) * result.component_area[c] / total_area;
    const std::size_t k = (nc == 1) ? n_total
                        : static_cast<std::size_t>(std::ceil(share * 1.1)) + 2; // Weyl share + margin
    wanted[c] = static_cast<Eigen::Index>((std::min)(n, (std::max)(std::size_t(1), k)));
  }

  for(;;)
  {
    for(std::size_t c = 0; c < nc; ++c)
    {
      if(!pending[c]) continue;
      pending[c] = false;
      const Eigen::Index n = static_cast<Eigen::Index>(members[c].size());
      if(n <= static_cast<Eigen::Index>(dense_component_size) || 2 * wanted[c] + 1 > n)
      {
        if(sparse[c])
          pairs[c] = dense_component_eigenpairs(sparse[c]->stiffness(), sparse[c]->mass());
        else
        {
          Eigen::SparseMatrix<double> lc; Eigen::VectorXd mc;
          block(c, lc, mc);
          pairs[c] = dense_component_eigenpairs(lc, mc);
        }
        sparse[c].reset();
      }
      else
      {
        if(!sparse[c])
        {
          Eigen::SparseMatrix<double> lc; Eigen::VectorXd mc;
          block(c, lc, mc);
          sparse[c].reset(new Sparse_component_solver(std::move(lc), std::move(mc)));
        }
        pairs[c] = sparse[c]->solve(wanted[c]);
      }
    }

    // the n_total smallest over all components (ties: component, then index)
    std::vector<std::tuple<double, std::size_t, Eigen::Index> > all;
    for(std::size_t c = 0; c < nc; ++c)
      for(Eigen::Index j = 0; j < pairs[c].values.size(); ++j)
        all.emplace_back(pairs[c].values[j], c, j);
    std::sort(all.begin(), all.end());
    all.resize(n_total);
    // (n_total <= sum of computed counts: every component computes >= 1 and the dense ones all)
    const double cut = std::get<0>(all.back());

    std::vector<Eigen::Index> selected(nc, 0);
    for(const auto& s : all) ++selected[std::get<1>(s)];
    bool again = false;
    for(std::size_t c = 0; c < nc; ++c)
    {
      const Eigen::Index k = pairs[c].values.size();
      if(pairs[c].complete || selected[c] < k || !(pairs[c].values[k - 1] < cut))
        continue;
      // every computed pair of c is below the cut: the next ones may be too, at most as many
      // as the selected pairs of other components above c's largest
      Eigen::Index above = 0;
      for(const auto& s : all)
        if(std::get<1>(s) != c && std::get<0>(s) > pairs[c].values[k - 1]) ++above;
      wanted[c] = (std::min)(static_cast<Eigen::Index>(members[c].size()), k + above);
      pending[c] = true;
      again = true;
    }
    if(again) continue;

    result.eigenvalues.resize(n_total);
    result.eigenpair_component.resize(n_total);
    result.eigenpair_is_constant.resize(n_total);
    result.eigenvectors = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(nv), static_cast<Eigen::Index>(n_total));
    for(std::size_t i = 0; i < n_total; ++i)
    {
      const std::size_t c = std::get<1>(all[i]);
      const Eigen::Index j = std::get<2>(all[i]);
      result.eigenvalues[i] = std::get<0>(all[i]);
      result.eigenpair_component[i] = c;
      result.eigenpair_is_constant[i] = (j == 0);
      for(std::size_t r = 0; r < members[c].size(); ++r)
        result.eigenvectors(static_cast<Eigen::Index>(members[c][r]), static_cast<Eigen::Index>(i))
          = pairs[c].vectors(static_cast<Eigen::Index>(r), j);
    }
    return result;
  }
}

/// \endcond

} // namespace internal
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_LAPLACE_BELTRAMI_SPECTRUM_H
