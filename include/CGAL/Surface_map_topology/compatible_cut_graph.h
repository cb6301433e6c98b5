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
// - The root's link is refined until it has room for 4g ends, and the ends are assigned to
//   halfedges spread evenly around the root in the order of the rotation.
// - The loops are found one at a time on each surface by A* on the covering graph V x Z^{2g}
//   (as in homology_constrained_paths.h) between their assigned halfedges, with the vertices of
//   the loops found before (and the first vertices of those to come) blocked. A walk that
//   visits a vertex twice (a touching, not simple loop) is rejected and the search repeated
//   with that vertex blocked.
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
  /// The out-halfedge of the root of each loop end, assigned before the searches: entry 2i is
  /// the first halfedge of loop i, entry 2i+1 the opposite of its last halfedge.
  std::vector<int> end_halfedges;
  /// Cover states created by all searches.
  std::size_t states = 0;
  /// Searches repeated because a walk visited a vertex twice.
  int simplicity_retries = 0;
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
  /// Edges of the root's link on A split so that the root has room for 4g loop ends.
  int root_splits_a = 0;
  /// Edges of the root's link on B split so that the root has room for 4g loop ends.
  int root_splits_b = 0;
  /// Inverted triangles of the two disk parametrizations (exact orientation test).
  std::size_t inverted_faces = 0;
  /// Degenerate triangles of the two disk parametrizations (exact orientation test).
  std::size_t degenerate_faces = 0;
  /// Interior vertices of A whose parameter point fell outside every triangle of B's disk.
  std::size_t outside_locations = 0;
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

// The surface with the root's neighbourhood refined: the edges of the root's link are split
// at their midpoints until the root has at least `min_degree` neighbours, so that the 4g loop
// ends fit into distinct halfedges and can leave the root's star by distinct vertices. The
// cocycles are extended to the new edges (closed on every triangle), original vertices keep
// their indices, new vertices are combinations of original ones.
struct Refined_surface {
  Indexed_mesh mesh;
  std::vector<int> cocycle; // edges x n
  int n = 0;
  int root = -1;
  int original_vertices = 0;
  int splits = 0;
  std::vector<Original_point> original;
  Cover cover() const {
    Cover c;
    c.m = &mesh;
    c.n = n;
    c.cocycle = cocycle;
    return c;
  }
};

inline Refined_surface refine_root(const Cover& c, int root, int min_degree) {
  const Indexed_mesh& m = *c.m;
  const int n = c.n;
  std::vector<Vec3> points = m.points;
  std::vector<std::array<int, 3>> faces;
  for(int f = 0; f < m.num_faces(); ++f) faces.push_back(m.triangle(f));
  auto key = [](int a, int b) { return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b); };
  std::unordered_map<std::uint64_t, std::vector<int>> value; // cocycle of directed edge a->b, a < b
  for(int h = 0; h < m.num_halfedges(); h += 2) {
    std::vector<int> x(n);
    for(int i = 0; i < n; ++i) x[i] = c.step(h, i);
    int a = m.source(h), b = m.target(h);
    if(a > b) {
      std::swap(a, b);
      for(int& y : x) y = -y;
    }
    value[key(a, b)] = x;
  }
  auto get = [&](int a, int b) {
    std::vector<int> x = value.at(key(std::min(a, b), std::max(a, b)));
    if(a > b)
      for(int& y : x) y = -y;
    return x;
  };
  auto set = [&](int a, int b, std::vector<int> x) {
    if(a > b) {
      std::swap(a, b);
      for(int& y : x) y = -y;
    }
    value[key(a, b)] = std::move(x);
  };
  Refined_surface r;
  r.n = n;
  r.root = root;
  r.original_vertices = m.num_vertices();
  for(int v = 0; v < m.num_vertices(); ++v) r.original.push_back({{v, 1.0}});
  auto degree = [&]() {
    int d = 0;
    for(const auto& f : faces) d += f[0] == root || f[1] == root || f[2] == root;
    return d;
  };
  while(degree() < min_degree) {
    std::vector<std::pair<int, int>> link;
    for(const auto& f : faces)
      for(int k = 0; k < 3; ++k)
        if(f[k] == root) link.emplace_back(f[(k + 1) % 3], f[(k + 2) % 3]);
    for(const auto& e : link) {
      const int u = e.first, w = e.second, mid = static_cast<int>(points.size());
      points.push_back({{(points[u][0] + points[w][0]) / 2, (points[u][1] + points[w][1]) / 2, (points[u][2] + points[w][2]) / 2}});
      r.original.push_back(combine(r.original[u], 0.5, r.original[w], 0.5));
      const std::vector<int> uw = get(u, w);
      std::vector<std::array<int, 3>> next;
      for(const auto& f : faces) {
        int k = 0;
        while(k < 3 && !((f[k] == u && f[(k + 1) % 3] == w) || (f[k] == w && f[(k + 1) % 3] == u))) ++k;
        if(k == 3) { next.push_back(f); continue; }
        const int a = f[k], b = f[(k + 1) % 3], z = f[(k + 2) % 3];
        // a(mid->z) = a(a->z) - a(a->mid), with a(u->mid) = a(u->w) and a(mid->w) = 0.
        std::vector<int> mz = get(a, z);
        if(a == u)
          for(int i = 0; i < n; ++i) mz[i] -= uw[i];
        set(mid, z, mz);
        next.push_back({{a, mid, z}});
        next.push_back({{mid, b, z}});
      }
      set(u, mid, uw);
      set(mid, w, std::vector<int>(n, 0));
      faces = std::move(next);
      ++r.splits;
    }
  }
  std::vector<std::vector<int>> polygons;
  for(const auto& f : faces) polygons.push_back({f[0], f[1], f[2]});
  r.mesh = build_indexed_mesh(points, polygons);
  r.cocycle.assign(static_cast<std::size_t>(r.mesh.num_edges()) * n, 0);
  for(int e = 0; e < r.mesh.num_edges(); ++e) {
    const std::vector<int> x = get(r.mesh.source(2 * e), r.mesh.target(2 * e));
    for(int i = 0; i < n; ++i) r.cocycle[static_cast<std::size_t>(e) * n + i] = x[i];
  }
  return r;
}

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

