// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Layout generation (thesis 4.5.1): a triangular layout of a closed triangle mesh of any genus
// made by constrained decimation. Halfedge collapses u -> v remove non-landmark vertices only, so the
// coarse mesh that remains has exactly the landmarks as vertices; "the resulting coarse mesh
// connectivity defines our prototypical template layout" (4.5.1, Dataset). Landmarks are given,
// or sampled by geodesic farthest-point sampling (Dijkstra on the edge graph).
//
// Every collapse is checked combinatorially (the link condition keeps the surface a simplicial
// 2-manifold of the same topology) and geometrically (no face around u may flip or become
// degenerate when u moves onto v; the sign is computed exactly). Vertex positions never change
// (a halfedge collapse keeps v where it is), so every priority is a function of the input and
// the decimation is deterministic.
//
// Positive genus: the link condition and the normal test are local and hold on any closed
// surface, but the layout must stay a simplicial triangulation (a valid polygon mesh: every
// face a triangle, no two edges between the same two vertices, the layout embedding's data
// model), and a simplicial triangulation of genus g needs at least
// `minimum_triangulation_vertices(g)` vertices (Heawood's bound; 10 for g = 2, Jungerman and
// Ringel), so fewer landmarks are refused up front. Near that bound the triangulation is dense
// and every collapse of a remaining vertex can fail the link condition (the coarse triangulation
// is irreducible); such a vertex is then removed with another triangulation of its link polygon
// than the collapse's fan, one whose diagonals are not yet edges. Every layout edge also keeps the walk of
// the input mesh it replaces (a collapse u -> v turns edge w - u into w - u - v), so its class
// relative to its ends is known: on a surface of positive genus that is what an embedding of
// the layout back into the mesh must follow for its faces to be disks (thesis 4.6.1).
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_GENERATE_LAYOUT_H
#define CGAL_SURFACE_MAP_TOPOLOGY_GENERATE_LAYOUT_H

#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/internal/Indexed_face_graph.h>
#include <CGAL/Surface_map_topology/internal/Indexed_mesh.h>
#include <CGAL/Surface_map_topology/parameters.h>
#include <CGAL/Surface_map_topology/topology.h>

#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <queue>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// Order in which `generate_layout()` tries halfedge collapses.
enum class Collapse_priority {
  /// Each vertex belongs to the region of its geodesically nearest landmark (multi-source
  /// Dijkstra on edges). Vertices are removed farthest first, each collapsed towards its own
  /// landmark (onto a neighbor of the same region that is closer to it). The regions shrink
  /// onto their landmarks, so two landmarks end up adjacent where their regions touch: the
  /// layout approximates the dual of the geodesic Voronoi diagram (a Delaunay-like layout).
  /// A collapse that leaves its region is only tried when no collapse inside a region is valid.
  geodesic_regions,
  /// Shortest edge first (any halfedge from a non-landmark vertex).
  shortest_edge
};

namespace internal_np {
/// Tag of the named parameter `collapse_priority` (a `Collapse_priority`).
enum collapse_priority_t { collapse_priority };
} // namespace internal_np

namespace parameters {
/// \ingroup PkgSurfaceMapTopologyRef
/// Named parameter of `generate_layout()`: the `Collapse_priority`. It starts a parameter
/// chain (`collapse_priority(p).vertex_point_map(vpm)`); it is declared here rather than in
/// parameters.h because only layout generation reads it.
/// \param p the priority
/// \return the named parameter pack
/// Complexity: constant.
inline Named_parameters<Collapse_priority, internal_np::collapse_priority_t> collapse_priority(Collapse_priority p) {
  return Named_parameters<Collapse_priority, internal_np::collapse_priority_t>(p);
}
} // namespace parameters

/// \ingroup PkgSurfaceMapTopologyRef
/// Constrained decimation stopped with non-landmark vertices left: no remaining halfedge
/// collapse of a non-landmark vertex passes the link condition and the normal test.
class Decimation_stuck : public Error {
public:
  /// An error with the given message.
  /// \param what the message, naming the vertices left
  explicit Decimation_stuck(const std::string& what) : Error(what) {}
};

/// \ingroup PkgSurfaceMapTopologyRef
/// A triangular layout produced by `generate_layout()`: layout vertex `i` is the target vertex
/// `landmarks[i]` (index in the vertex index map of the input mesh, by default the order of
/// `vertices(mesh)`), at its position; `triangles` are oriented like the input faces.
/// \tparam TriangleMesh the input mesh type
template <class TriangleMesh>
struct Generated_layout {
  /// Vertex descriptor of the input mesh.
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// Position of each layout vertex (the position of its landmark).
  std::vector<std::array<double, 3>> points;
  /// Layout faces as triples of layout vertex indices.
  std::vector<std::array<std::size_t, 3>> triangles;
  /// Target vertex index of each layout vertex (the landmarks in the given order).
  std::vector<std::size_t> landmarks;
  /// Target vertex of each layout vertex.
  std::vector<vertex_descriptor> landmark_vertices;
  /// Vertices of the input mesh (isolated vertices not counted).
  std::size_t target_vertices = 0;
  /// Halfedge collapses performed.
  std::size_t collapses = 0;
  /// Attempts rejected by the link condition.
  std::size_t link_rejections = 0;
  /// Attempts rejected because a face would flip or degenerate.
  std::size_t geometry_rejections = 0;
  /// Collapses with the fallback priority (`Collapse_priority::geodesic_regions`: onto a vertex
  /// of another region or farther from the landmark).
  std::size_t fallback_collapses = 0;
  /// Genus of the input mesh and of the layout.
  int genus = 0;
  /// Per layout edge {i, j} with i < j: the walk of input vertices (indices in the vertex index
  /// map) from landmark i to landmark j that the edge replaces (the concatenation of the edges
  /// its collapses and flips merged, immediate backtracks removed). It runs in the layout
  /// edge's class relative to its ends: the homotopy class an embedding must follow on a
  /// surface of positive genus (thesis 4.6.1).
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> edge_walks;
  /// Times the rejected candidates were tried again after other collapses.
  std::size_t retry_rounds = 0;
  /// Edge flips done when no collapse was valid (each lowers the degree of a remaining
  /// non-landmark vertex; not part of the thesis' plain decimation).
  std::size_t flips = 0;
  /// Those of the flips that passed no normal test (only non-degeneracy), done when no flip
  /// passes it; the layout's connectivity is what matters to the embedding, not its geometry.
  std::size_t unchecked_flips = 0;

  /// Collapses done when neither a collapse passing the normal test nor a flip was left: they
  /// pass the link condition (same surface, same genus) but a face around the removed vertex
  /// flips or degenerates, so the layout's geometry is only approximate (its connectivity is what
  /// an embedding uses). Counted in `collapses` as well.
  std::size_t unchecked_collapses = 0;

  /// Vertex removals with a new triangulation of the removed vertex's link polygon, done when no
  /// collapse was valid (a halfedge collapse fills the polygon with one fan; another
  /// triangulation can avoid the edges that block every fan). Not counted in `collapses`.
  std::size_t retriangulations = 0;

  /// Those of the `retriangulations` whose new triangles do not all pass the normal test (done
  /// only when nothing else is left; the connectivity is what an embedding uses).
  std::size_t unchecked_retriangulations = 0;

