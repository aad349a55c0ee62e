// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A range asymmetric numeral system (rANS) coder with static 12-bit frequency tables: the
// fast path of the lossy residuals (decoding a symbol is one look-up, one multiplication and at
// most two byte reads). The encoder codes backwards in finish(); the decoder must end on the
// encoder's initial state with every byte consumed, which check() verifies. Hostile bytes
// cause no undefined behaviour: past the end zeros are read and an overrun flag is set.
//
//   Rans_table t(counts, n);   Rans_encoder enc; enc.put_symbol(t, s); ... bytes = enc.finish();
//   Rans_decoder dec(bytes.data(), bytes.size()); s = dec.get_symbol(t); ... dec.check("what");

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENTROPY_CODING_RANS_CODER_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENTROPY_CODING_RANS_CODER_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

constexpr unsigned rans_precision_bits = 12;
constexpr std::uint32_t rans_total = 1u << rans_precision_bits;
constexpr std::uint32_t rans_lower_bound = 1u << 23;
constexpr unsigned rans_max_symbols = 32;

/// Frequencies summing to 2^12 from `n` counts (2 <= n <= 32, at least one non-zero): every
/// symbol with a non-zero count gets at least 1, the others 0 (but no symbol gets all 2^12). Integer arithmetic only, so both sides
/// and every build agree. Returns false if every count is zero.
inline bool normalize_rans_frequencies(const std::uint64_t* count, unsigned n, std::uint32_t* freq)
{
  CGAL_precondition(n >= 2 && n <= rans_max_symbols);
  std::uint64_t total = 0;
  for(unsigned s = 0; s < n; ++s) total += count[s];
  if(total == 0) return false;
  std::uint32_t sum = 0;
  unsigned largest = 0;
  for(unsigned s = 0; s < n; ++s) {
    if(count[s] == 0) { freq[s] = 0; continue; }
    // rounded share, at least 1 (128-bit free: count < 2^51 in any real stream, checked)
    const std::uint64_t c = (std::min)(count[s], std::uint64_t(1) << 51);
    const std::uint64_t t = (std::min)(total, std::uint64_t(1) << 51);
    std::uint64_t f = (c * rans_total + t / 2) / t;
    freq[s] = std::uint32_t((std::max)(f, std::uint64_t(1)));
    sum += freq[s];
    if(count[s] > count[largest]) largest = s;
  }
  // Fix the total: take from (or give to) the symbols with the most slack, largest first.
  while(sum > rans_total) {
    unsigned best = n;
    for(unsigned s = 0; s < n; ++s)
      if(freq[s] > 1 && (best == n || freq[s] > freq[best])) best = s;
    const std::uint32_t take = (std::min)(sum - rans_total, freq[best] - 1);
    freq[best] -= take;
    sum -= take;
  }
  freq[largest] += rans_total - sum;
  // No symbol is certain: each costs at least log2(4096/4095) bits, so a byte holds fewer
  // than 2^15 symbols and the decoder's work is bounded by the size of its input.
  if(freq[largest] == rans_total) {
    freq[largest] -= 1;
    freq[largest == 0 ? 1 : largest - 1] += 1;
  }
  return true;
}

/// A static distribution over at most 32 symbols, with its decoding table.
class Rans_table
{
public:
  /// An empty table (no symbol may be coded with it).
  Rans_table() { freq_.fill(0); start_.fill(0); }

  /// Sets the frequencies (`n` of them, each below 2^12, summing to 2^12). Returns false,
  /// leaving the table unusable, if they do not (a corrupted table).
  bool set(const std::uint32_t* freq, unsigned n)
  {
    valid_ = false;
    if(n < 2 || n > rans_max_symbols) return false;
    std::uint32_t sum = 0;
    for(unsigned s = 0; s < n; ++s) {
      if(freq[s] >= rans_total) return false;
      sum += freq[s];
    }
    if(sum != rans_total) return false;
    n_ = n;
    freq_.fill(0);
    start_.fill(0);
    std::uint32_t c = 0;
    for(unsigned s = 0; s < n; ++s) {
      freq_[s] = static_cast<std::uint16_t>(freq[s]);
      start_[s] = static_cast<std::uint16_t>(c);
      for(std::uint32_t k = 0; k < freq[s]; ++k) slot_symbol_[c + k] = static_cast<std::uint8_t>(s);
      c += freq[s];
    }
    valid_ = true;
    return true;
  }

  bool valid() const { return valid_; }
  unsigned number_of_symbols() const { return n_; }
  std::uint32_t frequency(unsigned s) const { return freq_[s]; }
  std::uint32_t start(unsigned s) const { return start_[s]; }
  unsigned symbol_at(std::uint32_t slot) const { return slot_symbol_[slot]; }

private:
  std::array<std::uint16_t, rans_max_symbols> freq_, start_;
  std::array<std::uint8_t, rans_total> slot_symbol_{};
  unsigned n_ = 0;
  bool valid_ = false;
};