inline Loop_search_result search_loop(const Cover& cover, const std::vector<double>& heuristic, int root,
                                      const std::vector<char>& blocked, const std::vector<int>& starts,
                                      const std::vector<char>& end_ok, const Integer_vector& goal, double cutoff,
                                      std::size_t max_states) {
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
    if(index.size() >= max_states && index.find(key) == index.end()) return false;
    const int t = state_of(key);
    if(!closed[t] && g < dist[t]) {
      dist[t] = g;
      parent_state[t] = parent;
      parent_halfedge[t] = h;
      q.emplace(g + heuristic[w], t);
    }
    return true;
  };
  for(int s : starts) {
    const int w = m.target(s);
    if(w == root || blocked[w] || !std::isfinite(heuristic[w])) continue;
    if(!relax(-1, s, nullptr, m.length(s))) { r.state_limit = true; break; }
  }
  int reached = -1;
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
    const int first = m.out_halfedge[v];
    int h = first;
    do {
      const int w = m.target(h);
      bool ok = !blocked[w];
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

// Finds loop k of a system: class `goal`, from the root halfedge assigned to its start to the
// one assigned to its end, simple, avoiding the loops found before and the first vertices of
// the loops still to come. Returns false (with `status`) when no such loop is found.
inline bool find_loop(const Cover& cover, int root, int k, const Integer_vector& goal, std::vector<char>& blocked,
                      Cut_loop_system& system, std::size_t max_states, int max_retries, std::string& status) {
  const Indexed_mesh& m = *cover.m;
  const int start = system.end_halfedges[2 * k], end = system.end_halfedges[2 * k + 1];
  std::vector<char> local = blocked;
  local[m.target(start)] = local[m.target(end)] = 0;
  std::vector<char> end_ok(m.num_halfedges(), 0);
  end_ok[end] = 1;
  for(int attempt = 0; attempt <= max_retries; ++attempt) {
    const std::vector<double> heuristic = distances_to_root(m, root, local);
    const Loop_search_result best = search_loop(cover, heuristic, root, local, {start}, end_ok, goal,
                                                std::numeric_limits<double>::infinity(), max_states);
    system.states += best.states;
    if(best.state_limit) {
      status = "loop " + std::to_string(k) + ": the cover search reached the state limit (" + std::to_string(max_states) + ")";
      return false;
    }
    if(!best.found) {
      status = "loop " + std::to_string(k) + ": no simple loop in the prescribed class avoids the loops found before";
      return false;
    }
    const std::vector<int> repeated = repeated_vertices(m, best.halfedges);
    if(!repeated.empty()) {
      for(int v : repeated) local[v] = 1;
      ++system.simplicity_retries;
      continue;
    }
    for(std::size_t j = 0; j + 1 < best.halfedges.size(); ++j) blocked[m.target(best.halfedges[j])] = 1;
    system.loops[k] = best.halfedges;
    system.lengths[k] = best.length;
    Integer_vector c = Integer_vector::Zero(cover.n);
    for(int h : best.halfedges)
      for(int i = 0; i < cover.n; ++i) c(i) += cover.step(h, i);
    system.classes[k] = c;
    system.polylines[k].push_back(m.points[root]);
    for(int h : best.halfedges) system.polylines[k].push_back(m.points[m.target(h)]);
    return true;
  }
  status = "loop " + std::to_string(k) + ": no simple loop after " + std::to_string(max_retries) + " repeated searches";
  return false;
}

// All 2g loops of one side: loop i in class column i of `classes`. The 4g loop ends are
// assigned to root halfedges spread evenly around the root in the order of the rotation
// before any search, so that every loop finds its ends free and the cyclic order at the root
// is the rotation by construction (a greedy choice of ends can leave no room between two
// ends for a later loop).
inline bool find_loop_system(const Cover& cover, int root, const std::vector<int>& rotation, const Integer_matrix& classes,
                             std::size_t shift, std::size_t max_states, int max_retries, bool progress, const char* side,
                             Cut_loop_system& system, std::string& status) {
  const Indexed_mesh& m = *cover.m;
  const int n = cover.n;
  system = Cut_loop_system();
  system.root = root;
  system.loops.assign(n, {});
  system.classes.assign(n, Integer_vector());
  system.lengths.assign(n, 0.0);
  system.polylines.assign(n, {});
  system.end_halfedges.assign(2 * n, -1);
  const std::vector<int> fan = ccw_fan(m, m.out_halfedge[root]);
  const std::size_t d = fan.size(), ends = rotation.size();
  if(d < ends) throw Numerical_error("compatible cut graph: the root has fewer halfedges than loop ends");
  std::vector<char> blocked(m.num_vertices(), 0);
  blocked[root] = 1;
  for(std::size_t j = 0; j < ends; ++j) {
    const int h = fan[(j * d / ends + shift) % d];
    system.end_halfedges[static_cast<std::size_t>(rotation[j])] = h;
    blocked[m.target(h)] = 1; // reserved for its own loop
  }
  for(int k = 0; k < n; ++k) {
    if(!find_loop(cover, root, k, classes.col(k), blocked, system, max_states, max_retries, status)) {
      status = std::string("surface ") + side + ", " + status;
      return false;
    }
    if(progress)
      std::cerr << "compatible cut graph: " << side << " loop " << k << ": " << system.loops[k].size() << " edges, length "
                << system.lengths[k] << ", " << system.states << " states so far" << std::endl;
  }
  // Exact check of the construction: the loops use the assigned ends, in the rotation's order.
  std::vector<int> seen;
  for(int h : ccw_fan(m, system.end_halfedges[static_cast<std::size_t>(rotation[0])]))
    for(int c = 0; c < 2 * n; ++c) {
      const int used = c % 2 == 0 ? system.loops[c / 2].front() : Indexed_mesh::opposite(system.loops[c / 2].back());
      if(used == h) seen.push_back(c);
    }
  if(seen != rotation) throw Numerical_error(std::string("compatible cut graph: the loop ends on ") + side + " are not in the prescribed order");
  return true;
}

// A loop system on the surface refined around a root; when a loop cannot be found (earlier
// loops can wall off the reserved first vertex of a later one), the construction is repeated
// with the end assignment shifted by one halfedge, then at the neighbours of the root.
inline bool find_refined_loop_system(const Cover& original, int root, int min_degree, const std::vector<int>& rotation,
                                     const Integer_matrix& classes, std::size_t max_states, int max_retries, int attempts,
                                     bool progress, const char* side, Refined_surface& surface, Cut_loop_system& system,
                                     std::string& status) {
  const Indexed_mesh& m = *original.m;
  std::vector<int> roots{root};
  for(int h : ccw_fan(m, m.out_halfedge[root])) roots.push_back(m.target(h));
  int tried = 0;
  for(int candidate : roots)
    for(std::size_t shift = 0; shift < 2; ++shift) {
      if(tried == attempts) {
        status += " (" + std::to_string(tried) + " attempts)";
        return false;
      }
      ++tried;
      surface = refine_root(original, candidate, min_degree);
      const Cover c = surface.cover();
      if(find_loop_system(c, candidate, rotation, classes, shift, max_states, max_retries, progress, side, system, status))
        return true;
      if(progress) std::cerr << "compatible cut graph: " << status << "; trying again" << std::endl;
    }
  status += " (" + std::to_string(tried) + " attempts)";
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
/// surfaces are cut into a disk bounded by the same 4g-gon. Both disks are parametrized onto
/// the regular 4g-gon (corners: the copies of the root; sides: the loops, by arc length), the
/// vertices of A on a loop go to the point at the same relative arc length on the loop of B,
/// the others through the common polygon (exact point location).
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
  const int attempts = 8;
  const bool progress = internal::parameter_or(np, internal_np::progress, false);
  Parametrization_options popt;
  popt.weights = internal::parameter_or(np, internal_np::parametrization_weights, Parametrization_weights::mean_value);
  const int max_retries = 200;

  Compatible_cut_graph_result r;
  r.genus = g;
  r.homology_matrix = M;
  r.rotation = internal::cut_graph::rotation_of_tree_cotree(basis_a);
  // Room at the roots for 4g distinct loop ends (see `refine_root()`).
  const int min_degree = 8 * g; // every other halfedge free between two loop ends
  Refined_surface sa, sb;
  const Integer_matrix identity = Integer_matrix::Identity(2 * g, 2 * g);
  if(!find_refined_loop_system(make_cover(basis_a), basis_a.base_vertex_index(), min_degree, r.rotation, identity, max_states,
                               max_retries, attempts, progress, "A", sa, r.on_a, r.status))
    return r;
  if(!find_refined_loop_system(make_cover(basis_b), root_b, min_degree, r.rotation, M, max_states, max_retries, attempts,
                               progress, "B", sb, r.on_b, r.status))
    return r;
  r.root_splits_a = sa.splits;
  r.root_splits_b = sb.splits;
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

  // Overlay: original vertices of A (indices kept by the refinement) to points of original B.
  std::vector<int> loop_of(ra.num_vertices(), -1), position(ra.num_vertices(), -1);
  for(int i = 0; i < 2 * g; ++i)
    for(std::size_t k = 1; k < r.on_a.loops[i].size(); ++k) {
      loop_of[ra.source(r.on_a.loops[i][k])] = i;
      position[ra.source(r.on_a.loops[i][k])] = static_cast<int>(k);
    }
  std::vector<std::vector<double>> arc_a, arc_b;
  for(int i = 0; i < 2 * g; ++i) {
    arc_a.push_back(arc_lengths(ra, r.on_a.loops[i]));
    arc_b.push_back(arc_lengths(rb, r.on_b.loops[i]));
  }
  const Patch_point_locator locator(pb);
  r.forward.resize(ma.num_vertices());
  for(int v = 0; v < ma.num_vertices(); ++v) {
    if(ma.is_isolated(v)) continue;
    Original_point terms;
    if(v == sa.root) {
      terms = sb.original[static_cast<std::size_t>(sb.root)];
    } else if(loop_of[v] >= 0) {
      const int i = loop_of[v];
      const double t = arc_a[i][static_cast<std::size_t>(position[v])];
      const auto& acc = arc_b[i];
      std::size_t k = static_cast<std::size_t>(std::upper_bound(acc.begin(), acc.end(), t) - acc.begin());
      k = std::min(std::max<std::size_t>(k, 1), acc.size() - 1);
      const double len = acc[k] - acc[k - 1];
      const double x = len > 0 ? std::min(1.0, std::max(0.0, (t - acc[k - 1]) / len)) : 0.0;
      const int h = r.on_b.loops[i][k - 1];
      terms = combine(sb.original[rb.source(h)], 1 - x, sb.original[rb.target(h)], x);
    } else {
      const Patch_location loc = locator.locate(pa.uv_of(v));
      if(!loc.inside) ++r.outside_locations;
      for(int c = 0; c < 3; ++c) terms = combine(terms, 1.0, db.original[static_cast<std::size_t>(loc.vertices[c])], loc.weights[c]);
    }
    r.forward[v] = to_point(mb, terms);
  }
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
  const auto inferred = infer_homology_map(a, b, map, np);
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
  return compatible_cut_graph(inferred.basis_a, inferred.basis_b, inferred.homology_matrix, root_b, np);
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_COMPATIBLE_CUT_GRAPH_H
