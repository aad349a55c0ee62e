// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the entropy-coding layer (range coder, models, byte I/O, CRC32) and of the static
// (reference-frame) mesh coder.

#include "test_support.h"

#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Range_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Rans_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>
#ifndef MSC_RANGE_CODER_ONLY
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/Static_mesh_coder.h>
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace MSC = CGAL::Mesh_sequence_compression;
namespace MI = CGAL::Mesh_sequence_compression::internal;

namespace {

double empirical_entropy_bits(const std::vector<unsigned>& s, unsigned n)
{
  std::vector<double> c(n, 0.0);
  for(unsigned x : s) c[x] += 1.0;
  double h = 0.0;
  for(double k : c)
    if(k > 0) h -= k * std::log2(k / double(s.size()));
  return h;
}

} // namespace

// ------------------------------------------------------------------------ range coder

MSC_TEST_CASE("range_coder/binary_round_trip")
{
  std::mt19937 rng(1);
  std::vector<unsigned> bits(200000);
  for(std::size_t i = 0; i < bits.size(); ++i)
    bits[i] = (rng() % 1000) < (i < 100000 ? 30u : 700u); // skew changes half way
  MI::Range_encoder enc;
  std::vector<MI::Adaptive_bit_model> models(4);
  std::vector<MI::Fast_adaptive_bit_model> fast(4);
  for(std::size_t i = 0; i < bits.size(); ++i) {
    if(i & 1) enc.encode_bit(models[i % 4], bits[i]);
    else enc.encode_bit(fast[i % 4], bits[i]);
  }
  std::vector<std::uint8_t> buf = enc.finish();
  MI::Range_decoder dec(buf.data(), buf.size());
  std::vector<MI::Adaptive_bit_model> dmodels(4);
  std::vector<MI::Fast_adaptive_bit_model> dfast(4);
  std::size_t errors = 0;
  for(std::size_t i = 0; i < bits.size(); ++i) {
    const unsigned b = (i & 1) ? dec.decode_bit(dmodels[i % 4]) : dec.decode_bit(dfast[i % 4]);
    errors += (b != bits[i]);
  }
  MSC_CHECK(errors == 0);
  MSC_CHECK(!dec.failed());
  MSC_CHECK(dec.position() == buf.size()); // reads exactly what was written
}

MSC_TEST_CASE("range_coder/symbol_round_trip")
{
  std::mt19937 rng(2);
  for(unsigned n : {2u, 3u, 7u, 16u, 17u, 33u, 256u, 1000u, 4096u}) {
    std::vector<unsigned> s(100000);
    std::geometric_distribution<unsigned> geo(n > 100 ? 0.02 : 0.3);
    for(unsigned& x : s) x = (rng() % 8 == 0) ? unsigned(rng() % n) : std::min(n - 1, geo(rng));
    s[0] = n - 1; s[1] = 0;
    MI::Range_encoder enc;
    MI::Adaptive_symbol_model m(n);
    MI::Small_symbol_model<40> small(std::min(n, 40u));
    for(unsigned x : s) {
      enc.encode_symbol(m, x);
      enc.encode_symbol(small, x % std::min(n, 40u));
    }
    std::vector<std::uint8_t> buf = enc.finish();
    MI::Range_decoder dec(buf.data(), buf.size());
    MI::Adaptive_symbol_model dm(n);
    MI::Small_symbol_model<40> dsmall(std::min(n, 40u));
    std::size_t errors = 0;
    for(unsigned x : s) {
      errors += dec.decode_symbol(dm) != x;
      errors += dec.decode_symbol(dsmall) != x % std::min(n, 40u);
    }
    MSC_CHECK(errors == 0);
    MSC_CHECK(!dec.failed());
    MSC_CHECK(dec.position() == buf.size());
  }
}

