// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Compatible cut graphs (thesis 5.5.4, Fig. 5.15): given a homology map M from A to B, cut
// both surfaces into disks along 2g simple loops from a root vertex that meet only at the
// root, leave and enter it in the same cyclic order on both surfaces, and lie in the classes
// [c] on A and M[c] on B; then parametrize both disks onto the same regular 4g-gon and overlay
// them into a homeomorphism A -> B, written as a vertex-to-point map.
//
// Design (see doc/Surface_map_topology/compatible_cut_graphs.md):
// - The cyclic order ("rotation") of the 4g loop ends at the root is read off A's tree-cotree
//   decomposition (2.3.4): contracting the shortest-path tree to the root leaves a one-vertex,
//   one-face graph whose loops are the bridge edges, i.e. the basis loops. The order of the
//   bridge ends along the boundary of the contracted tree is that rotation.
// - The loops are traced one at a time on each surface by A* on the covering graph V x Z^{2g}
//   (as in homology_constrained_paths.h), avoiding the loops found before, on a surface refined
//   on demand: edges with both ends on the cut graph are split (so that earlier loops cannot
//   wall in a region), and each loop end goes into the sector of the root the rotation
//   prescribes, through any free halfedge there (a link edge is split when a sector has no
//   room). When the shortest walk visits a vertex twice (a touching, not simple loop), the loop
//   is searched again by a search that never extends a walk to one of its own vertices (simple
//   by construction, a heuristic); blocking the touching vertices is the fallback.
// - One vertex, 2g loops, and a rotation with one face make the complement a disk (Euler
//   characteristic), on A and on B alike, whatever the classes; the classes make the overlay
//   induce M on homology.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_COMPATIBLE_CUT_GRAPH_H
#define CGAL_SURFACE_MAP_TOPOLOGY_COMPATIBLE_CUT_GRAPH_H

#include <CGAL/Surface_map_topology/cohomology_basis.h>
#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/homology_basis.h>
#include <CGAL/Surface_map_topology/infer_homology_map.h>
#include <CGAL/Surface_map_topology/integer_matrix.h>
#include <CGAL/Surface_map_topology/intersection_form.h>
#include <CGAL/Surface_map_topology/parameters.h>
#include <CGAL/Surface_map_topology/patch_parametrization.h>
#include <CGAL/Surface_map_topology/surface_maps.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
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
/// A system of 2g simple loops at a root vertex that meet only at the root (one side of a
/// compatible cut graph). Indices refer to the indexed mesh of the homology basis it was built
/// with (`Homology_basis::indexed_mesh()`).
struct Cut_loop_system {
  /// The root vertex.
  int root = -1;
  /// Loop i as halfedge indices, from the root back to the root.
  std::vector<std::vector<int>> loops;
  /// The homology class of loop i in the basis' coefficients (exact lattice offset).
  std::vector<Integer_vector> classes;
  /// Euclidean length of loop i.
  std::vector<double> lengths;
  /// Loop i as points (its vertices, root first and last), for drawing.
  std::vector<std::vector<std::array<double, 3>>> polylines;
  /// The out-halfedge of the root of each loop end: entry 2i is the first halfedge of loop i,
  /// entry 2i+1 the opposite of its last halfedge.
  std::vector<int> end_halfedges;
  /// Cover states created by all searches.
  std::size_t states = 0;
  /// States settled by the Dijkstras of the projected A* bounds (one-dimensional covers).
  std::size_t bound_states = 0;
  /// Searches repeated because a walk visited a vertex twice.
  int simplicity_retries = 0;
  /// Searches for walks that never revisit a vertex, run when the shortest walk in a class
  /// touched itself (the simple-loop search of `compatible_cut_graph()`).
  int simple_searches = 0;
  /// Vertices visited twice, summed over the shortest walks that touched themselves.
  std::size_t touching_vertices = 0;
  /// Edges traversed twice (in either direction), summed over the shortest walks that touched
  /// themselves: a walk that runs out and back along one path (a doubled band) has many.
  std::size_t doubled_edges = 0;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Result of `compatible_cut_graph()`.
struct Compatible_cut_graph_result {
  /// Whether both loop systems were found and the map was built; `status` says why not.
  bool success = false;
  /// "ok", or the reason there is no map.
  std::string status;
  /// Genus g of both surfaces.
  int genus = 0;
  /// The homology map M the loops follow: loop i of A is in class e_i of A's basis, loop i of
  /// B in class M e_i of B's basis.
  Integer_matrix homology_matrix;
  /// The cyclic order of the loop ends at the root, counterclockwise: code 2i is the start of
  /// loop i, 2i+1 its end (same on A and B).
  std::vector<int> rotation;
  /// The loops on A.
  Cut_loop_system on_a;
  /// The loops on B.
  Cut_loop_system on_b;
  /// The homeomorphism: one point on B per vertex of A (`.vtpm` convention).
  std::vector<Barycentric_point> forward;
  /// Its inverse, the overlay the other way: one point on A per vertex of B.
  std::vector<Barycentric_point> inverse;
  /// Wall-clock seconds of the homology inference (the overload that takes a map; else 0).
  double inference_seconds = 0;
  /// Wall-clock seconds spent tracing the loops on both surfaces (searches and refinement).
  double search_seconds = 0;
  /// Wall-clock seconds of the cuts, the two disk parametrizations and both overlays.
  double overlay_seconds = 0;
  /// Vertices of A's cut disk (after the chord splits).
  std::size_t disk_vertices_a = 0;
  /// Vertices of B's cut disk (after the chord splits).
  std::size_t disk_vertices_b = 0;
  /// Triangles of A's cut disk (after the chord splits).
  std::size_t disk_triangles_a = 0;
  /// Triangles of B's cut disk (after the chord splits).
  std::size_t disk_triangles_b = 0;
  /// Edges of A split because both ends lay on the cut (else a triangle could be degenerate).
  int chord_splits_a = 0;
  /// Edges of B split because both ends lay on the cut.
  int chord_splits_b = 0;
  /// Edges of the root's link on A split to give a sector of the root room for a loop end.
  int root_splits_a = 0;
  /// Edges of the root's link on B split to give a sector of the root room for a loop end.
  int root_splits_b = 0;
  /// Edges of A split while tracing because both ends lay on the loops found before (walls).
  int wall_splits_a = 0;
  /// Edges of B split while tracing because both ends lay on the loops found before (walls).
  int wall_splits_b = 0;
  /// Inverted triangles of the two disk parametrizations (exact orientation test).
  std::size_t inverted_faces = 0;
  /// Degenerate triangles of the two disk parametrizations (exact orientation test).
  std::size_t degenerate_faces = 0;
  /// Interior vertices of A whose parameter point fell outside every triangle of B's disk.
  std::size_t outside_locations = 0;
  /// Interior vertices of B whose parameter point fell outside every triangle of A's disk.
  std::size_t inverse_outside_locations = 0;
  /// Exact check: the loops' intersection numbers equal Omega_A on A and M^T Omega_B M on B.
  bool intersections_match = false;
  /// The map is a homeomorphism of the cut disks: success, both parametrizations injective.
  /// \return whether it is
  bool is_homeomorphism() const { return success && inverted_faces == 0 && degenerate_faces == 0; }
};

namespace internal {
namespace cut_graph {

using Vec3 = std::array<double, 3>;

// Integer cocycle values per halfedge (sign by direction), edges x 2g row-major.
struct Cover {
  const Indexed_mesh* m = nullptr;
  int n = 0; // 2g
  std::vector<int> cocycle;
  int step(int h, int i) const {
    const int v = cocycle[static_cast<std::size_t>(Indexed_mesh::edge(h)) * n + i];
    return (h & 1) ? -v : v;
  }
};

template <class FaceGraph>
Cover make_cover(const Homology_basis<FaceGraph>& basis) {
  Cover c;
  c.m = &basis.indexed_mesh();
  c.n = static_cast<int>(basis.size());
  const Integer_cochains a = combinatorial_cohomology_basis(basis);
  c.cocycle.assign(static_cast<std::size_t>(c.m->num_edges()) * c.n, 0);
  for(int e = 0; e < c.m->num_edges(); ++e)
    for(int i = 0; i < c.n; ++i) {
      if(a(e, i) > std::numeric_limits<int>::max() || a(e, i) < std::numeric_limits<int>::min())
        throw Numerical_error("compatible cut graph: cocycle value does not fit into 32 bits");
      c.cocycle[static_cast<std::size_t>(e) * c.n + i] = static_cast<int>(a(e, i));
    }
  return c;
}

// A combination of original vertices (at most the three of one original face).
using Original_point = std::vector<std::pair<int, double>>;

inline Original_point combine(const Original_point& p, double s, const Original_point& q, double t) {
  Original_point r;
  for(const auto& x : p) r.emplace_back(x.first, s * x.second);
  for(const auto& x : q) r.emplace_back(x.first, t * x.second);
  return r;
}

// The surface as it is refined while the loops are traced (on-demand refinement): edges are
// split at their midpoints, the integer cocycles are extended to the new edges (closed on
// every triangle, so that every walk keeps its class), original vertices keep their indices and
// new vertices are combinations of original ones. `Refined_surface` is its indexed snapshot.
struct Refined_surface {
  Indexed_mesh mesh;
  std::vector<int> cocycle; // edges x n
  int n = 0;
  int root = -1;
  int original_vertices = 0;
  int root_splits = 0; // link edges split to make room for loop ends
  int wall_splits = 0; // edges split because both ends lay on the cut graph
  std::vector<Original_point> original;
  Cover cover() const {
    Cover c;
    c.m = &mesh;
    c.n = n;
    c.cocycle = cocycle;
    return c;
  }
};

class Refinable_surface {
public:
  explicit Refinable_surface(const Cover& c) : n_(c.n), original_vertices_(c.m->num_vertices()) {
    const Indexed_mesh& m = *c.m;
    points_ = m.points;
    for(int v = 0; v < m.num_vertices(); ++v) original_.push_back({{v, 1.0}});
    for(int f = 0; f < m.num_faces(); ++f) faces_.push_back(m.triangle(f));
    for(int h = 0; h < m.num_halfedges(); h += 2) {
      std::vector<int> x(n_);
      for(int i = 0; i < n_; ++i) x[i] = c.step(h, i);
      set(m.source(h), m.target(h), std::move(x));
    }
  }

