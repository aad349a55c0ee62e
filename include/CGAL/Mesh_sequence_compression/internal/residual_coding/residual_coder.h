// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Residual coder 3 ("context rANS"): the quantized prediction errors of frames 1..F-1, by
// chunks of whole frames, each an independent rANS stream (any frame decodes from the side
// information and its chunk). Each value is a symbol of one of 54 static distributions
// (axis x neighbours' magnitude x own coded axes), measured by the encoder and stored once in
// the section's index, so no chunk pays for learning them and decoding is a table look-up.
// Contexts and layout: the manual, "The scheme", item 6, and "Bitstream".

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_RESIDUAL_CODING_RESIDUAL_CODER_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_RESIDUAL_CODING_RESIDUAL_CODER_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Range_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Rans_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/stream_header.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/chunk_index.h>
#include <CGAL/Mesh_sequence_compression/internal/mesh/vertex_adjacency.h>
#include <CGAL/Mesh_sequence_compression/internal/support/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

constexpr unsigned residual_neighbour_classes = 6, residual_own_classes = 3;
constexpr unsigned residual_contexts = 3 * residual_neighbour_classes * residual_own_classes;
constexpr unsigned residual_symbols = 31;        // clamp(n, -15, 15) + 15
constexpr unsigned residual_escape_symbols = 32; // bit length of |n| - 15

// Neighbour classes of the three axes of vertex v in the current frame (`mag` holds
// min(|n|, 15) of the frame's coordinates already coded): the mean magnitude at the
// already-coded neighbours, in 6 classes (0: no such neighbour).
inline void neighbour_classes(const Vertex_adjacency& adj, const std::uint8_t* mag, std::size_t v, unsigned nc[3])
{
  const std::uint32_t* b = adj.earlier_begin(v);
  const std::uint32_t* e = adj.earlier_end_ptr(v);
  const unsigned count = unsigned(e - b);
  unsigned sum[3] = {0, 0, 0};
  for(const std::uint32_t* p = b; p != e; ++p) {
    const std::uint8_t* m = mag + 3 * std::size_t(*p);
    sum[0] += m[0];
    sum[1] += m[1];
    sum[2] += m[2];
  }
  // 0 without neighbour, else 1 (s = 0), 2 (2 s <= count), 3 (2 s <= 3 count), 4 (s <= 4 count)
  // or 5, summed from comparisons rather than branched on: the classes follow the data, which
  // a branch predictor cannot guess
  for(int a = 0; a < 3; ++a) {
    const unsigned s = sum[a];
    const unsigned c = 1u + unsigned(s > 0) + unsigned(2 * s > count) + unsigned(2 * s > 3 * count) + unsigned(s > 4 * count);
    nc[a] = count == 0 ? 0u : c;
  }
}

// Context of axis a of vertex v: the axis, its neighbour class, and the magnitude of the
// vertex's axes already coded (0, 1, 2 or more).
inline unsigned residual_context(unsigned a, unsigned nc, unsigned own_magnitude)
{
  const unsigned own = own_magnitude < 2 ? own_magnitude : 2u;
  return (a * residual_neighbour_classes + nc) * residual_own_classes + own;
}

inline unsigned residual_symbol(std::int32_t n) { return n <= -15 ? 0u : n >= 15 ? 30u : unsigned(n + 15); }

inline std::uint32_t residual_magnitude(std::int32_t n)
{
  return n < 0 ? 0u - std::uint32_t(n) : std::uint32_t(n);
}

