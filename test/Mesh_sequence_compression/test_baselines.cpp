// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the rate-distortion benchmark's baselines (benchmark/Mesh_sequence_compression/
// baselines): BD-rate on curves whose answer is known, the lower convex hull, the mesh
// predictor's exactness, the grid coder's half-step error bound, the PCA coders' near
// exactness with every component, Coddyac on a sequence of known trajectory rank, the affine
// alignment on a rigid motion, the methods' byte accounting, and that each decodes what it
// encodes and rejects a truncated or damaged stream. Dynapack: lossless on the grid, exact on
// translations (ELP) and better than ELP on rotations (Replica); meshopt + zstd: lossless on
// the grid, vertex order restored.

#include "test_support.h"

#include "baselines/bd_rate.h"
#include "baselines/coddyac_codec.h"
#include "baselines/draco_codec.h"
#include "baselines/dynapack_codec.h"
#include "baselines/grid_temporal_codec.h"
#include "baselines/mesh_prediction.h"
#include "baselines/meshopt_codec.h"
#include "baselines/ours_codec.h"
#include "baselines/pca_codec.h"

#include <CGAL/Mesh_sequence_compression/IO/mesh_sequence_io.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>

#include <cmath>
#include <random>
#include <sstream>
#include <vector>

namespace MSC = CGAL::Mesh_sequence_compression;
using namespace msc_baselines;

namespace {

// An n x n grid of two triangles per cell, deformed smoothly over F frames.
MSC::Mesh_sequence make_sequence(std::size_t n, std::size_t F)
{
  std::vector<MSC::Mesh_sequence::Triangle> tris;
  for(std::size_t i = 0; i + 1 < n; ++i)
    for(std::size_t j = 0; j + 1 < n; ++j) {
      const std::size_t a = i * n + j, b = a + 1, c = a + n, d = c + 1;
      tris.push_back({{a, b, d}});
      tris.push_back({{a, d, c}});
    }
  MSC::Mesh_sequence seq(n * n, tris);
  std::vector<double> xyz(3 * n * n);
  for(std::size_t f = 0; f < F; ++f) {
    const double t = 0.15 * double(f);
    for(std::size_t i = 0; i < n; ++i)
      for(std::size_t j = 0; j < n; ++j) {
        const double x = double(j) / double(n - 1), y = double(i) / double(n - 1);
        double* p = &xyz[3 * (i * n + j)];
        p[0] = x + 0.1 * std::sin(t + 2 * y);
        p[1] = y + 0.05 * t * x;
        p[2] = 0.2 * std::sin(3 * x + t) * std::cos(2 * y - 0.5 * t);
      }
    seq.append_frame(xyz.data());
  }
  return seq;
}

// Decoded positions are the grid levels of the input, bit for bit.
bool decodes_the_grid_levels(const MSC::Mesh_sequence& seq, const MSC::Mesh_sequence& d, unsigned bits)
{
  if(d.number_of_frames() != seq.number_of_frames() || d.number_of_vertices() != seq.number_of_vertices()) return false;
  const MSC::internal::Quantization_grid g = global_grid(seq, bits);
  for(std::size_t i = 0; i < seq.coordinates().size(); ++i) {
    const int a = int(i % 3);
    if(d.coordinates()[i] != g.dequantize(g.quantize(seq.coordinates()[i], a), a)) return false;
    if(std::abs(d.coordinates()[i] - seq.coordinates()[i]) > 0.5 * g.step(a) * (1 + 1e-9)) return false;
  }
  return true;
}

// The n x n sheet of make_sequence(), vertex (i, j) of frame f at `position(f, i, j, xyz)`.
template <class Position>
MSC::Mesh_sequence make_moving_sheet(std::size_t n, std::size_t F, const Position& position)
{
  const MSC::Mesh_sequence base = make_sequence(n, 1);
  MSC::Mesh_sequence seq(base.number_of_vertices(), base.triangles());
  std::vector<double> xyz(3 * n * n);
  for(std::size_t f = 0; f < F; ++f) {
    for(std::size_t i = 0; i < n; ++i)
      for(std::size_t j = 0; j < n; ++j) position(f, i, j, &xyz[3 * (i * n + j)]);
    seq.append_frame(xyz.data());
  }
  return seq;
}

std::vector<Rd_sample> curve(const std::vector<double>& rate, const std::vector<double>& kg, double scale = 1)
{
  std::vector<Rd_sample> c;
  for(std::size_t i = 0; i < rate.size(); ++i) c.push_back({scale * rate[i], kg[i]});
  return c;
}

// n x n grid connectivity with positions given by `position(v, f, xyz)`.
template <class Position>
MSC::Mesh_sequence make_grid_sequence(std::size_t n, std::size_t F, Position position)
{
  std::vector<MSC::Mesh_sequence::Triangle> tris;
  for(std::size_t i = 0; i + 1 < n; ++i)
    for(std::size_t j = 0; j + 1 < n; ++j) {
      const std::size_t a = i * n + j, b = a + 1, c = a + n, d = c + 1;
      tris.push_back({{a, b, d}});
      tris.push_back({{a, d, c}});
    }
  MSC::Mesh_sequence seq(n * n, tris);
  std::vector<double> xyz(3 * n * n);
  for(std::size_t f = 0; f < F; ++f) {
    for(std::size_t v = 0; v < n * n; ++v) position(v, f, &xyz[3 * v]);
    seq.append_frame(xyz.data());
  }
  return seq;
}

// k, coefficient and basis bits of a sweep point's parameter string "k=..;coefficient_bits=..;basis_bits=.."
std::array<unsigned, 3> parse_parameters(const std::string& s)
{
  std::array<unsigned, 3> out{{0, 0, 0}};
  std::istringstream is(s);
  std::string item;
  int i = 0;
  while(std::getline(is, item, ';') && i < 3) out[std::size_t(i++)] = unsigned(std::stoul(item.substr(item.find('=') + 1)));
  return out;
}

// Sweeps a PCA-family method (with `code(seq, k, coefficient_bits, basis_bits, bytes)`) over
// `seq`; returns the points whose reported bytes are not their stream plus the connectivity
// or whose decoded sequence is not the stream's decoding; `points` receives the point count.
template <class Method>
std::size_t accounting_mismatches(Method& m, const MSC::Mesh_sequence& seq, std::size_t& points)
{
  const std::uint64_t conn = static_coder_connectivity_bytes(seq);
  std::size_t mismatches = 0;
  points = 0;
  m.sweep(seq, [&](Coded_point& p) {
    const std::array<unsigned, 3> q = parse_parameters(p.parameters);
    std::vector<std::uint8_t> bytes;
    const MSC::Mesh_sequence again = m.code(seq, q[0], q[1], q[2], bytes);
    if(p.bytes != conn + bytes.size() || again.coordinates() != p.decoded.coordinates()) ++mismatches;
    ++points;
  });
  return mismatches;
}

// every single-byte change of `bytes` (a sample of positions) decodes or throws, never crashes
template <class Decode>
void check_damaged_streams(const std::vector<std::uint8_t>& bytes, Decode decode)
{
  std::size_t thrown = 0, tried = 0;
  for(std::size_t i = 0; i < bytes.size(); i += 1 + bytes.size() / 97) {
    std::vector<std::uint8_t> b = bytes;
    b[i] ^= 0x5a;
    ++tried;
    try { decode(b); } catch(const std::exception&) { ++thrown; }
  }
  MSC_CHECK(tried > 20);
  MSC_CHECK(thrown > 0);
  for(std::size_t cut : {std::size_t(0), std::size_t(1), bytes.size() / 3, bytes.size() - 1}) {
    const std::vector<std::uint8_t> b(bytes.begin(), bytes.begin() + std::ptrdiff_t(cut));
    MSC_CHECK_THROWS(decode(b), MSC::Corrupted_stream_error, "");
  }
}

} // namespace

