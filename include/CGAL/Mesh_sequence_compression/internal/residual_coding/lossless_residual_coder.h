// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Residual coder 2 ("lossless float32"): every float32 coordinate is coded as its distance,
// in units in the last place, from the float32 rounding of a prediction that the encoder and
// the decoder compute identically; the prediction is chosen per frame and cluster among
// motion, temporal, spatial, spatio-temporal and copy modes. The modes, the contexts, the
// chunking and the figures: the manual, "Lossless mode".

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_RESIDUAL_CODING_LOSSLESS_RESIDUAL_CODER_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_RESIDUAL_CODING_LOSSLESS_RESIDUAL_CODER_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Range_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/residual_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/mesh/vertex_adjacency.h>
#include <CGAL/Mesh_sequence_compression/internal/support/parallel_for.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

inline std::int64_t float_to_ordered(float x)
{
  std::uint32_t b;
  std::memcpy(&b, &x, 4);
  if(b & 0x80000000u) b ^= 0x7FFFFFFFu;
  return std::int64_t(std::int32_t(b));
}

inline float ordered_to_float(std::int64_t o)
{
  std::uint32_t b = std::uint32_t(std::int32_t(o));
  if(b & 0x80000000u) b ^= 0x7FFFFFFFu;
  float x;
  std::memcpy(&x, &b, 4);
  return x;
}

// The ordered integers of the finite float32 values: [ord(-FLT_MAX), ord(FLT_MAX)].
constexpr std::int64_t max_ordered_float = 0x7F7FFFFF;
constexpr std::int64_t min_ordered_float = -0x7F800000;

/// The float32 prediction of a coordinate: the double prediction rounded to nearest, kept
/// finite (a model far off, or a corrupted one, may predict beyond the float range).
inline float lossless_prediction(double p)
{
  if(!(p == p)) return 0.f;
  if(p > double(FLT_MAX)) return FLT_MAX;
  if(p < -double(FLT_MAX)) return -FLT_MAX;
  return static_cast<float>(p);
}

/// true if `x` is a float32 value exactly (sign of zero included).
inline bool is_float32(double x)
{
  if(!std::isfinite(x) || std::abs(x) > double(FLT_MAX)) return false;
  const double back = double(static_cast<float>(x));
  return back == x && std::signbit(back) == std::signbit(x);
}


/// The difference coded for the float32 value `x` predicted by `p`.
inline std::int64_t lossless_difference(double x, double p)
{
  return float_to_ordered(static_cast<float>(x)) - float_to_ordered(lossless_prediction(p));
}

inline unsigned lossless_bit_length(std::uint64_t u) { return u == 0 ? 0u : 64u - unsigned(__builtin_clzll(u)); }

/// The predictions of the lossless coder.
enum Lossless_mode : unsigned {
  lossless_motion = 0,
  lossless_temporal = 1,
  lossless_temporal2 = 2,
  lossless_spatial = 3,
  lossless_spatiotemporal = 4,
  lossless_spatiotemporal2 = 5,
  lossless_copy = 6
};
constexpr unsigned lossless_modes = 7;

/// At most this many coordinates per lossless chunk (unless one frame has more): bounds the
/// decoder's memory (the decoded frames of a chunk are kept as references) and a seek.
constexpr std::uint64_t max_lossless_chunk_coordinates = std::uint64_t(1) << 23;
/// The encoder looks for frames to copy among the previous ones up to this far back.
constexpr std::size_t max_lossless_copy_reach = 256;
/// The encoder's choice of the chunk length: the shortest within this fraction of the best.
constexpr double lossless_chunk_tolerance = 0.01;

/// true if `mode` may be used by the frame `k` of its chunk (k = 0: the first).
inline bool lossless_mode_available(unsigned mode, std::size_t k)
{
  switch(mode) {
  case lossless_motion: case lossless_spatial: return true;
  case lossless_temporal2: case lossless_spatiotemporal2: return k >= 2;
  case lossless_temporal: case lossless_spatiotemporal: case lossless_copy: return k >= 1;
  default: return false;
  }
}

