// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The encoder of animated triangle meshes (Hachani, Ouled-Zaid and Puech, DCC 2016).

#ifndef CGAL_MESH_SEQUENCE_ENCODER_H
#define CGAL_MESH_SEQUENCE_ENCODER_H

#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/internal/encoder/sequence_encoder.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>
#include <CGAL/Mesh_sequence_compression/parameters.h>
#include <CGAL/Reeb_graph_segmentation.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <memory>
#include <ostream>
#include <string>
#include <type_traits>
#include <exception>
#include <thread>
#include <vector>

namespace CGAL {

/// \cond SKIP_IN_MANUAL
namespace Mesh_sequence_compression {
namespace internal {

template <typename T, typename = void>
struct Is_point_range_range : std::false_type {};
template <typename T>
struct Is_point_range_range<T, std::void_t<decltype(std::begin(*std::begin(std::declval<const T&>())))> >
  : std::true_type {};

/// `seq` moved by minus the centre of frame 0's bounding box (the segmentation's frames; see
/// build_indexed_mesh(): the move is exact far from the origin).
inline Mesh_sequence centred_sequence(const Mesh_sequence& seq)
{
  const std::size_t V = seq.number_of_vertices();
  const double* x0 = seq.frame(0);
  double centre[3];
  for(int a = 0; a < 3; ++a) {
    double lo = x0[a], hi = x0[a];
    for(std::size_t v = 0; v < V; ++v) {
      lo = (std::min)(lo, x0[3 * v + a]);
      hi = (std::max)(hi, x0[3 * v + a]);
    }
    centre[a] = 0.5 * lo + 0.5 * hi;
  }
  return edited_copy(seq, [&](double* xyz) {
    for(std::size_t i = 0; i < 3 * V; ++i) xyz[i] -= centre[i % 3];
  });
}

// The segmentation the encoder runs when the caller gives no vertex_cluster_map: the
// Reeb-graph segmentation of the package on the encoder's own copy of the reference mesh,
// with the animation for its motion-aware refinement.
template <typename TriangleMesh, typename IndexedMesh, typename NamedParameters>
std::vector<std::uint32_t> segment_for_encoding(const std::shared_ptr<const IndexedMesh>& mesh,
                                                const Mesh_sequence& frames, const NamedParameters& np)
{
  const CGAL::Reeb_graph_segmentation<TriangleMesh> segmentation(mesh, parameters::animation_frames(&frames, np));
  const std::vector<std::size_t>& labels = segmentation.cluster_of_vertex();
  return std::vector<std::uint32_t>(labels.begin(), labels.end());
}

} // namespace internal
} // namespace Mesh_sequence_compression
/// \endcond

/// \ingroup PkgMeshSequenceCompressionRef
///
/// The encoder of animated triangle meshes of Hachani, Ouled-Zaïd and Puech (DCC 2016): a
/// reference mesh gives the connectivity, the frames give `F` positions of each vertex;
/// the stream holds the connectivity and frame 0 (static coder, `reference_quantization_bits`
/// per coordinate), the key vector (vertex → cluster), per-cluster per-frame affine
/// transforms and per-vertex weights over the vertex's own and adjacent clusters (quantized
/// with `side_information_quantization_bits`), and the quantized prediction errors of frames
/// 1 to `F-1`, whose quantizer steps the rate control chooses so that the *real* stream size
/// meets `target_bpvf` (see the user manual, \ref PkgMeshSequenceCompressionCodec). With
/// `omit_connectivity`, the connectivity is left out for a receiver that holds the mesh.
///
/// Vertex `i` is the vertex of index `i` in the vertex index map of the reference mesh, and
/// stays vertex `i` after decoding. Encoding is deterministic: the same input and parameters
/// give the same bytes.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
///
/// \sa `Mesh_sequence_decoder`
template <typename TriangleMesh>
class Mesh_sequence_encoder
{
public:
  /// the statistics returned by `encode()`
  typedef Mesh_sequence_compression::Mesh_sequence_encoding_statistics Statistics;
  /// the vertex descriptor of the mesh
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;

