// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Heat-kernel diffusion distance on a triangle mesh, from the smallest eigenpairs of its
// Laplace–Beltrami operator.

#ifndef CGAL_HEAT_KERNEL_DIFFUSION_DISTANCE_3_H
#define CGAL_HEAT_KERNEL_DIFFUSION_DISTANCE_3_H

#include <CGAL/Mesh_sequence_compression/exceptions.h>
#include <CGAL/Mesh_sequence_compression/parameters.h>
#include <CGAL/Mesh_sequence_compression/internal/spectral/laplace_beltrami.h>
#include <CGAL/Mesh_sequence_compression/internal/spectral/laplace_beltrami_spectrum.h>
#include <CGAL/Mesh_sequence_compression/internal/mesh/indexed_mesh.h>

#include <CGAL/Default.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/property_map.h>

#include <Eigen/Core>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {

/// \ingroup PkgMeshSequenceCompressionRef
///
/// Computes, once, the smallest eigenpairs of the Laplace–Beltrami operator of a triangle mesh
/// and answers heat-kernel and diffusion-distance queries from them.
///
/// The operator is the cotangent stiffness matrix \f$L\f$ with the lumped mass matrix
/// \f$M\f$ (one third of the incident triangle areas on the diagonal); the eigenpairs solve
/// \f$L\phi_i = \lambda_i M \phi_i\f$ with \f$\phi_i^\top M \phi_j = \delta_{ij}\f$ and
/// \f$0 = \lambda_0 \le \lambda_1 \le \dots\f$ (Neumann condition on open boundaries).
///
/// <b>Connected components.</b> The operator is block diagonal, one block per connected
/// component \f$c\f$ (area \f$A_c\f$, \f$n_c\f$ vertices), and each component is a problem of its
/// own: it is solved on its own (densely when it has at most 400 vertices, by Spectra's
/// shift-invert Lanczos otherwise), keeps its own \f$N_c = \min(N, n_c)\f$ smallest eigenpairs
/// \f$(\lambda_{c,i}, \phi_{c,i})_{i<N_c}\f$ (its exact constant mode \f$\phi_{c,0} = 1/\sqrt{A_c}\f$,
/// \f$\lambda_{c,0} = 0\f$, included), and has its own diffusion time \f$t_c\f$. Its distances are
/// therefore exactly those of the component alone: a small component next to a large one is
/// neither starved of eigenpairs nor frozen by the large one's time scale. For \f$u, v\f$ in
/// component \f$c\f$:
/// - heat kernel \f$k_t(u,v) = \sum_{i<N_c} e^{-\lambda_{c,i} t_c}\phi_{c,i}(u)\phi_{c,i}(v)\f$;
/// - squared diffusion distance
///   \f$d_t^2(u,v) = \sum_{1 \le i<N_c} e^{-2\lambda_{c,i} t_c}(\phi_{c,i}(u)-\phi_{c,i}(v))^2\f$;
/// - diffusion eccentricity \f$E_t(u) = \frac{1}{A_c}\sum_{v \in c} a_v\, d_t^2(u,v)\f$, the
///   area-weighted mean of \f$d_t^2\f$ from \f$u\f$ over its component, computed in \f$O(N_c)\f$ per
///   vertex as \f$\sum_{1 \le i<N_c} e^{-2\lambda_{c,i} t_c}(\phi_{c,i}(u)^2 + 1/A_c)\f$.
///
/// Vertices of different components are at distance \f$+\infty\f$, and their heat kernel is 0.
/// The times \f$t_c\f$ are the components' defaults unless one time is given for all (named
/// parameter `diffusion_time`, `set_diffusion_time()`); `diffusion_time(c)` tells. A mesh of one
/// component simply has \f$N_0 = \min(N, V)\f$ pairs and one time.
///
/// <b>Degenerate input.</b> The cotangent of the angle opposite edge \f$c\f$ is computed as
/// \f$(a^2+b^2-c^2)/(4\max(A, 10^{-6}\ell_{\max}^2))\f$: it is bounded by \f$5\cdot 10^5\f$ on
/// needles and caps (no NaN, no infinity), and every triangle's stiffness stays positive
/// semi-definite (obtuse triangles keep their negative cotangents). A vertex mass is floored at
/// \f$10^{-12}\f$ times the mean vertex mass. A vertex in no face is a connected component of
/// its own (its floored mass as area, only its constant mode, eccentricity 0). A mesh with no
/// vertex, a non-triangular face, a non-finite coordinate, zero total area, or a connected
/// component of two or more vertices with zero area (all its triangles degenerate: it has no
/// spectrum; the message names the component, its number of vertices and one of them) is
/// rejected with `Mesh_sequence_compression::Invalid_input_error`.
///
/// <b>Number of eigenpairs.</b> \f$N\f$ is the requested number per component, its constant
/// mode included; component \f$c\f$ gets \f$N_c = \min(N, n_c)\f$ (`number_of_eigenpairs(c)`),
/// and the mesh \f$\sum_c N_c\f$ (`number_of_eigenpairs()`).
///
/// <b>Cost.</b> One sparse \f$LDL^\top\f$ factorization per large component, reused by every
/// Lanczos iteration; memory \f$O(\sum_c n_c N_c) \le O(V N)\f$ (the eigenvectors are stored per
/// component block); no dense matrix larger than \f$400 \times 400\f$ (a component of at most 400
/// vertices, solved densely one at a time).
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \tparam GeomTraits a model of `Kernel` (`Compute_squared_distance_3`, `Compute_squared_area_3`,
///         `Compute_x_3`, ...); default: the kernel of the vertex point type
/// \tparam VertexPointMap a readable property map from vertices to `GeomTraits::Point_3`;
///         default: the internal vertex point map of `TriangleMesh`
/// \tparam VertexIndexMap a readable property map from vertices to indices in
///         `[0, num_vertices(tm))`; default: the (initialized) internal vertex index map
template <typename TriangleMesh,
          typename GeomTraits = Default,
          typename VertexPointMap = Default,
          typename VertexIndexMap = Default>
class Heat_kernel_diffusion_distance_3
{
public:
  /// vertex descriptor of the mesh
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  /// the vertex point map type
  typedef typename Default::Get<VertexPointMap,
            typename boost::property_map<TriangleMesh, boost::vertex_point_t>::const_type>::type Vertex_point_map;
  /// the geometric traits type
  typedef typename Default::Get<GeomTraits,
            typename Kernel_traits<typename boost::property_traits<Vertex_point_map>::value_type>::Kernel>::type
          Geom_traits;
  /// the vertex index map type
  typedef typename Default::Get<VertexIndexMap,
            typename GetInitializedVertexIndexMap<TriangleMesh>::const_type>::type Vertex_index_map;

  /// Computes the eigenpairs of `tm`. The object keeps no reference to `tm`.
  ///
  /// \param tm a triangle mesh
  /// \param np an optional sequence of named parameters among the ones listed below
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{number_of_eigenpairs}
  ///     \cgalParamDescription{number \f$N\f$ of eigenpairs of each connected component, its constant mode included
  ///                           (`Mesh_sequence_compression::parameters::number_of_eigenpairs()`)}
  ///     \cgalParamType{`unsigned int`}
  ///     \cgalParamDefault{100}
  ///     \cgalParamExtra{lowered to the number of vertices of each component; 0 is rejected}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{diffusion_time}
  ///     \cgalParamDescription{diffusion time \f$t\f$ of every connected component (`Mesh_sequence_compression::parameters::diffusion_time()`)}
  ///     \cgalParamType{`double`, positive and finite}
  ///     \cgalParamDefault{each component \f$c\f$ its own \f$t_c = 1/(4\lambda_{c,1})\f$, \f$\lambda_{c,1}\f$ its first
  ///                       non-constant eigenvalue (\f$A_c/(32\pi)\f$ if it has none, e.g. a vertex in no face)}
  ///     \cgalParamExtra{A given value applies to every component alike. Scale-aware: scaling the mesh by \f$s\f$
  ///                     scales the default by \f$s^2\f$, and with \f$t\f$ scaled by \f$s^2\f$, \f$d_t^2\f$, \f$k_t\f$ and
  ///                     \f$E_t\f$ are divided by \f$s^2\f$.}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_threads}
  ///     \cgalParamDescription{how many threads the eigensolver may use (`Mesh_sequence_compression::parameters::number_of_threads()`);
  ///                           the eigenpairs do not depend on it}
  ///     \cgalParamType{`unsigned int`}
  ///     \cgalParamDefault{that of `Mesh_sequence_compression::parameters::number_of_threads()`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
  ///     \cgalParamType{`VertexPointMap`}
  ///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_index_map}
  ///     \cgalParamDescription{a property map associating to each vertex of `tm` a unique index in `[0, num_vertices(tm))`}
  ///     \cgalParamType{`VertexIndexMap`}
  ///     \cgalParamDefault{an automatically indexed internal map}
  ///     \cgalParamExtra{the index of a vertex is the one `vertex_index()` returns and the other functions take}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{geom_traits}
  ///     \cgalParamDescription{an instance of a geometric traits class}
  ///     \cgalParamType{`GeomTraits`}
  ///     \cgalParamDefault{a default-constructed `GeomTraits`}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  ///
  /// \throws Mesh_sequence_compression::Invalid_input_error on a mesh that is not usable (see above)
  ///         or an invalid parameter
  /// \throws Mesh_sequence_compression::Mesh_sequence_error when the eigensolver does not converge
  template <typename NamedParameters = parameters::Default_named_parameters>
  explicit Heat_kernel_diffusion_distance_3(const TriangleMesh& tm,
                                            const NamedParameters& np = parameters::default_values())
  {
    const std::size_t requested = requested_eigenpairs(np);
    m_mesh = make_indexed_mesh(tm, np, "Heat_kernel_diffusion_distance_3", false);
    initialize(np, requested);
  }

  /// \cond SKIP_IN_MANUAL
  /// the index-based copy of the mesh the eigenpairs are computed on
  typedef Mesh_sequence_compression::internal::Indexed_triangle_mesh<vertex_descriptor, typename Geom_traits::Point_3,
                                                                     Vertex_index_map> Indexed_mesh;

  /// builds the indexed mesh of `tm` as the constructor does (`who` prefixes the messages);
  /// `with_adjacency` adds the adjacency rows the segmentation uses; with `centred`, the points
  /// are moved to put the centre of their bounding box at the origin
  template <typename NamedParameters>
  static std::shared_ptr<const Indexed_mesh> make_indexed_mesh(const TriangleMesh& tm, const NamedParameters& np,
                                                              const std::string& who, bool with_adjacency,
                                                              bool centred = false)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    const Vertex_point_map vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                                  get_const_property_map(vertex_point, tm));
    const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, internal_np::geom_traits));
    auto mesh = std::make_shared<Indexed_mesh>(get_initialized_vertex_index_map(tm, np));
    Mesh_sequence_compression::internal::build_indexed_mesh(tm, vpm, gt, who, with_adjacency, *mesh, centred);
    return mesh;
  }

  /// computes the eigenpairs of an indexed mesh (from `make_indexed_mesh()`), which the object
  /// shares; the named parameters are those of the other constructor (the maps are not used)
  template <typename NamedParameters>
  Heat_kernel_diffusion_distance_3(std::shared_ptr<const Indexed_mesh> mesh, const NamedParameters& np)
    : m_mesh(std::move(mesh))
  {
    initialize(np, requested_eigenpairs(np));
  }

  /// the indexed mesh
  const Indexed_mesh& indexed_mesh() const { return *m_mesh; }
  /// \endcond

  /// number of vertices of the mesh
  std::size_t number_of_vertices() const { return m_mesh->number_of_vertices(); }
  /// the total number \f$\sum_c N_c\f$ of eigenpairs computed, over all connected components
  std::size_t number_of_eigenpairs() const
  {
    std::size_t n = 0;
    for(const Component_spectrum& s : m_spectrum.components) n += s.eigenvalues.size();
    return n;
  }
  /// the number \f$N_c = \min(N, n_c)\f$ of eigenpairs of component `c`, its constant mode included
  std::size_t number_of_eigenpairs(std::size_t c) const { return m_spectrum.components[c].eigenvalues.size(); }
  /// the \f$N_c\f$ eigenvalues of component `c` in ascending order, the first one the exact 0 of its constant mode
  const std::vector<double>& eigenvalues(std::size_t c) const { return m_spectrum.components[c].eigenvalues; }
  /// the \f$n_c \times N_c\f$ matrix whose column \f$i\f$ is \f$\phi_{c,i}\f$ on component `c` (it is zero
  /// elsewhere), M-orthonormal; row \f$r\f$ is the vertex `component_vertices(c)[r]`
  const Eigen::MatrixXd& eigenvectors(std::size_t c) const { return m_spectrum.components[c].eigenvectors; }
  /// the indices of the vertices of component `c`, ascending (the rows of `eigenvectors(c)`)
  const std::vector<std::size_t>& component_vertices(std::size_t c) const { return m_spectrum.components[c].vertices; }
  /// the row of the vertex of index `vertex_index` in `eigenvectors(connected_component(vertex_index))`
  std::size_t index_in_component(std::size_t vertex_index) const { return m_spectrum.row[vertex_index]; }

  /// the diffusion time \f$t_c\f$ of component `c`
  double diffusion_time(std::size_t c) const { return m_times[c]; }
  /// the diffusion time of the component of largest area, `largest_connected_component()` (on a
  /// mesh of one component, its diffusion time \f$t\f$)
  double diffusion_time() const { return m_times[largest_connected_component()]; }
  /// the default diffusion time \f$t_c = 1/(4\lambda_{c,1})\f$ of component `c` (\f$A_c/(32\pi)\f$ if it has
  /// no non-constant eigenpair; see the named parameter `diffusion_time`)
  double default_diffusion_time(std::size_t c) const
  {
    const std::vector<double>& ev = m_spectrum.components[c].eigenvalues;
    for(std::size_t i = 1; i < ev.size(); ++i)
      if(ev[i] > 0.)
        return 0.25 / ev[i];
    return m_spectrum.components[c].area / (32. * 3.14159265358979323846);
  }
  /// the default diffusion time of the component of largest area (that of `diffusion_time()`)
  double default_diffusion_time() const { return default_diffusion_time(largest_connected_component()); }
  /// sets the diffusion time of every component to `t` without recomputing the eigenpairs (the
  /// eccentricities are updated, \f$O(\sum_c n_c N_c)\f$).
  /// \throws Mesh_sequence_compression::Invalid_input_error unless `t` is positive and finite
  void set_diffusion_time(double t)
  {
    if(!(t > 0.) || !std::isfinite(t))
      throw Mesh_sequence_compression::Invalid_input_error(
        "Heat_kernel_diffusion_distance_3: the diffusion time must be positive and finite");
    m_times.assign(number_of_connected_components(), t);
    update_eccentricities();
  }

  /// the index of `v`, in `[0, number_of_vertices())`
  std::size_t vertex_index(vertex_descriptor v) const { return m_mesh->index(v); }
  /// the vertex of index `i`
  vertex_descriptor vertex(std::size_t i) const { return m_mesh->vertices[i]; }
  /// the lumped mass (area) of each vertex, by vertex index
  const std::vector<double>& vertex_areas() const { return m_spectrum.vertex_mass; }
  /// the total area (the sum of `vertex_areas()`)
  double total_area() const
  {
    double a = 0.;
    for(const Component_spectrum& s : m_spectrum.components) a += s.area;
    return a;
  }
  /// number of (face-)connected components
  std::size_t number_of_connected_components() const { return m_spectrum.components.size(); }
  /// the component of the vertex of index `vertex_index`, in [0, number_of_connected_components())
  std::size_t connected_component(std::size_t vertex_index) const { return m_mesh->component[vertex_index]; }
  /// the area of component `c`
  double component_area(std::size_t c) const { return m_spectrum.components[c].area; }
  /// the component of largest area (the first one, by index, of that area)
  std::size_t largest_connected_component() const
  {
    std::size_t best = 0;
    for(std::size_t c = 1; c < m_spectrum.components.size(); ++c)
      if(m_spectrum.components[c].area > m_spectrum.components[best].area) best = c;
    return best;
  }
  /// number of triangles whose cotangents were bounded by the area floor
  std::size_t number_of_floored_triangles() const { return m_floored; }

  /// the heat kernel \f$k_t(u,v)\f$ between the vertices of indices `u` and `v` (with the time of their
  /// component; 0 across components)
  double heat_kernel(std::size_t u, std::size_t v) const
  {
    const std::size_t c = m_mesh->component[u];
    if(c != m_mesh->component[v])
      return 0.;
    const Component_spectrum& s = m_spectrum.components[c];
    const Eigen::Index ru = static_cast<Eigen::Index>(m_spectrum.row[u]), rv = static_cast<Eigen::Index>(m_spectrum.row[v]);
    double k = 0.;
    for(Eigen::Index i = 0; i < s.eigenvectors.cols(); ++i)
      k += std::exp(-s.eigenvalues[static_cast<std::size_t>(i)] * m_times[c]) * s.eigenvectors(ru, i) * s.eigenvectors(rv, i);
    return k;
  }
  /// the heat kernel \f$k_t(u,v)\f$ (0 across components)
  double heat_kernel(vertex_descriptor u, vertex_descriptor v) const
  { return heat_kernel(vertex_index(u), vertex_index(v)); }

  /// \f$d_t^2(u,v)\f$ between the vertices of indices `u` and `v` (with the time of their component);
  /// \f$+\infty\f$ across components
  double squared_distance(std::size_t u, std::size_t v) const
  {
    const std::size_t c = m_mesh->component[u];
    if(c != m_mesh->component[v])
      return std::numeric_limits<double>::infinity();
    const Eigen::MatrixXd& phi = m_spectrum.components[c].eigenvectors;
    const std::vector<double>& w = m_weights[c];
    const Eigen::Index ru = static_cast<Eigen::Index>(m_spectrum.row[u]), rv = static_cast<Eigen::Index>(m_spectrum.row[v]);
    double d = 0.;
    for(Eigen::Index i = 1; i < phi.cols(); ++i) // the constant mode adds nothing
    {
      const double diff = phi(ru, i) - phi(rv, i);
      d += w[static_cast<std::size_t>(i)] * diff * diff;
    }
    return d;
  }
  /// \f$d_t^2(u,v)\f$; \f$+\infty\f$ across components
  double squared_distance(vertex_descriptor u, vertex_descriptor v) const
  { return squared_distance(vertex_index(u), vertex_index(v)); }

  /// \f$d_t^2\f$ from the vertex of index `source` to every vertex, by vertex index (\f$+\infty\f$ in
  /// other components), in \f$O(V + n_c N_c)\f$ for the component \f$c\f$ of `source`
  void squared_distances_from(std::size_t source, std::vector<double>& out) const
  {
    CGAL_precondition(source < number_of_vertices());
    const std::size_t c = m_mesh->component[source];
    const Component_spectrum& s = m_spectrum.components[c];
    const Eigen::MatrixXd& phi = s.eigenvectors;
    const std::vector<double>& w = m_weights[c];
    const Eigen::Index rs = static_cast<Eigen::Index>(m_spectrum.row[source]);
    Eigen::VectorXd d = Eigen::VectorXd::Zero(phi.rows());
    for(Eigen::Index i = 1; i < phi.cols(); ++i) // the constant mode adds nothing
      d.array() += w[static_cast<std::size_t>(i)] * (phi.col(i).array() - phi(rs, i)).square();
    out.assign(number_of_vertices(), std::numeric_limits<double>::infinity());
    for(std::size_t r = 0; r < s.vertices.size(); ++r)
      out[s.vertices[r]] = d[static_cast<Eigen::Index>(r)];
  }

  /// writes \f$d_t^2\f$ from `source` to every vertex `v` into `vdm`
  /// \tparam VertexDistanceMap a writable property map from `vertex_descriptor` to `double`
  template <typename VertexDistanceMap>
  void squared_distances_from(vertex_descriptor source, VertexDistanceMap vdm) const
  {
    std::vector<double> d;
    squared_distances_from(vertex_index(source), d);
    for(std::size_t i = 0; i < d.size(); ++i)
      put(vdm, m_mesh->vertices[i], d[i]);
  }

  /// the diffusion eccentricity \f$E_t\f$ of every vertex, by vertex index
  const std::vector<double>& diffusion_eccentricities() const { return m_eccentricities; }
  /// writes the diffusion eccentricity \f$E_t(v)\f$ of every vertex `v` into `m`
  /// \tparam VertexScalarMap a writable property map from `vertex_descriptor` to `double`
  template <typename VertexScalarMap>
  void diffusion_eccentricities(VertexScalarMap m) const
  {
    for(std::size_t i = 0; i < m_eccentricities.size(); ++i)
      put(m, m_mesh->vertices[i], m_eccentricities[i]);
  }

