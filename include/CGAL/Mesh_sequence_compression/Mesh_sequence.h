// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_MESH_SEQUENCE_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_MESH_SEQUENCE_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {

/// \cond SKIP_IN_MANUAL
namespace internal {

template <typename P, typename = void>
struct Has_xyz_members : std::false_type {};
template <typename P>
struct Has_xyz_members<P, std::void_t<decltype(std::declval<const P&>().x()),
                                      decltype(std::declval<const P&>().y()),
                                      decltype(std::declval<const P&>().z())> > : std::true_type {};

// Coordinates of a CGAL point (x(), y(), z()) or of an indexable triple (p[0], p[1], p[2]).
template <typename P>
std::array<double, 3> xyz_of(const P& p)
{
  if constexpr(Has_xyz_members<P>::value)
    return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  else
    return {{double(p[0]), double(p[1]), double(p[2])}};
}

// The faces of `tm` as triples of vertex indices (`vim`), in the order of faces(tm): the one
// reading of a mesh's connectivity. Returns false, `out` incomplete, on a face that is not a triangle.
template <typename TriangleMesh, typename VertexIndexMap>
bool triangles_by_index(const TriangleMesh& tm, VertexIndexMap vim, std::vector<std::array<std::size_t, 3> >& out)
{
  out.clear();
  out.reserve(static_cast<std::size_t>(num_faces(tm)));
  for(auto f : faces(tm)) {
    std::array<std::size_t, 3> t{{0, 0, 0}};
    std::size_t k = 0;
    for(auto v : vertices_around_face(halfedge(f, tm), tm)) {
      if(k == 3) return false;
      t[k++] = static_cast<std::size_t>(get(vim, v));
    }
    if(k != 3) return false;
    out.push_back(t);
  }
  return true;
}

} // namespace internal
/// \endcond

/// \ingroup PkgMeshSequenceCompressionRef
///
/// An animated triangle mesh: the connectivity of a reference triangle mesh, as triangles of
/// vertex indices, and `F` frames of `V` vertex positions each.
///
/// Positions are stored contiguously, frame after frame, vertex after vertex, `x y z`:
/// the coordinate `a` of vertex `v` in frame `f` is `coordinates()[3*(f*V + v) + a]`.
/// Vertex `v` is the vertex of index `v` in the vertex index map of the mesh the
/// sequence was built from, so a user's vertex order is kept throughout the package.
///
/// Positions are `double`; `float` input (such as PC2 point caches) is held exactly.
/// Every position added is checked: a NaN or infinite coordinate, or a frame of the wrong
/// size, throws `Invalid_input_error`.
class Mesh_sequence
{
public:
  /// A triangle, as three vertex indices.
  typedef std::array<std::size_t, 3> Triangle;

  /// creates an empty sequence: no vertex, no triangle, no frame.
  Mesh_sequence() = default;

  /// creates a sequence of `number_of_vertices` vertices and the given triangles, with no
  /// frame yet.
  /// \throws Invalid_input_error if a triangle refers to a vertex index out of range or
  /// repeats a vertex.
  Mesh_sequence(std::size_t number_of_vertices, std::vector<Triangle> triangles)
    : V_(number_of_vertices), triangles_(std::move(triangles))
  {
    for(std::size_t t = 0; t < triangles_.size(); ++t) {
      const Triangle& tr = triangles_[t];
      for(std::size_t i = 0; i < 3; ++i)
        if(tr[i] >= V_)
          throw Invalid_input_error("Mesh_sequence: triangle " + std::to_string(t) + " refers to vertex "
                                    + std::to_string(tr[i]) + " but there are only "
                                    + std::to_string(V_) + " vertices");
      if(tr[0] == tr[1] || tr[1] == tr[2] || tr[0] == tr[2])
        throw Invalid_input_error("Mesh_sequence: triangle " + std::to_string(t) + " repeats a vertex");
    }
  }

  /// creates a sequence with the connectivity of `tm` and, as its first frame, the
  /// positions of `tm`'s vertices.
  ///
  /// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
  /// \tparam NamedParameters a sequence of named parameters
  /// \param tm the reference mesh
  /// \param np optional named parameters among:
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
  ///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_index_map}
  ///     \cgalParamDescription{a property map associating to each vertex of `tm` a unique index in `[0, num_vertices(tm))`; it defines the vertex order of the sequence}
  ///     \cgalParamDefault{an automatically indexed internal map}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  /// \throws Invalid_input_error if `tm` has a face that is not a triangle or a non-finite coordinate.
  template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters,
            typename = std::enable_if_t<!std::is_arithmetic<TriangleMesh>::value> >
  explicit Mesh_sequence(const TriangleMesh& tm,
                         const NamedParameters& np = parameters::default_values())
  {
    set_connectivity(tm, np);
    append_frame_from_mesh(tm, np);
  }

  /// returns the number of vertices `V`.
  std::size_t number_of_vertices() const { return V_; }
  /// returns the number of frames `F`.
  std::size_t number_of_frames() const { return V_ == 0 ? 0 : coordinates_.size() / (3 * V_); }
  /// returns the number of triangles.
  std::size_t number_of_triangles() const { return triangles_.size(); }
  /// returns the triangles of the connectivity.
  const std::vector<Triangle>& triangles() const { return triangles_; }

