// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the residual-coding stage: the scalar quantizer and the reconstruction, the lossy
// context-rANS residual coder (tables, chunks, section index) and the lossless float32 coder
// (the ordered-integer bijection, predictions, chunks), by exact round trips and known values;
// the residual trajectory basis against fields of known rank and energy.

#include "test_support.h"
#include "grid_mesh.h"

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/lossless_residual_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/quantization.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/residual_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/trajectory_basis.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/trajectory_basis_fitting.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace MSC = CGAL::Mesh_sequence_compression;
namespace MI = CGAL::Mesh_sequence_compression::internal;
using msc_test::Grid_mesh;
using msc_test::grid_mesh;

// ------------------------------------------------------------------------ quantization

MSC_TEST_CASE("quantization/rounding_and_dead_zone")
{
  // Rounding to nearest, halves away from zero, symmetric in sign.
  MSC_CHECK(MI::quantize_residual(0.0, 1.0) == 0);
  MSC_CHECK(MI::quantize_residual(0.49, 1.0) == 0 && MI::quantize_residual(-0.49, 1.0) == 0);
  MSC_CHECK(MI::quantize_residual(0.5, 1.0) == 1 && MI::quantize_residual(-0.5, 1.0) == -1);
  MSC_CHECK(MI::quantize_residual(2.5, 1.0) == 3 && MI::quantize_residual(-2.5, 1.0) == -3);
  MSC_CHECK(MI::quantize_residual(7.0, 0.5) == 4);   // 7 / 2 = 3.5
  MSC_CHECK(MI::quantize_residual(-0.3, 10.0) == -3); // step 0.1
  MSC_CHECK(MI::quantize_residual(1e9, 1.0) == 1000000000);
  // A dead zone: rounding 1/4 widens the zero bin to |r| < 3/4 step.
  MSC_CHECK(MI::quantize_residual(0.74, 1.0, 0.25) == 0 && MI::quantize_residual(-0.74, 1.0, 0.25) == 0);
  MSC_CHECK(MI::quantize_residual(0.75, 1.0, 0.25) == 1 && MI::quantize_residual(-0.75, 1.0, 0.25) == -1);
  MSC_CHECK(MI::quantize_residual(1.74, 1.0, 0.25) == 1 && MI::quantize_residual(1.75, 1.0, 0.25) == 2);
  // Error bound (1 - rounding) q, sign symmetry, monotonicity.
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0, 10);
  for(double rounding : {0.5, 0.3}) {
    const double q = 0.37, inv = 1 / q;
    double previous_r = -1e300;
    std::int32_t previous_n = std::numeric_limits<std::int32_t>::min();
    std::vector<double> rs(2000);
    for(double& r : rs) r = n(rng);
    std::sort(rs.begin(), rs.end());
    for(double r : rs) {
      const std::int32_t k = MI::quantize_residual(r, inv, rounding);
      MSC_CHECK(MI::quantize_residual(-r, inv, rounding) == -k);
      MSC_CHECK(std::abs(r - double(k) * q) <= (1 - rounding) * q * (1 + 1e-12));
      MSC_CHECK(r >= previous_r && k >= previous_n);
      previous_r = r;
      previous_n = k;
    }
  }
}

MSC_TEST_CASE("quantization/reconstruct_frame")
{
  const double prediction[6] = {1, 2, 3, -1, -2, -3};
  const std::int32_t values[6] = {0, 1, -2, 5, -7, 100000};
  const double step[3] = {0.5, 0.25, 2};
  double out[6];
  MI::reconstruct_frame(prediction, values, step, 2, out);
  const double expected[6] = {1, 2.25, -1, 1.5, -3.75, 199997};
  for(int i = 0; i < 6; ++i) MSC_CHECK(out[i] == expected[i]);
  // Quantize then reconstruct: within half a step of the original.
  const double original[6] = {1.3, 2.01, 2.2, -0.1, -2.6, -3};
  std::int32_t q[6];
  for(int i = 0; i < 6; ++i) q[i] = MI::quantize_residual(original[i] - prediction[i], 1 / step[i % 3]);
  MI::reconstruct_frame(prediction, q, step, 2, out);
  for(int i = 0; i < 6; ++i) MSC_CHECK(std::abs(out[i] - original[i]) <= step[i % 3] / 2);
}

// ------------------------------------------------------------------------ lossy residual coder