private:
  template <typename NamedParameters>
  static std::size_t requested_eigenpairs(const NamedParameters& np)
  {
    const auto requested = parameters::choose_parameter(
      parameters::get_parameter(np, Mesh_sequence_compression::internal_np::number_of_eigenpairs), 100u);
    if(!(requested >= 1))
      throw Mesh_sequence_compression::Invalid_input_error(
        "Heat_kernel_diffusion_distance_3: number_of_eigenpairs must be at least 1");
    return static_cast<std::size_t>(requested);
  }

  template <typename NamedParameters>
  void initialize(const NamedParameters& np, std::size_t requested)
  {
    namespace msci = Mesh_sequence_compression::internal;
    namespace msc_np = Mesh_sequence_compression::internal_np;
    const Geom_traits gt = parameters::choose_parameter<Geom_traits>(parameters::get_parameter(np, internal_np::geom_traits));
    msci::Laplace_beltrami_matrices lb = msci::assemble_laplace_beltrami(m_mesh->kernel_points, m_mesh->triangles, gt);
    m_floored = lb.number_of_floored_triangles;
    m_spectrum = msci::compute_laplace_beltrami_spectrum(lb.stiffness, lb.mass, m_mesh->component,
                                                         m_mesh->number_of_components, requested,
                                                         Mesh_sequence_compression::internal::number_of_threads(np));
    if(parameters::is_default_parameter<NamedParameters, msc_np::diffusion_time_t>::value)
    {
      m_times.resize(number_of_connected_components());
      for(std::size_t c = 0; c < m_times.size(); ++c)
        m_times[c] = default_diffusion_time(c);
      update_eccentricities();
    }
    else
      set_diffusion_time(static_cast<double>(parameters::choose_parameter(parameters::get_parameter(np, msc_np::diffusion_time), 0.)));
  }

  void update_eccentricities()
  {
    m_weights.resize(number_of_connected_components());
    m_eccentricities.assign(number_of_vertices(), 0.);
    for(std::size_t c = 0; c < m_weights.size(); ++c)
    {
      const Component_spectrum& s = m_spectrum.components[c];
      std::vector<double>& w = m_weights[c];
      w.resize(s.eigenvalues.size());
      if(!w.empty())
        w[0] = 0.; // the constant mode
      for(std::size_t i = 1; i < w.size(); ++i)
        w[i] = std::exp(-2. * s.eigenvalues[i] * m_times[c]);
      // E(u) = sum over the non-constant modes of u's component of w_i (phi_i(u)^2 + 1/A_c),
      // from sum_v a_v phi_i(v) = 0 and sum_v a_v phi_i(v)^2 = 1 on the component.
      const double inv_area = 1. / s.area;
      for(std::size_t i = 1; i < w.size(); ++i)
      {
        const Eigen::Index col = static_cast<Eigen::Index>(i);
        for(std::size_t r = 0; r < s.vertices.size(); ++r)
        {
          const double p = s.eigenvectors(static_cast<Eigen::Index>(r), col);
          m_eccentricities[s.vertices[r]] += w[i] * (p * p + inv_area);
        }
      }
    }
  }

  typedef Mesh_sequence_compression::internal::Component_spectrum Component_spectrum;

  std::shared_ptr<const Indexed_mesh> m_mesh; // shared with the segmentation
  Mesh_sequence_compression::internal::Laplace_beltrami_spectrum m_spectrum;
  std::vector<double> m_times;                 // t_c, by component
  std::vector<std::vector<double> > m_weights; // e^{-2 lambda_{c,i} t_c}, 0 for the constant modes
  std::vector<double> m_eccentricities;
  std::size_t m_floored = 0;
};

