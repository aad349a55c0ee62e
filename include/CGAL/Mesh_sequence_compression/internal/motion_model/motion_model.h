// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The piecewise-affine motion model of Hachani et al. (eqs. 3-5): per-cluster, per-frame
// affine transforms and per-vertex weights, their quantization and coding, and the prediction
// of a frame from the dequantized model. Closed loop: the encoder fits the weights with the
// dequantized transforms and predicts with predict_frame(), the very function the decoder
// calls on the same values. The design (quantization about the cluster centroids, chunks,
// the ridge of the weights, degenerate clusters): the manual, "The scheme", items 3 and 4.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MOTION_MODEL_MOTION_MODEL_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MOTION_MODEL_MOTION_MODEL_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Range_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/support/affine_fit.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/stream_header.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/chunk_index.h>
#include <CGAL/Mesh_sequence_compression/internal/mesh/vertex_adjacency.h>

#include <Eigen/Dense>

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
        const double L0 = (r == 0 ? 1.0 : 0.0) + double(q[3 * r]) * eL;
        const double L1 = (r == 1 ? 1.0 : 0.0) + double(q[3 * r + 1]) * eL;
        const double L2 = (r == 2 ? 1.0 : 0.0) + double(q[3 * r + 2]) * eL;
        const double d = double(q[9 + r]) * e;
        // y = L (x - c) + c + d
        const double Lc = L0 * c[0] + L1 * c[1] + L2 * c[2];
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
    for(std::size_t i = 0; i < q_weights.size(); ++i) weights[i] = double(q_weights[i]) * d;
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
    double p0 = A[0] * x + A[1] * y + A[2] * z + A[3];
    double p1 = A[4] * x + A[5] * y + A[6] * z + A[7];
    double p2 = A[8] * x + A[9] * y + A[10] * z + A[11];
    if(m.has_weights[v]) {
      const std::vector<std::uint32_t>& c = m.candidates[own];
      const double* w = m.weights.data() + m.weight_offset[v];
      double s0 = 0, s1 = 0, s2 = 0;
      for(std::size_t j = 0; j < c.size(); ++j) {
        if(w[j] == 0) continue;
        const double* B = T + 12 * std::size_t(c[j]);
        s0 += w[j] * ((B[0] * x + B[1] * y + B[2] * z + B[3]) - p0);
        s1 += w[j] * ((B[4] * x + B[5] * y + B[6] * z + B[7]) - p1);
        s2 += w[j] * ((B[8] * x + B[9] * y + B[10] * z + B[11]) - p2);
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
  for(int a = 0; a < 3; ++a) d2 += (hi[a] - lo[a]) * (hi[a] - lo[a]);
  if(!std::isfinite(d2))
    throw Invalid_input_error("Mesh_sequence_encoder: the bounding box of frame 0 is too large to be represented "
                              "(coordinates near the floating-point limits)");
  m.scale = d2 > 0 ? std::sqrt(d2) : 1.0;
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
      m.cluster_radius[k] += d * d;
    }
  }
  const double e = m.position_step();
  for(std::size_t k = 0; k < m.K; ++k) {
    const double r = count[k] ? std::sqrt(m.cluster_radius[k] / double(count[k])) : 0.0;
    m.cluster_radius[k] = r > e ? r : e;
  }
}

/// Fits (eq. 3, against the decoded frame 0) and quantizes the transforms of every frame,
/// filling every chunk of transforms. `frames` holds F frames of 3 V values.
/// \throws Invalid_input_error if a motion is too large to be quantized.
inline void fit_transforms(Motion_model& m, const double* frame0, const double* frames)
{
  const std::size_t V = m.V, F = m.F, K = m.K;
  std::vector<std::vector<std::size_t> > members(K);
  for(std::size_t v = 0; v < V; ++v) members[m.cluster[v]].push_back(v);
  std::vector<Affine_fitter> fitters;
  fitters.reserve(K);
  for(std::size_t k = 0; k < K; ++k) fitters.emplace_back(frame0, members[k]);
  m.reset_transforms(transform_frames_per_chunk(K));
  for(std::size_t c = 0; c < m.number_of_transform_chunks(); ++c) m.allocate_transform_chunk(c);
  m.set_identity_frame0();
  std::vector<double> displacement(3 * V);
  const double e = m.position_step();
  for(std::size_t i = 1; i < F; ++i) {
    const double* x = frames + 3 * V * i;
    for(std::size_t j = 0; j < 3 * V; ++j) displacement[j] = x[j] - frame0[j];
    for(std::size_t k = 0; k < K; ++k) {
      Affine_matrix A = fitters[k].fit(displacement.data());
      A(0, 0) += 1; A(1, 1) += 1; A(2, 2) += 1;
      std::int32_t* q = m.q_frame(i) + k * 12;
      const double* c = m.cluster_centre.data() + 3 * k;
      const double eL = e / m.cluster_radius[k];
      auto round_to = [&](double t) {
        t = std::floor(t + 0.5);
        if(!(std::abs(t) <= double(max_transform_entry)))
          throw Invalid_input_error("Mesh_sequence_encoder: the motion of cluster " + std::to_string(k) + " in frame "
                                    + std::to_string(i) + " is too large to be coded (more than 2^16 times the size"
                                    " of frame 0, or coordinates near the floating-point limits)");
        return static_cast<std::int32_t>(t);
      };
      for(int r = 0; r < 3; ++r) {
        // d = A c + t - c, the displacement of the centroid
        const double d = A(r, 0) * c[0] + A(r, 1) * c[1] + A(r, 2) * c[2] + A(r, 3) - c[r];
        for(int j = 0; j < 3; ++j) q[3 * r + j] = round_to((A(r, j) - (r == j ? 1.0 : 0.0)) / eL);
        q[9 + r] = round_to(d / e);
      }
    }
    m.dequantize_transforms(i);
  }
}

