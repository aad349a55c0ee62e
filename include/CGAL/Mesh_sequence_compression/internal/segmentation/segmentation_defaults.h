// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The default values of the segmentation's named parameters, stated once for the
// segmentation, the encoder and their documentation.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_SEGMENTATION_DEFAULTS_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_SEGMENTATION_DEFAULTS_H

namespace CGAL {
namespace Mesh_sequence_compression {
namespace internal {

/// \cond SKIP_IN_MANUAL

struct Segmentation_defaults
{
  static constexpr unsigned number_of_clusters = 30;
  // mu is a sum of a few smooth distance fields, for which 50 eigenpairs already resolve
  // every limb, at half the eigensolver time of the diffusion distance's default (100)
  static constexpr unsigned number_of_eigenpairs = 50;
  static constexpr double feature_prominence = 0.1;
  static constexpr unsigned number_of_intervals = 64;
  static constexpr unsigned number_of_refinement_steps = 10;
  static constexpr double concavity_smoothing = 0.05;
  static constexpr unsigned max_motion_iterations = 100;
};

/// \endcond

} // namespace internal
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_INTERNAL_SEGMENTATION_SEGMENTATION_DEFAULTS_H