MSC_TEST_CASE("range_coder/integer_and_mixed_round_trip")
{
  std::mt19937 rng(3);
  const std::vector<std::int32_t> special = {0, 1, -1, 2, -2, 3, 127, -128, 65535, -65536,
    std::numeric_limits<std::int32_t>::max(), std::numeric_limits<std::int32_t>::min(),
    std::numeric_limits<std::int32_t>::max() - 1, std::numeric_limits<std::int32_t>::min() + 1};
  const std::vector<std::uint32_t> uspecial = {0u, 1u, 2u, 0xFFFFFFFFu, 0xFFFFFFFEu, 0x80000000u, 0x7FFFFFFFu};
  struct Item { int kind; std::uint32_t v; unsigned n; };
  std::vector<Item> items;
  std::normal_distribution<double> gauss(0.0, 40.0);
  for(int i = 0; i < 300000; ++i) {
    const int kind = int(rng() % 6);
    Item it{kind, 0, 0};
    switch(kind) {
      case 0: it.v = static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(gauss(rng)))); break;
      case 1: it.v = special[rng() % special.size()]; break;
      case 2: it.v = (rng() % 3 == 0) ? uspecial[rng() % uspecial.size()] : std::uint32_t(rng() >> (rng() % 32)); break;
      case 3: it.n = rng() % 33; it.v = it.n == 32 ? std::uint32_t(rng()) : std::uint32_t(rng()) & ((1u << it.n) - 1u); break;
      case 4: it.v = rng() % 2; break;
      case 5: it.n = 1 + std::uint32_t(rng()) % (rng() % 2 ? 100u : 0xFFFFFFFFu); it.v = std::uint32_t(rng()) % it.n; break;
    }
    items.push_back(it);
  }
  MI::Range_encoder enc;
  MI::Adaptive_integer_model sm, um;
  MI::Adaptive_bit_model bm;
  for(const Item& it : items) {
    switch(it.kind) {
      case 0: case 1: enc.encode_signed(sm, static_cast<std::int32_t>(it.v)); break;
      case 2: enc.encode_unsigned(um, it.v); break;
      case 3: enc.encode_bits(it.v, it.n); break;
      case 4: enc.encode_bit(bm, it.v); break;
      case 5: enc.encode_uniform(it.v, it.n); break;
    }
  }
  std::vector<std::uint8_t> buf = enc.finish();
  MI::Range_decoder dec(buf.data(), buf.size());
  MI::Adaptive_integer_model dsm, dum;
  MI::Adaptive_bit_model dbm;
  std::size_t errors = 0;
  for(const Item& it : items) {
    std::uint32_t v = 0;
    switch(it.kind) {
      case 0: case 1: v = static_cast<std::uint32_t>(dec.decode_signed(dsm)); break;
      case 2: v = dec.decode_unsigned(dum); break;
      case 3: v = dec.decode_bits(it.n); break;
      case 4: v = dec.decode_bit(dbm); break;
      case 5: v = dec.decode_uniform(it.n); break;
    }
    errors += v != it.v;
  }
  MSC_CHECK(errors == 0);
  MSC_CHECK(!dec.failed());
  MSC_CHECK(dec.position() == buf.size());
}

MSC_TEST_CASE("range_coder/empty_and_tiny_streams")
{
  MI::Range_encoder enc;
  std::vector<std::uint8_t> buf = enc.finish();
  MSC_CHECK(buf.size() == 4);
  MI::Range_decoder dec(buf.data(), buf.size());
  MSC_CHECK(!dec.failed());
  MI::Range_decoder none(nullptr, 0);
  MSC_CHECK(none.overrun());
  MSC_CHECK_THROWS(none.check("test"), MSC::Corrupted_stream_error, "truncated");
}

// Coded size vs the empirical (zero-order) entropy of the message itself, on i.i.d. skewed
// sources of 10^6 symbols. Adaptive models pay a learning cost, kept below 1%.
MSC_TEST_CASE("range_coder/within_one_percent_of_entropy")
{
  std::mt19937 rng(4);
  const std::size_t n = 1000000;
  { // binary, P(1) = 0.1 (H = 0.469 bit)
    std::vector<unsigned> s(n);
    for(unsigned& x : s) x = (rng() % 1000) < 100;
    MI::Range_encoder enc;
    MI::Adaptive_bit_model m;
    for(unsigned x : s) enc.encode_bit(m, x);
    const double bits = 8.0 * enc.finish().size();
    const double h = empirical_entropy_bits(s, 2);
    std::cout << "  binary p=0.1: " << bits / n << " bits/symbol, entropy " << h / n
              << ", excess " << 100.0 * (bits / h - 1.0) << "%" << std::endl;
    MSC_CHECK(bits <= 1.01 * h);
    MSC_CHECK(bits >= h - 64); // cannot beat the entropy (up to the model's learning)
  }
  { // binary, P(1) = 0.02 (H = 0.141 bit), with the slower model
    std::vector<unsigned> s(n);
    for(unsigned& x : s) x = (rng() % 1000) < 20;
    MI::Range_encoder enc;
    MI::Basic_adaptive_bit_model<9> m;
    for(unsigned x : s) enc.encode_bit(m, x);
    const double bits = 8.0 * enc.finish().size();
    const double h = empirical_entropy_bits(s, 2);
    std::cout << "  binary p=0.02 (shift 9): " << bits / n << " bits/symbol, entropy " << h / n
              << ", excess " << 100.0 * (bits / h - 1.0) << "%" << std::endl;
    MSC_CHECK(bits <= 1.01 * h);
  }
  for(unsigned alphabet : {8u, 64u, 1024u}) { // geometric-like skewed distributions
    std::vector<unsigned> s(n);
    std::geometric_distribution<unsigned> geo(alphabet == 8 ? 0.5 : (alphabet == 64 ? 0.15 : 0.01));
    for(unsigned& x : s) x = std::min(alphabet - 1, geo(rng));
    MI::Range_encoder enc;
    MI::Adaptive_symbol_model m(alphabet);
    for(unsigned x : s) enc.encode_symbol(m, x);
    const double bits = 8.0 * enc.finish().size();
    const double h = empirical_entropy_bits(s, alphabet);
    std::cout << "  " << alphabet << " symbols: " << bits / n << " bits/symbol, entropy " << h / n
              << ", excess " << 100.0 * (bits / h - 1.0) << "%" << std::endl;
    MSC_CHECK(bits <= 1.01 * h);
    MSC_CHECK(bits >= h - 64 * alphabet);
  }
}

