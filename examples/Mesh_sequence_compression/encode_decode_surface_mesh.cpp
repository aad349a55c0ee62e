// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Encodes an animation held as Surface_mesh frames at 6 bits per vertex per frame, writes
// the stream to a file, reads it back and measures the error.
//
//   encode_decode_surface_mesh [output.msc]

#include "sample_sequence.h" // the shipped sample: an animated creature

#include <CGAL/Mesh_sequence_decoder.h>
#include <CGAL/Mesh_sequence_encoder.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <fstream>
#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace MSC = CGAL::Mesh_sequence_compression;

int main(int argc, char** argv)
{
  const char* file = argc > 1 ? argv[1] : "creature.msc";

  // The animation as one Surface_mesh per frame, all with the same connectivity.
  const MSC::Mesh_sequence sample = MSC::examples::make_sample_sequence(4, 120);
  std::vector<K::Point_3> points;
  for(std::size_t v = 0; v < sample.number_of_vertices(); ++v) points.push_back(sample.point<K::Point_3>(0, v));
  Mesh reference;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, sample.triangles(), reference);
  std::vector<Mesh> frames(sample.number_of_frames(), reference);
  for(std::size_t f = 0; f < frames.size(); ++f)
    for(Mesh::Vertex_index v : frames[f].vertices())
      frames[f].point(v) = sample.point<K::Point_3>(f, std::size_t(v));

  try {
    // Encode: 30 clusters found by the Reeb-graph segmentation, 6 bits per vertex per frame.
    CGAL::Mesh_sequence_encoder<Mesh> encoder(
      reference, MSC::parameters::target_bpvf(6.0).number_of_clusters(30u));
    std::ofstream out(file, std::ios::binary);
    const MSC::Mesh_sequence_encoding_statistics s = encoder.encode_meshes(frames, out);
    out.close();
    std::cout << "encoded " << s.number_of_frames << " frames of " << s.number_of_vertices << " vertices into "
              << s.bytes << " bytes: " << s.bpvf << " bpvf (" << s.bpvf_without_frame0 << " without frame 0), "
              << s.total_seconds << " s" << std::endl;
    for(const auto& section : s.section_bytes) std::cout << "  " << section.first << ": " << section.second << " bytes\n";

    // Decode: the header first, then the reference mesh and the frames.
    std::ifstream in(file, std::ios::binary);
    CGAL::Mesh_sequence_decoder decoder(in);
    std::cout << "stream: " << decoder.number_of_vertices() << " vertices, " << decoder.number_of_frames()
              << " frames, " << decoder.number_of_clusters() << " clusters" << std::endl;
    Mesh decoded_reference;
    decoder.decode_reference_mesh(decoded_reference);
    const MSC::Mesh_sequence decoded = decoder.decode();
    std::cout << "KG error " << MSC::kg_error(sample, decoded) << " % (the encoder predicted " << s.kg_error
              << " %), relative RMSE " << MSC::rmse(sample, decoded) / MSC::bounding_box_diagonal(sample) << std::endl;
  } catch(const MSC::Mesh_sequence_error& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
