// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Scalar quantization of the prediction errors and its inverse. The encoder quantizes, the
// decoder and the encoder (for its closed-loop distortion) reconstruct with the same rule, so
// both include this file and nothing of each other.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_RESIDUAL_CODING_QUANTIZATION_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_RESIDUAL_CODING_QUANTIZATION_H

#include <CGAL/Mesh_sequence_compression/internal/support/rounded_arithmetic.h>

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace CGAL {
namespace Mesh_sequence_compression {
/// \cond SKIP_IN_MANUAL
namespace internal {

/// Quantizes `r` with step `1 / inv_q`: sign(r) floor(|r| / q + rounding). `rounding` = 1/2
/// is rounding to nearest, the rule of eq. 6; below 1/2 it widens the zero bin (a dead zone).
inline std::int32_t quantize_residual(double r, double inv_q, double rounding = 0.5)
{
  const double t = r * inv_q;
  return t >= 0 ? static_cast<std::int32_t>(std::floor(t + rounding))
                : -static_cast<std::int32_t>(std::floor(-t + rounding));
}

/// Frame i >= 1 from its prediction and quantized residuals (`3 V` values each, per-axis steps).
inline void reconstruct_frame(const double* prediction, const std::int32_t* values, const double step[3], std::size_t V,
                              double* out)
{
  for(std::size_t v = 0; v < V; ++v)
    for(int a = 0; a < 3; ++a) out[3 * v + a] = prediction[3 * v + a] + rounded_product(double(values[3 * v + a]), step[a]);
}

} // namespace internal
/// \endcond
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_RESIDUAL_CODING_QUANTIZATION_H
