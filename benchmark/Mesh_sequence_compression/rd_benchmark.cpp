// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Rate-distortion benchmark of the package's codec against baseline codecs.
//
//   rd_benchmark --data DIR [--sequence NAME ...] [--method NAME ...] --csv OUT.csv [--all-points]
//
// Writes OUT.csv (one row per coded point), OUT.bd.csv (BD-rates, shared KG ranges and curve
// crossings) and OUT.summary.csv (per method: the rate at KG 0.5 % and 0.2 %, the lowest rate
// and lowest KG reached).
//
// DIR holds a folder per sequence with an OBJ (frame 0, connectivity) and PC2 parts (every
// frame; several parts are concatenated in sorted name order); default $MESH_SEQUENCE_DATA_DIR
// or the compiled MSC_DATA_DIR. For each sequence and method the rate is swept and one CSV row
// per point is written:
//   sequence,method,target_bpvf,bpvf,bpvf_without_frame0,kg,sted,sted_spatial,sted_temporal,
//   rmse_relative,max_error,max_error_relative,encode_seconds,decode_seconds,parameters,notes
// Every rate is the real size of what the method wrote, every error is computed here on the
// positions its decoder returned (relative errors: divided by the bounding-box diagonal of
// frame 0; STED with the default parameters of MSC::Sted_evaluator, computed for the points
// written only). bpvf counts every bit over V F; bpvf_without_frame0 has one meaning for every
// method, the rate for a receiver that already holds the connectivity, the vertex order and
// frame 0: it leaves out the connectivity and the method's own coding of frame 0 (only the
// connectivity for the PCA coders, which code all frames jointly, mean included) and divides
// by V (F - 1). What each rate includes (all include
// the connectivity and the vertex order; none keeps the triangle order unless said):
//   ours               the whole stream; frame 0 = header + reference_mesh section
//   ours_paper         the paper's scheme (trajectory_basis(false), K = 30): the whole stream
//   ours_basis_k30     the trajectory basis with K = 30, no one-cluster trial (ablation): the whole stream
//   ours_no_connectivity  the same codec with omit_connectivity: no connectivity, no vertex order
//                      (for a receiver that has the mesh; the one method that does not pay them);
//                      frame 0 = header + reference_mesh section (frame 0 and a connectivity hash)
//   grid_temporal      its stream + the static mesh coder's connectivity bytes (the floor:
//                      temporal prediction only)
//   dynapack_elp       its stream (Dynapack, ELP predictor) + the static mesh coder's connectivity bytes
//   dynapack_replica   its stream (Dynapack, Replica predictor) + the static mesh coder's connectivity bytes
//   dynapack_adaptive  its stream (Dynapack, ELP or Replica per frame, one coded bit per frame) +
//                      the static mesh coder's connectivity bytes
//   coddyac            its stream (header, mean trajectory, quantized 3F x k eigen-trajectory
//                      basis, parallelogram-predicted per-vertex coefficients) + the static
//                      mesh coder's connectivity bytes
//   pca_alexa_mueller  its stream (header, the per-frame affine maps removed before the PCA,
//                      mean shape, quantized F x k basis, coefficients) + the connectivity bytes
//   pca_coddyac        its stream (header, mean shape, F x k basis, per-coordinate coefficients
//                      predicted over the mesh; no affine maps) + the connectivity bytes
//   draco_per_frame    the sum of the per-frame Draco mesh streams (connectivity every frame)
//                      + the coded map from the user's vertices to Draco's points
//   meshopt_delta      meshopt index buffer (keeps the triangle order) + one meshopt vertex
//                      buffer per frame
//   meshopt_zstd       zstd -19 over: meshopt index buffer (cache/fetch-optimized order) + the
//                      vertex permutation back to the input order + one vertex buffer per frame
// For the PCA methods (sweeps over several parameters) only the lower convex hull of the
// (bpvf, KG) points is written, unless --all-points. Then, per sequence, the BD-rate (PCHIP of
// log-rate against -20 log10 KG, over the shared KG range) of every method against ours and
// against grid_temporal.

#include "baselines/bd_rate.h"
#include "baselines/coddyac_codec.h"
#include "baselines/draco_codec.h"
#include "baselines/dynapack_codec.h"
#include "baselines/grid_temporal_codec.h"
#include "baselines/meshopt_codec.h"
#include "baselines/method.h"
#include "baselines/ours_codec.h"
#include "baselines/pca_codec.h"
#include "benchmark_io.h"

#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace MSC = CGAL::Mesh_sequence_compression;
namespace fs = std::filesystem;
using namespace msc_baselines;
using msc_benchmark::Sequence_files;
using msc_benchmark::csv_number;

