// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the input side of the package: named parameters, the sequence container (from
// arrays, Surface_mesh and Polyhedron_3) and the shipped sample.

#include "test_support.h"
#include "tetrahedron_sequence.h"

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>
#include <CGAL/Mesh_sequence_compression/parameters.h>
#include <sample_sequence.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <limits>
#include <map>

namespace MSC = CGAL::Mesh_sequence_compression;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Simple_cartesian<double> K2;
typedef CGAL::Surface_mesh<K::Point_3> Surface_mesh;
typedef CGAL::Polyhedron_3<K2> Polyhedron;
using msc_test::tetrahedron_sequence;

namespace {

template <typename Mesh>
Mesh mesh_of(const MSC::Mesh_sequence& seq, std::size_t frame = 0)
{
  typedef typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type Point;
  std::vector<Point> points;
  for(std::size_t v = 0; v < seq.number_of_vertices(); ++v) points.push_back(seq.point<Point>(frame, v));
  std::vector<std::vector<std::size_t> > polygons;
  for(const auto& t : seq.triangles()) polygons.push_back({t[0], t[1], t[2]});
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, m);
  return m;
}

} // namespace

// ---------------------------------------------------------------------------- named parameters

MSC_TEST_CASE("parameters/ours_then_cgal")
{
  const Surface_mesh sm;
  auto vpm = get(CGAL::vertex_point, sm);
  const auto np = MSC::parameters::number_of_clusters(7).vertex_point_map(vpm).geom_traits(K());
  using MSC::parameters::choose_parameter;
  using MSC::parameters::get_parameter;
  const unsigned k = choose_parameter(get_parameter(np, MSC::internal_np::number_of_clusters), 30u);
  MSC_CHECK(k == 7);
  auto got = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), 0);
  MSC_CHECK((std::is_same<decltype(got), decltype(vpm)>::value));
  MSC_CHECK(got == vpm);
  MSC_CHECK((!std::is_same<decltype(get_parameter(np, CGAL::internal_np::geom_traits)),
                            CGAL::internal_np::Param_not_found>::value));
}

MSC_TEST_CASE("parameters/cgal_then_ours")
{
  using MSC::parameters::choose_parameter;
  using MSC::parameters::get_parameter;
  const Surface_mesh sm;
  auto vpm = get(CGAL::vertex_point, sm);
  const auto np = MSC::parameters::diffusion_time(
      0.25, MSC::parameters::number_of_clusters(12, CGAL::parameters::vertex_point_map(vpm).geom_traits(K())));
  MSC_CHECK(choose_parameter(get_parameter(np, MSC::internal_np::number_of_clusters), 30u) == 12);
  MSC_CHECK(choose_parameter(get_parameter(np, MSC::internal_np::diffusion_time), -1.0) == 0.25);
  MSC_CHECK(choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), 0) == vpm);
  // Absent parameters fall back to the default.
  MSC_CHECK(choose_parameter(get_parameter(np, MSC::internal_np::target_bpvf), 4.5) == 4.5);
  MSC_CHECK(choose_parameter(get_parameter(CGAL::parameters::default_values(), MSC::internal_np::lossless), true));
}

