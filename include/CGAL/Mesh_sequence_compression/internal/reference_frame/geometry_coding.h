// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Geometry of the static mesh coder: uniform quantization over the bounding box, and the
// quantized levels coded in traversal order with multi-parallelogram prediction. All
// prediction arithmetic is on integers, so encoder and decoder agree exactly; the
// dequantization formula here is the only one of the package.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_GEOMETRY_CODING_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_GEOMETRY_CODING_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Range_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/mesh_indexing.h>
#include <CGAL/Mesh_sequence_compression/internal/support/rounded_arithmetic.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// Uniform per-axis quantization over a box: level q of axis a is lo[a] + q * step(a).
struct Quantization_grid
{
  std::array<double, 3> lo{{0.0, 0.0, 0.0}};
  std::array<double, 3> hi{{0.0, 0.0, 0.0}};
  unsigned bits = 12;
  static constexpr unsigned fewest_bits = 4, most_bits = 24; // the format's range of reference bits

  std::int32_t max_level() const { return static_cast<std::int32_t>((std::uint32_t(1) << bits) - 1u); }
  double step(int a) const { return (hi[a] - lo[a]) / static_cast<double>(max_level()); }

  /// nearest level of `x` on axis `a`, clamped to [0, max_level()]. A point within rounding
  /// error of the middle of two levels (symmetric shapes put many there) takes the even one,
  /// so the choice does not depend on the units or the place of the data.
  std::int32_t quantize(double x, int a) const
  {
    const double s = step(a);
    if(!(s > 0.0)) return 0;
    const double u = (x - lo[a]) / s;
    double t = std::floor(u + 0.5);
    // the error of u, in steps, is a few ulps of max_level(): a relative tolerance
    const double tie = 64 * std::numeric_limits<double>::epsilon() * static_cast<double>(max_level());
    if(std::abs(u - (t - 0.5)) <= tie || std::abs(u - (t + 0.5)) <= tie) {
      const double below = std::floor(u - tie + 0.5); // the lower of the two levels around the middle
      t = std::fmod(below, 2.0) == 0.0 ? below : below + 1.0;
    }
    if(!(t > 0.0)) return 0;
    if(t >= static_cast<double>(max_level())) return max_level();
    return static_cast<std::int32_t>(t);
  }
  /// position of level `q` on axis `a` (the only dequantization formula of the package).
  double dequantize(std::int32_t q, int a) const { return lo[a] + rounded_product(static_cast<double>(q), step(a)); }

  /// the bounding box of `V` points `xyz`, with `bits` bits per axis.
  /// \throws Invalid_input_error on a non-finite coordinate or extent, or bits outside [4, 24].
  /// With `cubic`, the box is extended to a cube (same step on every axis).
  static Quantization_grid bounding(const double* xyz, std::size_t V, unsigned bits, bool cubic = false)
  {
    if(bits < fewest_bits || bits > most_bits)
      throw Invalid_input_error("static mesh coder: quantization bits must be in [4, 24], got "
                                + std::to_string(bits));
    Quantization_grid g;
    g.bits = bits;
    for(int a = 0; a < 3; ++a) {
      g.lo[a] = V > 0 ? xyz[a] : 0.0;
      g.hi[a] = g.lo[a];
    }
    for(std::size_t i = 0; i < V; ++i)
      for(int a = 0; a < 3; ++a) {
        const double x = xyz[3 * i + a];
        if(!std::isfinite(x))
          throw Invalid_input_error("static mesh coder: vertex " + std::to_string(i)
                                    + " has a non-finite coordinate");
        g.lo[a] = std::min(g.lo[a], x);
        g.hi[a] = std::max(g.hi[a], x);
      }
    for(int a = 0; a < 3; ++a)
      if(!std::isfinite(g.hi[a] - g.lo[a]))
        throw Invalid_input_error("static mesh coder: the bounding box extent overflows");
    if(cubic) {
      const double e = std::max(g.hi[0] - g.lo[0], std::max(g.hi[1] - g.lo[1], g.hi[2] - g.lo[2]));
      for(int a = 0; a < 3; ++a) g.hi[a] = g.lo[a] + e;
      for(int a = 0; a < 3; ++a)
        if(!std::isfinite(g.hi[a]))
          throw Invalid_input_error("static mesh coder: the bounding box extent overflows");
    }
    return g;
  }
};

/// Dequantized positions (3V) the coder would produce for `xyz` at `bits` bits, without
/// coding anything (O(V)). Identical to Static_mesh_encoding::dequantized.
inline std::vector<double> static_mesh_dequantized_positions(const double* xyz, std::size_t V,
                                                             unsigned bits = 12, bool cubic_cells = false)
{
  const Quantization_grid g = Quantization_grid::bounding(xyz, V, bits, cubic_cells);
  std::vector<double> out(3 * V);
  for(std::size_t i = 0; i < 3 * V; ++i) {
    const int a = static_cast<int>(i % 3);
    out[i] = g.dequantize(g.quantize(xyz[i], a), a);
  }
  return out;
}

namespace static_mesh_coder_impl {

inline std::int64_t floor_div(std::int64_t a, std::int64_t b) // b > 0
{
  std::int64_t q = a / b;
  if((a % b) != 0 && a < 0) --q;
  return q;
}

// Predicts traversal vertex t from the decoded levels of vertices < t, with the same models
// on both sides. Kinds: 0: >= 2 parallelograms, 1: one, 2: neighbour average, 3: previous.
class Geometry_predictor
{
public:
  std::array<std::array<Adaptive_integer_model, 3>, 4> models; // per kind and axis

