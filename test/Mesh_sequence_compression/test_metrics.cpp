// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the metrics: RMSE, KG error, maximum error, rates, the motion compensation error
// and STED, against hand-computed values.

#include "grid_mesh.h"
#include "test_support.h"
#include "tetrahedron_sequence.h"
#include "transformed_sequence.h"

#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>
#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>
#include <sample_sequence.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <map>
#include <chrono>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace MSC = CGAL::Mesh_sequence_compression;
using msc_test::tetrahedron_sequence;

// ---------------------------------------------------------------------------- metrics

MSC_TEST_CASE("metrics/uniform_offset")
{
  // Every vertex of every frame moved by (3, 4, 0): |error| = 5 everywhere.
  const MSC::Mesh_sequence a = tetrahedron_sequence(4);
  MSC::Mesh_sequence b(4, a.triangles());
  for(std::size_t f = 0; f < 4; ++f) {
    std::vector<double> xyz(a.frame(f), a.frame(f) + 12);
    for(std::size_t v = 0; v < 4; ++v) { xyz[3 * v] += 3; xyz[3 * v + 1] += 4; }
    b.append_frame(xyz.data());
  }
  for(double r : MSC::rmse_per_frame(a, b)) MSC_CHECK_CLOSE(r, 5.0, 1e-12);
  MSC_CHECK_CLOSE(MSC::max_vertex_error(a, b), 5.0, 1e-12);
  MSC_CHECK_CLOSE(MSC::rmse(a, b), 5.0, 1e-12);
  // Frame 0 of the tetrahedron: (0,0,0),(1,0,0),(0,1,0),(0,0,1); diagonal sqrt(3).
  for(double r : MSC::relative_rmse_per_frame(a, b)) MSC_CHECK_CLOSE(r, 5.0 / std::sqrt(3.0), 1e-12);
  // KG by hand: numerator 25 per vertex and frame; denominator from centred frames.
  double den = 0;
  for(std::size_t f = 0; f < 4; ++f) {
    double c[3] = {0, 0, 0};
    for(std::size_t v = 0; v < 4; ++v) for(int k = 0; k < 3; ++k) c[k] += a.position(f, v)[k] / 4;
    for(std::size_t v = 0; v < 4; ++v) for(int k = 0; k < 3; ++k) den += std::pow(a.position(f, v)[k] - c[k], 2);
  }
  MSC_CHECK_CLOSE(MSC::kg_error(a, b), 100 * std::sqrt(25.0 * 16 / den), 1e-9);
  MSC_CHECK_CLOSE(MSC::kg_error(a, a), 0.0, 0.0);
}

MSC_TEST_CASE("metrics/kg_hand_computed")
{
  // One frame, two vertices at x = -1 and x = +1 (centroid 0): denominator 2.
  // Decoded at x = -1 and x = +1.5: numerator 0.25. KG = 100*sqrt(0.125).
  MSC::Mesh_sequence a(2, {}), b(2, {});
  std::vector<double> pa = {-1, 0, 0, 1, 0, 0}, pb = {-1, 0, 0, 1.5, 0, 0};
  a.append_frame(pa.data());
  b.append_frame(pb.data());
  MSC_CHECK_CLOSE(MSC::kg_error(a, b), 100 * std::sqrt(0.125), 1e-12);
  MSC_CHECK_CLOSE(MSC::max_vertex_error(a, b), 0.5, 1e-15);
  MSC_CHECK_CLOSE(MSC::rmse_per_frame(a, b)[0], std::sqrt(0.25 / 2), 1e-15);
}

MSC_TEST_CASE("metrics/rate")
{
  MSC_CHECK_CLOSE(MSC::bpvf(8000, 100, 20), 4.0, 0);
  MSC_CHECK_CLOSE(MSC::bpvf_without_frame0(8000, 400, 100, 20), 7600.0 / 1900.0, 1e-15);
}

MSC_TEST_CASE("metrics/mismatch_is_rejected")
{
  const MSC::Mesh_sequence a = tetrahedron_sequence(3), b = tetrahedron_sequence(2);
  MSC_CHECK_THROWS(MSC::kg_error(a, b), MSC::Invalid_input_error, "differ in size");
  MSC_CHECK_THROWS(MSC::motion_compensation_error(a, {0, 1}), MSC::Invalid_input_error, "2 entries for 4 vertices");
}