MSC_TEST_CASE("range_coder/truncated_and_garbage_input")
{
  std::mt19937 rng(5);
  MI::Range_encoder enc;
  MI::Adaptive_integer_model m;
  std::vector<std::int32_t> v(2000);
  for(auto& x : v) x = std::int32_t(rng() % 2001) - 1000;
  for(auto x : v) enc.encode_signed(m, x);
  std::vector<std::uint8_t> buf = enc.finish();
  for(std::size_t len : {std::size_t(0), std::size_t(1), std::size_t(3), buf.size() / 2, buf.size() - 1}) {
    MI::Range_decoder dec(buf.data(), len);
    MI::Adaptive_integer_model dm;
    for(std::size_t i = 0; i < v.size(); ++i) (void)dec.decode_signed(dm);
    MSC_CHECK(dec.overrun());
    MSC_CHECK(dec.position() <= len);
  }
  // Random garbage through every kind of model: no crash, results in range.
  for(int trial = 0; trial < 200; ++trial) {
    std::vector<std::uint8_t> g(1 + rng() % 64);
    for(auto& b : g) b = std::uint8_t(rng());
    if(trial % 4 == 0) std::fill(g.begin(), g.begin() + std::min<std::size_t>(4, g.size()), 0xFF);
    MI::Range_decoder dec(g.data(), g.size());
    MI::Adaptive_symbol_model sm(1 + 1 + rng() % 4095);
    MI::Small_symbol_model<5> ssm;
    MI::Adaptive_integer_model im;
    MI::Adaptive_bit_model bm;
    bool in_range = true;
    for(int i = 0; i < 500; ++i) {
      in_range = in_range && dec.decode_symbol(sm) < sm.number_of_symbols();
      in_range = in_range && dec.decode_symbol(ssm) < 5;
      (void)dec.decode_signed(im);
      (void)dec.decode_unsigned(im);
      in_range = in_range && dec.decode_bit(bm) < 2;
      in_range = in_range && dec.decode_bits(13) < (1u << 13);
      in_range = in_range && dec.decode_uniform(1000003u) < 1000003u;
      in_range = in_range && dec.decode_uniform(7u) < 7u;
    }
    MSC_CHECK(in_range);
    MSC_CHECK(dec.failed()); // 500 iterations cannot fit in 64 bytes
  }
}

// ------------------------------------------------------------------------ rANS

namespace {

MI::Rans_table table_of(const std::vector<unsigned>& s, unsigned n)
{
  std::vector<std::uint64_t> count(n, 0);
  for(unsigned x : s) ++count[x];
  std::uint32_t freq[MI::rans_max_symbols];
  MI::Rans_table t;
  if(MI::normalize_rans_frequencies(count.data(), n, freq)) t.set(freq, n);
  return t;
}

} // namespace

MSC_TEST_CASE("rans/normalized_frequencies")
{
  std::mt19937 rng(11);
  for(int trial = 0; trial < 2000; ++trial) {
    const unsigned n = 2 + rng() % 31;
    std::vector<std::uint64_t> count(n);
    for(auto& c : count) c = (rng() % 3 == 0) ? 0 : (trial % 2 ? rng() % 5 : rng() % 1000000);
    if(trial % 7 == 0) { std::fill(count.begin(), count.end(), 0); count[rng() % n] = 1 + rng() % 100; } // one symbol
    std::uint32_t freq[MI::rans_max_symbols];
    const bool any = std::any_of(count.begin(), count.end(), [](std::uint64_t c) { return c > 0; });
    MSC_REQUIRE(MI::normalize_rans_frequencies(count.data(), n, freq) == any);
    if(!any) continue;
    std::uint32_t sum = 0;
    bool ok = true;
    for(unsigned k = 0; k < n; ++k) {
      sum += freq[k];
      ok = ok && (count[k] == 0 ? freq[k] == 0 || freq[k] == 1 : freq[k] >= 1) && freq[k] < MI::rans_total;
    }
    MSC_CHECK(ok && sum == MI::rans_total);
    MI::Rans_table t;
    MSC_CHECK(t.set(freq, n));
  }
  // Invalid tables are refused.
  std::uint32_t bad[3] = {4096, 0, 0};
  MI::Rans_table t;
  MSC_CHECK(!t.set(bad, 3)); // a certain symbol (the decoder's work bound needs every symbol to cost)
  std::uint32_t bad2[3] = {100, 200, 300};
  MSC_CHECK(!t.set(bad2, 3) && !t.valid());
}