MSC_TEST_CASE("bd_rate/scaled_curve")
{
  const std::vector<double> r = {1.0, 2.0, 3.5, 5.0, 8.0, 12.0}, kg = {2.0, 1.0, 0.5, 0.25, 0.1, 0.04};
  for(Bd_interpolation m : {Bd_interpolation::pchip, Bd_interpolation::cubic_polynomial}) {
    MSC_CHECK_CLOSE(bd_rate(curve(r, kg), curve(r, kg, 0.8), m).percent, -20.0, 1e-9);
    MSC_CHECK_CLOSE(bd_rate(curve(r, kg), curve(r, kg, 1.25), m).percent, 25.0, 1e-9);
    MSC_CHECK_CLOSE(bd_rate(curve(r, kg), curve(r, kg), m).percent, 0.0, 1e-9);
  }
  // the shared range: the test curve covers KG [0.1, 1] only (its end slopes differ from the
  // reference's there, hence the small tolerance)
  const std::vector<double> r2 = {2.0, 3.5, 5.0, 8.0}, kg2 = {1.0, 0.5, 0.25, 0.1};
  const Bd_rate_result b = bd_rate(curve(r, kg), curve(r2, kg2, 0.5));
  MSC_CHECK_CLOSE(b.percent, -50.0, 0.05);
  MSC_CHECK_CLOSE(b.kg_low, 0.1, 1e-12);
  MSC_CHECK_CLOSE(b.kg_high, 1.0, 1e-12);
}

MSC_TEST_CASE("bd_rate/analytic_difference")
{
  // log10 R_ref = 0.2 + 0.02 q, log10 R_test = log10 R_ref + c (q - 30)^2 on q in [20, 40]
  // (both increasing: c < 0.002): mean difference c * 100 / 3, so BD-rate = 10^(c 100/3) - 1.
  const double c = 0.0009, expected = (std::pow(10.0, c * 100.0 / 3.0) - 1.0) * 100.0;
  std::vector<Rd_sample> ref, test;
  for(int i = 0; i <= 8; ++i) {
    const double q = 20.0 + 2.5 * i, kg = std::pow(10.0, -q / 20.0);
    ref.push_back({std::pow(10.0, 0.2 + 0.02 * q), kg});
    test.push_back({std::pow(10.0, 0.2 + 0.02 * q + c * (q - 30) * (q - 30)), kg});
  }
  MSC_CHECK_CLOSE(bd_rate(ref, test, Bd_interpolation::cubic_polynomial).percent, expected, 1e-8);
  MSC_CHECK_CLOSE(bd_rate(ref, test, Bd_interpolation::pchip).percent, expected, 0.01 * expected);
  // a curve whose rate rises at low quality: its dominated points are dropped, the range shrinks
  std::vector<Rd_sample> bent = test;
  bent[0].rate = 10 * bent[2].rate;
  const Bd_rate_result rb = bd_rate(ref, bent, Bd_interpolation::pchip);
  MSC_CHECK(std::isfinite(rb.percent) && rb.kg_high < ref[0].kg);
  // disjoint KG ranges: no answer
  const std::vector<Rd_sample> far = {{1.0, 50.0}, {2.0, 40.0}};
  MSC_CHECK(std::isnan(bd_rate(ref, far).percent));
}

