// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Large-neighbourhood search on the incumbent of the branch-and-bound layout embedding (issue 7,
// session 7): a primal heuristic. The paths of a small set of layout edges (one edge, a layout
// face, the star of a landmark, the two faces at an edge, the stars of both ends of an edge) are
// removed from a complete embedding and inserted again by a depth-first branch-and-bound over
// their insertion orders (thesis 4.4 restricted to those edges: candidate paths, the bound of
// 4.4.3, conflicts and delayed insertions of 4.4.5, reuse of candidates of 4.4.7), in the path
// model of its searchers: by default the thesis model (Path_model::refined_midpoints), which works
// on the incumbent as it is; with Path_model::original_midpoints every embedding it produces is
// one that the bounds of the search cover. Only incumbents change; bounds, pruning and proofs are
// untouched.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_NEIGHBOURHOOD_SEARCH_H
#define CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_NEIGHBOURHOOD_SEARCH_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/shortest_paths.h>
#include <CGAL/Surface_map_topology/validate_embedding.h>
#include <CGAL/Surface_map_topology/internal/layout/Bnb_tree.h>
#include <CGAL/Surface_map_topology/internal/layout/Original_node.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {
namespace internal {
namespace layout {

/// The original target face holding the segment between two consecutive nodes of a sound path
/// (Path_node encoding of the original target `T`): -1 for a step along an original edge, -2
/// when the segment is no arc of Path_model::original_midpoints (those arcs join a corner and
/// the midpoint of the opposite edge, or the midpoints of two edges, of one original triangle;
/// a segment along the edge of its midpoint is none).
inline int lns_arc_face(const Halfedge_mesh& T, int x, int y) {
  if(!Path_node::is_midpoint(x) && !Path_node::is_midpoint(y)) return T.find_halfedge(x, y) >= 0 ? -1 : -2;
  if(!Path_node::is_midpoint(x)) std::swap(x, y);
  const int e = Path_node::edge_of(x);
  const bool along = Path_node::is_midpoint(y) ? Path_node::edge_of(y) == e : (T.to[2 * e] == y || T.to[2 * e + 1] == y);
  if(along) return -2;
  const int f = Embedding_path_search::segment_face(T, x, y);
  return f < 0 ? -2 : f;
}

/// The paths of the embedding `M` (built from an empty embedding) that are paths of
/// Path_model::original_midpoints, as node sequences in the encoding of the original target:
/// every vertex an original vertex or the midpoint of an original edge, every segment an arc of
/// the model, and (taking the paths in insertion order) no original triangle holding a segment
/// of a path taken before. Such paths can be inserted in any order into any embedding made of
/// some of the others (the triangles they cross stay intact, the edges they cross unsplit), and
/// an unsplit original edge keeps its index in every refinement (`Halfedge_mesh::split_edge`),
/// so the encoding is valid in each such state. Returns per layout edge its sequence, empty for
/// the paths not taken (not embedded, or of the thesis model: crossing halves of split edges,
/// or sharing a triangle). Complexity: O(total path length) plus O(original faces).
inline std::vector<std::vector<int>> lns_sound_part(const Layout_embedding& M) {
  const Halfedge_mesh& T = M.original_target();
  const Halfedge_mesh& R = M.mesh();
  const int n0 = T.number_of_vertices();
  std::vector<char> face_used(T.number_of_faces(), 0);
  std::vector<std::vector<int>> nodes(M.number_of_layout_edges());
  std::vector<int> faces;
  for(int e : M.insertion_sequence()) {
    std::vector<int> out;
    bool sound = true;
    for(int v : M.path(e)) {
      const int x = original_node_of_vertex(M, v);
      if(x >= 0 && x < n0) { out.push_back(Path_node::vertex(x)); continue; }
      // A midpoint of an original edge, at the midpoint (not a smoothed crossing position).
      if(x < 0 || R.point[v] != vscale(vadd(T.point[R.parent_a[v - n0]], T.point[R.parent_b[v - n0]]), 0.5)) { sound = false; break; }
      out.push_back(Path_node::midpoint(x - n0));
    }
    faces.clear();
    for(std::size_t k = 0; sound && k + 1 < out.size(); ++k) {
      const int f = lns_arc_face(T, out[k], out[k + 1]);
      if(f == -2 || (f >= 0 && face_used[f])) sound = false;
      if(f >= 0) faces.push_back(f);
    }
    if(!sound) continue;
    for(int f : faces) face_used[f] = 1;
    nodes[e] = std::move(out);
  }
  return nodes;
}

/// The embedding `M` (thesis model, every split at an edge midpoint) on a fresh copy of the
/// target refined only as far as its paths need: the splits that made a vertex of a path, or an
/// ancestor (`parent_a`, `parent_b`) of one, are replayed in their order, the others (vertices
/// of paths removed since) are left out, then the paths are inserted in `M`'s insertion order.
/// Each edge of `M`'s mesh between two kept vertices is an edge of the copy (by induction over
/// the splits: a refined triangle between kept vertices has no kept vertex inside, so it is a
/// face of the copy too, and a split of an edge between kept vertices connects the same
/// opposite corners), so every path keeps its vertices, positions and length. Writes the copy
/// to `C` and returns `true`; returns `false` (`C` unspecified) if a kept vertex is not at the
/// midpoint of its parents or a replay step fails. The copy numbers its refined vertices anew, so
/// it need not be a refinement of another embedding's mesh (nothing relies on that). Complexity:
/// O(refined mesh size + total path length) plus one split per kept vertex.
/// \param M the embedding (thesis model)
/// \param C receives the compacted copy
/// \param drop layout edges whose paths are left out of the copy (as if removed from `M` first)
/// \return whether the copy was made
inline bool lns_compact(const Layout_embedding& M, Layout_embedding& C, const std::vector<int>& drop = std::vector<int>()) {
  const Halfedge_mesh& R = M.mesh();
  const int n0 = R.original_vertices, nv = R.number_of_vertices();
  std::vector<char> keep(nv, 0), dropped(M.number_of_layout_edges(), 0);
  for(int e : drop) dropped[e] = 1;
  std::vector<int> sequence;
  for(int e : M.insertion_sequence())
    if(!dropped[e]) sequence.push_back(e);
  for(int e : sequence)
    for(int v : M.path(e)) keep[v] = 1;
  for(int v = nv - 1; v >= n0; --v)  // parents precede their children
    if(keep[v]) keep[R.parent_a[v - n0]] = keep[R.parent_b[v - n0]] = 1;
  C = Layout_embedding(M.layout_ptr(), M.original_target_ptr(), M.landmarks());
  std::vector<int> to(nv, -1);
  for(int v = 0; v < n0; ++v) to[v] = v;
  try {
    for(int v = n0; v < nv; ++v) {
      if(!keep[v]) continue;
      to[v] = C.split_target_edge(to[R.parent_a[v - n0]], to[R.parent_b[v - n0]]);
      if(C.mesh().point[to[v]] != R.point[v]) return false;
    }
    for(int e : sequence) {
      std::vector<int> nodes;
      for(int v : M.path(e)) nodes.push_back(Path_node::vertex(to[v]));
      C.insert_path(e, nodes);
    }
  } catch(const Error&) {  // Invalid_input included: the mesh was not refined by midpoint splits
    return false;
  }
  // Same positions in the same order: the same lengths (c(M) itself may differ in the last bits,
  // it is a running sum over insertions and removals).
  for(int e : sequence)
    if(C.path_length(e) != M.path_length(e)) return false;
  return true;
}

/// Result of one neighbourhood's re-insertion (`Lns_reinsertion`).
struct Lns_outcome {
  bool improved = false;  ///< an embedding cheaper than the one to beat was found
  bool aborted = false;   ///< stopped by the stop predicate (the result is then discarded)
  Layout_embedding M;     ///< the cheapest complete embedding found, if improved
};

/// Depth-first branch-and-bound over the insertion orders of the unembedded edges of a state
/// (thesis 4.4 restricted to them), in the path model of the searcher: at each state the
/// candidates, the bound c(M) + sum of candidates (4.4.3) against the cheapest completion so
/// far, each search capped at the cost where the bound would reach it; a conflict-free state
/// (4.4.5) is completed at once; otherwise the children insert the candidate of an edge in
/// conflict (cheapest candidate first, so the first leaf is the shortest-first greedy order).
/// In Path_model::original_midpoints candidates are reused from the parent where the inserted
/// path does not conflict with them and a conflict-free state is completed with its candidates
/// as they are (both exact there, 4.4.7), and the bound is a lower bound of every completion;
/// in the thesis model candidates are traced in every state, a conflict-free state is completed
/// by fresh searches (increasing edge index) and the bound is a heuristic (refinement shortcuts).
/// Stops after `max_searches` path searches (the best completion so far is kept). Deterministic.
class Lns_reinsertion {
public:
  /// \param search the searcher (its path model is that of the re-inserted paths)
  /// \param to_beat the cost to beat (the embedding the state was taken from)
  /// \param max_searches the most path searches
  /// \param stop polled before each search (time limit)
  Lns_reinsertion(Embedding_path_search& search, double to_beat, std::size_t max_searches, const std::function<bool()>& stop)
      : search_(search), sound_(search.path_model() == Path_model::original_midpoints), best_(to_beat), max_searches_(max_searches),
        stop_(stop) {}