  /// creates an encoder for sequences with the connectivity of `tm`. The encoder keeps what it
  /// needs by value (when no `vertex_cluster_map` is given, an indexed copy of `tm` with its
  /// points, segmented at `encode()` when the frames are known): `tm` may be destroyed after
  /// the construction.
  ///
  /// \tparam NamedParameters a sequence of named parameters
  /// \param tm the reference mesh
  /// \param np optional named parameters among:
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{target_bpvf}
  ///     \cgalParamDescription{the rate in bits per vertex per frame, every bit of the stream counted; the
  ///                           stream lands between 3% below and 1% above it}
  ///     \cgalParamType{`double`}
  ///     \cgalParamDefault{6}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{target_kg_error}
  ///     \cgalParamDescription{a KG error to meet, in percent, replacing `target_bpvf`: the encoder chooses the
  ///                           residual steps so that the decoded sequence's KG error (checked on what the decoder will
  ///                           compute) lies between 0.97 and 1 times it, never above; if even the stream of the
  ///                           minimum rate (every residual zero) is below that, that stream is kept}
  ///     \cgalParamType{a positive `double`}
  ///     \cgalParamDefault{none (a rate target)}
  ///     \cgalParamExtra{exclusive with `target_bpvf`, `max_vertex_error`, `relative_max_vertex_error` and `lossless`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{max_vertex_error}
  ///     \cgalParamDescription{a bound on the Euclidean distance between every decoded vertex of every frame (frame 0
  ///                           included) and the input, in mesh units, replacing `target_bpvf`: a guarantee, checked by the
  ///                           encoder on what the decoder will compute, in double precision and rounded to float32,
  ///                           whichever frames are decoded. The encoder spends the least rate it can under the bound
  ///                           (frame 0's quantization bits, the lattice of the residuals, each residual moved towards
  ///                           zero while its vertex keeps the bound); a bound below what the lossy coder can keep (near
  ///                           the float32 precision of the coordinates) is met by the lossless coder}
  ///     \cgalParamType{a positive `double`}
  ///     \cgalParamDefault{none (a rate target)}
  ///     \cgalParamExtra{exclusive with `target_bpvf`, `target_kg_error`, `relative_max_vertex_error` and `lossless`;
  ///                     `reference_quantization_bits` and `quantization_rounding` are then chosen by the encoder}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{relative_max_vertex_error}
  ///     \cgalParamDescription{the bound of `max_vertex_error` as a fraction of the bounding-box diagonal of frame 0}
  ///     \cgalParamType{a positive `double`}
  ///     \cgalParamDefault{none (a rate target)}
  ///     \cgalParamExtra{exclusive with `target_bpvf`, `target_kg_error`, `max_vertex_error` and `lossless`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{lossless}
  ///     \cgalParamDescription{if `true`, the stream decodes to the input's float32 coordinates bit for bit, frame 0
  ///                           included: each coordinate's prediction error is coded as sign, exponent and mantissa
  ///                           relative to the float32 rounding of its prediction; `target_bpvf` is then ignored
  ///                           (no rate control). Every coordinate must be a float32 value (as read from PC2)}
  ///     \cgalParamType{`bool`}
  ///     \cgalParamDefault{`false`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{trajectory_basis}
  ///     \cgalParamDescription{if `true`, the motion model's prediction errors are first approximated by a few
  ///                           basis trajectories shared by all vertices (principal components of the errors, per
  ///                           group of at most 256 frames) and per-vertex coefficients, their number and precision
  ///                           chosen for the rate; what is left is coded frame by frame. If `false`, the errors are
  ///                           coded frame by frame only: the scheme of the paper (a format version 2 stream)}
  ///     \cgalParamType{`bool`}
  ///     \cgalParamDefault{`true`}
  ///     \cgalParamExtra{ignored when `lossless` is `true`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{principal_axes}
  ///     \cgalParamDescription{if `true`, the positions are coded in the principal axes of the motion (the
  ///                           eigenvectors of the displacements' scatter, ties broken by frame 0's shape), stored in
  ///                           the stream as a rotation, so that the stream of a rotated animation is that of the
  ///                           animation itself up to rounding; if `false`, in the input's axes}
  ///     \cgalParamType{`bool`}
  ///     \cgalParamDefault{`true`}
  ///     \cgalParamExtra{used with `trajectory_basis` only (the paper's scheme codes in the input's axes); ignored
  ///                     when `lossless` is `true`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{omit_connectivity}
  ///     \cgalParamDescription{if `true`, the stream leaves out the connectivity and the vertex order, for a receiver
  ///                           that already holds the mesh (point caches applied to a mesh it has): the reference mesh
  ///                           section then holds a 64-bit hash of the connectivity (vertex count and triangles, whatever
  ///                           their order and first vertex) and frame 0, coded along the traversal of the triangles; the
  ///                           decoder must be given the mesh with `Mesh_sequence_decoder::set_reference_connectivity()`,
  ///                           which refuses one of another connectivity. `target_bpvf` counts the smaller stream}
  ///     \cgalParamType{`bool`}
  ///     \cgalParamDefault{`false`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{frame_timing}
  ///     \cgalParamDescription{when each frame is shown, as the input's point cache stored it (the PC2 start frame
  ///                           and sample rate, or the MDD frame times): kept in the stream, bit for bit, unless it is
  ///                           the default (a `frame_timing` section, format version 6), and given back by
  ///                           `Mesh_sequence_decoder::frame_timing()`; frame times must be one per frame encoded}
  ///     \cgalParamType{`Mesh_sequence_compression::Frame_timing`}
  ///     \cgalParamDefault{`Mesh_sequence_compression::Frame_timing()` (frame `k` at frame number `k`; no section)}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_clusters}
  ///     \cgalParamDescription{the number of clusters \f$K\f$ of the segmentation. When it is not given and
  ///                           `trajectory_basis` is `true`, the encoder chooses it by rate: it also codes the
  ///                           sequence with one cluster (a global affine motion), and when 30 clusters beat one, with
  ///                           60, 120, ... (a segmentation each) while the stream gets better, up to 64 vertices a
  ///                           cluster on average; it keeps the stream with the smallest error at the target rate (the
  ///                           smallest stream at a quality target)}
  ///     \cgalParamType{`unsigned int`}
  ///     \cgalParamDefault{chosen by rate: 1, 30, 60, 120, ...}
  ///     \cgalParamExtra{ignored when `vertex_cluster_map` is given}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_cluster_map}
  ///     \cgalParamDescription{the cluster of each vertex, replacing the segmentation; \f$K\f$ is then its largest value plus one}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key and an integer type as value,
  ///                    in `[0, 4096)`}
  ///     \cgalParamDefault{the Reeb-graph segmentation `CGAL::segment_by_reeb_graph()`, refined by the motion of the frames}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{reference_quantization_bits}
  ///     \cgalParamDescription{bits per coordinate of the reference frame. When it is not given, the encoder
  ///                           chooses them by rate with the trajectory basis: a first encoding at 12 bits gives
  ///                           the residual step \f$\Delta\f$ the target needs, then the fewest bits whose grid
  ///                           step is at most \f$\Delta F^{-1/4}\f$ are tried and the better stream is kept
  ///                           (the smaller error at a rate target, the smaller stream at a KG target); below the
  ///                           minimum rate at 12 bits, the first encoding uses 4. The paper's scheme
  ///                           (`trajectory_basis(false)`) keeps 12; with a maximum vertex error the bound sets them}
  ///     \cgalParamType{`unsigned int` in [4, 24]}
  ///     \cgalParamDefault{chosen by rate (12 with the paper's scheme)}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{side_information_quantization_bits}
  ///     \cgalParamDescription{precision of the affine transforms (step \f$2^{-b}\f$ in coordinates normalised by the
  ///                           bounding-box diagonal) and of the weights (step \f$2^{2-b}\f$)}
  ///     \cgalParamType{`unsigned int` in [4, 24]}
  ///     \cgalParamDefault{12}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_eigenpairs}
  ///     \cgalParamDescription{passed to the segmentation (diffusion distance)}
  ///     \cgalParamDefault{that of `CGAL::Reeb_graph_segmentation`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{diffusion_time}
  ///     \cgalParamDescription{passed to the segmentation (diffusion distance)}
  ///     \cgalParamDefault{that of `CGAL::Heat_kernel_diffusion_distance_3`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{feature_prominence}
  ///     \cgalParamDescription{passed to the segmentation}
  ///     \cgalParamDefault{that of `CGAL::Reeb_graph_segmentation`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_intervals}
  ///     \cgalParamDescription{passed to the segmentation}
  ///     \cgalParamDefault{that of `CGAL::Reeb_graph_segmentation`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_refinement_steps}
  ///     \cgalParamDescription{passed to the segmentation}
  ///     \cgalParamDefault{that of `CGAL::Reeb_graph_segmentation`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{concavity_smoothing}
  ///     \cgalParamDescription{passed to the segmentation}
  ///     \cgalParamDefault{that of `CGAL::Reeb_graph_segmentation`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{max_motion_iterations}
  ///     \cgalParamDescription{passed to the segmentation}
  ///     \cgalParamDefault{that of `CGAL::Reeb_graph_segmentation`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{refine_boundaries}
  ///     \cgalParamDescription{passed to the segmentation}
  ///     \cgalParamDefault{that of `CGAL::Reeb_graph_segmentation`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{quantization_rounding}
  ///     \cgalParamDescription{rounding offset \f$o\f$ of the residual quantizer,
  ///                           \f$n = \mathrm{sign}(r)\lfloor |r|/q + o\rfloor\f$: 1/2 rounds to nearest, less widens
  ///                           the zero bin (a dead zone, which saves more bits than it costs in error)}
  ///     \cgalParamType{`double` in (0, 0.5]}
  ///     \cgalParamDefault{0.4}
  ///     \cgalParamExtra{ignored when `lossless` is `true`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_threads}
  ///     \cgalParamDescription{how many threads the encoder (residual chunks, lossless planning) and the
  ///                           segmentation's eigensolver may use; the stream does not depend on it}
  ///     \cgalParamType{`unsigned int`}
  ///     \cgalParamDefault{that of `Mesh_sequence_compression::parameters::number_of_threads()`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{progress_callback}
  ///     \cgalParamDescription{called as `callback(stage, fraction)` as the encoding proceeds: the stage's name
  ///                           and the fraction of it done, in [0, 1]; possibly from the encoder's worker
  ///                           threads, but never by two threads at once}
  ///     \cgalParamType{a callable convertible to `std::function<void(const char*, double)>`}
  ///     \cgalParamDefault{none}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
  ///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_index_map}
  ///     \cgalParamDescription{a property map associating to each vertex of `tm` a unique index in
  ///                           `[0, num_vertices(tm))`: the vertex order of the frames and of the stream}
  ///     \cgalParamDefault{an automatically indexed internal map}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{geom_traits}
  ///     \cgalParamDescription{an instance of a geometric traits class, passed to the segmentation}
  ///     \cgalParamDefault{the kernel of the point type}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  /// \throws Mesh_sequence_compression::Invalid_input_error if `tm` has a face that is not a triangle, no
  /// vertex or no face, if a parameter is out of range, or if the cluster map has a value out of range.
  template <typename NamedParameters = Mesh_sequence_compression::parameters::Default_named_parameters>
  explicit Mesh_sequence_encoder(const TriangleMesh& tm,
                                 const NamedParameters& np = Mesh_sequence_compression::parameters::default_values())
  {
    namespace MSC = Mesh_sequence_compression;
    using MSC::parameters::choose_parameter;
    using MSC::parameters::get_parameter;
    reference_ = MSC::Mesh_sequence(tm, np); // connectivity + the mesh's positions; checks triangles
    V_ = reference_.number_of_vertices();
    if(V_ == 0) throw MSC::Invalid_input_error("Mesh_sequence_encoder: the reference mesh has no vertex");
    if(reference_.number_of_triangles() == 0)
      throw MSC::Invalid_input_error("Mesh_sequence_encoder: the reference mesh has no face");

    // settings_ holds the defaults (encoder_settings.h) until a parameter replaces them
    settings_.reference_bits = unsigned(choose_parameter(get_parameter(np, MSC::internal_np::reference_quantization_bits),
                                                         settings_.reference_bits));
    settings_.reference_bits_by_rate =
      std::is_same<std::decay_t<decltype(get_parameter(np, MSC::internal_np::reference_quantization_bits))>,
                   CGAL::internal_np::Param_not_found>::value;
    settings_.side_information_bits =
      unsigned(choose_parameter(get_parameter(np, MSC::internal_np::side_information_quantization_bits),
                                       settings_.side_information_bits));
    set_target_bpvf(double(choose_parameter(get_parameter(np, MSC::internal_np::target_bpvf), settings_.target_bpvf)));
    for(unsigned b : {settings_.reference_bits, settings_.side_information_bits})
      if(b < 4 || b > 24)
        throw MSC::Invalid_input_error("Mesh_sequence_encoder: quantization bits must be in [4, 24], got " + std::to_string(b));
    settings_.lossless = bool(choose_parameter(get_parameter(np, MSC::internal_np::lossless), settings_.lossless));
    set_quality_target(np);
    settings_.trajectory_basis =
      bool(choose_parameter(get_parameter(np, MSC::internal_np::trajectory_basis), settings_.trajectory_basis));
    settings_.principal_axes =
      bool(choose_parameter(get_parameter(np, MSC::internal_np::principal_axes), settings_.principal_axes));
    settings_.omit_connectivity =
      bool(choose_parameter(get_parameter(np, MSC::internal_np::omit_connectivity), settings_.omit_connectivity));
    settings_.timing = choose_parameter(get_parameter(np, MSC::internal_np::frame_timing), MSC::Frame_timing());
    settings_.progress = choose_parameter(get_parameter(np, MSC::internal_np::progress_callback),
                                          std::function<void(const char*, double)>());
    settings_.threads = MSC::internal::number_of_threads(np);
    settings_.rounding = double(choose_parameter(get_parameter(np, MSC::internal_np::quantization_rounding), settings_.rounding));
    if(!(settings_.rounding > 0 && settings_.rounding <= 0.5))
      throw MSC::Invalid_input_error("Mesh_sequence_encoder: quantization_rounding must be in (0, 0.5], got "
                                     + std::to_string(settings_.rounding));

    const auto cluster_map = get_parameter(np, MSC::internal_np::vertex_cluster_map);
    if constexpr(!std::is_same<std::decay_t<decltype(cluster_map)>, CGAL::internal_np::Param_not_found>::value) {
      auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
      clusters_.assign(V_, 0);
      std::size_t K = 0;
      for(vertex_descriptor v : vertices(tm)) {
        const auto c = get(cluster_map, v);
        if(static_cast<std::int64_t>(c) < 0 || std::uint64_t(c) >= MSC::internal::max_stream_clusters || std::uint64_t(c) >= V_)
          throw MSC::Invalid_input_error("Mesh_sequence_encoder: the vertex_cluster_map gives vertex "
                                         + std::to_string(get(vim, v)) + " the cluster " + std::to_string(c)
                                         + ", outside [0, min(4096, V))");
        clusters_[static_cast<std::size_t>(get(vim, v))] = static_cast<std::uint32_t>(c);
        K = (std::max)(K, std::size_t(c) + 1);
      }
      K_ = K;
    } else {
      const unsigned K = unsigned(choose_parameter(get_parameter(np, MSC::internal_np::number_of_clusters),
                                                   MSC::internal::Segmentation_defaults::number_of_clusters));
      if(K == 0 || K > MSC::internal::max_stream_clusters || K > V_)
        throw MSC::Invalid_input_error("Mesh_sequence_encoder: the number of clusters must be in [1, min(4096, V)], got "
                                       + std::to_string(K));
      // the segmentation's copy of the mesh, kept by value (shared by copies of the encoder)
      typedef typename MSC::internal::Diffusion_distance_for<TriangleMesh, NamedParameters>::type Diffusion_distance;
      // centred (and the frames, at encode()): the segmentation of an animation far from the
      // origin is then that of the same animation at the origin
      const auto mesh = Diffusion_distance::make_indexed_mesh(tm, np, "Mesh_sequence_encoder", true, true);
      choose_cluster_count_ = std::is_same<std::decay_t<decltype(get_parameter(np, MSC::internal_np::number_of_clusters))>,
                                           CGAL::internal_np::Param_not_found>::value;
      K_ = K;
      segment_ = [mesh, np](const MSC::Mesh_sequence& frames, std::size_t clusters) {
        return MSC::internal::segment_for_encoding<TriangleMesh>(mesh, frames,
                                                                 MSC::parameters::number_of_clusters(unsigned(clusters), np));
      };
    }
  }