namespace {

// F frames of 3 V quantized residuals: mostly small (geometric magnitudes, random signs), a
// badly predicted region, the values around the escape threshold and the largest magnitudes.
std::vector<std::int32_t> test_residuals(std::size_t V, std::size_t F, unsigned seed)
{
  std::mt19937 rng(seed);
  std::geometric_distribution<int> g(0.45);
  std::vector<std::int32_t> n(3 * V * F);
  for(std::size_t i = 0; i < n.size(); ++i) {
    const std::size_t v = (i / 3) % V;
    std::int32_t x = g(rng);
    if(v % 17 < 3) x *= 40; // a region of large errors
    n[i] = rng() % 2 ? x : -x;
  }
  const std::int32_t special[] = {14, 15, 16, -14, -15, -16, 17, 30, 31, -31, 1000, -65536,
                                  (1 << 30) + 15, -((1 << 30) + 15), (1 << 30), 0};
  for(std::size_t i = 0; i < sizeof(special) / sizeof(special[0]) && 7 * i < n.size(); ++i) n[7 * i + 1] = special[i];
  return n;
}

std::vector<std::int32_t> decode_all(const MI::Residual_tables& t, const MI::Vertex_adjacency& adj,
                                     const std::vector<std::vector<std::uint8_t> >& chunks, std::size_t V,
                                     std::size_t F, std::size_t G)
{
  std::vector<std::int32_t> out(3 * V * F, 12345);
  for(std::size_t c = 0; c < chunks.size(); ++c) {
    const std::size_t f0 = c * G, nf = (std::min)(F, f0 + G) - f0;
    MI::decode_residual_chunk(t, adj, chunks[c].data(), chunks[c].size(), V, nf, out.data() + 3 * V * f0);
  }
  return out;
}

} // namespace

MSC_TEST_CASE("residual_coder/symbols_and_contexts")
{
  MSC_CHECK(MI::residual_symbol(0) == 15 && MI::residual_symbol(-14) == 1 && MI::residual_symbol(14) == 29);
  MSC_CHECK(MI::residual_symbol(-15) == 0 && MI::residual_symbol(15) == 30);
  MSC_CHECK(MI::residual_symbol(-100000) == 0 && MI::residual_symbol(1 << 30) == 30);
  MSC_CHECK(MI::residual_magnitude(std::numeric_limits<std::int32_t>::min()) == 0x80000000u);
  MSC_CHECK(MI::residual_context(0, 0, 0) == 0);
  MSC_CHECK(MI::residual_context(2, 5, 7) == MI::residual_contexts - 1);
  MSC_CHECK(MI::residual_context(1, 2, 1) == (1 * 6 + 2) * 3 + 1);
  // Neighbour classes: vertex 4 of a 3 x 3 grid has earlier neighbours 0, 1, 3.
  const Grid_mesh g = grid_mesh(3, 3);
  const MI::Vertex_adjacency adj = g.adjacency();
  MSC_REQUIRE(adj.earlier_end_ptr(4) - adj.earlier_begin(4) == 3);
  std::vector<std::uint8_t> mag(27, 0);
  unsigned nc[3];
  MI::neighbour_classes(adj, mag.data(), 0, nc);
  MSC_CHECK(nc[0] == 0 && nc[1] == 0 && nc[2] == 0); // no earlier neighbour
  mag[3 * 0 + 1] = 1;                                 // axis 1: sum 1 of 3: 2 s <= c
  mag[3 * 1 + 2] = 2; mag[3 * 3 + 2] = 2;             // axis 2: sum 4 of 3: 2 s <= 3 c
  MI::neighbour_classes(adj, mag.data(), 4, nc);
  MSC_CHECK(nc[0] == 1 && nc[1] == 2 && nc[2] == 3);
  mag[3 * 3 + 2] = 10;                                // sum 12 of 3: s <= 4 c
  MI::neighbour_classes(adj, mag.data(), 4, nc);
  MSC_CHECK(nc[2] == 4);
  mag[3 * 3 + 2] = 15;                                // sum 17 of 3
  MI::neighbour_classes(adj, mag.data(), 4, nc);
  MSC_CHECK(nc[2] == 5);
  // Frames per chunk: about 2^14 coordinates.
  MSC_CHECK(MI::default_frames_per_chunk(1) == 5462);
  MSC_CHECK(MI::default_frames_per_chunk(0) == 5462);
  MSC_CHECK(MI::default_frames_per_chunk(1000) == 6);
  MSC_CHECK(MI::default_frames_per_chunk(100000) == 1);
}