/// What the prediction of a frame reads (3 V values each).
struct Lossless_frame_inputs
{
  const double* motion = nullptr;    // M_f
  const double* residual = nullptr;  // r_f, valid at the vertices already coded
  const double* previous = nullptr;  // r_{f-1}, if in the chunk
  const double* previous2 = nullptr; // r_{f-2}, if in the chunk
};

/// The prediction of axis `a` of vertex `v` by `mode` (any but copy). The encoder and the
/// decoder call it on the same values, so the doubles are the same.
inline double lossless_predict(unsigned mode, const Vertex_adjacency& adj, const Lossless_frame_inputs& in, std::size_t v,
                               unsigned a)
{
  const std::size_t j = 3 * v + a;
  switch(mode) {
  case lossless_temporal: return in.motion[j] + in.previous[j];
  // 2 r is exact: fused into a multiply-add or not, 2 r - r' is the same double
  case lossless_temporal2: return in.motion[j] + (2 * in.previous[j] - in.previous2[j]);
  case lossless_spatial:
  case lossless_spatiotemporal:
  case lossless_spatiotemporal2: {
    // base: the temporal prediction of the residual; corrected by its mean error at the
    // already-decoded neighbours.
    const unsigned order = mode == lossless_spatial ? 0u : mode == lossless_spatiotemporal ? 1u : 2u;
    auto base = [&](std::size_t i) {
      return order == 0 ? 0.0 : order == 1 ? in.previous[i] : 2 * in.previous[i] - in.previous2[i];
    };
    const std::uint32_t* b = adj.earlier_begin(v);
    const std::uint32_t* e = adj.earlier_end_ptr(v);
    if(b == e) return in.motion[j] + base(j);
    double s = 0;
    for(const std::uint32_t* p = b; p != e; ++p) {
      const std::size_t n = 3 * std::size_t(*p) + a;
      s += in.residual[n] - base(n);
    }
    return in.motion[j] + (base(j) + s / double(e - b));
  }
  default: return in.motion[j];
  }
}

/// The encoder's estimate of the cost of a difference, in quarter bits.
inline std::uint32_t lossless_cost(std::int64_t d)
{
  const std::uint64_t u = d < 0 ? std::uint64_t(-d) : std::uint64_t(d);
  return u == 0 ? 2u : 4u * lossless_bit_length(u) + 10u;
}

struct Lossless_models
{
  static constexpr unsigned classes = 35, contexts = 3 * classes;
  Adaptive_bit_model zero[contexts];
  Adaptive_bit_model sign[3];
  Adaptive_integer_model magnitude[contexts];
  Small_symbol_model<lossless_modes> mode[lossless_modes + 1]; // context: the cluster's previous mode (none: last)
  Adaptive_bit_model same_reference;
  Adaptive_integer_model reference;
};

// Context of axis a of vertex v: `bl` holds the bit lengths of |d| of the frame's coordinates
// already coded, `previous_bl` those of the chunk's previous frame (null for its first frame).
inline unsigned lossless_context(const Vertex_adjacency& adj, const std::uint8_t* bl, const std::uint8_t* previous_bl,
                                 std::size_t v, unsigned a)
{
  const std::uint32_t* b = adj.earlier_begin(v);
  const std::uint32_t* e = adj.earlier_end_ptr(v);
  unsigned count = unsigned(e - b);
  unsigned sum = 0;
  for(const std::uint32_t* p = b; p != e; ++p) sum += bl[3 * std::size_t(*p) + a];
  if(previous_bl) {
    sum += previous_bl[3 * v + a];
    ++count;
  }
  if(count == 0) return a * Lossless_models::classes;
  const unsigned mean = (2 * sum + count) / (2 * count); // rounded, in [0, 33]
  return a * Lossless_models::classes + 1 + (std::min)(mean, Lossless_models::classes - 2);
}

