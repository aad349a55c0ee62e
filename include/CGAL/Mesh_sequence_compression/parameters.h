// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters of the Mesh_sequence_compression package. A chain started by one of
// ours reads flat, like CGAL's, and may hold CGAL's parameters too (the ones the package
// reads are members of the chain: `vertex_point_map`, `vertex_index_map`, `face_index_map`,
// `geom_traits`):
//
//   namespace MSC = CGAL::Mesh_sequence_compression;
//   MSC::parameters::number_of_clusters(30).target_bpvf(4.).vertex_point_map(vpm);
//   MSC::parameters::vertex_point_map(vpm).lossless(true);
//
// Chains started by `CGAL::parameters::...` are accepted everywhere too; ours are appended to
// them with the two-argument form, `MSC::parameters::lossless(true, CGAL::parameters::vertex_point_map(vpm))`.

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_PARAMETERS_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <thread>

namespace CGAL {
namespace Mesh_sequence_compression {

/// \cond SKIP_IN_MANUAL
namespace internal_np {
// The tags of our parameters, one a line.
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
CGAL_MSC_NAMED_PARAMETER_TAG(number_of_threads)
CGAL_MSC_NAMED_PARAMETER_TAG(quantization_rounding)
CGAL_MSC_NAMED_PARAMETER_TAG(trajectory_basis)
CGAL_MSC_NAMED_PARAMETER_TAG(omit_connectivity)
CGAL_MSC_NAMED_PARAMETER_TAG(principal_axes)
CGAL_MSC_NAMED_PARAMETER_TAG(target_kg_error)
CGAL_MSC_NAMED_PARAMETER_TAG(max_vertex_error)
CGAL_MSC_NAMED_PARAMETER_TAG(relative_max_vertex_error)
CGAL_MSC_NAMED_PARAMETER_TAG(frame_timing)
CGAL_MSC_NAMED_PARAMETER_TAG(triangulate_faces)
#undef CGAL_MSC_NAMED_PARAMETER_TAG

// Our parameters, one a line: the member and free functions of each (its tag is NAME##_t above).
#define CGAL_MSC_FOR_EACH_NAMED_PARAMETER(X) \
  X(number_of_eigenpairs)                    \
  X(diffusion_time)                          \
  X(number_of_clusters)                      \
  X(refine_boundaries)                       \
  X(feature_points_output_iterator)          \
  X(animation_frames)                        \
  X(reference_quantization_bits)             \
  X(side_information_quantization_bits)      \
  X(target_bpvf)                             \
  X(vertex_cluster_map)                      \
  X(progress_callback)                       \
  X(lossless)                                \
  X(number_of_threads)                       \
  X(feature_prominence)                      \
  X(number_of_intervals)                     \
  X(number_of_refinement_steps)              \
  X(concavity_smoothing)                     \
  X(max_motion_iterations)                   \
  X(quantization_rounding)                   \
  X(trajectory_basis)                        \
  X(omit_connectivity)                       \
  X(principal_axes)                          \
  X(target_kg_error)                         \
  X(max_vertex_error)                        \
  X(relative_max_vertex_error)               \
  X(frame_timing)                            \
  X(triangulate_faces)

// The CGAL parameters the package reads, one a line (function name, CGAL tag type), so that
// our chains continue after them.
#define CGAL_MSC_FOR_EACH_CGAL_NAMED_PARAMETER(X)                            \
  X(vertex_point_map, CGAL::internal_np::vertex_point_t)                     \
  X(vertex_index_map, CGAL::internal_np::vertex_index_t)                     \
  X(face_index_map, CGAL::internal_np::face_index_t)                         \
  X(geom_traits, CGAL::internal_np::geom_traits_t)

// A link of one of our chains below its head. It is a CGAL parameter node but not a
// `Named_function_parameters`: a chain then has exactly one `Named_function_parameters` base
// (its head's), so `CGAL::parameters::get_parameter(const Named_function_parameters<T, Tag, Base>&, tag)`
// and every CGAL function taking one deduce it from our derived class, also on compilers
// without CWG 2303 (where deduction fails when several bases match).
template <typename T, typename Tag, typename Base>
struct Named_parameters_link : CGAL::internal_np::Named_params_impl<T, Tag, Base>
{
  typedef CGAL::internal_np::Named_params_impl<T, Tag, Base> base;
  explicit Named_parameters_link(const base& b) : base(b) {}
};
} // namespace internal_np
/// \endcond

/// A chain of named parameters started by one of `Mesh_sequence_compression::parameters`: a
/// `CGAL::Named_function_parameters` whose member functions append any of the package's
/// parameters, or one of the CGAL parameters `vertex_point_map`, `vertex_index_map`,
/// `face_index_map` and `geom_traits`, and return such a chain again. Other CGAL
/// parameters can be appended too, with CGAL's members, after which the chain is CGAL's.
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  /// \cond SKIP_IN_MANUAL
  typedef CGAL::Named_function_parameters<T, Tag, Base> cgal_parameters;
  typedef internal_np::Named_parameters_link<T, Tag, Base> link;

