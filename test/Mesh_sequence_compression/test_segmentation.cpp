// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the Reeb-graph segmentation (include/CGAL/Reeb_graph_segmentation.h) and its
// machinery: curvature signs and values on analytic surfaces, feature points and Reeb graph
// of a synthetic articulated shape, K honoured, connected clusters, components, pose
// invariance, determinism, motion-aware refinement, the command-line sub-command.

#include "test_support.h"
#include "diffusion_test_meshes.h"
#include "transformed_sequence.h"
#include "sample_sequence.h"

#include <CGAL/Reeb_graph_segmentation.h>
#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>
#include <CGAL/Mesh_sequence_compression/internal/segmentation/principal_curvatures.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include "mesh_sequence_codec/segment.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;
namespace MSC = CGAL::Mesh_sequence_compression;
namespace MSCI = CGAL::Mesh_sequence_compression::internal;
typedef CGAL::Reeb_graph_segmentation<Mesh> Segmentation;

const double pi = 3.14159265358979323846;

double smoothstep(double x)
{
  x = std::min(1.0, std::max(0.0, x));
  return x * x * (3 - 2 * x);
}

// A unit sphere, Loop-subdivided icosahedron projected back onto the sphere.
void make_sphere(Mesh& m, int subdivisions, double radius = 1.0)
{
  CGAL::make_icosahedron(m, Point(0, 0, 0), 1.0);
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(subdivisions));
  for(Vertex v : vertices(m)) {
    const Vector d = m.point(v) - CGAL::ORIGIN;
    m.point(v) = CGAL::ORIGIN + d * (radius / std::sqrt(d.squared_length()));
  }
}

// The limb directions of the test body: four limbs around the equator and a head.
std::vector<Vector> limb_directions()
{
  return {Vector(1, 0, 0), Vector(-1, 0, 0), Vector(0, 1, 0), Vector(0, -1, 0), Vector(0, 0, 1)};
}
// Their lengths, all different so that no symmetry makes the segmentation ambiguous.
std::vector<double> limb_lengths() { return {2.0, 1.7, 2.3, 1.4, 1.1}; }

// A body with limbs: the unit sphere pushed out radially into a limb of length L_l (tip at
// distance 1 + L_l) within 30 degrees of each limb direction.
void make_body(Mesh& m, const Vector& offset = Vector(0, 0, 0))
{
  make_sphere(m, 4);
  const double c0 = std::cos(30 * pi / 180);
  for(Vertex v : vertices(m)) {
    const Vector d = m.point(v) - CGAL::ORIGIN;
    double r = 1;
    for(std::size_t l = 0; l < 5; ++l) r += limb_lengths()[l] * smoothstep((d * limb_directions()[l] - c0) / (1 - c0));
    m.point(v) = CGAL::ORIGIN + d * r + offset;
  }
}

// An articulated pose of the body: each limb bends at its middle (distance j = 1 + L/2 from
// the centre) by `angle` radians, blended over [j - 0.4, j + 0.4] along the limb, around an
// axis perpendicular to the limb. Rigid away from the blend, so nearly isometric.
std::vector<Point> body_pose(const Mesh& m, double angle)
{
  std::vector<Point> out;
  const std::vector<Vector> limbs = limb_directions();
  for(Vertex v : vertices(m)) {
    const Vector p = m.point(v) - CGAL::ORIGIN;
    Vector q = p;
    const double len = std::sqrt(p.squared_length());
    for(std::size_t l = 0; l < limbs.size(); ++l) {
      const Vector& a = limbs[l];
      if(p * a < 0.8 * len) continue;
      const double j = 1 + limb_lengths()[l] / 2;
      const double w = smoothstep((p * a - (j - 0.4)) / 0.8);
      const Vector axis = (l == 4) ? Vector(1, 0, 0) : Vector(0, 0, 1);
      const double t = angle * w * ((l % 2) ? -1 : 1);
      const Vector r = p - a * j; // relative to the joint
      // Rodrigues rotation of r about axis by t
      const Vector rot = r * std::cos(t) + CGAL::cross_product(axis, r) * std::sin(t) + axis * ((axis * r) * (1 - std::cos(t)));
      q = a * j + rot;
    }
    out.push_back(CGAL::ORIGIN + q);
  }
  return out;
}

Mesh posed(const Mesh& m, double angle)
{
  Mesh out = m;
  const std::vector<Point> p = body_pose(m, angle);
  std::size_t i = 0;
  for(Vertex v : vertices(out)) out.point(v) = p[i++];
  return out;
}

// Whether every cluster is one edge-connected set of vertices.
bool clusters_connected(const Mesh& m, const std::vector<std::size_t>& label, std::size_t n)
{
  std::vector<std::size_t> seen(num_vertices(m), 0);
  std::vector<std::size_t> pieces(n, 0);
  for(Vertex s : vertices(m)) {
    if(seen[s]) continue;
    ++pieces[label[s]];
    std::vector<Vertex> stack(1, s);
    seen[s] = 1;
    while(!stack.empty()) {
      const Vertex v = stack.back(); stack.pop_back();
      for(Vertex u : vertices_around_target(m.halfedge(v), m))
        if(!seen[u] && label[u] == label[s]) { seen[u] = 1; stack.push_back(u); }
    }
  }
  for(std::size_t k = 0; k < n; ++k) if(pieces[k] != 1) return false;
  return true;
}


