// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Baseline: ZFP's fixed-accuracy mode (Debian libzfp-dev) on the float32 positions, the
// error-bounded compressor of scientific floating-point arrays, which knows nothing of meshes.
// Four layouts of the 3 V F values (vertex v of frame f, axis a: x[3 (f V + v) + a]):
//   sequence_3d      the whole sequence as one 3-D array V x 3 x F (frames the slowest axis)
//   sequence_planes  three 2-D arrays V x F, one per axis
//   frame_2d         every frame on its own, a 2-D array V x 3
//   frame_1d         every frame on its own, three 1-D arrays of V values
// The vertex axis is in the input's order, or in the order of the static mesh coder's
// traversal of the connectivity (free for a receiver of the connectivity, see
// connectivity_traversal_order(); the vertices' neighbours then lie closer). The fields
// follow one another in one ZFP bit stream (each ends on a 64-bit word, as zfp_compress
// leaves it); the stream starts with a header of what the decoder needs: layout, V, F and the
// tolerance as a double.
// Tolerance: zfp_stream_set_accuracy() rounds it down to a power of two 2^e, so its own
// tolerances are an octave apart, a step of about one bit plane, some 3 bits per vertex per
// frame. A tolerance t in [2^e, 2^(e+1)) is reached by coding the data scaled by
// s = 2^e / t (the decoder divides by s; s = 1 when t is a power of two, plain ZFP): a
// value's error is then at most 2^e / s = t. ZFP bounds each value's error (|x - x^| <= t per
// coordinate), so the Euclidean vertex error may reach sqrt(3) t; zfp_at_max_error() searches
// the largest tolerance whose measured maximum vertex error is within a bound. Tolerance 0:
// ZFP's reversible (lossless) mode, the peer of our lossless mode.
// Positions only: the connectivity is given to the decoder; the benchmark charges the static
// mesh coder's connectivity bytes. Compiled only when MSC_HAVE_ZFP is defined.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_BENCHMARK_BASELINES_ZFP_CODEC_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_BENCHMARK_BASELINES_ZFP_CODEC_H

#include "method.h"

#ifdef MSC_HAVE_ZFP

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/connectivity_coding.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>

#include <zfp.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace msc_baselines {

enum class Zfp_layout : std::uint8_t { sequence_3d = 1, sequence_planes = 2, frame_2d = 3, frame_1d = 4 };

inline std::string zfp_layout_name(Zfp_layout l)
{
  switch(l) {
  case Zfp_layout::sequence_3d: return "zfp_seq_3d";
  case Zfp_layout::sequence_planes: return "zfp_seq_planes";
  case Zfp_layout::frame_2d: return "zfp_frame_2d";
  default: return "zfp_frame_1d";
  }
}

/// true for the layouts that code every frame on its own.
inline bool zfp_layout_is_per_frame(Zfp_layout l) { return l == Zfp_layout::frame_2d || l == Zfp_layout::frame_1d; }

