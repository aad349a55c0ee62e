// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What an encoding was asked to meet (a rate, a KG error or a maximum vertex error) and what
// it achieved: reported by the encoder's statistics and stored in the stream, so that the
// decoder and `info` can say it too.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_ENCODING_TARGET_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_ENCODING_TARGET_H

namespace CGAL {
namespace Mesh_sequence_compression {

/// \ingroup PkgMeshSequenceCompressionRef
/// The kind of target an encoding meets (named parameters `target_bpvf`, `target_kg_error`,
/// `max_vertex_error` and `relative_max_vertex_error` of `Mesh_sequence_encoder`).
enum class Encoding_target_kind
{
  rate = 0,            ///< a rate in bits per vertex per frame (the default)
  kg_error = 1,        ///< a KG error, in percent: the achieved error is at most the target
  max_vertex_error = 2 ///< a bound on the Euclidean error of every vertex of every frame, in mesh units
};

/// \ingroup PkgMeshSequenceCompressionRef
/// returns `rate`, `kg_error` or `max_vertex_error`.
inline const char* encoding_target_name(Encoding_target_kind kind)
{
  switch(kind) {
  case Encoding_target_kind::kg_error: return "kg_error";
  case Encoding_target_kind::max_vertex_error: return "max_vertex_error";
  default: return "rate";
  }
}

/// \ingroup PkgMeshSequenceCompressionRef
/// A quality target and what the encoder achieved, as stored in a stream (format version 5).
struct Encoding_target
{
  /// the kind of target
  Encoding_target_kind kind = Encoding_target_kind::rate;
  /// the target: bits per vertex per frame, a KG error in percent, or a distance in mesh units
  double target = 0;
  /// what the decoded sequence achieves, in the target's unit: for `max_vertex_error`, the largest
  /// Euclidean distance between a decoded vertex and the input over all vertices and frames
  /// (decoded in double precision, or rounded to float32: the larger); for `kg_error`, the KG error
  double achieved = 0;
};

} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_ENCODING_TARGET_H