/// Calls `visit(context, axis, n)` for the values of `frames` frames (3 V each) in coding
/// order; `mag` is scratch space of 3 V bytes.
template <typename Visit>
void for_each_residual(const Vertex_adjacency& adj, const std::int32_t* values, std::size_t V, std::size_t frames,
                       std::uint8_t* mag, const Visit& visit)
{
  for(std::size_t f = 0; f < frames; ++f) {
    const std::int32_t* n = values + 3 * V * f;
    for(std::size_t v = 0; v < V; ++v) {
      unsigned nc[3];
      neighbour_classes(adj, mag, v, nc);
      unsigned own = 0;
      for(unsigned a = 0; a < 3; ++a) {
        const std::int32_t x = n[3 * v + a];
        visit(residual_context(a, nc[a], own), a, x);
        mag[3 * v + a] = static_cast<std::uint8_t>((std::min)(residual_magnitude(x), 15u));
        own += mag[3 * v + a];
      }
    }
  }
}

/// Symbol counts of every context (the encoder's first pass).
struct Residual_counts
{
  std::array<std::array<std::uint64_t, residual_symbols>, residual_contexts> value{};
  std::array<std::array<std::uint64_t, residual_escape_symbols>, 3> escape{};
};

inline void count_residuals(const Vertex_adjacency& adj, const std::int32_t* values, std::size_t V, std::size_t frames,
                            Residual_counts& counts)
{
  std::vector<std::uint8_t> mag(3 * V);
  for_each_residual(adj, values, V, frames, mag.data(), [&](unsigned c, unsigned a, std::int32_t n) {
    const unsigned s = residual_symbol(n);
    ++counts.value[c][s];
    if(s == 0 || s == 30) ++counts.escape[a][bit_length(residual_magnitude(n) - 15)];
  });
}

/// The static distributions of a residual section (unused contexts have invalid tables).
struct Residual_tables
{
  std::vector<Rans_table> value = std::vector<Rans_table>(residual_contexts);
  std::vector<Rans_table> escape = std::vector<Rans_table>(3);
};

inline Residual_tables residual_tables_from_counts(const Residual_counts& counts)
{
  Residual_tables t;
  std::uint32_t freq[rans_max_symbols];
  for(unsigned c = 0; c < residual_contexts; ++c)
    if(normalize_rans_frequencies(counts.value[c].data(), residual_symbols, freq)) t.value[c].set(freq, residual_symbols);
  for(unsigned a = 0; a < 3; ++a)
    if(normalize_rans_frequencies(counts.escape[a].data(), residual_escape_symbols, freq))
      t.escape[a].set(freq, residual_escape_symbols);
  return t;
}

/// The tables, range coded: per table a used bit, then all frequencies but the last (implied).
inline std::vector<std::uint8_t> write_residual_tables(const Residual_tables& t)
{
  Range_encoder enc;
  Adaptive_bit_model used;
  Adaptive_integer_model frequency;
  auto write = [&](const Rans_table& table, unsigned n) {
    enc.encode_bit(used, table.valid() ? 1u : 0u);
    if(!table.valid()) return;
    for(unsigned s = 0; s + 1 < n; ++s) enc.encode_unsigned(frequency, table.frequency(s));
  };
  for(const Rans_table& table : t.value) write(table, residual_symbols);
  for(const Rans_table& table : t.escape) write(table, residual_escape_symbols);
  return enc.finish();
}

inline Residual_tables read_residual_tables(const std::uint8_t* data, std::size_t size)
{
  Residual_tables t;
  Range_decoder dec(data, size);
  Adaptive_bit_model used;
  Adaptive_integer_model frequency;
  auto read = [&](Rans_table& table, unsigned n) {
    if(!dec.decode_bit(used)) return;
    std::uint32_t freq[rans_max_symbols];
    std::uint32_t sum = 0;
    for(unsigned s = 0; s + 1 < n; ++s) {
      freq[s] = (std::min)(dec.decode_unsigned(frequency), rans_total);
      sum += freq[s];
    }
    freq[n - 1] = sum <= rans_total ? rans_total - sum : 0;
    if(!table.set(freq, n)) {
      dec.check("compressed mesh sequence: section residuals: tables");
      throw Corrupted_stream_error("compressed mesh sequence: section residuals: invalid frequency table");
    }
  };
  for(Rans_table& table : t.value) read(table, residual_symbols);
  for(Rans_table& table : t.escape) read(table, residual_escape_symbols);
  dec.check("compressed mesh sequence: section residuals: tables");
  return t;
}