MSC_TEST_CASE("metrics/partition_agreement")
{
  // the same partition under other names agrees everywhere
  const std::vector<std::size_t> a = {0, 0, 0, 1, 1, 2, 2, 2, 2, 2};
  const std::vector<std::size_t> renamed = {7, 7, 7, 3, 3, 5, 5, 5, 5, 5};
  MSC_CHECK(MSC::partition_agreement(a, renamed) == 1.0);
  // one vertex moved from cluster 2 to cluster 1: 9 of 10
  std::vector<std::size_t> moved = a;
  moved[5] = 1;
  MSC_CHECK(std::abs(MSC::partition_agreement(a, moved) - 0.9) < 1e-15);
  // every vertex its own cluster against one cluster: one vertex is matched
  const std::vector<std::size_t> singletons = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  MSC_CHECK(std::abs(MSC::partition_agreement(std::vector<std::size_t>(10, 0), singletons) - 0.1) < 1e-15);
  // matching is one to one: two clusters of b cannot both take cluster 0 of a
  MSC_CHECK(std::abs(MSC::partition_agreement({0, 0, 0, 0}, {1, 1, 2, 2}) - 0.5) < 1e-15);
  bool thrown = false;
  try { MSC::partition_agreement(a, {0, 1}); } catch(const MSC::Invalid_input_error&) { thrown = true; }
  MSC_CHECK(thrown);
}

MSC_TEST_CASE("metrics/motion_compensation_error")
{
  // Two clusters of the sample, each moved by its own random affine map per frame: E = 0.
  const MSC::Mesh_sequence rest = MSC::examples::make_icosphere(3);
  const std::size_t V = rest.number_of_vertices();
  std::vector<std::size_t> label(V);
  for(std::size_t v = 0; v < V; ++v) label[v] = rest.position(0, v)[2] > 0.1 ? 1 : 0;
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 1);
  MSC::Mesh_sequence seq(V, rest.triangles());
  for(std::size_t f = 0; f < 6; ++f) {
    Eigen::Matrix<double, 3, 4> A[2];
    for(auto& m : A) { for(int i = 0; i < 12; ++i) m.data()[i] = n(rng); }
    if(f == 0) for(auto& m : A) { m.setZero(); m.leftCols<3>().setIdentity(); }
    std::vector<double> xyz(3 * V);
    for(std::size_t v = 0; v < V; ++v) {
      const auto p = rest.position(0, v);
      const Eigen::Vector3d q = A[label[v]] * Eigen::Vector4d(p[0], p[1], p[2], 1);
      for(int k = 0; k < 3; ++k) xyz[3 * v + k] = q[k];
    }
    seq.append_frame(xyz.data());
  }
  MSC_CHECK(MSC::motion_compensation_error(seq, label) < 1e-20);
  // One cluster cannot follow two motions: E > 0; and E is invariant to relabelling.
  const double single = MSC::motion_compensation_error(seq, std::vector<std::size_t>(V, 0));
  MSC_CHECK(single > 1e-3);
  std::vector<std::size_t> swapped(V);
  for(std::size_t v = 0; v < V; ++v) swapped[v] = 1 - label[v];
  MSC_CHECK(MSC::motion_compensation_error(seq, swapped) < 1e-20);
  // Hand check: one vertex per cluster is fitted exactly (minimum-norm), so E = 0.
  std::vector<std::size_t> each(V);
  for(std::size_t v = 0; v < V; ++v) each[v] = v;
  MSC_CHECK(MSC::motion_compensation_error(seq, each) < 1e-20);
}

MSC_TEST_CASE("metrics/motion_compensation_error_translation")
{
  // A rigid cluster translating: exact fit. Half the points displaced by +d in frame 1 only,
  // in a single cluster of a flat line: the analytic least-squares residual is known.
  // Points x = 0,1,2,3 on a line (y = z = 0); frame 1 moves x=2,3 up by h in y.
  // Best affine fit of y over x: y = a x + b, residual of the 4-point regression.
  MSC::Mesh_sequence seq(4, {});
  std::vector<double> f0 = {0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0};
  const double h = 1.0;
  std::vector<double> f1 = {0, 0, 0, 1, 0, 0, 2, h, 0, 3, h, 0};
  seq.append_frame(f0.data());
  seq.append_frame(f1.data());
  // Regression of (0,0,h,h) on x = 0..3: slope 0.4h, intercept -0.1h, residuals
  // (0.1, -0.3, 0.3, -0.1) h, sum of squares 0.2 h^2.
  const double expected = 0.2 * h * h / (4 * 2 * 9.0); // D = 3
  MSC_CHECK_CLOSE(MSC::motion_compensation_error(seq, {0, 0, 0, 0}), expected, 1e-14);
}