MSC_TEST_CASE("rans/round_trip_and_within_one_percent_of_entropy")
{
  std::mt19937 rng(12);
  const std::size_t n = 1000000;
  for(double p : {0.5, 0.15, 0.03}) { // geometric-like sources over 31 symbols, and raw bits
    std::geometric_distribution<unsigned> geo(p);
    std::vector<unsigned> s(n);
    std::vector<std::uint32_t> raw(n / 100);
    for(unsigned& x : s) x = std::min(30u, geo(rng));
    for(auto& r : raw) r = rng();
    const MI::Rans_table t = table_of(s, 31);
    MI::Rans_encoder enc;
    for(std::size_t i = 0; i < n; ++i) {
      enc.put_symbol(t, s[i]);
      if(i % 100 == 0) enc.put_bits(raw[i / 100], 1 + unsigned(i / 100) % 32);
    }
    const std::vector<std::uint8_t> bytes = enc.finish();
    MI::Rans_decoder dec(bytes.data(), bytes.size());
    bool same = true;
    for(std::size_t i = 0; i < n; ++i) {
      same = same && dec.get_symbol(t) == s[i];
      if(i % 100 == 0) {
        const unsigned k = 1 + unsigned(i / 100) % 32;
        same = same && dec.get_bits(k) == (k == 32 ? raw[i / 100] : raw[i / 100] & ((1u << k) - 1u));
      }
    }
    MSC_CHECK(same);
    dec.check("test"); // the final state and length match
    double raw_bits = 0;
    for(std::size_t j = 0; j < raw.size(); ++j) raw_bits += 1 + double(j % 32);
    const double bits = 8.0 * double(bytes.size()) - raw_bits;
    const double h = empirical_entropy_bits(s, 31);
    std::cout << "  rANS geometric p=" << p << ": " << bits / n << " bits/symbol, entropy " << h / n << ", excess "
              << 100.0 * (bits / h - 1.0) << "%" << std::endl;
    MSC_CHECK(bits <= 1.01 * h + 64);
    MSC_CHECK(bits >= h - 64);
  }
  // Empty stream: four bytes, decodes to the initial state.
  MI::Rans_encoder enc;
  const std::vector<std::uint8_t> empty = enc.finish();
  MSC_CHECK(empty.size() == 4);
  MI::Rans_decoder dec(empty.data(), empty.size());
  dec.check("empty");
}

MSC_TEST_CASE("rans/truncated_and_garbage_input")
{
  std::mt19937 rng(13);
  std::vector<unsigned> s(5000);
  std::geometric_distribution<unsigned> geo(0.2);
  for(unsigned& x : s) x = std::min(30u, geo(rng));
  const MI::Rans_table t = table_of(s, 31);
  MI::Rans_encoder enc;
  for(unsigned x : s) enc.put_symbol(t, x);
  const std::vector<std::uint8_t> bytes = enc.finish();
  // Every truncation and every single-byte change is detected at the end (state or length).
  std::size_t detected = 0, tries = 0;
  for(std::size_t len = 0; len < bytes.size(); len += 1 + len / 8) {
    MI::Rans_decoder dec(bytes.data(), len);
    for(std::size_t i = 0; i < s.size(); ++i) (void)dec.get_symbol(t);
    ++tries;
    try { dec.check("truncated"); } catch(const MSC::Corrupted_stream_error&) { ++detected; }
  }
  MSC_CHECK(detected == tries);
  detected = tries = 0;
  for(std::size_t at = 0; at < bytes.size(); at += 1 + at / 4) {
    std::vector<std::uint8_t> b = bytes;
    b[at] ^= std::uint8_t(1 + rng() % 255);
    MI::Rans_decoder dec(b.data(), b.size());
    for(std::size_t i = 0; i < s.size(); ++i) (void)dec.get_symbol(t);
    ++tries;
    try { dec.check("flipped"); } catch(const MSC::Corrupted_stream_error&) { ++detected; }
  }
  MSC_CHECK(detected == tries);
  // Garbage: symbols stay in range, no crash, bits bounded.
  for(int trial = 0; trial < 200; ++trial) {
    std::vector<std::uint8_t> g(rng() % 40);
    for(auto& x : g) x = std::uint8_t(rng());
    MI::Rans_decoder dec(g.data(), g.size());
    bool in_range = true;
    for(int i = 0; i < 300; ++i) {
      in_range = in_range && dec.get_symbol(t) < 31;
      in_range = in_range && dec.get_bits(7) < 128;
    }
    MSC_CHECK(in_range);
    MSC_CHECK_THROWS(dec.check("garbage"), MSC::Corrupted_stream_error, "garbage");
  }
}

// ------------------------------------------------------------------------ byte I/O

