// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The encoder's pipeline on plain data (a checked Mesh_sequence and a key vector), without
// any mesh type: reference frame -> key vector -> transforms -> weights -> prediction ->
// rate-controlled residuals -> container. Mesh_sequence_encoder wraps it for CGAL meshes.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_SEQUENCE_ENCODER_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_SEQUENCE_ENCODER_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/stream_header.h>
#include <CGAL/Mesh_sequence_compression/internal/motion_model/key_vector_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/lossless_residual_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/motion_model/motion_model.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/rate_control.h>
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/reference_frame_coding.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/quantization.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/residual_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/mesh/vertex_adjacency.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {

/// \ingroup PkgMeshSequenceCompressionRef
/// What `Mesh_sequence_encoder::encode()` reports: sizes, rates, the encoder's own measure of
/// the distortion (exact: it reconstructs what the decoder will), and times.
struct Mesh_sequence_encoding_statistics
{
  /// number of vertices `V`
  std::size_t number_of_vertices = 0;
  /// number of frames `F`, frame 0 included
  std::size_t number_of_frames = 0;
  /// number of clusters `K`
  std::size_t number_of_clusters = 0;
  /// bytes of the whole stream
  std::size_t bytes = 0;
  /// bytes per part of the stream, in stream order: `header`, `reference_mesh`, `key_vector`,
  /// `transforms`, `weights`, `residuals`
  std::vector<std::pair<std::string, std::size_t> > section_bytes;
  /// the rate asked for, in bits per vertex per frame
  double target_bpvf = 0;
  /// every bit of the stream over `V F`
  double bpvf = 0;
  /// the bits of everything but the reference mesh section over `V (F - 1)`
  double bpvf_without_frame0 = 0;
  /// the reference mesh section (connectivity and frame 0) in bits per vertex
  double reference_bits_per_vertex = 0;
  /// the lowest rate this sequence can be coded at with these settings (all residuals zero)
  double minimum_bpvf = 0;
  /// KG error of the decoded sequence against the input, in percent
  double kg_error = 0;
  /// RMSE over all vertices and frames of the decoded sequence
  double rmse = 0;
  /// the quantizer steps of the x, y and z residual subbands
  double residual_steps[3] = {0, 0, 0};
  /// number of complete residual codings the rate control ran
  std::size_t rate_control_iterations = 0;
  /// seconds per stage, in order
  std::vector<std::pair<std::string, double> > seconds;
  /// seconds in all
  double total_seconds = 0;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

struct Encoder_settings
{
  unsigned reference_bits = 12;
  unsigned side_information_bits = 12;
  double target_bpvf = 6;
  unsigned threads = 2;
  double rounding = 0.4; // residual quantizer rounding offset: a small dead zone (see quantize_residual)
  bool lossless = false;  // residual coder 2, every frame exact; no rate control
  std::function<void(const char*, double)> progress;
};

class Stage_clock
{
public:
  explicit Stage_clock(Mesh_sequence_encoding_statistics& s) : stats_(s), start_(now()), last_(start_) {}
  void lap(const char* name)
  {
    const auto t = now();
    stats_.seconds.emplace_back(name, std::chrono::duration<double>(t - last_).count());
    last_ = t;
  }
  void stop() { stats_.total_seconds = std::chrono::duration<double>(now() - start_).count(); }

private:
  static std::chrono::steady_clock::time_point now() { return std::chrono::steady_clock::now(); }
  Mesh_sequence_encoding_statistics& stats_;
  std::chrono::steady_clock::time_point start_, last_;
};

inline std::string format_rate(double x)
{
  std::ostringstream os;
  os.precision(4);
  os << x;
  return os.str();
}

/// Checks what any encoder input must satisfy (`what` names the caller in messages).
inline void check_sequence_for_encoding(const Mesh_sequence& seq, const char* what)
{
  const std::string w(what);
  if(seq.number_of_vertices() == 0) throw Invalid_input_error(w + ": the mesh has no vertex");
  if(seq.number_of_triangles() == 0) throw Invalid_input_error(w + ": the mesh has no triangle");
  if(seq.number_of_frames() == 0) throw Invalid_input_error(w + ": the sequence has no frame");
  if(seq.number_of_frames() == 1)
    throw Invalid_input_error(w + ": the sequence has a single frame; an animation needs at least two "
                                  "(code a static mesh with a static mesh coder)");
  if(seq.number_of_vertices() > max_stream_vertices || seq.number_of_frames() > max_stream_frames
     || std::uint64_t(seq.number_of_vertices()) * seq.number_of_frames() > max_stream_vertex_frames)
    throw Invalid_input_error(w + ": the sequence is too large for the format (" + std::to_string(seq.number_of_vertices())
                              + " vertices x " + std::to_string(seq.number_of_frames()) + " frames)");
  const std::vector<double>& c = seq.coordinates();
  for(std::size_t i = 0; i < c.size(); ++i)
    if(!std::isfinite(c[i]))
      throw Invalid_input_error(w + ": frame " + std::to_string(i / (3 * seq.number_of_vertices())) + ", vertex "
                                + std::to_string((i / 3) % seq.number_of_vertices()) + " has a non-finite coordinate");
}

/// Lossless mode codes float32 coordinates bit for bit; a coordinate that is not a float32
/// value (double input) is refused rather than silently rounded.
inline void check_float32_for_lossless(const Mesh_sequence& seq, const char* what)
{
  const std::vector<double>& c = seq.coordinates();
  for(std::size_t i = 0; i < c.size(); ++i)
    if(!is_float32(c[i]))
      throw Invalid_input_error(std::string(what) + ": lossless mode codes float32 coordinates exactly, but frame "
                                + std::to_string(i / (3 * seq.number_of_vertices())) + ", vertex "
                                + std::to_string((i / 3) % seq.number_of_vertices())
                                + " has a coordinate that is not a float32 value (double input is not supported "
                                  "losslessly; round it to float32 first)");
}

/// Encodes `seq` with the key vector `cluster` (values in [0, K)) into a stream.
inline std::vector<std::uint8_t> encode_sequence(const Mesh_sequence& seq, const std::vector<std::uint32_t>& cluster,
                                                 std::size_t K, const Encoder_settings& settings,
                                                 Mesh_sequence_encoding_statistics& stats, Stage_clock& clock)
{
  const std::size_t V = seq.number_of_vertices(), F = seq.number_of_frames();
  auto progress = [&](const char* stage, double fraction) {
    if(settings.progress) settings.progress(stage, fraction);
  };
  stats.number_of_vertices = V;
  stats.number_of_frames = F;
  stats.number_of_clusters = K;
  stats.target_bpvf = settings.target_bpvf;

  // Reference frame: the decoder's frame 0 is what everything is fitted against.
  progress("reference frame", 0);
  std::vector<double> frame0;
  const Section_payload reference =
    whole_section(encode_reference_frame(V, seq.triangles(), seq.frame(0), settings.reference_bits, frame0));
  clock.lap("reference_frame");

  progress("key vector", 0);
  const Vertex_adjacency adj(V, seq.triangles());
  const Section_payload keys = whole_section(encode_key_vector(adj, cluster, K));
  clock.lap("key_vector");

  progress("transforms", 0);
  Motion_model m;
  m.V = V; m.F = F; m.K = K;
  m.bits = settings.side_information_bits;
  m.cluster = cluster;
  m.candidates = cluster_neighbors(adj, cluster, K);
  set_scale(m, frame0.data());
  set_cluster_geometry(m, frame0.data());
  fit_transforms(m, frame0.data(), seq.coordinates().data());
  const Section_payload transforms = encode_transforms(m);
  clock.lap("transforms");

  progress("weights", 0);
  const double reference_step = m.scale * std::ldexp(1.0, -int(settings.reference_bits));
  fit_weights(m, frame0.data(), seq.coordinates().data(), reference_step * reference_step);
  const Section_payload weights = whole_section(encode_weights(m, adj));
  clock.lap("weights");

  Stream_header header;
  header.number_of_vertices = V;
  header.number_of_frames = F;
  header.number_of_triangles = seq.number_of_triangles();
  header.number_of_clusters = K;
  header.reference_bits = static_cast<std::uint8_t>(settings.reference_bits);
  header.side_information_bits = static_cast<std::uint8_t>(settings.side_information_bits);
  header.residual_coder = settings.lossless ? lossless_float_residual_coder : context_rans_residual_coder;
  header.flags = settings.lossless ? std::uint8_t(lossless_stream_flag) : std::uint8_t(0);
  header.target_bpvf = settings.target_bpvf;
  for(std::uint8_t id : {reference_mesh_section, key_vector_section, transforms_section, weights_section, residuals_section}) {
    Section_entry e;
    e.id = id;
    header.sections.push_back(e);
  }
  auto finish_stream = [&](const Section_payload& section) {
    progress("writing", 0);
    const std::vector<const Section_payload*> payloads = {&reference, &keys, &transforms, &weights, &section};
    std::vector<std::uint8_t> stream = write_stream(header, payloads);
    stats.bytes = stream.size();
    stats.section_bytes.clear();
    stats.section_bytes.emplace_back("header", std::size_t(header.header_bytes));
    for(const Section_entry& s : header.sections) stats.section_bytes.emplace_back(section_name(s.id), std::size_t(s.length));
    const std::uint64_t total_bits = 8 * std::uint64_t(stream.size());
    stats.bpvf = bpvf(total_bits, V, F);
    stats.bpvf_without_frame0 = bpvf_without_frame0(total_bits, 8 * std::uint64_t(reference.bytes.size()), V, F);
    stats.reference_bits_per_vertex = 8.0 * double(reference.bytes.size()) / double(V);
    return stream;
  };

  if(settings.lossless) {
    // Every frame, frame 0 included, against the float32 rounding of a prediction chosen per
    // frame and cluster among the motion model's (frame 0: its dequantized positions) and
    // those from the exact earlier frames of its chunk; no rate control (the target is ignored).
    progress("prediction", 0);
    const std::size_t N = 3 * V;
    std::vector<double> motion(N * F), residual(N * F);
    const double* x = seq.coordinates().data();
    for(std::size_t i = 0; i < F; ++i) {
      double* p = motion.data() + N * i;
      if(i == 0) std::copy(frame0.begin(), frame0.end(), p);
      else predict_frame(m, frame0.data(), i, p);
      for(std::size_t j = 0; j < N; ++j) residual[N * i + j] = x[N * i + j] - p[j];
    }
    const Lossless_plan plan = plan_lossless_coding(adj, cluster, K, x, motion.data(), residual.data(), V, F,
                                                    default_frames_per_chunk(V), settings.threads);
    clock.lap("prediction");
    progress("residuals", 0);
    const std::size_t G = plan.frames_per_chunk;
    const double unit[3] = {1, 1, 1};
    const Section_payload section = write_residual_section(
      unit, std::vector<std::uint8_t>(), G, encode_chunks_in_parallel(F, G, settings.threads, [&](std::size_t f0, std::size_t n) {
        return encode_lossless_chunk(adj, cluster, plan, x, motion.data(), residual.data(), V, f0, n);
      }));
    stats.rate_control_iterations = 0;
    clock.lap("residuals");
    std::vector<std::uint8_t> stream = finish_stream(section);
    stats.minimum_bpvf = stats.bpvf;
    stats.kg_error = 0;
    stats.rmse = 0;
    clock.lap("writing");
    progress("done", 1);
    return stream;
  }

  // Prediction errors of frames 1..F-1, from the dequantized model (closed loop).
  progress("prediction", 0);
  const std::size_t coded = F - 1, n = 3 * V * coded;
  std::vector<double> prediction(n), residual(n);
  double max_abs = 0;
  for(std::size_t i = 1; i < F; ++i) {
    double* p = prediction.data() + 3 * V * (i - 1);
    predict_frame(m, frame0.data(), i, p);
    const double* x = seq.frame(i);
    double* r = residual.data() + 3 * V * (i - 1);
    for(std::size_t j = 0; j < 3 * V; ++j) {
      r[j] = x[j] - p[j];
      max_abs = (std::max)(max_abs, std::abs(r[j]));
    }
  }
  clock.lap("prediction");

  // Rate control on the real coded size.
  progress("rate control", 0);
  const std::size_t fixed_bytes = reference.bytes.size() + keys.bytes.size() + transforms.bytes.size() + weights.bytes.size();
  // Bytes of the stream for a given residual section; the header's size depends on the
  // section lengths (varints), so it is counted as write_stream() writes it.
  auto total_bytes = [&](const Section_payload& residual_section) {
    std::vector<std::uint8_t> body;
    Byte_writer b(body);
    b.write_varint(V); b.write_varint(F); b.write_varint(header.number_of_triangles); b.write_varint(K);
    b.write_u32(0); b.write_f64(0); b.write_varint(header.sections.size());
    for(const Section_payload* p : {&reference, &keys, &transforms, &weights, &residual_section}) {
      b.write_u8(0); b.write_varint(p->bytes.size()); b.write_varint(p->checked_prefix); b.write_u32(0);
    }
    return 14 + body.size() + fixed_bytes + residual_section.bytes.size();
  };

  const double target_bits = settings.target_bpvf * double(V) * double(F);
  const double aim = 0.99 * target_bits, lo_ok = 0.98 * target_bits, hi_ok = 1.005 * target_bits;
  const std::size_t frames_per_chunk = default_frames_per_chunk(V);
  std::vector<std::int32_t> q(n);
  Section_payload section;
  double last_x = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 3> base{{1, 1, 1}};
  double steps[3] = {1, 1, 1};
  std::size_t iterations = 0;
  auto evaluate = [&](double x) {
    for(int a = 0; a < 3; ++a) steps[a] = base[a] * std::exp2(x);
    const double inv[3] = {1 / steps[0], 1 / steps[1], 1 / steps[2]};
    for(std::size_t j = 0; j < n; j += 3)
      for(int a = 0; a < 3; ++a) q[j + a] = quantize_residual(residual[j + a], inv[a], settings.rounding);
    const auto coded_residuals = encode_residuals(adj, q.data(), V, coded, frames_per_chunk, settings.threads);
    section = write_residual_section(steps, coded_residuals.first, frames_per_chunk, coded_residuals.second);
    last_x = x;
    ++iterations;
    progress("rate control", (std::min)(1.0, double(iterations) / 12.0));
    return 8.0 * double(total_bytes(section));
  };

  // Minimum rate: every residual quantized to zero.
  const double zero_step = max_abs > 0 ? 4 * max_abs : 1.0;
  base = {{zero_step, zero_step, zero_step}};
  const double minimum_bits = evaluate(0.0);
  stats.minimum_bpvf = minimum_bits / (double(V) * double(F));
  if(minimum_bits > hi_ok)
    throw Invalid_input_error("Mesh_sequence_encoder: the target rate of " + format_rate(settings.target_bpvf)
                              + " bpvf is below the minimum achievable rate of " + format_rate(stats.minimum_bpvf)
                              + " bpvf for this sequence (reference frame, key vector, transforms and weights, with zero "
                                "residuals); raise the target or lower the number of clusters or the quantization bits");
  if(max_abs > 0 && minimum_bits < lo_ok) {
    const double budget = aim - minimum_bits;
    const double min_step = max_abs * std::ldexp(1.0, -29); // keeps every quantized value in 32 bits
    base = lagrangian_steps(residual.data(), n / 3, budget, min_step, settings.rounding);
    const double min_base = (std::min)({base[0], base[1], base[2]});
    const double max_base = (std::max)({base[0], base[1], base[2]});
    const double x_min = std::log2(min_step / min_base);
    const double x_max = std::log2(zero_step / min_base);
    (void)max_base;
    int evaluations = 0;
    const double x = find_scale(evaluate, aim, lo_ok, hi_ok, (std::min)(0.0, x_min), (std::max)(0.0, x_max), 40, evaluations);
    if(!(x == last_x)) evaluate(x);
  }
  stats.rate_control_iterations = iterations;
  for(int a = 0; a < 3; ++a) stats.residual_steps[a] = steps[a];
  clock.lap("rate_control");

  // The stream.
  std::vector<std::uint8_t> stream = finish_stream(section);

  // The encoder's own measure of the distortion: the decoder's reconstruction, exactly.
  Mesh_sequence decoded(V, seq.triangles());
  decoded.reserve_frames(F);
  decoded.append_frame(frame0.data());
  std::vector<double> frame(3 * V);
  for(std::size_t i = 1; i < F; ++i) {
    reconstruct_frame(prediction.data() + 3 * V * (i - 1), q.data() + 3 * V * (i - 1), steps, V, frame.data());
    decoded.append_frame(frame.data());
  }
  try {
    stats.kg_error = kg_error(seq, decoded);
  } catch(const Invalid_input_error&) {
    stats.kg_error = 0; // the original never moves away from its centroids
  }
  stats.rmse = rmse(seq, decoded);
  clock.lap("writing");
  progress("done", 1);
  return stream;
}

} // namespace internal
/// \endcond

} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_SEQUENCE_ENCODER_H
