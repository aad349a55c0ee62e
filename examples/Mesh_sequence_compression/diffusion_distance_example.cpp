// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Loads a triangle mesh, computes the heat-kernel diffusion distance from one vertex to all
// vertices, and writes the mesh as a PLY file whose vertex colours show the distance (blue near,
// red far). Also prints the vertex of largest diffusion eccentricity (an extremity).
//
//   diffusion_distance_example [mesh.obj|off|ply [source_vertex [out.ply [eigenpairs]]]]
// Without a mesh, a stretched, bumpy subdivided icosahedron is used.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Heat_kernel_diffusion_distance_3.h>
#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/IO/Color.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
namespace MSC = CGAL::Mesh_sequence_compression;

// Blue (0) -> green (0.5) -> red (1).
CGAL::IO::Color ramp(double x)
{
  x = std::min(1., std::max(0., x));
  const double r = std::min(1., std::max(0., 2. * x - 0.5)), b = std::min(1., std::max(0., 1.5 - 2. * x));
  const double g = 1. - std::abs(2. * x - 1.);
  return CGAL::IO::Color(static_cast<unsigned char>(255 * r), static_cast<unsigned char>(255 * g),
                         static_cast<unsigned char>(255 * b));
}

int main(int argc, char** argv)
{
  try {
    Mesh tm;
    if(argc > 1)
      MSC::IO::read_reference_mesh(argv[1], tm);
    else {
      CGAL::make_icosahedron(tm, K::Point_3(0, 0, 0), 1.);
      CGAL::Subdivision_method_3::Loop_subdivision(tm, CGAL::parameters::number_of_iterations(4));
      for(Vertex v : vertices(tm)) { // a shape with two ends and a bump
        const K::Point_3& p = tm.point(v);
        const double f = 1. + 0.3 * std::exp(-10. * ((p.y() - 0.8) * (p.y() - 0.8) + p.x() * p.x()));
        tm.point(v) = K::Point_3(3. * p.x() * f, p.y() * f, p.z() * f);
      }
    }
    const std::size_t source = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 0;
    const std::string output = argc > 3 ? argv[3] : "diffusion_distance.ply";
    const unsigned int eigenpairs = argc > 4 ? static_cast<unsigned int>(std::strtoul(argv[4], nullptr, 10)) : 100u;
    if(source >= num_vertices(tm)) {
      std::cerr << "source vertex " << source << " out of range (the mesh has " << num_vertices(tm) << " vertices)\n";
      return 1;
    }

    // Eigenpairs once; then any number of queries.
    const CGAL::Heat_kernel_diffusion_distance_3<Mesh> dd(tm, MSC::parameters::number_of_eigenpairs(eigenpairs));
    // each connected component has its own eigenpairs and diffusion time
    const std::size_t c = dd.connected_component(source);
    std::cout << dd.number_of_vertices() << " vertices, " << dd.number_of_connected_components()
              << " component(s); the source's: " << dd.number_of_eigenpairs(c) << " eigenpairs (largest eigenvalue "
              << dd.eigenvalues(c).back() << "), t = " << dd.diffusion_time(c) << "\n";

    Mesh::Property_map<Vertex, double> d2 = tm.add_property_map<Vertex, double>("v:squared_diffusion_distance", 0.).first;
    dd.squared_distances_from(dd.vertex(source), d2);

    double far = 0.;
    for(Vertex v : vertices(tm)) if(std::isfinite(d2[v])) far = std::max(far, std::sqrt(d2[v]));
    Mesh::Property_map<Vertex, CGAL::IO::Color> colour = tm.add_property_map<Vertex, CGAL::IO::Color>("v:color").first;
    for(Vertex v : vertices(tm)) // other components (infinite distance) are red
      colour[v] = ramp(std::isfinite(d2[v]) && far > 0. ? std::sqrt(d2[v]) / far : 1.);

    const std::vector<double>& e = dd.diffusion_eccentricities();
    const std::size_t extremity = std::size_t(std::max_element(e.begin(), e.end()) - e.begin());
    std::cout << "vertex of largest diffusion eccentricity: " << extremity << " at " << tm.point(dd.vertex(extremity)) << "\n";

    tm.remove_property_map(d2); // keep the PLY to positions, faces and colours
    std::ofstream os(output, std::ios::binary);
    if(!os || !CGAL::IO::write_PLY(os, tm)) {
      std::cerr << output << ": cannot write the PLY file\n";
      return 1;
    }
    std::cout << "wrote " << output << " (d_t from vertex " << source << " as vertex colours)\n";
    return 0;
  } catch(const std::exception& ex) {
    std::cerr << "error: " << ex.what() << "\n";
    return 1;
  }
}