// The vertex nearest to each limb tip.
std::vector<Vertex> limb_tips(const Mesh& m, const Vector& offset = Vector(0, 0, 0))
{
  std::vector<Vertex> tips;
  for(std::size_t l = 0; l < 5; ++l) {
    const Point tip = CGAL::ORIGIN + limb_directions()[l] * (1 + limb_lengths()[l]) + offset;
    Vertex best = *vertices(m).begin();
    for(Vertex v : vertices(m))
      if(CGAL::squared_distance(m.point(v), tip) < CGAL::squared_distance(m.point(best), tip)) best = v;
    tips.push_back(best);
  }
  return tips;
}


// Two blobs joined along a concave crease: the surface of revolution about the x axis of
// r(x) = max(r1(x), r2(x)), a long ellipsoid r1 over [0, 3] and a ball r2 of radius 0.8
// centred at x = 3.5, which meet at x = `crease` (the ring there is a mesh ring). Rings
// are spaced `step` apart along x (finer at the tips), `around` vertices each.
struct Two_blobs
{
  Mesh mesh;
  double crease = 0, step = 0;
};
Two_blobs make_two_blobs(double step = 0.05, int around = 48)
{
  auto r1 = [](double x) { const double u = (x - 1.5) / 1.5; return u * u < 1 ? 1.0 * std::sqrt(1 - u * u) : 0.0; };
  auto r2 = [](double x) { const double u = (x - 3.5) / 0.8; return u * u < 1 ? 0.8 * std::sqrt(1 - u * u) : 0.0; };
  Two_blobs b;
  b.step = step;
  double lo = 2.7, hi = 3.0; // r1 - r2 changes sign once in there
  for(int i = 0; i < 100; ++i) { const double mid = (lo + hi) / 2; (r1(mid) > r2(mid) ? lo : hi) = mid; }
  b.crease = (lo + hi) / 2;
  // ring abscissae: from both tips towards the crease, then exactly at it
  std::vector<double> xs;
  auto add_span = [&](double a, double z, bool include_end) {
    const int n = std::max(1, int(std::ceil((z - a) / step)));
    for(int i = 1; i < n + (include_end ? 1 : 0); ++i) xs.push_back(a + (z - a) * i / n);
  };
  add_span(0.0, b.crease, true);
  add_span(b.crease, 4.3, false);
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t> > faces;
  pts.push_back(Point(0, 0, 0));
  for(double x : xs) {
    const double r = std::max(r1(x), r2(x));
    for(int k = 0; k < around; ++k) {
      const double a = 2 * pi * (k + 0.5 * (pts.size() / around % 2)) / around;
      pts.push_back(Point(x, r * std::cos(a), r * std::sin(a)));
    }
  }
  pts.push_back(Point(4.3, 0, 0));
  const std::size_t rings = xs.size(), last = pts.size() - 1;
  auto at = [&](std::size_t ring, int k) { return 1 + ring * around + std::size_t((k + around) % around); };
  for(int k = 0; k < around; ++k) faces.push_back({0, at(0, k + 1), at(0, k)});
  for(std::size_t i = 0; i + 1 < rings; ++i)
    for(int k = 0; k < around; ++k) {
      faces.push_back({at(i, k), at(i, k + 1), at(i + 1, k)});
      faces.push_back({at(i, k + 1), at(i + 1, k + 1), at(i + 1, k)});
    }
  for(int k = 0; k < around; ++k) faces.push_back({last, at(rings - 1, k), at(rings - 1, k + 1)});
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, faces, b.mesh);
  return b;
}

// Mean |x - crease| over the edges between two clusters.
double boundary_offset(const Mesh& m, const std::vector<std::size_t>& label, double crease)
{
  double sum = 0; std::size_t n = 0;
  for(auto e : edges(m)) {
    const Vertex a = source(halfedge(e, m), m), b = target(halfedge(e, m), m);
    if(label[a] == label[b]) continue;
    sum += std::abs((m.point(a).x() + m.point(b).x()) / 2 - crease); ++n;
  }
  return n ? sum / double(n) : std::numeric_limits<double>::infinity();
}

const Mesh& body()
{
  static Mesh m;
  if(num_vertices(m) == 0) make_body(m);
  return m;
}

} // namespace

// ------------------------------------------------------------------ curvature
MSC_TEST_CASE("curvature/sphere")
{
  Mesh m;
  make_sphere(m, 4, 2.0);
  typedef CGAL::Heat_kernel_diffusion_distance_3<Mesh> Diffusion;
  const auto indexed = Diffusion::make_indexed_mesh(m, MSC::parameters::default_values(), "test", true);
  const MSCI::Indexed_mesh& sm = *indexed;
  const MSCI::Principal_curvatures pc = MSCI::principal_curvatures(sm);
  for(std::size_t v = 0; v < sm.number_of_vertices(); ++v) {
    MSC_CHECK_CLOSE(pc.k_min[v], 0.5, 0.01);
    MSC_CHECK_CLOSE(pc.k_max[v], 0.5, 0.01);
  }
}

