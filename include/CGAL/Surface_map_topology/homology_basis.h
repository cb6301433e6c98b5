// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A system of 2g loops at a base vertex, computed by the tree-cotree decomposition (thesis
// 2.3.4, after Eppstein and Erickson-Whittlesey): a Dijkstra tree of shortest paths from the
// base vertex, a maximum dual spanning tree weighted by the length of the loop each edge
// closes, and one loop per remaining (bridge) edge. The loops form a homotopy basis, hence a
// homology basis (2.4.3), and the greedy weighting yields the shortest system of loops at the
// base vertex.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_HOMOLOGY_BASIS_H
#define CGAL_SURFACE_MAP_TOPOLOGY_HOMOLOGY_BASIS_H

#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/internal/Indexed_face_graph.h>
#include <CGAL/Surface_map_topology/parameters.h>
#include <CGAL/Surface_map_topology/topology.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <sstream>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// An integer 1-chain: pairs (edge index, coefficient), sorted by edge index, where the
/// coefficient counts traversals along the edge's reference halfedge (2e) minus traversals
/// against it. Edge indices are those of the package's indexed mesh (see `Homology_basis`).
using Integer_chain = std::vector<std::pair<int, long>>;

namespace internal {

/// The integer 1-chain of a closed walk given by compact halfedge indices.
inline Integer_chain chain_of_walk(const std::vector<int>& walk) {
  std::vector<std::pair<int, long>> terms;
  terms.reserve(walk.size());
  for(int h : walk) terms.emplace_back(Indexed_mesh::edge(h), (h & 1) ? -1 : 1);
  std::sort(terms.begin(), terms.end());
  Integer_chain chain;
  for(const auto& t : terms) {
    if(!chain.empty() && chain.back().first == t.first)
      chain.back().second += t.second;
    else
      chain.push_back(t);
  }
  chain.erase(std::remove_if(chain.begin(), chain.end(), [](const auto& t) { return t.second == 0; }), chain.end());
  return chain;
}

/// Shortest-path tree from `root` over the edges, by Dijkstra with edge lengths. Returns per
/// vertex the halfedge entering it from its parent (null at the root and unreachable vertices)
/// and the distances. Ties are broken by vertex index, so the tree is deterministic.
struct Shortest_path_tree {
  std::vector<int> parent_halfedge;
  std::vector<double> distance;
};

inline Shortest_path_tree shortest_path_tree(const Indexed_mesh& m, int root) {
  Shortest_path_tree t;
  t.parent_halfedge.assign(m.num_vertices(), Indexed_mesh::null);
  t.distance.assign(m.num_vertices(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  t.distance[root] = 0;
  queue.emplace(0.0, root);
  while(!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if(d > t.distance[v]) continue;
    const int start = m.out_halfedge[v];
    int h = start;
    do {
      const int w = m.target(h);
      const double dw = d + m.length(h);
      if(dw < t.distance[w]) {
        t.distance[w] = dw;
        t.parent_halfedge[w] = h;
        queue.emplace(dw, w);
      }
      h = m.cw_rotated(h);
    } while(h != start);
  }
  return t;
}

/// Halfedges from `root` down the tree to `v`.
inline std::vector<int> tree_path_from_root(const Indexed_mesh& m, const Shortest_path_tree& t, int v) {
  std::vector<int> path;
  for(int h = t.parent_halfedge[v]; h != Indexed_mesh::null; h = t.parent_halfedge[m.source(h)]) path.push_back(h);
  std::reverse(path.begin(), path.end());
  return path;
}

/// The bridge edges of the tree-cotree decomposition, sorted by the length of their loops.
inline std::vector<int> bridge_edges(const Indexed_mesh& m, const Shortest_path_tree& t,
                                     std::vector<double>& loop_length) {
  std::vector<char> in_tree(m.num_edges(), 0);
  for(int h : t.parent_halfedge)
    if(h != Indexed_mesh::null) in_tree[Indexed_mesh::edge(h)] = 1;
  loop_length.assign(m.num_edges(), 0.0);
  std::vector<int> candidates;
  for(int e = 0; e < m.num_edges(); ++e) {
    if(in_tree[e]) continue;
    const int h = Indexed_mesh::halfedge(e);
    loop_length[e] = t.distance[m.source(h)] + m.length(h) + t.distance[m.target(h)];
    candidates.push_back(e);
  }
  // Maximum dual spanning tree (Kruskal, longest loops first): the edges it leaves out close
  // the shortest loops that still cut the surface into a disk [EW05].
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](int a, int b) { return loop_length[a] > loop_length[b]; });
  std::vector<int> parent(m.num_faces());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<int> bridges;
  for(int e : candidates) {
    const int h = Indexed_mesh::halfedge(e);
    const int a = find_root(parent, m.face(h)), b = find_root(parent, m.face(Indexed_mesh::opposite(h)));
    if(a != b)
      parent[std::max(a, b)] = std::min(a, b);
    else
      bridges.push_back(e);
  }
  std::stable_sort(bridges.begin(), bridges.end(), [&](int a, int b) { return loop_length[a] < loop_length[b]; });
  return bridges;
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// A homology basis of a closed oriented surface: 2g loops at a common base vertex, each a
/// closed walk of halfedges that starts and ends at the base vertex (thesis 2.3.4, 2.4.3).
///
/// Indices: the basis keeps the package's indexed copy of the mesh (`indexed_mesh()`), whose
/// vertex indices are those of the vertex index map of the input and whose edges are numbered
/// canonically; `loop_halfedge_indices()` and `loop_chain()` refer to that numbering, and
/// `loop()` gives the same walk as the input mesh's own halfedge descriptors.
/// \tparam FaceGraph a model of `FaceListGraph` (faces may be polygons)
template <class FaceGraph>
class Homology_basis {
public:
  /// Halfedge descriptor of the input mesh.
  using halfedge_descriptor = typename boost::graph_traits<FaceGraph>::halfedge_descriptor;
  /// Vertex descriptor of the input mesh.
  using vertex_descriptor = typename boost::graph_traits<FaceGraph>::vertex_descriptor;

  /// Computes the basis; see `compute_homology_basis()`.
  /// \tparam NamedParameters a sequence of named parameters
  /// \param g the closed surface
  /// \param np optional named parameters, see `compute_homology_basis()`
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Homology_basis(const FaceGraph& g, const NamedParameters& np = parameters::default_values())
      : indexed_(g, false, np) {
    const internal::Indexed_mesh& m = indexed_.mesh();
    internal::require_closed_surface(m, "homology basis", "", false);
    base_ = internal::parameter_or(np, internal_np::base_vertex, first_used_vertex(m));
    if(base_ < 0 || base_ >= m.num_vertices() || m.is_isolated(base_)) {
      std::ostringstream s;
      s << "base vertex " << base_ << " is not a vertex of the surface (the mesh has " << m.num_vertices()
        << " vertices" << (base_ >= 0 && base_ < m.num_vertices() ? "; this one is isolated" : "") << ")";
      throw Invalid_input(s.str());
    }
    genus_ = internal::summarize(m).genus;
    build_loops(m);
  }

  /// Genus g of the surface.
  /// \return g
  int genus() const { return genus_; }
  /// Number of loops, 2g.
  /// \return 2g
  std::size_t size() const { return loops_.size(); }
  /// Index of the base vertex (in the vertex index map of the input).
  /// \return the base vertex index
  int base_vertex_index() const { return base_; }
  /// The base vertex as a descriptor of the input mesh.
  /// \return the base vertex descriptor
  vertex_descriptor base_vertex() const { return indexed_.vertex(base_); }

  /// Loop i as halfedges of the input mesh, starting at the base vertex.
  /// \param i a loop index, `i < size()`
  /// \return the halfedge descriptors of the closed walk
  std::vector<halfedge_descriptor> loop(std::size_t i) const {
    std::vector<halfedge_descriptor> result;
    for(int h : loops_[i]) result.push_back(indexed_.halfedge_of(h));
    return result;
  }
  /// Loop i as halfedge indices of `indexed_mesh()`, starting at the base vertex.
  /// \param i a loop index, `i < size()`
  /// \return the halfedge indices of the closed walk
  const std::vector<int>& loop_halfedge_indices(std::size_t i) const { return loops_[i]; }
  /// Loop i as an integer 1-chain over the edges of `indexed_mesh()`.
  /// \param i a loop index, `i < size()`
  /// \return the chain (one coefficient per edge)
  Integer_chain loop_chain(std::size_t i) const { return internal::chain_of_walk(loops_[i]); }
  /// Euclidean length of loop i (of its walk, stem included).
  /// \param i a loop index, `i < size()`
  /// \return the length
  double loop_length(std::size_t i) const { return lengths_[i]; }
  /// Index of the bridge edge that closes loop i (2.3.4).
  /// \param i a loop index, `i < size()`
  /// \return an edge index of `indexed_mesh()`
  int bridge_edge(std::size_t i) const { return bridges_[i]; }

  /// The package's indexed copy of the mesh the loops refer to.
  /// \return the indexed mesh
  const internal::Indexed_mesh& indexed_mesh() const { return indexed_.mesh(); }
  /// The indexed copy with the correspondence to the input's descriptors.
  /// \return the indexed face graph
  const internal::Indexed_face_graph<FaceGraph>& indexed_face_graph() const { return indexed_; }

private:
  static int first_used_vertex(const internal::Indexed_mesh& m) {
    for(int v = 0; v < m.num_vertices(); ++v)
      if(!m.is_isolated(v)) return v;
    return 0;
  }

  void build_loops(const internal::Indexed_mesh& m) {
    const internal::Shortest_path_tree tree = internal::shortest_path_tree(m, base_);
    std::vector<double> loop_length;
    bridges_ = internal::bridge_edges(m, tree, loop_length);
    if(static_cast<int>(bridges_.size()) != 2 * genus_) {
      std::ostringstream s;
      s << "tree-cotree decomposition found " << bridges_.size() << " bridge edges, expected 2g = " << 2 * genus_;
      throw Numerical_error(s.str()); // cannot happen on a closed connected surface
    }
    for(int e : bridges_) {
      const int h = internal::Indexed_mesh::halfedge(e);
      std::vector<int> walk = internal::tree_path_from_root(m, tree, m.source(h));
      walk.push_back(h);
      std::vector<int> back = internal::tree_path_from_root(m, tree, m.target(h));
      for(auto it = back.rbegin(); it != back.rend(); ++it) walk.push_back(internal::Indexed_mesh::opposite(*it));
      double length = 0;
      for(int g : walk) length += m.length(g);
      loops_.push_back(std::move(walk));
      lengths_.push_back(length);
    }
  }

  internal::Indexed_face_graph<FaceGraph> indexed_;
  int base_ = 0;
  int genus_ = 0;
  std::vector<std::vector<int>> loops_;
  std::vector<double> lengths_;
  std::vector<int> bridges_;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Computes a homology basis of the closed surface `g` by tree-cotree decomposition (2.3.4).
/// \tparam FaceGraph a model of `FaceListGraph` (faces may be polygons).
/// \param g the closed surface
/// \param np optional named parameters among those below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{base_vertex}
///     \cgalParamDescription{the vertex (index in the vertex index map) at which all loops start and end}
///     \cgalParamType{`int`}
///     \cgalParamDefault{the first non-isolated vertex}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of `g` (edge lengths choose the shortest loops, 2.3.4)}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<FaceGraph>::vertex_descriptor` as key type and a point type with `x()`, `y()`, `z()` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index in [0, `num_vertices(g)`) of each vertex of `g`, which vertex ids in inputs and results refer to}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<FaceGraph>::vertex_descriptor` as key type and `std::size_t` as value type}
///     \cgalParamDefault{an initialized vertex index map (the order of `vertices(g)`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \pre `g` is closed, connected and manifold (else `Invalid_mesh` is thrown).
/// Complexity: O(|E| log |E|) for the trees, plus the total length of the loops.
/// \return the basis
/// \tparam NamedParameters a sequence of named parameters
template <class FaceGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
Homology_basis<FaceGraph> compute_homology_basis(const FaceGraph& g,
                                                 const NamedParameters& np = parameters::default_values()) {
  return Homology_basis<FaceGraph>(g, np);
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_HOMOLOGY_BASIS_H