  /// sets the target rate, in bits per vertex per frame, replacing a quality target.
  /// \throws Mesh_sequence_compression::Invalid_input_error if `bpvf` is not a positive finite number.
  void set_target_bpvf(double bpvf)
  {
    if(!std::isfinite(bpvf) || !(bpvf > 0))
      throw Mesh_sequence_compression::Invalid_input_error("Mesh_sequence_encoder: the target rate must be a positive number of "
                                                           "bits per vertex per frame, got " + std::to_string(bpvf));
    settings_.target_bpvf = bpvf;
    settings_.target = Mesh_sequence_compression::Encoding_target_kind::rate; // replaces a quality target
    relative_max_vertex_error_ = 0;
  }
  /// sets a KG error target, in percent, replacing the rate target (named parameter `target_kg_error`).
  /// \throws Mesh_sequence_compression::Invalid_input_error if `percent` is not a positive finite number or the
  /// encoder is lossless.
  void set_target_kg_error(double percent)
  {
    check_not_lossless();
    settings_.target_kg_error = positive_target(percent, "target_kg_error");
    settings_.target = Mesh_sequence_compression::Encoding_target_kind::kg_error;
    relative_max_vertex_error_ = 0;
  }
  /// sets a bound on every vertex's error, in mesh units, replacing the rate target (named parameter
  /// `max_vertex_error`).
  /// \throws as `set_target_kg_error()`.
  void set_max_vertex_error(double bound)
  {
    check_not_lossless();
    settings_.max_vertex_error = positive_target(bound, "max_vertex_error");
    settings_.target = Mesh_sequence_compression::Encoding_target_kind::max_vertex_error;
    relative_max_vertex_error_ = 0;
  }
  /// sets a bound on every vertex's error as a fraction of the bounding-box diagonal of frame 0, replacing
  /// the rate target (named parameter `relative_max_vertex_error`).
  /// \throws as `set_target_kg_error()`.
  void set_relative_max_vertex_error(double fraction)
  {
    check_not_lossless();
    relative_max_vertex_error_ = positive_target(fraction, "relative_max_vertex_error");
    settings_.target = Mesh_sequence_compression::Encoding_target_kind::max_vertex_error;
  }
  /// sets the timing of the frames kept in the stream (named parameter `frame_timing`), for the
  /// sequences encoded next.
  void set_frame_timing(const Mesh_sequence_compression::Frame_timing& timing) { settings_.timing = timing; }
  /// returns the timing of the frames kept in the stream (named parameter `frame_timing`).
  const Mesh_sequence_compression::Frame_timing& frame_timing() const { return settings_.timing; }
  /// returns the target rate, in bits per vertex per frame (meaningless when `target_kind()` is not `rate`).
  double target_bpvf() const { return settings_.target_bpvf; }
  /// returns the kind of target the encoder meets (`rate` unless a quality target was given).
  Mesh_sequence_compression::Encoding_target_kind target_kind() const { return settings_.target; }
  /// returns `true` if the encoder works losslessly (named parameter `lossless`).
  bool lossless() const { return settings_.lossless; }
  /// returns `true` if the stream leaves out the connectivity (named parameter `omit_connectivity`).
  bool omit_connectivity() const { return settings_.omit_connectivity; }

