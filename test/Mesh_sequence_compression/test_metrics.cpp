// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the metrics: RMSE, KG error, maximum error, rates and the motion compensation
// error, against hand-computed values.

#include "test_support.h"
#include "tetrahedron_sequence.h"

#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>
#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>
#include <sample_sequence.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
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

MSC_TEST_MAIN()
