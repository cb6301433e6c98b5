// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Layout transfer (thesis 5.5.5, Fig. 5.17): a layout embedded on a surface A of genus g >= 1
// is embedded on a surface B so that every layout edge runs, relative to its endpoints, in the
// homology class that a map A -> B prescribes, instead of along whatever shortest path the
// geometry of B suggests. The class of the path of a layout edge on B is prescribed by the
// image of its path on A: consecutive points of that image are joined by short paths on B and
// the integer cocycles of B (cohomology_basis.h) are summed along the result; the constrained
// path (non-crossing, sector-respecting, thesis 4.3.4) is then searched on the refined B in the
// covering graph (nodes x Z^{2g}) with that lattice offset as its goal (5.5.4).
//
// Cocycles on refined meshes: every vertex of a refined mesh lies on the closure of one
// triangle of the original mesh; sending it to one corner of its carrier simplex is a simplicial
// approximation of the identity, so pulling the original integer cocycles back along it gives
// integer cocycles of the refined mesh in the same classes (no fractional midpoint values).
//
// The result is checked for cellularity, which the published shortest-path method does not
// guarantee on surfaces of positive genus (thesis 4.6.1): every layout face must map to a disk.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_TRANSFER_LAYOUT_H
#define CGAL_SURFACE_MAP_TOPOLOGY_TRANSFER_LAYOUT_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/branch_and_bound.h>
#include <CGAL/Surface_map_topology/cohomology_basis.h>
#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/generate_layout.h>
#include <CGAL/Surface_map_topology/greedy_embedding.h>
#include <CGAL/Surface_map_topology/homology_basis.h>
#include <CGAL/Surface_map_topology/integer_matrix.h>
#include <CGAL/Surface_map_topology/shortest_paths.h>
#include <CGAL/Surface_map_topology/surface_maps.h>
#include <CGAL/Surface_map_topology/validate_embedding.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <limits>
#include <queue>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// Integer cocycles of an original triangle mesh, pulled back to a refined copy of it (a
/// `Layout_embedding`'s working mesh, refined by edge splits). Every refined vertex is sent to a
/// corner of the original simplex that carries it (the corner of largest barycentric weight,
/// ties to the smaller index); the value of a refined edge is the original cocycle along the
/// original edge between the corners of its ends (0 if they coincide). This simplicial
/// approximation of the identity preserves homology, so lattice offsets of walks on the refined
/// mesh are their classes in the original basis, in exact integers.
class Refined_cochain {
public:
  /// \param original the indexed mesh the cocycles live on (for example a basis' `indexed_mesh()`)
  /// \param cocycles one column per cocycle, one row per edge of `original` (value along 2e)
  /// \param refined the unrefined working mesh whose vertex indices are those of `original`
  /// \pre `refined` has the vertices of `original` at the same positions (checked: `Invalid_input`)
  Refined_cochain(const internal::Indexed_mesh& original, const Integer_cochains& cocycles,
                  const internal::layout::Halfedge_mesh& refined)
      : original_(&original), dimension_(static_cast<int>(cocycles.cols())) {
    if(refined.original_vertices != original.num_vertices()) {
      std::ostringstream s;
      s << "refined cochain: the working mesh has " << refined.original_vertices << " original vertices, the basis mesh "
        << original.num_vertices();
      throw Invalid_input(s.str());
    }
    for(int v = 0; v < original.num_vertices(); ++v)
      for(int c = 0; c < 3; ++c)
        if(refined.point[v][c] != original.points[v][c]) {
          std::ostringstream s;
          s << "refined cochain: vertex " << v << " is not at the same position in the working mesh and the basis mesh "
               "(different vertex orders?)";
          throw Invalid_input(s.str());
        }
    values_.resize(static_cast<std::size_t>(original.num_edges()) * dimension_);
    for(int e = 0; e < original.num_edges(); ++e)
      for(int i = 0; i < dimension_; ++i) {
        const long a = cocycles(e, i);
        if(a > std::numeric_limits<int>::max() || a < std::numeric_limits<int>::min())
          throw Numerical_error("cocycle value does not fit into 32 bits");
        values_[static_cast<std::size_t>(e) * dimension_ + i] = static_cast<int>(a);
      }
    update(refined);
  }

  /// Number of cocycles (2g).
  /// \return 2g, the number of values per edge
  int dimension() const { return dimension_; }

  /// Extends the carrier information to vertices created by splits since the last call.
  /// \param refined the working mesh (a refinement of the one given at construction)
  void update(const internal::layout::Halfedge_mesh& refined) {
    const int n0 = refined.original_vertices;
    while(static_cast<int>(support_.size()) < refined.number_of_vertices()) {
      const int v = static_cast<int>(support_.size());
      if(v < n0) {
        Support s;
        s.vertex[0] = v;
        s.weight[0] = 1.0;
        s.size = 1;
        support_.push_back(s);
      } else {
        support_.push_back(average(support_[refined.parent_a[v - n0]], support_[refined.parent_b[v - n0]]));
      }
      corner_.push_back(corner(support_.back()));
    }
  }

  /// The original vertex a refined vertex is sent to.
  /// \param v a vertex of the refined mesh (after `update()`)
  /// \return an original vertex index
  int vertex_corner(int v) const { return corner_[v]; }
  /// The original vertex the midpoint of refined edge `e` is sent to.
  /// \param refined the refined mesh
  /// \param e an edge of it
  /// \return an original vertex index
  int midpoint_corner(const internal::layout::Halfedge_mesh& refined, int e) const {
    return corner(average(support_[refined.to[2 * e]], support_[refined.to[2 * e + 1]]));
  }
  /// The original vertex a path node (`Path_node` encoding) is sent to.
  /// \param refined the refined mesh
  /// \param node a vertex or an edge midpoint of it
  /// \return an original vertex index
  int node_corner(const internal::layout::Halfedge_mesh& refined, int node) const {
    return Path_node::is_midpoint(node) ? midpoint_corner(refined, Path_node::edge_of(node)) : corner_[node];
  }

  /// Adds the cocycle values of the step between two corners (equal or adjacent original
  /// vertices) to `offset`.
  /// \param from corner of the first node
  /// \param to corner of the second node
  /// \param offset `dimension()` integers, updated
  void add_step(int from, int to, int* offset) const {
    if(from == to) return;
    const int h = original_halfedge(from, to);
    const int* a = &values_[static_cast<std::size_t>(internal::Indexed_mesh::edge(h)) * dimension_];
    const int sign = (h & 1) ? -1 : 1;
    for(int i = 0; i < dimension_; ++i) offset[i] += sign * a[i];
  }

  /// The value of cocycle `i` on the step between two corners (equal or adjacent original
  /// vertices): coordinate `i` of what `add_step()` adds.
  /// \param from corner of the first node
  /// \param to corner of the second node
  /// \param i index of the cocycle, 0 <= i < `dimension()`
  /// \return the integer value, 0 if `from == to`. Throws `Numerical_error` if the corners are
  ///   not adjacent. Complexity: the degree of `from`.
  int step_value(int from, int to, int i) const {
    if(from == to) return 0;
    const int h = original_halfedge(from, to);
    const int a = values_[static_cast<std::size_t>(internal::Indexed_mesh::edge(h)) * dimension_ + i];
    return (h & 1) ? -a : a;
  }

  /// Lattice offset of a walk of path nodes of `refined` (vertices and midpoints): its class
  /// relative to its endpoints; for a closed walk its homology class.
  /// \param refined the refined mesh
  /// \param nodes consecutive nodes share a face of `refined`
  /// \return the `dimension()` integer offset. Complexity: O(|nodes| dimension()).
  Integer_vector offset_of_nodes(const internal::layout::Halfedge_mesh& refined, const std::vector<int>& nodes) const {
    std::vector<int> o(dimension_, 0);
    for(std::size_t k = 0; k + 1 < nodes.size(); ++k)
      add_step(node_corner(refined, nodes[k]), node_corner(refined, nodes[k + 1]), o.data());
    Integer_vector r(dimension_);
    for(int i = 0; i < dimension_; ++i) r(i) = o[i];
    return r;
  }

  /// Lattice offset of a walk along vertices of `refined` (an embedded path).
  /// \param refined the refined mesh
  /// \param vertices consecutive vertices are adjacent in `refined`
  /// \return the `dimension()` integer offset
  Integer_vector offset_of_vertices(const internal::layout::Halfedge_mesh& refined, const std::vector<int>& vertices) const {
    return offset_of_nodes(refined, vertices);
  }