// ---------------------------------------------------------------------------- STED

namespace {

typedef std::vector<MSC::Mesh_sequence::Triangle> Triangles;
const Triangles tetrahedron = {{{0, 1, 2}}, {{0, 3, 1}}, {{1, 3, 2}}, {{0, 2, 3}}};
// Frame 0 of the tetrahedron: edges from vertex 0 of length 1, the others sqrt(2); diameter sqrt(2).
const std::vector<double> corner = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};

MSC::Mesh_sequence sequence(std::size_t V, const Triangles& t, const std::vector<std::vector<double> >& frames)
{
  MSC::Mesh_sequence s(V, t);
  for(const auto& x : frames) s.append_frame(x.data());
  return s;
}

std::vector<double> moved(std::vector<double> x, double dx, double dy = 0, double dz = 0)
{
  for(std::size_t i = 0; i < x.size(); i += 3) { x[i] += dx; x[i + 1] += dy; x[i + 2] += dz; }
  return x;
}

// A bumpy grid animated by a travelling wave and a drift: every vertex moves, at varying speeds.
MSC::Mesh_sequence wave_sequence(std::size_t F)
{
  const msc_test::Grid_mesh g = msc_test::grid_mesh(7, 6);
  MSC::Mesh_sequence s(g.V(), g.triangles);
  for(std::size_t f = 0; f < F; ++f) {
    std::vector<double> x = g.xyz;
    for(std::size_t v = 0; v < g.V(); ++v) {
      x[3 * v + 2] += 0.4 * std::sin(0.8 * x[3 * v] + 0.5 * double(f));
      x[3 * v] += 0.05 * double(f * f);
    }
    s.append_frame(x.data());
  }
  return s;
}

// Each frame of `s` mapped by x -> scale * R(angle(f)) x + t(f), R a rotation about (1,2,2)/3.
MSC::Mesh_sequence similar(const MSC::Mesh_sequence& s, double scale, bool same_motion_every_frame)
{
  MSC::Mesh_sequence out(s.number_of_vertices(), s.triangles());
  for(std::size_t f = 0; f < s.number_of_frames(); ++f) {
    const double k = same_motion_every_frame ? 1.0 : 1.0 + double(f);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3 * k, Eigen::Vector3d(1, 2, 2) / 3).toRotationMatrix();
    const Eigen::Vector3d t(0.5 * k, -2 * k, 3);
    std::vector<double> x(3 * s.number_of_vertices());
    for(std::size_t v = 0; v < s.number_of_vertices(); ++v) {
      const auto p = s.position(f, v);
      const Eigen::Vector3d q = scale * (R * Eigen::Vector3d(p[0], p[1], p[2])) + t;
      for(int a = 0; a < 3; ++a) x[3 * v + a] = q[a];
    }
    out.append_frame(x.data());
  }
  return out;
}

MSC::Mesh_sequence with_noise(const MSC::Mesh_sequence& s, double sigma, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, sigma);
  MSC::Mesh_sequence out(s.number_of_vertices(), s.triangles());
  for(std::size_t f = 0; f < s.number_of_frames(); ++f) {
    std::vector<double> x(s.frame(f), s.frame(f) + 3 * s.number_of_vertices());
    for(double& c : x) c += n(rng);
    out.append_frame(x.data());
  }
  return out;
}

// The weighted standard deviation of `ed`, weights `w`.
double weighted_deviation(const std::vector<double>& w, const std::vector<double>& ed)
{
  double sw = 0, m = 0, var = 0;
  for(std::size_t i = 0; i < w.size(); ++i) { sw += w[i]; m += w[i] * ed[i]; }
  m /= sw;
  for(std::size_t i = 0; i < w.size(); ++i) var += w[i] * (ed[i] - m) * (ed[i] - m);
  return std::sqrt(var / sw);
}

} // namespace

