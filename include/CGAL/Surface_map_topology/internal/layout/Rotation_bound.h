// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A lower bound of the sound path model that sees the layout's rotation system (issue 7, thesis
// 4.3.4 and 4.4.3): the candidate paths of a state leave their landmarks in any direction of
// their sectors, while the paths of a completion leave every landmark in the layout's cyclic
// order, through distinct first steps. Per landmark, the cheapest cyclically ordered choice of
// first steps (each edge's distance with that first step) bounds half of the edges' costs.
// Proof: doc/Surface_map_topology/branch_and_bound.md, "Rotation bound".
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_ROTATION_BOUND_H
#define CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_ROTATION_BOUND_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/shortest_paths.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {
namespace internal {
namespace layout {

/// Outcome of `rotation_bound()`.
struct Rotation_bound {
  double bound = 0;              ///< the bound (at least `candidate_bound`)
  double candidate_bound = 0;    ///< c(M) + sum of the candidates' graph costs (4.4.3)
  std::size_t searches = 0;      ///< path searches (one per edge, one per edge end and first step)
  int raised_landmarks = 0;      ///< landmarks whose ordered choice exceeds their candidates' sum
  bool blocked = false;          ///< some edge has no path (a dead end)
};

/// The cheapest choice of strictly cyclically increasing slots for items 0..m-1 (item i at slot
/// k costs `cost[i][k]`, infinite if not allowed) among S slots: the minimum over the first
/// item's slot of a dynamic program over the positions after it. Infinite if none exists.
/// \param cost m rows of S costs
/// \return the minimum total cost
inline double cheapest_cyclic_assignment(const std::vector<std::vector<double>>& cost) {
  const double inf = std::numeric_limits<double>::infinity();
  const int m = static_cast<int>(cost.size());
  if(m == 0) return 0;
  const int S = static_cast<int>(cost[0].size());
  if(m > S) return inf;
  double best = inf;
  std::vector<double> g(S), h(S);
  for(int a = 0; a < S; ++a) {
    if(!(cost[0][a] < inf)) continue;
    // g[p]: cheapest cost of the items so far with the last one at position p (slot (a + p) % S).
    std::fill(g.begin(), g.end(), inf);
    g[0] = cost[0][a];
    for(int i = 1; i < m; ++i) {
      double prefix = inf;
      for(int p = 0; p < S; ++p) {
        h[p] = prefix < inf ? prefix + cost[i][(a + p) % S] : inf;
        prefix = std::min(prefix, g[p]);
      }
      std::swap(g, h);
    }
    for(int p = 0; p < S; ++p) best = std::min(best, g[p]);
  }
  return best;
}

/// Runs `f(i, worker)` for i in [0, n) (a thread pool's loop; null: sequential).
using Rotation_runner = std::function<void(int, const std::function<void(int, int)>&)>;

/// The data of the rotation bound of a state: per landmark, the cost matrix of its unembedded
/// layout halfedges (rows, in the layout's counterclockwise rotation) over the first steps of
/// its star (columns: edge step of the k-th outgoing target halfedge counterclockwise at 2k,
/// face step across its face at 2k + 1), each entry the graph distance of the halfedge's edge
/// with that first step at that end (infinite if not allowed), and the candidates.
struct Rotation_costs {
  std::vector<std::vector<std::vector<double>>> cost;  ///< per landmark: rows x 2 deg
  std::vector<double> candidate_sum;                   ///< per landmark: candidates of its rows
  std::vector<double> loops;                           ///< candidates of unembedded loop edges
  double candidate_bound = 0;                          ///< c(M) + sum of all candidates
  std::size_t searches = 0;                            ///< path searches
  bool blocked = false;                                ///< some edge has no path
};

/// Computes `Rotation_costs` of `M` (sound path model); loop edges (both ends at one landmark)
/// get no rows.
/// \param M the state
/// \param searches one searcher per worker of `runner` (restrictions are reset)
/// \param runner parallel loop; null: sequential
/// \return the costs
inline Rotation_costs rotation_costs(const Layout_embedding& M, std::vector<Embedding_path_search>& searches,
                                     const Rotation_runner& runner = Rotation_runner()) {
  const double inf = std::numeric_limits<double>::infinity();
  Rotation_costs out;
  auto loop = [&](int n, const std::function<void(int, int)>& f) {
    if(runner) runner(n, f);
    else for(int i = 0; i < n; ++i) f(i, 0);
  };
  const Halfedge_mesh& mesh = M.mesh();
  const Halfedge_mesh& L = M.layout().mesh;
  const int ne = M.number_of_layout_edges(), nl = M.number_of_layout_vertices();
  auto is_loop = [&](int e) { return M.layout().edge_source(e) == M.layout().edge_target(e); };
  std::vector<double> d(ne, 0.0);
  loop(ne, [&](int e, int t) {
    if(!M.is_embedded(e)) d[e] = searches[t].find(M, e).graph_cost;
  });
  out.candidate_bound = M.cost();
  for(int e = 0; e < ne; ++e)
    if(!M.is_embedded(e)) {
      ++out.searches;
      out.candidate_bound += d[e];
      if(!(d[e] < inf)) out.blocked = true;
      if(is_loop(e)) out.loops.push_back(d[e]);
    }
  if(out.blocked) return out;
  struct Task { int v, row, col, lh, h; bool face; };
  std::vector<Task> tasks;
  out.cost.resize(nl);
  out.candidate_sum.assign(nl, 0.0);
  for(int v = 0; v < nl; ++v) {
    std::vector<int> star;
    const int w = M.landmark(v);
    for(int h = mesh.vertex_out[w], h0 = h;;) {
      star.push_back(h);
      h = mesh.ccw(h);
      if(h == h0) break;
    }
    for(int lh = L.vertex_out[v], l0 = lh; lh >= 0;) {
      const int e = lh >> 1;
      if(!M.is_embedded(e) && !is_loop(e)) {
        const int row = static_cast<int>(out.cost[v].size());
        out.cost[v].push_back(std::vector<double>(2 * star.size(), inf));
        out.candidate_sum[v] += d[e];
        for(std::size_t k = 0; k < star.size(); ++k) {
          tasks.push_back({v, row, static_cast<int>(2 * k), lh, star[k], false});
          if(mesh.face[star[k]] >= 0) tasks.push_back({v, row, static_cast<int>(2 * k + 1), lh, star[k], true});
        }
      }
      lh = L.ccw(lh);
      if(lh == l0) break;
    }
  }
  std::vector<double> value(tasks.size());
  loop(static_cast<int>(tasks.size()), [&](int i, int t) {
    const Task& k = tasks[i];
    searches[t].restrict_end_step(k.lh & 1, k.h, k.face);
    value[i] = searches[t].find(M, k.lh >> 1).graph_cost;
    searches[t].restrict_end_step(-1);
  });
  for(std::size_t i = 0; i < tasks.size(); ++i) out.cost[tasks[i].v][tasks[i].row][tasks[i].col] = value[i];
  out.searches += tasks.size();
  return out;
}

/// The exit nodes of the disk of `rings` rings around target vertex `w` in the original target
/// `T` (the faces incident to vertices at most `rings` - 1 edges from `w`), in counterclockwise
/// order along its boundary (vertex, midpoint of the boundary edge after it, ...), and which
/// faces are inside; false if that region is not a closed disk of interior faces whose closure
/// holds no landmark but `w` (`landmark[x]` >= 0 for landmark vertices x).
inline bool ring_disk(const Halfedge_mesh& T, int w, int rings, const std::vector<int>& landmark, std::vector<int>& exits,
                      std::vector<char>& inside) {
  const int n0 = T.number_of_vertices();
  std::vector<int> hop(n0, -1), queue{w};
  hop[w] = 0;
  inside.assign(T.number_of_faces(), 0);
  std::vector<int> faces;
  for(std::size_t q = 0; q < queue.size(); ++q) {
    const int u = queue[q];
    for(int h = T.vertex_out[u], h0 = h;;) {
      if(T.face[h] < 0) return false;  // touches the target's boundary
      if(!inside[T.face[h]]) { inside[T.face[h]] = 1; faces.push_back(T.face[h]); }
      const int x = T.to[h];
      if(hop[x] < 0 && hop[u] + 1 < rings) { hop[x] = hop[u] + 1; queue.push_back(x); }
      h = T.ccw(h);
      if(h == h0) break;
    }
  }
  // Boundary halfedges (inside face on their left), one outgoing per boundary vertex.
  std::vector<int> out(n0, -1);
  int nb = 0, start = -1;
  std::vector<char> seen_vertex(n0, 0);
  int nv = 0, ne2 = 0;
  for(int f : faces) {
    int h = T.face_he[f];
    for(int k = 0; k < 3; ++k, h = T.next[h]) {
      const int x = T.from(h);
      if(x != w && landmark[x] >= 0) return false;
      if(!seen_vertex[x]) { seen_vertex[x] = 1; ++nv; }
      if(inside[T.face[h ^ 1]]) { ++ne2; continue; }  // interior edge, seen from both sides
      if(out[x] >= 0) return false;  // the boundary touches itself
      out[x] = h;
      ++nb;
      start = h;
    }
  }
  const int edges = ne2 / 2 + nb;
  if(nb == 0 || nv - edges + static_cast<int>(faces.size()) != 1) return false;  // not a disk
  exits.clear();
  int h = start, count = 0;
  do {
    exits.push_back(T.from(h));
    exits.push_back(n0 + Halfedge_mesh::edge(h));
    h = out[T.to[h]];
    if(h < 0 || ++count > nb) return false;
  } while(h != start);
  return count == nb;
}

/// Distances in the empty embedding's graph (`Path_model::original_midpoints`) from `w` to the
/// nodes of the disk `inside` (node index as in `Landmark_distances`), using only arcs in inside
/// faces and along their edges.
inline std::vector<double> disk_distances(const Halfedge_mesh& T, int w, const std::vector<char>& inside) {
  return original_graph_distances(T, w, [&](int f) { return f >= 0 && inside[f]; });
}

/// The disk costs of the rotation bound, independent of the state (empty embedding's graph):
/// per layout vertex v, for the largest number of rings r <= `rings` (r >= 2) whose disk around
/// v's landmark is valid (`ring_disk`), one row per non-loop layout halfedge at v (in the
/// layout's counterclockwise rotation) over the disk's exits, each entry the distance inside the
/// disk to the exit plus the distance from the exit to the edge's other landmark. No rows for a
/// layout vertex without a valid disk.
struct Disk_rotation_table {
  std::vector<std::vector<int>> halfedges;             ///< per layout vertex, its rows' halfedges
  std::vector<std::vector<std::vector<double>>> rows;  ///< per layout vertex, per row, per exit
};

/// Builds the `Disk_rotation_table` of the layout of `M` (its embedded paths are ignored).
/// \param M an embedding (its target, layout and landmarks are used)
/// \param rings the largest number of rings (>= 2)
/// \param table distances from every layout vertex in the empty embedding's graph
/// \return the table
inline Disk_rotation_table disk_rotation_table(const Layout_embedding& M, int rings, const Landmark_distances& table) {
  const Halfedge_mesh& T = M.original_target();
  const Halfedge_mesh& L = M.layout().mesh;
  const int nl = M.number_of_layout_vertices();
  Disk_rotation_table D;
  D.halfedges.resize(nl);
  D.rows.resize(nl);
  std::vector<int> landmark(T.number_of_vertices(), -1);
  for(int l = 0; l < nl; ++l) landmark[M.landmark(l)] = l;
  for(int v = 0; v < nl; ++v) {
    std::vector<int> exits;
    std::vector<char> inside;
    int r = rings;
    while(r >= 2 && !ring_disk(T, M.landmark(v), r, landmark, exits, inside)) --r;
    if(r < 2) continue;
    const std::vector<double> din = disk_distances(T, M.landmark(v), inside);
    for(int lh = L.vertex_out[v], l0 = lh; lh >= 0;) {
      const int e = lh >> 1;
      const int other = (lh & 1) ? M.layout().edge_source(e) : M.layout().edge_target(e);
      const std::vector<double>* row = table.row(other);
      if(other != v && row) {
        std::vector<double> c(exits.size());
        for(std::size_t j = 0; j < exits.size(); ++j) c[j] = din[exits[j]] + (*row)[exits[j]];
        D.halfedges[v].push_back(lh);
        D.rows[v].push_back(std::move(c));
      } else if(other != v) {
        D.halfedges[v].clear();  // no distances to that landmark: no disk part at v
        D.rows[v].clear();
        break;
      }
      lh = L.ccw(lh);
      if(lh == l0) break;
    }
  }
  return D;
}

/// The disk part A_v of the rotation bound at layout vertex `v` in state `M`: the cheapest
/// cyclically ordered choice of distinct exits for v's unembedded halfedges (rows of `D`); 0 if
/// v has no disk or no such choice exists.
/// \param D the table
/// \param M the state
/// \param v a layout vertex
/// \return A_v or 0
inline double disk_rotation_value(const Disk_rotation_table& D, const Layout_embedding& M, int v) {
  std::vector<std::vector<double>> cost;
  for(std::size_t i = 0; i < D.halfedges[v].size(); ++i)
    if(!M.is_embedded(D.halfedges[v][i] >> 1)) cost.push_back(D.rows[v][i]);
  const double a = cheapest_cyclic_assignment(cost);
  return a < std::numeric_limits<double>::infinity() ? a : 0;
}

/// The rotation bound of a state from its candidates and the disks only (no further searches):
/// c(M) + (1/2) sum_v max(C_v, A_v) + the loops' candidates, `bound[e]` the candidate bound of
/// each unembedded edge e. Cheap enough for every state of the branch-and-bound.
/// \param D the table
/// \param M the state
/// \param bound per layout edge, its candidate's graph cost (read for unembedded edges)
/// \return the bound
inline double disk_rotation_state_bound(const Disk_rotation_table& D, const Layout_embedding& M, const std::vector<double>& bound) {
  const Halfedge_mesh& L = M.layout().mesh;
  double half = 0;
  for(int v = 0; v < M.number_of_layout_vertices(); ++v) {
    double c = 0, loops = 0;  // a loop has both of its halfedges at v: counted twice, as in C_v
    for(int lh = L.vertex_out[v], l0 = lh; lh >= 0;) {
      const int e = lh >> 1;
      if(!M.is_embedded(e)) (M.layout().edge_source(e) == M.layout().edge_target(e) ? loops : c) += bound[e];
      lh = L.ccw(lh);
      if(lh == l0) break;
    }
    half += std::max(c, disk_rotation_value(D, M, v)) + loops;
  }
  return M.cost() + 0.5 * half;
}

/// The rotation bound of state `M` (sound path model): c(M) + (1/2) sum over landmarks v of
/// max(A_v, C_v) (+ the loop edges' candidates), where C_v is the sum of the candidates of the
/// unembedded layout halfedges at v and A_v the cheapest assignment of distinct first steps to
/// them, cyclically ordered as in the layout's rotation (`cheapest_cyclic_assignment` of
/// `rotation_costs`), or, with `rings` >= 2, the larger `disk_rotation_value` (first exits from a
/// disk of up to `rings` rings instead of first steps). Each non-loop edge has one halfedge at
/// each of its two landmarks.
/// \param M the state
/// \param searches one searcher per worker of `runner` (sound model; restrictions are reset)
/// \param runner parallel loop; null: sequential
/// \param rings 1: first steps only; r >= 2: also disks of up to r rings
/// \return the bound and statistics
inline Rotation_bound rotation_bound(const Layout_embedding& M, std::vector<Embedding_path_search>& searches,
                                     const Rotation_runner& runner = Rotation_runner(), int rings = 1) {
  const Rotation_costs C = rotation_costs(M, searches, runner);
  std::vector<double> disk(C.cost.size(), 0.0);
  if(rings >= 2 && !C.blocked) {
    const Disk_rotation_table D = disk_rotation_table(M, rings, Landmark_distances(M, std::vector<char>()));
    for(std::size_t v = 0; v < C.cost.size(); ++v) disk[v] = disk_rotation_value(D, M, static_cast<int>(v));
  }
  Rotation_bound out;
  out.candidate_bound = out.bound = C.candidate_bound;
  out.searches = C.searches;
  out.blocked = C.blocked;
  if(C.blocked) return out;
  double half_sum = 0;
  for(std::size_t v = 0; v < C.cost.size(); ++v) {
    // An infeasible assignment would prove a dead end; it is ignored (weaker, safe).
    const double step = cheapest_cyclic_assignment(C.cost[v]);
    const double a = std::max(step < std::numeric_limits<double>::infinity() ? step : 0.0, disk[v]);
    if(a > C.candidate_sum[v]) { half_sum += a; ++out.raised_landmarks; }
    else half_sum += C.candidate_sum[v];
  }
  for(double x : C.loops) half_sum += 2 * x;
  out.bound = std::max(out.candidate_bound, M.cost() + 0.5 * half_sum);
  return out;
}

} // namespace layout
} // namespace internal
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_ROTATION_BOUND_H
