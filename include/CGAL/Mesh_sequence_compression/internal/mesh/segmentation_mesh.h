// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An index-based copy of a triangle mesh for the segmentation machinery: positions as
// doubles, triangles, unique edges, and compressed adjacency (vertex-vertex,
// vertex-triangle, edge-triangle). Building it once keeps the Reeb-graph, refinement and
// cluster code independent of the user's mesh type and fast (no descriptor lookups).

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MESH_SEGMENTATION_MESH_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MESH_SEGMENTATION_MESH_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/exceptions.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
namespace internal {

/// \cond SKIP_IN_MANUAL

// Disjoint sets with path halving; the root of a set is its smallest element, which
// makes every labelling derived from it independent of the order of the unions.
class Index_union_find
{
public:
  explicit Index_union_find(std::size_t n = 0) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t(0)); }
  void reset(std::size_t n) { parent_.resize(n); std::iota(parent_.begin(), parent_.end(), std::size_t(0)); }
  void reset_one(std::size_t i) { parent_[i] = i; }
  std::size_t find(std::size_t i)
  {
    while(parent_[i] != i) { parent_[i] = parent_[parent_[i]]; i = parent_[i]; }
    return i;
  }
  void unite(std::size_t a, std::size_t b)
  {
    a = find(a); b = find(b);
    if(a == b) return;
    if(a < b) parent_[b] = a; else parent_[a] = b;
  }
private:
  std::vector<std::size_t> parent_;
};

// Compressed sparse rows: the items of row i are items[begin[i] .. begin[i+1]).
struct Index_rows
{
  std::vector<std::size_t> begin, items;
  std::size_t size(std::size_t i) const { return begin[i + 1] - begin[i]; }
  const std::size_t* row_begin(std::size_t i) const { return items.data() + begin[i]; }
  const std::size_t* row_end(std::size_t i) const { return items.data() + begin[i + 1]; }

  // Builds the rows from (row, item) pairs; items of a row keep the pairs' order.
  void assign(std::size_t rows, const std::vector<std::pair<std::size_t, std::size_t> >& pairs)
  {
    begin.assign(rows + 1, 0);
    for(const auto& p : pairs) ++begin[p.first + 1];
    for(std::size_t i = 0; i < rows; ++i) begin[i + 1] += begin[i];
    items.resize(pairs.size());
    std::vector<std::size_t> fill(begin.begin(), begin.end() - 1);
    for(const auto& p : pairs) items[fill[p.first]++] = p.second;
  }
};

struct Segmentation_mesh
{
  typedef std::array<double, 3> Point;
  typedef std::array<std::size_t, 3> Triangle;

  std::vector<Point> points;
  std::vector<Triangle> triangles;
  std::vector<std::array<std::size_t, 2> > edges;         // unique, first < second, sorted
  std::vector<std::array<std::size_t, 3> > triangle_edges; // edge of (t[i], t[i+1 mod 3])
  Index_rows vertex_vertices, vertex_triangles, edge_triangles;
  std::vector<std::size_t> component;                     // edge-connected component of each vertex
  std::size_t number_of_components = 0;
  std::vector<Point> normals;                             // area-weighted vertex normals, unit or zero

  std::size_t number_of_vertices() const { return points.size(); }

