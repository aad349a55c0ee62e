// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes the seed corpus of the decoder fuzzer: small valid streams of the shipped sample
// (levels 1-2, 2-300 frames) covering every residual coder and every mode of the encoder, so
// that every section kind and both sides of its branches start from valid bytes: the lossy
// context-rANS coder and the lossless float32 coder; the default (trajectory basis, principal
// axes, frame 0's bits chosen by rate), fixed frame 0 bits, the paper's scheme
// (`trajectory_basis(false)`), the input's axes (`principal_axes(false)`); a rate, a KG error,
// a maximum vertex error and a relative one; with and without the connectivity; one cluster
// (no key vector, no weights) and many; one residual chunk and several, one basis group and
// several; one connected component and two; the extreme quantization bits. Regenerated at
// build time rather than stored in the repository.
//
//   make_seed_corpus DIR     writes DIR/seed_*.msc and prints one line per stream: what it
//                            covers, then what its decoder reports

#include "sample_sequence.h"

#include <CGAL/Mesh_sequence_decoder.h>
#include <CGAL/Mesh_sequence_encoder.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace MSC = CGAL::Mesh_sequence_compression;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Surface_mesh<Epick::Point_3> Surface_mesh;

namespace {

// What the encoder is asked to meet.
enum class Target { rate, kg_error, max_error, relative_max_error, lossless };

struct Seed
{
  const char* name;         // the file is seed_<index>_<name>.msc
  const char* covers;       // printed with it
  unsigned level;           // of the sample: 10 * 4^level + 2 vertices
  std::size_t frames;
  unsigned components = 1;  // copies of the sample side by side (separate connected components)
  unsigned clusters = 2;    // 0: the package's own segmentation with 5 clusters
  Target target = Target::rate;
  double value = 12;        // the rate (bpvf), KG error (%), bound (mesh units) or fraction
  bool trajectory_basis = true;
  bool principal_axes = true;
  bool omit_connectivity = false;
  unsigned reference_bits = 0; // 0: chosen by rate (the default)
  unsigned side_bits = 12;
  unsigned hold = 1;        // each pose held for `hold` frames (lossless frame copies)
  bool rigid = false;       // frame f: frame 0 turned and moved rigidly, differently each frame
  int timing = 0;           // 1: a PC2 timing, 2: MDD frame times (the frame_timing section, version 6)
};

Surface_mesh mesh_of(const MSC::Mesh_sequence& seq)
{
  Surface_mesh m;
  std::vector<std::array<double, 3> > points;
  for(std::size_t v = 0; v < seq.number_of_vertices(); ++v) points.push_back(seq.position(0, v));
  std::vector<std::array<std::size_t, 3> > triangles(seq.triangles().begin(), seq.triangles().end());
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, m);
  return m;
}

// The sample at `level`, `frames` frames (each pose held `hold` frames, or rigid motions of
// frame 0), `components` copies of it 3 units apart along y, rounded to float32 for the
// lossless coder.
MSC::Mesh_sequence input_of(const Seed& s)
{
  const MSC::Mesh_sequence one = MSC::examples::make_sample_sequence(s.level, (s.frames + s.hold - 1) / s.hold);
  const std::size_t V = one.number_of_vertices();
  std::vector<MSC::Mesh_sequence::Triangle> triangles;
  for(unsigned c = 0; c < s.components; ++c)
    for(MSC::Mesh_sequence::Triangle t : one.triangles()) {
      for(std::size_t& v : t) v += c * V;
      triangles.push_back(t);
    }
  MSC::Mesh_sequence seq(s.components * V, triangles);
  std::vector<double> xyz(3 * s.components * V);
  for(std::size_t f = 0; f < s.frames; ++f) {
    for(unsigned c = 0; c < s.components; ++c)
      for(std::size_t j = 0; j < 3 * V; ++j) {
        double x = one.frame(f / s.hold)[j];
        if(s.rigid) {
          // a turn about z by an angle that jumps from frame to frame, and a shift
          const double a = 2.399963 * double(f), *p = one.frame(0) + j - j % 3;
          x = j % 3 == 0 ? std::cos(a) * p[0] - std::sin(a) * p[1] + 0.01 * double(f)
            : j % 3 == 1 ? std::sin(a) * p[0] + std::cos(a) * p[1] : p[2];
        }
        x += j % 3 == 1 ? 3.0 * c : 0.0;
        xyz[3 * c * V + j] = s.target == Target::lossless ? double(float(x)) : x;
      }
    seq.append_frame(static_cast<const double*>(xyz.data()));
  }
  return seq;
}