  /// encodes the animation `frames` (every frame, frame 0 first; vertex `i` in the vertex order
  /// of the reference mesh) and writes the stream to `os`.
  /// \returns the statistics of the encoding
  /// \throws Mesh_sequence_compression::Invalid_input_error if `frames` does not have the vertex and
  /// triangle counts of the reference mesh, has fewer than two frames or a non-finite coordinate, if
  /// the target rate is below the minimum achievable rate (the message gives it), if the frame timing has
  /// frame times for another number of frames, or, in lossless mode, if a coordinate is not a float32 value.
  /// \throws Mesh_sequence_compression::IO_error if writing to `os` fails.
  Statistics encode(const Mesh_sequence_compression::Mesh_sequence& frames, std::ostream& os) const
  {
    namespace MSC = Mesh_sequence_compression;
    if(frames.number_of_vertices() != V_)
      throw MSC::Invalid_input_error("Mesh_sequence_encoder: the frames have " + std::to_string(frames.number_of_vertices())
                                     + " vertices, the reference mesh has " + std::to_string(V_));
    if(frames.number_of_triangles() != reference_.number_of_triangles() && frames.number_of_triangles() != 0)
      throw MSC::Invalid_input_error("Mesh_sequence_encoder: the frames have " + std::to_string(frames.number_of_triangles())
                                     + " triangles, the reference mesh has " + std::to_string(reference_.number_of_triangles()));
    // The reference mesh's connectivity is the one coded: the frames are copied under it only
    // when theirs differs (a copy of the whole input otherwise saved).
    if(frames.triangles() == reference_.triangles()) return encode_checked(frames, os);
    MSC::Mesh_sequence seq(V_, reference_.triangles());
    seq.reserve_frames(frames.number_of_frames());
    for(std::size_t f = 0; f < frames.number_of_frames(); ++f) seq.append_frame(frames.frame(f));
    return encode_checked(seq, os);
  }

