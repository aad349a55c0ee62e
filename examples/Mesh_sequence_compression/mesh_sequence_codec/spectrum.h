// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// mesh_sequence_codec spectrum --mesh M [--eigenpairs N] [--threads N] [--triangulate] [--json]
// Prints the N smallest Laplace–Beltrami eigenvalues of each connected component of a triangle
// mesh (cotangent stiffness, lumped mass), ascending, and the seconds the eigenpair computation
// took. With --json: one object {"eigenvalues": [...], "component_eigenvalues": [[...], ...],
// "seconds": s, ...}, "eigenvalues" those of all components merged in ascending order. A
// connected component of zero area (all its triangles degenerate) has no spectrum: an error
// naming it (exit code 1).

#ifndef MESH_SEQUENCE_CODEC_SPECTRUM_H
#define MESH_SEQUENCE_CODEC_SPECTRUM_H

#include "common.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Heat_kernel_diffusion_distance_3.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <iomanip>
#include <limits>
#include <vector>

namespace mesh_sequence_codec {

inline int run_spectrum(int argc, char** argv)
{
  CLI::App app("Prints the smallest Laplace-Beltrami eigenvalues of a triangle mesh",
               "mesh_sequence_codec spectrum");
  describe(app, "mesh_sequence_codec spectrum --mesh horse.obj --eigenpairs 20");
  std::string mesh;
  unsigned int eigenpairs = 100;
  unsigned threads = MSC::internal::default_number_of_threads();
  bool as_json = false;
  app.add_option("--mesh", mesh, "triangle mesh (OBJ/OFF/PLY)")->required();
  app.add_option("--eigenpairs", eigenpairs, "number of eigenpairs of each connected component, its "
                 "constant mode included (lowered to the component's number of vertices)")
    ->check(CLI::Range(1u, std::numeric_limits<unsigned int>::max()));
  app.add_option("--threads", threads, "number of threads of the eigensolver (default: the hardware's; the result does not depend on it)")
    ->check(CLI::Range(1u, std::numeric_limits<unsigned>::max()));
  bool triangulate = false;
  add_triangulate_flag(app, triangulate);
  app.add_flag("--json", as_json, "print one JSON object");
  return guarded(app, argc, argv, [&]() {
    typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
    typedef CGAL::Surface_mesh<K::Point_3> Mesh;
    Mesh tm;
    MSC::IO::read_reference_mesh(mesh, tm, MSC::parameters::triangulate_faces(triangulate));
    const Stopwatch clock;
    const CGAL::Heat_kernel_diffusion_distance_3<Mesh> dd(
      tm, MSC::parameters::number_of_eigenpairs(eigenpairs).number_of_threads(threads));
    const double seconds = clock.seconds();
    const std::size_t components = dd.number_of_connected_components();
    std::vector<double> merged;
    for(std::size_t c = 0; c < components; ++c)
      merged.insert(merged.end(), dd.eigenvalues(c).begin(), dd.eigenvalues(c).end());
    std::sort(merged.begin(), merged.end());
    if(as_json) {
      json out;
      out["eigenvalues"] = merged;
      json by_component = json::array();
      for(std::size_t c = 0; c < components; ++c) by_component.push_back(dd.eigenvalues(c));
      out["component_eigenvalues"] = by_component;
      out["seconds"] = seconds;
      out["vertices"] = dd.number_of_vertices();
      out["connected_components"] = dd.number_of_connected_components();
      out["total_area"] = dd.total_area();
      std::cout << out.dump(2) << std::endl;
    } else {
      std::cout << mesh << ": " << dd.number_of_vertices() << " vertices, "
                << dd.number_of_connected_components() << " connected component(s), area "
                << dd.total_area() << "\n"
                << std::setprecision(12);
      for(std::size_t c = 0; c < components; ++c) {
        if(components > 1)
          std::cout << "component " << c << " (" << dd.component_vertices(c).size() << " vertices, area "
                    << dd.component_area(c) << "): ";
        std::cout << dd.number_of_eigenpairs(c) << " smallest eigenvalues (ascending):\n";
        for(double l : dd.eigenvalues(c)) std::cout << l << "\n";
      }
      std::cout << std::setprecision(4) << "seconds: " << seconds << std::endl;
    }
    return 0;
  });
}

} // namespace mesh_sequence_codec

#endif // MESH_SEQUENCE_CODEC_SPECTRUM_H
