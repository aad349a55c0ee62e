// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Connectivity of the static mesh coder: a face traversal with gates, Edgebreaker-like (see
// the Codec manual, section "The reference-frame coder"). The encoder walks the original
// triangles and also gives the traversal's vertex and face orders, in which the other parts
// are coded; the decoder rebuilds the traversal faces from the stream alone.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_CONNECTIVITY_CODING_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_CONNECTIVITY_CODING_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Range_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/connectivity_traversal.h>
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/mesh_indexing.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {
namespace static_mesh_coder_impl {

// The orders the encoder's traversal visits the mesh in.
struct Traversal
{
  std::vector<std::uint32_t> original_vertex; // traversal index -> original vertex (isolated ones last)
  std::vector<std::uint32_t> original_face;   // traversal position -> original face
  std::vector<Traversal_face> faces;          // the faces in traversal order and indices
};

// Codes the connectivity of `triangles` (already checked: indices < V, no repeated vertex).
class Connectivity_encoder
{
public:
  Connectivity_encoder(std::size_t V, const std::vector<Static_mesh_triangle>& triangles)
    : triangles_(triangles), edges_(triangles), traversal_index_(V, -1), face_done_(triangles.size(), 0),
      state_(V, triangles.size()), enc_(triangles.size() / 2 + 16)
  {
    out_.original_vertex.reserve(V);
    out_.original_face.reserve(triangles.size());
    out_.faces.reserve(triangles.size());
  }

  // The connectivity stream; `traversal` receives the traversal orders.
  std::vector<std::uint8_t> encode(Traversal& traversal)
  {
    const std::size_t F = triangles_.size();
    while(out_.original_face.size() < F) {
      Traversal_state::Gate g;
      std::uint32_t on_edge = 0;
      if(state_.next_gate(g, on_edge)) code_gate(g, on_edge);
      else code_seed();
    }
    std::vector<std::uint8_t> bytes = enc_.finish();
    for(std::size_t v = 0; v < traversal_index_.size(); ++v) // isolated vertices last, in their order
      if(traversal_index_[v] < 0) visit(v);
    traversal = std::move(out_);
    return bytes;
  }

private:
  std::uint32_t visit(std::size_t ov)
  {
    const std::uint32_t t = state_.new_vertex();
    traversal_index_[ov] = t;
    out_.original_vertex.push_back(static_cast<std::uint32_t>(ov));
    return t;
  }

  void add(std::uint32_t f, std::uint32_t a, std::uint32_t b, std::uint32_t c)
  {
    face_done_[f] = 1;
    state_.add_face(a, b, c);
    out_.faces.push_back({{a, b, c}});
    out_.original_face.push_back(f);
  }

  void code_reference(std::uint32_t t) { enc_.encode_unsigned(models_.reference, state_.number_of_vertices() - 1 - t); }

  // The undecoded faces across gate g, their number, then each face.
  void code_gate(const Traversal_state::Gate& g, std::uint32_t on_edge)
  {
    const std::size_t ou = out_.original_vertex[g.u], ov = out_.original_vertex[g.v];
    std::vector<std::uint32_t> across;
    auto range = edges_.faces_of(edge_key(static_cast<std::uint32_t>(ou), static_cast<std::uint32_t>(ov)));
    for(auto it = range.first; it != range.second; ++it)
      if(!face_done_[it->second]) across.push_back(it->second);
    const std::size_t k = across.size();
    enc_.encode_symbol(models_.across[on_edge >= 2 ? 1 : 0], static_cast<unsigned>(std::min<std::size_t>(k, 3)));
    if(k >= 3) enc_.encode_unsigned(models_.across_escape, static_cast<std::uint32_t>(k - 3));
    for(std::uint32_t f : across) code_face_across(g, f, ou, ov);
  }

  // Face f across gate g (original vertices ou -> ov): its orientation and third vertex.
  void code_face_across(const Traversal_state::Gate& g, std::uint32_t f, std::size_t ou, std::size_t ov)
  {
    const Static_mesh_triangle& tr = triangles_[f];
    int iu = 0;
    while(tr[iu] != ou) ++iu;
    const bool consistent = tr[(iu + 2) % 3] == ov; // the face has v -> u
    const std::size_t oc = consistent ? tr[(iu + 1) % 3] : tr[(iu + 2) % 3];
    enc_.encode_bit(models_.orientation, consistent ? 0u : 1u);
    const std::uint32_t c = code_third_vertex(g, oc);
    if(consistent) add(f, g.v, g.u, c);
    else add(f, g.u, g.v, c);
  }

  // NEW, a border candidate, or an escape with a back-reference.
  std::uint32_t code_third_vertex(const Traversal_state::Gate& g, std::size_t oc)
  {
    std::uint32_t cand[max_candidates];
    const unsigned nc = state_.candidates(g.u, g.v, cand, max_candidates);
    Small_symbol_model<max_candidates + 2>& model = models_.third[state_.context(g.u, g.v, nc)];
    if(traversal_index_[oc] < 0) {
      enc_.encode_symbol(model, symbol_new);
      return visit(oc);
    }
    const std::uint32_t c = static_cast<std::uint32_t>(traversal_index_[oc]);
    const unsigned idx = static_cast<unsigned>(std::find(cand, cand + nc, c) - cand);
    if(idx < nc) enc_.encode_symbol(model, 1 + idx);
    else {
      enc_.encode_symbol(model, symbol_escape);
      code_reference(c);
    }
    return c;
  }

  // A new component: the first undone face, each vertex NEW or a back-reference.
  void code_seed()
  {
    while(face_done_[next_seed_]) ++next_seed_;
    const std::uint32_t f = static_cast<std::uint32_t>(next_seed_);
    std::uint32_t t3[3];
    for(int i = 0; i < 3; ++i) {
      const std::size_t ov = triangles_[f][i];
      const bool existing = traversal_index_[ov] >= 0;
      enc_.encode_bit(models_.seed_existing, existing ? 1u : 0u);
      if(!existing) t3[i] = visit(ov);
      else {
        t3[i] = static_cast<std::uint32_t>(traversal_index_[ov]);
        code_reference(t3[i]);
      }
    }
    add(f, t3[0], t3[1], t3[2]);
  }

  const std::vector<Static_mesh_triangle>& triangles_;
  const Edge_face_index edges_;              // of the original triangles
  std::vector<std::int64_t> traversal_index_; // original vertex -> traversal index, -1 if not visited
  std::vector<char> face_done_;
  Traversal_state state_;
  Connectivity_models models_;
  Range_encoder enc_;
  Traversal out_;
  std::size_t next_seed_ = 0;
};

// Decodes the connectivity stream of a mesh of V vertices and F faces into traversal faces.
class Connectivity_decoder
{
public:
  Connectivity_decoder(const std::uint8_t* data, std::size_t size, std::size_t V, std::size_t F)
    : V_(V), F_(F), state_(V, F), dec_(data, size)
  {
    faces_.reserve(F);
  }

  /// \throws Corrupted_stream_error on any inconsistency of the stream.
  std::vector<Traversal_face> decode()
  {
    while(faces_.size() < F_) {
      if(dec_.failed()) fail("stream ended early");
      Traversal_state::Gate g;
      std::uint32_t on_edge = 0;
      if(state_.next_gate(g, on_edge)) decode_gate(g, on_edge);
      else decode_seed();
    }
    dec_.check("static mesh connectivity");
    return std::move(faces_);
  }

private:
  [[noreturn]] void fail(const char* what) const
  {
    dec_.check("static mesh connectivity");
    throw Corrupted_stream_error(std::string("static mesh connectivity: ") + what);
  }

  void add(std::uint32_t a, std::uint32_t b, std::uint32_t c)
  {
    state_.add_face(a, b, c);
    faces_.push_back({{a, b, c}});
  }

  std::uint32_t new_vertex()
  {
    if(state_.number_of_vertices() >= V_) fail("more vertices than declared");
    return state_.new_vertex();
  }

  std::uint32_t reference()
  {
    const std::uint32_t d = dec_.decode_unsigned(models_.reference);
    if(d >= state_.number_of_vertices()) fail("invalid vertex reference");
    return state_.number_of_vertices() - 1 - d;
  }

  void decode_gate(const Traversal_state::Gate& g, std::uint32_t on_edge)
  {
    std::size_t k = dec_.decode_symbol(models_.across[on_edge >= 2 ? 1 : 0]);
    if(k == 3) k += dec_.decode_unsigned(models_.across_escape);
    if(k > F_ - faces_.size()) fail("more faces than declared");
    for(std::size_t j = 0; j < k; ++j) {
      const bool consistent = dec_.decode_bit(models_.orientation) == 0;
      const std::uint32_t c = decode_third_vertex(g);
      if(consistent) add(g.v, g.u, c);
      else add(g.u, g.v, c);
    }
  }

  std::uint32_t decode_third_vertex(const Traversal_state::Gate& g)
  {
    std::uint32_t cand[max_candidates];
    const unsigned nc = state_.candidates(g.u, g.v, cand, max_candidates);
    const unsigned s = dec_.decode_symbol(models_.third[state_.context(g.u, g.v, nc)]);
    if(s == symbol_new) return new_vertex();
    if(s == symbol_escape) {
      const std::uint32_t c = reference();
      if(c == g.u || c == g.v) fail("degenerate face");
      return c;
    }
    if(s - 1 >= nc) fail("invalid candidate");
    return cand[s - 1];
  }

  void decode_seed()
  {
    std::uint32_t t3[3];
    for(int i = 0; i < 3; ++i)
      t3[i] = dec_.decode_bit(models_.seed_existing) ? reference() : new_vertex();
    if(t3[0] == t3[1] || t3[1] == t3[2] || t3[0] == t3[2]) fail("degenerate seed face");
    add(t3[0], t3[1], t3[2]);
  }

  std::size_t V_, F_;
  Traversal_state state_;
  Connectivity_models models_;
  Range_decoder dec_;
  std::vector<Traversal_face> faces_;
};

} // namespace static_mesh_coder_impl
} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_CONNECTIVITY_CODING_H