  /// Completes `S` and returns the outcome.
  Lns_outcome run(const Layout_embedding& S) {
    const std::vector<const Bnb_candidate*> none(S.number_of_layout_edges(), nullptr);
    visit(S, none, nullptr);
    return std::move(out_);
  }

private:
  bool out_of_budget() const { return searches_ >= max_searches_; }
  bool can_search() {
    if(out_of_budget()) return false;
    if(stop_()) { out_.aborted = true; return false; }
    return true;
  }

  void visit(const Layout_embedding& S, const std::vector<const Bnb_candidate*>& parent, const std::vector<int>* stale) {
    const int ne = S.number_of_layout_edges();
    std::vector<const Bnb_candidate*> all(ne, nullptr);
    std::vector<int> todo;
    for(int f = 0; f < ne; ++f) {
      if(S.is_embedded(f)) continue;
      if(sound_ && parent[f] && stale && !std::binary_search(stale->begin(), stale->end(), f)) all[f] = parent[f];
      else todo.push_back(f);
    }
    // The bound grows with each candidate; edges still to be traced count with their parent's
    // candidate (the parent's search graph contains this one's), so each search is capped where
    // the bound reaches the cost to beat.
    double partial = S.cost();
    for(int f = 0; f < ne; ++f)
      if(all[f]) partial += all[f]->bound;
    auto lower = [&](int f) { return sound_ && parent[f] ? parent[f]->bound : 0.0; };
    for(int f : todo) partial += lower(f);
    std::vector<Bnb_candidate> fresh(todo.size());
    for(std::size_t k = 0; k < todo.size(); ++k) {
      const int f = todo[k];
      partial -= lower(f);
      if(!(partial < best_) || !can_search()) return;
      Traced_path p = search_.find(S, f, Path_metric(), (best_ - partial) * (1 + 1e-12));
      ++searches_;
      if(!p.found) return;  // capped (the bound reaches the cost to beat), blocked or unrealizable
      fresh[k] = {f, p.cost, p.graph_cost, std::move(p.nodes)};
      all[f] = &fresh[k];
      partial += p.graph_cost;
    }
    if(!(partial < best_)) return;
    const std::vector<std::vector<int>> conf = bnb_conflicts(S, all);
    std::vector<int> children;
    for(int f = 0; f < ne; ++f)
      if(all[f] && !conf[f].empty()) children.push_back(f);
    if(children.empty()) {
      // No conflicts (4.4.5): in the sound model the candidates stay valid shortest paths while
      // the others are inserted, so this is the completion of every insertion order.
      Layout_embedding C = S;
      for(int f = 0; f < ne; ++f) {
        if(!all[f]) continue;
        if(sound_) { C.insert_path(f, all[f]->nodes); continue; }
        if(!can_search()) return;
        const Traced_path p = search_.find(C, f);
        ++searches_;
        if(!p.found) return;
        C.insert_path(f, p.nodes);
      }
      if(C.cost() < best_) {
        best_ = C.cost();
        out_.improved = true;
        out_.M = std::move(C);
      }
      return;
    }
    std::stable_sort(children.begin(), children.end(), [&](int a, int b) { return all[a]->cost < all[b]->cost; });
    for(int e : children) {
      if(out_of_budget() || out_.aborted) return;
      Layout_embedding C = S;
      C.insert_path(e, all[e]->nodes);
      visit(C, all, &conf[e]);
    }
  }

