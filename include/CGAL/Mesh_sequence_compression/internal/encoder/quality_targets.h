// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The residuals of a lossy stream encoded for a quality rather than a rate (named parameters
// target_kg_error, max_vertex_error):
//
// - KG target: the squared error of the whole sequence is fixed by the target; the residual
//   steps take the shape of a Lagrangian allocation (rate_control.h: for that squared error,
//   then for the size it gave; the smaller stream is kept) and a common scale is searched, on
//   the closed-loop squared error (cheap: no entropy coding), until the KG error lies in
//   [0.97, 1] x the target.
// - Maximum vertex error: a guarantee. Frame 0 gets the fewest reference bits whose decoded
//   positions are within the bound; every later frame is quantized on a cubic lattice of step
//   2 E / sqrt(3) (any point is within E of its nearest lattice point) against the decoder's
//   own prediction (motion model and basis, computed with the decoder's functions), and each
//   quantized value is then moved towards zero while the vertex stays within the bound: the
//   bound is a ball, not a cube, and smaller values cost fewer bits. The caller checks the
//   reconstruction against the input (in double and rounded to float32) before keeping it.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_QUALITY_TARGETS_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_QUALITY_TARGETS_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/encoder_settings.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/lossy_encoding.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/rate_control.h>
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/geometry_coding.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/quantization.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/trajectory_basis.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// The errors of the decoder's reconstruction against the input, from its frames given one at
/// a time in order (reconstruct_frames()), so that the encoder never holds the reconstructed
/// sequence. Each sum runs in the order of the whole-sequence function it stands for
/// (squared_distance() over all coordinates, Mesh_sequence_compression::kg_error(),
/// Mesh_sequence_compression::rmse(); squared_spread() sums kg_error()'s denominator in its
/// order), so the doubles are the same as theirs.
class Decoded_errors
{
public:
  /// `spread` is squared_spread(input), the KG error's denominator (of the input alone, so
  /// computed once by the caller, not on every reconstruction).
  Decoded_errors(const Mesh_sequence& input, double spread) : input_(input), spread_(spread) {}

  /// Frame `f` of the reconstruction; frames come in order, 0 first.
  void add_frame(std::size_t f, const double* decoded)
  {
    CGAL_precondition(f == frames_ && f < input_.number_of_frames());
    const std::size_t V = input_.number_of_vertices();
    const double* a = input_.frame(f);
    double frame_squared = 0;
    for(std::size_t v = 0; v < V; ++v) {
      double d = 0, g = 0;
      for(int k = 0; k < 3; ++k) {
        const double x = decoded[3 * v + k];
        const double e = a[3 * v + k] - x, r = a[3 * v + k] - double(static_cast<float>(x));
        squared_ += e * e; // also the KG error's numerator, summed in the same order
        frame_squared += e * e;
        d += e * e;
        g += r * r;
        if(!std::isfinite(static_cast<float>(x))) within_float32_ = false;
      }
      max_squared_ = (std::max)(max_squared_, (std::max)(d, g));
    }
    const double frame_rmse = std::sqrt(frame_squared / double(V));
    rmse_squares_ += frame_rmse * frame_rmse;
    ++frames_;
  }

  /// the sum of the squared coordinate errors
  double squared_error() const { return squared_; }
  /// the largest distance of a vertex, the decoded position taken in double precision and
  /// rounded to float32 (the larger): what a caller writing the result to a PC2 file sees too
  double max_vertex_error() const { return std::sqrt(max_squared_); }
  /// Mesh_sequence_compression::kg_error(), in percent; 0 when every frame of the input is a
  /// single point (the error is undefined, and the input never moves away from its centroids)
  double kg_error() const { return spread_ > 0 ? 100.0 * std::sqrt(squared_ / spread_) : 0.0; }
  /// Mesh_sequence_compression::rmse()
  double rmse() const { return std::sqrt(rmse_squares_ / double(frames_)); }
  /// whether every decoded coordinate is a finite float32 value
  bool within_float32() const { return within_float32_; }

private:
  const Mesh_sequence& input_;
  const double spread_;
  double squared_ = 0, rmse_squares_ = 0, max_squared_ = 0;
  std::size_t frames_ = 0;
  bool within_float32_ = true;
};

/// What the decoder's rounding may add to the distance of a vertex on top of the coded error,
/// for coordinates of magnitude at most `magnitude`: the rounding to float32 of the output
/// (half an ulp a coordinate), and the double-precision arithmetic of the prediction, the
/// reconstruction and the rotation out of the coding axes (a few ulps, counted generously).
inline double rounding_allowance(double magnitude)
{
  if(!(magnitude > 0)) return 0;
  int exponent = 0;
  std::frexp(magnitude, &exponent); // magnitude < 2^exponent
  const double float_half_ulp = std::ldexp(1.0, exponent - 25);
  return std::sqrt(3.0) * (float_half_ulp + 256.0 * std::ldexp(1.0, exponent - 53));
}