MSC_TEST_CASE("byte_io/known_values")
{
  const char* s = "123456789";
  MSC_CHECK(MI::crc32(reinterpret_cast<const std::uint8_t*>(s), 9) == 0xCBF43926u);
  MSC_CHECK(MI::crc32(nullptr, 0) == 0u);

  std::vector<std::uint8_t> buf;
  MI::Byte_writer w(buf);
  w.write_varint(0);
  w.write_varint(127);
  w.write_varint(128);
  w.write_varint(300);
  w.write_varint(624485);
  w.write_varint(std::numeric_limits<std::uint64_t>::max());
  const std::vector<std::uint8_t> expected = {0x00, 0x7F, 0x80, 0x01, 0xAC, 0x02, 0xE5, 0x8E, 0x26,
    0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x01};
  MSC_CHECK(buf == expected);
  w.write_u32(0x04030201u);
  w.write_u16(0xBEEF);
  w.write_f64(-1.5e-300);
  w.write_signed_varint(-3);
  w.write_signed_varint(std::numeric_limits<std::int64_t>::min());
  MSC_CHECK(buf[19] == 1 && buf[20] == 2 && buf[21] == 3 && buf[22] == 4);

  MI::Byte_reader r(buf.data(), buf.size(), "test");
  MSC_CHECK(r.read_varint() == 0);
  MSC_CHECK(r.read_varint() == 127);
  MSC_CHECK(r.read_varint() == 128);
  MSC_CHECK(r.read_varint() == 300);
  MSC_CHECK(r.read_count(1000000, "n") == 624485);
  MSC_CHECK(r.read_varint() == std::numeric_limits<std::uint64_t>::max());
  MSC_CHECK(r.read_u32() == 0x04030201u);
  MSC_CHECK(r.read_u16() == 0xBEEF);
  MSC_CHECK(r.read_f64() == -1.5e-300);
  MSC_CHECK(r.read_signed_varint() == -3);
  MSC_CHECK(r.read_signed_varint() == std::numeric_limits<std::int64_t>::min());
  MSC_CHECK(r.at_end());
  MSC_CHECK_THROWS(r.read_u8(), MSC::Corrupted_stream_error, "test: truncated");
}

MSC_TEST_CASE("byte_io/bad_input")
{
  const std::vector<std::uint8_t> longv(11, 0x80);
  MI::Byte_reader r1(longv.data(), longv.size(), "hdr");
  MSC_CHECK_THROWS(r1.read_varint(), MSC::Corrupted_stream_error, "varint");
  const std::vector<std::uint8_t> over = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x02};
  MI::Byte_reader r2(over.data(), over.size(), "hdr");
  MSC_CHECK_THROWS(r2.read_varint(), MSC::Corrupted_stream_error, "overflows");
  const std::vector<std::uint8_t> trunc = {0x80, 0x80};
  MI::Byte_reader r3(trunc.data(), trunc.size(), "hdr");
  MSC_CHECK_THROWS(r3.read_varint(), MSC::Corrupted_stream_error, "truncated");
  const std::vector<std::uint8_t> big = {0xE8, 0x07}; // 1000
  MI::Byte_reader r4(big.data(), big.size(), "hdr");
  MSC_CHECK_THROWS(r4.read_count(999, "vertex count"), MSC::Corrupted_stream_error, "vertex count");
  MI::Byte_reader r5(big.data(), big.size(), "hdr");
  MSC_CHECK_THROWS(r5.read_bytes(3), MSC::Corrupted_stream_error, "truncated");
  MSC_CHECK_THROWS(r5.read_u32(), MSC::Corrupted_stream_error, "truncated");
  MSC_CHECK(r5.read_u16() == 0x07E8);
}

// ------------------------------------------------------------------------ static mesh coder
#ifndef MSC_RANGE_CODER_ONLY
namespace {

typedef MI::Static_mesh_triangle Tri;
struct Test_mesh { std::vector<double> xyz; std::vector<Tri> tris; std::size_t V() const { return xyz.size() / 3; } };

Test_mesh icosphere(int levels, double r = 1.0, std::array<double, 3> c = {{0, 0, 0}})
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3> > p = {{{-1, t, 0}}, {{1, t, 0}}, {{-1, -t, 0}}, {{1, -t, 0}}, {{0, -1, t}}, {{0, 1, t}},
    {{0, -1, -t}}, {{0, 1, -t}}, {{t, 0, -1}}, {{t, 0, 1}}, {{-t, 0, -1}}, {{-t, 0, 1}}};
  std::vector<Tri> f = {{{0, 11, 5}}, {{0, 5, 1}}, {{0, 1, 7}}, {{0, 7, 10}}, {{0, 10, 11}}, {{1, 5, 9}}, {{5, 11, 4}},
    {{11, 10, 2}}, {{10, 7, 6}}, {{7, 1, 8}}, {{3, 9, 4}}, {{3, 4, 2}}, {{3, 2, 6}}, {{3, 6, 8}}, {{3, 8, 9}}, {{4, 9, 5}},
    {{2, 4, 11}}, {{6, 2, 10}}, {{8, 6, 7}}, {{9, 8, 1}}};
  for(int l = 0; l < levels; ++l) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto m = [&](std::size_t a, std::size_t b) {
      auto k = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(k);
      if(it != mid.end()) return it->second;
      p.push_back({{(p[a][0] + p[b][0]) / 2, (p[a][1] + p[b][1]) / 2, (p[a][2] + p[b][2]) / 2}});
      mid[k] = p.size() - 1;
      return p.size() - 1;
    };
    std::vector<Tri> g;
    for(const Tri& tr : f) {
      const std::size_t a = m(tr[0], tr[1]), b = m(tr[1], tr[2]), cc = m(tr[2], tr[0]);
      g.push_back({{tr[0], a, cc}}); g.push_back({{tr[1], b, a}}); g.push_back({{tr[2], cc, b}}); g.push_back({{a, b, cc}});
    }
    f.swap(g);
  }
  Test_mesh out;
  for(auto& q : p) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    for(int a = 0; a < 3; ++a) out.xyz.push_back(c[a] + r * q[a] / n);
  }
  out.tris = f;
  return out;
}

