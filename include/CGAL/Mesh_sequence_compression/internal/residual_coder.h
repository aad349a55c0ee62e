// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Residual coder 1 ("context-adaptive"): the quantized prediction errors n = round(r / q_a)
// of frames 1..F-1, coded by groups of frames ("chunks"), each chunk an independent range-coder
// stream with fresh models, so any frame decodes from the side information and its chunk.
//
// Within a chunk, frames in order, vertices in order, x y z interleaved. Each integer is
// binarised as zero? / |n| > 1? / |n| > 2? (adaptive bits) / sign (adaptive bit per axis) /
// |n| - 3 (adaptive Exp-Golomb), in one of 54 contexts: the axis (3) x the mean magnitude of
// the same axis at the vertex's already-coded neighbours (6 classes, "no neighbour coded"
// included) x the magnitude of the vertex's already-coded axes (3 classes). Prediction errors
// are spatially clustered (a badly predicted region) and the axes of one vertex are
// correlated, which these contexts capture.
//
// Section layout: f64 step[3]; varint frames per chunk G; varint number of chunks C;
// C x varint chunk length; the chunks.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_RESIDUAL_CODER_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_RESIDUAL_CODER_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/Range_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/bitstream_format.h>
#include <CGAL/Mesh_sequence_compression/internal/byte_io.h>
#include <CGAL/Mesh_sequence_compression/internal/vertex_adjacency.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <thread>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

struct Residual_models
{
  static constexpr unsigned neighbour_classes = 6, own_classes = 3, contexts = 3 * neighbour_classes * own_classes;
  Adaptive_bit_model zero[contexts], gt1[contexts], gt2[contexts];
  Adaptive_bit_model sign[3];
  Adaptive_integer_model escape[3][2];
};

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
  for(int a = 0; a < 3; ++a) {
    const unsigned s = sum[a];
    nc[a] = count == 0 ? 0u : s == 0 ? 1u : 2 * s <= count ? 2u : 2 * s <= 3 * count ? 3u : s <= 4 * count ? 4u : 5u;
  }
}

// Context of axis a of vertex v: the axis, its neighbour class, and the magnitude of the
// vertex's axes already coded (0, 1, 2 or more).
inline unsigned residual_context(unsigned a, unsigned nc, unsigned own_magnitude)
{
  const unsigned own = own_magnitude < 2 ? own_magnitude : 2u;
  return (a * Residual_models::neighbour_classes + nc) * Residual_models::own_classes + own;
}

/// Codes the quantized residuals of `frames` consecutive frames (3 V values each) as one chunk.
inline std::vector<std::uint8_t> encode_residual_chunk(const Vertex_adjacency& adj, const std::int32_t* values,
                                                       std::size_t V, std::size_t frames)
{
  Range_encoder enc(V * frames);
  Residual_models m;
  std::vector<std::uint8_t> mag(3 * V);
  for(std::size_t f = 0; f < frames; ++f) {
    const std::int32_t* n = values + 3 * V * f;
    for(std::size_t v = 0; v < V; ++v) {
      unsigned nc[3];
      neighbour_classes(adj, mag.data(), v, nc);
      unsigned own = 0;
      for(unsigned a = 0; a < 3; ++a) {
        const unsigned c = residual_context(a, nc[a], own);
        const std::int32_t x = n[3 * v + a];
        const std::uint32_t u = x < 0 ? 0u - std::uint32_t(x) : std::uint32_t(x);
        mag[3 * v + a] = static_cast<std::uint8_t>((std::min)(u, 15u));
        own += mag[3 * v + a];
        enc.encode_bit(m.zero[c], u != 0);
        if(u == 0) continue;
        enc.encode_bit(m.sign[a], x < 0);
        enc.encode_bit(m.gt1[c], u > 1);
        if(u == 1) continue;
        enc.encode_bit(m.gt2[c], u > 2);
        if(u == 2) continue;
        enc.encode_unsigned(m.escape[a][nc[a] >= 4 ? 1 : 0], u - 3);
      }
    }
  }
  return enc.finish();
}