// The predictions of the K x 12 entries of frame i (of the chunk starting at frame `first`)
// from the previous frames of the chunk, into `pred`.
inline void predict_transform_frame(const Motion_model& m, unsigned order, std::size_t first, std::size_t i,
                                    std::vector<std::int64_t>& pred)
{
  const std::size_t n = m.K * 12;
  pred.assign(n, 0);
  if(i == first) return; // the identity
  const std::int32_t* a = m.q_frame(i - 1);
  const std::int32_t* b = i >= first + 2 ? m.q_frame(i - 2) : a;
  for(std::size_t j = 0; j < n; ++j) pred[j] = order == 2 ? 2 * std::int64_t(a[j]) - b[j] : a[j];
}

inline std::vector<std::uint8_t> encode_transform_chunk(const Motion_model& m, unsigned order, std::size_t c)
{
  Range_encoder enc(m.transform_chunk_frames * m.K * 12);
  Adaptive_integer_model models[12];
  std::vector<std::int64_t> pred;
  for(std::size_t i = m.chunk_begin(c); i < m.chunk_end(c); ++i) {
    predict_transform_frame(m, order, m.chunk_begin(c), i, pred);
    const std::int32_t* q = m.q_frame(i);
    for(std::size_t e = 0; e < m.K * 12; ++e) // |q| <= 2^28, so |delta| <= 2^30
      enc.encode_signed(models[e % 12], static_cast<std::int32_t>(q[e] - pred[e]));
  }
  return enc.finish();
}

/// Codes the scale and the quantized transforms of frames 1..F-1, by chunks.
inline Section_payload encode_transforms(const Motion_model& m)
{
  std::vector<std::vector<std::uint8_t> > by_order[2];
  std::size_t total[2] = {0, 0};
  for(unsigned order = 1; order <= 2; ++order)
    for(std::size_t c = 1; c < m.number_of_transform_chunks(); ++c) {
      by_order[order - 1].push_back(encode_transform_chunk(m, order, c));
      total[order - 1] += by_order[order - 1].back().size();
    }
  const unsigned order = total[1] < total[0] ? 2 : 1;
  std::vector<std::uint8_t> out;
  Byte_writer w(out);
  w.write_f64(m.scale);
  w.write_u8(static_cast<std::uint8_t>(order));
  w.write_varint(m.transform_chunk_frames);
  return chunked_section(std::move(out), by_order[order - 1]);
}

/// Reads the index of the transforms section into `m` (V, F, K, bits, cluster set): the scale,
/// the cluster geometry, frame 0; the chunks are decoded on demand by decode_transform_chunk().
inline void read_transforms_index(Motion_model& m, const double* frame0, const std::uint8_t* data, std::size_t size,
                                  std::size_t checked_prefix)
{
  Byte_reader r(data, size, "compressed mesh sequence: section transforms");
  m.scale = r.read_f64();
  if(!std::isfinite(m.scale) || !(m.scale > 0) || !std::isfinite(m.position_step()) || !(m.position_step() > 0))
    r.fail("invalid scale");
  set_cluster_geometry(m, frame0);
  m.transform_order = r.read_u8();
  if(m.transform_order != 1 && m.transform_order != 2) r.fail("unknown transform predictor " + std::to_string(m.transform_order));
  const std::size_t G = std::size_t(r.read_count(max_stream_frames, "frames per chunk"));
  if(G == 0) r.fail("zero frames per chunk");
  // the index proves the number of chunks plausible before anything is allocated from it
  m.transform_index = read_chunk_index(r, (m.F - 1 + G - 1) / G, checked_prefix, "transforms");
  m.reset_transforms(G);
  // Each entry costs at least one adaptive-integer bucket symbol (>= ~0.0014 bit), so far
  // fewer than 2^13 entries fit in a byte: bound every chunk's allocation by its size.
  for(std::size_t c = 1; c < m.number_of_transform_chunks(); ++c)
    if(std::uint64_t(m.chunk_end(c) - m.chunk_begin(c)) * m.K * 12 > (std::uint64_t(m.transform_index.size[c - 1]) + 8) * 8192)
      r.fail("more transform entries than chunk " + std::to_string(c - 1) + " can hold");
  m.set_identity_frame0();
}

