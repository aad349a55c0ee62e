// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the encoder's rate control: the rate-distortion curves of the subbands on data of
// known entropy, the Lagrangian bit allocation (monotone in the budget, within it) and the
// search of the common scale on a synthetic size function.

#include "test_support.h"

#include <CGAL/Mesh_sequence_compression/internal/encoder/rate_control.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

namespace MI = CGAL::Mesh_sequence_compression::internal;

// ------------------------------------------------------------------------ subband curves

MSC_TEST_CASE("subband_curve/known_data")
{
  const std::vector<double> steps = {0.25, 1, 10};
  // All zeros: no distortion and no rate at any step.
  const std::vector<double> zeros(300, 0.0);
  const MI::Subband_curve z = MI::subband_curve(zeros.data(), 100, 3, 1, steps, 0.5);
  MSC_REQUIRE(z.step == steps && z.distortion.size() == 3 && z.bits.size() == 3);
  for(std::size_t j = 0; j < 3; ++j) MSC_CHECK(z.distortion[j] == 0 && z.bits[j] == 0);
  // A constant subband: one symbol (no rate); its distortion is the rounding error squared.
  std::vector<double> c(3 * 50, 99.0); // other subbands: anything
  for(std::size_t i = 0; i < 50; ++i) c[3 * i + 2] = 3.3;
  const MI::Subband_curve k = MI::subband_curve(c.data(), 50, 3, 2, steps, 0.5);
  for(std::size_t j = 0; j < 3; ++j) MSC_CHECK(k.bits[j] == 0);
  MSC_CHECK_CLOSE(k.distortion[0], 50 * 0.05 * 0.05, 1e-9);  // 3.3 = 13 x 0.25 + 0.05
  MSC_CHECK_CLOSE(k.distortion[1], 50 * 0.3 * 0.3, 1e-9);
  MSC_CHECK_CLOSE(k.distortion[2], 50 * 3.3 * 3.3, 1e-9);    // all in the zero bin
  // Two equally likely values: one bit per value, until both fall in one bin.
  std::vector<double> two(64);
  for(std::size_t i = 0; i < 64; ++i) two[i] = i % 2 ? 2.0 : -2.0;
  const MI::Subband_curve t = MI::subband_curve(two.data(), 64, 1, 0, steps, 0.5);
  MSC_CHECK_CLOSE(t.bits[0], 64.0, 1e-9);
  MSC_CHECK_CLOSE(t.bits[1], 64.0, 1e-9);
  MSC_CHECK(t.distortion[0] == 0 && t.distortion[1] == 0);
  MSC_CHECK(t.bits[2] == 0 && t.distortion[2] == 64 * 4.0);
  // A dead zone moves 2.0 to zero at step 4 (2 / 4 + 0.25 < 1), not with rounding to nearest.
  const MI::Subband_curve dz = MI::subband_curve(two.data(), 64, 1, 0, {4.0}, 0.25);
  const MI::Subband_curve nr = MI::subband_curve(two.data(), 64, 1, 0, {4.0}, 0.5);
  MSC_CHECK(dz.bits[0] == 0 && dz.distortion[0] == 64 * 4.0);
  MSC_CHECK_CLOSE(nr.bits[0], 64.0, 1e-9);
  // Values beyond the histogram are escapes, charged 2 log2 |n| + 2 bits each.
  const std::vector<double> big(10, 1e6);
  const MI::Subband_curve e = MI::subband_curve(big.data(), 10, 1, 0, {1.0}, 0.5);
  MSC_CHECK_CLOSE(e.bits[0], 10 * (2 * std::log2(1e6) + 2), 1e-6);
  // Subsampled beyond 2^18 values, scaled back to the whole subband.
  const std::size_t n = (std::size_t(1) << 19) + 3;
  const std::vector<double> many(n, 0.6);
  const MI::Subband_curve s = MI::subband_curve(many.data(), n, 1, 0, {1.0}, 0.5);
  MSC_CHECK_CLOSE(s.distortion[0], double(n) * 0.16, 1e-6 * double(n));
}

// ------------------------------------------------------------------------ bit allocation

namespace {

std::vector<double> gaussian_residuals(std::size_t count, const double sigma[3], unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 1);
  std::vector<double> r(3 * count);
  for(std::size_t i = 0; i < count; ++i)
    for(int a = 0; a < 3; ++a) r[3 * i + a] = sigma[a] * n(rng);
  return r;
}

double curve_bits(const std::vector<double>& r, std::size_t count, const std::array<double, 3>& steps, double rounding)
{
  double bits = 0;
  for(int a = 0; a < 3; ++a) bits += MI::subband_curve(r.data(), count, 3, std::size_t(a), {steps[a]}, rounding).bits[0];
  return bits;
}

} // namespace

