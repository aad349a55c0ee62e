// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Test support: a small non-flat triangulated grid, for the unit tests of the stages that
// work on a vertex adjacency (motion model, residual coders) without any CGAL mesh type.

#ifndef MSC_TEST_GRID_MESH_H
#define MSC_TEST_GRID_MESH_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/internal/mesh/vertex_adjacency.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace msc_test {

struct Grid_mesh
{
  std::size_t nx = 0, ny = 0;
  std::vector<double> xyz; // 3 V, vertex i + nx j at (i, j, a bump)
  std::vector<CGAL::Mesh_sequence_compression::Mesh_sequence::Triangle> triangles;

  std::size_t V() const { return nx * ny; }
  CGAL::Mesh_sequence_compression::internal::Vertex_adjacency adjacency() const
  {
    return CGAL::Mesh_sequence_compression::internal::Vertex_adjacency(V(), triangles);
  }
};

/// nx x ny vertices, two triangles per cell; z is not affine in (x, y), so no patch is flat.
inline Grid_mesh grid_mesh(std::size_t nx, std::size_t ny)
{
  Grid_mesh g;
  g.nx = nx;
  g.ny = ny;
  for(std::size_t j = 0; j < ny; ++j)
    for(std::size_t i = 0; i < nx; ++i) {
      g.xyz.push_back(double(i));
      g.xyz.push_back(double(j));
      g.xyz.push_back(0.5 * std::sin(0.9 * double(i)) * std::cos(0.7 * double(j)) + 0.05 * double(i * j));
    }
  for(std::size_t j = 0; j + 1 < ny; ++j)
    for(std::size_t i = 0; i + 1 < nx; ++i) {
      const std::size_t a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      g.triangles.push_back({{a, b, d}});
      g.triangles.push_back({{a, d, c}});
    }
  return g;
}

} // namespace msc_test

#endif // MSC_TEST_GRID_MESH_H