MSC_TEST_CASE("residual_coder/tables_round_trip")
{
  const Grid_mesh g = grid_mesh(10, 7);
  const MI::Vertex_adjacency adj = g.adjacency();
  const std::vector<std::int32_t> n = test_residuals(g.V(), 5, 1);
  MI::Residual_counts counts;
  MI::count_residuals(adj, n.data(), g.V(), 5, counts);
  std::uint64_t total = 0;
  for(const auto& c : counts.value) for(std::uint64_t k : c) total += k;
  MSC_CHECK(total == n.size());
  const MI::Residual_tables t = MI::residual_tables_from_counts(counts);
  const std::vector<std::uint8_t> bytes = MI::write_residual_tables(t);
  const MI::Residual_tables r = MI::read_residual_tables(bytes.data(), bytes.size());
  unsigned valid = 0;
  for(unsigned c = 0; c < MI::residual_contexts; ++c) {
    MSC_CHECK(r.value[c].valid() == t.value[c].valid());
    bool used = false;
    for(std::uint64_t k : counts.value[c]) used = used || k > 0;
    MSC_CHECK(t.value[c].valid() == used);
    valid += t.value[c].valid();
    if(!t.value[c].valid()) continue;
    for(unsigned s = 0; s < MI::residual_symbols; ++s) {
      MSC_CHECK(r.value[c].frequency(s) == t.value[c].frequency(s));
      if(counts.value[c][s] > 0) MSC_CHECK(t.value[c].frequency(s) > 0); // no coded symbol is impossible
    }
  }
  MSC_CHECK(valid > 10);
  for(unsigned a = 0; a < 3; ++a) {
    MSC_CHECK(r.escape[a].valid() == t.escape[a].valid() && t.escape[a].valid());
    for(unsigned s = 0; s < MI::residual_escape_symbols; ++s) MSC_CHECK(r.escape[a].frequency(s) == t.escape[a].frequency(s));
  }
  // No table at all: one "unused" bit each.
  const MI::Residual_tables none;
  const std::vector<std::uint8_t> nb = MI::write_residual_tables(none);
  const MI::Residual_tables rn = MI::read_residual_tables(nb.data(), nb.size());
  for(const MI::Rans_table& x : rn.value) MSC_CHECK(!x.valid());
  MSC_CHECK(nb.size() < 8);
  // Truncated tables are refused.
  MSC_CHECK_THROWS(MI::read_residual_tables(bytes.data(), bytes.size() / 3), MSC::Corrupted_stream_error, "tables");
}

MSC_TEST_CASE("residual_coder/chunks_round_trip")
{
  const Grid_mesh g = grid_mesh(11, 9);
  const MI::Vertex_adjacency adj = g.adjacency();
  const std::size_t V = g.V(), F = 13;
  for(unsigned seed : {1u, 2u}) {
    const std::vector<std::int32_t> n = test_residuals(V, F, seed);
    for(std::size_t G : {std::size_t(1), std::size_t(4), F}) {
      const auto coded = MI::encode_residuals(adj, n.data(), V, F, G, 1);
      MSC_CHECK(coded.second.size() == (F + G - 1) / G);
      const MI::Residual_tables t = MI::read_residual_tables(coded.first.data(), coded.first.size());
      MSC_CHECK(decode_all(t, adj, coded.second, V, F, G) == n);
      // Chunks are independent streams: the thread count changes nothing.
      MSC_CHECK(MI::encode_residuals(adj, n.data(), V, F, G, 3) == coded);
    }
  }
  // Structured data: all zeros, then one frame of constant large values (every one an escape).
  std::vector<std::int32_t> z(3 * V * 3, 0);
  for(std::size_t i = 3 * V * 2; i < z.size(); ++i) z[i] = i % 2 ? 70000 : -70000;
  const auto coded = MI::encode_residuals(adj, z.data(), V, 3, 1, 1);
  const MI::Residual_tables t = MI::read_residual_tables(coded.first.data(), coded.first.size());
  MSC_CHECK(decode_all(t, adj, coded.second, V, 3, 1) == z);
  MSC_CHECK(coded.second[0].size() < 16); // a frame of zeros costs nearly nothing
}

MSC_TEST_CASE("residual_coder/damaged_chunks")
{
  const Grid_mesh g = grid_mesh(8, 8);
  const MI::Vertex_adjacency adj = g.adjacency();
  const std::size_t V = g.V();
  const std::vector<std::int32_t> n = test_residuals(V, 2, 3);
  const auto coded = MI::encode_residuals(adj, n.data(), V, 2, 2, 1);
  const MI::Residual_tables t = MI::read_residual_tables(coded.first.data(), coded.first.size());
  const std::vector<std::uint8_t>& c = coded.second[0];
  std::vector<std::int32_t> out(3 * V * 2);
  MSC_CHECK_THROWS(MI::decode_residual_chunk(t, adj, c.data(), c.size() / 2, V, 2, out.data()), MSC::Corrupted_stream_error,
                   "section residuals");
  MSC_CHECK_THROWS(MI::decode_residual_chunk(t, adj, c.data(), 0, V, 2, out.data()), MSC::Corrupted_stream_error,
                   "section residuals");
  const MI::Residual_tables none;
  MSC_CHECK_THROWS(MI::decode_residual_chunk(none, adj, c.data(), c.size(), V, 2, out.data()), MSC::Corrupted_stream_error,
                   "a value in a context without a table");
}