/// \cond SKIP_IN_MANUAL
namespace zfp_internal {

struct Field_deleter { void operator()(zfp_field* f) const { zfp_field_free(f); } };
struct Stream_deleter { void operator()(zfp_stream* s) const { zfp_stream_close(s); } };
struct Bit_stream_deleter { void operator()(bitstream* s) const { stream_close(s); } };
typedef std::unique_ptr<zfp_field, Field_deleter> Field;

/// The fields of `layout` over the float buffer `x` of 3 V F values, in stream order.
inline std::vector<Field> fields(float* x, std::size_t V, std::size_t F, Zfp_layout layout)
{
  const std::ptrdiff_t sv = 3, sf = std::ptrdiff_t(3 * V); // strides of the vertex and frame axes
  std::vector<Field> out;
  switch(layout) {
  case Zfp_layout::sequence_3d:
    out.emplace_back(zfp_field_3d(x, zfp_type_float, V, 3, F));
    zfp_field_set_stride_3d(out.back().get(), sv, 1, sf);
    break;
  case Zfp_layout::sequence_planes:
    for(int a = 0; a < 3; ++a) {
      out.emplace_back(zfp_field_2d(x + a, zfp_type_float, V, F));
      zfp_field_set_stride_2d(out.back().get(), sv, sf);
    }
    break;
  case Zfp_layout::frame_2d:
    for(std::size_t f = 0; f < F; ++f) {
      out.emplace_back(zfp_field_2d(x + 3 * V * f, zfp_type_float, V, 3));
      zfp_field_set_stride_2d(out.back().get(), sv, 1);
    }
    break;
  case Zfp_layout::frame_1d:
    for(std::size_t f = 0; f < F; ++f)
      for(int a = 0; a < 3; ++a) {
        out.emplace_back(zfp_field_1d(x + 3 * V * f + a, zfp_type_float, V));
        zfp_field_set_stride_1d(out.back().get(), sv);
      }
    break;
  }
  for(const Field& f : out)
    if(!f) throw MSC::Mesh_sequence_error("zfp: cannot make a field");
  return out;
}

/// The power of two ZFP's fixed-accuracy mode uses for `tolerance`, and the scale that makes
/// the tolerance `tolerance` exactly.
inline void power_and_scale(double tolerance, double& power, double& scale)
{
  int e = 0;
  std::frexp(tolerance, &e); // tolerance = m 2^e, m in [1/2, 1)
  power = std::ldexp(1.0, e - 1);
  scale = power / tolerance;
}

/// fixed accuracy 2^e (`power`), or reversible with `power` 0.
inline void set_mode(zfp_stream* zs, double power)
{
  if(power > 0) zfp_stream_set_accuracy(zs, power);
  else zfp_stream_set_reversible(zs);
}

} // namespace zfp_internal
/// \endcond

/// The order in which the static mesh coder visits the vertices of `seq` (position -> vertex;
/// its connectivity traversal, vertices in no triangle last). Its decoder rebuilds this order
/// before it puts the vertices back in the input's order, so a ZFP stream laid out in it costs
/// a receiver of the connectivity bytes nothing more, and its neighbours along the vertex axis
/// are neighbours on the mesh far more often than in the input's order.
inline std::vector<std::uint32_t> connectivity_traversal_order(const MSC::Mesh_sequence& seq)
{
  namespace S = MSC::internal::static_mesh_coder_impl;
  S::Traversal traversal;
  S::Connectivity_encoder(seq.number_of_vertices(), seq.triangles()).encode(traversal);
  return traversal.original_vertex;
}

/// codes the positions of `seq` in `layout` with the per-value error tolerance `tolerance`
/// (> 0), or losslessly (ZFP's reversible mode) with `tolerance` 0.
/// With `order` (position -> vertex of `seq`, a permutation), the vertex axis follows it.
inline std::vector<std::uint8_t> encode_zfp(const MSC::Mesh_sequence& seq, Zfp_layout layout, double tolerance,
                                            const std::vector<std::uint32_t>* order = nullptr)
{
  namespace Z = zfp_internal;
  if(!(tolerance >= 0) || !std::isfinite(tolerance)) throw MSC::Invalid_input_error("zfp: the tolerance must be >= 0");
  const std::size_t V = seq.number_of_vertices(), F = seq.number_of_frames();
  double power = 0, scale = 1;
  if(tolerance > 0) Z::power_and_scale(tolerance, power, scale);
  std::vector<float> x(seq.coordinates().size());
  const double* c = seq.coordinates().data();
  for(std::size_t f = 0; f < F; ++f)
    for(std::size_t t = 0; t < V; ++t) {
      const std::size_t v = order ? (*order)[t] : t;
      for(int a = 0; a < 3; ++a) x[3 * (V * f + t) + a] = float(c[3 * (V * f + v) + a] * scale);
    }
  const std::vector<Z::Field> fs = Z::fields(x.data(), V, F, layout);
  std::unique_ptr<zfp_stream, Z::Stream_deleter> zs(zfp_stream_open(nullptr));
  Z::set_mode(zs.get(), power);
  std::size_t capacity = 0;
  for(const Z::Field& f : fs) capacity += zfp_stream_maximum_size(zs.get(), f.get());
  std::vector<std::uint64_t> buffer(capacity / 8 + 1); // word-aligned, as the bit stream reads
  std::unique_ptr<bitstream, Z::Bit_stream_deleter> bs(stream_open(buffer.data(), 8 * buffer.size()));
  zfp_stream_set_bit_stream(zs.get(), bs.get());
  zfp_stream_rewind(zs.get());
  std::size_t n = 0;
  for(const Z::Field& f : fs) // each call appends to the stream and returns its whole size
    if((n = zfp_compress(zs.get(), f.get())) == 0) throw MSC::Mesh_sequence_error("zfp_compress failed");
  std::vector<std::uint8_t> out;
  namespace I = MSC::internal;
  I::Byte_writer w(out);
  w.write_u8(std::uint8_t(layout));
  w.write_varint(V); w.write_varint(F);
  w.write_f64(tolerance);
  w.write_bytes(reinterpret_cast<const std::uint8_t*>(buffer.data()), n);
  return out;
}