// K slabs of equal vertex count along x in frame 0: connected-ish patches, cheap and
// deterministic (the seeds need valid streams, not good segmentations).
std::vector<std::size_t> slab_clusters(const MSC::Mesh_sequence& seq, unsigned K)
{
  const std::size_t V = seq.number_of_vertices();
  std::vector<std::size_t> order(V), c(V);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return seq.position(0, a)[0] < seq.position(0, b)[0]; });
  for(std::size_t i = 0; i < V; ++i) c[order[i]] = i * K / V;
  return c;
}

template <typename Encoder>
std::string run(Encoder& encoder, const MSC::Mesh_sequence& seq, const Seed& s, double value)
{
  switch(s.target) {
  case Target::kg_error: encoder.set_target_kg_error(value); break;
  case Target::max_error: encoder.set_max_vertex_error(value); break;
  case Target::relative_max_error: encoder.set_relative_max_vertex_error(value); break;
  case Target::rate: encoder.set_target_bpvf(value); break;
  case Target::lossless: break;
  }
  std::ostringstream os;
  encoder.encode(seq, os);
  return os.str();
}

std::string encode(const MSC::Mesh_sequence& seq, const Seed& s, double value)
{
  const Surface_mesh sm = mesh_of(seq);
  namespace P = MSC::parameters;
  // The modes are run-time values of parameters of one type: two instantiations of the
  // encoder's constructor (frame 0's bits given or not) besides the segmentation's.
  std::vector<float> times(seq.number_of_frames());
  for(std::size_t k = 0; k < times.size(); ++k) times[k] = 0.04f * float(k * k);
  const MSC::Frame_timing timing = s.timing == 1 ? MSC::Frame_timing(101.f, 0.5f)
                                   : s.timing == 2 ? MSC::Frame_timing(times) : MSC::Frame_timing();
  auto modes = [&](const auto& np) {
    return P::frame_timing(timing, P::number_of_threads(1u, P::lossless(s.target == Target::lossless,
           P::trajectory_basis(s.trajectory_basis, P::principal_axes(s.principal_axes,
           P::omit_connectivity(s.omit_connectivity, P::side_information_quantization_bits(s.side_bits, np)))))));
  };
  if(s.clusters == 0) {
    CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(sm, modes(P::number_of_clusters(5u)));
    return run(encoder, seq, s, value);
  }
  const std::vector<std::size_t> clusters = slab_clusters(seq, s.clusters);
  const auto cluster_map = P::vertex_cluster_map(CGAL::make_property_map(clusters));
  if(s.reference_bits == 0) {
    CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(sm, modes(cluster_map));
    return run(encoder, seq, s, value);
  }
  CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(sm, modes(P::reference_quantization_bits(s.reference_bits, cluster_map)));
  return run(encoder, seq, s, value);
}