  Embedding_path_search& search_;
  bool sound_;
  double best_;
  std::size_t max_searches_;
  const std::function<bool()>& stop_;
  std::size_t searches_ = 0;
  Lns_outcome out_;
};

/// Sorted, deduplicated sets of layout edges, in the order given; sets of more than
/// `max_size` edges are left out.
inline void lns_add_set(std::vector<std::vector<int>>& sets, std::vector<int> s, std::size_t max_size) {
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  if(s.empty() || s.size() > max_size) return;
  if(std::find(sets.begin(), sets.end(), s) == sets.end()) sets.push_back(std::move(s));
}

/// The neighbourhoods of the layout `L`, in levels: (0) each edge alone, (1) the edges of each
/// face, of each vertex star and of the two faces at each edge, (2) the stars of both ends of
/// each edge. A set appears once, at its first level; sets above `max_size` edges are left out.
/// `level` receives the level of each set.
inline std::vector<std::vector<int>> lns_neighbourhoods(const Layout_embedding::Layout& L, std::size_t max_size, std::vector<int>& level) {
  const Halfedge_mesh& m = L.mesh;
  std::vector<std::vector<int>> sets;
  level.clear();
  auto face_edges = [&](int h, std::vector<int>& out) {
    if(m.face[h] < 0) return;
    int g = h;
    do { out.push_back(Halfedge_mesh::edge(g)); g = m.next[g]; } while(g != h);
  };
  auto star = [&](int v, std::vector<int>& out) {
    const int h0 = m.vertex_out[v];
    if(h0 < 0) return;
    int h = h0;
    do { out.push_back(Halfedge_mesh::edge(h)); h = m.ccw(h); } while(h != h0);
  };
  auto close_level = [&](int lv) { level.resize(sets.size(), lv); };
  for(int e = 0; e < m.number_of_edges(); ++e) lns_add_set(sets, {e}, max_size);
  close_level(0);
  for(int f = 0; f < m.number_of_faces(); ++f) {
    std::vector<int> s;
    face_edges(m.face_he[f], s);
    lns_add_set(sets, s, max_size);
  }
  for(int v = 0; v < m.number_of_vertices(); ++v) {
    std::vector<int> s;
    star(v, s);
    lns_add_set(sets, s, max_size);
  }
  for(int e = 0; e < m.number_of_edges(); ++e) {
    std::vector<int> s;
    face_edges(2 * e, s);
    face_edges(2 * e + 1, s);
    lns_add_set(sets, s, max_size);
  }
  close_level(1);
  for(int e = 0; e < m.number_of_edges(); ++e) {
    std::vector<int> s;
    star(m.to[2 * e], s);
    star(m.to[2 * e + 1], s);
    lns_add_set(sets, s, max_size);
  }
  close_level(2);
  return sets;
}

/// The kick sets of the layout of `start`, one per layout vertex v with a free edge: the edges
/// of the faces (and boundary edges) at the layout vertices within `rings` - 1 edges of v, the
/// edges `start` embeds left out, sorted. `rings` = 1: the wheel of v (its star and the edges
/// of the faces around it; on the icosahedron 10 of the 30 edges); 2: also the wheels of its
/// neighbours (25 of 30). The sets of `Neighbourhood_search::kick()`, not capped by `max_size`
/// (a kick re-inserts them one by one).
inline std::vector<std::vector<int>> lns_wheels(const Layout_embedding& start, int rings) {
  const Halfedge_mesh& m = start.layout().mesh;
  const int nv = m.number_of_vertices();
  std::vector<std::vector<int>> out;
  std::vector<int> depth(nv, -1), ring;
  for(int v = 0; v < nv; ++v) {
    if(m.vertex_out[v] < 0) continue;
    // Breadth-first over the layout's edges, up to `rings` - 1 steps.
    std::fill(depth.begin(), depth.end(), -1);
    ring.assign(1, v);
    depth[v] = 0;
    for(std::size_t k = 0; k < ring.size(); ++k) {
      const int u = ring[k], h0 = m.vertex_out[u];
      if(depth[u] + 1 >= rings || h0 < 0) continue;
      int h = h0;
      do {
        const int w = m.to[h];
        if(depth[w] < 0) { depth[w] = depth[u] + 1; ring.push_back(w); }
        h = m.ccw(h);
      } while(h != h0);
    }
    std::vector<int> s;
    for(int u : ring) {
      const int h0 = m.vertex_out[u];
      if(h0 < 0) continue;
      int h = h0;
      do {
        if(m.face[h] >= 0) {
          int g = h;
          do { s.push_back(Halfedge_mesh::edge(g)); g = m.next[g]; } while(g != h);
        } else s.push_back(Halfedge_mesh::edge(h));
        h = m.ccw(h);
      } while(h != h0);
    }
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
    s.erase(std::remove_if(s.begin(), s.end(), [&](int e) { return start.is_embedded(e); }), s.end());
    if(!s.empty()) out.push_back(std::move(s));
  }
  return out;
}

/// The large-neighbourhood search of the branch-and-bound (`Branch_and_bound_settings::
/// neighbourhood_search`). It keeps a base, the cheapest complete embedding offered to it or
/// found by it, and tries each neighbourhood once on a base: its edges' paths are removed and
/// inserted again by `Lns_reinsertion` in the path model of the search; an improvement that the
/// exact validator accepts replaces the base and makes the neighbourhoods touching a landmark of
/// a changed path untried again. Neighbourhoods are tried by level, then by the excess of their
/// paths over the shortest paths of their edges in the empty embedding (largest first), then by
/// index: deterministic. Two path models:
/// - Path_model::refined_midpoints (the thesis model, that of the greedy methods and of the
///   completions of dead ends): the base is the incumbent as it is; the paths are removed from a
///   copy of it (`Layout_embedding::remove_path()`, the refinement stays, so the removed paths'
///   vertices remain usable and the old paths stay available). A base refined beyond
///   `compact_above` (default 4) times the original vertices is compacted (`lns_compact()`: the vertices of
///   paths replaced since are dropped), which bounds the size of its copies.
/// - Path_model::original_midpoints (the model of the search and of its bounds): the base must
///   consist of paths of that model (`lns_sound_part()`); an incumbent that does not keeps its
///   paths of that model and the others are inserted again as a neighbourhood. The state without
///   the neighbourhood is rebuilt from the empty embedding in the base's insertion order (removing
///   paths would leave split edges, which that model cannot use). Needs a `start` without paths.
/// With `enable_kicks()` (thesis model) it does not stop at a local optimum of these
/// neighbourhoods: `kick()` re-inserts a larger set (a wheel) in a seeded random order and the
/// descent restarts from the result, the cheapest base kept apart (iterated local search,
/// session 10).
/// Not thread-safe except `try_neighbourhood()` (const).
class Neighbourhood_search {
public:
  /// Neighbourhoods of at most this many edges.
  static constexpr std::size_t max_size = 9;
  /// Path searches of one re-insertion, per edge of the neighbourhood.
  static constexpr std::size_t searches_per_edge = 100;
  /// Smallest relative improvement accepted: in the thesis model each accepted re-insertion
  /// refines the target further (the removed paths' vertices stay), and below this the
  /// improvements are a creep toward geodesics that costs more in mesh size than it gains.
  static constexpr double min_gain = 1e-5;
  /// In the thesis model, no neighbourhood is tried on a base whose refined target has more
  /// than this many times the vertices of the original one even after compaction (bounds the
  /// memory of the copies).
  static constexpr int max_refinement = 8;
  /// In the thesis model, by default a base whose refined target has more than this many times
  /// the vertices of the original one is compacted (`lns_compact()`). Not at once: the vertices
  /// of replaced paths are routes for later re-insertions; compaction trades incumbent quality
  /// at equal work for memory (manual, "Session 8: the neighbourhood search as a default").
  static constexpr double default_compact_above = 4;