MSC_TEST_CASE("curvature/torus_signs")
{
  // torus of radii R = 2, r = 0.5: on the outer equator k = 1/(R+r) and 1/r, on the inner
  // equator k = -1/(R-r) (saddle: the negative one is the minimum) and 1/r
  const double R = 2, r = 0.5;
  const int nu = 120, nv = 40;
  std::vector<MSCI::Indexed_mesh::Point> pts;
  std::vector<MSCI::Indexed_mesh::Triangle> tris;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu, w = 2 * pi * j / nv;
      pts.push_back({{(R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u), r * std::sin(w)}});
    }
  auto id = [&](int i, int j) { return std::size_t(((i + nu) % nu) * nv + (j + nv) % nv); };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      tris.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      tris.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
  MSCI::Indexed_mesh sm;
  sm.build(pts, tris);
  const MSCI::Principal_curvatures pc = MSCI::principal_curvatures(sm);
  const std::size_t outer = id(0, 0), inner = id(0, nv / 2);
  MSC_CHECK_CLOSE(pc.k_min[outer], 1 / (R + r), 0.02);
  MSC_CHECK_CLOSE(pc.k_max[outer], 1 / r, 0.1); // 40 vertices around the tube: 3% fitting error
  MSC_CHECK_CLOSE(pc.k_min[inner], -1 / (R - r), 0.03);
  MSC_CHECK_CLOSE(pc.k_max[inner], 1 / r, 0.1);
  // the same torus oriented inward gets the same signs
  for(auto& t : tris) std::swap(t[1], t[2]);
  sm.build(pts, tris);
  const MSCI::Principal_curvatures flipped = MSCI::principal_curvatures(sm);
  MSC_CHECK_CLOSE(flipped.k_min[inner], -1 / (R - r), 0.03);
}

// ------------------------------------------------------------------ feature points, mu, Reeb graph
MSC_TEST_CASE("features/one_per_limb_tip")
{
  const Mesh& m = body();
  const Segmentation seg(m, MSC::parameters::number_of_clusters(6u));
  const std::vector<Vertex> tips = limb_tips(m);
  MSC_CHECK(seg.feature_points().size() == tips.size());
  std::set<std::size_t> matched;
  for(Vertex f : seg.feature_points()) {
    for(std::size_t l = 0; l < tips.size(); ++l)
      if(CGAL::squared_distance(m.point(f), m.point(tips[l])) < 0.3 * 0.3) matched.insert(l);
  }
  MSC_CHECK(matched.size() == tips.size());
  // mu (eq. 1) is smallest on the body and largest at the limb tips
  const std::vector<double>& mu = seg.scalar_function();
  const std::size_t lowest = std::size_t(std::min_element(mu.begin(), mu.end()) - mu.begin());
  MSC_CHECK(std::sqrt((m.point(Vertex(Mesh::size_type(lowest))) - CGAL::ORIGIN).squared_length()) < 1.5);
  for(Vertex t : tips) MSC_CHECK(mu[t] > mu[lowest]);
}

MSC_TEST_CASE("reeb/tree_of_a_genus_zero_surface")
{
  const Mesh& m = body();
  const Segmentation seg(m, MSC::parameters::number_of_clusters(6u));
  const Segmentation::Reeb_graph& g = seg.reeb_graph();
  // the Reeb graph of a sphere-like surface is a tree: connected, edges = nodes - 1
  MSC_CHECK(g.number_of_nodes() >= 6);
  MSC_CHECK(g.number_of_edges() + 1 == g.number_of_nodes());
  CGAL::Union_find<std::size_t> uf;
  std::vector<CGAL::Union_find<std::size_t>::handle> node(g.number_of_nodes());
  for(std::size_t i = 0; i < g.number_of_nodes(); ++i) node[i] = uf.make_set(i);
  for(const auto& e : g.edges()) uf.unify_sets(node[e.lower], node[e.upper]);
  MSC_CHECK(uf.number_of_sets() == 1);
  // merging left fewer intervals than the initial ones
  MSC_CHECK(g.number_of_merged_intervals() < g.number_of_initial_intervals());
  // every vertex in exactly one node, with mu inside the node's interval
  std::vector<int> count(num_vertices(m), 0);
  for(std::size_t i = 0; i < g.number_of_nodes(); ++i)
    for(Vertex v : g.node(i).vertices) {
      ++count[v];
      MSC_CHECK(g.node_of_vertex_index(v) == i);
      MSC_CHECK(seg.scalar_function()[v] >= g.node(i).mu_min && seg.scalar_function()[v] <= g.node(i).mu_max);
    }
  for(int c : count) MSC_CHECK(c == 1);
  // edges join nodes of consecutive levels; the tips lie in distinct leaves
  for(const auto& e : g.edges()) MSC_CHECK(g.node(e.lower).mu_max <= g.node(e.upper).mu_min + 1e-12);
  std::set<std::size_t> tip_nodes;
  for(Vertex t : limb_tips(m)) {
    const std::size_t n = g.node_of_vertex_index(t);
    tip_nodes.insert(n);
    MSC_CHECK(g.neighbours(n).size() == 1);
  }
  MSC_CHECK(tip_nodes.size() == 5);
}