MSC_TEST_CASE("bd_rate/lower_convex_hull")
{
  // hull: (1,10) (2,4) (4,2) (8,1); (3,5) above it, (9,1.5) dominated, (5,3) above the hull
  const std::vector<Rd_sample> p = {{3, 5}, {1, 10}, {4, 2}, {2, 4}, {9, 1.5}, {8, 1}, {5, 3}, {-1, 1}};
  const std::vector<std::size_t> h = lower_convex_hull(p);
  MSC_REQUIRE(h.size() == 4);
  MSC_CHECK(h[0] == 1 && h[1] == 3 && h[2] == 2 && h[3] == 5);
}

MSC_TEST_CASE("baselines/mesh_predictor")
{
  const MSC::Mesh_sequence seq = make_sequence(12, 1);
  const std::size_t V = seq.number_of_vertices();
  const Mesh_predictor pred(V, seq.triangles());
  MSC_REQUIRE(pred.order().size() == V);
  // values affine in the grid coordinates: the parallelogram rule predicts them exactly
  std::vector<std::int32_t> lin(2 * V);
  for(std::size_t v = 0; v < V; ++v) { lin[2 * v] = std::int32_t(7 * (v % 12) - 3 * (v / 12) + 5); lin[2 * v + 1] = std::int32_t(v / 12); }
  std::size_t nonzero = 0;
  std::vector<std::int64_t> p(2);
  for(std::size_t i = 0; i < V; ++i) {
    pred.predict(i, lin.data(), 2, p.data());
    const std::uint32_t v = pred.order()[i];
    if(p[0] != lin[2 * v] || p[1] != lin[2 * v + 1]) ++nonzero;
  }
  MSC_CHECK(nonzero <= 3); // only the seed face's three vertices lack a parallelogram
  if(nonzero > 3) std::cerr << nonzero << " mispredicted vertices" << std::endl;
  // exact round trip of arbitrary values
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::int32_t> u(-100000, 100000);
  std::vector<std::int32_t> x(5 * V), y(5 * V, 0);
  for(auto& e : x) e = u(rng);
  MSC::internal::Range_encoder enc;
  std::vector<MSC::internal::Adaptive_integer_model> m(5), m2(5);
  pred.encode(enc, m, x.data(), 5);
  const std::vector<std::uint8_t> bytes = enc.finish();
  MSC::internal::Range_decoder dec(bytes.data(), bytes.size());
  pred.decode(dec, m2, y.data(), 5);
  MSC_CHECK(!dec.failed());
  MSC_CHECK(x == y);
}

MSC_TEST_CASE("baselines/grid_temporal")
{
  const MSC::Mesh_sequence seq = make_sequence(15, 20);
  const Mesh_predictor pred(seq.number_of_vertices(), seq.triangles());
  std::size_t previous_size = 0;
  for(unsigned bits : {6u, 10u, 16u}) {
    const Grid_temporal_encoding e = encode_grid_temporal(seq, bits, pred);
    MSC_CHECK(e.bytes.size() > previous_size); // more bits, more bytes
    previous_size = e.bytes.size();
    const MSC::Mesh_sequence d = decode_grid_temporal(e.bytes.data(), e.bytes.size(), seq.triangles(), pred);
    MSC_REQUIRE(d.number_of_frames() == seq.number_of_frames());
    const MSC::internal::Quantization_grid g = global_grid(seq, bits);
    double worst[3] = {0, 0, 0};
    bool exact = true;
    for(std::size_t i = 0; i < seq.coordinates().size(); ++i) {
      const int a = int(i % 3);
      const double x = seq.coordinates()[i], y = d.coordinates()[i];
      worst[a] = std::max(worst[a], std::abs(x - y) / g.step(a));
      exact = exact && y == g.dequantize(g.quantize(x, a), a);
    }
    MSC_CHECK(exact); // decoded = the grid levels of the input
    for(int a = 0; a < 3; ++a) {
      MSC_CHECK(worst[a] <= 0.5 + 1e-9);   // the half-step bound
      MSC_CHECK(worst[a] > 0.3);           // and it is nearly reached
    }
  }
  const Grid_temporal_encoding e = encode_grid_temporal(seq, 10, pred);
  MSC_CHECK_THROWS(decode_grid_temporal(e.bytes.data(), e.bytes.size() / 2, seq.triangles(), pred),
                   MSC::Corrupted_stream_error, "");
}

