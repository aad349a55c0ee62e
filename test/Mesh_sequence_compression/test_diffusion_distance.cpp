// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Heat_kernel_diffusion_distance_3 against known truths: the spectra of the sphere and of the
// Neumann square, the metric axioms, rigid and scale invariance, heat conservation, several
// components, mesh and kernel independence, degenerate and invalid input, the CLI.

#include "test_support.h"
#include "diffusion_test_meshes.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Heat_kernel_diffusion_distance_3.h>
#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include "mesh_sequence_codec/spectrum.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Heat_kernel_diffusion_distance_3<Mesh> Diffusion;
namespace MSC = CGAL::Mesh_sequence_compression;
namespace MSCP = CGAL::Mesh_sequence_compression::parameters;
using msc_test::Soup;

const double pi = 3.14159265358979323846;

Mesh::Vertex_index vid(std::size_t i) { return Mesh::Vertex_index(static_cast<Mesh::size_type>(i)); }

// An asymmetric, bumpy closed surface (no repeated eigenvalues).
Soup bumpy_sphere(int levels)
{
  Soup s = msc_test::icosphere(levels);
  for(auto& p : s.points)
  {
    const double f = 1. + 0.25 * std::sin(3. * p[0] + 1.) * std::cos(2. * p[1]) + 0.15 * p[2] * p[2] + 0.1 * p[0];
    for(double& x : p) x *= f;
    p[0] *= 1.3;
  }
  return s;
}

Soup transformed(Soup s, double scale, double angle, std::array<double, 3> shift)
{
  const double c = std::cos(angle), sn = std::sin(angle);
  for(auto& p : s.points)
  {
    // rotation about the axis (1, 1, 1) / sqrt(3) (Rodrigues), then scale and shift
    const double k = 1. / std::sqrt(3.);
    const double kx = k, ky = k, kz = k;
    const double dot = kx * p[0] + ky * p[1] + kz * p[2];
    const double cx = ky * p[2] - kz * p[1], cy = kz * p[0] - kx * p[2], cz = kx * p[1] - ky * p[0];
    const std::array<double, 3> r = {p[0] * c + cx * sn + kx * dot * (1 - c),
                                     p[1] * c + cy * sn + ky * dot * (1 - c),
                                     p[2] * c + cz * sn + kz * dot * (1 - c)};
    for(int i = 0; i < 3; ++i) p[static_cast<std::size_t>(i)] = scale * r[static_cast<std::size_t>(i)] + shift[static_cast<std::size_t>(i)];
  }
  return s;
}

double relative_error(double a, double b) { return std::abs(a - b) / std::abs(b); }

// Max over the components c of |Phi_c^T M_c Phi_c - I|.
double orthonormality_error(const Diffusion& dd)
{
  double worst = 0.;
  for(std::size_t c = 0; c < dd.number_of_connected_components(); ++c)
  {
    const Eigen::MatrixXd& phi = dd.eigenvectors(c);
    Eigen::VectorXd m(phi.rows());
    for(Eigen::Index i = 0; i < phi.rows(); ++i)
      m[i] = dd.vertex_areas()[dd.component_vertices(c)[static_cast<std::size_t>(i)]];
    const Eigen::MatrixXd g = phi.transpose() * m.asDiagonal() * phi;
    worst = (std::max)(worst, (g - Eigen::MatrixXd::Identity(g.rows(), g.cols())).cwiseAbs().maxCoeff());
  }
  return worst;
}

} // namespace

MSC_TEST_CASE("sphere/eigenvalues_are_l(l+1)/r^2")
{
  const double r = 2.;
  const Mesh tm = msc_test::to_mesh<Mesh>(msc_test::icosphere(5, r)); // 10242 vertices
  MSC_REQUIRE(num_vertices(tm) >= 10000);
  const Diffusion dd(tm, MSCP::number_of_eigenpairs(36)); // l = 0..5 complete
  MSC_REQUIRE(dd.number_of_eigenpairs() == 36);
  const std::vector<double>& ev = dd.eigenvalues(0);
  MSC_CHECK(ev[0] == 0.);
  MSC_CHECK(std::is_sorted(ev.begin(), ev.end()));
  // eigenvalue i (i >= 1) belongs to degree l = floor(sqrt(i)): multiplicity 2l+1
  double worst = 0.;
  for(std::size_t i = 1; i <= 25; ++i)
  {
    const double l = std::floor(std::sqrt(double(i)));
    const double exact = l * (l + 1.) / (r * r);
    worst = (std::max)(worst, relative_error(ev[i], exact));
    MSC_CHECK(relative_error(ev[i], exact) < 0.01);
  }
  std::cout << "  sphere: worst relative error of the first 25 non-zero eigenvalues " << worst << std::endl;
  // multiplicities: exactly 2l+1 eigenvalues within 1% of l(l+1)/r^2, for l = 1..5
  for(int l = 1; l <= 5; ++l)
  {
    const double exact = l * (l + 1.) / (r * r);
    const auto n = std::count_if(ev.begin(), ev.end(), [&](double x) { return relative_error(x, exact) < 0.01; });
    MSC_CHECK(n == 2 * l + 1);
  }
  MSC_CHECK(orthonormality_error(dd) < 1e-8);
  MSC_CHECK_CLOSE(dd.total_area(), 4. * pi * r * r, 0.01 * 4. * pi * r * r);
  MSC_CHECK(dd.number_of_connected_components() == 1);
}

MSC_TEST_CASE("square/neumann_eigenvalues_are_pi^2(m^2+n^2)")
{
  const Mesh tm = msc_test::to_mesh<Mesh>(msc_test::square_grid(64)); // 4225 vertices, open boundary
  const Diffusion dd(tm, MSCP::number_of_eigenpairs(10));
  const double expected[10] = {0, 1, 1, 2, 4, 4, 5, 5, 8, 9};
  MSC_CHECK(dd.eigenvalues(0)[0] == 0.);
  for(std::size_t i = 1; i < 10; ++i)
    MSC_CHECK(relative_error(dd.eigenvalues(0)[i], pi * pi * expected[i]) < 0.01);
  MSC_CHECK(orthonormality_error(dd) < 1e-8);
  MSC_CHECK_CLOSE(dd.total_area(), 1., 1e-12);
}

