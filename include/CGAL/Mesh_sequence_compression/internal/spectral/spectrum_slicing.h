// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Spectrum slicing for the smallest eigenpairs of a large mesh Laplacian (used by
// laplace_beltrami_spectrum.h): a thick-restart shift-invert Lanczos solve of one window of
// eigenpairs around a shift, with its own sparse LDL^T of L - s M whose inertia (Sylvester's
// law) counts the eigenvalues below the shift, and a parallel task runner for the windows.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SPECTRAL_SPECTRUM_SLICING_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SPECTRAL_SPECTRUM_SLICING_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/support/parallel_for.h>
#include <CGAL/assertions.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
namespace internal {

/// \cond SKIP_IN_MANUAL

/// Convergence tolerance of the Lanczos solves. A Ritz pair (nu, y) of the shift-inverted
/// operator (S - s I)^{-1}, S = M^{-1/2} L M^{-1/2}, is accepted when ||A y - nu y|| <= tol |nu|
/// (the test of ARPACK and Spectra; windows tighten it for pairs far from their shift, see
/// solve_slice()), which bounds the relative error of lambda by about tol, and the angle
/// error of the eigenvector by tol |nu| / (gap in nu). Windows then take lambda as the Rayleigh
/// quotient of S, whose error is quadratic in that angle. The diffusion distance, a sum of
/// exp(-lambda t) phi(u) phi(v), needs far less; the tests compare eigenvalues of different
/// meshes, kernels and solvers to 1e-9, which this keeps. 1e-8 saved only a few Lanczos steps.
constexpr double lanczos_tolerance = 1e-10;

/// LDL^T, without pivoting, of L - s M for any shift s (L, M already in a fill-reducing order).
/// By Sylvester's law of inertia, the number of negative pivots is the number of eigenvalues
/// of L phi = lambda M phi below s. With rounding, the computed factors are exactly those of
/// L - s M + E with |E| <= gamma |L~| |D| |L~^T| (Higham, Accuracy and Stability of Numerical
/// Algorithms, Thm. 9.3; gamma = c u / (1 - c u), u the unit roundoff, c - 1 the most
/// off-diagonal entries in a row of L~). In the standard form S = M^{-1/2} L M^{-1/2}, E moves
/// every eigenvalue by at most radius() = gamma || M^{-1/2} |L~| |D| |L~^T| M^{-1/2} 1 ||_inf
/// (Weyl), so the count is exact when no eigenvalue lies within radius() of s. A pivot growth
/// (a near-zero pivot in the middle of the elimination) shows up as a large radius().
class Shifted_ldlt
{
public:
  /// false if the factorization failed (a zero or non-finite pivot)
  bool factor(const Eigen::SparseMatrix<double>& stiffness, const Eigen::VectorXd& mass,
              const Eigen::VectorXd& inv_sqrt_mass, double shift)
  {
    m_shift = shift;
    Eigen::SparseMatrix<double> a = stiffness;
    for(Eigen::Index i = 0; i < a.rows(); ++i)
      a.coeffRef(i, i) -= shift * mass[i];
    m_ldlt.compute(a);
    if(m_ldlt.info() != Eigen::Success)
      return false;
    const Eigen::VectorXd d = m_ldlt.vectorD();
    if(!d.allFinite())
      return false;
    m_below = (d.array() < 0.).count();

    // radius: z = M^{-1/2} |L~| |D| |L~^T| M^{-1/2} 1, with L~ unit lower (strict part stored by column)
    const Eigen::SparseMatrix<double>& l = m_ldlt.matrixL().nestedExpression();
    const Eigen::Index n = a.rows();
    std::vector<Eigen::Index> row_terms(static_cast<std::size_t>(n), 1);
    Eigen::VectorXd u = inv_sqrt_mass;
    for(Eigen::Index j = 0; j < n; ++j)
      for(Eigen::SparseMatrix<double>::InnerIterator it(l, j); it; ++it)
      {
        u[j] += std::abs(it.value()) * inv_sqrt_mass[it.row()];
        ++row_terms[static_cast<std::size_t>(it.row())];
      }
    u.array() *= d.array().abs();
    Eigen::VectorXd z = u;
    for(Eigen::Index j = 0; j < n; ++j)
      for(Eigen::SparseMatrix<double>::InnerIterator it(l, j); it; ++it)
        z[it.row()] += std::abs(it.value()) * u[j];
    const double c = double(*std::max_element(row_terms.begin(), row_terms.end()));
    const double cu = c * std::numeric_limits<double>::epsilon() / 2.;
    m_radius = cu / (1. - cu) * z.cwiseProduct(inv_sqrt_mass).maxCoeff();
    return std::isfinite(m_radius);
  }