MSC_TEST_CASE("baselines/pca")
{
  const MSC::Mesh_sequence seq = make_sequence(14, 16);
  const std::size_t F = seq.number_of_frames();
  const Mesh_predictor pred(seq.number_of_vertices(), seq.triangles());
  const Pca_decomposition d(seq);
  // eigenvalues decreasing and non-negative
  for(Eigen::Index i = 0; i + 1 < d.eigenvalues.size(); ++i) MSC_CHECK(d.eigenvalues(i) >= d.eigenvalues(i + 1));
  MSC_CHECK(d.eigenvalues(d.eigenvalues.size() - 1) > -1e-9 * d.eigenvalues(0));
  // every component, fine steps: nearly lossless; both variants decode the same values
  const Pca_projection all(d, unsigned(F), 22, 22);
  const Pca_encoding am = encode_pca(all, Pca_variant::alexa_mueller, pred);
  const Pca_encoding cd = encode_pca(all, Pca_variant::coddyac, pred);
  const MSC::Mesh_sequence da = decode_pca(am.bytes.data(), am.bytes.size(), seq.triangles(), pred);
  const MSC::Mesh_sequence dc = decode_pca(cd.bytes.data(), cd.bytes.size(), seq.triangles(), pred);
  MSC_CHECK(da.coordinates() == dc.coordinates());
  MSC_CHECK(MSC::max_vertex_error(seq, da) < 1e-5 * d.diagonal);
  // fewer components: error grows, and the error with k components is near the truncation bound
  // sqrt(sum of dropped eigenvalues) (Eckart-Young), quantization being fine
  for(unsigned k : {1u, 3u, 6u}) {
    const Pca_projection p(d, k, 20, 20);
    const Pca_encoding e = encode_pca(p, Pca_variant::coddyac, pred);
    const MSC::Mesh_sequence r = decode_pca(e.bytes.data(), e.bytes.size(), seq.triangles(), pred);
    double dropped = 0;
    for(Eigen::Index i = k; i < d.eigenvalues.size(); ++i) dropped += std::max(0.0, d.eigenvalues(i));
    double err = 0;
    for(std::size_t i = 0; i < seq.coordinates().size(); ++i)
      err += (seq.coordinates()[i] - r.coordinates()[i]) * (seq.coordinates()[i] - r.coordinates()[i]);
    MSC_CHECK_CLOSE(std::sqrt(err), std::sqrt(dropped), 1e-3 * std::sqrt(dropped) + 1e-4 * d.diagonal);
  }
  // spatial prediction pays on a smooth mesh at moderate precision
  const Pca_projection p(d, 6, 10, 10);
  MSC_CHECK(encode_pca(p, Pca_variant::coddyac, pred).bytes.size() < encode_pca(p, Pca_variant::alexa_mueller, pred).bytes.size());
  MSC_CHECK_THROWS(decode_pca(cd.bytes.data(), cd.bytes.size() - 3, seq.triangles(), pred), MSC::Corrupted_stream_error, "");
}

MSC_TEST_CASE("bd_rate/rate_at_kg_and_crossings")
{
  // log10 R = 0.2 + 0.02 q exactly (q = -20 log10 KG): PCHIP reproduces a line
  std::vector<Rd_sample> ref, test;
  for(int i = 0; i <= 8; ++i) {
    const double q = 20.0 + 2.5 * i, kg = std::pow(10.0, -q / 20.0);
    ref.push_back({std::pow(10.0, 0.2 + 0.02 * q), kg});
    test.push_back({std::pow(10.0, 0.2 + 0.02 * q + 0.01 * (q - 30.0)), kg}); // crosses ref at q = 30
  }
  MSC_CHECK_CLOSE(rate_at_kg(ref, std::pow(10.0, -31.0 / 20.0)), std::pow(10.0, 0.2 + 0.02 * 31.0), 1e-9);
  MSC_CHECK(std::isnan(rate_at_kg(ref, 50.0)));  // outside the curve
  const std::vector<double> x = crossings(ref, test);
  MSC_REQUIRE(x.size() == 1);
  MSC_CHECK_CLOSE(x[0], std::pow(10.0, -30.0 / 20.0), 1e-3 * x[0]);
  // a uniformly cheaper curve never crosses
  std::vector<Rd_sample> cheaper = ref;
  for(Rd_sample& p : cheaper) p.rate *= 0.7;
  MSC_CHECK(crossings(ref, cheaper).empty());
}

MSC_TEST_CASE("baselines/vertex_map")
{
  // a permutation costs log2(V!) bits (+ the flag and the coder's flush); other maps V log2(points)
  std::mt19937 rng(7);
  for(std::size_t V : {1u, 2u, 17u, 1000u, 5000u}) {
    std::vector<std::uint32_t> perm(V);
    for(std::size_t i = 0; i < V; ++i) perm[i] = std::uint32_t(i);
    std::shuffle(perm.begin(), perm.end(), rng);
    const std::vector<std::uint8_t> coded = encode_vertex_map(perm, std::uint32_t(V));
    MSC_CHECK(decode_vertex_map(coded, V, std::uint32_t(V)) == perm);
    double log2_factorial = 0;
    for(std::size_t k = 2; k <= V; ++k) log2_factorial += std::log2(double(k));
    MSC_CHECK(8.0 * double(coded.size()) >= log2_factorial);
    MSC_CHECK(8.0 * double(coded.size()) <= log2_factorial + 64);
    if(V >= 2) { // two vertices merged into one point: not a permutation
      std::vector<std::uint32_t> merged = perm;
      merged[1] = merged[0];
      const std::vector<std::uint8_t> c2 = encode_vertex_map(merged, std::uint32_t(V));
      MSC_CHECK(decode_vertex_map(c2, V, std::uint32_t(V)) == merged);
    }
  }
}