Test_mesh grid(std::size_t nx, std::size_t ny)
{
  Test_mesh g;
  for(std::size_t j = 0; j < ny; ++j)
    for(std::size_t i = 0; i < nx; ++i) {
      g.xyz.push_back(double(i)); g.xyz.push_back(double(j)); g.xyz.push_back(0.1 * std::sin(0.3 * i + 0.2 * j));
    }
  for(std::size_t j = 0; j + 1 < ny; ++j)
    for(std::size_t i = 0; i + 1 < nx; ++i) {
      const std::size_t a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      g.tris.push_back({{a, b, d}});
      g.tris.push_back({{a, d, c}});
    }
  return g;
}

void append(Test_mesh& m, const Test_mesh& o)
{
  const std::size_t off = m.V();
  m.xyz.insert(m.xyz.end(), o.xyz.begin(), o.xyz.end());
  for(Tri t : o.tris) m.tris.push_back({{t[0] + off, t[1] + off, t[2] + off}});
}

// Renumbers the vertices with a random permutation and shuffles and rotates the faces.
Test_mesh scramble(const Test_mesh& m, unsigned seed)
{
  std::mt19937 rng(seed);
  std::vector<std::size_t> perm(m.V());
  for(std::size_t i = 0; i < perm.size(); ++i) perm[i] = i;
  std::shuffle(perm.begin(), perm.end(), rng);
  Test_mesh o;
  o.xyz.resize(m.xyz.size());
  for(std::size_t v = 0; v < m.V(); ++v)
    for(int a = 0; a < 3; ++a) o.xyz[3 * perm[v] + a] = m.xyz[3 * v + a];
  for(Tri t : m.tris) {
    const unsigned r = rng() % 3;
    o.tris.push_back({{perm[t[r]], perm[t[(r + 1) % 3]], perm[t[(r + 2) % 3]]}});
  }
  std::shuffle(o.tris.begin(), o.tris.end(), rng);
  return o;
}

// Encodes, decodes and checks: same triangles (order and rotation), positions within half a
// step per axis, decoder output bit-identical to what the encoder reports.
// Without face order, the triangles must be the same set of oriented triangles.
bool same_oriented_triangles(std::vector<Tri> a, std::vector<Tri> b)
{
  auto canon = [](std::vector<Tri>& v) {
    for(Tri& t : v) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    std::sort(v.begin(), v.end());
  };
  canon(a); canon(b);
  return a == b;
}

MI::Static_mesh_encoding check_round_trip(const Test_mesh& m, unsigned bits, const std::string& name,
                                          bool preserve_face_order = true, bool cubic = false)
{
  MI::Static_mesh_coder_options o;
  o.bits = bits;
  o.preserve_face_order = preserve_face_order;
  o.cubic_cells = cubic;
  MI::Static_mesh_encoding e = MI::encode_static_mesh(m.xyz.data(), m.V(), m.tris, o);
  MI::Decoded_static_mesh d = MI::decode_static_mesh(e.bytes);
  MSC_CHECK(d.number_of_vertices == m.V());
  if(preserve_face_order) MSC_CHECK(d.triangles == m.tris);
  else MSC_CHECK(same_oriented_triangles(d.triangles, m.tris));
  MSC_CHECK(d.quantized == e.quantized);
  MSC_CHECK(d.positions.size() == e.dequantized.size()
            && (d.positions.empty()
                || std::memcmp(d.positions.data(), e.dequantized.data(), 8 * d.positions.size()) == 0));
  MSC_CHECK(MI::static_mesh_dequantized_positions(m.xyz.data(), m.V(), bits, cubic) == e.dequantized);
  double worst = 0.0; // error / bound
  for(std::size_t i = 0; i < m.xyz.size() && d.positions.size() == m.xyz.size(); ++i) {
    const int a = int(i % 3);
    const double bound = (e.grid.hi[a] - e.grid.lo[a]) / double((1u << bits) - 1) / 2.0
                         + 1e-12 * (std::abs(e.grid.hi[a]) + std::abs(e.grid.lo[a]) + 1.0);
    worst = std::max(worst, std::abs(d.positions[i] - m.xyz[i]) / bound);
  }
  MSC_CHECK(worst <= 1.0);
  const MI::Static_mesh_coding_statistics& s = e.statistics;
  const double V = double(std::max<std::size_t>(1, m.V()));
  std::cout << "  " << name << (preserve_face_order ? "" : " [faces unordered]") << (cubic ? " [cubic]" : "") << ": V " << m.V() << ", F " << m.tris.size() << ", " << bits << " bits: "
            << 8.0 * s.total() / V << " bits/vertex (connectivity " << 8.0 * s.connectivity / V
            << ", vertex order " << 8.0 * s.vertex_order / V << ", face order " << 8.0 * s.face_order / V
            << ", geometry " << 8.0 * s.geometry / V << "), max error / half step " << worst << std::endl;
  return e;
}

} // namespace