MSC_TEST_CASE("metric/symmetry_triangle_inequality_heat_identities")
{
  Mesh tm = msc_test::to_mesh<Mesh>(bumpy_sphere(3)); // 642 vertices: sparse path
  const Diffusion dd(tm, MSCP::number_of_eigenpairs(60));
  const std::size_t nv = dd.number_of_vertices();
  MSC_CHECK(dd.diffusion_time() == dd.default_diffusion_time());
  MSC_CHECK_CLOSE(dd.diffusion_time() * dd.eigenvalues(0)[1], 0.25, 1e-12);
  MSC_CHECK(dd.diffusion_time(0) == dd.diffusion_time());
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, nv - 1);
  double scale = 0.;
  std::vector<double> from0;
  dd.squared_distances_from(0, from0);
  for(double d : from0) scale = (std::max)(scale, d);
  MSC_REQUIRE(scale > 0.);
  int violations = 0;
  for(int trial = 0; trial < 2000; ++trial)
  {
    const std::size_t u = pick(rng), v = pick(rng), w = pick(rng);
    const double duv = dd.squared_distance(u, v), dvu = dd.squared_distance(v, u);
    MSC_CHECK(std::abs(duv - dvu) <= 1e-14 * scale);
    if(std::sqrt(dd.squared_distance(u, w)) > std::sqrt(duv) + std::sqrt(dd.squared_distance(v, w)) + 1e-12 * std::sqrt(scale))
      ++violations;
  }
  MSC_CHECK(violations == 0);
  for(std::size_t u = 0; u < nv; u += 37)
    MSC_CHECK(dd.squared_distance(u, u) == 0.);

  // squared_distances_from agrees with squared_distance, and with the formula from the eigenpairs
  const std::size_t s = 123;
  std::vector<double> row;
  dd.squared_distances_from(s, row);
  const Eigen::MatrixXd& phi = dd.eigenvectors(0);
  MSC_REQUIRE(std::size_t(phi.rows()) == nv && std::size_t(phi.cols()) == dd.number_of_eigenpairs());
  const Eigen::Index rs = Eigen::Index(dd.index_in_component(s));
  for(std::size_t v = 0; v < nv; v += 11)
  {
    double d = 0.;
    const Eigen::Index rv = Eigen::Index(dd.index_in_component(v));
    MSC_CHECK(dd.component_vertices(0)[std::size_t(rv)] == v);
    for(std::size_t i = 0; i < dd.number_of_eigenpairs(); ++i)
    {
      const double diff = phi(rs, Eigen::Index(i)) - phi(rv, Eigen::Index(i));
      d += std::exp(-2. * dd.eigenvalues(0)[i] * dd.diffusion_time()) * diff * diff;
    }
    MSC_CHECK_CLOSE(row[v], d, 1e-12 * scale);
    MSC_CHECK_CLOSE(row[v], dd.squared_distance(s, v), 1e-12 * scale);
  }
  // property-map form
  auto dmap = tm.add_property_map<Mesh::Vertex_index, double>("v:d2", -1.).first;
  dd.squared_distances_from(vid(s), dmap);
  for(std::size_t v = 0; v < nv; v += 13) MSC_CHECK(dmap[vid(v)] == row[v]);

  // heat conservation: sum_v a_v k_t(u, v) = 1 (exact for the truncated kernel: only the
  // constant mode has a non-zero integral)
  for(std::size_t u : {std::size_t(0), std::size_t(200), std::size_t(641)})
  {
    double heat = 0.;
    for(std::size_t v = 0; v < nv; ++v) heat += dd.vertex_areas()[v] * dd.heat_kernel(u, v);
    MSC_CHECK_CLOSE(heat, 1., 1e-9);
    // d_t^2(u, v) = k_2t(u, u) + k_2t(v, v) - 2 k_2t(u, v)
    Diffusion d2t = dd;
    d2t.set_diffusion_time(2. * dd.diffusion_time());
    const std::size_t v = (u + 300) % nv;
    MSC_CHECK_CLOSE(dd.squared_distance(u, v),
                    d2t.heat_kernel(u, u) + d2t.heat_kernel(v, v) - 2. * d2t.heat_kernel(u, v), 1e-9 * scale);
    MSC_CHECK_CLOSE(dd.heat_kernel(vid(u), vid(v)), dd.heat_kernel(vid(v), vid(u)), 1e-15);
  }

  // eccentricity: closed form against the brute-force area-weighted mean of d_t^2
  for(std::size_t u = 0; u < nv; u += 71)
  {
    std::vector<double> d;
    dd.squared_distances_from(u, d);
    double e = 0.;
    for(std::size_t v = 0; v < nv; ++v) e += dd.vertex_areas()[v] * d[v];
    e /= dd.total_area();
    MSC_CHECK_CLOSE(dd.diffusion_eccentricities()[u], e, 1e-9 * e);
  }
  // set_diffusion_time: eccentricities follow
  Diffusion later = dd;
  later.set_diffusion_time(4. * dd.diffusion_time());
  for(std::size_t u = 0; u < nv; u += 97)
    MSC_CHECK(later.diffusion_eccentricities()[u] < dd.diffusion_eccentricities()[u]);
  MSC_CHECK(later.eigenvalues(0) == dd.eigenvalues(0));
}

MSC_TEST_CASE("invariance/rigid_motion_and_uniform_scaling")
{
  const Soup base = bumpy_sphere(3);
  const Mesh tm = msc_test::to_mesh<Mesh>(base);
  const Mesh moved = msc_test::to_mesh<Mesh>(transformed(base, 1., 0.7, {{3., -2., 5.}}));
  const double s = 3.;
  const Mesh scaled = msc_test::to_mesh<Mesh>(transformed(base, s, 0., {{0., 0., 0.}}));
  const Diffusion a(tm, MSCP::number_of_eigenpairs(40));
  const Diffusion b(moved, MSCP::number_of_eigenpairs(40));
  const Diffusion c(scaled, MSCP::number_of_eigenpairs(40));
  for(std::size_t i = 1; i < 40; ++i)
  {
    MSC_CHECK(relative_error(b.eigenvalues(0)[i], a.eigenvalues(0)[i]) < 1e-8);
    MSC_CHECK(relative_error(c.eigenvalues(0)[i] * s * s, a.eigenvalues(0)[i]) < 1e-8);
  }
  MSC_CHECK(relative_error(b.diffusion_time(), a.diffusion_time()) < 1e-8);
  MSC_CHECK(relative_error(c.diffusion_time(), s * s * a.diffusion_time()) < 1e-8); // scale-aware default
  std::vector<double> da, db, dc;
  for(std::size_t src : {std::size_t(5), std::size_t(400)})
  {
    a.squared_distances_from(src, da);
    b.squared_distances_from(src, db);
    c.squared_distances_from(src, dc);
    const double scale = *std::max_element(da.begin(), da.end());
    for(std::size_t v = 0; v < da.size(); ++v)
    {
      MSC_CHECK_CLOSE(db[v], da[v], 1e-7 * scale);
      MSC_CHECK_CLOSE(dc[v] * s * s, da[v], 1e-7 * scale);
    }
  }
  for(std::size_t v = 0; v < a.number_of_vertices(); v += 17)
  {
    MSC_CHECK(relative_error(c.diffusion_eccentricities()[v] * s * s, a.diffusion_eccentricities()[v]) < 1e-7);
    MSC_CHECK(relative_error(c.heat_kernel(v, v) * s * s, a.heat_kernel(v, v)) < 1e-7);
  }
  // an explicit t: same law
  const Diffusion at(tm, MSCP::number_of_eigenpairs(40, MSCP::diffusion_time(0.05)));
  const Diffusion ct(scaled, MSCP::number_of_eigenpairs(40, MSCP::diffusion_time(0.05 * s * s)));
  MSC_CHECK(at.diffusion_time() == 0.05);
  MSC_CHECK(relative_error(ct.squared_distance(3, 300) * s * s, at.squared_distance(3, 300)) < 1e-7);
}

