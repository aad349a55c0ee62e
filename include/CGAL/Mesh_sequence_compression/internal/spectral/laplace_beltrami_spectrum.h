// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The smallest eigenpairs of L phi = lambda M phi (L cotangent stiffness, M lumped mass), one
// connected component at a time (each block has exactly one zero eigenvalue, set exactly):
// dense for small components, spectrum slicing for many eigenpairs of a large one, else
// Spectra's shift-invert solver; each component keeps its own min(N, n_c) smallest eigenpairs,
// stored in its own block. The choices and their figures: the manual, "Diffusion distance".

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SPECTRAL_LAPLACE_BELTRAMI_SPECTRUM_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SPECTRAL_LAPLACE_BELTRAMI_SPECTRUM_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/spectral/spectrum_slicing.h>
#include <CGAL/assertions.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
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

/// Spectra operator y = (L / u - sigma M)^{-1} x with a sparse LDL^T factorization (L - u sigma M
/// is symmetric positive definite for sigma < 0), for a unit u of eigenvalue: Spectra then finds
/// lambda / u. Its convergence test, tol max(|theta|, eps^(2/3)) on theta = 1 / (lambda / u -
/// sigma), is relative only while |theta| > eps^(2/3) = 4e-11; with u of the order of the first
/// eigenvalues (a power of two, so that scaling is exact) that holds at every scale of the mesh,
/// not only for areas above 1e-9 or so. The factorization is kept across solves.
class Shift_invert_ldlt
{
public:
  typedef double Scalar;

  Shift_invert_ldlt(const Eigen::SparseMatrix<double>& stiffness, const Eigen::VectorXd& mass, double unit = 1.)
    : m_stiffness(stiffness), m_mass(mass), m_unit(unit) {}

  Eigen::Index rows() const { return m_stiffness.rows(); }
  Eigen::Index cols() const { return m_stiffness.cols(); }

  void set_shift(double sigma)
  {
    if(m_factored && sigma == m_sigma)
      return; // reuse the factorization
    Eigen::SparseMatrix<double> shifted = m_stiffness;
    for(Eigen::Index i = 0; i < shifted.rows(); ++i)
      shifted.coeffRef(i, i) -= (m_unit * sigma) * m_mass[i];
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
    y.noalias() = m_unit * m_solver.solve(x);
  }

  /// the unit u of the eigenvalues Spectra sees
  double unit() const { return m_unit; }

private:
  const Eigen::SparseMatrix<double>& m_stiffness;
  const Eigen::VectorXd& m_mass;
  double m_unit;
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

/// Spectrum slicing: a component of at least 20 k vertices from which k >= 1.5 slice_size
/// eigenpairs are wanted is split into about k / slice_size windows, each solved around its own
/// shift. A Lanczos run with full re-orthogonalisation costs O(n ncv^2), ncv ~ 2.5 times the
/// window's count, so w windows cost about 1/w of one run in re-orthogonalisation, plus one
/// factorization each, and run in parallel. 50 (two windows for the default 100 pairs, one per
/// core here) beat 25 and 34 on the 100k-vertex sphere: below that, the extra factorizations
/// and the windows' overlaps cost more than the shorter bases save.
constexpr Eigen::Index slice_size = 50;

/// The smallest eigenpairs of a large component, by shift-invert Lanczos (Spectra): by
/// spectrum slicing when many are wanted, else (or if a slicing check fails) by one solve.
class Sparse_component_solver
{
public:
  /// `threads`: how many threads the spectrum slices may use (at least 1).
  Sparse_component_solver(Eigen::SparseMatrix<double>&& stiffness, Eigen::VectorXd&& mass, unsigned threads)
    : m_stiffness(std::move(stiffness)), m_mass(std::move(mass)),
      m_op(m_stiffness, m_mass, eigenvalue_unit(m_mass)), m_bop(m_mass), m_threads(threads)
  {
    // A small negative shift relative to the spectrum's scale (the first non-zero eigenvalue of
    // a surface of area A is of order 4 pi / A): L - sigma M is then positive definite.
    m_sigma = -1e-2 * 4. * 3.14159265358979323846 / m_mass.sum();
  }

  Eigen::Index size() const { return m_mass.size(); }