MSC_TEST_CASE("parameters/flat_chains_in_any_order")
{
  using MSC::parameters::choose_parameter;
  using MSC::parameters::get_parameter;
  const Surface_mesh sm;
  const auto vpm = get(CGAL::vertex_point, sm);
  const auto vim = get(CGAL::vertex_index, sm);
  const auto a = MSC::parameters::number_of_clusters(30u).target_bpvf(4.0).vertex_point_map(vpm).lossless(true)
                   .number_of_threads(3u);
  const auto b = MSC::parameters::vertex_point_map(vpm).lossless(true).geom_traits(K()).number_of_threads(3u)
                   .vertex_index_map(vim).number_of_clusters(30u).target_bpvf(4.0);
  const auto c = MSC::parameters::number_of_threads(3u).number_of_clusters(30u).lossless(true).target_bpvf(4.0)
                   .vertex_point_map(vpm);
  auto check = [&](const auto& np) {
    MSC_CHECK(choose_parameter(get_parameter(np, MSC::internal_np::number_of_clusters), 0u) == 30u);
    MSC_CHECK(choose_parameter(get_parameter(np, MSC::internal_np::target_bpvf), 0.0) == 4.0);
    MSC_CHECK(choose_parameter(get_parameter(np, MSC::internal_np::lossless), false));
    MSC_CHECK(choose_parameter(get_parameter(np, MSC::internal_np::number_of_threads), 0u) == 3u);
    MSC_CHECK(MSC::internal::number_of_threads(np) == 3u);
    MSC_CHECK(choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), 0) == vpm);
    MSC_CHECK(CGAL::parameters::get_parameter_reference(np, MSC::internal_np::lossless));
    // absent: the default
    MSC_CHECK(choose_parameter(get_parameter(np, MSC::internal_np::diffusion_time), -1.0) == -1.0);
    MSC_CHECK(choose_parameter(get_parameter(np, MSC::internal_np::reference_quantization_bits), 12u) == 12u);
    typedef std::decay_t<decltype(np)> NP;
    MSC_CHECK((!CGAL::parameters::is_default_parameter<NP, MSC::internal_np::target_bpvf_t>::value));
    MSC_CHECK((CGAL::parameters::is_default_parameter<NP, MSC::internal_np::refine_boundaries_t>::value));
    // CGAL's helpers read our chains
    MSC_CHECK((std::is_same<typename CGAL::GetVertexPointMap<Surface_mesh, NP>::const_type, std::decay_t<decltype(vpm)> >::value));
  };
  check(a);
  check(b);
  check(c);
  MSC_CHECK((std::is_same<decltype(get_parameter(b, CGAL::internal_np::vertex_index)), std::decay_t<decltype(vim)> >::value));
  MSC_CHECK((std::is_same<decltype(get_parameter(a, CGAL::internal_np::vertex_index)), CGAL::internal_np::Param_not_found>::value));
  MSC_CHECK((std::is_same<decltype(get_parameter(c, CGAL::internal_np::geom_traits)), CGAL::internal_np::Param_not_found>::value));
  // CGAL parameters that are not members of our chains still append (the chain is then CGAL's)
  const auto d = a.number_of_iterations(5);
  MSC_CHECK(choose_parameter(get_parameter(d, CGAL::internal_np::number_of_iterations), 0) == 5);
  MSC_CHECK(choose_parameter(get_parameter(d, MSC::internal_np::number_of_clusters), 0u) == 30u);
  // the thread count: at least 1, by default the hardware's
  MSC_CHECK(MSC::internal::default_number_of_threads() >= 1);
  MSC_CHECK(MSC::internal::number_of_threads(CGAL::parameters::default_values()) == MSC::internal::default_number_of_threads());
  MSC_CHECK(MSC::internal::number_of_threads(MSC::parameters::number_of_threads(0u)) == 1u);
}

MSC_TEST_CASE("parameters/cgal_started_chains_are_accepted")
{
  const MSC::Mesh_sequence sample = MSC::examples::make_sample_sequence(2, 2);
  const Surface_mesh sm = mesh_of<Surface_mesh>(sample);
  const auto vpm = get(CGAL::vertex_point, sm);
  const auto vim = get(CGAL::vertex_index, sm);
  const MSC::Mesh_sequence a(sm, CGAL::parameters::vertex_point_map(vpm).vertex_index_map(vim));
  const MSC::Mesh_sequence b(sm, MSC::parameters::number_of_threads(1u, CGAL::parameters::vertex_point_map(vpm)));
  const MSC::Mesh_sequence c(sm, MSC::parameters::vertex_index_map(vim).vertex_point_map(vpm));
  MSC_CHECK(a.coordinates() == b.coordinates() && b.coordinates() == c.coordinates());
  // the two-argument form appends to a CGAL chain and gives a CGAL chain
  typedef CGAL::Named_function_parameters<std::decay_t<decltype(vpm)>, CGAL::internal_np::vertex_point_t> Cgal_chain;
  static_assert(std::is_same<decltype(MSC::parameters::lossless(true, CGAL::parameters::vertex_point_map(vpm))),
                             CGAL::Named_function_parameters<bool, MSC::internal_np::lossless_t, Cgal_chain> >::value,
                "the append form keeps CGAL's chain type");
}

// ---------------------------------------------------------------------------- Mesh_sequence

MSC_TEST_CASE("sequence/layout_and_access")
{
  MSC::Mesh_sequence seq = tetrahedron_sequence(3);
  MSC_CHECK(seq.number_of_vertices() == 4);
  MSC_CHECK(seq.number_of_frames() == 3);
  MSC_CHECK(seq.number_of_triangles() == 4);
  MSC_CHECK(seq.coordinates().size() == 36);
  MSC_CHECK(seq.coordinates()[3 * (2 * 4 + 3) + 2] == 5.0); // frame 2, vertex 3, z
  MSC_CHECK(seq.position(1, 1)[0] == 2.0);
  MSC_CHECK(seq.point<K::Point_3>(2, 2) == K::Point_3(0, 1, 2));
  std::vector<K::Point_3> pts(4, K::Point_3(1, 2, 3));
  seq.append_frame(pts);
  MSC_CHECK(seq.number_of_frames() == 4 && seq.position(3, 0)[2] == 3.0);
  std::vector<std::array<float, 3> > fpts(4, {{0.5f, 0.25f, -1.f}});
  seq.append_frame(fpts);
  MSC_CHECK(seq.position(4, 3)[1] == 0.25);
}