  /// encodes frames given as a range of point ranges: each element of `frames` is a range of
  /// `V` points in vertex order (CGAL points, or indexable triples such as `std::array<double, 3>`).
  /// \throws as the other overload, and if a frame does not hold `V` points.
  template <typename PointRanges,
            typename = std::enable_if_t<Mesh_sequence_compression::internal::Is_point_range_range<PointRanges>::value> >
  Statistics encode(const PointRanges& frames, std::ostream& os) const
  {
    Mesh_sequence_compression::Mesh_sequence seq(V_, reference_.triangles());
    for(const auto& frame : frames) seq.append_frame(frame);
    return encode_checked(seq, os);
  }

  /// encodes frames given as meshes with the connectivity of the reference mesh, one per frame, read
  /// through their vertex point maps and vertex index maps (`np` applies to every mesh).
  /// \tparam MeshRange a range of models of `FaceListGraph`
  /// \throws as `encode()`, and if a mesh does not have `V` vertices.
  template <typename MeshRange, typename NamedParameters = Mesh_sequence_compression::parameters::Default_named_parameters>
  Statistics encode_meshes(const MeshRange& meshes, std::ostream& os,
                           const NamedParameters& np = Mesh_sequence_compression::parameters::default_values()) const
  {
    Mesh_sequence_compression::Mesh_sequence seq(V_, reference_.triangles());
    for(const auto& mesh : meshes) seq.append_frame_from_mesh(mesh, np);
    return encode_checked(seq, os);
  }

private:
  template <typename NamedParameters>
  void set_quality_target(const NamedParameters& np)
  {
    namespace MSC = Mesh_sequence_compression;
    using MSC::parameters::get_parameter;
    using MSC::parameters::choose_parameter;
    auto given = [](const auto& p) {
      return !std::is_same<std::decay_t<decltype(p)>, CGAL::internal_np::Param_not_found>::value;
    };
    const bool kg = given(get_parameter(np, MSC::internal_np::target_kg_error));
    const bool absolute = given(get_parameter(np, MSC::internal_np::max_vertex_error));
    const bool relative = given(get_parameter(np, MSC::internal_np::relative_max_vertex_error));
    const bool rate = given(get_parameter(np, MSC::internal_np::target_bpvf));
    if(int(kg) + int(absolute) + int(relative) + int(rate) > 1)
      throw MSC::Invalid_input_error("Mesh_sequence_encoder: target_bpvf, target_kg_error, max_vertex_error and "
                                     "relative_max_vertex_error are exclusive: give one");
    if(!(kg || absolute || relative)) return;
    if(kg) set_target_kg_error(double(choose_parameter(get_parameter(np, MSC::internal_np::target_kg_error), 0.0)));
    else if(absolute) set_max_vertex_error(double(choose_parameter(get_parameter(np, MSC::internal_np::max_vertex_error), 0.0)));
    else
      set_relative_max_vertex_error(
        double(choose_parameter(get_parameter(np, MSC::internal_np::relative_max_vertex_error), 0.0)));
  }