/// decodes a stream of encode_zfp() into float32 positions. \throws Corrupted_stream_error.
inline MSC::Mesh_sequence decode_zfp(const std::uint8_t* data, std::size_t size,
                                     const std::vector<std::array<std::size_t, 3> >& triangles,
                                     const std::vector<std::uint32_t>* order = nullptr)
{
  namespace Z = zfp_internal;
  namespace I = MSC::internal;
  I::Byte_reader r(data, size, "zfp stream");
  const unsigned l = r.read_u8();
  if(l < 1 || l > 4) r.fail("unknown layout");
  const Zfp_layout layout = Zfp_layout(l);
  const std::size_t V = r.read_count(std::size_t(1) << 28, "vertices");
  const std::size_t F = r.read_count(std::size_t(1) << 20, "frames");
  const double tolerance = r.read_f64();
  if(V == 0 || F == 0 || !(tolerance >= 0) || !std::isfinite(tolerance)) r.fail("bad header");
  const std::size_t n = r.remaining();
  std::vector<std::uint64_t> buffer(n / 8 + 1, 0);
  std::memcpy(buffer.data(), r.read_bytes(n), n);
  double power = 0, scale = 1;
  if(tolerance > 0) Z::power_and_scale(tolerance, power, scale);
  std::vector<float> x(3 * V * F);
  const std::vector<Z::Field> fs = Z::fields(x.data(), V, F, layout);
  std::unique_ptr<zfp_stream, Z::Stream_deleter> zs(zfp_stream_open(nullptr));
  Z::set_mode(zs.get(), power);
  std::unique_ptr<bitstream, Z::Bit_stream_deleter> bs(stream_open(buffer.data(), 8 * buffer.size()));
  zfp_stream_set_bit_stream(zs.get(), bs.get());
  zfp_stream_rewind(zs.get());
  for(const Z::Field& f : fs)
    if(zfp_decompress(zs.get(), f.get()) == 0) throw MSC::Corrupted_stream_error("zfp stream: zfp_decompress failed");
  if(zfp_stream_compressed_size(zs.get()) > n) throw MSC::Corrupted_stream_error("zfp stream: truncated");
  MSC::Mesh_sequence out(V, triangles);
  out.reserve_frames(F);
  if(order && order->size() != V) throw MSC::Invalid_input_error("zfp stream: the vertex order has the wrong size");
  std::vector<float> frame(3 * V);
  for(std::size_t f = 0; f < F; ++f) {
    for(std::size_t t = 0; t < V; ++t)
      for(int a = 0; a < 3; ++a) // float32 out, as it came in
        frame[3 * (order ? (*order)[t] : t) + a] = float(double(x[3 * (V * f + t) + a]) / scale);
    out.append_frame(static_cast<const float*>(frame.data()));
  }
  return out;
}