// ------------------------------------------------------------------ clusters
MSC_TEST_CASE("segmentation/limbs_in_different_clusters")
{
  const Mesh& m = body();
  for(unsigned k : {6u, 30u}) {
    const Segmentation seg(m, MSC::parameters::number_of_clusters(k));
    std::set<std::size_t> c;
    for(Vertex t : limb_tips(m)) c.insert(seg.cluster_of_vertex()[t]);
    MSC_CHECK(c.size() == 5);
  }
}

MSC_TEST_CASE("segmentation/concavity_refinement_finds_the_crease")
{
  // Two blobs meeting along a concave crease, cut in two by the level set x = 2.2 of the
  // function x (monotone along the shape, so its level sets are the rings): the concavity
  // refinement (eq. 2) must move the boundary onto the crease, 0.64 away, within two ring
  // steps; the boundary at x = 2.2 itself is farther than that.
  const Two_blobs b = make_two_blobs();
  MSC_CHECK(is_closed(b.mesh) && num_vertices(b.mesh) > 1000);
  typedef CGAL::Heat_kernel_diffusion_distance_3<Mesh> Diffusion_distance;
  const auto indexed = Diffusion_distance::make_indexed_mesh(b.mesh, CGAL::parameters::default_values(), "test", true);
  const std::size_t V = indexed->number_of_vertices();
  std::vector<double> f(V);
  std::vector<std::size_t> label(V);
  for(std::size_t v = 0; v < V; ++v) { f[v] = indexed->points[v][0]; label[v] = f[v] < 2.2 ? 0 : 1; }
  const std::vector<std::size_t> before = label;
  const std::vector<double> kmin = MSCI::principal_curvatures(*indexed).k_min;
  const MSCI::Concavity_refinement_result r = MSCI::refine_boundaries_by_concavity(*indexed, f, kmin, label, 2);
  auto offset = [&](const std::vector<std::size_t>& l) { // mean |x - crease| over the boundary edges
    double sum = 0; std::size_t n = 0;
    for(const auto& e : indexed->edges)
      if(l[e[0]] != l[e[1]]) { sum += std::abs((f[e[0]] + f[e[1]]) / 2 - b.crease); ++n; }
    return sum / double(n);
  };
  std::cout << "  crease at x = " << b.crease << ": boundary " << offset(before) / b.step << " ring steps off before, "
            << offset(label) / b.step << " after (" << r.boundaries_moved << " of " << r.boundaries << " moved)" << std::endl;
  MSC_CHECK(r.boundaries == 1 && r.boundaries_moved == 1);
  MSC_CHECK(offset(before) > 2 * b.step);
  MSC_CHECK(offset(label) <= 2 * b.step);
  // the whole segmentation into two clusters: where its boundary lands (printed)
  const Segmentation two(b.mesh, MSC::parameters::number_of_clusters(2u));
  std::cout << "  Reeb_graph_segmentation, K = 2: boundary " << boundary_offset(b.mesh, two.unrefined_cluster_of_vertex(), b.crease) / b.step
            << " ring steps off the crease unrefined, " << boundary_offset(b.mesh, two.cluster_of_vertex(), b.crease) / b.step
            << " refined" << std::endl;
}

MSC_TEST_CASE("segmentation/K_honoured_and_clusters_connected")
{
  const Mesh& m = body();
  for(unsigned k : {1u, 2u, 3u, 7u, 13u, 30u, 100u}) {
    for(bool refine : {false, true}) {
      const Segmentation seg(m, MSC::parameters::number_of_clusters(k).refine_boundaries(refine));
      MSC_CHECK(seg.number_of_clusters() == k);
      const std::vector<std::size_t>& label = seg.cluster_of_vertex();
      MSC_REQUIRE(label.size() == num_vertices(m));
      std::vector<std::size_t> size(k, 0);
      for(std::size_t l : label) { MSC_REQUIRE(l < k); ++size[l]; }
      for(std::size_t s : size) MSC_CHECK(s > 0);
      MSC_CHECK(clusters_connected(m, label, k));
      MSC_CHECK(clusters_connected(m, seg.unrefined_cluster_of_vertex(), k));
    }
  }
}

MSC_TEST_CASE("segmentation/two_poses_agree")
{
  const Mesh& m = body();
  const Mesh p = posed(m, 50 * pi / 180);
  // K = 6: a cluster per limb and the body. (With larger K the big round body, where mu is
  // nearly flat, is cut differently in the two poses: see the user manual.)
  const Segmentation a(m, MSC::parameters::number_of_clusters(6u));
  const Segmentation b(p, MSC::parameters::number_of_clusters(6u));
  const double agree = MSC::partition_agreement(a.cluster_of_vertex(), b.cluster_of_vertex());
  std::cout << "  K = 6: poses agree on " << 100 * agree << "% of vertices" << std::endl;
  MSC_CHECK(agree >= 0.9);
  // the feature points are the same limb tips in both poses
  MSC_CHECK(a.feature_point_indices().size() == 5 && b.feature_point_indices().size() == 5);
}