namespace {

// Eigenvalues of `base` in units 10^k scale by 10^(-2k) (to 1e-8) and do not move with a
// translation of 10^4 diameters (double coordinates; to 1e-6): N = 50 pairs of a component
// below 20 N vertices are found by a single shift-invert Lanczos solve, whose convergence
// test turns absolute for eigenvalues above about 1e10 unless they are brought to unit scale.
void check_eigenvalue_scaling(const std::string& name, const Soup& base, double diameter, const std::vector<int>& scales)
{
  const std::size_t N = 50;
  const Diffusion a(msc_test::to_mesh<Mesh>(base), MSCP::number_of_eigenpairs(unsigned(N)));
  double worst = 0, worst_far = 0;
  for(int k : scales)
    for(double far : {0., 1e4})
    {
      const double s = std::pow(10., double(k)), o = far * diameter * s;
      const Diffusion b(msc_test::to_mesh<Mesh>(transformed(base, s, 0., {{o, -o, 0.5 * o}})),
                        MSCP::number_of_eigenpairs(unsigned(N)));
      MSC_REQUIRE(b.number_of_eigenpairs() == a.number_of_eigenpairs());
      MSC_CHECK(b.eigenvalues(0)[0] == 0.);
      for(std::size_t i = 1; i < a.number_of_eigenpairs(); ++i)
      {
        const double e = relative_error(b.eigenvalues(0)[i] * s * s, a.eigenvalues(0)[i]);
        (far > 0 ? worst_far : worst) = (std::max)(far > 0 ? worst_far : worst, e);
        MSC_CHECK(e < (far > 0 ? 1e-6 : 1e-8));
      }
      MSC_CHECK(relative_error(b.diffusion_time(), s * s * a.diffusion_time()) < (far > 0 ? 1e-6 : 1e-8));
    }
  std::cout << "  " << name << ", units 1e" << scales.front() << "..1e" << scales.back()
            << ": largest relative change of lambda_i s^2 " << worst << ", at 1e4 diameters " << worst_far << std::endl;
}

} // namespace

MSC_TEST_CASE("invariance/units_1e-6_to_1e6_and_far_from_the_origin")
{
  std::vector<int> scales;
  for(int k = -6; k <= 6; ++k) scales.push_back(k);
  check_eigenvalue_scaling("bumpy sphere (642 vertices)", bumpy_sphere(3), 4., scales);
}

MSC_TEST_CASE("data/eigenvalues_in_other_units_and_far_from_the_origin")
{
  const std::filesystem::path dir = msc_test::require_data_dir();
  for(const std::string name : {"cow", "horse_gallop"})
  {
    const std::string obj = (dir / name / (name + "_frame0000.obj")).string();
    const MSC::Mesh_sequence seq = MSC::IO::read_mesh_sequence(obj, {(dir / name / (name + ".pc2")).string()});
    Soup soup;
    for(std::size_t v = 0; v < seq.number_of_vertices(); ++v) soup.points.push_back(seq.position(0, v));
    for(const auto& t : seq.triangles()) soup.triangles.push_back({{std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])}});
    double diameter = 0;
    for(int a = 0; a < 3; ++a)
    {
      double lo = soup.points[0][a], hi = lo;
      for(const auto& p : soup.points) lo = (std::min)(lo, p[a]), hi = (std::max)(hi, p[a]);
      diameter = (std::max)(diameter, hi - lo);
    }
    check_eigenvalue_scaling(name, soup, diameter, {-6, 0, 6});
  }
}

MSC_TEST_CASE("components/two_disjoint_spheres")
{
  const Soup big = msc_test::icosphere(4, 2.);                                   // 2562 vertices
  const Soup small = transformed(msc_test::icosphere(4, 1.), 1., 0., {{10., 0., 0.}});
  const Mesh tm = msc_test::to_mesh<Mesh>(msc_test::disjoint_union(big, small));
  const std::size_t n = 25;
  const Diffusion dd(tm, MSCP::number_of_eigenpairs(n));
  MSC_REQUIRE(dd.number_of_connected_components() == 2);
  MSC_REQUIRE(dd.number_of_eigenpairs() == 2 * n); // n for each component
  const std::size_t u = 10, w = 2562 + 10; // one vertex on each sphere
  const std::size_t cu = dd.connected_component(u), cw = dd.connected_component(w);
  MSC_CHECK(cu != cw);
  // each sphere has its own l(l+1)/r^2, multiplicity 2l+1 (to 1% for l <= 3 on 2562 vertices)
  for(std::size_t c : {cu, cw})
  {
    const double r = (c == cu) ? 2. : 1.;
    const std::vector<double>& ev = dd.eigenvalues(c);
    MSC_REQUIRE(ev.size() == n && dd.number_of_eigenpairs(c) == n);
    MSC_CHECK(ev[0] == 0. && std::is_sorted(ev.begin(), ev.end()));
    for(std::size_t i = 1; i < 16; ++i)
    {
      const double l = std::floor(std::sqrt(double(i)));
      MSC_CHECK(relative_error(ev[i], l * (l + 1.) / (r * r)) < 0.01);
    }
    MSC_CHECK(dd.component_vertices(c).size() == 2562);
    MSC_CHECK(dd.eigenvectors(c).rows() == 2562 && dd.eigenvectors(c).cols() == Eigen::Index(n));
  }
  MSC_CHECK(orthonormality_error(dd) < 1e-8);
  // the blocks' rows: component_vertices and index_in_component are inverse to each other
  for(std::size_t v = 0; v < dd.number_of_vertices(); ++v)
    MSC_CHECK(dd.component_vertices(dd.connected_component(v))[dd.index_in_component(v)] == v);

  MSC_CHECK(dd.squared_distance(u, w) == std::numeric_limits<double>::infinity());
  MSC_CHECK(dd.heat_kernel(u, w) == 0.);
  std::vector<double> row;
  dd.squared_distances_from(u, row);
  MSC_CHECK(std::isinf(row[w]) && std::isfinite(row[u + 1]) && row[u] == 0.);
  for(std::size_t c = 0; c < 2; ++c)
  {
    const std::size_t x = c == 0 ? u : w;
    double heat = 0.;
    for(std::size_t v = 0; v < dd.number_of_vertices(); ++v) heat += dd.vertex_areas()[v] * dd.heat_kernel(x, v);
    MSC_CHECK_CLOSE(heat, 1., 1e-9); // heat stays in its component
  }
  for(double e : dd.diffusion_eccentricities()) MSC_CHECK(std::isfinite(e) && e > 0.);
  // the pairs of the big sphere are those of the big sphere alone
  const Diffusion alone(msc_test::to_mesh<Mesh>(big), MSCP::number_of_eigenpairs(n));
  for(std::size_t i = 1; i < n; ++i)
    MSC_CHECK(relative_error(dd.eigenvalues(cu)[i], alone.eigenvalues(0)[i]) < 1e-8);
}

