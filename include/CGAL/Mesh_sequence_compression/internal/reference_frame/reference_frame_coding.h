// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The codec's boundary to the static coder of the reference frame (connectivity and
// quantized frame-0 geometry, reference_frame/Static_mesh_coder.h). The encoder needs the exact
// positions the decoder will get, because the whole motion model is fitted against them
// (closed loop).

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_REFERENCE_FRAME_CODING_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_REFERENCE_FRAME_CODING_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/Static_mesh_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/support/byte_io.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

struct Decoded_reference_frame
{
  std::vector<Mesh_sequence::Triangle> triangles;
  std::vector<double> positions; // 3 V, exactly as the decoder computes them
};

/// Codes `V` vertices of frame 0 (`xyz`, 3 V values) and `triangles` with `bits` bits per
/// coordinate with the package's static mesh coder; `decoded` receives the positions the
/// decoder will reconstruct (bit-identical). The decoder gets the same vertices in the same
/// order and the same oriented triangles, possibly in another order and rotation.
inline std::vector<std::uint8_t> encode_reference_frame(std::size_t V, const std::vector<Mesh_sequence::Triangle>& triangles,
                                                        const double* xyz, unsigned bits, std::vector<double>& decoded)
{
  Static_mesh_coder_options options;
  options.bits = bits;
  // The user's vertex order is kept; the order of the faces and their first vertex are not
  // (orientation is): keeping them would cost 12 to 19 more bits per vertex on the shared data.
  options.preserve_face_order = false;
  Static_mesh_encoding e = encode_static_mesh(xyz, V, triangles, options);
  decoded = std::move(e.dequantized);
  return std::move(e.bytes);
}

/// Decodes what encode_reference_frame() wrote and checks it has `V` vertices and `T`
/// triangles, as the stream header says.
inline Decoded_reference_frame decode_reference_frame(const std::uint8_t* data, std::size_t size, std::size_t V,
                                                      std::size_t T, unsigned bits)
{
  Decoded_static_mesh d = decode_static_mesh(data, size);
  if(d.number_of_vertices != V || d.triangles.size() != T || d.grid.bits != bits)
    throw Corrupted_stream_error("compressed mesh sequence: section reference_mesh: it holds "
                                 + std::to_string(d.number_of_vertices) + " vertices and " + std::to_string(d.triangles.size())
                                 + " triangles at " + std::to_string(d.grid.bits) + " bits, the header says "
                                 + std::to_string(V) + ", " + std::to_string(T) + " and " + std::to_string(bits));
  Decoded_reference_frame out;
  out.triangles = std::move(d.triangles);
  out.positions = std::move(d.positions);
  return out;
}

/// The connectivity in a form that depends neither on the order of the triangles nor on
/// their first vertex, but on their orientation and vertex indices: each triangle rotated to
/// start at its smallest index, then the list sorted.
inline std::vector<Mesh_sequence::Triangle> canonical_triangles(std::vector<Mesh_sequence::Triangle> triangles)
{
  for(Mesh_sequence::Triangle& t : triangles)
    while(t[0] > t[1] || t[0] > t[2]) t = {{t[1], t[2], t[0]}};
  std::sort(triangles.begin(), triangles.end());
  return triangles;
}

/// The 64-bit FNV-1a hash of `V`, the triangle count and the canonical triangles
/// (canonical_triangles()), every number as 8 little-endian bytes: what a stream without its
/// connectivity keeps of it.
inline std::uint64_t connectivity_hash(std::size_t V, const std::vector<Mesh_sequence::Triangle>& canonical)
{
  std::uint64_t h = 14695981039346656037ull;
  auto add = [&h](std::uint64_t x) {
    for(int i = 0; i < 8; ++i) {
      h ^= (x >> (8 * i)) & 0xFF;
      h *= 1099511628211ull;
    }
  };
  add(V);
  add(canonical.size());
  for(const Mesh_sequence::Triangle& t : canonical)
    for(std::size_t v : t) add(v);
  return h;
}

/// The reference mesh section of a stream without its connectivity: u64 connectivity_hash(),
/// then frame 0 coded by encode_static_geometry() along the traversal of the canonical
/// triangles (so the decoder, given the triangles in any order and rotation, rebuilds it).
/// `decoded` receives the positions the decoder will reconstruct (bit-identical).
inline std::vector<std::uint8_t> encode_reference_geometry(std::size_t V, const std::vector<Mesh_sequence::Triangle>& triangles,
                                                           const double* xyz, unsigned bits, std::vector<double>& decoded)
{
  const std::vector<Mesh_sequence::Triangle> canonical = canonical_triangles(triangles);
  std::vector<std::uint8_t> out;
  Byte_writer w(out);
  w.write_u64(connectivity_hash(V, canonical));
  w.write_bytes(encode_static_geometry(xyz, V, canonical, bits, decoded));
  return out;
}

/// The connectivity hash a section of encode_reference_geometry() starts with.
inline std::uint64_t stored_connectivity_hash(const std::uint8_t* data, std::size_t size)
{
  return Byte_reader(data, size, "compressed mesh sequence: section reference_mesh").read_u64();
}

/// Decodes frame 0 from a section of encode_reference_geometry(), given the receiver's
/// `triangles` (whose connectivity_hash() the caller has checked against the stored one).
inline Decoded_reference_frame decode_reference_geometry(const std::uint8_t* data, std::size_t size, std::size_t V,
                                                         const std::vector<Mesh_sequence::Triangle>& triangles,
                                                         unsigned bits)
{
  if(size < 8) throw Corrupted_stream_error("compressed mesh sequence: section reference_mesh: truncated (no connectivity hash)");
  Decoded_reference_frame out;
  out.positions = decode_static_geometry(data + 8, size - 8, V, canonical_triangles(triangles), bits);
  out.triangles = triangles;
  return out;
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_REFERENCE_FRAME_REFERENCE_FRAME_CODING_H