  /// Those of the `flips` found by the bounded search over flip sequences (at most 3 flips in a
  /// row) after which a remaining vertex can be removed; done when neither a collapse, a
  /// retriangulation nor a single flip removes one (irreducible coarse triangulations of
  /// positive genus). Counted in `unchecked_flips` too (they only keep triangles non-degenerate).
  std::size_t searched_flips = 0;

  /// Number of layout vertices (= number of landmarks).
  /// \return the number of layout vertices
  std::size_t number_of_vertices() const { return points.size(); }
  /// Number of layout faces (2k - 4 + 4g for k landmarks on a surface of genus g).
  /// \return the number of layout faces
  std::size_t number_of_faces() const { return triangles.size(); }
};

/// \ingroup PkgSurfaceMapTopologyRef
/// The least number of vertices of a simplicial triangulation (every face a triangle, no loops,
/// no two edges between the same vertices) of the closed orientable surface of genus `g`: the
/// least n with (n - 3)(n - 4) >= 12 g (Heawood's bound, from Euler's formula and
/// E <= n(n - 1)/2), attained for every g except g = 2, which needs 10 (Jungerman and Ringel
/// 1980). 4 for the sphere (tetrahedron), 7 for the torus (Moebius-Csaszar).
/// \param g the genus, >= 0
/// \return the least vertex count
/// \pre g >= 0 (else `Invalid_input`).
/// Complexity: O(sqrt(g)).
inline std::size_t minimum_triangulation_vertices(int g) {
  if(g < 0) throw Invalid_input("minimum_triangulation_vertices: negative genus " + std::to_string(g));
  long long n = 4;
  while((n - 3) * (n - 4) < 12LL * g) ++n;
  return static_cast<std::size_t>(g == 2 ? 10 : n);
}