MSC_TEST_CASE("components/uneven_components_get_their_own_N_and_time")
{
  // A sphere of radius 1 and a long strip 21 x 0.3: each gets its own 20 eigenpairs, l(l+1) and
  // the Neumann modes (pi m / 21)^2, and its own default time 1/(4 lambda_1): 1/8 and 21^2/(4 pi^2).
  // (A budget of 20 shared by the mesh gave the strip 16 pairs and the sphere 4.)
  const Soup sphere = msc_test::icosphere(3, 1.); // 642 vertices
  Soup strip;
  const int nx = 210, ny = 3;
  for(int j = 0; j <= ny; ++j)
    for(int i = 0; i <= nx; ++i) strip.points.push_back({21. * i / nx + 5., 0.3 * j / ny, 0.});
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i)
    {
      const std::size_t a = std::size_t(j * (nx + 1) + i), b = a + 1, c = a + std::size_t(nx + 1), d = c + 1;
      strip.triangles.push_back({a, b, d});
      strip.triangles.push_back({a, d, c});
    }
  const Mesh tm = msc_test::to_mesh<Mesh>(msc_test::disjoint_union(sphere, strip));
  const Diffusion dd(tm, MSCP::number_of_eigenpairs(20));
  MSC_REQUIRE(dd.number_of_connected_components() == 2);
  MSC_REQUIRE(dd.number_of_eigenpairs() == 40);
  const std::size_t on_sphere = dd.connected_component(0), on_strip = dd.connected_component(sphere.points.size());
  const std::vector<double>& ev_sphere = dd.eigenvalues(on_sphere);
  const std::vector<double>& ev_strip = dd.eigenvalues(on_strip);
  MSC_REQUIRE(ev_sphere.size() == 20 && ev_strip.size() == 20);
  MSC_CHECK(ev_sphere[0] == 0. && ev_strip[0] == 0.);
  for(std::size_t i = 1; i < 20; ++i)
  {
    const double l = std::floor(std::sqrt(double(i)));
    if(l <= 2) // to 1% for l <= 2 on 642 vertices
      MSC_CHECK(relative_error(ev_sphere[i], l * (l + 1.)) < 0.01);
    MSC_CHECK(relative_error(ev_strip[i], std::pow(pi * double(i) / 21., 2)) < 0.01);
  }
  MSC_CHECK(std::is_sorted(ev_sphere.begin(), ev_sphere.end()) && std::is_sorted(ev_strip.begin(), ev_strip.end()));
  MSC_CHECK(relative_error(dd.diffusion_time(on_sphere), 0.125) < 0.01);
  MSC_CHECK(relative_error(dd.diffusion_time(on_strip), 21. * 21. / (4. * pi * pi)) < 0.01);
  // the sphere (area 4 pi) is larger than the strip (6.3)
  MSC_CHECK(dd.largest_connected_component() == on_sphere);
  MSC_CHECK(dd.diffusion_time() == dd.diffusion_time(on_sphere));
}

namespace {

// Component c of `dd` against the same component meshed alone (`alone`, one component, the same
// named parameters): the same eigenvalues and time, and the same d_t^2, k_t and E_t at every
// vertex; with `default_time`, the time is 1/(4 lambda_1(c)).
void check_component_as_alone(const Diffusion& dd, std::size_t c, const Diffusion& alone, std::size_t offset,
                              std::size_t budget, bool default_time)
{
  const std::size_t n = alone.number_of_vertices();
  MSC_REQUIRE(alone.number_of_connected_components() == 1);
  MSC_REQUIRE(dd.component_vertices(c).size() == n);
  MSC_CHECK(dd.number_of_eigenpairs(c) == (std::min)(budget, n));
  MSC_REQUIRE(dd.eigenvalues(c).size() == alone.eigenvalues(0).size());
  MSC_CHECK(dd.eigenvalues(c)[0] == 0.);
  for(std::size_t i = 1; i < dd.eigenvalues(c).size(); ++i)
    MSC_CHECK(relative_error(dd.eigenvalues(c)[i], alone.eigenvalues(0)[i]) < 1e-9);
  MSC_CHECK(relative_error(dd.diffusion_time(c), alone.diffusion_time()) < 1e-9);
  if(default_time && n > 1) // its own 1/(4 lambda_1(c))
    MSC_CHECK(relative_error(dd.diffusion_time(c) * dd.eigenvalues(c)[1], 0.25) < 1e-12);
  std::vector<double> d, d_alone;
  for(std::size_t source : {std::size_t(0), n / 2, n - 1})
  {
    dd.squared_distances_from(offset + source, d);
    alone.squared_distances_from(source, d_alone);
    const double scale = *std::max_element(d_alone.begin(), d_alone.end());
    for(std::size_t v = 0; v < n; ++v) MSC_CHECK_CLOSE(d[offset + v], d_alone[v], 1e-9 * scale + 1e-300);
    MSC_CHECK_CLOSE(dd.heat_kernel(offset + source, offset + n / 3), alone.heat_kernel(source, n / 3),
                    1e-9 * std::abs(alone.heat_kernel(source, source)));
  }
  for(std::size_t v = 0; v < n; ++v)
  {
    const double e = alone.diffusion_eccentricities()[v];
    MSC_CHECK_CLOSE(dd.diffusion_eccentricities()[offset + v], e, 1e-9 * e);
    MSC_CHECK(n < 2 || e > 0.);
  }
}

} // namespace