MSC_TEST_CASE("lagrangian_steps/monotone_and_within_budget")
{
  const std::size_t count = 4000;
  const double sigma[3] = {1.0, 0.2, 3.0};
  const std::vector<double> r = gaussian_residuals(count, sigma, 2);
  std::array<double, 3> previous{{1e300, 1e300, 1e300}};
  for(double bits_per_value : {0.05, 0.2, 0.5, 1.0, 2.0, 3.0, 5.0, 8.0}) {
    const double budget = bits_per_value * 3 * count;
    const std::array<double, 3> steps = MI::lagrangian_steps(r.data(), count, budget, 1e-9, 0.5);
    for(int a = 0; a < 3; ++a) {
      MSC_CHECK(steps[a] > 0);
      MSC_CHECK(steps[a] <= previous[a]); // more budget: smaller or equal steps
    }
    MSC_CHECK(curve_bits(r, count, steps, 0.5) <= budget * (1 + 1e-12));
    // At a high rate the allocation is nearly even in distortion: equal steps within the grid's
    // quarter octaves.
    if(bits_per_value >= 5)
      for(int a = 1; a < 3; ++a) MSC_CHECK(std::abs(std::log2(steps[a] / steps[0])) <= 0.5 + 1e-9);
    previous = steps;
  }
  // The minimum step bounds the steps from below.
  const std::array<double, 3> fine = MI::lagrangian_steps(r.data(), count, 1e12, 0.01, 0.5);
  for(int a = 0; a < 3; ++a) MSC_CHECK(fine[a] == 0.01);
  // Nothing to code: every step is the minimum step.
  const std::vector<double> zeros(3 * 100, 0.0);
  const std::array<double, 3> z = MI::lagrangian_steps(zeros.data(), 100, 1000, 0.5, 0.5);
  MSC_CHECK(z[0] == 0.5 && z[1] == 0.5 && z[2] == 0.5);
  const std::array<double, 3> z0 = MI::lagrangian_steps(zeros.data(), 100, 1000, 0, 0.5);
  MSC_CHECK(z0[0] > 0 && z0[0] == 1e-300);
  // A zero subband beside others takes the others' scale and costs nothing.
  std::vector<double> flat = r;
  for(std::size_t i = 0; i < count; ++i) flat[3 * i + 1] = 0;
  const std::array<double, 3> f = MI::lagrangian_steps(flat.data(), count, 2.0 * 3 * count, 1e-9, 0.5);
  MSC_CHECK(MI::subband_curve(flat.data(), count, 3, 1, {f[1]}, 0.5).bits[0] == 0);
}

// ------------------------------------------------------------------------ scale search

MSC_TEST_CASE("find_scale/hits_the_window")
{
  // A smooth size, 1e6 bits at scale 1, halving per doubling of the scale.
  int evaluations = 0;
  auto smooth = [](double x) { return 1e6 * std::exp2(-x); };
  for(double aim : {1e6, 2.5e5, 1.7e4, 3e6, 4e7}) {
    const double x = MI::find_scale(smooth, aim, 0.99 * aim, 1.01 * aim, -20, 20, 30, evaluations);
    MSC_CHECK(smooth(x) >= 0.99 * aim && smooth(x) <= 1.01 * aim);
    MSC_CHECK(evaluations <= 12);
  }
  MSC_CHECK(MI::find_scale(smooth, 1e6, 0.99e6, 1.01e6, -20, 20, 30, evaluations) == 0.0 && evaluations == 1);
  // A size with small jumps (a staircase), decreasing overall: still found.
  auto stairs = [](double x) { return std::floor(1e6 * std::exp2(-x) / 500.0) * 500.0 + 1000.0 * std::sin(7 * x); };
  const double xs = MI::find_scale(stairs, 1.3e5, 1.29e5, 1.31e5, -20, 20, 40, evaluations);
  MSC_CHECK(stairs(xs) >= 1.29e5 && stairs(xs) <= 1.31e5);
  // A window the size jumps over: the best known x, the largest size not above the window.
  auto jump = [](double x) { return x < 3.0 ? 2e6 : 1e5; };
  const double xj = MI::find_scale(jump, 5e5, 4.9e5, 5.1e5, -20, 20, 40, evaluations);
  MSC_CHECK(jump(xj) == 1e5 && xj >= 3.0);
  MSC_CHECK(evaluations <= 40);
  // Out of reach within [x_min, x_max]: the end of the range, never more evaluations than allowed.
  const double xr = MI::find_scale(smooth, 1.0, 0.99, 1.01, -4, 4, 50, evaluations);
  MSC_CHECK(xr == 4.0);
  const double xl = MI::find_scale(smooth, 1e12, 0.99e12, 1.01e12, -4, 4, 50, evaluations);
  MSC_CHECK(xl == -4.0 && evaluations <= 50); // the largest size known, at x_min
  MI::find_scale(smooth, 1.0, 0.99, 1.01, -40, 40, 5, evaluations);
  MSC_CHECK(evaluations <= 5);
}

MSC_TEST_MAIN()