MSC_TEST_CASE("residual_coder/section_index")
{
  const Grid_mesh g = grid_mesh(6, 5);
  const MI::Vertex_adjacency adj = g.adjacency();
  const std::size_t V = g.V(), F = 7, G = 3;
  const std::vector<std::int32_t> n = test_residuals(V, F, 4);
  const auto coded = MI::encode_residuals(adj, n.data(), V, F, G, 1);
  const double step[3] = {0.125, 1e-9, 3};
  const MI::Section_payload p = MI::write_residual_section(step, coded.first, G, coded.second);
  const MI::Residual_section_index ix = MI::read_residual_index(p.bytes.data(), p.bytes.size(), p.checked_prefix, V, F);
  MSC_CHECK(ix.step[0] == 0.125 && ix.step[1] == 1e-9 && ix.step[2] == 3);
  MSC_CHECK(ix.tables_size == coded.first.size() && std::memcmp(ix.tables, coded.first.data(), ix.tables_size) == 0);
  MSC_CHECK(ix.frames_per_chunk == G && ix.first_frame(2) == 6);
  MSC_REQUIRE(ix.chunks.number_of_chunks() == 3);
  for(std::size_t c = 0; c < 3; ++c) {
    MSC_CHECK(std::vector<std::uint8_t>(ix.chunks.data[c], ix.chunks.data[c] + ix.chunks.size[c]) == coded.second[c]);
    ix.chunks.check(c);
  }
  const MI::Residual_tables t = MI::read_residual_tables(ix.tables, ix.tables_size);
  MSC_CHECK(decode_all(t, adj, coded.second, V, F, G) == n);
  // Refused: a bad step, zero frames per chunk, a chunk count that does not match the frames.
  for(double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    const double s[3] = {1, bad, 1};
    const MI::Section_payload b = MI::write_residual_section(s, coded.first, G, coded.second);
    MSC_CHECK_THROWS(MI::read_residual_index(b.bytes.data(), b.bytes.size(), b.checked_prefix, V, F),
                     MSC::Corrupted_stream_error, "invalid quantizer step");
  }
  const MI::Section_payload zero = MI::write_residual_section(step, coded.first, 0, coded.second);
  MSC_CHECK_THROWS(MI::read_residual_index(zero.bytes.data(), zero.bytes.size(), zero.checked_prefix, V, F),
                   MSC::Corrupted_stream_error, "zero frames per chunk");
  MSC_CHECK_THROWS(MI::read_residual_index(p.bytes.data(), p.bytes.size(), p.checked_prefix, V, F + 3),
                   MSC::Corrupted_stream_error, "does not match");
  // A chunk too small for its values (a corrupted V).
  MSC_CHECK_THROWS(MI::read_residual_index(p.bytes.data(), p.bytes.size(), p.checked_prefix, std::size_t(1) << 26, F),
                   MSC::Corrupted_stream_error, "cannot be coded");
}

// ------------------------------------------------------------------------ lossless residual coder

namespace {

std::uint32_t bits_of(float x)
{
  std::uint32_t b;
  std::memcpy(&b, &x, 4);
  return b;
}

float float_of(std::uint32_t b)
{
  float x;
  std::memcpy(&x, &b, 4);
  return x;
}

} // namespace

MSC_TEST_CASE("lossless/ordered_float_bijection")
{
  const float denorm = std::numeric_limits<float>::denorm_min();
  MSC_CHECK(MI::float_to_ordered(0.0f) == 0);
  MSC_CHECK(MI::float_to_ordered(-0.0f) == -1);
  MSC_CHECK(MI::float_to_ordered(denorm) == 1);
  MSC_CHECK(MI::float_to_ordered(-denorm) == -2);
  MSC_CHECK(MI::float_to_ordered(FLT_MIN) == 0x00800000);
  MSC_CHECK(MI::float_to_ordered(1.0f) == 0x3F800000);
  MSC_CHECK(MI::float_to_ordered(FLT_MAX) == MI::max_ordered_float);
  MSC_CHECK(MI::float_to_ordered(-FLT_MAX) == MI::min_ordered_float);
  MSC_CHECK(bits_of(MI::ordered_to_float(-1)) == bits_of(-0.0f)); // the sign of zero survives
  MSC_CHECK(bits_of(MI::ordered_to_float(0)) == 0u);
  // Every finite float (a sample of the bit patterns, and the extremes): a bijection onto
  // consecutive integers, increasing with the value.
  std::vector<float> values = {-FLT_MAX, -1.0f, -FLT_MIN, -denorm, -0.0f, 0.0f, denorm, FLT_MIN, 1.0f, FLT_MAX};
  for(std::uint64_t b = 0; b <= 0xFFFFFFFFull; b += 65521) {
    const float x = float_of(std::uint32_t(b));
    if(std::isfinite(x)) values.push_back(x);
  }
  for(float x : values) {
    const std::int64_t o = MI::float_to_ordered(x);
    MSC_CHECK(o >= MI::min_ordered_float && o <= MI::max_ordered_float);
    MSC_CHECK(bits_of(MI::ordered_to_float(o)) == bits_of(x));
    if(x != FLT_MAX && x != 0.0f) {
      const float up = std::nextafter(x, FLT_MAX);
      MSC_CHECK(MI::float_to_ordered(up) == o + 1);
    }
  }
  std::sort(values.begin(), values.end(), [](float a, float b) {
    return a < b || (a == b && std::signbit(a) && !std::signbit(b));
  });
  for(std::size_t i = 1; i < values.size(); ++i)
    MSC_CHECK(MI::float_to_ordered(values[i - 1]) <= MI::float_to_ordered(values[i]));
  // Predictions are kept finite; differences are exact integers.
  MSC_CHECK(MI::lossless_prediction(std::numeric_limits<double>::quiet_NaN()) == 0.0f);
  MSC_CHECK(MI::lossless_prediction(1e300) == FLT_MAX && MI::lossless_prediction(-1e300) == -FLT_MAX);
  MSC_CHECK(MI::lossless_prediction(0.1) == 0.1f);
  MSC_CHECK(MI::is_float32(0.5) && MI::is_float32(-0.0) && !MI::is_float32(0.1) && !MI::is_float32(1e300));
  MSC_CHECK(MI::lossless_difference(1.0, 1.0) == 0);
  MSC_CHECK(MI::lossless_difference(double(std::nextafter(1.0f, 2.0f)), 1.0) == 1);
  MSC_CHECK(MI::lossless_difference(-0.0, 0.0) == -1);
  MSC_CHECK(MI::lossless_difference(FLT_MAX, -1e300) == MI::max_ordered_float - MI::min_ordered_float);
  MSC_CHECK(MI::lossless_bit_length(0) == 0 && MI::lossless_bit_length(1) == 1 && MI::lossless_bit_length(0xFFFFFFFFull) == 32);
}