MSC_TEST_CASE("baselines/dynapack")
{
  const MSC::Mesh_sequence seq = make_sequence(15, 20);
  const Mesh_predictor pred(seq.number_of_vertices(), seq.triangles());
  for(Dynapack_predictor kind : {Dynapack_predictor::elp, Dynapack_predictor::replica, Dynapack_predictor::adaptive}) {
    std::size_t previous_size = 0;
    for(unsigned bits : {6u, 10u, 16u}) {
      const Dynapack_encoding e = encode_dynapack(seq, bits, kind, pred);
      MSC_CHECK(e.bytes.size() > previous_size);
      previous_size = e.bytes.size();
      const MSC::Mesh_sequence d = decode_dynapack(e.bytes.data(), e.bytes.size(), seq.triangles(), pred);
      MSC_CHECK(decodes_the_grid_levels(seq, d, bits)); // lossless on the grid: half a step at most
      // space-time prediction beats the temporal-only floor on a smooth deformation
      const Grid_temporal_encoding gt = encode_grid_temporal(seq, bits, pred);
      if(bits >= 10) MSC_CHECK(e.bytes.size() < gt.bytes.size());
    }
    // accounting: the method charges its stream + the static coder's connectivity, and returns
    // what the decoder made of exactly those bytes
    Dynapack_method method(kind, {8, 12});
    std::vector<unsigned> seen;
    method.sweep(seq, [&](Coded_point& p) {
      const unsigned bits = seen.empty() ? 8u : 12u;
      seen.push_back(bits);
      const Dynapack_encoding e = encode_dynapack(seq, bits, kind, pred);
      MSC_CHECK(p.bytes == static_coder_connectivity_bytes(seq) + e.bytes.size());
      MSC_CHECK(decodes_the_grid_levels(seq, p.decoded, bits));
    });
    MSC_CHECK(seen.size() == 2);
    // truncated or corrupted streams throw, never crash
    const Dynapack_encoding e = encode_dynapack(seq, 10, kind, pred);
    for(std::size_t n : {std::size_t(0), std::size_t(5), std::size_t(40), e.bytes.size() / 2})
      MSC_CHECK_THROWS(decode_dynapack(e.bytes.data(), n, seq.triangles(), pred), MSC::Corrupted_stream_error, "");
    std::vector<std::uint8_t> bad = e.bytes;
    bad[0] = 9; // version
    MSC_CHECK_THROWS(decode_dynapack(bad.data(), bad.size(), seq.triangles(), pred), MSC::Corrupted_stream_error, "");
    bad = e.bytes;
    for(std::size_t i = e.frame0_bytes + 10; i < bad.size(); i += 7) bad[i] ^= 0x5a; // the frames' residuals
    try {
      const MSC::Mesh_sequence d = decode_dynapack(bad.data(), bad.size(), seq.triangles(), pred);
      MSC_CHECK(d.number_of_frames() == seq.number_of_frames()); // undetected: still well formed
    } catch(const MSC::Corrupted_stream_error&) {
    }
  }
}

MSC_TEST_CASE("baselines/accounting: a method's reported bytes are the bytes it wrote")
{
  const MSC::Mesh_sequence seq = make_sequence(16, 30);
  // the connectivity every position-only method pays is what our codec pays: no triangle order
  MSC::internal::Static_mesh_coder_options with_order;
  with_order.preserve_face_order = true;
  const auto e = MSC::internal::encode_static_mesh(seq.frame(0), seq.number_of_vertices(), seq.triangles(), with_order);
  MSC_CHECK(static_coder_connectivity_bytes(seq) < e.statistics.total() - e.statistics.geometry);
  // grid: connectivity + its stream, and the points decode to what its decoder returns
  Grid_temporal_method grid({8, 12});
  std::vector<Coded_point> points;
  grid.sweep(seq, [&](Coded_point& p) { points.push_back(std::move(p)); });
  MSC_REQUIRE(points.size() == 2);
  const Mesh_predictor pred(seq.number_of_vertices(), seq.triangles());
  for(std::size_t i = 0; i < 2; ++i) {
    const Grid_temporal_encoding g = encode_grid_temporal(seq, i == 0 ? 8 : 12, pred);
    MSC_CHECK(points[i].bytes == static_coder_connectivity_bytes(seq) + g.bytes.size());
    MSC_CHECK(points[i].decoded.coordinates() ==
              decode_grid_temporal(g.bytes.data(), g.bytes.size(), seq.triangles(), pred).coordinates());
  }
#ifdef MSC_BENCHMARK_HAVE_OURS
  // ours: the whole stream of the default encoder, which decodes to the point's sequence
  Ours_method ours(Ours_method::default_codec, {12.0});
  points.clear();
  ours.sweep(seq, [&](Coded_point& p) { points.push_back(std::move(p)); });
  MSC_REQUIRE(points.size() == 1);
  typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;
  Mesh sm;
  std::vector<Mesh::Vertex_index> vs;
  for(std::size_t v = 0; v < seq.number_of_vertices(); ++v)
    vs.push_back(sm.add_vertex(seq.point<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>(0, v)));
  for(const auto& t : seq.triangles()) sm.add_face(vs[t[0]], vs[t[1]], vs[t[2]]);
  CGAL::Mesh_sequence_encoder<Mesh> encoder(sm, MSC::parameters::target_bpvf(12.0));
  std::ostringstream os;
  encoder.encode(seq, os);
  MSC_CHECK(points[0].bytes == os.str().size());
  const std::string b = os.str();
  MSC_CHECK(CGAL::Mesh_sequence_decoder(std::vector<std::uint8_t>(b.begin(), b.end())).decode().coordinates() ==
            points[0].decoded.coordinates());
#endif
}

