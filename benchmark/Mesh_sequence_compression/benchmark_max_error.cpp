// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Rate at equal maximum vertex error: the package's max-error mode (the encoder's named
// parameter max_vertex_error) and its lossless mode against ZFP's fixed-accuracy mode
// (baselines/zfp_codec.h), on the same float32 positions.
//
//   benchmark_max_error [--data DIR] [--sequences cow,dance,...] [--errors 1e-3,1e-4] [--csv OUT.csv]
//
// DIR as for rd_benchmark (default $MESH_SEQUENCE_DATA_DIR or the compiled MSC_DATA_DIR);
// default sequences: every one in DIR; default errors 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5. An
// error E is given relative to the bounding-box diagonal of frame 0. For each sequence and E:
//   ours_max_error       our encoder with max_vertex_error(E diagonal); `reported_max_error` is
//                        what its statistics say, `max_error` what is measured on the decoder's output
//   zfp_<layout>         plain ZFP: the largest of its tolerances (powers of two) whose measured
//                        maximum vertex error is <= E
//   zfp_<layout>_scaled  the same with the tolerance searched in between by bisection on log
//                        tolerance (the data scaled; see zfp_codec.h)
//   zfp_<layout>_scaled_traversal  the same with the vertex axis in the order of the static
//                        mesh coder's traversal (free with the connectivity): ZFP at its best
// for the layouts seq_3d (V x 3 x F), seq_planes (3 x (V x F)), frame_2d (F x (V x 3)) and
// frame_1d (3 F x V); once per sequence (rates that do not depend on E): ours_lossless (the
// encoder's lossless(true)) and ZFP's reversible mode in every layout. Every rate counts every
// byte, frame 0 included; ZFP is charged its stream (header: layout, V, F, tolerance) plus the
// static mesh coder's connectivity bytes, as rd_benchmark charges its peers (ours pays its
// own connectivity in its stream). Every error is measured here on the decoder's output:
// the maximum Euclidean vertex error over every vertex and frame, and the KG error.
// Output: a table per sequence, a summary line per sequence at E = 1e-3 and 1e-4 (when in the
// sweep), and with --csv one row per point:
//   sequence,relative_error,absolute_error,method,bytes,bpvf,max_error,max_error_relative,
//   reported_max_error,kg,encode_seconds,decode_seconds,parameters,notes

#include "baselines/method.h"
#include "baselines/ours_codec.h"
#include "baselines/zfp_codec.h"
#include "benchmark_io.h"

#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace MSC = CGAL::Mesh_sequence_compression;
namespace fs = std::filesystem;
using namespace msc_baselines;
using msc_benchmark::csv_number;

namespace {

const double not_a_number = std::numeric_limits<double>::quiet_NaN();

struct Row
{
  std::string sequence;
  double relative_error = not_a_number, absolute_error = not_a_number; // NaN: a lossless row
  std::string method;
  std::uint64_t bytes = 0;
  double bpvf = 0, max_error = 0, max_error_relative = 0;
  double reported_max_error = not_a_number; // what the encoder's statistics say (ours only)
  double kg = 0, encode_seconds = 0, decode_seconds = 0;
  std::string parameters, notes;
};

void write_csv(const std::string& path, const std::vector<Row>& rows)
{
  msc_benchmark::write_csv_file(
    "benchmark_max_error", path,
    "sequence,relative_error,absolute_error,method,bytes,bpvf,max_error,max_error_relative,reported_max_error,kg,"
    "encode_seconds,decode_seconds,parameters,notes",
    rows, [](std::ostream& os, const Row& r) {
      os << r.sequence << ',' << csv_number(r.relative_error) << ',' << csv_number(r.absolute_error) << ',' << r.method
         << ',' << r.bytes << ',' << csv_number(r.bpvf) << ',' << csv_number(r.max_error) << ','
         << csv_number(r.max_error_relative) << ',' << csv_number(r.reported_max_error) << ',' << csv_number(r.kg)
         << ',' << csv_number(r.encode_seconds) << ',' << csv_number(r.decode_seconds) << ',' << r.parameters << ','
         << r.notes << '\n';
    });
}

std::string short_number(double x)
{
  std::ostringstream os;
  os << std::setprecision(3) << x;
  return os.str();
}

// One sequence: its rows and what every row is measured against.
class Sequence_run
{
public:
  Sequence_run(const std::string& name, const MSC::Mesh_sequence& seq)
    : name_(name), seq_(seq), diagonal_(MSC::bounding_box_diagonal(seq, 0)),
      connectivity_bytes_(static_coder_connectivity_bytes(seq)), traversal_(connectivity_traversal_order(seq)),
      mesh_(reference_surface_mesh(seq)) {}

