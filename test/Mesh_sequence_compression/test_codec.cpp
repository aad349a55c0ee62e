// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of Mesh_sequence_encoder and Mesh_sequence_decoder: round trips, rate control,
// monotone distortion, caller-given segmentations, mesh types and kernels, bad input,
// truncated and corrupted streams, determinism, random access.

#include "test_support.h"

#include "sample_sequence.h"
#include "transformed_sequence.h"
#include "stream_crc_fixup.h"

#include <CGAL/Mesh_sequence_decoder.h>
#include <CGAL/Mesh_sequence_encoder.h>
#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/precision_by_rate.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/quality_targets.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace MSC = CGAL::Mesh_sequence_compression;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Simple_cartesian<double> Cartesian;
typedef CGAL::Surface_mesh<Epick::Point_3> Surface_mesh;
typedef CGAL::Polyhedron_3<Cartesian> Polyhedron;

namespace {

// The shipped sample, small: level 3 (642 vertices), 48 frames.
const MSC::Mesh_sequence& sample()
{
  static const MSC::Mesh_sequence s = MSC::examples::make_sample_sequence(3, 48);
  return s;
}

template <typename Mesh>
Mesh mesh_of(const MSC::Mesh_sequence& seq)
{
  Mesh m;
  std::vector<std::array<double, 3> > points;
  for(std::size_t v = 0; v < seq.number_of_vertices(); ++v) points.push_back(seq.position(0, v));
  std::vector<std::array<std::size_t, 3> > triangles(seq.triangles().begin(), seq.triangles().end());
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, m);
  return m;
}

// A caller-made segmentation of the sample: by octant of frame 0 (8 clusters).
std::vector<std::size_t> octant_clusters(const MSC::Mesh_sequence& seq)
{
  std::vector<std::size_t> c(seq.number_of_vertices());
  for(std::size_t v = 0; v < c.size(); ++v) {
    const auto p = seq.position(0, v);
    c[v] = (p[0] > 0 ? 1 : 0) + (p[1] > 0 ? 2 : 0) + (p[2] > 0 ? 4 : 0);
  }
  return c;
}

// Encodes with a caller-given segmentation (vector-backed map: Surface_mesh indices convert to size_t).
// With `omit_connectivity`, the stream leaves the connectivity out.
std::string encode_with(const MSC::Mesh_sequence& seq, const std::vector<std::size_t>& clusters, double bpvf,
                        MSC::Mesh_sequence_encoding_statistics* stats = nullptr, bool omit_connectivity = false)
{
  const Surface_mesh sm = mesh_of<Surface_mesh>(seq);
  CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
    sm, MSC::parameters::target_bpvf(bpvf).vertex_cluster_map(CGAL::make_property_map(clusters))
          .omit_connectivity(omit_connectivity));
  std::ostringstream os;
  const MSC::Mesh_sequence_encoding_statistics s = encoder.encode(seq, os);
  if(stats) *stats = s;
  return os.str();
}

MSC::Mesh_sequence decode_string(const std::string& bytes)
{
  std::istringstream is(bytes);
  CGAL::Mesh_sequence_decoder decoder(is);
  return decoder.decode();
}

std::vector<std::uint8_t> to_bytes(const std::string& s) { return std::vector<std::uint8_t>(s.begin(), s.end()); }

// The same oriented triangles, whatever their order and first vertex (the codec keeps the
// vertex order and the orientation, not the face order).
bool same_triangles(std::vector<MSC::Mesh_sequence::Triangle> a, std::vector<MSC::Mesh_sequence::Triangle> b)
{
  auto normalise = [](std::vector<MSC::Mesh_sequence::Triangle>& t) {
    for(auto& x : t)
      while(x[0] > x[1] || x[0] > x[2]) x = {{x[1], x[2], x[0]}};
    std::sort(t.begin(), t.end());
  };
  normalise(a);
  normalise(b);
  return a == b;
}

bool within_window(double achieved, double target) { return achieved <= 1.01 * target && achieved >= 0.97 * target; }

// `seq` with every coordinate rounded to float32 (what a PC2 file holds).
MSC::Mesh_sequence to_float32(const MSC::Mesh_sequence& seq)
{
  MSC::Mesh_sequence out(seq.number_of_vertices(), seq.triangles());
  std::vector<double> frame(3 * seq.number_of_vertices());
  for(std::size_t f = 0; f < seq.number_of_frames(); ++f) {
    for(std::size_t j = 0; j < frame.size(); ++j) frame[j] = double(static_cast<float>(seq.frame(f)[j]));
    out.append_frame(static_cast<const double*>(frame.data()));
  }
  return out;
}

// true if both sequences hold the same float32 bit patterns (sign of zero included).
bool same_float32_bits(const MSC::Mesh_sequence& a, const MSC::Mesh_sequence& b)
{
  if(a.coordinates().size() != b.coordinates().size()) return false;
  for(std::size_t i = 0; i < a.coordinates().size(); ++i) {
    const float x = static_cast<float>(a.coordinates()[i]), y = static_cast<float>(b.coordinates()[i]);
    if(double(x) != a.coordinates()[i] || double(y) != b.coordinates()[i] || std::memcmp(&x, &y, sizeof(float)) != 0)
      return false;
  }
  return true;
}

std::string encode_lossless(const MSC::Mesh_sequence& seq, const std::vector<std::size_t>& clusters,
                            MSC::Mesh_sequence_encoding_statistics* stats = nullptr, bool omit_connectivity = false)
{
  const Surface_mesh sm = mesh_of<Surface_mesh>(seq);
  CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
    sm, MSC::parameters::lossless(true).target_bpvf(0.01).vertex_cluster_map(CGAL::make_property_map(clusters))
          .omit_connectivity(omit_connectivity));
  std::ostringstream os;
  const MSC::Mesh_sequence_encoding_statistics s = encoder.encode(seq, os);
  if(stats) *stats = s;
  return os.str();
}

// Reads the shared sequence `name` (frame-0 OBJ and PC2 parts) under `dir`; false if absent.
bool read_shared_sequence(const std::filesystem::path& dir, const std::string& name, MSC::Mesh_sequence& seq,
                          Surface_mesh& sm)
{
  const std::string obj = (dir / name / (name + "_frame0000.obj")).string();
  if(!std::filesystem::exists(obj)) return false;
  std::vector<std::string> pc2;
  if(name == "dance") pc2 = {(dir / "dance/dance_part1.pc2").string(), (dir / "dance/dance_part2.pc2").string()};
  else pc2 = {(dir / name / (name + ".pc2")).string()};
  seq = MSC::IO::read_mesh_sequence(obj, pc2);
  MSC::IO::read_reference_mesh(obj, sm);
  return true;
}

// Invariance (issue 19): the lossy codec, default segmentation included, on `seq`
// at each target rate with `clusters` clusters (0: the default number). Returns, per rate,
// the stream size and the KG error against the original given.
struct Coded_size_and_error { double bytes = 0, kg = 0; };
std::vector<Coded_size_and_error> code_at_rates(const MSC::Mesh_sequence& seq, const std::vector<double>& rates,
                                                std::size_t clusters, bool principal_axes = true)
{
  const Surface_mesh sm = mesh_of<Surface_mesh>(seq);
  std::vector<Coded_size_and_error> out;
  for(double bpvf : rates) {
    std::ostringstream os;
    const auto np = MSC::parameters::target_bpvf(bpvf).principal_axes(principal_axes);
    if(clusters == 0) // the default number
      CGAL::Mesh_sequence_encoder<Surface_mesh>(sm, np).encode(seq, os);
    else
      CGAL::Mesh_sequence_encoder<Surface_mesh>(sm, np.number_of_clusters(clusters)).encode(seq, os);
    out.push_back({double(os.str().size()), MSC::kg_error(seq, decode_string(os.str()))});
  }
  return out;
}

// Prints `r` against `base` (per rate: size and KG error, and their changes); checks that the
// sizes change by at most `size_tol` (when positive) and the KG errors by at most `kg_tol`.
void report_invariance(const std::string& what, const std::vector<double>& rates,
                       const std::vector<Coded_size_and_error>& base, const std::vector<Coded_size_and_error>& r,
                       double size_tol, double kg_tol)
{
  std::cout << "  " << what << ":";
  for(std::size_t i = 0; i < rates.size(); ++i) {
    const double ds = r[i].bytes / base[i].bytes - 1, dk = r[i].kg / base[i].kg - 1;
    std::cout << "  " << rates[i] << " bpvf " << r[i].bytes << " B (" << std::showpos << 100 * ds << " %), KG "
              << std::noshowpos << r[i].kg << " (" << std::showpos << 100 * dk << std::noshowpos << " %)";
    if(size_tol > 0) MSC_CHECK(std::abs(ds) <= size_tol);
    if(kg_tol > 0) MSC_CHECK(std::abs(dk) <= kg_tol);
  }
  std::cout << std::endl;
}

// The properties of issue 19 on `seq` at each rate, for the default codec:
// - units 10^k for k in `scales`: sizes within 0.5 %, KG errors within 1 %;
// - offsets of `offsets` bounding-box diagonals, the moved positions rounded to float32 (what
//   a cache file holds): that data codes as the same rounded data moved back to the origin,
//   sizes within 0.5 % and KG within 1 % (the float32 limit is the data's, not the codec's:
//   the rounding moves the shape itself, by the figure printed);
// - a rotation: KG within 5 % (within 1 % observed: the positions are coded in the motion's
//   principal axes); with `principal_axes(false)`, printed when `also_input_axes`.
void check_codec_invariance(const std::string& name, const MSC::Mesh_sequence& seq, const std::vector<double>& rates,
                            std::size_t clusters, const std::vector<int>& scales, const std::vector<double>& offsets,
                            bool also_input_axes)
{
  const std::vector<Coded_size_and_error> base = code_at_rates(seq, rates, clusters);
  const double D = MSC::bounding_box_diagonal(seq);
  for(int k : scales)
    if(k != 0)
      report_invariance(name + ", units 1e" + std::to_string(k), rates, base,
                        code_at_rates(msc_test::transformed_sequence(seq, msc_test::power_of_ten(k)), rates, clusters),
                        0.005, 0.01);
  for(double far : offsets) {
    const Eigen::Vector3d o = far * D * Eigen::Vector3d(0.48, -0.6, 0.64);
    const MSC::Mesh_sequence moved = msc_test::transformed_sequence(seq, 1.0, o, Eigen::Matrix3d::Identity(), true);
    const MSC::Mesh_sequence back = msc_test::transformed_sequence(moved, 1.0, -o);
    double shift = 0; // how far the float32 rounding moved the data, in diagonals
    for(std::size_t i = 0; i < seq.coordinates().size(); ++i)
      shift = (std::max)(shift, std::abs(back.coordinates()[i] - seq.coordinates()[i]) / D);
    std::ostringstream what;
    what << name << ", offset " << far << " D as float32 (rounding moves the shape by up to " << shift
         << " D), against the rounded data at the origin";
    report_invariance(what.str(), rates, code_at_rates(back, rates, clusters), code_at_rates(moved, rates, clusters),
                      0.005, 0.01);
  }
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const MSC::Mesh_sequence turned = msc_test::transformed_sequence(seq, 1.0, Eigen::Vector3d::Zero(), R);
  report_invariance(name + ", rotated", rates, base, code_at_rates(turned, rates, clusters), 0, 0.05);
  if(also_input_axes)
    report_invariance(name + ", rotated, coded in the input's axes (principal_axes(false), printed only)", rates,
                      code_at_rates(seq, rates, clusters, false), code_at_rates(turned, rates, clusters, false), 0, 0);
}

} // namespace

MSC_TEST_CASE("the encoder's frame-by-frame error sums are the metrics' whole-sequence values, bit for bit")
{
  // Decoded_errors stands for kg_error(), rmse(), the squared distance and the float32-rounded
  // maximum error of a reconstruction it never holds: the same doubles, not close ones.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for(int trial = 0; trial < 3; ++trial) {
    const std::size_t V = 37 + 11 * std::size_t(trial), F = 5 + std::size_t(trial);
    MSC::Mesh_sequence input(V, {}), decoded(V, {});
    std::vector<double> a(3 * V), b(3 * V);
    for(std::size_t f = 0; f < F; ++f) {
      for(std::size_t i = 0; i < 3 * V; ++i) {
        a[i] = 1e3 * double(trial) + u(rng);
        // errors of all sizes, some at the float32 rounding of the value itself
        b[i] = a[i] + u(rng) * std::ldexp(1.0, -int(i % 40));
      }
      input.append_frame(static_cast<const double*>(a.data()));
      decoded.append_frame(static_cast<const double*>(b.data()));
    }
    MSC::internal::Decoded_errors e(input, MSC::internal::squared_spread(input));
    for(std::size_t f = 0; f < F; ++f) e.add_frame(f, decoded.frame(f));
    double squared = 0, largest = 0;
    for(std::size_t i = 0; i < input.coordinates().size(); ++i)
      squared += (decoded.coordinates()[i] - input.coordinates()[i]) * (decoded.coordinates()[i] - input.coordinates()[i]);
    for(std::size_t i = 0; i < input.coordinates().size(); i += 3) {
      double d = 0, r = 0;
      for(std::size_t k = 0; k < 3; ++k) {
        const double x = input.coordinates()[i + k], y = decoded.coordinates()[i + k];
        d += (x - y) * (x - y);
        r += (x - double(float(y))) * (x - double(float(y)));
      }
      largest = (std::max)(largest, (std::max)(d, r));
    }
    MSC_CHECK(e.squared_error() == squared);
    MSC_CHECK(e.kg_error() == MSC::kg_error(input, decoded));
    MSC_CHECK(e.rmse() == MSC::rmse(input, decoded));
    MSC_CHECK(e.max_vertex_error() == std::sqrt(largest));
    MSC_CHECK(e.max_vertex_error() >= MSC::max_vertex_error(input, decoded));
    MSC_CHECK(e.within_float32());
  }
  // every frame a single point: the KG error is undefined, reported as 0 (the metric refuses)
  MSC::Mesh_sequence still(3, {}), moved(3, {});
  const double p[9] = {1, 2, 3, 1, 2, 3, 1, 2, 3}, q[9] = {1, 2, 3.5, 1, 2, 3, 1e39, 2, 3};
  still.append_frame(p);
  moved.append_frame(q);
  MSC::internal::Decoded_errors e(still, MSC::internal::squared_spread(still));
  e.add_frame(0, moved.frame(0));
  MSC_CHECK(e.kg_error() == 0);
  MSC_CHECK(!e.within_float32()); // 1e39 is past FLT_MAX
  bool refused = false;
  try { MSC::kg_error(still, moved); } catch(const MSC::Invalid_input_error&) { refused = true; }
  MSC_CHECK(refused);
}