  /// \param start the embedding the branch-and-bound completes; the edges it embeds are never removed
  /// \param model the path model of the re-inserted paths
  /// \param compact_above thesis model: compact a base refined beyond this many times the original
  ///        vertices (0: every base)
  Neighbourhood_search(const Layout_embedding& start, Path_model model, double compact_above = default_compact_above)
      : start_(start), sound_(model == Path_model::original_midpoints), compact_above_(compact_above) {
    if(!sound_ || start.number_of_embedded_edges() == 0) {
      std::vector<int> lv;
      const std::vector<std::vector<int>> all = lns_neighbourhoods(start.layout(), max_size, lv);
      for(std::size_t i = 0; i < all.size(); ++i) {
        std::vector<int> s;
        for(int e : all[i])
          if(!start.is_embedded(e)) s.push_back(e);
        const std::size_t before = sets_.size();
        lns_add_set(sets_, s, max_size);
        if(sets_.size() > before) level_.push_back(lv[i]);
      }
    }
    tried_.assign(sets_.size(), 0);
  }

  /// Whether the search applies: some layout edge can be removed (and, in the sound model,
  /// `start` has no paths).
  bool enabled() const { return !sets_.empty(); }
  /// Whether a base is known.
  bool has_base() const { return has_base_; }
  /// The base (valid if `has_base()`).
  const Layout_embedding& base() const { return base_; }
  /// The neighbourhoods (sorted edge sets).
  const std::vector<std::vector<int>>& neighbourhoods() const { return sets_; }