  static std::uint64_t key(int a, int b) {
    if(a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
  }

  // Splits the given edges (vertex pairs) at their midpoints in one pass over the faces: a
  // triangle with one, two or three split edges becomes two, three or four triangles.
  void split_edges(const std::vector<std::pair<int, int>>& edges) {
    std::unordered_map<std::uint64_t, int> mid;
    for(const auto& e : edges) {
      const int lo = std::min(e.first, e.second), hi = std::max(e.first, e.second);
      if(!mid.emplace(key(lo, hi), static_cast<int>(points_.size())).second) continue;
      const Vec3 &p = points_[lo], &q = points_[hi];
      points_.push_back({{(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2}});
      original_.push_back(combine(original_[lo], 0.5, original_[hi], 0.5));
      // The halves: a(lo->mid) = a(lo->hi), a(mid->hi) = 0.
      std::vector<int> x = get(lo, hi);
      set(static_cast<int>(points_.size()) - 1, hi, std::vector<int>(n_, 0));
      set(lo, static_cast<int>(points_.size()) - 1, std::move(x));
    }
    std::vector<std::array<int, 3>> next;
    for(const auto& t : faces_) {
      std::array<int, 3> m;
      int count = 0;
      for(int c = 0; c < 3; ++c) {
        auto it = mid.find(key(t[c], t[(c + 1) % 3]));
        m[c] = it == mid.end() ? -1 : it->second;
        count += m[c] >= 0;
      }
      if(count == 0) {
        next.push_back(t);
        continue;
      }
      // A potential of the cocycle on the triangle gives the values of the new inner edges.
      std::unordered_map<int, std::vector<int>> phi;
      phi[t[0]] = std::vector<int>(n_, 0);
      phi[t[1]] = get(t[0], t[1]);
      phi[t[2]] = get(t[0], t[2]);
      for(int c = 0; c < 3; ++c)
        if(m[c] >= 0) {
          std::vector<int> x = phi[t[c]];
          const std::vector<int> y = get(t[c], m[c]);
          for(int i = 0; i < n_; ++i) x[i] += y[i];
          phi[m[c]] = x;
        }
      std::vector<std::array<int, 3>> pieces;
      if(count == 3) {
        pieces = {{{t[0], m[0], m[2]}}, {{m[0], t[1], m[1]}}, {{m[2], m[1], t[2]}}, {{m[0], m[1], m[2]}}};
      } else {
        int r = 0;
        if(count == 1) while(m[r] < 0) ++r;
        else while(m[r] < 0 || m[(r + 1) % 3] < 0) ++r;
        const int a = t[r], b = t[(r + 1) % 3], c = t[(r + 2) % 3], mab = m[r], mbc = m[(r + 1) % 3];
        if(count == 1) pieces = {{{a, mab, c}}, {{mab, b, c}}};
        else pieces = {{{mab, b, mbc}}, {{a, mab, mbc}}, {{a, mbc, c}}};
      }
      for(const auto& q : pieces) {
        for(int c = 0; c < 3; ++c) {
          const int x = q[c], y = q[(c + 1) % 3];
          if(value_.count(key(x, y))) continue;
          std::vector<int> d(n_);
          for(int i = 0; i < n_; ++i) d[i] = phi[y][i] - phi[x][i];
          set(x, y, std::move(d));
        }
        next.push_back(q);
      }
    }
    faces_ = std::move(next);
    for(const auto& e : mid) value_.erase(e.first); // the split edges are gone (needed above)
  }

  // The indexed snapshot (halfedge indices change with every refinement).
  Refined_surface snapshot(int root) const {
    Refined_surface r;
    r.n = n_;
    r.root = root;
    r.original_vertices = original_vertices_;
    r.original = original_;
    std::vector<std::vector<int>> polygons;
    for(const auto& f : faces_) polygons.push_back({f[0], f[1], f[2]});
    r.mesh = build_indexed_mesh(points_, polygons);
    r.cocycle.assign(static_cast<std::size_t>(r.mesh.num_edges()) * n_, 0);
    for(int e = 0; e < r.mesh.num_edges(); ++e) {
      const std::vector<int> x = get(r.mesh.source(2 * e), r.mesh.target(2 * e));
      std::copy(x.begin(), x.end(), r.cocycle.begin() + static_cast<std::ptrdiff_t>(e) * n_);
    }
    return r;
  }

private:
  std::vector<int> get(int a, int b) const {
    std::vector<int> x = value_.at(key(a, b));
    if(a > b)
      for(int& y : x) y = -y;
    return x;
  }
  void set(int a, int b, std::vector<int> x) {
    if(a > b)
      for(int& y : x) y = -y;
    value_[key(a, b)] = std::move(x);
  }

  int n_ = 0;
  int original_vertices_ = 0;
  std::vector<Vec3> points_;
  std::vector<Original_point> original_;
  std::vector<std::array<int, 3>> faces_;
  std::unordered_map<std::uint64_t, std::vector<int>> value_; // cocycle of a->b for a < b
};

// Out-halfedges of v in counterclockwise order, starting at `first`.
inline std::vector<int> ccw_fan(const Indexed_mesh& m, int first) {
  std::vector<int> fan;
  int h = first;
  do {
    fan.push_back(h);
    h = m.ccw_rotated(h);
  } while(h != first);
  return fan;
}

// The rotation of A's tree-cotree loops at the contracted tree (see the file comment): a walk
// around the shortest-path tree, sweeping counterclockwise at each vertex, recording the ends
// of the bridge edges. Bridge i (halfedge 2e from s to t) gives code 2i at s and 2i+1 at t.
template <class FaceGraph>
std::vector<int> rotation_of_tree_cotree(const Homology_basis<FaceGraph>& basis) {
  const Indexed_mesh& m = basis.indexed_mesh();
  const int root = basis.base_vertex_index();
  const Shortest_path_tree tree = shortest_path_tree(m, root);
  std::vector<double> loop_length;
  const std::vector<int> bridges = bridge_edges(m, tree, loop_length);
  std::vector<int> code(m.num_halfedges(), -1);
  for(std::size_t i = 0; i < basis.size(); ++i) {
    if(bridges[i] != basis.bridge_edge(i)) throw Numerical_error("compatible cut graph: the tree-cotree decomposition is not reproducible");
    code[Indexed_mesh::halfedge(bridges[i])] = static_cast<int>(2 * i);
    code[Indexed_mesh::halfedge(bridges[i]) + 1] = static_cast<int>(2 * i + 1);
  }
  std::vector<int> rotation;
  struct Frame {
    std::vector<int> fan;
    std::size_t next = 0;
  };
  std::vector<Frame> stack;
  stack.push_back({ccw_fan(m, m.out_halfedge[root]), 0});
  while(!stack.empty()) {
    Frame& f = stack.back();
    if(f.next == f.fan.size()) {
      stack.pop_back();
      continue;
    }
    const int h = f.fan[f.next++];
    if(tree.parent_halfedge[m.target(h)] == h) {
      // Descend: at the child, sweep from just after the edge back to the parent.
      std::vector<int> fan = ccw_fan(m, Indexed_mesh::opposite(h));
      fan.erase(fan.begin());
      stack.push_back({std::move(fan), 0});
    } else if(code[h] >= 0) {
      rotation.push_back(code[h]);
    }
  }
  return rotation;
}

// A* on the cover V x Z^{2g} for a loop at `root` with prescribed class `goal`, avoiding
// blocked vertices, leaving the root through one of `starts` and returning so that the
// opposite of the last halfedge is one of the halfedges flagged in `end_ok`.
struct Loop_search_result {
  bool found = false;
  bool state_limit = false;
  std::vector<int> halfedges;
  double length = 0;
  std::size_t states = 0;
};

struct Key_hash {
  std::size_t operator()(const std::vector<int>& k) const {
    std::uint64_t x = 1469598103934665603ull;
    for(int c : k) x = (x ^ static_cast<std::uint32_t>(c)) * 1099511628211ull;
    return static_cast<std::size_t>(x ^ (x >> 29));
  }
};

// `bound(w, offset)` is an admissible, consistent lower bound on the rest of the walk from
// state (w, offset) (infinite: the goal cannot be reached from there).
//
// With `simple`, a state is never extended to a vertex on its own walk (its chain of parents):
// every walk found then visits each vertex once, i.e. it is a simple loop. Each state keeps the
// one walk that reached it first, so this search is no longer exact (a state reached first by a
// walk that blocks every continuation hides the others); it is the answer to shortest walks that
// meet themselves however the obstacles move (the half twist of the double torus: the shortest
// walk of loop 1's class on B is a figure-eight, two lobes through one vertex).
template <class Bound>
Loop_search_result search_loop(const Cover& cover, const Bound& bound, int root, const std::vector<char>& blocked,
                               const std::vector<int>& starts, const std::vector<char>& end_ok, const Integer_vector& goal,
                               double cutoff, std::size_t max_states, bool simple = false) {
  const Indexed_mesh& m = *cover.m;
  const int n = cover.n;
  const int stride = n + 1;
  Loop_search_result r;
  std::vector<int> keys;
  std::vector<double> dist;
  std::vector<int> parent_state, parent_halfedge;
  std::vector<char> closed;
  std::unordered_map<std::vector<int>, int, Key_hash> index;
  auto state_of = [&](const std::vector<int>& k) {
    auto [it, inserted] = index.emplace(k, static_cast<int>(dist.size()));
    if(inserted) {
      keys.insert(keys.end(), k.begin(), k.end());
      dist.push_back(std::numeric_limits<double>::infinity());
      parent_state.push_back(-1);
      parent_halfedge.push_back(Indexed_mesh::null);
      closed.push_back(0);
    }
    return it->second;
  };
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> q;
  std::vector<int> key(stride);
  auto relax = [&](int parent, int h, const int* offset, double g) {
    const int w = m.target(h);
    key[0] = w;
    for(int i = 0; i < n; ++i) key[1 + i] = (offset ? offset[i] : 0) + cover.step(h, i);
    auto it = index.find(key);
    if(it != index.end() && (closed[it->second] || g >= dist[it->second])) return true;
    const double lower = bound(w, key.data() + 1);
    if(!std::isfinite(lower)) return true;
    if(it == index.end() && index.size() >= max_states) return false;
    const int t = it != index.end() ? it->second : state_of(key);
    dist[t] = g;
    parent_state[t] = parent;
    parent_halfedge[t] = h;
    q.emplace(g + lower, t);
    return true;
  };
  for(int s : starts) {
    const int w = m.target(s);
    if(w == root || blocked[w]) continue;
    if(!relax(-1, s, nullptr, m.length(s))) { r.state_limit = true; break; }
  }
  int reached = -1;
  // on_walk[v] == s + 1: v lies on the walk of state s (the closed states' walks are fixed).
  std::vector<int> on_walk(simple ? static_cast<std::size_t>(m.num_vertices()) : 0, 0);
  while(!q.empty() && !r.state_limit) {
    const auto [f, s] = q.top();
    q.pop();
    if(closed[s]) continue;
    if(f >= cutoff) break;
    closed[s] = 1;
    const int v = keys[static_cast<std::size_t>(s) * stride];
    if(v == root) {
      reached = s;
      break;
    }
    if(simple)
      for(int t = s; t >= 0; t = parent_state[t]) on_walk[keys[static_cast<std::size_t>(t) * stride]] = s + 1;
    const int first = m.out_halfedge[v];
    int h = first;
    do {
      const int w = m.target(h);
      bool ok = !blocked[w] && (!simple || on_walk[w] != s + 1);
      if(w == root) {
        ok = end_ok[Indexed_mesh::opposite(h)] != 0;
        for(int i = 0; i < n && ok; ++i)
          ok = keys[static_cast<std::size_t>(s) * stride + 1 + i] + cover.step(h, i) == goal(i);
      }
      if(ok && !relax(s, h, &keys[static_cast<std::size_t>(s) * stride + 1], dist[s] + m.length(h))) {
        r.state_limit = true;
        break;
      }
      h = m.cw_rotated(h);
    } while(h != first);
  }
  r.states = index.size();
  if(reached < 0) return r;
  r.found = true;
  r.length = dist[reached];
  for(int s = reached; s >= 0; s = parent_state[s]) r.halfedges.push_back(parent_halfedge[s]);
  std::reverse(r.halfedges.begin(), r.halfedges.end());
  return r;
}

// Unconstrained distances to the root through unblocked vertices: an admissible, consistent
// A* heuristic for every walk the search may take.
inline std::vector<double> distances_to_root(const Indexed_mesh& m, int root, const std::vector<char>& blocked) {
  std::vector<double> d(m.num_vertices(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> q;
  d[root] = 0;
  q.emplace(0.0, root);
  while(!q.empty()) {
    const auto [dv, v] = q.top();
    q.pop();
    if(dv > d[v] || (v != root && blocked[v])) continue;
    const int first = m.out_halfedge[v];
    int h = first;
    do {
      const int w = m.target(h);
      const double dw = dv + m.length(h);
      if(w != root && dw < d[w]) {
        d[w] = dw;
        if(!blocked[w]) q.emplace(dw, w);
      }
      h = m.cw_rotated(h);
    } while(h != first);
  }
  return d;
}

// Stronger A* bounds than the plain distance to the root, which ignores the class: for each
// coordinate i, the exact distance from (root, 0) on the one-dimensional cover V x Z of
// cocycle i alone, through free vertices. Projecting (v, o) to (v, o_i) sends every walk of the
// full cover to a walk of the same length there, and the cover graph is symmetric, so
// D_i(v, o_i - goal_i) bounds the rest of any walk from (v, o) to (root, goal) from below. Each
// Dijkstra stops after `budget` settled states; a state it did not settle is at least as far as
// the last settled one, which keeps the bound admissible and consistent.
class Projected_bound {
public:
  Projected_bound(const Cover& cover, int root, const std::vector<char>& blocked, std::size_t budget) {
    for(int i = 0; i < cover.n; ++i) tables_.push_back(dijkstra(cover, root, blocked, budget, i));
  }

  // The bound at vertex v with lattice offset `offset` for a loop of class `goal`.
  double operator()(int v, const int* offset, const Integer_vector& goal) const {
    double bound = 0;
    for(std::size_t i = 0; i < tables_.size(); ++i) {
      const Table& t = tables_[i];
      const long x = offset[i] - static_cast<long>(goal(static_cast<Eigen::Index>(i)));
      auto it = t.distance.find(key(v, x));
      bound = std::max(bound, it == t.distance.end() ? t.radius : it->second);
    }
    return bound;
  }

  // States settled by all the Dijkstras.
  std::size_t states() const {
    std::size_t s = 0;
    for(const Table& t : tables_) s += t.distance.size();
    return s;
  }

private:
  struct Table {
    std::unordered_map<std::uint64_t, double> distance;
    double radius = std::numeric_limits<double>::infinity();
  };

  static std::uint64_t key(int v, long x) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)) << 32) | static_cast<std::uint32_t>(static_cast<std::int32_t>(x));
  }