/// The fewest reference bits in [4, 24] whose frame 0 decodes within `bound` of `xyz`, or 0 if
/// even 24 bits do not.
inline unsigned reference_bits_for_bound(const double* xyz, std::size_t V, double bound)
{
  for(unsigned bits = Quantization_grid::fewest_bits; bits <= Quantization_grid::most_bits; ++bits) {
    const std::vector<double> q = static_mesh_dequantized_positions(xyz, V, bits);
    double worst = 0;
    for(std::size_t i = 0; i < 3 * V; i += 3) {
      const double dx = q[i] - xyz[i], dy = q[i + 1] - xyz[i + 1], dz = q[i + 2] - xyz[i + 2];
      worst = (std::max)(worst, dx * dx + dy * dy + dz * dz);
    }
    if(std::sqrt(worst) <= bound) return bits;
  }
  return 0;
}

/// Quantizes the error `x - p` of one vertex on the lattice of step `q` within `bound`: the
/// nearest lattice point, then each value moved towards zero, largest first, while the vertex
/// stays within the bound. The distance is computed as the decoder reconstructs (p + n q).
/// Returns false if even the nearest lattice point is farther than `bound`.
inline bool quantize_within_bound(const double* x, const double* p, double q, double bound, std::int32_t* n)
{
  const double inv = 1 / q, bound2 = bound * bound;
  auto distance2 = [&](const std::int32_t* m) {
    double d = 0;
    for(int a = 0; a < 3; ++a) {
      const double e = x[a] - (p[a] + double(m[a]) * q);
      d += e * e;
    }
    return d;
  };
  for(int a = 0; a < 3; ++a) n[a] = quantize_residual(x[a] - p[a], inv, 0.5);
  if(!(distance2(n) <= bound2)) return false;
  for(bool moved = true; moved;) {
    moved = false;
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int i, int j) { return std::abs(n[i]) > std::abs(n[j]); });
    for(int a : order) {
      if(n[a] == 0) continue;
      std::int32_t m[3] = {n[0], n[1], n[2]};
      m[a] += n[a] > 0 ? -1 : 1;
      if(distance2(m) <= bound2) {
        std::copy(m, m + 3, n);
        moved = true;
      }
    }
  }
  return true;
}

/// The residuals of frames 1..F-1 of `seq` (in the coding axes) within `bound` of every vertex.
/// Returns false (and no residuals) when the bound cannot be kept with 32-bit values: the
/// caller then codes the sequence losslessly.
inline bool encode_residuals_within_bound(const Mesh_sequence& seq, Prediction_errors& errors,
                                          const Side_information& side, const Stream_header& header,
                                          const Encoder_settings& settings, double bound, Quantized_residuals& result)
{
  const std::size_t V = side.model.V, F = side.model.F;
  const double q = 2 * bound / std::sqrt(3.0);
  // the decoder refuses an escape beyond 2^30: keep every value far below
  if(!(q > 0) || errors.max_abs / q > std::ldexp(1.0, 28)) return false;
  Residual_trials trials(errors, side, header, settings);
  trials.release_residual(); // the values are quantized from the input and the prediction
  Quantized_residuals& out = trials.result();
  std::vector<double> prediction(3 * V);
  // The stream's size in bits with the basis coefficients' step `factor` q (infinite if the
  // bound cannot be kept): the basis is fitted in the mean-square sense, so its best precision
  // under a bound is found by trying.
  auto size_with_basis_step = [&](double factor) {
    settings.report("error bound", 0);
    trials.fit_basis(q * factor);
    for(int a = 0; a < 3; ++a) out.steps[a] = q;
    for(std::size_t i = 1; i < F; ++i) {
      predict_frame(side.model, side.frame0.data(), i, prediction.data());
      if(!out.basis.empty()) // the decoder's order: the motion prediction, then the basis
        add_basis_contribution(out.basis[(i - 1) / out.basis_group_frames], (i - 1) % out.basis_group_frames, V,
                               prediction.data());
      const double* x = seq.frame(i);
      std::int32_t* n = out.values.data() + 3 * V * (i - 1);
      for(std::size_t v = 0; v < V; ++v)
        if(!quantize_within_bound(x + 3 * v, prediction.data() + 3 * v, q, bound, n + 3 * v))
          return std::numeric_limits<double>::infinity();
    }
    return trials.code();
  };
  double best_factor = 1, best = size_with_basis_step(1), last = 1;
  if(trials.has_basis()) {
    // octaves in the direction that pays (factors 2^-2 .. 2^4), then the half octave beside the best
    const double up = size_with_basis_step(2);
    last = 2;
    const double direction = up < best ? 2.0 : 0.5;
    if(up < best) { best = up; best_factor = 2; }
    for(double f = best_factor * direction; f >= 0.25 && f <= 16; f *= direction) {
      const double bits = size_with_basis_step(f);
      last = f;
      if(!(bits < best)) break;
      best = bits;
      best_factor = f;
    }
    for(double f : {best_factor * std::sqrt(2.0), best_factor / std::sqrt(2.0)}) {
      const double bits = size_with_basis_step(f);
      last = f;
      if(bits < best) { best = bits; best_factor = f; break; }
    }
  }
  if(!(best < std::numeric_limits<double>::infinity())) return false;
  if(last != best_factor) size_with_basis_step(best_factor);
  result = std::move(out);
  return true;
}

