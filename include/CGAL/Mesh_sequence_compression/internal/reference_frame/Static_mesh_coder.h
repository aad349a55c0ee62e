// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Static (single-frame) triangle mesh coder, used for the reference frame of a sequence.
//
//   Static_mesh_encoding e = encode_static_mesh(xyz, V, triangles, 12);
//   // e.bytes: the stream; e.dequantized: 3V doubles, bit-identical to what the decoder returns
//   Decoded_static_mesh d = decode_static_mesh(e.bytes.data(), e.bytes.size());
//   // d.positions == e.dequantized (bitwise), d.triangles == triangles (same order, same
//   // rotation of each triple), vertex i stays vertex i.
//
// Any triangle list is accepted (components, boundaries, non-manifold edges, inconsistent
// orientation, isolated vertices). This file holds the stream header and composes the four
// parts, each in its own file: connectivity_coding.h, vertex_order_coding.h,
// face_order_coding.h, geometry_coding.h. The scheme and the stream layout are described in
// the Codec manual, section "The reference-frame coder".

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_STATIC_MESH_CODER_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_STATIC_MESH_CODER_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/connectivity_coding.h>
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/face_order_coding.h>
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/geometry_coding.h>
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/mesh_indexing.h>
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/vertex_order_coding.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// Format version of the static mesh stream.
constexpr std::uint8_t static_mesh_format_version = 1;
/// Largest vertex / triangle count a stream may declare.
constexpr std::uint64_t static_mesh_max_vertices = std::uint64_t(1) << 28;
constexpr std::uint64_t static_mesh_max_triangles = std::uint64_t(1) << 29;

/// Options of the static mesh coder.
struct Static_mesh_coder_options
{
  /// bits per coordinate, in [4, 24].
  unsigned bits = 12;
  /// keep the order of the faces and the first vertex of each (else the decoder returns
  /// the faces in traversal order; orientation and vertex order are kept in any case).
  bool preserve_face_order = true;
  /// one step for the three axes, from the largest extent (cubic cells, as Draco does);
  /// else one step per axis.
  bool cubic_cells = false;
};

/// Sizes of the parts of a static mesh stream, in bytes.
struct Static_mesh_coding_statistics
{
  std::size_t header = 0, connectivity = 0, vertex_order = 0, face_order = 0, geometry = 0;
  std::size_t total() const { return header + connectivity + vertex_order + face_order + geometry; }
};

/// What the encoder produces.
struct Static_mesh_encoding
{
  std::vector<std::uint8_t> bytes;     ///< the stream
  Quantization_grid grid;              ///< the quantization used
  std::vector<std::int32_t> quantized; ///< 3V levels, original vertex order
  std::vector<double> dequantized;     ///< 3V positions, original order, bit-identical to the decoder's
  Static_mesh_coding_statistics statistics;
};

/// What the decoder produces.
struct Decoded_static_mesh
{
  std::size_t number_of_vertices = 0;
  Quantization_grid grid;
  std::vector<std::int32_t> quantized;         ///< 3V levels, original order
  std::vector<double> positions;               ///< 3V dequantized positions, original order
  std::vector<Static_mesh_triangle> triangles; ///< original triangles, order and rotation
};