MSC_TEST_CASE("static_mesh/closed_icosphere")
{
  const Test_mesh m = icosphere(3);
  for(unsigned bits : {4u, 12u, 24u}) check_round_trip(m, bits, "icosphere(3)");
  check_round_trip(scramble(m, 7), 12, "icosphere(3) scrambled");
}

MSC_TEST_CASE("static_mesh/open_grid")
{
  check_round_trip(grid(30, 20), 12, "grid 30x20");
  check_round_trip(grid(2, 2), 12, "grid 2x2");
  check_round_trip(scramble(grid(17, 9), 3), 10, "grid 17x9 scrambled");
}

MSC_TEST_CASE("static_mesh/several_components")
{
  Test_mesh m = icosphere(2);
  append(m, icosphere(1, 0.5, {{3, 0, 0}}));
  append(m, grid(5, 4));
  append(m, icosphere(0, 2.0, {{-4, 1, 0}}));
  check_round_trip(m, 12, "4 components");
  check_round_trip(scramble(m, 11), 12, "4 components scrambled");
  check_round_trip(scramble(m, 11), 12, "4 components scrambled", false, true);
  // Two spheres sharing one vertex (a non-manifold vertex): weld vertex 0 of the second.
  Test_mesh w = icosphere(1);
  Test_mesh s2 = icosphere(1, 1.0, {{2, 0, 0}});
  const std::size_t off = w.V();
  append(w, s2);
  for(Tri& t : w.tris)
    for(std::size_t& v : t)
      if(v == off) v = 0;
  check_round_trip(w, 12, "two spheres sharing a vertex (+1 isolated)");
}

MSC_TEST_CASE("static_mesh/soup_non_manifold_isolated")
{
  Test_mesh m;
  // vertices 0..6, 7 isolated
  const double p[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {1, 1, 1}, {2, 2, 0}, {5, 5, 5}};
  for(auto& q : p) m.xyz.insert(m.xyz.end(), q, q + 3);
  m.tris = {{{0, 1, 2}}, {{1, 0, 3}}, {{0, 1, 4}}, // edge 0-1 shared by three faces, one flipped
            {{2, 1, 5}}, {{5, 1, 2}},             // the same triangle twice, opposite orientations
            {{2, 5, 6}}, {{4, 5, 6}}, {{0, 2, 1}}};// duplicated face 0 flipped
  check_round_trip(m, 12, "soup");
  check_round_trip(scramble(m, 5), 8, "soup scrambled");
  check_round_trip(scramble(m, 5), 8, "soup scrambled", false, false);
  // random soup
  std::mt19937 rng(9);
  Test_mesh r;
  for(int i = 0; i < 60; ++i) r.xyz.push_back(double(rng() % 1000) / 7.0);
  for(int f = 0; f < 50; ++f) {
    std::size_t a = rng() % 20, b = rng() % 20, c = rng() % 20;
    if(a == b || b == c || a == c) continue;
    r.tris.push_back({{a, b, c}});
  }
  check_round_trip(r, 12, "random soup");
}

MSC_TEST_CASE("static_mesh/tiny_meshes")
{
  Test_mesh t;
  t.xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  t.tris = {{{0, 1, 2}}};
  check_round_trip(t, 12, "single triangle");
  t.tris = {{{2, 0, 1}}};
  check_round_trip(t, 12, "single rotated triangle");
  Test_mesh pts;
  pts.xyz = {1, 2, 3, 1, 2, 3, -1, 0, 7};
  check_round_trip(pts, 12, "3 points, no face");
  Test_mesh empty;
  check_round_trip(empty, 12, "empty");
  Test_mesh flat; // zero extent on two axes
  flat.xyz = {0, 0, 0, 1, 0, 0, 2, 0, 0};
  flat.tris = {{{0, 1, 2}}};
  check_round_trip(flat, 12, "degenerate box");
}

MSC_TEST_CASE("static_mesh/invalid_input")
{
  Test_mesh t;
  t.xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  t.tris = {{{0, 1, 3}}};
  MSC_CHECK_THROWS(MI::encode_static_mesh(t.xyz, t.tris), MSC::Invalid_input_error, "vertex");
  t.tris = {{{0, 1, 1}}};
  MSC_CHECK_THROWS(MI::encode_static_mesh(t.xyz, t.tris), MSC::Invalid_input_error, "repeats");
  t.tris = {{{0, 1, 2}}};
  MSC_CHECK_THROWS(MI::encode_static_mesh(t.xyz, t.tris, 3), MSC::Invalid_input_error, "bits");
  t.xyz[4] = std::numeric_limits<double>::quiet_NaN();
  MSC_CHECK_THROWS(MI::encode_static_mesh(t.xyz, t.tris), MSC::Invalid_input_error, "non-finite");
}