  // Builds everything from points and triangles (vertex indices).
  void build(std::vector<Point> pts, std::vector<Triangle> tris)
  {
    points = std::move(pts);
    triangles = std::move(tris);
    const std::size_t V = points.size(), T = triangles.size();
    std::vector<std::array<std::size_t, 3> > half; // (min, max, triangle*3 + corner)
    half.reserve(3 * T);
    for(std::size_t t = 0; t < T; ++t)
      for(std::size_t i = 0; i < 3; ++i) {
        std::size_t a = triangles[t][i], b = triangles[t][(i + 1) % 3];
        if(a > b) std::swap(a, b);
        half.push_back({{a, b, 3 * t + i}});
      }
    std::sort(half.begin(), half.end());
    edges.clear();
    triangle_edges.assign(T, {{0, 0, 0}});
    std::vector<std::pair<std::size_t, std::size_t> > et;
    et.reserve(half.size());
    for(std::size_t i = 0; i < half.size(); ++i) {
      if(i == 0 || half[i][0] != half[i - 1][0] || half[i][1] != half[i - 1][1])
        edges.push_back({{half[i][0], half[i][1]}});
      const std::size_t e = edges.size() - 1;
      triangle_edges[half[i][2] / 3][half[i][2] % 3] = e;
      et.emplace_back(e, half[i][2] / 3);
    }
    edge_triangles.assign(edges.size(), et);

    std::vector<std::pair<std::size_t, std::size_t> > vv;
    vv.reserve(2 * edges.size());
    for(const auto& e : edges) { vv.emplace_back(e[0], e[1]); vv.emplace_back(e[1], e[0]); }
    std::sort(vv.begin(), vv.end());
    vertex_vertices.assign(V, vv);

    std::vector<std::pair<std::size_t, std::size_t> > vt;
    vt.reserve(3 * T);
    for(std::size_t t = 0; t < T; ++t)
      for(std::size_t i = 0; i < 3; ++i) vt.emplace_back(triangles[t][i], t);
    std::sort(vt.begin(), vt.end());
    vertex_triangles.assign(V, vt);

    Index_union_find uf(V);
    for(const auto& e : edges) uf.unite(e[0], e[1]);
    component.assign(V, 0);
    std::vector<std::size_t> id_of_root(V, std::size_t(-1));
    number_of_components = 0;
    for(std::size_t v = 0; v < V; ++v) {
      const std::size_t r = uf.find(v);
      if(id_of_root[r] == std::size_t(-1)) id_of_root[r] = number_of_components++;
      component[v] = id_of_root[r];
    }

    normals.assign(V, {{0, 0, 0}});
    for(const Triangle& t : triangles) {
      const Point n = cross(sub(points[t[1]], points[t[0]]), sub(points[t[2]], points[t[0]]));
      for(std::size_t i = 0; i < 3; ++i)
        for(int a = 0; a < 3; ++a) normals[t[i]][a] += n[a];
    }
    for(Point& n : normals) {
      const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if(l > 0) for(int a = 0; a < 3; ++a) n[a] /= l;
    }
  }

  static Point sub(const Point& a, const Point& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
  static Point cross(const Point& a, const Point& b)
  {
    return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
  }
  static double distance(const Point& a, const Point& b)
  {
    const Point d = sub(a, b);
    return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  }
};

// Copies `tm` into `out`; `index_of(v)` gives each vertex its index in [0, num_vertices(tm)).
// Throws Invalid_input_error on a non-triangle face or a non-finite coordinate.
template <typename TriangleMesh, typename VertexPointMap, typename IndexOf>
void build_segmentation_mesh(const TriangleMesh& tm, VertexPointMap vpm, IndexOf index_of, Segmentation_mesh& out)
{
  const std::size_t V = static_cast<std::size_t>(num_vertices(tm));
  std::vector<Segmentation_mesh::Point> pts(V);
  for(auto v : vertices(tm)) {
    const std::size_t i = static_cast<std::size_t>(index_of(v));
    CGAL_precondition(i < V);
    pts[i] = xyz_of(get(vpm, v));
    for(double c : pts[i])
      if(!std::isfinite(c))
        throw Invalid_input_error("segmentation: vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
  std::vector<Segmentation_mesh::Triangle> tris;
  tris.reserve(static_cast<std::size_t>(num_faces(tm)));
  for(auto f : faces(tm)) {
    Segmentation_mesh::Triangle t{{0, 0, 0}};
    std::size_t k = 0;
    for(auto v : vertices_around_face(halfedge(f, tm), tm)) {
      if(k == 3) { k = 4; break; }
      t[k++] = static_cast<std::size_t>(index_of(v));
    }
    if(k != 3)
      throw Invalid_input_error("segmentation: the mesh has a face that is not a triangle");
    tris.push_back(t);
  }
  out.build(std::move(pts), std::move(tris));
}

/// \endcond

} // namespace internal
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MESH_SEGMENTATION_MESH_H
