// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The residual sections of a lossy stream: the prediction errors of frames 1..F-1 against the
// dequantized model (closed loop), first approximated by a trajectory basis (unless the
// paper's scheme is asked for), then what is left quantized with the per-axis steps that the
// rate control (rate_control.h) chooses so that the real size of the whole stream meets the
// target. The basis's coefficient step follows the residual steps (their geometric mean):
// in an orthonormal basis a uniform step is the rate-distortion optimum at high rate.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_LOSSY_ENCODING_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_LOSSY_ENCODING_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/encoder_settings.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/rate_control.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/side_information.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/trajectory_basis_fitting.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/quantization.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/residual_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/trajectory_basis.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/stream_header.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/principal_axes.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// The errors of frames 1..F-1 against their motion prediction (3 V per frame). The
/// predictions themselves are not kept (an array of the whole sequence's size): whoever needs
/// one computes it again with predict_frame(), which gives the same doubles.
struct Prediction_errors
{
  std::vector<double> residual;
  double max_abs = 0; // the largest |residual|
};

inline Prediction_errors prediction_errors(const Mesh_sequence& seq, const Side_information& side)
{
  const std::size_t V = seq.number_of_vertices(), F = seq.number_of_frames(), n = 3 * V * (F - 1);
  Prediction_errors e;
  e.residual.resize(n);
  std::vector<double> prediction(3 * V);
  for(std::size_t i = 1; i < F; ++i) {
    const double* p = prediction.data();
    predict_frame(side.model, side.frame0.data(), i, prediction.data());
    const double* x = seq.frame(i);
    double* r = e.residual.data() + 3 * V * (i - 1);
    for(std::size_t j = 0; j < 3 * V; ++j) {
      r[j] = x[j] - p[j];
      e.max_abs = (std::max)(e.max_abs, std::abs(r[j]));
    }
  }
  return e;
}

/// What the rate control settled on.
struct Quantized_residuals
{
  Section_payload section;
  Section_payload basis_section;     // empty without a trajectory basis
  std::vector<Basis_group> basis;    // the decoder's groups (empty without a trajectory basis)
  std::size_t basis_group_frames = 0;
  std::size_t basis_components = 0;  // summed over the groups
  std::vector<std::int32_t> values; // 3 V per frame 1..F-1
  double steps[3] = {1, 1, 1};
  std::size_t iterations = 0;        // complete residual codings run
  double minimum_bpvf = 0;           // the rate with every residual quantized to zero

  /// the sections of the stream, in the order of the header made by make_stream_header().
  std::vector<const Section_payload*> payloads(const Side_information& side) const
  {
    return stream_payloads(side, section, basis.empty() ? nullptr : &basis_section);
  }
};

inline std::string format_rate(double x)
{
  std::ostringstream os;
  os.precision(4);
  os << x;
  return os.str();
}

/// The trials of one encoding's residuals, shared by the rate control and the quality targets
/// (quality_targets.h): fit the basis for a coefficient step, quantize what it leaves, code.
class Residual_trials
{
public:
  Residual_trials(Prediction_errors& errors, const Side_information& side, const Stream_header& header,
                  const Encoder_settings& settings)
    : errors_(errors), side_(side), header_(header), settings_(settings), V_(side.model.V), coded_(side.model.F - 1),
      n_(3 * V_ * coded_), frames_per_chunk_(default_frames_per_chunk(V_))
  {
    out_.values.resize(n_);
    if(settings.trajectory_basis)
      components_ = grouped_trajectory_components(errors.residual.data(), V_, coded_, group_frames_);
    left_.resize(components_.size());
  }

  bool has_basis() const { return !components_.empty(); }

  /// Frees `errors.residual` when the basis's trajectories hold the same values (an array of
  /// the whole sequence's size); without a basis they are the values quantized, and stay.
  /// The caller reads the residuals it needs (a Lagrangian allocation) before.
  void release_residual()
  {
    if(!components_.empty()) std::vector<double>().swap(errors_.residual);
  }
  std::size_t number_of_values() const { return n_; }

