// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Homology-constrained shortest paths (thesis 5.5.4): the shortest edge path between two
// vertices, or the shortest loop through a vertex, in a prescribed homology class h in Z^{2g}
// of a homology basis. The search runs Dijkstra (A* with an admissible heuristic) on the
// covering graph V x Z^{2g}: every halfedge is lifted with the vector of its values under the
// 2g integer cocycles a^i dual to the basis (cohomology_basis.h), so that the lattice offset
// reached by a closed walk c is exactly its class, h_i = sum_{c} a^i (2.5.3). The cover is
// explored lazily through a hash map keyed by (vertex, offset); offsets are confined to a box
// around the target, and the result says whether that bound could have hidden a shorter path.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_HOMOLOGY_CONSTRAINED_PATHS_H
#define CGAL_SURFACE_MAP_TOPOLOGY_HOMOLOGY_CONSTRAINED_PATHS_H

#include <CGAL/Surface_map_topology/cohomology_basis.h>
#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/homology_basis.h>
#include <CGAL/Surface_map_topology/integer_matrix.h>
#include <CGAL/Surface_map_topology/internal/Indexed_mesh.h>
#include <CGAL/Surface_map_topology/parameters.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <sstream>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// Options of `Homology_constrained_path_finder`.
struct Homology_constrained_path_options {
  /// If non-negative, lattice offsets are confined to the box spanned by 0 and the target
  /// offset, widened by `max_offset` in every coordinate. The box makes the search smaller;
  /// whether it could have excluded a shorter path is reported in
  /// `Homology_constrained_path::certified`. Negative (the default): no box. The search is then
  /// exact and finite anyway, since A* only creates states whose lower bound is below the
  /// optimal length.
  long max_offset = -1;
  /// Largest number of states (vertex, offset) the search may create before it gives up.
  std::size_t max_states = 20000000;
  /// Optional length of every edge (indexed like the edges of the basis' indexed mesh); empty
  /// means Euclidean lengths. Lengths must be finite and non-negative.
  std::vector<double> edge_lengths;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Result of a homology-constrained shortest path search.
struct Homology_constrained_path {
  /// Whether a path was found (false only when `max_states` was reached).
  bool found = false;
  /// The path as halfedge indices of the basis' indexed mesh, from `source` to `target`
  /// (empty for the trivial loop of class 0).
  std::vector<int> halfedges;
  /// Its vertices: `source`, then the target of every halfedge.
  std::vector<int> vertices;
  /// \var target
  /// The last vertex (equal to `source` for loops).

  /// The first vertex (index in the basis' indexed mesh).
  int source = -1, target = -1;
  /// Length of the path under the edge lengths used.
  double length = 0;
  /// The class the path achieves: for a loop its homology class; for a path from u to w the
  /// class of the loop path * reference^{-1}. Equal to the requested class when `found`.
  Integer_vector homology_class;
  /// Whether the returned path is proven shortest in its class over all walks, not only over
  /// those whose lifts stay within the offset box: true when no pruned state had a lower bound
  /// below the found length.
  bool certified = false;
  /// \var expanded
  /// States expanded by the search.

  /// \var pruned
  /// States refused by the offset box.

