// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The residual trajectory basis (section residual_basis, format version 3): the motion
// model's prediction errors of a group of frames, seen as one trajectory per vertex (3 n
// values for n frames), are approximated by k basis trajectories b_j shared by all vertices
// and k coefficients per vertex. What the basis leaves is coded by the frame-by-frame residual
// coder (residual_coder.h). The basis is what gives the codec memory: a deformation that
// persists over the frames costs k coefficients per vertex once, not 3 values per frame.
// Encoder and decoder share this file: the layout, the coding of the levels, and the one
// function that adds a group's contribution to a frame's prediction (closed loop: the encoder
// quantizes the residuals against exactly what the decoder computes). The long story: the
// manual, "The scheme", item 7, and "Bitstream".

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_RESIDUAL_CODING_TRAJECTORY_BASIS_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_RESIDUAL_CODING_TRAJECTORY_BASIS_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Range_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/mesh/vertex_adjacency.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/chunk_index.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/stream_header.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>
#include <CGAL/Mesh_sequence_compression/internal/support/rounded_arithmetic.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

constexpr unsigned max_basis_bits = 24;                 // basis entries are in [-1, 1]
constexpr std::int32_t max_basis_coefficient_level = std::int32_t(1) << 28;
constexpr unsigned basis_coefficient_models = 32;       // components beyond share the last model

/// The quantized basis of one group of frames, as coded.
struct Basis_group_levels
{
  std::size_t frames = 0;                 // n
  std::size_t components = 0;             // k (0: the group has no basis)
  double step = 1;                        // of the coefficients
  std::vector<std::uint8_t> bits;         // per component: its entries are levels x 2^-bits
  std::vector<std::int32_t> basis;        // k x 3n: component major, then axis, then frame
  std::vector<std::int32_t> coefficients; // V x k, vertex major
};

/// A group's basis, dequantized, laid out for add_basis_contribution(), which computes two
/// vertices with one vector operation: for frame t of the group and axis a, the k entries
/// b_j(a, t) are contiguous, each stored twice (the factor of both vertices of a pair); the
/// coefficients go by pairs of vertices, the two vertices' coefficient j side by side, the
/// last pair padded with zeros when V is odd.
struct Basis_group
{
  std::size_t frames = 0, components = 0;
  std::vector<double> paired_rows;  // n x 3 x k x 2
  std::vector<double> coefficients; // ceil(V / 2) x k x 2

  /// b_j(a, t)
  double basis_entry(std::size_t t, std::size_t a, std::size_t j) const
  {
    return paired_rows[2 * ((t * 3 + a) * components + j)];
  }
  /// where coefficient j of vertex v is in `coefficients`
  std::size_t coefficient_index(std::size_t v, std::size_t j) const { return (v / 2) * 2 * components + 2 * j + v % 2; }
  double coefficient(std::size_t v, std::size_t j) const { return coefficients[coefficient_index(v, j)]; }
};

inline Basis_group dequantize_basis_group(const Basis_group_levels& q, std::size_t V)
{
  Basis_group g;
  g.frames = q.frames;
  g.components = q.components;
  const std::size_t n = q.frames, k = q.components;
  g.paired_rows.assign(2 * n * 3 * k, 0.0);
  for(std::size_t j = 0; j < k; ++j) {
    const double unit = std::ldexp(1.0, -int(q.bits[j]));
    for(std::size_t a = 0; a < 3; ++a)
      for(std::size_t t = 0; t < n; ++t) {
        double* entry = g.paired_rows.data() + 2 * ((t * 3 + a) * k + j);
        entry[0] = entry[1] = rounded_product(double(q.basis[(j * 3 + a) * n + t]), unit);
      }
  }
  g.coefficients.assign((V + 1) / 2 * 2 * k, 0.0);
  for(std::size_t v = 0; v < V; ++v)
    for(std::size_t j = 0; j < k; ++j)
      g.coefficients[g.coefficient_index(v, j)] = rounded_product(double(q.coefficients[v * k + j]), q.step);
  return g;
}