  static Table dijkstra(const Cover& cover, int root, const std::vector<char>& blocked, std::size_t budget, int i) {
    const Indexed_mesh& m = *cover.m;
    Table t;
    std::unordered_map<std::uint64_t, double> tentative;
    using Entry = std::pair<double, std::pair<int, long>>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> q;
    q.push({0.0, {root, 0}});
    tentative[key(root, 0)] = 0;
    while(!q.empty()) {
      const auto [d, state] = q.top();
      q.pop();
      const auto [v, x] = state;
      if(t.distance.count(key(v, x))) continue;
      if(t.distance.size() == budget) {
        t.radius = d;
        break;
      }
      t.distance.emplace(key(v, x), d);
      if(v == root && !(x == 0 && d == 0)) continue; // walks do not pass through the root
      const int first = m.out_halfedge[v];
      int h = first;
      do {
        const int w = m.target(h);
        if(w == root || !blocked[w]) {
          const long y = x + cover.step(h, i);
          const double dw = d + m.length(h);
          auto [it, inserted] = tentative.emplace(key(w, y), dw);
          if(inserted || dw < it->second) {
            it->second = dw;
            q.push({dw, {w, y}});
          }
        }
        h = m.cw_rotated(h);
      } while(h != first);
    }
    return t;
  }