MSC_TEST_CASE("static_mesh/truncated_and_corrupted")
{
  Test_mesh m = icosphere(1);
  append(m, grid(4, 3));
  m.xyz.insert(m.xyz.end(), {9, 9, 9});
  const MI::Static_mesh_encoding e = MI::encode_static_mesh(m.xyz, m.tris, 12);
  std::size_t wrong = 0;
  for(std::size_t len = 0; len < e.bytes.size(); ++len) {
    std::vector<std::uint8_t> b(e.bytes.begin(), e.bytes.begin() + len); // own buffer: ASan sees overreads
    try { (void)MI::decode_static_mesh(b); ++wrong; }
    catch(const MSC::Corrupted_stream_error&) {}
  }
  MSC_CHECK(wrong == 0); // every truncation is detected (section lengths)
  std::mt19937 rng(17);
  std::size_t thrown = 0, decoded = 0, other = 0;
  for(int trial = 0; trial < 3000; ++trial) {
    std::vector<std::uint8_t> b = e.bytes;
    const int flips = 1 + int(rng() % 4);
    for(int k = 0; k < flips; ++k) b[rng() % b.size()] ^= std::uint8_t(1u << (rng() % 8));
    if(trial % 10 == 0) b.resize(rng() % (b.size() + 1));
    try {
      MI::Decoded_static_mesh d = MI::decode_static_mesh(b);
      ++decoded;
      bool ok = d.positions.size() == 3 * d.number_of_vertices;
      for(const Tri& t : d.triangles)
        ok = ok && t[0] < d.number_of_vertices && t[1] < d.number_of_vertices && t[2] < d.number_of_vertices
             && t[0] != t[1] && t[1] != t[2] && t[0] != t[2];
      MSC_CHECK(ok);
    } catch(const MSC::Corrupted_stream_error&) { ++thrown; }
    catch(...) { ++other; }
  }
  std::cout << "  3000 corrupted streams: " << thrown << " rejected, " << decoded
            << " decoded to a valid mesh (no CRC at this level)" << std::endl;
  MSC_CHECK(other == 0);
  // Hostile headers: huge counts in a tiny buffer must be refused before allocating.
  std::vector<std::uint8_t> h;
  MI::Byte_writer w(h);
  w.write_u8(1); w.write_u8(12); w.write_varint(std::uint64_t(1) << 27); w.write_varint(std::uint64_t(1) << 28);
  for(int i = 0; i < 6; ++i) w.write_f64(double(i));
  w.write_u8(0);
  for(int i = 0; i < 4; ++i) w.write_varint(4);
  for(int i = 0; i < 16; ++i) w.write_u8(0);
  MSC_CHECK_THROWS(MI::decode_static_mesh(h), MSC::Corrupted_stream_error, "too large");
  h[0] = 2;
  MSC_CHECK_THROWS(MI::decode_static_mesh(h), MSC::Corrupted_stream_error, "version");
}

namespace {

// Minimal OBJ reader: `v x y z` and `f a b c` (1-based, `a/b/c` forms accepted) lines.
bool read_obj(const std::string& path, Test_mesh& m)
{
  std::ifstream in(path);
  if(!in) return false;
  std::string line;
  while(std::getline(in, line)) {
    std::istringstream ss(line);
    std::string tag;
    ss >> tag;
    if(tag == "v") {
      double x, y, z;
      ss >> x >> y >> z;
      m.xyz.insert(m.xyz.end(), {x, y, z});
    } else if(tag == "f") {
      std::vector<std::size_t> idx;
      std::string tok;
      while(ss >> tok) idx.push_back(std::stoul(tok.substr(0, tok.find('/'))) - 1);
      for(std::size_t k = 1; k + 1 < idx.size(); ++k) m.tris.push_back({{idx[0], idx[k], idx[k + 1]}});
    }
  }
  return true;
}

} // namespace

MSC_TEST_CASE("data/static_mesh/frame0_round_trip")
{
  const std::filesystem::path dir = msc_test::require_data_dir();
  for(const char* name : {"cow/cow_frame0000.obj", "dance/dance_frame0000.obj",
                          "chicken_crossing/chicken_crossing_frame0000.obj",
                          "horse_gallop/horse_gallop_frame0000.obj", "samba/samba_frame0000.obj"}) {
    Test_mesh m;
    if(!read_obj((dir / name).string(), m)) { std::cout << "  missing " << name << std::endl; continue; }
    check_round_trip(m, 12, name);
    check_round_trip(m, 12, name, false, true);
  }
}
#endif // MSC_RANGE_CODER_ONLY

MSC_TEST_MAIN()