  /// Offers a complete embedding found elsewhere: taken as the base if cheaper and the exact
  /// validator (`validate_embedding()`) accepts it. In the sound model an embedding with paths
  /// of another model keeps those of the sound model (`lns_sound_part()`) and the others are
  /// inserted again as a neighbourhood (`Lns_reinsertion`); a completion cheaper than the base
  /// is taken. Its path searches (and once, one per edge for the shortest paths in the empty
  /// embedding that order the neighbourhoods) are counted by `search`'s statistics.
  void offer(const Layout_embedding& M, Embedding_path_search& search, const std::function<bool()>& stop) {
    shortest_lengths(search);
    if(!enabled() || !M.is_complete() || (has_base_ && !(M.cost() < best().cost()))) return;
    if(!sound_) {
      take(M, false);
      return;
    }
    std::vector<std::vector<int>> nodes = lns_sound_part(M);
    Layout_embedding S = start_;
    std::size_t missing = 0;
    for(int e : M.insertion_sequence()) {
      if(nodes[e].empty()) ++missing;
      else S.insert_path(e, nodes[e]);
    }
    if(missing == 0) {
      take(M, false);
      return;
    }
    const double to_beat = has_base_ ? base_.cost() * (1 - min_gain) : std::numeric_limits<double>::infinity();
    Lns_outcome repaired = Lns_reinsertion(search, to_beat, searches_per_edge * missing, stop).run(S);
    if(repaired.improved && !repaired.aborted) take(repaired.M, false);
  }

