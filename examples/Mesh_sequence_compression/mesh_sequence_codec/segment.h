// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// mesh_sequence_codec segment --mesh M [--frames F.pc2 ...] [--clusters K] [-o seg.ply|-]
//                             [--labels labels.txt|-] [--triangulate] [--threads N] [--quiet] [--json]
// Reeb-graph segmentation of the reference mesh: a PLY coloured by cluster, the cluster of
// each vertex, and with frames the motion-compensation errors before and after refinement.

#ifndef MESH_SEQUENCE_CODEC_SEGMENT_H
#define MESH_SEQUENCE_CODEC_SEGMENT_H

#include "common.h"
#include "sequence_output.h"

#include <CGAL/Reeb_graph_segmentation.h>
#include <CGAL/Mesh_sequence_compression/internal/support/atomic_file.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>

namespace mesh_sequence_codec {

/// A colour per cluster: hues stepped by the golden angle, with alternating brightness so
/// that neighbouring indices stay distinct.
inline std::array<int, 3> cluster_colour(std::size_t k)
{
  const double h = std::fmod(double(k) * 0.618033988749895, 1.0) * 6.0;
  const double s = (k % 3 == 1) ? 0.45 : 0.75, v = (k % 2) ? 0.8 : 0.95;
  const int i = int(h);
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch(i % 6) {
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    case 5: r = v; g = p; b = q; break;
    default: break;
  }
  return {{int(std::lround(255 * r)), int(std::lround(255 * g)), int(std::lround(255 * b))}};
}

/// Writes an ASCII PLY of frame 0 of `seq` with one colour per cluster; "-" writes it to
/// standard output (through /dev/stdout, which the atomic writer writes in place).
inline void write_segmentation_PLY(const std::string& filename, const MSC::Mesh_sequence& seq,
                                   const std::vector<std::size_t>& cluster)
{
  std::ostringstream os;
  os << std::setprecision(9);
  os << "ply\nformat ascii 1.0\ncomment Reeb-graph segmentation, one colour per cluster\n"
     << "element vertex " << seq.number_of_vertices() << "\nproperty float x\nproperty float y\nproperty float z\n"
     << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty int cluster\n"
     << "element face " << seq.number_of_triangles() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for(std::size_t v = 0; v < seq.number_of_vertices(); ++v) {
    const auto p = seq.position(0, v);
    const auto c = cluster_colour(cluster[v]);
    os << p[0] << " " << p[1] << " " << p[2] << " " << c[0] << " " << c[1] << " " << c[2] << " " << cluster[v] << "\n";
  }
  for(const auto& t : seq.triangles()) os << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  const std::string text = os.str();
  if(is_standard_stream(filename)) std::cout.flush();
  MSC::internal::write_file_atomically(is_standard_stream(filename) ? std::string("/dev/stdout") : filename,
                                       [&](std::ostream& out) { out << text; });
}

inline int run_segment(int argc, char** argv)
{
  CLI::App app("Reeb-graph segmentation of the reference mesh into clusters of similar motion",
               "mesh_sequence_codec segment");
  describe(app, "mesh_sequence_codec segment --mesh horse.obj --frames horse.pc2 --clusters 30 -o clusters.ply --labels clusters.txt");
  bool quiet = false;
  add_quiet_flag(app, quiet);
  std::string mesh, ply, labels;
  std::vector<std::string> frames;
  unsigned clusters = 30, eigenpairs = 50;
  unsigned threads = MSC::internal::default_number_of_threads();
  bool as_json = false, no_refine = false;
  app.add_option("--mesh", mesh, "reference mesh (OBJ/OFF/PLY)")->required();
  app.add_option("--frames", frames, "PC2 or MDD caches in frame order, - (one cache on standard input), or one mesh file per "
                                     "frame: enables the "
                                     "motion-aware refinement and the errors E(Pi)");
  app.add_option("--clusters,-k", clusters, "number of clusters K (at least the number of components)")
    ->check(CLI::Range(1u, std::numeric_limits<unsigned>::max()));
  app.add_option("--eigenpairs", eigenpairs, "Laplace-Beltrami eigenpairs of the diffusion distance")
    ->check(CLI::Range(1u, std::numeric_limits<unsigned>::max()));
  app.add_option("-o,--output", ply, "PLY file of the reference mesh, one colour per cluster; - for standard output "
                                    "(the summary then goes to standard error)");
  app.add_option("--labels", labels, "text file, the cluster index of each vertex, one a line in vertex order; - for "
                                    "standard output");
  app.add_flag("--no-refine", no_refine, "skip boundary refinement (the partition Pi_0)");
  app.add_option("--threads", threads, "number of threads of the eigensolver (default: the hardware's; the result does not depend on it)")
    ->check(CLI::Range(1u, std::numeric_limits<unsigned>::max()));
  bool triangulate = false;
  add_triangulate_flag(app, triangulate);
  app.add_flag("--json", as_json, "print one JSON object");
  return guarded(app, argc, argv, [&]() {
    typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
    typedef CGAL::Surface_mesh<K::Point_3> Mesh;
    typedef CGAL::Reeb_graph_segmentation<Mesh> Segmentation;
    std::vector<std::string> inputs = frames;
    inputs.push_back(mesh);
    // the outputs are checked before the work; both are text, so "-" may be a terminal
    if(is_standard_stream(ply) && is_standard_stream(labels))
      throw Usage_error("only one output can be standard output (-)");
    if(!ply.empty() && !is_standard_stream(ply)) check_not_an_input(ply, inputs, {labels});
    if(!labels.empty() && !is_standard_stream(labels)) check_not_an_input(labels, inputs, {ply});
    std::ostream& summary = summary_stream(is_standard_stream(ply) || is_standard_stream(labels));
    Mesh tm;
    MSC::IO::read_reference_mesh(mesh, tm, MSC::parameters::triangulate_faces(triangulate));
    MSC::Mesh_sequence seq;
    const bool with_frames = !frames.empty();
    if(with_frames) {
      seq = load_sequence(mesh, frames, nullptr, triangulate);
      if(seq.number_of_vertices() != num_vertices(tm))
        throw MSC::Invalid_input_error(frames.front() + ": " + std::to_string(seq.number_of_vertices())
                                       + " vertices, the mesh has " + std::to_string(num_vertices(tm)));
    } else {
      seq = MSC::Mesh_sequence(tm);
    }
    const Stopwatch clock;
    Progress_line progress("segment", quiet);
    const auto np = MSC::parameters::number_of_clusters(clusters)
                      .number_of_eigenpairs(eigenpairs)
                      .refine_boundaries(!no_refine)
                      .number_of_threads(threads)
                      .progress_callback(progress.callback());
    const Segmentation seg = with_frames ? Segmentation(tm, np.animation_frames(std::cref(seq)))
                                         : Segmentation(tm, np);
    const double seconds = clock.seconds();
    progress.clear();
    const Segmentation::Statistics& s = seg.statistics();
    const std::vector<std::size_t>& cluster = seg.cluster_of_vertex();
    if(!ply.empty()) {
      MSC::Mesh_sequence reference(tm);
      write_segmentation_PLY(ply, reference, cluster);
    }
    if(!labels.empty()) {
      std::ostringstream os;
      for(std::size_t c : cluster) os << c << "\n";
      const std::string text = os.str();
      if(is_standard_stream(labels)) std::cout.flush();
      MSC::internal::write_file_atomically(is_standard_stream(labels) ? std::string("/dev/stdout") : labels,
                                           [&](std::ostream& out) { out << text; });
    }
    json out;
    out["clusters"] = seg.number_of_clusters();
    json fp = json::array();
    for(std::size_t i : seg.feature_point_indices()) fp.push_back(i);
    out["feature_points"] = fp;
    out["seconds"] = seconds;
    out["vertices"] = s.vertices;
    out["components"] = s.components;
    out["eigenpairs"] = s.eigenpairs;
    out["reeb_nodes"] = s.reeb_nodes;
    out["reeb_edges"] = s.reeb_edges;
    out["reeb_arcs"] = s.reeb_arcs;
    out["thin_arcs_merged"] = s.thin_arcs_merged;
    out["boundaries"] = s.boundaries;
    out["boundaries_moved"] = s.boundaries_moved;
    out["boundary_iterations"] = s.boundary_iterations;
    if(with_frames) {
      out["E_reeb_graph"] = s.error_reeb_graph;
      out["E_unrefined"] = s.error_unrefined;
      if(!no_refine) out["E_concavity_refined"] = s.error_concavity_refined;
      out["E_refined"] = s.error_refined;
      out["iterations"] = s.motion_iterations;
    }
    out["timings"] = {{"eigenpairs", s.seconds_eigenpairs},
                      {"scalar_function", s.seconds_scalar_function},
                      {"reeb_graph", s.seconds_reeb_graph},
                      {"curvature", s.seconds_curvature},
                      {"boundary_refinement", s.seconds_boundary_refinement},
                      {"cluster_count", s.seconds_cluster_count},
                      {"motion_refinement", s.seconds_motion_refinement},
                      {"errors", s.seconds_errors}};
    if(as_json) {
      summary << out.dump() << std::endl;
    } else if(!quiet) {
      summary << "clusters: " << seg.number_of_clusters() << " (components: " << s.components << ")\n"
                << "feature points: " << fp.size() << "\n"
                << "Reeb graph: " << s.reeb_nodes << " nodes, " << s.reeb_edges << " edges, " << s.reeb_arcs
                << " arcs (" << s.thin_arcs_merged << " thin ones merged); concavity: " << s.boundaries_moved << " of "
                << s.boundaries << " boundaries moved (" << s.boundary_iterations << " levels tried)\n";
      if(with_frames)
        summary << "E(Reeb nodes) = " << s.error_reeb_graph << "\n"
                  << "E(Pi0) = " << s.error_unrefined << " (unrefined)\n"
                  << "E(concavity refinement alone) = " << s.error_concavity_refined << "\n"
                  << "E(Pi)  = " << s.error_refined << " (refined, " << s.motion_iterations << " iterations)\n";
      summary << "seconds: " << seconds << " (eigenpairs " << s.seconds_eigenpairs << ")\n";
    }
    return 0;
  });
}

} // namespace mesh_sequence_codec

#endif // MESH_SEQUENCE_CODEC_SEGMENT_H