  Geometry_predictor(std::size_t V, const std::vector<Traversal_face>& faces, std::int32_t max_level)
    : faces_(faces), edge_faces_(faces), max_level_(max_level)
  {
    build_vertex_faces(V, faces, begin_, list_);
  }

  /// the prediction of vertex t in `pred`, from the levels `q` (traversal order); the kind.
  unsigned predict(std::uint32_t t, const std::vector<std::int32_t>& q, std::int32_t pred[3]) const
  {
    std::int64_t sum[3] = {0, 0, 0};
    std::int64_t n = parallelogram_sum(t, q, sum);
    unsigned kind = n >= 2 ? 0u : 1u;
    if(n == 0) {
      n = neighbour_sum(t, q, sum);
      kind = 2;
    }
    if(n == 0) {
      for(int c = 0; c < 3; ++c) pred[c] = t > 0 ? q[3 * (t - 1) + c] : (max_level_ + 1) / 2;
      return 3;
    }
    for(int c = 0; c < 3; ++c) {
      const std::int64_t p = floor_div(2 * sum[c] + n, 2 * n); // rounded mean
      pred[c] = static_cast<std::int32_t>(std::min<std::int64_t>(std::max<std::int64_t>(p, 0), max_level_));
    }
    return kind;
  }

private:
  // Sum of the predictions a + b - d over the decoded faces (a, b, d) across the edge (a, b)
  // opposite t in each face of t; returns their number.
  std::int64_t parallelogram_sum(std::uint32_t t, const std::vector<std::int32_t>& q, std::int64_t sum[3]) const
  {
    std::int64_t n = 0;
    for(std::uint32_t k = begin_[t]; k < begin_[t + 1]; ++k) {
      const std::uint32_t f = list_[k];
      const Traversal_face& tr = faces_[f];
      const int i = tr[0] == t ? 0 : (tr[1] == t ? 1 : 2);
      const std::uint32_t a = tr[(i + 1) % 3], b = tr[(i + 2) % 3];
      if(a >= t || b >= t) continue;
      auto range = edge_faces_.faces_of(edge_key(a, b));
      for(auto it = range.first; it != range.second; ++it) {
        if(it->second == f) continue;
        const std::uint32_t d = third_vertex(faces_[it->second], a, b);
        if(d >= t) continue;
        for(int c = 0; c < 3; ++c) sum[c] += std::int64_t(q[3 * a + c]) + q[3 * b + c] - q[3 * d + c];
        ++n;
      }
    }
    return n;
  }

  // Sum of the decoded vertices of the faces of t (counted once per face); their number.
  std::int64_t neighbour_sum(std::uint32_t t, const std::vector<std::int32_t>& q, std::int64_t sum[3]) const
  {
    std::int64_t n = 0;
    for(std::uint32_t k = begin_[t]; k < begin_[t + 1]; ++k)
      for(std::uint32_t w : faces_[list_[k]])
        if(w < t) {
          for(int c = 0; c < 3; ++c) sum[c] += q[3 * w + c];
          ++n;
        }
    return n;
  }

  static std::uint32_t third_vertex(const Traversal_face& g, std::uint32_t a, std::uint32_t b)
  {
    std::uint32_t d = g[0];
    for(int j = 0; j < 3; ++j)
      if(g[j] != a && g[j] != b) d = g[j];
    return d;
  }

  const std::vector<Traversal_face>& faces_;
  const Edge_face_index edge_faces_;
  std::vector<std::uint32_t> begin_, list_; // CSR of the faces around each vertex
  std::int32_t max_level_;
};

/// Codes the levels `q` (3V, traversal order) of the mesh `faces`.
inline std::vector<std::uint8_t> encode_geometry(const std::vector<std::int32_t>& q,
                                                 const std::vector<Traversal_face>& faces, std::int32_t max_level)
{
  const std::size_t V = q.size() / 3;
  Geometry_predictor predictor(V, faces, max_level);
  Range_encoder enc(2 * V + 16);
  for(std::uint32_t t = 0; t < V; ++t) {
    std::int32_t pred[3];
    const unsigned kind = predictor.predict(t, q, pred);
    for(int c = 0; c < 3; ++c) enc.encode_signed(predictor.models[kind][c], q[3 * t + c] - pred[c]);
  }
  return enc.finish();
}

/// Decodes what encode_geometry() wrote: 3V levels in traversal order.
/// \throws Corrupted_stream_error on a level outside [0, max_level] or a bad stream.
inline std::vector<std::int32_t> decode_geometry(const std::uint8_t* data, std::size_t size, std::size_t V,
                                                 const std::vector<Traversal_face>& faces, std::int32_t max_level)
{
  std::vector<std::int32_t> q(3 * V);
  Geometry_predictor predictor(V, faces, max_level);
  Range_decoder dec(data, size);
  for(std::uint32_t t = 0; t < V; ++t) {
    std::int32_t pred[3];
    const unsigned kind = predictor.predict(t, q, pred);
    for(int c = 0; c < 3; ++c) {
      const std::int64_t v = std::int64_t(pred[c]) + dec.decode_signed(predictor.models[kind][c]);
      if(v < 0 || v > max_level) {
        dec.check("static mesh geometry");
        throw Corrupted_stream_error("static mesh geometry: level out of range");
      }
      q[3 * t + c] = static_cast<std::int32_t>(v);
    }
  }
  dec.check("static mesh geometry");
  return q;
}

} // namespace static_mesh_coder_impl
} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_GEOMETRY_CODING_H
