// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A byte-oriented adaptive range coder (32-bit range, carry propagation as in LZMA's) and its
// adaptive models. The decoder reads exactly the bytes the encoder wrote and never reads out of
// bounds (past the end: zeros and an overrun flag; impossible codes: a corruption flag, both
// reported by failed()/check()). Models adapt identically on both sides and must be used in
// the same order.
//
//   Range_encoder enc; Adaptive_integer_model m; enc.encode_signed(m, -42); bytes = enc.finish();
//   Range_decoder dec(bytes.data(), bytes.size()); Adaptive_integer_model m;
//   std::int32_t y = dec.decode_signed(m); dec.check("what");

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENTROPY_CODING_RANGE_CODER_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENTROPY_CODING_RANGE_CODER_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>

#include <CGAL/assertions.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// Number of bits needed to write `v` (0 for 0, 32 for values >= 2^31).
inline unsigned bit_length(std::uint32_t v)
{
  return v == 0 ? 0u : 32u - static_cast<unsigned>(__builtin_clz(v));
}

// ------------------------------------------------------------------------------ models

/// Adaptive binary model: probability of a 0 kept on 31 bits, updated by a shift, coded
/// on 15 bits. The shift starts at 1 and grows by one after 1, 2, 4, 8, ... symbols up to
/// `MaxShift`, so a fresh model learns fast (close to a counting estimator) and then settles
/// on an exponential window of about 2^MaxShift symbols. The 31-bit state keeps the update
/// unbiased even for slow windows; the coded probability is forced odd, hence in [1, 32767],
/// so no symbol ever gets an empty interval. 8 bytes.
template <unsigned MaxShift = 7>
class Basic_adaptive_bit_model
{
  static_assert(MaxShift >= 1 && MaxShift <= 14, "MaxShift out of range");

public:
  static constexpr unsigned probability_bits = 15;

  /// Probability that the next bit is 0, in units of 2^-15, in [1, 32767].
  std::uint32_t probability_of_zero() const { return (p0_ >> 16) | 1u; }

  /// Adapts to `bit` (called by the coder).
  void update(unsigned bit)
  {
    if(bit) p0_ -= p0_ >> shift_;
    else    p0_ += (0x80000000u - p0_) >> shift_;
    if(shift_ < MaxShift && --countdown_ == 0) {
      ++shift_;
      countdown_ = static_cast<std::uint8_t>(shift_ >= 8 ? 255u : (1u << (shift_ - 1)));
    }
  }

private:
  std::uint32_t p0_ = 0x40000000u;
  std::uint8_t shift_ = 1;
  std::uint8_t countdown_ = 1;
};

/// The default binary model (window of about 128 symbols after warm-up).
typedef Basic_adaptive_bit_model<7> Adaptive_bit_model;
/// A faster-adapting binary model for non-stationary decisions (window of about 32 symbols).
typedef Basic_adaptive_bit_model<5> Fast_adaptive_bit_model;

/// Storage of a symbol model: fixed capacity, inline (no allocation).
template <unsigned MaxSymbols>
struct Fixed_symbol_storage
{
  static constexpr unsigned table_bits_for(unsigned n)
  {
    unsigned b = 3;
    while(n > (1u << (b + 2))) ++b;
    return b;
  }
  static constexpr unsigned max_table_size = MaxSymbols > 16 ? (1u << table_bits_for(MaxSymbols)) + 2 : 1;
  std::array<std::uint32_t, MaxSymbols> distribution;
  std::array<std::uint32_t, MaxSymbols> count;
  std::array<std::uint16_t, max_table_size> table;
  void resize(unsigned /*n*/, unsigned /*table_size*/) {}
};

/// Storage of a symbol model: any alphabet size up to 4096, on the heap.
struct Dynamic_symbol_storage
{
  std::vector<std::uint32_t> distribution, count;
  std::vector<std::uint16_t> table;
  void resize(unsigned n, unsigned table_size)
  {
    distribution.assign(n, 0);
    count.assign(n, 1);
    table.assign(table_size, 0);
  }
};

