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
    for(int lh = L.vertex_out[v], l0 = lh;;) {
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

/// The rotation bound of state `M` (sound path model): c(M) + (1/2) sum over landmarks v of
/// max(A_v, C_v) (+ the loop edges' candidates), where C_v is the sum of the candidates of the
/// unembedded layout halfedges at v and A_v the cheapest assignment of distinct first steps to
/// them, cyclically ordered as in the layout's rotation (`cheapest_cyclic_assignment` of
/// `rotation_costs`). Each non-loop edge has one halfedge at each of its two landmarks.
/// \param M the state
/// \param searches one searcher per worker of `runner` (sound model; restrictions are reset)
/// \param runner parallel loop; null: sequential
/// \return the bound and statistics
inline Rotation_bound rotation_bound(const Layout_embedding& M, std::vector<Embedding_path_search>& searches,
                                     const Rotation_runner& runner = Rotation_runner()) {
  const Rotation_costs C = rotation_costs(M, searches, runner);
  Rotation_bound out;
  out.candidate_bound = out.bound = C.candidate_bound;
  out.searches = C.searches;
  out.blocked = C.blocked;
  if(C.blocked) return out;
  double half_sum = 0;
  for(std::size_t v = 0; v < C.cost.size(); ++v) {
    const double a = cheapest_cyclic_assignment(C.cost[v]);
    // An infeasible assignment would prove a dead end; the candidates are kept (weaker, safe).
    if(a < std::numeric_limits<double>::infinity() && a > C.candidate_sum[v]) { half_sum += a; ++out.raised_landmarks; }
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