  /// The power of two nearest below 4 pi / A (Weyl's law: lambda_i ~ 4 pi i / A for area A).
  static double eigenvalue_unit(const Eigen::VectorXd& mass)
  {
    const double weyl = 4. * 3.14159265358979323846 / mass.sum();
    return std::isfinite(weyl) && weyl > 0. ? std::ldexp(1., std::ilogb(weyl)) : 1.;
  }

  /// the `k` smallest eigenpairs (requires 2 k + 1 <= size()).
  Component_eigenpairs solve(Eigen::Index k)
  {
    Component_eigenpairs e;
    if(solve_sliced(k, e))
      return e;
    return solve_single_window(k);
  }

  /// the `k` smallest eigenpairs by one shift-invert solve below the spectrum.
  Component_eigenpairs solve_single_window(Eigen::Index k)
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
      Solver solver(m_op, m_bop, k, ncv, m_sigma / m_op.unit());
      solver.init();
      nconv = solver.compute(Spectra::SortRule::LargestMagn, attempt == 0 ? 1000 : 3000, lanczos_tolerance,
                             Spectra::SortRule::SmallestAlge);
      if(solver.info() == Spectra::CompInfo::Successful)
      {
        Component_eigenpairs e;
        e.values = m_op.unit() * solver.eigenvalues();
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

  /// The `k` smallest eigenpairs by spectrum slicing; false if slicing does not apply or a
  /// check fails. The shifts are placed by Weyl's law and the inertia counts, unless given
  /// (increasing, positive; for tests). Windows j = 0..w-1 have shifts s_0 < ... < s_{w-1} inside the
  /// wanted part of the spectrum, each with its own LDL^T, whose inertia gives the exact number
  /// c_j of eigenvalues below s_j. Window j computes the eigenpairs nearest s_j; between s_{j-1}
  /// and s_j, a cut t_j is placed in a clear gap of the values both windows found, window j-1
  /// supplies the pairs below t_j and window j those above, and their number must be
  /// c_j - c_{j-1}. A last factorization, at a cut t above the k-th value, must count all the
  /// pairs kept below t. Pairs of different windows are then distinct eigenpairs, and the count
  /// proves that none is missing (Lanczos may miss a copy of a multiple eigenvalue).
  bool solve_sliced(Eigen::Index k, Component_eigenpairs& e, const std::vector<double>& given_shifts = std::vector<double>())
  {
    const Eigen::Index n = size();
    const double margin = 0.2;
    Eigen::Index w = given_shifts.empty() ? (k + slice_size / 2) / slice_size : static_cast<Eigen::Index>(given_shifts.size());
    if(w < 2 || (given_shifts.empty() && n < 20 * k) || 2 * k + 1 > n)
      return false;
    for(std::size_t j = 0; j < given_shifts.size(); ++j)
      if(!(given_shifts[j] > (j == 0 ? 0. : given_shifts[j - 1])))
        return false;
    prepare_fill_reducing_order();

    const double weyl = 4. * 3.14159265358979323846 / m_mass.sum(); // lambda_i ~ 4 pi i / A
    const double window = double(k) / double(w);
    std::vector<double> shifts = given_shifts;
    // 1.0123: keeps the first guesses off round values, which symmetric meshes may have
    if(shifts.empty())
      for(Eigen::Index j = 0; j < w; ++j)
        shifts.push_back(1.0123 * weyl * (double(j) + 0.5) * window);
    std::vector<Spectrum_slice> slices;
    for(int placement = 0; ; ++placement)
    {
      slices = std::vector<Spectrum_slice>(shifts.size());
      std::atomic<bool> factored(true);
      parallel_for(slices.size(), m_threads, [&](std::size_t j) {
        slices[j].factor.reset(new Shifted_ldlt);
        if(!slices[j].factor->factor(m_p_stiffness, m_p_mass, m_inv_sqrt_mass, shifts[j]))
          factored = false;
      });
      if(!factored)
        return false;
      // the counting function N(s) at the shifts tells how good the Weyl guess was; if a window
      // is off by more than a third, place the shifts again by interpolating N (once)
      std::vector<std::pair<double, double> > counting(1, std::make_pair(0., 1.)); // (s, N(s)), N(0+) = 1
      bool balanced = true;
      for(std::size_t j = 0; j < slices.size(); ++j)
      {
        const double c = double(slices[j].factor->below());
        counting.emplace_back(shifts[j], c);
        balanced = balanced && std::abs(c - (double(j) + 0.5) * window) < window / 3.;
      }
      if(balanced || placement == 1 || !given_shifts.empty())
        break;
      const double slope = counting.back().second > 1. ? (counting.back().second - 1.) / counting.back().first
                                                       : 1. / weyl;
      for(std::size_t j = 0; j < shifts.size(); ++j)
      {
        const double target = (double(j) + 0.5) * window;
        std::size_t i = 1;
        while(i < counting.size() && counting[i].second < target) ++i;
        if(i == counting.size())
          shifts[j] = counting.back().first + (target - counting.back().second) / slope;
        else
        {
          const std::pair<double, double>& a = counting[i - 1];
          const std::pair<double, double>& b = counting[i];
          shifts[j] = b.second > a.second ? a.first + (b.first - a.first) * (target - a.second) / (b.second - a.second)
                                          : 0.5 * (a.first + b.first);
        }
      }
      for(std::size_t j = 1; j < shifts.size(); ++j)
        if(!(shifts[j] > shifts[j - 1]) || !(shifts[0] > 0.))
          return false; // give up slicing
    }
    // windows whose shift is at or above the k-th eigenvalue are not needed
    while(!slices.empty() && slices.back().factor->below() >= k)
      slices.pop_back();
    w = static_cast<Eigen::Index>(slices.size());
    if(w < 2)
      return false;
    const std::size_t last = slices.size() - 1;

    // how many pairs each window asks for: half of the count to each neighbour's shift
    auto below = [&](std::size_t j) { return slices[j].factor->below(); };
    for(std::size_t j = 0; j < slices.size(); ++j)
    {
      const Eigen::Index down = (j == 0) ? below(0) : (below(j) - below(j - 1) + 1) / 2;
      const Eigen::Index up = (j == last) ? k - below(j) + 3 : (below(j + 1) - below(j) + 1) / 2;
      slices[j].nev = down + up + 2 + static_cast<Eigen::Index>(margin * double(down + up));
    }

    std::unique_ptr<Shifted_ldlt> top; // the check above the k-th value
    std::vector<double> cut(slices.size() + 1);
    cut[0] = -std::numeric_limits<double>::infinity();
    for(int pass = 0; pass < 2; ++pass)
    {
      // the last window first, as the top check follows it
      parallel_for(slices.size(), m_threads, [&](std::size_t i) {
        const std::size_t j = (i == 0) ? last : i - 1;
        if(slices[j].solved) return;
        solve_slice(slices[j], m_p_stiffness, m_sqrt_mass, weyl, static_cast<unsigned int>(1 + j + 1000 * pass));
        if(j == last && slices[j].solved) factor_top_check(slices[j], k, top, cut.back());
      });
      std::vector<bool> retry(slices.size(), false), moved(slices.size(), false);
      for(std::size_t j = 0; j < slices.size(); ++j)
        if(!slices[j].solved || !clear_of_shift(slices[j])) retry[j] = moved[j] = true;
      for(std::size_t j = 0; j < slices.size(); ++j)
        if(!retry[j] && (j == 0 || !retry[j - 1]))
        {
          bool ok = true;
          if(j == 0)
            ok = (slices[0].count(-std::numeric_limits<double>::infinity(), slices[0].factor->shift()) == below(0));
          else
            ok = place_cut(slices[j - 1], slices[j], cut[j]);
          if(!ok) retry[j] = true, retry[j == 0 ? 0 : j - 1] = true;
        }
      if(!top || top->below() != below(last) + slices[last].count(slices[last].factor->shift(), cut.back())
         || !(top->radius() < distance_to_values(slices[last], cut.back())))
        retry[last] = true;
      if(std::find(retry.begin(), retry.end(), true) == retry.end())
        break;
      if(pass == 1)
        return false;
      // a wider window; one that did not converge or has an eigenvalue too near its shift (for
      // which the inertia is not sure) gets its shift moved by a thousandth of a window
      std::atomic<bool> factored(true);
      parallel_for(slices.size(), m_threads, [&](std::size_t j) {
        if(!retry[j]) return;
        slices[j].solved = false;
        slices[j].nev += slices[j].nev / 2 + 2;
        if(moved[j] && !slices[j].factor->factor(m_p_stiffness, m_p_mass, m_inv_sqrt_mass,
                                                slices[j].factor->shift() + 1e-3 * weyl * window))
          factored = false;
      });
      if(!factored)
        return false;
    }

    // the pairs of window j in [cut_j, cut_{j+1}), sorted; the first k of them
    Eigen::Index total = 0;
    for(std::size_t j = 0; j < slices.size(); ++j)
      total += slices[j].count(cut[j], cut[j + 1]);
    if(total < k)
      return false;
    e.values.resize(k);
    e.vectors.resize(n, k);
    Eigen::Index col = 0;
    for(std::size_t j = 0; j < slices.size() && col < k; ++j)
      for(Eigen::Index i = 0; i < slices[j].values.size() && col < k; ++i)
      {
        const double x = slices[j].values[i];
        if(!(cut[j] <= x && x < cut[j + 1])) continue;
        e.values[col] = x;
        const auto psi = slices[j].vectors.col(i);
        for(Eigen::Index r = 0; r < n; ++r) // phi = M^{-1/2} psi, back to the component's order
          e.vectors(r, col) = m_inv_sqrt_mass[m_order[r]] * psi[m_order[r]];
        ++col;
      }
    e.complete = false;
    set_constant_mode(e, m_mass);
    return true;
  }

  const Eigen::SparseMatrix<double>& stiffness() const { return m_stiffness; }
  const Eigen::VectorXd& mass() const { return m_mass; }

private:
  /// L and M permuted by an approximate minimum degree ordering, computed once: every shift
  /// has the same sparsity pattern.
  void prepare_fill_reducing_order()
  {
    if(m_order.size() == static_cast<std::size_t>(size()))
      return;
    Eigen::AMDOrdering<int> amd;
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
    amd(m_stiffness, inverse);
    const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> p = inverse.inverse();
    m_p_stiffness = m_stiffness.twistedBy(p);
    m_p_stiffness.makeCompressed();
    m_order.resize(static_cast<std::size_t>(size()));
    m_p_mass.resize(size());
    for(Eigen::Index i = 0; i < size(); ++i) // row i of L is row p(i) of P L P^T
    {
      m_order[static_cast<std::size_t>(i)] = p.indices()[i];
      m_p_mass[p.indices()[i]] = m_mass[i];
    }
    m_sqrt_mass = m_p_mass.cwiseSqrt();
    m_inv_sqrt_mass = m_sqrt_mass.cwiseInverse();
  }

  /// distance from x to the nearest value of s
  static double distance_to_values(const Spectrum_slice& s, double x)
  {
    double d = std::numeric_limits<double>::infinity();
    for(Eigen::Index i = 0; i < s.values.size(); ++i) d = (std::min)(d, std::abs(s.values[i] - x));
    return d;
  }

  /// the inertia at the shift is exact: no value near it (a value within radius() would make
  /// the count unreliable; the nearest eigenvalue is the first a shift-invert solve finds)
  static bool clear_of_shift(const Spectrum_slice& s)
  {
    return s.factor->radius() < distance_to_values(s, s.factor->shift());
  }

  /// A gap is clear if it is wider than this, relative to the values: far above the
  /// eigenvalues' uncertainty (about lanczos_tolerance), far below the gaps of a spectrum.
  static constexpr double clear_gap = 1e-6;

  /// Places the cut between windows a (shift below) and b (shift above) in the widest gap of
  /// their values inside both reaches; checks the count of the pairs kept there.
  static bool place_cut(const Spectrum_slice& a, const Spectrum_slice& b, double& cut)
  {
    const double sa = a.factor->shift(), sb = b.factor->shift();
    const Eigen::Index expected = b.factor->below() - a.factor->below();
    const double lo = (std::max)(sa, sb - b.reach()), hi = (std::min)(sb, sa + a.reach());
    if(!(lo <= hi))
    {
      if(expected != 0 || a.count(sa, sb) != 0 || b.count(sa, sb) != 0) return false;
      cut = 0.5 * (sa + sb);
      return true;
    }
    std::vector<double> points(1, lo);
    for(const Spectrum_slice* s : {&a, &b})
      for(Eigen::Index i = 0; i < s->values.size(); ++i)
        if(lo < s->values[i] && s->values[i] < hi) points.push_back(s->values[i]);
    points.push_back(hi);
    std::sort(points.begin(), points.end());
    std::size_t widest = 0;
    for(std::size_t i = 1; i + 1 < points.size(); ++i)
      if(points[i + 1] - points[i] > points[widest + 1] - points[widest]) widest = i;
    const double gap = points[widest + 1] - points[widest];
    cut = 0.5 * (points[widest] + points[widest + 1]);
    if(!(gap > clear_gap * (std::max)(std::abs(cut), std::abs(sb))))
      return false;
    return a.count(sa, cut) + b.count(cut, sb) == expected;
  }

  /// After the last window: a cut in a clear gap above the k-th value (counting c below its
  /// shift), and the LDL^T there that must count them all.
  void factor_top_check(const Spectrum_slice& s, Eigen::Index k, std::unique_ptr<Shifted_ldlt>& top, double& cut)
  {
    top.reset();
    const double shift = s.factor->shift();
    std::vector<double> up;
    for(Eigen::Index i = 0; i < s.values.size(); ++i)
      if(s.values[i] > shift) up.push_back(s.values[i]);
    const std::size_t needed = static_cast<std::size_t>(k - s.factor->below()); // >= 1
    if(up.size() < needed + 1)
      return;
    // the first clear gap after the k-th value (at most 4 further), else the widest there
    std::size_t best = needed - 1;
    for(std::size_t i = needed - 1; i + 1 < up.size() && i < needed + 3; ++i)
    {
      if(up[i + 1] - up[i] > 1e-3 * up[i + 1]) { best = i; break; }
      if(up[i + 1] - up[i] > up[best + 1] - up[best]) best = i;
    }
    if(!(up[best + 1] - up[best] > clear_gap * up[best + 1]))
      return;
    cut = 0.5 * (up[best] + up[best + 1]);
    top.reset(new Shifted_ldlt);
    if(!top->factor(m_p_stiffness, m_p_mass, m_inv_sqrt_mass, cut))
      top.reset();
  }

  Eigen::SparseMatrix<double> m_stiffness;
  Eigen::VectorXd m_mass;
  Shift_invert_ldlt m_op;
  Diagonal_mass_product m_bop;
  double m_sigma;
  unsigned m_threads;
  // spectrum slicing, in the fill-reducing order
  std::vector<int> m_order;               // row r of the component is row m_order[r]
  Eigen::SparseMatrix<double> m_p_stiffness;
  Eigen::VectorXd m_p_mass, m_sqrt_mass, m_inv_sqrt_mass;
};

/// The eigenpairs of one connected component, in its own block of L and M.
struct Component_spectrum
{
  std::vector<std::size_t> vertices; // the component's vertex indices, ascending: row r is vertices[r]
  std::vector<double> eigenvalues;   // ascending; [0] is the constant mode's exact 0
  Eigen::MatrixXd eigenvectors;      // vertices.size() x eigenvalues.size(), M-orthonormal
  double area = 0.;                  // the sum of the (floored) masses of its vertices
};

/// The smallest eigenpairs of the block diagonal operator, one block per component: O(V N) memory
/// (a V x sum_c N_c matrix, zero outside each component, would be O(V C N)).
struct Laplace_beltrami_spectrum
{
  std::vector<Component_spectrum> components;
  std::vector<std::size_t> row;    // of each vertex, its row in its component's eigenvectors
  std::vector<double> vertex_mass; // the (floored) lumped mass used
};

/// Component c keeps its min(`requested`, n_c) smallest eigenpairs (n_c its number of vertices),
/// its constant mode included: the budget is per component, not shared, so that every component
/// with at least two vertices has non-constant modes. `threads` (at least 1) bounds the threads
/// of the solve.
inline Laplace_beltrami_spectrum
compute_laplace_beltrami_spectrum(const Eigen::SparseMatrix<double>& stiffness,
                                  const Eigen::VectorXd& mass_in,
                                  const std::vector<std::size_t>& component,
                                  std::size_t number_of_components,
                                  std::size_t requested,
                                  unsigned threads)
{
  CGAL_precondition(requested >= 1);
  const std::size_t nv = component.size();
  const std::size_t nc = number_of_components;
  Laplace_beltrami_spectrum result;

  // mass, floored
  const double mean_mass = mass_in.sum() / double(nv);
  if(!(mean_mass > 0.) || !std::isfinite(mean_mass))
    throw Invalid_input_error("Heat_kernel_diffusion_distance_3: the mesh has zero or non-finite area");
  Eigen::VectorXd mass = mass_in.cwiseMax(mass_floor * mean_mass);
  result.vertex_mass.assign(mass.data(), mass.data() + nv);

  // vertices of each component, and their rows
  result.components.resize(nc);
  result.row.resize(nv);
  for(std::size_t v = 0; v < nv; ++v)
  {
    Component_spectrum& s = result.components[component[v]];
    result.row[v] = s.vertices.size();
    s.vertices.push_back(v);
    s.area += mass[static_cast<Eigen::Index>(v)];
  }

  // A component whose triangles all have zero area (its vertices on a point or a line) has no
  // spectrum: its floored masses would give meaningless eigenvalues (zeros). A lone vertex is
  // fine: it only has its constant mode.
  for(std::size_t c = 0; c < nc; ++c)
  {
    const std::vector<std::size_t>& vs = result.components[c].vertices;
    if(vs.size() < 2)
      continue;
    double area = 0.;
    for(std::size_t v : vs)
      area += mass_in[static_cast<Eigen::Index>(v)];
    if(!(area > mass_floor * mean_mass * double(vs.size())))
      throw Invalid_input_error("Heat_kernel_diffusion_distance_3: connected component " + std::to_string(c) + " ("
                                + std::to_string(vs.size()) + " vertices, vertex " + std::to_string(vs.front())
                                + " among them) has zero area: all its triangles are degenerate, so it has no "
                                  "Laplace-Beltrami spectrum; remove it or repair it");
  }

  for(std::size_t c = 0; c < nc; ++c)
  {
    Component_spectrum& s = result.components[c];
    const std::vector<std::size_t>& vs = s.vertices;
    const Eigen::Index n = static_cast<Eigen::Index>(vs.size());
    const Eigen::Index k = static_cast<Eigen::Index>((std::min)(vs.size(), requested));

    // the blocks of L and M
    Eigen::SparseMatrix<double> lc(n, n);
    Eigen::VectorXd mc(n);
    {
      std::vector<Eigen::Triplet<double> > triplets;
      for(Eigen::Index j = 0; j < n; ++j)
      {
        const Eigen::Index g = static_cast<Eigen::Index>(vs[static_cast<std::size_t>(j)]);
        mc[j] = mass[g];
        for(Eigen::SparseMatrix<double>::InnerIterator it(stiffness, g); it; ++it)
          triplets.emplace_back(static_cast<Eigen::Index>(result.row[static_cast<std::size_t>(it.row())]), j, it.value());
      }
      lc.setFromTriplets(triplets.begin(), triplets.end());
      lc.makeCompressed();
    }

    Component_eigenpairs e;
    if(n <= static_cast<Eigen::Index>(dense_component_size) || 2 * k + 1 > n)
      e = dense_component_eigenpairs(lc, mc); // all n pairs
    else
    {
      Sparse_component_solver solver(std::move(lc), std::move(mc), threads);
      e = solver.solve(k);
    }
    CGAL_assertion(e.values.size() >= k && e.values[0] == 0.);

    // the constant mode first, then the others in ascending order (the solvers return them so;
    // a stable sort only guards against a degenerate block's rounding), the k first kept
    std::vector<Eigen::Index> order(static_cast<std::size_t>(e.values.size()));
    for(std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<Eigen::Index>(i);
    std::stable_sort(order.begin() + 1, order.end(),
                     [&e](Eigen::Index a, Eigen::Index b) { return e.values[a] < e.values[b]; });
    s.eigenvalues.resize(static_cast<std::size_t>(k));
    s.eigenvectors.resize(n, k);
    for(Eigen::Index i = 0; i < k; ++i)
    {
      s.eigenvalues[static_cast<std::size_t>(i)] = e.values[order[static_cast<std::size_t>(i)]];
      s.eigenvectors.col(i) = e.vectors.col(order[static_cast<std::size_t>(i)]);
    }
  }
  return result;
}

/// \endcond

} // namespace internal
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SPECTRAL_LAPLACE_BELTRAMI_SPECTRUM_H