MSC_TEST_CASE("metrics/sted_identical_and_similar")
{
  const MSC::Mesh_sequence a = wave_sequence(12);
  const MSC::Sted_evaluator sted(a);
  const MSC::Sted_value zero = sted(a);
  MSC_CHECK(zero.spatial == 0 && zero.temporal == 0 && zero.combined == 0);
  // Every decoded frame scaled by 1.3 (and moved rigidly the same way in every frame): the
  // relative edge differences are all -0.3, so their deviation is 0.
  const MSC::Sted_value scaled = sted(similar(a, 1.3, true));
  MSC_CHECK(scaled.spatial < 1e-13);
  MSC_CHECK(scaled.temporal > 0.01);
  // One rigid motion for all frames: edge lengths and vertex speeds are those of the original.
  const MSC::Sted_value rigid = sted(similar(a, 1.0, true));
  MSC_CHECK(rigid.spatial < 1e-13 && rigid.temporal < 1e-12);
  // A different rigid motion in each frame keeps every frame's shape but not the motion.
  const MSC::Sted_value shaken = sted(similar(a, 1.0, false));
  MSC_CHECK(shaken.spatial < 1e-13);
  MSC_CHECK(shaken.temporal > 0.1);
  MSC_CHECK_CLOSE(shaken.combined, std::hypot(shaken.spatial, 9.144e-5 * shaken.temporal), 1e-15);
  // Dimensionless: scaling and moving original and decoded alike changes nothing.
  const MSC::Mesh_sequence b = with_noise(a, 0.02, 3);
  const MSC::Sted_value r = sted(b), r2 = MSC::Sted_evaluator(similar(a, 7.0, true))(similar(b, 7.0, true));
  MSC_CHECK(r.spatial > 0.001 && r.temporal > 0.001);
  MSC_CHECK_CLOSE(r2.spatial, r.spatial, 1e-12 * r.spatial);
  MSC_CHECK_CLOSE(r2.temporal, r.temporal, 1e-11 * r.temporal);
  // The free function is the evaluator's combined value; an evaluator is reusable.
  MSC_CHECK_CLOSE(MSC::sted(a, b), r.combined, 0.0);
  MSC_CHECK_CLOSE(sted(b).combined, r.combined, 0.0);
  // More noise, more error.
  MSC_CHECK(sted(with_noise(a, 0.04, 3)).spatial > r.spatial);
}

MSC_TEST_CASE("metrics/sted_hand_computed_spatial")
{
  // One frame; vertex 3 of the corner tetrahedron moved from (0,0,1) to (0,0,2). Edge (0,3):
  // 1 -> 2, ed = -1; edges (1,3), (2,3): sqrt(2) -> sqrt(5), ed = 1 - sqrt(5/2); the other
  // three edges are unchanged. Each vertex's one-ring neighbourhood holds all six edges.
  std::vector<double> pulled = corner;
  pulled[11] = 2;
  const double r2 = std::sqrt(2.0), e13 = 1 - std::sqrt(2.5);
  const std::vector<double> w = {1, 1, 1, r2, r2, r2}, ed = {0, 0, -1, 0, e13, e13};
  const double all = weighted_deviation(w, ed);
  const MSC::Sted_value one = MSC::Sted_evaluator(sequence(4, tetrahedron, {corner}))(sequence(4, tetrahedron, {pulled}));
  MSC_CHECK_CLOSE(one.spatial, all, 1e-15);
  MSC_CHECK(one.temporal == 0); // a single frame has no temporal edge
  MSC_CHECK_CLOSE(one.combined, all, 1e-15);
  MSC_CHECK_CLOSE(all, 0.36976, 1e-5); // by hand: weight 3 + 3 sqrt 2, mean -0.36502, variance 0.13672

  // Two tetrahedra, only the first pulled: neighbourhoods do not cross components, and the
  // mean over the 8 vertices halves the value.
  Triangles two = tetrahedron;
  for(const auto& t : tetrahedron) two.push_back({{t[0] + 4, t[1] + 4, t[2] + 4}});
  auto concat = [](std::vector<double> x, const std::vector<double>& y) { x.insert(x.end(), y.begin(), y.end()); return x; };
  const MSC::Mesh_sequence a = sequence(8, two, {concat(corner, moved(corner, 5))});
  const MSC::Mesh_sequence b = sequence(8, two, {concat(pulled, moved(corner, 5))});
  MSC_CHECK_CLOSE(MSC::Sted_evaluator(a)(b).spatial, all / 2, 1e-15);

  // Width 0: a vertex's neighbourhood is its own three edges.
  MSC::Sted_parameters p;
  p.neighbourhood_width = 0;
  const double d0 = std::sqrt(2.0) / 3; // vertex 0: ed (0, 0, -1), equal weights: mean -1/3, variance 2/9
  const double d1 = weighted_deviation({1, r2, r2}, {0, 0, e13});
  const double d3 = weighted_deviation({1, r2, r2}, {-1, e13, e13});
  MSC_CHECK_CLOSE(weighted_deviation({1, 1, 1}, {0, 0, -1}), d0, 1e-15);
  MSC_CHECK_CLOSE(MSC::Sted_evaluator(a, p)(b).spatial, (d0 + 2 * d1 + d3) / 8, 1e-15);
}

