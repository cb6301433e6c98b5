// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The separating-cycle bound (issue 7, lower bound of thesis 4.4.3; manual "Separating-cycle
// bound"). In every embedding of a layout of genus 0 into a target of genus 0, the paths of a
// simple cycle Z of the layout form a simple closed curve, and it separates the landmarks off Z
// as the layout's faces on the two sides of Z do (Jordan). A closed walk of the empty
// embedding's search graph G_0 (Path_model::original_midpoints) through Z's corners, each leg
// avoiding the other landmarks, crosses a cut from landmark r to landmark x (both off Z) an
// odd number of times exactly when the curve separates r from x. The shortest closed walk with
// these parities (a search in a Z_2 cover of G_0) is at most the perimeter of Z in every
// completion; the root candidates ignore this entirely when a landmark lies on the wrong side
// of the shortest paths of a cycle, the situation of random icosahedra (session 12). The cycles'
// values are combined by a packing LP over the layout edges.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_CYCLE_BOUND_H
#define CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_CYCLE_BOUND_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/shortest_paths.h>
#include <CGAL/Surface_map_topology/internal/layout/Rotation_bound.h>  // Node_price_list, lagrangian_node_free

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <queue>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {
namespace internal {
namespace layout {

/// A simple cycle of a layout and the sides of the layout vertices off it.
struct Separating_cycle {
  std::vector<int> halfedges;  ///< layout halfedges in order; the region of the cycle lies on their left
  std::vector<int> side;       ///< per layout vertex: 1 left, 0 right, -1 on the cycle
};

/// Whether `m` is a closed connected surface of genus 0 (no boundary, Euler characteristic 2).
/// \param m a mesh
/// \return whether it is a sphere
inline bool is_closed_sphere(const Halfedge_mesh& m) {
  return m.number_of_vertices() > 0 && count_boundary_loops(m) == 0 && count_components(m) == 1 && genus(m) == 0;
}

/// The boundary of the union of the faces incident to the layout vertices in `X`, when it is
/// one simple cycle (every boundary vertex with one outgoing boundary halfedge, all of them
/// on one cycle); the vertices of those faces off the cycle are its left side.
/// \param L a closed layout
/// \param X layout vertices
/// \param Z the cycle, if any
/// \return whether the boundary is one simple cycle
inline bool region_boundary_cycle(const Halfedge_mesh& L, const std::vector<int>& X, Separating_cycle& Z) {
  const int nf = L.number_of_faces(), nv = L.number_of_vertices();
  if(X.empty()) return false;
  std::vector<char> in_region(nf, 0), in_X(nv, 0);
  for(int v : X) in_X[v] = 1;
  for(int f = 0; f < nf; ++f) {
    int h = L.face_he[f];  // every corner: layout faces may be polygons
    do { in_region[f] = in_region[f] || in_X[L.to[h]]; h = L.next[h]; } while(h != L.face_he[f]);
  }
  std::vector<int> out_of(nv, -1);
  int count = 0, start = -1;
  for(int h = 0; h < L.number_of_halfedges(); ++h) {
    if(!in_region[L.face[h]] || in_region[L.face[h ^ 1]]) continue;
    if(out_of[L.from(h)] >= 0) return false;  // the boundary touches itself at a vertex
    out_of[L.from(h)] = h;
    ++count;
    start = h;
  }
  if(count < 3) return false;
  Z.halfedges.clear();
  for(int h = start; static_cast<int>(Z.halfedges.size()) <= count;) {
    Z.halfedges.push_back(h);
    h = out_of[L.to[h]];
    if(h == start) break;
  }
  if(static_cast<int>(Z.halfedges.size()) != count) return false;  // several boundary cycles
  Z.side.assign(nv, 0);
  for(int h : Z.halfedges) Z.side[L.from(h)] = -1;
  for(int f = 0; f < nf; ++f) {
    if(!in_region[f]) continue;
    int h = L.face_he[f];
    do {
      if(Z.side[L.to[h]] == 0) Z.side[L.to[h]] = 1;
      h = L.next[h];
    } while(h != L.face_he[f]);
  }
  return true;
}

/// The cycles of the bound: the boundary of every layout face, then the boundaries of the
/// regions around every connected set of at most `max_set_size` layout vertices (the link of
/// a vertex, of an edge's two ends, ...), each edge set once, those with at least two layout
/// vertices off the cycle (one alone has nothing to be separated from). Deterministic order.
/// \param L a closed layout of genus 0 with triangular or polygonal faces
/// \param max_set_size the largest vertex set (0: faces only)
/// \return the cycles
inline std::vector<Separating_cycle> separating_cycles(const Halfedge_mesh& L, int max_set_size) {
  const int nv = L.number_of_vertices();
  std::vector<Separating_cycle> out;
  std::set<std::vector<int>> edge_sets;
  auto keep = [&](Separating_cycle Z) {
    int off = 0;
    for(int s : Z.side) off += s >= 0;
    if(off < 2) return;
    std::vector<int> key;
    for(int h : Z.halfedges) key.push_back(Halfedge_mesh::edge(h));
    std::sort(key.begin(), key.end());
    if(edge_sets.insert(key).second) out.push_back(std::move(Z));
  };
  for(int f = 0; f < L.number_of_faces(); ++f) {
    Separating_cycle Z;
    int h = L.face_he[f];
    do { Z.halfedges.push_back(h); h = L.next[h]; } while(h != L.face_he[f]);
    Z.side.assign(nv, 0);
    for(int x : Z.halfedges) Z.side[L.from(x)] = -1;
    keep(std::move(Z));
  }
  // Connected vertex sets by growth, size by size (sorted vectors, so the order is fixed).
  std::set<std::vector<int>> level;
  for(int v = 0; v < nv && max_set_size >= 1; ++v) level.insert(std::vector<int>(1, v));
  for(int size = 1; size <= max_set_size && !level.empty(); ++size) {
    std::set<std::vector<int>> next;
    for(const std::vector<int>& X : level) {
      Separating_cycle Z;
      if(region_boundary_cycle(L, X, Z)) keep(std::move(Z));
      if(size == max_set_size) continue;
      for(int v : X) {
        int h = L.vertex_out[v];
        const int h0 = h;
        do {
          if(!std::binary_search(X.begin(), X.end(), L.to[h])) {
            std::vector<int> Y = X;
            Y.insert(std::upper_bound(Y.begin(), Y.end(), L.to[h]), L.to[h]);
            next.insert(std::move(Y));
          }
          h = L.ccw(h);
        } while(h != h0);
      }
    }
    level.swap(next);
  }
  return out;
}

/// The search graph G_0 of the empty embedding under `Path_model::original_midpoints` (the
/// arcs of `original_graph_distances`) of a closed target, as adjacency lists. Nodes: vertex v
/// (v < n0), midpoint of edge e (n0 + e). Arc ids: along edge e: e; inside face f: e0 + 6 f + s,
/// s = k the median from corner k to the midpoint of edge k + 1, s = 3 + k the midline between
/// the midpoints of edges k and k + 1 (corner k = from(h_k), edge k = edge(h_k), h_0 =
/// face_he[f], h_{k+1} = next[h_k]).
struct Root_graph {
  int n0 = 0, e0 = 0;
  std::vector<int> first;      ///< per node: its arcs are [first[u], first[u + 1])
  std::vector<int> head, id;   ///< per arc: its other end, its arc id
  std::vector<double> length;  ///< per arc: Euclidean length

  explicit Root_graph(const Halfedge_mesh& T) : n0(T.number_of_vertices()), e0(T.number_of_edges()) {
    const int nodes = n0 + e0;
    std::vector<std::vector<std::pair<int, int>>> adj(nodes);
    for(int e = 0; e < e0; ++e) {
      adj[T.to[2 * e + 1]].push_back({T.to[2 * e], e});
      adj[T.to[2 * e]].push_back({T.to[2 * e + 1], e});
    }
    for(int f = 0; f < T.number_of_faces(); ++f) {
      int h[3];
      h[0] = T.face_he[f];
      h[1] = T.next[h[0]];
      h[2] = T.next[h[1]];
      for(int k = 0; k < 3; ++k) {
        const int corner = T.from(h[k]), opposite = n0 + Halfedge_mesh::edge(h[(k + 1) % 3]);
        const int mid_a = n0 + Halfedge_mesh::edge(h[k]), mid_b = n0 + Halfedge_mesh::edge(h[(k + 1) % 3]);
        adj[corner].push_back({opposite, e0 + 6 * f + k});
        adj[opposite].push_back({corner, e0 + 6 * f + k});
        adj[mid_a].push_back({mid_b, e0 + 6 * f + 3 + k});
        adj[mid_b].push_back({mid_a, e0 + 6 * f + 3 + k});
      }
    }
    auto pos = [&](int n) { return n < n0 ? T.point[n] : T.midpoint(n - n0); };
    first.assign(nodes + 1, 0);
    for(int u = 0; u < nodes; ++u) first[u + 1] = first[u] + static_cast<int>(adj[u].size());
    head.reserve(first[nodes]);
    id.reserve(first[nodes]);
    length.reserve(first[nodes]);
    for(int u = 0; u < nodes; ++u)
      for(const auto& a : adj[u]) {
        head.push_back(a.first);
        id.push_back(a.second);
        length.push_back(vdist(pos(u), pos(a.first)));
      }
  }
  int nodes() const { return n0 + e0; }
};

/// The crossing parities of the arcs of G_0 with cut paths from landmark `r` to the other
/// landmarks: bit x of `mask[arc id]` is set when that arc crosses the cut from r to layout
/// vertex x (x < 64). A cut is a path of the dual graph: from r across the edge opposite r in
/// one of its triangles, through triangles (each once) and into a triangle of x across the
/// edge opposite x, then to x; it crosses each edge at the point 1/4 of the way from its
/// smaller-index end, a straight segment in each triangle. So it meets no node of G_0 but r and
/// x, and an arc inside a triangle crosses its segment exactly when their ends interleave on the
/// triangle's boundary (straight chords of a convex polygon): combinatorial, hence exact.
struct Cut_masks {
  std::vector<std::uint64_t> mask;  ///< per arc id
  std::uint64_t routed = 0;         ///< bit x: the cut to layout vertex x exists
};

/// Boundary positions in triangle f (cycle of 12): corner k at 4 k, the midpoint of edge k at
/// 4 k + 2, the cut point of edge k at 4 k + 1 or 4 k + 3 (near its smaller-index end).
inline int cut_point_position(const Halfedge_mesh& T, int f, int e) {
  int h = T.face_he[f];
  for(int k = 0; k < 3; ++k, h = T.next[h])
    if(Halfedge_mesh::edge(h) == e) return T.from(h) < T.to[h] ? 4 * k + 1 : 4 * k + 3;
  return -1;
}
inline int corner_position(const Halfedge_mesh& T, int f, int v) {
  int h = T.face_he[f];
  for(int k = 0; k < 3; ++k, h = T.next[h])
    if(T.from(h) == v) return 4 * k;
  return -1;
}

/// Toggles bit `bit` of the arcs crossing the cut segment from boundary position `ps` to `pt`
/// of triangle f (arcs sharing an end with it, at a landmark corner, are not crossed).
inline void toggle_segment(int f, int ps, int pt, int e0, int bit, std::vector<std::uint64_t>& mask) {
  for(int s = 0; s < 6; ++s) {
    const int k = s % 3;
    const int pa = s < 3 ? 4 * k : 4 * k + 2, pb = 4 * ((k + 1) % 3) + 2;  // corner k or midpoint k; midpoint k + 1
    if(pa == ps || pa == pt || pb == ps || pb == pt) continue;
    const int lo = std::min(pa, pb), hi = std::max(pa, pb);
    const bool s_in = lo < ps && ps < hi, t_in = lo < pt && pt < hi;
    if(s_in != t_in) mask[e0 + 6 * f + s] ^= std::uint64_t(1) << bit;
  }
}

/// The cut masks of reference landmark vertex `r` to the landmark vertices `targets[x]`
/// (layout vertex x; -1 or x >= 64: no cut).
inline Cut_masks cut_masks(const Halfedge_mesh& T, int r, const std::vector<int>& targets) {
  const int nf = T.number_of_faces(), e0 = T.number_of_edges();
  Cut_masks C;
  C.mask.assign(static_cast<std::size_t>(e0) + 6 * nf, 0);
  for(int x = 0; x < static_cast<int>(targets.size()) && x < 64; ++x) {
    const int z = targets[x];
    if(z < 0 || z == r) continue;
    // Breadth-first search over triangles: from[g] = the triangle before g. It starts across
    // the edges opposite r and ends on crossing an edge opposite z into a triangle of z (the
    // cut need not be simple: parities count crossings with each cut point separately, and a
    // point crossed twice toggles twice).
    std::vector<int> from(nf, -2), order;
    int end_face = -1, end_prev = -1;
    auto try_enter = [&](int prev, int crossed_he) {
      const int g = T.face[crossed_he ^ 1];
      if(T.to[T.next[crossed_he ^ 1]] == z) { end_face = g; end_prev = prev; return; }
      if(from[g] != -2) return;
      from[g] = prev;
      order.push_back(g);
    };
    {
      int h = T.vertex_out[r];
      const int h0 = h;
      do {
        const int f = T.face[h];
        from[f] = from[f] == -2 ? -1 : from[f];
        try_enter(f, T.next[h]);  // across the edge opposite r in f
        h = T.ccw(h);
      } while(h != h0 && end_face < 0);
    }
    for(std::size_t q = 0; q < order.size() && end_face < 0; ++q) {
      const int g = order[q];
      int h = T.face_he[g];
      for(int k = 0; k < 3 && end_face < 0; ++k, h = T.next[h]) try_enter(g, h);
    }
    if(end_face < 0) continue;
    C.routed |= std::uint64_t(1) << x;
    std::vector<int> faces(1, end_face);
    for(int g = end_prev; g >= 0; g = from[g]) faces.push_back(g);
    std::reverse(faces.begin(), faces.end());  // faces[0] around r, faces.back() around z
    auto shared_edge = [&](int f, int g) {
      int h = T.face_he[f];
      for(int k = 0; k < 3; ++k, h = T.next[h]) if(T.face[h ^ 1] == g) return Halfedge_mesh::edge(h);
      return -1;
    };
    std::vector<int> crossed;
    for(std::size_t i = 0; i + 1 < faces.size(); ++i) crossed.push_back(shared_edge(faces[i], faces[i + 1]));
    for(int e : crossed) C.mask[e] ^= std::uint64_t(1) << x;  // arcs along a crossed edge
    for(std::size_t i = 0; i < faces.size(); ++i) {
      const int f = faces[i];
      const int ps = i == 0 ? corner_position(T, f, r) : cut_point_position(T, f, crossed[i - 1]);
      const int pt = i + 1 == faces.size() ? corner_position(T, f, z) : cut_point_position(T, f, crossed[i]);
      toggle_segment(f, ps, pt, e0, x, C.mask);
    }
  }
  return C;
}

/// Result of `separating_cycle_bound()`.
struct Cycle_bound {
  double bound = 0;              ///< the lower bound (the distance sum when no cycle helps)
  double distance_sum = 0;       ///< sum over the layout edges of their root distances d(e) (priced: minus the prices' sum)
  int cycles = 0;                ///< cycles evaluated
  int cycles_used = 0;           ///< cycles with a positive LP weight
  int capped = 0;                ///< cycles whose cover reached `max_cuts` with a parity still violated, or whose search reached `max_settled`
  bool applicable = false;       ///< layout and target closed surfaces of genus 0
  bool blocked = false;          ///< some layout edge has no path at all (no bound: the root is a dead end)
  bool complete = true;          ///< all cycles evaluated (false when stopped by the time limit)
  std::size_t settled = 0;       ///< cover states settled by the searches
  std::vector<double> values;    ///< per cycle: the relaxation's optimum T_Z
  std::vector<double> weights;   ///< per cycle: its LP weight (exactly feasible)
  std::vector<std::size_t> cycle_settled;  ///< per cycle: cover states settled
  std::vector<int> cycle_runs;             ///< per cycle: searches (one per growth of the cover)
};

/// Maximises c.w subject to A w <= 1, w >= 0, A the 0/1 matrix with column j having ones in
/// rows `rows_of[j]` (a packing LP; the slack basis is feasible). Dense tableau, Bland's rule
/// (terminates; capped at 50 (n + m) + 100 pivots against rounding). The returned w is scaled so
/// that every row sum is at most 1 (up to the rounding of the scaling).
inline std::vector<double> packing_lp(const std::vector<std::vector<int>>& rows_of, int m, const std::vector<double>& c) {
  const int n = static_cast<int>(c.size()), W = n + m + 1;
  std::vector<std::vector<double>> t(m + 1, std::vector<double>(W, 0.0));
  for(int j = 0; j < n; ++j) for(int i : rows_of[j]) t[i][j] += 1.0;
  for(int i = 0; i < m; ++i) { t[i][n + i] = 1.0; t[i][W - 1] = 1.0; }
  for(int j = 0; j < n; ++j) t[m][j] = -c[j];
  std::vector<int> basis(m);
  for(int i = 0; i < m; ++i) basis[i] = n + i;
  const double eps = 1e-12;
  // Bland's rule terminates in exact arithmetic; the cap guards rounding (every basis met on
  // the way is feasible, so stopping early still gives weights of a bound).
  for(long pivots = 0; pivots < 50L * (n + m) + 100; ++pivots) {
    int enter = -1;
    for(int j = 0; j < n + m && enter < 0; ++j) if(t[m][j] < -eps) enter = j;
    if(enter < 0) break;
    int leave = -1;
    double best = std::numeric_limits<double>::infinity();
    for(int i = 0; i < m; ++i) {
      if(t[i][enter] <= eps) continue;
      const double ratio = t[i][W - 1] / t[i][enter];
      if(ratio < best - eps || (ratio <= best + eps && basis[i] < basis[leave])) { best = ratio; leave = i; }
    }
    if(leave < 0) break;  // unbounded: impossible, every column has a positive entry
    const double p = t[leave][enter];
    for(double& v : t[leave]) v /= p;
    for(int i = 0; i <= m; ++i) {
      if(i == leave || t[i][enter] == 0) continue;
      const double f = t[i][enter];
      for(int j = 0; j < W; ++j) t[i][j] -= f * t[leave][j];
    }
    basis[leave] = enter;
  }
  std::vector<double> w(n, 0.0);
  for(int i = 0; i < m; ++i) if(basis[i] < n) w[basis[i]] = std::max(0.0, t[i][W - 1]);
  std::vector<double> load(m, 0.0);
  for(int j = 0; j < n; ++j) for(int i : rows_of[j]) load[i] += w[j];
  double most = 1.0;
  for(double l : load) most = std::max(most, l);
  for(double& x : w) x /= most * (1 + 1e-12);  // row sums at most 1 up to the rounding of this division
  return w;
}

/// Open-addressing hash map from cover states to labels (linear probing, power-of-two
/// capacity, cleared by a generation stamp): the searches settle up to millions of states,
/// where `std::unordered_map`'s node allocations dominate.
class Cover_labels {
public:
  struct Label {
    double d;
    std::uint64_t parity;
  };
  void clear() {
    if(++generation_ == 0) { std::fill(stamp_.begin(), stamp_.end(), 0u); generation_ = 1; }
    size_ = 0;
  }
  std::size_t size() const { return size_; }
  /// The label of `key`, inserted with distance infinity if absent; `inserted` tells which.
  Label& get(std::uint64_t key, bool& inserted) {
    if(4 * (size_ + 1) > 3 * stamp_.size()) grow();  // load factor 3/4
    std::size_t i = slot(key);
    while(stamp_[i] == generation_ && keys_[i] != key) i = (i + 1) & (stamp_.size() - 1);
    inserted = stamp_[i] != generation_;
    if(inserted) {
      stamp_[i] = generation_;
      keys_[i] = key;
      labels_[i] = Label{std::numeric_limits<double>::infinity(), 0};
      ++size_;
    }
    return labels_[i];
  }

private:
  std::size_t slot(std::uint64_t key) const {
    key ^= key >> 33;
    key *= 0xff51afd7ed558ccdULL;
    key ^= key >> 33;
    return static_cast<std::size_t>(key) & (stamp_.size() - 1);
  }
  void grow() {
    std::vector<std::uint32_t> old_stamp(std::max<std::size_t>(1024, 2 * stamp_.size()), 0u);
    std::vector<std::uint64_t> old_keys(old_stamp.size());
    std::vector<Label> old_labels(old_stamp.size());
    old_stamp.swap(stamp_);
    old_keys.swap(keys_);
    old_labels.swap(labels_);
    const std::uint32_t g = generation_;
    generation_ = 1;
    size_ = 0;
    for(std::size_t i = 0; i < old_stamp.size(); ++i) {
      if(old_stamp[i] != g) continue;
      std::size_t j = slot(old_keys[i]);
      while(stamp_[j] == generation_) j = (j + 1) & (stamp_.size() - 1);
      stamp_[j] = generation_;
      keys_[j] = old_keys[i];
      labels_[j] = old_labels[i];
      ++size_;
    }
  }
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint64_t> keys_;
  std::vector<Label> labels_;
  std::uint32_t generation_ = 1;
  std::size_t size_ = 0;
};

/// The separating-cycle search of one cycle: the shortest closed walk of G_0 through the
/// corners (landmark vertices, in order), legs avoiding all other landmarks, whose crossing
/// parities with the cuts of the active bits equal `target`'s. A* over (node, leg, sheet) with
/// the landmark distances as heuristic; each label also carries the parities of all cuts of
/// its path, so the caller can see which inactive cuts the optimum violates.
class Cycle_walk_search {
public:
  /// \param penalty null, or per node a price >= 0 for entering it (zero on the landmarks)
  /// \param distance_to per layout vertex, its distances to every node (admissible, consistent)
  Cycle_walk_search(const Root_graph& G, const std::vector<char>& is_landmark, const std::vector<const std::vector<double>*>& distance_to,
                    const std::vector<double>* penalty = nullptr)
      : G_(G), is_landmark_(is_landmark), to_(distance_to), penalty_(penalty) {}

  struct Walk {
    double cost = std::numeric_limits<double>::infinity();
    std::uint64_t parity = 0;  ///< crossing parities of the walk with all cuts
    std::size_t settled = 0;
    bool stopped = false;      ///< stopped at `max_settled`: `cost` is the frontier's smallest f, a lower bound
  };

  /// \param corners landmark vertices in cycle order (their layout indices in `corner_landmark`)
  /// \param corner_landmark layout vertex of each corner (row of `distance_to`)
  /// \param mask the cut masks
  /// \param active the active bits
  /// \param target the required parities
  /// \param max_settled the most states to settle, and twice as many labelled states at most;
  /// then the search stops with the smallest f of its frontier, a lower bound of the optimum
  /// (consistent heuristic), and no walk
  /// \param stop null, or polled every 4096 settled states: true stops the search the same way
  Walk run(const std::vector<int>& corners, const std::vector<int>& corner_landmark, const std::vector<std::uint64_t>& mask,
           const std::vector<int>& active, std::uint64_t target, std::size_t max_settled = std::numeric_limits<std::size_t>::max(),
           const std::function<bool()>* stop = nullptr) {
    const std::size_t max_labels = max_settled > std::numeric_limits<std::size_t>::max() / 2 ? max_settled : 2 * max_settled;
    const int k = static_cast<int>(corners.size()), nb = static_cast<int>(active.size());
    auto project = [&](std::uint64_t m) {
      std::uint32_t s = 0;
      for(int i = 0; i < nb; ++i) if(m >> active[i] & 1u) s |= std::uint32_t(1) << i;
      return s;
    };
    const std::uint32_t goal = project(target);
    // The arcs' sheet changes, projected once per search (not per relaxation).
    sheet_change_.resize(mask.size());
    for(std::size_t a = 0; a < mask.size(); ++a) sheet_change_[a] = mask[a] ? project(mask[a]) : 0u;
    std::vector<double> rest(k + 1, 0.0);  // the distances of the legs after leg l
    for(int l = k - 2; l >= 0; --l) rest[l] = rest[l + 1] + (*to_[corner_landmark[(l + 2) % k]])[corners[l + 1]];
    auto heuristic = [&](int leg, int u) { return leg == k ? 0.0 : (*to_[corner_landmark[(leg + 1) % k]])[u] + rest[leg]; };
    labels_.clear();
    auto key = [&](int u, int leg, std::uint32_t s) { return ((static_cast<std::uint64_t>(u) * static_cast<std::uint64_t>(k + 1) + leg) << nb) | s; };
    using Item = std::pair<double, std::uint64_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    const std::uint64_t start = key(corners[0], 0, 0);
    bool fresh = false;
    labels_.get(start, fresh) = {0.0, 0};
    queue.emplace(heuristic(0, corners[0]), start);
    Walk w;
    while(!queue.empty()) {
      const Item item = queue.top();
      queue.pop();
      const std::uint64_t s = item.second;
      const Cover_labels::Label here = labels_.get(s, fresh);
      const double du = here.d;
      const std::uint64_t pu = here.parity;
      const std::uint32_t sheet = static_cast<std::uint32_t>(s & ((std::uint64_t(1) << nb) - 1));
      const int leg = static_cast<int>((s >> nb) % static_cast<std::uint64_t>(k + 1));
      const int u = static_cast<int>((s >> nb) / static_cast<std::uint64_t>(k + 1));
      if(item.first > du + heuristic(leg, u) + 1e-12) continue;  // stale entry
      if(w.settled >= max_settled || labels_.size() >= max_labels || (stop && (w.settled & 4095) == 4095 && (*stop)())) {
        w.cost = item.first;
        w.stopped = true;
        break;
      }
      ++w.settled;
      if(leg == k) {
        if(sheet == goal) { w.cost = du; w.parity = pu; break; }
        continue;
      }
      const int next_corner = corners[(leg + 1) % k];
      for(int a = G_.first[u]; a < G_.first[u + 1]; ++a) {
        const int v = G_.head[a];
        int next_leg = leg;
        if(v < G_.n0 && is_landmark_[v]) {
          if(v != next_corner) continue;  // the other landmarks are blocked
          next_leg = leg + 1;
        }
        const std::uint64_t m = mask[G_.id[a]];
        const std::uint64_t t = key(v, next_leg, sheet ^ sheet_change_[G_.id[a]]);
        const double dv = du + G_.length[a] + (penalty_ ? (*penalty_)[v] : 0.0);
        Cover_labels::Label& there = labels_.get(t, fresh);
        if(!(dv < there.d)) continue;
        there = Cover_labels::Label{dv, pu ^ m};
        queue.emplace(dv + heuristic(next_leg, v), t);
      }
    }
    return w;
  }

private:
  const Root_graph& G_;
  const std::vector<char>& is_landmark_;
  const std::vector<const std::vector<double>*>& to_;
  const std::vector<double>* penalty_;
  Cover_labels labels_;
  std::vector<std::uint32_t> sheet_change_;
};

/// The separating-cycle bound of the layout embedding problem of `M` (its landmarks and
/// original target; embedded paths are ignored, the bound holds for every embedding of the
/// sound model): sum_e (1 - sum_{Z ni e} w_Z) d(e) + sum_Z w_Z T_Z for the LP weights w
/// (manual, "Separating-cycle bound"). Not applicable (`applicable` false, bound 0) unless
/// layout and original target are closed surfaces of genus 0.
/// \tparam Runner callable as run(n, f) running f(i, thread) for i in [0, n) on `threads` threads
/// \param M the root embedding
/// \param max_set_size the largest connected vertex set whose region boundary is a cycle (`separating_cycles()`)
/// \param max_cuts the most cuts in one cycle's cover (at most 20; beyond it a walk's value stays valid, only weaker)
/// \param max_settled the most cover states one search of a cycle settles (then its frontier's bound is taken)
/// \param prices null, or node prices lambda >= 0 (the node-capacity Lagrangian's, keys as in
/// `Landmark_distances`): every distance and walk then pays lambda_n for entering node n, and
/// the bound subtracts sum lambda (a free node is interior to at most one path of a
/// completion, manual "Lagrangian node-capacity bound"), so it holds for any prices
/// \param table null, or the landmark distances of `M`'s target (`Landmark_distances`): its rows
/// serve as the A* heuristics of the walks and of the root distances (the same values), the
/// missing ones are computed
/// \param threads the number of threads `run` uses
/// \param run the runner
/// \param time_up polled between cycles; the cycles not evaluated count with their distances
/// \return the bound
template <class Runner>
Cycle_bound separating_cycle_bound(const Layout_embedding& M, int max_set_size, int max_cuts, int threads, const Runner& run,
                                   const std::function<bool()>& time_up, std::size_t max_settled = 1000000,
                                   const Node_price_list* prices = nullptr,
                                   const std::shared_ptr<const Landmark_distances>& table = nullptr) {
  Cycle_bound B;
  const Halfedge_mesh& L = M.layout().mesh;
  const Halfedge_mesh& T = M.original_target();
  // Triangle targets, connected layouts and targets are checked by `make_layout_embedding()`.
  if(!is_closed_sphere(L) || !is_closed_sphere(T)) return B;
  B.applicable = true;
  const int nl = M.number_of_layout_vertices(), ne = M.number_of_layout_edges();
  max_cuts = std::max(0, std::min(max_cuts, 20));
  std::vector<int> landmark(nl);
  std::vector<char> is_landmark(T.number_of_vertices(), 0);
  for(int l = 0; l < nl; ++l) { landmark[l] = M.landmark(l); is_landmark[landmark[l]] = 1; }
  // Distances to each landmark without blocking (admissible, consistent A* heuristics; the
  // margin keeps them consistent under rounding, as in `Landmark_distances`).
  // The rows of `table` where it has them (the search's own A* table: no second copy on large
  // targets), the others computed here the same way.
  std::vector<std::vector<double>> own(nl);
  std::vector<const std::vector<double>*> to(nl, nullptr);
  for(int l = 0; l < nl; ++l) if(table && table->matches(M)) to[l] = table->row(l);
  run(nl, [&](int l, int) {
    if(to[l]) return;
    own[l] = original_graph_distances(T, landmark[l], [](int) { return true; });
    for(double& x : own[l]) x *= 1.0 - 1e-9;
  });
  for(int l = 0; l < nl; ++l) if(!to[l]) to[l] = &own[l];
  const Root_graph G(T);
  // Prices on the free nodes other than landmarks (the others are dropped: any prices >= 0
  // give a bound, and a landmark is a corner of the walks, no interior node of a path).
  std::vector<double> penalty;
  double price_sum = 0;
  if(prices && !prices->empty()) {
    penalty.assign(G.nodes(), 0.0);
    for(const auto& p : *prices) {
      const int x = p.first;
      if(x < 0 || x >= G.nodes() || !(p.second > 0) || (x < G.n0 && is_landmark[x]) || !lagrangian_node_free(M, x, G.n0)) continue;
      penalty[x] += p.second;
    }
    for(double x : penalty) price_sum += x;
  }
  const std::vector<double>* pen = penalty.empty() ? nullptr : &penalty;
  // Root distances d(e): the root candidates' searches (with the same prices), as the
  // candidate and Lagrangian bounds have them.
  std::vector<Embedding_path_search> root_searches(std::max(1, threads), Embedding_path_search(Path_model::original_midpoints));
  for(auto& search : root_searches) {
    search.set_landmark_distances(table);
    search.set_node_penalties(pen);
  }
  std::vector<double> d(ne);
  run(ne, [&](int e, int thread) {
    const Traced_path p = root_searches[thread].find_graph_path(M, e);
    d[e] = p.found ? p.cost : std::numeric_limits<double>::infinity();
  });
  for(int e = 0; e < ne; ++e) {
    if(!(d[e] < std::numeric_limits<double>::infinity())) { B.blocked = true; return B; }
    B.distance_sum += d[e];
  }
  B.bound = B.distance_sum;
  const std::vector<Separating_cycle> cycles = separating_cycles(L, max_set_size);
  B.cycles = static_cast<int>(cycles.size());
  // Cuts from each reference landmark used (the first one off the cycle, index < 64).
  std::vector<int> reference(cycles.size(), -1), references;
  for(std::size_t z = 0; z < cycles.size(); ++z) {
    for(int v = 0; v < nl && v < 64 && reference[z] < 0; ++v) if(cycles[z].side[v] >= 0) reference[z] = v;
    if(reference[z] >= 0) references.push_back(reference[z]);
  }
  std::sort(references.begin(), references.end());
  references.erase(std::unique(references.begin(), references.end()), references.end());
  std::vector<Cut_masks> masks(references.size());
  run(static_cast<int>(references.size()), [&](int i, int) { masks[i] = cut_masks(T, landmark[references[i]], landmark); });
  auto masks_of = [&](int r) -> const Cut_masks& {
    return masks[std::lower_bound(references.begin(), references.end(), r) - references.begin()];
  };
  B.values.assign(cycles.size(), 0.0);
  std::vector<double> perimeter_distance(cycles.size(), 0.0);
  std::vector<std::vector<int>> rows(cycles.size());
  std::vector<char> capped(cycles.size(), 0), skipped(cycles.size(), 0);
  std::vector<std::size_t>& settled = B.cycle_settled;
  settled.assign(cycles.size(), 0);
  B.cycle_runs.assign(cycles.size(), 0);
  std::vector<Cycle_walk_search> searches;
  searches.reserve(std::max(1, threads));
  for(int t = 0; t < std::max(1, threads); ++t) searches.emplace_back(G, is_landmark, to, pen);
  for(std::size_t z = 0; z < cycles.size(); ++z)
    for(int h : cycles[z].halfedges) { rows[z].push_back(Halfedge_mesh::edge(h)); perimeter_distance[z] += d[Halfedge_mesh::edge(h)]; }
  run(static_cast<int>(cycles.size()), [&](int z, int thread) {
    B.values[z] = perimeter_distance[z];
    if(reference[z] < 0 || time_up()) { skipped[z] = 1; return; }
    const Separating_cycle& Z = cycles[z];
    const int r = reference[z];
    const Cut_masks& C = masks_of(r);
    std::vector<int> corners, corner_landmark;
    for(int h : Z.halfedges) { corner_landmark.push_back(L.from(h)); corners.push_back(landmark[L.from(h)]); }
    std::uint64_t target = 0, relevant = 0;
    for(int x = 0; x < nl && x < 64; ++x) {
      if(x == r || Z.side[x] < 0 || !(C.routed >> x & 1u)) continue;
      relevant |= std::uint64_t(1) << x;
      if(Z.side[x] != Z.side[r]) target |= std::uint64_t(1) << x;
    }
    // Start with the cuts to the landmarks on the other side of r (the shortest walk tends to
    // leave them on r's side), grow by the violated ones.
    std::vector<int> active;
    for(int x = 0; x < 64 && static_cast<int>(active.size()) < max_cuts; ++x) if(target >> x & 1u) active.push_back(x);
    Cycle_walk_search::Walk w;
    double best = perimeter_distance[z];  // every run's value is a bound: keep the largest
    for(;;) {
      w = searches[thread].run(corners, corner_landmark, C.mask, active, target, max_settled, &time_up);
      settled[z] += w.settled;
      ++B.cycle_runs[z];
      if(w.cost < std::numeric_limits<double>::infinity()) best = std::max(best, w.cost);
      if(w.stopped) { capped[z] = 1; break; }
      if(!(w.cost < std::numeric_limits<double>::infinity())) break;
      std::uint64_t violated = (w.parity ^ target) & relevant;
      for(int x : active) violated &= ~(std::uint64_t(1) << x);
      if(!violated) break;
      if(static_cast<int>(active.size()) >= max_cuts) { capped[z] = 1; break; }
      for(int x = 0; x < 64 && static_cast<int>(active.size()) < max_cuts; ++x) if(violated >> x & 1u) active.push_back(x);
    }
    // Every walk splits into legs of the cycle's layout edges, so it is never below their
    // distances; the max only guards rounding. No walk at all: no completion either, the
    // distances stay a (weak) bound.
    B.values[z] = best;
  });
  std::vector<double> gain(cycles.size());
  for(std::size_t z = 0; z < cycles.size(); ++z) {
    gain[z] = B.values[z] - perimeter_distance[z];
    B.capped += capped[z];
    B.settled += settled[z];
    if(skipped[z]) B.complete = false;
  }
  B.weights = packing_lp(rows, ne, gain);
  for(std::size_t z = 0; z < cycles.size(); ++z) {
    B.bound += B.weights[z] * gain[z];
    B.cycles_used += B.weights[z] > 0;
  }
  B.bound = std::max(B.bound, B.distance_sum) - price_sum;
  B.distance_sum -= price_sum;
  return B;
}

} // namespace layout
} // namespace internal
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_CYCLE_BOUND_H
