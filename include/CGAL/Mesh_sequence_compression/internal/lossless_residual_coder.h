// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Residual coder 2 ("lossless float32"): the paper's lossless option. Every coordinate x
// (a float32) is coded relative to its prediction p (a double computed identically by the
// encoder and the decoder) rounded to float32, pf: the value coded is
//   d = ord(x) - ord(pf),
// ord the monotone bijection of the finite float32 bit patterns onto integers (negative
// floats have their 31 low bits flipped, so -0 -> -1, +0 -> 0, and consecutive floats map
// to consecutive integers). |d| < 2^32 for finite floats. d is coded as zero? (adaptive bit),
// sign (adaptive bit per axis), then |d| - 1 with an adaptive Exp-Golomb model: its bit length
// (the "exponent" of the error, adaptive 33-symbol model), its two leading bits adaptive, the
// rest (the "mantissa" of the error) raw. So sign, exponent and mantissa of the prediction
// error are coded separately, the error measured in units in the last place of the prediction.
// Contexts: the axis x the rounded mean bit length of |d| over the vertex's already-coded
// neighbours on the same axis (35 classes, "no neighbour coded" included): a badly predicted
// region has large errors everywhere.
//
// Chunks as in coder 3 (same section layout, steps stored as 1, no tables): frames 0..F-1 are all coded,
// frame 0 against the reference frame's dequantized positions.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_LOSSLESS_RESIDUAL_CODER_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_LOSSLESS_RESIDUAL_CODER_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/Range_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/vertex_adjacency.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <thread>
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

struct Lossless_models
{
  static constexpr unsigned classes = 35, contexts = 3 * classes;
  Adaptive_bit_model zero[contexts];
  Adaptive_bit_model sign[3];
  Adaptive_integer_model magnitude[contexts];
};

inline unsigned lossless_bit_length(std::uint64_t u) { return u == 0 ? 0u : 64u - unsigned(__builtin_clzll(u)); }

// Context of axis a of vertex v: `bl` holds the bit lengths of |d| of the frame's coordinates
// already coded.
inline unsigned lossless_context(const Vertex_adjacency& adj, const std::uint8_t* bl, std::size_t v, unsigned a)
{
  const std::uint32_t* b = adj.earlier_begin(v);
  const std::uint32_t* e = adj.earlier_end_ptr(v);
  const unsigned count = unsigned(e - b);
  if(count == 0) return a * Lossless_models::classes;
  unsigned sum = 0;
  for(const std::uint32_t* p = b; p != e; ++p) sum += bl[3 * std::size_t(*p) + a];
  const unsigned mean = (2 * sum + count) / (2 * count); // rounded, in [0, 33]
  return a * Lossless_models::classes + 1 + (std::min)(mean, Lossless_models::classes - 2);
}

/// Codes `frames` frames of differences d (3 V each, |d| < 2^32) as one chunk.
inline std::vector<std::uint8_t> encode_lossless_chunk(const Vertex_adjacency& adj, const std::int64_t* d, std::size_t V,
                                                       std::size_t frames)
{
  Range_encoder enc(2 * 3 * V * frames);
  Lossless_models m;
  std::vector<std::uint8_t> bl(3 * V);
  for(std::size_t f = 0; f < frames; ++f) {
    const std::int64_t* x = d + 3 * V * f;
    for(std::size_t v = 0; v < V; ++v)
      for(unsigned a = 0; a < 3; ++a) {
        const unsigned c = lossless_context(adj, bl.data(), v, a);
        const std::int64_t y = x[3 * v + a];
        const std::uint64_t u = y < 0 ? std::uint64_t(-y) : std::uint64_t(y);
        CGAL_precondition(u <= 0xFFFFFFFFull);
        bl[3 * v + a] = static_cast<std::uint8_t>(lossless_bit_length(u));
        enc.encode_bit(m.zero[c], u != 0);
        if(u == 0) continue;
        enc.encode_bit(m.sign[a], y < 0);
        enc.encode_unsigned(m.magnitude[c], std::uint32_t(u - 1));
      }
  }
  return enc.finish();
}

/// Decodes one chunk into `d`.
inline void decode_lossless_chunk(const Vertex_adjacency& adj, const std::uint8_t* data, std::size_t size, std::size_t V,
                                  std::size_t frames, std::int64_t* d)
{
  Range_decoder dec(data, size);
  Lossless_models m;
  std::vector<std::uint8_t> bl(3 * V);
  for(std::size_t f = 0; f < frames; ++f) {
    std::int64_t* x = d + 3 * V * f;
    for(std::size_t v = 0; v < V; ++v)
      for(unsigned a = 0; a < 3; ++a) {
        const unsigned c = lossless_context(adj, bl.data(), v, a);
        std::int64_t y = 0;
        if(dec.decode_bit(m.zero[c])) {
          const unsigned negative = dec.decode_bit(m.sign[a]);
          const std::uint64_t u = std::uint64_t(dec.decode_unsigned(m.magnitude[c])) + 1;
          y = negative ? -std::int64_t(u) : std::int64_t(u);
        }
        bl[3 * v + a] = static_cast<std::uint8_t>(lossless_bit_length(y < 0 ? std::uint64_t(-y) : std::uint64_t(y)));
        x[3 * v + a] = y;
      }
    if(dec.failed()) dec.check("residuals");
  }
  dec.check("residuals");
}

/// The chunks of `frames` frames of differences, in parallel on up to `threads` threads.
inline std::vector<std::vector<std::uint8_t> > encode_lossless_chunks(const Vertex_adjacency& adj, const std::int64_t* d,
                                                                      std::size_t V, std::size_t frames,
                                                                      std::size_t frames_per_chunk, unsigned threads)
{
  return encode_chunks_in_parallel(frames, frames_per_chunk, threads, [&](std::size_t f0, std::size_t n) {
    return encode_lossless_chunk(adj, d + 3 * V * f0, V, n);
  });
}

/// The difference coded for the float32 value `x` predicted by `p`.
inline std::int64_t lossless_difference(double x, double p)
{
  return float_to_ordered(static_cast<float>(x)) - float_to_ordered(lossless_prediction(p));
}

/// A frame from its prediction and differences (3 V each).
inline void reconstruct_lossless_frame(const double* prediction, const std::int64_t* d, std::size_t V, double* out)
{
  for(std::size_t j = 0; j < 3 * V; ++j) {
    const std::int64_t o = float_to_ordered(lossless_prediction(prediction[j])) + d[j];
    if(o < min_ordered_float || o > max_ordered_float)
      throw Corrupted_stream_error("compressed mesh sequence: section residuals: a lossless difference leads out of the "
                                   "finite float32 values");
    out[j] = double(ordered_to_float(o));
  }
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_LOSSLESS_RESIDUAL_CODER_H