/// Adaptive multi-symbol model over the alphabet [0, n), n in [2, 4096].
///
/// Keeps symbol counts and, every `update_cycle` symbols, rebuilds a 15-bit cumulative
/// distribution (and, for n > 16, a look-up table that makes decoding one division + a
/// short bisection). The cycle grows geometrically from (n+6)/2 up to 8(n+6), so the model
/// learns fast at the start and costs O(1) amortised per symbol later. Counts are halved
/// when their total exceeds 2^15 (periodic rescaling: old statistics fade out), which also
/// guarantees every symbol a non-empty interval. This is the design of A. Said's FastAC
/// "adaptive data model".
template <typename Storage>
class Basic_adaptive_symbol_model
{
public:
  static constexpr unsigned length_shift = 15;
  static constexpr std::uint32_t max_count = 1u << 15;
  static constexpr unsigned max_symbols = 4096;

  /// creates a model of `n` equiprobable symbols.
  explicit Basic_adaptive_symbol_model(unsigned n)
  {
    CGAL_precondition(n >= 2 && n <= max_symbols);
    if(n < 2) n = 2;
    if(n > max_symbols) n = max_symbols;
    n_ = n;
    unsigned table_size_alloc = 1;
    if(n > 16) {
      unsigned table_bits = 3;
      while(n > (1u << (table_bits + 2))) ++table_bits;
      table_size_ = 1u << table_bits;
      table_shift_ = length_shift - table_bits;
      table_size_alloc = table_size_ + 2;
    }
    s_.resize(n, table_size_alloc);
    reset();
  }

  /// returns the alphabet size.
  unsigned number_of_symbols() const { return n_; }

  /// forgets every statistic: all symbols equiprobable again.
  void reset()
  {
    for(unsigned k = 0; k < n_; ++k) s_.count[k] = 1;
    total_ = 0;
    update_cycle_ = n_;
    update();
    update_cycle_ = (n_ + 6) >> 1;
    until_update_ = update_cycle_;
  }

  /// Adapts to symbol `s` (called by the coder).
  void add(unsigned s)
  {
    ++s_.count[s];
    if(--until_update_ == 0) update();
  }

  // Read by the coder.
  const std::uint32_t* distribution() const { return s_.distribution.data(); }
  const std::uint16_t* table() const { return s_.table.data(); }
  bool has_table() const { return table_size_ != 0; }
  unsigned table_shift() const { return table_shift_; }
  unsigned last_symbol() const { return n_ - 1; }

private:
  void update()
  {
    total_ += update_cycle_;
    if(total_ > max_count) {
      total_ = 0;
      for(unsigned k = 0; k < n_; ++k) {
        s_.count[k] = (s_.count[k] + 1) >> 1;
        total_ += s_.count[k];
      }
    }
    // total_ <= 2^15, so consecutive cumulative values differ by at least one unit.
    const std::uint32_t scale = 0x80000000u / total_;
    std::uint32_t sum = 0;
    if(table_size_ == 0) {
      for(unsigned k = 0; k < n_; ++k) {
        s_.distribution[k] = (scale * sum) >> (31 - length_shift);
        sum += s_.count[k];
      }
    } else {
      unsigned s = 0;
      for(unsigned k = 0; k < n_; ++k) {
        s_.distribution[k] = (scale * sum) >> (31 - length_shift);
        sum += s_.count[k];
        const unsigned w = s_.distribution[k] >> table_shift_;
        while(s < w) s_.table[++s] = static_cast<std::uint16_t>(k - 1);
      }
      s_.table[0] = 0;
      while(s <= table_size_) s_.table[++s] = static_cast<std::uint16_t>(n_ - 1);
    }
    update_cycle_ = (5 * update_cycle_) >> 2;
    const std::uint32_t max_cycle = (n_ + 6) << 3;
    if(update_cycle_ > max_cycle) update_cycle_ = max_cycle;
    until_update_ = update_cycle_;
  }

  Storage s_;
  unsigned n_ = 0, table_size_ = 0, table_shift_ = 0;
  std::uint32_t total_ = 0, update_cycle_ = 0, until_update_ = 0;
};

/// Adaptive multi-symbol model, alphabet size chosen at run time (2..4096), heap storage.
typedef Basic_adaptive_symbol_model<Dynamic_symbol_storage> Adaptive_symbol_model;

/// Adaptive multi-symbol model with an alphabet of at most `N` symbols stored inline
/// (no allocation; for arrays of contexts). The default constructor uses all `N` symbols.
template <unsigned N>
class Small_symbol_model : public Basic_adaptive_symbol_model<Fixed_symbol_storage<N> >
{
public:
  explicit Small_symbol_model(unsigned n = N)
    : Basic_adaptive_symbol_model<Fixed_symbol_storage<N> >(n) {}
};

