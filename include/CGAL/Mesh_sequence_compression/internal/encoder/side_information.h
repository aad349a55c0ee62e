// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The sections before the residuals: reference frame, key vector, transforms and weights.
// Everything after them is fitted against what the decoder will have (the decoded frame 0,
// the quantized model): the closed loop.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_SIDE_INFORMATION_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_SIDE_INFORMATION_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/encoder_settings.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/stage_clock.h>
#include <CGAL/Mesh_sequence_compression/internal/mesh/vertex_adjacency.h>
#include <CGAL/Mesh_sequence_compression/internal/motion_model/key_vector_coder.h>
#include <CGAL/Mesh_sequence_compression/internal/motion_model/motion_model.h>
#include <CGAL/Mesh_sequence_compression/internal/motion_model/motion_fitting.h>
#include <CGAL/Mesh_sequence_compression/internal/motion_model/transform_coding.h>
#include <CGAL/Mesh_sequence_compression/internal/motion_model/weight_coding.h>
#include <CGAL/Mesh_sequence_compression/internal/reference_frame/reference_frame_coding.h>
#include <CGAL/Mesh_sequence_compression/internal/stream_format/chunk_index.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

struct Side_information
{
  std::vector<double> frame0; // the decoder's frame 0
  Vertex_adjacency adjacency;
  Motion_model model;         // as the decoder will dequantize it
  Section_payload reference, keys, transforms, weights;
  Section_payload principal_axes; // empty when the stream is coded in the input's axes
  Section_payload quality_target; // empty when the stream was encoded for a rate
  Section_payload frame_timing;   // empty for the default timing

  Side_information(std::size_t V, const std::vector<Mesh_sequence::Triangle>& triangles) : adjacency(V, triangles) {}
};

/// The sections of a stream, in the order of the header made by make_stream_header(): the side
/// information, `residuals`, `basis` (none: nullptr), the principal axes, the quality target
/// and the frame timing if there are any.
inline std::vector<const Section_payload*> stream_payloads(const Side_information& side, const Section_payload& residuals,
                                                           const Section_payload* basis)
{
  std::vector<const Section_payload*> p = {&side.reference, &side.keys, &side.transforms, &side.weights, &residuals};
  if(basis != nullptr) p.push_back(basis);
  if(!side.principal_axes.bytes.empty()) p.push_back(&side.principal_axes);
  if(!side.quality_target.bytes.empty()) p.push_back(&side.quality_target);
  if(!side.frame_timing.bytes.empty()) p.push_back(&side.frame_timing);
  return p;
}

/// Codes the reference frame, the key vector `cluster` (values in [0, K)), the transforms and
/// the weights of `seq`.
inline void encode_side_information(const Mesh_sequence& seq, const std::vector<std::uint32_t>& cluster, std::size_t K,
                                    const Encoder_settings& settings, Stage_clock& clock, Side_information& out)
{
  const std::size_t V = seq.number_of_vertices(), F = seq.number_of_frames();
  settings.report("reference frame", 0);
  if(settings.omit_connectivity)
    out.reference =
      whole_section(encode_reference_geometry(V, seq.triangles(), seq.frame(0), settings.reference_bits, out.frame0));
  else
    out.reference =
      whole_section(encode_reference_frame(V, seq.triangles(), seq.frame(0), settings.reference_bits, out.frame0));
  clock.lap("reference_frame");

  settings.report("key vector", 0);
  out.keys = whole_section(encode_key_vector(out.adjacency, cluster, K));
  clock.lap("key_vector");

  settings.report("transforms", 0);
  Motion_model& m = out.model;
  m.V = V; m.F = F; m.K = K;
  m.bits = settings.side_information_bits;
  m.cluster = cluster;
  m.candidates = cluster_neighbors(out.adjacency, cluster, K);
  set_scale(m, out.frame0.data());
  set_cluster_geometry(m, out.frame0.data());
  fit_transforms(m, out.frame0.data(), seq.coordinates().data());
  out.transforms = encode_transforms(m);
  clock.lap("transforms");

  settings.report("weights", 0);
  // Below a step of the reference grid, better prediction no longer saves bits.
  const double reference_step = m.scale * std::ldexp(1.0, -int(settings.reference_bits));
  fit_weights(m, out.frame0.data(), seq.coordinates().data(), reference_step * reference_step);
  out.weights = whole_section(encode_weights(m, out.adjacency));
  clock.lap("weights");
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_SIDE_INFORMATION_H