MSC_TEST_CASE("baselines/coddyac_known_rank")
{
  // trajectories of rank exactly r = 3 about their mean trajectory: t_v = mu + sum_j c_vj b_j
  const std::size_t n = 10, F = 12, r = 3;
  auto mu = [](std::size_t i) { return 0.3 * std::sin(0.4 * double(i)); };
  auto b = [](std::size_t j, std::size_t i) { return std::cos(0.7 * double(i) * double(j + 1) + double(j)); };
  auto c = [n](std::size_t v, std::size_t j) {
    const double x = double(v % n) / double(n - 1), y = double(v / n) / double(n - 1);
    return j == 0 ? x + 0.2 * y : (j == 1 ? y - 0.3 * x * x : 0.5 * x * y);
  };
  const MSC::Mesh_sequence seq = make_grid_sequence(n, F, [&](std::size_t v, std::size_t f, double* p) {
    for(std::size_t a = 0; a < 3; ++a) {
      double t = mu(a * F + f);
      for(std::size_t j = 0; j < r; ++j) t += c(v, j) * b(j, a * F + f);
      p[a] = t;
    }
  });
  const Coddyac_decomposition d(seq);
  MSC_REQUIRE(d.number_of_components() == 3 * F); // covariance path: 3F = 36 <= V = 100
  MSC_CHECK(d.eigenvalues(Eigen::Index(r - 1)) > 1e-3 * d.eigenvalues(0));
  MSC_CHECK(d.eigenvalues(Eigen::Index(r)) < 1e-12 * d.eigenvalues(0));
  const Mesh_predictor pred(seq.number_of_vertices(), seq.triangles());
  // k = r: exact up to quantization (a few steps); k = r - 1: the dropped component shows
  const Coddyac_projection p(d, unsigned(r), 22, 16);
  MSC::Mesh_sequence rec;
  const std::vector<std::uint8_t> bytes = encode_coddyac(p, pred, &rec, &seq.triangles());
  const MSC::Mesh_sequence dec = decode_coddyac(bytes.data(), bytes.size(), seq.triangles(), pred);
  MSC_CHECK(dec.coordinates() == rec.coordinates()); // the decoder rebuilds what the encoder measured
  const double err_r = MSC::max_vertex_error(seq, dec);
  MSC_CHECK(err_r < 2.0 * double(r + 1) * p.step);
  const Coddyac_projection p2(d, unsigned(r - 1), 22, 16);
  const std::vector<std::uint8_t> bytes2 = encode_coddyac(p2, pred);
  const double err_r1 = MSC::max_vertex_error(seq, decode_coddyac(bytes2.data(), bytes2.size(), seq.triangles(), pred));
  MSC_CHECK(err_r1 > 100 * err_r);
  // coarser coefficients: fewer bytes
  MSC_CHECK(encode_coddyac(Coddyac_projection(d, unsigned(r), 22, 8), pred).size() < bytes.size());
  check_damaged_streams(bytes, [&](const std::vector<std::uint8_t>& s) {
    return decode_coddyac(s.data(), s.size(), seq.triangles(), pred);
  });
}

MSC_TEST_CASE("baselines/coddyac_gram_path_and_accounting")
{
  // V = 25 < 3F = 60: the basis comes from the V x V Gram matrix
  const MSC::Mesh_sequence seq = make_sequence(5, 20);
  const Coddyac_decomposition d(seq);
  MSC_REQUIRE(d.number_of_components() >= 1 && d.number_of_components() <= seq.number_of_vertices());
  // orthonormal basis
  const Eigen::MatrixXd g = d.basis.transpose() * d.basis;
  MSC_CHECK((g - Eigen::MatrixXd::Identity(g.rows(), g.cols())).cwiseAbs().maxCoeff() < 1e-8);
  // every component, fine steps: nearly lossless
  const Mesh_predictor pred(seq.number_of_vertices(), seq.triangles());
  const std::vector<std::uint8_t> all = encode_coddyac(Coddyac_projection(d, unsigned(d.number_of_components()), 22, 22), pred);
  MSC_CHECK(MSC::max_vertex_error(seq, decode_coddyac(all.data(), all.size(), seq.triangles(), pred)) < 1e-5 * d.diagonal);
  // the method's bytes are its stream's size plus the connectivity, and its decoded sequence
  // is the stream's decoding
  Coddyac_method m;
  std::size_t points = 0;
  const std::size_t mismatches = accounting_mismatches(m, seq, points);
  MSC_CHECK(points > 20);
  MSC_CHECK(mismatches == 0);
}