  /// Lattice offset of a walk along vertices of the original mesh.
  /// \param walk vertex indices of the original indexed mesh, consecutive ones adjacent (else
  ///   `Numerical_error`)
  /// \return the offset (one integer per basis cocycle)
  Integer_vector offset_of_original_vertices(const std::vector<std::size_t>& walk) const {
    std::vector<int> o(dimension_, 0);
    for(std::size_t k = 0; k + 1 < walk.size(); ++k) add_step(static_cast<int>(walk[k]), static_cast<int>(walk[k + 1]), o.data());
    Integer_vector r(dimension_);
    for(int i = 0; i < dimension_; ++i) r(i) = o[i];
    return r;
  }

  /// Lattice offset of a walk of halfedges of the original mesh.
  /// \param walk halfedge indices of the original indexed mesh
  /// \return the `dimension()` integer offset
  Integer_vector offset_of_original_walk(const std::vector<int>& walk) const {
    std::vector<int> o(dimension_, 0);
    for(int h : walk) add_step(original_->source(h), original_->target(h), o.data());
    Integer_vector r(dimension_);
    for(int i = 0; i < dimension_; ++i) r(i) = o[i];
    return r;
  }

  /// The original mesh.
  /// \return the original indexed mesh the cocycles live on
  const internal::Indexed_mesh& original() const { return *original_; }

private:
  struct Support {
    std::array<int, 3> vertex{{-1, -1, -1}};
    std::array<double, 3> weight{{0, 0, 0}};
    int size = 0;
  };

  // The original halfedge between two distinct corners (they must be adjacent).
  int original_halfedge(int from, int to) const {
    const int h = original_->find_halfedge(from, to);
    if(h == internal::Indexed_mesh::null) {
      std::ostringstream s;
      s << "refined cochain: corners " << from << " and " << to << " of a refined edge are not adjacent";
      throw Numerical_error(s.str());
    }
    return h;
  }

  // Barycentric coordinates of a midpoint: dyadic, hence exact in double for any practical depth.
  static Support average(const Support& a, const Support& b) {
    Support r;
    auto add = [&r](int v, double w) {
      for(int k = 0; k < r.size; ++k)
        if(r.vertex[k] == v) { r.weight[k] += w; return; }
      if(r.size == 3) throw Numerical_error("refined cochain: a refined vertex is carried by more than one triangle");
      r.vertex[r.size] = v;
      r.weight[r.size] = w;
      ++r.size;
    };
    for(int k = 0; k < a.size; ++k) add(a.vertex[k], 0.5 * a.weight[k]);
    for(int k = 0; k < b.size; ++k) add(b.vertex[k], 0.5 * b.weight[k]);
    return r;
  }

  static int corner(const Support& s) {
    int best = 0;
    for(int k = 1; k < s.size; ++k)
      if(s.weight[k] > s.weight[best] || (s.weight[k] == s.weight[best] && s.vertex[k] < s.vertex[best])) best = k;
    return s.vertex[best];
  }

  const internal::Indexed_mesh* original_;
  int dimension_;
  std::vector<int> values_; // |E| x 2g, row-major
  std::vector<Support> support_;
  std::vector<int> corner_;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// The A* lower bound of `Homology_constrained_embedding_search` on the cover V x Z^{2g}.
enum class Cover_search_bound {
  /// The exact distance to the target landmark over the points of the working mesh (vertices
  /// and edge midpoints, straight segments inside triangles), ignoring embedded paths and the
  /// class: every lift of a point gets the same bound.
  distance,
  /// The maximum of (a) the same distance through the points a path may still use (embedded
  /// paths and the other landmarks are walls) and (b), for every cocycle i, the exact distance
  /// on the one-dimensional cover (points x Z) of cocycle i alone from the state's point and
  /// i-th offset to the target at the goal's i-th offset. A walk of the full cover projects to a
  /// walk of the same length on each of these relaxations, so every term is admissible and
  /// consistent; a one-dimensional Dijkstra stops after a budget of settled states and gives the
  /// states it did not settle the distance it stopped at, which keeps it so. Lifts that must
  /// wind around a handle are told apart from those that need not, which the plain distance
  /// cannot (thesis 5.5.4 leaves the bound open).
  projected,
  /// `distance` first, with at most as many states as the working mesh has points (vertices
  /// and edges); if that does not settle the path, the search is repeated with `projected`
  /// (its bounds cost more than most paths, which need few states, but far less than the
  /// searches of paths that must wind around a handle).
  automatic
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Constrained shortest paths of thesis 4.3.4 in a prescribed class relative to their endpoints
/// (5.5.4): the search graph of `Embedding_path_search` (vertices and edge midpoints of the
/// working mesh, the same blocked elements and landmark sectors, read through the public
/// predicates of `Layout_embedding`) lifted to the covering graph: a state is a node together
/// with the lattice offset of the walk that reached it under a `Refined_cochain`. The goal is
/// the target landmark at the prescribed offset. A* with an admissible, consistent bound
/// (`Cover_search_bound`), computed once per layout edge and reused by the repeated searches:
/// paths that would use a triangle or a vertex twice are rejected and the search is repeated
/// with those elements banned, as in `Embedding_path_search`.
class Homology_constrained_embedding_search {
public:
  /// Search statistics, accumulated over calls.
  struct Statistics {
    /// \var states
    /// Cover states created.

    /// \var expanded
    /// Cover states expanded (settled).

    /// \var retries
    /// Searches repeated because a path used a triangle or a vertex twice.

    /// \var state_limit_hits
    /// Searches stopped by the state limit.

    /// \var bound_states
    /// States settled by the Dijkstras of the bounds (`Cover_search_bound::projected`: the
    /// distance through free points and the one-dimensional covers).

    /// \var projected_searches
    /// Calls of `find()` that used the projected bound (with `Cover_search_bound::automatic`:
    /// those whose first search with the distance bound did not settle the path).

    /// Calls of `find()`.
    std::uint64_t searches = 0, states = 0, expanded = 0, retries = 0, state_limit_hits = 0, bound_states = 0,
                  projected_searches = 0;
  };

  /// \param max_states largest number of states one search may create
  /// \param attempts searches per call before giving up on realizable paths
  /// \param bound the A* lower bound
  /// \param bound_budget with `Cover_search_bound::projected`: the states each one-dimensional
  ///   Dijkstra settles at most, as a multiple of the number of points (vertices and edges) of
  ///   the working mesh
  explicit Homology_constrained_embedding_search(std::size_t max_states = 4000000, int attempts = 8,
                                                 Cover_search_bound bound = Cover_search_bound::automatic,
                                                 double bound_budget = 6.0)
      : max_states_(max_states), attempts_(attempts), bound_(bound), bound_budget_(bound_budget) {}

  /// The shortest valid extension of `M` by layout edge `e` whose walk from the source
  /// landmark to the target landmark has lattice offset `goal` under `cochain`; `found` is
  /// false if there is none within the limits.
  /// \param M the current embedding
  /// \param e an unembedded layout edge
  /// \param cochain cocycles of M's target, updated to M's working mesh by this call
  /// \param goal the prescribed offset (cochain.dimension() integers)
  /// \return the path, or `found == false`. Throws `Invalid_input` if `goal` has the wrong size.
  /// Complexity: exponential in the genus in the worst case (the cover has one copy of the mesh
  /// per reachable offset), bounded by the state limit; the bounds cost one Dijkstra over the
  /// points of the working mesh and, projected, 2g bounded Dijkstras on one-dimensional covers.
  Traced_path find(const Layout_embedding& M, int e, Refined_cochain& cochain, const Integer_vector& goal) {
    ++stats_.searches;
    cochain.update(M.mesh());
    if(goal.size() != cochain.dimension()) {
      std::ostringstream s;
      s << "homology-constrained embedding: goal has " << goal.size() << " coefficients, expected " << cochain.dimension();
      throw Invalid_input(s.str());
    }
    ++banned_stamp_;
    const auto& mesh = M.mesh();
    if(banned_face_.size() < static_cast<std::size_t>(mesh.number_of_faces())) banned_face_.resize(mesh.number_of_faces(), 0);
    if(banned_vertex_.size() < static_cast<std::size_t>(mesh.number_of_vertices())) banned_vertex_.resize(mesh.number_of_vertices(), 0);
    bool projected = bound_ == Cover_search_bound::projected;
    prepare_bounds(M, e, cochain, projected);
    std::size_t limit = max_states_;
    if(bound_ == Cover_search_bound::automatic)
      limit = std::min(limit, static_cast<std::size_t>(mesh.number_of_vertices() + mesh.number_of_edges()));
    for(int attempt = 0; attempt < attempts_; ++attempt) {
      Traced_path p = search(M, e, cochain, goal, limit);
      if(!p.found && last_hit_limit_ && !projected && limit < max_states_) {
        // Automatic: the path is not among the near lifts; search again with the projected bound.
        projected = true;
        prepare_bounds(M, e, cochain, projected);
        limit = max_states_;
        p = search(M, e, cochain, goal, limit);
      }
      if(!p.found) return p;
      std::vector<int> repeated_faces, repeated_vertices;
      const bool faces_ok = Embedding_path_search::realizable(M, p.nodes, repeated_faces);
      std::vector<int> vs;
      for(int n : p.nodes)
        if(!Path_node::is_midpoint(n)) vs.push_back(n);
      std::sort(vs.begin(), vs.end());
      for(std::size_t k = 0; k + 1 < vs.size(); ++k)
        if(vs[k] == vs[k + 1]) repeated_vertices.push_back(vs[k]);
      if(faces_ok && repeated_vertices.empty()) return p;
      ++stats_.retries;
      for(int f : repeated_faces) banned_face_[f] = banned_stamp_;
      for(int v : repeated_vertices) banned_vertex_[v] = banned_stamp_;
    }
    return Traced_path();
  }