  /// Search statistics: states created, states expanded, states refused by the offset box.
  std::size_t states = 0, expanded = 0, pruned = 0;
  /// The offset bound used, -1 for none (see `Homology_constrained_path_options::max_offset`).
  long max_offset = 0;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Shortest paths and loops in prescribed homology classes on a closed surface, with respect to
/// a `Homology_basis` (thesis 5.5.4). Classes are integer coefficient vectors h in Z^{2g}:
/// h stands for the class [sum_i h_i b_i] of the basis loops b_i.
///
/// A path from u to w (u != w) has no homology class by itself; its class is that of the loop
/// "path followed by the reverse of a reference path from u to w". The reference path is the
/// shortest unconstrained edge path from u to w (deterministic ties), or one given by the user.
/// \tparam FaceGraph the mesh type of the `Homology_basis`
template <class FaceGraph>
class Homology_constrained_path_finder {
public:
  /// Prepares the cocycles dual to `basis` (exact integers, `combinatorial_cohomology_basis()`)
  /// and the edge lengths.
  /// \param basis a homology basis of the surface; it must outlive the finder
  /// \param options offset bound, state limit and optional edge lengths
  explicit Homology_constrained_path_finder(const Homology_basis<FaceGraph>& basis,
                                            const Homology_constrained_path_options& options = {})
      : basis_(&basis), options_(options), genus2_(static_cast<int>(basis.size())) {
    const internal::Indexed_mesh& m = mesh();
    const Integer_cochains a = combinatorial_cohomology_basis(basis);
    cocycle_.assign(static_cast<std::size_t>(m.num_edges()) * genus2_, 0);
    for(int e = 0; e < m.num_edges(); ++e)
      for(int i = 0; i < genus2_; ++i) {
        if(a(e, i) > std::numeric_limits<int>::max() || a(e, i) < std::numeric_limits<int>::min())
          throw Numerical_error("cocycle value does not fit into 32 bits");
        cocycle_[static_cast<std::size_t>(e) * genus2_ + i] = static_cast<int>(a(e, i));
      }
    if(options_.edge_lengths.empty()) {
      length_.resize(m.num_edges());
      for(int e = 0; e < m.num_edges(); ++e) length_[e] = m.length(internal::Indexed_mesh::halfedge(e));
    } else {
      if(static_cast<int>(options_.edge_lengths.size()) != m.num_edges()) {
        std::ostringstream s;
        s << "homology-constrained paths: " << options_.edge_lengths.size() << " edge lengths given, the mesh has "
          << m.num_edges() << " edges";
        throw Invalid_input(s.str());
      }
      for(std::size_t e = 0; e < options_.edge_lengths.size(); ++e)
        if(!(options_.edge_lengths[e] >= 0) || !std::isfinite(options_.edge_lengths[e])) {
          std::ostringstream s;
          s << "homology-constrained paths: length of edge " << e << " is " << options_.edge_lengths[e]
            << " (expected finite and non-negative)";
          throw Invalid_input(s.str());
        }
      length_ = options_.edge_lengths;
    }
  }

  /// The indexed mesh the halfedge and vertex indices refer to.
  /// \return the indexed mesh of the basis
  const internal::Indexed_mesh& mesh() const { return basis_->indexed_mesh(); }
  /// The basis the classes refer to.
  /// \return the basis
  const Homology_basis<FaceGraph>& basis() const { return *basis_; }
  /// Length of the edge of halfedge h under the lengths in use.
  /// \param h a halfedge index of `mesh()`
  /// \return the length of its edge
  double edge_length(int h) const { return length_[internal::Indexed_mesh::edge(h)]; }

  /// The lattice offset of a walk: sum over its halfedges of the cocycle values. For a closed
  /// walk this is its homology class in the basis (2.5.3).
  /// \param walk halfedge indices of `mesh()`
  /// \return the 2g integer offset
  Integer_vector offset_of(const std::vector<int>& walk) const {
    Integer_vector h = Integer_vector::Zero(genus2_);
    for(int g : walk) {
      check_halfedge(g);
      for(int i = 0; i < genus2_; ++i) h(i) += step(g, i);
    }
    return h;
  }

