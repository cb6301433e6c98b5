// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Constrained shortest paths of thesis 4.3.4: A* over target vertices and edge midpoints that
// neither crosses nor touches the embedded paths and landmarks, and leaves and enters the
// landmarks in the sectors prescribed by the layout's rotation system. Pluggable metric:
// Euclidean segment length (default) or Praun's vertex-repulsive harmonic metric.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_SHORTEST_PATHS_H
#define CGAL_SURFACE_MAP_TOPOLOGY_SHORTEST_PATHS_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/parameters.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// Which points of the refined target a traced path may pass through (thesis 4.3.4).
enum class Path_model {
  /// The thesis model: the vertices and the midpoints of all edges of the current, refined
  /// mesh. Edges created by earlier insertions (halves of split edges, edges to the apexes)
  /// carry midpoints too, so later paths may cross a triangle at finer positions than any
  /// node of an earlier state: candidate lengths can shrink under refinement and the lower
  /// bound c(M) + sum of candidates (4.4.3) is not a proven bound.
  refined_midpoints,
  /// Only the original target vertices and the midpoints of edges of the original target
  /// that are not split. Every vertex created by a split lies on an embedded path (it is
  /// blocked), and every arc between two usable nodes lies in one original triangle with the
  /// same length in every state, so the search graph of a state is a subgraph of the graph of
  /// any earlier state on its branch: candidate lengths never decrease and the bound of 4.4.3
  /// is a valid lower bound for every completion (see the branch-and-bound manual page).
  original_midpoints
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Name of a path model ("refined" or "original"), as used by the tools.
/// \param m a path model
/// \return "refined" or "original"
/// Complexity: constant.
inline const char* path_model_name(Path_model m) {
  return m == Path_model::original_midpoints ? "original" : "refined";
}

/// \ingroup PkgSurfaceMapTopologyRef
/// A path traced for a layout edge in a given embedding state, not yet inserted.
/// `nodes` uses the `Path_node` encoding (vertices and edge midpoints of the current mesh).
struct Traced_path {
  /// Whether a valid path exists (false: the edge is blocked in this state, a dead end).
  bool found = false;
  /// The nodes from the landmark of the edge's source to that of its target (empty if not found).
  std::vector<int> nodes;
  double cost = std::numeric_limits<double>::infinity();    ///< accumulated metric cost
  double length = std::numeric_limits<double>::infinity();  ///< Euclidean length
  /// Cost of the shortest path in the search graph (the first search, before faces used twice
  /// were banned): a lower bound of the cost of every valid path of the edge in this state.
  /// Equals `cost` unless a retry was needed; finite while `found` is false when the retries
  /// were exhausted although the graph has a path (`unrealizable`).
  double graph_cost = std::numeric_limits<double>::infinity();
  /// No inserted path was found although the search graph connects the landmarks (every
  /// retry used a target face twice): not a proven dead end.
  bool unrealizable = false;
  /// The first search stopped at the cost cap given to `Embedding_path_search::find()`
  /// (`found` is false): every path of the edge costs at least `graph_cost` (>= the cap), and
  /// nothing else is known, neither the path nor whether the edge is blocked.
  bool capped = false;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Path metric. The cost of a segment between nodes p and q is |p - q| (w(p) + w(q)) / 2,
/// accumulated along the path. Geodesic: w = 1. Vertex-repulsive (Praun et al. 2001):
/// w = 1 + strength * r, where for the edge (s, t) being traced r = 1 - u_s - u_t and u_l is
/// the discrete harmonic function equal to 1 at landmark l and 0 at all other landmarks
/// (so r is near 1 close to any other landmark and near 0 between s and t). Weights are >= 1,
/// so the Euclidean distance to the goal is an admissible, consistent A* heuristic for both.
class Path_metric {
public:
  Path_metric() = default;
  /// The geodesic metric (every vertex weight 1), the same as a default-constructed one.
  /// \return the geodesic metric
  static Path_metric geodesic() { return Path_metric(); }

  /// Harmonic fields on the unrefined target, one per layout vertex (uniform graph Laplacian
  /// with Dirichlet conditions at the landmarks: robust and satisfying the maximum principle).
  /// \param M the embedding whose layout vertices and landmarks define the fields
  /// \param strength how much a vertex near other landmarks costs: weights are in [1, 1 + strength]
  /// \return the metric (its fields are shared by copies)
  /// Throws `Numerical_error` if the Laplacian cannot be factorized.
  /// Complexity: one sparse Cholesky factorization of the target's graph Laplacian and L solves.
  static Path_metric vertex_repulsive(const Layout_embedding& M, double strength = 4.0) {
    using Mesh = internal::layout::Halfedge_mesh;
    const Mesh& T = M.original_target();
    const int nv = T.number_of_vertices();
    const int nl = M.number_of_layout_vertices();
    std::vector<int> idx(nv, -1);
    int ni = 0;
    for(int v = 0; v < nv; ++v)
      if(M.landmark_of_vertex(v) < 0) idx[v] = ni++;
    auto fields = std::make_shared<std::vector<std::vector<double>>>(nl, std::vector<double>(nv, 0.0));
    for(int l = 0; l < nl; ++l) (*fields)[l][M.landmark(l)] = 1.0;
    if(ni > 0) {
      std::vector<Eigen::Triplet<double>> trip;
      Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(ni, nl);
      for(int v = 0; v < nv; ++v) {
        if(idx[v] < 0) continue;
        const int h0 = T.vertex_out[v];
        int h = h0, deg = 0;
        do {
          const int w = T.to[h];
          ++deg;
          if(idx[w] >= 0) trip.emplace_back(idx[v], idx[w], -1.0);
          else rhs(idx[v], M.landmark_of_vertex(w)) += 1.0;
          h = T.ccw(h);
        } while(h != h0);
        trip.emplace_back(idx[v], idx[v], static_cast<double>(deg));
      }
      Eigen::SparseMatrix<double> A(ni, ni);
      A.setFromTriplets(trip.begin(), trip.end());
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
      if(solver.info() != Eigen::Success) throw Numerical_error("vertex-repulsive metric: Laplacian factorization failed");
      Eigen::MatrixXd X = solver.solve(rhs);
      for(int v = 0; v < nv; ++v)
        if(idx[v] >= 0)
          for(int l = 0; l < nl; ++l) (*fields)[l][v] = X(idx[v], l);
    }
    Path_metric m;
    m.strength_ = strength;
    m.fields_ = fields;
    return m;
  }

  /// \return whether this is the geodesic metric (no repulsive fields)
  bool is_geodesic() const { return !fields_; }
  /// \return the strength of the repulsion (0 for the geodesic metric)
  double strength() const { return strength_; }

