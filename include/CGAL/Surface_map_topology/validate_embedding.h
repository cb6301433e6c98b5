// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Independent validator of layout embeddings (thesis 4.3.1): it re-derives every property
// from the refined mesh connectivity, the landmarks and the vertex sequences of the paths,
// without using any bookkeeping of the embedder (blocked flags, stored sectors, costs).
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_VALIDATE_EMBEDDING_H
#define CGAL_SURFACE_MAP_TOPOLOGY_VALIDATE_EMBEDDING_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Intersections_2/Segment_2_Segment_2.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// Verdict of `validate_embedding()`: `valid` and the list of violations found (each naming
/// the layout element and the target element concerned).
struct Embedding_validation {
  /// Whether no violation was found.
  bool valid = true;
  bool complete = false;        ///< every layout edge has a path
  int patches_checked = 0;      ///< layout faces verified to map to disk patches
  /// For a complete embedding into a target with boundary: per boundary loop (ordered by
  /// smallest boundary halfedge of the refined mesh; loop 0 of a disk is its only loop), the
  /// layout face that contains the loop's virtual cap, or -1 if that could not be decided.
  /// Empty for closed targets and for incomplete or invalid embeddings.
  std::vector<int> boundary_faces;
  /// The violations, each naming the elements concerned (at most 50 are kept).
  std::vector<std::string> errors;
  /// Records a violation: clears `valid` and keeps the message (the first 50 only).
  /// \param s the message
  void fail(const std::string& s) {
    valid = false;
    if(errors.size() < 50) errors.push_back(s);
  }
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Checks an embedding given as raw data: `mesh` (refined triangle mesh), the layout, the
/// landmark of each layout vertex, and for each layout edge the target vertices of its path
/// (empty if not embedded). Checks, for embedded edges: a simple path along mesh edges between
/// the right landmarks; no two paths share a vertex or an edge except common landmarks; no
/// path passes through a landmark; at each landmark the counterclockwise order of the paths
/// equals the layout's rotation system (restricted to the embedded edges). For complete
/// embeddings: the paths cut the target into exactly one region per layout face, each an open
/// disk (Euler characteristic V - E + F = 1 of the open cell) lying to the left of all boundary
/// paths of its face. The refined triangles are checked to be non-degenerate with exact
/// predicates (Epick), so the combinatorial verdict corresponds to a geometric one.
/// A target with boundary is validated as if every boundary loop were capped by a disk (a
/// virtual apex joined to the loop's vertices, thesis 4.1): the cap belongs to the region of
/// the faces across its unembedded boundary edges, so the layout face around a hole is checked
/// to be a disk of the capped target, and `boundary_faces` reports which face holds each loop.
/// Paths are vertex sequences of the refined mesh, which has no cap: a step between two
/// boundary vertices that are not adjacent (a jump across the hole) is rejected.
/// \param mesh the refined target
/// \param layout the layout
/// \param landmarks the target vertex of every layout vertex
/// \param paths per layout edge, the target vertices of its path (empty if not embedded)
/// \return the verdict. Complexity: O(size of the refined mesh + total path length).
inline Embedding_validation validate_embedding(const internal::layout::Halfedge_mesh& mesh,
                                               const internal::layout::Layout_data& layout,
                                               const std::vector<int>& landmarks,
                                               const std::vector<std::vector<int>>& paths) {
  using Mesh = internal::layout::Halfedge_mesh;
  Embedding_validation r;
  const int nv = mesh.number_of_vertices();
  const int ne = layout.number_of_edges();
  const Mesh& L = layout.mesh;
  if(static_cast<int>(landmarks.size()) != layout.number_of_vertices()) { r.fail("landmark count differs from layout vertex count"); return r; }
  if(static_cast<int>(paths.size()) != ne) { r.fail("path count differs from layout edge count"); return r; }
  // Mesh sanity: consistent halfedge pairs and triangle faces.
  for(int h = 0; h < mesh.number_of_halfedges(); ++h) {
    if(mesh.prev[mesh.next[h]] != h || mesh.to[mesh.prev[h]] != mesh.from(h)) { r.fail("refined mesh: inconsistent halfedge " + std::to_string(h)); return r; }
  }
  {
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    for(int f = 0; f < mesh.number_of_faces(); ++f) {
      const int h = mesh.face_he[f];
      if(mesh.next[mesh.next[mesh.next[h]]] != h) { r.fail("refined mesh: face " + std::to_string(f) + " is not a triangle"); continue; }
      auto P = [&](int v) { return K::Point_3(mesh.point[v][0], mesh.point[v][1], mesh.point[v][2]); };
      if(CGAL::collinear(P(mesh.from(h)), P(mesh.to[h]), P(mesh.to[mesh.next[h]])))
        r.fail("refined mesh: face " + std::to_string(f) + " is degenerate (exact test)");
    }
  }
  std::vector<int> is_landmark(nv, -1);
  for(int i = 0; i < static_cast<int>(landmarks.size()); ++i) {
    if(landmarks[i] < 0 || landmarks[i] >= nv) { r.fail("landmark " + std::to_string(i) + " out of range"); return r; }
    if(is_landmark[landmarks[i]] >= 0) r.fail("landmarks " + std::to_string(is_landmark[landmarks[i]]) + " and " + std::to_string(i) + " coincide");
    is_landmark[landmarks[i]] = i;
  }
  std::vector<int> vertex_user(nv, -1), edge_user(mesh.number_of_edges(), -1);
  // mesh halfedge leaving a landmark -> layout halfedge
  std::vector<std::pair<int, int>> leaving;
  int embedded = 0;
  for(int e = 0; e < ne; ++e) {
    const auto& p = paths[e];
    if(p.empty()) continue;
    ++embedded;
    const std::string who = "layout edge " + std::to_string(e);
    if(p.size() < 2) { r.fail(who + ": path has a single vertex"); continue; }
    if(p.front() != landmarks[layout.edge_source(e)] || p.back() != landmarks[layout.edge_target(e)]) {
      r.fail(who + ": path does not join the landmarks of layout vertices " + std::to_string(layout.edge_source(e)) +
             " and " + std::to_string(layout.edge_target(e)));
      continue;
    }
    bool ok = true;
    std::vector<int> hes;
    for(std::size_t k = 0; k + 1 < p.size(); ++k) {
      if(p[k] < 0 || p[k] >= nv || p[k + 1] < 0 || p[k + 1] >= nv) { ok = false; break; }
      const int h = mesh.find_halfedge(p[k], p[k + 1]);
      if(h < 0) {
        const bool across = mesh.face[mesh.vertex_out[p[k]]] < 0 && mesh.face[mesh.vertex_out[p[k + 1]]] < 0;
        r.fail(who + ": vertices " + std::to_string(p[k]) + " and " + std::to_string(p[k + 1]) + " are not adjacent" +
               (across ? " (both on the target boundary: the step would cross the hole, outside the target)" : ""));
        ok = false;
        break;
      }
      hes.push_back(h);
    }
    if(!ok) continue;
    for(std::size_t k = 1; k + 1 < p.size(); ++k) {
      const int v = p[k];
      if(is_landmark[v] >= 0) r.fail(who + ": passes through landmark of layout vertex " + std::to_string(is_landmark[v]));
      else if(vertex_user[v] >= 0)
        r.fail(who + ": shares target vertex " + std::to_string(v) + (vertex_user[v] == e ? " with itself" : " with layout edge " + std::to_string(vertex_user[v])));
      else vertex_user[v] = e;
    }
    for(int h : hes) {
      const int ed = Mesh::edge(h);
      if(edge_user[ed] >= 0) r.fail(who + ": shares target edge " + std::to_string(ed) + " with layout edge " + std::to_string(edge_user[ed]));
      else edge_user[ed] = e;
    }
    leaving.push_back({hes.front(), 2 * e});
    leaving.push_back({Mesh::opposite(hes.back()), 2 * e + 1});
  }
  r.complete = (embedded == ne);
  if(!r.valid) return r;
  // Cyclic order at each landmark (thesis 4.3.1, third condition).
  std::vector<int> layout_of_halfedge(mesh.number_of_halfedges(), -1);
  std::vector<char> lh_embedded(L.number_of_halfedges(), 0);
  for(const auto& pr : leaving) { layout_of_halfedge[pr.first] = pr.second; lh_embedded[pr.second] = 1; }
  for(int v = 0; v < layout.number_of_vertices(); ++v) {
    std::vector<int> expected, found;
    const int l0 = L.vertex_out[v];
    int lh = l0;
    do { if(lh_embedded[lh]) expected.push_back(lh); lh = L.ccw(lh); } while(lh != l0);
    const int w = landmarks[v];
    const int h0 = mesh.vertex_out[w];
    int h = h0;
    do { if(layout_of_halfedge[h] >= 0) found.push_back(layout_of_halfedge[h]); h = mesh.ccw(h); } while(h != h0);
    bool same = expected.size() == found.size();
    if(same && !expected.empty()) {
      auto it = std::find(found.begin(), found.end(), expected.front());
      if(it == found.end()) same = false;
      else {
        std::rotate(found.begin(), it, found.end());
        same = (found == expected);
      }
    }
    if(!same) r.fail("cyclic order of paths at the landmark of layout vertex " + std::to_string(v) + " (target vertex " +
                     std::to_string(w) + ") differs from the layout's rotation system");
  }
  if(!r.valid || !r.complete) return r;
  // Regions: flood fill across non-path edges, then one open disk per layout face. Region
  // nodes are the faces and one virtual cap per boundary loop (node nf + k), joined to the
  // faces across the loop's unembedded boundary edges.
  const int nf = mesh.number_of_faces();
  const std::vector<std::vector<int>> loops = internal::layout::boundary_loop_halfedges(mesh);
  std::vector<int> loop_of(mesh.number_of_halfedges(), -1);
  for(int k = 0; k < static_cast<int>(loops.size()); ++k)
    for(int h : loops[k]) loop_of[h] = k;
  const int nn = nf + static_cast<int>(loops.size());
  std::vector<int> comp(nn, -1);
  int ncomp = 0;
  auto visit_neighbors = [&](int node, auto&& visit) {
    if(node >= nf) {
      for(int h : loops[node - nf])
        if(edge_user[Mesh::edge(h)] < 0) visit(mesh.face[h ^ 1]);
      return;
    }
    int h = mesh.face_he[node];
    do {
      if(edge_user[Mesh::edge(h)] < 0) visit(mesh.face[h ^ 1] >= 0 ? mesh.face[h ^ 1] : nf + loop_of[h ^ 1]);
      h = mesh.next[h];
    } while(h != mesh.face_he[node]);
  };
  for(int n0 = 0; n0 < nn; ++n0) {
    if(comp[n0] >= 0) continue;
    std::vector<int> stack{n0};
    comp[n0] = ncomp;
    while(!stack.empty()) {
      const int n = stack.back();
      stack.pop_back();
      visit_neighbors(n, [&](int o) { if(comp[o] < 0) { comp[o] = ncomp; stack.push_back(o); } });
    }
    ++ncomp;
  }
  // Euler characteristic of each open region of the capped target; a cap adds its apex and as
  // many faces as edges to the apex (+1), its boundary edges count as interior edges.
  std::vector<long long> chi(ncomp, 0);
  for(int n = 0; n < nn; ++n) ++chi[comp[n]];
  for(int ed = 0; ed < mesh.number_of_edges(); ++ed) {
    if(edge_user[ed] >= 0) continue;
    const int f = mesh.face[2 * ed] >= 0 ? mesh.face[2 * ed] : mesh.face[2 * ed + 1];
    --chi[comp[f]];
  }
  for(int v = 0; v < nv; ++v) {
    if(vertex_user[v] >= 0 || is_landmark[v] >= 0) continue;
    const int h = mesh.vertex_out[v];
    const int f = mesh.face[h] >= 0 ? mesh.face[h] : mesh.face[mesh.ccw(h)];
    ++chi[comp[f]];
  }
  std::vector<int> owner(ncomp, -1);
  const int nlf = layout.number_of_faces();
  for(int lf = 0; lf < nlf; ++lf) {
    int c = -2;
    const int l0 = L.face_he[lf];
    int lh = l0;
    do {
      const int e = lh >> 1;
      std::vector<int> p = paths[e];
      if(lh & 1) std::reverse(p.begin(), p.end());
      for(std::size_t k = 0; k + 1 < p.size(); ++k) {
        const int h = mesh.find_halfedge(p[k], p[k + 1]);
        const int cf = comp[mesh.face[h] >= 0 ? mesh.face[h] : nf + loop_of[h]];
        if(c == -2) c = cf;
        else if(c != cf) { c = -3; break; }
      }
      if(c == -3) break;
      lh = L.next[lh];
    } while(lh != l0);
    const std::string who = "layout face " + std::to_string(lf);
    if(c < 0) { r.fail(who + ": its boundary paths do not bound a single region on their left"); continue; }
    if(owner[c] >= 0) { r.fail(who + " and layout face " + std::to_string(owner[c]) + " map to the same region"); continue; }
    owner[c] = lf;
    if(chi[c] != 1) { r.fail(who + ": patch is not a disk (Euler characteristic " + std::to_string(chi[c]) + ")"); continue; }
    ++r.patches_checked;
  }
  const int expected_regions = nlf + layout.boundary_loops;
  if(ncomp != expected_regions)
    r.fail("the paths cut the target into " + std::to_string(ncomp) + " regions, the layout has " + std::to_string(expected_regions));
  if(r.valid)
    for(int k = 0; k < static_cast<int>(loops.size()); ++k) r.boundary_faces.push_back(owner[comp[nf + k]]);
  return r;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Validates `M` from its refined mesh, landmarks and vertex paths only.
/// \param M the embedding
/// \return the verdict (see the other overload)
/// Complexity: as the other overload.
inline Embedding_validation validate_embedding(const Layout_embedding& M) {
  return validate_embedding(M.mesh(), M.layout(), M.landmarks(), M.paths());
}

/// \ingroup PkgSurfaceMapTopologyRef
/// A point of a triangle mesh surface: a vertex, a point of an edge or a point inside a face.
/// Smoothed paths (thesis 4.3.4, Fig. 4.7c) are polylines of such points on the unrefined
/// target, so that their crossings can be decided exactly in each face (see
/// `validate_polylines()`).
struct Surface_point {
  /// Where the point lies.
  enum Type {
    ON_VERTEX, ///< the vertex `a`
    ON_EDGE,   ///< the point (1 - s) p(a) + s p(b) of the edge between vertices a < b, 0 < s < 1
    IN_FACE    ///< the point of face `a` with barycentric coordinates (1 - s - r, s, r)
  };
  Type type = ON_VERTEX; ///< where the point lies
  int a = -1;            ///< vertex, first (smaller) edge vertex, or face
  int b = -1;            ///< second edge vertex (ON_EDGE only)
  double s = 0;          ///< edge parameter, or barycentric coordinate of face corner 1
  double r = 0;          ///< barycentric coordinate of face corner 2 (IN_FACE only)

  /// The vertex `v`.
  /// \param v a vertex index
  /// \return the point
  static Surface_point vertex(int v) { return Surface_point{ON_VERTEX, v, -1, 0, 0}; }
  /// The point (1 - t) p(u) + t p(v) of the edge between `u` and `v` (stored with a < b).
  /// \param u an edge vertex
  /// \param v the other edge vertex
  /// \param t the parameter, 0 < t < 1
  /// \return the point
  static Surface_point edge(int u, int v, double t) {
    return u < v ? Surface_point{ON_EDGE, u, v, t, 0} : Surface_point{ON_EDGE, v, u, 1 - t, 0};
  }
  /// The point of face `f` with barycentric coordinates (1 - b1 - b2, b1, b2); corner 0 of a
  /// face is the source of its first halfedge, corners 1 and 2 follow counterclockwise.
  /// \param f a face index
  /// \param b1 the barycentric coordinate of corner 1
  /// \param b2 the barycentric coordinate of corner 2
  /// \return the point
  static Surface_point face(int f, double b1, double b2) { return Surface_point{IN_FACE, f, -1, b1, b2}; }
  /// Same type, elements and coordinates.
  /// \param o another point
  /// \return whether all fields are equal (exact comparison)
  bool operator==(const Surface_point& o) const { return type == o.type && a == o.a && b == o.b && s == o.s && r == o.r; }
  /// Negation of `operator==`.
  /// \param o another point
  /// \return whether some field differs
  bool operator!=(const Surface_point& o) const { return !(*this == o); }
};

namespace internal {
namespace polyline_check {

using Exact_kernel = CGAL::Simple_cartesian<CGAL::Exact_rational>;
using Exact_point = Exact_kernel::Point_2;
using Exact_segment = Exact_kernel::Segment_2;
using Mesh = layout::Halfedge_mesh;

inline std::array<int, 3> corners(const Mesh& m, int f) {
  const int h = m.face_he[f];
  return {{m.from(h), m.to[h], m.to[m.next[h]]}};
}

/// Faces containing `p` (all faces around a vertex, the two faces of an edge, the face).
inline std::vector<int> faces_of(const Mesh& m, const Surface_point& p) {
  std::vector<int> out;
  if(p.type == Surface_point::IN_FACE) {
    out.push_back(p.a);
  } else if(p.type == Surface_point::ON_EDGE) {
    const int h = m.find_halfedge(p.a, p.b);
    if(h >= 0)
      for(int g : {h, h ^ 1})
        if(m.face[g] >= 0) out.push_back(m.face[g]);
  } else {
    const int h0 = m.vertex_out[p.a];
    int h = h0;
    do {
      if(m.face[h] >= 0) out.push_back(m.face[h]);
      h = m.ccw(h);
    } while(h != h0);
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Exact coordinates of `p` in the frame of face `f`: corner 0 at (0,0), corner 1 at (1,0),
/// corner 2 at (0,1), that is the barycentric coordinates of corners 1 and 2. The edge
/// parameter and the barycentric coordinates are doubles, hence exact rationals; a point on an
/// edge gets the same position in both faces of the edge up to this affine frame change.
inline Exact_point frame_point(const Mesh& m, int f, const Surface_point& p) {
  using FT = Exact_kernel::FT;
  const auto c = corners(m, f);
  auto corner = [](int k) { return k == 1 ? Exact_point(1, 0) : (k == 2 ? Exact_point(0, 1) : Exact_point(0, 0)); };
  auto index = [&](int v) { return static_cast<int>(std::find(c.begin(), c.end(), v) - c.begin()); };
  if(p.type == Surface_point::IN_FACE) return Exact_point(FT(p.s), FT(p.r));
  if(p.type == Surface_point::ON_VERTEX) return corner(index(p.a));
  const Exact_point A = corner(index(p.a)), B = corner(index(p.b));
  const FT t(p.s);
  return Exact_point(A.x() + t * (B.x() - A.x()), A.y() + t * (B.y() - A.y()));
}

/// Checks the point itself: element indices in range and coordinates strictly inside.
inline std::string point_error(const Mesh& m, const Surface_point& p) {
  using FT = Exact_kernel::FT;
  const int nv = m.number_of_vertices();
  switch(p.type) {
    case Surface_point::ON_VERTEX:
      if(p.a < 0 || p.a >= nv) return "vertex " + std::to_string(p.a) + " out of range";
      return {};
    case Surface_point::ON_EDGE:
      if(p.a < 0 || p.b >= nv || p.a >= p.b) return "edge point with vertices (" + std::to_string(p.a) + ", " + std::to_string(p.b) + ") not sorted or out of range";
      if(m.find_halfedge(p.a, p.b) < 0) return "vertices " + std::to_string(p.a) + " and " + std::to_string(p.b) + " are not adjacent";
      if(!(p.s > 0 && p.s < 1)) return "edge parameter " + std::to_string(p.s) + " not in (0, 1)";
      return {};
    case Surface_point::IN_FACE:
      if(p.a < 0 || p.a >= m.number_of_faces()) return "face " + std::to_string(p.a) + " out of range";
      if(!(p.s > 0 && p.r > 0 && FT(1) - FT(p.s) - FT(p.r) > 0)) return "barycentric coordinates not strictly inside face " + std::to_string(p.a);
      return {};
  }
  return "unknown point type";
}

struct Face_segment {
  int path, index;
  Exact_point p, q;
};

inline std::string describe(const Surface_point& p) {
  if(p.type == Surface_point::ON_VERTEX) return "vertex " + std::to_string(p.a);
  if(p.type == Surface_point::ON_EDGE) return "edge (" + std::to_string(p.a) + ", " + std::to_string(p.b) + ") at " + std::to_string(p.s);
  return "face " + std::to_string(p.a);
}

/// Whether the only common point of two intersecting segments is their shared endpoint `x`
/// (the segments are not collinear with overlapping directions from `x`).
inline bool meet_only_at(const Exact_point& x, const Exact_point& y, const Exact_point& z) {
  if(CGAL::orientation(x, y, z) != CGAL::COLLINEAR) return true;
  return (y - x) * (z - x) < 0;  // opposite directions from x: only x in common
}

} // namespace polyline_check
} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Checks smoothed paths given as polylines on the triangle mesh `mesh` (usually the unrefined
/// target; thesis 4.3.4, Fig. 4.7c), with exact predicates: every polyline joins the landmarks
/// of its layout edge, its points are valid surface points (vertices, points strictly inside
/// edges or faces), consecutive points are distinct and lie in a common face, and no interior
/// point is a landmark or a vertex used by another path. Then, in each face, all segments of
/// all polylines inside it (segments along an edge count for both faces of the edge) are
/// expressed in the face's own 2D frame (barycentric coordinates as exact rational points) and
/// tested pairwise with exact orientation predicates: two segments may only meet at a shared
/// endpoint if they are consecutive segments of one path, or if they belong to two paths and
/// meet at a common landmark, and never overlap. Empty polylines are edges not embedded.
/// The combinatorial conditions of a layout embedding (rotation system, disk patches) are those
/// of `validate_embedding()`; `validate_smoothed_embedding()` runs both.
/// \param mesh triangle mesh the points refer to
/// \param layout the layout (only its edge endpoints are used)
/// \param landmarks mesh vertex of each layout vertex
/// \param polylines one polyline per layout edge, from the landmark of its source to that of its target
/// \return the verdict with a message per violation (layout edges, face, points)
/// Complexity: O(sum over faces of k_f^2) for k_f segments in face f, plus O(total points x vertex
///   degree).
inline Embedding_validation validate_polylines(const internal::layout::Halfedge_mesh& mesh,
                                               const internal::layout::Layout_data& layout,
                                               const std::vector<int>& landmarks,
                                               const std::vector<std::vector<Surface_point>>& polylines) {
  using namespace internal::polyline_check;
  Embedding_validation r;
  const int ne = layout.number_of_edges();
  if(static_cast<int>(polylines.size()) != ne) { r.fail("polyline count differs from layout edge count"); return r; }
  if(static_cast<int>(landmarks.size()) != layout.number_of_vertices()) { r.fail("landmark count differs from layout vertex count"); return r; }
  std::vector<int> landmark_of(mesh.number_of_vertices(), -1);
  for(int i = 0; i < static_cast<int>(landmarks.size()); ++i) {
    if(landmarks[i] < 0 || landmarks[i] >= mesh.number_of_vertices()) { r.fail("landmark " + std::to_string(i) + " out of range"); return r; }
    landmark_of[landmarks[i]] = i;
  }
  std::vector<int> vertex_user(mesh.number_of_vertices(), -1);
  std::vector<std::vector<Face_segment>> in_face(mesh.number_of_faces());
  int embedded = 0;
  for(int e = 0; e < ne; ++e) {
    const auto& P = polylines[e];
    if(P.empty()) continue;
    ++embedded;
    const std::string who = "layout edge " + std::to_string(e);
    if(P.size() < 2) { r.fail(who + ": polyline has a single point"); continue; }
    bool ok = true;
    for(std::size_t k = 0; k < P.size() && ok; ++k) {
      const std::string err = point_error(mesh, P[k]);
      if(!err.empty()) { r.fail(who + ": point " + std::to_string(k) + ": " + err); ok = false; }
    }
    if(!ok) continue;
    if(P.front() != Surface_point::vertex(landmarks[layout.edge_source(e)]) ||
       P.back() != Surface_point::vertex(landmarks[layout.edge_target(e)])) {
      r.fail(who + ": polyline does not join the landmarks of layout vertices " + std::to_string(layout.edge_source(e)) +
             " and " + std::to_string(layout.edge_target(e)));
      continue;
    }
    for(std::size_t k = 1; k + 1 < P.size(); ++k) {
      if(P[k].type != Surface_point::ON_VERTEX) continue;
      const int v = P[k].a;
      if(landmark_of[v] >= 0) r.fail(who + ": passes through the landmark of layout vertex " + std::to_string(landmark_of[v]));
      else if(vertex_user[v] >= 0)
        r.fail(who + ": passes through vertex " + std::to_string(v) + (vertex_user[v] == e ? " twice" : " used by layout edge " + std::to_string(vertex_user[v])));
      else vertex_user[v] = e;
    }
    for(std::size_t k = 0; k + 1 < P.size(); ++k) {
      if(P[k] == P[k + 1]) { r.fail(who + ": repeats point " + std::to_string(k) + " (" + describe(P[k]) + ")"); continue; }
      const std::vector<int> fa = faces_of(mesh, P[k]), fb = faces_of(mesh, P[k + 1]);
      std::vector<int> common;
      std::set_intersection(fa.begin(), fa.end(), fb.begin(), fb.end(), std::back_inserter(common));
      if(common.empty()) {
        r.fail(who + ": points " + std::to_string(k) + " (" + describe(P[k]) + ") and " + std::to_string(k + 1) + " (" +
               describe(P[k + 1]) + ") lie in no common face");
        continue;
      }
      for(int f : common)
        in_face[f].push_back({e, static_cast<int>(k), frame_point(mesh, f, P[k]), frame_point(mesh, f, P[k + 1])});
    }
  }
  r.complete = (embedded == ne);
  for(int f = 0; f < mesh.number_of_faces(); ++f) {
    const auto& S = in_face[f];
    for(std::size_t i = 0; i < S.size(); ++i)
      for(std::size_t j = i + 1; j < S.size(); ++j) {
        const Face_segment &x = S[i], &y = S[j];
        if(!CGAL::do_intersect(Exact_segment(x.p, x.q), Exact_segment(y.p, y.q))) continue;
        bool allowed = false;
        if(x.path == y.path) {
          // Consecutive segments of one path share exactly their common point.
          if(y.index == x.index + 1) allowed = meet_only_at(x.q, x.p, y.q);
          else if(x.index == y.index + 1) allowed = meet_only_at(y.q, y.p, x.q);
        } else {
          // Two paths may meet only at a landmark they both end at.
          const auto& X = polylines[x.path];
          const auto& Y = polylines[y.path];
          auto ends_at_landmark = [](const std::vector<Surface_point>& Q, int index, bool first) {
            return first ? index == 0 : index + 2 == static_cast<int>(Q.size());
          };
          for(bool xf : {true, false})
            for(bool yf : {true, false}) {
              if(allowed || !ends_at_landmark(X, x.index, xf) || !ends_at_landmark(Y, y.index, yf)) continue;
              const Surface_point& lx = xf ? X.front() : X.back();
              const Surface_point& ly = yf ? Y.front() : Y.back();
              if(lx != ly) continue;
              const Exact_point& px = xf ? x.p : x.q;
              const Exact_point& ox = xf ? x.q : x.p;
              const Exact_point& oy = yf ? y.q : y.p;
              // Sharing the landmark, the segments meet only there unless they are collinear
              // in the same direction, or the other end of one touches the other segment.
              allowed = CGAL::orientation(px, ox, oy) != CGAL::COLLINEAR || (ox - px) * (oy - px) < 0;
            }
        }
        if(!allowed)
          r.fail(x.path == y.path ? "layout edge " + std::to_string(x.path) + ": polyline segments " + std::to_string(x.index) +
                                        " and " + std::to_string(y.index) + " intersect in face " + std::to_string(f)
                                  : "layout edges " + std::to_string(x.path) + " and " + std::to_string(y.path) +
                                        " cross or touch in face " + std::to_string(f) + " (segments " +
                                        std::to_string(x.index) + " and " + std::to_string(y.index) + ", exact test)");
      }
  }
  return r;
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_VALIDATE_EMBEDDING_H