  static double positive_target(double x, const char* name)
  {
    if(!std::isfinite(x) || !(x > 0))
      throw Mesh_sequence_compression::Invalid_input_error(std::string("Mesh_sequence_encoder: ") + name
                                                           + " must be a positive number, got " + std::to_string(x));
    return x;
  }
  void check_not_lossless() const
  {
    if(settings_.lossless)
      throw Mesh_sequence_compression::Invalid_input_error("Mesh_sequence_encoder: a quality target and lossless are "
                                                           "exclusive (a lossless stream has no error)");
  }

  Statistics encode_checked(const Mesh_sequence_compression::Mesh_sequence& seq, std::ostream& os) const
  {
    namespace MSC = Mesh_sequence_compression;
    MSC::internal::check_sequence_for_encoding(seq, "Mesh_sequence_encoder");
    if(settings_.timing.has_frame_times() && settings_.timing.frame_times().size() != seq.number_of_frames())
      throw MSC::Invalid_input_error("Mesh_sequence_encoder: the frame timing has "
                                     + std::to_string(settings_.timing.frame_times().size()) + " frame times, the sequence "
                                     + std::to_string(seq.number_of_frames()) + " frames");
    if(settings_.lossless) MSC::internal::check_float32_for_lossless(seq, "Mesh_sequence_encoder");
    MSC::internal::Encoder_settings settings = settings_;
    if(relative_max_vertex_error_ > 0) {
      settings.max_vertex_error = relative_max_vertex_error_ * MSC::bounding_box_diagonal(seq, 0);
      if(!(settings.max_vertex_error > 0))
        throw MSC::Invalid_input_error("Mesh_sequence_encoder: relative_max_vertex_error needs a frame 0 that is not a "
                                       "single point (its bounding-box diagonal is zero); give max_vertex_error");
    }
    Statistics stats;
    MSC::internal::Stage_clock clock(stats);
    std::vector<std::uint32_t> clusters = clusters_;
    std::size_t K = K_;
    bool segmentation_fallback = false;
    if(segment_) {
      if(settings_.progress) settings_.progress("segmentation", 0);
      try {
        // the segmentation's input, freed before the encodings (a copy of the whole input)
        clusters = segment_(MSC::internal::centred_sequence(seq), K_);
      } catch(const MSC::Invalid_input_error&) {
        // the reference mesh's geometry defeats the segmentation (no area: a frame 0 collapsed
        // to a point or a curve; magnitudes whose areas overflow): one cluster, which every
        // coder handles, the motion then left to the residual coding
        clusters.assign(seq.number_of_vertices(), 0);
        segmentation_fallback = true;
      }
      K = 0;
      for(std::uint32_t c : clusters) K = (std::max)(K, std::size_t(c) + 1);
      if(K > MSC::internal::max_stream_clusters)
        throw MSC::Invalid_input_error("Mesh_sequence_encoder: the segmentation made " + std::to_string(K)
                                       + " clusters, more than the format's 4096");
    }
    clock.lap("segmentation");
    // With a trajectory basis, the motion model may not pay for its clusters: unless the caller
    // set their number, one cluster (a global affine motion) is tried too, and the stream with
    // the smaller squared error at the target rate (with a quality target: the smaller stream)
    // is kept.
    const bool try_one_cluster = choose_cluster_count_ && K > 1 && settings.trajectory_basis && !settings.lossless;
    const bool quality = settings.target != MSC::Encoding_target_kind::rate;
    // The trial runs beside the main encoding when there are threads for both (the streams do
    // not depend on the thread counts); it reports no progress.
    MSC::internal::Encoder_settings main_settings = settings, trial_settings = settings;
    trial_settings.progress = nullptr;
    const bool beside = try_one_cluster && settings.threads >= 2;
    if(beside) {
      trial_settings.threads = settings.threads / 2;
      main_settings.threads = settings.threads - trial_settings.threads;
    }
    // The input in the coding axes (the motion's principal axes), one copy for both encodings.
    const bool rotate = MSC::internal::uses_principal_axes(settings);
    MSC::internal::Principal_axes axes;
    MSC::Mesh_sequence rotated;
    if(rotate) {
      axes = MSC::internal::fit_principal_axes(seq);
      rotated = MSC::internal::in_coding_axes(seq, axes);
      clock.lap("principal_axes");
    }
    const MSC::Mesh_sequence& coded = rotate ? rotated : seq;
    const MSC::internal::Principal_axes* coding_axes = rotate ? &axes : nullptr;
    // One candidate encoding of `coded`, or the error it raised.
    struct Candidate
    {
      Statistics stats;
      MSC::internal::Encoded_sequence encoded;
      std::exception_ptr error;
    };
    // `timed`: its stages are laps of `clock` (the main encoding); the others' time goes to the
    // lap that follows them
    auto encode_candidate = [&](const std::vector<std::uint32_t>& cluster, std::size_t k,
                                const MSC::internal::Encoder_settings& s, Candidate& c, bool timed) {
      try {
        MSC::internal::Stage_clock own_clock(c.stats);
        c.encoded = MSC::internal::encode_sequence(coded, cluster, k, s, c.stats, timed ? clock : own_clock, coding_axes, seq);
        set_rates_and_errors(seq, c.encoded, c.stats);
      } catch(...) {
        c.error = std::current_exception();
      }
    };
    // `a` is better than `b`: at a rate target the smaller squared error, at a quality target
    // the smaller stream; a candidate that failed or needs the lossless coder never is
    auto better = [&](const Candidate& a, const Candidate& b) {
      if(a.error) return false;
      if(b.error) return !a.encoded.needs_lossless();
      return MSC::internal::better_encoding(a.encoded, a.stats.rmse, b.encoded, b.stats.rmse, !quality);
    };
    auto below_minimum = [](const std::exception_ptr& e) {
      try { std::rethrow_exception(e); } catch(const MSC::Invalid_input_error&) { return true; } catch(...) { return false; }
    };
    Candidate one;
    std::thread trial_thread;
    if(beside)
      trial_thread = std::thread([&]() { encode_candidate(std::vector<std::uint32_t>(seq.number_of_vertices(), 0), 1, trial_settings, one, false); });
    Candidate best;
    encode_candidate(clusters, K, main_settings, best, true);
    if(beside) trial_thread.join();
    else if(try_one_cluster) encode_candidate(std::vector<std::uint32_t>(seq.number_of_vertices(), 0), 1, trial_settings, one, false);
    clock.lap("writing");
    double minimum = best.error ? 0.0 : best.stats.minimum_bpvf;
    auto lower_minimum = [&minimum](const Candidate& c) {
      if(!c.error) minimum = minimum > 0 ? (std::min)(minimum, c.stats.minimum_bpvf) : c.stats.minimum_bpvf;
    };
    bool clusters_won = false;
    if(try_one_cluster) {
      // an error other than a rate below the minimum is the caller's, whichever encoding raised it
      if(best.error && (!below_minimum(best.error) || one.error)) std::rethrow_exception(best.error);
      if(one.error && !below_minimum(one.error)) std::rethrow_exception(one.error);
      lower_minimum(one);
      if(better(one, best)) best = std::move(one);
      else clusters_won = true;
      clock.lap("one_cluster_trial");
    } else if(best.error) {
      std::rethrow_exception(best.error);
    }
    // More clusters while they pay: when the segmentation's K beat one cluster, K is doubled
    // (a new segmentation, every thread) while the stream gets better. The search stops at 64
    // vertices a cluster on average (and the format's 4096): a bound on its cost, the
    // segmentation's time growing faster than K (samba, 9971 vertices: 1.4 s at 60 clusters,
    // 2.9 s at 120, 11.5 s at 240).
    if(clusters_won) {
      const MSC::Mesh_sequence centred = MSC::internal::centred_sequence(seq);
      for(std::size_t k = 2 * K; k <= MSC::internal::max_stream_clusters && 64 * k <= seq.number_of_vertices(); k *= 2) {
        Candidate more;
        std::vector<std::uint32_t> finer;
        try {
          finer = segment_(centred, k);
        } catch(const MSC::Invalid_input_error&) {
          break; // the segmentation cannot make so many clusters of this mesh
        }
        std::size_t made = 0;
        for(std::uint32_t c : finer) made = (std::max)(made, std::size_t(c) + 1);
        encode_candidate(finer, made, settings, more, false);
        if(more.error && !below_minimum(more.error)) std::rethrow_exception(more.error);
        lower_minimum(more);
        if(!better(more, best)) break;
        best = std::move(more);
      }
      clock.lap("cluster_search");
    }
    best.stats.seconds = std::move(stats.seconds); // the laps of `clock`
    stats = std::move(best.stats);
    stats.minimum_bpvf = minimum;
    MSC::internal::Encoded_sequence encoded = std::move(best.encoded);
    if(encoded.needs_lossless()) {
      // the bound is below what the lossy coder can keep, or its reconstruction leaves the
      // float32 range: the lossless coder keeps any float32 input
      try {
        MSC::internal::check_float32_for_lossless(seq, "Mesh_sequence_encoder");
      } catch(const MSC::Invalid_input_error& e) {
        if(encoded.outside_float32)
          throw MSC::Invalid_input_error("Mesh_sequence_encoder: the lossy reconstruction of this sequence leaves the "
                                         "float32 range (coordinates near +-FLT_MAX), and the lossless coder needs "
                                         "float32 coordinates: " + std::string(e.what()));
        throw MSC::Invalid_input_error("Mesh_sequence_encoder: the max_vertex_error bound of "
                                       + MSC::internal::format_rate(settings.max_vertex_error)
                                       + " is below what the lossy coder can keep, and the lossless coder needs float32 "
                                         "coordinates: " + e.what());
      }
      MSC::internal::Encoder_settings lossless_settings = settings;
      lossless_settings.lossless = true;
      Statistics exact;
      exact.seconds = std::move(stats.seconds);
      stats = std::move(exact);
      encoded = MSC::internal::encode_sequence(seq, clusters, K, lossless_settings, stats, clock, nullptr, seq);
      set_rates_and_errors(seq, encoded, stats);
      stats.lossless_fallback = true;
      clock.lap("lossless_fallback");
    }
    stats.segmentation_fallback = segmentation_fallback;
    // the rate control's window is [0.98, 1.005] x the target (promised [0.97, 1.01]): below it,
    // the finest step could not use the budget
    stats.rate_below_target = settings.target == MSC::Encoding_target_kind::rate && !settings.lossless
                              && !stats.lossless_fallback && stats.bpvf < 0.97 * settings.target_bpvf;
    if(settings.progress) settings.progress("done", 1);
    os.write(reinterpret_cast<const char*>(encoded.bytes.data()), std::streamsize(encoded.bytes.size()));
    if(!os) throw MSC::IO_error("Mesh_sequence_encoder: writing the stream failed");
    clock.stop();
    return stats;
  }