MSC_TEST_CASE("round trip on the sample: sizes, rate, and the encoder's error figure is the decoder's")
{
  MSC::Mesh_sequence_encoding_statistics stats;
  const std::string bytes = encode_with(sample(), octant_clusters(sample()), 6.0, &stats);
  const MSC::Mesh_sequence decoded = decode_string(bytes);
  MSC_REQUIRE(decoded.number_of_vertices() == sample().number_of_vertices());
  MSC_REQUIRE(decoded.number_of_frames() == sample().number_of_frames());
  MSC_CHECK(same_triangles(decoded.triangles(), sample().triangles()));
  MSC_CHECK(stats.bytes == bytes.size());
  std::size_t sum = 0;
  for(const auto& p : stats.section_bytes) sum += p.second;
  MSC_CHECK(sum == bytes.size());
  MSC_CHECK_CLOSE(stats.bpvf, 8.0 * double(bytes.size()) / (642.0 * 48.0), 1e-12);
  const double kg = MSC::kg_error(sample(), decoded);
  // The encoder reconstructs exactly what the decoder computes (closed loop, same code).
  MSC_CHECK(kg == stats.kg_error);
  MSC_CHECK(within_window(stats.bpvf, 6.0));
  MSC_CHECK(kg > 0 && kg < 2);
  // Frame 0 is the reference frame at the stream's bits: its error is below half a grid step per axis.
  const unsigned bits = CGAL::Mesh_sequence_decoder(to_bytes(bytes)).reference_quantization_bits();
  MSC_CHECK(bits >= 4 && bits <= 24);
  const double diagonal = MSC::bounding_box_diagonal(sample());
  for(std::size_t v = 0; v < 642; ++v)
    for(int a = 0; a < 3; ++a)
      MSC_CHECK(std::abs(decoded.frame(0)[3 * v + a] - sample().frame(0)[3 * v + a])
                <= diagonal / (std::ldexp(1.0, int(bits)) - 1) / 2 * (1 + 1e-12));
}

MSC_TEST_CASE("reference bits by rate: the rule's steps, and the encoder's choice beats 12 bits at low and high rates")
{
  // the rule: the fewest bits whose grid step (extent / (2^b - 1)) is at most step x F^(-1/4)
  const double box[6] = {0, 0, 0, 1, 0.5, 0.25}; // extent 1 on x
  using MSC::internal::reference_bits_for_residual_step;
  MSC_CHECK(reference_bits_for_residual_step(box, 2, 16, 2.0 / 255) == 8); // F^(-1/4) = 1/2: step 1/255
  MSC_CHECK(reference_bits_for_residual_step(box, 2, 16, 2.0 / 255 * (1 - 1e-9)) == 9);
  MSC_CHECK(reference_bits_for_residual_step(box, 2, 1, 1.0 / 1023) == 10);
  MSC_CHECK(reference_bits_for_residual_step(box, 2, 16, 10.0) == 4);   // coarse: the fewest
  MSC_CHECK(reference_bits_for_residual_step(box, 2, 16, 1e-12) == 24); // beyond the format: the most
  MSC_CHECK(reference_bits_for_residual_step(box, 2, 16, 0.0) == 4);    // every residual zero
  MSC_CHECK(reference_bits_for_residual_step(box, 2, 16, std::numeric_limits<double>::infinity()) == 4);
  const double point[3] = {1, 2, 3};
  MSC_CHECK(reference_bits_for_residual_step(point, 1, 16, 1e-6) == 4); // no extent

  // the encoder: at a low and a high rate the chosen precision differs from 12 and codes with
  // a smaller error at the same target than 12 bits given explicitly; given, 12 is kept; the
  // paper's scheme keeps 12; every stream decodes to what the encoder reported
  const MSC::Mesh_sequence seq = MSC::examples::make_sample_sequence(4, 60);
  const Surface_mesh sm = mesh_of<Surface_mesh>(seq);
  const std::vector<std::size_t> clusters = octant_clusters(seq);
  const auto base = MSC::parameters::vertex_cluster_map(CGAL::make_property_map(clusters));
  auto run = [&](const auto& np, double rate, unsigned& bits) {
    CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(sm, np.target_bpvf(rate));
    std::ostringstream os;
    const MSC::Mesh_sequence_encoding_statistics s = encoder.encode(seq, os);
    const CGAL::Mesh_sequence_decoder d(to_bytes(os.str()));
    bits = d.reference_quantization_bits();
    MSC_CHECK(MSC::kg_error(seq, d.decode()) == s.kg_error);
    MSC_CHECK(within_window(s.bpvf, rate));
    return s;
  };
  double minimum_at_12 = 0;
  for(double rate : {1.5, 12.0}) {
    unsigned chosen = 0, fixed = 0, paper = 0;
    const auto c = run(base, rate, chosen);
    const auto f = run(base.reference_quantization_bits(12u), rate, fixed);
    run(base.trajectory_basis(false), rate, paper);
    std::cout << "  " << rate << " bpvf: chosen " << chosen << " bits, KG " << c.kg_error << " %; 12 bits, KG "
              << f.kg_error << " %" << std::endl;
    MSC_CHECK(fixed == 12 && paper == 12);
    MSC_CHECK(rate < 6 ? chosen < 12 : chosen > 12);
    MSC_CHECK(c.rmse <= f.rmse);
    minimum_at_12 = f.minimum_bpvf;
  }
  // below the minimum rate at 12 bits, fewer bits still reach the target
  unsigned bits = 0;
  MSC_CHECK_THROWS(run(base.reference_quantization_bits(12u), 0.9 * minimum_at_12, bits), MSC::Invalid_input_error,
                   "minimum achievable rate");
  const auto low = run(base, 0.9 * minimum_at_12, bits);
  MSC_CHECK(bits < 12);
  std::cout << "  " << 0.9 * minimum_at_12 << " bpvf (0.9 x the minimum at 12 bits): " << bits << " bits, KG " << low.kg_error << " %" << std::endl;
}

MSC_TEST_CASE("rate control: the real size lands in [-3%, +1%] of the target over a sweep, KG decreasing")
{
  const MSC::Mesh_sequence seq = MSC::examples::make_sample_sequence(4, 60);
  const std::vector<std::size_t> clusters = octant_clusters(seq);
  double previous_kg = std::numeric_limits<double>::infinity();
  for(double target : {3.0, 4.0, 6.0, 8.0, 10.0, 12.0}) {
    MSC::Mesh_sequence_encoding_statistics s;
    const std::string bytes = encode_with(seq, clusters, target, &s);
    const double achieved = 8.0 * double(bytes.size()) / (double(seq.number_of_vertices()) * double(seq.number_of_frames()));
    const double kg = MSC::kg_error(seq, decode_string(bytes));
    std::cout << "  target " << target << ": " << achieved << " bpvf, KG " << kg << " %" << std::endl;
    MSC_CHECK(within_window(achieved, target));
    MSC_CHECK(kg < previous_kg);
    previous_kg = kg;
  }
}

MSC_TEST_CASE("a target below the side information's cost is refused, naming the minimum rate")
{
  // the lowest minimum: frame 0 at the fewest bits, which the encoder tries below the minimum at 12
  const Surface_mesh sm = mesh_of<Surface_mesh>(sample());
  const std::vector<std::size_t> clusters = octant_clusters(sample());
  CGAL::Mesh_sequence_encoder<Surface_mesh> fewest(
    sm, MSC::parameters::target_bpvf(8.0).vertex_cluster_map(CGAL::make_property_map(clusters)).reference_quantization_bits(4u));
  std::ostringstream os;
  const MSC::Mesh_sequence_encoding_statistics s = fewest.encode(sample(), os);
  MSC_CHECK(s.minimum_bpvf > 0.5 && s.minimum_bpvf < 8.0);
  MSC_CHECK_THROWS(encode_with(sample(), octant_clusters(sample()), 0.5 * s.minimum_bpvf), MSC::Invalid_input_error,
                   "minimum achievable rate");
  // Just above the minimum is feasible.
  MSC::Mesh_sequence_encoding_statistics t;
  encode_with(sample(), octant_clusters(sample()), 1.01 * s.minimum_bpvf, &t);
  MSC_CHECK(t.bpvf <= 1.01 * 1.01 * s.minimum_bpvf);
  MSC_CHECK(!t.rate_below_target && !s.rate_below_target);
  // A target above what the finest step can use is said so, with the rate written
  MSC::Mesh_sequence_encoding_statistics u;
  const std::string big = encode_with(sample(), octant_clusters(sample()), 1000.0, &u);
  std::cout << "  1000 bpvf asked: " << u.bpvf << " bpvf written" << std::endl;
  MSC_CHECK(u.rate_below_target && u.bpvf < 0.97 * 1000.0);
  MSC_CHECK(MSC::kg_error(sample(), decode_string(big)) == u.kg_error);
}

MSC_TEST_CASE("the caller's segmentation is the one coded, including degenerate clusters")
{
  std::vector<std::size_t> clusters = octant_clusters(sample());
  clusters[0] = 8;  // a one-vertex cluster
  clusters[1] = 9;  // another
  clusters[2] = 9;  // ... of two vertices (collinear)
  const std::string bytes = encode_with(sample(), clusters, 7.0);
  const CGAL::Mesh_sequence_decoder decoder(to_bytes(bytes));
  MSC_CHECK(decoder.number_of_clusters() == 10);
  const std::vector<std::uint32_t>& keys = decoder.key_vector();
  MSC_REQUIRE(keys.size() == clusters.size());
  bool same = true;
  for(std::size_t v = 0; v < keys.size(); ++v) same = same && keys[v] == clusters[v];
  MSC_CHECK(same);
  const double kg = MSC::kg_error(sample(), decoder.decode());
  MSC_CHECK(std::isfinite(kg) && kg < 2);
  // A single cluster works too (no adjacent cluster, no weight).
  const std::string one = encode_with(sample(), std::vector<std::size_t>(642, 0), 7.0);
  MSC_CHECK(CGAL::Mesh_sequence_decoder(to_bytes(one)).number_of_clusters() == 1);
  MSC_CHECK(MSC::kg_error(sample(), decode_string(one)) < 5);
}

MSC_TEST_CASE("Surface_mesh, Polyhedron_3 with another kernel, point ranges and frame meshes give the same stream")
{
  const MSC::Mesh_sequence& seq = sample();
  const std::vector<std::size_t> clusters = octant_clusters(seq);
  const std::string reference = encode_with(seq, clusters, 6.0);

  // Polyhedron_3 over Simple_cartesian<double>; its vertex index map is the insertion order.
  Polyhedron poly = mesh_of<Polyhedron>(seq);
  auto vim = CGAL::get_initialized_vertex_index_map(poly);
  std::vector<std::size_t> by_index = clusters;
  auto cmap = boost::make_function_property_map<boost::graph_traits<Polyhedron>::vertex_descriptor>(
    [&](boost::graph_traits<Polyhedron>::vertex_descriptor v) { return by_index[get(vim, v)]; });
  CGAL::Mesh_sequence_encoder<Polyhedron> encoder(
    poly, MSC::parameters::target_bpvf(6.0).vertex_cluster_map(cmap));
  std::ostringstream a;
  encoder.encode(seq, a);
  MSC_CHECK(a.str() == reference);

  // A range of point ranges (Simple_cartesian points).
  std::vector<std::vector<Cartesian::Point_3> > frames(seq.number_of_frames());
  for(std::size_t f = 0; f < frames.size(); ++f)
    for(std::size_t v = 0; v < seq.number_of_vertices(); ++v) frames[f].push_back(seq.point<Cartesian::Point_3>(f, v));
  std::ostringstream b;
  encoder.encode(frames, b);
  MSC_CHECK(b.str() == reference);

  // Frame meshes of the same connectivity, read through their vertex point maps.
  std::vector<Polyhedron> meshes;
  for(std::size_t f = 0; f < 5; ++f) {
    Polyhedron p = poly;
    std::size_t v = 0;
    for(auto vd : vertices(p)) put(CGAL::get(CGAL::vertex_point, p), vd, seq.point<Cartesian::Point_3>(f, v++));
    meshes.push_back(p);
  }
  std::ostringstream c;
  encoder.set_target_bpvf(20.0); // 5 frames: frame 0 weighs more per frame
  const auto s = encoder.encode_meshes(meshes, c);
  MSC_CHECK(s.number_of_frames == 5);
  const MSC::Mesh_sequence five = decode_string(c.str());
  MSC_CHECK(five.number_of_frames() == 5 && five.number_of_vertices() == 642);

  // The reference mesh decodes into a Polyhedron_3 and a Surface_mesh, vertex order kept.
  const CGAL::Mesh_sequence_decoder decoder(to_bytes(reference));
  const MSC::Mesh_sequence first = decoder.decode_frames(0, 1);
  Polyhedron out;
  decoder.decode_reference_mesh(out);
  MSC_REQUIRE(num_vertices(out) == 642 && num_faces(out) == seq.number_of_triangles());
  std::size_t i = 0;
  bool same = true;
  for(auto vd : vertices(out)) {
    const auto p = get(CGAL::vertex_point, out, vd);
    same = same && p.x() == first.frame(0)[3 * i] && p.y() == first.frame(0)[3 * i + 1] && p.z() == first.frame(0)[3 * i + 2];
    ++i;
  }
  MSC_CHECK(same);
  Surface_mesh sm_out;
  decoder.decode_reference_mesh(sm_out);
  MSC_CHECK(num_vertices(sm_out) == 642 && same_triangles(MSC::Mesh_sequence(sm_out).triangles(), seq.triangles()));
}