  /// Statistics of all searches so far.
  /// \return the statistics
  const Statistics& statistics() const { return stats_; }
  /// Whether the last search stopped at the state limit.
  /// \return whether the limit was hit
  bool hit_state_limit() const { return last_hit_limit_; }

private:
  using Mesh = internal::layout::Halfedge_mesh;
  using Vec3 = internal::layout::Vec3;

  // Directions allowed at a landmark by the sector of layout halfedge lh (thesis 4.3.4), as in
  // Embedding_path_search: edges strictly inside the sector and faces from its first boundary.
  void mark_sector(const Layout_embedding& M, int lh, int v) {
    internal::layout::mark_sector_directions(M, lh, v, edge_dir_, face_dir_, stamp_);
  }

  // The relaxation graph of the bounds: points p (vertex v, or nv + e for the midpoint of edge
  // e), joined when they lie in a common triangle as the search moves (vertex - vertex along an
  // edge, vertex - opposite midpoint, midpoint - opposite vertex, midpoint - midpoint), which
  // contains every step of the search. Points and edges the search may not use are left out
  // (embedded paths are walls): blocked vertices except the two landmarks, midpoints of
  // embedded and boundary edges, embedded edges. Walks start at the target t (the Dijkstras
  // run backwards; the graph is symmetric) and pass through neither landmark.
  struct Relaxation {
    const Mesh* mesh;
    const Layout_embedding* M;
    int nv, s, t;
    bool vertex_ok(int v) const { return v == s || v == t || !M->is_vertex_blocked(v); }
    bool midpoint_ok(int e) const { return !M->is_edge_embedded(e) && !mesh->is_boundary_edge(e); }
    bool passes(int p) const { return p != s && p != t; }
    Vec3 position(int p) const { return p < nv ? mesh->point[p] : mesh->midpoint(p - nv); }
    template <class Visit>
    void for_each_step(int p, Visit visit) const {
      if(p < nv) {
        const int h0 = mesh->vertex_out[p];
        if(h0 < 0) return;
        int h = h0;
        do {
          if(vertex_ok(mesh->to[h]) && !M->is_edge_embedded(Mesh::edge(h))) visit(mesh->to[h]);
          if(mesh->face[h] >= 0 && midpoint_ok(Mesh::edge(mesh->next[h]))) visit(nv + Mesh::edge(mesh->next[h]));
          h = mesh->ccw(h);
        } while(h != h0);
        return;
      }
      const int e = p - nv;
      for(int side : {2 * e, 2 * e + 1}) {
        if(mesh->face[side] < 0) continue;
        const int kn = mesh->next[side], kp = mesh->next[kn];
        if(vertex_ok(mesh->to[kn])) visit(mesh->to[kn]);
        if(midpoint_ok(Mesh::edge(kn))) visit(nv + Mesh::edge(kn));
        if(midpoint_ok(Mesh::edge(kp))) visit(nv + Mesh::edge(kp));
      }
    }
  };

  // Exact distances to t over the points of the relaxation.
  void relaxed_distances_to(const Relaxation& g) {
    heuristic_.assign(static_cast<std::size_t>(g.nv + g.mesh->number_of_edges()), std::numeric_limits<double>::infinity());
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    heuristic_[g.t] = 0;
    q.emplace(0.0, g.t);
    while(!q.empty()) {
      const double d = q.top().first; // (no structured binding: the lambda below captures it)
      const int p = q.top().second;
      q.pop();
      if(d > heuristic_[p]) continue;
      ++stats_.bound_states;
      if(p != g.t && !g.passes(p)) continue;
      const Vec3 x = g.position(p);
      g.for_each_step(p, [&](int r) {
        const double dr = d + internal::layout::vdist(x, g.position(r));
        if(dr < heuristic_[r]) {
          heuristic_[r] = dr;
          q.emplace(dr, r);
        }
      });
    }
  }

  // Distances on the one-dimensional cover of one cocycle: per offset x (relative to the goal)
  // a layer of distances over the points, allocated when first reached.
  struct Cover_table {
    long lowest = 0;
    std::deque<std::vector<double>> tentative;
    std::deque<std::vector<char>> settled;
    double radius = std::numeric_limits<double>::infinity(); // unsettled states are at least this far
    // Distance of (p, x) to (t, 0), or `radius` if the Dijkstra did not settle it.
    double at(int p, long x) const {
      const long k = x - lowest;
      if(k < 0 || k >= static_cast<long>(settled.size())) return radius;
      const std::size_t i = static_cast<std::size_t>(k);
      if(settled[i].empty() || !settled[i][p]) return radius;
      return tentative[i][p];
    }
    // The tentative distance slot of (p, x), growing the layers as needed.
    double& slot(int p, long x, std::size_t points) {
      if(tentative.empty()) lowest = x;
      while(x < lowest) {
        tentative.emplace_front();
        settled.emplace_front();
        --lowest;
      }
      while(x >= lowest + static_cast<long>(tentative.size())) {
        tentative.emplace_back();
        settled.emplace_back();
      }
      const std::size_t k = static_cast<std::size_t>(x - lowest);
      if(tentative[k].empty()) {
        tentative[k].assign(points, std::numeric_limits<double>::infinity());
        settled[k].assign(points, 0);
      }
      return tentative[k][p];
    }
  };

  // Dijkstra from (t, 0) on the one-dimensional cover of cocycle i: a step p -> r changes the
  // offset by the cocycle's value between the corners of p and r, so (p, x) is reached at the
  // length of the shortest walk from p with offset coordinate x - goal_i to t with goal_i.
  void cover_distances(const Relaxation& g, const std::vector<int>& corner, const Refined_cochain& cochain, int i,
                       Cover_table& table) {
    const std::size_t points = corner.size();
    const std::size_t budget = static_cast<std::size_t>(bound_budget_ * static_cast<double>(points));
    table = Cover_table();
    struct Item {
      double d;
      int p;
      long x;
      bool operator>(const Item& o) const { return d > o.d; }
    };
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    table.slot(g.t, 0, points) = 0;
    q.push({0.0, g.t, 0});
    std::size_t done = 0;
    while(!q.empty()) {
      const Item it = q.top();
      q.pop();
      double& dp = table.slot(it.p, it.x, points);
      const std::size_t k = static_cast<std::size_t>(it.x - table.lowest);
      if(table.settled[k][it.p] || it.d > dp) continue;
      if(done == budget) {
        table.radius = it.d;
        break;
      }
      table.settled[k][it.p] = 1;
      ++done;
      if(!(it.p == g.t && it.x == 0) && !g.passes(it.p)) continue;
      const Vec3 x = g.position(it.p);
      g.for_each_step(it.p, [&](int r) {
        const long y = it.x + cochain.step_value(corner[it.p], corner[r], i);
        const double dr = it.d + internal::layout::vdist(x, g.position(r));
        double& slot = table.slot(r, y, points);
        if(dr < slot) {
          slot = dr;
          q.push({dr, r, y});
        }
      });
    }
    stats_.bound_states += done;
  }

  // The bounds of layout edge e on the current working mesh (reused by its repeated searches:
  // banning elements only removes steps, so they stay admissible).
  void prepare_bounds(const Layout_embedding& M, int e, const Refined_cochain& cochain, bool projected) {
    const Mesh& mesh = M.mesh();
    const int nv = mesh.number_of_vertices();
    const Relaxation g{&mesh, &M, nv, M.landmark(M.layout().edge_source(e)), M.landmark(M.layout().edge_target(e))};
    tables_.clear();
    if(!projected) {
      distances_to(mesh, g.t);
      return;
    }
    ++stats_.projected_searches;
    relaxed_distances_to(g);
    std::vector<int> corner(static_cast<std::size_t>(nv + mesh.number_of_edges()));
    for(int p = 0; p < static_cast<int>(corner.size()); ++p)
      corner[p] = p < nv ? cochain.vertex_corner(p) : cochain.midpoint_corner(mesh, p - nv);
    tables_.resize(static_cast<std::size_t>(cochain.dimension()));
    for(int i = 0; i < cochain.dimension(); ++i) cover_distances(g, corner, cochain, i, tables_[i]);
  }