/// Codes the quantized residuals of `frames` consecutive frames (3 V values each) as one chunk.
inline std::vector<std::uint8_t> encode_residual_chunk(const Residual_tables& t, const Vertex_adjacency& adj,
                                                       const std::int32_t* values, std::size_t V, std::size_t frames)
{
  Rans_encoder enc(3 * V * frames);
  std::vector<std::uint8_t> mag(3 * V);
  for_each_residual(adj, values, V, frames, mag.data(), [&](unsigned c, unsigned a, std::int32_t n) {
    const unsigned s = residual_symbol(n);
    enc.put_symbol(t.value[c], s);
    if(s == 0 || s == 30) {
      const std::uint32_t e = residual_magnitude(n) - 15;
      const unsigned b = bit_length(e);
      enc.put_symbol(t.escape[a], b);
      if(b >= 2) enc.put_bits(e, b - 1);
    }
  });
  return enc.finish();
}

/// Decodes one chunk of `frames` frames into `values` (3 V per frame).
inline void decode_residual_chunk(const Residual_tables& t, const Vertex_adjacency& adj, const std::uint8_t* data,
                                  std::size_t size, std::size_t V, std::size_t frames, std::int32_t* values)
{
  const char* what = "compressed mesh sequence: section residuals";
  Rans_decoder dec(data, size);
  std::vector<std::uint8_t> mag(3 * V);
  for(std::size_t f = 0; f < frames; ++f) {
    std::int32_t* n = values + 3 * V * f;
    for(std::size_t v = 0; v < V; ++v) {
      unsigned nc[3];
      neighbour_classes(adj, mag.data(), v, nc);
      unsigned own = 0;
      for(unsigned a = 0; a < 3; ++a) {
        const Rans_table& table = t.value[residual_context(a, nc[a], own)];
        if(!table.valid()) throw Corrupted_stream_error(std::string(what) + ": a value in a context without a table");
        const unsigned s = dec.get_symbol(table);
        std::int32_t x = std::int32_t(s) - 15;
        std::uint32_t u = residual_magnitude(x);
        if(s == 0 || s == 30) {
          const Rans_table& escape = t.escape[a];
          if(!escape.valid()) throw Corrupted_stream_error(std::string(what) + ": an escape without a table");
          const unsigned b = dec.get_symbol(escape);
          const std::uint32_t e = b < 2 ? b : (1u << (b - 1)) | dec.get_bits(b - 1);
          if(e > (1u << 30)) throw Corrupted_stream_error(std::string(what) + ": residual out of range");
          u = 15 + e;
          x = s == 0 ? -std::int32_t(u) : std::int32_t(u);
        }
        mag[3 * v + a] = static_cast<std::uint8_t>((std::min)(u, 15u));
        own += mag[3 * v + a];
        n[3 * v + a] = x;
      }
    }
    if(dec.failed()) dec.check(what); // garbage: stop at the end of the frame
  }
  dec.check(what);
}

/// Frames per chunk: enough coordinates per chunk (about 2^14) that the models' learning
/// cost stays small, one frame when frames are large.
inline std::size_t default_frames_per_chunk(std::size_t V)
{
  const std::size_t coords = 3 * (std::max)(V, std::size_t(1));
  return (std::max)(std::size_t(1), (std::size_t(1) << 14) / coords + ((std::size_t(1) << 14) % coords != 0));
}

/// Runs `encode_chunk(first_frame, number_of_frames)` for each chunk of `frames_per_chunk`
/// of `frames` frames, in parallel on up to `threads` threads; chunks are independent
/// streams, so the bytes do not depend on the thread count.
template <typename EncodeChunk>
std::vector<std::vector<std::uint8_t> > encode_chunks_in_parallel(std::size_t frames, std::size_t frames_per_chunk,
                                                                  unsigned threads, const EncodeChunk& encode_chunk)
{
  const std::size_t C = (frames + frames_per_chunk - 1) / frames_per_chunk;
  std::vector<std::vector<std::uint8_t> > chunks(C);
  parallel_for(C, threads, [&](std::size_t c) {
    const std::size_t f0 = c * frames_per_chunk, f1 = (std::min)(frames, f0 + frames_per_chunk);
    chunks[c] = encode_chunk(f0, f1 - f0);
  });
  return chunks;
}