  /// Up to `k` untried neighbourhoods, in the order described above (empty: none left).
  std::vector<int> next(std::size_t k) const {
    std::vector<int> out;
    if(!has_base_) return out;
    if(base_.mesh().number_of_vertices() > max_refinement * start_.original_target().number_of_vertices()) return out;
    for(int i : order_)
      if(!tried_[i] && out.size() < k) out.push_back(i);
    return out;
  }

  /// Re-inserts the edges of neighbourhood `i` into the base without them (thread-safe with
  /// distinct searchers, whose path model must be that of the search). Path searches are capped
  /// at `searches_per_edge` per edge of the neighbourhood.
  Lns_outcome try_neighbourhood(int i, Embedding_path_search& search, const std::function<bool()>& stop) const {
    Layout_embedding S;
    if(sound_) {
      std::vector<char> removed(start_.number_of_layout_edges(), 0);
      for(int e : sets_[i]) removed[e] = 1;
      S = start_;
      for(int e : base_.insertion_sequence())
        if(!removed[e]) S.insert_path(e, nodes_[e]);
    } else {
      S = base_;
      for(int e : sets_[i]) S.remove_path(e);
    }
    Lns_reinsertion dfs(search, base_.cost() * (1 - min_gain), searches_per_edge * sets_[i].size(), stop);
    return dfs.run(S);
  }

  /// Marks neighbourhood `i` as tried on the current base.
  void tried(int i) { tried_[i] = 1; }

  /// Replaces the base by `M` (from `try_neighbourhood()`, cheaper) if the exact validator
  /// (`validate_embedding()`) accepts it: the neighbourhoods sharing a landmark with a changed
  /// path become untried again. Returns whether `M` was accepted.
  /// \param M the embedding
  bool accept(const Layout_embedding& M) { return take(M, true); }