inline void encode_lossless_value(Range_encoder& enc, Lossless_models& m, unsigned c, unsigned a, std::int64_t y)
{
  const std::uint64_t u = y < 0 ? std::uint64_t(-y) : std::uint64_t(y);
  CGAL_precondition(u <= 0xFFFFFFFFull);
  enc.encode_bit(m.zero[c], u != 0);
  if(u == 0) return;
  enc.encode_bit(m.sign[a], y < 0);
  enc.encode_unsigned(m.magnitude[c], std::uint32_t(u - 1));
}

inline std::int64_t decode_lossless_value(Range_decoder& dec, Lossless_models& m, unsigned c, unsigned a)
{
  if(!dec.decode_bit(m.zero[c])) return 0;
  const unsigned negative = dec.decode_bit(m.sign[a]);
  const std::int64_t u = std::int64_t(dec.decode_unsigned(m.magnitude[c])) + 1;
  return negative ? -u : u;
}

/// The encoder's choices: per frame and cluster a mode and, for a copy, the frame copied.
struct Lossless_plan
{
  std::size_t frames_per_chunk = 1;
  std::size_t K = 0;
  std::vector<std::uint8_t> mode;       // F K
  std::vector<std::uint32_t> reference; // F K (copy: the frame copied)
};

/// Codes the frames `f0` to `f0 + frames - 1` as one chunk. `x`, `motion` and `residual`
/// (x - motion) hold all the frames (3 V each), `x` float32 values.
inline std::vector<std::uint8_t> encode_lossless_chunk(const Vertex_adjacency& adj, const std::vector<std::uint32_t>& cluster,
                                                       const Lossless_plan& plan, const double* x, const double* motion,
                                                       const double* residual, std::size_t V, std::size_t f0,
                                                       std::size_t frames)
{
  const std::size_t K = plan.K, N = 3 * V;
  Range_encoder enc(N * frames);
  std::unique_ptr<Lossless_models> models(new Lossless_models);
  Lossless_models& m = *models;
  std::vector<std::uint8_t> bl(N), previous_bl(N);
  std::vector<std::uint8_t> last_mode(K, std::uint8_t(lossless_modes));
  std::vector<std::uint32_t> last_offset(K, 0);
  for(std::size_t k = 0; k < frames; ++k) {
    const std::size_t f = f0 + k;
    const std::uint8_t* mode = plan.mode.data() + f * K;
    const std::uint32_t* reference = plan.reference.data() + f * K;
    for(std::size_t c = 0; c < K; ++c) {
      CGAL_precondition(lossless_mode_available(mode[c], k));
      enc.encode_symbol(m.mode[last_mode[c]], mode[c]);
      last_mode[c] = mode[c];
      if(mode[c] != lossless_copy) continue;
      CGAL_precondition(reference[c] >= f0 && reference[c] < f);
      const std::uint32_t offset = std::uint32_t(f - reference[c]);
      enc.encode_bit(m.same_reference, offset == last_offset[c]);
      if(offset != last_offset[c]) enc.encode_unsigned(m.reference, offset - 1);
      last_offset[c] = offset;
    }
    Lossless_frame_inputs in;
    in.motion = motion + N * f;
    in.residual = residual + N * f;
    if(k >= 1) in.previous = residual + N * (f - 1);
    if(k >= 2) in.previous2 = residual + N * (f - 2);
    const double* xf = x + N * f;
    for(std::size_t v = 0; v < V; ++v) {
      const std::uint32_t c = cluster[v];
      const unsigned md = mode[c];
      for(unsigned a = 0; a < 3; ++a) {
        const double p = md == lossless_copy ? x[N * reference[c] + 3 * v + a] : lossless_predict(md, adj, in, v, a);
        const std::int64_t y = lossless_difference(xf[3 * v + a], p);
        const unsigned ctx = lossless_context(adj, bl.data(), k ? previous_bl.data() : nullptr, v, a);
        bl[3 * v + a] = static_cast<std::uint8_t>(lossless_bit_length(y < 0 ? std::uint64_t(-y) : std::uint64_t(y)));
        encode_lossless_value(enc, m, ctx, a, y);
      }
    }
    bl.swap(previous_bl);
  }
  return enc.finish();
}