namespace {

// F frames of float32 coordinates on a grid, a motion prediction of them, and the residuals.
struct Lossless_data
{
  std::vector<double> x, motion, residual;
};

Lossless_data lossless_data(const Grid_mesh& g, std::size_t F)
{
  const std::size_t N = 3 * g.V();
  Lossless_data d;
  d.x.resize(N * F);
  d.motion.resize(N * F);
  std::mt19937 rng(9);
  std::normal_distribution<double> noise(0, 1e-3);
  for(std::size_t f = 0; f < F; ++f)
    for(std::size_t j = 0; j < N; ++j) {
      const double truth = g.xyz[j] + 0.01 * double(f) * std::sin(double(j));
      d.x[N * f + j] = double(static_cast<float>(truth));
      d.motion[N * f + j] = truth + noise(rng);
    }
  // Extreme values: signed zeros, denormals, the largest floats, with predictions far off.
  const float specials[] = {-0.0f, 0.0f, std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::denorm_min(),
                            FLT_MAX, -FLT_MAX, FLT_MIN, 1e30f};
  for(std::size_t i = 0; i < sizeof(specials) / sizeof(specials[0]); ++i) {
    const std::size_t j = N * (1 + i % (F - 1)) + 13 * i;
    d.x[j] = double(specials[i]);
    d.motion[j] = i % 2 ? -1e300 : 0.5;
  }
  // A repeated pose: frame 5 is frame 2 (the copy mode's case).
  for(std::size_t j = 0; j < N; ++j) d.x[N * 5 + j] = d.x[N * 2 + j];
  d.residual.resize(N * F);
  for(std::size_t j = 0; j < N * F; ++j) d.residual[j] = d.x[j] - d.motion[j];
  return d;
}

// Encodes every chunk of `plan` and decodes it frame by frame: the float32 bit patterns must be
// those of the input.
void check_lossless_round_trip(const Grid_mesh& g, const std::vector<std::uint32_t>& cluster, std::size_t K,
                               const Lossless_data& d, const MI::Lossless_plan& plan, std::size_t F)
{
  const MI::Vertex_adjacency adj = g.adjacency();
  const std::size_t V = g.V(), N = 3 * V, G = plan.frames_per_chunk;
  for(std::size_t f0 = 0; f0 < F; f0 += G) {
    const std::size_t n = (std::min)(F, f0 + G) - f0;
    const std::vector<std::uint8_t> chunk =
      MI::encode_lossless_chunk(adj, cluster, plan, d.x.data(), d.motion.data(), d.residual.data(), V, f0, n);
    MI::Lossless_chunk_decoder dec(adj, cluster, K, chunk.data(), chunk.size(), V, f0, n);
    MSC_CHECK(dec.first_frame() == f0 && dec.frames() == n);
    for(std::size_t k = 0; k < n; ++k) {
      dec.decode_next(d.motion.data() + N * (f0 + k));
      MSC_REQUIRE(dec.decoded() == k + 1);
      bool same = true;
      for(std::size_t j = 0; j < N; ++j) same = same && bits_of(dec.frame(k)[j]) == bits_of(float(d.x[N * (f0 + k) + j]));
      MSC_CHECK(same);
    }
    // A truncated chunk is refused.
    bool thrown = false;
    try {
      MI::Lossless_chunk_decoder bad(adj, cluster, K, chunk.data(), chunk.size() / 2, V, f0, n);
      for(std::size_t k = 0; k < n; ++k) bad.decode_next(d.motion.data() + N * (f0 + k));
    } catch(const MSC::Corrupted_stream_error&) {
      thrown = true;
    }
    MSC_CHECK(thrown);
  }
}

} // namespace

