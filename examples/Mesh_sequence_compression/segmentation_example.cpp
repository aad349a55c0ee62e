// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Segments a triangle mesh into clusters meant to move rigidly (Reeb-graph segmentation),
// with the cluster of each vertex in a property map of the Surface_mesh; prints the size of
// each cluster and, if asked, writes the mesh as a PLY file coloured by cluster.
//
//   segmentation_example [mesh.obj|off|ply [clusters [out.ply [frames.pc2]]]]
// Without a mesh, the shipped sample (an animated creature) is used, with its animation so
// that cluster boundaries also follow the motion; with a mesh, its PC2 frames do the same.

#include "sample_sequence.h" // the shipped sample: an animated creature

#include <CGAL/Reeb_graph_segmentation.h>
#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/IO/Color.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
namespace MSC = CGAL::Mesh_sequence_compression;

// Well-separated colours: hues spaced by the golden ratio of the circle (HSV to RGB).
CGAL::IO::Color cluster_colour(std::size_t c)
{
  const double h = std::fmod(double(c) * 0.618033988749895, 1.) * 6., x = 1. - std::abs(std::fmod(h, 2.) - 1.);
  const double rgb[6][3] = {{1, x, 0}, {x, 1, 0}, {0, 1, x}, {0, x, 1}, {x, 0, 1}, {1, 0, x}};
  const double* p = rgb[std::min(5, int(h))];
  auto byte = [](double t) { return static_cast<unsigned char>(40 + 215 * t); };
  return CGAL::IO::Color(byte(p[0]), byte(p[1]), byte(p[2]));
}

int main(int argc, char** argv)
{
  try {
    Mesh tm;
    MSC::Mesh_sequence frames; // vertex order: that of tm
    if(argc > 1) {
      MSC::IO::read_reference_mesh(argv[1], tm);
      if(argc > 4) frames = MSC::IO::read_mesh_sequence(argv[1], {argv[4]});
    } else {
      frames = MSC::examples::make_sample_sequence(4, 120);
      std::vector<K::Point_3> points;
      for(std::size_t v = 0; v < frames.number_of_vertices(); ++v) points.push_back(frames.point<K::Point_3>(0, v));
      CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, frames.triangles(), tm);
    }
    const unsigned int clusters = argc > 2 ? static_cast<unsigned int>(std::strtoul(argv[2], nullptr, 10)) : 20u;
    const std::string output = argc > 3 ? argv[3] : "";

    // The segmentation writes each vertex's cluster, in [0, K), into a property map of the mesh.
    Mesh::Property_map<Vertex, std::size_t> cluster = tm.add_property_map<Vertex, std::size_t>("v:cluster", 0).first;
    const auto np = MSC::parameters::number_of_clusters(clusters);
    const std::size_t k = frames.number_of_frames() > 1
                            ? CGAL::segment_by_reeb_graph(tm, cluster, MSC::parameters::animation_frames(std::cref(frames), np))
                            : CGAL::segment_by_reeb_graph(tm, cluster, np);

    std::vector<std::size_t> size(k, 0);
    for(Vertex v : vertices(tm)) ++size[cluster[v]];
    std::cout << num_vertices(tm) << " vertices in " << k << " clusters"
              << (frames.number_of_frames() > 1 ? " (boundaries refined by the motion of "
                                                      + std::to_string(frames.number_of_frames()) + " frames)"
                                                : "")
              << ":\n";
    for(std::size_t c = 0; c < k; ++c) std::cout << "  cluster " << c << ": " << size[c] << " vertices\n";

    if(!output.empty()) {
      Mesh::Property_map<Vertex, CGAL::IO::Color> colour = tm.add_property_map<Vertex, CGAL::IO::Color>("v:color").first;
      for(Vertex v : vertices(tm)) colour[v] = cluster_colour(cluster[v]);
      tm.remove_property_map(cluster); // keep the PLY to positions, faces and colours
      std::ofstream os(output, std::ios::binary);
      if(!os || !CGAL::IO::write_PLY(os, tm)) {
        std::cerr << output << ": cannot write the PLY file\n";
        return 1;
      }
      std::cout << "wrote " << output << " (clusters as vertex colours)\n";
    }
    return 0;
  } catch(const std::exception& ex) {
    std::cerr << "error: " << ex.what() << "\n";
    return 1;
  }
}
