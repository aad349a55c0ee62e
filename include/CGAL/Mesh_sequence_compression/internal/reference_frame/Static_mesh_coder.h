// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Static (single-frame) triangle mesh coder, used for the reference frame of a sequence.
//
//   Static_mesh_encoding e = encode_static_mesh(xyz, V, triangles, 12);
//   // e.bytes: the stream; e.dequantized: 3V doubles, bit-identical to what the decoder returns
//   Decoded_static_mesh d = decode_static_mesh(e.bytes.data(), e.bytes.size());
//   // d.positions == e.dequantized (bitwise), d.triangles == triangles (same order, same
//   // rotation of each triple), vertex i stays vertex i.
//
// Input: V positions (x y z, vertex after vertex) and triangles as vertex index triples (the
// Mesh_sequence layout). Any triangle list is accepted (several components, boundaries,
// non-manifold edges, inconsistent orientation, isolated vertices); only triangles that
// repeat a vertex or index past V are refused (Invalid_input_error).
//
// Geometry: each axis is quantized uniformly over the bounding box of the positions with
// `bits` bits (levels 0 .. 2^bits - 1, step = (max - min) / (2^bits - 1), so the error per
// axis is at most step / 2, plus the rounding of one multiplication and one addition).
//
// Stream (version 1), all counts validated by the decoder before any allocation:
//   u8 version, u8 bits, varint V, varint F, 6 x f64 box (min xyz, max xyz; if V > 0),
//   u8 face-order mode, 4 varint lengths, then 4 range-coded streams:
//   connectivity | vertex order | face order | geometry.
//
// Connectivity: a face traversal with gates, in the spirit of Edgebreaker / cut-border
// machines. Decoded faces push their half-edges ("gates") on a stack; popping a gate whose
// edge has not been processed yet codes how many undecoded faces share that edge (1 inside a
// manifold, 0 on a boundary or when the other side is already decoded, more on non-manifold
// edges), then for each such face its orientation (1 bit, ~0 for oriented meshes) and its
// third vertex: NEW (first visit: next traversal index), or one of the decoded vertices that
// close a border edge at either end of the gate (Edgebreaker's L/R/E cases), or an escape with
// an explicit back-reference (S cases, handles, non-manifold vertices). The third-vertex symbol
// is coded in a context of the number of candidates and the decoded valences of the gate's
// two vertices. An empty stack starts a new component with a seed face (each vertex NEW or a
// back-reference), so several components and any soup are handled.
//
// Vertex order: the traversal visits vertices in its own order; the user's order is kept by
// coding, in traversal order, each vertex's original index as a delta from the previous one
// (files usually have locality, so deltas are small). Isolated vertices come last.
// Face order: the original face order, as deltas of positions in a reference order that the
// decoder can rebuild (traversal order, or faces sorted by their vertex indices: the
// encoder keeps the cheaper), plus the rotation of each triple (which vertex comes first).
//
// Geometry: in traversal order, each quantized position is predicted by the average of all
// parallelogram predictions a + b - d available from decoded faces (multi-parallelogram), or
// the average of decoded neighbours, or the previous vertex; residuals go through adaptive
// integer models, one per axis and prediction kind. All prediction arithmetic is on integers,
// so encoder and decoder agree exactly.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_STATIC_MESH_CODER_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_STATIC_MESH_CODER_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Range_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// Format version of the static mesh stream.
constexpr std::uint8_t static_mesh_format_version = 1;
/// Largest vertex / triangle count a stream may declare.
constexpr std::uint64_t static_mesh_max_vertices = std::uint64_t(1) << 28;
constexpr std::uint64_t static_mesh_max_triangles = std::uint64_t(1) << 29;

typedef std::array<std::size_t, 3> Static_mesh_triangle;

/// Uniform per-axis quantization over a box: level q of axis a is lo[a] + q * step(a).
struct Quantization_grid
{
  std::array<double, 3> lo{{0.0, 0.0, 0.0}};
  std::array<double, 3> hi{{0.0, 0.0, 0.0}};
  unsigned bits = 12;

  std::int32_t max_level() const { return static_cast<std::int32_t>((std::uint32_t(1) << bits) - 1u); }
  double step(int a) const { return (hi[a] - lo[a]) / static_cast<double>(max_level()); }

  /// nearest level of `x` on axis `a`, clamped to [0, max_level()].
  std::int32_t quantize(double x, int a) const
  {
    const double s = step(a);
    if(!(s > 0.0)) return 0;
    const double t = std::floor((x - lo[a]) / s + 0.5);
    if(!(t > 0.0)) return 0;
    if(t >= static_cast<double>(max_level())) return max_level();
    return static_cast<std::int32_t>(t);
  }
  /// position of level `q` on axis `a` (the only dequantization formula of the package).
  double dequantize(std::int32_t q, int a) const { return lo[a] + static_cast<double>(q) * step(a); }