// The contributions of group `g` to the M frames t, ..., t + M - 1 of the group: per vertex
// and axis, the sum over j in increasing order of the rounded products c_j b_j(a, t + i),
// starting from zero, stored into (Add: added to) out[i] (3 V values each). Two vertices
// and M frames are computed together, so that each coefficient is read once for M frames
// (the coefficients, V k doubles, are what limits the speed) and the sums are independent
// chains; the order of each sum is unchanged, hence so are its doubles.
template <std::size_t M, bool Add>
void basis_contributions(const Basis_group& g, std::size_t t, std::size_t V, double* const* out)
{
  static_assert(M >= 1 && M <= 4, "at most 4 frames at once (the sums stay in registers)");
  const std::size_t k = g.components;
  const double* b[M]; // frame t + i: the paired entries of x, then y, then z
  for(std::size_t i = 0; i < M; ++i) b[i] = g.paired_rows.data() + 2 * (t + i) * 3 * k;
  for(std::size_t v = 0; v < V; v += 2) {
    const double* c = g.coefficients.data() + v * k; // the pair (v, v + 1)
    double s[M][6];
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__aarch64__))
    typedef double Pair __attribute__((vector_size(16)));
    Pair sum[M][3];
    for(std::size_t i = 0; i < M; ++i)
      for(std::size_t a = 0; a < 3; ++a) sum[i][a] = Pair{0, 0};
    for(std::size_t j = 0; j < k; ++j) {
      Pair cj;
      __builtin_memcpy(&cj, c + 2 * j, sizeof cj);
      for(std::size_t i = 0; i < M; ++i)
        for(std::size_t a = 0; a < 3; ++a) {
          Pair bj;
          __builtin_memcpy(&bj, b[i] + 2 * (a * k + j), sizeof bj);
          Pair p = cj * bj;
          // rounded before the sum, as rounded_product(): no multiply-add contraction
#  if defined(__x86_64__)
          __asm__("" : "+x"(p));
#  else
          __asm__("" : "+w"(p));
#  endif
          sum[i][a] += p;
        }
    }
    for(std::size_t i = 0; i < M; ++i)
      for(std::size_t a = 0; a < 3; ++a) s[i][a] = sum[i][a][0], s[i][3 + a] = sum[i][a][1];
#else
    for(std::size_t i = 0; i < M; ++i)
      for(std::size_t a = 0; a < 6; ++a) s[i][a] = 0;
    for(std::size_t j = 0; j < k; ++j)
      for(std::size_t i = 0; i < M; ++i)
        for(std::size_t a = 0; a < 3; ++a) {
          const double bj = b[i][2 * (a * k + j)];
          s[i][a] += rounded_product(c[2 * j], bj);
          s[i][3 + a] += rounded_product(c[2 * j + 1], bj);
        }
#endif
    const std::size_t n = 3 * (std::min)(V - v, std::size_t(2));
    for(std::size_t i = 0; i < M; ++i)
      for(std::size_t a = 0; a < n; ++a) {
        if(Add) out[i][3 * v + a] += s[i][a];
        else out[i][3 * v + a] = s[i][a];
      }
  }
}

/// Adds the contribution of group `g` to frame `t` of the group (`xyz`: 3 V values). The
/// encoder and the decoder both compute the contributions with basis_contributions(), so both
/// get the same doubles.
inline void add_basis_contribution(const Basis_group& g, std::size_t t, std::size_t V, double* xyz)
{
  if(g.components == 0) return;
  double* const out[1] = {xyz};
  basis_contributions<1, true>(g, t, V, out);
}

/// The contributions of group `g` to its frames t, ..., t + m - 1 (1 <= m <= 4), written to
/// `out` (3 V values per frame, frame after frame), for a group with components: adding them to
/// a prediction gives the doubles of add_basis_contribution(), computed faster by reading the
/// coefficients once for the m frames.
inline void basis_contributions(const Basis_group& g, std::size_t t, std::size_t m, std::size_t V, double* out)
{
  CGAL_precondition(g.components > 0 && m >= 1 && m <= 4 && t + m <= g.frames);
  double* const frames[4] = {out, out + 3 * V, out + 6 * V, out + 9 * V};
  switch(m) {
  case 1: basis_contributions<1, false>(g, t, V, frames); break;
  case 2: basis_contributions<2, false>(g, t, V, frames); break;
  case 3: basis_contributions<3, false>(g, t, V, frames); break;
  default: basis_contributions<4, false>(g, t, V, frames); break;
  }
}

