// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Rate control of the residuals, in two stages.
//
// 1. The bit allocation of Hachani et al. (eqs. 6-12): the residuals form three subbands
//    (x, y, z). For each subband a and each step q of a geometric grid (4 steps per octave),
//    D_a(q) = sum of squared quantization errors and R_a(q) = (count) x (zero-order entropy of
//    round(S_a / q)) bits, on a deterministic subsample of at most 2^18 values per subband.
//    For a multiplier lambda each subband takes the step minimising D_a + lambda R_a; lambda is
//    found by bisection so that sum_a R_a meets the residual budget.
// 2. The entropy model is not the coder (the coder has contexts, adapts, has overheads), so
//    the three steps are then scaled by one common factor s, searched on the *real* coded
//    size of the whole stream until it lands in the tolerance window (regula falsi on
//    log size against log s, inside a bracket found by doubling). Everything is
//    deterministic: the same input gives the same steps and the same bytes.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_RATE_CONTROL_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_RATE_CONTROL_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <CGAL/Mesh_sequence_compression/internal/residual_coding/quantization.h>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// D_a(q) and R_a(q) of one subband over a step grid.
struct Subband_curve
{
  std::vector<double> step, distortion, bits; // totals over the whole subband
};

inline Subband_curve subband_curve(const double* residuals, std::size_t count, std::size_t stride, std::size_t offset,
                                   const std::vector<double>& steps, double rounding)
{
  Subband_curve c;
  c.step = steps;
  const std::size_t max_samples = std::size_t(1) << 18;
  const std::size_t every = (std::max)(std::size_t(1), (count + max_samples - 1) / max_samples);
  std::vector<double> s;
  s.reserve(count / every + 1);
  for(std::size_t i = 0; i < count; i += every) s.push_back(residuals[i * stride + offset]);
  const double scale = double(count) / double((std::max)(std::size_t(1), s.size()));
  const int span = 4096;
  std::vector<std::uint32_t> histogram(2 * span + 1);
  for(double q : steps) {
    std::fill(histogram.begin(), histogram.end(), 0u);
    const double inv = 1.0 / q;
    double d = 0, escape_bits = 0;
    for(double r : s) {
      const std::int32_t n = quantize_residual(r, inv, rounding);
      const double e = r - double(n) * q;
      d += e * e;
      if(n >= -span && n <= span) ++histogram[std::size_t(n + span)];
      else escape_bits += 2.0 * std::log2(std::abs(double(n))) + 2.0; // Exp-Golomb-like cost
    }
    double h = 0;
    for(std::uint32_t k : histogram)
      if(k) h -= double(k) * std::log2(double(k) / double(s.size()));
    c.distortion.push_back(d * scale);
    c.bits.push_back((h + escape_bits) * scale);
  }
  return c;
}

/// The curves of the three subbands (interleaved x y z in `residuals`, `count` values each)
/// over a geometric grid of steps (4 per octave) around each subband's RMS, and the choice of
/// a step per subband for a Lagrange multiplier.
class Lagrangian_allocation
{
public:
  Lagrangian_allocation(const double* residuals, std::size_t count, double min_step, double rounding)
  {
    std::array<double, 3> rms{{0, 0, 0}};
    for(int a = 0; a < 3; ++a) {
      double s = 0;
      for(std::size_t i = 0; i < count; ++i) s += residuals[3 * i + a] * residuals[3 * i + a];
      rms[a] = count ? std::sqrt(s / double(count)) : 0.0;
      rms_all_ = (std::max)(rms_all_, rms[a]);
    }
    if(!(rms_all_ > 0)) return;
    for(int a = 0; a < 3; ++a) {
      const double base = rms[a] > 0 ? rms[a] : rms_all_;
      std::vector<double> steps;
      for(int j = 0; j <= 80; ++j) steps.push_back((std::max)(min_step, base * std::exp2(double(j) / 4.0 - 14.0)));
      curve_[a] = subband_curve(residuals, count, 3, std::size_t(a), steps, rounding);
    }
  }

  /// false when every residual is zero (any positive step then codes them)
  bool any() const { return rms_all_ > 0; }

  /// The steps minimising D + lambda R per subband, and their total rate and distortion.
  std::array<double, 3> choose(double lambda, double& bits, double& distortion) const
  {
    std::array<double, 3> steps{{1, 1, 1}};
    bits = distortion = 0;
    for(int a = 0; a < 3; ++a) {
      const Subband_curve& c = curve_[a];
      std::size_t best = 0;
      double best_cost = c.distortion[0] + lambda * c.bits[0];
      for(std::size_t j = 1; j < c.step.size(); ++j) {
        const double cost = c.distortion[j] + lambda * c.bits[j];
        if(cost < best_cost) { best_cost = cost; best = j; }
      }
      steps[a] = c.step[best];
      bits += c.bits[best];
      distortion += c.distortion[best];
    }
    return steps;
  }

  /// The steps for the largest rate not above `budget_bits` (`distortion_budget` false), or
  /// for the least rate whose distortion is not above `budget` (true), by bisection on the
  /// natural log of lambda (the rate does not increase with lambda, the distortion does not
  /// decrease).
  std::array<double, 3> steps_for_budget(double budget, bool distortion_budget) const
  {
    double lo = -200, hi = 200, bits = 0, distortion = 0;
    for(int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (lo + hi);
      choose(std::exp(mid), bits, distortion);
      if(distortion_budget ? distortion <= budget : bits > budget) lo = mid;
      else hi = mid;
    }
    return choose(std::exp(distortion_budget ? lo : hi), bits, distortion);
  }

private:
  std::array<Subband_curve, 3> curve_;
  double rms_all_ = 0;
};