MSC_TEST_CASE("segmentation/multiple_components")
{
  Mesh m;
  for(int i = 0; i < 3; ++i) {
    Mesh part;
    make_body(part, Vector(10.0 * i, 0, 0));
    CGAL::copy_face_graph(part, m);
  }
  const std::size_t per = num_vertices(m) / 3;
  auto component = [&](std::size_t v) { return v / per; }; // copy_face_graph appends vertices
  for(unsigned k : {1u, 2u, 3u, 10u, 30u}) {
    const Segmentation seg(m, MSC::parameters::number_of_clusters(k));
    const std::size_t n = std::max<std::size_t>(k, 3);
    MSC_CHECK(seg.number_of_clusters() == n);
    MSC_CHECK(seg.statistics().components == 3);
    std::map<std::size_t, std::set<std::size_t> > components_of_cluster;
    std::set<std::size_t> components_with_cluster;
    for(std::size_t v = 0; v < num_vertices(m); ++v) {
      components_of_cluster[seg.cluster_of_vertex()[v]].insert(component(v));
      components_with_cluster.insert(component(v));
    }
    MSC_CHECK(components_of_cluster.size() == n);
    for(const auto& c : components_of_cluster) MSC_CHECK(c.second.size() == 1);
    MSC_CHECK(components_with_cluster.size() == 3);
    MSC_CHECK(clusters_connected(m, seg.cluster_of_vertex(), n));
    // one feature point per limb of each body
    MSC_CHECK(seg.feature_points().size() == 15);
  }
}

// Known truth: each connected component is segmented as if alone (its own eigenpairs and
// diffusion time), so on a mesh of 42 disjoint elongated ellipsoids of very different sizes
// (half-lengths 0.3 to 7, aspect 3 to 5) mu (eq. 1) varies on every component, and the feature
// points of every ellipsoid are its two tips, the two maxima of its diffusion eccentricity.
// (With the 50 eigenpairs shared by the whole mesh, the 42 components had 8 non-constant modes
// between them: the eccentricity and mu were identically 0 on most, and every vertex that was
// first of its neighbourhood in the sweep became a feature point.)
MSC_TEST_CASE("segmentation/many_elongated_components_each_get_mu_and_both_tips")
{
  const std::size_t C = 42;
  msc_test::Soup all;
  std::vector<std::size_t> first(1, 0); // component k: vertices [first[k], first[k + 1])
  std::vector<double> half_length;
  std::vector<std::array<Point, 2> > tips;
  for(std::size_t k = 0; k < C; ++k) {
    const double a = 0.3 * std::pow(1.08, double(k)), b = a / (3. + 0.5 * double(k % 5));
    const std::array<double, 3> centre = {{20. * double(k % 7), 20. * double(k / 7), 0.}};
    all = msc_test::disjoint_union(all, msc_test::ellipsoid(k % 6 == 0 ? 3 : 2, a, b, 0.8 * b, centre));
    first.push_back(all.points.size());
    half_length.push_back(a);
    tips.push_back({{Point(centre[0] - a, centre[1], centre[2]), Point(centre[0] + a, centre[1], centre[2])}});
  }
  const Mesh m = msc_test::to_mesh<Mesh>(all);
  const Segmentation seg(m, MSC::parameters::number_of_clusters(unsigned(2 * C)).refine_boundaries(false));
  MSC_REQUIRE(seg.statistics().components == C);
  MSC_CHECK(seg.statistics().eigenpairs == C * 50); // 50 per component
  std::vector<std::vector<Point> > features(C);
  for(std::size_t f : seg.feature_point_indices()) {
    const std::size_t k = std::size_t(std::upper_bound(first.begin(), first.end(), f) - first.begin()) - 1;
    features[k].push_back(m.point(Vertex(Mesh::size_type(f))));
  }
  const std::vector<double>& mu = seg.scalar_function();
  std::size_t constant = 0, tips_missed = 0, not_two = 0;
  for(std::size_t k = 0; k < C; ++k) {
    if(features[k].size() != 2) ++not_two;
    const auto range = std::minmax_element(mu.begin() + std::ptrdiff_t(first[k]), mu.begin() + std::ptrdiff_t(first[k + 1]));
    if(!(*range.second - *range.first > 0.1 * *range.second)) ++constant;
    for(const Point& tip : tips[k]) {
      double nearest = std::numeric_limits<double>::infinity();
      for(const Point& p : features[k]) nearest = std::min(nearest, std::sqrt(CGAL::squared_distance(p, tip)));
      if(!(nearest < 0.1 * half_length[k])) ++tips_missed;
    }
  }
  std::cout << "  42 ellipsoids: " << constant << " components with a (nearly) constant mu, " << tips_missed
            << " of 84 tips without a feature point, " << not_two << " components without exactly 2 feature points ("
            << seg.feature_point_indices().size() << " in all)" << std::endl;
  MSC_CHECK(constant == 0);
  MSC_CHECK(tips_missed == 0);
  MSC_CHECK(not_two == 0);
}

MSC_TEST_CASE("segmentation/deterministic")
{
  const Mesh& m = body();
  const Segmentation a(m, MSC::parameters::number_of_clusters(12u));
  const Segmentation b(m, MSC::parameters::number_of_clusters(12u));
  MSC_CHECK(a.cluster_of_vertex() == b.cluster_of_vertex());
  MSC_CHECK(a.feature_point_indices() == b.feature_point_indices());
}