  double shift() const { return m_shift; }
  /// number of eigenvalues below shift(), exact if none lies within radius() of it
  Eigen::Index below() const { return m_below; }
  double radius() const { return m_radius; }
  Eigen::Index rows() const { return m_ldlt.rows(); }
  /// y = (L - s M)^{-1} x
  void solve(const Eigen::VectorXd& x, Eigen::VectorXd& y) const { y = m_ldlt.solve(x); }

private:
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int> > m_ldlt;
  double m_shift = 0.;
  Eigen::Index m_below = 0;
  double m_radius = 0.;
};

/// w -= V h, for the re-orthogonalisation of Lanczos: four columns per sweep over w. Eigen's
/// column-major matrix-vector product (one sweep per column pair, SSE2) was 3 to 5 times
/// slower here on a 100k x 100 basis; the transposed product V^T w is left to Eigen.
inline void subtract_combination(const Eigen::Ref<const Eigen::MatrixXd>& v, const Eigen::VectorXd& h,
                                 Eigen::VectorXd& w)
{
  const Eigen::Index n = v.rows(), m = v.cols();
  double* y = w.data();
  Eigen::Index j = 0;
  for(; j + 4 <= m; j += 4)
  {
    const double* a = v.col(j).data();
    const double* b = v.col(j + 1).data();
    const double* c = v.col(j + 2).data();
    const double* d = v.col(j + 3).data();
    const double ha = h[j], hb = h[j + 1], hc = h[j + 2], hd = h[j + 3];
    for(Eigen::Index i = 0; i < n; ++i)
      y[i] -= (a[i] * ha + b[i] * hb) + (c[i] * hc + d[i] * hd);
  }
  for(; j < m; ++j)
  {
    const double* a = v.col(j).data();
    const double ha = h[j];
    for(Eigen::Index i = 0; i < n; ++i)
      y[i] -= a[i] * ha;
  }
}

/// The `nev` eigenpairs of largest magnitude of a symmetric operator (`op(x, y)`: y = A x), by
/// thick-restart Lanczos (K. Wu, H. Simon, SIAM J. Matrix Anal. Appl. 22, 2000) with a basis of
/// `m` vectors and full re-orthogonalisation (classical Gram-Schmidt after the three-term
/// recurrence, a second pass when the first removed more than 1 - 1/sqrt(2) of the norm).
/// A pair (theta, V y) has converged when its residual ||A x - theta x|| = beta |y_m| is at most
/// tolerance(theta). Returns false if not all converged within `max_restarts` restarts. `seed`
/// chooses the pseudo-random start vector.
template <typename Operator, typename Tolerance>
bool thick_restart_lanczos(const Operator& op, Eigen::Index n, Eigen::Index nev, Eigen::Index m, const Tolerance& tolerance,
                           int max_restarts, unsigned int seed, Eigen::VectorXd& values, Eigen::MatrixXd& vectors)
{
  CGAL_precondition(0 < nev && nev < m && m < n);
  Eigen::MatrixXd v(n, m + 1);
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(m, m); // V^T A V
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-0.5, 0.5);
  auto random_orthogonal = [&](Eigen::Index j) { // a unit vector orthogonal to the first j columns
    Eigen::VectorXd r(n);
    for(Eigen::Index i = 0; i < n; ++i) r[i] = uniform(rng);
    for(int pass = 0; pass < 2 && j > 0; ++pass)
    {
      const Eigen::VectorXd h = v.leftCols(j).transpose() * r;
      subtract_combination(v.leftCols(j), h, r);
    }
    v.col(j) = r / r.norm();
  };
  random_orthogonal(0);