// Known truth: the operator is block diagonal, so each component is an eigenproblem of its
// own; with a budget of N pairs per component and a time per component, its spectrum and its
// distances are those of the component alone, whatever the other components are. Spheres of
// radii 2 and 1/4 (sparse solves; analytic l(l+1)/r^2), elongated ellipsoids of very different
// sizes (dense solves) and a tetrahedron with fewer vertices than N.
MSC_TEST_CASE("components/each_as_if_alone_own_budget_and_time")
{
  const std::size_t N = 30;
  std::vector<Soup> parts = {msc_test::icosphere(4, 2.),                                  // 2562 vertices
                             transformed(msc_test::icosphere(3, 0.25), 1., 0., {{6., 0., 0.}}), // 642
                             msc_test::ellipsoid(2, 1.5, 0.3, 0.25, {{0., 5., 0.}}),       // 162 each
                             msc_test::ellipsoid(2, 0.6, 0.1, 0.12, {{3., 5., 0.}}),
                             msc_test::ellipsoid(2, 3., 0.5, 0.4, {{0., -6., 0.}}),
                             msc_test::ellipsoid(2, 0.2, 0.05, 0.04, {{3., -3., 0.}})};
  Soup tet;
  tet.points = {{9, 1, 1}, {9, -1, -1}, {7, 1, -1}, {7, -1, 1}};
  tet.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  parts.push_back(tet);
  Soup all;
  std::vector<std::size_t> offset;
  for(const Soup& p : parts)
  {
    offset.push_back(all.points.size());
    all = msc_test::disjoint_union(all, p);
  }
  const Mesh tm = msc_test::to_mesh<Mesh>(all);
  const Diffusion dd(tm, MSCP::number_of_eigenpairs(unsigned(N)));
  MSC_REQUIRE(dd.number_of_connected_components() == parts.size());

  std::size_t total = 0, stored = 0;
  for(std::size_t k = 0; k < parts.size(); ++k)
  {
    const std::size_t c = dd.connected_component(offset[k]);
    const Diffusion alone(msc_test::to_mesh<Mesh>(parts[k]), MSCP::number_of_eigenpairs(unsigned(N)));
    check_component_as_alone(dd, c, alone, offset[k], N, true);
    total += dd.number_of_eigenpairs(c);
    stored += std::size_t(dd.eigenvectors(c).size());
  }
  MSC_CHECK(dd.number_of_eigenpairs() == 6 * N + 4); // the tetrahedron has 4 vertices
  MSC_CHECK(total == dd.number_of_eigenpairs());
  // the eigenvectors are stored by block: sum_c n_c N_c numbers, at most V N
  MSC_CHECK(stored == (2562 + 642 + 4 * 162) * N + 4 * 4);
  MSC_CHECK(orthonormality_error(dd) < 1e-8);

  // the spheres: l(l+1)/r^2 (l = 0..2, to 1% on 642 vertices), and the default times r^2/8
  for(std::size_t k : {std::size_t(0), std::size_t(1)})
  {
    const double r = k == 0 ? 2. : 0.25;
    const std::size_t c = dd.connected_component(offset[k]);
    for(std::size_t i = 1; i < 9; ++i)
    {
      const double l = std::floor(std::sqrt(double(i)));
      MSC_CHECK(relative_error(dd.eigenvalues(c)[i], l * (l + 1.) / (r * r)) < 0.01);
    }
    MSC_CHECK(relative_error(dd.diffusion_time(c), r * r / 8.) < 0.01);
  }
  // diffusion_time(): that of the largest component, the big sphere
  MSC_CHECK(dd.largest_connected_component() == dd.connected_component(0));
  MSC_CHECK(dd.diffusion_time() == dd.diffusion_time(dd.connected_component(0)));
  MSC_CHECK(dd.default_diffusion_time() == dd.diffusion_time());

  // one given time applies to every component, as to each component alone
  const double t = 0.01;
  const Diffusion given(tm, MSCP::number_of_eigenpairs(unsigned(N), MSCP::diffusion_time(t)));
  Diffusion set = dd;
  set.set_diffusion_time(t);
  for(std::size_t k = 0; k < parts.size(); ++k)
  {
    const std::size_t c = dd.connected_component(offset[k]);
    MSC_CHECK(given.diffusion_time(c) == t && set.diffusion_time(c) == t);
    MSC_CHECK(given.default_diffusion_time(c) == dd.diffusion_time(c));
    const Diffusion alone(msc_test::to_mesh<Mesh>(parts[k]), MSCP::number_of_eigenpairs(unsigned(N), MSCP::diffusion_time(t)));
    check_component_as_alone(given, c, alone, offset[k], N, false);
    for(std::size_t v = 0; v < alone.number_of_vertices(); ++v)
      MSC_CHECK(set.diffusion_eccentricities()[offset[k] + v] == given.diffusion_eccentricities()[offset[k] + v]);
  }
}