  double diagonal() const { return diagonal_; }
  const std::vector<Row>& rows() const { return rows_; }

  // a row for the point `p` at relative error `relative` (NaN: lossless)
  Row& add(double relative, const std::string& method, const Coded_point& p)
  {
    Row r;
    r.sequence = name_;
    r.relative_error = relative;
    r.absolute_error = relative * diagonal_;
    r.method = method;
    r.bytes = p.bytes;
    r.bpvf = MSC::bpvf(8 * p.bytes, seq_.number_of_vertices(), seq_.number_of_frames());
    r.max_error = MSC::max_vertex_error(seq_, p.decoded);
    r.max_error_relative = r.max_error / diagonal_;
    r.kg = MSC::kg_error(seq_, p.decoded);
    r.encode_seconds = p.encode_seconds;
    r.decode_seconds = p.decode_seconds;
    r.parameters = p.parameters;
    r.notes = p.notes;
    rows_.push_back(r);
    return rows_.back();
  }

  void lossless()
  {
    Coded_point ours = ours_lossless();
    add(not_a_number, "ours_lossless", ours);
    for(Zfp_layout l : zfp_layouts()) {
      Coded_point p;
      Stopwatch te;
      const std::vector<std::uint8_t> bytes = encode_zfp(seq_, l, 0);
      p.encode_seconds = te.seconds();
      Stopwatch td;
      p.decoded = decode_zfp(bytes.data(), bytes.size(), seq_.triangles());
      p.decode_seconds = td.seconds();
      p.bytes = connectivity_bytes_ + bytes.size();
      p.parameters = "reversible";
      add(not_a_number, zfp_layout_name(l) + "_reversible", p);
    }
  }

  void at_error(double relative)
  {
    const double bound = relative * diagonal_;
    // ours: the error measured here on the decoder's output, the encoder's own figure beside it
    MSC::Mesh_sequence_encoding_statistics stats;
    Coded_point p = ours(MSC::parameters::max_vertex_error(bound), stats);
    p.parameters = "max_vertex_error=" + csv_number(bound);
    p.notes += ";rate_control_iterations=" + std::to_string(stats.rate_control_iterations)
               + (stats.lossless_fallback ? ";lossless_fallback" : "");
    add(relative, "ours_max_error", p).reported_max_error = stats.max_vertex_error;
    for(Zfp_layout l : zfp_layouts()) {
      Zfp_search_result z = zfp_at_max_error(seq_, l, bound, connectivity_bytes_);
      Coded_point plain;
      plain.bytes = z.plain_bytes;
      plain.decoded = std::move(z.plain_decoded);
      plain.encode_seconds = z.plain_encode_seconds;
      plain.decode_seconds = z.plain_decode_seconds;
      plain.parameters = "tolerance=" + csv_number(z.plain_tolerance);
      add(relative, zfp_layout_name(l), plain);
      add(relative, zfp_layout_name(l) + "_scaled", searched_point(z, ""));
      Zfp_search_result t = zfp_at_max_error(seq_, l, bound, connectivity_bytes_, &traversal_);
      add(relative, zfp_layout_name(l) + "_scaled_traversal",
          searched_point(t, "; in the traversal order with ZFP's tolerances: " + std::to_string(t.plain_bytes)
                              + " bytes at tolerance " + csv_number(t.plain_tolerance)));
    }
  }

private:
  static Coded_point& searched_point(Zfp_search_result& z, const std::string& notes)
  {
    z.point.parameters = "tolerance=" + csv_number(z.tolerance);
    z.point.notes = "search: " + std::to_string(z.trials) + " codings in " + short_number(z.search_seconds) + " s" + notes;
    return z.point;
  }

  static std::vector<Zfp_layout> zfp_layouts()
  {
    return {Zfp_layout::sequence_3d, Zfp_layout::sequence_planes, Zfp_layout::frame_2d, Zfp_layout::frame_1d};
  }

