// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The encoder's pipeline on plain data (a checked Mesh_sequence and a key vector), without
// any mesh type: side information (side_information.h), then the residuals, lossy
// (lossy_encoding.h) or lossless (lossless_encoding.h), then the container.
// Mesh_sequence_encoder wraps it for CGAL meshes and computes the error figures.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_SEQUENCE_ENCODER_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_SEQUENCE_ENCODER_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/encoder_settings.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/stage_clock.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/input_checks.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/lossless_encoding.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/lossy_encoding.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/precision_by_rate.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/principal_axes_fitting.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/quality_targets.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/side_information.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/frame_timing.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/stream_header.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/principal_axes.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/quality_target.h>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// Whether a stream written with `settings` has a residual basis section.
inline bool uses_trajectory_basis(const Encoder_settings& settings) { return settings.trajectory_basis && !settings.lossless; }

/// Whether a stream written with `settings` is coded in principal axes (a principal_axes
/// section): with the trajectory basis only, so that the paper's scheme stays as it was.
inline bool uses_principal_axes(const Encoder_settings& settings)
{
  return settings.principal_axes && uses_trajectory_basis(settings);
}

/// The header of a stream of `seq` with `K` clusters; the section entries are filled when
/// the stream is written.
inline Stream_header make_stream_header(const Mesh_sequence& seq, std::size_t K, const Encoder_settings& settings)
{
  Stream_header header;
  header.number_of_vertices = seq.number_of_vertices();
  header.number_of_frames = seq.number_of_frames();
  header.number_of_triangles = seq.number_of_triangles();
  header.number_of_clusters = K;
  header.reference_bits = static_cast<std::uint8_t>(settings.reference_bits);
  header.side_information_bits = static_cast<std::uint8_t>(settings.side_information_bits);
  header.residual_coder = settings.lossless ? lossless_float_residual_coder : context_rans_residual_coder;
  header.flags = settings.lossless ? std::uint8_t(lossless_stream_flag) : std::uint8_t(0);
  if(settings.omit_connectivity) header.flags |= std::uint8_t(no_connectivity_stream_flag);
  header.target_bpvf = settings.target_bpvf;
  std::vector<std::uint8_t> ids = {reference_mesh_section, key_vector_section, transforms_section, weights_section,
                                   residuals_section};
  if(uses_trajectory_basis(settings)) ids.push_back(residual_basis_section);
  if(uses_principal_axes(settings)) ids.push_back(principal_axes_section);
  const bool quality = settings.target != Encoding_target_kind::rate;
  if(quality) ids.push_back(quality_target_section);
  const bool timing = !settings.timing.is_default();
  if(timing) ids.push_back(frame_timing_section);
  header.format_version =
    timing ? 6 : quality ? 5 : uses_principal_axes(settings) ? 4 : uses_trajectory_basis(settings) ? 3 : 2;
  if(quality) header.target_bpvf = 0; // no rate was asked for
  for(std::uint8_t id : ids) {
    Section_entry e;
    e.id = id;
    header.sections.push_back(e);
  }
  return header;
}

/// A stream and the errors of what the decoder will make of it (lossy streams; a lossless
/// stream decodes to the input itself).
struct Encoded_sequence
{
  std::vector<std::uint8_t> bytes;
  std::size_t reference_bytes = 0; // of the reference mesh section
  // when lossy, the errors of the decoder's reconstruction against the input (Decoded_errors:
  // measured a frame at a time, the reconstructed sequence is never held)
  bool lossy = false;
  double squared_error = 0, kg_error = 0, rmse = 0, max_vertex_error = 0;
  bool bound_unreachable = false;  // max_vertex_error only: no lossy stream keeps the bound (no bytes)
  bool outside_float32 = false;    // the lossy reconstruction of a float32-range input leaves that range (no bytes)

  /// no lossy stream was written: the caller falls back to the lossless coder
  bool needs_lossless() const { return bound_unreachable || outside_float32; }
};