  // The bound of the state at point p (vertex, or nv + edge) with lattice offset `offset`.
  double bound(int p, const int* offset, const Integer_vector& goal) const {
    double h = heuristic_[p];
    for(std::size_t i = 0; i < tables_.size() && h < std::numeric_limits<double>::infinity(); ++i)
      h = std::max(h, tables_[i].at(p, static_cast<long>(offset[i]) - static_cast<long>(goal(static_cast<Eigen::Index>(i)))));
    return h;
  }

  // Exact distances to vertex t over the points (vertices and edge midpoints) of the mesh,
  // moving along straight segments inside triangles: every step of the search is such a
  // segment, so this is an admissible, consistent heuristic for every lift.
  void distances_to(const Mesh& mesh, int t) {
    const int nv = mesh.number_of_vertices(), ne = mesh.number_of_edges();
    heuristic_.assign(nv + ne, std::numeric_limits<double>::infinity());
    auto pos = [&](int p) { return p < nv ? mesh.point[p] : mesh.midpoint(p - nv); };
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    heuristic_[t] = 0;
    q.emplace(0.0, t);
    std::vector<int> faces;
    while(!q.empty()) {
      const auto [d, p] = q.top();
      q.pop();
      if(d > heuristic_[p]) continue;
      faces.clear();
      if(p < nv) {
        mesh.append_faces_around(p, faces);
      } else {
        for(int s = 0; s < 2; ++s)
          if(mesh.face[2 * (p - nv) + s] >= 0) faces.push_back(mesh.face[2 * (p - nv) + s]);
      }
      const Vec3 x = pos(p);
      for(int f : faces) {
        int h = mesh.face_he[f];
        for(int k = 0; k < 3; ++k, h = mesh.next[h]) {
          for(int r : {mesh.to[h], nv + Mesh::edge(h)}) {
            const double dr = d + internal::layout::vdist(x, pos(r));
            if(dr < heuristic_[r]) {
              heuristic_[r] = dr;
              q.emplace(dr, r);
            }
          }
        }
      }
    }
  }

  struct Key_hash {
    std::size_t operator()(const std::vector<int>& k) const {
      std::uint64_t x = 1469598103934665603ull;
      for(int c : k) x = (x ^ static_cast<std::uint32_t>(c)) * 1099511628211ull;
      return static_cast<std::size_t>(x ^ (x >> 29));
    }
  };

  Traced_path search(const Layout_embedding& M, int e, const Refined_cochain& cochain, const Integer_vector& goal,
                     std::size_t limit) {
    last_hit_limit_ = false;
    const Mesh& mesh = M.mesh();
    const int nv = mesh.number_of_vertices();
    const int nh = mesh.number_of_halfedges();
    const int dim = cochain.dimension();
    const int stride = dim + 1;
    if(static_cast<int>(edge_dir_.size()) < nh) {
      edge_dir_.resize(nh, 0);
      face_dir_.resize(nh, 0);
    }
    ++stamp_;
    const int s = M.landmark(M.layout().edge_source(e));
    const int t = M.landmark(M.layout().edge_target(e));
    mark_sector(M, 2 * e, s);
    mark_sector(M, 2 * e + 1, t);
    // Search nodes as in Embedding_path_search: vertex v, or nv + h for the midpoint of edge(h)
    // entered from face(h). Heuristic points: vertex v, or nv + edge for a midpoint.
    auto point_of = [&](int node) { return node < nv ? node : nv + Mesh::edge(node - nv); };
    auto pos = [&](int node) { return node < nv ? mesh.point[node] : mesh.midpoint(Mesh::edge(node - nv)); };
    auto corner_of = [&](int node) {
      return node < nv ? cochain.vertex_corner(node) : cochain.midpoint_corner(mesh, Mesh::edge(node - nv));
    };
    auto face_ok = [&](int f) { return f >= 0 && banned_face_[f] != banned_stamp_; };
    auto vertex_free = [&](int w) { return !M.is_vertex_blocked(w) && banned_vertex_[w] != banned_stamp_; };
    auto midpoint_free = [&](int h) { return !M.is_edge_embedded(Mesh::edge(h)) && !mesh.is_boundary_edge(Mesh::edge(h)); };

    std::vector<int> keys, parent;
    std::vector<double> dist;
    std::vector<char> closed;
    std::unordered_map<std::vector<int>, int, Key_hash> index;
    std::vector<int> key(stride, 0);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    auto relax = [&](int from_state, int to_node) {
      const double d = dist[from_state] + internal::layout::vdist(pos(keys[static_cast<std::size_t>(from_state) * stride]), pos(to_node));
      if(!(heuristic_[point_of(to_node)] < std::numeric_limits<double>::infinity())) return;
      key[0] = to_node;
      for(int i = 0; i < dim; ++i) key[1 + i] = keys[static_cast<std::size_t>(from_state) * stride + 1 + i];
      cochain.add_step(corner_of(keys[static_cast<std::size_t>(from_state) * stride]), corner_of(to_node), key.data() + 1);
      const double h = bound(point_of(to_node), key.data() + 1, goal);
      if(!(h < std::numeric_limits<double>::infinity())) return; // unreachable in a relaxation
      auto it = index.find(key);
      int st;
      if(it == index.end()) {
        if(index.size() >= limit) { last_hit_limit_ = true; return; }
        st = static_cast<int>(dist.size());
        index.emplace(key, st);
        keys.insert(keys.end(), key.begin(), key.end());
        dist.push_back(std::numeric_limits<double>::infinity());
        parent.push_back(-1);
        closed.push_back(0);
      } else {
        st = it->second;
      }
      if(!closed[st] && d < dist[st]) {
        dist[st] = d;
        parent[st] = from_state;
        queue.emplace(d + h, st);
      }
    };
    key.assign(stride, 0);
    key[0] = s;
    index.emplace(key, 0);
    keys = key;
    dist.push_back(0);
    parent.push_back(-1);
    closed.push_back(0);
    queue.emplace(bound(s, key.data() + 1, goal), 0);
    int reached = -1;
    while(!queue.empty()) {
      const int st = queue.top().second;
      queue.pop();
      if(closed[st]) continue;
      closed[st] = 1;
      ++stats_.expanded;
      const int u = keys[static_cast<std::size_t>(st) * stride];
      if(u == t) {
        bool at_goal = true;
        for(int i = 0; i < dim; ++i) at_goal = at_goal && keys[static_cast<std::size_t>(st) * stride + 1 + i] == goal(i);
        if(at_goal) { reached = st; break; }
        continue; // the target landmark cannot be passed through
      }
      if(u < nv) {
        const bool at_source = (u == s);
        const int h0 = mesh.vertex_out[u];
        int h = h0;
        do {
          const int w = mesh.to[h];
          if((!at_source || edge_dir_[h] == stamp_) && !M.is_edge_embedded(Mesh::edge(h))) {
            if(w == t ? edge_dir_[h ^ 1] == stamp_ : vertex_free(w)) relax(st, w);
          }
          if(face_ok(mesh.face[h]) && (!at_source || face_dir_[h] == stamp_)) {
            const int o = mesh.next[h];
            if(midpoint_free(o)) relax(st, nv + o);
          }
          h = mesh.ccw(h);
        } while(h != h0);
      } else {
        const int k = (u - nv) ^ 1;
        if(!face_ok(mesh.face[k])) continue;
        const int kn = mesh.next[k], kp = mesh.next[kn];
        const int c = mesh.to[kn];
        if(c == t ? face_dir_[kp] == stamp_ : vertex_free(c)) relax(st, c);
        if(midpoint_free(kn)) relax(st, nv + kn);
        if(midpoint_free(kp)) relax(st, nv + kp);
      }
    }
    stats_.states += index.size();
    if(last_hit_limit_ && reached < 0 && limit >= max_states_) ++stats_.state_limit_hits;
    Traced_path result;
    if(reached < 0) return result;
    result.found = true;
    std::vector<int> rev;
    for(int st = reached; st >= 0; st = parent[st]) {
      const int n = keys[static_cast<std::size_t>(st) * stride];
      rev.push_back(n < nv ? Path_node::vertex(n) : Path_node::midpoint(Mesh::edge(n - nv)));
    }
    result.nodes.assign(rev.rbegin(), rev.rend());
    result.length = 0;
    for(std::size_t k = 0; k + 1 < result.nodes.size(); ++k)
      result.length += internal::layout::vdist(Embedding_path_search::node_point(mesh, result.nodes[k]),
                                               Embedding_path_search::node_point(mesh, result.nodes[k + 1]));
    result.cost = result.length;
    return result;
  }

