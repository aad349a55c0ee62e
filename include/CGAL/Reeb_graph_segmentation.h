// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reeb-graph segmentation of a reference mesh into clusters of similar motion
// (Hachani, Ouled-Zaid & Puech, DCC 2016, "Segmentation method"; ICPR 2014; EUSIPCO 2014).

#ifndef CGAL_REEB_GRAPH_SEGMENTATION_H
#define CGAL_REEB_GRAPH_SEGMENTATION_H

#include <CGAL/Heat_kernel_diffusion_distance_3.h>
#include <CGAL/Mesh_sequence_compression/Mesh_sequence.h>
#include <CGAL/Mesh_sequence_compression/Reeb_graph.h>
#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/metrics.h>
#include <CGAL/Mesh_sequence_compression/parameters.h>
#include <CGAL/Mesh_sequence_compression/internal/segmentation/boundary_refinement.h>
#include <CGAL/Mesh_sequence_compression/internal/segmentation/cluster_count_adjustment.h>
#include <CGAL/Mesh_sequence_compression/internal/segmentation/motion_refinement.h>
#include <CGAL/Mesh_sequence_compression/internal/segmentation/principal_curvatures.h>
#include <CGAL/Mesh_sequence_compression/internal/segmentation/reeb_arcs.h>
#include <CGAL/Mesh_sequence_compression/internal/segmentation/reeb_graph_construction.h>
#include <CGAL/Mesh_sequence_compression/internal/support/stopwatch.h>
#include <CGAL/Mesh_sequence_compression/internal/segmentation/feature_points.h>
#include <CGAL/Mesh_sequence_compression/internal/segmentation/segmentation_defaults.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/iterator.h>

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {

/// \cond SKIP_IN_MANUAL
namespace Mesh_sequence_compression {
namespace internal {

inline const Mesh_sequence* animation_frames_pointer(const Mesh_sequence& s) { return &s; }
inline const Mesh_sequence* animation_frames_pointer(const Mesh_sequence* s) { return s; }
inline const Mesh_sequence* animation_frames_pointer(CGAL::internal_np::Param_not_found) { return nullptr; }

// The segmentation's own default number of eigenpairs (the diffusion distance's is 100).
template <typename NamedParameters>
auto with_segmentation_eigenpairs(const NamedParameters& np)
{
  if constexpr(CGAL::parameters::is_default_parameter<NamedParameters, internal_np::number_of_eigenpairs_t>::value)
    return parameters::number_of_eigenpairs(Segmentation_defaults::number_of_eigenpairs, np);
  else
    return np;
}


} // namespace internal
} // namespace Mesh_sequence_compression
/// \endcond

/// \ingroup PkgMeshSequenceCompressionRef
///
/// The Reeb-graph segmentation of a triangle mesh (the reference frame of an animation)
/// into `K` clusters meant to move rigidly, after Hachani et al.:
///
/// 1. **Feature points** at the extremities: the maxima of the diffusion eccentricity
///    \f$E_t\f$ (`Heat_kernel_diffusion_distance_3`) whose topological persistence is at
///    least `feature_prominence` times the range of \f$E_t\f$ over their
///    component; the highest maximum of every component always counts.
/// 2. **Scalar function** (eq. 1): \f$\mu(v) = \frac{1}{A_c}\sum_{p \in F_c} d_t^2(v,p)\,a_p\f$,
///    \f$F_c\f$ the feature points of \f$v\f$'s component \f$c\f$, \f$A_c\f$ its area,
///    \f$a_p\f$ the vertex area (on a one-component mesh, \f$A_c\f$ is area(M) of the paper).
/// 3. **Reeb graph**: the range of \f$\mu\f$ of each component is cut into
///    `number_of_intervals` equal intervals; the connected components of the preimage of each
///    (of the piecewise-linear \f$\mu\f$, so thin intervals are counted right) are counted;
///    adjacent intervals with the same count are merged, and the merged interval recounted,
///    until no two adjacent intervals have the same count; the components of the final
///    intervals are the nodes, joined when they touch.
/// 4. **K clusters** (this package's step; the paper does not say how it reaches \f$K\f$):
///    the nodes are joined along regular chains of the graph into its arcs, so that a branch
///    is cut only at its own critical levels (not wherever another limb changes the count);
///    arcs whose vertices span at most one interval of \f$\mu\f$ (a critical value that fell
///    into the interval: discretisation noise) are merged into the neighbour they share most
///    edges with; `K` is apportioned among the arcs by area (largest remainders, at least one
///    each) and each arc is cut into its number of equal-area slabs along level sets of
///    \f$\mu\f$; while there are more than `K` clusters, the smallest is merged into the
///    neighbour it shares most edges with. Every vertex gets a cluster, every cluster is
///    connected, and every connected component of the mesh gets at least one cluster: the
///    result has exactly \f$\max(K, C)\f$ clusters, \f$C\f$ the number of components.
///    This is the partition \f$\Pi_0\f$.
/// 5. **Concavity refinement** (eq. 2), of every boundary of \f$\Pi_0\f$ that is a level set
///    \f$\mu = \mu_c\f$: candidate levels \f$\mu'\f$ within half the smaller cluster's range
///    of \f$\mu\f$ (`number_of_refinement_steps` on each side); the concavity of a level is the
///    median, along its level curve, of \f$K_{min}\f$ (CGAL's `Monge_via_jet_fitting`, negative
///    in concave folds) smoothed by a Gaussian of `concavity_smoothing` in normalised arc
///    length; the boundary moves to the most concave level if that is a crease (more concave
///    than \f$-2\pi/L\f$, \f$L\f$ the curve's length: the surface bends inwards across the
///    curve more sharply than the curve turns around the limb), and stays otherwise.
/// 6. **Motion-aware refinement** (this package's step; only when `animation_frames` are given):
///    boundary vertices move to the adjacent cluster whose least-squares affine motion (eq. 3)
///    predicts them best, keeping clusters connected, until no vertex moves (at most
///    `max_motion_iterations` sweeps); this never
///    raises \f$E(\Pi)\f$ (`Mesh_sequence_compression::motion_compensation_error()`).
///
/// The partition \f$\Pi_0\f$ (steps 1–4, without refinement) is kept too, and with frames the
/// statistics give \f$E\f$ after each step, so that the paper's Table 1 can be compared stage
/// by stage.
///
/// Vertex indices below are those of the vertex index map (named parameter
/// `vertex_index_map`, default the mesh's own); they are also the vertex order of a
/// `Mesh_sequence` built from the mesh.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
template <typename TriangleMesh>
class Reeb_graph_segmentation
{
public:
  /// the vertex descriptor of the mesh
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  /// the Reeb graph type
  typedef Mesh_sequence_compression::Reeb_graph<TriangleMesh> Reeb_graph;

  /// Figures of one segmentation: sizes, iterations, errors, and time per stage in seconds.
  struct Statistics
  {
    /// number of vertices
    std::size_t vertices = 0;
    /// number of connected components of the mesh
    std::size_t components = 0;
    /// number of eigenpairs computed, summed over the connected components
    /// (`Heat_kernel_diffusion_distance_3::number_of_eigenpairs()`)
    std::size_t eigenpairs = 0;
    /// diffusion time of the largest component (each component has its own:
    /// `Heat_kernel_diffusion_distance_3::diffusion_time()`)
    double diffusion_time = 0;
    /// number of nodes of the Reeb graph
    std::size_t reeb_nodes = 0;
    /// number of edges of the Reeb graph
    std::size_t reeb_edges = 0;
    /// number of arcs of the Reeb graph (its nodes joined along regular chains), before the thin ones are merged
    std::size_t reeb_arcs = 0;
    /// arcs no thicker than one interval of \f$\mu\f$, merged into a neighbour
    std::size_t thin_arcs_merged = 0;
    /// boundaries between clusters of \f$\Pi_0\f$ that are level sets of \f$\mu\f$ (the candidates of the concavity refinement)
    std::size_t boundaries = 0;
    /// boundaries moved by the concavity refinement
    std::size_t boundaries_moved = 0;
    /// candidate levels of the concavity refinement evaluated, over all boundaries
    std::size_t boundary_iterations = 0;
    /// sweeps of the motion-aware refinement that moved vertices (0 without frames)
    std::size_t motion_iterations = 0;
    /// vertex moves of the motion-aware refinement
    std::size_t motion_moves = 0;
    /// \f$E\f$ of the Reeb graph's nodes as clusters, before any adjustment to \f$K\f$ (NaN without frames,
    /// or when frame 0 is a single point)
    double error_reeb_graph = std::numeric_limits<double>::quiet_NaN();
    /// \f$E(\Pi_0)\f$, the error of the unrefined partition (NaN without frames, or when frame 0 is a single point)
    double error_unrefined = std::numeric_limits<double>::quiet_NaN();
    /// \f$E\f$ after the concavity refinement alone, step 5 (NaN without frames or refinement)
    double error_concavity_refined = std::numeric_limits<double>::quiet_NaN();
    /// \f$E(\Pi)\f$, the error of the final partition (NaN without frames)
    double error_refined = std::numeric_limits<double>::quiet_NaN();
    /// seconds: eigenpairs (Laplace–Beltrami operator and eigensolver)
    double seconds_eigenpairs = 0;
    /// seconds: feature points and \f$\mu\f$
    double seconds_scalar_function = 0;
    /// seconds: Reeb graph
    double seconds_reeb_graph = 0;
    /// seconds: curvature (jet fitting)
    double seconds_curvature = 0;
    /// seconds: concavity refinement
    double seconds_boundary_refinement = 0;
    /// seconds: adjusting to K clusters (both partitions)
    double seconds_cluster_count = 0;
    /// seconds: motion-aware refinement
    double seconds_motion_refinement = 0;
    /// seconds: the errors \f$E\f$ (not part of the segmentation proper)
    double seconds_errors = 0;
    /// seconds: everything but the errors
    double seconds_total = 0;
  };

  /// segments `tm`.
  ///
  /// \tparam NamedParameters a sequence of named parameters
  /// \param tm the reference mesh
  /// \param np optional named parameters among (plus those of `Heat_kernel_diffusion_distance_3`, passed on):
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{number_of_clusters}
  ///     \cgalParamDescription{the number of clusters \f$K\f$ (`Mesh_sequence_compression::parameters::number_of_clusters()`)}
  ///     \cgalParamType{`unsigned int`}
  ///     \cgalParamDefault{30}
  ///     \cgalParamExtra{honoured exactly unless the mesh has more connected components, which get one cluster each}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_eigenpairs}
  ///     \cgalParamDescription{eigenpairs of the diffusion distance, per connected component}
  ///     \cgalParamType{`unsigned int`}
  ///     \cgalParamDefault{50}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{diffusion_time}
  ///     \cgalParamDescription{diffusion time \f$t\f$}
  ///     \cgalParamType{`double`}
  ///     \cgalParamDefault{that of `Heat_kernel_diffusion_distance_3`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{refine_boundaries}
  ///     \cgalParamDescription{whether to refine boundaries: by concavity, and by motion when frames are given}
  ///     \cgalParamType{`bool`}
  ///     \cgalParamDefault{`true`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{feature_prominence}
  ///     \cgalParamDescription{minimum topological persistence of an eccentricity maximum, relative to the range of the
  ///                           eccentricity over its component, for it to be a feature point (step 1)
  ///                           (`Mesh_sequence_compression::parameters::feature_prominence()`)}
  ///     \cgalParamType{`double`}
  ///     \cgalParamDefault{0.1}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_intervals}
  ///     \cgalParamDescription{number of equal intervals of \f$\mu\f$ per component before merging (step 3); an arc
  ///                           spanning at most one of them is merged into a neighbour (step 4)
  ///                           (`Mesh_sequence_compression::parameters::number_of_intervals()`)}
  ///     \cgalParamType{`unsigned int`}
  ///     \cgalParamDefault{64}
  ///     \cgalParamExtra{0 counts as 1}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_refinement_steps}
  ///     \cgalParamDescription{candidate levels on each side of \f$\mu_c\f$ in the concavity refinement of a boundary
  ///                           (step 5) (`Mesh_sequence_compression::parameters::number_of_refinement_steps()`)}
  ///     \cgalParamType{`unsigned int`}
  ///     \cgalParamDefault{10}
  ///     \cgalParamExtra{0 leaves every boundary at \f$\mu_c\f$}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{concavity_smoothing}
  ///     \cgalParamDescription{width \f$\sigma\f$ of the Gaussian smoothing \f$K_{min}\f$ along a boundary, in normalised
  ///                           arc length, before its median is taken (step 5)
  ///                           (`Mesh_sequence_compression::parameters::concavity_smoothing()`)}
  ///     \cgalParamType{`double`, positive}
  ///     \cgalParamDefault{0.05}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{max_motion_iterations}
  ///     \cgalParamDescription{maximum number of sweeps of the motion-aware refinement (step 6)
  ///                           (`Mesh_sequence_compression::parameters::max_motion_iterations()`)}
  ///     \cgalParamType{`unsigned int`}
  ///     \cgalParamDefault{100}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{animation_frames}
  ///     \cgalParamDescription{the frames of the animation, vertex `i` being the vertex of index `i`; enables the
  ///                           motion-aware refinement and the errors of `statistics()`}
  ///     \cgalParamType{`Mesh_sequence_compression::Mesh_sequence`, `std::reference_wrapper` of one
  ///                    (`std::cref(frames)`, which avoids a copy), or a pointer to one}
  ///     \cgalParamDefault{none: the segmentation is purely geometric}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{progress_callback}
  ///     \cgalParamDescription{called as `callback(stage, fraction)` at the start of each step (eigenpairs,
  ///                           diffusion, Reeb graph, concavity and motion refinement), `fraction` being a rough
  ///                           share of the whole segmentation's time, in the calling thread}
  ///     \cgalParamType{a callable convertible to `std::function<void(const char*, double)>`}
  ///     \cgalParamDefault{none}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
  ///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_index_map}
  ///     \cgalParamDescription{a property map associating to each vertex of `tm` a unique index in `[0, num_vertices(tm))`}
  ///     \cgalParamDefault{an automatically indexed internal map}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{geom_traits}
  ///     \cgalParamDescription{an instance of a geometric traits class}
  ///     \cgalParamDefault{the kernel of the point type}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  /// \throws Mesh_sequence_compression::Invalid_input_error if `K` is 0 or larger than the number of
  ///         vertices, if the frames do not have one position per vertex or no frame, or if the
  ///         mesh is rejected by `Heat_kernel_diffusion_distance_3`
  template <typename NamedParameters = parameters::Default_named_parameters>
  explicit Reeb_graph_segmentation(const TriangleMesh& tm,
                                   const NamedParameters& np = parameters::default_values())
  {
    typedef typename Mesh_sequence_compression::internal::Diffusion_distance_for<TriangleMesh, NamedParameters>::type
      Diffusion_distance;
    const Mesh_sequence_compression::internal::Stopwatch total;
    check_parameters(static_cast<std::size_t>(num_vertices(tm)), np);
    segment(Diffusion_distance::make_indexed_mesh(tm, np, "Reeb_graph_segmentation", true), np, total);
  }

  /// \cond SKIP_IN_MANUAL
  // Segments an indexed mesh made with adjacency by
  // `Heat_kernel_diffusion_distance_3::make_indexed_mesh()` for the same named parameters;
  // the user's mesh need not exist any more.
  template <typename IndexedMesh, typename NamedParameters>
  Reeb_graph_segmentation(const std::shared_ptr<const IndexedMesh>& mesh, const NamedParameters& np)
  {
    const Mesh_sequence_compression::internal::Stopwatch total;
    check_parameters(mesh->number_of_vertices(), np);
    segment(mesh, np, total);
  }
  /// \endcond

  /// the number of clusters (\f$\max(K, C)\f$, see the class description)
  std::size_t number_of_clusters() const { return number_of_clusters_; }
  /// the cluster of every vertex, by vertex index, in `[0, number_of_clusters())`
  const std::vector<std::size_t>& cluster_of_vertex() const { return clusters_; }
  /// the unrefined partition \f$\Pi_0\f$ (same number of clusters), by vertex index
  const std::vector<std::size_t>& unrefined_cluster_of_vertex() const { return unrefined_; }
  /// writes the cluster of every vertex into `map`, a writable property map from
  /// `vertex_descriptor` to an integer type
  template <typename VertexClusterMap>
  void write_clusters(VertexClusterMap map) const
  {
    for(std::size_t i = 0; i < vertices_.size(); ++i) put(map, vertices_[i], clusters_[i]);
  }
  /// the vertex of index `i`
  vertex_descriptor vertex(std::size_t i) const { return vertices_[i]; }
  /// the feature points, by component, then by decreasing eccentricity
  const std::vector<vertex_descriptor>& feature_points() const { return feature_points_; }
  /// the indices of the feature points, in the order of `feature_points()`
  const std::vector<std::size_t>& feature_point_indices() const { return feature_point_indices_; }
  /// the scalar function \f$\mu\f$ (eq. 1), by vertex index
  const std::vector<double>& scalar_function() const { return mu_; }
  /// \f$K_{min}\f$ by vertex index (empty when boundaries were not refined)
  const std::vector<double>& minimum_curvature() const { return kmin_; }
  /// the Reeb graph of \f$\mu\f$ (steps 1–3)
  const Reeb_graph& reeb_graph() const { return graph_; }
  /// the figures of the segmentation
  const Statistics& statistics() const { return stats_; }

private:
  template <typename NamedParameters>
  static void check_parameters(std::size_t V, const NamedParameters& np)
  {
    namespace MSC = Mesh_sequence_compression;
    using parameters::choose_parameter;
    using parameters::get_parameter;
    const std::size_t K = static_cast<std::size_t>(choose_parameter(
      get_parameter(np, MSC::internal_np::number_of_clusters), MSC::internal::Segmentation_defaults::number_of_clusters));
    decltype(auto) frames_parameter = parameters::get_parameter_reference(np, MSC::internal_np::animation_frames);
    const MSC::Mesh_sequence* frames = MSC::internal::animation_frames_pointer(frames_parameter);
    if(K == 0)
      throw MSC::Invalid_input_error("Reeb_graph_segmentation: the number of clusters must be at least 1");
    if(K > V)
      throw MSC::Invalid_input_error("Reeb_graph_segmentation: " + std::to_string(K) + " clusters asked for a mesh of "
                                     + std::to_string(V) + " vertices");
    if(frames != nullptr && (frames->number_of_vertices() != V || frames->number_of_frames() == 0))
      throw MSC::Invalid_input_error("Reeb_graph_segmentation: the animation frames have "
                                     + std::to_string(frames->number_of_vertices()) + " vertices and "
                                     + std::to_string(frames->number_of_frames()) + " frames for a mesh of "
                                     + std::to_string(V) + " vertices");
  }

  template <typename IndexedMesh, typename NamedParameters>
  void segment(const std::shared_ptr<const IndexedMesh>& mesh_pointer, const NamedParameters& np,
               Mesh_sequence_compression::internal::Stopwatch total)
  {
    namespace MSC = Mesh_sequence_compression;
    namespace MSCI = Mesh_sequence_compression::internal;
    typedef MSCI::Segmentation_defaults Defaults;
    using parameters::choose_parameter;
    using parameters::get_parameter;
    using parameters::get_parameter_reference;

    const std::size_t K = static_cast<std::size_t>(
      choose_parameter(get_parameter(np, MSC::internal_np::number_of_clusters), Defaults::number_of_clusters));
    const bool refine = choose_parameter(get_parameter(np, MSC::internal_np::refine_boundaries), true);
    const double feature_prominence = static_cast<double>(
      choose_parameter(get_parameter(np, MSC::internal_np::feature_prominence), Defaults::feature_prominence));
    const std::size_t intervals = static_cast<std::size_t>(
      choose_parameter(get_parameter(np, MSC::internal_np::number_of_intervals), Defaults::number_of_intervals));
    const std::size_t steps = static_cast<std::size_t>(choose_parameter(
      get_parameter(np, MSC::internal_np::number_of_refinement_steps), Defaults::number_of_refinement_steps));
    const double sigma = static_cast<double>(
      choose_parameter(get_parameter(np, MSC::internal_np::concavity_smoothing), Defaults::concavity_smoothing));
    const std::size_t max_motion_iterations = static_cast<std::size_t>(
      choose_parameter(get_parameter(np, MSC::internal_np::max_motion_iterations), Defaults::max_motion_iterations));
    if(!(feature_prominence >= 0))
      throw MSC::Invalid_input_error("Reeb_graph_segmentation: feature_prominence must be a non-negative number, got "
                                     + std::to_string(feature_prominence));
    if(intervals == 0 || intervals > (std::size_t(1) << 20))
      throw MSC::Invalid_input_error("Reeb_graph_segmentation: number_of_intervals must be in [1, 2^20], got "
                                     + std::to_string(intervals));
    if(steps > (std::size_t(1) << 20))
      throw MSC::Invalid_input_error("Reeb_graph_segmentation: number_of_refinement_steps must be at most 2^20, got "
                                     + std::to_string(steps));
    if(!(sigma > 0) || !std::isfinite(sigma))
      throw MSC::Invalid_input_error("Reeb_graph_segmentation: concavity_smoothing must be a positive number, got "
                                     + std::to_string(sigma));
    decltype(auto) frames_parameter = get_parameter_reference(np, MSC::internal_np::animation_frames);
    const MSC::Mesh_sequence* frames = MSCI::animation_frames_pointer(frames_parameter);
    // the fractions are rough shares of the usual running time, for a progress display
    const std::function<void(const char*, double)> progress =
      choose_parameter(get_parameter(np, MSC::internal_np::progress_callback), std::function<void(const char*, double)>());
    auto report = [&progress](const char* stage, double fraction) {
      if(progress) progress(stage, fraction);
    };

    report("segmentation: eigenpairs", 0);
    MSCI::Stopwatch watch;
    const auto hk_np = MSCI::with_segmentation_eigenpairs(np);
    typedef typename MSCI::Diffusion_distance_for<TriangleMesh, NamedParameters>::type Diffusion_distance;
    const Diffusion_distance hk(mesh_pointer, hk_np); // shares the indexed mesh
    const MSCI::Indexed_mesh& mesh = *mesh_pointer;
    CGAL_precondition(mesh.has_adjacency());
    const std::size_t V = mesh.number_of_vertices();
    stats_.seconds_eigenpairs = watch.lap();
    stats_.vertices = V;
    stats_.eigenpairs = hk.number_of_eigenpairs();
    stats_.diffusion_time = hk.diffusion_time();

    vertices_ = mesh_pointer->vertices;
    stats_.components = mesh.number_of_components;
    const std::vector<double>& area = hk.vertex_areas();

    // 1-2. feature points and mu (eq. 1)
    report("segmentation: diffusion", 0.45);
    feature_point_indices_ = MSCI::persistent_maxima(mesh, hk.diffusion_eccentricities(), feature_prominence);
    mu_.assign(V, 0.0);
    std::vector<double> d;
    for(std::size_t p : feature_point_indices_) {
      hk.squared_distances_from(p, d);
      for(std::size_t v = 0; v < V; ++v)
        if(std::isfinite(d[v])) mu_[v] += d[v] * area[p];
    }
    std::vector<double> component_area(mesh.number_of_components, 0.0);
    for(std::size_t v = 0; v < V; ++v) component_area[mesh.component[v]] += area[v];
    for(std::size_t v = 0; v < V; ++v) mu_[v] /= component_area[mesh.component[v]];
    stats_.seconds_scalar_function = watch.lap();

    // 3. Reeb graph
    report("segmentation: Reeb graph", 0.55);
    MSCI::Reeb_construction rc;
    MSCI::build_reeb_graph(mesh, mu_, intervals, rc);
    stats_.reeb_nodes = rc.nodes.size();
    stats_.reeb_edges = rc.edges.size();
    stats_.seconds_reeb_graph = watch.lap();

    // 4. arcs of the Reeb graph, then K clusters: Pi_0
    const MSCI::Reeb_arcs_statistics arcs = MSCI::reeb_arc_labels(mesh, rc, mu_, area, intervals, unrefined_);
    stats_.reeb_arcs = arcs.arcs;
    stats_.thin_arcs_merged = arcs.thin_merged;
    MSCI::adjust_cluster_count(mesh, mu_, area, K, unrefined_);
    stats_.seconds_cluster_count = watch.lap();
    number_of_clusters_ = MSCI::renumber_clusters(unrefined_);

    if(refine) {
      // 5. concavity refinement of every boundary of Pi_0
      report("segmentation: concavity", 0.6);
      kmin_ = MSCI::principal_curvatures(mesh).k_min;
      stats_.seconds_curvature = watch.lap();
      clusters_ = unrefined_;
      MSCI::Concavity_refinement_options copt;
      copt.steps = steps;
      copt.sigma = sigma;
      const MSCI::Concavity_refinement_result cres =
        MSCI::refine_boundaries_by_concavity(mesh, mu_, kmin_, clusters_, number_of_clusters_, copt);
      stats_.boundaries = cres.boundaries;
      stats_.boundary_iterations = cres.iterations;
      stats_.boundaries_moved = cres.boundaries_moved;
      MSCI::restore_cluster_count(mesh, area, number_of_clusters_, clusters_);
      stats_.seconds_boundary_refinement = watch.lap();
    } else {
      clusters_ = unrefined_;
    }

    std::vector<std::size_t> concavity_refined;
    if(refine && frames != nullptr) {
      // 6. motion-aware refinement
      report("segmentation: motion", 0.7);
      concavity_refined = clusters_;
      const MSCI::Motion_refinement_result mres =
        MSCI::refine_by_motion(mesh, *frames, clusters_, number_of_clusters_, max_motion_iterations);
      stats_.motion_iterations = mres.iterations;
      stats_.motion_moves = mres.moves;
      stats_.seconds_motion_refinement = watch.lap();
    }
    stats_.seconds_total = total.lap();
    report("segmentation", 1);

    // E(Pi) is relative to frame 0's size: undefined (NaN) for a single-point frame 0
    if(frames != nullptr && !(MSC::bounding_box_diagonal(*frames, 0) > 0)) {
      stats_.error_reeb_graph = stats_.error_unrefined = stats_.error_refined = stats_.error_concavity_refined =
        std::numeric_limits<double>::quiet_NaN();
    } else if(frames != nullptr) {
      std::vector<std::size_t> reeb_nodes = rc.node_of_vertex;
      MSCI::make_clusters_connected(mesh, reeb_nodes);
      stats_.error_reeb_graph = MSC::motion_compensation_error(*frames, reeb_nodes);
      stats_.error_unrefined = MSC::motion_compensation_error(*frames, unrefined_);
      stats_.error_refined = MSC::motion_compensation_error(*frames, clusters_);
      if(refine) stats_.error_concavity_refined = MSC::motion_compensation_error(*frames, concavity_refined);
      stats_.seconds_errors = watch.lap();
    }

    graph_ = Reeb_graph(rc, [this](std::size_t i) { return vertices_[i]; });
    for(std::size_t p : feature_point_indices_) feature_points_.push_back(vertices_[p]);
  }

  std::vector<vertex_descriptor> vertices_;
  std::vector<std::size_t> clusters_, unrefined_, feature_point_indices_;
  std::vector<vertex_descriptor> feature_points_;
  std::vector<double> mu_, kmin_;
  Reeb_graph graph_;
  Statistics stats_;
  std::size_t number_of_clusters_ = 0;
};

/// \ingroup PkgMeshSequenceCompressionRef
///
/// Segments `tm` by `Reeb_graph_segmentation` and writes each vertex's cluster index into
/// `vertex_cluster_map`.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \tparam VertexClusterMap a writable property map from vertex descriptors to an integer type
/// \tparam NamedParameters a sequence of named parameters
/// \param tm the reference mesh
/// \param vertex_cluster_map receives the cluster of each vertex, in `[0, K)`
/// \param np the named parameters of `Reeb_graph_segmentation`'s constructor, and:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{feature_points_output_iterator}
///     \cgalParamDescription{receives the vertex descriptors of the feature points}
///     \cgalParamType{an output iterator accepting `vertex_descriptor`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the number of clusters: `K`, or the number of connected components if larger
/// \throws Mesh_sequence_compression::Invalid_input_error as `Reeb_graph_segmentation`
template <typename TriangleMesh, typename VertexClusterMap,
          typename NamedParameters = parameters::Default_named_parameters>
std::size_t segment_by_reeb_graph(const TriangleMesh& tm, VertexClusterMap vertex_cluster_map,
                                  const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const Reeb_graph_segmentation<TriangleMesh> segmentation(tm, np);
  segmentation.write_clusters(vertex_cluster_map);
  auto out = choose_parameter(get_parameter(np, Mesh_sequence_compression::internal_np::feature_points_output_iterator),
                              CGAL::Emptyset_iterator());
  for(const auto& v : segmentation.feature_points()) *out++ = v;
  return segmentation.number_of_clusters();
}

} // namespace CGAL

#endif // CGAL_REEB_GRAPH_SEGMENTATION_H