  Eigen::VectorXd w(n), h, h2;
  Eigen::Index k = 0;   // columns already in the basis (kept Ritz vectors after a restart)
  double beta = 0.;     // norm of the last residual
  for(int restart = 0; ; ++restart)
  {
    for(Eigen::Index j = k; j < m; ++j)
    {
      op(v.col(j), w);
      double alpha = 0., coupling = 0.;
      if(j > k) // three-term recurrence first; the projections below then only correct rounding
      {
        coupling = beta;
        w -= coupling * v.col(j - 1);
        alpha = v.col(j).dot(w);
        w -= alpha * v.col(j);
      }
      const double before = w.norm();
      h.noalias() = v.leftCols(j + 1).transpose() * w;
      subtract_combination(v.leftCols(j + 1), h, w);
      double after = w.norm();
      if(after < 0.7071 * before)
      {
        h2.noalias() = v.leftCols(j + 1).transpose() * w;
        subtract_combination(v.leftCols(j + 1), h2, w);
        h += h2;
        after = w.norm();
      }
      h[j] += alpha;
      if(j > k) h[j - 1] += coupling;
      t.col(j).head(j + 1) = h;
      t.row(j).head(j + 1) = h.transpose();
      if(after > 1e-12 * (std::max)(std::abs(h[j]), before)) // else: an invariant subspace, go on with a new direction
      {
        beta = after;
        v.col(j + 1) = w / beta;
      }
      else
      {
        beta = 0.;
        random_orthogonal(j + 1);
      }
    }

    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(t);
    if(eig.info() != Eigen::Success)
      return false;
    const Eigen::VectorXd& theta = eig.eigenvalues();
    const Eigen::MatrixXd& y = eig.eigenvectors();
    std::vector<Eigen::Index> order(static_cast<std::size_t>(m));
    for(Eigen::Index i = 0; i < m; ++i) order[static_cast<std::size_t>(i)] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](Eigen::Index a, Eigen::Index b) { return std::abs(theta[a]) > std::abs(theta[b]); });
    Eigen::Index converged = 0;
    for(Eigen::Index i = 0; i < nev; ++i)
    {
      const Eigen::Index c = order[static_cast<std::size_t>(i)];
      if(beta * std::abs(y(m - 1, c)) <= tolerance(theta[c])) ++converged;
    }
    if(converged == nev || restart == max_restarts)
    {
      if(converged < nev)
        return false;
      Eigen::MatrixXd yw(m, nev);
      values.resize(nev);
      for(Eigen::Index i = 0; i < nev; ++i)
      {
        yw.col(i) = y.col(order[static_cast<std::size_t>(i)]);
        values[i] = theta[order[static_cast<std::size_t>(i)]];
      }
      vectors.noalias() = v.leftCols(m) * yw;
      return true;
    }
    // thick restart: keep the p best Ritz vectors and the residual direction
    const Eigen::Index p = (std::min)(m - 1, nev + (std::max)(Eigen::Index(1), (std::min)(converged, (m - nev) / 2)));
    Eigen::MatrixXd yk(m, p);
    for(Eigen::Index i = 0; i < p; ++i)
      yk.col(i) = y.col(order[static_cast<std::size_t>(i)]);
    for(Eigen::Index r = 0; r < n; r += 1024) // in place, by blocks of rows: no second n x p matrix
    {
      const Eigen::Index rows = (std::min)(Eigen::Index(1024), n - r);
      const Eigen::MatrixXd kept = v.block(r, 0, rows, m) * yk;
      v.block(r, 0, rows, p) = kept;
    }
    v.col(p) = v.col(m);
    t.setZero();
    for(Eigen::Index i = 0; i < p; ++i)
      t(i, i) = theta[order[static_cast<std::size_t>(i)]];
    k = p;
  }
}

/// One window of the sliced spectrum: the `nev` eigenpairs nearest to its shift.
struct Spectrum_slice
{
  std::unique_ptr<Shifted_ldlt> factor;
  Eigen::Index nev = 0;
  Eigen::VectorXd values;  // ascending
  Eigen::MatrixXd vectors; // M^{1/2} phi, M-orthonormal phi, in the fill-reducing order
  bool solved = false;
  double reach() const // all eigenvalues within this distance of the shift were asked for
  {
    return values.size() == 0 ? 0.
         : (std::max)(factor->shift() - values[0], values[values.size() - 1] - factor->shift());
  }
  /// number of values in [lo, hi)
  Eigen::Index count(double lo, double hi) const
  {
    return static_cast<Eigen::Index>(std::count_if(values.data(), values.data() + values.size(),
                                                   [&](double x) { return lo <= x && x < hi; }));
  }
};