  /// The shortest unconstrained edge path from `from` to `to` (the default reference path).
  /// \param from first vertex
  /// \param to last vertex
  /// \return the halfedge indices of the path, from `from` to `to`
  std::vector<int> shortest_path(int from, int to) const {
    check_vertex(from, "from");
    check_vertex(to, "to");
    const internal::Indexed_mesh& m = mesh();
    std::vector<double> d(m.num_vertices(), std::numeric_limits<double>::infinity());
    std::vector<int> parent(m.num_vertices(), internal::Indexed_mesh::null);
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> q;
    d[from] = 0;
    q.emplace(0.0, from);
    while(!q.empty()) {
      const auto [dv, v] = q.top();
      q.pop();
      if(dv > d[v]) continue;
      if(v == to) break;
      const int start = m.out_halfedge[v];
      int h = start;
      do {
        const int w = m.target(h);
        const double dw = dv + edge_length(h);
        if(dw < d[w]) {
          d[w] = dw;
          parent[w] = h;
          q.emplace(dw, w);
        }
        h = m.cw_rotated(h);
      } while(h != start);
    }
    std::vector<int> path;
    for(int v = to; v != from; v = m.source(parent[v])) path.push_back(parent[v]);
    std::reverse(path.begin(), path.end());
    return path;
  }

  /// Shortest loop through `v` in class `h` (h = 0 gives the empty loop).
  /// \param v the vertex the loop starts and ends at
  /// \param h the class, 2g coefficients in the basis
  /// \return the loop, with its certificate and statistics
  Homology_constrained_path shortest_loop(int v, const Integer_vector& h) const { return search(v, v, h, {}); }

  /// Shortest path from `from` to `to` whose class relative to the default reference path
  /// (`shortest_path(from, to)`) is `h`.
  /// \param from first vertex
  /// \param to last vertex
  /// \param h the class of path * reference^{-1}
  /// \return the path, with its certificate and statistics
  Homology_constrained_path shortest_path(int from, int to, const Integer_vector& h) const {
    return search(from, to, h, from == to ? std::vector<int>() : shortest_path(from, to));
  }

  /// Shortest path from `from` to `to` whose class relative to the given reference path is `h`.
  /// \param from first vertex
  /// \param to last vertex
  /// \param h the class of path * reference^{-1}
  /// \param reference a walk from `from` to `to` (halfedge indices of `mesh()`)
  /// \return the path, with its certificate and statistics
  Homology_constrained_path shortest_path(int from, int to, const Integer_vector& h,
                                          const std::vector<int>& reference) const {
    check_vertex(from, "from");
    check_vertex(to, "to");
    const internal::Indexed_mesh& m = mesh();
    int at = from;
    for(std::size_t i = 0; i < reference.size(); ++i) {
      check_halfedge(reference[i]);
      if(m.source(reference[i]) != at) {
        std::ostringstream s;
        s << "reference path: halfedge " << i << " starts at vertex " << m.source(reference[i]) << ", expected " << at;
        throw Invalid_input(s.str());
      }
      at = m.target(reference[i]);
    }
    if(at != to) {
      std::ostringstream s;
      s << "reference path ends at vertex " << at << ", expected " << to;
      throw Invalid_input(s.str());
    }
    return search(from, to, h, reference);
  }

private:
  int step(int h, int i) const {
    const int v = cocycle_[static_cast<std::size_t>(internal::Indexed_mesh::edge(h)) * genus2_ + i];
    return (h & 1) ? -v : v;
  }

  void check_vertex(int v, const char* what) const {
    const internal::Indexed_mesh& m = mesh();
    if(v < 0 || v >= m.num_vertices() || m.is_isolated(v)) {
      std::ostringstream s;
      s << "homology-constrained paths: " << what << " vertex " << v << " is not a vertex of the surface (it has "
        << m.num_vertices() << " vertices" << (v >= 0 && v < m.num_vertices() ? "; this one is isolated" : "") << ")";
      throw Invalid_input(s.str());
    }
  }
  void check_halfedge(int h) const {
    if(h < 0 || h >= mesh().num_halfedges()) {
      std::ostringstream s;
      s << "halfedge index " << h << " is not a halfedge of the mesh (" << mesh().num_halfedges() << " halfedges)";
      throw Invalid_input(s.str());
    }
  }