MSC_TEST_CASE("bad input: vertex count mismatch, NaN, zero or one frame, non-triangle mesh, bad parameters")
{
  const MSC::Mesh_sequence& seq = sample();
  const std::vector<std::size_t> clusters = octant_clusters(seq);
  const Surface_mesh sm = mesh_of<Surface_mesh>(seq);
  CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
    sm, MSC::parameters::target_bpvf(6.0).vertex_cluster_map(CGAL::make_property_map(clusters)));
  std::ostringstream os;
  // Frame size mismatch.
  const MSC::Mesh_sequence other = MSC::examples::make_sample_sequence(2, 3);
  MSC_CHECK_THROWS(encoder.encode(other, os), MSC::Invalid_input_error, "vertices");
  std::vector<std::vector<std::array<double, 3> > > frames(2, std::vector<std::array<double, 3> >(642, {{0, 0, 0}}));
  frames[1].pop_back();
  MSC_CHECK_THROWS(encoder.encode(frames, os), MSC::Invalid_input_error, "expected 642");
  // NaN.
  frames[1].push_back({{0, std::nan(""), 0}});
  MSC_CHECK_THROWS(encoder.encode(frames, os), MSC::Invalid_input_error, "non-finite");
  // Zero and one frame.
  MSC_CHECK_THROWS(encoder.encode(std::vector<std::vector<std::array<double, 3> > >(), os), MSC::Invalid_input_error,
                   "no frame");
  MSC::Mesh_sequence single(seq.number_of_vertices(), seq.triangles());
  single.append_frame(seq.frame(0));
  MSC_CHECK_THROWS(encoder.encode(single, os), MSC::Invalid_input_error, "single frame");
  // Coordinates near the float32 limit are coded (the codec is scale-invariant); finite
  // doubles whose bounding box overflows are refused.
  for(double big : {3e38, 1e300}) {
    MSC::Mesh_sequence huge(seq.number_of_vertices(), seq.triangles());
    for(std::size_t f = 0; f < 8; ++f) {
      std::vector<double> xyz(seq.frame(f), seq.frame(f) + 3 * 642);
      for(double& x : xyz) x *= big;
      huge.append_frame(static_cast<const double*>(xyz.data()));
    }
    CGAL::Mesh_sequence_encoder<Surface_mesh> rich(
      sm, MSC::parameters::target_bpvf(12.0).vertex_cluster_map(CGAL::make_property_map(clusters)));
    if(big < 1e39) {
      std::ostringstream out;
      rich.encode(huge, out);
      const MSC::Mesh_sequence back = decode_string(out.str());
      MSC_CHECK(MSC::rmse(huge, back) < 0.05 * MSC::bounding_box_diagonal(huge));
    } else {
      MSC_CHECK_THROWS(rich.encode(huge, os), MSC::Invalid_input_error, "too large");
    }
  }
  MSC_CHECK(os.str().empty()); // nothing written on error
  // Non-triangle mesh.
  Surface_mesh quad;
  auto v0 = quad.add_vertex(Epick::Point_3(0, 0, 0)), v1 = quad.add_vertex(Epick::Point_3(1, 0, 0));
  auto v2 = quad.add_vertex(Epick::Point_3(1, 1, 0)), v3 = quad.add_vertex(Epick::Point_3(0, 1, 0));
  quad.add_face(v0, v1, v2, v3);
  MSC_CHECK_THROWS(CGAL::Mesh_sequence_encoder<Surface_mesh>{quad}, MSC::Invalid_input_error, "not a triangle");
  // Parameters out of range.
  MSC_CHECK_THROWS((CGAL::Mesh_sequence_encoder<Surface_mesh>(sm, MSC::parameters::target_bpvf(-1.0))),
                   MSC::Invalid_input_error, "target rate");
  MSC_CHECK_THROWS((CGAL::Mesh_sequence_encoder<Surface_mesh>(sm, MSC::parameters::reference_quantization_bits(30u))),
                   MSC::Invalid_input_error, "[4, 24]");
  MSC_CHECK_THROWS((CGAL::Mesh_sequence_encoder<Surface_mesh>(sm, MSC::parameters::number_of_clusters(0u))),
                   MSC::Invalid_input_error, "number of clusters");
  std::vector<std::size_t> bad = clusters;
  bad[7] = 5000;
  MSC_CHECK_THROWS((CGAL::Mesh_sequence_encoder<Surface_mesh>(
                     sm, MSC::parameters::vertex_cluster_map(CGAL::make_property_map(bad)))),
                   MSC::Invalid_input_error, "cluster");
}

MSC_TEST_CASE("truncated, bit-flipped and garbage streams are rejected with Corrupted_stream_error")
{
  const std::string good = encode_with(sample(), octant_clusters(sample()), 5.0);
  auto decode_all = [](const std::vector<std::uint8_t>& bytes) {
    const CGAL::Mesh_sequence_decoder d(bytes);
    Polyhedron p;
    d.decode_reference_mesh(p);
    return d.decode();
  };
  MSC_REQUIRE(decode_all(to_bytes(good)).number_of_frames() == 48);
  // Every truncation fails (a few lengths near each boundary, and a spread of others).
  std::size_t failures = 0, tries = 0;
  for(std::size_t len = 0; len < good.size(); len += (len < 64 ? 1 : 97)) {
    ++tries;
    try { decode_all(to_bytes(good.substr(0, len))); }
    catch(const MSC::Corrupted_stream_error&) { ++failures; }
  }
  MSC_CHECK(failures == tries);
  MSC_CHECK_THROWS(decode_all(std::vector<std::uint8_t>()), MSC::Corrupted_stream_error, "truncated");
  MSC_CHECK_THROWS(decode_all(to_bytes("MSQX" + good.substr(4))), MSC::Corrupted_stream_error, "magic");
  std::string later = good;
  later[4] = 9;
  MSC_CHECK_THROWS(decode_all(to_bytes(later)), MSC::Corrupted_stream_error, "version");
  MSC_CHECK_THROWS(decode_all(to_bytes(good + "x")), MSC::Corrupted_stream_error, "unexpected bytes");
  // Every single-bit flip is caught (header or section CRC).
  failures = tries = 0;
  for(std::size_t i = 0; i < good.size(); i += (i < 200 ? 1 : 13)) {
    std::vector<std::uint8_t> b = to_bytes(good);
    b[i] ^= std::uint8_t(1u << (i % 8));
    ++tries;
    try { decode_all(b); }
    catch(const MSC::Corrupted_stream_error&) { ++failures; }
  }
  MSC_CHECK(failures == tries);
  // Garbage behind valid CRCs (the CRC recomputed after the damage): the section decoders
  // must fail cleanly or decode something, never crash or hang.
  const CGAL::Mesh_sequence_decoder ok(to_bytes(good));
  std::size_t offset = std::size_t(ok.sections()[0].bytes);
  std::size_t clean = 0, crc_errors = 0;
  for(const auto& s : ok.sections()) {
    if(s.name == "header") continue;
    for(int trial = 0; trial < 8; ++trial) {
      std::vector<std::uint8_t> b = to_bytes(good);
      // trials 0-3 damage the whole section, 4-7 only its second half (past the chunk index)
      for(std::size_t k = trial < 4 ? 0 : s.bytes / 2; k < s.bytes; k += 1 + trial * 7)
        b[offset + k] ^= std::uint8_t(0x5A + 17 * trial + k);
      msc_test::fix_stream_crcs(b); // header, section and chunk CRCs valid again
      try { decode_all(b); ++clean; }
      catch(const MSC::Corrupted_stream_error& e) {
        ++clean;
        if(std::string(e.what()).find("CRC") != std::string::npos) ++crc_errors;
      }
    }
    offset += s.bytes;
  }
  MSC_CHECK(clean == (ok.sections().size() - 1) * 8);
  MSC_CHECK(crc_errors == 0); // the damage reached the section decoders
}

MSC_TEST_CASE("random access: a frame reads only its own chunks, each checked by its own CRC")
{
  const std::string good = encode_with(sample(), octant_clusters(sample()), 5.0);
  std::vector<std::uint8_t> b = to_bytes(good);
  const MSC::internal::Stream_header h = MSC::internal::read_stream_header(b.data(), b.size(), b.size());
  const MSC::internal::Section_entry* s = h.find(MSC::internal::residuals_section);
  MSC_REQUIRE(s != nullptr);
  const MSC::internal::Residual_section_index ix = MSC::internal::read_residual_index(
    b.data() + s->offset, std::size_t(s->length), std::size_t(s->checked), 642, 47);
  MSC_REQUIRE(ix.chunks.number_of_chunks() >= 2);
  // Damage the last residual chunk: the frames of the other chunks still decode, the
  // damaged ones are reported by their chunk's CRC.
  const std::size_t last = ix.chunks.number_of_chunks() - 1;
  const std::size_t at = std::size_t(ix.chunks.data[last] - b.data()) + ix.chunks.size[last] / 2;
  b[at] ^= 0x10;
  const CGAL::Mesh_sequence_decoder damaged(b);
  const CGAL::Mesh_sequence_decoder intact(to_bytes(good));
  const MSC::Mesh_sequence part = damaged.decode_frames(1, 1 + ix.frames_per_chunk);
  const MSC::Mesh_sequence same = intact.decode_frames(1, 1 + ix.frames_per_chunk);
  MSC_CHECK(part.coordinates() == same.coordinates());
  MSC_CHECK_THROWS(damaged.decode_frames(47, 48), MSC::Corrupted_stream_error, "chunk");
  MSC_CHECK_THROWS(damaged.decode(), MSC::Corrupted_stream_error, "CRC mismatch");
}

MSC_TEST_CASE("hostile header counts are refused before anything is allocated from them")
{
  const std::vector<std::uint8_t> good = to_bytes(encode_with(sample(), octant_clusters(sample()), 5.0));
  // Rewrite the frame count F (the second varint of the header body) as 900,000 and make
  // every CRC valid again: the chunk indices then disagree with F.
  for(std::uint64_t frames : {std::uint64_t(900000), std::uint64_t(1) << 20}) {
    std::vector<std::uint8_t> body(good.begin() + 10, good.end());
    std::size_t p = 0;
    while(body[p] & 0x80) ++p; // V
    std::size_t q = ++p;
    while(body[q] & 0x80) ++q; // F
    std::vector<std::uint8_t> f;
    for(std::uint64_t v = frames; ; v >>= 7) {
      f.push_back(std::uint8_t((v & 0x7F) | (v >= 0x80 ? 0x80 : 0)));
      if(v < 0x80) break;
    }
    body.erase(body.begin() + std::ptrdiff_t(p), body.begin() + std::ptrdiff_t(q + 1));
    body.insert(body.begin() + std::ptrdiff_t(p), f.begin(), f.end());
    const std::size_t H = std::size_t(good[6]) | std::size_t(good[7]) << 8 | std::size_t(good[8]) << 16;
    const std::size_t H2 = H - (q + 1 - p) + f.size();
    std::vector<std::uint8_t> b(good.begin(), good.begin() + 10);
    b.insert(b.end(), body.begin(), body.end());
    for(int i = 0; i < 4; ++i) b[6 + i] = std::uint8_t(H2 >> (8 * i));
    MSC_REQUIRE(msc_test::fix_stream_crcs(b));
    const CGAL::Mesh_sequence_decoder d(b);
    MSC_CHECK(d.number_of_frames() == frames);
    MSC_CHECK_THROWS(d.decode_frames(frames - 1, frames), MSC::Corrupted_stream_error, "chunks");
  }
}

MSC_TEST_CASE("encoding is deterministic, and frame ranges decode as the slices of the whole")
{
  const std::string a = encode_with(sample(), octant_clusters(sample()), 6.0);
  const std::string b = encode_with(sample(), octant_clusters(sample()), 6.0);
  MSC_CHECK(a == b);
  const CGAL::Mesh_sequence_decoder decoder(to_bytes(a));
  MSC_CHECK(decoder.number_of_vertices() == 642 && decoder.number_of_frames() == 48 && decoder.number_of_clusters() == 8);
  MSC_CHECK(decoder.reference_quantization_bits() == 12 && decoder.side_information_quantization_bits() == 12);
  MSC_CHECK(decoder.residual_coder() == 3 && decoder.target_bpvf() == 6.0);
  const MSC::Mesh_sequence all = decoder.decode();
  for(std::size_t first : {0, 1, 17, 40})
    for(std::size_t last : {first + 1, std::min<std::size_t>(48, first + 9), std::size_t(48)}) {
      const MSC::Mesh_sequence part = decoder.decode_frames(first, last);
      MSC_REQUIRE(part.number_of_frames() == last - first);
      bool same = true;
      for(std::size_t f = first; f < last; ++f)
        same = same && std::equal(all.frame(f), all.frame(f) + 3 * 642, part.frame(f - first));
      MSC_CHECK(same);
    }
  MSC_CHECK_THROWS(decoder.decode_frames(5, 5), MSC::Invalid_input_error, "range");
  MSC_CHECK_THROWS(decoder.decode_frames(0, 49), MSC::Invalid_input_error, "range");
}

MSC_TEST_CASE("one decoder's const methods from several threads at once; copies share no mutable state")
{
  const std::string lossy = encode_with(sample(), octant_clusters(sample()), 6.0);
  const std::string lossless = encode_lossless(to_float32(sample()), octant_clusters(sample()));
  for(const std::string* stream : {&lossy, &lossless}) {
    const MSC::Mesh_sequence expected = CGAL::Mesh_sequence_decoder(to_bytes(*stream)).decode();
    const std::size_t V = expected.number_of_vertices(), F = expected.number_of_frames();
    // A fresh decoder: the threads race for the first use of every section.
    const CGAL::Mesh_sequence_decoder shared(to_bytes(*stream));
    const unsigned T = 6;
    std::vector<int> ok(T, 0);
    std::vector<std::thread> threads;
    for(unsigned t = 0; t < T; ++t)
      threads.emplace_back([&, t]() {
        bool same = true;
        std::vector<double> frame(3 * V);
        // every thread walks the frames in its own order, one call per frame
        for(std::size_t k = 0; k < F; ++k) {
          const std::size_t f = (k * (2 * t + 1) + 7 * t) % F;
          shared.decode_frames(f, f + 1, frame.data());
          same = same && std::equal(frame.begin(), frame.end(), expected.frame(f));
        }
        same = same && shared.key_vector().size() == V;
        ok[t] = same ? 1 : 0;
      });
    for(std::thread& th : threads) th.join();
    MSC_CHECK(std::count(ok.begin(), ok.end(), 1) == int(T));
    // A copy, made after the original decoded, decodes on its own; so does an assigned one.
    CGAL::Mesh_sequence_decoder copy(shared);
    CGAL::Mesh_sequence_decoder assigned(to_bytes(lossy));
    assigned = shared;
    MSC_CHECK(copy.number_of_frames() == F && assigned.lossless() == shared.lossless());
    const MSC::Mesh_sequence a = copy.decode_frames(F / 2, F), b = assigned.decode();
    MSC_CHECK(std::equal(a.coordinates().begin(), a.coordinates().end(), expected.frame(F / 2)));
    MSC_CHECK(b.coordinates() == expected.coordinates());
  }
}