  /// Per-vertex weights of the current (refined) mesh for tracing layout edge `e`.
  /// \param M the embedding state (its refined mesh gets the weights)
  /// \param e the layout edge to trace
  /// \param w resized to the vertex count of `M.mesh()` and filled with weights in [1, 1 + strength()]
  /// \pre `!is_geodesic()` (the geodesic metric has no fields)
  void weights(const Layout_embedding& M, int e, std::vector<double>& w) const {
    const auto& mesh = M.mesh();
    const int nv = mesh.number_of_vertices();
    const int n0 = mesh.original_vertices;
    const auto& us = (*fields_)[M.layout().edge_source(e)];
    const auto& ut = (*fields_)[M.layout().edge_target(e)];
    std::vector<double> r(nv);
    for(int v = 0; v < n0; ++v) r[v] = std::min(1.0, std::max(0.0, 1.0 - us[v] - ut[v]));
    // Refined vertices: averages of their split edge's ends (parents have smaller indices).
    for(int v = n0; v < nv; ++v) r[v] = 0.5 * (r[mesh.parent_a[v - n0]] + r[mesh.parent_b[v - n0]]);
    w.resize(nv);
    for(int v = 0; v < nv; ++v) w[v] = 1.0 + strength_ * r[v];
  }

private:
  double strength_ = 0;
  std::shared_ptr<const std::vector<std::vector<double>>> fields_;
};

namespace internal {
namespace layout {

/// Dijkstra distances from target vertex `source` in the search graph of the empty embedding
/// under `Path_model::original_midpoints` (index v < V: vertex, V + e: midpoint of edge e),
/// restricted to the arcs inside faces f with `face_ok(f)` and along edges with such a face
/// (`face_ok` is also asked for -1, the outside of a boundary edge).
/// \tparam Face_ok a predicate on face indices
/// \param T the original target
/// \param source a vertex of `T`
/// \param face_ok which faces the arcs may use
/// \param penalties null, or per node (same index) a cost >= 0 added for entering it (the
/// node prices of the combined ascent, `rotation_ascent()`)
/// \return the distances (infinite where unreachable)
template <class Face_ok>
std::vector<double> original_graph_distances(const Halfedge_mesh& T, int source, const Face_ok& face_ok,
                                             const std::vector<double>* penalties = nullptr) {
  using Mesh = Halfedge_mesh;
  const int n0 = T.number_of_vertices(), e0 = T.number_of_edges();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(static_cast<std::size_t>(n0 + e0), inf);
  auto pos = [&](int n) { return n < n0 ? T.point[n] : T.midpoint(n - n0); };
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  d[source] = 0;
  q.emplace(0.0, source);
  auto relax = [&](int u, double du, const internal::layout::Vec3& pu, int v) {
    double dv = du + internal::layout::vdist(pu, pos(v));
    if(penalties) dv += (*penalties)[v];
    if(dv < d[v]) { d[v] = dv; q.emplace(dv, v); }
  };
  while(!q.empty()) {
    const Item it = q.top();
    q.pop();
    const int u = it.second;
    if(it.first > d[u]) continue;
    const internal::layout::Vec3 pu = pos(u);
    if(u < n0) {
      // Along edges, and across each incident face to the opposite midpoint.
      const int h0 = T.vertex_out[u];
      int h = h0;
      do {
        if(face_ok(T.face[h]) || face_ok(T.face[h ^ 1])) relax(u, it.first, pu, T.to[h]);
        if(T.face[h] >= 0 && face_ok(T.face[h]) && !T.is_boundary_edge(Mesh::edge(T.next[h]))) relax(u, it.first, pu, n0 + Mesh::edge(T.next[h]));
        h = T.ccw(h);
      } while(h != h0);
    } else {
      // Into both faces of the edge: the apex and the two other midpoints.
      const int e = u - n0;
      for(int side = 0; side < 2; ++side) {
        const int k = 2 * e + side;
        if(T.face[k] < 0 || !face_ok(T.face[k])) continue;
        const int kn = T.next[k], kp = T.next[kn];
        relax(u, it.first, pu, T.to[kn]);
        if(!T.is_boundary_edge(Mesh::edge(kn))) relax(u, it.first, pu, n0 + Mesh::edge(kn));
        if(!T.is_boundary_edge(Mesh::edge(kp))) relax(u, it.first, pu, n0 + Mesh::edge(kp));
      }
    }
  }
  return d;
}

} // namespace layout
} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Distances to the landmarks in the search graph of the empty embedding under
/// `Path_model::original_midpoints` (all original vertices and edge midpoints, no blocking), an
/// A* heuristic for the searches of that model. Every later state's graph is a subgraph with
/// the same arc lengths, and path costs are at least Euclidean lengths (metric weights >= 1),
/// so the distance to the goal there is an admissible and consistent heuristic for every
/// state: the searches stay exact and settle far fewer nodes than with the straight-line
/// distance (issue 7, speed).
class Landmark_distances {
public:
  Landmark_distances() = default;

  /// Dijkstra from each landmark over the original target of `M`; `which[l]` false skips
  /// layout vertex `l` (its row stays empty and the searches fall back to straight lines).
  /// Complexity: O(L (V + E) log(V + E)) for L landmarks.
  /// \param M an embedding whose original target and landmarks are used (its paths are ignored)
  /// \param which per layout vertex, whether to compute its row (empty: all)
  Landmark_distances(const Layout_embedding& M, const std::vector<char>& which) : target_(M.original_target_ptr()) {
    const auto& T = *target_;
    rows_.resize(M.number_of_layout_vertices());
    for(int l = 0; l < M.number_of_layout_vertices(); ++l)
      if(which.empty() || which[l]) rows_[l] = dijkstra(T, M.landmark(l));
    arc_lengths(T);
  }

  /// Lengths of the arcs of the empty embedding's graph, by original element: `edge[e]`
  /// between the ends of edge e, `face[h]` from the source of h across its face to the midpoint
  /// of `next[h]`, `mid[h]` between the midpoints of h and `next[h]` (0 for boundary
  /// halfedges). Every arc of a later state's graph in `Path_model::original_midpoints` is
  /// one of them with the same length, computed here from the same points in the same way
  /// (|a - b| is symmetric in floating point), so searches may read them instead of
  /// recomputing them: identical distances, no square roots.
  struct Arc_lengths {
    std::vector<double> edge;  ///< per original edge
    std::vector<double> face;  ///< per original halfedge
    std::vector<double> mid;   ///< per original halfedge
  };
  /// The arc lengths of the original target (see `Arc_lengths`).
  /// \return the table
  const Arc_lengths& arcs() const { return arcs_; }

