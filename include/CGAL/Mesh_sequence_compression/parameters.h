// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters of the Mesh_sequence_compression package. They are CGAL named
// parameters (`CGAL::Named_function_parameters`), so they chain with CGAL's own
// (`vertex_point_map`, `vertex_index_map`, `geom_traits`, ...) in both orders:
//
//   namespace MSC = CGAL::Mesh_sequence_compression;
//   MSC::parameters::number_of_clusters(30).vertex_point_map(vpm);                 // ours first
//   MSC::parameters::number_of_clusters(30, CGAL::parameters::vertex_point_map(vpm)); // CGAL's first
//
// CGAL's member chaining (`.vertex_point_map(...)`) cannot be extended from outside
// CGAL, so our parameters are appended with the two-argument form instead.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_PARAMETERS_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

namespace CGAL {
namespace Mesh_sequence_compression {

/// \cond SKIP_IN_MANUAL
namespace internal_np {
#define CGAL_MSC_NAMED_PARAMETER_TAG(NAME) enum NAME##_t { NAME };
CGAL_MSC_NAMED_PARAMETER_TAG(number_of_eigenpairs)
CGAL_MSC_NAMED_PARAMETER_TAG(diffusion_time)
CGAL_MSC_NAMED_PARAMETER_TAG(number_of_clusters)
CGAL_MSC_NAMED_PARAMETER_TAG(refine_boundaries)
CGAL_MSC_NAMED_PARAMETER_TAG(feature_points_output_iterator)
CGAL_MSC_NAMED_PARAMETER_TAG(animation_frames)
CGAL_MSC_NAMED_PARAMETER_TAG(reference_quantization_bits)
CGAL_MSC_NAMED_PARAMETER_TAG(side_information_quantization_bits)
CGAL_MSC_NAMED_PARAMETER_TAG(target_bpvf)
CGAL_MSC_NAMED_PARAMETER_TAG(vertex_cluster_map)
CGAL_MSC_NAMED_PARAMETER_TAG(progress_callback)
CGAL_MSC_NAMED_PARAMETER_TAG(lossless)
CGAL_MSC_NAMED_PARAMETER_TAG(feature_prominence)
CGAL_MSC_NAMED_PARAMETER_TAG(number_of_intervals)
CGAL_MSC_NAMED_PARAMETER_TAG(number_of_refinement_steps)
CGAL_MSC_NAMED_PARAMETER_TAG(concavity_smoothing)
CGAL_MSC_NAMED_PARAMETER_TAG(max_motion_iterations)
#undef CGAL_MSC_NAMED_PARAMETER_TAG
} // namespace internal_np
/// \endcond

/// Free functions creating the named parameters of the package.
/// Each has a one-argument form that starts a chain and a two-argument form that
/// appends the parameter to an existing chain (CGAL's or ours).
namespace parameters {

using CGAL::parameters::choose_parameter;
using CGAL::parameters::default_values;
using CGAL::parameters::Default_named_parameters;
using CGAL::parameters::get_parameter;

/// \cond SKIP_IN_MANUAL
#define CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(NAME)                                              \
  template <typename K>                                                                       \
  CGAL::Named_function_parameters<K, internal_np::NAME##_t> NAME(const K& k)                  \
  {                                                                                           \
    return CGAL::Named_function_parameters<K, internal_np::NAME##_t>(k);                      \
  }                                                                                           \
  template <typename K, typename T, typename Tag, typename Base>                              \
  CGAL::Named_function_parameters<K, internal_np::NAME##_t,                                   \
                                  CGAL::Named_function_parameters<T, Tag, Base> >             \
  NAME(const K& k, const CGAL::Named_function_parameters<T, Tag, Base>& np)                  \
  {                                                                                           \
    return CGAL::Named_function_parameters<K, internal_np::NAME##_t,                          \
                                           CGAL::Named_function_parameters<T, Tag, Base> >(k, np); \
  }
/// \endcond

#ifdef DOXYGEN_RUNNING
/// Number of Laplace–Beltrami eigenpairs computed for the diffusion distance
/// (an `unsigned int`; default 100, reduced automatically on small meshes).
template <typename K> unspecified_type number_of_eigenpairs(const K& k);
/// Diffusion time `t` of the heat kernel (a positive `double`; default scale-aware,
/// see `Heat_kernel_diffusion_distance_3`).
template <typename K> unspecified_type diffusion_time(const K& k);
/// Number of clusters `K` of the segmentation (an `unsigned int`; default 30).
template <typename K> unspecified_type number_of_clusters(const K& k);
/// Whether the segmentation refines its boundaries by concavity (a `bool`; default `true`).
template <typename K> unspecified_type refine_boundaries(const K& k);
/// Output iterator receiving the vertex descriptors of the feature points found by the segmentation.
template <typename K> unspecified_type feature_points_output_iterator(const K& k);
/// The animation frames (a `Mesh_sequence`), enabling motion-aware refinement of the segmentation.
template <typename K> unspecified_type animation_frames(const K& k);
/// Quantization bits per coordinate of the reference frame (an `unsigned int` in [4, 24]; default 12).
template <typename K> unspecified_type reference_quantization_bits(const K& k);
/// Quantization bits of the affine transforms and weights (an `unsigned int` in [4, 24]; default 12).
template <typename K> unspecified_type side_information_quantization_bits(const K& k);
/// Target rate in bits per vertex per frame, counting every bit of the stream (a positive `double`).
template <typename K> unspecified_type target_bpvf(const K& k);
/// A readable vertex property map giving each vertex its cluster index in [0, K).
template <typename K> unspecified_type vertex_cluster_map(const K& k);
/// A callable `void(const char* stage, double fraction)` informed of the encoder's progress.
template <typename K> unspecified_type progress_callback(const K& k);
/// Whether the encoder works losslessly (a `bool`; default `false`).
template <typename K> unspecified_type lossless(const K& k);
#else
CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(number_of_eigenpairs)
CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(diffusion_time)
CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(number_of_clusters)
CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(refine_boundaries)
CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(feature_points_output_iterator)
CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(animation_frames)
CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(reference_quantization_bits)
CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(side_information_quantization_bits)
CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(target_bpvf)
CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(vertex_cluster_map)
CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(progress_callback)
CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(lossless)
CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(feature_prominence)
CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(number_of_intervals)
CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(number_of_refinement_steps)
CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(concavity_smoothing)
CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(max_motion_iterations)
#endif
#undef CGAL_MSC_NAMED_PARAMETER_FUNCTIONS

} // namespace parameters
} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_PARAMETERS_H