  std::size_t max_states_;
  int attempts_;
  Cover_search_bound bound_;
  double bound_budget_;
  std::vector<double> heuristic_; // per point: distance to the target (through free points when projected)
  std::vector<Cover_table> tables_; // per cocycle, projected bounds only
  std::vector<std::uint32_t> edge_dir_, face_dir_, banned_face_, banned_vertex_;
  std::uint32_t stamp_ = 0, banned_stamp_ = 0;
  bool last_hit_limit_ = false;
  Statistics stats_;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Topology of the patch of one layout face in a complete embedding.
struct Layout_face_topology {
  int face = -1;               ///< layout face
  int triangles = 0;           ///< refined target triangles in the patch
  long euler_characteristic = 0; ///< V - E + F of the open patch (1 for a disk)
  int boundary_loops = 0;      ///< boundary cycles of the patch along embedded paths (1 for a disk)
  bool disk = false;           ///< Euler characteristic 1 and one boundary loop
};

/// \ingroup PkgSurfaceMapTopologyRef
/// The topology of every layout face patch of a complete embedding (thesis 4.6.1: on surfaces
/// of positive genus a shortest-path embedding need not be cellular). The patch of a face is the
/// set of refined triangles reached from its side of its boundary paths without crossing a path
/// (`Layout_embedding::face_patch()`); its open cell has the triangles, the edges not on paths
/// and the vertices neither landmarks nor on paths. A connected open surface with Euler
/// characteristic 1 is a disk. Returns an empty vector for incomplete embeddings.
/// \param M a complete embedding
/// Complexity: linear in the size of the refined mesh.
/// \return one entry per layout face (empty if `M` is not complete)
inline std::vector<Layout_face_topology> layout_face_topology(const Layout_embedding& M) {
  std::vector<Layout_face_topology> result;
  if(!M.is_complete()) return result;
  const auto& mesh = M.mesh();
  using Mesh = internal::layout::Halfedge_mesh;
  std::vector<char> in(mesh.number_of_faces(), 0), edge_seen(mesh.number_of_edges(), 0), vertex_seen(mesh.number_of_vertices(), 0);
  std::vector<char> boundary_seen(mesh.number_of_halfedges(), 0);
  for(int f = 0; f < M.number_of_layout_faces(); ++f) {
    Layout_face_topology t;
    t.face = f;
    const std::vector<int> patch = M.face_patch(f);
    for(int g : patch) in[g] = 1;
    long V = 0, E = 0;
    std::vector<int> boundary;
    for(int g : patch) {
      int h = mesh.face_he[g];
      for(int k = 0; k < 3; ++k, h = mesh.next[h]) {
        const int ed = Mesh::edge(h);
        if(M.is_edge_embedded(ed)) {
          boundary.push_back(h);
        } else if(!edge_seen[ed]) {
          edge_seen[ed] = 1;
          ++E;
        }
        const int v = mesh.to[h];
        if(!M.is_vertex_blocked(v) && !vertex_seen[v]) {
          vertex_seen[v] = 1;
          ++V;
        }
      }
    }
    t.triangles = static_cast<int>(patch.size());
    t.euler_characteristic = V - E + t.triangles;
    // Boundary cycles: after boundary halfedge h, turn clockwise around its target through the
    // patch until the next embedded edge.
    for(int h : boundary) {
      if(boundary_seen[h]) continue;
      ++t.boundary_loops;
      int g = h;
      int guard = 0;
      do {
        boundary_seen[g] = 1;
        int n = mesh.next[g];
        while(!M.is_edge_embedded(Mesh::edge(n)) && guard++ < 4 * mesh.number_of_halfedges()) n = mesh.next[n ^ 1];
        g = n;
      } while(g != h && !boundary_seen[g] && guard++ < 4 * mesh.number_of_halfedges());
    }
    t.disk = t.euler_characteristic == 1 && t.boundary_loops == 1;
    for(int g : patch) {
      in[g] = 0;
      int h = mesh.face_he[g];
      for(int k = 0; k < 3; ++k, h = mesh.next[h]) {
        edge_seen[Mesh::edge(h)] = 0;
        vertex_seen[mesh.to[h]] = 0;
      }
    }
    for(int h : boundary) boundary_seen[h] = 0;
    result.push_back(t);
  }
  return result;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Whether every layout face of a complete embedding is a disk (see `layout_face_topology()`).
/// \param M a complete embedding
/// \return whether `M` is complete and all its faces are disks
/// Complexity: linear in the size of the refined mesh.
inline bool is_cellular_embedding(const Layout_embedding& M) {
  if(!M.is_complete()) return false;
  for(const auto& t : layout_face_topology(M))
    if(!t.disk) return false;
  return true;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Method of `cellular_layout_embedding()`.
enum class Cellular_embedding_method {
  /// Branch-and-bound first, then the greedy methods (shortest first, Kraevoy, Schreiner,
  /// Praun): the first complete, valid embedding whose faces are all disks is kept.
  automatic,
  branch_and_bound, ///< `branch_and_bound_embedding()` only (thesis 4.4)
  shortest_first,   ///< `Greedy_method::shortest_first` only
  praun,            ///< `Greedy_method::praun` only
  kraevoy,          ///< `Greedy_method::kraevoy` only
  schreiner         ///< `Greedy_method::schreiner` only
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Result of `cellular_layout_embedding()`.
struct Cellular_embedding_result {
  /// Whether `embedding` is complete, valid (`validate_embedding()`) and every face a disk.
  bool success = false;
  /// The method that produced `embedding`: "bnb", "greedy", "praun", "kraevoy" or "schreiner"
  /// (empty if none succeeded).
  std::string method;
  /// One line per method tried, in order: its name and its outcome ("ok", or why it was refused).
  std::vector<std::string> attempts;
  /// The embedding (the last method's partial or non-cellular result when `success` is false).
  Layout_embedding embedding;
  /// Total Euclidean length of `embedding`.
  double cost = 0;
};

namespace internal {

/// Why a complete embedding is refused as the cellular source of a transfer: empty if it is
/// valid with all faces disks (thesis 4.6.1).
inline std::string cellularity_problem(const Layout_embedding& M) {
  if(!M.is_complete()) return "incomplete";
  const Embedding_validation v = validate_embedding(M);
  if(!v.valid) return "invalid: " + (v.errors.empty() ? std::string() : v.errors.front());
  for(const auto& f : layout_face_topology(M))
    if(!f.disk)
      return "layout face " + std::to_string(f.face) + " is not a disk (Euler characteristic " +
             std::to_string(f.euler_characteristic) + ", " + std::to_string(f.boundary_loops) + " boundary loops)";
  return std::string();
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// A cellular embedding of a layout (every face a disk, thesis 4.6.1) by the embedding methods
/// of chapter 4: branch-and-bound (4.4) and the greedy baselines. On a surface of positive genus
/// a shortest-path embedding need not be cellular, and the methods differ in which paths they
/// take; `Cellular_embedding_method::automatic` tries branch-and-bound first (the shortest
/// embedding it finds within `settings`, which includes the greedy methods' results) and then
/// each greedy method, and keeps the first that is complete, valid and cellular.
/// \param start the embedding to complete (all landmarks, no paths yet)
/// \param method which method(s) to try
/// \param settings the branch-and-bound settings (time, state and memory limits, threads); a
///   `max_states` limit makes the result independent of the machine
/// \return the embedding, the method that made it and the outcome of every method tried
/// Complexity: that of the methods tried (branch-and-bound bounded by `settings`).
inline Cellular_embedding_result cellular_layout_embedding(const Layout_embedding& start,
                                                           Cellular_embedding_method method = Cellular_embedding_method::automatic,
                                                           const Branch_and_bound_settings& settings = Branch_and_bound_settings()) {
  Cellular_embedding_result R;
  R.embedding = start;
  auto accept = [&R](const std::string& name, bool found, const std::string& status, const Layout_embedding& M) {
    const std::string problem = found ? internal::cellularity_problem(M) : "no embedding (" + status + ")";
    R.attempts.push_back(name + ": " + (problem.empty() ? std::string("ok") : problem));
    R.embedding = M;
    R.cost = M.cost();
    if(!problem.empty()) return false;
    R.success = true;
    R.method = name;
    return true;
  };
  using C = Cellular_embedding_method;
  if(method == C::automatic || method == C::branch_and_bound) {
    const Branch_and_bound_result b = branch_and_bound_embedding(start, settings);
    if(accept("bnb", b.found, b.status + (b.message.empty() ? "" : ": " + b.message), b.embedding)) return R;
    if(method == C::branch_and_bound) return R;
  }
  const std::vector<std::pair<C, Greedy_method>> greedy = {{C::shortest_first, Greedy_method::shortest_first},
                                                           {C::kraevoy, Greedy_method::kraevoy},
                                                           {C::schreiner, Greedy_method::schreiner},
                                                           {C::praun, Greedy_method::praun}};
  for(const auto& [c, g] : greedy) {
    if(method != C::automatic && method != c) continue;
    Greedy_settings gs;
    gs.time_limit = settings.time_limit;
    const Greedy_result r = greedy_embedding(start, g, gs);
    if(accept(greedy_method_name(g), r.success, r.status, r.embedding)) return R;
  }
  return R;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Options of `transfer_layout()`.
struct Layout_transfer_options {
  /// Largest number of cover states of one path search.
  std::size_t max_states = 4000000;
  /// Searches per layout edge before a path that uses a triangle twice is given up.
  int attempts = 8;
  /// Also embed the layout on B by plain shortest paths (the shortest-first greedy method) and
  /// report the classes of its paths, for comparison (thesis Fig. 5.17 d).
  bool compare_with_shortest_paths = true;
  /// Refuse (success false) embeddings with a layout face that is not a disk (thesis 4.6.1).
  bool require_disk_faces = true;
  /// The A* lower bound of the cover searches.
  Cover_search_bound bound = Cover_search_bound::automatic;
  /// Insertion order on B: false, that of the source embedding; true, shortest image walk on B
  /// first (the length of the walk whose offset is prescribed, ties by edge index), as
  /// `embed_generated_layout()` orders by decimation walks.
  bool order_by_image_length = false;
  /// When an edge meets a dead end (or the state limit), start again from the empty embedding
  /// with that edge moved to the front of the order, at most this many times. A path in the
  /// prescribed homology class need not be homotopic to the image path (5.6.5), so an edge
  /// inserted late can find its class walled off by earlier paths.
  int restarts = 0;
  /// With `Cover_search_bound::projected`: states settled by each one-dimensional Dijkstra, as
  /// a multiple of the number of points of the working mesh.
  double bound_budget = 6.0;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Result of `transfer_layout()`.
struct Layout_transfer_result {
  /// Whether every layout edge was embedded with its prescribed offset (and, if required, every face is a disk).
  bool success = false;
  /// "ok", or why the transfer failed ("dead end: ...", "face 3 is not a disk", ...).
  std::string status;
  /// The embedding on B (possibly partial when `success` is false).
  Layout_embedding embedding;
  /// Landmark of every layout vertex on B: the vertex of B nearest to the image of its landmark on A.
  std::vector<int> target_landmarks;
  /// \var achieved_offsets
  /// Per layout edge, the lattice offset of its transferred path (empty if not embedded).

  /// Per layout edge: the lattice offset prescribed by the map (cocycles of B summed along the
  /// image of its path on A), and the offset of its transferred path (equal when embedded).
  std::vector<Integer_vector> prescribed_offsets, achieved_offsets;
  /// Per layout edge: the offset of its path in the plain shortest-path embedding of B (empty
  /// if not computed or not embedded there), and whether that embedding succeeded.
  std::vector<Integer_vector> shortest_path_offsets;
  /// Whether the plain shortest-path embedding of B is complete.
  bool shortest_path_embedding_complete = false;
  /// Layout edges whose plain shortest path lies in another class than the prescribed one.
  int edges_in_other_class = 0;
  /// \var shortest_path_length
  /// Total Euclidean length of the plain shortest-path embedding.

  /// Lengths of the transferred and of the plain embedding (total Euclidean length).
  double length = 0, shortest_path_length = 0;
  /// Face topology of the transferred embedding and the validator's verdict.
  std::vector<Layout_face_topology> faces;
  /// The validator's verdict on the transferred embedding.
  Embedding_validation validation;
  /// Cover search statistics (of the last run, after restarts).
  Homology_constrained_embedding_search::Statistics search;
  /// The layout edge that could not be embedded (-1 if none).
  int failed_edge = -1;
  /// Restarts made (`Layout_transfer_options::restarts`).
  int restarts = 0;
  /// Seconds spent in total.
  double time_s = 0;
};

namespace internal {

/// Nearest vertex of the target to a barycentric point: the corner of largest weight (ties to
/// the smaller index).
inline int snapped_vertex(const Vertex_to_point_map& map, std::size_t v) {
  const std::array<int, 3> t = map.triangle(v);
  const std::array<double, 3> w = map.weights(v);
  int best = 0;
  for(int k = 1; k < 3; ++k)
    if(w[k] > w[best] || (w[k] == w[best] && t[k] < t[best])) best = k;
  return t[best];
}

/// Shortest edge walk (halfedges) from u to w on m, by Dijkstra stopped at w.
inline std::vector<int> local_shortest_walk(const Indexed_mesh& m, int u, int w, std::vector<double>& d,
                                            std::vector<int>& parent, std::vector<int>& touched) {
  for(int v : touched) { d[v] = std::numeric_limits<double>::infinity(); parent[v] = Indexed_mesh::null; }
  touched.clear();
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> q;
  d[u] = 0;
  touched.push_back(u);
  q.emplace(0.0, u);
  while(!q.empty()) {
    const auto [dv, v] = q.top();
    q.pop();
    if(dv > d[v]) continue;
    if(v == w) break;
    const int start = m.out_halfedge[v];
    int h = start;
    do {
      const int x = m.target(h);
      const double dx = dv + m.length(h);
      if(dx < d[x]) {
        if(d[x] == std::numeric_limits<double>::infinity()) touched.push_back(x);
        d[x] = dx;
        parent[x] = h;
        q.emplace(dx, x);
      }
      h = m.cw_rotated(h);
    } while(h != start);
  }
  std::vector<int> walk;
  for(int v = w; v != u; v = m.source(parent[v])) walk.push_back(parent[v]);
  std::reverse(walk.begin(), walk.end());
  return walk;
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// The landmarks on B of a layout embedded on A: the vertex of B nearest to the image of each
/// landmark (the corner of largest barycentric weight). Throws `Invalid_input` if a landmark is
/// unmapped or two landmarks land on the same vertex of B.
/// \param source a layout embedding on A (only its landmarks are used)
/// \param map a map from A to B whose source vertices are A's vertices
/// \return the target vertex of B of every layout vertex
/// Complexity: O(number of layout vertices + |V_B|).
inline std::vector<int> transferred_landmarks(const Layout_embedding& source, const Vertex_to_point_map& map) {
  std::vector<int> result;
  std::vector<int> owner(map.number_of_target_vertices(), -1);
  for(int l = 0; l < source.number_of_layout_vertices(); ++l) {
    const int a = source.landmark(l);
    if(a < 0 || static_cast<std::size_t>(a) >= map.number_of_source_vertices()) {
      std::ostringstream s;
      s << "layout transfer: landmark " << a << " of layout vertex " << l << " is not a source vertex of the map ("
        << map.number_of_source_vertices() << " vertices)";
      throw Invalid_input(s.str());
    }
    if(!map.point(a).is_mapped()) {
      std::ostringstream s;
      s << "layout transfer: the map leaves landmark " << a << " (layout vertex " << l << ") unmapped";
      throw Invalid_input(s.str());
    }
    const int b = internal::snapped_vertex(map, a);
    if(owner[b] >= 0) {
      std::ostringstream s;
      s << "layout transfer: layout vertices " << owner[b] << " and " << l << " both land on vertex " << b << " of the target";
      throw Invalid_input(s.str());
    }
    owner[b] = l;
    result.push_back(b);
  }
  return result;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// The lattice offset, under the integer cocycles `cochain_b` of B, that the map prescribes for
/// the path of every layout edge of `source` (thesis 5.5.5): the path's vertices on A's refined
/// mesh are sent to original vertices of A (`cochain_a`'s corners), those to B by the map
/// (nearest vertex of the image point), consecutive images are joined by shortest edge walks of
/// B and the cocycles are summed along the result. Throws `Invalid_input` if a path vertex is
/// unmapped. Edges without path get an empty vector.
/// \param source a complete embedding on A
/// \param cochain_a a `Refined_cochain` on A's original mesh (only its corners are used; its
///   cocycles may be empty)
/// \param map the map from A to B
/// \param cochain_b integer cocycles of B's original mesh (the map's target)
/// \param image_lengths if not null, receives per layout edge the length of the joined image walk
///   on B (0 for edges without path)
/// \return the prescribed offset of every layout edge (empty vectors for edges without path)
/// Complexity: one shortest edge walk on B between each pair of consecutive images of a path's
///   vertices (a Dijkstra search that stops at the next image; consecutive images are near, so the
///   searches are local), plus the path lengths.
inline std::vector<Integer_vector> prescribed_layout_offsets(const Layout_embedding& source, Refined_cochain& cochain_a,
                                                             const Vertex_to_point_map& map, const Refined_cochain& cochain_b,
                                                             std::vector<double>* image_lengths = nullptr) {
  cochain_a.update(source.mesh());
  const internal::Indexed_mesh& mb = cochain_b.original();
  if(mb.num_vertices() != static_cast<int>(map.number_of_target_vertices())) {
    std::ostringstream s;
    s << "layout transfer: the map has " << map.number_of_target_vertices() << " target vertices, the target mesh "
      << mb.num_vertices();
    throw Invalid_input(s.str());
  }
  std::vector<double> d(mb.num_vertices(), std::numeric_limits<double>::infinity());
  std::vector<int> parent(mb.num_vertices(), internal::Indexed_mesh::null), touched;
  std::vector<Integer_vector> result(source.number_of_layout_edges());
  if(image_lengths) image_lengths->assign(result.size(), 0.0);
  for(int e = 0; e < source.number_of_layout_edges(); ++e) {
    if(!source.is_embedded(e)) continue;
    std::vector<int> images;
    for(int v : source.path(e)) {
      const int a = cochain_a.vertex_corner(v);
      if(!map.point(a).is_mapped()) {
        std::ostringstream s;
        s << "layout transfer: vertex " << a << " of A on the path of layout edge " << e << " is unmapped";
        throw Invalid_input(s.str());
      }
      const int b = internal::snapped_vertex(map, a);
      if(images.empty() || images.back() != b) images.push_back(b);
    }
    std::vector<int> walk;
    for(std::size_t k = 0; k + 1 < images.size(); ++k) {
      const std::vector<int> piece = internal::local_shortest_walk(mb, images[k], images[k + 1], d, parent, touched);
      walk.insert(walk.end(), piece.begin(), piece.end());
    }
    result[e] = cochain_b.offset_of_original_walk(walk);
    if(image_lengths) {
      double length = 0;
      for(int h : walk) length += mb.length(h);
      (*image_lengths)[e] = length;
    }
  }
  return result;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Embeds the layout of `start` into its target B so that the path of every layout edge has the
/// lattice offset `prescribed[e]` under `cochain_b` (thesis 5.5.4-5.5.5): edges are inserted in
/// `order` (edges it leaves out follow by index), each along its homology-constrained shortest
/// path (`Homology_constrained_embedding_search`). The result is validated
/// (`validate_embedding()`) and its faces checked to be disks (4.6.1).
/// \param start the empty embedding of the layout on B
/// \param cochain_b integer cocycles of B, built on `start`'s unrefined working mesh
/// \param prescribed per layout edge the offset its path on B must have
/// \param order insertion order (layout edge indices)
/// \param options state limit, attempts, disk requirement (`compare_with_shortest_paths` is
///   not used here)
/// \return the result, with `success` and the reason in `status`.
/// \pre one offset per layout edge, order entries are layout edges (else `Invalid_input`).
/// Complexity: one cover search per layout edge (bounded by `options.max_states`).
inline Layout_transfer_result embed_in_prescribed_classes(const Layout_embedding& start, Refined_cochain& cochain_b,
                                                          const std::vector<Integer_vector>& prescribed,
                                                          std::vector<int> order,
                                                          const Layout_transfer_options& options = Layout_transfer_options()) {
  const auto t0 = std::chrono::steady_clock::now();
  Layout_transfer_result R;
  R.embedding = start;
  R.target_landmarks = start.landmarks();
  R.prescribed_offsets = prescribed;
  const int ne = start.number_of_layout_edges();
  if(static_cast<int>(prescribed.size()) != ne) {
    std::ostringstream s;
    s << "layout transfer: " << prescribed.size() << " prescribed offsets for a layout of " << ne << " edges";
    throw Invalid_input(s.str());
  }
  R.achieved_offsets.assign(ne, Integer_vector());
  Homology_constrained_embedding_search search(options.max_states, options.attempts, options.bound, options.bound_budget);
  for(int e : order)
    if(e < 0 || e >= ne) throw Invalid_input("layout transfer: insertion order names layout edge " + std::to_string(e));
  for(int e = 0; e < ne; ++e)
    if(std::find(order.begin(), order.end(), e) == order.end()) order.push_back(e);
  Layout_embedding& M = R.embedding;
  for(int e : order) {
    if(prescribed[e].size() == 0) {
      R.status = "layout edge " + std::to_string(e) + " has no prescribed class (not embedded on the source)";
      break;
    }
    const Traced_path p = search.find(M, e, cochain_b, prescribed[e]);
    if(!p.found) {
      R.failed_edge = e;
      R.status = std::string(search.hit_state_limit() ? "state limit: " : "dead end: ") + "no valid path of layout edge " +
                 std::to_string(e) + " in its prescribed class after " + std::to_string(M.number_of_embedded_edges()) +
                 " insertions";
      break;
    }
    M.insert_path(e, p.nodes);
    cochain_b.update(M.mesh());
    R.achieved_offsets[e] = cochain_b.offset_of_vertices(M.mesh(), M.path(e));
  }
  R.search = search.statistics();
  R.length = M.cost();
  R.validation = validate_embedding(M);
  if(M.is_complete()) {
    R.faces = layout_face_topology(M);
    R.success = R.validation.valid;
    R.status = R.success ? "ok" : "invalid embedding: " + (R.validation.errors.empty() ? std::string() : R.validation.errors.front());
    for(const auto& f : R.faces)
      if(!f.disk && options.require_disk_faces) {
        R.success = false;
        R.status = "layout face " + std::to_string(f.face) + " is not a disk (Euler characteristic " +
                   std::to_string(f.euler_characteristic) + ", " + std::to_string(f.boundary_loops) + " boundary loops)";
        break;
      }
  }
  R.time_s = internal::seconds_since(t0);
  return R;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Embeds the layout of `source` (a complete embedding on A) into B so that the path of every
/// layout edge has the lattice offset `prescribed[e]` under `cochain_b` (thesis 5.5.5): edges
/// are inserted in the insertion order of `source` (`embed_in_prescribed_classes()`).
/// \param source the complete embedding on A (its insertion order is reused)
/// \param start the empty embedding of the same layout on B, landmarks on B
/// \param cochain_b integer cocycles of B, built on `start`'s unrefined working mesh
/// \param prescribed per layout edge the offset its path on B must have
/// \param options state limit, attempts, disk requirement
/// \return the result, with `success` and the reason in `status`.
/// \pre `source` and `start` embed the same layout, one offset per edge (else `Invalid_input`).
/// Complexity: that of `embed_in_prescribed_classes()`.
inline Layout_transfer_result embed_with_prescribed_offsets(const Layout_embedding& source, const Layout_embedding& start,
                                                            Refined_cochain& cochain_b,
                                                            const std::vector<Integer_vector>& prescribed,
                                                            const Layout_transfer_options& options = Layout_transfer_options()) {
  if(source.number_of_layout_edges() != start.number_of_layout_edges()) {
    std::ostringstream s;
    s << "layout transfer: " << prescribed.size() << " prescribed offsets and " << source.number_of_layout_edges()
      << " source edges for a layout of " << start.number_of_layout_edges() << " edges";
    throw Invalid_input(s.str());
  }
  return embed_in_prescribed_classes(start, cochain_b, prescribed, source.insertion_sequence(), options);
}

namespace internal {

/// The comparison of `Layout_transfer_options::compare_with_shortest_paths`: embeds the layout
/// of `start` by plain shortest paths (shortest-first greedy) and records, in `R`, the offsets of
/// its paths under the cocycles `a` of `original` and how many differ from `R.prescribed_offsets`.
inline void compare_with_shortest_paths(const Indexed_mesh& original, const Integer_cochains& a, const Layout_embedding& start,
                                        Layout_transfer_result& R) {
  const Greedy_result plain = greedy_embedding(start, Greedy_method::shortest_first);
  R.shortest_path_embedding_complete = plain.success;
  R.shortest_path_length = plain.success ? plain.cost : 0;
  Refined_cochain cochain_plain(original, a, start.original_target());
  cochain_plain.update(plain.embedding.mesh());
  R.shortest_path_offsets.assign(start.number_of_layout_edges(), Integer_vector());
  R.edges_in_other_class = 0;
  for(int e = 0; e < start.number_of_layout_edges(); ++e) {
    if(!plain.embedding.is_embedded(e)) continue;
    R.shortest_path_offsets[e] = cochain_plain.offset_of_vertices(plain.embedding.mesh(), plain.embedding.path(e));
    if(R.shortest_path_offsets[e] != R.prescribed_offsets[e]) ++R.edges_in_other_class;
  }
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Layout transfer (thesis 5.5.5, Fig. 5.17): embeds the layout of the complete embedding
/// `source` on A into B = the target of `map` so that every layout edge lies, relative to its
/// endpoints, in the homology class that the map prescribes (`prescribed_layout_offsets()`),
/// via `embed_with_prescribed_offsets()`. Optionally also embeds the layout into B by plain
/// shortest paths and counts the edges whose class differs (the twist those miss).
/// \tparam SourceGraph, TargetGraph models of `FaceListGraph`
/// \param source a complete embedding on A (checked to be cellular: `Invalid_input` otherwise)
/// \param basis_a a homology basis of A (vertex indices of `source`'s target)
/// \param map a map from A to B
/// \param basis_b a homology basis of B (its indexed mesh is the map's target)
/// \param start_b the empty embedding of the layout on B with `transferred_landmarks()`
/// \param options see `Layout_transfer_options`
/// \throws Invalid_input on a genus mismatch, a map that does not fit, or a non-cellular source.
/// \return the result, with `success` and the reason in `status`
/// Complexity: one `Homology_constrained_embedding_search::find()` per layout edge (twice that
/// with `compare_with_shortest_paths`), after `prescribed_layout_offsets()`.
template <class SourceGraph, class TargetGraph>
Layout_transfer_result transfer_layout(const Layout_embedding& source, const Homology_basis<SourceGraph>& basis_a,
                                       const Vertex_to_point_map& map, const Homology_basis<TargetGraph>& basis_b,
                                       const Layout_embedding& start_b,
                                       const Layout_transfer_options& options = Layout_transfer_options()) {
  const auto t0 = std::chrono::steady_clock::now();
  if(basis_a.genus() != basis_b.genus()) {
    std::ostringstream s;
    s << "layout transfer: genus mismatch, the source has genus " << basis_a.genus() << ", the target genus " << basis_b.genus();
    throw Invalid_input(s.str());
  }
  if(map.number_of_source_vertices() != static_cast<std::size_t>(basis_a.indexed_mesh().num_vertices()) ||
     map.number_of_target_vertices() != static_cast<std::size_t>(basis_b.indexed_mesh().num_vertices())) {
    std::ostringstream s;
    s << "layout transfer: the map goes from " << map.number_of_source_vertices() << " to " << map.number_of_target_vertices()
      << " vertices, the surfaces have " << basis_a.indexed_mesh().num_vertices() << " and "
      << basis_b.indexed_mesh().num_vertices();
    throw Invalid_input(s.str());
  }
  if(!source.is_complete()) throw Invalid_input("layout transfer: the source embedding is not complete");
  for(const auto& f : layout_face_topology(source))
    if(!f.disk) {
      std::ostringstream s;
      s << "layout transfer: layout face " << f.face << " is not a disk on the source (Euler characteristic "
        << f.euler_characteristic << ", " << f.boundary_loops << " boundary loops; thesis 4.6.1)";
      throw Invalid_input(s.str());
    }
  const Integer_cochains a_b = combinatorial_cohomology_basis(basis_b);
  Refined_cochain cochain_a(basis_a.indexed_mesh(), Integer_cochains(basis_a.indexed_mesh().num_edges(), 0), source.original_target());
  Refined_cochain cochain_b(basis_b.indexed_mesh(), a_b, start_b.original_target());
  std::vector<double> image_lengths;
  const std::vector<Integer_vector> prescribed = prescribed_layout_offsets(source, cochain_a, map, cochain_b, &image_lengths);
  if(source.number_of_layout_edges() != start_b.number_of_layout_edges())
    throw Invalid_input("layout transfer: the source and the target embedding have different layouts");
  std::vector<int> order = source.insertion_sequence();
  if(options.order_by_image_length) {
    std::vector<std::pair<double, int>> by_length;
    for(int e = 0; e < source.number_of_layout_edges(); ++e) by_length.push_back({image_lengths[e], e});
    std::sort(by_length.begin(), by_length.end());
    order.clear();
    for(const auto& p : by_length) order.push_back(p.second);
  }
  Layout_transfer_result R = embed_in_prescribed_classes(start_b, cochain_b, prescribed, order, options);
  for(int restart = 1; restart <= options.restarts && !R.success && R.failed_edge >= 0; ++restart) {
    // Start again with the edge that failed first (a fresh cochain: the working mesh restarts).
    order.erase(std::remove(order.begin(), order.end(), R.failed_edge), order.end());
    order.insert(order.begin(), R.failed_edge);
    Refined_cochain fresh(basis_b.indexed_mesh(), a_b, start_b.original_target());
    R = embed_in_prescribed_classes(start_b, fresh, prescribed, order, options);
    R.restarts = restart;
  }
  if(options.compare_with_shortest_paths) internal::compare_with_shortest_paths(basis_b.indexed_mesh(), a_b, start_b, R);
  R.time_s = internal::seconds_since(t0);
  return R;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Embeds a layout made by `generate_layout()` back into its mesh with every edge in the class,
/// relative to its ends, of the walk it replaced in the decimation (`Generated_layout::edge_walks`,
/// summed under the integer cocycles of `basis`). On a surface of positive genus plain shortest
/// paths may run around a handle the other way, which can leave a layout face that is not a
/// disk (thesis 4.6.1); following the decimation's classes gives the cellular embedding the
/// layout was made from. Edges are inserted shortest walk first (Euclidean length of the walk,
/// ties by edge index), each along its shortest valid path in its class
/// (`embed_in_prescribed_classes()`); with `compare_with_shortest_paths` the plain shortest-path
/// embedding is made too and its classes compared.
/// \tparam TriangleMesh the mesh type of the generated layout
/// \tparam BasisGraph the mesh type of the homology basis
/// \param layout the generated layout
/// \param basis a homology basis of the mesh the layout was generated from (same vertex indices)
/// \param start the empty embedding of the layout (built from `copy_layout_to_face_graph()`, so
///   that layout vertex i is `layout.landmarks[i]`) into the same mesh
/// \param options see `Layout_transfer_options`
/// \return the result, with `success` and the reason in `status`
/// \pre `start` has the layout's landmarks in order and its edges (else `Invalid_input`).
/// Complexity: one cover search per layout edge.
template <class TriangleMesh, class BasisGraph>
Layout_transfer_result embed_generated_layout(const Generated_layout<TriangleMesh>& layout, const Homology_basis<BasisGraph>& basis,
                                              const Layout_embedding& start,
                                              const Layout_transfer_options& options = Layout_transfer_options()) {
  const auto t0 = std::chrono::steady_clock::now();
  const int nv = start.number_of_layout_vertices(), ne = start.number_of_layout_edges();
  bool same = nv == static_cast<int>(layout.landmarks.size());
  for(int v = 0; same && v < nv; ++v) same = start.landmark(v) == static_cast<int>(layout.landmarks[v]);
  if(!same) throw Invalid_input("embedding a generated layout: the embedding's landmarks are not the layout's, in order");
  const Integer_cochains a = combinatorial_cohomology_basis(basis);
  Refined_cochain cochain(basis.indexed_mesh(), a, start.original_target());
  std::vector<Integer_vector> prescribed(ne);
  std::vector<std::pair<double, int>> by_length;
  for(int e = 0; e < ne; ++e) {
    const std::size_t i = static_cast<std::size_t>(start.layout().edge_source(e)), j = static_cast<std::size_t>(start.layout().edge_target(e));
    const auto it = layout.edge_walks.find({std::min(i, j), std::max(i, j)});
    if(it == layout.edge_walks.end()) {
      std::ostringstream s;
      s << "embedding a generated layout: layout edge " << e << " (" << i << ", " << j << ") is not an edge of the generated layout";
      throw Invalid_input(s.str());
    }
    std::vector<std::size_t> walk = it->second;
    if(i > j) std::reverse(walk.begin(), walk.end());
    prescribed[e] = cochain.offset_of_original_vertices(walk);
    double length = 0;
    for(std::size_t k = 0; k + 1 < walk.size(); ++k)
      length += internal::layout::vdist(basis.indexed_mesh().points[walk[k]], basis.indexed_mesh().points[walk[k + 1]]);
    by_length.push_back({length, e});
  }
  std::sort(by_length.begin(), by_length.end());
  std::vector<int> order;
  for(const auto& p : by_length) order.push_back(p.second);
  Layout_transfer_result R = embed_in_prescribed_classes(start, cochain, prescribed, order, options);
  if(options.compare_with_shortest_paths) internal::compare_with_shortest_paths(basis.indexed_mesh(), a, start, R);
  R.time_s = internal::seconds_since(t0);
  return R;
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_TRANSFER_LAYOUT_H