MSC_TEST_CASE("baselines/pca_affine_rigid_motion")
{
  // frame f = R_f frame 0 + t_f: after the affine alignment nothing is left to the PCA
  const std::size_t n = 9, F = 15;
  const MSC::Mesh_sequence seq = make_grid_sequence(n, F, [n](std::size_t v, std::size_t f, double* p) {
    const double x = double(v % n) / double(n - 1), y = double(v / n) / double(n - 1);
    const double z = 0.3 * std::sin(3 * x) * std::cos(2 * y);
    const double a = 0.2 * double(f), bta = 0.05 * double(f);
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(bta, Eigen::Vector3d::UnitX())).toRotationMatrix();
    const Eigen::Vector3d q = R * Eigen::Vector3d(x, y, z) + Eigen::Vector3d(0.1 * double(f), -0.05 * double(f), 0.02 * double(f * f));
    p[0] = q[0]; p[1] = q[1]; p[2] = q[2];
  });
  const Pca_decomposition plain(seq);
  const Pca_aligned_decomposition aligned(seq);
  const double var_plain = plain.eigenvalues.cwiseMax(0).sum(), var_aligned = aligned.decomposition.eigenvalues.cwiseMax(0).sum();
  MSC_CHECK(var_plain > 0.1);
  MSC_CHECK(var_aligned < 1e-8 * var_plain); // zero up to the maps' 2^-16 quantization
  // the maps are close to the true rigid motion (frame 1: rotation by 0.2 about z, 0.05 about x)
  const Eigen::Matrix3d R1 = (Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX())).toRotationMatrix();
  MSC_CHECK((aligned.motion.maps[1].leftCols<3>() - R1).cwiseAbs().maxCoeff() < 1e-4);
  // coded with one component: near exact; the decoder applies the maps the encoder used
  const Mesh_predictor pred(seq.number_of_vertices(), seq.triangles());
  const Pca_projection p(aligned.decomposition, 1, 16, 16);
  MSC::Mesh_sequence rec;
  const Pca_encoding e = encode_pca(p, Pca_variant::alexa_mueller, pred, &aligned.motion, &rec, &seq.triangles());
  const MSC::Mesh_sequence dec = decode_pca(e.bytes.data(), e.bytes.size(), seq.triangles(), pred);
  MSC_CHECK(dec.coordinates() == rec.coordinates());
  MSC_CHECK(MSC::max_vertex_error(seq, dec) < 4 * p.step);
  // without the alignment one component is far from enough
  const Pca_encoding e0 = encode_pca(Pca_projection(plain, 1, 16, 16), Pca_variant::alexa_mueller, pred);
  MSC_CHECK(MSC::max_vertex_error(seq, decode_pca(e0.bytes.data(), e0.bytes.size(), seq.triangles(), pred)) > 100 * MSC::max_vertex_error(seq, dec));
  check_damaged_streams(e.bytes, [&](const std::vector<std::uint8_t>& s) {
    return decode_pca(s.data(), s.size(), seq.triangles(), pred);
  });
  // accounting of the method
  Pca_method m(Pca_variant::alexa_mueller, true);
  std::size_t points = 0;
  const std::size_t mismatches = accounting_mismatches(m, seq, points);
  MSC_CHECK(points > 10);
  MSC_CHECK(mismatches == 0);
}

MSC_TEST_CASE("baselines/dynapack_known_truths")
{
  // A constant translation by a whole number of grid steps: the global box is [0, 255]^3, so
  // at 8 bits the step is 1 and the levels are the coordinates. ELP is exact from frame 1 on
  // except for the first vertex (temporal only: exact from frame 2 on).
  const std::size_t F = 26;
  const MSC::Mesh_sequence translated = make_moving_sheet(6, F, [](std::size_t f, std::size_t i, std::size_t j, double* y) {
    y[0] = 31.0 * double(j) + 4.0 * double(f);
    y[1] = 31.0 * double(i) + 4.0 * double(f);
    y[2] = 31.0 * double((i * 7 + j * 3) % 6) + 4.0 * double(f);
  });
  const MSC::internal::Quantization_grid g = global_grid(translated, 8);
  for(int a = 0; a < 3; ++a) MSC_REQUIRE(g.lo[a] == 0 && g.hi[a] == 255);
  const Mesh_predictor tp(translated.number_of_vertices(), translated.triangles());
  for(Dynapack_predictor kind : {Dynapack_predictor::elp, Dynapack_predictor::replica, Dynapack_predictor::adaptive}) {
    const Dynapack_encoding e = encode_dynapack(translated, 8, kind, tp);
    MSC_CHECK(e.nonzero_residuals[1] == 3); // the seed vertex, 3 axes
    for(std::size_t f = 2; f < F; ++f) MSC_CHECK(e.nonzero_residuals[f] == 0);
    // 3 x 36 x 25 residual coordinates after frame 0, all but 3 zero: under 0.8 bits each, most
    // of it the 9 adaptive models' learning
    MSC_CHECK(e.bytes.size() - e.frame0_bytes < 3 * 36 * 25 / 10);
    MSC_CHECK(decodes_the_grid_levels(translated, decode_dynapack(e.bytes.data(), e.bytes.size(), translated.triangles(), tp), 8));
  }
  // A rigid rotation (3 degrees per frame about an oblique axis through the sheet): Replica
  // follows the rotation, ELP does not.
  const MSC::Mesh_sequence rotated = make_moving_sheet(20, 30, [](std::size_t f, std::size_t i, std::size_t j, double* y) {
    const double t = 3.0 * M_PI / 180.0 * double(f), c = std::cos(t), s = std::sin(t);
    const double k[3] = {0.48, 0.6, 0.64}; // unit axis
    const double u = double(j) / 19.0 - 0.5, w = double(i) / 19.0 - 0.5;
    const double p[3] = {u, w, 0.15 * std::sin(6 * u) * std::cos(5 * w)}; // a bumpy sheet
    const double kp = k[0] * p[0] + k[1] * p[1] + k[2] * p[2];
    const double kx[3] = {k[1] * p[2] - k[2] * p[1], k[2] * p[0] - k[0] * p[2], k[0] * p[1] - k[1] * p[0]};
    for(int a = 0; a < 3; ++a) y[a] = p[a] * c + kx[a] * s + k[a] * kp * (1 - c); // Rodrigues
  });
  const Mesh_predictor rp(rotated.number_of_vertices(), rotated.triangles());
  const Dynapack_encoding elp = encode_dynapack(rotated, 14, Dynapack_predictor::elp, rp);
  const Dynapack_encoding rep = encode_dynapack(rotated, 14, Dynapack_predictor::replica, rp);
  MSC_CHECK(elp.frame0_bytes == rep.frame0_bytes); // the same spatial frame 0
  MSC_CHECK(double(rep.bytes.size() - rep.frame0_bytes) < 0.8 * double(elp.bytes.size() - elp.frame0_bytes));
  MSC_CHECK(decodes_the_grid_levels(rotated, decode_dynapack(rep.bytes.data(), rep.bytes.size(), rotated.triangles(), rp), 14));
  // the per-frame choice takes Replica on (nearly) every frame here, at one bit per frame
  const Dynapack_encoding ad = encode_dynapack(rotated, 14, Dynapack_predictor::adaptive, rp);
  MSC_CHECK(std::count(ad.frame_predictor.begin() + 1, ad.frame_predictor.end(), Dynapack_predictor::replica) >= 27);
  MSC_CHECK(double(ad.bytes.size()) < 1.01 * double(rep.bytes.size()));
  MSC_CHECK(decodes_the_grid_levels(rotated, decode_dynapack(ad.bytes.data(), ad.bytes.size(), rotated.triangles(), rp), 14));
}

