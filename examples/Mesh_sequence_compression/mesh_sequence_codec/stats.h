// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// mesh_sequence_codec stats --mesh REF --frames F.pc2 [F2.pc2 ...] [--triangulate] [--json]
// Loads a sequence and prints its statistics.

#ifndef MESH_SEQUENCE_CODEC_STATS_H
#define MESH_SEQUENCE_CODEC_STATS_H

#include "common.h"

#include <CGAL/Mesh_sequence_compression/metrics.h>

#include <cmath>
#include <map>
#include <numeric>

namespace mesh_sequence_codec {

/// Number of face-connected vertex sets (isolated vertices count as one each).
inline std::size_t count_components(const MSC::Mesh_sequence& seq)
{
  std::vector<std::size_t> parent(seq.number_of_vertices());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t x) {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for(const auto& t : seq.triangles()) {
    parent[find(t[1])] = find(t[0]);
    parent[find(t[2])] = find(t[0]);
  }
  std::size_t n = 0;
  for(std::size_t v = 0; v < parent.size(); ++v) n += find(v) == v;
  return n;
}

inline int run_stats(int argc, char** argv)
{
  CLI::App app("Prints the statistics of an animated mesh", "mesh_sequence_codec stats");
  describe(app, "mesh_sequence_codec stats --mesh horse.obj --frames horse.pc2 --json");
  std::string mesh;
  std::vector<std::string> frames;
  bool as_json = false;
  app.add_option("--mesh", mesh, "reference mesh (OBJ/OFF/PLY): connectivity and vertex order")->required();
  app.add_option("--frames", frames, "PC2 or MDD caches in frame order, - (one cache on standard input), or one mesh file per frame")->required();
  bool triangulate = false;
  add_triangulate_flag(app, triangulate);
  app.add_flag("--json", as_json, "print one JSON object");
  return guarded(app, argc, argv, [&]() {
    const Stopwatch clock;
    const MSC::Mesh_sequence seq = load_sequence(mesh, frames, nullptr, triangulate);
    const double load_seconds = clock.seconds();
    const std::size_t V = seq.number_of_vertices(), F = seq.number_of_frames();
    std::map<std::pair<std::size_t, std::size_t>, int> edge_use;
    for(const auto& t : seq.triangles())
      for(int i = 0; i < 3; ++i) ++edge_use[std::minmax(t[i], t[(i + 1) % 3])];
    std::size_t boundary = 0;
    for(const auto& e : edge_use) boundary += e.second == 1;
    double max_disp = 0, path = 0;
    for(std::size_t f = 1; f < F; ++f)
      for(std::size_t v = 0; v < V; ++v) {
        const auto p = seq.position(f, v), q = seq.position(0, v), r = seq.position(f - 1, v);
        max_disp = (std::max)(max_disp, std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
        path += std::hypot(p[0] - r[0], p[1] - r[1], p[2] - r[2]);
      }
    json out;
    out["vertices"] = V;
    out["frames"] = F;
    out["triangles"] = seq.number_of_triangles();
    out["edges"] = edge_use.size();
    out["boundary_edges"] = boundary;
    out["connected_components"] = count_components(seq);
    out["bounding_box_diagonal"] = MSC::bounding_box_diagonal(seq, 0);
    out["max_displacement_from_frame0"] = max_disp;
    out["mean_vertex_speed_per_frame"] = F > 1 ? path / double(V * (F - 1)) : 0.0;
    out["raw_float32_bytes"] = 12 * V * F;
    out["seconds"] = load_seconds;
    if(as_json)
      std::cout << out.dump() << std::endl;
    else
      for(const auto& [key, value] : out.items()) std::cout << key << ": " << value << "\n";
    return 0;
  });
}

} // namespace mesh_sequence_codec

#endif // MESH_SEQUENCE_CODEC_STATS_H