/// Encodes `seq` with the key vector `cluster` (values in [0, K)) at the precisions of
/// `settings`; see encode_sequence().
inline Encoded_sequence encode_sequence_at_precision(const Mesh_sequence& seq, const std::vector<std::uint32_t>& cluster,
                                        std::size_t K, const Encoder_settings& given_settings,
                                        Mesh_sequence_encoding_statistics& stats, Stage_clock& clock,
                                        const Principal_axes* axes, const Mesh_sequence& input)
{
  CGAL_precondition((axes != nullptr) == uses_principal_axes(given_settings));
  stats.number_of_vertices = seq.number_of_vertices();
  stats.number_of_frames = seq.number_of_frames();
  stats.number_of_clusters = K;
  stats.target_bpvf = given_settings.target == Encoding_target_kind::rate ? given_settings.target_bpvf : 0;
  Encoder_settings settings = given_settings;
  const Encoding_target_kind target = settings.target;
  const bool bounded = target == Encoding_target_kind::max_vertex_error && !settings.lossless;
  // the bound the coded errors must keep, the decoder's rounding set aside
  double bound = settings.max_vertex_error;
  if(bounded) {
    double magnitude = 0;
    for(double c : input.coordinates()) magnitude = (std::max)(magnitude, std::abs(c));
    bound -= rounding_allowance(magnitude);
  }

  // the KG error's denominator, of the input (the coding axes are a rotation of it): for the KG
  // target and for the reported KG error of every lossy stream
  const double spread = settings.lossless ? 0 : squared_spread(input);
  if(target == Encoding_target_kind::kg_error && !(spread > 0))
    throw Invalid_input_error("Mesh_sequence_encoder: a KG error target needs a sequence whose frames are not "
                              "single points (the KG error is undefined)");

  Encoded_sequence out;
  auto within_float32_range = [](const std::vector<double>& c) {
    for(double x : c)
      if(!std::isfinite(static_cast<float>(x))) return false;
    return true;
  };
  for(int attempt = 0;; ++attempt) {
    if(bounded) {
      settings.reference_bits = bound > 0 ? reference_bits_for_bound(seq.frame(0), seq.number_of_vertices(), bound) : 0;
      if(settings.reference_bits == 0 || attempt == 3) {
        out.bound_unreachable = true;
        return out;
      }
    }
    Side_information side(seq.number_of_vertices(), seq.triangles());
    encode_side_information(seq, cluster, K, settings, clock, side);
    if(axes != nullptr) side.principal_axes = write_principal_axes_section(*axes);
    if(!settings.timing.is_default()) side.frame_timing = write_frame_timing_section(settings.timing);
    Encoding_target achieved{target, target == Encoding_target_kind::kg_error ? settings.target_kg_error
                                     : target == Encoding_target_kind::max_vertex_error ? settings.max_vertex_error
                                                                                        : settings.target_bpvf, 0};
    // the section's size is that of its final content: the rate control measures it
    if(target != Encoding_target_kind::rate) side.quality_target = write_quality_target_section(achieved);
    Stream_header header = make_stream_header(seq, K, settings);
    Section_payload residuals, basis;
    if(settings.lossless) {
      residuals = encode_lossless_residuals(seq, side, K, settings, clock);
      stats.rate_control_iterations = 0;
    } else {
      settings.report("prediction", 0);
      Prediction_errors errors = prediction_errors(seq, side); // its residuals freed once fitted
      clock.lap("prediction");
      Quantized_residuals q;
      if(target == Encoding_target_kind::rate) {
        settings.report("rate control", 0);
        q = encode_residuals_at_rate(errors, side, header, settings);
        clock.lap("rate_control");
      } else if(target == Encoding_target_kind::kg_error) {
        settings.report("quality control", 0);
        const double kg = settings.target_kg_error / 100;
        const double frame0_error = squared_distance(side.frame0.data(), seq.frame(0), 3 * seq.number_of_vertices());
        q = encode_residuals_for_distortion(errors, side, header, settings, kg * kg * spread, frame0_error,
                                            0.01 * attempt);
        clock.lap("quality_control");
      } else {
        if(!encode_residuals_within_bound(seq, errors, side, header, settings, bound, q)) {
          out.bound_unreachable = true;
          return out;
        }
        clock.lap("error_bound");
      }
      stats.rate_control_iterations = q.iterations;
      stats.minimum_bpvf = q.minimum_bpvf;
      for(int a = 0; a < 3; ++a) stats.residual_steps[a] = q.steps[a];
      Decoded_errors measured(input, spread);
      reconstruct_frames(seq, side, q, axes,
                         [&measured](std::size_t f, const double* xyz) { measured.add_frame(f, xyz); });
      // near +-FLT_MAX the coding errors can carry decoded positions past the largest float:
      // a float32 consumer (a PC2 writer) could not hold them, so no such lossy stream is written
      if(!measured.within_float32() && within_float32_range(input.coordinates())) {
        out.outside_float32 = true;
        return out;
      }
      stats.trajectory_basis_components = q.basis_components;
      residuals = std::move(q.section);
      basis = std::move(q.basis_section);
      // the closed loop of the quality targets: what the decoder will compute, against the input
      out.lossy = true;
      out.squared_error = measured.squared_error();
      out.kg_error = measured.kg_error();
      out.rmse = measured.rmse();
      out.max_vertex_error = measured.max_vertex_error();
      if(target == Encoding_target_kind::kg_error) {
        achieved.achieved = 100 * std::sqrt(out.squared_error / spread);
        if(achieved.achieved > settings.target_kg_error) {
          if(attempt < 20) continue; // finer steps (2^-0.01 a attempt) until below
          throw Invalid_input_error("Mesh_sequence_encoder: the target KG error of " + format_rate(settings.target_kg_error)
                                    + " % could not be met (achieved " + format_rate(achieved.achieved) + " %)");
        }
      } else if(target == Encoding_target_kind::max_vertex_error) {
        achieved.achieved = out.max_vertex_error;
        if(achieved.achieved > settings.max_vertex_error) {
          bound *= 0.5;
          continue;
        }
      }
    }
    if(target != Encoding_target_kind::rate) side.quality_target = write_quality_target_section(achieved);
    stats.target = achieved;

    settings.report("writing", 0);
    out.bytes = write_stream(header, stream_payloads(side, residuals, uses_trajectory_basis(settings) ? &basis : nullptr));
    out.reference_bytes = side.reference.bytes.size();
    stats.bytes = out.bytes.size();
    stats.section_bytes.clear();
    stats.section_bytes.emplace_back("header", std::size_t(header.header_bytes));
    for(const Section_entry& s : header.sections) stats.section_bytes.emplace_back(section_name(s.id), std::size_t(s.length));
    return out;
  }
}