MSC_TEST_CASE("lossless: float32 input decodes bit for bit, frame 0 included, edge values too, deterministic bytes")
{
  MSC::Mesh_sequence seq = to_float32(sample());
  const std::vector<std::size_t> clusters = octant_clusters(seq);
  MSC::Mesh_sequence_encoding_statistics s;
  const std::string a = encode_lossless(seq, clusters, &s); // a target of 0.01 bpvf is ignored
  MSC_CHECK(a == encode_lossless(seq, clusters));
  MSC_CHECK(s.bytes == a.size() && s.rate_control_iterations == 0);
  MSC_CHECK(a.size() < 12 * seq.number_of_vertices() * seq.number_of_frames()); // smaller than raw float32
  const CGAL::Mesh_sequence_decoder decoder(to_bytes(a));
  MSC_CHECK(decoder.lossless() && decoder.residual_coder() == 2 && decoder.residual_coder_name() == "lossless-float32");
  const MSC::Mesh_sequence decoded = decoder.decode();
  MSC_CHECK(same_float32_bits(seq, decoded));
  MSC_CHECK(same_triangles(decoded.triangles(), seq.triangles()));
  // Random access: a slice is the slice of the whole.
  const MSC::Mesh_sequence part = decoder.decode_frames(23, 25);
  MSC_CHECK(std::equal(part.frame(0), part.frame(0) + 6 * 642, decoded.frame(23)));

  // Edge values: -0, subnormals, the largest magnitudes, far from any prediction.
  std::vector<double> c = seq.coordinates();
  const std::size_t V = seq.number_of_vertices();
  auto at = [&](std::size_t f, std::size_t v, int axis) -> double& { return c[3 * (f * V + v) + std::size_t(axis)]; };
  at(0, 0, 0) = -0.0;
  at(0, 1, 1) = 0.0;
  at(3, 2, 2) = -0.0;
  at(4, 3, 0) = double(std::numeric_limits<float>::denorm_min());
  at(5, 4, 1) = -double(std::numeric_limits<float>::denorm_min());
  at(6, 5, 2) = double(std::numeric_limits<float>::min()) * 0.75f;
  at(9, 9, 0) = double(static_cast<float>(-7.25e-30));
  at(10, 10, 1) = double(static_cast<float>(1.0 + 1.0 / 1024));
  MSC::Mesh_sequence edge(V, seq.triangles());
  for(std::size_t f = 0; f < seq.number_of_frames(); ++f) edge.append_frame(c.data() + 3 * V * f);
  const std::string e = encode_lossless(edge, clusters);
  const MSC::Mesh_sequence edge_decoded = decode_string(e);
  MSC_CHECK(same_float32_bits(edge, edge_decoded));
  MSC_CHECK(std::signbit(edge_decoded.frame(0)[0]) && edge_decoded.frame(0)[0] == 0);
  MSC_CHECK(!std::signbit(edge_decoded.frame(0)[3 * 1 + 1]));

  // The largest differences (|d| near 2^32: -FLT_MAX predicted +FLT_MAX) through the chunk coder
  // itself, with predictions beyond the float range or NaN (clamped identically on both sides),
  // under every prediction mode of the second frame (whose temporal modes then carry infinite
  // and NaN residuals).
  {
    const MSC::internal::Vertex_adjacency adj(V, seq.triangles());
    const std::size_t N = 3 * V;
    const float big = std::numeric_limits<float>::max();
    std::vector<double> x(2 * N), p(2 * N), r(2 * N);
    for(std::size_t j = 0; j < N; ++j) {
      x[j] = seq.frame(1)[j];
      p[j] = seq.frame(2)[j];
      x[N + j] = seq.frame(3)[j];
      p[N + j] = seq.frame(4)[j];
    }
    x[0] = big; p[0] = -double(big);
    x[1] = -big; p[1] = 1e300;
    x[2] = -0.0; p[2] = std::numeric_limits<double>::quiet_NaN();
    x[3] = double(std::numeric_limits<float>::denorm_min()); p[3] = -double(big);
    x[4] = 0.0; p[4] = -0.0;
    x[N + 5] = -big; p[N + 5] = double(big);
    MSC_CHECK(MSC::internal::lossless_difference(x[0], p[0]) == 0xFEFFFFFFLL);
    MSC_CHECK(MSC::internal::lossless_difference(x[1], p[1]) == -0xFEFFFFFFLL);
    for(std::size_t j = 0; j < 2 * N; ++j) r[j] = x[j] - p[j];
    const std::vector<std::uint32_t> one_cluster(V, 0);
    for(unsigned mode = 0; mode < MSC::internal::lossless_modes; ++mode) {
      if(!MSC::internal::lossless_mode_available(mode, 1)) continue;
      MSC::internal::Lossless_plan plan;
      plan.frames_per_chunk = 2;
      plan.K = 1;
      plan.mode = {std::uint8_t(MSC::internal::lossless_motion), std::uint8_t(mode)};
      plan.reference = {0, 0};
      const std::vector<std::uint8_t> chunk =
        MSC::internal::encode_lossless_chunk(adj, one_cluster, plan, x.data(), p.data(), r.data(), V, 0, 2);
      MSC::internal::Lossless_chunk_decoder dec(adj, one_cluster, 1, chunk.data(), chunk.size(), V, 0, 2);
      dec.decode_next(p.data());
      dec.decode_next(p.data() + N);
      bool same = true;
      for(std::size_t j = 0; j < 2 * N; ++j) {
        const float back = dec.frame(j / N)[j % N], in = static_cast<float>(x[j]);
        same = same && std::memcmp(&back, &in, sizeof(float)) == 0;
      }
      MSC_CHECK(same);
    }
    // Hand-made chunks no encoder writes: a temporal mode at the chunk's first frame, a copy of
    // a frame before the chunk.
    {
      namespace MI = MSC::internal;
      auto lm = std::make_unique<MI::Lossless_models>();
      MI::Range_encoder enc;
      enc.encode_symbol(lm->mode[MI::lossless_modes], MI::lossless_temporal);
      const std::vector<std::uint8_t> bytes = enc.finish();
      MI::Lossless_chunk_decoder bad(adj, one_cluster, 1, bytes.data(), bytes.size(), V, 0, 1);
      MSC_CHECK_THROWS(bad.decode_next(p.data()), MSC::Corrupted_stream_error, "before its chunk");
    }
    {
      namespace MI = MSC::internal;
      auto lm = std::make_unique<MI::Lossless_models>();
      MI::Range_encoder enc;
      enc.encode_symbol(lm->mode[MI::lossless_modes], MI::lossless_motion);
      const std::vector<std::uint8_t> bl(N, 0);
      for(std::size_t v = 0; v < V; ++v)
        for(unsigned a = 0; a < 3; ++a) enc.encode_bit(lm->zero[MI::lossless_context(adj, bl.data(), nullptr, v, a)], 0);
      enc.encode_symbol(lm->mode[MI::lossless_motion], MI::lossless_copy);
      enc.encode_bit(lm->same_reference, 0);
      enc.encode_unsigned(lm->reference, 1); // offset 2 from frame 1
      const std::vector<std::uint8_t> bytes = enc.finish();
      MI::Lossless_chunk_decoder bad(adj, one_cluster, 1, bytes.data(), bytes.size(), V, 0, 2);
      bad.decode_next(p.data());
      MSC_CHECK(bad.decoded() == 1);
      MSC_CHECK_THROWS(bad.decode_next(p.data() + N), MSC::Corrupted_stream_error, "outside its chunk");
    }
    // A chunk longer than the decoder's limit is refused before any allocation.
    MSC_CHECK_THROWS(MSC::internal::Lossless_chunk_decoder(adj, one_cluster, 1, nullptr, 0, V, 0,
                                                           std::size_t(MSC::internal::max_lossless_chunk_coordinates / N + 1)),
                     MSC::Corrupted_stream_error, "limit");
  }

  // Double input that float32 cannot hold is refused in lossless mode, coded in lossy mode.
  MSC::Mesh_sequence doubles = sample();
  MSC_CHECK_THROWS(encode_lossless(doubles, clusters), MSC::Invalid_input_error, "float32");
  MSC_CHECK(!encode_with(doubles, clusters, 6.0).empty());

  // Corruption of a lossless stream is caught.
  for(std::size_t i = 40; i < a.size(); i += a.size() / 37) {
    std::string bad = a;
    bad[i] = char(bad[i] ^ 0x10);
    MSC_CHECK_THROWS(decode_string(bad), MSC::Corrupted_stream_error, "");
  }
}

MSC_TEST_CASE("lossless: a repeated cycle is found (copies of earlier frames), long chunks decode in any order")
{
  const MSC::Mesh_sequence base = to_float32(sample());
  const std::size_t V = base.number_of_vertices();
  // 24 frames, then the same 24 again (a looping animation) with one coordinate moved by one
  // float step per repeated frame.
  MSC::Mesh_sequence half(V, base.triangles()), cycle(V, base.triangles());
  for(std::size_t f = 0; f < 48; ++f) {
    std::vector<double> c(base.frame(f % 24), base.frame(f % 24) + 3 * V);
    if(f >= 24) c[3 * f] = double(std::nextafter(static_cast<float>(c[3 * f]), 1e9f));
    if(f < 24) half.append_frame(c.data());
    cycle.append_frame(c.data());
  }
  const std::vector<std::size_t> clusters = octant_clusters(base);
  const std::string h = encode_lossless(half, clusters), c = encode_lossless(cycle, clusters);
  std::cout << "  24 frames: " << h.size() << " bytes; twice: " << c.size() << " bytes" << std::endl;
  MSC_CHECK(c.size() < h.size() + h.size() / 10); // the second period costs less than a tenth of the first
  const CGAL::Mesh_sequence_decoder decoder(to_bytes(c));
  const MSC::Mesh_sequence all = decoder.decode();
  MSC_CHECK(same_float32_bits(cycle, all));
  // Random access backwards, within and across chunks: each frame as in the whole.
  bool same = true;
  for(std::size_t f = 48; f-- > 0;) {
    const MSC::Mesh_sequence part = decoder.decode_frames(f, f + 1);
    same = same && std::equal(part.frame(0), part.frame(0) + 3 * V, all.frame(f));
  }
  MSC_CHECK(same);
  const MSC::Mesh_sequence tail = CGAL::Mesh_sequence_decoder(to_bytes(c)).decode_frames(40, 48);
  MSC_CHECK(std::equal(tail.frame(0), tail.frame(0) + 8 * 3 * V, all.frame(40)));
}

MSC_TEST_CASE("trajectory_basis: the default stream has a residual basis (version 3), the paper's scheme none (version 2)")
{
  const Surface_mesh sm = mesh_of<Surface_mesh>(sample());
  const std::vector<std::size_t> clusters = octant_clusters(sample());
  double kg[2] = {0, 0};
  for(bool basis : {true, false}) {
    CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
      sm, MSC::parameters::target_bpvf(6.0).vertex_cluster_map(CGAL::make_property_map(clusters)).trajectory_basis(basis));
    std::ostringstream os;
    const MSC::Mesh_sequence_encoding_statistics s = encoder.encode(sample(), os);
    const CGAL::Mesh_sequence_decoder d(to_bytes(os.str()));
    MSC_CHECK(d.format_version() == (basis ? 4u : 2u) && d.has_trajectory_basis() == basis);
    MSC_CHECK(d.has_principal_axes() == basis); // the paper's scheme codes in the input's axes
    bool listed = false;
    for(const auto& x : d.sections()) listed = listed || x.name == "residual_basis";
    MSC_CHECK(listed == basis);
    MSC_CHECK(basis ? s.trajectory_basis_components > 0 : s.trajectory_basis_components == 0);
    const MSC::Mesh_sequence decoded = d.decode();
    MSC_CHECK(MSC::kg_error(sample(), decoded) == s.kg_error); // closed loop, basis included
    // random access through the basis: any frame alone is that frame of the whole
    for(std::size_t f : {std::size_t(47), std::size_t(1), std::size_t(20)}) {
      const MSC::Mesh_sequence one = d.decode_frames(f, f + 1);
      MSC_CHECK(std::equal(one.frame(0), one.frame(0) + 3 * 642, decoded.frame(f)));
    }
    kg[basis ? 0 : 1] = s.kg_error;
    std::cout << "  trajectory_basis(" << basis << "): " << s.bytes << " bytes, KG " << s.kg_error << " %, "
              << s.trajectory_basis_components << " basis trajectories" << std::endl;
  }
  MSC_CHECK(kg[0] < kg[1]); // the basis pays on the sample's smooth deformation
}

MSC_TEST_CASE("principal_axes: the axes turn with the input and ignore units and place; the stream codes in them, closed loop")
{
  namespace MI = MSC::internal;
  const MSC::Mesh_sequence& seq = sample();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const MI::Principal_axes a = MI::fit_principal_axes(seq);
  const MI::Principal_axes b = MI::fit_principal_axes(msc_test::transformed_sequence(seq, 1.0, Eigen::Vector3d::Zero(), R));
  const MI::Principal_axes c = MI::fit_principal_axes(msc_test::transformed_sequence(seq, 1e3, Eigen::Vector3d(1e5, -2e5, 3e4)));
  double turned = 0, moved = 0, identity = 0;
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j) {
      double ra = 0;
      for(int k = 0; k < 3; ++k) ra += R(i, k) * a(k, j);
      turned = (std::max)(turned, std::abs(ra - b(i, j)));
      moved = (std::max)(moved, std::abs(a(i, j) - c(i, j)));
      identity = (std::max)(identity, std::abs(a(i, j) - (i == j ? 1.0 : 0.0)));
    }
  std::cout << "  axes: rotated input " << turned << ", scaled and moved " << moved << " (max entry difference)" << std::endl;
  MSC_CHECK(turned < 1e-9 && moved < 1e-9);
  MSC_CHECK(identity > 0.1); // the sample's motion is not along its input axes
  // A static sequence takes frame 0's axes, by decreasing extent: a regular tetrahedron
  // stretched by 1, 2, 4 along x, y, z has axes z, y, x; unstretched (isotropic) it keeps the
  // input's axes.
  const std::vector<MSC::Mesh_sequence::Triangle> faces = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {0, 2, 3}};
  const double regular[12] = {1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1};
  double stretched[12];
  for(int i = 0; i < 12; ++i) stretched[i] = regular[i] * double(1 << (i % 3));
  MSC::Mesh_sequence still(4, faces), tetra(4, faces);
  still.append_frame(static_cast<const double*>(stretched));
  still.append_frame(static_cast<const double*>(stretched));
  const MI::Principal_axes s = MI::fit_principal_axes(still);
  MSC_CHECK(std::abs(std::abs(s(2, 0)) - 1) < 1e-12 && std::abs(std::abs(s(1, 1)) - 1) < 1e-12
            && std::abs(std::abs(s(0, 2)) - 1) < 1e-12);
  tetra.append_frame(regular);
  tetra.append_frame(regular);
  MSC_CHECK(MI::fit_principal_axes(tetra).quaternion() == (std::array<double, 4>{{1, 0, 0, 0}}));

  // Streams: principal axes (version 4) by default, the input's axes (version 3) on request;
  // both decode to what the encoder measured, frame by frame as a whole, frame 0 included.
  const Surface_mesh sm = mesh_of<Surface_mesh>(seq);
  const std::vector<std::size_t> clusters = octant_clusters(seq);
  for(bool axes : {true, false}) {
    CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
      sm, MSC::parameters::target_bpvf(6.0).vertex_cluster_map(CGAL::make_property_map(clusters)).principal_axes(axes));
    std::ostringstream os;
    const MSC::Mesh_sequence_encoding_statistics st = encoder.encode(seq, os);
    const CGAL::Mesh_sequence_decoder d(to_bytes(os.str()));
    MSC_CHECK(d.has_principal_axes() == axes && d.format_version() == (axes ? 4u : 3u));
    const MSC::Mesh_sequence decoded = d.decode();
    MSC_CHECK(MSC::kg_error(seq, decoded) == st.kg_error);
    for(std::size_t f : {std::size_t(0), std::size_t(31)}) {
      const MSC::Mesh_sequence one = d.decode_frames(f, f + 1);
      MSC_CHECK(std::equal(one.frame(0), one.frame(0) + 3 * 642, decoded.frame(f)));
    }
    Surface_mesh reference;
    d.decode_reference_mesh(reference);
    double off = 0;
    for(auto v : vertices(reference)) {
      const auto& p = reference.point(v);
      const std::size_t i = std::size_t(v);
      off = (std::max)(off, std::abs(p.x() - decoded.frame(0)[3 * i]) + std::abs(p.y() - decoded.frame(0)[3 * i + 1])
                                + std::abs(p.z() - decoded.frame(0)[3 * i + 2]));
    }
    MSC_CHECK(off == 0);
    std::cout << "  principal_axes(" << axes << "): " << st.bytes << " bytes, KG " << st.kg_error << " %" << std::endl;
  }
}

