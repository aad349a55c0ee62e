// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Assembly of the discrete Laplace–Beltrami operator of a triangle mesh: the cotangent
// stiffness matrix L and the lumped (diagonal) mass matrix M.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SPECTRAL_LAPLACE_BELTRAMI_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SPECTRAL_LAPLACE_BELTRAMI_H

#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
namespace internal {

/// \cond SKIP_IN_MANUAL

/// Relative floor of the triangle area used in the cotangent formula, in units of the squared
/// longest edge. It bounds every cotangent by 1 / (2 * floor) = 5e5 in absolute value, which
/// keeps L finite on needles and caps, and — unlike clamping each cotangent separately — keeps
/// every triangle's stiffness matrix positive semi-definite (the sum of the pairwise products
/// of its three cotangents is (A / A_floored)^2 >= 0).
constexpr double cotangent_area_floor = 1e-6;

/// The stiffness and mass matrices of L phi = lambda M phi.
struct Laplace_beltrami_matrices
{
  Eigen::SparseMatrix<double> stiffness;   // symmetric (both triangles stored), positive semi-definite, rows sum to 0
  Eigen::VectorXd mass;                    // lumped mass: one third of the incident triangle areas
  std::size_t number_of_floored_triangles = 0; // triangles whose cotangents hit the area floor
};

/// Assembles L and M from points (by vertex index) and triangles (vertex index triples).
/// Lengths and areas come from `gt` (`Compute_squared_distance_3`, `Compute_squared_area_3`),
/// so any CGAL kernel works; the results are converted to `double`.
/// Cotangent of the angle opposite edge c: (a^2 + b^2 - c^2) / (4 A), A floored as above.
/// A triangle whose three points coincide contributes nothing.
template <typename GeomTraits>
Laplace_beltrami_matrices
assemble_laplace_beltrami(const std::vector<typename GeomTraits::Point_3>& points,
                          const std::vector<std::array<std::size_t, 3> >& triangles,
                          const GeomTraits& gt)
{
  typename GeomTraits::Compute_squared_distance_3 squared_distance = gt.compute_squared_distance_3_object();
  typename GeomTraits::Compute_squared_area_3 squared_area = gt.compute_squared_area_3_object();

  const std::size_t nv = points.size();
  Laplace_beltrami_matrices result;
  result.mass = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(nv));

  std::vector<Eigen::Triplet<double> > triplets;
  triplets.reserve(triangles.size() * 9);
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(nv));

  for(const std::array<std::size_t, 3>& t : triangles)
  {
    const typename GeomTraits::Point_3& p0 = points[t[0]];
    const typename GeomTraits::Point_3& p1 = points[t[1]];
    const typename GeomTraits::Point_3& p2 = points[t[2]];
    // squared length of the edge opposite corner k
    const double l2[3] = { CGAL::to_double(squared_distance(p1, p2)),
                           CGAL::to_double(squared_distance(p2, p0)),
                           CGAL::to_double(squared_distance(p0, p1)) };
    const double area = std::sqrt((std::max)(0., CGAL::to_double(squared_area(p0, p1, p2))));
    for(int k = 0; k < 3; ++k)
      result.mass[static_cast<Eigen::Index>(t[k])] += area / 3.;

    const double l2_max = (std::max)({l2[0], l2[1], l2[2]});
    if(!(l2_max > 0.))
      continue; // three coincident points: no stiffness
    const double floored = cotangent_area_floor * l2_max;
    if(area < floored)
      ++result.number_of_floored_triangles;
    const double denominator = 4. * (std::max)(area, floored);

    for(int k = 0; k < 3; ++k)
    {
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      const double cot_k = (l2[i] + l2[j] - l2[k]) / denominator;
      const double w = 0.5 * cot_k; // this triangle's share of the weight of edge (t[i], t[j])
      const Eigen::Index a = static_cast<Eigen::Index>(t[i]), b = static_cast<Eigen::Index>(t[j]);
      triplets.emplace_back(a, b, -w);
      triplets.emplace_back(b, a, -w);
      diagonal[a] += w;
      diagonal[b] += w;
    }
  }
  for(std::size_t v = 0; v < nv; ++v)
    triplets.emplace_back(static_cast<Eigen::Index>(v), static_cast<Eigen::Index>(v),
                          diagonal[static_cast<Eigen::Index>(v)]);

  result.stiffness.resize(static_cast<Eigen::Index>(nv), static_cast<Eigen::Index>(nv));
  result.stiffness.setFromTriplets(triplets.begin(), triplets.end());
  result.stiffness.makeCompressed();
  return result;
}

/// \endcond

} // namespace internal
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SPECTRAL_LAPLACE_BELTRAMI_H