  /// Fits the basis of every group for the coefficient step `step` (none if infinite); the
  /// basis section is written only if `write_section` (the searches of the quality targets
  /// need the values, not the bytes, until the end).
  void fit_basis(double step, bool write_section = true)
  {
    if(components_.empty()) return;
    out_.basis.clear();
    out_.basis_components = 0;
    std::vector<std::vector<std::uint8_t> > groups;
    for(const Trajectory_components& c : components_) {
      const Basis_group_levels q = quantize_trajectory_basis(c, step, settings_.rounding);
      if(write_section) groups.push_back(encode_basis_group(q, side_.adjacency));
      out_.basis.push_back(dequantize_basis_group(q, V_));
      out_.basis_components += q.components;
      // What the basis leaves, by a matrix product: these values are only quantized, the
      // reconstruction (reconstruct_frames) adds the basis with the decoder's function.
      const std::size_t n = c.frames, k = q.components;
      // the group's own layout (V x 3n) is kept: a copy in the frames' layout would be one
      // more array of the whole sequence's size
      Eigen::MatrixXd& left_of_group = left_[std::size_t(&c - components_.data())];
      left_of_group = c.trajectories;
      if(k > 0) {
        const Basis_group& g = out_.basis.back();
        Eigen::MatrixXd C(static_cast<Eigen::Index>(V_), static_cast<Eigen::Index>(k));
        Eigen::MatrixXd B(static_cast<Eigen::Index>(3 * n), static_cast<Eigen::Index>(k));
        for(std::size_t v = 0; v < V_; ++v)
          for(std::size_t j = 0; j < k; ++j) C(Eigen::Index(v), Eigen::Index(j)) = g.coefficient(v, j);
        for(std::size_t t = 0; t < n; ++t)
          for(std::size_t a = 0; a < 3; ++a)
            for(std::size_t j = 0; j < k; ++j) B(Eigen::Index(a * n + t), Eigen::Index(j)) = g.basis_entry(t, a, j);
        left_of_group.noalias() -= C * B.transpose();
      }
    }
    out_.basis_group_frames = group_frames_;
    if(write_section) out_.basis_section = write_basis_section(group_frames_, groups);
  }

  /// Quantizes the errors left (those the basis leaves, or all of them) with `steps` and the
  /// settings' rounding; returns the squared error. The values run frame by frame, vertex by
  /// vertex, whatever the layout the errors are kept in.
  double quantize(const double steps[3])
  {
    for(int a = 0; a < 3; ++a) out_.steps[a] = steps[a];
    const double inv[3] = {1 / steps[0], 1 / steps[1], 1 / steps[2]};
    const double rounding = settings_.rounding;
    double d = 0;
    if(components_.empty()) {
      const double* r = errors_.residual.data();
      for(std::size_t j = 0; j < n_; j += 3)
        for(int a = 0; a < 3; ++a) d += quantize_value(r[j + a], inv[a], steps[a], rounding, out_.values[j + a]);
      return d;
    }
    for(std::size_t g = 0; g < components_.size(); ++g) { // groups: consecutive frames, in order
      const std::size_t first = components_[g].first, n = components_[g].frames;
      const double* m = left_[g].data(); // column-major V x 3n: entry (v, a n + t) at (a n + t) V + v
      for(std::size_t t = 0; t < n; ++t) {
        const double* column[3] = {m + t * V_, m + (n + t) * V_, m + (2 * n + t) * V_};
        std::int32_t* level = out_.values.data() + 3 * V_ * (first + t);
        for(std::size_t v = 0; v < V_; ++v)
          for(int a = 0; a < 3; ++a) d += quantize_value(column[a][v], inv[a], steps[a], rounding, level[3 * v + a]);
      }
    }
    return d;
  }

  /// Codes the values (set by quantize() or through values()); returns the stream's size in bits.
  double code()
  {
    const auto coded = encode_residuals(side_.adjacency, out_.values.data(), V_, coded_, frames_per_chunk_, settings_.threads);
    out_.section = write_residual_section(out_.steps, coded.first, frames_per_chunk_, coded.second);
    ++out_.iterations;
    return 8.0 * double(stream_size(header_, out_.payloads(side_)));
  }

  Quantized_residuals& result() { return out_; }

private:
  // One value quantized: its level stored, its squared error returned.
  static double quantize_value(double r, double inv, double step, double rounding, std::int32_t& level)
  {
    level = quantize_residual(r, inv, rounding);
    const double e = r - double(level) * step;
    return e * e;
  }

  Prediction_errors& errors_;
  const Side_information& side_;
  const Stream_header& header_;
  const Encoder_settings& settings_;
  std::size_t V_, coded_, n_, frames_per_chunk_;
  std::size_t group_frames_ = 0;
  std::vector<Trajectory_components> components_;
  std::vector<Eigen::MatrixXd> left_; // of each group, the errors its basis leaves (V x 3n, as its trajectories)
  Quantized_residuals out_;
};