/// Decodes (once) the chunk of transforms holding frame `i`, checking its CRC.
inline void decode_transform_chunk(Motion_model& m, std::size_t i)
{
  const std::size_t c = m.transform_chunk_of(i);
  if(!m.q_chunk[c].empty()) return;
  m.transform_index.check(c - 1);
  m.allocate_transform_chunk(c);
  try {
    Range_decoder dec(m.transform_index.data[c - 1], m.transform_index.size[c - 1]);
    Adaptive_integer_model models[12];
    std::vector<std::int64_t> pred;
    for(std::size_t f = m.chunk_begin(c); f < m.chunk_end(c); ++f) {
      predict_transform_frame(m, m.transform_order, m.chunk_begin(c), f, pred);
      std::int32_t* q = m.q_frame(f);
      for(std::size_t e = 0; e < m.K * 12; ++e) {
        const std::int64_t v = pred[e] + dec.decode_signed(models[e % 12]);
        if(v < -max_transform_entry || v > max_transform_entry) {
          dec.check("compressed mesh sequence: section transforms");
          throw Corrupted_stream_error("compressed mesh sequence: section transforms: transform entry out of range");
        }
        q[e] = static_cast<std::int32_t>(v);
      }
      m.dequantize_transforms(f);
      if(dec.failed()) dec.check("compressed mesh sequence: section transforms"); // past the end: stop at once
    }
    dec.check("compressed mesh sequence: section transforms");
  } catch(...) {
    m.q_chunk[c].clear(); // not decoded
    m.t_chunk[c].clear();
    throw;
  }
}

/// Fits (eq. 5) and quantizes the weights with the dequantized transforms of `m`.
/// `noise_floor` is the squared error per coordinate below which better prediction no longer
/// saves bits (a step of the reference grid, squared).
inline void fit_weights(Motion_model& m, const double* frame0, const double* frames, double noise_floor)
{
  const std::size_t V = m.V, F = m.F;
  m.has_weights.assign(V, 0);
  m.q_weights.clear();
  m.weight_offset.assign(V + 1, 0);
  const double dw = m.weight_step();
  const double n_coords = 3.0 * double(F - 1);
  std::vector<const double*> frame_transforms(F);
  for(std::size_t i = 0; i < F; ++i) frame_transforms[i] = m.frame_transforms(i);
  std::vector<double> D; // (F-1) x 3 x mc
  for(std::size_t v = 0; v < V; ++v) {
    m.weight_offset[v] = std::uint32_t(m.q_weights.size());
    const std::uint32_t own = m.cluster[v];
    const std::vector<std::uint32_t>& c = m.candidates[own];
    const std::size_t mc = c.size();
    if(mc == 0 || F < 2) continue;
    const double x = frame0[3 * v], y = frame0[3 * v + 1], z = frame0[3 * v + 2];
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(mc, mc);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(mc);
    double E0 = 0;
    D.resize(3 * mc);
    for(std::size_t i = 1; i < F; ++i) {
      const double* T = frame_transforms[i];
      const double* A = T + 12 * std::size_t(own);
      const double po[3] = {A[0] * x + A[1] * y + A[2] * z + A[3], A[4] * x + A[5] * y + A[6] * z + A[7],
                            A[8] * x + A[9] * y + A[10] * z + A[11]};
      const double* X = frames + 3 * (V * i + v);
      const double r[3] = {X[0] - po[0], X[1] - po[1], X[2] - po[2]};
      E0 += r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
      for(std::size_t j = 0; j < mc; ++j) {
        const double* B = T + 12 * std::size_t(c[j]);
        D[3 * j] = (B[0] * x + B[1] * y + B[2] * z + B[3]) - po[0];
        D[3 * j + 1] = (B[4] * x + B[5] * y + B[6] * z + B[7]) - po[1];
        D[3 * j + 2] = (B[8] * x + B[9] * y + B[10] * z + B[11]) - po[2];
      }
      for(std::size_t j = 0; j < mc; ++j) {
        b[j] += D[3 * j] * r[0] + D[3 * j + 1] * r[1] + D[3 * j + 2] * r[2];
        for(std::size_t l = j; l < mc; ++l)
          G(j, l) += D[3 * j] * D[3 * l] + D[3 * j + 1] * D[3 * l + 1] + D[3 * j + 2] * D[3 * l + 2];
      }
    }
    for(std::size_t j = 0; j < mc; ++j)
      for(std::size_t l = 0; l < j; ++l) G(j, l) = G(l, j);
    const double tr = G.trace();
    if(!(tr > 0)) continue;
    Eigen::MatrixXd Gr = G;
    Gr.diagonal().array() += 1e-3 * tr / double(mc);
    const Eigen::VectorXd w = Gr.ldlt().solve(b);
    Eigen::VectorXd wq(mc);
    std::vector<std::int32_t> q(mc);
    double cost_bits = 1;
    bool any = false;
    for(std::size_t j = 0; j < mc; ++j) {
      const double t = std::floor(w[j] / dw + 0.5);
      q[j] = static_cast<std::int32_t>((std::max)(-1e6, (std::min)(1e6, t)));
      wq[j] = double(q[j]) * dw;
      any = any || q[j] != 0;
      cost_bits += q[j] == 0 ? 0.5 : 3.0 + 2.0 * std::log2(1.0 + std::abs(double(q[j])));
    }
    if(!any) continue;
    const double E1 = (std::max)(0.0, E0 - 2 * b.dot(wq) + wq.dot(G * wq));
    const double saved_bits =
      0.5 * n_coords * std::log2((E0 / n_coords + noise_floor) / (E1 / n_coords + noise_floor));
    if(saved_bits <= cost_bits) continue;
    m.has_weights[v] = 1;
    m.q_weights.insert(m.q_weights.end(), q.begin(), q.end());
  }
  m.weight_offset[V] = std::uint32_t(m.q_weights.size());
  m.dequantize_weights();
}