/// \cond SKIP_IN_MANUAL
namespace Mesh_sequence_compression {
namespace internal {
template <typename TriangleMesh, typename NamedParameters>
struct Diffusion_distance_for
{
  typedef Heat_kernel_diffusion_distance_3<
    TriangleMesh,
    typename GetGeomTraits<TriangleMesh, NamedParameters>::type,
    typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type,
    typename GetInitializedVertexIndexMap<TriangleMesh, NamedParameters>::const_type> type;
};
} // namespace internal
} // namespace Mesh_sequence_compression
/// \endcond

/// \ingroup PkgMeshSequenceCompressionRef
///
/// Writes into `vdm` the squared diffusion distance \f$d_t^2\f$ from `source` to every vertex of
/// `tm` (\f$+\infty\f$ in other components). One-shot form of
/// `Heat_kernel_diffusion_distance_3::squared_distances_from()`: prefer the class to query
/// several sources, as the eigenpairs are computed once there.
///
/// \tparam VertexDistanceMap a writable property map from vertices to `double`
/// \param tm a triangle mesh
/// \param vdm receives \f$d_t^2\f$(`source`, `v`) for every vertex `v`
/// \param source the source vertex
/// \param np the named parameters of the constructor of `Heat_kernel_diffusion_distance_3`
template <typename TriangleMesh, typename VertexDistanceMap,
          typename NamedParameters = parameters::Default_named_parameters>