  std::vector<Table> tables_;
};

// Vertices a walk visits twice (the root, at both ends, excepted).
inline std::vector<int> repeated_vertices(const Indexed_mesh& m, const std::vector<int>& walk) {
  std::vector<int> seen;
  for(std::size_t k = 0; k + 1 < walk.size(); ++k) seen.push_back(m.target(walk[k]));
  std::sort(seen.begin(), seen.end());
  std::vector<int> repeated;
  for(std::size_t k = 1; k < seen.size(); ++k)
    if(seen[k] == seen[k - 1] && (repeated.empty() || repeated.back() != seen[k])) repeated.push_back(seen[k]);
  return repeated;
}

// Edges a walk traverses more than once, in either direction.
inline std::size_t doubled_edges(const std::vector<int>& walk) {
  std::vector<int> edges;
  for(int h : walk) edges.push_back(Indexed_mesh::edge(h));
  std::sort(edges.begin(), edges.end());
  std::size_t doubled = 0;
  for(std::size_t k = 1; k < edges.size(); ++k)
    if(edges[k] == edges[k - 1] && (k < 2 || edges[k - 1] != edges[k - 2])) ++doubled;
  return doubled;
}

// Loops of one side traced one after another on a surface refined on demand. Two refinements
// keep every later loop possible (5.5.4 needs the loops to exist; a plain vertex-blocking search
// fails on the double-torus twists because earlier loops wall in the start of a later one):
// - Walls: every edge that is not a loop edge but has both ends on the cut graph (the root, the
//   loops traced so far, and the vertices blocked for the current search) is split. The cut
//   graph is then a full subcomplex, so the complement deformation retracts onto the subcomplex
//   of the free vertices: the free vertices of the complement form a connected graph that carries
//   all of the complement's homology, and no region can be walled in.
// - Room at the root: the ends of a loop are not fixed in advance. Each goes into the sector of
//   the root (between the ends placed so far) that the rotation prescribes, through any free
//   halfedge of that sector; a sector with too few free halfedges gets one more by splitting an
//   edge of the root's link.
// Loops in a prescribed class then always exist: the complement of loops with independent
// classes is connected, and two partial loop systems with the same rotation and classes differ
// by a homeomorphism whose effect on the next loop's class is a cycle of the complement.
struct Loop_tracing {
  explicit Loop_tracing(const Cover& c, int r) : surface(c), root(r), loops(static_cast<std::size_t>(c.n)) {
    snap = surface.snapshot(root);
  }
  Refinable_surface surface;
  Refined_surface snap; // the current indexed snapshot
  int root = -1;
  std::vector<std::vector<int>> loops; // vertex sequences from the root to the root; empty: not traced
  int root_splits = 0;
  int wall_splits = 0;
  void split(const std::vector<std::pair<int, int>>& edges) {
    surface.split_edges(edges);
    snap = surface.snapshot(root);
  }
};

// The root, the inner vertices of the loops traced so far, and `extra`.
inline std::vector<char> cut_vertices(const Loop_tracing& t, const std::vector<int>& extra) {
  std::vector<char> cut(t.snap.mesh.num_vertices(), 0);
  cut[t.root] = 1;
  for(const auto& loop : t.loops)
    for(int v : loop) cut[v] = 1;
  for(int v : extra) cut[v] = 1;
  return cut;
}

// Splits the walls (see above); returns whether there were any.
inline bool split_walls(Loop_tracing& t, const std::vector<int>& extra) {
  const Indexed_mesh& m = t.snap.mesh;
  const std::vector<char> cut = cut_vertices(t, extra);
  std::vector<char> loop_edge(m.num_edges(), 0);
  for(const auto& loop : t.loops)
    for(std::size_t k = 0; k + 1 < loop.size(); ++k) {
      const int h = m.find_halfedge(loop[k], loop[k + 1]);
      if(h == Indexed_mesh::null) throw Numerical_error("compatible cut graph: a refinement split a loop edge");
      loop_edge[Indexed_mesh::edge(h)] = 1;
    }
  std::vector<std::pair<int, int>> walls;
  for(int e = 0; e < m.num_edges(); ++e)
    if(!loop_edge[e] && cut[m.source(2 * e)] && cut[m.target(2 * e)]) walls.emplace_back(m.source(2 * e), m.target(2 * e));
  if(walls.empty()) return false;
  t.split(walls);
  t.wall_splits += static_cast<int>(walls.size());
  return true;
}

// The free root halfedges through which loop k may leave (`starts`) and return (`ends`): the
// sectors between the ends placed so far that the rotation prescribes for codes 2k and 2k+1.
// Returns false, with the link edge to split in `split`, when a sector has too little room.
inline bool choose_ends(const Loop_tracing& t, const std::vector<char>& cut, const std::vector<int>& rotation, int k,
                        std::vector<int>& starts, std::vector<int>& ends, std::pair<int, int>& split) {
  const Indexed_mesh& m = t.snap.mesh;
  const std::vector<int> fan = ccw_fan(m, m.out_halfedge[t.root]);
  const int d = static_cast<int>(fan.size()), ends_total = static_cast<int>(rotation.size());
  std::vector<int> code_at(d, -1), position_of_code(ends_total, -1), rank(ends_total, -1);
  for(int j = 0; j < ends_total; ++j) rank[rotation[j]] = j;
  for(int p = 0; p < d; ++p)
    for(std::size_t i = 0; i < t.loops.size(); ++i) {
      const auto& loop = t.loops[i];
      if(loop.empty()) continue;
      if(m.target(fan[p]) == loop[1]) code_at[p] = static_cast<int>(2 * i);
      if(m.target(fan[p]) == loop[loop.size() - 2]) code_at[p] = static_cast<int>(2 * i + 1);
    }
  for(int p = 0; p < d; ++p)
    if(code_at[p] >= 0) position_of_code[code_at[p]] = p;
  // The placed end that precedes code c in the rotation (-1: none placed).
  auto predecessor = [&](int c) {
    for(int j = 1; j < ends_total; ++j) {
      const int e = rotation[(rank[c] - j + ends_total) % ends_total];
      if(e / 2 != k && position_of_code[e] >= 0) return e;
    }
    return -1;
  };
  // Free halfedges of the sector after fan position p (after position -1: the whole fan).
  auto sector = [&](int p, int& first) {
    std::vector<int> free;
    first = p < 0 ? 0 : p;
    for(int j = p < 0 ? 0 : 1; j < d; ++j) {
      const int h = fan[(first + j) % d];
      if(code_at[(first + j) % d] >= 0) break;
      if(!cut[m.target(h)]) free.push_back(h);
    }
    return free;
  };
  const int ps = predecessor(2 * k), pe = predecessor(2 * k + 1);
  int first_s = 0, first_e = 0;
  const std::vector<int> fs = sector(ps < 0 ? -1 : position_of_code[ps], first_s);
  const std::vector<int> fe = sector(pe < 0 ? -1 : position_of_code[pe], first_e);
  auto room = [&](int first) {
    split = {m.target(fan[first]), m.target(fan[(first + 1) % d])};
    return false;
  };
  if(ps != pe) {
    if(fs.empty()) return room(first_s);
    if(fe.empty()) return room(first_e);
    starts = fs;
    ends = fe;
    return true;
  }
  // Both ends in one sector: the one the rotation meets first takes the first half.
  if(fs.size() < 2) return room(first_s);
  bool start_first = true;
  if(ps >= 0)
    for(int j = 1; j < ends_total; ++j) {
      const int e = rotation[(rank[ps] + j) % ends_total];
      if(e / 2 == k) {
        start_first = e == 2 * k;
        break;
      }
    }
  const std::size_t half = fs.size() / 2;
  std::vector<int> a(fs.begin(), fs.begin() + static_cast<std::ptrdiff_t>(half)), b(fs.begin() + static_cast<std::ptrdiff_t>(half), fs.end());
  starts = start_first ? a : b;
  ends = start_first ? b : a;
  return true;
}

// Traces loop k (class `goal`) on the refined surface. A shortest walk that visits a vertex
// twice is answered by the simple-loop search (see search_loop); when that finds nothing, the
// touching vertices are blocked (and the walls around them split) and both searches repeated.
inline bool trace_loop(Loop_tracing& t, const std::vector<int>& rotation, int k, const Integer_vector& goal,
                       std::size_t max_states, int max_retries, bool projected_bound, Cut_loop_system& system,
                       std::string& status) {
  std::vector<int> extra;
  for(int attempt = 0; attempt <= max_retries; ++attempt) {
    std::vector<int> starts, ends;
    std::pair<int, int> split;
    for(;;) {
      if(split_walls(t, extra)) continue;
      if(choose_ends(t, cut_vertices(t, extra), rotation, k, starts, ends, split)) break;
      t.split({split});
      ++t.root_splits;
    }
    const Indexed_mesh& m = t.snap.mesh;
    const Cover cover = t.snap.cover();
    const std::vector<char> blocked = cut_vertices(t, extra);
    std::vector<char> end_ok(m.num_halfedges(), 0);
    for(int h : ends) end_ok[h] = 1;
    const std::vector<double> plain = distances_to_root(m, t.root, blocked);
    Loop_search_result best;
    if(projected_bound) {
      const Projected_bound projected(cover, t.root, blocked, 4 * static_cast<std::size_t>(m.num_vertices()));
      system.bound_states += projected.states();
      best = search_loop(cover, [&](int w, const int* offset) { return std::max(plain[w], projected(w, offset, goal)); }, t.root,
                         blocked, starts, end_ok, goal, std::numeric_limits<double>::infinity(), max_states);
    } else {
      best = search_loop(cover, [&](int w, const int*) { return plain[w]; }, t.root, blocked, starts, end_ok, goal,
                         std::numeric_limits<double>::infinity(), max_states);
    }
    system.states += best.states;
    if(best.state_limit) {
      status = "loop " + std::to_string(k) + ": the cover search reached the state limit (" + std::to_string(max_states) + ")";
      return false;
    }
    if(!best.found) {
      status = "loop " + std::to_string(k) + ": no loop in the prescribed class avoids the loops found before";
      return false;
    }
    std::vector<int> repeated = repeated_vertices(m, best.halfedges);
    if(!repeated.empty()) {
      // The shortest walk touches itself: search again for a walk that never revisits a vertex
      // (see search_loop); blocking the touching vertices is the fallback when it finds none.
      ++system.simple_searches;
      system.touching_vertices += repeated.size();
      system.doubled_edges += doubled_edges(best.halfedges);
      Loop_search_result simple = search_loop(cover, [&](int w, const int*) { return plain[w]; }, t.root, blocked, starts, end_ok,
                                              goal, std::numeric_limits<double>::infinity(), max_states, true);
      system.states += simple.states;
      if(simple.found && repeated_vertices(m, simple.halfedges).empty()) {
        best = std::move(simple);
        repeated.clear();
      }
    }
    if(!repeated.empty()) {
      // Block the vertex and its free neighbours: a contractible obstacle (the walls around it
      // are split next), which moves the touching point further than one vertex would.
      for(int v : repeated) {
        extra.push_back(v);
        const int first = m.out_halfedge[v];
        int h = first;
        do {
          if(!blocked[m.target(h)]) extra.push_back(m.target(h));
          h = m.cw_rotated(h);
        } while(h != first);
      }
      ++system.simplicity_retries;
      continue;
    }
    std::vector<int>& loop = t.loops[static_cast<std::size_t>(k)];
    loop.push_back(t.root);
    for(int h : best.halfedges) loop.push_back(m.target(h));
    return true;
  }
  status = "loop " + std::to_string(k) + ": no simple loop after " + std::to_string(max_retries) + " repeated searches";
  return false;
}

// The loops as halfedges of the final refined surface, with their classes, lengths, drawings
// and ends; checks exactly that the ends at the root are in the order of the rotation.
inline void record_loops(const Loop_tracing& t, const std::vector<int>& rotation, const char* side, Cut_loop_system& system) {
  const Indexed_mesh& m = t.snap.mesh;
  const Cover cover = t.snap.cover();
  const int n = cover.n;
  system.root = t.root;
  system.loops.assign(n, {});
  system.classes.assign(n, Integer_vector::Zero(n));
  system.lengths.assign(n, 0.0);
  system.polylines.assign(n, {});
  system.end_halfedges.assign(2 * n, -1);
  for(int i = 0; i < n; ++i) {
    const auto& loop = t.loops[static_cast<std::size_t>(i)];
    for(std::size_t k = 0; k + 1 < loop.size(); ++k) {
      const int h = m.find_halfedge(loop[k], loop[k + 1]);
      system.loops[i].push_back(h);
      system.lengths[i] += m.length(h);
      for(int j = 0; j < n; ++j) system.classes[i](j) += cover.step(h, j);
    }
    for(int v : loop) system.polylines[i].push_back(m.points[v]);
    system.end_halfedges[2 * i] = system.loops[i].front();
    system.end_halfedges[2 * i + 1] = Indexed_mesh::opposite(system.loops[i].back());
  }
  std::vector<int> seen;
  for(int h : ccw_fan(m, system.end_halfedges[static_cast<std::size_t>(rotation[0])]))
    for(int c = 0; c < 2 * n; ++c)
      if(system.end_halfedges[c] == h) seen.push_back(c);
  if(seen != rotation) throw Numerical_error(std::string("compatible cut graph: the loop ends on ") + side + " are not in the prescribed order");
}

// All 2g loops of one side, loop i in class column i of `classes`, on `surface` (the input
// refined on demand). The loops are traced in the order 0, 1, ..., 2g-1; when a loop is not
// found (a shortest walk in its class keeps touching itself), the whole system is traced again
// in other orders (reversed, then the cyclic shifts), at most `orders` times. Returns false
// (with `status`) when no order succeeds within the limits.
inline bool find_loop_system(const Cover& original, int root, const std::vector<int>& rotation, const Integer_matrix& classes,
                             std::size_t max_states, int max_retries, bool projected_bound, bool progress, const char* side,
                             Refined_surface& surface, Cut_loop_system& system, std::string& status, int orders = 4) {
  const int n = original.n;
  std::vector<std::vector<int>> candidates;
  std::vector<int> order(n);
  for(int k = 0; k < n; ++k) order[k] = k;
  candidates.push_back(order);
  candidates.emplace_back(order.rbegin(), order.rend());
  for(int shift = 1; shift < n; ++shift) {
    std::vector<int> o(n);
    for(int k = 0; k < n; ++k) o[k] = (k + shift) % n;
    candidates.push_back(o);
  }
  std::size_t states = 0, bound_states = 0;
  int retries = 0, simple_searches = 0, tried = 0;
  std::size_t touching = 0, doubled = 0;
  for(int attempt = 0; attempt < std::min<int>(orders, static_cast<int>(candidates.size())); ++attempt) {
    ++tried;
    Loop_tracing t(original, root);
    system = Cut_loop_system();
    bool ok = true;
    for(int k : candidates[attempt]) {
      if(!trace_loop(t, rotation, k, classes.col(k), max_states, max_retries, projected_bound, system, status)) {
        status = std::string("surface ") + side + ", " + status;
        ok = false;
        break;
      }
      if(progress)
        std::cerr << "compatible cut graph: " << side << " loop " << k << ": " << t.loops[k].size() - 1 << " edges, "
                  << system.states << " states so far, " << system.simple_searches << " simple-loop searches, " << t.wall_splits << " wall and " << t.root_splits << " root splits"
                  << std::endl;
    }
    states += system.states;
    bound_states += system.bound_states;
    retries += system.simplicity_retries;
    simple_searches += system.simple_searches;
    touching += system.touching_vertices;
    doubled += system.doubled_edges;
    if(!ok) {
      if(system.states >= max_states || status.find("state limit") != std::string::npos) break;
      if(progress) std::cerr << "compatible cut graph: " << status << "; trying another order" << std::endl;
      continue;
    }
    record_loops(t, rotation, side, system);
    system.states = states;
    system.bound_states = bound_states;
    system.simplicity_retries = retries;
    system.simple_searches = simple_searches;
    system.touching_vertices = touching;
    system.doubled_edges = doubled;
    surface = t.snap;
    surface.root_splits = t.root_splits;
    surface.wall_splits = t.wall_splits;
    return true;
  }
  system.states = states;
  status += " (" + std::to_string(tried) + (tried == 1 ? " order" : " orders") + " of the loops tried)";
  return false;
}

// One cut disk: the mesh cut along the loops (cut vertices duplicated, one copy per sector),
// with the edges whose two ends lie on the cut split at their midpoints.
struct Cut_disk {
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
  std::vector<Original_point> original;     // per disk vertex: the point as a combination of original vertices
  std::vector<int> corners;                 // root copies in counterclockwise boundary order, from the sector after rotation[0]
  std::vector<int> corner_sectors;          // the sector (position in the rotation) of each corner
  int chord_splits = 0;
};

inline Cut_disk cut_along_loops(const Indexed_mesh& m, const std::vector<Original_point>& original, const Cut_loop_system& s,
                                const std::vector<int>& rotation) {
  Cut_disk d;
  const int nv = m.num_vertices();
  std::vector<char> on_cut(nv, 0), cut_edge(m.num_edges(), 0);
  for(const auto& loop : s.loops)
    for(int h : loop) {
      cut_edge[Indexed_mesh::edge(h)] = 1;
      on_cut[m.source(h)] = 1;
    }
  for(int v = 0; v < nv; ++v) {
    d.points.push_back(m.points[v]);
    d.original.push_back(original[v]);
  }
  // corner[h]: disk vertex of source(h) in face(h).
  std::vector<int> corner(m.num_halfedges(), -1);
  std::vector<int> root_copy(rotation.size(), -1);
  for(int v = 0; v < nv; ++v) {
    if(m.is_isolated(v)) continue;
    int h0 = m.out_halfedge[v];
    if(v == s.root) h0 = s.end_halfedges[rotation[0]];
    else if(on_cut[v])
      for(int h : ccw_fan(m, h0))
        if(cut_edge[Indexed_mesh::edge(h)]) { h0 = h; break; }
    int sector = 0, copy = v;
    for(int h : ccw_fan(m, h0)) {
      if(on_cut[v] && h != h0 && cut_edge[Indexed_mesh::edge(h)]) {
        ++sector;
        copy = static_cast<int>(d.points.size());
        d.points.push_back(m.points[v]);
        d.original.push_back(original[v]);
      }
      if(v == s.root) root_copy[sector] = copy;
      corner[h] = copy;
    }
  }
  std::vector<std::array<int, 3>> tris;
  for(int f = 0; f < m.num_faces(); ++f) {
    const int h = m.face_halfedge[f];
    tris.push_back({{corner[h], corner[m.next(h)], corner[m.next(m.next(h))]}});
  }
  // Chords: interior edges of the cut mesh with both ends on its boundary.
  std::unordered_map<std::uint64_t, int> directed;
  auto key = [](int a, int b) { return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b); };
  for(const auto& t : tris)
    for(int c = 0; c < 3; ++c) directed[key(t[c], t[(c + 1) % 3])] = 1;
  std::vector<char> on_boundary(d.points.size(), 0);
  std::vector<int> next_on_boundary(d.points.size(), -1);
  for(const auto& t : tris)
    for(int c = 0; c < 3; ++c)
      if(!directed.count(key(t[(c + 1) % 3], t[c]))) {
        on_boundary[t[c]] = on_boundary[t[(c + 1) % 3]] = 1;
        next_on_boundary[t[c]] = t[(c + 1) % 3];
      }
  std::unordered_map<std::uint64_t, int> midpoint;
  auto split = [&](int a, int b) {
    if(!on_boundary[a] || !on_boundary[b] || !directed.count(key(b, a))) return -1;
    const std::uint64_t k = key(std::min(a, b), std::max(a, b));
    auto it = midpoint.find(k);
    if(it != midpoint.end()) return it->second;
    const int id = static_cast<int>(d.points.size());
    d.points.push_back({{(d.points[a][0] + d.points[b][0]) / 2, (d.points[a][1] + d.points[b][1]) / 2,
                         (d.points[a][2] + d.points[b][2]) / 2}});
    d.original.push_back(combine(d.original[a], 0.5, d.original[b], 0.5));
    midpoint.emplace(k, id);
    ++d.chord_splits;
    return id;
  };
  for(const auto& t : tris) {
    std::array<int, 3> mid;
    int count = 0;
    for(int c = 0; c < 3; ++c) count += (mid[c] = split(t[c], t[(c + 1) % 3])) >= 0;
    if(count == 0) { d.triangles.push_back(t); continue; }
    if(count == 3) {
      d.triangles.push_back({{t[0], mid[0], mid[2]}});
      d.triangles.push_back({{mid[0], t[1], mid[1]}});
      d.triangles.push_back({{mid[2], mid[1], t[2]}});
      d.triangles.push_back({{mid[0], mid[1], mid[2]}});
      continue;
    }
    // Rotate so that edge 0 (t[0], t[1]) is split and, with two splits, edge 1 as well.
    int r = 0;
    if(count == 1) while(mid[r] < 0) ++r;
    else while(mid[r] < 0 || mid[(r + 1) % 3] < 0) ++r;
    const int a = t[r], b = t[(r + 1) % 3], c = t[(r + 2) % 3];
    const int mab = mid[r], mbc = mid[(r + 1) % 3];
    if(count == 1) {
      d.triangles.push_back({{a, mab, c}});
      d.triangles.push_back({{mab, b, c}});
    } else {
      d.triangles.push_back({{mab, b, mbc}});
      d.triangles.push_back({{a, mab, mbc}});
      d.triangles.push_back({{a, mbc, c}});
    }
  }
  // Corners in counterclockwise boundary order (the boundary is unchanged by the splits).
  std::vector<int> sector_of(d.points.size(), -1);
  for(std::size_t k = 0; k < root_copy.size(); ++k) sector_of[root_copy[k]] = static_cast<int>(k);
  int v = root_copy[0];
  std::size_t guard = 0;
  do {
    if(sector_of[v] >= 0) {
      d.corners.push_back(v);
      d.corner_sectors.push_back(sector_of[v]);
    }
    v = next_on_boundary[v];
  } while(v >= 0 && v != root_copy[0] && ++guard <= d.points.size());
  if(v != root_copy[0]) throw Numerical_error("compatible cut graph: the cut surface has no single boundary loop");
  return d;
}

// A combination of original vertices of one face, as a `.vtpm` point.
inline Barycentric_point to_point(const Indexed_mesh& m, std::vector<std::pair<int, double>> terms) {
  std::sort(terms.begin(), terms.end());
  std::vector<std::pair<int, double>> t;
  for(const auto& x : terms) {
    if(x.second <= 0) continue;
    if(!t.empty() && t.back().first == x.first) t.back().second += x.second;
    else t.push_back(x);
  }
  auto weight = [&](int v) {
    for(const auto& x : t)
      if(x.first == v) return x.second;
    return 0.0;
  };
  int h = Indexed_mesh::null;
  if(t.size() == 1) {
    h = Indexed_mesh::opposite(m.out_halfedge[t[0].first]);
  } else if(t.size() == 2) {
    h = m.find_halfedge(t[0].first, t[1].first);
  } else if(t.size() == 3) {
    for(int k = 0; k < 3 && h == Indexed_mesh::null; ++k) // either orientation of the triangle
      for(const auto& uw : {std::make_pair(t[k].first, t[(k + 1) % 3].first), std::make_pair(t[(k + 1) % 3].first, t[k].first)}) {
        const int g = m.find_halfedge(uw.first, uw.second);
        if(h == Indexed_mesh::null && g != Indexed_mesh::null && m.target(m.next(g)) == t[(k + 2) % 3].first) h = g;
      }
  }
  if(h == Indexed_mesh::null || m.is_boundary(h))
    throw Numerical_error("compatible cut graph: a mapped point does not lie on one triangle of the target");
  double total = 0;
  for(const auto& x : t) total += x.second;
  Barycentric_point p;
  p.from = m.source(h);
  p.to = m.target(h);
  p.alpha = weight(p.to) / total;
  p.beta = weight(m.target(m.next(h))) / total;
  return p;
}

// Normalized arc length at each vertex of a loop (entry k: at the source of halfedge k).
inline std::vector<double> arc_lengths(const Indexed_mesh& m, const std::vector<int>& loop) {
  std::vector<double> acc{0.0};
  for(int h : loop) acc.push_back(acc.back() + m.length(h));
  for(double& a : acc) a = acc.back() > 0 ? a / acc.back() : 0.0;
  return acc;
}

// The overlay of the cut disk of X onto that of Y: one point of Y's original surface per
// original vertex of X (indices kept by the refinement). The root goes to the root, a vertex on
// loop i to the point at the same relative arc length on loop i of Y, every other vertex through
// its parameter point to the triangle of Y's disk that contains it (exact point location);
// `outside` counts the parameter points that fell outside every triangle.
inline std::vector<Barycentric_point> overlay(const Refined_surface& sx, const Cut_loop_system& lx, const Patch_parametrization& px,
                                              const Refined_surface& sy, const Cut_loop_system& ly, const Cut_disk& dy,
                                              const Patch_parametrization& py, const Indexed_mesh& original_y, std::size_t& outside) {
  const Indexed_mesh& rx = sx.mesh;
  const Indexed_mesh& ry = sy.mesh;
  const std::size_t n = lx.loops.size();
  std::vector<int> loop_of(rx.num_vertices(), -1), position(rx.num_vertices(), -1);
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t k = 1; k < lx.loops[i].size(); ++k) {
      loop_of[rx.source(lx.loops[i][k])] = static_cast<int>(i);
      position[rx.source(lx.loops[i][k])] = static_cast<int>(k);
    }
  std::vector<std::vector<double>> arc_x, arc_y;
  for(std::size_t i = 0; i < n; ++i) {
    arc_x.push_back(arc_lengths(rx, lx.loops[i]));
    arc_y.push_back(arc_lengths(ry, ly.loops[i]));
  }
  const Patch_point_locator locator(py);
  std::vector<Barycentric_point> image(static_cast<std::size_t>(sx.original_vertices));
  outside = 0;
  for(int v = 0; v < sx.original_vertices; ++v) {
    if(rx.is_isolated(v)) continue;
    Original_point terms;
    if(v == sx.root) {
      terms = sy.original[static_cast<std::size_t>(sy.root)];
    } else if(loop_of[v] >= 0) {
      const int i = loop_of[v];
      const double t = arc_x[i][static_cast<std::size_t>(position[v])];
      const auto& acc = arc_y[i];
      std::size_t k = static_cast<std::size_t>(std::upper_bound(acc.begin(), acc.end(), t) - acc.begin());
      k = std::min(std::max<std::size_t>(k, 1), acc.size() - 1);
      const double len = acc[k] - acc[k - 1];
      const double x = len > 0 ? std::min(1.0, std::max(0.0, (t - acc[k - 1]) / len)) : 0.0;
      const int h = ly.loops[i][k - 1];
      terms = combine(sy.original[ry.source(h)], 1 - x, sy.original[ry.target(h)], x);
    } else {
      const Patch_location loc = locator.locate(px.uv_of(v));
      if(!loc.inside) ++outside;
      for(int c = 0; c < 3; ++c) terms = combine(terms, 1.0, dy.original[static_cast<std::size_t>(loc.vertices[c])], loc.weights[c]);
    }
    image[static_cast<std::size_t>(v)] = to_point(original_y, terms);
  }
  return image;
}

} // namespace cut_graph
} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// The cyclic order of the ends of the basis loops at the base vertex once the shortest-path
/// tree of the tree-cotree decomposition (2.3.4) is contracted: code 2i is where loop i leaves
/// the root, 2i+1 where it returns, counterclockwise. Loops in the classes of the basis loops
/// that meet only at the root in this order cut the surface into one disk.
/// \tparam FaceGraph a model of `FaceListGraph`
/// \param basis a homology basis (its tree is recomputed, deterministically)
/// \return the 4g end codes in counterclockwise order
/// Complexity: O(|E| log |E|).
template <class FaceGraph>
std::vector<int> tree_cotree_rotation(const Homology_basis<FaceGraph>& basis) {
  return internal::cut_graph::rotation_of_tree_cotree(basis);
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Builds compatible cut graphs on A and B for the homology map `M` (thesis 5.5.4) and their
/// overlay, a homeomorphism A -> B.
///
/// Loop i on A lies in the class of basis loop i of `basis_a`, loop i on B in class M e_i of
/// `basis_b`; all loops are simple, meet only at the roots (A: the base vertex of `basis_a`; B:
/// `root_b`) and leave and enter them in the order `tree_cotree_rotation(basis_a)`, so both
/// surfaces are cut into a disk bounded by the same 4g-gon. The loops are traced one after
/// another on surfaces refined on demand (edges between loops split, room made in the root's
/// sectors), which guarantees that every later loop still exists. Both disks are parametrized onto
/// the regular 4g-gon (corners: the copies of the root; sides: the loops, by arc length), the
/// vertices of A on a loop go to the point at the same relative arc length on the loop of B,
/// the others through the common polygon (exact point location); the inverse map B -> A is
/// the same overlay the other way.
/// \tparam SourceMesh, TargetMesh models of `FaceListGraph` (closed triangle surfaces)
/// \tparam NamedParameters a sequence of named parameters
/// \param basis_a homology basis of A (its base vertex is A's root)
/// \param basis_b homology basis of B (the classes on B refer to it)
/// \param M the homology map, 2g x 2g, with M^T Omega_B M = Omega_A
/// \param root_b the root on B (vertex index of `basis_b`'s indexed mesh)
/// \param np `node_limit` (cover states per loop search, default 1000000),
///   `parametrization_weights` (default mean value), `progress` (default false).
/// \throws Invalid_input on genus 0, different genera, a matrix of the wrong size or not
///   symplectic, or a root that is not a vertex.
/// \return `success == false` with a `status` when a loop cannot be found within the limits.
/// Complexity: 2g A* searches per surface on the cover, two sparse solves, point location.
template <class SourceMesh, class TargetMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Compatible_cut_graph_result compatible_cut_graph(const Homology_basis<SourceMesh>& basis_a,
                                                 const Homology_basis<TargetMesh>& basis_b, const Integer_matrix& M,
                                                 int root_b, const NamedParameters& np = parameters::default_values()) {
  using namespace internal::cut_graph;
  const int g = basis_a.genus();
  if(g != basis_b.genus())
    throw Invalid_input("compatible cut graph: genus mismatch: the source has genus " + std::to_string(g) + ", the target genus " +
                        std::to_string(basis_b.genus()));
  if(g == 0)
    throw Invalid_input("compatible cut graph: the surfaces have genus 0; there are no loops to cut along "
                        "(use surface_map_from_layouts for spheres)");
  if(M.rows() != 2 * g || M.cols() != 2 * g)
    throw Invalid_input("compatible cut graph: the homology matrix is " + std::to_string(M.rows()) + " x " +
                        std::to_string(M.cols()) + ", expected 2g x 2g = " + std::to_string(2 * g) + " x " + std::to_string(2 * g));
  const Integer_matrix omega_a = intersection_form(basis_a), omega_b = intersection_form(basis_b);
  if(!is_symplectic(M, omega_a, omega_b))
    throw Invalid_input("compatible cut graph: the homology matrix is not symplectic (M^T Omega_B M != Omega_A); it is not "
                        "the homology map of a homeomorphism");
  const internal::Indexed_mesh& ma = basis_a.indexed_mesh();
  const internal::Indexed_mesh& mb = basis_b.indexed_mesh();
  if(root_b < 0 || root_b >= mb.num_vertices() || mb.is_isolated(root_b))
    throw Invalid_input("compatible cut graph: root " + std::to_string(root_b) + " is not a vertex of the target (" +
                        std::to_string(mb.num_vertices()) + " vertices)");
  internal::require_triangles(ma, "compatible cut graph");
  internal::require_triangles(mb, "compatible cut graph");
  const std::size_t max_states = internal::parameter_or(np, internal_np::node_limit, std::size_t(1000000));
  const bool progress = internal::parameter_or(np, internal_np::progress, false);
  Parametrization_options popt;
  popt.weights = internal::parameter_or(np, internal_np::parametrization_weights, Parametrization_weights::mean_value);
  const int max_retries = 40;

  Compatible_cut_graph_result r;
  r.genus = g;
  r.homology_matrix = M;
  r.rotation = internal::cut_graph::rotation_of_tree_cotree(basis_a);
  Refined_surface sa, sb;
  const Integer_matrix identity = Integer_matrix::Identity(2 * g, 2 * g);
  const auto search_start = std::chrono::steady_clock::now();
  // The plain bound: the projected one creates 8-13x fewer cover states but its Dijkstras cost
  // more than they save (benchmark_compatible_cut_graph: 3-6x the time on the reference data).
  const bool projected = false;
  if(!find_loop_system(make_cover(basis_a), basis_a.base_vertex_index(), r.rotation, identity, max_states, max_retries, projected,
                       progress, "A", sa, r.on_a, r.status))
    return r;
  if(!find_loop_system(make_cover(basis_b), root_b, r.rotation, M, max_states, max_retries, projected, progress, "B", sb, r.on_b,
                       r.status))
    return r;
  r.search_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - search_start).count();
  r.root_splits_a = sa.root_splits;
  r.root_splits_b = sb.root_splits;
  r.wall_splits_a = sa.wall_splits;
  r.wall_splits_b = sb.wall_splits;
  const auto overlay_start = std::chrono::steady_clock::now();
  const internal::Indexed_mesh& ra = sa.mesh;
  const internal::Indexed_mesh& rb = sb.mesh;
  // Exact check: intersection numbers of the embedded loops (on the refined meshes).
  const Integer_matrix expected_b = exact_product(exact_product(M.transpose(), omega_b), M);
  r.intersections_match = expected_b == omega_a;
  for(int i = 0; i < 2 * g; ++i)
    for(int j = 0; j < 2 * g; ++j) {
      if(intersection_number(ra, r.on_a.loops[i], r.on_a.loops[j]) != omega_a(i, j)) r.intersections_match = false;
      if(intersection_number(rb, r.on_b.loops[i], r.on_b.loops[j]) != expected_b(i, j)) r.intersections_match = false;
    }

  const Cut_disk da = cut_along_loops(ra, sa.original, r.on_a, r.rotation);
  const Cut_disk db = cut_along_loops(rb, sb.original, r.on_b, r.rotation);
  if(da.corner_sectors != db.corner_sectors)
    throw Numerical_error("compatible cut graph: the two cut disks have different boundary words");
  if(static_cast<int>(da.corners.size()) != 4 * g)
    throw Numerical_error("compatible cut graph: the cut disk has " + std::to_string(da.corners.size()) + " corners, expected 4g");
  r.chord_splits_a = da.chord_splits;
  r.chord_splits_b = db.chord_splits;
  const std::vector<Uv> polygon = regular_polygon(4 * g);
  auto ids = [](std::size_t n) {
    std::vector<int> v(n);
    for(std::size_t i = 0; i < n; ++i) v[i] = static_cast<int>(i);
    return v;
  };
  const Patch_parametrization pa = parametrize_disk(da.points, da.triangles, ids(da.triangles.size()), da.corners, polygon, popt);
  const Patch_parametrization pb = parametrize_disk(db.points, db.triangles, ids(db.triangles.size()), db.corners, polygon, popt);
  r.disk_vertices_a = da.points.size();
  r.disk_vertices_b = db.points.size();
  r.disk_triangles_a = da.triangles.size();
  r.disk_triangles_b = db.triangles.size();
  r.inverted_faces = pa.inverted_faces + pb.inverted_faces;
  r.degenerate_faces = pa.degenerate_faces + pb.degenerate_faces;
  if(progress)
    std::cerr << "compatible cut graph: disks parametrized (" << r.inverted_faces << " inverted, " << r.degenerate_faces
              << " degenerate triangles)" << std::endl;

  r.forward = overlay(sa, r.on_a, pa, sb, r.on_b, db, pb, mb, r.outside_locations);
  r.inverse = overlay(sb, r.on_b, pb, sa, r.on_a, da, pa, ma, r.inverse_outside_locations);
  r.overlay_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - overlay_start).count();
  r.success = true;
  r.status = "ok";
  return r;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Infers the homology map of `map` (`infer_homology_map()`) and builds the compatible cut