MSC_TEST_CASE("metrics/sted_neighbourhood_covering_everything")
{
  // With a neighbourhood wider than the mesh, every vertex sees every edge: STED_s is the
  // length-weighted deviation of all relative edge differences, frame by frame.
  const MSC::Mesh_sequence a = wave_sequence(3), b = with_noise(a, 0.05, 11);
  MSC::Sted_parameters p;
  p.neighbourhood_width = 100;
  double expected = 0;
  for(std::size_t f = 0; f < 3; ++f) {
    std::vector<double> w, ed;
    std::set<std::pair<std::size_t, std::size_t> > edges;
    for(const auto& t : a.triangles())
      for(int i = 0; i < 3; ++i) edges.insert(std::minmax(t[i], t[(i + 1) % 3]));
    for(const auto& e : edges) {
      auto len = [&](const MSC::Mesh_sequence& s) {
        const auto x = s.position(f, e.first), y = s.position(f, e.second);
        return std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) + (x[2] - y[2]) * (x[2] - y[2]));
      };
      w.push_back(len(a));
      ed.push_back((len(a) - len(b)) / len(a));
    }
    expected += weighted_deviation(w, ed) / 3;
  }
  const MSC::Sted_evaluator wide(a, p);
  MSC_CHECK_CLOSE(wide.mean_neighbourhood_size(), double(wide.number_of_edges()), 0);
  MSC_CHECK_CLOSE(wide(b).spatial, expected, 1e-14);
  MSC_CHECK(MSC::Sted_evaluator(a)(b).spatial < expected); // local deviations are smaller here
}

MSC_TEST_CASE("metrics/sted_temporal_closed_form")
{
  // The original tetrahedron translates by a, then by 2a; the decoded one stays still. The
  // diameter is sqrt(2), so the original temporal edges have lengths l1 = sqrt(a^2/2 + dt^2)
  // and l2 = sqrt(2 a^2 + dt^2), the decoded ones dt. The decoded shape is exact: STED_s = 0.
  const double a = 0.01, dt = 0.0003;
  const MSC::Mesh_sequence orig = sequence(4, tetrahedron, {corner, moved(corner, a), moved(corner, 3 * a)});
  const MSC::Mesh_sequence still = sequence(4, tetrahedron, {corner, corner, corner});
  const double l1 = std::sqrt(a * a / 2 + dt * dt), l2 = std::sqrt(2 * a * a + dt * dt);
  const MSC::Sted_evaluator sted(orig);
  MSC_CHECK_CLOSE(sted.diameter(), std::sqrt(2.0), 1e-15);
  const MSC::Sted_value r = sted(still);
  MSC_CHECK(r.spatial < 1e-15);
  // Window 5 covers both edges: both are divided by (l1 + l2) / 2.
  const double expected = ((l1 - dt) + (l2 - dt)) / ((l1 + l2) / 2) / 2;
  MSC_CHECK_CLOSE(r.temporal, expected, 1e-13);
  MSC_CHECK_CLOSE(r.combined, 9.144e-5 * expected, 1e-17);
  // Window 1: frame 1 averages edges 1 and 2 (f - 1 < g <= f + 1), frame 2 only edge 2.
  MSC::Sted_parameters p;
  p.speed_window = 1;
  MSC_CHECK_CLOSE(MSC::Sted_evaluator(orig, p)(still).temporal, ((l1 - dt) / ((l1 + l2) / 2) + (l2 - dt) / l2) / 2, 1e-13);

  // Uniform scaling by s of a sequence moving at constant speed a: every decoded temporal edge
  // is sqrt(s^2 a^2/2 + dt^2), every original one l1, which is also the mean.
  const double s = 1.5;
  std::vector<std::vector<double> > fo, fs;
  for(int f = 0; f < 8; ++f) {
    fo.push_back(moved(corner, a * f));
    std::vector<double> x = fo.back();
    for(double& c : x) c *= s;
    fs.push_back(x);
  }
  const MSC::Sted_value u = MSC::Sted_evaluator(sequence(4, tetrahedron, fo))(sequence(4, tetrahedron, fs));
  MSC_CHECK(u.spatial < 1e-15);
  MSC_CHECK_CLOSE(u.temporal, (std::sqrt(s * s * a * a / 2 + dt * dt) - l1) / l1, 1e-12);
}