// The number of chunks of the residuals and groups of the residual basis (read with the
// decoder's own index readers: the printed line says what the fuzzer starts from).
std::pair<std::size_t, std::size_t> chunks_of(const std::vector<std::uint8_t>& b, const CGAL::Mesh_sequence_decoder& d)
{
  namespace MSCI = MSC::internal;
  const MSCI::Stream_header h = MSCI::read_stream_header(b.data(), b.size(), b.size());
  const std::size_t F = d.number_of_frames(), V = d.number_of_vertices();
  const MSCI::Section_entry* r = h.find(MSCI::residuals_section);
  const std::size_t chunks = MSCI::read_residual_index(b.data() + r->offset, std::size_t(r->length), std::size_t(r->checked), V,
                                                       d.lossless() ? F : F - 1).chunks.number_of_chunks();
  const MSCI::Section_entry* g = h.find(MSCI::residual_basis_section);
  const std::size_t groups = g == nullptr ? 0
    : MSCI::read_basis_index(b.data() + g->offset, std::size_t(g->length), std::size_t(g->checked), F - 1).groups.number_of_chunks();
  return {chunks, groups};
}

// One line of what the decoder says of the stream.
std::string describe(const std::vector<std::uint8_t>& b)
{
  CGAL::Mesh_sequence_decoder d(b);
  const std::pair<std::size_t, std::size_t> cg = chunks_of(b, d);
  const MSC::Encoding_target t = d.encoding_target();
  std::ostringstream os;
  os << "v" << d.format_version() << " " << d.residual_coder_name() << " V=" << d.number_of_vertices()
     << " F=" << d.number_of_frames() << " K=" << d.number_of_clusters() << " bits=" << d.reference_quantization_bits()
     << "/" << d.side_information_quantization_bits() << " basis=" << (d.has_trajectory_basis() ? "yes" : "no")
     << " axes=" << (d.has_principal_axes() ? "principal" : "input")
     << " connectivity=" << (d.has_connectivity() ? "yes" : "no") << " target=" << MSC::encoding_target_name(t.kind)
     << " timing=" << (d.frame_timing().is_default() ? "default" : d.frame_timing().has_frame_times() ? "times" : "pc2")
     << " chunks=" << cg.first << " basis_groups=" << cg.second << " sections:";
  for(const CGAL::Mesh_sequence_decoder::Section& s : d.sections()) os << " " << s.name << "=" << s.bytes;
  return os.str();
}

} // namespace

