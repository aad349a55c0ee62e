// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The piecewise-affine motion model of Hachani et al. (eqs. 3-5) as the decoder knows it:
// dequantized per-cluster, per-frame affine transforms and per-vertex weights, and the
// prediction of a frame from them, the one function the encoder (closed loop) and the decoder
// both call. Fitting: motion_fitting.h; coding: transform_coding.h, weight_coding.h. The design
// (quantization about the cluster centroids, chunks, the ridge of the weights, degenerate
// clusters): the manual, "The scheme", items 3 and 4.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MOTION_MODEL_MOTION_MODEL_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MOTION_MODEL_MOTION_MODEL_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/mesh/vertex_adjacency.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/chunk_index.h>
#include <CGAL/Mesh_sequence_compression/internal/support/rounded_arithmetic.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

constexpr std::size_t max_weight_candidates = 12;
constexpr std::int32_t max_transform_entry = std::int32_t(1) << 28;

/// The clusters adjacent to each cluster (sharing a mesh edge), at most
/// `max_weight_candidates`, those with the longest common boundary first, ties by index;
/// then sorted by index. Both codec sides compute it from the connectivity and key vector.
inline std::vector<std::vector<std::uint32_t> > cluster_neighbors(const Vertex_adjacency& adj,
                                                                   const std::vector<std::uint32_t>& cluster, std::size_t K)
{
  std::vector<std::map<std::uint32_t, std::size_t> > count(K);
  for(std::size_t v = 0; v < cluster.size(); ++v)
    for(const std::uint32_t* p = adj.begin(v); p != adj.end(v); ++p)
      if(cluster[*p] != cluster[v]) ++count[cluster[v]][cluster[*p]];
  std::vector<std::vector<std::uint32_t> > out(K);
  for(std::size_t k = 0; k < K; ++k) {
    std::vector<std::pair<std::size_t, std::uint32_t> > c;
    for(const auto& e : count[k]) c.emplace_back(e.second, e.first);
    std::sort(c.begin(), c.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    if(c.size() > max_weight_candidates) c.resize(max_weight_candidates);
    for(const auto& e : c) out[k].push_back(e.second);
    std::sort(out[k].begin(), out[k].end());
  }
  return out;
}

/// Frames per transform chunk for K clusters: about 8,192 entries per chunk (so a seek decodes
/// few entries while the models' learning cost stays small).
inline std::size_t transform_frames_per_chunk(std::size_t K)
{
  const std::size_t per_frame = 12 * (std::max)(K, std::size_t(1));
  return (std::max)(std::size_t(1), (std::size_t(8192) + per_frame - 1) / per_frame);
}

/// Everything the decoder knows of the motion: dequantized transforms and weights.
struct Motion_model
{
  std::size_t V = 0, F = 0, K = 0;
  unsigned bits = 12;
  double scale = 1;                                    // bounding-box diagonal of the decoded frame 0
  std::vector<double> cluster_centre;                  // 3 K, in the decoded frame 0
  std::vector<double> cluster_radius;                  // K
  std::vector<std::uint32_t> cluster;                  // V
  std::vector<std::vector<std::uint32_t> > candidates; // K: adjacent clusters
  // Transforms by chunks: chunk 0 is frame 0 (the identity), chunk c >= 1 holds frames
  // 1 + (c-1) G .. 1 + c G - 1; K x 12 values per frame. A chunk is empty until decoded.
  std::size_t transform_chunk_frames = 1;              // G
  std::vector<std::vector<std::int32_t> > q_chunk;     // quantized (M row-major, then d)
  std::vector<std::vector<double> > t_chunk;           // world 3x4 row-major
  unsigned transform_order = 1;                        // decoder: the predictor of the stream
  Chunk_index transform_index;                         // decoder: where the chunks are
  std::vector<std::uint8_t> has_weights;               // V
  std::vector<std::int32_t> q_weights;                 // for each vertex with weights: one per candidate
  std::vector<std::uint32_t> weight_offset;            // V + 1 into q_weights
  std::vector<double> weights;                         // dequantized, parallel to q_weights

  double position_step() const { return scale * std::ldexp(1.0, -int(bits)); }
  double weight_step() const { return std::ldexp(1.0, -int(bits) + 2); }

  std::size_t number_of_transform_chunks() const
  {
    return 1 + (F - 1 + transform_chunk_frames - 1) / transform_chunk_frames;
  }
  std::size_t transform_chunk_of(std::size_t i) const { return i == 0 ? 0 : 1 + (i - 1) / transform_chunk_frames; }
  std::size_t chunk_begin(std::size_t c) const { return c == 0 ? 0 : 1 + (c - 1) * transform_chunk_frames; }
  std::size_t chunk_end(std::size_t c) const
  {
    return c == 0 ? 1 : (std::min)(F, 1 + c * transform_chunk_frames);
  }
  bool has_transforms(std::size_t i) const { return !q_chunk[transform_chunk_of(i)].empty(); }

  /// Sets the chunking (G frames per chunk) and forgets every transform.
  void reset_transforms(std::size_t frames_per_chunk)
  {
    transform_chunk_frames = (std::max)(std::size_t(1), frames_per_chunk);
    q_chunk.assign(number_of_transform_chunks(), std::vector<std::int32_t>());
    t_chunk.assign(number_of_transform_chunks(), std::vector<double>());
  }
  /// Allocates chunk `c` (zeros).
  void allocate_transform_chunk(std::size_t c)
  {
    const std::size_t n = (chunk_end(c) - chunk_begin(c)) * K * 12;
    q_chunk[c].assign(n, 0);
    t_chunk[c].assign(n, 0.0);
  }

  /// Offset of frame `i`'s K x 12 values in its chunk.
  std::size_t offset_in_chunk(std::size_t i) const { return (i - chunk_begin(transform_chunk_of(i))) * K * 12; }
  /// The K x 12 quantized entries of frame `i` (its chunk allocated).
  std::int32_t* q_frame(std::size_t i) { return q_chunk[transform_chunk_of(i)].data() + offset_in_chunk(i); }
  const std::int32_t* q_frame(std::size_t i) const { return q_chunk[transform_chunk_of(i)].data() + offset_in_chunk(i); }
  /// The K 3x4 matrices of frame `i` (its chunk decoded).
  const double* frame_transforms(std::size_t i) const { return t_chunk[transform_chunk_of(i)].data() + offset_in_chunk(i); }
  const double* transform(std::size_t frame, std::size_t k) const { return frame_transforms(frame) + k * 12; }

  /// Fills the matrices of frame `i` from its quantized entries (the decoder's dequantization).
  /// Entries of a cluster: M row-major (9), then d (3).
  void dequantize_transforms(std::size_t i)
  {
    const double e = position_step();
    const std::int32_t* qi = q_frame(i);
    double* Ai = t_chunk[transform_chunk_of(i)].data() + offset_in_chunk(i);
    for(std::size_t k = 0; k < K; ++k) {
      const std::int32_t* q = qi + k * 12;
      double* A = Ai + k * 12;
      const double* c = cluster_centre.data() + 3 * k;
      const double eL = e / cluster_radius[k];
      for(int r = 0; r < 3; ++r) {
        const double L0 = (r == 0 ? 1.0 : 0.0) + rounded_product(double(q[3 * r]), eL);
        const double L1 = (r == 1 ? 1.0 : 0.0) + rounded_product(double(q[3 * r + 1]), eL);
        const double L2 = (r == 2 ? 1.0 : 0.0) + rounded_product(double(q[3 * r + 2]), eL);
        const double d = rounded_product(double(q[9 + r]), e);
        // y = L (x - c) + c + d
        const double Lc = (rounded_product(L0, c[0]) + rounded_product(L1, c[1])) + rounded_product(L2, c[2]);
        A[4 * r] = L0;
        A[4 * r + 1] = L1;
        A[4 * r + 2] = L2;
        A[4 * r + 3] = (c[r] + d) - Lc;
      }
    }
  }

  void set_identity_frame0()
  {
    allocate_transform_chunk(0);
    dequantize_transforms(0);
  }

  /// Fills `weights` from `q_weights`.
  void dequantize_weights()
  {
    const double d = weight_step();
    weights.resize(q_weights.size());
    for(std::size_t i = 0; i < q_weights.size(); ++i) weights[i] = rounded_product(double(q_weights[i]), d);
  }
};

/// The prediction of frame `i` (3 V values into `out`) from the model and the decoded frame 0:
/// x_v = p^own + sum_k w_k (p^k - p^own), p^k = AT_i^k x0_v. Shared by encoder and decoder.
inline void predict_frame(const Motion_model& m, const double* frame0, std::size_t i, double* out)
{
  CGAL_precondition(m.has_transforms(i));
  const double* T = m.frame_transforms(i);
  for(std::size_t v = 0; v < m.V; ++v) {
    const double x = frame0[3 * v], y = frame0[3 * v + 1], z = frame0[3 * v + 2];
    const std::uint32_t own = m.cluster[v];
    const double* A = T + 12 * std::size_t(own);
    double p0 = rounded_dot3(A, x, y, z) + A[3];
    double p1 = rounded_dot3(A + 4, x, y, z) + A[7];
    double p2 = rounded_dot3(A + 8, x, y, z) + A[11];
    if(m.has_weights[v]) {
      const std::vector<std::uint32_t>& c = m.candidates[own];
      const double* w = m.weights.data() + m.weight_offset[v];
      double s0 = 0, s1 = 0, s2 = 0;
      for(std::size_t j = 0; j < c.size(); ++j) {
        if(w[j] == 0) continue;
        const double* B = T + 12 * std::size_t(c[j]);
        s0 += rounded_product(w[j], (rounded_dot3(B, x, y, z) + B[3]) - p0);
        s1 += rounded_product(w[j], (rounded_dot3(B + 4, x, y, z) + B[7]) - p1);
        s2 += rounded_product(w[j], (rounded_dot3(B + 8, x, y, z) + B[11]) - p2);
      }
      p0 += s0;
      p1 += s1;
      p2 += s2;
    }
    out[3 * v] = p0;
    out[3 * v + 1] = p1;
    out[3 * v + 2] = p2;
  }
}

/// Sets the scale of the model: the bounding-box diagonal of the decoded frame 0 (the encoder
/// stores it; the decoder reads it).
inline void set_scale(Motion_model& m, const double* frame0)
{
  double lo[3], hi[3];
  for(int a = 0; a < 3; ++a) { lo[a] = std::numeric_limits<double>::infinity(); hi[a] = -lo[a]; }
  for(std::size_t i = 0; i < 3 * m.V; ++i) {
    lo[i % 3] = (std::min)(lo[i % 3], frame0[i]);
    hi[i % 3] = (std::max)(hi[i % 3], frame0[i]);
  }
  double d2 = 0;
  for(int a = 0; a < 3; ++a) d2 += rounded_product(hi[a] - lo[a], hi[a] - lo[a]);
  if(!std::isfinite(d2))
    throw Invalid_input_error("Mesh_sequence_encoder: the bounding box of frame 0 is too large to be represented "
                              "(coordinates near the floating-point limits)");
  m.scale = d2 > 0 ? std::sqrt(d2) : 1.0; // a single-point frame 0 has no size to be relative to
}

/// Centroids and RMS radii of the clusters in the decoded frame 0 (needs scale, bits,
/// cluster). Both codec sides call it on the same data, so they agree bit for bit.
inline void set_cluster_geometry(Motion_model& m, const double* frame0)
{
  m.cluster_centre.assign(3 * m.K, 0.0);
  m.cluster_radius.assign(m.K, 0.0);
  std::vector<std::size_t> count(m.K, 0);
  for(std::size_t v = 0; v < m.V; ++v) {
    const std::uint32_t k = m.cluster[v];
    for(int a = 0; a < 3; ++a) m.cluster_centre[3 * k + a] += frame0[3 * v + a];
    ++count[k];
  }
  for(std::size_t k = 0; k < m.K; ++k)
    for(int a = 0; a < 3; ++a) m.cluster_centre[3 * k + a] = count[k] ? m.cluster_centre[3 * k + a] / double(count[k]) : 0.0;
  for(std::size_t v = 0; v < m.V; ++v) {
    const std::uint32_t k = m.cluster[v];
    for(int a = 0; a < 3; ++a) {
      const double d = frame0[3 * v + a] - m.cluster_centre[3 * k + a];
      m.cluster_radius[k] += rounded_product(d, d);
    }
  }
  const double e = m.position_step();
  for(std::size_t k = 0; k < m.K; ++k) {
    const double r = count[k] ? std::sqrt(m.cluster_radius[k] / double(count[k])) : 0.0;
    m.cluster_radius[k] = r > e ? r : e;
  }
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MOTION_MODEL_MOTION_MODEL_H