  /// Whether the table was built for this (original) target.
  /// \param M an embedding
  /// \return whether `M` has the same (shared) original target
  bool matches(const Layout_embedding& M) const { return target_ && target_ == M.original_target_ptr(); }
  /// Distances of layout vertex `l` (index v < V: vertex, V + e: midpoint of edge e), or null.
  /// \param l a layout vertex
  /// \return its row, or null if it was skipped
  const std::vector<double>* row(int l) const { return rows_[l].empty() ? nullptr : &rows_[l]; }
  /// Bytes held.
  /// \return the bytes of the stored rows
  std::size_t bytes() const {
    std::size_t b = (arcs_.edge.capacity() + arcs_.face.capacity() + arcs_.mid.capacity()) * sizeof(double);
    for(const auto& r : rows_) b += r.capacity() * sizeof(double);
    return b;
  }

private:
  using Mesh = internal::layout::Halfedge_mesh;

  void arc_lengths(const Mesh& T) {
    const int nh = T.number_of_halfedges();
    arcs_.edge.resize(T.number_of_edges());
    arcs_.face.assign(nh, 0.0);
    arcs_.mid.assign(nh, 0.0);
    for(int e = 0; e < T.number_of_edges(); ++e) arcs_.edge[e] = internal::layout::vdist(T.point[T.to[2 * e + 1]], T.point[T.to[2 * e]]);
    for(int h = 0; h < nh; ++h) {
      if(T.face[h] < 0) continue;
      const int g = T.next[h];
      arcs_.face[h] = internal::layout::vdist(T.point[T.from(h)], T.midpoint(Mesh::edge(g)));
      arcs_.mid[h] = internal::layout::vdist(T.midpoint(Mesh::edge(h)), T.midpoint(Mesh::edge(g)));
    }
  }

  static std::vector<double> dijkstra(const Mesh& T, int source) {
    std::vector<double> d = internal::layout::original_graph_distances(T, source, [](int) { return true; });
    // A margin far above the rounding of these sums keeps the heuristic strictly consistent.
    for(double& x : d) x *= 1.0 - 1e-9;
    return d;
  }

  std::shared_ptr<const Mesh> target_;
  std::vector<std::vector<double>> rows_;
  Arc_lengths arcs_;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Reusable searcher (scratch arrays are reset by stamps, not cleared): one per thread.
/// `find()` computes p(M, e) of thesis 4.3.2: the shortest valid extension of `M` by layout
/// edge `e`, or `found == false` when the edge is blocked (a dead end).
///
namespace internal {
namespace layout {

/// Hint to load the cache line of `p` (a no-op where the compiler has no builtin for it).
inline void prefetch(const void* p) {
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

/// Min-heap of (key, node) pairs, ordered lexicographically, 4-ary (half the depth of a binary
/// heap: the searches spend most of their time popping). Any exact min-heap pops the same
/// sequence when the pairs are distinct, which they are in the searches (a node is pushed again
/// only with a smaller key), so replacing `std::priority_queue` changes no result. Kept by the
/// searcher, so its storage is reused from search to search.
class Search_heap {
public:
  struct Item {
    double key;
    int id;
  };
  void clear() { a_.clear(); }
  bool empty() const { return a_.empty(); }
  const Item& top() const { return a_.front(); }
  void push(double key, int id) {
    std::size_t i = a_.size();
    a_.push_back({key, id});
    const Item x = a_[i];
    while(i > 0) {
      const std::size_t p = (i - 1) / 4;
      if(!less(x, a_[p])) break;
      a_[i] = a_[p];
      i = p;
    }
    a_[i] = x;
  }
  void pop() {
    const Item x = a_.back();
    a_.pop_back();
    const std::size_t n = a_.size();
    if(n == 0) return;
    std::size_t i = 0;
    while(true) {
      const std::size_t c = 4 * i + 1;
      if(c >= n) break;
      std::size_t m = c;
      const std::size_t end = std::min(c + 4, n);
      for(std::size_t j = c + 1; j < end; ++j)
        if(less(a_[j], a_[m])) m = j;
      if(!less(a_[m], x)) break;
      a_[i] = a_[m];
      i = m;
    }
    a_[i] = x;
  }

private:
  static bool less(const Item& x, const Item& y) { return x.key < y.key || (x.key == y.key && x.id < y.id); }
  std::vector<Item> a_;
};

/// Directions a path of layout halfedge `lh` may leave its landmark `v` in (the sector of
/// thesis 4.3.4, between the embedded neighbors of `lh` at `v`): `edge_dir[h] = stamp` for the
/// outgoing halfedges h strictly inside the sector, `face_dir[h] = stamp` for those whose face
/// lies in it (from the first boundary on); the whole star when `v` has no embedded path yet.
/// Shared by `Embedding_path_search` and the homology-constrained search of transfer_layout.h.
inline void mark_sector_directions(const Layout_embedding& M, int lh, int v, std::vector<std::uint32_t>& edge_dir,
                                   std::vector<std::uint32_t>& face_dir, std::uint32_t stamp) {
  const Halfedge_mesh& mesh = M.mesh();
  const auto sec = M.sector(lh);
  if(sec.first < 0) {
    const int h0 = mesh.vertex_out[v];
    int h = h0;
    do {
      edge_dir[h] = stamp;
      if(mesh.face[h] >= 0) face_dir[h] = stamp;
      h = mesh.ccw(h);
    } while(h != h0);
    return;
  }
  int h = sec.first;
  if(mesh.face[h] >= 0) face_dir[h] = stamp;
  for(h = mesh.ccw(h); h != sec.second; h = mesh.ccw(h)) {
    edge_dir[h] = stamp;
    if(mesh.face[h] >= 0) face_dir[h] = stamp;
  }
}

} // namespace layout
} // namespace internal

/// Search graph: target vertices and edge midpoints. A midpoint is entered from one of the two
/// faces of its edge and left into the other one (two search states per midpoint), so a path
/// truly crosses the edge. Blocked: landmarks other than the goal, vertices on paths, midpoints
/// of embedded edges and of boundary edges. A path may cross an unembedded edge whose two ends
/// lie on paths, which keeps routes available (4.3.4). A path that would use the same target
/// face twice (its segments there would cross) is rejected and the search repeated with those
/// faces banned, so every returned path can be inserted by midpoint splits.
class Embedding_path_search {
public:
  /// Work counters of a searcher (machine-independent measures for the benchmarks).
  struct Statistics {
    /// \var settled
    /// Nodes settled by all searches.

    /// \var retries
    /// Searches repeated because a path used a face twice.

    /// \var settled_failed
    /// Nodes settled by attempts that reached no path (dead ends: the whole reachable part).

    /// \var capped
    /// Searches stopped at their cost cap.

    /// \var closed_goals
    /// Attempts that failed at once because no arc enters the goal landmark.

    /// Calls of `find()`.
    std::uint64_t searches = 0, settled = 0, retries = 0, settled_failed = 0, capped = 0, closed_goals = 0;
  };

