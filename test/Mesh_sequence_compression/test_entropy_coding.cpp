// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the entropy coders: the adaptive range coder and its models, the static rANS coder.

#include "test_support.h"

#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Range_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Rans_coder.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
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

MSC_TEST_MAIN()
