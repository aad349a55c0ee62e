// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Encodes an animation with a Polyhedron_3 over Simple_cartesian<double> as the reference
// mesh and a segmentation made by the caller, then decodes the reference mesh into another
// Polyhedron_3 and a range of frames.

#include "sample_sequence.h"

#include <CGAL/Mesh_sequence_decoder.h>
#include <CGAL/Mesh_sequence_encoder.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>

#include <boost/property_map/property_map.hpp>

#include <iostream>
#include <map>
#include <sstream>
#include <vector>

typedef CGAL::Simple_cartesian<double> K;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef boost::graph_traits<Polyhedron>::vertex_descriptor vertex_descriptor;
namespace MSC = CGAL::Mesh_sequence_compression;

int main()
{
  const MSC::Mesh_sequence frames = MSC::examples::make_sample_sequence(4, 120);
  std::vector<K::Point_3> points;
  for(std::size_t v = 0; v < frames.number_of_vertices(); ++v) points.push_back(frames.point<K::Point_3>(0, v));
  Polyhedron mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, frames.triangles(), mesh);

  // The caller's segmentation: each vertex goes to the nearest of a few seed points of the
  // rest pose (the body centre and the six limb tips), in a std::map of vertex descriptors.
  const std::vector<K::Point_3> seeds = {{0, 0, 0},   {0, 0, 1.4}, {2.2, 0, 0.8}, {-2.2, 0, 0.8},
                                         {1.5, 0, -2}, {-1.5, 0, -2}, {0, -2, -0.6}};
  std::map<vertex_descriptor, int> cluster;
  for(vertex_descriptor v : vertices(mesh)) {
    int best = 0;
    for(int k = 1; k < int(seeds.size()); ++k)
      if(CGAL::squared_distance(v->point(), seeds[k]) < CGAL::squared_distance(v->point(), seeds[best])) best = k;
    cluster[v] = best;
  }

  try {
    CGAL::Mesh_sequence_encoder<Polyhedron> encoder(
      mesh, MSC::parameters::target_bpvf(4.0).vertex_cluster_map(boost::make_assoc_property_map(cluster)));
    std::stringstream stream;
    const MSC::Mesh_sequence_encoding_statistics s = encoder.encode(frames, stream);
    std::cout << s.bytes << " bytes, " << s.bpvf << " bpvf, " << s.number_of_clusters << " clusters, KG "
              << s.kg_error << " %" << std::endl;

    CGAL::Mesh_sequence_decoder decoder(stream);
    Polyhedron decoded_mesh;
    decoder.decode_reference_mesh(decoded_mesh);
    // Only frames 60 to 69: the other residual chunks are not read.
    const MSC::Mesh_sequence part = decoder.decode_frames(60, 70);
    std::cout << "decoded a Polyhedron_3 of " << num_vertices(decoded_mesh) << " vertices and frames 60-69; vertex 0 at frame 60: ("
              << part.position(0, 0)[0] << ", " << part.position(0, 0)[1] << ", " << part.position(0, 0)[2]
              << "), originally (" << frames.position(60, 0)[0] << ", " << frames.position(60, 0)[1] << ", "
              << frames.position(60, 0)[2] << ")" << std::endl;
  } catch(const MSC::Mesh_sequence_error& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
