// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The paper's Table 1 on the shared sequences, K = 30, stage by stage, each step labelled as
// the paper's or this package's: E of the pure Reeb-graph partition (its nodes as clusters,
// paper), after the adjustment to K (package: Reeb arcs, thin arcs merged, K clusters by
// area; this is Pi_0), after the concavity refinement alone (paper, eq. 2), and after the
// motion-aware refinement (package; E(Pi)); the paper's own E(Pi_0) and E(Pi) beside them
// (its normalisation is not stated, so only the relative drops compare), and the time of
// each stage.
//
//   benchmark_segmentation [--data DIR] [--clusters K] [--ply-dir DIR] [sequence ...]
//
// DIR defaults to $MESH_SEQUENCE_DATA_DIR, then to the compiled MSC_DATA_DIR. With
// --ply-dir, writes DIR/<sequence>_segmentation.ply (one colour per cluster) for
// doc/Mesh_sequence_compression/render_segmentation.py. Targets checked and printed: E(Pi)
// below E(Pi_0) on every sequence; Dance's frames 0 and 120, segmented alone, agree on 90 % of
// the vertices; the geometric segmentation of Dance, eigenpairs included, under 5 s.

#include <CGAL/Reeb_graph_segmentation.h>
#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include "mesh_sequence_codec/segment.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Reeb_graph_segmentation<Mesh> Segmentation;
namespace MSC = CGAL::Mesh_sequence_compression;
namespace fs = std::filesystem;

struct Sequence { std::string name, obj; std::vector<std::string> pc2; };

// Table 1 of Hachani et al.: E(Pi_0) and E(Pi) (NaN: not in the paper)
struct Paper_row { double unrefined, refined; };
Paper_row paper_table_1(const std::string& name)
{
  if(name == "dance") return {0.0023, 0.0012};
  if(name == "cow") return {0.0028, 0.0016};
  return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
}

std::vector<Sequence> sequences()
{
  return {{"cow", "cow/cow_frame0000.obj", {"cow/cow.pc2"}},
          {"dance", "dance/dance_frame0000.obj", {"dance/dance_part1.pc2", "dance/dance_part2.pc2"}},
          {"chicken_crossing", "chicken_crossing/chicken_crossing_frame0000.obj", {"chicken_crossing/chicken_crossing.pc2"}},
          {"horse_gallop", "horse_gallop/horse_gallop_frame0000.obj", {"horse_gallop/horse_gallop.pc2"}},
          {"samba", "samba/samba_frame0000.obj", {"samba/samba.pc2"}}};
}


} // namespace