MSC_TEST_CASE("the default segmentation runs when no cluster map is given")
{
  const MSC::Mesh_sequence seq = MSC::examples::make_sample_sequence(3, 12);
  const Surface_mesh sm = mesh_of<Surface_mesh>(seq);
  CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
    sm, MSC::parameters::target_bpvf(8.0).number_of_clusters(7u));
  std::ostringstream os;
  std::vector<std::string> stages;
  const auto s = encoder.encode(seq, os);
  MSC_CHECK(s.number_of_clusters == 7);
  MSC_CHECK(CGAL::Mesh_sequence_decoder(to_bytes(os.str())).number_of_clusters() == 7);
  MSC_CHECK(within_window(s.bpvf, 8.0));
}

MSC_TEST_CASE("the encoder keeps no reference to its mesh: destroyed after construction, same stream")
{
  const MSC::Mesh_sequence seq = MSC::examples::make_sample_sequence(3, 12);
  const auto np = MSC::parameters::target_bpvf(8.0).number_of_clusters(7u);
  const Surface_mesh alive = mesh_of<Surface_mesh>(seq);
  const Polyhedron alive_poly = mesh_of<Polyhedron>(seq);
  std::ostringstream expected, expected_poly;
  CGAL::Mesh_sequence_encoder<Surface_mesh>(alive, np).encode(seq, expected);
  CGAL::Mesh_sequence_encoder<Polyhedron>(alive_poly, np).encode(seq, expected_poly);

  // Polyhedron_3: its descriptors are pointers into the mesh, so a kept reference would dangle.
  std::unique_ptr<CGAL::Mesh_sequence_encoder<Polyhedron> > poly_encoder;
  std::unique_ptr<CGAL::Mesh_sequence_encoder<Surface_mesh> > sm_encoder;
  {
    const Polyhedron poly = mesh_of<Polyhedron>(seq);
    poly_encoder.reset(new CGAL::Mesh_sequence_encoder<Polyhedron>(poly, np));
    Surface_mesh sm = mesh_of<Surface_mesh>(seq);
    sm_encoder.reset(new CGAL::Mesh_sequence_encoder<Surface_mesh>(sm, np));
    sm.clear(); // its storage is released before the mesh dies
  }
  std::ostringstream from_poly, from_sm;
  poly_encoder->encode(seq, from_poly);
  sm_encoder->encode(seq, from_sm);
  MSC_CHECK(from_sm.str() == expected.str());
  MSC_CHECK(from_poly.str() == expected_poly.str());
}

MSC_TEST_CASE("the segmentation's named parameters reach the encoder's segmentation")
{
  namespace MSCP = MSC::parameters;
  const MSC::Mesh_sequence seq = MSC::examples::make_sample_sequence(3, 12);
  const Surface_mesh sm = mesh_of<Surface_mesh>(seq);
  const auto knobs = MSCP::number_of_clusters(7u).number_of_intervals(8u).feature_prominence(0.3)
                       .number_of_refinement_steps(4u).concavity_smoothing(0.1).max_motion_iterations(2u);
  std::ostringstream by_encoder, by_caller;
  CGAL::Mesh_sequence_encoder<Surface_mesh>(sm, knobs.target_bpvf(8.0)).encode(seq, by_encoder);
  const CGAL::Reeb_graph_segmentation<Surface_mesh> segmentation(sm, knobs.animation_frames(std::cref(seq)));
  const std::vector<std::size_t>& labels = segmentation.cluster_of_vertex();
  auto cmap = boost::make_function_property_map<Surface_mesh::Vertex_index>(
    [&](Surface_mesh::Vertex_index v) { return labels[std::size_t(v)]; });
  CGAL::Mesh_sequence_encoder<Surface_mesh>(sm, MSCP::target_bpvf(8.0).vertex_cluster_map(cmap)).encode(seq, by_caller);
  MSC_CHECK(by_encoder.str() == by_caller.str());
  MSC_CHECK(segmentation.reeb_graph().number_of_initial_intervals() == 8);
}

MSC_TEST_CASE("quantization_rounding: the default given explicitly changes nothing, another value is used, bad ones refused")
{
  const MSC::Mesh_sequence& seq = sample();
  const Surface_mesh sm = mesh_of<Surface_mesh>(seq);
  const std::vector<std::size_t> clusters = octant_clusters(seq);
  auto encode = [&](double rounding, MSC::Mesh_sequence_encoding_statistics* stats) {
    CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
      sm, MSC::parameters::target_bpvf(6.0).vertex_cluster_map(CGAL::make_property_map(clusters)).quantization_rounding(rounding));
    std::ostringstream os;
    const MSC::Mesh_sequence_encoding_statistics s = encoder.encode(seq, os);
    if(stats) *stats = s;
    return os.str();
  };
  MSC::Mesh_sequence_encoding_statistics s04, s05;
  MSC_CHECK(encode(0.4, &s04) == encode_with(seq, clusters, 6.0));
  const std::string nearest = encode(0.5, &s05);
  MSC_CHECK(nearest != encode(0.4, nullptr));
  // both meet the rate, and each stream decodes to what its encoder reported
  MSC_CHECK(within_window(s05.bpvf, 6.0) && within_window(s04.bpvf, 6.0));
  MSC_CHECK(std::abs(MSC::kg_error(seq, decode_string(nearest)) - s05.kg_error) <= 1e-9 * s05.kg_error);
  for(double bad : {0.0, -0.1, 0.51, std::nan("")})
    MSC_CHECK_THROWS(encode(bad, nullptr), MSC::Invalid_input_error, "quantization_rounding");
}

MSC_TEST_CASE("the stream does not depend on number_of_threads, lossy (default segmentation) and lossless")
{
  const MSC::Mesh_sequence& seq = sample(); // 48 frames of 642 vertices: several residual chunks
  const Surface_mesh sm = mesh_of<Surface_mesh>(seq);
  auto encode = [&](const auto& np, const MSC::Mesh_sequence& frames) {
    CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(sm, np);
    std::ostringstream os;
    encoder.encode(frames, os);
    return os.str();
  };
  const std::string lossy1 = encode(MSC::parameters::number_of_threads(1u).target_bpvf(6.0).number_of_clusters(8u), seq);
  const std::string lossy3 = encode(MSC::parameters::target_bpvf(6.0).number_of_clusters(8u).number_of_threads(3u), seq);
  MSC_CHECK(!lossy1.empty() && lossy1 == lossy3);
  // a chain started by CGAL's parameters, ours appended with the two-argument form
  const std::string lossy_cgal = encode(
    MSC::parameters::number_of_threads(
      2u, MSC::parameters::target_bpvf(6.0, MSC::parameters::number_of_clusters(8u, CGAL::parameters::vertex_point_map(
                                                                                      get(CGAL::vertex_point, sm))))),
    seq);
  MSC_CHECK(lossy_cgal == lossy1);

  const MSC::Mesh_sequence f32 = to_float32(seq);
  const std::vector<std::size_t> clusters = octant_clusters(seq);
  const auto cluster_map = CGAL::make_property_map(clusters);
  const std::string lossless1 = encode(MSC::parameters::lossless(true).vertex_cluster_map(cluster_map).number_of_threads(1u), f32);
  const std::string lossless3 = encode(MSC::parameters::number_of_threads(3u).lossless(true).vertex_cluster_map(cluster_map), f32);
  MSC_CHECK(!lossless1.empty() && lossless1 == lossless3);
}

MSC_TEST_CASE("invariance: units 1e-6 to 1e6, offsets of 1e1 to 1e4 diagonals and a rotation code the same")
{
  const MSC::Mesh_sequence seq = MSC::examples::make_sample_sequence(3, 12);
  std::vector<int> scales;
  for(int k = -6; k <= 6; ++k) scales.push_back(k);
  check_codec_invariance("sample", seq, {6.0, 10.0}, 7, scales, {1e1, 1e2, 1e3, 1e4}, true);
}

// ------------------------------------------------------------------- shared data

// A receiver that already has the mesh (issue 13): streams without the connectivity.
namespace {

bool same_coordinates(const MSC::Mesh_sequence& a, const MSC::Mesh_sequence& b)
{
  return a.coordinates().size() == b.coordinates().size()
         && std::memcmp(a.coordinates().data(), b.coordinates().data(), a.coordinates().size() * sizeof(double)) == 0;
}

// The triangles of `seq` in another order (reversed), each rotated (by its index mod 3).
std::vector<MSC::Mesh_sequence::Triangle> shuffled_triangles(const MSC::Mesh_sequence& seq)
{
  std::vector<MSC::Mesh_sequence::Triangle> t(seq.triangles().rbegin(), seq.triangles().rend());
  for(std::size_t i = 0; i < t.size(); ++i)
    for(std::size_t r = 0; r < i % 3; ++r) t[i] = {{t[i][1], t[i][2], t[i][0]}};
  return t;
}

std::size_t section_size(const CGAL::Mesh_sequence_decoder& d, const std::string& name)
{
  for(const auto& s : d.sections())
    if(s.name == name) return s.bytes;
  return 0;
}

// Two components (a tetrahedron, a strip of two triangles) and an isolated vertex, moving.
MSC::Mesh_sequence small_two_component_sequence()
{
  MSC::Mesh_sequence seq(9, {{{0, 1, 2}}, {{0, 3, 1}}, {{1, 3, 2}}, {{0, 2, 3}}, {{4, 5, 6}}, {{5, 7, 6}}});
  for(std::size_t f = 0; f < 6; ++f) {
    const double s = 0.1 * double(f), c = std::cos(s), n = std::sin(s);
    std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 3, 0, 0, 4, 0, 0, 3, 1, 0, 4, 1, 0, -2, -2, -2};
    for(std::size_t v = 0; v < 9; ++v) {
      const double x = xyz[3 * v], y = xyz[3 * v + 1];
      xyz[3 * v] = c * x - n * y + s;
      xyz[3 * v + 1] = n * x + c * y + (v >= 4 ? s * s : 0);
    }
    seq.append_frame(xyz.data());
  }
  return seq;
}

Surface_mesh surface_mesh_with_isolated_vertices(const MSC::Mesh_sequence& seq)
{
  Surface_mesh sm;
  std::vector<Surface_mesh::Vertex_index> vs;
  for(std::size_t v = 0; v < seq.number_of_vertices(); ++v) vs.push_back(sm.add_vertex(seq.point<Epick::Point_3>(0, v)));
  for(const auto& t : seq.triangles()) sm.add_face(vs[t[0]], vs[t[1]], vs[t[2]]);
  return sm;
}

} // namespace

MSC_TEST_CASE("no connectivity: smaller stream, decodes with the receiver's mesh as the encoder reconstructed, any triangle order")
{
  const MSC::Mesh_sequence& seq = sample();
  MSC::Mesh_sequence_encoding_statistics full_stats, stats;
  const std::string full = encode_with(seq, octant_clusters(seq), 5.0, &full_stats);
  const std::string bytes = encode_with(seq, octant_clusters(seq), 5.0, &stats, true);
  MSC_CHECK(within_window(stats.bpvf, 5.0));
  const CGAL::Mesh_sequence_decoder f(to_bytes(full));
  CGAL::Mesh_sequence_decoder d(to_bytes(bytes));
  MSC_CHECK(f.has_connectivity() && f.knows_connectivity() && !d.has_connectivity() && !d.knows_connectivity());
  // At the same rate the residuals get what the connectivity cost; the reference section shrinks.
  const std::size_t full_reference = section_size(f, "reference_mesh"), reference = section_size(d, "reference_mesh");
  std::cout << "  sample at 5 bpvf: reference_mesh " << full_reference << " -> " << reference << " bytes" << std::endl;
  MSC_CHECK(reference + 300 < full_reference);
  MSC_CHECK(stats.bpvf_without_frame0 > full_stats.bpvf_without_frame0);
  // Nothing decodes before the mesh is given; the message names the missing step.
  MSC_CHECK_THROWS(d.decode(), MSC::Invalid_input_error, "set_reference_connectivity()");
  MSC_CHECK_THROWS(d.key_vector(), MSC::Invalid_input_error, "without its connectivity");
  Polyhedron p;
  MSC_CHECK_THROWS(d.decode_reference_mesh(p), MSC::Invalid_input_error, "set_reference_connectivity()");
  // The stored hash is the full stream's connectivity's.
  MSC_CHECK(d.connectivity_hash() == f.connectivity_hash());

  d.set_reference_connectivity(seq.triangles());
  MSC_CHECK(d.knows_connectivity());
  const MSC::Mesh_sequence decoded = d.decode();
  MSC_CHECK(decoded.triangles() == seq.triangles());
  MSC_CHECK(MSC::kg_error(seq, decoded) == stats.kg_error); // the encoder's reconstruction, exactly
  MSC_CHECK(MSC::rmse(seq, decoded) == stats.rmse);
  // Frame 0 is the same quantized geometry in both modes.
  const MSC::Mesh_sequence full_decoded = decode_string(full);
  MSC_CHECK(std::memcmp(decoded.frame(0), full_decoded.frame(0), 3 * seq.number_of_vertices() * sizeof(double)) == 0);
  d.decode_reference_mesh(p);
  MSC_CHECK(num_vertices(p) == seq.number_of_vertices() && num_faces(p) == seq.number_of_triangles());

  // Any order and first vertex of the triangles, a Surface_mesh or a Polyhedron: the same frames.
  CGAL::Mesh_sequence_decoder d2(to_bytes(bytes));
  d2.set_reference_connectivity(shuffled_triangles(seq));
  MSC_CHECK(same_coordinates(d2.decode(), decoded));
  MSC_CHECK(d2.decode().triangles() == shuffled_triangles(seq));
  CGAL::Mesh_sequence_decoder d3(to_bytes(bytes));
  d3.set_reference_connectivity(mesh_of<Surface_mesh>(seq));
  MSC_CHECK(same_coordinates(d3.decode(), decoded));
  CGAL::Mesh_sequence_decoder d4(to_bytes(bytes));
  d4.set_reference_connectivity(mesh_of<Polyhedron>(seq));
  MSC_CHECK(same_coordinates(d4.decode_frames(40, 48), d.decode_frames(40, 48)));
  // A copy keeps the connectivity given.
  const CGAL::Mesh_sequence_decoder copy(d);
  MSC_CHECK(same_coordinates(copy.decode(), decoded));
  CGAL::Mesh_sequence_decoder assigned(to_bytes(full));
  assigned = d;
  MSC_CHECK(!assigned.has_connectivity() && same_coordinates(assigned.decode(), decoded));

  // Lossless without the connectivity: bit for bit.
  const MSC::Mesh_sequence s32 = to_float32(seq);
  const std::string lossless = encode_lossless(s32, octant_clusters(seq), nullptr, true);
  MSC_CHECK(lossless.size() < encode_lossless(s32, octant_clusters(seq)).size());
  CGAL::Mesh_sequence_decoder l(to_bytes(lossless));
  MSC_CHECK(l.lossless() && !l.has_connectivity());
  l.set_reference_connectivity(shuffled_triangles(seq));
  MSC_CHECK(same_float32_bits(l.decode(), s32));
}