/// Adaptive model of 32-bit integers (adaptive Elias-gamma / Exp-Golomb):
/// the bit length of the magnitude (0..32) with an adaptive symbol model, then for signed
/// values the sign with a binary model, then the bits below the leading one: the two most
/// significant with binary models (in a tree, per bit length), the others raw.
/// Handles the whole range of std::uint32_t and std::int32_t (INT32_MIN included).
class Adaptive_integer_model
{
public:
  Adaptive_integer_model() : bucket_(33) {}

private:
  friend class Range_encoder;
  friend class Range_decoder;
  Small_symbol_model<33> bucket_;
  Adaptive_bit_model sign_;
  std::array<std::array<Adaptive_bit_model, 3>, 33> mantissa_;
};

// ------------------------------------------------------------------------------ encoder

/// Range encoder writing to its own byte buffer; call finish() once at the end.
class Range_encoder
{
public:
  static constexpr std::uint32_t top = 1u << 24;

  /// creates an encoder; `reserve` bytes are reserved in the output.
  explicit Range_encoder(std::size_t reserve = 0) { out_.reserve(reserve); }

  /// codes `bit` (0 or 1) with the adaptive model `m`, then adapts `m`.
  template <unsigned S>
  void encode_bit(Basic_adaptive_bit_model<S>& m, unsigned bit)
  {
    const std::uint32_t bound = (range_ >> 15) * m.probability_of_zero();
    if(bit == 0) range_ = bound;
    else { low_ += bound; range_ -= bound; }
    m.update(bit);
    normalize();
  }

  /// codes symbol `s` (< m.number_of_symbols()) with the adaptive model `m`, then adapts `m`.
  template <typename Storage>
  void encode_symbol(Basic_adaptive_symbol_model<Storage>& m, unsigned s)
  {
    CGAL_precondition(s < m.number_of_symbols());
    const std::uint32_t* d = m.distribution();
    const std::uint32_t r = range_ >> 15;
    const std::uint32_t x = d[s] * r;
    low_ += x;
    if(s == m.last_symbol()) range_ -= x;
    else range_ = d[s + 1] * r - x;
    m.add(s);
    normalize();
  }

  /// writes the `n` low bits of `v` (n <= 32) with a uniform distribution (1 bit each).
  void encode_bits(std::uint32_t v, unsigned n)
  {
    CGAL_precondition(n <= 32);
    while(n > 16) {
      n -= 16;
      encode_bits_16((v >> n) & 0xFFFFu, 16);
    }
    if(n > 0) encode_bits_16(v & ((1u << n) - 1u), n);
  }

  /// writes `v` < `n` (n >= 1) with a uniform distribution over [0, n): log2(n) bits.
  void encode_uniform(std::uint32_t v, std::uint32_t n)
  {
    CGAL_precondition(n >= 1 && v < n);
    if(n <= 1) return;
    if(n <= 0x10000u) { encode_uniform_16(v, n); return; }
    encode_uniform_16(v >> 16, ((n - 1) >> 16) + 1);
    encode_bits_16(v & 0xFFFFu, 16);
  }

  /// codes an unsigned 32-bit integer with the adaptive integer model `m`.
  void encode_unsigned(Adaptive_integer_model& m, std::uint32_t v)
  {
    const unsigned b = bit_length(v);
    encode_symbol(m.bucket_, b);
    encode_mantissa(m, v, b);
  }

  /// codes a signed 32-bit integer with the adaptive integer model `m`.
  void encode_signed(Adaptive_integer_model& m, std::int32_t v)
  {
    const std::uint32_t mag = v < 0 ? 0u - static_cast<std::uint32_t>(v) : static_cast<std::uint32_t>(v);
    const unsigned b = bit_length(mag);
    encode_symbol(m.bucket_, b);
    if(b != 0) encode_bit(m.sign_, v < 0 ? 1u : 0u);
    encode_mantissa(m, mag, b);
  }

  /// returns (an upper bound of) the number of bytes the stream would have if finished now.
  std::size_t size_so_far() const { return out_.size() + static_cast<std::size_t>(cache_size_) + 4; }

