// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one index-based copy of a triangle mesh, built once at the public boundary from a
// TriangleMesh, its vertex point map and its vertex index map, and shared by the diffusion
// distance (points, triangles, components) and the segmentation (plus the adjacency rows),
// so those stages are independent of the user's mesh type and of the mesh's lifetime.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MESH_INDEXED_MESH_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MESH_INDEXED_MESH_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/mesh/vertex_adjacency.h>

#include <CGAL/Union_find.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
namespace internal {

/// \cond SKIP_IN_MANUAL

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

// The index part, independent of the mesh type. Vertex v is the vertex of index v.
struct Indexed_mesh
{
  typedef std::array<double, 3> Point;
  typedef std::array<std::size_t, 3> Triangle;

  std::vector<Point> points;          // coordinates as doubles, by vertex index
  std::vector<Triangle> triangles;    // in the order of faces(tm)
  std::vector<std::size_t> component; // connected component of each vertex (vertices sharing a triangle)
  std::size_t number_of_components = 0;

  // Adjacency, filled by build_adjacency() (the segmentation's; the diffusion distance needs none).
  std::vector<std::array<std::size_t, 2> > edges;          // unique, first < second, sorted
  std::vector<std::array<std::size_t, 3> > triangle_edges; // edge of (t[i], t[i+1 mod 3])
  Vertex_adjacency vertex_vertices;                        // the codec's form: sorted, unique
  Index_rows vertex_triangles, edge_triangles;
  std::vector<Point> normals;                              // area-weighted vertex normals, unit or zero

  std::size_t number_of_vertices() const { return points.size(); }
  bool has_adjacency() const { return !vertex_triangles.begin.empty(); }

  // Points, triangles and components (no adjacency).
  void assign(std::vector<Point> pts, std::vector<Triangle> tris)
  {
    points = std::move(pts);
    triangles = std::move(tris);
    compute_components();
  }
  // Everything, adjacency included.
  void build(std::vector<Point> pts, std::vector<Triangle> tris)
  {
    assign(std::move(pts), std::move(tris));
    build_adjacency();
  }

  // Components numbered in the order of their smallest vertex index; a vertex in no
  // triangle is a component of its own.
  void compute_components()
  {
    const std::size_t V = points.size();
    typedef CGAL::Union_find<std::size_t> Union_find;
    Union_find uf;
    std::vector<Union_find::handle> set_of(V);
    for(std::size_t v = 0; v < V; ++v) set_of[v] = uf.make_set(v);
    for(const Triangle& t : triangles) {
      uf.unify_sets(set_of[t[0]], set_of[t[1]]);
      uf.unify_sets(set_of[t[1]], set_of[t[2]]);
    }
    const std::size_t none = std::size_t(-1);
    std::vector<std::size_t> id_of_root(V, none);
    component.assign(V, 0);
    number_of_components = 0;
    for(std::size_t v = 0; v < V; ++v) {
      const std::size_t r = *uf.find(set_of[v]);
      if(id_of_root[r] == none) id_of_root[r] = number_of_components++;
      component[v] = id_of_root[r];
    }
  }