MSC_TEST_CASE("no connectivity: another connectivity is refused (a triangle flipped, an index changed, counts), clear errors")
{
  const MSC::Mesh_sequence& seq = sample();
  const std::string bytes = encode_with(seq, octant_clusters(seq), 5.0, nullptr, true);
  CGAL::Mesh_sequence_decoder d(to_bytes(bytes));
  auto t = seq.triangles();
  std::swap(t[17][1], t[17][2]); // flipped
  MSC_CHECK_THROWS(d.set_reference_connectivity(t), MSC::Invalid_input_error, "is not the one the stream was encoded with");
  t = seq.triangles();
  for(std::size_t v = 0; v < seq.number_of_vertices(); ++v) // one index changed, to a vertex not in the triangle
    if(v != t[5][0] && v != t[5][1] && v != t[5][2]) { t[5][0] = v; break; }
  MSC_CHECK_THROWS(d.set_reference_connectivity(t), MSC::Invalid_input_error, "hash");
  t = seq.triangles();
  t.pop_back();
  MSC_CHECK_THROWS(d.set_reference_connectivity(t), MSC::Invalid_input_error, "1279 triangles, the stream was encoded with 1280");
  t = seq.triangles();
  t.push_back(t.front());
  MSC_CHECK_THROWS(d.set_reference_connectivity(t), MSC::Invalid_input_error, "1281 triangles");
  t = seq.triangles();
  t[3][2] = seq.number_of_vertices();
  MSC_CHECK_THROWS(d.set_reference_connectivity(t), MSC::Invalid_input_error, "outside the stream's 642 vertices");
  t = seq.triangles();
  t[3][2] = t[3][0];
  MSC_CHECK_THROWS(d.set_reference_connectivity(t), MSC::Invalid_input_error, "repeats a vertex");
  // Vertex order: the same mesh with two vertices swapped.
  t = seq.triangles();
  for(auto& x : t)
    for(std::size_t& v : x) v = v == 0 ? 1 : (v == 1 ? 0 : v);
  MSC_CHECK_THROWS(d.set_reference_connectivity(t), MSC::Invalid_input_error, "hash");
  Surface_mesh sm = mesh_of<Surface_mesh>(seq);
  sm.add_vertex(Epick::Point_3(0, 0, 0));
  MSC_CHECK_THROWS(d.set_reference_connectivity(sm), MSC::Invalid_input_error, "643 vertices, the stream was encoded with 642");
  // Refused connectivities left the decoder waiting for the right one.
  MSC_CHECK_THROWS(d.decode_frames(1, 2), MSC::Invalid_input_error, "set_reference_connectivity()");
  // A stream with its connectivity takes none.
  CGAL::Mesh_sequence_decoder f(to_bytes(encode_with(seq, octant_clusters(seq), 5.0)));
  MSC_CHECK_THROWS(f.set_reference_connectivity(seq.triangles()), MSC::Invalid_input_error, "carries its own connectivity");

  // A damaged hash: the section CRC catches it, and behind a valid CRC the hash check does.
  const CGAL::Mesh_sequence_decoder ok(to_bytes(bytes));
  const std::size_t hash_at = ok.sections()[0].bytes; // the reference section starts with the hash
  std::vector<std::uint8_t> b = to_bytes(bytes);
  b[hash_at + 3] ^= 0x10;
  CGAL::Mesh_sequence_decoder damaged(b);
  MSC_CHECK_THROWS(damaged.set_reference_connectivity(seq.triangles()), MSC::Corrupted_stream_error, "CRC mismatch");
  msc_test::fix_stream_crcs(b);
  CGAL::Mesh_sequence_decoder forged(b);
  MSC_CHECK_THROWS(forged.set_reference_connectivity(seq.triangles()), MSC::Invalid_input_error, "hash");
  // Damaged geometry behind valid CRCs fails cleanly or decodes something; truncations and bit flips are caught.
  for(int trial = 0; trial < 8; ++trial) {
    std::vector<std::uint8_t> g = to_bytes(bytes);
    for(std::size_t k = 8 + 49 * (trial % 2); k < ok.sections()[1].bytes; k += 1 + trial * 5) g[hash_at + k] ^= std::uint8_t(0x3C + 11 * trial + k);
    msc_test::fix_stream_crcs(g);
    try {
      CGAL::Mesh_sequence_decoder x(g);
      x.set_reference_connectivity(seq.triangles());
      (void)x.decode();
    } catch(const MSC::Corrupted_stream_error&) {
    }
  }
  std::size_t failures = 0, tries = 0;
  for(std::size_t i = 0; i < bytes.size(); i += (i < 300 ? 1 : 37)) {
    std::vector<std::uint8_t> x = to_bytes(bytes);
    x[i] ^= std::uint8_t(1u << (i % 8));
    ++tries;
    try {
      CGAL::Mesh_sequence_decoder y(x);
      if(y.has_connectivity()) continue; // not reached: the header CRC
      y.set_reference_connectivity(seq.triangles());
      (void)y.decode();
    } catch(const MSC::Corrupted_stream_error&) { ++failures; }
  }
  MSC_CHECK(failures == tries);
}

MSC_TEST_CASE("no connectivity: a small mesh of two components and an isolated vertex, both modes, lossy and lossless")
{
  const MSC::Mesh_sequence seq = small_two_component_sequence();
  const Surface_mesh sm = surface_mesh_with_isolated_vertices(seq);
  const std::vector<std::size_t> clusters = {0, 0, 0, 0, 1, 1, 1, 1, 0};
  for(bool omit : {false, true}) {
    std::ostringstream os;
    CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
      sm, MSC::parameters::target_bpvf(300).vertex_cluster_map(CGAL::make_property_map(clusters)).omit_connectivity(omit));
    MSC_CHECK(encoder.omit_connectivity() == omit);
    const MSC::Mesh_sequence_encoding_statistics stats = encoder.encode(seq, os);
    CGAL::Mesh_sequence_decoder d(to_bytes(os.str()));
    MSC_CHECK(d.has_connectivity() == !omit);
    if(omit) d.set_reference_connectivity(sm);
    const MSC::Mesh_sequence decoded = d.decode();
    MSC_CHECK(MSC::rmse(seq, decoded) == stats.rmse);
    MSC_CHECK(same_triangles(decoded.triangles(), seq.triangles()));
    std::cout << "  small mesh, " << (omit ? "without" : "with") << " connectivity: " << os.str().size() << " bytes, RMSE "
              << stats.rmse << std::endl;
    std::ostringstream ls;
    CGAL::Mesh_sequence_encoder<Surface_mesh>(
      sm, MSC::parameters::lossless(true).vertex_cluster_map(CGAL::make_property_map(clusters)).omit_connectivity(omit))
      .encode(to_float32(seq), ls);
    CGAL::Mesh_sequence_decoder l(to_bytes(ls.str()));
    if(omit) l.set_reference_connectivity(shuffled_triangles(seq));
    MSC_CHECK(same_float32_bits(l.decode(), to_float32(seq)));
  }
}

// Quality targets (issue 18). The largest distance between a vertex of `decoded` and of
// `original`, the decoded coordinates taken as they are and rounded to float32 (the larger),
// computed here from the decoded frames, independently of the encoder.
double measured_max_error(const MSC::Mesh_sequence& original, const MSC::Mesh_sequence& decoded)
{
  double worst = 0;
  for(std::size_t i = 0; i < original.coordinates().size(); i += 3) {
    double d = 0, f = 0;
    for(std::size_t k = 0; k < 3; ++k) {
      const double a = original.coordinates()[i + k], b = decoded.coordinates()[i + k];
      d += (a - b) * (a - b);
      f += (a - double(static_cast<float>(b))) * (a - double(static_cast<float>(b)));
    }
    worst = std::max(worst, std::sqrt(std::max(d, f)));
  }
  return worst;
}

// Encodes `seq` within `bound` (mesh units), with the octant clusters or the default
// segmentation; checks the bound on the whole decode, on frame ranges and single frames, and
// that the encoder's and the stream's figures are the decoded ones.
void check_max_error_kept(const std::string& what, const MSC::Mesh_sequence& seq, double bound, bool default_segmentation)
{
  const Surface_mesh sm = mesh_of<Surface_mesh>(seq);
  const std::vector<std::size_t> clusters = octant_clusters(seq);
  std::ostringstream os;
  MSC::Mesh_sequence_encoding_statistics s;
  if(default_segmentation) {
    CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(sm, MSC::parameters::max_vertex_error(bound));
    s = encoder.encode(seq, os);
  } else {
    CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
      sm, MSC::parameters::max_vertex_error(bound).vertex_cluster_map(CGAL::make_property_map(clusters)));
    s = encoder.encode(seq, os);
  }
  const CGAL::Mesh_sequence_decoder decoder(to_bytes(os.str()));
  const MSC::Mesh_sequence all = decoder.decode();
  const double measured = measured_max_error(seq, all);
  std::cout << "  " << what << ": bound " << bound << ", measured " << measured << " (" << measured / bound << " of it), "
            << s.bpvf << " bpvf" << (s.lossless_fallback ? ", lossless" : "") << std::endl;
  MSC_CHECK(measured <= bound);
  MSC_CHECK(s.max_vertex_error == measured);
  MSC_CHECK(s.target.kind == MSC::Encoding_target_kind::max_vertex_error && s.target.target == bound);
  const MSC::Encoding_target stored = decoder.encoding_target();
  MSC_CHECK(stored.kind == MSC::Encoding_target_kind::max_vertex_error);
  MSC_CHECK(stored.target == bound && stored.achieved == measured);
  MSC_CHECK(decoder.format_version() == 5 && decoder.target_bpvf() == 0);
  const std::size_t F = seq.number_of_frames(), V = seq.number_of_vertices();
  for(std::size_t first : {std::size_t(0), std::size_t(1), F / 3, F - 2})
    for(std::size_t last : {first + 1, std::min(F, first + 5)}) {
      const MSC::Mesh_sequence part = decoder.decode_frames(first, last);
      MSC::Mesh_sequence original(V, seq.triangles());
      for(std::size_t f = first; f < last; ++f) original.append_frame(seq.frame(f));
      MSC_CHECK(measured_max_error(original, part) <= bound);
    }
}

// `seq` with frames edited by `edit(frame index, xyz)`.
template <typename Edit>
MSC::Mesh_sequence edited(const MSC::Mesh_sequence& seq, const Edit& edit)
{
  MSC::Mesh_sequence out(seq.number_of_vertices(), seq.triangles());
  std::vector<double> xyz(3 * seq.number_of_vertices());
  for(std::size_t f = 0; f < seq.number_of_frames(); ++f) {
    std::copy(seq.frame(f), seq.frame(f) + xyz.size(), xyz.begin());
    edit(f, xyz);
    for(double& c : xyz) c = double(static_cast<float>(c)); // as a PC2 file holds them
    out.append_frame(static_cast<const double*>(xyz.data()));
  }
  return out;
}