void estimate_squared_diffusion_distances(const TriangleMesh& tm, VertexDistanceMap vdm,
                                          typename boost::graph_traits<TriangleMesh>::vertex_descriptor source,
                                          const NamedParameters& np = parameters::default_values())
{
  typename Mesh_sequence_compression::internal::Diffusion_distance_for<TriangleMesh, NamedParameters>::type
    dd(tm, np);
  dd.squared_distances_from(source, vdm);
}

/// \ingroup PkgMeshSequenceCompressionRef
///
/// Writes into `m` the diffusion eccentricity \f$E_t\f$ of every vertex of `tm` (see
/// `Heat_kernel_diffusion_distance_3`).
///
/// \tparam VertexScalarMap a writable property map from vertices to `double`
/// \param tm a triangle mesh
/// \param m receives \f$E_t(v)\f$ for every vertex `v`
/// \param np the named parameters of the constructor of `Heat_kernel_diffusion_distance_3`
template <typename TriangleMesh, typename VertexScalarMap,
          typename NamedParameters = parameters::Default_named_parameters>
void estimate_diffusion_eccentricities(const TriangleMesh& tm, VertexScalarMap m,
                                       const NamedParameters& np = parameters::default_values())
{
  typename Mesh_sequence_compression::internal::Diffusion_distance_for<TriangleMesh, NamedParameters>::type
    dd(tm, np);
  dd.diffusion_eccentricities(m);
}

} // namespace CGAL

#endif // CGAL_HEAT_KERNEL_DIFFUSION_DISTANCE_3_H
