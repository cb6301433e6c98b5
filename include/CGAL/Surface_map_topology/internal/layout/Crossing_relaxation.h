// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Lagrangian relaxation of the face capacities of the sound path model (issue 7, lower bound
// of thesis 4.4.3): in every completion of a state, the paths inserted later use each intact
// original triangle at most once in total, which the candidate paths (traced independently)
// ignore when they cross or touch inside a triangle. Prices on the faces, raised by a projected
// subgradient ascent, give a lower bound that is at least the candidate sum at zero prices.
// Proof: doc/Surface_map_topology/branch_and_bound.md, "Crossing relaxation".
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_CROSSING_RELAXATION_H
#define CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_CROSSING_RELAXATION_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/shortest_paths.h>
#include <CGAL/Surface_map_topology/internal/layout/Subgradient_ascent.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {
namespace internal {
namespace layout {

/// Position of a path node on the boundary cycle of face `f` (thesis 4.3.4 nodes): corner k at
/// 2k, the midpoint of the edge after it at 2k + 1 (k = 0, 1, 2 from `face_he[f]`); -1 if the
/// node is not on the face's boundary.
inline int face_boundary_position(const Halfedge_mesh& mesh, int f, int node) {
  int h = mesh.face_he[f];
  for(int k = 0; k < 3; ++k, h = mesh.next[h]) {
    if(!Path_node::is_midpoint(node) && mesh.from(h) == node) return 2 * k;
    if(Path_node::is_midpoint(node) && Halfedge_mesh::edge(h) == Path_node::edge_of(node)) return 2 * k + 1;
  }
  return -1;
}

/// How two segments inside one triangle relate: they share an end node, or they have four
/// distinct ends, which cross exactly when they interleave on the boundary cycle (straight
/// segments between boundary points of a convex polygon), or not.
enum class Segment_relation { shared_node, crossing, disjoint };

/// The relation of segments (a, b) and (c, d) of face `f`, all four nodes on its boundary.
/// Combinatorial (positions on the cycle), so exact.
inline Segment_relation segment_relation(const Halfedge_mesh& mesh, int f, int a, int b, int c, int d) {
  if(a == c || a == d || b == c || b == d) return Segment_relation::shared_node;
  int pa = face_boundary_position(mesh, f, a), pb = face_boundary_position(mesh, f, b);
  if(pa > pb) std::swap(pa, pb);
  const int pc = face_boundary_position(mesh, f, c), pd = face_boundary_position(mesh, f, d);
  const bool c_in = pa < pc && pc < pb, d_in = pa < pd && pd < pb;
  return c_in != d_in ? Segment_relation::crossing : Segment_relation::disjoint;
}

/// One segment of a path inside a face: its face and its two end nodes.
struct Face_segment {
  int face, a, b;
};

/// The segments of a node sequence that lie inside faces (steps along mesh edges are left out:
/// they use no face, see the manual), in path order.
inline std::vector<Face_segment> face_segments(const Layout_embedding& M, const std::vector<int>& nodes) {
  std::vector<Face_segment> out;
  for(std::size_t k = 0; k + 1 < nodes.size(); ++k) {
    const int a = nodes[k], b = nodes[k + 1];
    if(!Path_node::is_midpoint(a) && !Path_node::is_midpoint(b)) continue;
    out.push_back({Embedding_path_search::segment_face(M.mesh(), a, b), a, b});
  }
  return out;
}

/// Counts of how the candidate paths of a state meet (the measurement of the crossing
/// hypothesis, issue 7): pairs of segments of different paths in one face that cross or share
/// a midpoint, and pairs of paths sharing a vertex other than a landmark.
struct Candidate_contacts {
  std::size_t crossing_segment_pairs = 0;  ///< segments of two paths crossing inside a face
  std::size_t shared_midpoint_pairs = 0;   ///< segments of two paths with a common midpoint end
  std::size_t disjoint_face_pairs = 0;     ///< segments of two paths in one face, not touching
  std::size_t shared_vertex_pairs = 0;     ///< two paths through one non-landmark vertex (per vertex)
  std::size_t overused_faces = 0;          ///< faces holding segments of two or more paths
  /// Distinct pairs of paths in an ordering conflict at a landmark (they leave it in an order
  /// other than the layout's rotation, thesis 4.4.5, Fig. 4.10b-c; every pair of a misordered triple).
  std::size_t ordering_pairs = 0;
};

/// Classifies every pair of segments of different paths in one face, and counts vertex sharing.
/// \param M the state the paths were traced in
/// \param paths node sequences (empty ones are skipped)
/// \return the counts
inline Candidate_contacts candidate_contacts(const Layout_embedding& M, const std::vector<std::vector<int>>& paths) {
  Candidate_contacts C;
  std::vector<std::pair<int, std::pair<int, Face_segment>>> by_face;  // (face, (path, segment))
  std::vector<std::pair<int, int>> vertices;                          // (vertex, path)
  for(std::size_t p = 0; p < paths.size(); ++p) {
    for(const Face_segment& s : face_segments(M, paths[p])) by_face.push_back({s.face, {static_cast<int>(p), s}});
    for(std::size_t k = 1; k + 1 < paths[p].size(); ++k)
      if(!Path_node::is_midpoint(paths[p][k])) vertices.push_back({paths[p][k], static_cast<int>(p)});
  }
  std::sort(by_face.begin(), by_face.end(), [](const auto& x, const auto& y) {
    return x.first != y.first ? x.first < y.first : x.second.first < y.second.first;
  });
  for(std::size_t i = 0, j = 0; i < by_face.size(); i = j) {
    for(j = i; j < by_face.size() && by_face[j].first == by_face[i].first; ++j) {}
    bool shared = false;
    for(std::size_t x = i; x < j; ++x)
      for(std::size_t y = x + 1; y < j; ++y) {
        if(by_face[x].second.first == by_face[y].second.first) continue;
        shared = true;
        const Face_segment &s = by_face[x].second.second, &t = by_face[y].second.second;
        switch(segment_relation(M.mesh(), s.face, s.a, s.b, t.a, t.b)) {
          case Segment_relation::crossing: ++C.crossing_segment_pairs; break;
          case Segment_relation::shared_node: ++C.shared_midpoint_pairs; break;
          case Segment_relation::disjoint: ++C.disjoint_face_pairs; break;
        }
      }
    if(shared) ++C.overused_faces;
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  for(std::size_t i = 0, j = 0; i < vertices.size(); i = j) {
    for(j = i; j < vertices.size() && vertices[j].first == vertices[i].first; ++j) {}
    C.shared_vertex_pairs += (j - i) * (j - i - 1) / 2;
  }
  return C;
}

/// Outcome of `Crossing_relaxation::run()`.
struct Crossing_bound {
  double bound = 0;            ///< best LB(mu) over the evaluated prices (a lower bound of every completion)
  double zero_price_bound = 0; ///< LB(0): c(M) + sum of the candidates' graph costs
  int evaluations = 0;         ///< price vectors evaluated (one round of searches each)
  std::size_t searches = 0;    ///< penalized path searches
  std::size_t priced_faces = 0;  ///< faces with a positive price at the best evaluation
  bool blocked = false;        ///< some edge has no path in the graph (the state is a dead end)
  Candidate_contacts contacts; ///< how the candidates met at zero prices
  std::vector<std::pair<int, double>> prices;  ///< the best evaluation's positive prices (face, mu)
};

/// Projected subgradient ascent on the face prices of a state (issue 7). For prices mu >= 0,
/// LB(mu) = c(M) + sum_e d^mu(e) - sum_f mu_f, where d^mu(e) is the shortest distance of e in the
/// state's graph with every arc inside face f costing mu_f more, is a lower bound of every
/// completion (manual). The subgradient at mu is (usage_f - 1)_f, usage_f the number of
/// segments of the penalized shortest paths in f, projected on mu >= 0; the step is Polyak's,
/// theta (target - LB) / |g|^2 toward the incumbent, theta halved after 3 evaluations without
/// a better bound. Prices are stored densely (for the searches) and listed sparsely (only faces
/// that ever had a positive subgradient are touched). Deterministic: results are merged in
/// edge order whatever the runner's thread count.
class Crossing_relaxation {
public:
  /// Runs `f(i, worker)` for i in [0, n); a sequential loop by default.
  using Runner = std::function<void(int, const std::function<void(int, int)>&)>;

  /// \param iterations price vectors to evaluate (the first one is mu = 0)
  /// \param theta0 initial step factor of the Polyak step
  explicit Crossing_relaxation(int iterations, double theta0 = 1.0) : iterations_(iterations), theta0_(theta0) {}

  /// The ascent in state `M` with the searchers `searches` (one per worker, sound model; their
  /// face penalties are set during the call and reset at its end).
  /// \param M the state
  /// \param target the Polyak target (the incumbent's cost; infinite: 1.1 LB(0))
  /// \param searches one searcher per worker of `runner`
  /// \param runner parallel loop (null: sequential)
  /// \param stop polled between evaluations; true ends the ascent (null: never)
  /// \return the best bound and statistics
  Crossing_bound run(const Layout_embedding& M, double target, std::vector<Embedding_path_search>& searches,
                     const Runner& runner = Runner(), const std::function<bool()>& stop = std::function<bool()>()) const {
    Crossing_bound out;
    const int ne = M.number_of_layout_edges();
    std::vector<int> edges;
    for(int e = 0; e < ne; ++e)
      if(!M.is_embedded(e)) edges.push_back(e);
    std::vector<double> mu(M.mesh().number_of_faces(), 0.0);
    for(auto& s : searches) s.set_face_penalties(&mu);
    std::vector<int> active;  // faces whose price was ever changed (sorted on insertion order)
    std::vector<char> is_active(mu.size(), 0);
    std::vector<int> usage(mu.size(), 0);
    std::vector<Traced_path> paths(edges.size()), best_paths;
    std::vector<std::pair<int, double>> g;  // projected subgradient (face, usage - 1)
    Subgradient_step_control control(theta0_);
    out.bound = -std::numeric_limits<double>::infinity();
    auto loop = [&](int n, const std::function<void(int, int)>& f) {
      if(runner) runner(n, f);
      else for(int i = 0; i < n; ++i) f(i, 0);
    };
    for(int it = 0; it < std::max(1, iterations_); ++it) {
      if(it > 0 && stop && stop()) break;
      loop(static_cast<int>(edges.size()), [&](int i, int t) { paths[i] = searches[t].find(M, edges[i]); });
      out.searches += edges.size();
      ++out.evaluations;
      double lb = M.cost();
      bool blocked = false;
      for(const Traced_path& p : paths) {
        if(!std::isfinite(p.graph_cost)) blocked = true;
        lb += p.graph_cost;
      }
      if(blocked) { out.blocked = true; out.bound = std::numeric_limits<double>::infinity(); break; }
      for(int f : active) lb -= mu[f];
      if(it == 0) {
        out.zero_price_bound = lb;
        std::vector<std::vector<int>> nodes;
        for(const Traced_path& p : paths) nodes.push_back(p.nodes);
        out.contacts = candidate_contacts(M, nodes);
        std::vector<Traced_path> by_edge(ne);
        for(std::size_t i = 0; i < edges.size(); ++i) by_edge[edges[i]] = paths[i];
        std::vector<std::pair<int, int>> order;
        ordering_conflicts(M, by_edge, order);
        for(auto& pr : order)
          if(pr.first > pr.second) std::swap(pr.first, pr.second);
        std::sort(order.begin(), order.end());
        out.contacts.ordering_pairs = static_cast<std::size_t>(std::unique(order.begin(), order.end()) - order.begin());
        if(!std::isfinite(target)) target = 1.1 * lb;
      }
      // Steps too long are halved, from the best prices (a long step can leave the prices far
      // beyond the region where the dual function rises).
      const auto outcome = control.update(lb, active, mu, out.bound, out.prices);
      if(outcome == Subgradient_step_control::improved) {
        out.priced_faces = out.prices.size();
        best_paths = paths;
      } else if(outcome == Subgradient_step_control::restored) {
        paths = best_paths;
        lb = out.bound;
      }
      if(it + 1 >= iterations_) break;
      // Subgradient (usage_f - 1), projected: faces of price 0 with usage <= 1 stay at 0.
      std::vector<int> touched;
      for(const Traced_path& p : paths)
        for(const Face_segment& s : face_segments(M, p.nodes))
          if(s.face >= 0) { if(usage[s.face]++ == 0) touched.push_back(s.face); }
      for(int f : touched)
        if(usage[f] >= 2 && !is_active[f]) { is_active[f] = 1; active.push_back(f); }
      g.clear();
      for(int f : active)
        if(mu[f] > 0 || usage[f] >= 2) g.push_back({f, usage[f] - 1.0});
      for(int f : touched) usage[f] = 0;
      // Optimal prices (zero subgradient), or at the target: done.
      if(control.polyak_step(lb, target, g, mu) != Subgradient_step_control::stepped) break;
    }
    for(auto& s : searches) s.set_face_penalties(nullptr);
    return out;
  }

private:
  int iterations_;
  double theta0_;
};

} // namespace layout
} // namespace internal
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_CROSSING_RELAXATION_H