int main(int argc, char** argv)
{
  const char* env = std::getenv("MESH_SEQUENCE_DATA_DIR");
  fs::path data = env ? env : MSC_DATA_DIR;
  unsigned clusters = 30;
  std::string ply_dir;
  std::vector<std::string> only;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--data" && i + 1 < argc) data = argv[++i];
    else if(a == "--clusters" && i + 1 < argc) clusters = unsigned(std::atoi(argv[++i]));
    else if(a == "--ply-dir" && i + 1 < argc) ply_dir = argv[++i];
    else only.push_back(a);
  }
  if(!fs::is_directory(data)) {
    std::cout << "shared data folder not found (" << data << "); set MESH_SEQUENCE_DATA_DIR" << std::endl;
    return 77;
  }

  std::printf("Reeb-graph segmentation, K = %u: Table 1 of Hachani et al., stage by stage\n", clusters);
  std::printf("  E(Reeb)  the Reeb graph's nodes as clusters, before any adjustment to K    [paper's step]\n"
              "  E(Pi_0)  after the adjustment to K: Reeb arcs, thin arcs merged, K by area [this package's step]\n"
              "  E(conc.) after the concavity refinement alone (eq. 2)                     [paper's step]\n"
              "  E(Pi)    after the motion-aware refinement                                [this package's step]\n"
              "  paper    the paper's E(Pi_0) -> E(Pi) (normalisation not stated: compare the relative drops)\n");
  std::printf("%-17s %6s %5s %4s %4s | %10s %10s %10s %10s | %8s %8s | %15s %7s | %5s %5s | %7s %7s %7s %7s\n", "sequence", "V",
              "F", "C", "K", "E(Reeb)", "E(Pi_0)", "E(conc.)", "E(Pi)", "conc.", "Pi/Pi_0", "paper", "drop", "moved",
              "m.it", "eigen", "geom", "motion", "geo-only");
  bool all_lower = true;
  double dance_geometric = -1, dance_agreement = -1, dance_agreement_unrefined = -1;
  for(const Sequence& s : sequences()) {
    if(!only.empty() && std::find(only.begin(), only.end(), s.name) == only.end()) continue;
    if(!fs::exists(data / s.obj)) { std::printf("%-17s skipped (not in %s)\n", s.name.c_str(), data.c_str()); continue; }
    std::vector<std::string> pc2;
    for(const std::string& p : s.pc2) pc2.push_back((data / p).string());
    const MSC::Mesh_sequence seq = MSC::IO::read_mesh_sequence((data / s.obj).string(), pc2);
    Mesh tm;
    MSC::IO::read_reference_mesh((data / s.obj).string(), tm);

    // the geometric segmentation alone (what the codec runs without frames)
    const Segmentation geo(tm, MSC::parameters::number_of_clusters(clusters));
    const double geo_seconds = geo.statistics().seconds_total;
    if(s.name == "dance") {
      dance_geometric = geo_seconds;
      // pose stability: frame 120 as a mesh of the same connectivity, segmented alone
      if(seq.number_of_frames() > 120) {
        Mesh posed = tm;
        std::size_t i = 0;
        for(auto v : vertices(posed)) {
          const auto& p = seq.position(120, i++);
          posed.point(v) = K::Point_3(p[0], p[1], p[2]);
        }
        const Segmentation other(posed, MSC::parameters::number_of_clusters(clusters));
        const Segmentation other_unrefined(posed, MSC::parameters::number_of_clusters(clusters).refine_boundaries(false));
        const Segmentation geo_unrefined(tm, MSC::parameters::number_of_clusters(clusters).refine_boundaries(false));
        dance_agreement = MSC::partition_agreement(geo.cluster_of_vertex(), other.cluster_of_vertex());
        dance_agreement_unrefined = MSC::partition_agreement(geo_unrefined.cluster_of_vertex(), other_unrefined.cluster_of_vertex());
      }
    }

    const Segmentation seg(tm, MSC::parameters::number_of_clusters(clusters).animation_frames(std::cref(seq)));
    const Segmentation::Statistics& st = seg.statistics();
    const double geometric = st.seconds_total - st.seconds_motion_refinement;
    const Paper_row paper = paper_table_1(s.name);
    char paper_text[64] = "-", drop_text[16] = "-";
    if(paper.unrefined == paper.unrefined) {
      std::snprintf(paper_text, sizeof paper_text, "%.4f->%.4f", paper.unrefined, paper.refined);
      std::snprintf(drop_text, sizeof drop_text, "%+.0f%%", 100 * (paper.refined / paper.unrefined - 1));
    }
    char moved[32];
    std::snprintf(moved, sizeof moved, "%zu/%zu", st.boundaries_moved, st.boundaries);
    std::printf("%-17s %6zu %5zu %4zu %4zu | %10.3e %10.3e %10.3e %10.3e | %+7.1f%% %+7.1f%% | %15s %7s | %5s %5zu | "
                "%7.3f %7.3f %7.3f %7.3f\n",
                s.name.c_str(), st.vertices, seq.number_of_frames(), st.components, seg.number_of_clusters(),
                st.error_reeb_graph, st.error_unrefined, st.error_concavity_refined, st.error_refined,
                100 * (st.error_concavity_refined / st.error_unrefined - 1), 100 * (st.error_refined / st.error_unrefined - 1),
                paper_text, drop_text, moved, st.motion_iterations, st.seconds_eigenpairs, geometric,
                st.seconds_motion_refinement, geo_seconds);
    std::printf("%-17s   stages (s): eigenpairs %.3f, features+mu %.3f, Reeb graph %.3f, curvature %.3f, "
                "concavity %.3f, K adjustment %.3f, motion %.3f; %zu eigenpairs, %zu feature points, %zu Reeb nodes, "
                "%zu arcs (%zu thin merged), %zu concavity levels tried, %zu vertex moves\n",
                "", st.seconds_eigenpairs, st.seconds_scalar_function, st.seconds_reeb_graph, st.seconds_curvature,
                st.seconds_boundary_refinement, st.seconds_cluster_count, st.seconds_motion_refinement, st.eigenpairs,
                seg.feature_points().size(), st.reeb_nodes, st.reeb_arcs, st.thin_arcs_merged, st.boundary_iterations, st.motion_moves);
    all_lower = all_lower && st.error_refined < st.error_unrefined;
    if(!ply_dir.empty()) {
      fs::create_directories(ply_dir);
      const std::string file = (fs::path(ply_dir) / (s.name + "_segmentation.ply")).string();
      mesh_sequence_codec::write_segmentation_PLY(file, MSC::Mesh_sequence(tm), seg.cluster_of_vertex());
      const std::string unrefined = (fs::path(ply_dir) / (s.name + "_segmentation_unrefined.ply")).string();
      mesh_sequence_codec::write_segmentation_PLY(unrefined, MSC::Mesh_sequence(tm), seg.unrefined_cluster_of_vertex());
    }
  }
  std::printf("columns: conc. and Pi/Pi_0 = change of E from Pi_0 by the concavity step alone and by both refinements; "
              "moved = boundaries moved by the concavity step / boundaries that are level sets of mu; m.it = motion-aware "
              "sweeps; geom = all but the motion refinement; geo-only = the segmentation without frames (seconds)\n");
  std::printf("target E(Pi) < E(Pi_0) on every sequence: %s\n", all_lower ? "met" : "NOT met");
  if(dance_agreement >= 0)
    std::printf("target Dance frames 0 and 120 segmented alone (geometry only, clusters matched one to one by overlap) "
                "agree on >= 90%% of the vertices: %.1f%% (%.1f%% without refinement), %s\n", 100 * dance_agreement,
                100 * dance_agreement_unrefined, dance_agreement >= 0.9 ? "met" : "NOT met");
  if(dance_geometric >= 0)
    std::printf("target Dance geometric segmentation (eigenpairs included) < 5 s: %.3f s, %s\n", dance_geometric,
                dance_geometric < 5 ? "met" : "NOT met");
  return 0;
}