MSC_TEST_CASE("sequence/rejects_bad_input")
{
  MSC_CHECK_THROWS(MSC::Mesh_sequence(3, {{0, 1, 3}}), MSC::Invalid_input_error, "refers to vertex 3");
  MSC_CHECK_THROWS(MSC::Mesh_sequence(3, {{0, 1, 1}}), MSC::Invalid_input_error, "repeats a vertex");
  MSC::Mesh_sequence seq = tetrahedron_sequence(1);
  std::vector<double> bad(12, 0.0);
  bad[7] = std::numeric_limits<double>::quiet_NaN();
  MSC_CHECK_THROWS(seq.append_frame(bad.data()), MSC::Invalid_input_error, "vertex 2 has a non-finite");
  bad[7] = std::numeric_limits<double>::infinity();
  MSC_CHECK_THROWS(seq.append_frame(bad.data()), MSC::Invalid_input_error, "non-finite");
  MSC_CHECK(seq.number_of_frames() == 1); // nothing appended by the failed calls
  std::vector<K::Point_3> three(3, K::Point_3(0, 0, 0));
  MSC_CHECK_THROWS(seq.append_frame(three), MSC::Invalid_input_error, "has 3 points, expected 4");
}

MSC_TEST_CASE("sequence/from_surface_mesh_and_polyhedron")
{
  const MSC::Mesh_sequence sample = MSC::examples::make_sample_sequence(2, 3);
  const Surface_mesh sm = mesh_of<Surface_mesh>(sample, 1);
  const Polyhedron ph = mesh_of<Polyhedron>(sample, 1);
  const MSC::Mesh_sequence a(sm), b(ph);
  MSC_CHECK(a.triangles() == sample.triangles());
  MSC_CHECK(a.coordinates() == std::vector<double>(sample.frame(1), sample.frame(1) + 3 * sample.number_of_vertices()));
  MSC_CHECK(b.number_of_vertices() == sample.number_of_vertices());
  MSC_CHECK(b.coordinates() == a.coordinates()); // Polyhedron keeps insertion order too
  // Same faces up to the starting vertex of each triangle (Polyhedron stores halfedges).
  std::vector<std::array<std::size_t, 3> > ta = a.triangles(), tb = b.triangles();
  auto canon = [](std::array<std::size_t, 3> t) {
    while(t[0] != std::min({t[0], t[1], t[2]})) t = {t[1], t[2], t[0]};
    return t;
  };
  for(auto& t : ta) t = canon(t);
  for(auto& t : tb) t = canon(t);
  std::sort(ta.begin(), ta.end());
  std::sort(tb.begin(), tb.end());
  MSC_CHECK(ta == tb);
  // A user-given vertex index map defines the order: reverse it.
  std::map<Surface_mesh::Vertex_index, std::size_t> reversed;
  for(auto v : vertices(sm)) reversed[v] = num_vertices(sm) - 1 - std::size_t(v);
  const MSC::Mesh_sequence r(sm, CGAL::parameters::vertex_index_map(boost::make_assoc_property_map(reversed)));
  MSC_CHECK(r.position(0, 0) == a.position(0, sample.number_of_vertices() - 1));
  // A quad is rejected.
  Surface_mesh quad;
  auto v0 = quad.add_vertex(K::Point_3(0, 0, 0)), v1 = quad.add_vertex(K::Point_3(1, 0, 0));
  auto v2 = quad.add_vertex(K::Point_3(1, 1, 0)), v3 = quad.add_vertex(K::Point_3(0, 1, 0));
  quad.add_face(v0, v1, v2, v3);
  MSC_CHECK_THROWS(MSC::Mesh_sequence{quad}, MSC::Invalid_input_error, "not a triangle");
}

// ---------------------------------------------------------------------------- sample

MSC_TEST_CASE("sample/articulated_creature")
{
  const MSC::Mesh_sequence seq = MSC::examples::make_sample_sequence(4, 60);
  MSC_CHECK(seq.number_of_vertices() == 2562);
  MSC_CHECK(seq.number_of_frames() == 60);
  const Surface_mesh sm = mesh_of<Surface_mesh>(seq, 0);
  MSC_CHECK(CGAL::is_closed(sm) && CGAL::is_triangle_mesh(sm));
  MSC_CHECK(CGAL::Polygon_mesh_processing::is_outward_oriented(sm));
  // It moves, and no single affine map explains the motion, but a few parts nearly do.
  const double D = MSC::bounding_box_diagonal(seq, 0);
  MSC_CHECK(D > 4);
  const double single = MSC::motion_compensation_error(seq, std::vector<std::size_t>(seq.number_of_vertices(), 0));
  MSC_CHECK(single > 1e-4);
}

MSC_TEST_MAIN()