  /// A searcher for paths of the given model (the thesis model by default).
  /// \param model the path model of the searches
  explicit Embedding_path_search(Path_model model = Path_model::refined_midpoints) : model_(model) {}

  /// The path model of the searches.
  /// \return the model
  Path_model path_model() const { return model_; }
  /// Changes the path model of later searches.
  /// \param model the new path model
  void set_path_model(Path_model model) { model_ = model; }
  /// Whether a search first tests that some arc enters the goal (default on; off only to
  /// check in tests that the test changes no result).
  /// \param on the new setting
  void set_goal_check(bool on) { goal_check_ = on; }
  /// A* heuristic table for `Path_model::original_midpoints` (ignored by the other model and
  /// for embeddings of another target): same paths' costs, fewer settled nodes.
  /// \param table the table (null to use the straight-line heuristic)
  void set_landmark_distances(std::shared_ptr<const Landmark_distances> table) { table_ = std::move(table); }
  /// Additive costs for entering the nodes of `Path_model::original_midpoints` (ignored by the
  /// other model), for the Lagrangian bound of the branch-and-bound (`lagrangian_node_bound()`):
  /// a search that enters node x adds `(*penalties)[x]`, indexed as the rows of
  /// `Landmark_distances` (x < V: original vertex x, V + e: midpoint of original edge e, V and E
  /// the counts of the original target). Penalties are >= 0, so the A* heuristics stay
  /// admissible and consistent; `cost` and `graph_cost` of the results include them, `length`
  /// does not. Null (the default): no penalties, the searches are exactly those without this call.
  /// \param penalties the penalties (owned by the caller, alive while set), or null
  /// \pre every entry is >= 0 and the vector has V + E entries for the target of the searched states
  void set_node_penalties(const std::vector<double>* penalties) { penalties_ = penalties; }
  /// Additive face penalties (Lagrangian prices of the face capacities, issue 7; see
  /// `internal::layout::Crossing_relaxation`): every arc inside target face f (corner to opposite
  /// midpoint, midpoint to midpoint, midpoint to corner) costs `(*mu)[f]` on top of its metric
  /// cost; steps along mesh edges and faces with no entry cost nothing extra. Penalties are
  /// non-negative, so the A* heuristics stay admissible and consistent. Meant for
  /// `Path_model::original_midpoints`, whose arcs lie in intact original triangles (they keep
  /// their face indices). While set, `Traced_path::cost` and `graph_cost` include the
  /// penalties (`length` does not). Null (default): no penalties, the searches are unchanged.
  /// \param mu per face index, a non-negative price, or null; not owned, must outlive the searches
  void set_face_penalties(const std::vector<double>* mu) { face_penalties_ = mu; }
  /// Restricts later searches to paths whose step at one end landmark is a given one (the
  /// rotation bound of issue 7, see `internal::layout::rotation_bound`): `end` 0 is the source
  /// of the traced edge, 1 its target; the step is the one of outgoing target halfedge `h` of
  /// that landmark, along `h` to its end or, with `across_face`, across `face[h]` to the
  /// midpoint of `next[h]` (the directions of `Layout_embedding::sector()`), and is allowed only
  /// if the sector allows it. `end` -1 (default) lifts the restriction. Ignored for an edge whose
  /// two ends are one landmark.
  /// \param end 0 (source), 1 (target) or -1 (no restriction)
  /// \param h an outgoing halfedge of that end's landmark in the current mesh
  /// \param across_face whether the step crosses `face[h]` (else it runs along `h`)
  void restrict_end_step(int end, int h = -1, bool across_face = false) {
    end_ = end;
    end_h_ = h;
    end_face_ = across_face;
  }

  /// p(M, e) of thesis 4.3.2: the shortest valid extension of `M` by layout edge `e` under
  /// `metric`, by A* over the search graph described above, repeated (at most 8 times) with the
  /// faces that a found path uses twice banned.
  /// \param M the embedding state
  /// \param e an unembedded layout edge
  /// \param metric the path metric
  /// \param cap cost cap of the first search (infinite: none): once every open node's A* key
  /// (cost so far plus the admissible, consistent heuristic, a lower bound of every path through
  /// it) is at least `cap`, the search stops and returns `capped` with that key as `graph_cost`.
  /// The branch-and-bound passes the cost at which a child would be pruned (issue 7, speed).
  /// \return the path, or `found == false` (with `unrealizable` when only face-repeating paths
  /// exist, `capped` when the cap was reached)
  /// \pre `!M.is_embedded(e)`
  /// Complexity: O((V + E) log(V + E)) of the refined target per attempt.
  Traced_path find(const Layout_embedding& M, int e, const Path_metric& metric = Path_metric(),
                   double cap = std::numeric_limits<double>::infinity()) {
    ++stats_.searches;
    banned_stamp_++;
    double graph_cost = std::numeric_limits<double>::infinity();
    for(int attempt = 0; attempt < 8; ++attempt) {
      // Retries only ban faces: their costs are >= the first one's, which is the bound.
      Traced_path p = search(M, e, metric, attempt == 0 ? cap : std::numeric_limits<double>::infinity());
      if(p.capped) { ++stats_.capped; return p; }
      if(attempt == 0) graph_cost = p.cost;
      p.graph_cost = graph_cost;
      if(!p.found) { p.unrealizable = attempt > 0; return p; }
      std::vector<int> repeated;
      if(realizable(M, p.nodes, repeated)) return p;
      ++stats_.retries;
      if(banned_.size() < static_cast<std::size_t>(M.mesh().number_of_faces())) banned_.resize(M.mesh().number_of_faces(), 0);
      for(int f : repeated) banned_[f] = banned_stamp_;
    }
    Traced_path none;
    none.graph_cost = graph_cost;
    none.unrealizable = true;
    return none;
  }

  /// The shortest path of `e` in the search graph of `M`: one A* search without the face
  /// test of `find()` (the path may use a target face twice and then cannot be inserted). Its
  /// cost, also in `graph_cost`, is the lower bound that `find()` reports as `graph_cost`;
  /// `found` is false only when the graph does not connect the landmarks (the edge is blocked).
  /// Used by `lagrangian_node_bound()`, which needs costs and node sets only.
  /// \param M the embedding state
  /// \param e an unembedded layout edge
  /// \param metric the path metric
  /// \return the path of the search graph
  /// \pre `!M.is_embedded(e)`
  /// Complexity: one A* search, O((V + E) log(V + E)) of the refined target.
  Traced_path find_graph_path(const Layout_embedding& M, int e, const Path_metric& metric = Path_metric()) {
    ++stats_.searches;
    ++banned_stamp_;  // no face banned by an earlier `find()`
    Traced_path p = search(M, e, metric, std::numeric_limits<double>::infinity());
    p.graph_cost = p.cost;
    return p;
  }

