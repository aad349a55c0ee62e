// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Generated meshes with known Laplace–Beltrami spectra, as polygon soups (points and
// triangles): icospheres, cube-spheres, ellipsoids and flat grids. Used by the diffusion-distance
// and segmentation tests and the diffusion-distance benchmark.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_TEST_DIFFUSION_TEST_MESHES_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_TEST_DIFFUSION_TEST_MESHES_H

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace msc_test {

struct Soup
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::array<std::size_t, 3> > triangles;
};

/// Icosahedron subdivided `levels` times (10 * 4^levels + 2 vertices), on a sphere of radius r.
inline Soup icosphere(int levels, double r = 1.)
{
  Soup s;
  const double g = (1. + std::sqrt(5.)) / 2.;
  s.points = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
              {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  s.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for(int l = 0; l < levels; ++l)
  {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      const std::pair<std::size_t, std::size_t> key(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if(it != mid.end()) return it->second;
      const std::array<double, 3>& p = s.points[a];
      const std::array<double, 3>& q = s.points[b];
      s.points.push_back({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2});
      return mid[key] = s.points.size() - 1;
    };
    std::vector<std::array<std::size_t, 3> > next;
    for(const auto& t : s.triangles)
    {
      const std::size_t a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
      next.push_back({t[0], a, c}); next.push_back({t[1], b, a});
      next.push_back({t[2], c, b}); next.push_back({a, b, c});
    }
    s.triangles.swap(next);
  }
  for(auto& p : s.points)
  {
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for(double& x : p) x *= r / n;
  }
  return s;
}

/// A cube whose faces are n x n grids, projected on the sphere of radius r
/// (6 n^2 + 2 vertices): any size, near-uniform triangles.
inline Soup cube_sphere(int n, double r = 1.)
{
  Soup s;
  std::map<std::array<long, 3>, std::size_t> index; // lattice point -> vertex
  auto vertex = [&](long x, long y, long z) {
    const std::array<long, 3> key{x, y, z};
    auto it = index.find(key);
    if(it != index.end()) return it->second;
    // equal-angle projection gives more uniform triangles than the central one
    const double pi4 = std::atan(1.);
    const double u = std::tan(pi4 * (2. * x / n - 1.)), v = std::tan(pi4 * (2. * y / n - 1.)),
                 w = std::tan(pi4 * (2. * z / n - 1.));
    const double len = std::sqrt(u * u + v * v + w * w);
    s.points.push_back({r * u / len, r * v / len, r * w / len});
    return index[key] = s.points.size() - 1;
  };
  // the six faces, each as (origin, axis a, axis b) on the lattice [0, n]^3, outward-oriented
  for(int axis = 0; axis < 3; ++axis)
    for(int side = 0; side < 2; ++side)
      for(long i = 0; i < n; ++i)
        for(long j = 0; j < n; ++j)
        {
          auto at = [&](long a, long b) {
            std::array<long, 3> p;
            p[axis] = side ? n : 0;
            p[(axis + 1) % 3] = side ? a : b;
            p[(axis + 2) % 3] = side ? b : a;
            return vertex(p[0], p[1], p[2]);
          };
          const std::size_t v00 = at(i, j), v10 = at(i + 1, j), v11 = at(i + 1, j + 1), v01 = at(i, j + 1);
          if((i + j) % 2 == 0) { s.triangles.push_back({v00, v10, v11}); s.triangles.push_back({v00, v11, v01}); }
          else                 { s.triangles.push_back({v00, v10, v01}); s.triangles.push_back({v10, v11, v01}); }
        }
  return s;
}

/// The square [0, side]^2 in the plane z = 0 as an n x n grid of squares, each split in two.
inline Soup square_grid(int n, double side = 1.)
{
  Soup s;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
      s.points.push_back({side * i / n, side * j / n, 0.});
  auto id = [n](int i, int j) { return static_cast<std::size_t>(j * (n + 1) + i); };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
    {
      // alternate the diagonals, so that the mesh has no preferred direction
      if((i + j) % 2 == 0) { s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
                             s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)}); }
      else                 { s.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
                             s.triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)}); }
    }
  return s;
}

/// An ellipsoid of semi-axes a, b, c along x, y, z centred at `centre`: the unit icosphere of
/// `levels` scaled along the axes. For `levels` >= 1 its tips centre + (+-a, 0, 0) are vertices.
inline Soup ellipsoid(int levels, double a, double b, double c, const std::array<double, 3>& centre = {{0., 0., 0.}})
{
  Soup s = icosphere(levels);
  for(auto& p : s.points)
    p = {{centre[0] + a * p[0], centre[1] + b * p[1], centre[2] + c * p[2]}};
  return s;
}

/// Appends `b` to `a` (a disjoint union).
inline Soup disjoint_union(Soup a, const Soup& b)
{
  const std::size_t offset = a.points.size();
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for(auto t : b.triangles) { for(auto& v : t) v += offset; a.triangles.push_back(t); }
  return a;
}

/// Builds a mesh of any CGAL model (Surface_mesh, Polyhedron_3) from a soup, keeping the vertex order.
template <typename Mesh>
Mesh to_mesh(const Soup& s)
{
  typedef typename boost::property_traits<
    typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type Point;
  std::vector<Point> points;
  for(const auto& p : s.points) points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t> > polygons;
  for(const auto& t : s.triangles) polygons.push_back({t[0], t[1], t[2]});
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, m);
  return m;
}

} // namespace msc_test

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_TEST_DIFFUSION_TEST_MESHES_H
