// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Greedy layout embedding baselines (thesis 4.1.3 "Ordering heuristics" and 4.5): shortest
// first with the spanning tree first, Praun et al. 2001, Kraevoy et al. 2003 and Schreiner et
// al. 2004, adapted to a fixed layout as in the thesis. A dead end is a reported failure.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_GREEDY_EMBEDDING_H
#define CGAL_SURFACE_MAP_TOPOLOGY_GREEDY_EMBEDDING_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/shortest_paths.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <iterator>
#include <numeric>
#include <queue>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// The greedy layout embedding methods compared with the branch-and-bound in thesis 4.5.1:
/// each inserts one candidate path p(M, e) per round, chosen by its own rule.
enum class Greedy_method {
  shortest_first,  ///< always the shortest candidate; edges closing a cycle wait for a spanning tree
  praun,           ///< [PSS01]: spanning tree first, swirl detection, vertex-repulsive tracing, final geodesic retrace
  kraevoy,         ///< [KSG03]: shortest candidate whose insertion blocks no future path (flood fill)
  schreiner        ///< [SAPH04]: extremal vertices first, swirl detection, spanning tree first
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Name of a method, as used by the tools.
/// \param m a method
/// \return "greedy", "praun", "kraevoy" or "schreiner"
/// Complexity: constant.
inline const char* greedy_method_name(Greedy_method m) {
  switch(m) {
    case Greedy_method::shortest_first: return "greedy";
    case Greedy_method::praun: return "praun";
    case Greedy_method::kraevoy: return "kraevoy";
    case Greedy_method::schreiner: return "schreiner";
  }
  return "?";
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Limits and tracing options of `greedy_embedding()`.
struct Greedy_settings {
  double time_limit = std::numeric_limits<double>::infinity();  ///< seconds
  double repulsion_strength = 4.0;  ///< Praun's metric: weight 1 + strength * r (see Path_metric)
  Path_model path_model = Path_model::refined_midpoints;  ///< nodes paths may use (see Path_model)
  /// When not null: the run stops like at the time limit as soon as this flag is true (checked
  /// between path searches; used by `branch_and_bound_embedding()` for runs outliving its search).
  const std::atomic<bool>* stop = nullptr;
  /// Keep a candidate path across an insertion when the insertion provably cannot change its
  /// search (the condition is stated at `greedy_embedding()`); false recomputes every candidate
  /// in every round. The results are identical either way; true needs far fewer searches.
  bool reuse_candidates = true;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Outcome of a greedy method. `success == false` is a reported failure (dead end or time
/// limit), described in `status`; `embedding` then holds the partial embedding reached.
struct Greedy_result {
  /// The method that ran.
  Greedy_method method = Greedy_method::shortest_first;
  /// Whether every layout edge was embedded.
  bool success = false;
  /// "ok", or why the method stopped (dead end, time limit).
  std::string status;
  /// Stopped by the time limit or by `Greedy_settings::stop` before its end (a dead end is an end).
  bool interrupted = false;
  /// The embedding reached (complete when `success`).
  Layout_embedding embedding;
  double cost = std::numeric_limits<double>::infinity();  ///< total Euclidean length if success
  int postponed_swirls = 0;  ///< candidate insertions delayed by swirl detection
  int forced_swirls = 0;     ///< insertions made although every candidate swirled
  int refused_blocking = 0;  ///< Kraevoy: insertions refused because they would block a path
  /// Non-empty when the result has caveats, e.g. a target of genus > 0 (thesis 4.6.1).
  std::string warning;
  /// Seconds spent.
  double time_s = 0;
  /// Constrained shortest path searches run (`Embedding_path_search::find()` calls).
  std::size_t path_searches = 0;
  /// Nodes settled by those searches (machine-independent work).
  std::size_t settled_nodes = 0;
  /// Candidate paths taken over from an earlier round instead of searched again.
  std::size_t reused_candidates = 0;
};

namespace internal {
namespace layout {

/// Area-weighted normal at a path node of the current mesh.
inline Vec3 node_normal(const Halfedge_mesh& m, int n) {
  auto face_normal = [&](int f) {
    const int h = m.face_he[f];
    const Vec3& a = m.point[m.from(h)];
    return vcross(vsub(m.point[m.to[h]], a), vsub(m.point[m.to[m.next[h]]], a));
  };
  Vec3 N{{0, 0, 0}};
  if(Path_node::is_midpoint(n)) {
    const int e = Path_node::edge_of(n);
    for(int s = 0; s < 2; ++s)
      if(m.face[2 * e + s] >= 0) N = vadd(N, face_normal(m.face[2 * e + s]));
  } else {
    const int h0 = m.vertex_out[n];
    int h = h0;
    do {
      if(m.face[h] >= 0) N = vadd(N, face_normal(m.face[h]));
      h = m.ccw(h);
    } while(h != h0);
  }
  return N;
}

/// Swirl test of [PSS01] for a path of layout edge `e` (nodes of the current mesh of `M`):
/// the landmarks of the other corners of the layout face left (right) of `e` must lie left
/// (right) of the path, judged at the path node closest to them, in the tangent frame there,
/// for the corners that the path passes closer than half their distance to the path's ends.
inline bool path_swirls(const Layout_embedding& M, int e, const std::vector<int>& nodes) {
  if(nodes.size() < 3) return false;
  const Halfedge_mesh& m = M.mesh();
  const Halfedge_mesh& L = M.layout().mesh;
  std::vector<Vec3> p(nodes.size());
  for(std::size_t k = 0; k < nodes.size(); ++k) p[k] = Embedding_path_search::node_point(m, nodes[k]);
  for(int side = 0; side < 2; ++side) {
    const int lh = 2 * e + side;
    if(L.face[lh] < 0) continue;
    // Corners of the face other than the two ends of e.
    for(int g = L.next[L.next[lh]]; g != lh; g = L.next[g]) {
      const int w = L.from(g);
      if(w == L.from(lh) || w == L.to[lh]) continue;
      const Vec3& q = m.point[M.landmark(w)];
      std::size_t best = 1;
      double bd = std::numeric_limits<double>::infinity();
      for(std::size_t k = 1; k + 1 < p.size(); ++k) {
        const double d = vdist(p[k], q);
        if(d < bd) { bd = d; best = k; }
      }
      // Proximity check: only a path that passes close by the corner, much closer than its
      // endpoints are, can wrap around it; far corners say nothing about the local side.
      if(bd > 0.5 * std::min(vdist(q, p.front()), vdist(q, p.back()))) continue;
      Vec3 T = vsub(p[best + 1], p[best - 1]);
      if(side == 1) T = vscale(T, -1.0);  // walk along lh
      const Vec3 N = node_normal(m, nodes[best]);
      const double s = vdot(vsub(q, p[best]), vcross(N, T));
      if(s < 0) return true;  // on the right of lh, but the face of lh is on its left
    }
  }
  return false;
}

/// Union-find over layout vertices.
struct Layout_components {
  std::vector<int> parent;
  int count;
  explicit Layout_components(int n) : parent(n), count(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) { while(parent[x] != x) x = parent[x] = parent[parent[x]]; return x; }
  void unite(int a, int b) { a = find(a); b = find(b); if(a != b) { parent[a] = b; --count; } }
};

/// Flood fill of thesis 4.1.3 / [KSG03]: the regions of the target cut along the embedded
/// paths; an unembedded layout edge is still embeddable only if the sectors it must use at
/// both landmarks lie in one region. Returns the unembedded edges that are blocked.
inline std::vector<int> blocked_edges(const Layout_embedding& M) {
  const Halfedge_mesh& m = M.mesh();
  const int nf = m.number_of_faces();
  std::vector<int> comp(nf, -1);
  int nc = 0;
  std::vector<int> stack;
  for(int f0 = 0; f0 < nf; ++f0) {
    if(comp[f0] >= 0) continue;
    comp[f0] = nc;
    stack.push_back(f0);
    while(!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      int h = m.face_he[f];
      do {
        const int o = m.face[h ^ 1];
        if(o >= 0 && comp[o] < 0 && !M.is_edge_embedded(Halfedge_mesh::edge(h))) { comp[o] = nc; stack.push_back(o); }
        h = m.next[h];
      } while(h != m.face_he[f]);
    }
    ++nc;
  }
  // Regions of the faces in a sector (sorted). On a closed target they are one region; a
  // sector spanning the boundary of a target with holes may meet a region on either side.
  auto sector_regions = [&](int lh, int v) {
    const auto sec = M.sector(lh);
    int h = sec.first >= 0 ? sec.first : m.vertex_out[v];
    const int stop = sec.first >= 0 ? sec.second : h;
    std::vector<int> r;
    do {
      if(m.face[h] >= 0) r.push_back(comp[m.face[h]]);
      h = m.ccw(h);
    } while(h != stop);
    std::sort(r.begin(), r.end());
    return r;
  };
  std::vector<int> blocked;
  for(int e = 0; e < M.number_of_layout_edges(); ++e) {
    if(M.is_embedded(e)) continue;
    const std::vector<int> a = sector_regions(2 * e, M.landmark(M.layout().edge_source(e)));
    const std::vector<int> b = sector_regions(2 * e + 1, M.landmark(M.layout().edge_target(e)));
    std::vector<int> common;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
    if(common.empty()) blocked.push_back(e);
  }
  return blocked;
}

/// Average graph distance (Dijkstra over the unrefined target's edges) from each landmark to
/// all other landmarks: the "extremal vertex" score of [SAPH04].
inline std::vector<double> landmark_eccentricity(const Layout_embedding& M) {
  const Halfedge_mesh& T = M.original_target();
  const int nl = M.number_of_layout_vertices();
  std::vector<double> score(nl, 0.0);
  std::vector<double> d(T.number_of_vertices());
  for(int l = 0; l < nl; ++l) {
    std::fill(d.begin(), d.end(), std::numeric_limits<double>::infinity());
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    d[M.landmark(l)] = 0;
    q.emplace(0.0, M.landmark(l));
    while(!q.empty()) {
      auto [du, u] = q.top();
      q.pop();
      if(du > d[u]) continue;
      const int h0 = T.vertex_out[u];
      int h = h0;
      do {
        const int w = T.to[h];
        const double nd = du + vdist(T.point[u], T.point[w]);
        if(nd < d[w]) { d[w] = nd; q.emplace(nd, w); }
        h = T.ccw(h);
      } while(h != h0);
    }
    double s = 0;
    for(int k = 0; k < nl; ++k) s += d[M.landmark(k)];
    score[l] = nl > 1 ? s / (nl - 1) : 0.0;
  }
  return score;
}

/// A candidate path p(M, e) of a greedy round with what it takes to decide whether a later
/// insertion leaves its search unchanged (see `greedy_embedding()`).
struct Greedy_candidate {
  Traced_path path;
  /// Whether `path` may be taken over (false: trace it again).
  bool reusable = false;
  /// The sectors the search used at the source and target landmark (`Layout_embedding::sector`).
  std::pair<int, int> sector_source{-1, -1}, sector_target{-1, -1};
  /// The nodes the search settled, as a bitmap over `settled_bit()` indices (a node created
  /// after the search lies beyond it: not settled), or, for a search that settled few nodes
  /// of a large mesh, as the sorted list `settled_list` (the bitmap is then empty). The bitmap
  /// is built in time linear in the settled nodes (sorting them took 13% of a greedy run on
  /// the 26k vertex armadillo, issue 7); the list keeps memory at most that of the list.
  std::vector<std::uint64_t> settled;
  /// The settled nodes (`Path_node` encoding), sorted, when `settled` is empty.
  std::vector<int> settled_list;
};

/// Bit of a path node (`Path_node` encoding) in `Greedy_candidate::settled`: vertices and edge
/// midpoints interleaved, so the range grows with the refined mesh.
inline std::size_t settled_bit(int n) {
  return Path_node::is_midpoint(n) ? 2 * static_cast<std::size_t>(Path_node::edge_of(n)) + 1 : 2 * static_cast<std::size_t>(n);
}

/// Stores the settled log of a search (`Embedding_path_search::set_settled_log`, repeats
/// allowed) in `c`: a bitmap sized for the nodes of `m` when it takes no more memory than the
/// log (32 bits a node), else the sorted, deduplicated log.
inline void store_settled(const Halfedge_mesh& m, std::vector<int>& log, Greedy_candidate& c) {
  const std::size_t range = 2 * static_cast<std::size_t>(std::max(m.number_of_vertices(), m.number_of_edges())) + 2;
  c.settled.clear();
  c.settled_list.clear();
  if(range > 32 * log.size()) {
    std::sort(log.begin(), log.end());
    log.erase(std::unique(log.begin(), log.end()), log.end());
    c.settled_list = log;
    return;
  }
  c.settled.assign((range + 63) / 64, 0);
  for(int n : log) {
    const std::size_t b = settled_bit(n);
    c.settled[b >> 6] |= std::uint64_t(1) << (b & 63);
  }
}

/// The nodes an insertion can affect, as seen by a later search: the corners and edge
/// midpoints (`Path_node` encoding, sorted) of every target face whose connectivity or whose
/// elements' blocked flags the insertion of `nodes` into `M` changes: the two faces of each
/// crossed (split) edge, the two faces of each edge the path runs along, and the faces around
/// each interior path vertex. A search that settled none of them read none of these faces.
inline std::vector<int> insertion_footprint(const Layout_embedding& M, const std::vector<int>& nodes) {
  const Halfedge_mesh& m = M.mesh();
  std::vector<int> faces;
  auto edge_faces = [&](int ed) {
    for(int s = 0; s < 2; ++s)
      if(m.face[2 * ed + s] >= 0) faces.push_back(m.face[2 * ed + s]);
  };
  for(std::size_t k = 0; k < nodes.size(); ++k) {
    const int n = nodes[k];
    if(Path_node::is_midpoint(n)) { edge_faces(Path_node::edge_of(n)); continue; }
    if(k + 1 < nodes.size() && !Path_node::is_midpoint(nodes[k + 1]))
      edge_faces(Halfedge_mesh::edge(m.find_halfedge(n, nodes[k + 1])));
    if(k == 0 || k + 1 == nodes.size()) continue;  // landmarks: only their sectors change
    m.append_faces_around(n, faces);
  }
  std::vector<int> touched;
  touched.reserve(6 * faces.size());
  for(int f : faces) {
    int h = m.face_he[f];
    do {
      touched.push_back(Path_node::vertex(m.to[h]));
      touched.push_back(Path_node::midpoint(Halfedge_mesh::edge(h)));
      h = m.next[h];
    } while(h != m.face_he[f]);
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  return touched;
}

/// Whether the search of candidate `c` settled a node of an insertion's footprint.
inline bool footprint_meets(const Greedy_candidate& c, const std::vector<int>& footprint) {
  for(int n : footprint) {
    if(c.settled.empty()) {
      if(std::binary_search(c.settled_list.begin(), c.settled_list.end(), n)) return true;
      continue;
    }
    const std::size_t b = settled_bit(n);
    if((b >> 6) < c.settled.size() && ((c.settled[b >> 6] >> (b & 63)) & 1)) return true;
  }
  return false;
}

} // namespace layout
} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Number of embedded edges whose path fails the swirl test of [PSS01] (see
/// `internal::layout::path_swirls`): a measure of swirls in a result, comparable across methods.
/// \param M an embedding
/// \return the number of swirling paths. Complexity: linear in the total path length.
inline int count_swirls(const Layout_embedding& M) {
  int n = 0;
  for(int e = 0; e < M.number_of_layout_edges(); ++e)
    if(M.is_embedded(e) && internal::layout::path_swirls(M, e, M.path(e))) ++n;
  return n;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Runs one greedy method from the (usually empty) embedding `start`. Each round traces a
/// candidate path p(M, e) for every unembedded edge (4.3.2), then inserts one according to the
/// method's rule; ties go to the smaller layout edge index, so results are deterministic.
///
/// Candidate reuse (`Greedy_settings::reuse_candidates`, issue 7): a candidate p(M, e') traced
/// in an earlier round is kept, and its search not run again, when that search would repeat
/// step by step. A search (`Embedding_path_search::find()`, all its attempts) reads, besides the
/// sectors of e' at its landmarks, only the connectivity, positions and blocked flags of the
/// target faces incident to the nodes it settles (around a settled vertex; the two faces of a
/// settled midpoint's edge): it pushes only neighbours within those faces, and the faces it
/// checks for a repeated use are those of the path's nodes. Inserting a path P changes only
/// the faces of the edges P crosses (split) or runs along, the faces around P's interior
/// vertices (now blocked), the outgoing direction of the split edges' ends, and the sectors
/// at P's landmarks; every other element keeps its index and data, and midpoint node numbers
/// shift by the number of new vertices, which keeps their order (the heap's tie-break). Hence
/// the candidate of e' is kept when, for every path inserted since it was traced, its search
/// settled no corner and no edge midpoint of those faces, and both of its sectors are
/// unchanged; otherwise it is traced again. Results are identical with and without reuse
/// (tested on three mesh types, both path models).
/// \param start the starting embedding (its paths are kept)
/// \param method the greedy method
/// \param settings the time limit, Praun's repulsion strength, the path model and candidate reuse
/// \return the result (a failure is reported, not thrown). Complexity: without reuse, one
/// candidate search per unembedded edge per round, with as many rounds as layout edges; with
/// reuse, one per round for each candidate the last insertion may change, plus
/// O(|P|) lookups per kept candidate (O(|P| log S) for a search that settled S < 1/32 of the
/// nodes), and per candidate a bitmap over the refined mesh's nodes or the list of its S nodes.
inline Greedy_result greedy_embedding(const Layout_embedding& start, Greedy_method method,
                                      const Greedy_settings& settings = Greedy_settings()) {
  using namespace internal::layout;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  Greedy_result R;
  R.method = method;
  R.embedding = start;
  Layout_embedding& M = R.embedding;
  const int ne = M.number_of_layout_edges();
  if(M.target_genus() > 0)
    R.warning = "target has genus " + std::to_string(M.target_genus()) +
                ": shortest-path embeddings need not cut it into disks (thesis 4.6.1)";
  const bool tree_first = method != Greedy_method::kraevoy;
  const bool swirl_detection = method == Greedy_method::praun || method == Greedy_method::schreiner;
  const Path_metric geodesic;
  const Path_metric metric = method == Greedy_method::praun ? Path_metric::vertex_repulsive(start, settings.repulsion_strength) : geodesic;
  std::vector<int> extremal(M.number_of_layout_vertices(), 0);
  if(method == Greedy_method::schreiner) {
    const std::vector<double> score = landmark_eccentricity(M);
    std::vector<double> sorted = score;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted[sorted.size() / 2];
    for(std::size_t l = 0; l < score.size(); ++l) extremal[l] = score[l] >= median ? 1 : 0;
  }
  Layout_components comps(M.number_of_layout_vertices());
  for(int e = 0; e < ne; ++e)
    if(M.is_embedded(e)) comps.unite(M.layout().edge_source(e), M.layout().edge_target(e));
  Embedding_path_search search(settings.path_model);
  std::vector<Greedy_candidate> cand(ne);
  std::vector<int> settled_log;  // of the current search, stored in its candidate
  Layout_embedding trial;        // Kraevoy's tentative insertions
  auto stopped = [&] { return settings.stop && settings.stop->load(std::memory_order_relaxed); };
  auto finish = [&](const std::string& status) {
    R.status = status;
    R.path_searches = static_cast<std::size_t>(search.statistics().searches);
    R.settled_nodes = static_cast<std::size_t>(search.statistics().settled);
    R.time_s = elapsed();
  };
  // Inserts the candidate of `e` into M and forgets the candidates the insertion may change.
  auto insert_candidate = [&](int e) {
    if(settings.reuse_candidates) {
      const std::vector<int> footprint = insertion_footprint(M, cand[e].path.nodes);
      for(int f = 0; f < ne; ++f)
        if(f != e && cand[f].reusable && footprint_meets(cand[f], footprint)) cand[f].reusable = false;
    }
    M.insert_path(e, cand[e].path.nodes);
    cand[e].reusable = false;
    cand[e].settled = std::vector<std::uint64_t>();
    cand[e].settled_list = std::vector<int>();
  };
  while(!M.is_complete()) {
    if(elapsed() > settings.time_limit || stopped()) {
      R.interrupted = true;
      finish(std::string(stopped() ? "stopped" : "time limit reached") + " after " + std::to_string(M.number_of_embedded_edges()) + " of " + std::to_string(ne) + " edges");
      return R;
    }
    for(int e = 0; e < ne; ++e) {
      if(M.is_embedded(e)) continue;
      if(stopped()) break;  // reported by the check above
      Greedy_candidate& c = cand[e];
      if(c.reusable && c.sector_source == M.sector(2 * e) && c.sector_target == M.sector(2 * e + 1)) {
        ++R.reused_candidates;
        continue;
      }
      settled_log.clear();
      if(settings.reuse_candidates) search.set_settled_log(&settled_log);
      c.path = search.find(M, e, metric);
      search.set_settled_log(nullptr);
      if(!c.path.found) {
        finish("dead end: layout edge " + std::to_string(e) + " is blocked after " +
               std::to_string(M.number_of_embedded_edges()) + " insertions");
        return R;
      }
      c.reusable = settings.reuse_candidates;
      c.sector_source = M.sector(2 * e);
      c.sector_target = M.sector(2 * e + 1);
      if(settings.reuse_candidates) store_settled(M.mesh(), settled_log, c);
    }
    if(stopped()) continue;  // candidates incomplete: the check at the loop head reports it
    // Candidates ordered by the method's key.
    struct Key { int tree, cls, swirl; double cost; int e; };
    std::vector<Key> keys;
    for(int e = 0; e < ne; ++e) {
      if(M.is_embedded(e)) continue;
      const int a = M.layout().edge_source(e), b = M.layout().edge_target(e);
      Key k{0, 0, 0, cand[e].path.cost, e};
      if(tree_first && comps.count > 1 && comps.find(a) == comps.find(b)) k.tree = 1;
      if(method == Greedy_method::schreiner) k.cls = 2 - extremal[a] - extremal[b];
      keys.push_back(k);
    }
    // Swirl detection only where it can change the decision (among the eligible keys).
    if(swirl_detection)
      for(Key& k : keys)
        if(k.tree == 0) k.swirl = path_swirls(M, k.e, cand[k.e].path.nodes) ? 1 : 0;
    std::sort(keys.begin(), keys.end(), [](const Key& x, const Key& y) {
      return std::tie(x.tree, x.cls, x.swirl, x.cost, x.e) < std::tie(y.tree, y.cls, y.swirl, y.cost, y.e);
    });
    if(swirl_detection) {
      for(const Key& k : keys) if(k.tree == 0 && k.swirl) ++R.postponed_swirls;
      if(keys.front().swirl) { ++R.forced_swirls; R.postponed_swirls -= 1; }
    }
    int chosen = -1;
    if(method == Greedy_method::kraevoy) {
      for(const Key& k : keys) {
        trial = M;  // into the kept copy: reuses its arrays
        trial.insert_path(k.e, cand[k.e].path.nodes);
        if(blocked_edges(trial).empty()) {
          chosen = k.e;
          insert_candidate(chosen);  // the trial's insertion, with the cache bookkeeping
          break;
        }
        ++R.refused_blocking;
      }
      if(chosen < 0) {
        finish("dead end: every candidate insertion blocks a future path after " +
               std::to_string(M.number_of_embedded_edges()) + " insertions");
        return R;
      }
    } else {
      chosen = keys.front().e;
      insert_candidate(chosen);
    }
    comps.unite(M.layout().edge_source(chosen), M.layout().edge_target(chosen));
  }
  if(method == Greedy_method::praun) {
    // Final geodesic retrace [PSS01]: each path, in insertion order, is replaced by its
    // shortest geodesic path given all the others. The old path stays feasible, so this never
    // fails and never lengthens a path.
    const std::vector<int> order = M.insertion_sequence();
    for(int e : order) {
      const std::vector<int> old = M.path(e);
      M.remove_path(e);
      Traced_path p = search.find(M, e, geodesic);
      if(p.found) M.insert_path(e, p.nodes);
      else M.insert_path(e, old);
    }
  }
  R.success = true;
  R.cost = M.cost();
  finish("ok");
  return R;
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_GREEDY_EMBEDDING_H
