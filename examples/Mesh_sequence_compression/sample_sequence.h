// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's own sample: an animated, articulated creature (a body with a head, two arms,
// two legs and a tail, each limb with two bones) made procedurally, so the repository ships
// a generator and no data file. Used by the demo, the examples and the tests.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_EXAMPLES_SAMPLE_SEQUENCE_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_EXAMPLES_SAMPLE_SEQUENCE_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
namespace examples {

/// A unit icosphere: the icosahedron with `level` midpoint subdivisions, projected on the
/// sphere; 10*4^level + 2 vertices.
inline Mesh_sequence make_icosphere(unsigned level, double radius = 1.0)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Mesh_sequence::Triangle> f = {
    {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
    {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
    {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for(auto& q : p) q.normalize();
  for(unsigned l = 0; l < level; ++l) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if(it != mid.end()) return it->second;
      p.push_back((p[a] + p[b]).normalized());
      mid.emplace(key, p.size() - 1);
      return p.size() - 1;
    };
    std::vector<Mesh_sequence::Triangle> g;
    g.reserve(4 * f.size());
    for(const auto& tr : f) {
      const std::size_t a = midpoint(tr[0], tr[1]), b = midpoint(tr[1], tr[2]), c = midpoint(tr[2], tr[0]);
      g.push_back({tr[0], a, c});
      g.push_back({tr[1], b, a});
      g.push_back({tr[2], c, b});
      g.push_back({a, b, c});
    }
    f.swap(g);
  }
  Mesh_sequence seq(p.size(), f);
  std::vector<double> xyz;
  for(const auto& q : p) { xyz.push_back(radius * q.x()); xyz.push_back(radius * q.y()); xyz.push_back(radius * q.z()); }
  seq.append_frame(xyz.data());
  return seq;
}

/// \cond SKIP_IN_MANUAL
namespace internal {
struct Limb {
  Eigen::Vector3d axis; // rest direction from the body centre
  double cap;           // angular radius (radians) of the part of the sphere that becomes the limb
  double length;        // how far the tip reaches beyond the body
  double swing, bend, phase; // animation amplitudes (radians) and phase
};
inline double smoothstep(double e0, double e1, double x)
{
  const double s = (std::min)(1.0, (std::max)(0.0, (x - e0) / (e1 - e0)));
  return s * s * (3 - 2 * s);
}
} // namespace internal
/// \endcond

/// The sample creature: a star-shaped body of `10*4^level + 2` vertices with six limbs
/// (head, arms, legs, tail), animated over `frames` frames by linear blend skinning of
/// two bones per limb, while the body walks forward and turns. Frame 0 is the rest pose.
/// Level 4 gives 2,562 vertices. The motion is articulated but not piecewise affine
/// (joints blend smoothly), as in real character animation.
inline Mesh_sequence make_sample_sequence(unsigned level = 4, std::size_t frames = 120)
{
  using Eigen::Vector3d;
  const double R = 1.0;
  const double d20 = 20 * M_PI / 180, d40 = 40 * M_PI / 180;
  const std::vector<internal::Limb> limbs = {
    {Vector3d(0, 0, 1), 0.50, 0.45, 0.35, 0.20, 0.0},                           // head
    {Vector3d(std::cos(d20), 0, std::sin(d20)), 0.55, 1.40, 0.70, 0.90, 0.0},   // arms
    {Vector3d(-std::cos(d20), 0, std::sin(d20)), 0.55, 1.40, 0.70, 0.90, M_PI},
    {Vector3d(std::sin(d40), 0, -std::cos(d40)), 0.58, 1.60, 0.55, 0.80, M_PI}, // legs
    {Vector3d(-std::sin(d40), 0, -std::cos(d40)), 0.58, 1.60, 0.55, 0.80, 0.0},
    {Vector3d(0, -1, -0.3).normalized(), 0.42, 1.10, 0.45, 0.50, M_PI / 2}};    // tail

  Mesh_sequence sphere = make_icosphere(level, 1.0);
  const std::size_t V = sphere.number_of_vertices();

  // Rest pose: each limb's cap of the sphere is mapped onto a tube with a rounded tip
  // (s, the angle from the limb axis over the cap's radius, runs from the tip, s = 0, to the
  // root, s = 1, where the tube flares back into the sphere).
  std::vector<Vector3d> rest(V);
  std::vector<int> limb_of(V, -1);
  std::vector<double> height(V, 0.0); // distance along the limb axis
  for(std::size_t v = 0; v < V; ++v) {
    const double* q = sphere.frame(0) + 3 * v;
    const Vector3d d(q[0], q[1], q[2]);
    rest[v] = R * d;
    for(std::size_t j = 0; j < limbs.size(); ++j) {
      const internal::Limb& L = limbs[j];
      const double alpha = std::acos((std::max)(-1.0, (std::min)(1.0, d.dot(L.axis))));
      if(alpha >= L.cap) continue;
      const double s = alpha / L.cap;
      const Vector3d radial = (d - d.dot(L.axis) * L.axis).normalized();
      const double rim_r = R * std::sin(L.cap), rim_h = R * std::cos(L.cap);
      const double tube_r = 0.55 * rim_r, tip = R + L.length, root_h = rim_h + 0.15 * R;
      const double s_tip = 0.22, s_root = 0.78;
      double h, rho;
      if(s < s_tip) {        // hemispherical tip
        const double beta = 0.5 * M_PI * s / s_tip;
        h = tip - tube_r + tube_r * std::cos(beta);
        rho = tube_r * std::sin(beta);
      } else if(s < s_root) { // the tube
        const double u = (s - s_tip) / (s_root - s_tip);
        h = (tip - tube_r) + u * (root_h - (tip - tube_r));
        rho = tube_r;
      } else {               // flare into the body
        const double u = internal::smoothstep(0, 1, (s - s_root) / (1 - s_root));
        h = root_h + u * (rim_h - root_h);
        rho = tube_r + u * (rim_r - tube_r);
      }
      if(alpha < 1e-12) { h = tip; rho = 0; }
      rest[v] = h * L.axis + (alpha < 1e-12 ? Vector3d::Zero() : Vector3d(rho * radial));
      limb_of[v] = int(j);
      height[v] = h;
    }
  }

  Mesh_sequence seq(V, sphere.triangles());
  seq.reserve_frames(frames);
  std::vector<double> xyz(3 * V);
  for(std::size_t f = 0; f < frames; ++f) {
    const double time = 2 * M_PI * double(f) / 48.0;
    const double ramp = (std::min)(1.0, double(f) / 12.0); // frame 0 is the rest pose
    std::vector<Eigen::Affine3d> upper(limbs.size()), lower(limbs.size());
    for(std::size_t j = 0; j < limbs.size(); ++j) {
      const internal::Limb& L = limbs[j];
      Vector3d side = L.axis.cross(Vector3d(0, 1, 0));
      if(side.norm() < 1e-6) side = Vector3d(1, 0, 0);
      side.normalize();
      const Vector3d hip = 0.9 * R * L.axis, knee = (R + 0.5 * L.length) * L.axis;
      const double swing = ramp * L.swing * std::sin(time + L.phase);
      const double bend = ramp * L.bend * (0.5 + 0.5 * std::sin(time + L.phase + 1.0));
      upper[j] = Eigen::Translation3d(hip) * Eigen::AngleAxisd(swing, side) * Eigen::Translation3d(-hip);
      lower[j] = upper[j] * Eigen::Translation3d(knee) * Eigen::AngleAxisd(bend, side)
               * Eigen::Translation3d(-knee);
    }
    const Eigen::Affine3d body = Eigen::Translation3d(0.04 * double(f), 0, 0.08 * ramp * std::sin(2 * time))
                               * Eigen::AngleAxisd(0.3 * ramp * std::sin(0.5 * time), Vector3d(0, 0, 1));
    for(std::size_t v = 0; v < V; ++v) {
      Vector3d p = rest[v];
      if(limb_of[v] >= 0) {
        const internal::Limb& L = limbs[std::size_t(limb_of[v])];
        const double wu = internal::smoothstep(0.75 * R, 1.05 * R, height[v]);
        const double wl = internal::smoothstep(R + 0.4 * L.length, R + 0.6 * L.length, height[v]);
        const std::size_t j = std::size_t(limb_of[v]);
        p = (1 - wu) * p + (wu - wl) * (upper[j] * p) + wl * (lower[j] * p);
      }
      p = body * p;
      xyz[3 * v] = p.x(); xyz[3 * v + 1] = p.y(); xyz[3 * v + 2] = p.z();
    }
    seq.append_frame(xyz.data());
  }
  return seq;
}

} // namespace examples
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_EXAMPLES_SAMPLE_SEQUENCE_H