  // A state of the cover: a vertex and a lattice offset, stored flat as [v, o_1, ..., o_2g].
  struct Key_hash {
    std::size_t operator()(const std::vector<int>& k) const {
      std::uint64_t x = 1469598103934665603ull;
      for(int c : k) x = (x ^ static_cast<std::uint32_t>(c)) * 1099511628211ull;
      return static_cast<std::size_t>(x ^ (x >> 29));
    }
  };

  // Unconstrained distances to `to`: an admissible and consistent A* heuristic (any walk in
  // the cover projects to a walk on the surface that is at least this long).
  std::vector<double> distances_to(int to) const {
    const internal::Indexed_mesh& m = mesh();
    std::vector<double> d(m.num_vertices(), std::numeric_limits<double>::infinity());
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> q;
    d[to] = 0;
    q.emplace(0.0, to);
    while(!q.empty()) {
      const auto [dv, v] = q.top();
      q.pop();
      if(dv > d[v]) continue;
      const int start = m.out_halfedge[v];
      int h = start;
      do {
        const int w = m.target(h);
        const double dw = dv + edge_length(h);
        if(dw < d[w]) {
          d[w] = dw;
          q.emplace(dw, w);
        }
        h = m.cw_rotated(h);
      } while(h != start);
    }
    return d;
  }

  Homology_constrained_path search(int from, int to, const Integer_vector& h, const std::vector<int>& reference) const {
    check_vertex(from, "from");
    check_vertex(to, "to");
    if(h.size() != genus2_) {
      std::ostringstream s;
      s << "homology class has " << h.size() << " coefficients, expected 2g = " << genus2_;
      throw Invalid_input(s.str());
    }
    const internal::Indexed_mesh& m = mesh();
    Homology_constrained_path result;
    result.source = from;
    result.target = to;
    // Target offset: the lift of path must end at h + offset(reference), since the class of
    // path * reference^{-1} is offset(path) - offset(reference).
    const Integer_vector ref = offset_of(reference);
    const Integer_vector goal = h + ref;
    const long bound = options_.max_offset;
    result.max_offset = bound < 0 ? -1 : bound;
    auto inside = [&](const int* o) {
      if(bound < 0) return true;
      for(int i = 0; i < genus2_; ++i) {
        const long lo = std::min<long>(0, goal(i)) - bound, hi = std::max<long>(0, goal(i)) + bound;
        if(o[i] < lo || o[i] > hi) return false;
      }
      return true;
    };
    const std::vector<double> heuristic = distances_to(to);

    const int stride = genus2_ + 1;
    std::vector<int> keys;           // flat states
    std::vector<double> dist;        // best known length per state
    std::vector<int> parent_state;   // per state
    std::vector<int> parent_halfedge;
    std::vector<char> closed;        // expanded already
    std::unordered_map<std::vector<int>, int, Key_hash> index;
    std::vector<int> key(stride);
    auto state_of = [&](const std::vector<int>& k, bool& created) {
      auto [it, inserted] = index.emplace(k, static_cast<int>(dist.size()));
      created = inserted;
      if(inserted) {
        keys.insert(keys.end(), k.begin(), k.end());
        closed.push_back(0);
        dist.push_back(std::numeric_limits<double>::infinity());
        parent_state.push_back(-1);
        parent_halfedge.push_back(internal::Indexed_mesh::null);
      }
      return it->second;
    };
    std::vector<int> goal_key(stride);
    goal_key[0] = to;
    for(int i = 0; i < genus2_; ++i) goal_key[1 + i] = static_cast<int>(goal(i));

    using Entry = std::pair<double, int>; // (lower bound f = g + heuristic, state)
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> q;
    key.assign(stride, 0);
    key[0] = from;
    bool created = false;
    const int start = state_of(key, created);
    dist[start] = 0;
    q.emplace(heuristic[from], start);
    double pruned_bound = std::numeric_limits<double>::infinity();
    int reached = -1;
    while(!q.empty()) {
      const int s = q.top().second;
      q.pop();
      if(closed[s]) continue; // stale entry
      closed[s] = 1;
      const int v = keys[static_cast<std::size_t>(s) * stride];
      const double g = dist[s];
      if(std::equal(goal_key.begin(), goal_key.end(), keys.begin() + static_cast<std::ptrdiff_t>(s) * stride)) {
        reached = s;
        break;
      }
      ++result.expanded;
      const int first = m.out_halfedge[v];
      int hh = first;
      do {
        const int w = m.target(hh);
        key[0] = w;
        for(int i = 0; i < genus2_; ++i) key[1 + i] = keys[static_cast<std::size_t>(s) * stride + 1 + i] + step(hh, i);
        const double gw = g + edge_length(hh);
        if(!inside(key.data() + 1)) {
          ++result.pruned;
          pruned_bound = std::min(pruned_bound, gw + heuristic[w]);
        } else if(index.size() >= options_.max_states && index.find(key) == index.end()) {
          result.states = index.size();
          return result; // not found: state limit
        } else {
          const int t = state_of(key, created);
          if(!closed[t] && gw < dist[t]) {
            dist[t] = gw;
            parent_state[t] = s;
            parent_halfedge[t] = hh;
            q.emplace(gw + heuristic[w], t);
          }
        }
        hh = m.cw_rotated(hh);
      } while(hh != first);
    }
    result.states = index.size();
    if(reached < 0) return result; // the box holds no walk to the goal
    result.found = true;
    result.length = dist[reached];
    for(int s = reached; parent_state[s] >= 0; s = parent_state[s]) result.halfedges.push_back(parent_halfedge[s]);
    std::reverse(result.halfedges.begin(), result.halfedges.end());
    result.vertices.push_back(from);
    for(int g : result.halfedges) result.vertices.push_back(m.target(g));
    result.homology_class = offset_of(result.halfedges) - ref;
    // With a consistent heuristic every pruned walk is at least pruned_bound long.
    result.certified = pruned_bound >= result.length;
    return result;
  }

