// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// mesh_sequence_codec compare --mesh REF --frames A.pc2 [...] --against B.pc2 [...] [--triangulate] [--json]
// Errors of sequence B against sequence A (the original): KG, RMSE, max error and STED
// (Váša & Skala 2011, with the defaults of the authors' tool; see Sted_evaluator).

#ifndef MESH_SEQUENCE_CODEC_COMPARE_H
#define MESH_SEQUENCE_CODEC_COMPARE_H

#include "common.h"

#include <CGAL/Mesh_sequence_compression/metrics.h>

namespace mesh_sequence_codec {

inline int run_compare(int argc, char** argv)
{
  CLI::App app("Errors of a decoded sequence against the original: KG error (%), RMSE, max vertex error, and "
               "STED (Vasa & Skala 2011; dimensionless, with its spatial and temporal parts)",
               "mesh_sequence_codec compare");
  describe(app, "mesh_sequence_codec compare --mesh horse.obj --frames horse.pc2 --against decoded.pc2");
  std::string mesh;
  std::vector<std::string> frames, against;
  bool as_json = false;
  app.add_option("--mesh", mesh, "reference mesh (OBJ/OFF/PLY)")->required();
  app.add_option("--frames", frames, "the original frames: PC2 or MDD caches, - (one cache on standard input) or mesh files")->required();
  app.add_option("--against", against, "the frames to measure: PC2 or MDD caches, - (one cache on standard input) or mesh files")->required();
  bool triangulate = false;
  add_triangulate_flag(app, triangulate);
  app.add_flag("--json", as_json, "print one JSON object");
  return guarded(app, argc, argv, [&]() {
    if(std::find(frames.begin(), frames.end(), "-") != frames.end()
       && std::find(against.begin(), against.end(), "-") != against.end())
      throw Usage_error("--frames - and --against -: standard input can be read only once");
    const MSC::Mesh_sequence a = load_sequence(mesh, frames, nullptr, triangulate);
    const MSC::Mesh_sequence b = load_sequence(mesh, against, nullptr, triangulate);
    const double diagonal = MSC::bounding_box_diagonal(a, 0);
    const double rmse = MSC::rmse(a, b);
    json out;
    out["kg"] = MSC::kg_error(a, b);
    out["rmse"] = rmse;
    out["rmse_relative"] = rmse / diagonal;
    out["max_error"] = MSC::max_vertex_error(a, b);
    const MSC::Sted_value sted = MSC::Sted_evaluator(a)(b);
    out["sted"] = sted.combined;
    out["sted_spatial"] = sted.spatial;
    out["sted_temporal"] = sted.temporal;
    out["vertices"] = a.number_of_vertices();
    out["frames"] = a.number_of_frames();
    out["rmse_per_frame"] = MSC::rmse_per_frame(a, b);
    if(as_json) {
      std::cout << out.dump() << std::endl;
    } else {
      std::cout << "KG error:            " << out["kg"].get<double>() << " %\n"
                << "RMSE:                " << rmse << "\n"
                << "RMSE / bbox diagonal: " << out["rmse_relative"].get<double>() << "\n"
                << "max vertex error:    " << out["max_error"].get<double>() << "\n"
                << "STED:                " << sted.combined << " (spatial " << sted.spatial << ", temporal "
                << sted.temporal << ")\n"
                << "vertices:            " << a.number_of_vertices() << "\n"
                << "frames:              " << a.number_of_frames() << std::endl;
    }
    return 0;
  });
}

} // namespace mesh_sequence_codec

#endif // MESH_SEQUENCE_CODEC_COMPARE_H