  /// Iterated local search (session 10; manual, "Session 10: diversified incumbents"): from now
  /// on the cheapest base seen is kept apart (`best()`), so that `kick()` may replace the base
  /// by a costlier one. `seed` seeds the kicks' insertion orders.
  void enable_kicks(std::uint64_t seed, int rings = 1, double accept = 0) {
    kicks_on_ = true;
    kick_seed_ = seed;
    kick_accept_ = std::max(0.0, accept);
    if(!sound_) wheels_ = lns_wheels(start_, std::max(1, rings));
    if(has_base_ && !has_best_) { best_ = base_; has_best_ = true; }
  }
  /// The cheapest base seen since `enable_kicks()` (valid if `has_base()`; the base itself
  /// without kicks).
  const Layout_embedding& best() const { return has_best_ ? best_ : base_; }
  /// Kicks made (`kick()` calls that spent searches).
  std::size_t kicks() const { return kicks_; }

  /// A kick of the iterated local search, for when every neighbourhood has been tried on the
  /// base (a local optimum of the neighbourhoods above): on a copy of `best()` (or of the base,
  /// if it costs at most the `accept` margin of `enable_kicks()` more), the paths of the
  /// wheel of one layout vertex (its star and the edges of the faces around it, the edges
  /// `start` embeds left out) are removed and inserted again one by one, each by a fresh
  /// shortest path (thesis 4.3.2) in an order drawn from a `std::mt19937_64` seeded by the seed
  /// and the kick's number (Fisher-Yates on its raw output: the same on every platform). The
  /// order decides which paths take their geodesics and which go around them, so the result can
  /// pass landmarks on other sides than any re-insertion of at most `max_size` edges finds; it
  /// becomes the base whatever its cost (if the exact validator accepts it), with every
  /// neighbourhood untried, so that the descent restarts from there; `best()` keeps the
  /// cheapest. The wheels are taken in the order of their paths' excess over the shortest
  /// paths on the embedding kicked (largest first; ties by vertex), the k-th kick since `best()`
  /// last changed takes the (k mod V)-th. Returns false when no kick was made (no base, no
  /// wheel, or `stop` before it); true after a kick, also one that `stop` ended, whose path was
  /// blocked, that the validator refused, or that rebuilt the embedding it started from (those
  /// spend their searches and leave the base as it is). When the target cannot be compacted
  /// the kick works on the refined copy, and none is made once that is refined beyond
  /// `max_refinement` times the original vertices. Deterministic; its searches are counted by
  /// `search`.
  bool kick(Embedding_path_search& search, const std::function<bool()>& stop) {
    if(!kicks_on_ || !has_base_ || wheels_.empty() || stop()) return false;
    // Kicked from the base (a local optimum reached after earlier kicks) if it is within
    // `kick_accept_` of the best, else from the best: a walk over local optima near the best.
    const Layout_embedding& B = base_.cost() <= (1 + kick_accept_) * best().cost() ? base_ : best();
    // The wheels' rotation restarts only when the best changes (not when the walk returns to it).
    if(kick_best_cost_ != best().cost()) { kick_best_cost_ = best().cost(); kicks_on_best_ = 0; }
    std::vector<double> excess(wheels_.size(), 0.0);
    for(std::size_t i = 0; i < wheels_.size(); ++i)
      for(int e : wheels_[i]) excess[i] += B.path_length(e) - shortest_[e];
    std::vector<int> order(wheels_.size());
    for(std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return excess[a] > excess[b]; });
    std::vector<int> set = wheels_[order[kicks_on_best_ % order.size()]];
    // The other paths on a fresh copy of the target (`lns_compact()` without the kicked paths):
    // their vertices and routes are gone, so the re-inserted paths do not simply retrace them
    // (built directly from `B`: one copy of the refined target less at the peak).
    Layout_embedding C;
    if(!lns_compact(B, C, set)) {
      // The refined copy would grow with each kick (session 10's first version: 65k vertices).
      if(B.mesh().number_of_vertices() > max_refinement * start_.original_target().number_of_vertices()) return false;
      C = B;
      for(int e : set) C.remove_path(e);
    }
    ++kicks_on_best_;
    ++kicks_;
    std::mt19937_64 rng(kick_seed_ * 0x9E3779B97F4A7C15ull + kicks_);
    for(std::size_t i = set.size(); i > 1; --i) std::swap(set[i - 1], set[static_cast<std::size_t>(rng() % i)]);
    for(int e : set) {
      if(stop()) return true;
      const Traced_path p = search.find(C, e);
      if(!p.found) return true;
      C.insert_path(e, p.nodes);
    }
    // A kick that rebuilt its start would only make the descent repeat itself.
    if(!C.same_embedding(B)) take(C, false);
    return true;
  }

private:
  // Takes `M` as the base if the validator accepts it (and, in the sound model, all its paths are
  // of that model). `local`: only the neighbourhoods sharing a landmark with a changed path become
  // untried (the others were tried on an embedding that differs from `M` away from them only).
  bool take(const Layout_embedding& M, bool local) {
    const Embedding_validation v = validate_embedding(M);
    if(!v.valid || !v.complete) return false;
    std::vector<std::vector<int>> nodes;
    if(sound_) {
      nodes = lns_sound_part(M);
      for(const auto& n : nodes)
        if(n.empty()) return false;
    }
    std::vector<char> keep(sets_.size(), 0);
    if(local && has_base_) {
      const Layout_embedding::Layout& L = start_.layout();
      std::vector<char> touched(L.number_of_vertices(), 0);
      for(int e = 0; e < M.number_of_layout_edges(); ++e)
        if(!M.same_path(base_, e)) touched[L.edge_source(e)] = touched[L.edge_target(e)] = 1;
      keep = tried_;
      for(std::size_t i = 0; i < sets_.size(); ++i)
        for(int e : sets_[i])
          if(touched[L.edge_source(e)] || touched[L.edge_target(e)]) keep[i] = 0;
    }
    // Thesis model: the base without the vertices of paths replaced since (they would pile up
    // in every copy of it; manual, "Session 8: the neighbourhood search as a default").
    Layout_embedding compact;
    if(!sound_ && M.mesh().number_of_vertices() > compact_above_ * start_.original_target().number_of_vertices() && lns_compact(M, compact))
      set_base(compact, std::move(nodes));
    else set_base(M, std::move(nodes));
    tried_ = std::move(keep);
    if(kicks_on_ && (!has_best_ || base_.cost() < best_.cost())) { best_ = base_; has_best_ = true; }
    return true;
  }