  /// the bounding box of `V` points `xyz`, with `bits` bits per axis.
  /// \throws Invalid_input_error on a non-finite coordinate or extent, or bits outside [4, 24].
  /// With `cubic`, the box is extended to a cube (same step on every axis).
  static Quantization_grid bounding(const double* xyz, std::size_t V, unsigned bits, bool cubic = false)
  {
    if(bits < 4 || bits > 24)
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

/// Options of the static mesh coder.
struct Static_mesh_coder_options
{
  /// bits per coordinate, in [4, 24].
  unsigned bits = 12;
  /// keep the order of the faces and the first vertex of each (else the decoder returns
  /// the faces in traversal order; orientation and vertex order are kept in any case).
  bool preserve_face_order = true;
  /// one step for the three axes, from the largest extent (cubic cells, as Draco does);
  /// else one step per axis.
  bool cubic_cells = false;
};

/// Sizes of the parts of a static mesh stream, in bytes.
struct Static_mesh_coding_statistics
{
  std::size_t header = 0, connectivity = 0, vertex_order = 0, face_order = 0, geometry = 0;
  std::size_t total() const { return header + connectivity + vertex_order + face_order + geometry; }
};

/// What the encoder produces.
struct Static_mesh_encoding
{
  std::vector<std::uint8_t> bytes;     ///< the stream
  Quantization_grid grid;              ///< the quantization used
  std::vector<std::int32_t> quantized; ///< 3V levels, original vertex order
  std::vector<double> dequantized;     ///< 3V positions, original order, bit-identical to the decoder's
  Static_mesh_coding_statistics statistics;
};

/// What the decoder produces.
struct Decoded_static_mesh
{
  std::size_t number_of_vertices = 0;
  Quantization_grid grid;
  std::vector<std::int32_t> quantized;         ///< 3V levels, original order
  std::vector<double> positions;               ///< 3V dequantized positions, original order
  std::vector<Static_mesh_triangle> triangles; ///< original triangles, order and rotation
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

inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b)
{
  if(a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

inline unsigned valence_bucket(std::size_t d) { return d <= 3 ? 0u : (d >= 6 ? 3u : static_cast<unsigned>(d - 3)); }

constexpr unsigned max_candidates = 6;
constexpr unsigned symbol_new = 0;
constexpr unsigned symbol_escape = max_candidates + 1;

// Models of the connectivity stream (the same on both sides).
struct Connectivity_models
{
  std::array<Small_symbol_model<4>, 2> across; // faces across a gate: 0, 1, 2, 3 = escape
  Adaptive_integer_model across_escape;
  Adaptive_bit_model orientation;               // 0: consistent with the gate's face
  std::vector<Small_symbol_model<max_candidates + 2> > third{64};
  Adaptive_integer_model reference;             // back-references (distance to the newest vertex)
  Adaptive_bit_model seed_existing;
};

// What encoder and decoder both know during the traversal (traversal vertex indices).
class Traversal_state
{
public:
  struct Gate { std::uint32_t u, v; }; // half-edge u -> v of a decoded face
  struct Edge_state { std::uint32_t faces = 0; bool done = false; };

  Traversal_state(std::size_t V, std::size_t F) : adjacency_(V)
  {
    edges_.reserve(F * 3 / 2 + 16);
    stack_.reserve(64);
  }

  std::uint32_t number_of_vertices() const { return n_; }
  std::uint32_t new_vertex() { return n_++; }
  std::size_t valence(std::uint32_t v) const { return adjacency_[v].size(); }

  // Pops gates until one whose edge is not processed yet; marks it processed and gives the
  // number of decoded faces on it. False when the stack is empty.
  bool next_gate(Gate& g, std::uint32_t& decoded_faces_on_edge)
  {
    while(!stack_.empty()) {
      g = stack_.back();
      stack_.pop_back();
      Edge_state& e = edges_[edge_key(g.u, g.v)];
      if(e.done) continue;
      e.done = true;
      decoded_faces_on_edge = e.faces;
      return true;
    }
    return false;
  }

  // Adds the decoded face (a, b, c) (cyclic order) and pushes its unprocessed half-edges.
  void add_face(std::uint32_t a, std::uint32_t b, std::uint32_t c)
  {
    const std::uint32_t f[3] = {a, b, c};
    bool done[3];
    for(int i = 0; i < 3; ++i) {
      const std::uint32_t x = f[i], y = f[(i + 1) % 3];
      Edge_state& e = edges_[edge_key(x, y)];
      if(e.faces == 0) {
        adjacency_[x].push_back(y);
        adjacency_[y].push_back(x);
      }
      ++e.faces;
      done[i] = e.done;
    }
    // Pushed b->c, c->a, then a->b. A face entered through a gate is added as (v, u, c) or
    // (u, v, c), so a->b is the processed gate edge (skipped) and c->a, pushed last, is
    // taken next: the traversal winds around like Edgebreaker's.
    for(int i : {1, 2, 0})
      if(!done[i]) stack_.push_back(Gate{f[i], f[(i + 1) % 3]});
  }

  // Decoded vertices closing a border edge (an edge with one decoded face) at u, then at v,
  // excluding u and v themselves, without repetition; at most `max` of them.
  unsigned candidates(std::uint32_t u, std::uint32_t v, std::uint32_t* out, unsigned max) const
  {
    unsigned n = 0;
    for(std::uint32_t x : {u, v}) {
      for(std::uint32_t w : adjacency_[x]) {
        if(w == u || w == v) continue;
        auto it = edges_.find(edge_key(x, w));
        if(it == edges_.end() || it->second.faces != 1) continue;
        bool seen = false;
        for(unsigned i = 0; i < n; ++i) seen = seen || out[i] == w;
        if(seen) continue;
        out[n++] = w;
        if(n == max) return n;
      }
    }
    return n;
  }

  unsigned context(std::uint32_t u, std::uint32_t v, unsigned ncand) const
  {
    return std::min(ncand, 3u) * 16 + valence_bucket(valence(u)) * 4 + valence_bucket(valence(v));
  }

private:
  std::vector<std::vector<std::uint32_t> > adjacency_;
  std::unordered_map<std::uint64_t, Edge_state> edges_;
  std::vector<Gate> stack_;
  std::uint32_t n_ = 0;
};

// Sorted (edge key, face) list: the faces around each edge, for lookups by key.
struct Edge_face_index
{
  std::vector<std::pair<std::uint64_t, std::uint32_t> > entries;

  template <typename Faces>
  explicit Edge_face_index(const Faces& faces)
  {
    entries.reserve(3 * faces.size());
    for(std::size_t f = 0; f < faces.size(); ++f)
      for(int i = 0; i < 3; ++i)
        entries.emplace_back(edge_key(static_cast<std::uint32_t>(faces[f][i]),
                                      static_cast<std::uint32_t>(faces[f][(i + 1) % 3])),
                             static_cast<std::uint32_t>(f));
    std::sort(entries.begin(), entries.end());
  }
  std::pair<const std::pair<std::uint64_t, std::uint32_t>*, const std::pair<std::uint64_t, std::uint32_t>*>
  faces_of(std::uint64_t key) const
  {
    auto lo = std::lower_bound(entries.begin(), entries.end(), std::make_pair(key, std::uint32_t(0)));
    auto hi = lo;
    while(hi != entries.end() && hi->first == key) ++hi;
    return {entries.data() + (lo - entries.begin()), entries.data() + (hi - entries.begin())};
  }
};

inline std::int64_t floor_div(std::int64_t a, std::int64_t b) // b > 0
{
  std::int64_t q = a / b;
  if((a % b) != 0 && a < 0) --q;
  return q;
}

// Geometry prediction of traversal vertex t from the decoded levels of vertices < t.
// `faces` are the traversal faces, `vertex_faces` / `vertex_face_begin` a CSR of faces per vertex.
// Returns the prediction kind (0: >= 2 parallelograms, 1: one, 2: neighbour average, 3: previous).
inline unsigned predict_vertex(std::uint32_t t, const std::vector<std::array<std::uint32_t, 3> >& faces,
                               const std::vector<std::uint32_t>& vertex_face_begin,
                               const std::vector<std::uint32_t>& vertex_faces,
                               const Edge_face_index& edge_faces, const std::vector<std::int32_t>& q,
                               std::int32_t max_level, std::int32_t pred[3])
{
  std::int64_t sum[3] = {0, 0, 0};
  std::int64_t n = 0;
  const std::uint32_t fb = vertex_face_begin[t], fe = vertex_face_begin[t + 1];
  for(std::uint32_t k = fb; k < fe; ++k) {
    const std::uint32_t f = vertex_faces[k];
    const std::array<std::uint32_t, 3>& tr = faces[f];
    const int i = tr[0] == t ? 0 : (tr[1] == t ? 1 : 2);
    const std::uint32_t a = tr[(i + 1) % 3], b = tr[(i + 2) % 3];
    if(a >= t || b >= t) continue;
    auto range = edge_faces.faces_of(edge_key(a, b));
    for(auto it = range.first; it != range.second; ++it) {
      if(it->second == f) continue;
      const std::array<std::uint32_t, 3>& g = faces[it->second];
      std::uint32_t d = g[0];
      for(int j = 0; j < 3; ++j)
        if(g[j] != a && g[j] != b) d = g[j];
      if(d >= t) continue;
      for(int c = 0; c < 3; ++c)
        sum[c] += std::int64_t(q[3 * a + c]) + q[3 * b + c] - q[3 * d + c];
      ++n;
    }
  }
  unsigned kind = 0;
  if(n == 0) {
    for(std::uint32_t k = fb; k < fe; ++k) {
      const std::array<std::uint32_t, 3>& tr = faces[vertex_faces[k]];
      for(int j = 0; j < 3; ++j)
        if(tr[j] < t) {
          for(int c = 0; c < 3; ++c) sum[c] += q[3 * tr[j] + c];
          ++n;
        }
    }
    kind = 2;
    if(n == 0) {
      kind = 3;
      for(int c = 0; c < 3; ++c) pred[c] = t > 0 ? q[3 * (t - 1) + c] : (max_level + 1) / 2;
      return kind;
    }
  } else if(n == 1) kind = 1;
  for(int c = 0; c < 3; ++c) {
    std::int64_t p = floor_div(2 * sum[c] + n, 2 * n);
    pred[c] = static_cast<std::int32_t>(std::min<std::int64_t>(std::max<std::int64_t>(p, 0), max_level));
  }
  return kind;
}

// CSR of the faces around each vertex.
inline void build_vertex_faces(std::size_t V, const std::vector<std::array<std::uint32_t, 3> >& faces,
                               std::vector<std::uint32_t>& begin, std::vector<std::uint32_t>& list)
{
  begin.assign(V + 1, 0);
  for(const auto& f : faces)
    for(int i = 0; i < 3; ++i) ++begin[f[i] + 1];
  for(std::size_t v = 0; v < V; ++v) begin[v + 1] += begin[v];
  list.resize(3 * faces.size());
  std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
  for(std::size_t f = 0; f < faces.size(); ++f)
    for(int i = 0; i < 3; ++i) list[fill[faces[f][i]]++] = static_cast<std::uint32_t>(f);
}

struct Face_order_models
{
  Adaptive_integer_model delta;
  std::array<Small_symbol_model<3>, 3> rotation; // context: previous rotation rank
};

inline unsigned rank_in_triple(std::size_t x, const std::array<std::size_t, 3>& t)
{
  unsigned r = 0;
  for(int i = 0; i < 3; ++i) r += t[i] < x;
  return r;
}

// Codes the original face order relative to a reference order (ref[k] = original face at
// position k) and each face's rotation. `ref_faces[k]` is the reference face k in original
// vertex indices and original cyclic order.
inline std::vector<std::uint8_t> encode_face_order(const std::vector<std::uint32_t>& ref,
                                                   const std::vector<Static_mesh_triangle>& ref_faces,
                                                   const std::vector<Static_mesh_triangle>& triangles)
{
  const std::size_t F = triangles.size();
  std::vector<std::uint32_t> position(F);
  for(std::size_t k = 0; k < F; ++k) position[ref[k]] = static_cast<std::uint32_t>(k);
  Range_encoder enc(F / 2 + 16);
  Face_order_models m;
  std::int64_t prev = -1;
  unsigned prev_rank = 0;
  for(std::size_t i = 0; i < F; ++i) {
    const std::int64_t p = position[i];
    enc.encode_signed(m.delta, static_cast<std::int32_t>(p - (prev + 1)));
    prev = p;
    const unsigned r = rank_in_triple(triangles[i][0], ref_faces[p]);
    enc.encode_symbol(m.rotation[prev_rank], r);
    prev_rank = r;
  }
  return enc.finish();
}

// Face order, mode 2: each original face by its first vertex x (one of the previous face's
// vertices, or a delta from the previous first vertex) and its index among the not yet used
// faces whose rotation starts at x, listed by their second vertex. This codes the rotation
// too and follows files that list faces vertex by vertex or strip by strip.
struct Corner_lists
{
  std::vector<std::uint32_t> begin;                      // CSR over vertices
  std::vector<std::pair<std::uint32_t, std::uint8_t> > entries; // (reference face, rotation)

  Corner_lists(std::size_t V, const std::vector<Static_mesh_triangle>& ref_faces)
  {
    begin.assign(V + 1, 0);
    for(const auto& f : ref_faces)
      for(int i = 0; i < 3; ++i) ++begin[f[i] + 1];
    for(std::size_t v = 0; v < V; ++v) begin[v + 1] += begin[v];
    entries.resize(3 * ref_faces.size());
    std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
    for(std::size_t k = 0; k < ref_faces.size(); ++k)
      for(int i = 0; i < 3; ++i)
        entries[fill[ref_faces[k][i]]++] = {static_cast<std::uint32_t>(k), static_cast<std::uint8_t>(i)};
    for(std::size_t v = 0; v < V; ++v)
      std::sort(entries.begin() + begin[v], entries.begin() + begin[v + 1],
                [&](const std::pair<std::uint32_t, std::uint8_t>& a, const std::pair<std::uint32_t, std::uint8_t>& b) {
                  const std::size_t na = ref_faces[a.first][(a.second + 1) % 3], nb = ref_faces[b.first][(b.second + 1) % 3];
                  return na != nb ? na < nb : a.first < b.first;
                });
  }
};

struct Corner_order_models
{
  Small_symbol_model<4> first;   // 0..2: vertex of the previous face, 3: delta
  Adaptive_integer_model delta;
  std::array<Adaptive_integer_model, 4> index;
};

inline std::vector<std::uint8_t> encode_face_order_by_corners(std::size_t V, const std::vector<std::uint32_t>& ref,
                                                              const std::vector<Static_mesh_triangle>& ref_faces,
                                                              const std::vector<Static_mesh_triangle>& triangles)
{
  const std::size_t F = triangles.size();
  std::vector<std::uint32_t> position(F);
  for(std::size_t k = 0; k < F; ++k) position[ref[k]] = static_cast<std::uint32_t>(k);
  const Corner_lists cl(V, ref_faces);
  std::vector<char> used(F, 0);
  Range_encoder enc(F + 16);
  Corner_order_models m;
  Static_mesh_triangle prev{{0, 0, 0}};
  unsigned prev_symbol = 3;
  for(std::size_t i = 0; i < F; ++i) {
    const std::size_t x = triangles[i][0];
    unsigned sym = 3;
    for(unsigned j = 0; j < 3 && i > 0; ++j)
      if(prev[j] == x) { sym = j; break; }
    enc.encode_symbol(m.first, sym);
    if(sym == 3) enc.encode_signed(m.delta, static_cast<std::int32_t>(std::int64_t(x) - std::int64_t(prev[0])));
    const std::uint32_t k = position[i];
    std::uint32_t idx = 0;
    for(std::uint32_t e = cl.begin[x]; e < cl.begin[x + 1]; ++e) {
      if(used[cl.entries[e].first]) continue;
      if(cl.entries[e].first == k && ref_faces[k][cl.entries[e].second] == x) break;
      ++idx;
    }
    enc.encode_unsigned(m.index[std::min(prev_symbol, 3u)], idx);
    prev_symbol = sym;
    used[k] = 1;
    prev = triangles[i];
  }
  return enc.finish();
}

inline void decode_face_order_by_corners(std::size_t V, const std::vector<Static_mesh_triangle>& ref_faces,
                                         Range_decoder& dec, std::vector<Static_mesh_triangle>& out)
{
  const std::size_t F = ref_faces.size();
  const Corner_lists cl(V, ref_faces);
  std::vector<char> used(F, 0);
  Corner_order_models m;
  Static_mesh_triangle prev{{0, 0, 0}};
  unsigned prev_symbol = 3;
  auto fail = [&](const char* what) {
    dec.check("static mesh face order");
    throw Corrupted_stream_error(std::string("static mesh face order: ") + what);
  };
  for(std::size_t i = 0; i < F; ++i) {
    const unsigned sym = dec.decode_symbol(m.first);
    std::int64_t x;
    if(sym < 3) {
      if(i == 0) fail("no previous face");
      x = static_cast<std::int64_t>(prev[sym]);
    } else x = static_cast<std::int64_t>(prev[0]) + dec.decode_signed(m.delta);
    if(x < 0 || x >= static_cast<std::int64_t>(V)) fail("vertex out of range");
    std::uint32_t idx = dec.decode_unsigned(m.index[std::min(prev_symbol, 3u)]);
    prev_symbol = sym;
    std::uint32_t e = cl.begin[x];
    for(; e < cl.begin[x + 1]; ++e) {
      if(used[cl.entries[e].first]) continue;
      if(idx == 0) break;
      --idx;
    }
    if(e == cl.begin[x + 1]) fail("invalid face index");
    const std::uint32_t k = cl.entries[e].first;
    const unsigned r = cl.entries[e].second;
    used[k] = 1;
    const Static_mesh_triangle& rf = ref_faces[k];
    out[i] = {{rf[r], rf[(r + 1) % 3], rf[(r + 2) % 3]}};
    prev = out[i];
  }
}

} // namespace static_mesh_coder_impl

/// Encodes a triangle mesh (see the file comment). `xyz` holds 3V coordinates.
/// \throws Invalid_input_error on a triangle with an index >= V or a repeated vertex, on a
/// non-finite coordinate, on more than 2^28 vertices or 2^29 triangles, or bits outside [4, 24].
inline Static_mesh_encoding encode_static_mesh(const double* xyz, std::size_t V,
                                               const std::vector<Static_mesh_triangle>& triangles,
                                               const Static_mesh_coder_options& options)
{
  using namespace static_mesh_coder_impl;
  const unsigned bits = options.bits;
  const std::size_t F = triangles.size();
  if(V > static_mesh_max_vertices || F > static_mesh_max_triangles)
    throw Invalid_input_error("static mesh coder: too many vertices or triangles");
  for(std::size_t f = 0; f < F; ++f) {
    const Static_mesh_triangle& t = triangles[f];
    if(t[0] >= V || t[1] >= V || t[2] >= V)
      throw Invalid_input_error("static mesh coder: triangle " + std::to_string(f) + " refers to a vertex >= "
                                + std::to_string(V));
    if(t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      throw Invalid_input_error("static mesh coder: triangle " + std::to_string(f) + " repeats a vertex");
  }

  Static_mesh_encoding out;
  out.grid = Quantization_grid::bounding(xyz, V, bits, options.cubic_cells);
  out.quantized.resize(3 * V);
  out.dequantized.resize(3 * V);
  for(std::size_t i = 0; i < 3 * V; ++i) {
    const int a = static_cast<int>(i % 3);
    out.quantized[i] = out.grid.quantize(xyz[i], a);
    out.dequantized[i] = out.grid.dequantize(out.quantized[i], a);
  }

  // ---- connectivity
  const Edge_face_index original_edges(triangles);
  std::vector<std::int64_t> trav(V, -1);        // original vertex -> traversal index
  std::vector<std::uint32_t> orig;              // traversal index -> original vertex
  orig.reserve(V);
  std::vector<std::uint32_t> face_sequence;     // traversal position -> original face
  face_sequence.reserve(F);
  std::vector<std::array<std::uint32_t, 3> > tfaces; // traversal faces (traversal indices)
  tfaces.reserve(F);
  std::vector<char> face_done(F, 0);
  Traversal_state st(V, F);
  Connectivity_models cm;
  Range_encoder cenc(F / 2 + 16);
  std::size_t next_seed = 0;
  std::uint32_t cand[max_candidates];

  auto visit = [&](std::size_t ov) {
    const std::uint32_t t = st.new_vertex();
    trav[ov] = t;
    orig.push_back(static_cast<std::uint32_t>(ov));
    return t;
  };
  auto add = [&](std::uint32_t f, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    face_done[f] = 1;
    st.add_face(a, b, c);
    tfaces.push_back({{a, b, c}});
    face_sequence.push_back(f);
  };

  while(face_sequence.size() < F) {
    Traversal_state::Gate g;
    std::uint32_t on_edge = 0;
    if(st.next_gate(g, on_edge)) {
      const std::size_t ou = orig[g.u], ov = orig[g.v];
      std::vector<std::uint32_t> across;
      auto range = original_edges.faces_of(edge_key(static_cast<std::uint32_t>(ou), static_cast<std::uint32_t>(ov)));
      for(auto it = range.first; it != range.second; ++it)
        if(!face_done[it->second]) across.push_back(it->second);
      const std::size_t k = across.size();
      cenc.encode_symbol(cm.across[on_edge >= 2 ? 1 : 0], static_cast<unsigned>(std::min<std::size_t>(k, 3)));
      if(k >= 3) cenc.encode_unsigned(cm.across_escape, static_cast<std::uint32_t>(k - 3));
      for(std::uint32_t f : across) {
        const Static_mesh_triangle& tr = triangles[f];
        int iu = 0;
        while(tr[iu] != ou) ++iu;
        const bool consistent = tr[(iu + 2) % 3] == ov; // the face has v -> u
        const std::size_t oc = consistent ? tr[(iu + 1) % 3] : tr[(iu + 2) % 3];
        cenc.encode_bit(cm.orientation, consistent ? 0u : 1u);
        const unsigned nc = st.candidates(g.u, g.v, cand, max_candidates);
        Small_symbol_model<max_candidates + 2>& model = cm.third[st.context(g.u, g.v, nc)];
        std::uint32_t c;
        if(trav[oc] < 0) {
          cenc.encode_symbol(model, symbol_new);
          c = visit(oc);
        } else {
          c = static_cast<std::uint32_t>(trav[oc]);
          unsigned idx = nc;
          for(unsigned i = 0; i < nc; ++i)
            if(cand[i] == c) { idx = i; break; }
          if(idx < nc) cenc.encode_symbol(model, 1 + idx);
          else {
            cenc.encode_symbol(model, symbol_escape);
            cenc.encode_unsigned(cm.reference, st.number_of_vertices() - 1 - c);
          }
        }
        if(consistent) add(f, g.v, g.u, c);
        else add(f, g.u, g.v, c);
      }
    } else {
      while(face_done[next_seed]) ++next_seed;
      const std::uint32_t f = static_cast<std::uint32_t>(next_seed);
      std::uint32_t t3[3];
      for(int i = 0; i < 3; ++i) {
        const std::size_t ov = triangles[f][i];
        if(trav[ov] < 0) {
          cenc.encode_bit(cm.seed_existing, 0);
          t3[i] = visit(ov);
        } else {
          cenc.encode_bit(cm.seed_existing, 1);
          t3[i] = static_cast<std::uint32_t>(trav[ov]);
          cenc.encode_unsigned(cm.reference, st.number_of_vertices() - 1 - t3[i]);
        }
      }
      add(f, t3[0], t3[1], t3[2]);
    }
  }
  const std::vector<std::uint8_t> connectivity = cenc.finish();
  for(std::size_t v = 0; v < V; ++v) // isolated vertices last, in their order
    if(trav[v] < 0) visit(v);

  // ---- vertex order
  std::vector<std::uint8_t> vertex_order;
  {
    Range_encoder enc(V / 2 + 16);
    Adaptive_integer_model m;
    std::int64_t prev = -1;
    for(std::size_t t = 0; t < V; ++t) {
      enc.encode_signed(m, static_cast<std::int32_t>(std::int64_t(orig[t]) - (prev + 1)));
      prev = orig[t];
    }
    vertex_order = enc.finish();
  }

  // ---- face order: the cheaper of two reference orders
  std::vector<Static_mesh_triangle> ref_faces(F);
  for(std::size_t k = 0; k < F; ++k)
    for(int i = 0; i < 3; ++i) ref_faces[k][i] = orig[tfaces[k][i]];
  std::vector<std::uint8_t> face_order = encode_face_order(face_sequence, ref_faces, triangles);
  std::uint8_t face_order_mode = 0;
  {
    std::vector<std::uint32_t> perm(F);
    for(std::size_t k = 0; k < F; ++k) perm[k] = static_cast<std::uint32_t>(k);
    std::vector<std::array<std::size_t, 3> > keys(F);
    for(std::size_t k = 0; k < F; ++k) {
      keys[k] = ref_faces[k];
      std::sort(keys[k].begin(), keys[k].end());
    }
    std::stable_sort(perm.begin(), perm.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
    std::vector<std::uint32_t> ref(F);
    std::vector<Static_mesh_triangle> sorted_faces(F);
    for(std::size_t k = 0; k < F; ++k) {
      ref[k] = face_sequence[perm[k]];
      sorted_faces[k] = ref_faces[perm[k]];
    }
    std::vector<std::uint8_t> alt = encode_face_order(ref, sorted_faces, triangles);
    if(alt.size() < face_order.size()) {
      face_order.swap(alt);
      face_order_mode = 1;
    }
    alt = encode_face_order_by_corners(V, face_sequence, ref_faces, triangles);
    if(alt.size() < face_order.size()) {
      face_order.swap(alt);
      face_order_mode = 2;
    }
  }
  if(!options.preserve_face_order) {
    face_order.clear();
    face_order_mode = 3;
  }

  // ---- geometry, in traversal order
  std::vector<std::uint8_t> geometry;
  {
    std::vector<std::int32_t> q(3 * V);
    for(std::size_t t = 0; t < V; ++t)
      for(int c = 0; c < 3; ++c) q[3 * t + c] = out.quantized[3 * orig[t] + c];
    std::vector<std::uint32_t> vf_begin, vf;
    build_vertex_faces(V, tfaces, vf_begin, vf);
    const Edge_face_index tedges(tfaces);
    Range_encoder enc(2 * V + 16);
    std::array<std::array<Adaptive_integer_model, 3>, 4> models;
    for(std::uint32_t t = 0; t < V; ++t) {
      std::int32_t pred[3];
      const unsigned kind = predict_vertex(t, tfaces, vf_begin, vf, tedges, q, out.grid.max_level(), pred);
      for(int c = 0; c < 3; ++c) enc.encode_signed(models[kind][c], q[3 * t + c] - pred[c]);
    }
    geometry = enc.finish();
  }

  // ---- assemble
  Byte_writer w(out.bytes);
  w.write_u8(static_mesh_format_version);
  w.write_u8(static_cast<std::uint8_t>(bits));
  w.write_varint(V);
  w.write_varint(F);
  if(V > 0) {
    for(int a = 0; a < 3; ++a) w.write_f64(out.grid.lo[a]);
    for(int a = 0; a < 3; ++a) w.write_f64(out.grid.hi[a]);
  }
  w.write_u8(face_order_mode);
  w.write_varint(connectivity.size());
  w.write_varint(vertex_order.size());
  w.write_varint(face_order.size());
  w.write_varint(geometry.size());
  out.statistics.header = out.bytes.size();
  out.statistics.connectivity = connectivity.size();
  out.statistics.vertex_order = vertex_order.size();
  out.statistics.face_order = face_order.size();
  out.statistics.geometry = geometry.size();
  w.write_bytes(connectivity);
  w.write_bytes(vertex_order);
  w.write_bytes(face_order);
  w.write_bytes(geometry);
  return out;
}

/// Encodes a triangle mesh at `bits` bits per coordinate (per-axis box, face order kept).
inline Static_mesh_encoding encode_static_mesh(const double* xyz, std::size_t V,
                                               const std::vector<Static_mesh_triangle>& triangles,
                                               unsigned bits = 12)
{
  Static_mesh_coder_options o;
  o.bits = bits;
  return encode_static_mesh(xyz, V, triangles, o);
}

/// Encodes a mesh given as a vector of 3V coordinates.
inline Static_mesh_encoding encode_static_mesh(const std::vector<double>& xyz,
                                               const std::vector<Static_mesh_triangle>& triangles,
                                               unsigned bits = 12)
{
  return encode_static_mesh(xyz.data(), xyz.size() / 3, triangles, bits);
}

/// Decodes a stream of encode_static_mesh().
/// \throws Corrupted_stream_error on any inconsistency (truncation, bad counts, invalid
/// references, trailing bytes); never allocates more than what the stream length justifies.
inline Decoded_static_mesh decode_static_mesh(const std::uint8_t* data, std::size_t size)
{
  using namespace static_mesh_coder_impl;
  Byte_reader r(data, size, "static mesh stream");
  Decoded_static_mesh out;
  const std::uint8_t version = r.read_u8();
  if(version != static_mesh_format_version)
    r.fail("unsupported format version " + std::to_string(version));
  const unsigned bits = r.read_u8();
  if(bits < 4 || bits > 24) r.fail("quantization bits " + std::to_string(bits) + " outside [4, 24]");
  const std::size_t V = static_cast<std::size_t>(r.read_count(static_mesh_max_vertices, "vertex count"));
  const std::size_t F = static_cast<std::size_t>(r.read_count(static_mesh_max_triangles, "triangle count"));
  out.grid.bits = bits;
  if(V > 0) {
    for(int a = 0; a < 3; ++a) out.grid.lo[a] = r.read_f64();
    for(int a = 0; a < 3; ++a) out.grid.hi[a] = r.read_f64();
    for(int a = 0; a < 3; ++a)
      if(!std::isfinite(out.grid.lo[a]) || !std::isfinite(out.grid.hi[a]) || !(out.grid.hi[a] >= out.grid.lo[a])
         || !std::isfinite(out.grid.hi[a] - out.grid.lo[a]))
        r.fail("invalid bounding box");
  }
  if(F > 0 && V < 3) r.fail("triangles with fewer than 3 vertices");
  const std::uint8_t face_order_mode = r.read_u8();
  if(face_order_mode > 3) r.fail("unknown face order mode");
  std::size_t len[4];
  for(int i = 0; i < 4; ++i) len[i] = static_cast<std::size_t>(r.read_count(r.size(), "stream length"));
  std::size_t total = 0;
  for(int i = 0; i < 4; ++i) total += len[i];
  if(total != r.remaining()) r.fail("stream lengths do not add up to the buffer size");
  // Every vertex and face costs at least 0.0014 bit in its stream (no adaptive symbol reaches
  // a probability above 1 - 32/32768): bounds V and F by the stream sizes before allocating.
  if(V > 2048 * len[3] + 1024) r.fail("vertex count too large for the geometry stream");
  if(F > 8192 * (face_order_mode == 3 ? len[0] : len[2]) + 1024 || F > 3 * (V + 1) * (V + 1))
    r.fail("triangle count too large for the stream");
  if(face_order_mode == 3 && len[2] != 0) r.fail("unexpected face order stream");
  const std::uint8_t* conn_data = r.read_bytes(len[0]);
  const std::uint8_t* vorder_data = r.read_bytes(len[1]);
  const std::uint8_t* forder_data = r.read_bytes(len[2]);
  const std::uint8_t* geom_data = r.read_bytes(len[3]);

  // ---- connectivity
  std::vector<std::array<std::uint32_t, 3> > tfaces;
  tfaces.reserve(F);
  Traversal_state st(V, F);
  {
    Connectivity_models cm;
    Range_decoder dec(conn_data, len[0]);
    std::uint32_t cand[max_candidates];
    auto fail = [&](const char* what) {
      dec.check("static mesh connectivity");
      throw Corrupted_stream_error(std::string("static mesh connectivity: ") + what);
    };
    auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      st.add_face(a, b, c);
      tfaces.push_back({{a, b, c}});
    };
    auto new_vertex = [&]() {
      if(st.number_of_vertices() >= V) fail("more vertices than declared");
      return st.new_vertex();
    };
    auto reference = [&]() {
      const std::uint32_t d = dec.decode_unsigned(cm.reference);
      if(d >= st.number_of_vertices()) fail("invalid vertex reference");
      return st.number_of_vertices() - 1 - d;
    };
    while(tfaces.size() < F) {
      if(dec.failed()) fail("stream ended early");
      Traversal_state::Gate g;
      std::uint32_t on_edge = 0;
      if(st.next_gate(g, on_edge)) {
        std::size_t k = dec.decode_symbol(cm.across[on_edge >= 2 ? 1 : 0]);
        if(k == 3) k += dec.decode_unsigned(cm.across_escape);
        if(k > F - tfaces.size()) fail("more faces than declared");
        for(std::size_t j = 0; j < k; ++j) {
          const bool consistent = dec.decode_bit(cm.orientation) == 0;
          const unsigned nc = st.candidates(g.u, g.v, cand, max_candidates);
          const unsigned s = dec.decode_symbol(cm.third[st.context(g.u, g.v, nc)]);
          std::uint32_t c;
          if(s == symbol_new) c = new_vertex();
          else if(s == symbol_escape) {
            c = reference();
            if(c == g.u || c == g.v) fail("degenerate face");
          } else {
            if(s - 1 >= nc) fail("invalid candidate");
            c = cand[s - 1];
          }
          if(consistent) add(g.v, g.u, c);
          else add(g.u, g.v, c);
        }
      } else {
        std::uint32_t t3[3];
        for(int i = 0; i < 3; ++i)
          t3[i] = dec.decode_bit(cm.seed_existing) ? reference() : new_vertex();
        if(t3[0] == t3[1] || t3[1] == t3[2] || t3[0] == t3[2]) fail("degenerate seed face");
        add(t3[0], t3[1], t3[2]);
      }
    }
    dec.check("static mesh connectivity");
  }
  while(st.number_of_vertices() < V) st.new_vertex(); // isolated vertices

  // ---- vertex order
  std::vector<std::uint32_t> orig(V);
  {
    Range_decoder dec(vorder_data, len[1]);
    Adaptive_integer_model m;
    std::vector<char> used(V, 0);
    std::int64_t prev = -1;
    for(std::size_t t = 0; t < V; ++t) {
      const std::int64_t o = prev + 1 + dec.decode_signed(m);
      if(o < 0 || o >= static_cast<std::int64_t>(V) || used[o]) {
        dec.check("static mesh vertex order");
        throw Corrupted_stream_error("static mesh vertex order: not a permutation");
      }
      used[o] = 1;
      orig[t] = static_cast<std::uint32_t>(o);
      prev = o;
    }
    dec.check("static mesh vertex order");
  }

  // ---- face order
  out.triangles.resize(F);
  {
    std::vector<Static_mesh_triangle> ref_faces(F);
    for(std::size_t k = 0; k < F; ++k)
      for(int i = 0; i < 3; ++i) ref_faces[k][i] = orig[tfaces[k][i]];
    if(face_order_mode == 3) {
      out.triangles = ref_faces;
    } else if(face_order_mode == 2) {
      Range_decoder dec(forder_data, len[2]);
      decode_face_order_by_corners(V, ref_faces, dec, out.triangles);
      dec.check("static mesh face order");
    } else {
    if(face_order_mode == 1) {
      std::vector<std::uint32_t> perm(F);
      for(std::size_t k = 0; k < F; ++k) perm[k] = static_cast<std::uint32_t>(k);
      std::vector<std::array<std::size_t, 3> > keys(F);
      for(std::size_t k = 0; k < F; ++k) {
        keys[k] = ref_faces[k];
        std::sort(keys[k].begin(), keys[k].end());
      }
      std::stable_sort(perm.begin(), perm.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
      std::vector<Static_mesh_triangle> sorted_faces(F);
      for(std::size_t k = 0; k < F; ++k) sorted_faces[k] = ref_faces[perm[k]];
      ref_faces.swap(sorted_faces);
    }
    Range_decoder dec(forder_data, len[2]);
    Face_order_models m;
    std::vector<char> used(F, 0);
    std::int64_t prev = -1;
    unsigned prev_rank = 0;
    for(std::size_t i = 0; i < F; ++i) {
      const std::int64_t p = prev + 1 + dec.decode_signed(m.delta);
      if(p < 0 || p >= static_cast<std::int64_t>(F) || used[p]) {
        dec.check("static mesh face order");
        throw Corrupted_stream_error("static mesh face order: not a permutation");
      }
      used[p] = 1;
      prev = p;
      const unsigned rank = dec.decode_symbol(m.rotation[prev_rank]);
      prev_rank = rank;
      const Static_mesh_triangle& rf = ref_faces[p];
      int first = 0;
      while(first < 2 && rank_in_triple(rf[first], rf) != rank) ++first;
      out.triangles[i] = {{rf[first], rf[(first + 1) % 3], rf[(first + 2) % 3]}};
    }
    dec.check("static mesh face order");
    }
  }

  // ---- geometry
  out.number_of_vertices = V;
  out.quantized.resize(3 * V);
  out.positions.resize(3 * V);
  {
    std::vector<std::int32_t> q(3 * V);
    std::vector<std::uint32_t> vf_begin, vf;
    build_vertex_faces(V, tfaces, vf_begin, vf);
    const Edge_face_index tedges(tfaces);
    Range_decoder dec(geom_data, len[3]);
    std::array<std::array<Adaptive_integer_model, 3>, 4> models;
    const std::int64_t max_level = out.grid.max_level();
    for(std::uint32_t t = 0; t < V; ++t) {
      std::int32_t pred[3];
      const unsigned kind = predict_vertex(t, tfaces, vf_begin, vf, tedges, q, out.grid.max_level(), pred);
      for(int c = 0; c < 3; ++c) {
        const std::int64_t v = std::int64_t(pred[c]) + dec.decode_signed(models[kind][c]);
        if(v < 0 || v > max_level) {
          dec.check("static mesh geometry");
          throw Corrupted_stream_error("static mesh geometry: level out of range");
        }
        q[3 * t + c] = static_cast<std::int32_t>(v);
      }
    }
    dec.check("static mesh geometry");
    for(std::size_t t = 0; t < V; ++t)
      for(int c = 0; c < 3; ++c) {
        out.quantized[3 * orig[t] + c] = q[3 * t + c];
        out.positions[3 * orig[t] + c] = out.grid.dequantize(q[3 * t + c], c);
      }
  }
  return out;
}

/// Decodes a stream held in a vector.
inline Decoded_static_mesh decode_static_mesh(const std::vector<std::uint8_t>& bytes)
{
  return decode_static_mesh(bytes.data(), bytes.size());
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_STATIC_MESH_CODER_H