MSC_TEST_CASE("segmentation/motion_refinement_lowers_error")
{
  const Mesh& m = body();
  MSC::Mesh_sequence seq(m);
  for(int f = 1; f < 12; ++f) seq.append_frame(body_pose(m, 0.9 * std::sin(0.5 * f)));
  const Segmentation seg(m, MSC::parameters::number_of_clusters(8u).animation_frames(std::cref(seq)));
  const Segmentation::Statistics& s = seg.statistics();
  // recomputed independently of the statistics
  const double e0 = MSC::motion_compensation_error(seq, seg.unrefined_cluster_of_vertex());
  const double e1 = MSC::motion_compensation_error(seq, seg.cluster_of_vertex());
  std::cout << "  E(Pi0) = " << e0 << ", E after concavity = " << s.error_concavity_refined << ", E(Pi) = " << e1
            << " after " << s.motion_iterations << " sweeps" << std::endl;
  MSC_CHECK_CLOSE(s.error_unrefined, e0, 1e-15);
  MSC_CHECK_CLOSE(s.error_refined, e1, 1e-15);
  MSC_CHECK(e1 <= s.error_concavity_refined);
  MSC_CHECK(e1 < e0);
  MSC_CHECK(seg.number_of_clusters() == 8);
  MSC_CHECK(clusters_connected(m, seg.cluster_of_vertex(), 8));
  // the pure-geometry path ignores nothing but the frames
  const Segmentation geo(m, MSC::parameters::number_of_clusters(8u));
  MSC_CHECK(geo.unrefined_cluster_of_vertex() == seg.unrefined_cluster_of_vertex());
  MSC_CHECK(std::isnan(geo.statistics().error_refined));
}

MSC_TEST_CASE("segmentation/free_function")
{
  Mesh m = body();
  auto pm = m.add_property_map<Vertex, std::size_t>("v:test_cluster", 0).first;
  std::vector<Vertex> features;
  const std::size_t n = CGAL::segment_by_reeb_graph(
    m, pm, MSC::parameters::number_of_clusters(9u).feature_points_output_iterator(std::back_inserter(features)));
  MSC_CHECK(n == 9);
  MSC_CHECK(features.size() == 5);
  const Segmentation seg(m, MSC::parameters::number_of_clusters(9u));
  for(Vertex v : vertices(m)) MSC_CHECK(pm[v] == seg.cluster_of_vertex()[v]);
}

MSC_TEST_CASE("segmentation/knobs_are_named_parameters_and_reach_the_free_function")
{
  namespace MSCP = MSC::parameters;
  const Mesh& m = body();
  MSC::Mesh_sequence seq(m);
  for(int f = 1; f < 12; ++f) seq.append_frame(body_pose(m, 0.9 * std::sin(0.5 * f)));
  // the defaults, given explicitly, change nothing
  const Segmentation by_default(m, MSCP::number_of_clusters(8u, MSCP::animation_frames(std::cref(seq))));
  const Segmentation explicit_defaults(
    m, MSCP::number_of_clusters(8u, MSCP::animation_frames(std::cref(seq), MSCP::feature_prominence(0.1,
       MSCP::number_of_intervals(64u, MSCP::number_of_refinement_steps(10u, MSCP::concavity_smoothing(0.05,
       MSCP::max_motion_iterations(100u))))))));
  MSC_CHECK(explicit_defaults.cluster_of_vertex() == by_default.cluster_of_vertex());
  // each knob is honoured
  const Segmentation knobs(
    m, MSCP::number_of_clusters(8u, MSCP::animation_frames(std::cref(seq), MSCP::number_of_intervals(8u,
       MSCP::number_of_refinement_steps(0u, MSCP::max_motion_iterations(0u))))));
  MSC_CHECK(knobs.reeb_graph().number_of_initial_intervals() == 8);
  MSC_CHECK(knobs.statistics().boundary_iterations == 0);
  MSC_CHECK(knobs.statistics().motion_iterations == 0 && knobs.statistics().motion_moves == 0);
  const Segmentation every_maximum(m, MSCP::number_of_clusters(8u, MSCP::feature_prominence(0.0)));
  MSC_CHECK(every_maximum.feature_points().size() >= by_default.feature_points().size());
  const Segmentation highest_only(m, MSCP::number_of_clusters(8u, MSCP::feature_prominence(2.0)));
  MSC_CHECK(highest_only.feature_points().size() == 1);
  // and reaches segment_by_reeb_graph
  Mesh copy = m;
  auto pm = copy.add_property_map<Vertex, std::size_t>("v:knob_cluster", 0).first;
  CGAL::segment_by_reeb_graph(copy, pm, MSCP::number_of_clusters(8u, MSCP::animation_frames(std::cref(seq),
                                          MSCP::number_of_intervals(8u, MSCP::number_of_refinement_steps(0u,
                                          MSCP::max_motion_iterations(0u))))));
  for(Vertex v : vertices(copy)) MSC_CHECK(pm[v] == knobs.cluster_of_vertex()[v]);
}