/// The tables and coded chunks of `values` ((F-1) frames of 3 V), the chunks in parallel on up
/// to `threads` threads.
inline std::pair<std::vector<std::uint8_t>, std::vector<std::vector<std::uint8_t> > >
encode_residuals(const Vertex_adjacency& adj, const std::int32_t* values, std::size_t V, std::size_t coded_frames,
                 std::size_t frames_per_chunk, unsigned threads)
{
  Residual_counts counts;
  count_residuals(adj, values, V, coded_frames, counts);
  const Residual_tables tables = residual_tables_from_counts(counts);
  return std::make_pair(write_residual_tables(tables),
                        encode_chunks_in_parallel(coded_frames, frames_per_chunk, threads, [&](std::size_t f0, std::size_t n) {
                          return encode_residual_chunk(tables, adj, values + 3 * V * f0, V, n);
                        }));
}

/// The residual section (lossless coder: no tables).
inline Section_payload write_residual_section(const double step[3], const std::vector<std::uint8_t>& tables,
                                              std::size_t frames_per_chunk,
                                              const std::vector<std::vector<std::uint8_t> >& chunks)
{
  std::vector<std::uint8_t> out;
  Byte_writer w(out);
  for(int a = 0; a < 3; ++a) w.write_f64(step[a]);
  w.write_varint(tables.size());
  w.write_bytes(tables);
  w.write_varint(frames_per_chunk);
  return chunked_section(std::move(out), chunks);
}

/// Where the parts of a residual section are, read and checked (chunk CRCs excepted: they are
/// checked when a chunk is decoded).
struct Residual_section_index
{
  double step[3] = {1, 1, 1};
  const std::uint8_t* tables = nullptr;
  std::size_t tables_size = 0;
  std::size_t frames_per_chunk = 1;
  Chunk_index chunks;

  /// frames [first, first + count) of chunk `c` (frames counted from the first coded one).
  std::size_t first_frame(std::size_t c) const { return c * frames_per_chunk; }
};

inline Residual_section_index read_residual_index(const std::uint8_t* data, std::size_t size, std::size_t checked_prefix,
                                                  std::size_t V, std::size_t coded_frames)
{
  Byte_reader r(data, size, "compressed mesh sequence: section residuals");
  Residual_section_index ix;
  for(int a = 0; a < 3; ++a) {
    ix.step[a] = r.read_f64();
    if(!std::isfinite(ix.step[a]) || !(ix.step[a] > 0)) r.fail("invalid quantizer step");
  }
  ix.tables_size = std::size_t(r.read_count(r.remaining(), "tables length"));
  ix.tables = r.read_bytes(ix.tables_size);
  ix.frames_per_chunk = std::size_t(r.read_count(max_stream_frames, "frames per chunk"));
  if(ix.frames_per_chunk == 0) r.fail("zero frames per chunk");
  const std::uint64_t C = (coded_frames + ix.frames_per_chunk - 1) / ix.frames_per_chunk;
  ix.chunks = read_chunk_index(r, C, checked_prefix, "residuals");
  for(std::uint64_t c = 0; c < C; ++c) {
    const std::size_t f0 = std::size_t(c) * ix.frames_per_chunk;
    const std::size_t nf = (std::min)(coded_frames, f0 + ix.frames_per_chunk) - f0;
    check_work_bound(3 * std::uint64_t(V) * nf, ix.chunks.size[c], "residual chunk");
  }
  return ix;
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_RESIDUAL_CODING_RESIDUAL_CODER_H