/// Quantizes and codes `errors` so that the stream (`header` with the side sections and the
/// residual section) lands in [0.98, 1.005] x the target size, aiming at 0.99 x.
/// \throws Invalid_input_error if even zero residuals exceed the target.
/// With a basis, `errors.residual` is freed once read (Residual_trials::release_residual()).
inline Quantized_residuals encode_residuals_at_rate(Prediction_errors& errors, const Side_information& side,
                                                    const Stream_header& header, const Encoder_settings& settings)
{
  const std::size_t V = side.model.V, F = side.model.F;
  const double target_bits = settings.target_bpvf * double(V) * double(F);
  const double aim = 0.99 * target_bits, lo_ok = 0.98 * target_bits, hi_ok = 1.005 * target_bits;
  Residual_trials trials(errors, side, header, settings);
  Quantized_residuals& out = trials.result();
  double last_x = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 3> base{{1, 1, 1}};
  bool minimum_pass = true;
  // Codes the residuals with the steps base x 2^x; returns the stream's size in bits.
  auto evaluate = [&](double x) {
    const double steps[3] = {base[0] * std::exp2(x), base[1] * std::exp2(x), base[2] * std::exp2(x)};
    // the minimum rate is that of no basis either
    trials.fit_basis(minimum_pass ? std::numeric_limits<double>::infinity() : std::cbrt(steps[0] * steps[1] * steps[2]));
    trials.quantize(steps);
    last_x = x;
    const double bits = trials.code();
    settings.report("rate control", (std::min)(1.0, double(out.iterations) / 12.0));
    return bits;
  };

  // The Lagrangian allocation of stage 1, unless the caller gave the steps: read from the
  // residuals before they are freed (the basis's trajectories hold them)
  const double min_step = errors.max_abs * std::ldexp(1.0, -29); // keeps every quantized value in 32 bits
  const bool steps_given = settings.initial_steps[0] > 0 && settings.initial_steps[1] > 0 && settings.initial_steps[2] > 0;
  std::optional<Lagrangian_allocation> allocation;
  if(!steps_given && errors.max_abs > 0)
    allocation.emplace(errors.residual.data(), trials.number_of_values() / 3, min_step, settings.rounding);
  trials.release_residual();

  // Minimum rate: every residual quantized to zero.
  const double zero_step = errors.max_abs > 0 ? 4 * errors.max_abs : 1.0; // 1.0: no residual, any step codes zeros
  base = {{zero_step, zero_step, zero_step}};
  const double minimum_bits = evaluate(0.0);
  out.minimum_bpvf = minimum_bits / (double(V) * double(F));
  minimum_pass = false;
  if(minimum_bits > hi_ok)
    throw Invalid_input_error("Mesh_sequence_encoder: the target rate of " + format_rate(settings.target_bpvf)
                              + " bpvf is below the minimum achievable rate of " + format_rate(out.minimum_bpvf)
                              + " bpvf for this sequence (reference frame, key vector, transforms and weights, with zero "
                                "residuals); raise the target or lower the number of clusters or the quantization bits");
  if(errors.max_abs > 0 && minimum_bits < lo_ok) {
    const double budget = aim - minimum_bits;
    if(steps_given)
      base = {{(std::max)(min_step, settings.initial_steps[0]), (std::max)(min_step, settings.initial_steps[1]),
               (std::max)(min_step, settings.initial_steps[2])}};
    else
      base = allocation_steps(*allocation, budget, false, min_step);
    const double min_base = (std::min)({base[0], base[1], base[2]});
    const double x_min = std::log2(min_step / min_base);
    const double x_max = std::log2(zero_step / min_base);
    int evaluations = 0;
    const double x = find_scale(evaluate, aim, lo_ok, hi_ok, (std::min)(0.0, x_min), (std::max)(0.0, x_max), 40, evaluations,
                                trials.has_basis());
    if(!(x == last_x)) evaluate(x);
  }
  return std::move(out);
}

/// The decoder's reconstruction of every frame, exactly, a frame at a time into one buffer:
/// `sink(f, xyz)` gets frame f's 3V coordinates (in the input's axes), for f = 0, 1, ... in
/// order. The caller measures what it needs without holding the sequence.
template <typename FrameSink>
void reconstruct_frames(const Mesh_sequence& seq, const Side_information& side, const Quantized_residuals& q,
                        const Principal_axes* axes, FrameSink&& sink)
{
  const std::size_t V = seq.number_of_vertices(), F = seq.number_of_frames();
  std::vector<double> frame(side.frame0.begin(), side.frame0.end());
  if(axes != nullptr) axes->to_input_axes(frame.data(), V); // the decoder's last step
  sink(std::size_t(0), static_cast<const double*>(frame.data()));
  std::vector<double> prediction(3 * V);
  for(std::size_t i = 1; i < F; ++i) {
    const double* p = prediction.data();
    predict_frame(side.model, side.frame0.data(), i, prediction.data());
    if(!q.basis.empty()) // the decoder's order: the motion prediction, then the basis
      add_basis_contribution(q.basis[(i - 1) / q.basis_group_frames], (i - 1) % q.basis_group_frames, V,
                             prediction.data());
    reconstruct_frame(p, q.values.data() + 3 * V * (i - 1), q.steps, V, frame.data());
    if(axes != nullptr) axes->to_input_axes(frame.data(), V);
    sink(i, static_cast<const double*>(frame.data()));
  }
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_LOSSY_ENCODING_H