MSC_TEST_CASE("metrics/sted_degenerate_and_bad_input")
{
  // An edge of zero original length is ignored, not a NaN.
  std::vector<double> pinched = corner;
  pinched[9] = pinched[10] = pinched[11] = 0; // vertex 3 on vertex 0
  const MSC::Mesh_sequence a = sequence(4, tetrahedron, {pinched, moved(pinched, 0.1)});
  const MSC::Sted_evaluator sted(a);
  MSC_CHECK(sted(a).combined == 0);
  const MSC::Sted_value noisy = sted(with_noise(a, 0.01, 5));
  MSC_CHECK(std::isfinite(noisy.combined) && noisy.spatial > 0);

  // The decoded triangles may come in another order and orientation.
  const MSC::Mesh_sequence g = wave_sequence(4), h = with_noise(g, 0.01, 9);
  Triangles shuffled = g.triangles();
  std::reverse(shuffled.begin(), shuffled.end());
  for(auto& t : shuffled) std::rotate(t.begin(), t.begin() + 1, t.end());
  MSC::Mesh_sequence h2(g.number_of_vertices(), shuffled);
  for(std::size_t f = 0; f < 4; ++f) h2.append_frame(h.frame(f));
  MSC_CHECK_CLOSE(MSC::Sted_evaluator(g)(h2).combined, MSC::sted(g, h), 0);

  // Other connectivity: the diagonal of one grid cell flipped (same triangle count).
  Triangles flipped = g.triangles();
  const auto t0 = flipped[0], t1 = flipped[1]; // (a,b,d), (a,d,c) -> (a,b,c), (b,d,c)
  flipped[0] = {{t0[0], t0[1], t1[2]}};
  flipped[1] = {{t0[1], t0[2], t1[2]}};
  MSC::Mesh_sequence other(g.number_of_vertices(), flipped);
  for(std::size_t f = 0; f < 4; ++f) other.append_frame(g.frame(f));
  MSC_CHECK_THROWS(MSC::sted(g, other), MSC::Invalid_input_error, "connectivity");
  MSC::Mesh_sequence fewer(g.number_of_vertices(), Triangles(g.triangles().begin() + 1, g.triangles().end()));
  for(std::size_t f = 0; f < 4; ++f) fewer.append_frame(g.frame(f));
  MSC_CHECK_THROWS(MSC::sted(g, fewer), MSC::Invalid_input_error, "connectivity");
  MSC_CHECK_THROWS(MSC::sted(tetrahedron_sequence(3), tetrahedron_sequence(2)), MSC::Invalid_input_error, "differ in size");
  MSC_CHECK_THROWS(MSC::Sted_evaluator(MSC::Mesh_sequence(4, tetrahedron)), MSC::Invalid_input_error, "no frame");
  MSC_CHECK_THROWS(MSC::Sted_evaluator(sequence(4, {}, {corner})), MSC::Invalid_input_error, "no triangle");
  MSC_CHECK_THROWS(MSC::Sted_evaluator(sequence(4, tetrahedron, {std::vector<double>(12, 1.0)})),
                   MSC::Invalid_input_error, "single point");
  MSC::Sted_parameters p;
  p.frame_distance = 0;
  MSC_CHECK_THROWS(MSC::Sted_evaluator(g, p), MSC::Invalid_input_error, "frame_distance");
  p = MSC::Sted_parameters();
  p.speed_window = 0;
  MSC_CHECK_THROWS(MSC::Sted_evaluator(g, p), MSC::Invalid_input_error, "speed_window");
}