MSC_TEST_CASE("segmentation/invalid_input")
{
  const Mesh& m = body();
  MSC_CHECK_THROWS(Segmentation(m, MSC::parameters::number_of_clusters(0u)), MSC::Invalid_input_error, "at least 1");
  MSC_CHECK_THROWS(Segmentation(m, MSC::parameters::number_of_clusters(unsigned(num_vertices(m) + 1))),
                   MSC::Invalid_input_error, "clusters asked");
  MSC::Mesh_sequence wrong(3, {{{0, 1, 2}}});
  const double xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  wrong.append_frame(xyz);
  MSC_CHECK_THROWS(Segmentation(m, MSC::parameters::animation_frames(std::cref(wrong))), MSC::Invalid_input_error,
                   "animation frames");
  MSC_CHECK_THROWS(Segmentation(m, MSC::parameters::feature_prominence(-0.5)), MSC::Invalid_input_error, "feature_prominence");
  MSC_CHECK_THROWS(Segmentation(m, MSC::parameters::feature_prominence(std::nan(""))), MSC::Invalid_input_error,
                   "feature_prominence");
  MSC_CHECK_THROWS(Segmentation(m, MSC::parameters::number_of_intervals(0u)), MSC::Invalid_input_error, "number_of_intervals");
  MSC_CHECK_THROWS(Segmentation(m, MSC::parameters::concavity_smoothing(0.0)), MSC::Invalid_input_error, "concavity_smoothing");
  MSC_CHECK_THROWS(Segmentation(m, MSC::parameters::concavity_smoothing(-1.0).number_of_clusters(3u)), MSC::Invalid_input_error,
                   "concavity_smoothing");
}

// ------------------------------------------------------------------ command line
MSC_TEST_CASE("cli/segment_writes_ply_and_labels")
{
  const std::filesystem::path dir = msc_test::temp_dir("segment");
  const Mesh& m = body();
  const std::string obj = (dir / "body.obj").string();
  {
    std::ofstream os(obj);
    os.precision(17);
    for(Vertex v : vertices(m)) os << "v " << m.point(v) << "\n";
    for(auto f : faces(m)) {
      os << "f";
      for(Vertex v : vertices_around_face(m.halfedge(f), m)) os << " " << std::size_t(v) + 1;
      os << "\n";
    }
  }
  const std::string ply = (dir / "seg.ply").string(), labels = (dir / "labels.txt").string();
  std::vector<std::string> args = {"segment", "--mesh", obj, "--clusters", "7", "-o", ply, "--labels", labels, "--json"};
  std::vector<char*> argv;
  for(std::string& a : args) argv.push_back(&a[0]);
  MSC_CHECK(mesh_sequence_codec::run_segment(int(argv.size()), argv.data()) == 0);
  std::ifstream is(labels);
  std::vector<std::size_t> read{std::istream_iterator<std::size_t>(is), std::istream_iterator<std::size_t>()};
  MSC_REQUIRE(read.size() == num_vertices(m));
  const Segmentation seg(m, MSC::parameters::number_of_clusters(7u));
  MSC_CHECK(read == seg.cluster_of_vertex());
  std::ifstream ps(ply);
  std::string first;
  std::getline(ps, first);
  MSC_CHECK(first == "ply");
  // a missing file is an error, not a crash
  std::vector<std::string> bad = {"segment", "--mesh", (dir / "missing.obj").string()};
  std::vector<char*> bargv;
  for(std::string& a : bad) bargv.push_back(&a[0]);
  MSC_CHECK(mesh_sequence_codec::run_segment(int(bargv.size()), bargv.data()) != 0);
  std::filesystem::remove_all(dir);
}

// ------------------------------------------------------------------ shared data
namespace {

// The segmentation (motion-aware refinement on `seq`'s frames) of `seq` in units 10^k and at
// offsets of `offsets` diagonals gives the same clusters up to their labels for every scale, and
// for offsets up to `checked_double` (positions in double) and `checked_float32` (rounded to
// float32); beyond, the mismatches are only printed: the rounding of the moved positions
// (relative 1e-16 or 6e-8 of the offset) is a perturbation of the shape, and the motion-aware
// refinement's choices between nearly equal costs follow it.
void check_segmentation_invariance(const std::string& name, const MSC::Mesh_sequence& seq, unsigned K,
                                   const std::vector<int>& scales, const std::vector<double>& offsets,
                                   double checked_double, double checked_float32)
{
  auto segment = [&](const MSC::Mesh_sequence& s) {
    Mesh m;
    std::vector<std::array<double, 3> > points;
    for(std::size_t v = 0; v < s.number_of_vertices(); ++v) points.push_back(s.position(0, v));
    std::vector<std::array<std::size_t, 3> > triangles(s.triangles().begin(), s.triangles().end());
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, m);
    return Segmentation(m, MSC::parameters::number_of_clusters(K).animation_frames(std::cref(s))).cluster_of_vertex();
  };
  const std::vector<std::size_t> base = segment(seq);
  const double D = MSC::bounding_box_diagonal(seq);
  std::cout << "  " << name << ", vertices in another cluster:";
  for(int k : scales) {
    const std::size_t n = msc_test::partition_mismatches(base, segment(msc_test::transformed_sequence(seq, msc_test::power_of_ten(k))));
    std::cout << " units 1e" << k << ": " << n << ";";
    MSC_CHECK(n == 0);
  }
  for(double far : offsets)
    for(bool float32 : {false, true}) {
      const Eigen::Vector3d o = far * D * Eigen::Vector3d(0.48, -0.6, 0.64);
      const std::size_t n = msc_test::partition_mismatches(
        base, segment(msc_test::transformed_sequence(seq, 1.0, o, Eigen::Matrix3d::Identity(), float32)));
      std::cout << " offset " << far << " D" << (float32 ? " (float32)" : "") << ": " << n << ";";
      if(far <= (float32 ? checked_float32 : checked_double)) MSC_CHECK(n == 0);
    }
  std::cout << std::endl;
}

} // namespace