// Spectrum slicing (windows around several shifts, stitched by inertia counts) against a dense
// solve and the single-window solve, eigenvalue by eigenvalue, on spheres whose clusters of
// near-multiple (cube-sphere) and exactly multiple (icosphere, icosahedral symmetry)
// eigenvalues straddle the windows' shifts.
MSC_TEST_CASE("sphere/spectrum_slicing_matches_dense_and_single_window")
{
  namespace MSCI = CGAL::Mesh_sequence_compression::internal;
  auto matrices = [](const Soup& s) {
    std::vector<K::Point_3> points;
    for(const auto& p : s.points) points.emplace_back(p[0], p[1], p[2]);
    return MSCI::assemble_laplace_beltrami(points, s.triangles, K());
  };
  // max over pairs of ||L phi - lambda M phi||_{M^-1} / max(lambda, 1), and max |Phi^T M Phi - I|
  auto quality = [](const MSCI::Component_eigenpairs& e, const MSCI::Laplace_beltrami_matrices& lb) {
    const Eigen::MatrixXd r = lb.stiffness * e.vectors - lb.mass.asDiagonal() * e.vectors * e.values.asDiagonal();
    double residual = 0.;
    for(Eigen::Index i = 0; i < r.cols(); ++i)
      residual = (std::max)(residual, (lb.mass.cwiseSqrt().cwiseInverse().asDiagonal() * r.col(i)).norm()
                                      / (std::max)(1., e.values[i]));
    const Eigen::MatrixXd g = e.vectors.transpose() * lb.mass.asDiagonal() * e.vectors;
    return std::make_pair(residual, (g - Eigen::MatrixXd::Identity(g.rows(), g.cols())).cwiseAbs().maxCoeff());
  };

  { // cube-sphere, 1538 vertices, 60 pairs, 3 windows; shifts inside the clusters l = 3, 6, 7 (dense truth)
    const MSCI::Laplace_beltrami_matrices lb = matrices(msc_test::cube_sphere(16));
    const MSCI::Component_eigenpairs dense = MSCI::dense_component_eigenpairs(lb.stiffness, lb.mass);
    const Eigen::VectorXd& ev = dense.values;
    MSC_REQUIRE(ev.size() == 1538);
    // l = 3 holds pairs 9..15, l = 6 pairs 36..48, l = 7 pairs 49..63; each splits into exactly
    // multiple sub-clusters (cubic symmetry), with a shift between two of them
    for(int i : {11, 44, 54}) MSC_REQUIRE(ev[i + 1] - ev[i] > 1e-6 * ev[i] && ev[i + 1] - ev[i] < 0.05 * ev[i]);
    const std::vector<double> shifts = {0.5 * (ev[11] + ev[12]), 0.5 * (ev[44] + ev[45]), 0.5 * (ev[54] + ev[55])};
    MSCI::Sparse_component_solver solver{Eigen::SparseMatrix<double>(lb.stiffness), Eigen::VectorXd(lb.mass),
                                         MSCI::default_number_of_threads()};
    MSCI::Component_eigenpairs sliced;
    MSC_REQUIRE(solver.solve_sliced(60, sliced, shifts)); // the sliced path itself, not its fallback
    MSC_REQUIRE(sliced.values.size() == 60);
    MSC_CHECK(sliced.values[0] == 0.);
    double worst = 0.;
    for(Eigen::Index i = 1; i < 60; ++i)
    {
      worst = (std::max)(worst, relative_error(sliced.values[i], ev[i]));
      MSC_CHECK(relative_error(sliced.values[i], ev[i]) < 1e-9);
    }
    const auto q = quality(sliced, lb);
    std::cout << "  slicing (cube-sphere, 3 windows): worst relative eigenvalue difference to dense " << worst
              << ", residual " << q.first << ", orthonormality " << q.second << std::endl;
    MSC_CHECK(q.first < 1e-7);
    MSC_CHECK(q.second < 1e-9);
  }

  { // icosphere, 2562 vertices, 100 pairs, shifts placed automatically (2 windows); exact
    // multiplicities 3, 4, 5 from the icosahedral symmetry, against the single-window solve
    const MSCI::Laplace_beltrami_matrices lb = matrices(msc_test::icosphere(4));
    MSCI::Sparse_component_solver solver{Eigen::SparseMatrix<double>(lb.stiffness), Eigen::VectorXd(lb.mass),
                                         MSCI::default_number_of_threads()};
    MSCI::Component_eigenpairs sliced;
    MSC_REQUIRE(solver.solve_sliced(100, sliced));
    const MSCI::Component_eigenpairs single = solver.solve_single_window(100);
    MSC_REQUIRE(sliced.values.size() == 100 && single.values.size() == 100);
    double worst = 0.;
    for(Eigen::Index i = 1; i < 100; ++i)
    {
      worst = (std::max)(worst, relative_error(sliced.values[i], single.values[i]));
      MSC_CHECK(relative_error(sliced.values[i], single.values[i]) < 1e-9);
    }
    // multiplicities 2l+1 within 1% of l(l+1) for l = 1..4 (the coarse mesh is less accurate above)
    for(int l = 1; l <= 4; ++l)
    {
      const double exact = l * (l + 1.);
      const auto n = std::count_if(sliced.values.data(), sliced.values.data() + 100,
                                   [&](double x) { return relative_error(x, exact) < 0.01; });
      MSC_CHECK(n == 2 * l + 1);
    }
    const auto q = quality(sliced, lb);
    std::cout << "  slicing (icosphere, automatic): worst relative eigenvalue difference to one window " << worst
              << ", residual " << q.first << ", orthonormality " << q.second << std::endl;
    MSC_CHECK(q.first < 1e-7);
    MSC_CHECK(q.second < 1e-9);
  }
}

MSC_TEST_CASE("models/surface_mesh_polyhedron_and_kernels_agree")
{
  typedef CGAL::Simple_cartesian<double> SC;
  typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
  const Soup s = bumpy_sphere(3);
  Mesh sm = msc_test::to_mesh<Mesh>(s);
  const auto poly = msc_test::to_mesh<CGAL::Polyhedron_3<K> >(s);
  const auto sc = msc_test::to_mesh<CGAL::Surface_mesh<SC::Point_3> >(s);
  const auto ek = msc_test::to_mesh<CGAL::Surface_mesh<EK::Point_3> >(s);
  const Diffusion a(sm, MSCP::number_of_eigenpairs(30));
  const CGAL::Heat_kernel_diffusion_distance_3<CGAL::Polyhedron_3<K> > b(poly, MSCP::number_of_eigenpairs(30));
  const CGAL::Heat_kernel_diffusion_distance_3<CGAL::Surface_mesh<SC::Point_3> > c(sc, MSCP::number_of_eigenpairs(30));
  const CGAL::Heat_kernel_diffusion_distance_3<CGAL::Surface_mesh<EK::Point_3> > d(ek, MSCP::number_of_eigenpairs(30));
  for(std::size_t i = 1; i < 30; ++i)
  {
    MSC_CHECK(relative_error(b.eigenvalues(0)[i], a.eigenvalues(0)[i]) < 1e-9);
    MSC_CHECK(relative_error(c.eigenvalues(0)[i], a.eigenvalues(0)[i]) < 1e-9);
    MSC_CHECK(relative_error(d.eigenvalues(0)[i], a.eigenvalues(0)[i]) < 1e-9);
  }
  // a user-given vertex point map (and traits), through the append form of our parameters
  const auto vpm = get(CGAL::vertex_point, sm);
  const Diffusion e(sm, MSCP::number_of_eigenpairs(30, CGAL::parameters::vertex_point_map(vpm).geom_traits(K())));
  MSC_CHECK(e.eigenvalues(0) == a.eigenvalues(0));
  // the same through a flat chain, on one thread
  const Diffusion e1(sm, MSCP::number_of_eigenpairs(30).vertex_point_map(vpm).geom_traits(K()).number_of_threads(1u));
  MSC_CHECK(e1.eigenvalues(0) == a.eigenvalues(0));

  // free functions = class
  auto dist = sm.add_property_map<Mesh::Vertex_index, double>("v:dist", 0.).first;
  CGAL::estimate_squared_diffusion_distances(sm, dist, vid(7), MSCP::number_of_eigenpairs(30));
  std::vector<double> row;
  a.squared_distances_from(7, row);
  auto ecc = sm.add_property_map<Mesh::Vertex_index, double>("v:ecc", 0.).first;
  CGAL::estimate_diffusion_eccentricities(sm, ecc, MSCP::number_of_eigenpairs(30));
  for(std::size_t v = 0; v < row.size(); ++v)
  {
    MSC_CHECK(dist[vid(v)] == row[v]);
    MSC_CHECK(ecc[vid(v)] == a.diffusion_eccentricities()[v]);
  }
  // on a Polyhedron_3, with its vertex descriptors
  std::map<CGAL::Polyhedron_3<K>::Vertex_const_handle, double> pmap;
  CGAL::estimate_diffusion_eccentricities(poly, boost::make_assoc_property_map(pmap), MSCP::number_of_eigenpairs(30));
  for(auto v : vertices(poly))
    MSC_CHECK(relative_error(pmap[v], a.diffusion_eccentricities()[b.vertex_index(v)]) < 1e-6);
}