MSC_TEST_CASE("lossless/chunks_round_trip_every_mode")
{
  const Grid_mesh g = grid_mesh(9, 7);
  const std::size_t K = 3, F = 12;
  std::vector<std::uint32_t> cluster(g.V());
  for(std::size_t v = 0; v < g.V(); ++v) cluster[v] = std::uint32_t((v % g.nx) * K / g.nx);
  const Lossless_data d = lossless_data(g, F);
  // Every mode in turn on every cluster, wherever available; copies of the chunk's first frame.
  for(std::size_t G : {std::size_t(4), F}) {
    MI::Lossless_plan plan;
    plan.frames_per_chunk = G;
    plan.K = K;
    plan.mode.assign(F * K, 0);
    plan.reference.assign(F * K, 0);
    for(std::size_t f = 0; f < F; ++f)
      for(std::size_t c = 0; c < K; ++c) {
        const unsigned mode = unsigned(f + 2 * c) % MI::lossless_modes;
        const std::size_t k = f % G;
        plan.mode[f * K + c] = std::uint8_t(MI::lossless_mode_available(mode, k) ? mode : MI::lossless_spatial);
        plan.reference[f * K + c] = std::uint32_t(f - k);
      }
    check_lossless_round_trip(g, cluster, K, d, plan, F);
  }
  // The encoder's own plan: the repeated pose is coded as a copy of frame 2.
  const MI::Vertex_adjacency adj = g.adjacency();
  const MI::Lossless_plan plan =
    MI::plan_lossless_coding(adj, cluster, K, d.x.data(), d.motion.data(), d.residual.data(), g.V(), F, 4, 1);
  MSC_CHECK(plan.frames_per_chunk >= 4 && plan.frames_per_chunk <= F);
  if(plan.frames_per_chunk >= 6)
    for(std::size_t c = 0; c < K; ++c)
      MSC_CHECK(plan.mode[5 * K + c] == MI::lossless_copy && plan.reference[5 * K + c] == 2);
  check_lossless_round_trip(g, cluster, K, d, plan, F);
  // The same choices whatever the thread count.
  const MI::Lossless_plan p3 =
    MI::plan_lossless_coding(adj, cluster, K, d.x.data(), d.motion.data(), d.residual.data(), g.V(), F, 4, 3);
  MSC_CHECK(p3.frames_per_chunk == plan.frames_per_chunk && p3.mode == plan.mode && p3.reference == plan.reference);
}

MSC_TEST_CASE("lossless/mode_availability_and_limits")
{
  MSC_CHECK(MI::lossless_mode_available(MI::lossless_motion, 0) && MI::lossless_mode_available(MI::lossless_spatial, 0));
  MSC_CHECK(!MI::lossless_mode_available(MI::lossless_temporal, 0) && MI::lossless_mode_available(MI::lossless_temporal, 1));
  MSC_CHECK(!MI::lossless_mode_available(MI::lossless_copy, 0) && MI::lossless_mode_available(MI::lossless_copy, 1));
  MSC_CHECK(!MI::lossless_mode_available(MI::lossless_temporal2, 1) && MI::lossless_mode_available(MI::lossless_temporal2, 2));
  MSC_CHECK(!MI::lossless_mode_available(MI::lossless_spatiotemporal2, 1));
  MSC_CHECK(!MI::lossless_mode_available(7, 5));
  MSC_CHECK(MI::lossless_cost(0) == 2 && MI::lossless_cost(1) == 14 && MI::lossless_cost(-8) == 26);
  const Grid_mesh g = grid_mesh(3, 3);
  const MI::Vertex_adjacency adj = g.adjacency();
  const std::vector<std::uint32_t> cluster(g.V(), 0);
  const std::uint8_t none[1] = {0};
  MSC_CHECK_THROWS(MI::Lossless_chunk_decoder(adj, cluster, 1, none, 1, g.V(), 0, 0), MSC::Corrupted_stream_error,
                   "exceeds the chunk size limit");
  const std::size_t too_many = std::size_t(MI::max_lossless_chunk_coordinates / (3 * g.V())) + 1;
  MSC_CHECK_THROWS(MI::Lossless_chunk_decoder(adj, cluster, 1, none, 1, g.V(), 0, too_many), MSC::Corrupted_stream_error,
                   "exceeds the chunk size limit");
}

// ------------------------------------------------------------------------ trajectory basis

