// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The encoder's settings, as read from its named parameters; the defaults stated here are
// those of the parameters.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_ENCODER_SETTINGS_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_ENCODER_SETTINGS_H

#include <CGAL/Mesh_sequence_compression/Frame_timing.h>
#include <CGAL/Mesh_sequence_compression/encoding_target.h>

#include <functional>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

struct Encoder_settings
{
  unsigned reference_bits = 12;
  // reference_quantization_bits not given: frame 0's bits are chosen by rate (precision_by_rate.h),
  // reference_bits being the first pass's
  bool reference_bits_by_rate = false;
  unsigned side_information_bits = 12;
  double target_bpvf = 6;
  // a quality target replaces the rate target (target_kg_error, max_vertex_error): the kind,
  // and its value (KG percent, or the bound in mesh units, resolved from the relative form
  // by the encoder before encoding)
  Encoding_target_kind target = Encoding_target_kind::rate;
  double target_kg_error = 0;
  double max_vertex_error = 0;
  unsigned threads = 1; // from number_of_threads, whose default parameters.h states
  double rounding = 0.4; // the default of quantization_rounding: a small dead zone (see quantize_residual)
  bool lossless = false;  // lossless float32 residual coder, every frame exact; no rate control
  bool trajectory_basis = true; // false: the paper's scheme (no residual_basis section, a version 2 stream)
  bool principal_axes = true; // code in the motion's principal axes (with the trajectory basis only)
  bool omit_connectivity = false; // the stream keeps frame 0 and a hash of the connectivity, not the connectivity
  // the rate control's first residual steps, when a pass before found them (0: none; the
  // Lagrangian allocation gives them)
  double initial_steps[3] = {0, 0, 0};
  Frame_timing timing; // of the frames; a frame_timing section unless the default
  std::function<void(const char*, double)> progress;

  void report(const char* stage, double fraction) const
  {
    if(progress) progress(stage, fraction);
  }
};

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_ENCODER_ENCODER_SETTINGS_H