/// The point of zfp_at_max_error() and how it was found.
struct Zfp_search_result
{
  Coded_point point;
  double tolerance = 0;                 ///< per-value tolerance of the point
  double max_error = 0;                 ///< its measured maximum vertex error
  double plain_tolerance = 0;           ///< the largest power of two (plain ZFP) found to hold the bound
  std::uint64_t plain_bytes = 0;        ///< the bytes (connectivity included) at `plain_tolerance`
  double plain_max_error = 0;
  MSC::Mesh_sequence plain_decoded;
  double plain_encode_seconds = 0, plain_decode_seconds = 0;
  int trials = 0;                       ///< encodings the search ran
  double search_seconds = 0;            ///< all of them, encode, decode and error
};

/// finds the largest tolerance whose measured maximum vertex error (Euclidean, over every
/// vertex and frame, against `seq`) is at most `bound`, first among ZFP's own tolerances
/// (powers of two, from the largest that bounds the Euclidean error by construction,
/// 2^floor(log2(bound / sqrt 3)), upwards to the first that fails), then by a bisection on
/// log tolerance between the last power of two that holds and the first that fails
/// (`bisection_steps` steps, the data scaled as the file comment says). `connectivity_bytes`
/// is added to every point's bytes; `order` as for encode_zfp().
inline Zfp_search_result zfp_at_max_error(const MSC::Mesh_sequence& seq, Zfp_layout layout, double bound,
                                          std::uint64_t connectivity_bytes,
                                          const std::vector<std::uint32_t>* order = nullptr, int bisection_steps = 10)
{
  Stopwatch search;
  Zfp_search_result out;
  struct Trial { double tolerance; Coded_point point; double max_error; };
  auto run = [&](double t) {
    Trial r{t, Coded_point(), 0};
    Stopwatch te;
    const std::vector<std::uint8_t> bytes = encode_zfp(seq, layout, t, order);
    r.point.encode_seconds = te.seconds();
    Stopwatch td;
    r.point.decoded = decode_zfp(bytes.data(), bytes.size(), seq.triangles(), order);
    r.point.decode_seconds = td.seconds();
    r.point.bytes = connectivity_bytes + bytes.size();
    r.max_error = MSC::max_vertex_error(seq, r.point.decoded);
    ++out.trials;
    return r;
  };
  int e = 0;
  std::frexp(bound / std::sqrt(3.0), &e);
  Trial lo = run(std::ldexp(1.0, e - 1));
  for(int guard = 0; lo.max_error > bound && guard < 8; ++guard) lo = run(lo.tolerance / 2); // ZFP missed its bound
  if(lo.max_error > bound) throw MSC::Mesh_sequence_error("zfp: no tolerance meets the bound");
  Trial hi = run(2 * lo.tolerance);
  for(int guard = 0; hi.max_error <= bound && guard < 16; ++guard) { lo = std::move(hi); hi = run(2 * lo.tolerance); }
  out.plain_tolerance = lo.tolerance;
  out.plain_bytes = lo.point.bytes;
  out.plain_max_error = lo.max_error;
  out.plain_decoded = lo.point.decoded;
  out.plain_encode_seconds = lo.point.encode_seconds;
  out.plain_decode_seconds = lo.point.decode_seconds;
  for(int i = 0; i < bisection_steps && hi.max_error > bound; ++i) {
    Trial mid = run(std::sqrt(lo.tolerance * hi.tolerance));
    (mid.max_error <= bound ? lo : hi) = std::move(mid);
  }
  out.tolerance = lo.tolerance;
  out.max_error = lo.max_error;
  out.point = std::move(lo.point);
  out.search_seconds = search.seconds();
  return out;
}

} // namespace msc_baselines

#endif // MSC_HAVE_ZFP

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_BENCHMARK_BASELINES_ZFP_CODEC_H