namespace {

struct Row
{
  std::string sequence, method, parameters;
  double target_bpvf, bpvf, bpvf_without_frame0, kg, sted = 0, sted_spatial = 0, sted_temporal = 0, rmse_relative,
    max_error, max_error_relative, encode_seconds, decode_seconds;
  std::string notes;
};

void write_csv(const std::string& path, const std::vector<Row>& rows)
{
  msc_benchmark::write_csv_file(
    "rd_benchmark", path,
    "sequence,method,target_bpvf,bpvf,bpvf_without_frame0,kg,sted,sted_spatial,sted_temporal,rmse_relative,"
    "max_error,max_error_relative,encode_seconds,decode_seconds,parameters,notes",
    rows, [](std::ostream& os, const Row& r) {
      os << r.sequence << ',' << r.method << ',' << csv_number(r.target_bpvf) << ',' << csv_number(r.bpvf) << ','
         << csv_number(r.bpvf_without_frame0) << ',' << csv_number(r.kg) << ',' << csv_number(r.sted) << ','
         << csv_number(r.sted_spatial) << ',' << csv_number(r.sted_temporal) << ',' << csv_number(r.rmse_relative) << ','
         << csv_number(r.max_error) << ',' << csv_number(r.max_error_relative) << ',' << csv_number(r.encode_seconds) << ','
         << csv_number(r.decode_seconds) << ',' << r.parameters << ',' << r.notes << '\n';
    });
}

// OUT.csv -> OUT.bd.csv, OUT.summary.csv
std::string sibling(const std::string& csv, const std::string& suffix)
{
  const std::string base = csv.size() > 4 && csv.compare(csv.size() - 4, 4, ".csv") == 0 ? csv.substr(0, csv.size() - 4) : csv;
  return base + suffix;
}

// true if `r` lies on the lower convex hull of `points` and `r` (a point off the hull of some
// points stays off it when more points come)
bool might_be_on_hull(const std::vector<Row>& points, const Row& r)
{
  std::vector<Rd_sample> s;
  for(const Row& p : points) s.push_back({p.bpvf, p.kg});
  s.push_back({r.bpvf, r.kg});
  const std::vector<std::size_t> hull = lower_convex_hull(s);
  return std::find(hull.begin(), hull.end(), s.size() - 1) != hull.end();
}

std::vector<Rd_sample> samples(const std::vector<Row>& rows, const std::string& seq, const std::string& method)
{
  std::vector<Rd_sample> out;
  for(const Row& r : rows) if(r.sequence == seq && r.method == method) out.push_back({r.bpvf, r.kg});
  return out;
}

void usage()
{
  std::cerr << "usage: rd_benchmark --data DIR [--sequence NAME ...] [--method NAME ...] --csv OUT.csv [--all-points]\n"
               "methods: ours ours_no_connectivity ours_paper ours_basis_k30 grid_temporal dynapack_elp dynapack_replica dynapack_adaptive coddyac\n"
               "         pca_alexa_mueller pca_coddyac draco_per_frame meshopt_delta meshopt_zstd\n";
}

} // namespace