  explicit Named_parameters(const T& v) : cgal_parameters(v) {}
  Named_parameters(const T& v, const Base& b) : cgal_parameters(v, b) {}

#define CGAL_MSC_NAMED_PARAMETER_MEMBER_WITH_TAG(NAME, TAG)           \
  template <typename K>                                               \
  Named_parameters<K, TAG, link> NAME(const K& k) const               \
  {                                                                   \
    return Named_parameters<K, TAG, link>(k, link(*this));            \
  }
#define CGAL_MSC_NAMED_PARAMETER_MEMBER(NAME) CGAL_MSC_NAMED_PARAMETER_MEMBER_WITH_TAG(NAME, internal_np::NAME##_t)
  CGAL_MSC_FOR_EACH_NAMED_PARAMETER(CGAL_MSC_NAMED_PARAMETER_MEMBER)
  CGAL_MSC_FOR_EACH_CGAL_NAMED_PARAMETER(CGAL_MSC_NAMED_PARAMETER_MEMBER_WITH_TAG)
#undef CGAL_MSC_NAMED_PARAMETER_MEMBER
#undef CGAL_MSC_NAMED_PARAMETER_MEMBER_WITH_TAG
  /// \endcond
};

/// Free functions starting a chain of named parameters (`Named_parameters`).
/// Each of the package's also has a two-argument form that appends it to an existing chain,
/// CGAL's or ours, and returns a CGAL chain: `lossless(true, CGAL::parameters::vertex_point_map(vpm))`.
namespace parameters {

using CGAL::parameters::choose_parameter;
using CGAL::parameters::default_values;
using CGAL::parameters::Default_named_parameters;
using CGAL::parameters::get_parameter;

/// \cond SKIP_IN_MANUAL
#define CGAL_MSC_NAMED_PARAMETER_START_WITH_TAG(NAME, TAG)                                    \
  template <typename K>                                                                       \
  Named_parameters<K, TAG> NAME(const K& k)                                                   \
  {                                                                                           \
    return Named_parameters<K, TAG>(k);                                                       \
  }
#define CGAL_MSC_NAMED_PARAMETER_FUNCTIONS(NAME)                                              \
  CGAL_MSC_NAMED_PARAMETER_START_WITH_TAG(NAME, internal_np::NAME##_t)                        \
  template <typename K, typename T, typename Tag, typename Base>                              \
  CGAL::Named_function_parameters<K, internal_np::NAME##_t, CGAL::Named_function_parameters<T, Tag, Base> > \
  NAME(const K& k, const CGAL::Named_function_parameters<T, Tag, Base>& np)                  \
  {                                                                                           \
    return CGAL::Named_function_parameters<K, internal_np::NAME##_t,                          \
                                           CGAL::Named_function_parameters<T, Tag, Base> >(k, np); \
  }
/// \endcond

#ifdef DOXYGEN_RUNNING
/// Number of Laplace–Beltrami eigenpairs computed for the diffusion distance, per connected
/// component (an `unsigned int`; default 100, lowered to the number of vertices of a small component).
template <typename K> unspecified_type number_of_eigenpairs(const K& k);
/// Diffusion time `t` of the heat kernel, for every connected component (a positive `double`;
/// default scale-aware, each component its own, see `Heat_kernel_diffusion_distance_3`).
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
/// Target KG error in percent, replacing `target_bpvf`: the encoder chooses the rate so that the
/// decoded sequence's KG error lies between 0.97 and 1 times it, never above (a positive `double`).
template <typename K> unspecified_type target_kg_error(const K& k);
/// Bound on the Euclidean distance between every decoded vertex of every frame (frame 0 included)
/// and the input, in mesh units, replacing `target_bpvf`: a guarantee, checked by the encoder
/// against what the decoder computes (a positive `double`).
template <typename K> unspecified_type max_vertex_error(const K& k);
/// The same bound as `max_vertex_error`, given as a fraction of the bounding-box diagonal of frame 0
/// (a positive `double`).
template <typename K> unspecified_type relative_max_vertex_error(const K& k);
/// Whether the mesh readers (`IO::read_reference_mesh()`, `IO::read_mesh_sequence()`,
/// `IO::read_mesh_frames()`) triangulate a file's polygons with
/// `CGAL::Polygon_mesh_processing::triangulate_faces()` instead of refusing them (a `bool`;
/// default `false`). The vertices are kept, in their order.
template <typename K> unspecified_type triangulate_faces(const K& k);
/// A readable vertex property map giving each vertex its cluster index in [0, K).
template <typename K> unspecified_type vertex_cluster_map(const K& k);
/// A callable `void(const char* stage, double fraction)` informed of the encoder's progress.
template <typename K> unspecified_type progress_callback(const K& k);
/// Whether the encoder works losslessly (a `bool`; default `false`).
template <typename K> unspecified_type lossless(const K& k);
/// Whether the encoder approximates the prediction errors by a trajectory basis before coding
/// what is left frame by frame (a `bool`; default `true`; `false` is the paper's scheme).
template <typename K> unspecified_type trajectory_basis(const K& k);
/// Whether the encoder codes the positions in the principal axes of the motion, stored in the
/// stream, rather than in the input's axes (a `bool`; default `true`; with `trajectory_basis` only).
template <typename K> unspecified_type principal_axes(const K& k);
/// Number of threads the encoder and the eigensolver of the diffusion distance may use (an
/// `unsigned int`; default `std::thread::hardware_concurrency()`, and at least 1: 1 runs
/// everything on the calling thread). Streams and results do not depend on it.
template <typename K> unspecified_type number_of_threads(const K& k);
/// Minimum persistence of a diffusion-eccentricity maximum, relative to the range of the
/// eccentricity over its component, for it to be a feature point of the segmentation (a
/// non-negative `double`; default 0.1; above 1, only the highest maximum of each component).
template <typename K> unspecified_type feature_prominence(const K& k);
/// Number of equal intervals of the segmentation's scalar function \f$\mu\f$ per component,
/// before merging (an `unsigned int`, at least 1; default 64).
template <typename K> unspecified_type number_of_intervals(const K& k);
/// Candidate levels on each side of a boundary's critical value in the concavity refinement
/// (an `unsigned int`; default 10; 0 leaves the boundaries where the Reeb graph put them).
template <typename K> unspecified_type number_of_refinement_steps(const K& k);
/// Width of the Gaussian smoothing of \f$K_{min}\f$ along a boundary, in normalised arc
/// length (a positive `double`; default 0.05).
template <typename K> unspecified_type concavity_smoothing(const K& k);
/// Maximum number of sweeps of the segmentation's motion-aware refinement (an `unsigned int`;
/// default 100; 0 disables it).
template <typename K> unspecified_type max_motion_iterations(const K& k);
/// Rounding offset of the residual quantizer, \f$n = \mathrm{sign}(r)\lfloor |r|/q + o\rfloor\f$:
/// 1/2 rounds to nearest, below it widens the zero bin (a dead zone) (a `double` in (0, 0.5];
/// default 0.4).
template <typename K> unspecified_type quantization_rounding(const K& k);
/// Whether the encoder leaves the connectivity and the vertex order out of the stream, for a
/// receiver that already holds the mesh (a `bool`; default `false`): the stream keeps frame 0
/// and a 64-bit hash of the connectivity, and the decoder must be given the mesh
/// (`Mesh_sequence_decoder::set_reference_connectivity()`).
template <typename K> unspecified_type omit_connectivity(const K& k);
/// The timing of the frames the encoder keeps in the stream (a `Frame_timing`; default
/// `Frame_timing()`, which the stream does not hold): the PC2 start frame and sample rate, or
/// the MDD frame times, of the input; `Mesh_sequence_decoder::frame_timing()` gives it back.
template <typename K> unspecified_type frame_timing(const K& k);
/// The CGAL parameter `vertex_point_map`, starting a chain of ours.
template <typename K> unspecified_type vertex_point_map(const K& k);
/// The CGAL parameter `vertex_index_map`, starting a chain of ours.
template <typename K> unspecified_type vertex_index_map(const K& k);
/// The CGAL parameter `face_index_map`, starting a chain of ours.
template <typename K> unspecified_type face_index_map(const K& k);
/// The CGAL parameter `geom_traits`, starting a chain of ours.
template <typename K> unspecified_type geom_traits(const K& k);
#else
CGAL_MSC_FOR_EACH_NAMED_PARAMETER(CGAL_MSC_NAMED_PARAMETER_FUNCTIONS)
CGAL_MSC_FOR_EACH_CGAL_NAMED_PARAMETER(CGAL_MSC_NAMED_PARAMETER_START_WITH_TAG)
#endif
#undef CGAL_MSC_NAMED_PARAMETER_START_WITH_TAG
#undef CGAL_MSC_NAMED_PARAMETER_FUNCTIONS

} // namespace parameters

/// \cond SKIP_IN_MANUAL
namespace internal {
// The default of `number_of_threads`, stated here only.
inline unsigned default_number_of_threads() { return (std::max)(1u, std::thread::hardware_concurrency()); }

// The value of `number_of_threads` in `np`, at least 1.
template <typename NamedParameters>
unsigned number_of_threads(const NamedParameters& np)
{
  const unsigned n = unsigned(parameters::choose_parameter(parameters::get_parameter(np, internal_np::number_of_threads),
                                                           default_number_of_threads()));
  return (std::max)(1u, n);
}
} // namespace internal
/// \endcond

#undef CGAL_MSC_FOR_EACH_NAMED_PARAMETER
#undef CGAL_MSC_FOR_EACH_CGAL_NAMED_PARAMETER

} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_PARAMETERS_H