MSC_TEST_CASE("segmentation/invariance_to_units_and_place")
{
  std::vector<int> scales;
  for(int k = -6; k <= 6; ++k) scales.push_back(k);
  check_segmentation_invariance("sample", MSC::examples::make_sample_sequence(3, 12), 7, scales,
                                {1.0, 1e1, 1e2, 1e3, 1e4}, 1e4, 1e2);
}

MSC_TEST_CASE("data/segmentation_invariance_to_units_and_place")
{
  const std::filesystem::path d = msc_test::require_data_dir();
  for(const std::string name : {"cow", "horse_gallop"}) {
    const std::string base = (d / name / name).string();
    const MSC::Mesh_sequence seq = MSC::IO::read_mesh_sequence(base + "_frame0000.obj", {base + ".pc2"});
    check_segmentation_invariance(name, seq, 20, {-6, 6}, {1e2, 1e4}, 1e2, 0);
  }
}

MSC_TEST_CASE("data/chicken_one_cluster_per_component")
{
  const std::filesystem::path d = msc_test::require_data_dir() / "chicken_crossing";
  Mesh m;
  MSC::IO::read_reference_mesh((d / "chicken_crossing_frame0000.obj").string(), m);
  const Segmentation seg(m, MSC::parameters::number_of_clusters(30u));
  MSC_CHECK(seg.statistics().components == 41);
  MSC_CHECK(seg.number_of_clusters() == 41);
  MSC_CHECK(clusters_connected(m, seg.cluster_of_vertex(), 41));
  // every component has its own eigenpairs: mu varies on each (it was 0 on most of them when
  // the 50 eigenpairs were shared by the mesh)
  const CGAL::Heat_kernel_diffusion_distance_3<Mesh> dd(m, MSC::parameters::number_of_eigenpairs(50u));
  MSC_REQUIRE(dd.number_of_connected_components() == 41);
  std::vector<double> lo(41, std::numeric_limits<double>::infinity()), hi(41, -std::numeric_limits<double>::infinity());
  for(std::size_t v = 0; v < dd.number_of_vertices(); ++v) {
    const std::size_t c = dd.connected_component(v);
    lo[c] = std::min(lo[c], seg.scalar_function()[v]);
    hi[c] = std::max(hi[c], seg.scalar_function()[v]);
  }
  std::size_t constant = 0;
  for(std::size_t c = 0; c < 41; ++c)
    if(!(hi[c] - lo[c] > 1e-6 * hi[c])) ++constant;
  std::cout << "  chicken: " << constant << " of 41 components with a constant mu" << std::endl;
  MSC_CHECK(constant == 0);
  const Segmentation more(m, MSC::parameters::number_of_clusters(60u));
  MSC_CHECK(more.number_of_clusters() == 60);
  MSC_CHECK(clusters_connected(m, more.cluster_of_vertex(), 60));
}

MSC_TEST_CASE("data/dance_two_frames_agree")
{
  const std::filesystem::path d = msc_test::require_data_dir() / "dance";
  const MSC::Mesh_sequence seq = MSC::IO::read_mesh_sequence(
    (d / "dance_frame0000.obj").string(), {(d / "dance_part1.pc2").string(), (d / "dance_part2.pc2").string()});
  Mesh a, b;
  MSC::IO::read_reference_mesh((d / "dance_frame0000.obj").string(), a);
  b = a;
  std::size_t i = 0;
  for(Vertex v : vertices(b)) b.point(v) = seq.point<Point>(100, i++);
  // the pure-geometry path at K = 10 (at K = 30 the agreement is lower: see the user manual)
  const auto np = MSC::parameters::number_of_clusters(10u).refine_boundaries(false);
  const Segmentation sa(a, np);
  const Segmentation sb(b, np);
  MSC_CHECK(sa.number_of_clusters() == 10 && sb.number_of_clusters() == 10);
  const double agree = MSC::partition_agreement(sa.cluster_of_vertex(), sb.cluster_of_vertex());
  std::cout << "  dance frames 0 and 100, K = 10: agree on " << 100 * agree << "% of vertices" << std::endl;
  MSC_CHECK(agree >= 0.9);
  // K = 30, frames 0 and 120, default refinement: the target is 90 %, not met (83 %,
  // user manual); the check is a floor well above what the Reeb nodes gave (64 %)
  Mesh c = a;
  i = 0;
  for(Vertex v : vertices(c)) c.point(v) = seq.point<Point>(120, i++);
  const Segmentation s0(a, MSC::parameters::number_of_clusters(30u));
  const Segmentation s120(c, MSC::parameters::number_of_clusters(30u));
  const double agree30 = MSC::partition_agreement(s0.cluster_of_vertex(), s120.cluster_of_vertex());
  std::cout << "  dance frames 0 and 120, K = 30: agree on " << 100 * agree30 << "% of vertices (target 90%)" << std::endl;
  MSC_CHECK(agree30 >= 0.8);
}

MSC_TEST_MAIN()