namespace internal {
namespace layout_generation {

using Vec = std::array<double, 3>;

/// ((b - a) x (c - a)) . ((e - d) x (f - d)): the dot product of the (unnormalized) normals of
/// triangles (a, b, c) and (d, e, f); positive iff both are non-degenerate and their normals
/// make an acute angle.
template <class NT>
NT normal_dot(const Vec& a, const Vec& b, const Vec& c, const Vec& d, const Vec& e, const Vec& f) {
  NT p[3], q[3], r[3], t[3];
  for(int i = 0; i < 3; ++i) {
    p[i] = NT(b[i]) - NT(a[i]);
    q[i] = NT(c[i]) - NT(a[i]);
    r[i] = NT(e[i]) - NT(d[i]);
    t[i] = NT(f[i]) - NT(d[i]);
  }
  const NT n0 = p[1] * q[2] - p[2] * q[1], n1 = p[2] * q[0] - p[0] * q[2], n2 = p[0] * q[1] - p[1] * q[0];
  const NT m0 = r[1] * t[2] - r[2] * t[1], m1 = r[2] * t[0] - r[0] * t[2], m2 = r[0] * t[1] - r[1] * t[0];
  return n0 * m0 + n1 * m1 + n2 * m2;
}

/// Exact test that `normal_dot()` is positive: interval arithmetic first, exact rationals (the
/// double inputs are exact rationals) only when the interval contains zero.
inline bool normals_agree(const Vec& a, const Vec& b, const Vec& c, const Vec& d, const Vec& e, const Vec& f) {
  const CGAL::Interval_nt<true> r = normal_dot<CGAL::Interval_nt<true>>(a, b, c, d, e, f);
  if(r.inf() > 0) return true;
  if(r.sup() <= 0) return false;
  return CGAL::sign(normal_dot<CGAL::Exact_rational>(a, b, c, d, e, f)) == CGAL::POSITIVE;
}

inline double distance(const Vec& a, const Vec& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/// Dijkstra on the edge graph (edge length = Euclidean length) from `sources`, lowering `dist`
/// and setting `owner` to the index (in `sources`) of the nearest source; entries that are
/// already smaller are kept, so repeated calls give distances to a growing set (farthest-point
/// sampling). Ties go to the smaller vertex index and to the earlier source.
inline void dijkstra(const Indexed_mesh& m, const std::vector<int>& sources, int first_owner, std::vector<double>& dist,
                     std::vector<int>& owner) {
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for(std::size_t i = 0; i < sources.size(); ++i) {
    dist[sources[i]] = 0;
    owner[sources[i]] = first_owner + static_cast<int>(i);
    queue.emplace(0.0, sources[i]);
  }
  while(!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if(d > dist[v]) continue;
    const int start = m.out_halfedge[v];
    int h = start;
    do {
      const int w = m.target(h);
      const double dw = d + m.length(h);
      if(dw < dist[w]) {
        dist[w] = dw;
        owner[w] = owner[v];
        queue.emplace(dw, w);
      }
      h = m.cw_rotated(h);
    } while(h != start);
  }
}

/// The mesh under decimation: triangles with their vertex-face incidences. Only what a
/// halfedge collapse changes is stored; positions stay those of the input.
class Constrained_decimation {
public:
  Constrained_decimation(const Indexed_mesh& m, const std::vector<int>& landmarks, Collapse_priority priority)
      : m_(m), priority_(priority), landmarks_(landmarks) {
    const int n = m.num_vertices();
    alive_.assign(n, 0);
    is_landmark_.assign(n, 0);
    vertex_faces_.assign(n, {});
    for(int f = 0; f < m.num_faces(); ++f) {
      face_.push_back(m.triangle(f));
      for(int v : face_.back()) vertex_faces_[v].push_back(f);
    }
    face_alive_.assign(face_.size(), 1);
    for(int v = 0; v < n; ++v) alive_[v] = m.is_isolated(v) ? 0 : 1;
    alive_count_ = m.num_used_vertices();
    for(int l : landmarks) is_landmark_[l] = 1;
    for(int e = 0; e < m.num_edges(); ++e) {
      const int x = m.source(2 * e), y = m.target(2 * e);
      walk_[key(x, y)] = x < y ? std::vector<int>{x, y} : std::vector<int>{y, x};
    }
    if(priority_ == Collapse_priority::geodesic_regions) {
      dist_.assign(n, std::numeric_limits<double>::infinity());
      owner_.assign(n, -1);
      dijkstra(m, landmarks, 0, dist_, owner_);
    }
  }

  /// Collapses until only the landmarks remain. Throws Decimation_stuck.
  template <class Result>
  void run(Result& stats, bool progress) {
    const int goal = static_cast<int>(landmarks_.size());
    const int total = alive_count_ - goal;
    for(int v = 0; v < m_.num_vertices(); ++v)
      if(alive_[v] && !is_landmark_[v])
        for(int w : neighbors(v)) queue_.push(candidate(v, w));
    std::vector<Candidate> retry;
    int retry_class = std::numeric_limits<int>::max();
    bool progress_since_retry = false;
    int next_report = 1;
    std::size_t flips_left = 10 * static_cast<std::size_t>(m_.num_vertices()) + 100; // termination guard
    // Single flips at remaining vertices can undo each other; after as many flips in a row as
    // there are vertices left without a vertex removed, the bounded flip search takes over.
    std::size_t flips_in_a_row = 0;
    int alive_at_last_flip = alive_count_;
    while(alive_count_ > goal) {
      // Rejected candidates may become valid after neighboring collapses: retry them before a
      // worse class of candidates is tried, or when nothing else is left.
      const bool exhausted = queue_.empty();
      if((exhausted || queue_.top().cls > retry_class) && progress_since_retry && !retry.empty()) {
        for(const Candidate& c : retry) queue_.push(c);
        retry.clear();
        retry_class = std::numeric_limits<int>::max();
        progress_since_retry = false;
        ++stats.retry_rounds;
        continue;
      }
      if(exhausted) {
        // Stuck: flip an edge at a remaining non-landmark vertex to lower its degree (a vertex of
        // degree 3 always passes the link condition), then retry everything.
        bool unchecked = false;
        if(retriangulate_somewhere(true, unchecked)) {
          // Vertex removal with a new triangulation of its link polygon (the decimation of
          // Schroeder et al. 1992): the generalization of a halfedge collapse, whose fan is only
          // one of the polygon's triangulations; it keeps the surface simplicial and its genus.
          ++stats.retriangulations;
        } else if(flips_left > 0 && (alive_at_last_flip != alive_count_ || flips_in_a_row < static_cast<std::size_t>(alive_count_)) &&
                  flip_somewhere(unchecked)) {
          flips_in_a_row = alive_at_last_flip == alive_count_ ? flips_in_a_row + 1 : 1;
          alive_at_last_flip = alive_count_;
          --flips_left;
          ++stats.flips;
          if(unchecked) ++stats.unchecked_flips;
        } else if(collapse_unchecked(retry)) {
          // Last resort (met on surfaces of positive genus, whose coarse triangulations are
          // dense): a collapse that passes the link condition but not the normal test.
          ++stats.collapses;
          ++stats.unchecked_collapses;
        } else if(retriangulate_somewhere(false, unchecked)) {
          ++stats.retriangulations;
          ++stats.unchecked_retriangulations;
        } else if(const std::size_t n = flip_search_and_remove(3, 200000, unchecked)) {
          stats.flips += n;
          stats.unchecked_flips += n;
          stats.searched_flips += n;
          ++stats.retriangulations;
          if(unchecked) ++stats.unchecked_retriangulations;
        } else {
          throw_stuck(retry);
        }
        for(const Candidate& c : retry) queue_.push(c);
        retry.clear();
        retry_class = std::numeric_limits<int>::max();
        continue;
      }
      const Candidate c = queue_.top();
      queue_.pop();
      if(!alive_[c.u] || !alive_[c.v]) continue;
      const Check r = check(c.u, c.v);
      if(r == Check::gone) continue;
      if(r != Check::ok) {
        (r == Check::link ? stats.link_rejections : stats.geometry_rejections) += 1;
        retry.push_back(c);
        retry_class = std::min(retry_class, c.cls);
        continue;
      }
      collapse(c.u, c.v);
      ++stats.collapses;
      if(c.cls > 0) ++stats.fallback_collapses;
      progress_since_retry = true;
      if(progress && total > 0 && static_cast<int>(stats.collapses) * 10 >= next_report * total) {
        std::cerr << "generate_layout: " << stats.collapses << " / " << total << " collapses, " << alive_count_
                  << " vertices left" << std::endl;
        ++next_report;
      }
    }
  }

  /// The walk of input vertices from x to y that the current edge x - y replaces.
  std::vector<int> walk(int x, int y) const {
    const auto it = walk_.find(key(x, y));
    if(it == walk_.end()) throw Error("internal error: layout generation lost the walk of an edge");
    std::vector<int> w = it->second;
    if(x > y) std::reverse(w.begin(), w.end());
    return w;
  }

  /// The remaining triangles, in face order.
  std::vector<std::array<int, 3>> triangles() const {
    std::vector<std::array<int, 3>> out;
    for(std::size_t f = 0; f < face_.size(); ++f)
      if(face_alive_[f]) out.push_back(face_[f]);
    return out;
  }

private:
  enum class Check { ok, gone, link, geometry };

  std::uint64_t key(int x, int y) const {
    const std::uint64_t a = static_cast<std::uint64_t>(std::min(x, y)), b = static_cast<std::uint64_t>(std::max(x, y));
    return a * static_cast<std::uint64_t>(m_.num_vertices()) + b;
  }

  /// Stores walk w (from x to y) for edge x - y.
  void set_walk(int x, int y, std::vector<int> w) {
    if(x > y) std::reverse(w.begin(), w.end());
    walk_[key(x, y)] = std::move(w);
  }

  /// a followed by b (a ends where b starts), immediate backtracks x - y - x cancelled (same
  /// homotopy class, shorter walks).
  static std::vector<int> join(std::vector<int> a, const std::vector<int>& b) {
    for(std::size_t k = 1; k < b.size(); ++k) {
      if(a.size() >= 2 && a[a.size() - 2] == b[k])
        a.pop_back();
      else
        a.push_back(b[k]);
    }
    return a;
  }

  /// A halfedge collapse u -> v with its priority key (smaller first); u, v end the tie-break.
  struct Candidate {
    int cls;
    double key1, key2;
    int u, v;
    bool operator>(const Candidate& o) const {
      return std::tie(cls, key1, key2, u, v) > std::tie(o.cls, o.key1, o.key2, o.u, o.v);
    }
  };

  Candidate candidate(int u, int v) const {
    if(priority_ == Collapse_priority::shortest_edge) return {0, distance(m_.points[u], m_.points[v]), 0.0, u, v};
    // Farthest vertex first, onto the neighbor nearest to the common landmark.
    const bool inward = owner_[u] == owner_[v] && dist_[v] < dist_[u];
    return {inward ? 0 : 1, -dist_[u], dist_[v], u, v};
  }

  std::vector<int> neighbors(int v) const {
    std::vector<int> out;
    for(int f : vertex_faces_[v])
      for(int w : face_[f])
        if(w != v) out.push_back(w);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  static bool has(const std::array<int, 3>& t, int v) { return t[0] == v || t[1] == v || t[2] == v; }

  /// Third vertex of triangle t after the directed edge a -> b, or -1 if t has no such edge.
  static int apex_after(const std::array<int, 3>& t, int a, int b) {
    for(int i = 0; i < 3; ++i)
      if(t[i] == a && t[(i + 1) % 3] == b) return t[(i + 2) % 3];
    return -1;
  }

  Check check(int u, int v) const {
    int a = -1, b = -1, shared = 0;
    for(int f : vertex_faces_[u])
      if(has(face_[f], v)) {
        ++shared;
        const int x = apex_after(face_[f], u, v), y = apex_after(face_[f], v, u);
        if(x >= 0) a = x;
        if(y >= 0) b = y;
      }
    if(shared == 0) return Check::gone;
    // Link condition (Dey et al.; Hoppe's progressive meshes): on a closed simplicial surface
    // with more than four vertices the collapse keeps a simplicial 2-manifold iff u and v have
    // exactly the two apices of their common faces as common neighbors.
    const std::vector<int> nu = neighbors(u), nv = neighbors(v);
    std::vector<int> common;
    std::set_intersection(nu.begin(), nu.end(), nv.begin(), nv.end(), std::back_inserter(common));
    if(shared != 2 || a < 0 || b < 0 || common.size() != 2 || !std::binary_search(common.begin(), common.end(), a) ||
       !std::binary_search(common.begin(), common.end(), b))
      return Check::link;
    // Geometry: every face that keeps u (as v) must keep its orientation and not degenerate.
    for(int f : vertex_faces_[u]) {
      const std::array<int, 3>& t = face_[f];
      if(has(t, v)) continue;
      const int i = t[0] == u ? 0 : (t[1] == u ? 1 : 2);
      const Vec &x = m_.points[t[(i + 1) % 3]], &y = m_.points[t[(i + 2) % 3]];
      if(!normals_agree(m_.points[u], x, y, m_.points[v], x, y)) return Check::geometry;
    }
    return Check::ok;
  }

  bool adjacent(int x, int y) const {
    for(int f : vertex_faces_[x])
      if(has(face_[f], y)) return true;
    return false;
  }

  /// Flips edge u - w if that keeps a simplicial surface (the new diagonal x - y is not an edge
  /// yet, u and w keep degree >= 3) and both new triangles are non-degenerate with normals
  /// agreeing with both old ones (exact test).
  bool try_flip(int u, int w, bool strict) {
    int f1 = -1, f2 = -1, x = -1, y = -1;
    if(!flip_faces(u, w, f1, f2, x, y)) return false;
    const auto& P = m_.points;
    const std::array<int, 3> g1{{u, y, x}}, g2{{y, w, x}};
    for(const auto& g : {g1, g2}) {
      // Non-strict flips only require non-degenerate new triangles.
      if(!normals_agree(P[g[0]], P[g[1]], P[g[2]], P[g[0]], P[g[1]], P[g[2]])) return false;
      for(int f : {f1, f2})
        if(strict && !normals_agree(P[g[0]], P[g[1]], P[g[2]], P[face_[f][0]], P[face_[f][1]], P[face_[f][2]])) return false;
    }
    // The new edge x - y replaces x - u - y, homotopic to it in the quadrilateral x u y w.
    set_walk(x, y, join(walk(x, u), walk(u, y)));
    walk_.erase(key(u, w));
    apply_flip(u, w, f1, f2, x, y);
    if(!is_landmark_[x]) queue_.push(candidate(x, y));
    if(!is_landmark_[y]) queue_.push(candidate(y, x));
    return true;
  }

  /// The two faces (u, w, x) and (w, u, y) of edge u - w, if flipping it to x - y keeps a
  /// simplicial surface: x - y is not an edge yet and u and w keep degree >= 3.
  bool flip_faces(int u, int w, int& f1, int& f2, int& x, int& y) const {
    f1 = f2 = x = y = -1;
    for(int f : vertex_faces_[u]) {
      const int a = apex_after(face_[f], u, w), b = apex_after(face_[f], w, u);
      if(a >= 0) f1 = f, x = a;
      if(b >= 0) f2 = f, y = b;
    }
    return f1 >= 0 && f2 >= 0 && x != y && !adjacent(x, y) && neighbors(u).size() > 3 && neighbors(w).size() > 3;
  }

  /// The combinatorial part of a flip (faces and incidences; no walks, no candidates).
  void apply_flip(int u, int w, int f1, int f2, int x, int y) {
    face_[f1] = {{u, y, x}}; // was (u, w, x)
    face_[f2] = {{y, w, x}}; // was (w, u, y)
    remove_incidence(w, f1);
    vertex_faces_[y].push_back(f1);
    remove_incidence(u, f2);
    vertex_faces_[x].push_back(f2);
  }

  /// Whether some remaining non-landmark vertex can be removed: its link polygon has a
  /// triangulation without existing edges (a valid collapse is such a triangulation, a fan).
  bool some_vertex_removable() const {
    for(int u = 0; u < m_.num_vertices(); ++u) {
      if(!alive_[u] || is_landmark_[u]) continue;
      const std::vector<int> L = link_cycle(u);
      int bad = 0;
      if(L.size() >= 3 && L.size() == vertex_faces_[u].size() && !link_triangulation(u, L, bad, false).empty()) return true;
    }
    return false;
  }

  /// Depth-first search over sequences of `depth` edge flips (each keeping the surface
  /// simplicial with non-degenerate triangles; edges in face order) for a triangulation in which
  /// some remaining vertex is removable. Every flip is undone on the way back (a flip of the new
  /// edge restores the two faces); `sequence` receives the flips found. `budget` counts flips.
  bool search_flips(int depth, std::vector<std::pair<int, int>>& sequence, std::size_t& budget) {
    std::vector<std::pair<int, int>> edges;
    for(std::size_t f = 0; f < face_.size(); ++f)
      if(face_alive_[f])
        for(int k = 0; k < 3; ++k)
          if(face_[f][k] < face_[f][(k + 1) % 3]) edges.push_back({face_[f][k], face_[f][(k + 1) % 3]});
    const auto& P = m_.points;
    for(const auto& [a, b] : edges) {
      if(budget == 0) return false;
      int f1, f2, x, y;
      if(!flip_faces(a, b, f1, f2, x, y) || !normals_agree(P[a], P[y], P[x], P[a], P[y], P[x]) ||
         !normals_agree(P[y], P[b], P[x], P[y], P[b], P[x]))
        continue;
      --budget;
      apply_flip(a, b, f1, f2, x, y);
      sequence.push_back({a, b});
      const bool found = depth <= 1 ? some_vertex_removable() : search_flips(depth - 1, sequence, budget);
      int g1, g2, p, q;
      flip_faces(x, y, g1, g2, p, q); // p, q are a, b again
      apply_flip(x, y, g1, g2, p, q);
      if(found) return true;
      sequence.pop_back();
    }
    return false;
  }

  /// Last resort when no vertex is removable and no single flip helps: the shortest sequence of
  /// at most `max_depth` flips (iterative deepening, at most `budget` flips tried) after which a
  /// remaining vertex can be removed; the flips are done (with their walks) and the vertex
  /// removed (`retriangulate_somewhere()`). The flip graph of a surface's triangulations is what
  /// is searched; the search keeps the surface simplicial and its genus. Returns the flips done,
  /// 0 if none was found.
  std::size_t flip_search_and_remove(int max_depth, std::size_t budget, bool& unchecked) {
    for(int depth = 1; depth <= max_depth; ++depth) {
      std::vector<std::pair<int, int>> sequence;
      if(!search_flips(depth, sequence, budget)) {
        if(budget == 0) return 0;
        continue;
      }
      for(const auto& [a, b] : sequence)
        if(!try_flip(a, b, false)) throw Error("internal error: layout generation could not replay a flip");
      if(!retriangulate_somewhere(false, unchecked)) throw Error("internal error: layout generation found no removal after its flips");
      return sequence.size();
    }
    return 0;
  }

  /// One flip at the first remaining non-landmark vertex (by index) that admits one: a flip
  /// that passes the normal test if there is one anywhere, else one that only keeps the
  /// triangles non-degenerate (counted in `unchecked`).
  bool flip_somewhere(bool& unchecked) {
    for(bool strict : {true, false})
      for(int u = 0; u < m_.num_vertices(); ++u) {
        if(!alive_[u] || is_landmark_[u]) continue;
        for(int w : neighbors(u))
          if(try_flip(u, w, strict)) {
            unchecked = !strict;
            return true;
          }
      }
    // No edge at a remaining vertex u can be flipped (dense coarse triangulations of positive
    // genus): flip an edge v - w away from u that closes a non-facial triangle u v w, the
    // obstruction of the link condition for the collapse u -> v.
    for(bool strict : {true, false})
      for(int u = 0; u < m_.num_vertices(); ++u) {
        if(!alive_[u] || is_landmark_[u]) continue;
        const std::vector<int> nu = neighbors(u);
        for(int v : nu) {
          const std::vector<int> nv = neighbors(v);
          for(int w : nu)
            if(w != v && std::binary_search(nv.begin(), nv.end(), w) && !face_exists(u, v, w) && try_flip(v, w, strict)) {
              unchecked = !strict;
              return true;
            }
        }
      }
    return false;
  }

  bool face_exists(int u, int v, int w) const {
    for(int f : vertex_faces_[u])
      if(has(face_[f], v) && has(face_[f], w)) return true;
    return false;
  }

  /// Does the first (in priority order) of the rejected collapses that only fails the normal
  /// test: the link condition still keeps the surface and its genus, the layout's geometry is
  /// then only approximate (connectivity is what the embedding uses).
  bool collapse_unchecked(std::vector<Candidate> rejected) {
    std::sort(rejected.begin(), rejected.end(), [](const Candidate& x, const Candidate& y) { return y > x; });
    for(const Candidate& c : rejected)
      if(alive_[c.u] && alive_[c.v] && check(c.u, c.v) == Check::geometry) {
        collapse(c.u, c.v);
        return true;
      }
    return false;
  }

  /// The link of u as a cycle, in the orientation of the faces around u: for every face
  /// (u, a, b) the cycle goes a -> b. Empty if the faces around u do not form one simple cycle.
  std::vector<int> link_cycle(int u) const {
    std::unordered_map<int, int> after;
    for(int f : vertex_faces_[u]) {
      const std::array<int, 3>& t = face_[f];
      const int i = t[0] == u ? 0 : (t[1] == u ? 1 : 2);
      if(!after.emplace(t[(i + 1) % 3], t[(i + 2) % 3]).second) return {};
    }
    std::vector<int> cycle;
    int start = std::numeric_limits<int>::max();
    for(const auto& [a, b] : after) start = std::min(start, a);
    for(int x = start; cycle.size() <= after.size();) {
      cycle.push_back(x);
      const auto it = after.find(x);
      if(it == after.end()) return {};
      x = it->second;
      if(x == start) break;
    }
    if(cycle.size() != after.size()) return {};
    return cycle;
  }

  /// A triangulation of the link polygon of u, for removing u: no diagonal may already be an
  /// edge of the surface (that would make two edges between the same vertices). Chosen by
  /// interval dynamic programming, lexicographically minimizing (triangles whose normal
  /// disagrees with that of an old triangle of the sector it spans, exact test; total diagonal
  /// length). Returns the triangles (oriented like the old faces) and the count of disagreeing
  /// triangles, or an empty vector if every triangulation needs an existing edge.
  std::vector<std::array<int, 3>> link_triangulation(int u, const std::vector<int>& L, int& bad, bool geometry = true) const {
    const int d = static_cast<int>(L.size());
    const double inf = std::numeric_limits<double>::infinity();
    // best[i][j]: (bad, length) of the sub-polygon L[i..j], i < j, closed by the chord i - j.
    std::vector<std::vector<std::pair<int, double>>> best(
        d, std::vector<std::pair<int, double>>(d, {std::numeric_limits<int>::max(), inf}));
    std::vector<std::vector<int>> split(d, std::vector<int>(d, -1));
    auto chord_ok = [&](int i, int j) { return j == i + 1 || (i == 0 && j == d - 1) || !adjacent(L[i], L[j]); };
    auto chord_length = [&](int i, int j) {
      return (j == i + 1 || (i == 0 && j == d - 1)) ? 0.0 : distance(m_.points[L[i]], m_.points[L[j]]);
    };
    for(int i = 0; i + 1 < d; ++i) best[i][i + 1] = {0, 0.0};
    for(int span = 2; span < d; ++span)
      for(int i = 0; i + span < d; ++i) {
        const int j = i + span;
        if(!chord_ok(i, j)) continue;
        for(int k = i + 1; k < j; ++k) {
          if(best[i][k].second == inf || best[k][j].second == inf) continue;
          // The new triangle (L[i], L[k], L[j]) replaces the old triangles (u, L[m], L[m+1]) of
          // the sector i <= m < j: its normal must agree with theirs.
          int b = best[i][k].first + best[k][j].first;
          const Vec &x = m_.points[L[i]], &y = m_.points[L[k]], &z = m_.points[L[j]];
          bool agrees = !geometry || normals_agree(x, y, z, x, y, z);
          for(int q = i; geometry && agrees && q < j; ++q) agrees = normals_agree(x, y, z, m_.points[u], m_.points[L[q]], m_.points[L[q + 1]]);
          b += agrees ? 0 : 1;
          const std::pair<int, double> c{b, best[i][k].second + best[k][j].second + chord_length(i, j)};
          if(c < best[i][j]) {
            best[i][j] = c;
            split[i][j] = k;
          }
        }
      }
    std::vector<std::array<int, 3>> out;
    if(best[0][d - 1].second == inf) return out;
    bad = best[0][d - 1].first;
    std::vector<std::pair<int, int>> todo{{0, d - 1}};
    while(!todo.empty()) {
      const auto [i, j] = todo.back();
      todo.pop_back();
      if(j == i + 1) continue;
      const int k = split[i][j];
      out.push_back({L[i], L[k], L[j]});
      todo.push_back({i, k});
      todo.push_back({k, j});
    }
    return out;
  }

  /// Removes the first remaining non-landmark vertex (by index) whose link polygon has a
  /// triangulation without existing edges (`link_triangulation()`), with every new triangle
  /// passing the normal test if `strict`; otherwise the one with the fewest failing triangles
  /// (`unchecked` is then set). Every new edge x - y replaces the walk x - u - y (homotopic in the
  /// star of u), so the classes of the layout edges are kept.
  bool retriangulate_somewhere(bool strict, bool& unchecked) {
    int best_u = -1, best_bad = std::numeric_limits<int>::max();
    std::vector<std::array<int, 3>> best_tris;
    for(int u = 0; u < m_.num_vertices(); ++u) {
      if(!alive_[u] || is_landmark_[u]) continue;
      const std::vector<int> L = link_cycle(u);
      if(L.size() < 3 || L.size() != vertex_faces_[u].size()) continue;
      int bad = 0;
      std::vector<std::array<int, 3>> tris = link_triangulation(u, L, bad);
      if(tris.empty() || (strict && bad > 0) || bad >= best_bad) continue;
      best_u = u;
      best_bad = bad;
      best_tris = std::move(tris);
      if(bad == 0) break;
    }
    if(best_u < 0) return false;
    unchecked = best_bad > 0;
    remove_with_triangles(best_u, best_tris);
    return true;
  }

  /// Removes u and fills its link polygon with `tris` (new faces), updating the walks.
  void remove_with_triangles(int u, const std::vector<std::array<int, 3>>& tris) {
    const std::vector<int> before = neighbors(u);
    for(const auto& t : tris)
      for(int k = 0; k < 3; ++k) {
        const int x = t[k], y = t[(k + 1) % 3];
        if(x < y && !adjacent(x, y)) set_walk(x, y, join(walk(x, u), walk(u, y)));
      }
    for(int w : before) walk_.erase(key(w, u));
    for(int f : std::vector<int>(vertex_faces_[u])) {
      face_alive_[f] = 0;
      for(int w : face_[f])
        if(w != u) remove_incidence(w, f);
    }
    vertex_faces_[u].clear();
    alive_[u] = 0;
    --alive_count_;
    for(const auto& t : tris) {
      const int f = static_cast<int>(face_.size());
      face_.push_back(t);
      face_alive_.push_back(1);
      for(int w : t) vertex_faces_[w].push_back(f);
    }
    // The link vertices have new neighbors: new candidates.
    for(int w : before)
      if(!is_landmark_[w])
        for(int x : neighbors(w)) queue_.push(candidate(w, x));
  }

  void remove_incidence(int v, int f) {
    auto& list = vertex_faces_[v];
    list.erase(std::find(list.begin(), list.end(), f));
  }

  void collapse(int u, int v) {
    const std::vector<int> before_u = neighbors(u), before_v = neighbors(v);
    const std::vector<int> faces = vertex_faces_[u];
    // Edge w - u becomes w - v (walk w ... u ... v), or merges into w - v for the two apices.
    const std::vector<int> uv = walk(u, v);
    for(int w : before_u) {
      if(w == v) continue;
      if(!std::binary_search(before_v.begin(), before_v.end(), w)) set_walk(w, v, join(walk(w, u), uv));
      walk_.erase(key(w, u));
    }
    walk_.erase(key(u, v));
    for(int f : faces) {
      std::array<int, 3>& t = face_[f];
      if(has(t, v)) {
        face_alive_[f] = 0;
        for(int w : t)
          if(w != u) remove_incidence(w, f);
      } else {
        for(int& w : t)
          if(w == u) w = v;
        vertex_faces_[v].push_back(f);
      }
    }
    vertex_faces_[u].clear();
    alive_[u] = 0;
    --alive_count_;
    // New edges v - w for the former neighbors w of u: new candidates both ways.
    for(int w : before_u) {
      if(w == v || std::binary_search(before_v.begin(), before_v.end(), w)) continue;
      if(!is_landmark_[w]) queue_.push(candidate(w, v));
      if(!is_landmark_[v]) queue_.push(candidate(v, w));
    }
  }

  [[noreturn]] void throw_stuck(const std::vector<Candidate>& rejected) const {
    std::ostringstream s;
    s << "constrained decimation is stuck with " << alive_count_ << " vertices for " << landmarks_.size()
      << " landmarks: no remaining halfedge collapse of a non-landmark vertex passes the link condition and the "
         "normal test";
    for(const Candidate& c : rejected)
      if(alive_[c.u] && alive_[c.v]) {
        s << " (first rejected: vertex " << c.u << " onto vertex " << c.v << ", "
          << (check(c.u, c.v) == Check::link ? "link condition" : "a face would flip or degenerate") << ")";
        break;
      }
    throw Decimation_stuck(s.str());
  }

  const Indexed_mesh& m_;
  Collapse_priority priority_;
  std::vector<int> landmarks_;
  std::vector<std::array<int, 3>> face_;
  std::vector<char> face_alive_, alive_, is_landmark_;
  std::vector<std::vector<int>> vertex_faces_;
  std::unordered_map<std::uint64_t, std::vector<int>> walk_; // edge {x < y}: its walk from x to y
  int alive_count_ = 0;
  std::vector<double> dist_;
  std::vector<int> owner_;
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> queue_;
};

/// The checks shared by sampling and decimation: a closed connected manifold triangle surface
/// with room for `k` landmarks, at least `minimum_triangulation_vertices(genus)` (a layout with
/// fewer vertices would need loops or multi-edges) and at most the vertex count. Returns the genus.
inline int require_layout_size(const Indexed_mesh& m, std::size_t k, const std::string& what, const std::string& given) {
  require_closed_surface(m, what);
  const int g = summarize(m).genus;
  const std::size_t n = static_cast<std::size_t>(m.num_used_vertices()), low = minimum_triangulation_vertices(g);
  if(k < low || k > n) {
    std::ostringstream s;
    s << what << ": " << k << " landmarks " << given << ", a triangular layout of this mesh needs " << low << " to " << n
      << " (its vertex count";
    if(g > 0)
      s << "; a simplicial triangulation of genus " << g << " has at least " << low
        << " vertices, fewer would need loops or multi-edges";
    s << ")";
    throw Invalid_input(s.str());
  }
  return g;
}

/// Independent check of the result: a closed manifold triangle surface of the given genus whose
/// vertex count is the number of landmarks and which is simplicial, every directed edge (i, j)
/// in exactly one triangle (so no two edges join the same two vertices); built from scratch,
/// not from the decimation's data.
inline void check_layout(const std::vector<Vec>& points, const std::vector<std::array<int, 3>>& triangles, int genus) {
  std::vector<std::vector<int>> polygons;
  std::vector<std::pair<int, int>> directed;
  for(const auto& t : triangles) {
    polygons.push_back({t[0], t[1], t[2]});
    for(int k = 0; k < 3; ++k) directed.push_back({t[k], t[(k + 1) % 3]});
  }
  std::sort(directed.begin(), directed.end());
  const bool simplicial = std::adjacent_find(directed.begin(), directed.end()) == directed.end();
  const Indexed_mesh layout = build_indexed_mesh(points, polygons, false, "generated layout: ");
  const Topology_summary s = summarize(layout);
  if(!simplicial || !s.is_closed() || !s.is_manifold() || !s.is_connected() || s.isolated_vertices != 0 ||
     s.genus != genus || s.vertices != points.size())
    throw Error("internal error: the generated layout is not a simplicial closed triangle surface of genus " +
                std::to_string(genus) + " on all landmarks");
}

} // namespace layout_generation
} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Geodesic farthest-point sampling of `k` landmarks (used by thesis 4.5.1-style layout
/// generation when no landmarks are given): distances are shortest edge-path lengths
/// (Dijkstra). The first landmark is the vertex farthest from a start vertex drawn with
/// `std::mt19937(seed)` among the non-isolated vertices; each next one is the vertex farthest
/// from all landmarks chosen so far. Ties go to the smaller vertex index, so the result is
/// deterministic.
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of named parameters
/// \param mesh a closed, connected, manifold triangle mesh of any genus g
/// \param k the number of landmarks, at least `minimum_triangulation_vertices(g)` (4 for a
///        sphere) and at most the number of vertices
/// \param np optional named parameters among those below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of `mesh`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::vertex_descriptor` as key type and a point type with `x()`, `y()`, `z()` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index in [0, `num_vertices(mesh)`) of each vertex of `mesh`, which vertex ids in inputs and results refer to}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::vertex_descriptor` as key type and `std::size_t` as value type}
///     \cgalParamDefault{an initialized vertex index map (the order of `vertices(mesh)`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{seed}
///     \cgalParamDescription{the seed of the `std::mt19937` generator}
///     \cgalParamType{`unsigned`}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return the landmark vertex indices (in the vertex index map), in sampling order
/// \pre `mesh` is closed, connected, manifold, triangulated (else `Invalid_mesh`);
/// `minimum_triangulation_vertices(g)` <= k <= number of vertices (else `Invalid_input`).
/// Complexity: O(k |E| log |V|).
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<std::size_t> farthest_point_landmarks(const TriangleMesh& mesh, std::size_t k,
                                                  const NamedParameters& np = CGAL::parameters::default_values()) {
  const internal::Indexed_face_graph<TriangleMesh> indexed(mesh, false, np);
  const internal::Indexed_mesh& m = indexed.mesh();
  internal::layout_generation::require_layout_size(m, k, "farthest-point sampling", "requested");
  std::vector<int> used;
  for(int v = 0; v < m.num_vertices(); ++v)
    if(!m.is_isolated(v)) used.push_back(v);
  const unsigned seed = internal::parameter_or(np, internal_np::seed, 0u);
  std::mt19937 rng(seed);
  const int start = used[static_cast<std::size_t>(rng() % used.size())];
  std::vector<double> dist(m.num_vertices(), std::numeric_limits<double>::infinity());
  std::vector<int> owner(m.num_vertices(), -1);
  std::vector<char> chosen(m.num_vertices(), 0);
  // Farthest unchosen vertex, ties to the smaller index (zero-length edges cannot select a
  // landmark twice).
  auto farthest = [&] {
    int best = -1;
    for(int v : used)
      if(!chosen[v] && (best < 0 || dist[v] > dist[best])) best = v;
    return best;
  };
  internal::layout_generation::dijkstra(m, {start}, 0, dist, owner);
  int next = farthest();
  std::fill(dist.begin(), dist.end(), std::numeric_limits<double>::infinity());
  std::vector<std::size_t> result;
  while(result.size() < k) {
    result.push_back(static_cast<std::size_t>(next));
    chosen[next] = 1;
    // Distances to the growing set: a Dijkstra from the new landmark lowers what it can.
    internal::layout_generation::dijkstra(m, {next}, static_cast<int>(result.size() - 1), dist, owner);
    if(result.size() < k) next = farthest();
  }
  return result;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Constrained decimation of a closed triangle mesh of any genus g into a triangular layout whose
/// vertices are exactly `landmarks`, in that order (thesis 4.5.1: "we incrementally perform
/// halfedge collapses until only the landmark vertices remain"). A collapse u -> v is only
/// done if u is not a landmark, the link condition holds (the surface stays a simplicial
/// 2-manifold of genus g) and no face around u flips or degenerates (exact sign of the dot
/// product of its normals before and after). Candidates are ordered by `collapse_priority`
/// with the vertex indices as the final tie-break; rejected candidates are retried after
/// other collapses. Near the end, a remaining vertex can be blocked by separating triangles
/// (link condition) on every edge; then a remaining vertex is removed and its link polygon
/// triangulated anew without edges the surface already has (vertex removal, of which a
/// collapse is the special case of a fan; exact normal test), or, if no vertex admits that,
/// one edge at a remaining vertex is flipped (keeping the surface simplicial, same exact
/// normal test), which lowers its degree, and the collapses are retried. The result is checked independently: a closed, connected, manifold,
/// simplicial triangle surface of genus g with one vertex per landmark. Every layout edge keeps
/// the walk of input edges it replaces (`Generated_layout::edge_walks`), which prescribes its
/// class when the layout is embedded back on a surface of positive genus.
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of named parameters
/// \param mesh a closed, connected, manifold triangle mesh of any genus g (only read)
/// \param landmarks target vertex indices (in the vertex index map, by default the order of
///        `vertices(mesh)`); layout vertex i is `landmarks[i]`
/// \param np optional named parameters among those below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of `mesh`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::vertex_descriptor` as key type and a point type with `x()`, `y()`, `z()` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index in [0, `num_vertices(mesh)`) of each vertex of `mesh`, which vertex ids in inputs and results refer to}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::vertex_descriptor` as key type and `std::size_t` as value type}
///     \cgalParamDefault{an initialized vertex index map (the order of `vertices(mesh)`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{collapse_priority}
///     \cgalParamDescription{the order of the constrained halfedge collapses}
///     \cgalParamType{`Collapse_priority`}
///     \cgalParamDefault{`Collapse_priority::geodesic_regions`}
///   \cgalParamNEnd
///   \cgalParamNBegin{progress}
///     \cgalParamDescription{whether progress lines are printed on stderr}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return the layout (positions, triangles, landmarks, statistics)
/// \pre `mesh` is closed, connected, manifold, triangulated (else `Invalid_mesh`); at least
/// `minimum_triangulation_vertices(g)` landmarks (4 for a sphere, 7 for a torus, 10 for genus 2),
/// all in range, not isolated, pairwise distinct (else `Invalid_input`).
/// Throws `Decimation_stuck` if non-landmark vertices remain that no valid collapse removes.
/// Complexity: O(|E| log |E|) heap operations and O(d^2) per collapse test, d the vertex
/// degree, times the number of retry rounds (few in practice).
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Generated_layout<TriangleMesh> generate_layout(const TriangleMesh& mesh, const std::vector<std::size_t>& landmarks,
                                               const NamedParameters& np = CGAL::parameters::default_values()) {
  namespace lg = internal::layout_generation;
  const internal::Indexed_face_graph<TriangleMesh> indexed(mesh, false, np);
  const internal::Indexed_mesh& m = indexed.mesh();
  const int genus = lg::require_layout_size(m, landmarks.size(), "layout generation", "given");
  const std::size_t n = static_cast<std::size_t>(m.num_used_vertices());
  std::vector<int> lm, owner(m.num_vertices(), -1);
  for(std::size_t i = 0; i < landmarks.size(); ++i) {
    std::ostringstream s;
    const std::size_t v = landmarks[i];
    if(v >= static_cast<std::size_t>(m.num_vertices()))
      s << "landmark " << i << " is out of range: vertex " << v << " (the mesh has " << m.num_vertices() << " vertices)";
    else if(m.is_isolated(static_cast<int>(v)))
      s << "landmark " << i << " is vertex " << v << ", an isolated vertex of the mesh";
    else if(owner[v] >= 0)
      s << "duplicate landmark: landmarks " << owner[v] << " and " << i << " are both vertex " << v;
    if(!s.str().empty()) throw Invalid_input(s.str());
    owner[v] = static_cast<int>(i);
    lm.push_back(static_cast<int>(v));
  }
  const Collapse_priority priority =
      internal::parameter_or(np, internal_np::collapse_priority, Collapse_priority::geodesic_regions);
  Generated_layout<TriangleMesh> result;
  result.target_vertices = n;
  result.genus = genus;
  lg::Constrained_decimation decimation(m, lm, priority);
  decimation.run(result, internal::parameter_or(np, internal_np::progress, false));
  for(std::size_t i = 0; i < landmarks.size(); ++i) {
    result.points.push_back(m.points[lm[i]]);
    result.landmarks.push_back(landmarks[i]);
    result.landmark_vertices.push_back(indexed.vertex(lm[i]));
  }
  std::vector<std::array<int, 3>> local;
  for(const auto& t : decimation.triangles()) {
    local.push_back({owner[t[0]], owner[t[1]], owner[t[2]]});
    result.triangles.push_back(
        {static_cast<std::size_t>(owner[t[0]]), static_cast<std::size_t>(owner[t[1]]), static_cast<std::size_t>(owner[t[2]])});
  }
  lg::check_layout(result.points, local, genus);
  for(const auto& t : local)
    for(int k = 0; k < 3; ++k) {
      const int i = std::min(t[k], t[(k + 1) % 3]), j = std::max(t[k], t[(k + 1) % 3]);
      std::vector<std::size_t>& w = result.edge_walks[{static_cast<std::size_t>(i), static_cast<std::size_t>(j)}];
      if(!w.empty()) continue;
      for(int v : decimation.walk(lm[i], lm[j])) w.push_back(static_cast<std::size_t>(v));
    }
  return result;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Moves each landmark along a random walk on the edge graph (the perturbation experiment of
/// thesis 4.5.2): landmark i, in order, steps to a neighbor drawn uniformly with
/// `std::mt19937(seed)` (neighbors sorted by index) among those not occupied by another
/// landmark, until the walked length reaches `length` or no free neighbor is left. Landmarks
/// stay pairwise distinct.
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of named parameters
/// \param mesh a closed, connected, manifold triangle mesh
/// \param landmarks distinct, non-isolated vertex indices (in the vertex index map)
/// \param length walked length per landmark (sum of the edge lengths of its steps), >= 0
/// \param np optional named parameters among those below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of `mesh` (edge lengths measure the walk)}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::vertex_descriptor` as key type and a point type with `x()`, `y()`, `z()` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index in [0, `num_vertices(mesh)`) of each vertex of `mesh`, which vertex ids in inputs and results refer to}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::vertex_descriptor` as key type and `std::size_t` as value type}
///     \cgalParamDefault{an initialized vertex index map (the order of `vertices(mesh)`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{seed}
///     \cgalParamDescription{the seed of the `std::mt19937` generator}
///     \cgalParamType{`unsigned`}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return the moved landmarks, in the same order
/// \pre landmarks in range, not isolated, distinct; `length` finite and >= 0 (else `Invalid_input`).
/// Complexity: O(s d) for s steps in total and vertex degree d.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<std::size_t> random_walk_landmarks(const TriangleMesh& mesh, const std::vector<std::size_t>& landmarks,
                                               double length,
                                               const NamedParameters& np = CGAL::parameters::default_values()) {
  const internal::Indexed_face_graph<TriangleMesh> indexed(mesh, false, np);
  const internal::Indexed_mesh& m = indexed.mesh();
  internal::require_closed_surface(m, "a random walk of landmarks");
  if(!(length >= 0) || !std::isfinite(length))
    throw Invalid_input("random walk of landmarks: the length must be finite and non-negative");
  std::vector<int> occupied(m.num_vertices(), -1);
  std::vector<std::size_t> out = landmarks;
  for(std::size_t i = 0; i < out.size(); ++i) {
    std::ostringstream s;
    if(out[i] >= static_cast<std::size_t>(m.num_vertices()) || m.is_isolated(static_cast<int>(out[i])))
      s << "random walk of landmarks: landmark " << i << " is vertex " << out[i] << ", not a vertex of the surface";
    else if(occupied[out[i]] >= 0)
      s << "random walk of landmarks: duplicate landmark: landmarks " << occupied[out[i]] << " and " << i
        << " are both vertex " << out[i];
    if(!s.str().empty()) throw Invalid_input(s.str());
    occupied[out[i]] = static_cast<int>(i);
  }
  std::mt19937 rng(internal::parameter_or(np, internal_np::seed, 0u));
  for(std::size_t i = 0; i < out.size(); ++i) {
    int v = static_cast<int>(out[i]);
    double walked = 0;
    // The step cap only matters for zero-length edges.
    for(std::size_t steps = 0; walked < length && steps < 10 * static_cast<std::size_t>(m.num_vertices()); ++steps) {
      std::vector<int> free;
      const int start = m.out_halfedge[v];
      int h = start;
      do {
        if(occupied[m.target(h)] < 0) free.push_back(m.target(h));
        h = m.cw_rotated(h);
      } while(h != start);
      if(free.empty()) break;
      std::sort(free.begin(), free.end());
      const int w = free[static_cast<std::size_t>(rng() % free.size())];
      walked += internal::layout_generation::distance(m.points[v], m.points[w]);
      occupied[v] = -1;
      occupied[w] = static_cast<int>(i);
      v = w;
    }
    out[i] = static_cast<std::size_t>(v);
  }
  return out;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Builds a generated layout into an empty polygon mesh: vertex i of `out` (in `vertices(out)`
/// order) is layout vertex i, placed at its landmark's position; faces are added with
/// `CGAL::Euler::add_face()`. Returns the vertex descriptors of `out`, in layout order.
/// \tparam TriangleMesh the input mesh type of the layout
/// \tparam PolygonMesh a model of `MutableFaceGraph` whose vertices iterate in creation order
///         (CGAL::Surface_mesh, CGAL::Polyhedron_3, OpenMesh)
/// \tparam NamedParameters a sequence of named parameters
/// \param layout the result of `generate_layout()`
/// \param out an empty mesh
/// \param np optional named parameters among those below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of `out`, written}
///     \cgalParamType{a model of `WritablePropertyMap` with `boost::graph_traits<PolygonMesh>::vertex_descriptor` as key type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, out)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \pre `out` is empty (else `Invalid_input`).
/// Complexity: O(k) for k layout vertices.
/// \return the vertex descriptors of `out`, in layout order
template <class TriangleMesh, class PolygonMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>
copy_layout_to_face_graph(const Generated_layout<TriangleMesh>& layout, PolygonMesh& out,
                          const NamedParameters& np = CGAL::parameters::default_values()) {
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  if(num_vertices(out) != 0 || num_faces(out) != 0) throw Invalid_input("copy_layout_to_face_graph: the output mesh is not empty");
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_property_map(CGAL::vertex_point, out));
  using Point = typename boost::property_traits<decltype(vpm)>::value_type;
  std::vector<vertex_descriptor> vs;
  for(const auto& p : layout.points) {
    vs.push_back(add_vertex(out));
    put(vpm, vs.back(), Point(p[0], p[1], p[2]));
  }
  for(const auto& t : layout.triangles) {
    const std::array<vertex_descriptor, 3> f = {vs[t[0]], vs[t[1]], vs[t[2]]};
    if(CGAL::Euler::add_face(f, out) == boost::graph_traits<PolygonMesh>::null_face())
      throw Error("internal error: copy_layout_to_face_graph could not add a layout face");
  }
  std::size_t i = 0;
  for(vertex_descriptor v : vertices(out))
    if(i >= vs.size() || vs[i++] != v) throw Error("copy_layout_to_face_graph: the mesh type does not keep vertex order");
  return vs;
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_GENERATE_LAYOUT_H