MSC_TEST_CASE("degenerate/obtuse_needle_and_zero_area_triangles")
{
  Soup s = msc_test::square_grid(24);
  const int n = 24;
  auto id = [n](int i, int j) { return static_cast<std::size_t>(j * (n + 1) + i); };
  // cell (4, 4) has triangles {(4,4),(5,4),(5,5)} and {(4,4),(5,5),(4,5)}: put (5,4) on the
  // diagonal (4,4)-(5,5): that triangle gets exactly zero area, its neighbours turn obtuse
  for(int k = 0; k < 3; ++k)
    s.points[id(5, 4)][static_cast<std::size_t>(k)] = 0.5 * (s.points[id(4, 4)][static_cast<std::size_t>(k)] + s.points[id(5, 5)][static_cast<std::size_t>(k)]);
  // a needle: (12, 13) within 1e-10 of the diagonal of its cell (odd cell, diagonal (13,12)-(12,13))
  s.points[id(13, 12)][0] = s.points[id(12, 13)][0] + 1e-10;
  s.points[id(13, 12)][1] = s.points[id(12, 13)][1] - 1e-10 + 1e-12;
  const Mesh tm = msc_test::to_mesh<Mesh>(s);
  const Diffusion dd(tm, MSCP::number_of_eigenpairs(12));
  MSC_CHECK(dd.number_of_floored_triangles() >= 1);
  const double lmax = dd.eigenvalues(0).back();
  for(double l : dd.eigenvalues(0)) MSC_CHECK(std::isfinite(l) && l >= -1e-9 * lmax);
  MSC_CHECK(dd.eigenvectors(0).allFinite());
  MSC_CHECK(relative_error(dd.eigenvalues(0)[1], pi * pi) < 0.05); // still a unit square, nearly
  for(double e : dd.diffusion_eccentricities()) MSC_CHECK(std::isfinite(e));
  std::vector<double> row;
  dd.squared_distances_from(id(5, 4), row);
  for(double d : row) MSC_CHECK(std::isfinite(d) && d >= 0.);
}

MSC_TEST_CASE("small/too_few_vertices_reduce_the_eigenpairs")
{
  Soup tet;
  tet.points = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  tet.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  const Diffusion dd(msc_test::to_mesh<Mesh>(tet)); // default 100 eigenpairs requested
  MSC_REQUIRE(dd.number_of_eigenpairs() == 4);
  MSC_CHECK(dd.eigenvalues(0)[0] == 0.);
  // regular tetrahedron: one non-zero eigenvalue of multiplicity 3
  MSC_CHECK(relative_error(dd.eigenvalues(0)[1], dd.eigenvalues(0)[3]) < 1e-12 && dd.eigenvalues(0)[1] > 0.);
  MSC_CHECK(orthonormality_error(dd) < 1e-12);

  Soup tri;
  tri.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  tri.triangles = {{0, 1, 2}};
  const Diffusion one(msc_test::to_mesh<Mesh>(tri), MSCP::number_of_eigenpairs(50));
  MSC_CHECK(one.number_of_eigenpairs() == 3);
  MSC_CHECK(std::isfinite(one.squared_distance(0, 1)) && one.squared_distance(0, 1) > 0.);

  // one eigenpair per component: only the constant modes, and the fallback time A_c / (32 pi)
  const Mesh two = msc_test::to_mesh<Mesh>(msc_test::disjoint_union(tet, transformed(tet, 2., 0., {{5, 0, 0}})));
  const Diffusion constant_only(two, MSCP::number_of_eigenpairs(1));
  MSC_CHECK(constant_only.number_of_eigenpairs() == 2);
  for(std::size_t c = 0; c < 2; ++c)
  {
    MSC_CHECK(constant_only.eigenvalues(c) == std::vector<double>(1, 0.));
    MSC_CHECK_CLOSE(constant_only.diffusion_time(c), constant_only.component_area(c) / (32. * pi), 1e-15);
  }
  MSC_CHECK(constant_only.largest_connected_component() == constant_only.connected_component(4)); // the larger tet
  MSC_CHECK(constant_only.diffusion_time() == constant_only.diffusion_time(constant_only.connected_component(4)));
  for(double e : constant_only.diffusion_eccentricities()) MSC_CHECK(e == 0.);

  // a vertex in no face: a component of its own, at infinite distance
  Mesh with_isolated = msc_test::to_mesh<Mesh>(tet);
  const Mesh::Vertex_index lone = with_isolated.add_vertex(K::Point_3(9, 9, 9));
  const Diffusion iso(with_isolated, MSCP::number_of_eigenpairs(10));
  MSC_CHECK(iso.number_of_connected_components() == 2);
  MSC_CHECK(iso.number_of_eigenpairs() == 5);
  MSC_CHECK(std::isinf(iso.squared_distance(vid(0), lone)));
  MSC_CHECK(iso.diffusion_eccentricities()[iso.vertex_index(lone)] == 0.);
  MSC_CHECK(iso.number_of_eigenpairs(iso.connected_component(iso.vertex_index(lone))) == 1);
  MSC_CHECK(relative_error(iso.eigenvalues(iso.connected_component(0))[1], dd.eigenvalues(0)[1]) < 1e-9);
}