int main(int argc, char** argv)
{
  const char* env = std::getenv("MESH_SEQUENCE_DATA_DIR");
  std::string data = env ? env : MSC_DATA_DIR, csv;
  std::vector<std::string> wanted_sequences, wanted_methods;
  bool all_points = false;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) { usage(); std::exit(2); }
      return argv[++i];
    };
    if(a == "--data") data = value();
    else if(a == "--sequence") wanted_sequences.push_back(value());
    else if(a == "--method") wanted_methods.push_back(value());
    else if(a == "--csv") csv = value();
    else if(a == "--all-points") all_points = true;
    else if(a == "--help" || a == "-h") { usage(); return 0; }
    else { std::cerr << "rd_benchmark: unknown argument " << a << "\n"; usage(); return 2; }
  }
  if(csv.empty()) { std::cerr << "rd_benchmark: --csv OUT.csv is required\n"; usage(); return 2; }

  auto pca_cache = std::make_shared<Pca_decomposition_cache>();
  std::vector<std::unique_ptr<Rd_method> > methods;
  methods.emplace_back(new Ours_method(Ours_method::default_codec));
  methods.emplace_back(new Ours_method(Ours_method::no_connectivity));
  methods.emplace_back(new Ours_method(Ours_method::paper_scheme));
  methods.emplace_back(new Ours_method(Ours_method::basis_k30));
  methods.emplace_back(new Grid_temporal_method());
  methods.emplace_back(new Dynapack_method(Dynapack_predictor::elp));
  methods.emplace_back(new Dynapack_method(Dynapack_predictor::replica));
  methods.emplace_back(new Dynapack_method(Dynapack_predictor::adaptive));
  methods.emplace_back(new Coddyac_method());
  methods.emplace_back(new Pca_method(Pca_variant::alexa_mueller, true, pca_cache));
  methods.emplace_back(new Pca_method(Pca_variant::coddyac, false, pca_cache));
  methods.emplace_back(new Draco_method());
  methods.emplace_back(new Meshopt_method());
  methods.emplace_back(new Meshopt_zstd_method());
  for(const std::string& m : wanted_methods)
    if(std::none_of(methods.begin(), methods.end(), [&](const auto& x) { return x->name() == m; })) {
      std::cerr << "rd_benchmark: unknown method " << m << "\n"; usage(); return 2;
    }
  std::vector<Rd_method*> selected;
  for(const auto& m : methods) {
    if(!wanted_methods.empty() && std::find(wanted_methods.begin(), wanted_methods.end(), m->name()) == wanted_methods.end())
      continue;
    std::string why;
    if(!m->available(why)) { std::cout << "method " << m->name() << " skipped: " << why << std::endl; continue; }
    std::cout << "method " << m->name() << ": rate = " << m->rate_note() << std::endl;
    selected.push_back(m.get());
  }

  try {
    if(!fs::is_directory(data)) {
      std::cerr << "rd_benchmark: data folder " << data << " not found (--data DIR or MESH_SEQUENCE_DATA_DIR)\n";
      return 1;
    }
    std::vector<Sequence_files> sequences = msc_benchmark::discover_sequences(data);
    for(const std::string& s : wanted_sequences)
      if(std::none_of(sequences.begin(), sequences.end(), [&](const Sequence_files& f) { return f.name == s; })) {
        std::cerr << "rd_benchmark: no sequence " << s << " (an OBJ and PC2 files) in " << data << "\n";
        return 1;
      }
    std::vector<Row> rows;
    std::vector<std::string> done;
    for(const Sequence_files& files : sequences) {
      if(!wanted_sequences.empty() && std::find(wanted_sequences.begin(), wanted_sequences.end(), files.name) == wanted_sequences.end())
        continue;
      const MSC::Mesh_sequence seq = MSC::IO::read_mesh_sequence(files.obj, files.pc2);
      const std::size_t V = seq.number_of_vertices(), F = seq.number_of_frames();
      const double diag = MSC::bounding_box_diagonal(seq, 0);
      const MSC::Sted_evaluator sted(seq);
      std::cout << "== " << files.name << ": " << V << " vertices, " << F << " frames" << std::endl;
      for(Rd_method* m : selected) {
        std::vector<Row> points;
        std::vector<MSC::Sted_value> point_sted;
        const bool hull_only = m->sweep_is_multidimensional() && !all_points;
        Stopwatch sw;
        m->sweep(seq, [&](Coded_point& p) {
          Row r;
          r.sequence = files.name; r.method = m->name(); r.parameters = p.parameters;
          r.target_bpvf = p.target_bpvf;
          r.bpvf = MSC::bpvf(8 * p.bytes, V, F);
          r.bpvf_without_frame0 = F > 1 && p.frame0_bytes > 0 && p.frame0_bytes <= p.bytes
                                    ? MSC::bpvf_without_frame0(8 * p.bytes, 8 * p.frame0_bytes, V, F)
                                        : std::numeric_limits<double>::quiet_NaN();
          r.kg = MSC::kg_error(seq, p.decoded);
          r.rmse_relative = MSC::rmse(seq, p.decoded) / diag;
          r.max_error = MSC::max_vertex_error(seq, p.decoded);
          r.max_error_relative = r.max_error / diag;
          r.notes = p.notes;
          // STED costs a few tenths of a second per point: for the hull's points only, found
          // when the sweep is over; here only while a point can still be on it
          MSC::Sted_value st;
          st.combined = std::numeric_limits<double>::quiet_NaN();
          if(!hull_only || might_be_on_hull(points, r)) st = sted(p.decoded);
          point_sted.push_back(st);
          r.encode_seconds = p.encode_seconds; r.decode_seconds = p.decode_seconds;
          points.push_back(r);
        });
        for(std::size_t i = 0; i < points.size(); ++i) {
          points[i].sted = point_sted[i].combined;
          points[i].sted_spatial = point_sted[i].spatial;
          points[i].sted_temporal = point_sted[i].temporal;
        }
        std::size_t kept = points.size();
        if(hull_only) {
          std::vector<Rd_sample> s;
          for(const Row& r : points) s.push_back({r.bpvf, r.kg});
          const std::vector<std::size_t> hull = lower_convex_hull(s);
          std::vector<Row> h;
          for(std::size_t i : hull) h.push_back(points[i]);
          points.swap(h);
          kept = points.size();
        }
        std::cout << "  " << std::left << std::setw(18) << m->name() << std::right << kept << " points in "
                  << std::fixed << std::setprecision(1) << sw.seconds() << " s" << std::defaultfloat << std::endl;
        for(const Row& r : points)
          std::cout << "    " << std::left << std::setw(44) << r.parameters << std::right << std::setprecision(4)
                    << " bpvf " << std::setw(8) << r.bpvf << "  w/o f0 " << std::setw(8) << r.bpvf_without_frame0
                    << "  KG " << std::setw(9) << r.kg << "  STED " << std::setw(9) << r.sted
                    << "  rel.max " << std::setw(10) << r.max_error_relative
                    << "  dec " << std::setw(8) << r.decode_seconds << " s" << std::endl;
        rows.insert(rows.end(), points.begin(), points.end());
        write_csv(csv, rows); // after every method, so partial runs leave their results
      }
      done.push_back(files.name);
    }
    // BD-rates against every method (all pairs: the page picks the strongest peer), with the
    // shared KG range and the KG values where the two curves cross
    const std::string bd_path = sibling(csv, ".bd.csv"), summary_path = sibling(csv, ".summary.csv");
    std::ofstream bd(bd_path), summary(summary_path);
    if(!bd || !summary) throw MSC::IO_error("rd_benchmark: cannot write " + bd_path + " or " + summary_path);
    bd << "sequence,reference,method,bd_rate_percent,kg_low,kg_high,crossings_kg\n";
    summary << "sequence,method,points,rate_at_kg_0.5,rate_at_kg_0.2,lowest_bpvf,kg_at_lowest_bpvf,lowest_kg\n";
    for(const std::string& s : done) {
      for(Rd_method* m : selected) {
        const std::vector<Rd_sample> c = samples(rows, s, m->name());
        if(c.empty()) continue;
        const auto lowest = std::min_element(c.begin(), c.end(), [](const Rd_sample& a, const Rd_sample& b) { return a.rate < b.rate; });
        const auto best = std::min_element(c.begin(), c.end(), [](const Rd_sample& a, const Rd_sample& b) { return a.kg < b.kg; });
        summary << s << ',' << m->name() << ',' << c.size() << ',' << csv_number(rate_at_kg(c, 0.5)) << ','
                << csv_number(rate_at_kg(c, 0.2)) << ',' << csv_number(lowest->rate) << ',' << csv_number(lowest->kg) << ','
                << csv_number(best->kg) << '\n';
      }
      for(Rd_method* ref : selected)
        for(Rd_method* m : selected) {
          if(m == ref) continue;
          const std::vector<Rd_sample> r = samples(rows, s, ref->name()), t = samples(rows, s, m->name());
          const Bd_rate_result b = bd_rate(r, t);
          std::string cross;
          for(double kg : crossings(r, t)) cross += (cross.empty() ? "" : ";") + csv_number(kg);
          bd << s << ',' << ref->name() << ',' << m->name() << ',' << csv_number(b.percent) << ',' << csv_number(b.kg_low)
             << ',' << csv_number(b.kg_high) << ',' << cross << '\n';
        }
    }
    if(!bd || !summary) throw MSC::IO_error("rd_benchmark: writing " + bd_path + " or " + summary_path + " failed");
    for(const std::string& ref : {std::string("ours"), std::string("grid_temporal")}) {
      if(std::none_of(selected.begin(), selected.end(), [&](Rd_method* m) { return m->name() == ref; })) continue;
      std::cout << "\nBD-rate against " << ref << " (PCHIP, log-rate vs -20 log10 KG, shared KG range; negative = less rate)\n";
      for(const std::string& s : done) {
        const std::vector<Rd_sample> r = samples(rows, s, ref);
        for(Rd_method* m : selected) {
          if(m->name() == ref) continue;
          const std::vector<Rd_sample> t = samples(rows, s, m->name());
          const Bd_rate_result b = bd_rate(r, t);
          std::cout << "  " << std::left << std::setw(18) << s << std::setw(18) << m->name() << std::right;
          if(std::isfinite(b.percent)) {
            std::cout << std::setprecision(4) << std::setw(9) << b.percent << " %   over KG [" << b.kg_low << ", "
                      << b.kg_high << "]";
            const std::vector<double> x = crossings(r, t);
            if(!x.empty()) {
              std::cout << "   curves cross at KG";
              for(double kg : x) std::cout << ' ' << kg;
            }
            std::cout << "\n";
          }
          else std::cout << "     n/a   (no shared KG range)\n";
        }
      }
    }
    std::cout << "\nBD-rates of every pair: " << bd_path << "; rates at KG 0.5 % and 0.2 %: " << summary_path << std::endl;
    std::cout << "\nCSV: " << csv << " (" << rows.size() << " rows)" << std::endl;
  } catch(const std::exception& e) {
    std::cerr << "rd_benchmark: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
