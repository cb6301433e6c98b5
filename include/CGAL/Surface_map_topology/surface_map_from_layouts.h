// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Surface map initialization from compatible layout embeddings (thesis 4.5.4): one layout
// embedded into two genus-0 meshes A and B at corresponding landmarks; each pair of
// corresponding patches is parametrized onto the same convex polygon and the two
// parametrizations are composed into a bijective piecewise-linear map A -> B (and B -> A),
// stored as vertex-to-point maps on the ORIGINAL meshes (the `.vtpm` convention).
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_SURFACE_MAP_FROM_LAYOUTS_H
#define CGAL_SURFACE_MAP_TOPOLOGY_SURFACE_MAP_FROM_LAYOUTS_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/branch_and_bound.h>
#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/greedy_embedding.h>
#include <CGAL/Surface_map_topology/patch_parametrization.h>
#include <CGAL/Surface_map_topology/surface_maps.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// How `surface_map_from_layouts()` embeds the layout into each mesh.
struct Layout_embedding_method {
  /// Branch-and-bound (thesis 4.4) when true, else the greedy method below.
  bool branch_and_bound = true;
  /// Greedy method used when `branch_and_bound` is false.
  Greedy_method greedy = Greedy_method::shortest_first;
  /// Settings of the branch-and-bound (time limit, gap, ...).
  Branch_and_bound_settings settings;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Options of `surface_map_from_layouts()`.
struct Surface_map_from_layouts_options {
  /// Weights of the patch parametrizations.
  Parametrization_weights weights = Parametrization_weights::mean_value;
  /// Embedding method (used by the overload that embeds the layout itself).
  Layout_embedding_method method;
  /// Options of `make_layout_embedding()` (orientation check, ...).
  Layout_embedding_options embedding;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// A map A -> B and its inverse from compatible layout embeddings.
struct Surface_map_from_layouts_result {
  /// False when an embedding could not be completed; `status` says why, the maps are empty.
  bool success = false;
  /// "ok", or why there is no map.
  std::string status;
  std::vector<Barycentric_point> forward;  ///< one point on original B per original vertex of A
  std::vector<Barycentric_point> inverse;  ///< one point on original A per original vertex of B
  std::size_t source_vertices = 0;         ///< original vertices of A
  std::size_t target_vertices = 0;         ///< original vertices of B
  int patches = 0;                         ///< layout faces
  std::size_t inverted_faces = 0;          ///< inverted triangles over all patch domains (A and B)
  std::size_t degenerate_faces = 0;        ///< degenerate triangles over all patch domains
  std::size_t outside_locations = 0;       ///< point locations outside every triangle (clamped)
  int chord_splits = 0;                    ///< refinement by `split_patch_chords()` (A and B)
  double cost_a = 0;                       ///< total path length of the embedding in A
  double cost_b = 0;                       ///< total path length of the embedding in B
  Layout_embedding embedding_a;            ///< the embedding into A (before the chord splits)
  Layout_embedding embedding_b;            ///< the embedding into B (before the chord splits)
  /// Every patch domain is injective (exact orientation test): the map is bijective.
  /// \return whether the map was built and is bijective
  bool is_injective() const { return success && inverted_faces == 0 && degenerate_faces == 0; }
};

namespace internal {
namespace layout_map {

using Vec3 = internal::layout::Vec3;

// A point of the refined mesh as a combination of ORIGINAL vertices (at most the three of one
// original face: refined faces lie inside original faces, thesis 4.3.4).
struct Sparse_point {
  std::array<int, 3> v{{-1, -1, -1}};
  std::array<double, 3> w{{0, 0, 0}};
  int n = 0;
  void add(int vertex, double weight) {
    if(weight == 0) return;
    for(int k = 0; k < n; ++k)
      if(v[k] == vertex) { w[k] += weight; return; }
    if(n == 3) throw Error("internal error: a refined point spans more than one original face");
    v[n] = vertex;
    w[n++] = weight;
  }
  void add(const Sparse_point& p, double s) {
    for(int k = 0; k < p.n; ++k) add(p.v[k], s * p.w[k]);
  }
};

// Original-mesh coordinates of every refined vertex, from the split history.
inline std::vector<Sparse_point> original_coordinates(const internal::layout::Halfedge_mesh& m) {
  std::vector<Sparse_point> r(m.number_of_vertices());
  for(int v = 0; v < m.original_vertices; ++v) r[v].add(v, 1.0);
  for(int v = m.original_vertices; v < m.number_of_vertices(); ++v) {
    const std::size_t s = static_cast<std::size_t>(v - m.original_vertices);
    r[v].add(r[m.parent_a[s]], 0.5);
    r[v].add(r[m.parent_b[s]], 0.5);
  }
  return r;
}

// The `.vtpm` form of a point on an original closed triangle mesh.
inline Barycentric_point to_barycentric(const internal::layout::Halfedge_mesh& o, const Sparse_point& p) {
  auto weight = [&](int x) {
    for(int k = 0; k < p.n; ++k)
      if(p.v[k] == x) return p.w[k];
    return 0.0;
  };
  Barycentric_point b;
  int h = -1;
  if(p.n == 1) {
    h = o.vertex_out[p.v[0]];
    if(o.face[h] < 0) h = o.next[h ^ 1] ;
  } else {
    for(int k = 0; k < p.n && h < 0; ++k)
      for(int l = 0; l < p.n && h < 0; ++l) {
        if(k == l) continue;
        const int g = o.find_halfedge(p.v[k], p.v[l]);
        if(g < 0 || o.face[g] < 0) continue;
        if(p.n == 2 || o.to[o.next[g]] == p.v[3 - k - l]) h = g;
      }
  }
  if(h < 0 || o.face[h] < 0) throw Error("internal error: a mapped point is not on a face of the original mesh");
  b.from = o.from(h);
  b.to = o.to[h];
  b.alpha = weight(b.to);
  b.beta = weight(o.to[o.next[h]]);
  return b;
}

// One side (A or B) of the map: the refined embedding, the original coordinates of its
// vertices, one parametrization per layout face, and the arc length along each path.
struct Side {
  Layout_embedding M;
  std::vector<Sparse_point> coords;
  std::vector<Patch_parametrization> params;
  std::vector<int> patch_of_face;
  std::vector<std::vector<double>> arc;  // normalized arc length at each path vertex
  std::vector<int> position_on_path;      // index of a path vertex in its path
};

inline Side make_side(const Layout_embedding& embedding, Parametrization_weights w, Surface_map_from_layouts_result& r) {
  Side s;
  s.M = embedding;
  r.chord_splits += split_patch_chords(s.M);
  const auto& T = s.M.mesh();
  s.coords = original_coordinates(T);
  const int nf = s.M.number_of_layout_faces();
  s.patch_of_face.assign(T.number_of_faces(), -1);
  Parametrization_options o;
  o.weights = w;
  for(int f = 0; f < nf; ++f) {
    const int k = static_cast<int>(layout_face_corners(s.M, f).size());
    s.params.push_back(parametrize_layout_face(s.M, f, regular_polygon(k), o));
    r.inverted_faces += s.params.back().inverted_faces;
    r.degenerate_faces += s.params.back().degenerate_faces;
    for(int g : s.params.back().faces) s.patch_of_face[g] = f;
  }
  s.position_on_path.assign(T.number_of_vertices(), -1);
  for(int e = 0; e < s.M.number_of_layout_edges(); ++e) {
    const auto& p = s.M.path(e);
    std::vector<double> acc{0.0};
    for(std::size_t k = 1; k < p.size(); ++k) acc.push_back(acc.back() + internal::layout::vdist(T.point[p[k - 1]], T.point[p[k]]));
    for(double& a : acc) a = acc.back() > 0 ? a / acc.back() : 0.0;
    for(std::size_t k = 1; k + 1 < p.size(); ++k) s.position_on_path[p[k]] = static_cast<int>(k);
    s.arc.push_back(std::move(acc));
  }
  return s;
}

// The point of Y at normalized arc length t along the path of layout edge e.
inline Sparse_point point_on_path(const Side& y, int e, double t) {
  const auto& p = y.M.path(e);
  const auto& acc = y.arc[e];
  std::size_t k = static_cast<std::size_t>(std::upper_bound(acc.begin(), acc.end(), t) - acc.begin());
  k = std::min(std::max<std::size_t>(k, 1), p.size() - 1);
  const double len = acc[k] - acc[k - 1];
  const double s = len > 0 ? std::min(1.0, std::max(0.0, (t - acc[k - 1]) / len)) : 0.0;
  Sparse_point q;
  q.add(y.coords[p[k - 1]], 1 - s);
  q.add(y.coords[p[k]], s);
  return q;
}

// Each original vertex of X to a point of original Y: landmarks to landmarks, path vertices
// by arc length along the corresponding path, patch interiors through the common polygon.
inline std::vector<Barycentric_point> map_vertices(const Side& x, const Side& y, std::size_t& outside) {
  const auto& T = x.M.mesh();
  std::vector<Patch_point_locator> locators;
  for(const auto& p : y.params) locators.emplace_back(p);
  std::vector<Barycentric_point> result;
  const auto& oy = y.M.original_target();
  for(int v = 0; v < x.M.original_target().number_of_vertices(); ++v) {
    Sparse_point q;
    const int l = x.M.landmark_of_vertex(v);
    const int e = x.M.path_through_vertex(v);
    if(l >= 0) {
      q.add(y.M.landmark(l), 1.0);
    } else if(e >= 0) {
      q = point_on_path(y, e, x.arc[e][static_cast<std::size_t>(x.position_on_path[v])]);
    } else {
      const int f = x.patch_of_face[T.face[T.vertex_out[v]] >= 0 ? T.face[T.vertex_out[v]] : T.face[T.vertex_out[v] ^ 1]];
      const Patch_location loc = locators[f].locate(x.params[f].uv_of(v));
      if(!loc.inside) ++outside;
      for(int k = 0; k < 3; ++k) q.add(y.coords[loc.vertices[k]], loc.weights[k]);
    }
    result.push_back(to_barycentric(oy, q));
  }
  return result;
}

inline Vec3 evaluate(const internal::layout::Halfedge_mesh& m, const Barycentric_point& p) {
  using namespace internal::layout;
  const int h = m.find_halfedge(p.from, p.to);
  const int c = m.to[m.next[h]];
  return vadd(vadd(vscale(m.point[p.from], 1 - p.alpha - p.beta), vscale(m.point[p.to], p.alpha)), vscale(m.point[c], p.beta));
}

} // namespace layout_map
} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Composes two complete embeddings of the same layout (thesis 4.5.4) into a map from the
/// original target of `on_a` to that of `on_b` and its inverse. Each layout face with k
/// corners is parametrized on both meshes onto the regular k-gon (`regular_polygon()`), after
/// `split_patch_chords()` on copies of the embeddings; a vertex of A inside a patch goes
/// through its parameter point to the B triangle containing it (exact point location), a vertex
/// on a path to the point at the same relative arc length on the corresponding path, a landmark
/// to the corresponding landmark. Points are expressed on the ORIGINAL meshes (refined vertices
/// lie on original edges and faces), as `.vtpm` halfedge + barycentric points.
/// \param on_a a complete embedding into the genus-0 mesh A
/// \param on_b a complete embedding of the same layout into the genus-0 mesh B
/// \param options parametrization weights
/// \pre both embeddings complete, same layout combinatorics, genus 0 targets.
/// Throws `Invalid_input` when the layouts differ or a target has genus > 0.
/// Complexity: one sparse solve per patch and side, plus point location.
/// \return the map, the two embeddings and the injectivity counts
inline Surface_map_from_layouts_result surface_map_from_layouts(const Layout_embedding& on_a, const Layout_embedding& on_b,
                                                                const Surface_map_from_layouts_options& options =
                                                                    Surface_map_from_layouts_options()) {
  using namespace internal::layout_map;
  for(const Layout_embedding* m : {&on_a, &on_b})
    if(m->target_genus() != 0)
      throw Invalid_mesh(std::string("surface map from layouts: mesh ") + (m == &on_a ? "A" : "B") + " has genus " +
                         std::to_string(m->target_genus()) + "; layout faces are disks only on genus-0 meshes (thesis 4.6.1)");
  const auto& La = on_a.layout().mesh;
  const auto& Lb = on_b.layout().mesh;
  if(La.to != Lb.to || La.next != Lb.next)
    throw Invalid_input("surface map from layouts: the two embeddings are not of the same layout");
  Surface_map_from_layouts_result r;
  if(!on_a.is_complete() || !on_b.is_complete()) {
    r.status = std::string("the embedding into ") + (on_a.is_complete() ? "B" : "A") + " is not complete";
    return r;
  }
  const Side a = make_side(on_a, options.weights, r);
  const Side b = make_side(on_b, options.weights, r);
  r.patches = on_a.number_of_layout_faces();
  r.source_vertices = static_cast<std::size_t>(on_a.original_target().number_of_vertices());
  r.target_vertices = static_cast<std::size_t>(on_b.original_target().number_of_vertices());
  r.forward = map_vertices(a, b, r.outside_locations);
  r.inverse = map_vertices(b, a, r.outside_locations);
  r.cost_a = on_a.cost();
  r.cost_b = on_b.cost();
  r.embedding_a = on_a;
  r.embedding_b = on_b;
  r.success = true;
  r.status = "ok";
  return r;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Completes the embedding `start` with `method` (branch-and-bound or one greedy method).
/// \param start the embedding to complete (usually M_0, landmarks only)
/// \param method the method and its settings
/// \param status set to the reason when no complete embedding was found
/// \return the complete embedding, or `start` when none was found
/// Complexity: that of `branch_and_bound_embedding()` or `greedy_embedding()` with the method's
///   settings.
inline Layout_embedding embed_with_method(const Layout_embedding& start, const Layout_embedding_method& method,
                                          std::string& status) {
  if(method.branch_and_bound) {
    Branch_and_bound_result r = branch_and_bound_embedding(start, method.settings);
    if(!r.found) status = r.message.empty() ? r.status : r.message;
    return r.found ? r.embedding : start;
  }
  Greedy_result g = greedy_embedding(start, method.greedy);
  if(!g.success) status = g.status;
  return g.success ? g.embedding : start;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Embeds `layout` into the genus-0 meshes `a` and `b` at the landmarks `landmarks_a` and
/// `landmarks_b` (target vertex of each layout vertex, in `vertices()` order) with
/// `options.method`, then composes the embeddings as above. The result has
/// `success == false` when an embedding cannot be completed within the method's limits.
/// \tparam MeshA, MeshB models of `FaceListGraph` (closed triangle meshes)
/// \tparam LayoutMesh a model of `FaceListGraph` (polygons)
/// \param a mesh A
/// \param b mesh B
/// \param layout the layout
/// \param landmarks_a landmarks on A, one per layout vertex
/// \param landmarks_b corresponding landmarks on B
/// \param options weights, embedding method and embedding options
/// Throws `Invalid_input` / `Invalid_mesh` on bad input (landmark count mismatch, genus, ...).
/// \return the map, the two embeddings and the injectivity counts
/// Complexity: two layout embeddings (as `embed_with_method()`), one sparse linear solve per patch
///   and side for the parametrizations, and one exact point location per vertex of A and of B.
template <class MeshA, class MeshB, class LayoutMesh>
Surface_map_from_layouts_result surface_map_from_layouts(const MeshA& a, const MeshB& b, const LayoutMesh& layout,
                                                         const std::vector<std::size_t>& landmarks_a,
                                                         const std::vector<std::size_t>& landmarks_b,
                                                         const Surface_map_from_layouts_options& options =
                                                             Surface_map_from_layouts_options()) {
  const Layout_embedding A0 = make_layout_embedding(a, layout, landmarks_a, options.embedding);
  const Layout_embedding B0 = make_layout_embedding(b, layout, landmarks_b, options.embedding);
  for(const Layout_embedding* m : {&A0, &B0})
    if(m->target_genus() != 0)
      throw Invalid_mesh(std::string("surface map from layouts: mesh ") + (m == &A0 ? "A" : "B") + " has genus " +
                         std::to_string(m->target_genus()) + "; layout faces are disks only on genus-0 meshes (thesis 4.6.1)");
  std::string status_a, status_b;
  const Layout_embedding Ma = embed_with_method(A0, options.method, status_a);
  const Layout_embedding Mb = embed_with_method(B0, options.method, status_b);
  Surface_map_from_layouts_result r = surface_map_from_layouts(Ma, Mb, options);
  if(!r.success)
    r.status = "layout embedding failed: " + (Ma.is_complete() ? "B: " + status_b : "A: " + status_a);
  return r;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Round-trip error of a map and its inverse: for each vertex v of A, the inverse is
/// interpolated (barycentrically, in 3D) at the image of v on B, and compared with v.
/// \param a the original mesh A (`Layout_embedding::original_target()`)
/// \param b the original mesh B
/// \param forward points on B, one per vertex of A
/// \param inverse points on A, one per vertex of B
/// \return {maximum, mean} Euclidean distance. Complexity O(|V_A| deg).
inline std::pair<double, double> map_round_trip_error(const internal::layout::Halfedge_mesh& a,
                                                      const internal::layout::Halfedge_mesh& b,
                                                      const std::vector<Barycentric_point>& forward,
                                                      const std::vector<Barycentric_point>& inverse) {
  using namespace internal::layout;
  using internal::layout_map::evaluate;
  double mx = 0, sum = 0;
  for(std::size_t v = 0; v < forward.size(); ++v) {
    const Barycentric_point& p = forward[v];
    const int c = b.to[b.next[b.find_halfedge(p.from, p.to)]];
    const Vec3 q = vadd(vadd(vscale(evaluate(a, inverse[p.from]), 1 - p.alpha - p.beta), vscale(evaluate(a, inverse[p.to]), p.alpha)),
                        vscale(evaluate(a, inverse[c]), p.beta));
    const double d = vdist(q, a.point[v]);
    mx = std::max(mx, d);
    sum += d;
  }
  return {mx, forward.empty() ? 0.0 : sum / forward.size()};
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_SURFACE_MAP_FROM_LAYOUTS_H