  // codes the sequence with our encoder and `np`, decodes the stream with our decoder
  template <class NamedParameters>
  Coded_point ours(const NamedParameters& np, MSC::Mesh_sequence_encoding_statistics& stats) const
  {
    Coded_point p;
    std::ostringstream os;
    Stopwatch te;
    CGAL::Mesh_sequence_encoder<Ours_mesh> encoder(mesh_, np);
    stats = encoder.encode(seq_, os);
    p.encode_seconds = te.seconds();
    const std::string bytes = os.str();
    Stopwatch td;
    CGAL::Mesh_sequence_decoder decoder(std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
    p.decoded = decoder.decode();
    p.decode_seconds = td.seconds();
    p.bytes = bytes.size();
    p.notes = "clusters=" + std::to_string(stats.number_of_clusters);
    return p;
  }

  Coded_point ours_lossless() const
  {
    MSC::Mesh_sequence_encoding_statistics stats;
    Coded_point p = ours(MSC::parameters::lossless(true), stats);
    p.parameters = "lossless";
    return p;
  }

  std::string name_;
  const MSC::Mesh_sequence& seq_;
  double diagonal_;
  std::uint64_t connectivity_bytes_;
  std::vector<std::uint32_t> traversal_; // the static mesh coder's vertex order
  Ours_mesh mesh_;                       // frame 0, what our encoder takes
  std::vector<Row> rows_;
};

// a / b to 5 digits, marked when a exceeds b (a broken bound)
std::string ratio(double a, double b)
{
  std::ostringstream os;
  os << std::setprecision(5) << a / b << (a > b ? "!" : "");
  return os.str();
}

void print_table(const std::vector<Row>& rows)
{
  std::cout << std::left << std::setw(9) << "rel.E" << std::setw(11) << "abs.E" << std::setw(34) << "method"
            << std::right << std::setw(10) << "bytes" << std::setw(9) << "bpvf" << std::setw(12) << "max.err"
            << std::setw(10) << "err/E" << std::setw(12) << "reported" << std::setw(11) << "KG %" << std::setw(9)
            << "enc s" << std::setw(9) << "dec s" << "  parameters" << std::endl;
  for(const Row& r : rows) {
    const bool lossless = !std::isfinite(r.relative_error);
    std::cout << std::left << std::setprecision(3) << std::setw(9) << (lossless ? "lossless" : short_number(r.relative_error))
              << std::setw(11) << (lossless ? "-" : short_number(r.absolute_error)) << std::setw(34) << r.method
              << std::right << std::setw(10) << r.bytes << std::setprecision(4) << std::setw(9) << r.bpvf
              << std::setw(12) << r.max_error << std::setw(10)
              << (lossless ? std::string("-") : ratio(r.max_error, r.absolute_error)) << std::setw(12)
              << (std::isfinite(r.reported_max_error) ? short_number(r.reported_max_error) : std::string("-"))
              << std::setw(11) << r.kg << std::setprecision(3) << std::setw(9) << r.encode_seconds << std::setw(9)
              << r.decode_seconds << "  " << r.parameters << (r.notes.empty() ? "" : "; " + r.notes) << std::endl;
  }
}

// the row of least bpvf among `rows` at `relative` whose method passes `keep`; nullptr if none
template <class Keep>
const Row* cheapest(const std::vector<Row>& rows, double relative, Keep keep)
{
  const Row* best = nullptr;
  for(const Row& r : rows)
    if(std::isfinite(r.relative_error) && std::abs(r.relative_error / relative - 1) < 1e-9 && keep(r.method)
       && (!best || r.bpvf < best->bpvf))
      best = &r;
  return best;
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

// ours, the best ZFP over the whole-sequence layouts and over the per-frame ones (every
// variant), the best plain ZFP, and the lossless rate
void print_summary(const std::string& sequence, const std::vector<Row>& rows, double relative)
{
  auto is_zfp = [](const std::string& m, const std::string& layout_prefix) { return starts_with(m, layout_prefix); };
  const Row* ours = cheapest(rows, relative, [](const std::string& m) { return m == "ours_max_error"; });
  const Row* whole = cheapest(rows, relative, [&](const std::string& m) { return is_zfp(m, "zfp_seq_"); });
  const Row* per_frame = cheapest(rows, relative, [&](const std::string& m) { return is_zfp(m, "zfp_frame_"); });
  const Row* plain = cheapest(rows, relative, [&](const std::string& m) {
    return is_zfp(m, "zfp_") && m.find("_scaled") == std::string::npos;
  });
  if(!whole || !per_frame || !plain) return;
  const Row* zfp = whole->bpvf <= per_frame->bpvf ? whole : per_frame;
  const auto lossless = std::find_if(rows.begin(), rows.end(), [](const Row& r) { return r.method == "ours_lossless"; });
  auto rate = [](const Row* r) { return r ? short_number(r->bpvf) : std::string("n/a"); };
  std::cout << "summary " << std::left << std::setw(17) << sequence << " E = " << std::setw(6) << short_number(relative)
            << std::right << " diag: ours " << rate(ours) << " bpvf (max error/E "
            << (ours ? ratio(ours->max_error, ours->absolute_error) : std::string("n/a")) << "), ZFP "
            << rate(whole) << " whole sequence (" << whole->method << "), " << rate(per_frame) << " per frame ("
            << per_frame->method << "), plain " << rate(plain) << " (" << plain->method << "); ours/best ZFP "
            << (ours ? short_number(ours->bpvf / zfp->bpvf) : std::string("n/a")) << "; lossless "
            << (lossless != rows.end() ? rate(&*lossless) : std::string("n/a")) << " bpvf" << std::endl;
}

void usage()
{
  std::cerr << "usage: benchmark_max_error [--data DIR] [--sequences a,b,...] [--errors e1,e2,...] [--csv OUT.csv]\n"
               "  errors relative to the bounding-box diagonal of frame 0 (default 1e-2,3e-3,1e-3,3e-4,1e-4,3e-5)\n";
}

} // namespace

int main(int argc, char** argv)
{
  const char* env = std::getenv("MESH_SEQUENCE_DATA_DIR");
  std::string data = env ? env : MSC_DATA_DIR, csv;
  std::vector<std::string> wanted;
  std::vector<double> errors = {1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5};
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) { usage(); std::exit(2); }
      return argv[++i];
    };
    if(a == "--data") data = value();
    else if(a == "--sequences") wanted = msc_benchmark::split_list(value());
    else if(a == "--errors") {
      errors.clear();
      for(const std::string& e : msc_benchmark::split_list(value())) errors.push_back(std::stod(e));
    }
    else if(a == "--csv") csv = value();
    else if(a == "--help" || a == "-h") { usage(); return 0; }
    else { std::cerr << "benchmark_max_error: unknown argument " << a << "\n"; usage(); return 2; }
  }
  if(errors.empty() || std::any_of(errors.begin(), errors.end(), [](double e) { return !(e > 0); })) {
    std::cerr << "benchmark_max_error: the errors must be > 0\n";
    return 2;
  }
  try {
    if(!fs::is_directory(data)) {
      std::cout << "benchmark_max_error: data folder " << data << " not found (--data DIR or MESH_SEQUENCE_DATA_DIR); skipped"
                << std::endl;
      return 0;
    }
    const std::vector<msc_benchmark::Sequence_files> sequences = msc_benchmark::discover_sequences(data);
    for(const std::string& s : wanted)
      if(std::none_of(sequences.begin(), sequences.end(), [&](const auto& f) { return f.name == s; })) {
        std::cerr << "benchmark_max_error: no sequence " << s << " (an OBJ and PC2 files) in " << data << "\n";
        return 1;
      }
    std::vector<Row> all;
    std::vector<std::pair<std::string, std::vector<Row> > > done;
    for(const auto& files : sequences) {
      if(!wanted.empty() && std::find(wanted.begin(), wanted.end(), files.name) == wanted.end()) continue;
      const MSC::Mesh_sequence seq = MSC::IO::read_mesh_sequence(files.obj, files.pc2);
      Sequence_run run(files.name, seq);
      std::cout << "== " << files.name << ": " << seq.number_of_vertices() << " vertices, " << seq.number_of_frames()
                << " frames, diagonal of frame 0 " << run.diagonal() << std::endl;
      Stopwatch sw;
      run.lossless();
      for(double e : errors) run.at_error(e);
      print_table(run.rows());
      std::cout << "(" << files.name << ": " << std::setprecision(3) << sw.seconds() << " s)" << std::endl;
      all.insert(all.end(), run.rows().begin(), run.rows().end());
      if(!csv.empty()) write_csv(csv, all); // after every sequence, so partial runs leave their results
      done.emplace_back(files.name, run.rows());
    }
    std::cout << std::endl;
    for(double e : {1e-3, 1e-4})
      for(const auto& d : done) print_summary(d.first, d.second, e);
    if(!csv.empty()) std::cout << "\nCSV: " << csv << " (" << all.size() << " rows)" << std::endl;
  } catch(const std::exception& e) {
    std::cerr << "benchmark_max_error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