/// Whether the encoding `a`, of squared error `a_error` against the input, is better than `b`:
/// at a rate target the smaller error, at a quality target the smaller stream; one that needs
/// the lossless coder (no stream) never is. The encoder's choices (frame 0's precision, the
/// number of clusters) all use it.
inline bool better_encoding(const Encoded_sequence& a, double a_error, const Encoded_sequence& b, double b_error,
                            bool rate_target)
{
  if(a.needs_lossless()) return false;
  if(b.needs_lossless()) return true;
  return rate_target ? a_error < b_error : a.bytes.size() < b.bytes.size();
}

/// Whether frame 0's precision is chosen by rate (precision_by_rate.h): when the caller did not
/// give it, for a rate or KG target with the trajectory basis (the paper's scheme keeps its fixed
/// precision; a maximum error sets frame 0's bits by the bound).
inline bool chooses_reference_bits(const Encoder_settings& settings)
{
  return settings.reference_bits_by_rate && uses_trajectory_basis(settings)
         && settings.target != Encoding_target_kind::max_vertex_error;
}

/// Encodes `seq` with the key vector `cluster` (values in [0, K)); fills the sizes, steps and
/// iterations of `stats` (the caller computes rates and errors from the result). When
/// `uses_principal_axes(settings)`, `seq` is the input in the coding axes `axes` (see
/// in_coding_axes()); `input` is the input itself (in its axes), against which the errors of
/// the reconstruction are measured and the quality targets checked.
/// When chooses_reference_bits(settings), a first pass at `settings.reference_bits` (or, below
/// its minimum rate, at the fewest bits) gives the residual step, a second pass codes at the
/// precision reference_bits_for_residual_step() derives from it, and the better stream is kept:
/// at a rate target the one with the smaller squared error, at a KG target the smaller one.
inline Encoded_sequence encode_sequence(const Mesh_sequence& seq, const std::vector<std::uint32_t>& cluster,
                                        std::size_t K, const Encoder_settings& settings,
                                        Mesh_sequence_encoding_statistics& stats, Stage_clock& clock,
                                        const Principal_axes* axes, const Mesh_sequence& input)
{
  if(!chooses_reference_bits(settings))
    return encode_sequence_at_precision(seq, cluster, K, settings, stats, clock, axes, input);
  const bool rate = settings.target == Encoding_target_kind::rate;
  Encoder_settings first_settings = settings;
  Mesh_sequence_encoding_statistics first_stats = stats;
  Encoded_sequence first;
  try {
    first = encode_sequence_at_precision(seq, cluster, K, first_settings, first_stats, clock, axes, input);
  } catch(const Invalid_input_error&) {
    // below the minimum rate at this precision: the fewest bits set the lowest minimum (any
    // other refusal comes again)
    if(!rate || first_settings.reference_bits == Quantization_grid::fewest_bits) throw;
    first_settings.reference_bits = Quantization_grid::fewest_bits;
    first_stats = stats;
    first = encode_sequence_at_precision(seq, cluster, K, first_settings, first_stats, clock, axes, input);
  }
  if(first.needs_lossless()) {
    stats = std::move(first_stats);
    return first;
  }
  const double step = std::cbrt(first_stats.residual_steps[0] * first_stats.residual_steps[1] * first_stats.residual_steps[2]);
  Encoder_settings second_settings = first_settings;
  second_settings.reference_bits =
    reference_bits_for_residual_step(seq.frame(0), seq.number_of_vertices(), seq.number_of_frames(), step);
  if(second_settings.reference_bits == first_settings.reference_bits) {
    stats = std::move(first_stats);
    return first;
  }
  for(int a = 0; a < 3; ++a) second_settings.initial_steps[a] = first_stats.residual_steps[a];
  Mesh_sequence_encoding_statistics second_stats = stats;
  Encoded_sequence second;
  bool second_ok = true;
  try {
    second = encode_sequence_at_precision(seq, cluster, K, second_settings, second_stats, clock, axes, input);
  } catch(const Invalid_input_error&) {
    second_ok = false; // more bits than the target allows: the first pass stands
  }
  const bool second_better =
    second_ok && better_encoding(second, second.squared_error, first, first.squared_error, rate);
  const std::size_t iterations = first_stats.rate_control_iterations + (second_ok ? second_stats.rate_control_iterations : 0);
  const double minimum = second_ok ? (std::min)(first_stats.minimum_bpvf, second_stats.minimum_bpvf) : first_stats.minimum_bpvf;
  stats = std::move(second_better ? second_stats : first_stats);
  stats.rate_control_iterations = iterations;
  stats.minimum_bpvf = minimum;
  return second_better ? std::move(second) : std::move(first);
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_SEQUENCE_ENCODER_H