/// Records symbols and codes them (backwards) in finish().
class Rans_encoder
{
public:
  explicit Rans_encoder(std::size_t reserve = 0) { ops_.reserve(reserve); }

  /// codes symbol `s` of `t` (whose frequency must be non-zero).
  void put_symbol(const Rans_table& t, unsigned s)
  {
    CGAL_precondition(t.valid() && s < t.number_of_symbols() && t.frequency(s) > 0);
    put(t.start(s), t.frequency(s));
  }

  /// codes the `n` low bits of `v` (n <= 32), each with probability 1/2.
  void put_bits(std::uint32_t v, unsigned n)
  {
    CGAL_precondition(n <= 32);
    while(n > 0) {
      const unsigned k = (std::min)(n, rans_precision_bits);
      n -= k;
      const std::uint32_t piece = (v >> n) & ((1u << k) - 1u);
      put(piece << (rans_precision_bits - k), 1u << (rans_precision_bits - k));
    }
  }

  /// the stream; the encoder is empty again afterwards.
  std::vector<std::uint8_t> finish()
  {
    std::vector<std::uint8_t> out;
    out.reserve(ops_.size() / 2 + 8);
    std::uint32_t x = rans_lower_bound;
    for(std::size_t i = ops_.size(); i-- > 0;) {
      const std::uint32_t start = ops_[i] & 0x1FFFu, freq = ops_[i] >> 13;
      const std::uint32_t x_max = ((rans_lower_bound >> rans_precision_bits) << 8) * freq;
      while(x >= x_max) {
        out.push_back(static_cast<std::uint8_t>(x & 0xFF));
        x >>= 8;
      }
      x = ((x / freq) << rans_precision_bits) + (x % freq) + start;
    }
    for(int k = 0; k < 4; ++k) {
      out.push_back(static_cast<std::uint8_t>(x & 0xFF));
      x >>= 8;
    }
    std::reverse(out.begin(), out.end());
    ops_.clear();
    return out;
  }

private:
  void put(std::uint32_t start, std::uint32_t freq) { ops_.push_back(start | (freq << 13)); }
  std::vector<std::uint32_t> ops_; // start (13 bits) | frequency << 13
};

/// Decodes a stream of Rans_encoder; never reads outside [data, data + size).
class Rans_decoder
{
public:
  Rans_decoder(const std::uint8_t* data, std::size_t size) : data_(data), size_(size)
  {
    for(int k = 0; k < 4; ++k) x_ = (x_ << 8) | next_byte();
    if(x_ < rans_lower_bound || x_ >= (rans_lower_bound << 8)) {
      corrupted_ = true;
      x_ = rans_lower_bound;
    }
  }

  /// decodes a symbol of `t` (a valid table).
  unsigned get_symbol(const Rans_table& t)
  {
    const std::uint32_t slot = x_ & (rans_total - 1);
    const unsigned s = t.symbol_at(slot);
    x_ = t.frequency(s) * (x_ >> rans_precision_bits) + slot - t.start(s);
    normalize();
    return s;
  }

  /// reads `n` bits written by Rans_encoder::put_bits.
  std::uint32_t get_bits(unsigned n)
  {
    std::uint32_t v = 0;
    while(n > 0) {
      const unsigned k = (std::min)(n, rans_precision_bits);
      n -= k;
      const unsigned low = rans_precision_bits - k;
      const std::uint32_t slot = x_ & (rans_total - 1);
      v = (v << k) | (slot >> low);
      x_ = ((x_ >> rans_precision_bits) << low) + (slot & ((1u << low) - 1u));
      normalize();
    }
    return v;
  }

  /// true if the decoder read past its end or met an impossible state.
  bool failed() const { return overrun_ || corrupted_; }

  /// throws Corrupted_stream_error naming `what` unless the stream was decoded exactly: no
  /// read past the end, every byte consumed, and the final state the encoder's initial one.
  void check(const std::string& what) const
  {
    if(overrun_)
      throw Corrupted_stream_error(what + ": truncated stream (the rANS decoder read past its " + std::to_string(size_)
                                   + " bytes)");
    if(corrupted_ || pos_ != size_ || x_ != rans_lower_bound)
      throw Corrupted_stream_error(what + ": corrupted stream (the rANS decoder did not end on its initial state)");
  }

private:
  std::uint32_t next_byte()
  {
    if(pos_ < size_) return data_[pos_++];
    overrun_ = true;
    return 0;
  }
  void normalize()
  {
    // x >= 2^11 after a step (frequencies >= 1), so two bytes at most.
    while(x_ < rans_lower_bound) x_ = (x_ << 8) | next_byte();
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::uint32_t x_ = 0;
  bool overrun_ = false;
  bool corrupted_ = false;
};

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENTROPY_CODING_RANS_CODER_H