  void build_adjacency()
  {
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

    vertex_vertices = Vertex_adjacency(V, triangles);

    std::vector<std::pair<std::size_t, std::size_t> > vt;
    vt.reserve(3 * T);
    for(std::size_t t = 0; t < T; ++t)
      for(std::size_t i = 0; i < 3; ++i) vt.emplace_back(triangles[t][i], t);
    std::sort(vt.begin(), vt.end());
    vertex_triangles.assign(V, vt);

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

// The index part plus what ties it to the user's mesh: the vertex of each index, the map
// it came from, and the points in the traits' own type for the kernel's functors.
template <typename VertexDescriptor, typename Point_3, typename VertexIndexMap>
struct Indexed_triangle_mesh : Indexed_mesh
{
  std::vector<VertexDescriptor> vertices; // vertex of each index
  std::vector<Point_3> kernel_points;     // by vertex index
  VertexIndexMap vertex_index_map;        // only as valid as the mesh

  explicit Indexed_triangle_mesh(VertexIndexMap vim) : vertex_index_map(vim) {}
  std::size_t index(VertexDescriptor v) const { return static_cast<std::size_t>(get(vertex_index_map, v)); }
};

// Builds `out` from `tm` (`who` prefixes the messages). Throws Invalid_input_error on a mesh
// with no vertex, a face that is not a triangle, a vertex index map that is not a bijection
// onto [0, V), or a non-finite coordinate. Coordinates come through the traits' functors.
// With `centred`, the points are moved by minus the centre of their bounding box (the
// encoder's copy: far from the origin, differences of coordinates would keep only the bits
// the offset leaves, and the segmentation would follow the offset's rounding; the move itself
// is exact there, the coordinates and the centre being within a factor 2 of each other).
template <typename TriangleMesh, typename VertexPointMap, typename GeomTraits, typename IndexedTriangleMesh>
void build_indexed_mesh(const TriangleMesh& tm, VertexPointMap vpm, const GeomTraits& gt, const std::string& who,
                        bool with_adjacency, IndexedTriangleMesh& out, bool centred = false)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  const std::size_t nv = static_cast<std::size_t>(num_vertices(tm));
  if(nv == 0)
    throw Invalid_input_error(who + ": the mesh has no vertex");
  if(!CGAL::is_triangle_mesh(tm))
    throw Invalid_input_error(who + ": the mesh is not a triangle mesh (a face has other than 3 vertices); "
                              "triangulate it first");

  out.vertices.resize(nv);
  out.kernel_points.resize(nv);
  std::vector<Indexed_mesh::Point> points(nv);
  std::vector<char> seen(nv, 0);
  typename GeomTraits::Compute_x_3 x = gt.compute_x_3_object();
  typename GeomTraits::Compute_y_3 y = gt.compute_y_3_object();
  typename GeomTraits::Compute_z_3 z = gt.compute_z_3_object();
  for(vertex_descriptor v : vertices(tm)) {
    const std::size_t i = out.index(v);
    if(i >= nv || seen[i])
      throw Invalid_input_error(who + ": the vertex index map is not a bijection onto [0, " + std::to_string(nv) + ")");
    seen[i] = 1;
    out.vertices[i] = v;
    out.kernel_points[i] = get(vpm, v);
    const auto& p = out.kernel_points[i];
    points[i] = {{CGAL::to_double(x(p)), CGAL::to_double(y(p)), CGAL::to_double(z(p))}};
    for(double c : points[i])
      if(!std::isfinite(c))
        throw Invalid_input_error(who + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
  }

  if(centred) {
    std::array<double, 3> lo = points[0], hi = points[0];
    for(const auto& p : points)
      for(int a = 0; a < 3; ++a) {
        lo[a] = (std::min)(lo[a], p[a]);
        hi[a] = (std::max)(hi[a], p[a]);
      }
    const auto minus_centre = gt.construct_vector_3_object()(-(0.5 * lo[0] + 0.5 * hi[0]), -(0.5 * lo[1] + 0.5 * hi[1]),
                                                             -(0.5 * lo[2] + 0.5 * hi[2]));
    const auto translate = gt.construct_translated_point_3_object();
    for(std::size_t i = 0; i < nv; ++i) {
      out.kernel_points[i] = translate(out.kernel_points[i], minus_centre);
      const auto& p = out.kernel_points[i];
      points[i] = {{CGAL::to_double(x(p)), CGAL::to_double(y(p)), CGAL::to_double(z(p))}};
    }
  }
  std::vector<Indexed_mesh::Triangle> triangles;
  triangles_by_index(tm, out.vertex_index_map, triangles); // all triangles: checked above
  if(with_adjacency)
    out.build(std::move(points), std::move(triangles));
  else
    out.assign(std::move(points), std::move(triangles));
}

/// \endcond

} // namespace internal
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MESH_INDEXED_MESH_H