#if defined(MSC_HAVE_MESHOPTIMIZER) && defined(MSC_HAVE_ZSTD)
MSC_TEST_CASE("baselines/meshopt_zstd")
{
  const MSC::Mesh_sequence seq = make_sequence(15, 20);
  for(unsigned bits : {6u, 10u, 16u}) {
    const std::vector<std::uint8_t> z = encode_meshopt_zstd(seq, bits);
    const MSC::Mesh_sequence d = decode_meshopt_zstd(z.data(), z.size());
    MSC_CHECK(decodes_the_grid_levels(seq, d, bits)); // the input's vertex order restored
    // the same triangles (their order changed with the vertex cache optimization)
    std::vector<std::array<std::size_t, 3> > a = seq.triangles(), b = d.triangles();
    auto canonical = [](std::vector<std::array<std::size_t, 3> >& ts) {
      for(auto& t : ts) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
      std::sort(ts.begin(), ts.end());
    };
    canonical(a); canonical(b);
    MSC_CHECK(a == b);
    MSC_CHECK(z.size() < encode_meshopt(seq, bits).bytes.size()); // zstd pays
  }
  Meshopt_zstd_method method;
  std::size_t points = 0;
  method.sweep(seq, [&](Coded_point& p) {
    const unsigned bits = unsigned(6 + points++);
    MSC_CHECK(p.bytes == encode_meshopt_zstd(seq, bits).size()); // connectivity is in the stream
    MSC_CHECK(decodes_the_grid_levels(seq, p.decoded, bits));
  });
  MSC_CHECK(points == 11);
  const std::vector<std::uint8_t> z = encode_meshopt_zstd(seq, 10);
  for(std::size_t n : {std::size_t(0), std::size_t(4), z.size() / 2, z.size() - 1})
    MSC_CHECK_THROWS(decode_meshopt_zstd(z.data(), n), MSC::Corrupted_stream_error, "");
}
#endif

MSC_TEST_CASE("data/baselines_on_cow")
{
  const std::filesystem::path dir = msc_test::require_data_dir() / "cow";
  if(!std::filesystem::exists(dir / "cow_frame0000.obj")) throw msc_test::Skip{"cow not in the shared data"};
  const MSC::Mesh_sequence seq = MSC::IO::read_mesh_sequence((dir / "cow_frame0000.obj").string(), {(dir / "cow.pc2").string()});
  const Mesh_predictor pred(seq.number_of_vertices(), seq.triangles());
  // grid: the half-step bound on a real sequence, and real entropy coding (far below 3 x 10 bits)
  const Grid_temporal_encoding e = encode_grid_temporal(seq, 10, pred);
  const MSC::Mesh_sequence d = decode_grid_temporal(e.bytes.data(), e.bytes.size(), seq.triangles(), pred);
  const MSC::internal::Quantization_grid g = global_grid(seq, 10);
  double worst = 0;
  for(std::size_t i = 0; i < seq.coordinates().size(); ++i)
    worst = std::max(worst, std::abs(seq.coordinates()[i] - d.coordinates()[i]) / g.step(int(i % 3)));
  MSC_CHECK(worst <= 0.5 + 1e-9);
  MSC_CHECK(MSC::bpvf(8 * e.bytes.size(), seq.number_of_vertices(), seq.number_of_frames()) < 20.0);
  // Dynapack: lossless on the grid on a real sequence, and space-time prediction well below the
  // temporal-only floor (measured at 10 bits: about half its size)
  for(Dynapack_predictor kind : {Dynapack_predictor::elp, Dynapack_predictor::replica, Dynapack_predictor::adaptive}) {
    const Dynapack_encoding de = encode_dynapack(seq, 10, kind, pred);
    MSC_CHECK(decodes_the_grid_levels(seq, decode_dynapack(de.bytes.data(), de.bytes.size(), seq.triangles(), pred), 10));
    MSC_CHECK(double(de.bytes.size()) < 0.7 * double(e.bytes.size()));
  }
  // PCA on the first 40 frames: every component and fine steps are nearly lossless
  MSC::Mesh_sequence part(seq.number_of_vertices(), seq.triangles());
  for(std::size_t f = 0; f < 40; ++f) part.append_frame(seq.frame(f));
  const Pca_decomposition pd(part);
  const Pca_encoding pe = encode_pca(Pca_projection(pd, 40, 22, 22), Pca_variant::coddyac, pred);
  const MSC::Mesh_sequence pdec = decode_pca(pe.bytes.data(), pe.bytes.size(), part.triangles(), pred);
  MSC_CHECK(MSC::kg_error(part, pdec) < 1e-3);
}

MSC_TEST_MAIN()
