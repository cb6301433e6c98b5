// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A lower bound of the sound path model that sees the layout's rotation system (issue 7, thesis
// 4.3.4 and 4.4.3): the candidate paths of a state leave their landmarks in any direction of
// their sectors, while the paths of a completion leave every landmark in the layout's cyclic
// order, through distinct first steps. Per landmark, the cheapest cyclically ordered choice of
// first steps (each edge's distance with that first step) bounds half of the edges' costs.
// Proof: doc/Surface_map_topology/branch_and_bound.md, "Rotation bound".
// The combined ascent prices that bound's searches and disk distances with the node prices of
// the Lagrangian node-capacity bound (proof: the same page, "Session 7: combined ascent").
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_ROTATION_BOUND_H
#define CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_ROTATION_BOUND_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/shortest_paths.h>
#include <CGAL/Surface_map_topology/internal/layout/Original_node.h>
#include <CGAL/Surface_map_topology/internal/layout/Subgradient_ascent.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {
namespace internal {
namespace layout {

/// Index of a path node among the original nodes (the rows of Landmark_distances).
inline int lagrangian_node_key(int n, int n0) { return Path_node::is_midpoint(n) ? n0 + Path_node::edge_of(n) : n; }

/// Whether original node x is in the search graph of M in the sound model (the nodes the
/// searches may enter; see Embedding_path_search): only those can be used by a completion.
inline bool lagrangian_node_free(const Layout_embedding& M, int x, int n0) {
  if(x < n0) return !M.is_vertex_blocked(x);
  const auto& mesh = M.mesh();
  const int ed = x - n0;
  return !M.is_edge_embedded(ed) && !mesh.is_boundary_edge(ed) && mesh.to[2 * ed] < n0 && mesh.to[2 * ed + 1] < n0;
}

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
/// \param slots null, or receives a cheapest choice (slot per item; untouched if infinite)
/// \return the minimum total cost
inline double cheapest_cyclic_assignment(const std::vector<std::vector<double>>& cost, std::vector<int>* slots = nullptr) {
  const double inf = std::numeric_limits<double>::infinity();
  const int m = static_cast<int>(cost.size());
  if(m == 0) return 0;
  const int S = static_cast<int>(cost[0].size());
  if(m > S) return inf;
  double best = inf;
  std::vector<double> g(S), h(S);
  // With `slots`: back[i][p], the position of item i - 1 in the cheapest choice ending with
  // item i at position p (same arithmetic as without).
  std::vector<std::vector<int>> back(slots ? m : 0, std::vector<int>(S, -1));
  for(int a = 0; a < S; ++a) {
    if(!(cost[0][a] < inf)) continue;
    // g[p]: cheapest cost of the items so far with the last one at position p (slot (a + p) % S).
    std::fill(g.begin(), g.end(), inf);
    g[0] = cost[0][a];
    for(int i = 1; i < m; ++i) {
      double prefix = inf;
      int arg = -1;
      for(int p = 0; p < S; ++p) {
        h[p] = prefix < inf ? prefix + cost[i][(a + p) % S] : inf;
        if(slots) back[i][p] = arg;
        if(g[p] < prefix) { prefix = g[p]; arg = p; }
      }
      std::swap(g, h);
    }
    for(int p = 0; p < S; ++p)
      if(g[p] < best) {
        best = g[p];
        if(!slots) continue;
        slots->assign(m, 0);
        for(int i = m - 1, q = p; i >= 0; q = back[i][q], --i) (*slots)[i] = (a + q) % S;
      }
  }
  return best;
}

/// Runs `f(i, worker)` for i in [0, n) (a thread pool's loop; null: sequential).
using Rotation_runner = std::function<void(int, const std::function<void(int, int)>&)>;

/// Runs `f(i, worker)` for i in [0, n) with `runner`, or sequentially as worker 0 without one.
/// \param runner the parallel loop, or null
/// \param n the count
/// \param f the body
inline void run_rotation_loop(const Rotation_runner& runner, int n, const std::function<void(int, int)>& f) {
  if(runner) runner(n, f);
  else for(int i = 0; i < n; ++i) f(i, 0);
}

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

/// The restricted searches of the rotation bound of a state: per landmark, its unembedded
/// non-loop layout halfedges (rows, in the layout's counterclockwise rotation) and, per row and
/// allowed first step of the landmark's star (column: edge step of the k-th outgoing target
/// halfedge counterclockwise at 2k, face step across its face at 2k + 1), one task.
struct Rotation_tasks {
  struct Task { int v, row, col, lh, h; bool face; };
  std::vector<Task> tasks;                  ///< all restricted searches
  std::vector<std::vector<int>> rows;       ///< per landmark, the layout halfedge of each row
  std::vector<int> columns;                 ///< per landmark, 2 x its degree in the target
};

/// The layout halfedges leaving layout vertex `v` that are not on loop edges, in the layout's
/// counterclockwise rotation (the rows of a disk, `Disk_rotation_table::halfedges`).
/// \param M an embedding (its layout is used)
/// \param v a layout vertex
/// \return the halfedges
inline std::vector<int> non_loop_halfedges(const Layout_embedding& M, int v) {
  const Halfedge_mesh& L = M.layout().mesh;
  std::vector<int> out;
  for(int lh = L.vertex_out[v], l0 = lh; lh >= 0;) {
    if(M.layout().edge_source(lh >> 1) != M.layout().edge_target(lh >> 1)) out.push_back(lh);
    lh = L.ccw(lh);
    if(lh == l0) break;
  }
  return out;
}

/// Builds the `Rotation_tasks` of `M` (sound path model).
/// \param M the state
/// \return the tasks
inline Rotation_tasks rotation_tasks(const Layout_embedding& M) {
  const Halfedge_mesh& mesh = M.mesh();
  const int nl = M.number_of_layout_vertices();
  Rotation_tasks R;
  R.rows.resize(nl);
  R.columns.assign(nl, 0);
  for(int v = 0; v < nl; ++v) {
    std::vector<int> star;
    const int w = M.landmark(v);
    for(int h = mesh.vertex_out[w], h0 = h;;) {
      star.push_back(h);
      h = mesh.ccw(h);
      if(h == h0) break;
    }
    R.columns[v] = static_cast<int>(2 * star.size());
    for(int lh : non_loop_halfedges(M, v)) {
      if(M.is_embedded(lh >> 1)) continue;
      const int row = static_cast<int>(R.rows[v].size());
      R.rows[v].push_back(lh);
      for(std::size_t k = 0; k < star.size(); ++k) {
        R.tasks.push_back({v, row, static_cast<int>(2 * k), lh, star[k], false});
        if(mesh.face[star[k]] >= 0) R.tasks.push_back({v, row, static_cast<int>(2 * k + 1), lh, star[k], true});
      }
    }
  }
  return R;
}

/// Runs the restricted search of task `k` on `search` (its restriction is reset after): one A*
/// search (`find_graph_path`; its cost is the `graph_cost` that `find` would report, without
/// `find`'s insertability test and retries, which a bound does not need).
/// \param M the state
/// \param k the task
/// \param search the searcher
/// \return the path of the search graph
inline Traced_path run_rotation_task(const Layout_embedding& M, const Rotation_tasks::Task& k, Embedding_path_search& search) {
  search.restrict_end_step(k.lh & 1, k.h, k.face);
  Traced_path p = search.find_graph_path(M, k.lh >> 1);
  search.restrict_end_step(-1);
  return p;
}

/// Computes `Rotation_costs` of `M` (sound path model); loop edges (both ends at one landmark)
/// get no rows.
/// \param M the state
/// \param searches one searcher per worker of `runner` (restrictions are reset)
/// \param runner parallel loop; null: sequential
/// \param tasks null, or the `rotation_tasks()` of `M` (built once for the bound and the ascent)
/// \return the costs
inline Rotation_costs rotation_costs(const Layout_embedding& M, std::vector<Embedding_path_search>& searches,
                                     const Rotation_runner& runner = Rotation_runner(), const Rotation_tasks* tasks = nullptr) {
  const double inf = std::numeric_limits<double>::infinity();
  Rotation_costs out;
  auto loop = [&](int n, const std::function<void(int, int)>& f) { run_rotation_loop(runner, n, f); };
  const int ne = M.number_of_layout_edges(), nl = M.number_of_layout_vertices();
  auto is_loop = [&](int e) { return M.layout().edge_source(e) == M.layout().edge_target(e); };
  std::vector<double> d(ne, 0.0);
  loop(ne, [&](int e, int t) {
    if(!M.is_embedded(e)) d[e] = searches[t].find_graph_path(M, e).graph_cost;  // the bound `find` reports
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
  Rotation_tasks own;
  if(!tasks) own = rotation_tasks(M);
  const Rotation_tasks& T = tasks ? *tasks : own;
  out.cost.resize(nl);
  out.candidate_sum.assign(nl, 0.0);
  for(int v = 0; v < nl; ++v)
    for(int lh : T.rows[v]) {
      out.cost[v].push_back(std::vector<double>(T.columns[v], inf));
      out.candidate_sum[v] += d[lh >> 1];
    }
  std::vector<double> value(T.tasks.size());
  loop(static_cast<int>(T.tasks.size()), [&](int i, int t) { value[i] = run_rotation_task(M, T.tasks[i], searches[t]).graph_cost; });
  for(std::size_t i = 0; i < T.tasks.size(); ++i) out.cost[T.tasks[i].v][T.tasks[i].row][T.tasks[i].col] = value[i];
  out.searches += T.tasks.size();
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
/// faces and along their edges; with `penalties`, each node entered costs its price too
/// (`original_graph_distances`).
inline std::vector<double> disk_distances(const Halfedge_mesh& T, int w, const std::vector<char>& inside,
                                          const std::vector<double>* penalties = nullptr) {
  return original_graph_distances(T, w, [&](int f) { return f >= 0 && inside[f]; }, penalties);
}

/// The disks of the rotation bound: per layout vertex v, for the largest number of rings
/// r <= `rings` (r >= 2) whose disk around v's landmark is valid (`ring_disk`), its exits and
/// inside faces; both empty for a layout vertex without a valid disk.
struct Disk_geometry {
  std::vector<std::vector<int>> exits;    ///< per layout vertex, the exit nodes (ccw)
  std::vector<std::vector<char>> inside;  ///< per layout vertex, per original face
};

/// Builds the `Disk_geometry` of the landmarks of `M` (its embedded paths are ignored).
/// \param M an embedding
/// \param rings the largest number of rings (>= 2)
/// \return the disks
inline Disk_geometry disk_geometry(const Layout_embedding& M, int rings) {
  const Halfedge_mesh& T = M.original_target();
  const int nl = M.number_of_layout_vertices();
  Disk_geometry G;
  G.exits.resize(nl);
  G.inside.resize(nl);
  std::vector<int> landmark(T.number_of_vertices(), -1);
  for(int l = 0; l < nl; ++l) landmark[M.landmark(l)] = l;
  for(int v = 0; v < nl; ++v) {
    int r = rings;
    while(r >= 2 && !ring_disk(T, M.landmark(v), r, landmark, G.exits[v], G.inside[v])) --r;
    if(r < 2) { G.exits[v].clear(); G.inside[v].clear(); }
  }
  return G;
}

/// The exits of a disk (`Disk_geometry::exits`) as pairs (exit node, slot), sorted by node
/// (the lookup of `embedded_exit_slot()`).
/// \param exits the exit nodes in counterclockwise order
/// \return the pairs
inline std::vector<std::pair<int, int>> sorted_exit_slots(const std::vector<int>& exits) {
  std::vector<std::pair<int, int>> out;
  for(std::size_t j = 0; j < exits.size(); ++j) out.push_back({exits[j], static_cast<int>(j)});
  std::sort(out.begin(), out.end());
  return out;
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
  std::vector<std::vector<std::pair<int, int>>> exit_slot;  ///< per layout vertex, (exit node, slot), by node
};

/// Builds the `Disk_rotation_table` of the layout of `M` (its embedded paths are ignored).
/// \param M an embedding (its target, layout and landmarks are used)
/// \param rings the largest number of rings (>= 2)
/// \param table distances from every layout vertex in the empty embedding's graph
/// \param geometry null, or the `disk_geometry()` of `M` and `rings` (built once for the bound
/// and the ascent)
/// \return the table
inline Disk_rotation_table disk_rotation_table(const Layout_embedding& M, int rings, const Landmark_distances& table,
                                               const Disk_geometry* geometry = nullptr) {
  const Halfedge_mesh& T = M.original_target();
  const int nl = M.number_of_layout_vertices();
  Disk_rotation_table D;
  D.halfedges.resize(nl);
  D.rows.resize(nl);
  D.exit_slot.resize(nl);
  Disk_geometry own;
  if(!geometry) own = disk_geometry(M, rings);
  const Disk_geometry& G = geometry ? *geometry : own;
  for(int v = 0; v < nl; ++v) {
    if(G.inside[v].empty()) continue;
    const std::vector<int>& exits = G.exits[v];
    const std::vector<double> din = disk_distances(T, M.landmark(v), G.inside[v]);
    D.exit_slot[v] = sorted_exit_slots(exits);
    for(int lh : non_loop_halfedges(M, v)) {
      const int e = lh >> 1;
      const std::vector<double>* row = table.row((lh & 1) ? M.layout().edge_source(e) : M.layout().edge_target(e));
      if(!row) {
        D.halfedges[v].clear();  // no distances to that landmark: no disk part at v
        D.rows[v].clear();
        break;
      }
      std::vector<double> c(exits.size());
      for(std::size_t j = 0; j < exits.size(); ++j) c[j] = din[exits[j]] + (*row)[exits[j]];
      D.halfedges[v].push_back(lh);
      D.rows[v].push_back(std::move(c));
    }
  }
  return D;
}

/// The slot of the first exit of the disk of `v` (`D.exit_slot[v]`) on the embedded path of
/// layout halfedge `lh` leaving `v`, walked from `v`; -1 if none is found.
/// \param D the table
/// \param M the state
/// \param v a layout vertex
/// \param lh an embedded layout halfedge leaving `v`
/// \return the slot or -1
inline int embedded_exit_slot(const Disk_rotation_table& D, const Layout_embedding& M, int v, int lh) {
  const std::vector<int>& path = M.path(lh >> 1);
  const std::vector<std::pair<int, int>>& slots = D.exit_slot[v];
  for(std::size_t k = 1; k < path.size(); ++k) {
    const int x = original_node_of_vertex(M, (lh & 1) ? path[path.size() - 1 - k] : path[k]);
    const auto it = std::lower_bound(slots.begin(), slots.end(), std::make_pair(x, -1));
    if(x >= 0 && it != slots.end() && it->first == x) return it->second;
  }
  return -1;
}

/// The cheapest cyclically ordered choice of distinct exits of the disk of `v` for the
/// halfedges `D.halfedges[v]`: an unembedded one i at the costs `row(i)`, an embedded one at
/// its own path's first exit at no cost (its length is in c(M)); 0 if none is unembedded or no
/// such choice exists.
/// \tparam Row a function from a row index to its exit costs
/// \param D the table (its rows are not read)
/// \param M the state
/// \param v a layout vertex
/// \param row the costs of the unembedded rows
/// \return the assignment's cost or 0
template <class Row>
double disk_assignment(const Disk_rotation_table& D, const Layout_embedding& M, int v, const Row& row) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<int>& halfedges = D.halfedges[v];
  // Without an unembedded halfedge the value is 0: decided before the embedded paths are walked.
  if(std::all_of(halfedges.begin(), halfedges.end(), [&](int lh) { return M.is_embedded(lh >> 1); })) return 0;
  std::vector<std::vector<double>> cost;
  const std::size_t S = D.exit_slot[v].size();
  for(std::size_t i = 0; i < halfedges.size(); ++i) {
    const int lh = halfedges[i];
    if(!M.is_embedded(lh >> 1)) { cost.push_back(row(i)); continue; }
    // Its first exit is distinct from the others' and in the rotation's order (manual,
    // "Session 7"); unknown: any exit, at no cost (weaker, still valid).
    const int slot = embedded_exit_slot(D, M, v, lh);
    cost.push_back(std::vector<double>(S, slot < 0 ? 0.0 : inf));
    if(slot >= 0) cost.back()[slot] = 0;
  }
  const double a = cheapest_cyclic_assignment(cost);
  return a < inf ? a : 0;
}

/// The disk part A_v of the rotation bound at layout vertex `v` in state `M`
/// (`disk_assignment()` with the rows of `D`); 0 if v has no disk.
/// \param D the table
/// \param M the state
/// \param v a layout vertex
/// \return A_v or 0
inline double disk_rotation_value(const Disk_rotation_table& D, const Layout_embedding& M, int v) {
  return disk_assignment(D, M, v, [&](std::size_t i) { return D.rows[v][i]; });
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

/// What the rotation bound and the combined ascent of one state share and what does not depend
/// on prices: the restricted searches and the landmarks' disks (manual, "Session 8: search-core
/// speed"; the root built both twice before).
struct Rotation_frame {
  Rotation_tasks tasks;  ///< `rotation_tasks()` of the state
  Disk_geometry disks;   ///< `disk_geometry()` of the state (empty for fewer than 2 rings)
  int rings = 1;         ///< the rings it was built for
  int embedded_edges = -1;  ///< the state's embedded edges when it was built (-1: not built; a cheap identity check)
};

/// Throws `std::invalid_argument` unless `frame` is null or was built by `rotation_frame()` for
/// `rings` and a state with `M`'s landmarks and number of embedded edges: a frame of fewer rings
/// has no disks to index, one of another state the wrong rows (states with as many embedded edges
/// are not told apart).
/// \param M the state
/// \param rings the rings asked for
/// \param frame the frame passed in, or null
inline void check_rotation_frame(const Layout_embedding& M, int rings, const Rotation_frame* frame) {
  if(!frame) return;
  const int want = rings >= 2 ? rings : 1, have = frame->rings >= 2 ? frame->rings : 1;
  const std::size_t nl = static_cast<std::size_t>(M.number_of_layout_vertices());
  const bool sized = frame->tasks.rows.size() == nl && (want < 2 || frame->disks.inside.size() == nl);
  if(want != have || frame->embedded_edges != M.number_of_embedded_edges() || !sized)
    throw std::invalid_argument("rotation frame built for " + std::to_string(frame->rings) + " rings and " +
                                std::to_string(frame->embedded_edges) + " embedded edges, used with " + std::to_string(rings) +
                                " rings and " + std::to_string(M.number_of_embedded_edges()));
}

/// Builds the `Rotation_frame` of `M`.
/// \param M the state (sound path model)
/// \param rings disks of up to `rings` rings (< 2: no disks)
/// \return the frame
inline Rotation_frame rotation_frame(const Layout_embedding& M, int rings) {
  Rotation_frame F;
  F.tasks = rotation_tasks(M);
  if(rings >= 2) F.disks = disk_geometry(M, rings);
  F.rings = rings;
  F.embedded_edges = M.number_of_embedded_edges();
  return F;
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
/// \param frame null, or the `rotation_frame()` of `M` and `rings`
/// \return the bound and statistics
inline Rotation_bound rotation_bound(const Layout_embedding& M, std::vector<Embedding_path_search>& searches,
                                     const Rotation_runner& runner = Rotation_runner(), int rings = 1, const Rotation_frame* frame = nullptr) {
  check_rotation_frame(M, rings, frame);
  const Rotation_costs C = rotation_costs(M, searches, runner, frame ? &frame->tasks : nullptr);
  std::vector<double> disk(C.cost.size(), 0.0);
  if(rings >= 2 && !C.blocked) {
    const Disk_rotation_table D =
        disk_rotation_table(M, rings, Landmark_distances(M, std::vector<char>()), frame ? &frame->disks : nullptr);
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

/// Sparse node prices (node, price), indexed as the rows of `Landmark_distances`.
using Node_price_list = std::vector<std::pair<int, double>>;

/// Outcome of `rotation_ascent()`.
struct Rotation_ascent_bound {
  /// Best LB(lambda) evaluated (minus infinity when none ran; infinite when `blocked`).
  double bound = -std::numeric_limits<double>::infinity();
  double start_bound = -std::numeric_limits<double>::infinity();  ///< LB at the start prices
  Node_price_list prices;                       ///< the positive prices of `bound`, by node
  int evaluations = 0;                         ///< evaluations of LB(lambda)
  std::size_t searches = 0;                    ///< path searches (candidates and restricted ones)
  bool blocked = false;                        ///< some edge has no path (a dead end)
};

/// One evaluation of the combined bound at node prices `lambda` (manual, "Session 7: combined
/// ascent"): LB(lambda) = c(M) + (1/2) sum_v max(C^l_v, A^l_v, B^l_v) + the loops' d^l - the
/// prices of the free nodes, with C^l_v the sum of the priced candidates d^l(e) of v's rows,
/// A^l_v the cyclic assignment of the priced restricted searches and B^l_v that of the disk
/// exits (priced distance inside the disk plus priced distance from the exit to the other
/// landmark in the empty embedding's graph, the exit's price counted once). `usage` receives
/// the subgradient's use counts: each landmark's half of its chosen paths (the assignment's,
/// or the candidates where C^l_v is the largest), loops in full.
class Rotation_ascent_evaluator {
public:
  /// Prepares the tasks and disks of state `M`.
  /// \param M the state (kept by reference)
  /// \param rings disks of up to `rings` rings (< 2: first steps only)
  Rotation_ascent_evaluator(const Layout_embedding& M, int rings) : Rotation_ascent_evaluator(M, rotation_frame(M, rings)) {}

  /// Uses the tasks and disks `F` of state `M`, built once for the rotation bound too.
  /// \param M the state (kept by reference)
  /// \param F its `rotation_frame()` (copied)
  Rotation_ascent_evaluator(const Layout_embedding& M, Rotation_frame F)
      : M_(M), n0_(M.original_target().number_of_vertices()) {
    check_rotation_frame(M, F.rings, &F);
    T_ = std::move(F.tasks);
    G_ = std::move(F.disks);
    disk_skeleton();
    for(int e = 0; e < M.number_of_layout_edges(); ++e)
      if(!M.is_embedded(e)) edges_.push_back(e);
    task_of_.resize(T_.rows.size());
    for(std::size_t v = 0; v < T_.rows.size(); ++v)
      task_of_[v].assign(T_.rows[v].size(), std::vector<int>(T_.columns[v], -1));
    for(std::size_t i = 0; i < T_.tasks.size(); ++i) task_of_[T_.tasks[i].v][T_.tasks[i].row][T_.tasks[i].col] = static_cast<int>(i);
  }

  /// Number of original nodes (V + E, the index range of the prices).
  /// \return the count
  int nodes() const { return n0_ + M_.original_target().number_of_edges(); }

  /// Evaluates LB(lambda); infinite when an edge has no path.
  /// \param lambda dense prices >= 0 per original node, 0 at the landmarks
  /// \param searches one searcher per worker of `runner`
  /// \param runner parallel loop; null: sequential
  /// \param usage dense, receives the added use counts of the chosen paths' interior nodes
  /// \param used receives the nodes whose count was raised (may repeat)
  /// \return LB(lambda)
  double evaluate(const std::vector<double>& lambda, std::vector<Embedding_path_search>& searches, const Rotation_runner& runner,
                  std::vector<double>& usage, std::vector<int>& used) {
    const double inf = std::numeric_limits<double>::infinity();
    auto loop = [&](int n, const std::function<void(int, int)>& f) { run_rotation_loop(runner, n, f); };
    const int ne = M_.number_of_layout_edges();
    std::vector<Traced_path> cand(ne);
    loop(static_cast<int>(edges_.size()), [&](int i, int t) {
      searches[t].set_node_penalties(&lambda);
      cand[edges_[i]] = searches[t].find_graph_path(M_, edges_[i]);
      searches[t].set_node_penalties(nullptr);
    });
    searches_ += edges_.size();
    for(int e : edges_)
      if(!cand[e].found) return inf;
    std::vector<Traced_path> step(T_.tasks.size());
    loop(static_cast<int>(T_.tasks.size()), [&](int i, int t) {
      searches[t].set_node_penalties(&lambda);
      step[i] = run_rotation_task(M_, T_.tasks[i], searches[t]);
      searches[t].set_node_penalties(nullptr);
    });
    searches_ += T_.tasks.size();
    const std::vector<double> disk = disk_costs(lambda, runner);
    auto add_use = [&](const Traced_path& p, double w) {
      for(std::size_t k = 1; k + 1 < p.nodes.size(); ++k) {
        const int x = lagrangian_node_key(p.nodes[k], n0_);
        usage[x] += w;
        used.push_back(x);
      }
    };
    double lb = M_.cost(), half = 0;
    for(int e : edges_)
      if(M_.layout().edge_source(e) == M_.layout().edge_target(e)) { lb += cand[e].graph_cost; add_use(cand[e], 1.0); }
    for(std::size_t v = 0; v < T_.rows.size(); ++v) {
      const std::vector<int>& rows = T_.rows[v];
      double c = 0;
      for(int lh : rows) c += cand[lh >> 1].graph_cost;
      std::vector<std::vector<double>> cost(rows.size(), std::vector<double>(T_.columns[v], inf));
      for(std::size_t r = 0; r < rows.size(); ++r)
        for(int k = 0; k < T_.columns[v]; ++k)
          if(task_of_[v][r][k] >= 0) cost[r][k] = step[task_of_[v][r][k]].graph_cost;
      std::vector<int> slots;
      double a = cheapest_cyclic_assignment(cost, &slots);
      if(!(a < inf)) { a = 0; slots.clear(); }  // an infeasible assignment is ignored (weaker, safe)
      const double b = disk[v];
      half += std::max(c, std::max(a, b));
      // The subgradient follows the assignment's paths unless the candidates are the largest.
      if(c >= std::max(a, b) || slots.empty()) for(int lh : rows) add_use(cand[lh >> 1], 0.5);
      else for(std::size_t r = 0; r < rows.size(); ++r) add_use(step[task_of_[v][r][slots[r]]], 0.5);
    }
    lb += 0.5 * half;
    // Each free node is interior to one path of a completion at most: its price is subtracted
    // once (the landmarks are priced 0).
    for(int x = 0; x < nodes(); ++x)
      if(lambda[x] > 0 && lagrangian_node_free(M_, x, n0_)) lb -= lambda[x];
    return lb;
  }

  /// Path searches run so far.
  /// \return the count
  std::size_t searches() const { return searches_; }

private:
  // The halfedges and exit slots of each landmark's disk (`Disk_rotation_table` without rows).
  void disk_skeleton() {
    const int nl = M_.number_of_layout_vertices();
    D_.halfedges.resize(nl);
    D_.exit_slot.resize(nl);
    for(int v = 0; v < nl && !G_.inside.empty(); ++v) {
      if(G_.inside[v].empty()) continue;
      D_.exit_slot[v] = sorted_exit_slots(G_.exits[v]);
      D_.halfedges[v] = non_loop_halfedges(M_, v);
    }
  }

  // Per landmark: B^l_v with a disk and rows, 0 otherwise.
  std::vector<double> disk_costs(const std::vector<double>& lambda, const Rotation_runner& runner) const {
    const int nl = static_cast<int>(T_.rows.size());
    std::vector<double> out(nl, 0.0);
    if(G_.inside.empty()) return out;
    const Halfedge_mesh& T = M_.original_target();
    // Priced distances from every landmark in the empty embedding's graph (u -> x counts the
    // price of x and not that of u, which is 0), and inside each disk.
    std::vector<std::vector<double>> from(nl), inside(nl);
    auto all = [](int) { return true; };
    auto f = [&](int i, int) {
      if(i < nl) from[i] = original_graph_distances(T, M_.landmark(i), all, &lambda);
      else if(!G_.inside[i - nl].empty() && !T_.rows[i - nl].empty())
        inside[i - nl] = disk_distances(T, M_.landmark(i - nl), G_.inside[i - nl], &lambda);
    };
    run_rotation_loop(runner, 2 * nl, f);
    for(int v = 0; v < nl; ++v) {
      if(inside[v].empty()) continue;
      const std::vector<int>& exits = G_.exits[v];
      out[v] = disk_assignment(D_, M_, v, [&](std::size_t i) {
        const int lh = D_.halfedges[v][i], e = lh >> 1;
        const int u = (lh & 1) ? M_.layout().edge_source(e) : M_.layout().edge_target(e);
        std::vector<double> c(exits.size());
        for(std::size_t j = 0; j < exits.size(); ++j) c[j] = inside[v][exits[j]] + from[u][exits[j]] - lambda[exits[j]];
        return c;
      });
    }
    return out;
  }

  const Layout_embedding& M_;
  int n0_;
  Rotation_tasks T_;
  Disk_geometry G_;
  Disk_rotation_table D_;
  std::vector<int> edges_;
  std::vector<std::vector<std::vector<int>>> task_of_;
  std::size_t searches_ = 0;
};

/// The combined ascent (manual, "Session 7: combined ascent"): projected subgradient ascent of
/// the node prices lambda of `Rotation_ascent_evaluator::evaluate()`, a lower bound of every
/// completion of `M` for every lambda >= 0; g_x = (use count of x by the chosen paths) - 1, the
/// Polyak steps and restarts of `Subgradient_step_control`. The subgradient is a heuristic
/// direction (the bound is a maximum of concave functions); soundness does not depend on it.
/// Stops after `iterations` evaluations, at a zero subgradient, once the bound reaches `enough`,
/// or when `stop()` says so. Deterministic (results are combined in a fixed order).
/// \tparam Stop a predicate
/// \param M the state (sound path model)
/// \param upper_bound the Polyak steps' target (infinite: 1% above the bound)
/// \param iterations the most evaluations
/// \param start the prices of the first evaluation (e.g. the node Lagrangian's best)
/// \param enough a bound at which to stop
/// \param rings disks of up to `rings` rings (< 2: first steps only)
/// \param searches one searcher per worker of `runner` (sound model)
/// \param runner parallel loop; null: sequential
/// \param stop polled between evaluations
/// \param frame null, or the `rotation_frame()` of `M` and `rings` (shared with the rotation bound)
/// \return the best bound and its prices
template <class Stop>
Rotation_ascent_bound rotation_ascent(const Layout_embedding& M, double upper_bound, int iterations,
                                      const Node_price_list& start, double enough, int rings,
                                      std::vector<Embedding_path_search>& searches, const Rotation_runner& runner, const Stop& stop,
                                      const Rotation_frame* frame = nullptr) {
  check_rotation_frame(M, rings, frame);
  Rotation_ascent_bound R;
  Rotation_ascent_evaluator E(M, frame ? *frame : rotation_frame(M, rings));
  const int N = E.nodes();
  std::vector<char> landmark(N, 0);
  for(int l = 0; l < M.number_of_layout_vertices(); ++l) landmark[M.landmark(l)] = 1;
  std::vector<double> lambda(N, 0.0), usage(N, 0.0);
  std::vector<char> in_support(N, 0);
  std::vector<int> support, used;
  auto add_support = [&](int x) {
    if(!in_support[x]) { in_support[x] = 1; support.push_back(x); }
  };
  for(const auto& p : start)
    if(!landmark[p.first]) { lambda[p.first] = p.second; add_support(p.first); }
  std::vector<std::pair<int, double>> g, best_g;
  Subgradient_step_control control;
  for(int it = 0; it < iterations && !stop(); ++it) {
    used.clear();
    double lb = E.evaluate(lambda, searches, runner, usage, used);
    ++R.evaluations;
    R.searches = E.searches();
    if(!(lb < std::numeric_limits<double>::infinity())) { R.blocked = true; R.bound = lb; return R; }
    for(int x : used) add_support(x);
    g.clear();
    for(int x : support) {
      const double gx = usage[x] - 1;
      usage[x] = 0;
      if(landmark[x]) continue;
      if(gx > 0 || (gx < 0 && lambda[x] > 0)) g.push_back({x, gx});
    }
    if(it == 0) R.start_bound = lb;
    if(control.step(lb, upper_bound, enough, support, lambda, R.bound, R.prices, g, best_g) != Subgradient_step_control::stepped) break;
  }
  std::sort(R.prices.begin(), R.prices.end());
  return R;
}

} // namespace layout
} // namespace internal
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_ROTATION_BOUND_H