  /// flushes the coder and returns the stream. The encoder must not be used afterwards.
  std::vector<std::uint8_t> finish()
  {
    for(int i = 0; i < 5; ++i) shift_low();
    return std::move(out_);
  }

private:
  void encode_bits_16(std::uint32_t v, unsigned n)
  {
    range_ >>= n;
    low_ += static_cast<std::uint64_t>(v) * range_;
    normalize();
  }
  void encode_uniform_16(std::uint32_t v, std::uint32_t n)
  {
    range_ /= n;
    low_ += static_cast<std::uint64_t>(v) * range_;
    normalize();
  }
  void encode_mantissa(Adaptive_integer_model& m, std::uint32_t v, unsigned b)
  {
    if(b < 2) return;
    unsigned nb = b - 1; // bits below the leading one
    const unsigned m1 = (v >> (nb - 1)) & 1u;
    encode_bit(m.mantissa_[b][0], m1);
    --nb;
    if(nb == 0) return;
    encode_bit(m.mantissa_[b][1 + m1], (v >> (nb - 1)) & 1u);
    --nb;
    if(nb > 0) encode_bits(v, nb);
  }
  void normalize()
  {
    while(range_ < top) {
      range_ <<= 8;
      shift_low();
    }
  }
  void shift_low()
  {
    if(static_cast<std::uint32_t>(low_) < 0xFF000000u || (low_ >> 32) != 0) {
      const std::uint8_t carry = static_cast<std::uint8_t>(low_ >> 32);
      std::uint8_t temp = cache_;
      do {
        // The very first byte is always 0 (the coded value lies in [0, 1)): not written.
        if(first_) first_ = false;
        else out_.push_back(static_cast<std::uint8_t>(temp + carry));
        temp = 0xFF;
      } while(--cache_size_ != 0);
      cache_ = static_cast<std::uint8_t>(low_ >> 24);
    }
    ++cache_size_;
    low_ = (low_ & 0x00FFFFFFu) << 8;
  }

  std::vector<std::uint8_t> out_;
  std::uint64_t low_ = 0;
  std::uint32_t range_ = 0xFFFFFFFFu;
  std::uint64_t cache_size_ = 1;
  std::uint8_t cache_ = 0;
  bool first_ = true;
};

// ------------------------------------------------------------------------------ decoder

/// Range decoder reading a byte buffer it does not own (the buffer must outlive it).
/// Never reads outside [data, data + size).
class Range_decoder
{
public:
  static constexpr std::uint32_t top = 1u << 24;

  /// starts decoding `size` bytes at `data` (data may be null if size is 0).
  Range_decoder(const std::uint8_t* data, std::size_t size) : data_(data), size_(size)
  {
    for(int i = 0; i < 4; ++i) code_ = (code_ << 8) | next_byte();
    if(code_ >= range_) { corrupted_ = true; code_ = range_ - 1; }
  }

  /// decodes a bit coded with the adaptive model `m`, then adapts `m`.
  template <unsigned S>
  unsigned decode_bit(Basic_adaptive_bit_model<S>& m)
  {
    const std::uint32_t bound = (range_ >> 15) * m.probability_of_zero();
    unsigned bit;
    if(code_ < bound) { range_ = bound; bit = 0; }
    else { code_ -= bound; range_ -= bound; bit = 1; }
    m.update(bit);
    normalize();
    return bit;
  }

  /// decodes a symbol coded with the adaptive model `m`, then adapts `m`.
  template <typename Storage>
  unsigned decode_symbol(Basic_adaptive_symbol_model<Storage>& m)
  {
    const std::uint32_t* d = m.distribution();
    const std::uint32_t r = range_ >> 15;
    unsigned s;
    std::uint32_t x, y;
    if(m.has_table()) {
      std::uint32_t dv = code_ / r;
      if(dv > 32767u) dv = 32767u; // only the last symbol lies there
      const unsigned t = dv >> m.table_shift();
      const std::uint16_t* table = m.table();
      s = table[t];
      unsigned n = static_cast<unsigned>(table[t + 1]) + 1;
      while(n > s + 1) {
        const unsigned mid = (s + n) >> 1;
        if(d[mid] > dv) n = mid; else s = mid;
      }
      x = d[s] * r;
      y = (s == m.last_symbol()) ? range_ : d[s + 1] * r;
    } else {
      unsigned n = m.number_of_symbols();
      s = 0; x = 0; y = range_;
      unsigned mid = n >> 1;
      do {
        const std::uint32_t z = r * d[mid];
        if(z > code_) { n = mid; y = z; } else { s = mid; x = z; }
      } while((mid = (s + n) >> 1) != s);
    }
    code_ -= x;
    range_ = y - x;
    m.add(s);
    normalize();
    return s;
  }