  /// returns all coordinates, `3*V*F` values (see the class description for the layout).
  const std::vector<double>& coordinates() const { return coordinates_; }
  /// returns the `3*V` coordinates of frame `f`.
  const double* frame(std::size_t f) const
  {
    CGAL_precondition(f < number_of_frames());
    return coordinates_.data() + 3 * V_ * f;
  }
  /// returns the coordinates of vertex `v` in frame `f`.
  std::array<double, 3> position(std::size_t f, std::size_t v) const
  {
    CGAL_precondition(f < number_of_frames() && v < V_);
    const double* p = frame(f) + 3 * v;
    return {{p[0], p[1], p[2]}};
  }
  /// returns the position of vertex `v` in frame `f` as a point of type `Point_3`
  /// (constructible from three `double`s).
  template <typename Point_3>
  Point_3 point(std::size_t f, std::size_t v) const
  {
    const std::array<double, 3> p = position(f, v);
    return Point_3(p[0], p[1], p[2]);
  }

  /// reserves memory for `n` frames.
  void reserve_frames(std::size_t n) { coordinates_.reserve(3 * V_ * n); }

  /// appends a frame given as `3*V` coordinates.
  /// \throws Invalid_input_error on a NaN or infinite coordinate.
  void append_frame(const double* xyz)
  {
    check_finite(xyz, 3 * V_);
    coordinates_.insert(coordinates_.end(), xyz, xyz + 3 * V_);
  }
  /// appends a frame given as `3*V` coordinates of type `float`.
  /// \throws Invalid_input_error on a NaN or infinite coordinate.
  void append_frame(const float* xyz)
  {
    std::vector<double> tmp(xyz, xyz + 3 * V_);
    append_frame(static_cast<const double*>(tmp.data()));
  }

  /// appends a frame given as a range of `V` points, in vertex order. A point is either a
  /// CGAL point (with `x()`, `y()`, `z()`) or an indexable triple (`p[0]`, `p[1]`, `p[2]`).
  /// \throws Invalid_input_error if the range does not hold `V` points or on a non-finite coordinate.
  template <typename PointRange,
            typename = decltype(std::begin(std::declval<const PointRange&>()))>
  void append_frame(const PointRange& points)
  {
    std::vector<double> tmp;
    tmp.reserve(3 * V_);
    for(const auto& p : points) {
      const std::array<double, 3> c = internal::xyz_of(p);
      tmp.insert(tmp.end(), c.begin(), c.end());
    }
    if(tmp.size() != 3 * V_)
      throw Invalid_input_error("Mesh_sequence: frame " + std::to_string(number_of_frames()) + " has "
                                + std::to_string(tmp.size() / 3) + " points, expected "
                                + std::to_string(V_));
    append_frame(static_cast<const double*>(tmp.data()));
  }

  /// appends a frame made of the positions of the vertices of `tm`, a mesh with the
  /// connectivity of the sequence (only the vertex count is checked here).
  /// \param tm a model of `FaceListGraph`
  /// \param np optional named parameters: `vertex_point_map` and `vertex_index_map`, as in the constructor.
  /// \throws Invalid_input_error if `tm` does not have `V` vertices or on a non-finite coordinate.
  template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
  void append_frame_from_mesh(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    if(num_vertices(tm) != V_)
      throw Invalid_input_error("Mesh_sequence: a frame mesh has " + std::to_string(num_vertices(tm))
                                + " vertices, expected " + std::to_string(V_));
    auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                get_const_property_map(CGAL::vertex_point, tm));
    auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
    std::vector<double> tmp(3 * V_);
    for(auto v : vertices(tm)) {
      const std::size_t i = static_cast<std::size_t>(get(vim, v));
      const std::array<double, 3> c = internal::xyz_of(get(vpm, v));
      tmp[3 * i] = c[0]; tmp[3 * i + 1] = c[1]; tmp[3 * i + 2] = c[2];
    }
    append_frame(static_cast<const double*>(tmp.data()));
  }

  /// removes every frame, keeping the connectivity.
  void clear_frames() { coordinates_.clear(); }

  /// replaces the connectivity with that of `tm`, in the order of its vertex index map,
  /// and removes every frame.
  /// \throws Invalid_input_error if `tm` has a face that is not a triangle.
  template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
  void set_connectivity(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
  {
    std::vector<Triangle> triangles;
    if(!internal::triangles_by_index(tm, CGAL::get_initialized_vertex_index_map(tm, np), triangles))
      throw Invalid_input_error("Mesh_sequence: the mesh has a face that is not a triangle");
    *this = Mesh_sequence(num_vertices(tm), std::move(triangles));
  }

private:
  void check_finite(const double* xyz, std::size_t n) const
  {
    for(std::size_t i = 0; i < n; ++i)
      if(!std::isfinite(xyz[i]))
        throw Invalid_input_error("Mesh_sequence: frame " + std::to_string(number_of_frames()) + ", vertex "
                                  + std::to_string(i / 3) + " has a non-finite coordinate");
  }

  std::size_t V_ = 0;
  std::vector<Triangle> triangles_;
  std::vector<double> coordinates_;
};

} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_MESH_SEQUENCE_H
