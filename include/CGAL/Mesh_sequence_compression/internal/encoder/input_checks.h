// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What an encoder input must satisfy, checked before any work with messages that name the
// frame and vertex at fault.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_INPUT_CHECKS_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_INPUT_CHECKS_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/residual_coding/lossless_residual_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/stream_header.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// Checks what any encoder input must satisfy (`what` names the caller in messages).
inline void check_sequence_for_encoding(const Mesh_sequence& seq, const char* what)
{
  const std::string w(what);
  if(seq.number_of_vertices() == 0) throw Invalid_input_error(w + ": the mesh has no vertex");
  if(seq.number_of_triangles() == 0) throw Invalid_input_error(w + ": the mesh has no triangle");
  if(seq.number_of_frames() == 0) throw Invalid_input_error(w + ": the sequence has no frame");
  if(seq.number_of_frames() == 1)
    throw Invalid_input_error(w + ": the sequence has a single frame; an animation needs at least two "
                                  "(code a static mesh with a static mesh coder)");
  if(seq.number_of_vertices() > max_stream_vertices || seq.number_of_frames() > max_stream_frames
     || std::uint64_t(seq.number_of_vertices()) * seq.number_of_frames() > max_stream_vertex_frames)
    throw Invalid_input_error(w + ": the sequence is too large for the format (" + std::to_string(seq.number_of_vertices())
                              + " vertices x " + std::to_string(seq.number_of_frames()) + " frames)");
  const std::vector<double>& c = seq.coordinates();
  for(std::size_t i = 0; i < c.size(); ++i)
    if(!std::isfinite(c[i]))
      throw Invalid_input_error(w + ": frame " + std::to_string(i / (3 * seq.number_of_vertices())) + ", vertex "
                                + std::to_string((i / 3) % seq.number_of_vertices()) + " has a non-finite coordinate");
}

/// Lossless mode codes float32 coordinates bit for bit; a coordinate that is not a float32
/// value (double input) is refused rather than silently rounded.
inline void check_float32_for_lossless(const Mesh_sequence& seq, const char* what)
{
  const std::vector<double>& c = seq.coordinates();
  for(std::size_t i = 0; i < c.size(); ++i)
    if(!is_float32(c[i]))
      throw Invalid_input_error(std::string(what) + ": lossless mode codes float32 coordinates exactly, but frame "
                                + std::to_string(i / (3 * seq.number_of_vertices())) + ", vertex "
                                + std::to_string((i / 3) % seq.number_of_vertices())
                                + " has a coordinate that is not a float32 value (double input is not supported "
                                  "losslessly; round it to float32 first)");
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_INPUT_CHECKS_H