  void shortest_lengths(Embedding_path_search& search) {
    if(!shortest_.empty() || !enabled()) return;
    const int ne = start_.number_of_layout_edges();
    shortest_.assign(ne, 0.0);
    for(int e = 0; e < ne; ++e) {
      if(start_.is_embedded(e)) continue;
      const Traced_path p = search.find_graph_path(start_, e);
      if(p.found) shortest_[e] = p.cost;
    }
  }

  // A new base: neighbourhoods ordered by level, then by the excess of their paths (largest
  // first), then by index.
  void set_base(const Layout_embedding& M, std::vector<std::vector<int>> nodes) {
    base_ = M;
    nodes_ = std::move(nodes);
    has_base_ = true;
    std::vector<double> excess(sets_.size(), 0.0);
    for(std::size_t i = 0; i < sets_.size(); ++i)
      for(int e : sets_[i]) excess[i] += M.path_length(e) - shortest_[e];
    order_.resize(sets_.size());
    for(std::size_t i = 0; i < sets_.size(); ++i) order_[i] = static_cast<int>(i);
    std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) {
      if(level_[a] != level_[b]) return level_[a] < level_[b];
      return excess[a] > excess[b];
    });
  }

  const Layout_embedding& start_;
  bool sound_;
  double compact_above_;
  std::vector<std::vector<int>> sets_;
  std::vector<int> level_, order_;
  std::vector<char> tried_;
  std::vector<double> shortest_;
  Layout_embedding base_;
  std::vector<std::vector<int>> nodes_;  // sound model: the base's paths as original nodes
  bool has_base_ = false;
  // Iterated local search (`enable_kicks()`).
  bool kicks_on_ = false, has_best_ = false;
  std::uint64_t kick_seed_ = 0;
  std::size_t kicks_ = 0, kicks_on_best_ = 0;
  double kick_best_cost_ = -1, kick_accept_ = 0;
  Layout_embedding best_;
  std::vector<std::vector<int>> wheels_;
};

} // namespace layout
} // namespace internal
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_NEIGHBOURHOOD_SEARCH_H