  const Homology_basis<FaceGraph>* basis_;
  Homology_constrained_path_options options_;
  int genus2_;
  std::vector<int> cocycle_; // |E| x 2g, row-major
  std::vector<double> length_;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Shortest loop through vertex `v` in the homology class `h` of `basis` (thesis 5.5.4).
/// \param basis the homology basis the class refers to
/// \param v the vertex (index in the basis' indexed mesh)
/// \param h 2g integer coefficients
/// \param options offset bound, state limit, edge lengths
/// \tparam FaceGraph the mesh type of the basis
/// \return the loop, with its certificate and statistics
/// Complexity: at most `options.max_states` states (vertex, lattice offset) are created, each
/// expanded once with its vertex degree.
template <class FaceGraph>
Homology_constrained_path shortest_loop_in_homology_class(const Homology_basis<FaceGraph>& basis, int v,
                                                          const Integer_vector& h,
                                                          const Homology_constrained_path_options& options = {}) {
  return Homology_constrained_path_finder<FaceGraph>(basis, options).shortest_loop(v, h);
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Shortest path from `from` to `to` whose class relative to the shortest unconstrained path
/// from `from` to `to` is `h` (thesis 5.5.4).
/// \param basis the homology basis the class refers to
/// \param from first vertex
/// \param to last vertex
/// \param h 2g integer coefficients
/// \param options offset bound, state limit, edge lengths
/// \tparam FaceGraph the mesh type of the basis
/// \return the path, with its certificate and statistics
/// Complexity: as `shortest_loop_in_homology_class()`, plus one Dijkstra search for the reference
///   path.
template <class FaceGraph>
Homology_constrained_path shortest_path_in_homology_class(const Homology_basis<FaceGraph>& basis, int from, int to,
                                                          const Integer_vector& h,
                                                          const Homology_constrained_path_options& options = {}) {
  return Homology_constrained_path_finder<FaceGraph>(basis, options).shortest_path(from, to, h);
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_HOMOLOGY_CONSTRAINED_PATHS_H