/// The steps of an allocation for `budget` (bits, or squared error if `distortion_budget`);
/// when every residual is zero, any positive step: `min_step` (or the smallest double).
inline std::array<double, 3> allocation_steps(const Lagrangian_allocation& allocation, double budget,
                                              bool distortion_budget, double min_step)
{
  if(!allocation.any()) return {{(std::max)(min_step, 1e-300), (std::max)(min_step, 1e-300), (std::max)(min_step, 1e-300)}};
  return allocation.steps_for_budget(budget, distortion_budget);
}

/// Stage 1: steps of the three subbands (interleaved x y z in `residuals`, `count` values
/// each) for a residual budget of `budget_bits`, by bisection on the Lagrange multiplier.
inline std::array<double, 3> lagrangian_steps(const double* residuals, std::size_t count, double budget_bits,
                                              double min_step, double rounding)
{
  return allocation_steps(Lagrangian_allocation(residuals, count, min_step, rounding), budget_bits, false, min_step);
}

/// The steps of stage 1 for a squared-error budget of `budget` instead (the KG target): the
/// least rate whose estimated squared error is not above it.
inline std::array<double, 3> lagrangian_steps_for_distortion(const double* residuals, std::size_t count, double budget,
                                                             double min_step, double rounding)
{
  return allocation_steps(Lagrangian_allocation(residuals, count, min_step, rounding), budget, true, min_step);
}

/// Stage 2: finds x = log2(scale) in [x_min, x_max] such that `size(x)` (total bits,
/// decreasing in x up to small jumps) lies in [lo_ok, hi_ok], aiming at `aim`. Returns the
/// x found, or the best one known (the largest size not above hi_ok) if the window cannot be
/// hit. `size` is called at most `max_evaluations` times. With `extrapolate`, the bracket grows
/// by the secant of log(size) through the last two points (1 to 8 units a step) rather than by
/// one unit: for a first guess far off (the trajectory basis makes the Lagrangian allocation of
/// stage 1, computed without it, several octaves too coarse).
template <typename Size>
double find_scale(Size size, double aim, double lo_ok, double hi_ok, double x_min, double x_max, int max_evaluations,
                  int& evaluations, bool extrapolate = false)
{
  evaluations = 0;
  double best_x = x_max, best_bits = -1; // best under hi_ok
  auto eval = [&](double x) {
    const double b = size(x);
    ++evaluations;
    if(b <= hi_ok && b > best_bits) { best_bits = b; best_x = x; }
    return b;
  };
  auto inside = [&](double b) { return b >= lo_ok && b <= hi_ok; };
  // the next step of the bracket from (x, b), the previous point (xp, bp), in direction `sign`
  auto stride = [&](double x, double b, double xp, double bp, double sign) {
    if(!extrapolate || !(x != xp) || !(b > 0) || !(bp > 0)) return 1.0;
    const double slope = (std::log(b) - std::log(bp)) / (x - xp);
    const double dx = (std::log(aim) - std::log(b)) / slope;
    if(!std::isfinite(dx) || dx * sign <= 0) return 1.0;
    return (std::min)(8.0, (std::max)(1.0, 1.1 * std::abs(dx)));
  };
  double x0 = (std::min)(x_max, (std::max)(x_min, 0.0));
  double b0 = eval(x0);
  if(inside(b0)) return x0;
  // Bracket: xa with size above the window, xb with size below it.
  double xa, ba, xb, bb;
  if(b0 > hi_ok) {
    xa = x0; ba = b0;
    double x = x0, b = b0, xp = x0, bp = b0;
    while(b > hi_ok) {
      if(x >= x_max || evaluations >= max_evaluations) return best_x;
      const double step = stride(x, b, xp, bp, 1.0);
      xp = x; bp = b;
      xa = x; ba = b;
      x = (std::min)(x_max, x + step);
      b = eval(x);
      if(inside(b)) return x;
    }
    xb = x; bb = b;
  } else {
    xb = x0; bb = b0;
    double x = x0, b = b0, xp = x0, bp = b0;
    while(b < lo_ok) {
      if(x <= x_min || evaluations >= max_evaluations) return best_x;
      const double step = stride(x, b, xp, bp, -1.0);
      xp = x; bp = b;
      xb = x; bb = b;
      x = (std::max)(x_min, x - step);
      b = eval(x);
      if(inside(b)) return x;
    }
    xa = x; ba = b;
  }
  // Regula falsi (Illinois) on log(size) - log(aim).
  double fa = std::log(ba) - std::log(aim), fb = std::log(bb) - std::log(aim);
  int side = 0;
  while(evaluations < max_evaluations && xb - xa > 1e-9) { // x = log2 of a step ratio: dimensionless
    double x = xa - fa * (xb - xa) / (fb - fa);
    if(!(x > xa && x < xb)) x = 0.5 * (xa + xb);
    const double b = eval(x);
    if(inside(b)) return x;
    const double f = std::log(b) - std::log(aim);
    if(b > hi_ok) {
      xa = x; fa = f;
      if(side == -1) fb *= 0.5;
      side = -1;
    } else {
      xb = x; fb = f;
      if(side == 1) fa *= 0.5;
      side = 1;
    }
  }
  return best_x;
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_RATE_CONTROL_H