// "Encode succeeded => decode succeeds and meets the reported error", over sequences made to
// break the encoder: extreme magnitudes, outliers, collapsed frames, scale-from-zero, tiny and
// huge scales, static frames, denormals; at rate, KG and maximum-error targets and lossless.
// The reference mesh is frame 0, as a command-line user gives it (a single point, some times).
MSC_TEST_CASE("reliability: every stream the encoder writes decodes and meets its reported error, adversarial inputs")
{
  const MSC::Mesh_sequence& base = sample();
  const std::size_t V = base.number_of_vertices(), F = 10;
  const double fmax = double(std::numeric_limits<float>::max()), tiny = double(std::numeric_limits<float>::denorm_min());
  typedef std::function<double(std::size_t, std::size_t, int, double)> Generator; // (frame, vertex, axis, x)
  const std::vector<std::pair<const char*, Generator> > inputs = {
    {"plain", [](std::size_t, std::size_t, int, double x) { return x; }},
    {"static", [&](std::size_t, std::size_t v, int a, double) { return base.frame(0)[3 * v + std::size_t(a)]; }},
    {"one outlier vertex", [](std::size_t, std::size_t v, int, double x) { return v == 7 ? 1e30 : x; }},
    {"one outlier moving", [](std::size_t f, std::size_t v, int, double x) { return v == 7 ? 1e30 * double(f) : x; }},
    {"a frame collapsed to a point", [](std::size_t f, std::size_t, int, double x) { return f == 3 ? 0.5 : x; }},
    {"frame 0 a point", [](std::size_t f, std::size_t, int, double x) { return f == 0 ? 0.25 : x; }},
    {"scale from zero", [](std::size_t f, std::size_t, int, double x) { return x * double(f) / 9.0; }},
    {"frame 0 scaled by 1e-6", [](std::size_t f, std::size_t, int, double x) { return f == 0 ? 1e-6 * x : x; }},
    {"scale 1e-30", [](std::size_t, std::size_t, int, double x) { return 1e-30 * x; }},
    {"scale 1e30", [](std::size_t, std::size_t, int, double x) { return 1e30 * x; }},
    {"spanning +-FLT_MAX", [&](std::size_t f, std::size_t, int, double x) {
       return (std::max)(-fmax, (std::min)(fmax, x * fmax * (1 - 0.01 * double(f))));
     }},
    {"a vertex at exactly +-FLT_MAX", [&](std::size_t f, std::size_t v, int a, double x) {
       return v == 0 && a == 0 ? (f % 2 ? fmax : -fmax) : x;
     }},
    {"denormals", [&](std::size_t f, std::size_t, int, double x) { return tiny * std::floor(8 * x + double(f)); }},
    {"all zero", [](std::size_t, std::size_t, int, double) { return 0.0; }},
  };
  enum Mode { low_rate, high_rate, kg, relative_bound, absolute_bound, lossless };
  const char* mode_name[] = {"4 bpvf", "20 bpvf", "KG 0.5 %", "max error 1e-3 of the diagonal", "max error 1e-3 of the extent", "lossless"};
  std::size_t streams = 0;
  for(const auto& input : inputs) {
    MSC::Mesh_sequence seq(V, base.triangles());
    std::vector<double> frame(3 * V);
    double extent = 0;
    for(std::size_t f = 0; f < F; ++f) {
      for(std::size_t j = 0; j < 3 * V; ++j) {
        frame[j] = double(static_cast<float>(input.second(f, j / 3, int(j % 3), base.frame(f)[j])));
        extent = (std::max)(extent, std::abs(frame[j]));
      }
      seq.append_frame(static_cast<const double*>(frame.data()));
    }
    const bool point_frame0 = !(MSC::bounding_box_diagonal(seq, 0) > 0);
    const Surface_mesh sm = mesh_of<Surface_mesh>(seq);
    for(int mode = low_rate; mode <= lossless; ++mode) {
      const std::string what = std::string(input.first) + ", " + mode_name[mode];
      std::string bytes;
      MSC::Mesh_sequence_encoding_statistics s;
      try {
        CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
          sm, MSC::parameters::number_of_clusters(6).lossless(mode == lossless));
        encoder.set_target_bpvf(mode == high_rate ? 20 : 4);
        if(mode == kg) encoder.set_target_kg_error(0.5);
        if(mode == relative_bound) encoder.set_relative_max_vertex_error(1e-3);
        if(mode == absolute_bound) encoder.set_max_vertex_error(extent > 0 ? 1e-3 * extent : 1e-30);
        std::ostringstream os;
        s = encoder.encode(seq, os);
        bytes = os.str();
      } catch(const MSC::Invalid_input_error& e) {
        // the refusals that are the caller's: a rate below the minimum, a relative bound or a KG
        // target that the input leaves undefined; never lossless, never a bound, never 20 bpvf
        const std::string m = e.what();
        const bool expected = (mode == low_rate && m.find("below the minimum achievable rate") != std::string::npos)
                              || (mode == relative_bound && point_frame0)
                              || (mode == kg && m.find("KG error is undefined") != std::string::npos);
        if(!expected) std::cerr << "  " << what << ": refused: " << m << std::endl;
        MSC_CHECK(expected);
        continue;
      }
      ++streams;
      MSC::Mesh_sequence decoded;
      try {
        decoded = decode_string(bytes);
      } catch(const std::exception& e) {
        std::cerr << "  " << what << ": the stream does not decode: " << e.what() << std::endl;
        MSC_CHECK(false);
        continue;
      }
      bool finite = decoded.number_of_frames() == F;
      for(double y : decoded.coordinates()) finite = finite && std::isfinite(static_cast<float>(y));
      if(!finite) std::cerr << "  " << what << ": decoded positions outside the float32 range" << std::endl;
      MSC_CHECK(finite);
      if(!finite) continue;
      const double err = MSC::max_vertex_error(seq, decoded);
      if(!(err <= s.max_vertex_error * (1 + 1e-12)))
        std::cerr << "  " << what << ": max vertex error " << err << ", reported " << s.max_vertex_error << std::endl;
      MSC_CHECK(err <= s.max_vertex_error * (1 + 1e-12));
      if(mode == lossless || s.lossless_fallback) MSC_CHECK(same_float32_bits(seq, decoded));
      if(mode == relative_bound || mode == absolute_bound) MSC_CHECK(err <= s.target.target);
      if(mode == kg) MSC_CHECK(s.kg_error <= 0.5);
      if(!s.lossless_fallback && mode != lossless && extent > 0) {
        const double decoded_kg = MSC::kg_error(seq, decoded);
        MSC_CHECK(std::abs(decoded_kg - s.kg_error) <= 1e-9 * (std::max)(1.0, decoded_kg));
      }
    }
  }
  MSC_CHECK(streams >= 70); // most of the 84 encodings write a stream
}

MSC_TEST_CASE("quality targets: max_vertex_error holds for every vertex of every frame, whatever the motion")
{
  const MSC::Mesh_sequence base = to_float32(sample());
  const double diagonal = MSC::bounding_box_diagonal(base, 0);
  const std::size_t V = base.number_of_vertices();
  const MSC::Mesh_sequence outlier = edited(base, [&](std::size_t f, std::vector<double>& x) {
    if(f == 10) x[3 * 17] += 100 * diagonal;
  });
  const MSC::Mesh_sequence jump = edited(base, [&](std::size_t f, std::vector<double>& x) {
    if(f >= 20) for(std::size_t i = 0; i < x.size(); i += 3) x[i + 1] += 5 * diagonal;
  });
  const MSC::Mesh_sequence collapsed = edited(base, [&](std::size_t f, std::vector<double>& x) {
    if(f == 15) for(std::size_t i = 0; i < x.size(); ++i) x[i] = x[i % 3];
  });
  const MSC::Mesh_sequence far_away = edited(base, [&](std::size_t, std::vector<double>& x) {
    for(double& c : x) c += 1e4 * diagonal;
  });
  const MSC::Mesh_sequence from_zero = edited(base, [&](std::size_t f, std::vector<double>& x) {
    for(double& c : x) c *= double(f) / double(base.number_of_frames() - 1); // frame 0 is one point
  });
  for(double fraction : {1e-2, 1e-3, 1e-4}) {
    const double bound = fraction * diagonal;
    const std::string at = " at " + std::to_string(fraction) + " of the diagonal";
    check_max_error_kept("sample" + at, base, bound, false);
    check_max_error_kept("one outlier vertex" + at, outlier, bound, false);
    check_max_error_kept("a sudden jump" + at, jump, bound, false);
    check_max_error_kept("a frame collapsed to a point" + at, collapsed, bound, false);
    check_max_error_kept("1e4 diagonals from the origin" + at, far_away, bound, false);
    check_max_error_kept("scaled from zero" + at, from_zero, bound, false);
  }
  check_max_error_kept("sample, default segmentation, at 1e-3", base, 1e-3 * diagonal, true);
  // the relative form is the same bound
  const Surface_mesh sm = mesh_of<Surface_mesh>(base);
  const std::vector<std::size_t> clusters = octant_clusters(base);
  std::ostringstream absolute, relative;
  CGAL::Mesh_sequence_encoder<Surface_mesh>(
    sm, MSC::parameters::max_vertex_error(1e-3 * diagonal).vertex_cluster_map(CGAL::make_property_map(clusters)))
    .encode(base, absolute);
  CGAL::Mesh_sequence_encoder<Surface_mesh>(
    sm, MSC::parameters::relative_max_vertex_error(1e-3).vertex_cluster_map(CGAL::make_property_map(clusters)))
    .encode(base, relative);
  MSC_CHECK(absolute.str() == relative.str());
  (void)V;
}

MSC_TEST_CASE("quality targets: a bound below the float32 precision is met by the lossless coder, or refused for doubles")
{
  const MSC::Mesh_sequence base = to_float32(sample());
  const double diagonal = MSC::bounding_box_diagonal(base, 0);
  const Surface_mesh sm = mesh_of<Surface_mesh>(base);
  CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(sm, MSC::parameters::relative_max_vertex_error(1e-12));
  std::ostringstream os;
  const MSC::Mesh_sequence_encoding_statistics s = encoder.encode(base, os);
  MSC_CHECK(s.lossless_fallback && s.max_vertex_error == 0);
  const CGAL::Mesh_sequence_decoder decoder(to_bytes(os.str()));
  MSC_CHECK(decoder.lossless() && decoder.format_version() == 5);
  MSC_CHECK(decoder.encoding_target().kind == MSC::Encoding_target_kind::max_vertex_error);
  MSC_CHECK(decoder.encoding_target().achieved == 0);
  MSC_CHECK(same_float32_bits(decoder.decode(), base));
  std::ostringstream refused;
  MSC_CHECK_THROWS(CGAL::Mesh_sequence_encoder<Surface_mesh>(sm, MSC::parameters::max_vertex_error(1e-12 * diagonal))
                     .encode(sample(), refused), // doubles: no lossless coder for them
                   MSC::Invalid_input_error, "max_vertex_error");
}

MSC_TEST_CASE("quality targets: target_kg_error lands in [0.97, 1] x the target, never above")
{
  const MSC::Mesh_sequence& seq = sample();
  const Surface_mesh sm = mesh_of<Surface_mesh>(seq);
  const std::vector<std::size_t> clusters = octant_clusters(seq);
  for(double target : {2.0, 0.5, 0.1, 0.03}) {
    CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
      sm, MSC::parameters::target_kg_error(target).vertex_cluster_map(CGAL::make_property_map(clusters)));
    std::ostringstream os;
    const MSC::Mesh_sequence_encoding_statistics s = encoder.encode(seq, os);
    const CGAL::Mesh_sequence_decoder decoder(to_bytes(os.str()));
    const double kg = MSC::kg_error(seq, decoder.decode());
    std::cout << "  KG target " << target << " %: " << kg << " % (" << kg / target << " of it), " << s.bpvf << " bpvf"
              << std::endl;
    MSC_CHECK(kg <= target && kg >= 0.97 * target);
    MSC_CHECK(s.kg_error == kg && s.target.achieved == kg && s.target_bpvf == 0);
    MSC_CHECK(decoder.encoding_target().kind == MSC::Encoding_target_kind::kg_error);
    MSC_CHECK(decoder.encoding_target().target == target && decoder.encoding_target().achieved == kg);
  }
}

MSC_TEST_CASE("quality targets: exclusive or invalid targets are refused; setters replace the target; version 4 refuses the section")
{
  const MSC::Mesh_sequence& seq = sample();
  const Surface_mesh sm = mesh_of<Surface_mesh>(seq);
  typedef CGAL::Mesh_sequence_encoder<Surface_mesh> Encoder;
  MSC_CHECK_THROWS(Encoder(sm, MSC::parameters::target_bpvf(2.0).target_kg_error(0.5)), MSC::Invalid_input_error, "exclusive");
  MSC_CHECK_THROWS(Encoder(sm, MSC::parameters::max_vertex_error(0.1).relative_max_vertex_error(0.1)),
                   MSC::Invalid_input_error, "exclusive");
  MSC_CHECK_THROWS(Encoder(sm, MSC::parameters::lossless(true).target_kg_error(0.5)), MSC::Invalid_input_error, "lossless");
  for(double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    MSC_CHECK_THROWS(Encoder(sm, MSC::parameters::target_kg_error(bad)), MSC::Invalid_input_error, "target_kg_error");
    MSC_CHECK_THROWS(Encoder(sm, MSC::parameters::max_vertex_error(bad)), MSC::Invalid_input_error, "max_vertex_error");
    MSC_CHECK_THROWS(Encoder(sm, MSC::parameters::relative_max_vertex_error(bad)), MSC::Invalid_input_error,
                     "relative_max_vertex_error");
  }
  Encoder encoder(sm, MSC::parameters::vertex_cluster_map(CGAL::make_property_map(octant_clusters(seq))));
  encoder.set_target_kg_error(0.5);
  MSC_CHECK(encoder.target_kind() == MSC::Encoding_target_kind::kg_error);
  encoder.set_target_bpvf(3.0);
  MSC_CHECK(encoder.target_kind() == MSC::Encoding_target_kind::rate);
  std::ostringstream rate_stream;
  const MSC::Mesh_sequence_encoding_statistics s = encoder.encode(seq, rate_stream);
  MSC_CHECK(s.target.kind == MSC::Encoding_target_kind::rate && s.target.achieved == s.bpvf);
  const CGAL::Mesh_sequence_decoder rate_decoder(to_bytes(rate_stream.str()));
  MSC_CHECK(rate_decoder.format_version() == 4 && rate_decoder.encoding_target().kind == MSC::Encoding_target_kind::rate);
  encoder.set_max_vertex_error(1e-3);
  MSC_CHECK(encoder.target_kind() == MSC::Encoding_target_kind::max_vertex_error);
  std::ostringstream bounded;
  encoder.encode(seq, bounded);
  // the quality_target section in a version 4 stream is refused, even with every CRC right
  std::vector<std::uint8_t> bytes = to_bytes(bounded.str());
  bytes[4] = 4; // the version, little endian after the magic
  bytes[5] = 0;
  MSC_REQUIRE(msc_test::fix_stream_crcs(bytes));
  MSC_CHECK_THROWS(CGAL::Mesh_sequence_decoder{bytes}, MSC::Corrupted_stream_error, "quality target");
  // an unknown kind of target is refused when the section is read
  std::vector<std::uint8_t> forged = to_bytes(bounded.str());
  const CGAL::Mesh_sequence_decoder good(forged);
  std::size_t at = 0;
  for(const CGAL::Mesh_sequence_decoder::Section& section : good.sections()) {
    if(section.name == "quality_target") break;
    at += section.bytes;
  }
  forged[at] = 7;
  MSC_REQUIRE(msc_test::fix_stream_crcs(forged));
  const CGAL::Mesh_sequence_decoder forged_decoder(forged);
  MSC_CHECK_THROWS(forged_decoder.encoding_target(), MSC::Corrupted_stream_error, "unknown kind");
}