/// Shift-invert Lanczos around the slice's shift; `solved` says whether it converged.
/// `stiffness` and `sqrt_mass` are L and M^{1/2} in the fill-reducing order; `scale` is that of
/// the smallest non-zero eigenvalues; `seed` chooses the start vector (a retry takes another).
/// A pair whose residual in S = M^{-1/2} L M^{-1/2} exceeds 1e-6 max(|lambda|, scale) (a
/// sanity check; it is near 1e-11 in practice) makes the window count as not converged.
inline void solve_slice(Spectrum_slice& s, const Eigen::SparseMatrix<double>& stiffness, const Eigen::VectorXd& sqrt_mass,
                        double scale, unsigned int seed)
{
  const Eigen::Index n = sqrt_mass.size();
  const Eigen::Index nev = (std::min)(s.nev, n - 2);
  const Eigen::Index ncv = (std::min)(n - 1, (5 * nev) / 2 + 10);
  const double tol = lanczos_tolerance;
  const Shifted_ldlt& factor = *s.factor;
  Eigen::VectorXd x(n), y(n);
  auto op = [&](const Eigen::Ref<const Eigen::VectorXd>& in, Eigen::VectorXd& out) {
    x = sqrt_mass.cwiseProduct(in); // (S - s I)^{-1} = M^{1/2} (L - s M)^{-1} M^{1/2}
    factor.solve(x, y);
    out = sqrt_mass.cwiseProduct(y);
  };
  // A residual ||A y - nu y|| <= tol |nu| bounds the error of lambda - shift = 1 / nu by about
  // tol |lambda - shift|: ask for tol |nu| min(1, max(|lambda|, scale) |nu|) so that the error
  // is at most tol max(|lambda|, scale), as for a shift at 0 (scale: the first eigenvalues').
  const double shift = s.factor->shift();
  auto tolerance = [&](double nu_i) {
    const double lambda = shift + 1. / nu_i;
    return tol * std::abs(nu_i) * (std::min)(1., (std::max)(std::abs(lambda), scale) * std::abs(nu_i));
  };
  Eigen::VectorXd nu;
  Eigen::MatrixXd psi;
  s.solved = thick_restart_lanczos(op, n, nev, ncv, tolerance, 20, seed, nu, psi);
  if(!s.solved)
    return;
  // lambda as the Rayleigh quotient of S rather than shift + 1 / nu: an eigenvector's error
  // along eigenvalues near the shift (large nu) moves 1 / nu much more than the quotient of S
  // (by 1e3 on spheres, for pairs far from the shift); the residual of S checks the pair
  const Eigen::VectorXd inv_sqrt_mass = sqrt_mass.cwiseInverse();
  Eigen::VectorXd quotient(nu.size());
  for(Eigen::Index j = 0; j < nu.size(); ++j)
  {
    const Eigen::VectorXd phi = inv_sqrt_mass.cwiseProduct(psi.col(j));
    const Eigen::VectorXd s_psi = inv_sqrt_mass.cwiseProduct(stiffness * phi);
    quotient[j] = psi.col(j).dot(s_psi) / psi.col(j).squaredNorm();
    const double residual = (s_psi - quotient[j] * psi.col(j)).norm() / psi.col(j).norm();
    if(!(residual <= 1e-6 * (std::max)(std::abs(quotient[j]), scale)))
      s.solved = false;
  }
  std::vector<Eigen::Index> order(static_cast<std::size_t>(nu.size()));
  for(std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<Eigen::Index>(i);
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return quotient[a] < quotient[b]; });
  s.values.resize(nu.size());
  s.vectors.resize(n, nu.size());
  for(Eigen::Index i = 0; i < nu.size(); ++i)
  {
    const Eigen::Index j = order[static_cast<std::size_t>(i)];
    s.values[i] = quotient[j];
    s.vectors.col(i) = psi.col(j);
  }
}

/// \endcond

} // namespace internal
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SPECTRAL_SPECTRUM_SLICING_H
