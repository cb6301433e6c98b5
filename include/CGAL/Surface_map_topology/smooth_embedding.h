// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Path smoothing of a layout embedding after [PSS01] (thesis 4.3.4, Fig. 4.7c): each embedded
// edge is retraced as a straight segment in a parametrization of the union of its two incident
// patches onto a convex polygon, mapped back to the surface as a polyline that crosses target
// edges at arbitrary positions, and inserted into the refined target again, so that the result
// is a discrete embedding (paths are vertex sequences) that `validate_embedding()` accepts.
// A retraced path replaces the old one only if the embedding stays valid and the path is not
// longer than the input path of that edge by more than a stated tolerance.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_SMOOTH_EMBEDDING_H
#define CGAL_SURFACE_MAP_TOPOLOGY_SMOOTH_EMBEDDING_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/parameters.h>
#include <CGAL/Surface_map_topology/patch_parametrization.h>
#include <CGAL/Surface_map_topology/validate_embedding.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// Counts of one smoothing round (all layout edges once, in index order).
struct Smoothing_round {
  double length_before = 0;   ///< total path length before the round
  double length_after = 0;    ///< total path length after the round
  int accepted = 0;           ///< edges whose retraced path replaced the old one
  int rejected_longer = 0;    ///< retraced paths longer than the tolerance allows
  int rejected_invalid = 0;   ///< retraced paths the validator (or the insertion) refused
  int skipped = 0;            ///< edges without a parametrizable disk (see `Smoothing_result::notes`)
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Result of `smooth_embedding()`.
struct Smoothing_result {
  /// The smoothed embedding: a discrete embedding on a further refined copy of the target.
  Layout_embedding embedding;
  /// Location of every vertex of `embedding.mesh()` on the unrefined target
  /// (`embedding.original_target()`), from the split history.
  std::vector<Surface_point> locations;
  /// The smoothed paths as polylines on the unrefined target, one per layout edge.
  std::vector<std::vector<Surface_point>> polylines;
  /// Total path length of the input, then after each round.
  std::vector<double> round_lengths;
  /// Per-round counts.
  std::vector<Smoothing_round> rounds;
  /// Path length of each layout edge in the input embedding.
  std::vector<double> input_lengths;
  /// The tolerance used: no path is longer than (1 + tolerance) times its input length.
  double length_tolerance = 0;
  /// Why edges were skipped or rejected (first occurrences).
  std::vector<std::string> notes;
  /// Total input length.
  /// \return the length before the first round (0 if no round ran)
  double input_length() const { return round_lengths.empty() ? 0 : round_lengths.front(); }
  /// Total smoothed length.
  /// \return the length after the last round (0 if no round ran)
  double output_length() const { return round_lengths.empty() ? 0 : round_lengths.back(); }
};

namespace internal {
namespace smoothing {

using layout::Halfedge_mesh;
using layout::Vec3;

/// Barycentric coordinates of `p` in the corners of face `f` of `m` (doubles).
inline std::array<double, 3> barycentric(const Halfedge_mesh& m, int f, const Surface_point& p) {
  const auto c = polyline_check::corners(m, f);
  std::array<double, 3> w{{0, 0, 0}};
  auto index = [&](int v) { return static_cast<std::size_t>(std::find(c.begin(), c.end(), v) - c.begin()); };
  if(p.type == Surface_point::IN_FACE) {
    w = {{1 - p.s - p.r, p.s, p.r}};
  } else if(p.type == Surface_point::ON_VERTEX) {
    w[index(p.a)] = 1;
  } else {
    w[index(p.a)] = 1 - p.s;
    w[index(p.b)] = p.s;
  }
  return w;
}

/// The point (1 - t) x + t y of the unrefined target, given two points `x`, `y` of a common
/// face. Coordinates that are zero in both stay exactly zero, so points along an original edge
/// are recognized as edge points (and the exact validator sees them on the edge).
inline Surface_point interpolate(const Halfedge_mesh& m, const Surface_point& x, const Surface_point& y, double t) {
  const std::vector<int> fx = polyline_check::faces_of(m, x), fy = polyline_check::faces_of(m, y);
  std::vector<int> common;
  std::set_intersection(fx.begin(), fx.end(), fy.begin(), fy.end(), std::back_inserter(common));
  if(common.empty())
    throw Error("internal error: refined vertex between " + polyline_check::describe(x) + " and " +
                polyline_check::describe(y) + ", which share no face of the target");
  const int f = common.front();
  const auto a = barycentric(m, f, x), b = barycentric(m, f, y);
  std::array<double, 3> w;
  for(int k = 0; k < 3; ++k) w[k] = (a[k] == 0 && b[k] == 0) ? 0.0 : (1 - t) * a[k] + t * b[k];
  const auto c = polyline_check::corners(m, f);
  int zeros = 0, zero = -1, one = -1;
  for(int k = 0; k < 3; ++k) {
    if(w[k] == 0) { ++zeros; zero = k; } else one = k;
  }
  if(zeros >= 2) return Surface_point::vertex(c[one]);
  if(zeros == 1) {
    const int i = (zero + 1) % 3, j = (zero + 2) % 3;
    return Surface_point::edge(c[i], c[j], w[j] / (w[i] + w[j]));
  }
  return Surface_point::face(f, w[1], w[2]);
}

/// Extends `loc` to every vertex of the refined mesh of `M`, replaying its split history
/// (parents of each split vertex; the split parameter from the positions).
inline void locate_refined_vertices(const Layout_embedding& M, std::vector<Surface_point>& loc) {
  const Halfedge_mesh& T = M.original_target();
  const Halfedge_mesh& R = M.mesh();
  const int n0 = R.original_vertices;
  for(int v = static_cast<int>(loc.size()); v < R.number_of_vertices(); ++v) {
    if(v < n0) { loc.push_back(Surface_point::vertex(v)); continue; }
    const int pa = R.parent_a[v - n0], pb = R.parent_b[v - n0];
    const Vec3 d = layout::vsub(R.point[pb], R.point[pa]);
    const double dd = layout::vdot(d, d);
    double t = dd > 0 ? layout::vdot(layout::vsub(R.point[v], R.point[pa]), d) / dd : 0.5;
    t = std::min(std::max(t, 1e-300), 1 - 1e-16);
    loc.push_back(interpolate(T, loc[pa], loc[pb], t));
  }
}

/// A node of a retraced path: a vertex of the refined mesh, or the point (1 - t) p(u) + t p(v)
/// of the edge (u, v).
struct Trace_node {
  int vertex = -1;
  int u = -1, v = -1;
  double t = 0;
};

/// The disk made of the patches of the two layout faces incident to a layout edge.
struct Edge_disk {
  std::vector<int> faces;
  std::vector<char> in_disk;        // per refined face
  std::vector<int> corners;         // landmarks on the disk boundary, counterclockwise, from the source landmark
  std::vector<double> sides;        // length of the boundary path from each corner to the next
  int target_corner = 0;            // position of the target landmark in `corners`
};

/// The convex polygon inscribed in the unit circle whose vertex k sits at the angle
/// proportional to the boundary length before corner k: sides are as long, relatively, as
/// the paths they stand for, so long and short patches are not squeezed alike.
inline std::vector<Uv> arc_length_polygon(const std::vector<double>& sides) {
  double total = 0;
  for(double s : sides) total += s;
  std::vector<Uv> poly;
  double acc = 0;
  for(double s : sides) {
    const double a = 2 * M_PI * acc / total;
    poly.push_back({{std::cos(a), std::sin(a)}});
    acc += s;
  }
  return poly;
}

inline bool edge_disk(const Layout_embedding& M, int e, Edge_disk& D, std::string& why) {
  const Halfedge_mesh& L = M.layout().mesh;
  const int fl = L.face[2 * e], fr = L.face[2 * e + 1];
  if(fl < 0 || fr < 0) { why = "layout edge " + std::to_string(e) + " is on the layout boundary"; return false; }
  if(fl == fr) { why = "layout edge " + std::to_string(e) + " has the same layout face on both sides"; return false; }
  D.faces = M.face_patch(fl);
  const std::vector<int> right = M.face_patch(fr);
  D.faces.insert(D.faces.end(), right.begin(), right.end());
  std::sort(D.faces.begin(), D.faces.end());
  D.in_disk.assign(M.mesh().number_of_faces(), 0);
  for(int f : D.faces) D.in_disk[f] = 1;
  // Boundary corners: around fr from the source landmark, then around fl from the target one.
  D.corners.clear();
  D.sides.clear();
  for(int h = L.next[2 * e + 1]; h != 2 * e + 1; h = L.next[h]) {
    D.corners.push_back(M.landmark(L.from(h)));
    D.sides.push_back(M.path_length(h >> 1));
  }
  D.target_corner = static_cast<int>(D.corners.size());
  for(int h = L.next[2 * e]; h != 2 * e; h = L.next[h]) {
    D.corners.push_back(M.landmark(L.from(h)));
    D.sides.push_back(M.path_length(h >> 1));
  }
  std::vector<int> sorted = D.corners;
  std::sort(sorted.begin(), sorted.end());
  if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    why = "the two faces of layout edge " + std::to_string(e) + " share a corner besides its ends (no simple disk)";
    return false;
  }
  return true;
}

/// Parametrizes the disk: onto the convex polygon with one vertex per landmark corner inscribed
/// in the unit circle by boundary arc length, else the regular one, and if neither is injective
/// (exact test), onto the circle with every boundary vertex a corner placed by arc length.
/// Returns false if none is injective.
inline bool parametrize_edge_disk(const Layout_embedding& M, const Edge_disk& D, Parametrization_weights w,
                                  Patch_parametrization& P, std::string& why) {
  const Halfedge_mesh& R = M.mesh();
  std::vector<std::array<int, 3>> tris;
  for(int f : D.faces) {
    const int h = R.face_he[f];
    tris.push_back({{R.from(h), R.to[h], R.to[R.next[h]]}});
  }
  Parametrization_options opt;
  opt.weights = w;
  try {
    // First the polygon with sides proportional to the boundary paths, then the regular one
    // (arc length was slightly better in the measurements of the manual page).
    for(const std::vector<Uv>& polygon : {arc_length_polygon(D.sides), regular_polygon(static_cast<int>(D.corners.size()))}) {
      try {
        P = parametrize_disk(R.point, tris, D.faces, D.corners, polygon, opt);
        if(P.is_injective()) return true;
      } catch(const Invalid_input&) {
        // e.g. a polygon that is not strictly convex in floating point: try the next one
      }
    }
    // Every boundary vertex a corner on the unit circle, by arc length from the source landmark.
    std::vector<int> corners;
    std::vector<Uv> circle;
    double total = 0;
    const std::size_t nb = P.boundary.size();
    std::vector<double> acc;
    for(std::size_t k = 0; k < nb; ++k) {
      acc.push_back(total);
      total += layout::vdist(R.point[P.vertices[P.boundary[k]]], R.point[P.vertices[P.boundary[(k + 1) % nb]]]);
    }
    for(std::size_t k = 0; k < nb; ++k) {
      corners.push_back(P.vertices[P.boundary[k]]);
      const double a = 2 * M_PI * acc[k] / total;
      circle.push_back({{std::cos(a), std::sin(a)}});
    }
    P = parametrize_disk(R.point, tris, D.faces, corners, circle, opt);
    if(P.is_injective()) return true;
    why = "parametrization not injective (" + std::to_string(P.inverted_faces) + " inverted, " +
          std::to_string(P.degenerate_faces) + " degenerate triangles, exact test)";
  } catch(const Error& err) {
    why = err.what();
  }
  return false;
}

/// Traces the straight segment from the parameter point of landmark `a` to that of `b` through
/// the triangles of the disk (thesis 4.3.4, Fig. 4.7c): every vertex is classified exactly as
/// left of, on or right of the line; the segment enters a triangle at a vertex or an edge with
/// ends on opposite sides and leaves it at the next such element. The crossing parameters are
/// computed in doubles and clamped to [tau, 1 - tau] so no split lands on an existing vertex;
/// the combinatorial sequence is the exact one.
inline bool trace_segment(const Halfedge_mesh& R, const Edge_disk& D, const Patch_parametrization& P, int a, int b,
                          double tau, std::vector<Trace_node>& nodes, std::string& why) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const Uv ua = P.uv_of(a), ub = P.uv_of(b);
  const K::Point_2 A(ua[0], ua[1]), B(ub[0], ub[1]);
  std::vector<char> boundary(P.number_of_vertices(), 0);
  for(int l : P.boundary) boundary[l] = 1;
  auto side = [&](int v) {
    const Uv& q = P.uv_of(v);
    return static_cast<int>(CGAL::orientation(A, B, K::Point_2(q[0], q[1])));
  };
  auto area = [&](int v) {
    const Uv& q = P.uv_of(v);
    return (ub[0] - ua[0]) * (q[1] - ua[1]) - (ub[1] - ua[1]) * (q[0] - ua[0]);
  };
  auto crossing = [&](int h) {
    const int x = R.from(h), y = R.to[h];
    const double ax = area(x), ay = area(y);
    double t = ax / (ax - ay);
    if(!std::isfinite(t)) t = 0.5;  // both areas rounded to zero: the exact signs still differ
    t = std::min(std::max(t, tau), 1 - tau);
    Trace_node n;
    n.u = x; n.v = y; n.t = t;
    return n;
  };
  nodes.clear();
  Trace_node start;
  start.vertex = a;
  nodes.push_back(start);
  int current = a;     // current vertex, or -1 when at an edge crossing
  int crossed = -1;    // halfedge crossed, in the face the segment leaves
  const std::size_t limit = 2 * D.faces.size() + 8;
  while(nodes.size() < limit) {
    int next_vertex = -1;
    if(current >= 0) {
      // The triangle (current, x, y) of the disk with x on the right (or on the line, ahead)
      // and y on the left (or on the line, ahead).
      const int h0 = R.vertex_out[current];
      int h = h0, found = -1;
      do {
        if(R.face[h] >= 0 && D.in_disk[R.face[h]]) {
          const int sx = side(R.to[h]), sy = side(R.to[R.next[h]]);
          if(sx <= 0 && sy >= 0 && !(sx == 0 && sy == 0)) { found = h; break; }
        }
        h = R.ccw(h);
      } while(h != h0);
      if(found < 0) { why = "trace: no triangle ahead at vertex " + std::to_string(current); return false; }
      const int x = R.to[found], y = R.to[R.next[found]];
      if(side(x) == 0) next_vertex = x;
      else if(side(y) == 0) next_vertex = y;
      else { crossed = R.next[found]; nodes.push_back(crossing(crossed)); current = -1; continue; }
    } else {
      const int o = crossed ^ 1;
      if(R.face[o] < 0 || !D.in_disk[R.face[o]]) { why = "trace: left the disk"; return false; }
      const int z = R.to[R.next[o]];
      const int sz = side(z);
      if(sz == 0) next_vertex = z;
      else {
        // o runs y -> x; cross the edge of the triangle whose ends have opposite sides.
        crossed = (sz == side(R.from(o))) ? R.next[o] : R.prev[o];
        nodes.push_back(crossing(crossed));
        continue;
      }
    }
    Trace_node n;
    n.vertex = next_vertex;
    nodes.push_back(n);
    if(next_vertex == b) return true;
    if(boundary[P.local_index(next_vertex)]) { why = "trace: touches the disk boundary at vertex " + std::to_string(next_vertex); return false; }
    current = next_vertex;
  }
  why = "trace: too many steps";
  return false;
}

inline Vec3 node_point(const Halfedge_mesh& R, const Trace_node& n) {
  if(n.vertex >= 0) return R.point[n.vertex];
  return layout::vadd(layout::vscale(R.point[n.u], 1 - n.t), layout::vscale(R.point[n.v], n.t));
}

inline double polyline_length(const Halfedge_mesh& R, const std::vector<Trace_node>& nodes) {
  double len = 0;
  for(std::size_t k = 0; k + 1 < nodes.size(); ++k) len += layout::vdist(node_point(R, nodes[k]), node_point(R, nodes[k + 1]));
  return len;
}

/// Pulls the traced polyline taut inside its strip of triangles: each crossing moves along its
/// edge to the point minimizing the length to its two neighbours (unfold the two segments into
/// a plane), clamped to [tau, 1 - tau]; Gauss-Seidel sweeps. Each move shortens the polyline or
/// keeps it, and the crossed edges (hence validity) do not change.
inline void pull_taut(const Halfedge_mesh& R, std::vector<Trace_node>& nodes, int sweeps, double tau) {
  using namespace layout;
  for(int s = 0; s < sweeps; ++s) {
    double moved = 0;
    for(std::size_t k = 1; k + 1 < nodes.size(); ++k) {
      Trace_node& n = nodes[k];
      if(n.vertex >= 0) continue;
      const Vec3 A = R.point[n.u], D = vsub(R.point[n.v], A);
      const double dd = vdot(D, D);
      if(!(dd > 0)) continue;
      auto project = [&](const Vec3& q, double& along, double& dist) {
        along = vdot(vsub(q, A), D) / dd;
        dist = vnorm(vsub(vsub(q, A), vscale(D, along)));
      };
      double s1, h1, s2, h2;
      project(node_point(R, nodes[k - 1]), s1, h1);
      project(node_point(R, nodes[k + 1]), s2, h2);
      const double t = (h1 + h2 > 0) ? s1 + (s2 - s1) * h1 / (h1 + h2) : 0.5 * (s1 + s2);
      const double c = std::min(std::max(t, tau), 1 - tau);
      moved = std::max(moved, std::abs(c - n.t));
      n.t = c;
    }
    if(moved < 1e-12) break;
  }
}

/// Inserts the traced path of `e` into `M` (whose path of `e` was removed): splits the crossed
/// edges in path order at the traced positions, then inserts the vertex sequence.
inline void insert_traced_path(Layout_embedding& M, int e, const std::vector<Trace_node>& nodes) {
  std::vector<int> verts;
  for(const Trace_node& n : nodes) verts.push_back(n.vertex >= 0 ? n.vertex : M.split_target_edge_at(n.u, n.v, n.t));
  M.insert_path(e, verts);
}

inline double total_length(const Layout_embedding& M) {
  double s = 0;
  for(int e = 0; e < M.number_of_layout_edges(); ++e) s += M.path_length(e);
  return s;
}

} // namespace smoothing
} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// The paths of `M` as polylines on its unrefined target (`M.original_target()`), given the
/// location of every refined vertex (`Smoothing_result::locations`).
/// \param M an embedding
/// \param locations location of each vertex of `M.mesh()` on the unrefined target
/// \return one polyline per layout edge (empty if not embedded)
/// Complexity: O(total path size).
inline std::vector<std::vector<Surface_point>> embedding_polylines(const Layout_embedding& M,
                                                                   const std::vector<Surface_point>& locations) {
  std::vector<std::vector<Surface_point>> out(M.number_of_layout_edges());
  for(int e = 0; e < M.number_of_layout_edges(); ++e)
    for(int v : M.path(e)) out[e].push_back(locations.at(static_cast<std::size_t>(v)));
  return out;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Location of every vertex of the refined mesh of `M` on its unrefined target, from the split
/// history (the split parameter is recovered from the positions).
/// \param M an embedding
/// \return one surface point per vertex of `M.mesh()`
/// Complexity: O(number of refined vertices x vertex degree).
inline std::vector<Surface_point> refined_vertex_locations(const Layout_embedding& M) {
  std::vector<Surface_point> loc;
  internal::smoothing::locate_refined_vertices(M, loc);
  return loc;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Validates a smoothed embedding twice: its refined discrete embedding with
/// `validate_embedding()` (simple disjoint paths, rotation system, disk patches) and its
/// polylines on the unrefined target with `validate_polylines()` (exact 2D orientation
/// predicates in each face). The verdict is valid only if both are; messages of both.
/// \param r the result of `smooth_embedding()`
/// \return the combined verdict
/// Complexity: that of the two validators.
inline Embedding_validation validate_smoothed_embedding(const Smoothing_result& r) {
  Embedding_validation v = validate_embedding(r.embedding);
  const Embedding_validation p =
      validate_polylines(r.embedding.original_target(), r.embedding.layout(), r.embedding.landmarks(), r.polylines);
  for(const auto& s : p.errors) v.fail("polylines: " + s);
  v.complete = v.complete && p.complete;
  return v;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Smooths the paths of a complete layout embedding after [PSS01] (thesis 4.3.4, Fig. 4.7c).
///
/// For each round and each layout edge `e` in index order: the patches of the two layout faces
/// of `e` form a disk with the landmarks of `e` on its boundary (chords of the patches are first
/// split, `split_patch_chords()`); the disk is parametrized onto a convex polygon with one
/// vertex per boundary landmark, inscribed in the unit circle at angles proportional to the
/// boundary length (fallbacks: the regular polygon, then the circle with every boundary vertex
/// a corner),
/// with injectivity checked exactly; the straight segment between the two landmarks is traced
/// through the parameter triangles with exact orientation predicates and mapped back to the
/// surface as a polyline through faces, crossing edges at arbitrary positions. Optionally the
/// polyline is then pulled taut inside its strip of triangles (`number_of_relaxation_steps`
/// sweeps; each sweep only shortens it). The polyline is inserted by splitting the crossed
/// edges (`Layout_embedding::split_target_edge_at()`), so the result is again a discrete
/// embedding. It replaces the old path only if `validate_embedding()` accepts the result and
/// its length is at most (1 + `length_tolerance`) times the length of `e` in the input.
///
/// Guarantee: the result is valid (checked after every replacement), every path is at most
/// (1 + tolerance) times as long as in the input, hence so is the total; with tolerance 0
/// (default) no path and not the total ever gets longer. Edges whose faces do not form a
/// simple disk (a layout edge with the same face on both sides, two faces sharing another
/// corner, a target of genus > 0 whose patches are not disks) are left as they are.
///
/// \tparam NamedParameters a sequence of named parameters (CGAL's or the package's)
/// \param M a complete embedding (not modified)
/// \param np optional named parameters among those below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{the number of rounds (`CGAL::parameters::number_of_iterations()`); a round that replaces no path ends the smoothing early}
///     \cgalParamType{`int`}
///     \cgalParamDefault{3}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_relaxation_steps}
///     \cgalParamDescription{taut sweeps per retraced path (`CGAL::parameters::number_of_relaxation_steps()`)}
///     \cgalParamType{`int`}
///     \cgalParamDefault{0 (the plain straight line of [PSS01])}
///   \cgalParamNEnd
///   \cgalParamNBegin{length_tolerance}
///     \cgalParamDescription{the relative length a path may gain}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{parametrization_weights}
///     \cgalParamDescription{the weights of the patch parametrizations}
///     \cgalParamType{`Parametrization_weights`}
///     \cgalParamDefault{`Parametrization_weights::mean_value`}
///   \cgalParamNEnd
///   \cgalParamNBegin{progress}
///     \cgalParamDescription{whether per-round lengths are printed on stderr}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return the smoothed embedding, its polylines on the unrefined target, per-round lengths
/// \pre `M.is_complete()`; throws `Invalid_input` otherwise.
/// Complexity: per round and edge, one sparse LU solve on the two patches and one validation
/// of the whole refined mesh.
template <class NamedParameters = parameters::Default_named_parameters>
Smoothing_result smooth_embedding(const Layout_embedding& M,
                                  const NamedParameters& np = parameters::default_values()) {
  using namespace internal::smoothing;
  if(!M.is_complete()) throw Invalid_input("smooth_embedding: the embedding is not complete (" +
                                           std::to_string(M.number_of_embedded_edges()) + " of " +
                                           std::to_string(M.number_of_layout_edges()) + " edges embedded)");
  const int rounds = internal::parameter_or(np, CGAL::internal_np::number_of_iterations, 3);
  const int sweeps = internal::parameter_or(np, CGAL::internal_np::number_of_relaxation_steps, 0);
  const double tolerance = internal::parameter_or(np, internal_np::length_tolerance, 0.0);
  const Parametrization_weights weights =
      internal::parameter_or(np, internal_np::parametrization_weights, Parametrization_weights::mean_value);
  const bool progress = internal::parameter_or(np, internal_np::progress, false);
  if(rounds < 0) throw Invalid_input("smooth_embedding: number_of_iterations " + std::to_string(rounds) + " is negative");
  if(!(tolerance >= 0)) throw Invalid_input("smooth_embedding: length_tolerance must be non-negative");
  // Crossing parameters stay this far (relative to the edge) from its ends, so no split
  // creates an exactly degenerate triangle.
  const double tau = 1e-4;

  Smoothing_result r;
  r.length_tolerance = tolerance;
  r.embedding = M;
  Layout_embedding& cur = r.embedding;
  const int ne = M.number_of_layout_edges();
  for(int e = 0; e < ne; ++e) r.input_lengths.push_back(M.path_length(e));
  r.round_lengths.push_back(total_length(M));
  auto note = [&](const std::string& s) {
    if(r.notes.size() < 20 && std::find(r.notes.begin(), r.notes.end(), s) == r.notes.end()) r.notes.push_back(s);
  };
  for(int round = 0; round < rounds; ++round) {
    Smoothing_round st;
    st.length_before = total_length(cur);
    for(int e = 0; e < ne; ++e) {
      split_patch_chords(cur);
      Edge_disk D;
      Patch_parametrization P;
      std::vector<Trace_node> nodes;
      std::string why;
      const int a = M.landmark(M.layout().edge_source(e)), b = M.landmark(M.layout().edge_target(e));
      if(!edge_disk(cur, e, D, why) || !parametrize_edge_disk(cur, D, weights, P, why) ||
         !trace_segment(cur.mesh(), D, P, a, b, tau, nodes, why)) {
        ++st.skipped;
        note("edge " + std::to_string(e) + ": " + why);
        continue;
      }
      pull_taut(cur.mesh(), nodes, sweeps, tau);
      const double bound = (1 + tolerance) * r.input_lengths[e];
      if(polyline_length(cur.mesh(), nodes) > bound) { ++st.rejected_longer; continue; }
      Layout_embedding candidate = cur;
      try {
        candidate.remove_path(e);
        insert_traced_path(candidate, e, nodes);
      } catch(const Error& err) {
        ++st.rejected_invalid;
        note("edge " + std::to_string(e) + ": insertion refused: " + err.what());
        continue;
      }
      if(candidate.path_length(e) > bound) { ++st.rejected_longer; continue; }
      const Embedding_validation v = validate_embedding(candidate);
      if(!v.valid || !v.complete) {
        ++st.rejected_invalid;
        note("edge " + std::to_string(e) + ": validator: " + (v.errors.empty() ? std::string("incomplete") : v.errors.front()));
        continue;
      }
      cur = std::move(candidate);
      ++st.accepted;
    }
    st.length_after = total_length(cur);
    r.rounds.push_back(st);
    r.round_lengths.push_back(st.length_after);
    if(progress)
      std::cerr << "smooth_embedding: round " << round + 1 << ": length " << st.length_before << " -> " << st.length_after
                << " (" << st.accepted << " retraced, " << st.rejected_longer << " longer, " << st.rejected_invalid
                << " invalid, " << st.skipped << " skipped)" << std::endl;
    if(st.accepted == 0) break;
  }
  locate_refined_vertices(cur, r.locations);
  r.polylines = embedding_polylines(cur, r.locations);
  return r;
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_SMOOTH_EMBEDDING_H