namespace {

// A field of rank two on V vertices and n frames (3 V values per frame): E = c1 b1^T + c2 b2^T
// with b1, b2 orthonormal trajectories (3n) and c1, c2 orthogonal per-vertex coefficients, so
// its principal components are b1 and b2 with energies |c1|^2 > |c2|^2, exactly.
struct Rank_two_field
{
  std::vector<double> values, b1, b2, c1, c2;
};

Rank_two_field rank_two_field(std::size_t V, std::size_t n)
{
  Rank_two_field f;
  const double pi = 3.14159265358979323846;
  f.b1.resize(3 * n);
  f.b2.resize(3 * n);
  for(std::size_t i = 0; i < 3 * n; ++i) { // two modes of a sine series: orthogonal
    f.b1[i] = std::sin(pi * (double(i) + 0.5) / double(3 * n));
    f.b2[i] = std::sin(2 * pi * (double(i) + 0.5) / double(3 * n));
  }
  auto normalize = [](std::vector<double>& x) {
    double s = 0;
    for(double v : x) s += v * v;
    for(double& v : x) v /= std::sqrt(s);
  };
  normalize(f.b1);
  normalize(f.b2);
  f.c1.resize(V);
  f.c2.resize(V);
  for(std::size_t v = 0; v < V; ++v) {
    f.c1[v] = 3.0 * std::cos(2 * pi * double(v) / double(V));
    f.c2[v] = 1.0 * std::sin(2 * pi * double(v) / double(V));
  }
  f.values.assign(3 * V * n, 0.0);
  for(std::size_t t = 0; t < n; ++t)
    for(std::size_t v = 0; v < V; ++v)
      for(std::size_t a = 0; a < 3; ++a)
        f.values[3 * V * t + 3 * v + a] = f.c1[v] * f.b1[a * n + t] + f.c2[v] * f.b2[a * n + t];
  return f;
}

double dot(const std::vector<double>& x, const Eigen::VectorXd& y)
{
  double s = 0;
  for(std::size_t i = 0; i < x.size(); ++i) s += x[i] * y(Eigen::Index(i));
  return s;
}

} // namespace

MSC_TEST_CASE("trajectory_basis/components_of_a_rank_two_field")
{
  const Grid_mesh g = grid_mesh(4, 4); // 16 vertices
  const std::size_t V = g.V();
  for(std::size_t n : {std::size_t(3), std::size_t(10)}) { // 9 <= V: covariance; 30 > V: Gram matrix
    const Rank_two_field f = rank_two_field(V, n);
    double e1 = 0, e2 = 0;
    for(std::size_t v = 0; v < V; ++v) { e1 += f.c1[v] * f.c1[v]; e2 += f.c2[v] * f.c2[v]; }
    const MI::Trajectory_components c = MI::trajectory_components(f.values.data(), V, 0, n);
    MSC_REQUIRE(c.basis.cols() == 2); // the other eigenvalues are rounding noise
    MSC_CHECK_CLOSE(c.energy(0), e1, 1e-9 * e1);
    MSC_CHECK_CLOSE(c.energy(1), e2, 1e-9 * e1);
    MSC_CHECK_CLOSE(std::abs(dot(f.b1, c.basis.col(0))), 1.0, 1e-9);
    MSC_CHECK_CLOSE(std::abs(dot(f.b2, c.basis.col(1))), 1.0, 1e-9);
  }
  // Groups: equal lengths, none above the limit.
  MSC_CHECK(MI::basis_group_frames(200, 256) == 200 && MI::basis_group_frames(300, 256) == 150);
  MSC_CHECK(MI::basis_group_frames(513, 256) == 171 && MI::basis_group_frames(1, 256) == 1);
  std::size_t G = 0;
  const Rank_two_field f = rank_two_field(V, 7);
  const std::vector<MI::Trajectory_components> groups = MI::grouped_trajectory_components(f.values.data(), V, 7, G);
  MSC_CHECK(G == 7 && groups.size() == 1 && groups[0].frames == 7);
}

MSC_TEST_CASE("trajectory_basis/quantized_basis_within_its_step_and_the_sending_rule")
{
  const Grid_mesh g = grid_mesh(12, 12); // 144 vertices
  const MI::Vertex_adjacency adj = g.adjacency();
  const std::size_t V = g.V(), n = 8;
  const Rank_two_field f = rank_two_field(V, n);
  const MI::Trajectory_components c = MI::trajectory_components(f.values.data(), V, 0, n);
  for(double step : {1e-2, 1e-4}) {
    const MI::Basis_group_levels q = MI::quantize_trajectory_basis(c, step, 0.5);
    MSC_REQUIRE(q.components == 2);
    MSC_CHECK(q.step == step);
    // precision rule: 2^bits = sqrt(energy) / step, rounded
    MSC_CHECK(int(q.bits[0]) == int(std::round(std::log2(std::sqrt(c.energy(0)) / step))));
    const MI::Basis_group b = MI::dequantize_basis_group(q, V);
    double err = 0;
    std::vector<double> contribution(3 * V);
    for(std::size_t t = 0; t < n; ++t) {
      std::fill(contribution.begin(), contribution.end(), 0.0);
      MI::add_basis_contribution(b, t, V, contribution.data());
      for(std::size_t i = 0; i < 3 * V; ++i) err += std::pow(contribution[i] - f.values[3 * V * t + i], 2);
    }
    // what is left: the coefficients' rounding (step^2 / 12 each, 2 per vertex) and the
    // basis's, of the same order by the precision rule
    const double rms = std::sqrt(err / double(3 * V * n));
    std::cout << "  step " << step << ": bits " << int(q.bits[0]) << ", " << int(q.bits[1]) << ", RMS left " << rms << std::endl;
    MSC_CHECK(rms < step);
  }
  // A component whose coefficients' RMS is below the step is not sent.
  const double rms2 = std::sqrt(c.energy(1) / double(V));
  MSC_CHECK(MI::quantize_trajectory_basis(c, 1.5 * rms2, 0.5).components == 1);
  MSC_CHECK(MI::quantize_trajectory_basis(c, std::numeric_limits<double>::infinity(), 0.5).components == 0);
  // Nor one worth less than it costs: on 4 vertices with the step just below the RMS, its
  // energy is worth 4 x 1.02 x 12 / (2 ln 2) = 35 bits, its coefficients cost 8 bits and its
  // 24 coded entries (1 bit of precision) more than the rest. A finer step makes it pay.
  const Grid_mesh small = grid_mesh(2, 2);
  const Rank_two_field fs = rank_two_field(small.V(), n);
  const MI::Trajectory_components cs = MI::trajectory_components(fs.values.data(), small.V(), 0, n);
  const double rms0 = std::sqrt(cs.energy(0) / double(small.V()));
  MSC_CHECK(MI::quantize_trajectory_basis(cs, rms0 / 1.01, 0.5).components == 0);
  MSC_CHECK(MI::quantize_trajectory_basis(cs, rms0 / 100, 0.5).components >= 1);
}