MSC_TEST_CASE("frame timing: kept in the stream bit for bit (version 6), none for the default; refused when malformed")
{
  const MSC::Mesh_sequence seq = to_float32(sample()); // for the lossless encodings too
  const std::size_t F = seq.number_of_frames();
  const Surface_mesh sm = mesh_of<Surface_mesh>(seq);
  typedef CGAL::Mesh_sequence_encoder<Surface_mesh> Encoder;
  const std::vector<std::size_t> octants = octant_clusters(seq);
  const auto clusters = CGAL::make_property_map(octants);
  auto encode = [&](const MSC::Frame_timing* timing, bool lossless) {
    const auto np = MSC::parameters::vertex_cluster_map(clusters).target_bpvf(4.0).lossless(lossless);
    std::ostringstream os;
    if(timing != nullptr) Encoder(sm, MSC::parameters::frame_timing(*timing, np)).encode(seq, os);
    else Encoder(sm, np).encode(seq, os);
    return to_bytes(os.str());
  };
  const std::vector<std::uint8_t> plain = encode(nullptr, false);
  // the default timing, in either form, adds nothing: the bytes of a stream without timing
  std::vector<float> thirtieths(F);
  for(std::size_t k = 0; k < F; ++k) thirtieths[k] = float(double(k) / 30.0);
  for(const MSC::Frame_timing& t : {MSC::Frame_timing(), MSC::Frame_timing(0.f, 1.f), MSC::Frame_timing(thirtieths)}) {
    MSC_CHECK(t.is_default());
    MSC_CHECK(encode(&t, false) == plain);
  }
  MSC_CHECK(CGAL::Mesh_sequence_decoder(plain).frame_timing() == MSC::Frame_timing());
  // a PC2 timing and MDD times come back bit for bit, lossy and lossless, in a version 6 stream
  std::vector<float> times(F);
  for(std::size_t k = 0; k < F; ++k) times[k] = 0.1f * float(k * k) - 1e-7f; // uneven
  for(bool lossless : {false, true})
    for(const MSC::Frame_timing& t : {MSC::Frame_timing(101.f, 0.5f), MSC::Frame_timing(times)}) {
      const std::vector<std::uint8_t> bytes = encode(&t, lossless);
      const CGAL::Mesh_sequence_decoder d(bytes);
      MSC_CHECK(d.format_version() == 6 && d.lossless() == lossless);
      MSC_CHECK(d.frame_timing() == t);
      MSC_CHECK(d.sections().back().name == "frame_timing");
      MSC_CHECK(d.sections().back().bytes == (t.has_frame_times() ? 2 + 4 * F : 9));
      if(!lossless) { // the rate control counted the section: the stream still meets its target
        MSC_CHECK(d.bpvf() <= 4.0 * 1.01);
        MSC_CHECK(MSC::kg_error(seq, d.decode()) > 0);
      }
      // the setter and the getter
      Encoder e(sm, MSC::parameters::vertex_cluster_map(clusters).target_bpvf(4.0).lossless(lossless));
      MSC_CHECK(e.frame_timing() == MSC::Frame_timing());
      e.set_frame_timing(t);
      MSC_CHECK(e.frame_timing() == t);
      std::ostringstream os;
      e.encode(seq, os);
      MSC_CHECK(to_bytes(os.str()) == bytes);
    }
  // frame times for another number of frames are refused by the encoder
  const MSC::Frame_timing short_times(std::vector<float>(F - 1, 0.f));
  MSC_CHECK_THROWS(encode(&short_times, false), MSC::Invalid_input_error, "frame times, the sequence");
  // the section in a version 5 stream is refused, even with every CRC right
  const MSC::Frame_timing pc2(101.f, 0.5f);
  std::vector<std::uint8_t> bytes = encode(&pc2, false);
  std::vector<std::uint8_t> old = bytes;
  old[4] = 5;
  MSC_REQUIRE(msc_test::fix_stream_crcs(old));
  MSC_CHECK_THROWS(CGAL::Mesh_sequence_decoder{old}, MSC::Corrupted_stream_error, "frame timing in a stream of version 5");
  // a forged payload behind a right CRC: an unknown form, a non-finite value
  const std::size_t at = bytes.size() - 9; // the last section
  std::vector<std::uint8_t> forged = bytes;
  forged[at] = 9;
  MSC_REQUIRE(msc_test::fix_stream_crcs(forged));
  MSC_CHECK_THROWS(CGAL::Mesh_sequence_decoder(forged).frame_timing(), MSC::Corrupted_stream_error, "unknown form");
  forged = bytes;
  forged[at + 4] = 0xFF; // the start frame's sign and exponent: a NaN
  forged[at + 3] = 0xC0;
  MSC_REQUIRE(msc_test::fix_stream_crcs(forged));
  MSC_CHECK_THROWS(CGAL::Mesh_sequence_decoder(forged).frame_timing(), MSC::Corrupted_stream_error, "not finite");
  // and a damaged one fails its CRC
  forged = bytes;
  forged[at + 1] ^= 1;
  MSC_CHECK_THROWS(CGAL::Mesh_sequence_decoder(forged).frame_timing(), MSC::Corrupted_stream_error, "CRC mismatch");
}

MSC_TEST_CASE("data/rate control and round trips on the shared sequences, 2 to 12 bpvf")
{
  const std::filesystem::path dir = msc_test::require_data_dir();
  for(const std::string name : {"cow", "dance", "chicken_crossing", "horse_gallop", "samba"}) {
    MSC::Mesh_sequence seq;
    Surface_mesh sm;
    if(!read_shared_sequence(dir, name, seq, sm)) continue;
    std::vector<std::size_t> clusters; // from the first (segmenting) encode
    double previous_kg = std::numeric_limits<double>::infinity();
    for(double target : {2.0, 4.0, 6.0, 8.0, 10.0, 12.0}) {
      std::ostringstream os;
      MSC::Mesh_sequence_encoding_statistics s;
      if(clusters.empty()) {
        CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(sm, MSC::parameters::target_bpvf(target));
        s = encoder.encode(seq, os);
      } else {
        CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
          sm, MSC::parameters::target_bpvf(target).vertex_cluster_map(CGAL::make_property_map(clusters)));
        s = encoder.encode(seq, os);
      }
      const CGAL::Mesh_sequence_decoder decoder(to_bytes(os.str()));
      if(clusters.empty()) clusters.assign(decoder.key_vector().begin(), decoder.key_vector().end());
      const double achieved = 8.0 * double(os.str().size()) / (double(seq.number_of_vertices()) * double(seq.number_of_frames()));
      const double kg = MSC::kg_error(seq, decoder.decode());
      std::cout << "  " << name << " target " << target << ": " << achieved << " bpvf, KG " << kg << " %" << std::endl;
      MSC_CHECK(within_window(achieved, target));
      MSC_CHECK(kg == s.kg_error);
      MSC_CHECK(kg < previous_kg);
      previous_kg = kg;
    }
  }
}

MSC_TEST_CASE("data/lossless round trips of the shared sequences are bit-exact and smaller than xz -9 of the PC2 file")
{
  const std::filesystem::path dir = msc_test::require_data_dir();
  // Bytes of `cat PC2... | xz -9 -c | wc -c` on the shared files (xz 5.4.1, measured once; the
  // files are fixed). zstd -19 --long is larger on all five.
  const std::pair<const char*, std::size_t> xz_bytes[] = {{"cow", 4615224},          {"dance", 10442728},
                                                         {"chicken_crossing", 8515272}, {"horse_gallop", 1985964},
                                                         {"samba", 9211000}};
  for(const auto& entry : xz_bytes) {
    const std::string name = entry.first;
    MSC::Mesh_sequence seq;
    Surface_mesh sm;
    if(!read_shared_sequence(dir, name, seq, sm)) continue;
    // A cheap caller-given segmentation (octants) keeps the test short; the size table of
    // the user manual uses the default segmentation.
    std::vector<std::size_t> clusters(seq.number_of_vertices());
    for(std::size_t v = 0; v < clusters.size(); ++v) {
      const auto p = seq.position(0, v);
      clusters[v] = (p[0] > 0 ? 1 : 0) + (p[1] > 0 ? 2 : 0) + (p[2] > 0 ? 4 : 0);
    }
    CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
      sm, MSC::parameters::lossless(true).vertex_cluster_map(CGAL::make_property_map(clusters)));
    std::ostringstream os;
    encoder.encode(seq, os);
    const CGAL::Mesh_sequence_decoder decoder(to_bytes(os.str()));
    const std::size_t raw = 12 * seq.number_of_vertices() * seq.number_of_frames();
    std::cout << "  " << name << ": lossless " << os.str().size() << " bytes, xz -9 " << entry.second << " bytes, raw float32 "
              << raw << " bytes" << std::endl;
    MSC_CHECK(same_float32_bits(seq, decoder.decode()));
    MSC_CHECK(os.str().size() < entry.second);
  }
}

MSC_TEST_CASE("data/invariance: cow and horse_gallop in units 1e-6 and 1e6, offset by 1e4 diagonals, rotated")
{
  const std::filesystem::path dir = msc_test::require_data_dir();
  for(const std::string name : {"cow", "horse_gallop"}) {
    MSC::Mesh_sequence seq;
    Surface_mesh sm;
    if(!read_shared_sequence(dir, name, seq, sm)) continue;
    check_codec_invariance(name, seq, {2.0, 5.0}, 0, {-6, 6}, {1e4}, false);
  }
}

MSC_TEST_CASE("data/number of clusters by rate: horse_gallop at 2 bpvf takes more than 30, with a smaller error than 30")
{
  // Horse gallop's legs move apart: at 2 bpvf 30 clusters beat one, and doubling them pays
  // (KG 0.149 % at 120 against 0.228 % at 30 when this was written). The encoder must find a
  // K above 30 by itself, code it with a smaller squared error than the caller's 30 at the
  // same target, and write a stream that decodes to what it reported.
  const std::filesystem::path dir = msc_test::require_data_dir();
  MSC::Mesh_sequence seq;
  Surface_mesh sm;
  if(!read_shared_sequence(dir, "horse_gallop", seq, sm)) throw msc_test::Skip{"no horse_gallop in the shared data"};
  std::ostringstream chosen_os, fixed_os;
  const MSC::Mesh_sequence_encoding_statistics chosen =
    CGAL::Mesh_sequence_encoder<Surface_mesh>(sm, MSC::parameters::target_bpvf(2.0)).encode(seq, chosen_os);
  const MSC::Mesh_sequence_encoding_statistics fixed =
    CGAL::Mesh_sequence_encoder<Surface_mesh>(sm, MSC::parameters::target_bpvf(2.0).number_of_clusters(30u)).encode(seq, fixed_os);
  const CGAL::Mesh_sequence_decoder decoder(to_bytes(chosen_os.str()));
  std::cout << "  chosen: " << chosen.number_of_clusters << " clusters, KG " << chosen.kg_error << " %; 30 clusters: KG "
            << fixed.kg_error << " %" << std::endl;
  MSC_CHECK(chosen.number_of_clusters > 30 && 64 * chosen.number_of_clusters <= seq.number_of_vertices());
  MSC_CHECK(decoder.number_of_clusters() == chosen.number_of_clusters);
  MSC_CHECK(fixed.number_of_clusters == 30);
  MSC_CHECK(chosen.rmse < fixed.rmse);
  MSC_CHECK(within_window(chosen.bpvf, 2.0) && within_window(fixed.bpvf, 2.0));
  MSC_CHECK(MSC::kg_error(seq, decoder.decode()) == chosen.kg_error);
}

MSC_TEST_CASE("data/quality targets: the shared sequences within 1e-3 and 1e-4 of the diagonal, and at KG 0.3 %")
{
  const std::filesystem::path dir = msc_test::require_data_dir();
  for(const std::string name : {"cow", "dance", "chicken_crossing", "horse_gallop", "samba"}) {
    MSC::Mesh_sequence seq;
    Surface_mesh sm;
    if(!read_shared_sequence(dir, name, seq, sm)) continue;
    const double diagonal = MSC::bounding_box_diagonal(seq, 0);
    for(double fraction : {1e-3, 1e-4}) {
      std::ostringstream os;
      const MSC::Mesh_sequence_encoding_statistics s =
        CGAL::Mesh_sequence_encoder<Surface_mesh>(sm, MSC::parameters::relative_max_vertex_error(fraction)).encode(seq, os);
      const MSC::Mesh_sequence decoded = CGAL::Mesh_sequence_decoder(to_bytes(os.str())).decode();
      const double measured = measured_max_error(seq, decoded);
      std::cout << "  " << name << " within " << fraction << " of the diagonal: " << s.bpvf << " bpvf, max error "
                << measured / diagonal << " of the diagonal, KG " << s.kg_error << " %" << std::endl;
      MSC_CHECK(measured <= fraction * diagonal);
      MSC_CHECK(s.max_vertex_error == measured);
    }
    std::ostringstream os;
    const MSC::Mesh_sequence_encoding_statistics s =
      CGAL::Mesh_sequence_encoder<Surface_mesh>(sm, MSC::parameters::target_kg_error(0.3)).encode(seq, os);
    const double kg = MSC::kg_error(seq, CGAL::Mesh_sequence_decoder(to_bytes(os.str())).decode());
    std::cout << "  " << name << " at KG 0.3 %: " << s.bpvf << " bpvf, KG " << kg << " %" << std::endl;
    MSC_CHECK(kg <= 0.3 && kg >= 0.97 * 0.3);
  }
}

MSC_TEST_CASE("data/rate-distortion regression guard: cow and dance at 2 and 5 bpvf, against the committed reference")
{
  // test/Mesh_sequence_compression/reference/rd_regression.csv holds, for each point, the
  // stream size and the KG error of the default encoder and of the paper's scheme
  // (trajectory_basis(false)), segmentation included, when the reference was last set. A
  // point fails when its rate or its KG error is more than 2 % worse. After an intended change of the codec's rate-distortion, regenerate the file with
  //   MSC_WRITE_RD_REFERENCE=1 test_codec data/rate-distortion
  // and say in the commit why the figures moved.
  const std::filesystem::path dir = msc_test::require_data_dir();
  const std::filesystem::path reference_file =
    std::filesystem::path(MSC_SOURCE_DIR) / "test/Mesh_sequence_compression/reference/rd_regression.csv";
  const bool write = std::getenv("MSC_WRITE_RD_REFERENCE") != nullptr;
  std::map<std::string, std::pair<double, double> > reference; // "name/scheme@target" -> (bytes, kg)
  if(!write) {
    std::ifstream is(reference_file);
    MSC_REQUIRE(bool(is));
    std::string line;
    std::getline(is, line); // header
    while(std::getline(is, line)) {
      std::istringstream ls(line);
      std::string name, scheme, target, bytes, kg;
      std::getline(ls, name, ','); std::getline(ls, scheme, ','); std::getline(ls, target, ',');
      std::getline(ls, bytes, ','); std::getline(ls, kg, ',');
      reference[name + "/" + scheme + "@" + target] = {std::stod(bytes), std::stod(kg)};
    }
    MSC_REQUIRE(reference.size() == 8);
  }
  std::ostringstream out;
  out << "sequence,scheme,target_bpvf,bytes,kg\n";
  std::size_t found = 0;
  for(const std::string name : {"cow", "dance"}) {
    MSC::Mesh_sequence seq;
    Surface_mesh sm;
    if(!read_shared_sequence(dir, name, seq, sm)) continue;
    ++found;
    for(const std::string scheme : {"default", "paper"})
    for(const char* target : {"2", "5"}) {
      CGAL::Mesh_sequence_encoder<Surface_mesh> encoder(
        sm, MSC::parameters::target_bpvf(std::stod(target)).trajectory_basis(scheme == "default"));
      std::ostringstream os;
      encoder.encode(seq, os);
      const double bytes = double(os.str().size());
      const double kg = MSC::kg_error(seq, CGAL::Mesh_sequence_decoder(to_bytes(os.str())).decode());
      out << name << ',' << scheme << ',' << target << ',' << std::size_t(bytes) << ',' << std::setprecision(10) << kg << '\n';
      if(write) continue;
      const std::pair<double, double> ref = reference.at(name + "/" + scheme + "@" + target);
      std::cout << "  " << name << " (" << scheme << ") at " << target << " bpvf: " << bytes << " bytes (reference " << ref.first << ", "
                << std::showpos << 100 * (bytes / ref.first - 1) << std::noshowpos << " %), KG " << kg << " % (reference "
                << ref.second << ", " << std::showpos << 100 * (kg / ref.second - 1) << std::noshowpos << " %)" << std::endl;
      MSC_CHECK(bytes <= 1.02 * ref.first);
      MSC_CHECK(kg <= 1.02 * ref.second);
    }
  }
  if(found == 0) throw msc_test::Skip{"neither cow nor dance in the shared data"};
  if(write) {
    std::ofstream os(reference_file);
    os << out.str();
    MSC_REQUIRE(bool(os));
    std::cout << "  wrote " << reference_file << ":\n" << out.str();
  }
}

MSC_TEST_MAIN()