/// Decodes the frames of one chunk, one after the other; keeps them, as later frames of the
/// chunk may refer to them. Never reads outside its bytes; a stream no encoder writes raises
/// Corrupted_stream_error.
class Lossless_chunk_decoder
{
public:
  /// `data` (and `adj`, `cluster`) must outlive the decoder.
  Lossless_chunk_decoder(const Vertex_adjacency& adj, const std::vector<std::uint32_t>& cluster, std::size_t K,
                         const std::uint8_t* data, std::size_t size, std::size_t V, std::size_t first_frame,
                         std::size_t frames)
    : adj_(adj), cluster_(cluster), K_(K), V_(V), first_(first_frame), frames_(frames), dec_(data, size),
      m_(new Lossless_models)
  {
    const std::uint64_t N = 3 * std::uint64_t(V);
    if(frames == 0 || (frames > 1 && N * frames > max_lossless_chunk_coordinates))
      throw Corrupted_stream_error("compressed mesh sequence: section residuals: a lossless chunk of "
                                   + std::to_string(frames) + " frames of " + std::to_string(V)
                                   + " vertices exceeds the chunk size limit");
    x_.resize(std::size_t(N) * frames);
    r_.resize(std::size_t(N));
    r1_.resize(std::size_t(N));
    r2_.resize(std::size_t(N));
    bl_.resize(std::size_t(N));
    previous_bl_.resize(std::size_t(N));
    mode_.resize(K);
    reference_.resize(K);
    last_mode_.assign(K, std::uint8_t(lossless_modes));
    last_offset_.assign(K, 0);
  }

  std::size_t first_frame() const { return first_; }
  std::size_t frames() const { return frames_; }
  /// number of frames decoded so far
  std::size_t decoded() const { return decoded_; }
  /// frame `first_frame() + k`, k < decoded()
  const float* frame(std::size_t k) const { return x_.data() + 3 * V_ * k; }

  /// decodes the next frame, given its motion prediction `motion` (3 V values).
  void decode_next(const double* motion)
  {
    CGAL_precondition(decoded_ < frames_);
    const std::size_t k = decoded_, N = 3 * V_;
    Lossless_models& m = *m_;
    for(std::size_t c = 0; c < K_; ++c) {
      const unsigned md = dec_.decode_symbol(m.mode[last_mode_[c]]);
      if(!lossless_mode_available(md, k)) fail("a prediction refers to a frame before its chunk");
      mode_[c] = std::uint8_t(md);
      last_mode_[c] = std::uint8_t(md);
      if(md != lossless_copy) continue;
      std::uint32_t offset = last_offset_[c];
      if(!dec_.decode_bit(m.same_reference)) {
        const std::uint32_t o = dec_.decode_unsigned(m.reference);
        offset = o >= 0xFFFFFFFFu ? 0u : o + 1;
      }
      if(offset == 0 || offset > k) fail("a copy refers to a frame outside its chunk");
      last_offset_[c] = offset;
      reference_[c] = std::uint32_t(k - offset);
    }
    Lossless_frame_inputs in;
    in.motion = motion;
    in.residual = r_.data();
    if(k >= 1) in.previous = r1_.data();
    if(k >= 2) in.previous2 = r2_.data();
    float* xf = x_.data() + N * k;
    for(std::size_t v = 0; v < V_; ++v) {
      const std::uint32_t c = cluster_[v];
      const unsigned md = mode_[c];
      for(unsigned a = 0; a < 3; ++a) {
        const std::size_t j = 3 * v + a;
        const double p = md == lossless_copy ? double(x_[N * reference_[c] + j]) : lossless_predict(md, adj_, in, v, a);
        const unsigned ctx = lossless_context(adj_, bl_.data(), k ? previous_bl_.data() : nullptr, v, a);
        const std::int64_t y = decode_lossless_value(dec_, m, ctx, a);
        bl_[j] = static_cast<std::uint8_t>(lossless_bit_length(y < 0 ? std::uint64_t(-y) : std::uint64_t(y)));
        const std::int64_t o = float_to_ordered(lossless_prediction(p)) + y;
        if(o < min_ordered_float || o > max_ordered_float) {
          dec_.check("compressed mesh sequence: section residuals");
          fail("a lossless difference leads out of the finite float32 values");
        }
        xf[j] = ordered_to_float(o);
        r_[j] = double(xf[j]) - motion[j];
      }
    }
    dec_.check("compressed mesh sequence: section residuals");
    bl_.swap(previous_bl_);
    r2_.swap(r1_);
    r1_.swap(r_);
    ++decoded_;
  }

private:
  [[noreturn]] void fail(const std::string& what) const
  {
    throw Corrupted_stream_error("compressed mesh sequence: section residuals: " + what);
  }