  // The rates of the stream, and the errors of what the decoder will reconstruct.
  static void set_rates_and_errors(const Mesh_sequence_compression::Mesh_sequence& seq,
                                   const Mesh_sequence_compression::internal::Encoded_sequence& encoded, Statistics& stats)
  {
    namespace MSC = Mesh_sequence_compression;
    const std::size_t V = seq.number_of_vertices(), F = seq.number_of_frames();
    const std::uint64_t total_bits = 8 * std::uint64_t(encoded.bytes.size());
    stats.bpvf = MSC::bpvf(total_bits, V, F);
    stats.bpvf_without_frame0 = MSC::bpvf_without_frame0(total_bits, 8 * std::uint64_t(encoded.reference_bytes), V, F);
    stats.reference_bits_per_vertex = 8.0 * double(encoded.reference_bytes) / double(V);
    if(stats.target.kind == MSC::Encoding_target_kind::rate) stats.target.achieved = stats.bpvf;
    if(encoded.needs_lossless()) return; // no stream: the caller falls back to the lossless coder
    if(!encoded.lossy) {
      stats.minimum_bpvf = stats.bpvf;
      stats.kg_error = 0;
      stats.rmse = 0;
      stats.max_vertex_error = 0;
      return;
    }
    stats.max_vertex_error = encoded.max_vertex_error;
    stats.kg_error = encoded.kg_error;
    stats.rmse = encoded.rmse;
  }

  Mesh_sequence_compression::Mesh_sequence reference_;
  std::size_t V_ = 0, K_ = 0;
  std::vector<std::uint32_t> clusters_;
  // the segmentation of the frames into the given number of clusters
  std::function<std::vector<std::uint32_t>(const Mesh_sequence_compression::Mesh_sequence&, std::size_t)> segment_;
  bool choose_cluster_count_ = false; // the default segmentation, its number of clusters not given
  Mesh_sequence_compression::internal::Encoder_settings settings_;
  double relative_max_vertex_error_ = 0; // the bound as a fraction of frame 0's diagonal, resolved at encode()
};

} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_ENCODER_H