/// graphs and their overlay for it (see the overload above). The root on A is the base vertex
/// of A's basis, the root on B the vertex nearest to the image of A's root under `map` (the
/// largest barycentric weight; the base vertex of B's basis if the root is unmapped).
/// \tparam SourceMesh, TargetMesh models of `FaceListGraph` (closed triangle surfaces)
/// \tparam NamedParameters a sequence of named parameters
/// \param a the source surface A
/// \param b the target surface B
/// \param map a vertex-to-point map from A to B
/// \param np those of `infer_homology_map()` (`base_vertex` pair, `time_limit`, `objective`,
///   `progress`) and of the overload above.
/// \return the loop systems and the map, as the overload above (with the inferred M)
/// \throws Invalid_input as `infer_homology_map()` (genus mismatch, a map that does not fit),
///   and when the inferred matrix is not symplectic (the solver stopped early).
/// Complexity: that of `infer_homology_map()` plus that of the overload above.
template <class SourceMesh, class TargetMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Compatible_cut_graph_result compatible_cut_graph(const SourceMesh& a, const TargetMesh& b, const Vertex_to_point_map& map,
                                                 const NamedParameters& np = parameters::default_values()) {
  if(map.number_of_source_vertices() != static_cast<std::size_t>(num_vertices(a)) ||
     map.number_of_target_vertices() != static_cast<std::size_t>(num_vertices(b)))
    throw Invalid_input("compatible cut graph: the map is from " + std::to_string(map.number_of_source_vertices()) + " to " +
                        std::to_string(map.number_of_target_vertices()) + " vertices, the meshes have " +
                        std::to_string(num_vertices(a)) + " and " + std::to_string(num_vertices(b)));
  const auto inference_start = std::chrono::steady_clock::now();
  const auto inferred = infer_homology_map(a, b, map, np);
  const double inference_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - inference_start).count();
  if(inferred.genus == 0)
    throw Invalid_input("compatible cut graph: the surfaces have genus 0; there are no loops to cut along");
  if(!inferred.symplectic)
    throw Invalid_input("compatible cut graph: homology inference gave no symplectic matrix (status " + inferred.status + ")");
  const int root_a = inferred.basis_a.base_vertex_index();
  int root_b = inferred.basis_b.base_vertex_index();
  if(map.point(static_cast<std::size_t>(root_a)).is_mapped()) {
    const std::array<int, 3> t = map.triangle(static_cast<std::size_t>(root_a));
    const std::array<double, 3> w = map.weights(static_cast<std::size_t>(root_a));
    root_b = t[static_cast<std::size_t>(std::max_element(w.begin(), w.end()) - w.begin())];
  }
  Compatible_cut_graph_result r = compatible_cut_graph(inferred.basis_a, inferred.basis_b, inferred.homology_matrix, root_b, np);
  r.inference_seconds = inference_seconds;
  return r;
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_COMPATIBLE_CUT_GRAPH_H