namespace {

// E(Pi) of a partition, the KG error and STED of a perturbed copy, in units 10^k (equal to
// 1e-9) and at offsets of 10^2 and 10^4 diagonals with the positions rounded to float32. There
// the metrics must equal, to 1e-6, their values on the same rounded data brought back to the
// origin: what changes is the data (float32 keeps fewer bits of the shape far out), not the
// metric; that change is printed, and bounded by `tol` at 10^2 diagonals.
void check_metrics_invariance(const MSC::Mesh_sequence& seq, const std::vector<std::size_t>& label,
                              const std::vector<int>& scales, double tol)
{
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0, 1);
  const double D = MSC::bounding_box_diagonal(seq);
  MSC::Mesh_sequence noisy(seq.number_of_vertices(), seq.triangles());
  std::vector<double> xyz;
  for(std::size_t f = 0; f < seq.number_of_frames(); ++f) {
    xyz.assign(seq.frame(f), seq.frame(f) + 3 * seq.number_of_vertices());
    for(double& t : xyz) t += 1e-3 * D * n(rng);
    noisy.append_frame(static_cast<const double*>(xyz.data()));
  }
  auto metrics = [&](const MSC::Mesh_sequence& a, const MSC::Mesh_sequence& b) {
    return std::array<double, 3>{{MSC::motion_compensation_error(a, label), MSC::kg_error(a, b), MSC::sted(a, b)}};
  };
  auto change = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    double c = 0;
    for(int i = 0; i < 3; ++i) c = (std::max)(c, std::abs(a[i] / b[i] - 1));
    return c;
  };
  const std::array<double, 3> original = metrics(seq, noisy);
  std::map<double, std::array<double, 2> > worst; // by offset: change of the metric, change of the data
  for(int k : scales)
    for(double far : {0.0, 1e2, 1e4}) {
      const double s = msc_test::power_of_ten(k);
      const Eigen::Vector3d o = far * s * D * Eigen::Vector3d(0.6, -0.8, 0.0);
      const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
      const MSC::Mesh_sequence a = msc_test::transformed_sequence(seq, s, o, I, far > 0);
      const MSC::Mesh_sequence b = msc_test::transformed_sequence(noisy, s, o, I, far > 0);
      const std::array<double, 3> m = metrics(a, b);
      const std::array<double, 3> back =
        far > 0 ? metrics(msc_test::transformed_sequence(a, 1 / s, -o / s), msc_test::transformed_sequence(b, 1 / s, -o / s))
                : original;
      std::array<double, 2>& w = worst[far];
      w[0] = (std::max)(w[0], change(m, back));
      w[1] = (std::max)(w[1], change(back, original));
      MSC_CHECK(change(m, back) <= (far > 0 ? 1e-6 : 1e-9));
      if(far <= 1e2) MSC_CHECK(change(back, original) <= tol);
    }
  for(const auto& w : worst)
    std::cout << "  offset " << w.first << " D" << (w.first > 0 ? " (float32)" : "") << ", units 1e" << scales.front()
              << "..1e" << scales.back() << ": largest relative change of E(Pi), KG, STED " << w.second[0]
              << " (metric), " << w.second[1] << " (data)" << std::endl;
}

} // namespace

MSC_TEST_CASE("metrics/invariance_to_units_and_place")
{
  // The sample (642 vertices, 8 frames) by octant of frame 0, with one single-vertex cluster
  // (fitted exactly, minimum-norm) in units 10^-6 to 10^6.
  const MSC::Mesh_sequence seq = MSC::examples::make_sample_sequence(3, 8);
  std::vector<std::size_t> label(seq.number_of_vertices());
  for(std::size_t v = 0; v < label.size(); ++v) {
    const auto p = seq.position(0, v);
    label[v] = (p[0] > 0 ? 1 : 0) + (p[1] > 0 ? 2 : 0) + (p[2] > 0 ? 4 : 0);
  }
  label[0] = 8;
  std::vector<int> scales;
  for(int k = -6; k <= 6; ++k) scales.push_back(k);
  check_metrics_invariance(seq, label, scales, 1e-3);
}