// Context of the "has weights" flag of vertex v: is v on a cluster boundary, and how many of
// its earlier neighbours have weights.
inline unsigned weight_flag_context(const Motion_model& m, const Vertex_adjacency& adj, std::size_t v)
{
  unsigned boundary = 0, with = 0;
  for(const std::uint32_t* p = adj.begin(v); p != adj.end(v); ++p) {
    if(m.cluster[*p] != m.cluster[v]) boundary = 1;
    if(*p < v && m.has_weights[*p]) ++with;
  }
  return boundary * 3 + (std::min)(with, 2u);
}

inline std::vector<std::uint8_t> encode_weights(const Motion_model& m, const Vertex_adjacency& adj)
{
  Range_encoder enc;
  Adaptive_bit_model flag[6];
  Adaptive_integer_model value[2];
  for(std::size_t v = 0; v < m.V; ++v) {
    const std::vector<std::uint32_t>& c = m.candidates[m.cluster[v]];
    if(c.empty()) continue;
    enc.encode_bit(flag[weight_flag_context(m, adj, v)], m.has_weights[v]);
    if(!m.has_weights[v]) continue;
    for(std::size_t j = 0; j < c.size(); ++j)
      enc.encode_signed(value[j == 0 ? 0 : 1], m.q_weights[m.weight_offset[v] + j]);
  }
  return enc.finish();
}

inline void decode_weights(Motion_model& m, const Vertex_adjacency& adj, const std::uint8_t* data, std::size_t size)
{
  std::uint64_t flags = 0; // one coded decision per vertex that has adjacent clusters
  for(std::size_t v = 0; v < m.V; ++v) flags += m.candidates[m.cluster[v]].empty() ? 0 : 1;
  check_work_bound(flags, size, "weights");
  Range_decoder dec(data, size);
  Adaptive_bit_model flag[6];
  Adaptive_integer_model value[2];
  m.has_weights.assign(m.V, 0);
  m.q_weights.clear();
  m.weight_offset.assign(m.V + 1, 0);
  for(std::size_t v = 0; v < m.V; ++v) {
    m.weight_offset[v] = std::uint32_t(m.q_weights.size());
    const std::vector<std::uint32_t>& c = m.candidates[m.cluster[v]];
    if(c.empty()) continue;
    m.has_weights[v] = static_cast<std::uint8_t>(dec.decode_bit(flag[weight_flag_context(m, adj, v)]));
    if(!m.has_weights[v]) continue;
    if(dec.failed()) dec.check("weights"); // stop early on garbage instead of looping on it
    for(std::size_t j = 0; j < c.size(); ++j) {
      const std::int32_t q = dec.decode_signed(value[j == 0 ? 0 : 1]);
      if(q < -(1 << 24) || q > (1 << 24)) {
        dec.check("weights");
        throw Corrupted_stream_error("compressed mesh sequence: section weights: weight out of range");
      }
      m.q_weights.push_back(q);
    }
  }
  m.weight_offset[m.V] = std::uint32_t(m.q_weights.size());
  dec.check("weights");
  m.dequantize_weights();
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MOTION_MODEL_MOTION_MODEL_H