// The prediction of a vertex's coefficient level: the rounded mean of its already-coded
// neighbours' levels (0 without such a neighbour).
inline std::int32_t predicted_coefficient_level(const Vertex_adjacency& adj, const std::int32_t* levels, std::size_t k,
                                                std::size_t v, std::size_t j)
{
  const std::uint32_t* b = adj.earlier_begin(v);
  const std::uint32_t* e = adj.earlier_end_ptr(v);
  if(b == e) return 0;
  std::int64_t sum = 0;
  for(const std::uint32_t* p = b; p != e; ++p) sum += levels[std::size_t(*p) * k + j];
  const std::int64_t count = e - b;
  const std::int64_t mean = sum >= 0 ? (sum + count / 2) / count : -((-sum + count / 2) / count);
  return std::int32_t(mean);
}

// Codes the 3n levels of one basis component (axis by axis, as differences along the frames)
// with the adaptive model `m`.
inline void encode_basis_levels(Range_encoder& enc, Adaptive_integer_model& m, const std::int32_t* levels, std::size_t n)
{
  for(std::size_t a = 0; a < 3; ++a) {
    const std::int32_t* b = levels + a * n;
    for(std::size_t t = 0; t < n; ++t) enc.encode_signed(m, b[t] - (t > 0 ? b[t - 1] : 0));
  }
}

/// The size in bytes of one component's levels coded alone (the encoder's measure of its cost).
inline std::size_t basis_levels_bytes(const std::int32_t* levels, std::size_t n)
{
  Range_encoder enc(3 * n);
  Adaptive_integer_model m;
  encode_basis_levels(enc, m, levels, n);
  return enc.finish().size();
}

/// Codes one group: k, then (k > 0) the step, the bits, the basis as first differences along
/// each axis's frames, and the coefficients predicted from the earlier neighbours.
inline std::vector<std::uint8_t> encode_basis_group(const Basis_group_levels& q, const Vertex_adjacency& adj)
{
  const std::size_t V = adj.number_of_vertices(), n = q.frames, k = q.components;
  std::vector<std::uint8_t> out;
  Byte_writer w(out);
  w.write_varint(k);
  if(k == 0) return out;
  w.write_f64(q.step);
  for(std::size_t j = 0; j < k; ++j) w.write_u8(q.bits[j]);
  Range_encoder enc(V * k + 3 * n * k);
  {
    std::vector<Adaptive_integer_model> m(k);
    for(std::size_t j = 0; j < k; ++j) encode_basis_levels(enc, m[j], q.basis.data() + j * 3 * n, n);
  }
  {
    std::vector<Adaptive_integer_model> m((std::min)(k, std::size_t(basis_coefficient_models)));
    for(std::size_t v = 0; v < V; ++v)
      for(std::size_t j = 0; j < k; ++j)
        enc.encode_signed(m[(std::min)(j, m.size() - 1)],
                          q.coefficients[v * k + j] - predicted_coefficient_level(adj, q.coefficients.data(), k, v, j));
  }
  w.write_bytes(enc.finish());
  return out;
}