  /// Records the nodes that later searches settle: while `log` is not null, each search appends
  /// every node it settles (`Path_node` encoding, all attempts of a `find()`) to `*log`. Used by
  /// `greedy_embedding()` to prove that an insertion leaves a search's result unchanged.
  /// \param log the vector to append to, or null to stop recording
  void set_settled_log(std::vector<int>* log) { settled_log_ = log; }

  /// Counts of searches, settled nodes and retries since construction.
  /// \return the counts
  const Statistics& statistics() const { return stats_; }

  /// Whether a node sequence can be inserted by midpoint splits: no target face holds two of
  /// its segments and no segment runs along an edge that the path also crosses. Faces used
  /// twice are returned in `repeated`.
  /// \param M the embedding state the nodes refer to
  /// \param nodes a node sequence (`Path_node` encoding)
  /// \param repeated receives the faces used twice (appended)
  /// \return whether the sequence is realizable
  static bool realizable(const Layout_embedding& M, const std::vector<int>& nodes, std::vector<int>& repeated) {
    const auto& mesh = M.mesh();
    std::vector<int> faces, crossed, along;
    for(std::size_t k = 0; k + 1 < nodes.size(); ++k) {
      const int a = nodes[k], b = nodes[k + 1];
      if(!Path_node::is_midpoint(a) && !Path_node::is_midpoint(b)) {
        along.push_back(internal::layout::Halfedge_mesh::edge(mesh.find_halfedge(a, b)));
        continue;
      }
      faces.push_back(segment_face(mesh, a, b));
    }
    for(int n : nodes)
      if(Path_node::is_midpoint(n)) crossed.push_back(Path_node::edge_of(n));
    std::sort(faces.begin(), faces.end());
    for(std::size_t k = 0; k + 1 < faces.size(); ++k)
      if(faces[k] == faces[k + 1] && (repeated.empty() || repeated.back() != faces[k])) repeated.push_back(faces[k]);
    std::sort(crossed.begin(), crossed.end());
    bool ok = repeated.empty();
    for(int ed : along)
      if(std::binary_search(crossed.begin(), crossed.end(), ed)) {
        ok = false;
        const int f = mesh.face[2 * ed];
        if(f >= 0) repeated.push_back(f);
      }
    return ok;
  }

  /// The target face containing the segment between two consecutive path nodes (at least one
  /// a midpoint), or -1.
  /// \param mesh the refined target
  /// \param a a path node
  /// \param b the next path node
  /// \return the face index, or -1
  static int segment_face(const internal::layout::Halfedge_mesh& mesh, int a, int b) {
    auto on_face = [&](int n, int f) {
      int h = mesh.face_he[f];
      do {
        if(Path_node::is_midpoint(n) ? internal::layout::Halfedge_mesh::edge(h) == Path_node::edge_of(n) : mesh.to[h] == n)
          return true;
        h = mesh.next[h];
      } while(h != mesh.face_he[f]);
      return false;
    };
    const int ea = Path_node::is_midpoint(a) ? Path_node::edge_of(a) : Path_node::edge_of(b);
    const int other = Path_node::is_midpoint(a) ? b : a;
    for(int s = 0; s < 2; ++s) {
      const int f = mesh.face[2 * ea + s];
      if(f >= 0 && on_face(other, f)) {
        if(Path_node::is_midpoint(a) && Path_node::is_midpoint(b)) return f;
        return f;
      }
    }
    return -1;
  }

private:
  using Mesh = internal::layout::Halfedge_mesh;

  void mark_sector(const Layout_embedding& M, int lh, int v) {
    internal::layout::mark_sector_directions(M, lh, v, edge_dir_, face_dir_, stamp_);
  }

