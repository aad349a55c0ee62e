// Copyright (c) 2026 Mesh_sequence_compression contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_SEQUENCE_COMPRESSION_REEB_GRAPH_H
#define CGAL_MESH_SEQUENCE_COMPRESSION_REEB_GRAPH_H

#include <CGAL/Mesh_sequence_compression/internal/segmentation/reeb_graph_construction.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_sequence_compression {

/// \ingroup PkgMeshSequenceCompressionRef
///
/// The Reeb graph of the segmentation function \f$\mu\f$ over a triangle mesh, as built by
/// `CGAL::Reeb_graph_segmentation`: each node is a connected component of the preimage of
/// an interval of \f$\mu\f$ (intervals after merging, see the user manual), each edge joins
/// two nodes of adjacent intervals that touch, at the level \f$\mu_c\f$ separating them.
///
/// Every vertex lies in exactly one node. The graph of each mesh component is connected;
/// nodes of different components are never joined. Two nodes are joined when a triangle
/// spans the level between their intervals (their preimages meet there).
///
/// \tparam TriangleMesh the mesh type, whose `vertex_descriptor` the nodes hold
template <typename TriangleMesh>
class Reeb_graph
{
public:
  /// the vertex descriptor of the mesh
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;

  /// A node: a connected set of vertices whose \f$\mu\f$ lies in one interval.
  struct Node
  {
    /// the connected component of the mesh holding the node, in `[0, number_of_components)`
    std::size_t component;
    /// lower end of the node's interval of \f$\mu\f$
    double mu_min;
    /// upper end of the node's interval of \f$\mu\f$ (vertices have \f$\mu <\f$ `mu_max`, except in the top interval)
    double mu_max;
    /// the vertices of the node, by increasing vertex index; empty for a component of the
    /// preimage that no vertex falls in (a thin interval crossed by triangles only), kept so
    /// that the graph has the shape of the surface (a tree on a genus-0 surface)
    std::vector<vertex_descriptor> vertices;
  };

  /// An edge between two nodes of adjacent intervals.
  struct Edge
  {
    /// the node of the lower interval
    std::size_t lower;
    /// the node of the upper interval
    std::size_t upper;
    /// the level \f$\mu_c\f$ separating the two nodes (the bound between their intervals)
    double critical_value;
  };

  /// creates an empty graph.
  Reeb_graph() = default;

  /// the number of nodes
  std::size_t number_of_nodes() const { return nodes_.size(); }
  /// the number of edges
  std::size_t number_of_edges() const { return edges_.size(); }
  /// the node `i`
  const Node& node(std::size_t i) const { return nodes_[i]; }
  /// all nodes, ordered by mesh component, then interval, then smallest triangle index
  const std::vector<Node>& nodes() const { return nodes_; }
  /// all edges, ordered by `(lower, upper)`
  const std::vector<Edge>& edges() const { return edges_; }
  /// the node holding the vertex of index `i` (index in the vertex index map used to build the graph)
  std::size_t node_of_vertex_index(std::size_t i) const { return node_of_vertex_[i]; }
  /// the nodes adjacent to node `i`, increasing
  std::vector<std::size_t> neighbours(std::size_t i) const
  {
    std::vector<std::size_t> r;
    for(const Edge& e : edges_) {
      if(e.lower == i) r.push_back(e.upper);
      if(e.upper == i) r.push_back(e.lower);
    }
    std::sort(r.begin(), r.end());
    return r;
  }
  /// the number of intervals of \f$\mu\f$ before the merging of adjacent intervals with equal
  /// component counts, summed over the mesh components
  std::size_t number_of_initial_intervals() const { return initial_intervals_; }
  /// the number of intervals after merging, summed over the mesh components
  std::size_t number_of_merged_intervals() const { return merged_intervals_; }

  /// \cond SKIP_IN_MANUAL
  template <typename VertexOfIndex>
  Reeb_graph(const internal::Reeb_construction& rc, VertexOfIndex vertex_of_index)
    : node_of_vertex_(rc.node_of_vertex), initial_intervals_(rc.initial_intervals), merged_intervals_(rc.merged_intervals)
  {
    for(const auto& n : rc.nodes) {
      Node node{n.component, n.mu_min, n.mu_max, {}};
      node.vertices.reserve(n.vertices.size());
      for(std::size_t v : n.vertices) node.vertices.push_back(vertex_of_index(v));
      nodes_.push_back(std::move(node));
    }
    for(std::size_t e = 0; e < rc.edges.size(); ++e)
      edges_.push_back({rc.edges[e].lower, rc.edges[e].upper, rc.edges[e].critical_value});
  }
  /// \endcond

private:
  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
  std::vector<std::size_t> node_of_vertex_;
  std::size_t initial_intervals_ = 0, merged_intervals_ = 0;
};

} // namespace Mesh_sequence_compression
} // namespace CGAL

#endif // CGAL_MESH_SEQUENCE_COMPRESSION_REEB_GRAPH_H
