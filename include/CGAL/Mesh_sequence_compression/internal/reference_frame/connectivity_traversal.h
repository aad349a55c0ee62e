// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The state of the static mesh coder's face traversal that encoder and decoder both hold:
// the gate stack, the decoded faces per edge, the decoded valences, and the models of the
// connectivity stream. Both sides drive it through the same calls in the same order, so
// they see the same gates, candidates and contexts.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_CONNECTIVITY_TRAVERSAL_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_CONNECTIVITY_TRAVERSAL_H

#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Range_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/mesh_indexing.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {
namespace static_mesh_coder_impl {

inline unsigned valence_bucket(std::size_t d) { return d <= 3 ? 0u : (d >= 6 ? 3u : static_cast<unsigned>(d - 3)); }

// Third-vertex symbols: NEW, one of max_candidates border vertices (1 + index), escape.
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
        if(w == u || w == v || !is_border(x, w) || std::find(out, out + n, w) != out + n) continue;
        out[n++] = w;
        if(n == max) return n;
      }
    }
    return n;
  }

  // Context of the third-vertex symbol: number of candidates and valences of the gate's ends.
  unsigned context(std::uint32_t u, std::uint32_t v, unsigned ncand) const
  {
    return std::min(ncand, 3u) * 16 + valence_bucket(valence(u)) * 4 + valence_bucket(valence(v));
  }

private:
  bool is_border(std::uint32_t x, std::uint32_t w) const
  {
    auto it = edges_.find(edge_key(x, w));
    return it != edges_.end() && it->second.faces == 1;
  }

  std::vector<std::vector<std::uint32_t> > adjacency_;
  std::unordered_map<std::uint64_t, Edge_state> edges_;
  std::vector<Gate> stack_;
  std::uint32_t n_ = 0;
};

} // namespace static_mesh_coder_impl
} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_CONNECTIVITY_TRAVERSAL_H