MSC_TEST_CASE("trajectory_basis/group_round_trip_and_damage")
{
  const Grid_mesh g = grid_mesh(9, 7);
  const MI::Vertex_adjacency adj = g.adjacency();
  const std::size_t V = g.V(), n = 6;
  const Rank_two_field f = rank_two_field(V, n);
  const MI::Trajectory_components c = MI::trajectory_components(f.values.data(), V, 0, n);
  const MI::Basis_group_levels q = MI::quantize_trajectory_basis(c, 1e-3, 0.4);
  MSC_REQUIRE(q.components == 2);
  const std::vector<std::uint8_t> bytes = MI::encode_basis_group(q, adj);
  const MI::Basis_group_levels d = MI::decode_basis_group(bytes.data(), bytes.size(), adj, n);
  MSC_CHECK(d.components == q.components && d.step == q.step && d.bits == q.bits);
  MSC_CHECK(d.basis == q.basis && d.coefficients == q.coefficients);
  // An empty group is one byte.
  MI::Basis_group_levels empty;
  empty.frames = n;
  const std::vector<std::uint8_t> e = MI::encode_basis_group(empty, adj);
  MSC_CHECK(e.size() == 1 && MI::decode_basis_group(e.data(), e.size(), adj, n).components == 0);
  // Damage: truncation, an impossible count, bits out of range, trailing bytes.
  const char* what = "section residual_basis";
  MSC_CHECK_THROWS(MI::decode_basis_group(bytes.data(), bytes.size() / 2, adj, n), MSC::Corrupted_stream_error, what);
  MSC_CHECK_THROWS(MI::decode_basis_group(bytes.data(), 5, adj, n), MSC::Corrupted_stream_error, what);
  std::vector<std::uint8_t> b = bytes;
  b[0] = 100; // more components than 3n
  MSC_CHECK_THROWS(MI::decode_basis_group(b.data(), b.size(), adj, n), MSC::Corrupted_stream_error, "number of components");
  b = bytes;
  b[9] = 0; // the first component's bits
  MSC_CHECK_THROWS(MI::decode_basis_group(b.data(), b.size(), adj, n), MSC::Corrupted_stream_error, "basis bits");
  b = e;
  b.push_back(7);
  MSC_CHECK_THROWS(MI::decode_basis_group(b.data(), b.size(), adj, n), MSC::Corrupted_stream_error, "unexpected bytes");
  // Random garbage after a valid prefix never crashes: it throws or decodes something bounded.
  std::mt19937 rng(5);
  for(int trial = 0; trial < 50; ++trial) {
    b = bytes;
    for(std::size_t i = 11; i < b.size(); ++i) b[i] = std::uint8_t(rng());
    try {
      const MI::Basis_group_levels x = MI::decode_basis_group(b.data(), b.size(), adj, n);
      for(std::int32_t l : x.coefficients) MSC_CHECK(std::abs(l) <= MI::max_basis_coefficient_level);
    } catch(const MSC::Corrupted_stream_error&) {
    }
  }
  // The section index: groups of frames, their number checked against the frames.
  const MI::Section_payload s = MI::write_basis_section(4, {bytes, e});
  const MI::Basis_section_index ix = MI::read_basis_index(s.bytes.data(), s.bytes.size(), s.checked_prefix, 7);
  MSC_CHECK(ix.group_frames == 4 && ix.groups.number_of_chunks() == 2 && ix.frames_of(1, 7) == 3);
  MSC_CHECK_THROWS(MI::read_basis_index(s.bytes.data(), s.bytes.size(), s.checked_prefix, 9), MSC::Corrupted_stream_error,
                   "number of chunks");
}

MSC_TEST_MAIN()