MSC_TEST_CASE("invalid/rejected_with_clear_errors")
{
  Mesh quad;
  const auto a = quad.add_vertex(K::Point_3(0, 0, 0)), b = quad.add_vertex(K::Point_3(1, 0, 0)),
             c = quad.add_vertex(K::Point_3(1, 1, 0)), d = quad.add_vertex(K::Point_3(0, 1, 0));
  quad.add_face(a, b, c, d);
  MSC_CHECK_THROWS(Diffusion x(quad), MSC::Invalid_input_error, "not a triangle mesh");
  const Mesh empty;
  MSC_CHECK_THROWS(Diffusion x(empty), MSC::Invalid_input_error, "no vertex");

  Soup tet;
  tet.points = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  tet.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  Mesh nan_mesh = msc_test::to_mesh<Mesh>(tet);
  nan_mesh.point(vid(2)) = K::Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  MSC_CHECK_THROWS(Diffusion x(nan_mesh), MSC::Invalid_input_error, "non-finite");

  Soup flat;
  flat.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.triangles = {{0, 1, 2}};
  MSC_CHECK_THROWS(Diffusion x(msc_test::to_mesh<Mesh>(flat)), MSC::Invalid_input_error, "zero");
  // a zero-area component beside a sound one has no spectrum: named (its eigenvalues were 0,
  // 240 and 1e18, from its floored masses)
  Soup tet_and_line = tet;
  for(double x : {5., 6., 7., 8.}) tet_and_line.points.push_back({{x, 0, 0}});
  tet_and_line.triangles.push_back({{4, 5, 6}});
  tet_and_line.triangles.push_back({{4, 6, 7}});
  MSC_CHECK_THROWS(Diffusion x(msc_test::to_mesh<Mesh>(tet_and_line)), MSC::Invalid_input_error,
                   "connected component 1 (4 vertices, vertex 4 among them) has zero area");

  const Mesh ok = msc_test::to_mesh<Mesh>(tet);
  MSC_CHECK_THROWS(Diffusion x(ok, MSCP::number_of_eigenpairs(0)), MSC::Invalid_input_error, "number_of_eigenpairs");
  MSC_CHECK_THROWS(Diffusion x(ok, MSCP::diffusion_time(-1.)), MSC::Invalid_input_error, "diffusion time");
  Diffusion y(ok);
  MSC_CHECK_THROWS(y.set_diffusion_time(std::numeric_limits<double>::infinity()), MSC::Invalid_input_error,
                   "diffusion time");
}

namespace {
// Runs `mesh_sequence_codec spectrum ARGS`, returning its exit code and standard output.
int run_cli(std::vector<std::string> args, std::string& out)
{
  args.insert(args.begin(), "spectrum");
  std::vector<char*> argv;
  for(std::string& a : args) argv.push_back(&a[0]);
  std::ostringstream captured, errors;
  std::streambuf* old = std::cout.rdbuf(captured.rdbuf());
  std::streambuf* old_err = std::cerr.rdbuf(errors.rdbuf());
  const int rc = mesh_sequence_codec::run_spectrum(int(argv.size()), argv.data());
  std::cout.rdbuf(old);
  std::cerr.rdbuf(old_err);
  out = captured.str();
  return rc;
}
} // namespace

MSC_TEST_CASE("cli/spectrum")
{
  const std::filesystem::path dir = msc_test::temp_dir("spectrum");
  const std::string file = (dir / "sphere.off").string();
  {
    const Soup s = msc_test::icosphere(3, 1.);
    std::ofstream os(file);
    os << "OFF\n" << s.points.size() << " " << s.triangles.size() << " 0\n" << std::setprecision(17);
    for(const auto& p : s.points) os << p[0] << " " << p[1] << " " << p[2] << "\n";
    for(const auto& t : s.triangles) os << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  }
  std::string out;
  MSC_REQUIRE(run_cli({"--mesh", file, "--eigenpairs", "9", "--json"}, out) == 0);
  const nlohmann::json j = nlohmann::json::parse(out);
  MSC_REQUIRE(j.contains("eigenvalues") && j.contains("seconds"));
  const std::vector<double> ev = j["eigenvalues"].get<std::vector<double> >();
  MSC_REQUIRE(ev.size() == 9);
  MSC_CHECK(std::is_sorted(ev.begin(), ev.end()) && ev[0] == 0.);
  for(std::size_t i = 1; i < 4; ++i) MSC_CHECK(relative_error(ev[i], 2.) < 0.02);
  for(std::size_t i = 4; i < 9; ++i) MSC_CHECK(relative_error(ev[i], 6.) < 0.02);
  MSC_CHECK(j["seconds"].get<double>() >= 0.);
  MSC_CHECK(run_cli({"--mesh", file, "--eigenpairs", "4"}, out) == 0);
  MSC_CHECK(out.find("4 smallest eigenvalues") != std::string::npos);
  MSC_CHECK(run_cli({"--mesh", (dir / "missing.off").string()}, out) != 0);
  MSC_CHECK(run_cli({"--mesh", file, "--eigenpairs", "0"}, out) != 0);
  std::filesystem::remove_all(dir);
}

MSC_TEST_CASE("data/chicken_41_components")
{
  const std::filesystem::path f = msc_test::require_data_dir() / "chicken_crossing" / "chicken_crossing_frame0000.obj";
  if(!std::filesystem::exists(f)) throw msc_test::Skip{f.string() + " not found"};
  Mesh tm;
  MSC::IO::read_reference_mesh(f.string(), tm);
  const Diffusion dd(tm);
  std::cout << "  chicken: " << dd.number_of_vertices() << " vertices, " << dd.number_of_connected_components()
            << " components, " << dd.number_of_eigenpairs() << " eigenpairs, first non-zero eigenvalue of the largest "
            << dd.eigenvalues(dd.largest_connected_component())[1] << std::endl;
  MSC_CHECK(dd.number_of_connected_components() == 41);
  std::size_t total = 0;
  for(std::size_t c = 0; c < 41; ++c)
  {
    const std::vector<double>& ev = dd.eigenvalues(c);
    const std::size_t n = dd.component_vertices(c).size();
    MSC_CHECK(ev.size() == (std::min)(n, std::size_t(100)));
    MSC_CHECK(ev[0] == 0. && std::is_sorted(ev.begin(), ev.end()));
    MSC_CHECK(n < 2 || ev[1] > 0.); // one zero per component
    if(n >= 2) MSC_CHECK_CLOSE(dd.diffusion_time(c) * ev[1], 0.25, 1e-12);
    total += ev.size();
  }
  MSC_CHECK(dd.number_of_eigenpairs() == total);
  MSC_CHECK(orthonormality_error(dd) < 1e-8);
  // every component of at least 2 vertices has non-constant modes: a positive eccentricity
  for(std::size_t v = 0; v < dd.number_of_vertices(); ++v)
  {
    const double e = dd.diffusion_eccentricities()[v];
    MSC_CHECK(std::isfinite(e) && (dd.component_vertices(dd.connected_component(v)).size() < 2 ? e == 0. : e > 0.));
  }
}

MSC_TEST_CASE("data/horse_open_boundary")
{
  const std::filesystem::path f = msc_test::require_data_dir() / "horse_gallop" / "horse_gallop_frame0000.obj";
  if(!std::filesystem::exists(f)) throw msc_test::Skip{f.string() + " not found"};
  Mesh tm;
  MSC::IO::read_reference_mesh(f.string(), tm);
  const Diffusion dd(tm, MSCP::number_of_eigenpairs(50));
  MSC_CHECK(dd.number_of_connected_components() == 1);
  MSC_CHECK(orthonormality_error(dd) < 1e-8);
  for(double e : dd.diffusion_eccentricities()) MSC_CHECK(std::isfinite(e) && e > 0.);
}

MSC_TEST_MAIN()