// ---------------------------------------------------------------------------- shared data

MSC_TEST_CASE("data/motion_compensation_error_nested_partitions")
{
  // On real sequences: a finer partition (each cluster split in two) can never fit worse,
  // since each of its clusters' least-squares problems has a superset of the freedom.
  const auto dir = msc_test::require_data_dir();
  for(const char* name : {"cow", "horse_gallop"}) {
    const std::string base = (dir / name / name).string();
    const MSC::Mesh_sequence seq = MSC::IO::read_mesh_sequence(base + "_frame0000.obj", {base + ".pc2"});
    const std::size_t V = seq.number_of_vertices();
    std::vector<std::size_t> coarse(V), fine(V);
    for(std::size_t v = 0; v < V; ++v) {
      const auto p = seq.position(0, v);
      coarse[v] = p[0] > 0 ? 1 : 0;
      fine[v] = 2 * coarse[v] + (p[1] > 1 ? 1 : 0);
    }
    const double e1 = MSC::motion_compensation_error(seq, std::vector<std::size_t>(V, 0));
    const double e2 = MSC::motion_compensation_error(seq, coarse);
    const double e4 = MSC::motion_compensation_error(seq, fine);
    std::cout << name << ": E(1 cluster) = " << e1 << ", E(2) = " << e2 << ", E(4) = " << e4 << std::endl;
    MSC_CHECK(e1 > 0);
    MSC_CHECK(e2 <= e1 * (1 + 1e-12));
    MSC_CHECK(e4 <= e2 * (1 + 1e-12));
    // The sequence's frame 0 moves nowhere from itself: KG of the sequence against itself is 0.
    MSC_CHECK(MSC::kg_error(seq, seq) == 0.0);
  }
}

MSC_TEST_CASE("data/metrics_invariance_to_units_and_place")
{
  const auto dir = msc_test::require_data_dir();
  for(const char* name : {"cow", "horse_gallop"}) {
    const std::string base = (dir / name / name).string();
    const MSC::Mesh_sequence seq = MSC::IO::read_mesh_sequence(base + "_frame0000.obj", {base + ".pc2"});
    std::vector<std::size_t> label(seq.number_of_vertices());
    for(std::size_t v = 0; v < label.size(); ++v) {
      const auto p = seq.position(0, v);
      label[v] = (p[0] > 0 ? 1 : 0) + (p[1] > 1 ? 2 : 0);
    }
    check_metrics_invariance(seq, label, {-6, 0, 6}, 1e-3);
  }
}

MSC_TEST_CASE("data/sted_dance")
{
  // On Dance (7061 vertices, 201 frames): 0 against itself, 0 spatial error for a rigidly
  // moved and scaled copy, and the time of one evaluation, which the benchmark repeats.
  const auto dir = msc_test::require_data_dir() / "dance";
  const MSC::Mesh_sequence seq = MSC::IO::read_mesh_sequence(
      (dir / "dance_frame0000.obj").string(), {(dir / "dance_part1.pc2").string(), (dir / "dance_part2.pc2").string()});
  const auto t0 = std::chrono::steady_clock::now();
  const MSC::Sted_evaluator sted(seq);
  const auto t1 = std::chrono::steady_clock::now();
  const MSC::Sted_value self = sted(seq);
  const auto t2 = std::chrono::steady_clock::now();
  MSC_CHECK(self.combined == 0);
  MSC_CHECK(sted(similar(seq, 0.5, true)).spatial < 1e-12);
  const MSC::Sted_value noisy = sted(with_noise(seq, 1e-3 * sted.diameter(), 1));
  std::cout << "dance: " << sted.number_of_edges() << " edges, " << sted.mean_neighbourhood_size()
            << " edges per neighbourhood, diameter " << sted.diameter() << "; noise 1e-3 D: STED_s "
            << noisy.spatial << ", STED_t " << noisy.temporal << ", STED " << noisy.combined << "; setup "
            << std::chrono::duration<double>(t1 - t0).count() << " s, one evaluation "
            << std::chrono::duration<double>(t2 - t1).count() << " s" << std::endl;
  MSC_CHECK(noisy.spatial > 0 && noisy.temporal > 0);
}

MSC_TEST_MAIN()