/// Squared distance between two position arrays of `count` doubles.
inline double squared_distance(const double* a, const double* b, std::size_t count)
{
  double d = 0;
  for(std::size_t i = 0; i < count; ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return d;
}

/// The KG error's denominator: the squared distances of the vertices to their frame's centroid.
inline double squared_spread(const Mesh_sequence& seq)
{
  const std::size_t V = seq.number_of_vertices();
  double s = 0;
  for(std::size_t f = 0; f < seq.number_of_frames(); ++f) {
    const double* x = seq.frame(f);
    double c[3] = {0, 0, 0};
    for(std::size_t v = 0; v < V; ++v)
      for(int k = 0; k < 3; ++k) c[k] += x[3 * v + k];
    for(int k = 0; k < 3; ++k) c[k] /= double(V);
    for(std::size_t v = 0; v < V; ++v)
      for(int k = 0; k < 3; ++k) s += (x[3 * v + k] - c[k]) * (x[3 * v + k] - c[k]);
  }
  return s;
}

/// Finds t in [t_min, t_max] with g(t) in [g_lo, g_hi], for g growing with t up to jumps,
/// starting at t = 0: a bracket by octaves, then regula falsi until the bracket is narrower
/// than 1e-4 octave. Returns the largest t evaluated with g(t) <= g_hi (`t_min` if none);
/// `hit` tells whether it lies in the window, `above` is the smallest t evaluated with
/// g(t) > g_hi (`t_max` if none).
template <typename G>
double search_increasing(const G& g, double t_min, double t_max, double g_lo, double g_hi, bool& hit, double& above)
{
  double best = t_min;
  hit = false;
  above = t_max;
  auto admit = [&](double t, double gt) {
    if(gt <= g_hi && t > best) best = t;
    if(gt > g_hi && t < above) above = t;
    if(gt >= g_lo && gt <= g_hi) { best = t; hit = true; }
    return hit;
  };
  const double aim = 0.5 * (g_lo + g_hi);
  double xlo = 0, glo = g(0), xhi = 0, ghi = glo;
  if(admit(0, glo)) return best;
  while(glo < aim && xhi < t_max) { // below the window: coarser
    xlo = xhi; glo = ghi;
    xhi = (std::min)(t_max, xhi + 1);
    ghi = g(xhi);
    if(admit(xhi, ghi)) return best;
    if(ghi > aim) break;
  }
  while(glo > aim && xlo > t_min) { // above the window: finer
    xhi = xlo; ghi = glo;
    xlo = (std::max)(t_min, xlo - 1);
    glo = g(xlo);
    if(admit(xlo, glo)) return best;
  }
  for(int it = 0; glo < aim && ghi > aim && it < 40 && xhi - xlo > 1e-4; ++it) {
    double t = xlo - (glo - aim) * (xhi - xlo) / (ghi - glo);
    if(!(t > xlo && t < xhi)) t = 0.5 * (xlo + xhi);
    const double gt = g(t);
    if(admit(t, gt)) return best;
    if(gt < aim) { xlo = t; glo = gt; } else { xhi = t; ghi = gt; }
  }
  return best;
}

/// The residuals of frames 1..F-1 for a total squared error (frame 0's `frame0_error` included)
/// in [0.97^2, 1] x `max_error` (aiming at 0.985^2 x), the residual steps scaled by 2^-`shrink`
/// below what the search finds (the caller's correction when the exact KG error comes out above
/// the target).
/// \throws Invalid_input_error if frame 0 alone exceeds the window.
/// With a basis, `errors.residual` is freed once read (Residual_trials::release_residual()).
inline Quantized_residuals encode_residuals_for_distortion(Prediction_errors& errors, const Side_information& side,
                                                           const Stream_header& header, const Encoder_settings& settings,
                                                           double max_error, double frame0_error, double shrink = 0)
{
  const double hi_ok = max_error, lo_ok = 0.97 * 0.97 * max_error, aim = 0.985 * 0.985 * max_error;
  if(!(frame0_error < lo_ok))
    throw Invalid_input_error("Mesh_sequence_encoder: the target KG error of " + format_rate(settings.target_kg_error)
                              + " % is below what frame 0 at " + std::to_string(settings.reference_bits)
                              + " reference quantization bits allows; raise reference_quantization_bits or the target");
  Residual_trials trials(errors, side, header, settings);
  Quantized_residuals& out = trials.result();
  const double zero_step = errors.max_abs > 0 ? 4 * errors.max_abs : 1.0;
  std::array<double, 3> base{{1, 1, 1}}; // no residual: any step codes zeros
  const double min_step = errors.max_abs * std::ldexp(1.0, -29); // keeps every quantized value in 32 bits
  double fitted = std::numeric_limits<double>::quiet_NaN();
  bool fitted_with_section = false;
  // the squared error with the basis fitted for the scale 2^xb and the residuals quantized at 2^xr
  auto distortion = [&](double xb, double xr, bool write) {
    if(!(xb == fitted) || (write && !fitted_with_section)) {
      trials.fit_basis(std::cbrt(base[0] * base[1] * base[2]) * std::exp2(xb), write);
      fitted = xb;
      fitted_with_section = write;
    }
    const double steps[3] = {base[0] * std::exp2(xr), base[1] * std::exp2(xr), base[2] * std::exp2(xr)};
    settings.report("quality control", 0.5);
    return frame0_error + trials.quantize(steps);
  };
  // A point in the window for the steps' shape `shape`: the basis's scale and the residuals'.
  struct Point { std::array<double, 3> shape; double xb, xr; };
  auto find_point = [&](const std::array<double, 3>& shape) {
    base = shape;
    fitted = std::numeric_limits<double>::quiet_NaN();
    const double min_base = (std::min)({base[0], base[1], base[2]});
    const double x_min = (std::min)(0.0, std::log2(min_step / min_base)), x_max = (std::max)(0.0, std::log2(zero_step / min_base));
    const double g_lo = std::log(lo_ok / aim), g_hi = std::log(hi_ok / aim);
    bool hit = false;
    double above = x_max;
    // one scale for both: the basis's components come and go with its step, so D(x) may jump
    // over the window; then the basis stays that of the smallest scale above the window, and
    // finer residual steps alone (D continuous in them, up to rounding) bring D into it
    Point p{shape, 0, 0};
    p.xb = p.xr = search_increasing([&](double t) { return std::log(distortion(t, t, false) / aim); }, x_min, x_max, g_lo,
                                    g_hi, hit, above);
    if(!hit && above < x_max) {
      const double from = above;
      const double t = search_increasing([&](double u) { return std::log(distortion(from, from + u, false) / aim); },
                                         (std::min)(0.0, x_min - from), 0.0, g_lo, g_hi, hit, above);
      if(hit) { p.xb = from; p.xr = from + t; } // else (not seen) below the window, p as it was
    }
    return p;
  };
  // The stream's size in bits at `p`.
  auto size_at = [&](const Point& p) {
    base = p.shape;
    fitted = std::numeric_limits<double>::quiet_NaN();
    distortion(p.xb, p.xr - shrink, true);
    return trials.code();
  };
  if(!(errors.max_abs > 0)) {
    size_at(Point{base, 0, 0});
    return std::move(out);
  }
  // the Lagrangian allocation of both shapes below, read before the residuals are freed
  const std::size_t count = trials.number_of_values() / 3;
  const Lagrangian_allocation allocation(errors.residual.data(), count, min_step, settings.rounding);
  trials.release_residual();
  // The minimum rate (every residual zero, no basis), as the rate control measures it.
  fitted = std::numeric_limits<double>::infinity();
  trials.fit_basis(std::numeric_limits<double>::infinity(), true);
  const double zero_steps[3] = {zero_step, zero_step, zero_step};
  trials.quantize(zero_steps);
  const double minimum_bits = trials.code();
  // Two shapes of the steps, the stream kept the smaller: the Lagrangian allocation for the
  // squared error, and the rate control's allocation for the size that one gave (the first
  // estimates the error without the basis, which removes most of it, so its multiplier may be
  // far from the rate control's).
  const Point first = find_point(allocation_steps(allocation, aim - frame0_error, true, min_step));
  const double first_bits = size_at(first);
  const Point second = find_point(allocation_steps(allocation, (std::max)(0.0, first_bits - minimum_bits), false, min_step));
  const double second_bits = size_at(second);
  if(first_bits < second_bits) size_at(first);
  out.minimum_bpvf = minimum_bits / (double(side.model.V) * double(side.model.F));
  return std::move(out);
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_QUALITY_TARGETS_H
