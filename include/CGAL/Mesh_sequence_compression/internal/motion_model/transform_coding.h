// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The transforms section: the scale, then the quantized transforms of frames 1..F-1 by chunks
// of consecutive frames, each an independent range-coder stream with its own CRC, coded as
// differences from a prediction by the chunk's previous frames (order 1 or 2).

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MOTION_MODEL_TRANSFORM_CODING_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MOTION_MODEL_TRANSFORM_CODING_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/entropy_coding/Range_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/motion_model/motion_model.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/chunk_index.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/stream_header.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

// The predictions of the K x 12 entries of frame i (of the chunk starting at frame `first`)
// from the previous frames of the chunk, into `pred`.
inline void predict_transform_frame(const Motion_model& m, unsigned order, std::size_t first, std::size_t i,
                                    std::vector<std::int64_t>& pred)
{
  const std::size_t n = m.K * 12;
  pred.assign(n, 0);
  if(i == first) return; // the identity
  const std::int32_t* a = m.q_frame(i - 1);
  const std::int32_t* b = i >= first + 2 ? m.q_frame(i - 2) : a;
  for(std::size_t j = 0; j < n; ++j) pred[j] = order == 2 ? 2 * std::int64_t(a[j]) - b[j] : a[j];
}

inline std::vector<std::uint8_t> encode_transform_chunk(const Motion_model& m, unsigned order, std::size_t c)
{
  Range_encoder enc(m.transform_chunk_frames * m.K * 12);
  Adaptive_integer_model models[12];
  std::vector<std::int64_t> pred;
  for(std::size_t i = m.chunk_begin(c); i < m.chunk_end(c); ++i) {
    predict_transform_frame(m, order, m.chunk_begin(c), i, pred);
    const std::int32_t* q = m.q_frame(i);
    for(std::size_t e = 0; e < m.K * 12; ++e) // |q| <= 2^28, so |delta| <= 2^30
      enc.encode_signed(models[e % 12], static_cast<std::int32_t>(q[e] - pred[e]));
  }
  return enc.finish();
}

/// Codes the scale and the quantized transforms of frames 1..F-1, by chunks.
inline Section_payload encode_transforms(const Motion_model& m)
{
  std::vector<std::vector<std::uint8_t> > by_order[2];
  std::size_t total[2] = {0, 0};
  for(unsigned order = 1; order <= 2; ++order)
    for(std::size_t c = 1; c < m.number_of_transform_chunks(); ++c) {
      by_order[order - 1].push_back(encode_transform_chunk(m, order, c));
      total[order - 1] += by_order[order - 1].back().size();
    }
  const unsigned order = total[1] < total[0] ? 2 : 1;
  std::vector<std::uint8_t> out;
  Byte_writer w(out);
  w.write_f64(m.scale);
  w.write_u8(static_cast<std::uint8_t>(order));
  w.write_varint(m.transform_chunk_frames);
  return chunked_section(std::move(out), by_order[order - 1]);
}

/// Reads the index of the transforms section into `m` (V, F, K, bits, cluster set): the scale,
/// the cluster geometry, frame 0; the chunks are decoded on demand by decode_transform_chunk().
inline void read_transforms_index(Motion_model& m, const double* frame0, const std::uint8_t* data, std::size_t size,
                                  std::size_t checked_prefix)
{
  Byte_reader r(data, size, "compressed mesh sequence: section transforms");
  m.scale = r.read_f64();
  if(!std::isfinite(m.scale) || !(m.scale > 0) || !std::isfinite(m.position_step()) || !(m.position_step() > 0))
    r.fail("invalid scale");
  set_cluster_geometry(m, frame0);
  m.transform_order = r.read_u8();
  if(m.transform_order != 1 && m.transform_order != 2) r.fail("unknown transform predictor " + std::to_string(m.transform_order));
  const std::size_t G = std::size_t(r.read_count(max_stream_frames, "frames per chunk"));
  if(G == 0) r.fail("zero frames per chunk");
  // the index proves the number of chunks plausible before anything is allocated from it
  m.transform_index = read_chunk_index(r, (m.F - 1 + G - 1) / G, checked_prefix, "transforms");
  m.reset_transforms(G);
  // Each entry costs at least one adaptive-integer bucket symbol (>= ~0.0014 bit), so far
  // fewer than 2^13 entries fit in a byte: bound every chunk's allocation by its size.
  for(std::size_t c = 1; c < m.number_of_transform_chunks(); ++c)
    if(std::uint64_t(m.chunk_end(c) - m.chunk_begin(c)) * m.K * 12 > (std::uint64_t(m.transform_index.size[c - 1]) + 8) * 8192)
      r.fail("more transform entries than chunk " + std::to_string(c - 1) + " can hold");
  m.set_identity_frame0();
}

/// Decodes (once) the chunk of transforms holding frame `i`, checking its CRC.
inline void decode_transform_chunk(Motion_model& m, std::size_t i)
{
  const std::size_t c = m.transform_chunk_of(i);
  if(!m.q_chunk[c].empty()) return;
  m.transform_index.check(c - 1);
  m.allocate_transform_chunk(c);
  try {
    Range_decoder dec(m.transform_index.data[c - 1], m.transform_index.size[c - 1]);
    Adaptive_integer_model models[12];
    std::vector<std::int64_t> pred;
    for(std::size_t f = m.chunk_begin(c); f < m.chunk_end(c); ++f) {
      predict_transform_frame(m, m.transform_order, m.chunk_begin(c), f, pred);
      std::int32_t* q = m.q_frame(f);
      for(std::size_t e = 0; e < m.K * 12; ++e) {
        const std::int64_t v = pred[e] + dec.decode_signed(models[e % 12]);
        if(v < -max_transform_entry || v > max_transform_entry) {
          dec.check("compressed mesh sequence: section transforms");
          throw Corrupted_stream_error("compressed mesh sequence: section transforms: transform entry out of range");
        }
        q[e] = static_cast<std::int32_t>(v);
      }
      m.dequantize_transforms(f);
      if(dec.failed()) dec.check("compressed mesh sequence: section transforms"); // past the end: stop at once
    }
    dec.check("compressed mesh sequence: section transforms");
  } catch(...) {
    m.q_chunk[c].clear(); // not decoded
    m.t_chunk[c].clear();
    throw;
  }
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_MOTION_MODEL_TRANSFORM_CODING_H