/// Decodes one chunk of `frames` frames into `values` (3 V per frame).
inline void decode_residual_chunk(const Vertex_adjacency& adj, const std::uint8_t* data, std::size_t size, std::size_t V,
                                  std::size_t frames, std::int32_t* values)
{
  Range_decoder dec(data, size);
  Residual_models m;
  std::vector<std::uint8_t> mag(3 * V);
  for(std::size_t f = 0; f < frames; ++f) {
    std::int32_t* n = values + 3 * V * f;
    for(std::size_t v = 0; v < V; ++v) {
      unsigned nc[3];
      neighbour_classes(adj, mag.data(), v, nc);
      unsigned own = 0;
      for(unsigned a = 0; a < 3; ++a) {
        const unsigned c = residual_context(a, nc[a], own);
        std::uint32_t u = 0;
        unsigned negative = 0;
        if(dec.decode_bit(m.zero[c])) {
          negative = dec.decode_bit(m.sign[a]);
          u = 1;
          if(dec.decode_bit(m.gt1[c])) {
            u = 2;
            if(dec.decode_bit(m.gt2[c])) {
              const std::uint32_t e = dec.decode_unsigned(m.escape[a][nc[a] >= 4 ? 1 : 0]);
              if(e > (1u << 30)) {
                dec.check("residuals");
                throw Corrupted_stream_error("compressed mesh sequence: section residuals: residual out of range");
              }
              u = e + 3;
            }
          }
        }
        mag[3 * v + a] = static_cast<std::uint8_t>((std::min)(u, 15u));
        own += mag[3 * v + a];
        n[3 * v + a] = negative ? -std::int32_t(u) : std::int32_t(u);
      }
    }
    if(dec.failed()) dec.check("residuals"); // garbage: stop at the end of the frame
  }
  dec.check("residuals");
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
  auto work = [&](std::size_t first, std::size_t step) {
    for(std::size_t c = first; c < C; c += step) {
      const std::size_t f0 = c * frames_per_chunk, f1 = (std::min)(frames, f0 + frames_per_chunk);
      chunks[c] = encode_chunk(f0, f1 - f0);
    }
  };
  threads = (std::max)(1u, (std::min)(threads, unsigned(C)));
  if(threads == 1) work(0, 1);
  else {
    std::vector<std::thread> pool;
    for(unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t, threads);
    work(0, threads);
    for(std::thread& t : pool) t.join();
  }
  return chunks;
}

/// The coded chunks of `values` ((F-1) frames of 3 V), in parallel on up to `threads` threads.
inline std::vector<std::vector<std::uint8_t> > encode_residual_chunks(const Vertex_adjacency& adj, const std::int32_t* values,
                                                                      std::size_t V, std::size_t coded_frames,
                                                                      std::size_t frames_per_chunk, unsigned threads)
{
  return encode_chunks_in_parallel(coded_frames, frames_per_chunk, threads, [&](std::size_t f0, std::size_t n) {
    return encode_residual_chunk(adj, values + 3 * V * f0, V, n);
  });
}

inline std::vector<std::uint8_t> write_residual_section(const double step[3], std::size_t frames_per_chunk,
                                                        const std::vector<std::vector<std::uint8_t> >& chunks)
{
  std::vector<std::uint8_t> out;
  Byte_writer w(out);
  for(int a = 0; a < 3; ++a) w.write_f64(step[a]);
  w.write_varint(frames_per_chunk);
  w.write_varint(chunks.size());
  for(const auto& c : chunks) w.write_varint(c.size());
  for(const auto& c : chunks) w.write_bytes(c);
  return out;
}

/// Where the chunks of a residual section are, read and checked.
struct Residual_section_index
{
  double step[3] = {1, 1, 1};
  std::size_t frames_per_chunk = 1;
  std::vector<const std::uint8_t*> chunk;
  std::vector<std::size_t> chunk_size;
};

inline Residual_section_index read_residual_index(const std::uint8_t* data, std::size_t size, std::size_t V,
                                                  std::size_t coded_frames)
{
  Byte_reader r(data, size, "compressed mesh sequence: section residuals");
  Residual_section_index ix;
  for(int a = 0; a < 3; ++a) {
    ix.step[a] = r.read_f64();
    if(!std::isfinite(ix.step[a]) || !(ix.step[a] > 0)) r.fail("invalid quantizer step");
  }
  ix.frames_per_chunk = std::size_t(r.read_count(max_stream_frames, "frames per chunk"));
  if(ix.frames_per_chunk == 0) r.fail("zero frames per chunk");
  const std::uint64_t C = r.read_count(max_stream_frames, "number of chunks");
  if(C != (coded_frames + ix.frames_per_chunk - 1) / ix.frames_per_chunk)
    r.fail("the number of chunks (" + std::to_string(C) + ") does not match the frames");
  if(C > r.remaining()) r.fail("truncated chunk index");
  std::vector<std::uint64_t> lengths(C);
  for(std::uint64_t c = 0; c < C; ++c) lengths[c] = r.read_count(size, "chunk length");
  for(std::uint64_t c = 0; c < C; ++c) {
    const std::size_t f0 = std::size_t(c) * ix.frames_per_chunk;
    const std::size_t nf = (std::min)(coded_frames, f0 + ix.frames_per_chunk) - f0;
    check_work_bound(3 * std::uint64_t(V) * nf, lengths[c], "residual chunk");
    ix.chunk.push_back(r.read_bytes(std::size_t(lengths[c])));
    ix.chunk_size.push_back(std::size_t(lengths[c]));
  }
  if(!r.at_end()) r.fail("unexpected bytes after the last chunk");
  return ix;
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_RESIDUAL_CODER_H