/// Decodes a group of `n` frames written by encode_basis_group().
inline Basis_group_levels decode_basis_group(const std::uint8_t* data, std::size_t size, const Vertex_adjacency& adj,
                                             std::size_t n)
{
  const char* what = "compressed mesh sequence: section residual_basis";
  const std::size_t V = adj.number_of_vertices();
  Byte_reader r(data, size, what);
  Basis_group_levels q;
  q.frames = n;
  q.components = std::size_t(r.read_count((std::min)(3 * n, V), "number of components"));
  const std::size_t k = q.components;
  if(k == 0) {
    if(!r.at_end()) r.fail("unexpected bytes after an empty group");
    return q;
  }
  q.step = r.read_f64();
  if(!std::isfinite(q.step) || !(q.step > 0)) r.fail("invalid coefficient step");
  q.bits.resize(k);
  for(std::size_t j = 0; j < k; ++j) {
    q.bits[j] = r.read_u8();
    if(q.bits[j] < 1 || q.bits[j] > max_basis_bits) r.fail("basis bits out of [1, 24]");
  }
  const std::size_t coded = r.remaining();
  check_work_bound(std::uint64_t(V) * k + 3 * std::uint64_t(n) * k, coded, "residual basis group");
  Range_decoder dec(r.read_bytes(coded), coded);
  q.basis.resize(3 * n * k);
  {
    std::vector<Adaptive_integer_model> m(k);
    for(std::size_t j = 0; j < k; ++j) {
      const std::int64_t limit = std::int64_t(1) << q.bits[j];
      for(std::size_t a = 0; a < 3; ++a) {
        std::int32_t* b = q.basis.data() + (j * 3 + a) * n;
        for(std::size_t t = 0; t < n; ++t) {
          const std::int64_t x = std::int64_t(t > 0 ? b[t - 1] : 0) + dec.decode_signed(m[j]);
          if(x < -limit || x > limit) {
            dec.check(what);
            throw Corrupted_stream_error(std::string(what) + ": a basis entry outside [-1, 1]");
          }
          b[t] = std::int32_t(x);
        }
      }
    }
  }
  q.coefficients.resize(V * k);
  {
    std::vector<Adaptive_integer_model> m((std::min)(k, std::size_t(basis_coefficient_models)));
    for(std::size_t v = 0; v < V; ++v) {
      for(std::size_t j = 0; j < k; ++j) {
        const std::int64_t x = std::int64_t(predicted_coefficient_level(adj, q.coefficients.data(), k, v, j))
                               + dec.decode_signed(m[(std::min)(j, m.size() - 1)]);
        if(x < -max_basis_coefficient_level || x > max_basis_coefficient_level) {
          dec.check(what);
          throw Corrupted_stream_error(std::string(what) + ": a coefficient out of range");
        }
        q.coefficients[v * k + j] = std::int32_t(x);
      }
      if(dec.failed()) dec.check(what);
    }
  }
  dec.check(what);
  return q;
}

/// Frames per group when the coded frames (F - 1 of them) are split into groups of at most
/// `max_frames`: equal groups, so that no short group pays a basis for a few frames.
inline std::size_t basis_group_frames(std::size_t coded_frames, std::size_t max_frames)
{
  const std::size_t groups = (coded_frames + max_frames - 1) / max_frames;
  return (coded_frames + groups - 1) / groups;
}

/// The section: the frames per group, then one chunk per group.
inline Section_payload write_basis_section(std::size_t group_frames, const std::vector<std::vector<std::uint8_t> >& groups)
{
  std::vector<std::uint8_t> out;
  Byte_writer w(out);
  w.write_varint(group_frames);
  return chunked_section(std::move(out), groups);
}

struct Basis_section_index
{
  std::size_t group_frames = 1;
  Chunk_index groups;

  /// the number of frames of group `g` when `coded_frames` frames are coded.
  std::size_t frames_of(std::size_t g, std::size_t coded_frames) const
  {
    const std::size_t f0 = g * group_frames;
    return (std::min)(coded_frames, f0 + group_frames) - f0;
  }
};

inline Basis_section_index read_basis_index(const std::uint8_t* data, std::size_t size, std::size_t checked_prefix,
                                            std::size_t coded_frames)
{
  Byte_reader r(data, size, "compressed mesh sequence: section residual_basis");
  Basis_section_index ix;
  ix.group_frames = std::size_t(r.read_count(max_stream_frames, "frames per group"));
  if(ix.group_frames == 0) r.fail("zero frames per group");
  const std::uint64_t G = (coded_frames + ix.group_frames - 1) / ix.group_frames;
  ix.groups = read_chunk_index(r, G, checked_prefix, "residual_basis");
  return ix;
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_RESIDUAL_CODING_TRAJECTORY_BASIS_H