namespace static_mesh_coder_impl {

// The parts of a stream, in stream order.
enum Stream_part { connectivity_part, vertex_order_part, face_order_part, geometry_part };

// Everything before the four parts.
struct Static_mesh_header
{
  std::size_t V = 0, F = 0;
  Quantization_grid grid;
  std::uint8_t face_order_mode = 0;
  std::size_t lengths[4] = {0, 0, 0, 0};
};

inline void check_static_mesh_input(std::size_t V, const std::vector<Static_mesh_triangle>& triangles)
{
  const std::size_t F = triangles.size();
  if(V > static_mesh_max_vertices || F > static_mesh_max_triangles)
    throw Invalid_input_error("static mesh coder: too many vertices or triangles");
  for(std::size_t f = 0; f < F; ++f) {
    const Static_mesh_triangle& t = triangles[f];
    if(t[0] >= V || t[1] >= V || t[2] >= V)
      throw Invalid_input_error("static mesh coder: triangle " + std::to_string(f) + " refers to a vertex >= "
                                + std::to_string(V));
    if(t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      throw Invalid_input_error("static mesh coder: triangle " + std::to_string(f) + " repeats a vertex");
  }
}

inline void write_static_mesh_header(const Static_mesh_header& h, Byte_writer& w)
{
  w.write_u8(static_mesh_format_version);
  w.write_u8(static_cast<std::uint8_t>(h.grid.bits));
  w.write_varint(h.V);
  w.write_varint(h.F);
  if(h.V > 0) {
    for(int a = 0; a < 3; ++a) w.write_f64(h.grid.lo[a]);
    for(int a = 0; a < 3; ++a) w.write_f64(h.grid.hi[a]);
  }
  w.write_u8(h.face_order_mode);
  for(std::size_t n : h.lengths) w.write_varint(n);
}

inline void read_bounding_box(Byte_reader& r, Quantization_grid& g)
{
  for(int a = 0; a < 3; ++a) g.lo[a] = r.read_f64();
  for(int a = 0; a < 3; ++a) g.hi[a] = r.read_f64();
  for(int a = 0; a < 3; ++a)
    if(!std::isfinite(g.lo[a]) || !std::isfinite(g.hi[a]) || !(g.hi[a] >= g.lo[a]) || !std::isfinite(g.hi[a] - g.lo[a]))
      r.fail("invalid bounding box");
}

// Reads and checks the header: the parts must fill the rest of the buffer exactly, and V
// and F must be justified by their sizes before anything is allocated.
inline Static_mesh_header read_static_mesh_header(Byte_reader& r)
{
  Static_mesh_header h;
  const std::uint8_t version = r.read_u8();
  if(version != static_mesh_format_version) r.fail("unsupported format version " + std::to_string(version));
  h.grid.bits = r.read_u8();
  if(h.grid.bits < 4 || h.grid.bits > 24)
    r.fail("quantization bits " + std::to_string(h.grid.bits) + " outside [4, 24]");
  h.V = static_cast<std::size_t>(r.read_count(static_mesh_max_vertices, "vertex count"));
  h.F = static_cast<std::size_t>(r.read_count(static_mesh_max_triangles, "triangle count"));
  if(h.V > 0) read_bounding_box(r, h.grid);
  if(h.F > 0 && h.V < 3) r.fail("triangles with fewer than 3 vertices");
  h.face_order_mode = r.read_u8();
  if(h.face_order_mode > face_order_not_kept) r.fail("unknown face order mode");
  std::size_t total = 0;
  for(std::size_t& n : h.lengths) {
    n = static_cast<std::size_t>(r.read_count(r.size(), "stream length"));
    total += n;
  }
  if(total != r.remaining()) r.fail("stream lengths do not add up to the buffer size");
  // Every vertex and face costs at least 0.0014 bit in its stream (no adaptive symbol reaches
  // a probability above 1 - 32/32768): bounds V and F by the stream sizes.
  const bool faces_kept = h.face_order_mode != face_order_not_kept;
  if(h.V > 2048 * h.lengths[geometry_part] + 1024) r.fail("vertex count too large for the geometry stream");
  if(h.F > 8192 * h.lengths[faces_kept ? face_order_part : connectivity_part] + 1024 || h.F > 3 * (h.V + 1) * (h.V + 1))
    r.fail("triangle count too large for the stream");
  if(!faces_kept && h.lengths[face_order_part] != 0) r.fail("unexpected face order stream");
  return h;
}

// The quantized levels of `levels` (3V, original order) in traversal order.
inline std::vector<std::int32_t> in_traversal_order(const std::vector<std::int32_t>& levels,
                                                    const std::vector<std::uint32_t>& original_vertex)
{
  std::vector<std::int32_t> q(levels.size());
  for(std::size_t t = 0; t < original_vertex.size(); ++t)
    for(int c = 0; c < 3; ++c) q[3 * t + c] = levels[3 * original_vertex[t] + c];
  return q;
}

} // namespace static_mesh_coder_impl

/// Encodes a triangle mesh (see the file comment). `xyz` holds 3V coordinates.
/// \throws Invalid_input_error on a triangle with an index >= V or a repeated vertex, on a
/// non-finite coordinate, on more than 2^28 vertices or 2^29 triangles, or bits outside [4, 24].
inline Static_mesh_encoding encode_static_mesh(const double* xyz, std::size_t V,
                                               const std::vector<Static_mesh_triangle>& triangles,
                                               const Static_mesh_coder_options& options)
{
  using namespace static_mesh_coder_impl;
  check_static_mesh_input(V, triangles);
  Static_mesh_encoding out;
  out.grid = Quantization_grid::bounding(xyz, V, options.bits, options.cubic_cells);
  out.quantized.resize(3 * V);
  out.dequantized.resize(3 * V);
  for(std::size_t i = 0; i < 3 * V; ++i) {
    const int a = static_cast<int>(i % 3);
    out.quantized[i] = out.grid.quantize(xyz[i], a);
    out.dequantized[i] = out.grid.dequantize(out.quantized[i], a);
  }

  Static_mesh_header h;
  h.V = V;
  h.F = triangles.size();
  h.grid = out.grid;
  h.face_order_mode = face_order_not_kept;
  std::vector<std::uint8_t> parts[4];
  Traversal traversal;
  parts[connectivity_part] = Connectivity_encoder(V, triangles).encode(traversal);
  parts[vertex_order_part] = encode_vertex_order(traversal.original_vertex);
  if(options.preserve_face_order)
    parts[face_order_part] = encode_face_order(V, traversal.original_face,
                                               reference_faces(traversal.faces, traversal.original_vertex),
                                               triangles, h.face_order_mode);
  parts[geometry_part] = encode_geometry(in_traversal_order(out.quantized, traversal.original_vertex),
                                         traversal.faces, out.grid.max_level());
  for(int i = 0; i < 4; ++i) h.lengths[i] = parts[i].size();

  Byte_writer w(out.bytes);
  write_static_mesh_header(h, w);
  out.statistics.header = out.bytes.size();
  out.statistics.connectivity = parts[connectivity_part].size();
  out.statistics.vertex_order = parts[vertex_order_part].size();
  out.statistics.face_order = parts[face_order_part].size();
  out.statistics.geometry = parts[geometry_part].size();
  for(const std::vector<std::uint8_t>& p : parts) w.write_bytes(p);
  return out;
}

/// Encodes a triangle mesh at `bits` bits per coordinate (per-axis box, face order kept).
inline Static_mesh_encoding encode_static_mesh(const double* xyz, std::size_t V,
                                               const std::vector<Static_mesh_triangle>& triangles,
                                               unsigned bits = 12)
{
  Static_mesh_coder_options o;
  o.bits = bits;
  return encode_static_mesh(xyz, V, triangles, o);
}

/// Encodes a mesh given as a vector of 3V coordinates.
inline Static_mesh_encoding encode_static_mesh(const std::vector<double>& xyz,
                                               const std::vector<Static_mesh_triangle>& triangles,
                                               unsigned bits = 12)
{
  return encode_static_mesh(xyz.data(), xyz.size() / 3, triangles, bits);
}

/// Decodes a stream of encode_static_mesh().
/// \throws Corrupted_stream_error on any inconsistency (truncation, bad counts, invalid
/// references, trailing bytes); never allocates more than what the stream length justifies.
inline Decoded_static_mesh decode_static_mesh(const std::uint8_t* data, std::size_t size)
{
  using namespace static_mesh_coder_impl;
  Byte_reader r(data, size, "static mesh stream");
  const Static_mesh_header h = read_static_mesh_header(r);
  const std::uint8_t* part[4];
  for(int i = 0; i < 4; ++i) part[i] = r.read_bytes(h.lengths[i]);

  const std::vector<Traversal_face> faces
    = Connectivity_decoder(part[connectivity_part], h.lengths[connectivity_part], h.V, h.F).decode();
  const std::vector<std::uint32_t> original_vertex
    = decode_vertex_order(part[vertex_order_part], h.lengths[vertex_order_part], h.V);
  Decoded_static_mesh out;
  out.number_of_vertices = h.V;
  out.grid = h.grid;
  out.triangles = decode_face_order(h.face_order_mode, h.V, reference_faces(faces, original_vertex),
                                    part[face_order_part], h.lengths[face_order_part]);
  const std::vector<std::int32_t> q
    = decode_geometry(part[geometry_part], h.lengths[geometry_part], h.V, faces, h.grid.max_level());
  out.quantized.resize(3 * h.V);
  out.positions.resize(3 * h.V);
  for(std::size_t t = 0; t < h.V; ++t)
    for(int c = 0; c < 3; ++c) {
      out.quantized[3 * original_vertex[t] + c] = q[3 * t + c];
      out.positions[3 * original_vertex[t] + c] = out.grid.dequantize(q[3 * t + c], c);
    }
  return out;
}

/// Decodes a stream held in a vector.
inline Decoded_static_mesh decode_static_mesh(const std::vector<std::uint8_t>& bytes)
{
  return decode_static_mesh(bytes.data(), bytes.size());
}

/// The traversal the connectivity coder makes of `triangles` (checked: indices < V, no
/// repeated vertex): a function of the list alone, so a decoder holding the same list rebuilds it.
inline static_mesh_coder_impl::Traversal static_mesh_traversal(std::size_t V, const std::vector<Static_mesh_triangle>& triangles)
{
  static_mesh_coder_impl::Traversal traversal;
  static_mesh_coder_impl::Connectivity_encoder(V, triangles).encode(traversal);
  return traversal;
}

/// Encodes only the geometry of a mesh whose connectivity the decoder already holds: u8 bits,
/// the bounding box (6 f64), then the levels coded as encode_static_mesh() codes them, in the
/// order of the traversal of `triangles` (the decoder must be given the same list).
/// `dequantized` receives the 3V positions the decoder will return (bit-identical).
/// \throws Invalid_input_error as encode_static_mesh().
inline std::vector<std::uint8_t> encode_static_geometry(const double* xyz, std::size_t V,
                                                        const std::vector<Static_mesh_triangle>& triangles,
                                                        unsigned bits, std::vector<double>& dequantized)
{
  using namespace static_mesh_coder_impl;
  check_static_mesh_input(V, triangles);
  const Quantization_grid grid = Quantization_grid::bounding(xyz, V, bits);
  std::vector<std::int32_t> levels(3 * V);
  dequantized.resize(3 * V);
  for(std::size_t i = 0; i < 3 * V; ++i) {
    const int a = static_cast<int>(i % 3);
    levels[i] = grid.quantize(xyz[i], a);
    dequantized[i] = grid.dequantize(levels[i], a);
  }
  const Traversal traversal = static_mesh_traversal(V, triangles);
  std::vector<std::uint8_t> out;
  Byte_writer w(out);
  w.write_u8(static_cast<std::uint8_t>(grid.bits));
  for(int a = 0; a < 3; ++a) w.write_f64(grid.lo[a]);
  for(int a = 0; a < 3; ++a) w.write_f64(grid.hi[a]);
  w.write_bytes(encode_geometry(in_traversal_order(levels, traversal.original_vertex), traversal.faces, grid.max_level()));
  return out;
}

/// Decodes what encode_static_geometry() wrote for `V` vertices and `triangles` (checked by
/// the caller: indices < V, no repeated vertex): 3V positions in the original vertex order.
/// \throws Corrupted_stream_error on any inconsistency of the stream.
inline std::vector<double> decode_static_geometry(const std::uint8_t* data, std::size_t size, std::size_t V,
                                                  const std::vector<Static_mesh_triangle>& triangles, unsigned bits)
{
  using namespace static_mesh_coder_impl;
  Byte_reader r(data, size, "static mesh geometry");
  Quantization_grid grid;
  grid.bits = r.read_u8();
  if(grid.bits != bits)
    r.fail("quantization bits " + std::to_string(grid.bits) + ", the header says " + std::to_string(bits));
  read_bounding_box(r, grid);
  const std::size_t n = r.remaining();
  if(V > 2048 * n + 1024) r.fail("vertex count too large for the geometry stream"); // as read_static_mesh_header
  const std::uint8_t* payload = r.read_bytes(n);
  const Traversal traversal = static_mesh_traversal(V, triangles);
  const std::vector<std::int32_t> q = decode_geometry(payload, n, V, traversal.faces, grid.max_level());
  std::vector<double> positions(3 * V);
  for(std::size_t t = 0; t < V; ++t)
    for(int c = 0; c < 3; ++c) positions[3 * traversal.original_vertex[t] + c] = grid.dequantize(q[3 * t + c], c);
  return positions;
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_STATIC_MESH_CODER_H