  Traced_path search(const Layout_embedding& M, int e, const Path_metric& metric, double cap) {
    const Mesh& mesh = M.mesh();
    const int nv = mesh.number_of_vertices();
    const int nh = mesh.number_of_halfedges();
    const int nn = nv + nh;
    if(static_cast<int>(dist_.size()) < nn) {
      dist_.resize(nn);
      parent_.resize(nn);
      seen_.resize(nn, 0);
      done_.resize(nn, 0);
    }
    if(static_cast<int>(edge_dir_.size()) < nh) {
      edge_dir_.resize(nh, 0);
      face_dir_.resize(nh, 0);
    }
    if(banned_.size() < static_cast<std::size_t>(mesh.number_of_faces())) banned_.resize(mesh.number_of_faces(), 0);
    ++stamp_;
    const int s = M.landmark(M.layout().edge_source(e));
    const int t = M.landmark(M.layout().edge_target(e));
    mark_sector(M, 2 * e, s);
    mark_sector(M, 2 * e + 1, t);
    if(end_ >= 0 && s != t) {
      // `restrict_end_step`: of that landmark's sector, only the given direction stays.
      const int v = end_ == 0 ? s : t;
      const int h0 = mesh.vertex_out[v];
      int h = h0;
      do {
        if(h != end_h_ || end_face_) edge_dir_[h] = 0;
        if(h != end_h_ || !end_face_) face_dir_[h] = 0;
        h = mesh.ccw(h);
      } while(h != h0);
    }
    const bool weighted = !metric.is_geodesic();
    if(weighted) metric.weights(M, e, weight_);
    const auto& P = mesh.point;
    const internal::layout::Vec3 goal = P[t];
    // Heuristic: distance to the goal in the empty embedding's graph when valid, else the
    // straight-line distance (both consistent).
    const std::vector<double>* H = nullptr;
    if(table_ && model_ == Path_model::original_midpoints && table_->matches(M)) H = table_->row(M.layout().edge_target(e));
    const int e0 = M.original_target().number_of_edges();
    auto heuristic = [&](int node, const internal::layout::Vec3& p) {
      if(H) {
        if(node < nv) { if(node < mesh.original_vertices) return (*H)[node]; }
        else if(Mesh::edge(node - nv) < e0) return (*H)[mesh.original_vertices + Mesh::edge(node - nv)];
      }
      return internal::layout::vdist(p, goal);
    };

    auto pos = [&](int node) { return node < nv ? P[node] : mesh.midpoint(Mesh::edge(node - nv)); };
    auto wt = [&](int node) {
      if(node < nv) return weight_[node];
      const int h = node - nv;
      return 0.5 * (weight_[mesh.to[h]] + weight_[mesh.to[h ^ 1]]);
    };
    auto face_ok = [&](int f) { return f >= 0 && banned_[f] != banned_stamp_; };
    const std::vector<double>* mu = face_penalties_;
    auto face_penalty = [&](int f) { return mu && f < static_cast<int>(mu->size()) ? (*mu)[f] : 0.0; };

    using Item = internal::layout::Search_heap::Item;
    internal::layout::Search_heap& queue = heap_;
    queue.clear();
    // Path_model::original_midpoints: no vertex created by a split (all lie on paths anyway)
    // and no midpoint of an edge created by refinement (it has a new vertex as an end).
    const bool original_only = model_ == Path_model::original_midpoints;
    const int n0 = mesh.original_vertices;
    // With the table in the sound model, every arc relaxed below lies in an intact original
    // triangle (its corners and the ends of its crossed edges are original vertices), so its
    // length and its nodes' heuristic are read from the table (identical values).
    const Landmark_distances::Arc_lengths* arcs = H && original_only && !weighted ? &table_->arcs() : nullptr;
    auto table_heuristic = [&](int node) { return node < nv ? (*H)[node] : (*H)[n0 + Mesh::edge(node - nv)]; };
    // Node penalties (sound model only; every node entered there is original): added only when
    // set, so that the searches without them are unchanged to the bit.
    const double* pen = penalties_ && original_only ? penalties_->data() : nullptr;
    auto node_penalty = [&](int node) { return node < nv ? pen[node] : pen[n0 + Mesh::edge(node - nv)]; };
    // `known`: the arc's length from the table (read only when `arcs`).
    // `extra`: the face penalty of the arc (`set_face_penalties`), 0 without penalties.
    auto relax = [&](int from, int to, const internal::layout::Vec3& pf, double df, double known, double extra = 0.0) {
      if(arcs) {
        const double d = pen ? df + known + extra + node_penalty(to) : df + known + extra;
        if(seen_[to] != stamp_ || d < dist_[to]) {
          seen_[to] = stamp_;
          dist_[to] = d;
          parent_[to] = from;
          queue.push(d + table_heuristic(to), to);
        }
        return;
      }
      const internal::layout::Vec3 pt = pos(to);
      const double len = internal::layout::vdist(pf, pt);
      double d = df + (weighted ? len * 0.5 * (wt(from) + wt(to)) : len) + extra;
      if(pen) d += node_penalty(to);
      if(seen_[to] != stamp_ || d < dist_[to]) {
        seen_[to] = stamp_;
        dist_[to] = d;
        parent_[to] = from;
        queue.push(d + heuristic(to, pt), to);
      }
    };
    auto vertex_free = [&](int w) { return !M.is_vertex_blocked(w) && (!original_only || w < n0); };
    auto midpoint_free = [&](int h) {
      return !M.is_edge_embedded(Mesh::edge(h)) && !mesh.is_boundary_edge(Mesh::edge(h)) &&
             (!original_only || (mesh.to[h] < n0 && mesh.to[h ^ 1] < n0));
    };

    // A goal with no arc into it (every direction of its sector blocked) is unreachable: fail
    // at once instead of settling the whole part of the graph reachable from the source. The
    // arcs into t tested here are those the loop below relaxes (edge steps from a free vertex
    // or the source, face steps from a free midpoint of the face opposite t), so the outcome
    // is the same.
    bool enterable = !goal_check_;
    if(goal_check_) {
      const int g0 = mesh.vertex_out[t];
      int g = g0;
      do {
        const int w = mesh.to[g];
        if(edge_dir_[g] == stamp_ && !M.is_edge_embedded(Mesh::edge(g)) && (w == s || vertex_free(w))) enterable = true;
        if(face_ok(mesh.face[g]) && face_dir_[g] == stamp_ && midpoint_free(mesh.next[g])) enterable = true;
        g = mesh.ccw(g);
      } while(!enterable && g != g0);
    }
    if(!enterable) { ++stats_.closed_goals; return Traced_path(); }
    const std::uint64_t settled_before = stats_.settled;
    seen_[s] = stamp_;
    dist_[s] = 0;
    parent_[s] = -1;
    queue.push(heuristic(s, P[s]), s);
    bool reached = false;
    while(!queue.empty()) {
      const Item it = queue.top();
      if(it.key >= cap) {
        // Keys never decrease (consistent heuristic) and bound every path through their node.
        Traced_path capped;
        capped.capped = true;
        capped.graph_cost = it.key;
        return capped;
      }
      const int u = it.id;
      queue.pop();
      // The next node's flags are read right after this one's neighbours: fetch them now (a
      // cache miss per pop otherwise, issue 7 profile). No effect on the result.
      if(!queue.empty()) internal::layout::prefetch(&done_[queue.top().id]);
      if(done_[u] == stamp_) continue;
      done_[u] = stamp_;
      ++stats_.settled;
      if(settled_log_) settled_log_->push_back(u < nv ? Path_node::vertex(u) : Path_node::midpoint(Mesh::edge(u - nv)));
      if(u == t) { reached = true; break; }
      const double du = dist_[u];
      const internal::layout::Vec3 pu = arcs ? internal::layout::Vec3{{0, 0, 0}} : pos(u);
      if(u < nv) {
        const bool at_source = (u == s);
        const int h0 = mesh.vertex_out[u];
        int h = h0;
        do {
          const int w = mesh.to[h];
          // Edge step u -> w.
          if((!at_source || edge_dir_[h] == stamp_) && !M.is_edge_embedded(Mesh::edge(h))) {
            if(w == t ? edge_dir_[h ^ 1] == stamp_ : vertex_free(w)) relax(u, w, pu, du, arcs ? arcs->edge[Mesh::edge(h)] : 0.0);
          }
          // Step across face(h) to the midpoint of the opposite edge.
          if(face_ok(mesh.face[h]) && (!at_source || face_dir_[h] == stamp_)) {
            const int o = mesh.next[h];
            if(midpoint_free(o)) relax(u, nv + o, pu, du, arcs ? arcs->face[h] : 0.0, face_penalty(mesh.face[h]));
          }
          h = mesh.ccw(h);
        } while(h != h0);
      } else {
        const int k = (u - nv) ^ 1;  // halfedge of the crossed edge in the face we enter
        if(!face_ok(mesh.face[k])) continue;
        const int kn = mesh.next[k], kp = mesh.next[kn];
        const int c = mesh.to[kn];
        const double fpen = face_penalty(mesh.face[k]);
        // Table: c to the midpoint of k is the face arc of kp (next[kp] == k).
        if(c == t ? face_dir_[kp] == stamp_ : vertex_free(c)) relax(u, c, pu, du, arcs ? arcs->face[kp] : 0.0, fpen);
        if(midpoint_free(kn)) relax(u, nv + kn, pu, du, arcs ? arcs->mid[k] : 0.0, fpen);
        if(midpoint_free(kp)) relax(u, nv + kp, pu, du, arcs ? arcs->mid[kp] : 0.0, fpen);
      }
    }
    Traced_path result;
    if(!reached) { stats_.settled_failed += stats_.settled - settled_before; return result; }
    result.found = true;
    result.cost = dist_[t];
    std::vector<int> rev;
    for(int n = t; n >= 0; n = parent_[n]) rev.push_back(n < nv ? Path_node::vertex(n) : Path_node::midpoint(Mesh::edge(n - nv)));
    result.nodes.assign(rev.rbegin(), rev.rend());
    result.length = 0;
    for(std::size_t k = 0; k + 1 < result.nodes.size(); ++k)
      result.length += internal::layout::vdist(node_point(mesh, result.nodes[k]), node_point(mesh, result.nodes[k + 1]));
    if(!weighted && !pen && !mu) result.cost = result.length;  // same sum, summed in path order
    return result;
  }

public:
  /// Position of a path node in the current mesh.
  /// \param mesh the refined target
  /// \param n a path node (vertex or edge midpoint)
  /// \return the vertex position or the edge midpoint
  static internal::layout::Vec3 node_point(const internal::layout::Halfedge_mesh& mesh, int n) {
    return Path_node::is_midpoint(n) ? mesh.midpoint(Path_node::edge_of(n)) : mesh.point[n];
  }

private:
  std::vector<double> dist_, weight_;
  std::vector<int> parent_;
  std::vector<std::uint32_t> seen_, done_, edge_dir_, face_dir_, banned_;
  std::uint32_t stamp_ = 0, banned_stamp_ = 0;
  Statistics stats_;
  Path_model model_ = Path_model::refined_midpoints;
  std::shared_ptr<const Landmark_distances> table_;
  std::vector<int>* settled_log_ = nullptr;
  const std::vector<double>* penalties_ = nullptr;
  internal::layout::Search_heap heap_;
  bool goal_check_ = true;
  const std::vector<double>* face_penalties_ = nullptr;
  int end_ = -1, end_h_ = -1;
  bool end_face_ = false;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// p(M, e): shortest valid extension of `M` by layout edge `e` (thesis 4.3.2).
/// \param M the embedding state
/// \param e an unembedded layout edge
/// \param metric the path metric (geodesic by default)
/// \return the traced path (see `Embedding_path_search::find()`)
/// Complexity: as `Embedding_path_search::find()`.
inline Traced_path find_embedding_path(const Layout_embedding& M, int e, const Path_metric& metric = Path_metric()) {
  Embedding_path_search search;
  return search.find(M, e, metric);
}

/// \ingroup PkgSurfaceMapTopologyRef
/// p(M, e) with named parameters: `parameters::path_model(Path_model)` (default
/// `Path_model::refined_midpoints`) and `parameters::metric(Path_metric)` (default geodesic).
/// \tparam NamedParameters a sequence of named parameters
/// \param M the embedding state
/// \param e an unembedded layout edge
/// \param np optional named parameters among those below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{path_model}
///     \cgalParamDescription{the nodes paths may use}
///     \cgalParamType{`Path_model`}
///     \cgalParamDefault{`Path_model::refined_midpoints`}
///   \cgalParamNEnd
///   \cgalParamNBegin{metric}
///     \cgalParamDescription{the path metric}
///     \cgalParamType{`Path_metric`}
///     \cgalParamDefault{the geodesic metric}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// Complexity: one A* search (a few with faces banned) over the vertices and midpoints of `M`.
/// \return the traced path (see `Embedding_path_search::find()`)
template <class NamedParameters>
Traced_path find_embedding_path(const Layout_embedding& M, int e, const NamedParameters& np) {
  Embedding_path_search search(internal::parameter_or(np, internal_np::path_model, Path_model::refined_midpoints));
  return search.find(M, e, internal::parameter_or(np, internal_np::metric, Path_metric()));
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Traces and inserts the shortest path of `e`; returns false (and leaves `M` unchanged) if
/// the edge is blocked.
/// \param M the embedding state, changed only on success
/// \param e an unembedded layout edge
/// \param metric the path metric (geodesic by default)
/// \return whether a path was found and inserted
/// Complexity: as `Embedding_path_search::find()`, plus the insertion (O(path length) splits).
inline bool insert_shortest_path(Layout_embedding& M, int e, const Path_metric& metric = Path_metric()) {
  Traced_path p = find_embedding_path(M, e, metric);
  if(!p.found) return false;
  M.insert_path(e, p.nodes);
  return true;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// The target elements a traced path occupies, as a sorted list of codes (vertices other
/// than its ends, edges crossed or run along, faces run through), for `paths_interfere()`.
/// \param M the embedding state the path is traced in
/// \param p the nodes of a traced path (`Path_node` encoding)
/// \return the sorted, unique element codes. Complexity: O(|p| log |p|).
inline std::vector<long long> path_elements(const Layout_embedding& M, const std::vector<int>& p) {
  const auto& mesh = M.mesh();
  std::vector<long long> items;
  for(std::size_t k = 0; k < p.size(); ++k) {
    const int n = p[k];
    if(Path_node::is_midpoint(n)) items.push_back(2ll * Path_node::edge_of(n));  // edge (crossed)
    else if(k > 0 && k + 1 < p.size()) items.push_back(-1ll - n);                // vertex
  }
  for(std::size_t k = 0; k + 1 < p.size(); ++k) {
    if(!Path_node::is_midpoint(p[k]) && !Path_node::is_midpoint(p[k + 1]))
      items.push_back(2ll * internal::layout::Halfedge_mesh::edge(mesh.find_halfedge(p[k], p[k + 1])));  // edge (along)
    else
      items.push_back(2ll * Embedding_path_search::segment_face(mesh, p[k], p[k + 1]) + 1);  // face
  }
  std::sort(items.begin(), items.end());
  items.erase(std::unique(items.begin(), items.end()), items.end());
  return items;
}

/// Whether two sorted lists share an element (linear merge), used by `paths_interfere()`.
/// \param a a sorted list
/// \param b a sorted list
/// \return whether `a` and `b` have a common element
/// Complexity: O(|a| + |b|).
inline bool sorted_lists_intersect(const std::vector<long long>& a, const std::vector<long long>& b) {
  std::size_t i = 0, j = 0;
  while(i < a.size() && j < b.size()) {
    if(a[i] == b[j]) return true;
    if(a[i] < b[j]) ++i; else ++j;
  }
  return false;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Whether two paths traced in the same state `M` (for different layout edges) interfere
/// (thesis 4.4.5, Fig. 4.10a): they share a vertex other than a common landmark, cross the same
/// target edge, run through the same target face (two segments in one triangle between its
/// corners and edge midpoints always share a node or cross, so this is exact, not the
/// conservative same-triangle test of the reference), or one runs along an edge the other
/// crosses or runs along. Ordering conflicts at landmarks: see `compute_candidate_paths()`.
/// \param M the state both paths were traced in
/// \param a the nodes of a traced path
/// \param b the nodes of a traced path for another layout edge
/// \return whether they interfere. Complexity: O((|a| + |b|) log(|a| + |b|)).
inline bool paths_interfere(const Layout_embedding& M, const std::vector<int>& a, const std::vector<int>& b) {
  return sorted_lists_intersect(path_elements(M, a), path_elements(M, b));
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Candidate paths p(M, e) of all unembedded edges of a state (thesis 4.4.3) and their
/// conflicts (4.4.5).
struct Candidate_paths {
  std::vector<Traced_path> paths;          ///< per layout edge; not found for embedded edges
  bool dead_end = false;                   ///< some unembedded edge has no valid path
  /// c(M) + sum of the candidates' `graph_cost` (4.4.3); infinite at a dead end. With
  /// `Path_model::original_midpoints` a lower bound of every completion of `M`; with the thesis
  /// model refinement by later insertions can open shortcuts, so descendants may have smaller
  /// bounds and the bound may exceed the cheapest completion.
  double lower_bound = std::numeric_limits<double>::infinity();
  /// Per layout edge, the layout edges whose candidates conflict with its candidate (sorted).
  std::vector<std::vector<int>> conflicts;
  /// C(s): unembedded edges with at least one conflict, sorted.
  std::vector<int> conflicting;
};

namespace internal {
namespace layout {

/// Ordering conflicts at landmarks (thesis 4.4.5, Fig. 4.10b and c). With embedded edges at v,
/// the candidates' linear order counterclockwise from an embedded path must match the layout's
/// order from the same layout edge; without, every triple must have the layout's cyclic order.
inline void ordering_conflicts(const Layout_embedding& M, const std::vector<Traced_path>& cand,
                               std::vector<std::pair<int, int>>& out) {
  const Halfedge_mesh& mesh = M.mesh();
  const Halfedge_mesh& L = M.layout().mesh;
  for(int v = 0; v < M.number_of_layout_vertices(); ++v) {
    const int w = M.landmark(v);
    // Layout reference: an embedded halfedge at v if any.
    int lref = L.vertex_out[v];
    bool anchored = false;
    {
      int lh = lref;
      do {
        if(M.outgoing_target_halfedge(lh) >= 0) { lref = lh; anchored = true; break; }
        lh = L.ccw(lh);
      } while(lh != L.vertex_out[v]);
    }
    const int mref = anchored ? M.outgoing_target_halfedge(lref) : mesh.vertex_out[w];
    // Mesh position of each direction counterclockwise from mref: 2k edge, 2k+1 face.
    std::vector<std::pair<int, int>> items;  // (layout position, mesh position) per candidate halfedge
    std::vector<int> edges;
    int lpos = 0;
    int lh = lref;
    do {
      const int e = lh >> 1;
      if(cand[e].found && cand[e].nodes.size() >= 2) {
        const auto& nodes = cand[e].nodes;
        const int first = (lh & 1) ? nodes[nodes.size() - 2] : nodes[1];
        int mpos = -1, k = 0, h = mref;
        do {
          if(!Path_node::is_midpoint(first) && mesh.to[h] == first) { mpos = 2 * k; break; }
          if(Path_node::is_midpoint(first) && mesh.face[h] >= 0 && Halfedge_mesh::edge(mesh.next[h]) == Path_node::edge_of(first)) { mpos = 2 * k + 1; break; }
          ++k;
          h = mesh.ccw(h);
        } while(h != mref);
        if(mpos >= 0) { items.push_back({lpos, mpos}); edges.push_back(e); }
      }
      ++lpos;
      lh = L.ccw(lh);
    } while(lh != lref);
    const int n = static_cast<int>(items.size());
    if(anchored) {
      for(int i = 0; i < n; ++i)
        for(int j = i + 1; j < n; ++j)
          if((items[i].first < items[j].first) != (items[i].second < items[j].second)) out.push_back({edges[i], edges[j]});
    } else {
      auto cyc = [](int a, int b, int c) { return (a < b && b < c) || (b < c && c < a) || (c < a && a < b); };
      for(int i = 0; i < n; ++i)
        for(int j = i + 1; j < n; ++j)
          for(int k = j + 1; k < n; ++k)
            if(cyc(items[i].first, items[j].first, items[k].first) != cyc(items[i].second, items[j].second, items[k].second)) {
              out.push_back({edges[i], edges[j]});
              out.push_back({edges[j], edges[k]});
              out.push_back({edges[i], edges[k]});
            }
    }
  }
}

} // namespace layout
} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Traces p(M, e) for every unembedded edge, the lower bound of 4.4.3 and, if
/// `with_conflicts`, the conflicts of 4.4.5 (element interference and ordering at landmarks).
/// \param M the embedding state
/// \param search the searcher (its statistics count the searches)
/// \param metric the path metric
/// \param with_conflicts whether to compute the conflicts (false: paths and bound only)
/// \return the candidates, the bound and the conflicts.
/// Complexity: one search per unembedded edge, plus O(k^2) interference tests of k candidates.
inline Candidate_paths compute_candidate_paths(const Layout_embedding& M, Embedding_path_search& search,
                                               const Path_metric& metric = Path_metric(), bool with_conflicts = true) {
  Candidate_paths C;
  const int ne = M.number_of_layout_edges();
  C.paths.resize(ne);
  C.conflicts.assign(ne, {});
  double sum = M.cost();
  for(int e = 0; e < ne; ++e) {
    if(M.is_embedded(e)) continue;
    C.paths[e] = search.find(M, e, metric);
    if(!C.paths[e].found) { C.dead_end = true; return C; }
    sum += C.paths[e].graph_cost;
  }
  C.lower_bound = sum;
  if(!with_conflicts) return C;
  std::vector<std::vector<long long>> el(ne);
  for(int e = 0; e < ne; ++e)
    if(C.paths[e].found) el[e] = path_elements(M, C.paths[e].nodes);
  std::vector<std::pair<int, int>> pairs;
  for(int a = 0; a < ne; ++a)
    for(int b = a + 1; b < ne; ++b)
      if(C.paths[a].found && C.paths[b].found && sorted_lists_intersect(el[a], el[b])) pairs.push_back({a, b});
  internal::layout::ordering_conflicts(M, C.paths, pairs);
  for(const auto& pr : pairs) {
    C.conflicts[pr.first].push_back(pr.second);
    C.conflicts[pr.second].push_back(pr.first);
  }
  for(int e = 0; e < ne; ++e) {
    auto& c = C.conflicts[e];
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    if(!c.empty()) C.conflicting.push_back(e);
  }
  return C;
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_SHORTEST_PATHS_H
