// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Face order of the static mesh coder: the original order of the faces and the rotation of
// each triple (which vertex comes first), coded against reference faces the decoder already
// has. Three codings, the encoder keeps the cheapest (files list faces in many ways); or
// none when the caller does not need the order.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_FACE_ORDER_CODING_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_FACE_ORDER_CODING_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Range_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/mesh_indexing.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {
namespace static_mesh_coder_impl {

// The face order mode byte of the stream.
enum Face_order_mode : std::uint8_t {
  face_order_in_traversal = 0, // positions in traversal order, then the rotation rank
  face_order_in_sorted = 1,    // positions among faces sorted by their vertices, then the rank
  face_order_by_corners = 2,   // first vertex, then index among the faces around it
  face_order_not_kept = 3      // the decoder returns the faces in traversal order
};

/// The traversal faces in original vertex indices (the reference faces of both sides).
inline std::vector<Static_mesh_triangle> reference_faces(const std::vector<Traversal_face>& faces,
                                                         const std::vector<std::uint32_t>& original_vertex)
{
  std::vector<Static_mesh_triangle> out(faces.size());
  for(std::size_t k = 0; k < faces.size(); ++k)
    for(int i = 0; i < 3; ++i) out[k][i] = original_vertex[faces[k][i]];
  return out;
}

/// `v` listed in the order `perm` (out[k] = v[perm[k]]).
template <typename T>
std::vector<T> permuted(const std::vector<T>& v, const std::vector<std::uint32_t>& perm)
{
  std::vector<T> out(perm.size());
  for(std::size_t k = 0; k < perm.size(); ++k) out[k] = v[perm[k]];
  return out;
}

// ---- modes 0 and 1: position deltas in a reference order, and rotation ranks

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
inline std::vector<std::uint8_t> encode_face_order_by_positions(const std::vector<std::uint32_t>& ref,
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

inline void decode_face_order_by_positions(const std::vector<Static_mesh_triangle>& ref_faces, Range_decoder& dec,
                                           std::vector<Static_mesh_triangle>& out)
{
  const std::size_t F = ref_faces.size();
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
    out[i] = {{rf[first], rf[(first + 1) % 3], rf[(first + 2) % 3]}};
  }
}

// ---- mode 2: each original face by its first vertex x (one of the previous face's
// vertices, or a delta from the previous first vertex) and its index among the not yet used
// faces whose rotation starts at x, listed by their second vertex. This codes the rotation
// too and follows files that list faces vertex by vertex or strip by strip.

struct Corner_lists
{
  typedef std::pair<std::uint32_t, std::uint8_t> Corner; // (reference face, rotation)
  std::vector<std::uint32_t> begin;                      // CSR over vertices
  std::vector<Corner> entries;

  Corner_lists(std::size_t V, const std::vector<Static_mesh_triangle>& ref_faces)
    : begin(corner_offsets(V, ref_faces)), entries(3 * ref_faces.size())
  {
    std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
    for(std::size_t k = 0; k < ref_faces.size(); ++k)
      for(int i = 0; i < 3; ++i)
        entries[fill[ref_faces[k][i]]++] = {static_cast<std::uint32_t>(k), static_cast<std::uint8_t>(i)};
    auto second_vertex = [&](const Corner& c) { return ref_faces[c.first][(c.second + 1) % 3]; };
    for(std::size_t v = 0; v < V; ++v)
      std::sort(entries.begin() + begin[v], entries.begin() + begin[v + 1], [&](const Corner& a, const Corner& b) {
        const std::size_t na = second_vertex(a), nb = second_vertex(b);
        return na != nb ? na < nb : a.first < b.first;
      });
  }
};

struct Corner_order_models
{
  Small_symbol_model<4> first; // 0..2: vertex of the previous face, 3: delta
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

// ---- the choice of mode

/// Codes the order and rotation of `triangles`, whose traversal visited the original faces
/// `original_face` as `ref_faces`, with the cheapest mode (0, 1 or 2), stored in `mode`.
inline std::vector<std::uint8_t> encode_face_order(std::size_t V, const std::vector<std::uint32_t>& original_face,
                                                   const std::vector<Static_mesh_triangle>& ref_faces,
                                                   const std::vector<Static_mesh_triangle>& triangles,
                                                   std::uint8_t& mode)
{
  std::vector<std::uint8_t> best = encode_face_order_by_positions(original_face, ref_faces, triangles);
  mode = face_order_in_traversal;
  auto keep_if_smaller = [&](std::vector<std::uint8_t> alt, Face_order_mode m) {
    if(alt.size() < best.size()) {
      best.swap(alt);
      mode = m;
    }
  };
  const std::vector<std::uint32_t> perm = order_by_sorted_vertices(ref_faces);
  keep_if_smaller(encode_face_order_by_positions(permuted(original_face, perm), permuted(ref_faces, perm), triangles),
                  face_order_in_sorted);
  keep_if_smaller(encode_face_order_by_corners(V, original_face, ref_faces, triangles), face_order_by_corners);
  return best;
}

/// The original triangles from the face order stream of `mode` and the reference faces.
/// \throws Corrupted_stream_error on any inconsistency of the stream.
inline std::vector<Static_mesh_triangle> decode_face_order(std::uint8_t mode, std::size_t V,
                                                           std::vector<Static_mesh_triangle> ref_faces,
                                                           const std::uint8_t* data, std::size_t size)
{
  if(mode == face_order_not_kept) return ref_faces;
  std::vector<Static_mesh_triangle> out(ref_faces.size());
  Range_decoder dec(data, size);
  if(mode == face_order_by_corners) decode_face_order_by_corners(V, ref_faces, dec, out);
  else {
    if(mode == face_order_in_sorted) ref_faces = permuted(ref_faces, order_by_sorted_vertices(ref_faces));
    decode_face_order_by_positions(ref_faces, dec, out);
  }
  dec.check("static mesh face order");
  return out;
}

} // namespace static_mesh_coder_impl
} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_FACE_ORDER_CODING_H