  /// reads `n` raw bits (n <= 32), as written by Range_encoder::encode_bits.
  std::uint32_t decode_bits(unsigned n)
  {
    CGAL_precondition(n <= 32);
    std::uint32_t v = 0;
    while(n > 16) {
      n -= 16;
      v = (v << 16) | decode_bits_16(16);
    }
    if(n > 0) v = (v << n) | decode_bits_16(n);
    return v;
  }

  /// reads a value written by Range_encoder::encode_uniform(v, n); always < n.
  std::uint32_t decode_uniform(std::uint32_t n)
  {
    if(n <= 1) return 0;
    if(n <= 0x10000u) return decode_uniform_16(n);
    const std::uint32_t hi = decode_uniform_16(((n - 1) >> 16) + 1);
    const std::uint32_t v = (hi << 16) | decode_bits_16(16);
    if(v >= n) { corrupted_ = true; return n - 1; }
    return v;
  }

  /// decodes an unsigned integer coded with Range_encoder::encode_unsigned.
  std::uint32_t decode_unsigned(Adaptive_integer_model& m)
  {
    const unsigned b = decode_symbol(m.bucket_);
    return decode_mantissa(m, b);
  }

  /// decodes a signed integer coded with Range_encoder::encode_signed.
  std::int32_t decode_signed(Adaptive_integer_model& m)
  {
    const unsigned b = decode_symbol(m.bucket_);
    const unsigned negative = b != 0 ? decode_bit(m.sign_) : 0u;
    std::uint32_t mag = decode_mantissa(m, b);
    if(negative) {
      if(mag > 0x80000000u) { corrupted_ = true; mag = 0x80000000u; }
      return static_cast<std::int32_t>(0u - mag);
    }
    if(mag > 0x7FFFFFFFu) { corrupted_ = true; mag = 0x7FFFFFFFu; }
    return static_cast<std::int32_t>(mag);
  }

  /// true if the decoder read past the end of its buffer.
  bool overrun() const { return overrun_; }
  /// true if the decoder met a code no encoder produces, or read past the end.
  bool failed() const { return overrun_ || corrupted_; }
  /// number of bytes consumed so far.
  std::size_t position() const { return pos_; }
  /// throws Corrupted_stream_error naming `what` if failed().
  void check(const std::string& what) const
  {
    if(overrun_)
      throw Corrupted_stream_error(what + ": truncated stream (the range decoder read past its "
                                   + std::to_string(size_) + " bytes)");
    if(corrupted_)
      throw Corrupted_stream_error(what + ": corrupted stream (invalid range-coder code)");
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
    while(range_ < top) {
      code_ = (code_ << 8) | next_byte();
      range_ <<= 8;
    }
  }
  std::uint32_t decode_bits_16(unsigned n)
  {
    range_ >>= n;
    std::uint32_t v = code_ / range_;
    if(v >> n) { corrupted_ = true; v = (1u << n) - 1u; code_ = v * range_ + (range_ - 1); }
    code_ -= v * range_;
    normalize();
    return v;
  }
  std::uint32_t decode_uniform_16(std::uint32_t n)
  {
    range_ /= n;
    std::uint32_t v = code_ / range_;
    if(v >= n) { corrupted_ = true; v = n - 1; code_ = v * range_ + (range_ - 1); }
    code_ -= v * range_;
    normalize();
    return v;
  }
  std::uint32_t decode_mantissa(Adaptive_integer_model& m, unsigned b)
  {
    if(b < 2) return b; // 0 -> 0, 1 -> 1
    unsigned nb = b - 1;
    std::uint32_t v = 1;
    const unsigned m1 = decode_bit(m.mantissa_[b][0]);
    v = (v << 1) | m1;
    --nb;
    if(nb == 0) return v;
    v = (v << 1) | decode_bit(m.mantissa_[b][1 + m1]);
    --nb;
    if(nb > 0) v = static_cast<std::uint32_t>((static_cast<std::uint64_t>(v) << nb) | decode_bits(nb));
    return v;
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::uint32_t code_ = 0;
  std::uint32_t range_ = 0xFFFFFFFFu;
  bool overrun_ = false;
  bool corrupted_ = false;
};

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENTROPY_CODING_RANGE_CODER_H