  const Vertex_adjacency& adj_;
  const std::vector<std::uint32_t>& cluster_;
  std::size_t K_, V_, first_, frames_, decoded_ = 0;
  Range_decoder dec_;
  std::unique_ptr<Lossless_models> m_;
  std::vector<float> x_;
  std::vector<double> r_, r1_, r2_;
  std::vector<std::uint8_t> bl_, previous_bl_, mode_, last_mode_;
  std::vector<std::uint32_t> reference_, last_offset_;
};

/// The encoder's choices for the frames `x` (F frames of 3 V float32 values), their motion
/// predictions and residuals: the chunk length (the shortest candidate within
/// lossless_chunk_tolerance of the best estimated size), then per frame and cluster the mode of
/// least estimated cost. `min_frames_per_chunk`: the shortest chunk considered.
inline Lossless_plan plan_lossless_coding(const Vertex_adjacency& adj, const std::vector<std::uint32_t>& cluster,
                                          std::size_t K, const double* x, const double* motion, const double* residual,
                                          std::size_t V, std::size_t F, std::size_t min_frames_per_chunk, unsigned threads)
{
  const std::size_t N = 3 * V;
  const std::uint64_t big = std::uint64_t(1) << 62;
  const std::size_t cap_frames = std::size_t((std::max)(std::uint64_t(1), max_lossless_chunk_coordinates / N));
  const std::size_t G_max = (std::max)(min_frames_per_chunk, (std::min)(F, cap_frames));
  std::vector<std::size_t> candidates;
  for(std::size_t g = min_frames_per_chunk; g < G_max; g *= 2) candidates.push_back(g);
  candidates.push_back(G_max);

  // Estimated costs of modes 0-4 per frame and cluster (as if every earlier frame were in the chunk).
  const unsigned M5 = lossless_copy;
  std::vector<std::uint64_t> cost(F * M5 * K, 0);
  parallel_for(F, threads, [&](std::size_t f) {
    Lossless_frame_inputs in;
    in.motion = motion + N * f;
    in.residual = residual + N * f;
    if(f >= 1) in.previous = residual + N * (f - 1);
    if(f >= 2) in.previous2 = residual + N * (f - 2);
    std::uint64_t* cf = cost.data() + f * M5 * K;
    for(unsigned md = 0; md < M5; ++md) {
      std::uint64_t* c = cf + md * K;
      if(!lossless_mode_available(md, f)) {
        std::fill(c, c + K, big);
        continue;
      }
      for(std::size_t v = 0; v < V; ++v)
        for(unsigned a = 0; a < 3; ++a)
          c[cluster[v]] += lossless_cost(lossless_difference(x[N * f + 3 * v + a], lossless_predict(md, adj, in, v, a)));
    }
  });
  // Copies: a cheap frame-level estimate on a subset of the vertices for every earlier frame
  // within reach, the exact per-cluster cost only for the best references.
  const std::size_t stride = 7;
  const std::size_t reach = (std::min)(G_max - 1, max_lossless_copy_reach);
  std::vector<std::vector<std::uint64_t> > sampled(F); // sampled[f][i]: frame f copied from f - 1 - i
  parallel_for(F, threads, [&](std::size_t f) {
    sampled[f].assign((std::min)(f, reach), 0);
    for(std::size_t i = 0; i < sampled[f].size(); ++i) {
      const std::size_t g = f - 1 - i;
      std::uint64_t s = 0;
      for(std::size_t v = 0; v < V; v += stride)
        for(unsigned a = 0; a < 3; ++a) s += lossless_cost(lossless_difference(x[N * f + 3 * v + a], x[N * g + 3 * v + a]));
      sampled[f][i] = s;
    }
  });
  typedef std::vector<std::pair<std::size_t, std::vector<std::uint64_t> > > Copy_costs; // of one frame, by reference
  // Best choice of frame f in a chunk starting at f0 among the modes and copies of the
  // `references` best sampled references; fills `mode` and `reference` if given.
  auto choose = [&](std::size_t f, std::size_t f0, std::size_t references, Copy_costs& cache, std::uint8_t* mode,
                    std::uint32_t* reference) {
    const std::size_t k = f - f0;
    std::vector<std::uint64_t> best(K, big);
    for(unsigned md = 0; md < M5; ++md) {
      if(!lossless_mode_available(md, k)) continue;
      const std::uint64_t* c = cost.data() + (f * M5 + md) * K;
      for(std::size_t cl = 0; cl < K; ++cl)
        if(c[cl] < best[cl]) {
          best[cl] = c[cl];
          if(mode) mode[cl] = std::uint8_t(md);
        }
    }
    std::vector<std::pair<std::uint64_t, std::size_t> > r;
    for(std::size_t i = 0; i < sampled[f].size() && f - 1 - i >= f0; ++i) r.emplace_back(sampled[f][i], f - 1 - i);
    std::sort(r.begin(), r.end());
    if(r.size() > references) r.resize(references);
    for(const auto& e : r) {
      const std::size_t g = e.second;
      auto it = std::find_if(cache.begin(), cache.end(), [&](const auto& c) { return c.first == g; });
      if(it == cache.end()) {
        std::vector<std::uint64_t> c(K, 0);
        for(std::size_t j = 0; j < N; ++j) c[cluster[j / 3]] += lossless_cost(lossless_difference(x[N * f + j], x[N * g + j]));
        cache.emplace_back(g, std::move(c));
        it = cache.end() - 1;
      }
      const std::vector<std::uint64_t>& c = it->second;
      for(std::size_t cl = 0; cl < K; ++cl)
        if(c[cl] < best[cl]) {
          best[cl] = c[cl];
          if(mode) {
            mode[cl] = std::uint8_t(lossless_copy);
            reference[cl] = std::uint32_t(g);
          }
        }
    }
    std::uint64_t total = 0;
    for(std::uint64_t b : best) total += b;
    return total;
  };
  std::size_t G = candidates.front();
  if(candidates.size() > 1) {
    const std::size_t C = candidates.size();
    std::vector<std::uint64_t> per_frame(F * C);
    parallel_for(F, threads, [&](std::size_t f) {
      Copy_costs cache;
      for(std::size_t i = 0; i < C; ++i) per_frame[f * C + i] = choose(f, f - f % candidates[i], 1, cache, nullptr, nullptr);
    });
    std::vector<double> estimate(C, 0);
    for(std::size_t f = 0; f < F; ++f)
      for(std::size_t i = 0; i < C; ++i) estimate[i] += double(per_frame[f * C + i]);
    const double best = *std::min_element(estimate.begin(), estimate.end());
    for(std::size_t i = 0; i < C; ++i)
      if(estimate[i] <= (1 + lossless_chunk_tolerance) * best) {
        G = candidates[i];
        break;
      }
  }
  Lossless_plan plan;
  plan.frames_per_chunk = G;
  plan.K = K;
  plan.mode.assign(F * K, std::uint8_t(lossless_motion));
  plan.reference.assign(F * K, 0);
  parallel_for(F, threads, [&](std::size_t f) {
    Copy_costs cache;
    choose(f, f - f % G, 2, cache, plan.mode.data() + f * K, plan.reference.data() + f * K);
  });
  return plan;
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_RESIDUAL_CODING_LOSSLESS_RESIDUAL_CODER_H