int main(int argc, char** argv)
{
  if(argc != 2) {
    std::cerr << "usage: make_seed_corpus DIR\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  std::vector<Seed> seeds;
  auto add = [&](Seed s) { seeds.push_back(s); return &seeds.back(); };
  // Lossy, context-rANS residual coder.
  add({"default", "the default: trajectory basis, principal axes, frame 0's bits chosen by rate", 2, 10});
  add({"one_cluster", "one cluster: no key vector, no weights; frame 0 at 12 bits", 1, 3, 1, 1})->reference_bits = 12;
  add({"two_frames", "the fewest frames a stream can have; frame 0 at 16 bits", 1, 2, 1, 2, Target::rate, 16})
    ->reference_bits = 16;
  add({"many_clusters", "12 clusters", 2, 6, 1, 12, Target::rate, 12});
  add({"own_segmentation", "the package's own segmentation (5 clusters)", 2, 3, 1, 0, Target::rate, 6});
  {
    Seed* s = add({"paper_scheme", "the paper's scheme: trajectory_basis(false) (no residual basis, input axes)", 2, 6, 1, 4});
    s->trajectory_basis = false;
    s->principal_axes = false;
  }
  add({"input_axes", "trajectory basis in the input's axes: principal_axes(false)", 2, 8, 1, 3})->principal_axes = false;
  add({"kg_target", "a quality target: KG error 1 %", 2, 10, 1, 2, Target::kg_error, 1.0});
  add({"max_error", "a quality target: every vertex within 0.02 mesh units", 2, 6, 1, 3, Target::max_error, 0.02});
  add({"relative_max_error", "a quality target: within 0.5 % of frame 0's diagonal", 1, 6, 1, 2,
       Target::relative_max_error, 0.005});
  add({"no_connectivity", "omit_connectivity(true): frame 0 and the connectivity hash only", 2, 6})->omit_connectivity = true;
  add({"pc2_timing", "a PC2 start frame and sample rate: the frame_timing section (version 6)", 1, 4})->timing = 1;
  add({"mdd_times", "MDD frame times: the frame_timing section's second form", 1, 5, 1, 2, Target::lossless})->timing = 2;
  add({"many_chunks", "300 frames of 42 vertices: 3 residual chunks, 2 basis groups", 1, 300, 1, 3, Target::rate, 2});
  add({"two_components", "two copies of the sample: two connected components", 1, 5, 2, 4});
  {
    Seed* s = add({"coarse_bits", "4 bits for frame 0 and the side information", 1, 4, 1, 3, Target::rate, 8});
    s->reference_bits = 4;
    s->side_bits = 4;
  }
  {
    Seed* s = add({"fine_bits", "24 bits for frame 0 and the side information", 1, 4, 1, 2, Target::rate, 24});
    s->reference_bits = 24;
    s->side_bits = 24;
  }
  // Lossless float32 residual coder.
  add({"lossless_one_cluster", "lossless, one cluster", 1, 4, 1, 1, Target::lossless});
  add({"lossless", "lossless, 6 clusters, trajectory basis and principal axes asked for (unused)", 2, 6, 1, 6,
       Target::lossless});
  add({"lossless_no_connectivity", "lossless without the connectivity", 1, 4, 1, 2, Target::lossless})
    ->omit_connectivity = true;
  add({"lossless_two_components", "lossless, two connected components", 1, 3, 2, 3, Target::lossless});
  add({"lossless_copies", "lossless, 200 frames, poses held 40 frames: copies of earlier frames", 1, 200, 1, 2,
       Target::lossless})->hold = 40;
  {
    // Motions the model predicts well and that change at random from frame to frame: no frame
    // helps the next, so the shortest chunks cost no more than long ones and are chosen.
    Seed* s = add({"lossless_many_chunks", "lossless, 262 rigid motions of 42 vertices: several chunks", 1, 262, 1, 1,
                   Target::lossless});
    s->rigid = true;
    s->reference_bits = 24; // predictions within a few float32 ulps: small residuals
    s->side_bits = 24;
  }

  std::size_t total = 0;
  int index = 0;
  for(const Seed& s : seeds) {
    const MSC::Mesh_sequence seq = input_of(s);
    std::string bytes;
    // A rate below what the stream can reach is refused by the encoder (small sequences cost
    // many bits per vertex and frame): double it until it fits.
    double value = s.value;
    for(; bytes.empty() && value < 1024; value *= 2) {
      try {
        bytes = encode(seq, s, value);
      } catch(const MSC::Invalid_input_error& e) {
        if(s.target != Target::rate) {
          std::cerr << "make_seed_corpus: seed " << s.name << ": " << e.what() << "\n";
          return 1;
        }
      }
    }
    if(bytes.empty()) {
      std::cerr << "make_seed_corpus: seed " << s.name << " could not be encoded\n";
      return 1;
    }
    // A seed must be a valid stream, or the fuzzer would start from rejected inputs.
    const std::vector<std::uint8_t> b(bytes.begin(), bytes.end());
    CGAL::Mesh_sequence_decoder decoder(b);
    if(!decoder.has_connectivity()) decoder.set_reference_connectivity(seq.triangles());
    decoder.decode();
    char name[96];
    std::snprintf(name, sizeof(name), "seed_%02d_%s.msc", index++, s.name);
    std::ofstream out(dir / name, std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    if(!out) {
      std::cerr << "make_seed_corpus: cannot write " << (dir / name) << "\n";
      return 1;
    }
    total += bytes.size();
    std::cout << name << ": " << bytes.size() << " bytes; " << s.covers;
    if(s.target == Target::rate) std::cout << " (target " << value / 2 << " bpvf)";
    std::cout << "\n    " << describe(b) << "\n";
  }
  std::cout << "seed corpus: " << index << " streams, " << total << " bytes in " << dir << "\n";
  return 0;
}
