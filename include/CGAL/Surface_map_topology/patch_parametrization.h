// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Parametrization of disk-topology triangle patches onto convex polygons (thesis 4.5.3,
// 4.5.4; the path smoothing of [PSS01] used in 4.3.4): boundary on the polygon by arc
// length between prescribed corners, interior by a linear Tutte / mean-value / cotangent
// system, injectivity checked with exact orientation predicates, and exact point location
// in the parameter domain.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_PATCH_PARAMETRIZATION_H
#define CGAL_SURFACE_MAP_TOPOLOGY_PATCH_PARAMETRIZATION_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/internal/layout/Halfedge_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// \file patch_parametrization.h
/// Disk patch parametrization. API in short (used by the surface maps of 4.5.4, the quad
/// meshing of 4.5.3 and the path smoothing of 4.3.4): `parametrize_disk()` takes vertex
/// positions, the triangles of a disk-topology patch (vertex indices, counterclockwise), the
/// boundary corner vertices in counterclockwise order and a convex polygon with one vertex
/// per corner (`regular_polygon()`, `unit_square()`); it maps the boundary onto the polygon
/// (corners onto polygon vertices, arc length in between) and the interior by one sparse LU
/// solve with `Parametrization_weights` uniform (Tutte), mean value (Floater) or cotangent.
/// The result, a `Patch_parametrization`, gives per-vertex coordinates and the exact counts of
/// inverted and degenerate triangles (CGAL's `orientation_2` on the computed doubles);
/// `is_injective()` is true only when every triangle is positively oriented. Wrappers:
/// `parametrize_layout_face()` for the patch of a layout face of a complete
/// `Layout_embedding` (corners = the landmarks of the face), and `parametrize_patch()` for a
/// face range of any FaceGraph. `split_patch_chords()` first splits the refined edges whose two
/// ends lie on embedded paths, without which a triangle with three boundary vertices on one
/// polygon side is necessarily degenerate. `Patch_point_locator` answers point location in
/// the parameter domain with exact predicates: `locate(uv)` returns the containing triangle
/// (the caller's face id and vertex ids) and barycentric coordinates.

/// \ingroup PkgSurfaceMapTopologyRef
/// A point of the parameter plane.
using Uv = std::array<double, 2>;

/// \ingroup PkgSurfaceMapTopologyRef
/// Edge weights of the linear system for the interior vertices.
enum class Parametrization_weights {
  uniform,    ///< Tutte's barycentric embedding: injective onto a convex polygon
  mean_value, ///< Floater's mean-value coordinates: positive weights, injective, shape aware
  cotangent   ///< discrete harmonic map: can invert triangles when weights are negative
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Options of the patch parametrization.
struct Parametrization_options {
  /// Which weights the interior system uses.
  Parametrization_weights weights = Parametrization_weights::mean_value;
  /// Throw `Numerical_error` when the result is not injective (otherwise it is only reported).
  bool require_injective = false;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// The regular `k`-gon inscribed in the unit circle, counterclockwise, first vertex at angle
/// pi/2 + pi/k so that the first side is the bottom one. Precondition: `k >= 3`.
/// \param k the number of sides
/// \return the `k` vertices. Throws `Invalid_input` for `k < 3`.
/// Complexity: O(k).
inline std::vector<Uv> regular_polygon(int k) {
  if(k < 3) throw Invalid_input("regular_polygon: needs at least 3 sides, got " + std::to_string(k));
  const double pi = 3.14159265358979323846;
  std::vector<Uv> p(k);
  for(int i = 0; i < k; ++i) {
    const double a = -pi / 2 - pi / k + 2 * pi * i / k;
    p[i] = {{std::cos(a), std::sin(a)}};
  }
  return p;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// The unit square (0,0), (1,0), (1,1), (0,1), counterclockwise.
/// \return the four vertices
/// Complexity: constant.
inline std::vector<Uv> unit_square() { return {{{0., 0.}}, {{1., 0.}}, {{1., 1.}}, {{0., 1.}}}; }

/// \ingroup PkgSurfaceMapTopologyRef
/// A parametrized disk patch. Vertices are numbered locally; `vertices` gives the caller's
/// index of each local vertex and `faces` the caller's id of each triangle.
struct Patch_parametrization {
  std::vector<int> faces;                     ///< caller's face id per triangle
  std::vector<std::array<int, 3>> triangles;  ///< local vertex indices, counterclockwise
  std::vector<int> vertices;                  ///< caller's vertex index per local vertex
  std::vector<Uv> uv;                         ///< parameter point per local vertex
  std::vector<int> boundary;                  ///< local boundary loop, counterclockwise, from corner 0
  std::vector<int> corner_positions;          ///< position of each corner in `boundary`
  std::vector<Uv> polygon;                    ///< the convex target polygon, one vertex per corner
  std::size_t inverted_faces = 0;             ///< triangles with negative exact orientation
  std::size_t degenerate_faces = 0;           ///< triangles with zero exact orientation
  Parametrization_weights weights = Parametrization_weights::mean_value; ///< weights used

  /// Every triangle is positively oriented (exact test): with the boundary mapped onto a
  /// convex polygon this makes the piecewise-linear map a bijection onto the polygon.
  /// \return whether every triangle has positive exact orientation
  bool is_injective() const { return inverted_faces == 0 && degenerate_faces == 0; }
  /// Number of local vertices.
  /// \return `vertices.size()`
  int number_of_vertices() const { return static_cast<int>(vertices.size()); }
  /// Local index of the caller's vertex `v`, or -1 if `v` is not in the patch. Complexity O(1).
  /// \param v a vertex index of the caller
  /// \return the local index, or -1
  int local_index(int v) const {
    auto it = local_.find(v);
    return it == local_.end() ? -1 : it->second;
  }
  /// Parameter point of the caller's vertex `v`. Precondition: `v` is in the patch.
  /// \param v a vertex index of the caller, in the patch
  /// \return its parameter point
  const Uv& uv_of(int v) const { return uv[static_cast<std::size_t>(local_index(v))]; }

  /// \cond SKIP_IN_MANUAL
  std::unordered_map<int, int> local_;
  /// \endcond
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Counts inverted and degenerate triangles of `p` with CGAL's exact `orientation_2` on the
/// stored coordinates and stores the counts in `p`. Complexity O(number of triangles).
/// \param p the parametrization to check
/// \return whether `p` is injective
inline bool check_injectivity(Patch_parametrization& p) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  p.inverted_faces = p.degenerate_faces = 0;
  for(const auto& t : p.triangles) {
    auto P = [&](int i) { return K::Point_2(p.uv[i][0], p.uv[i][1]); };
    const CGAL::Orientation o = CGAL::orientation(P(t[0]), P(t[1]), P(t[2]));
    if(o == CGAL::NEGATIVE) ++p.inverted_faces;
    else if(o == CGAL::ZERO) ++p.degenerate_faces;
  }
  return p.is_injective();
}

namespace internal {
namespace patch {

using Vec3 = internal::layout::Vec3;

// The counterclockwise boundary loop of a disk given by triangles (local indices): the
// directed triangle edges without a reverse. Throws unless they form one simple loop and the
// Euler characteristic is 1.
inline std::vector<int> boundary_loop(int nv, const std::vector<std::array<int, 3>>& tris) {
  std::unordered_map<long long, int> directed;
  auto key = [nv](int a, int b) { return static_cast<long long>(a) * nv + b; };
  for(std::size_t f = 0; f < tris.size(); ++f)
    for(int c = 0; c < 3; ++c) {
      const int a = tris[f][c], b = tris[f][(c + 1) % 3];
      if(!directed.emplace(key(a, b), static_cast<int>(f)).second)
        throw Invalid_input("patch parametrization: directed edge used twice (non-manifold or inconsistently oriented patch) at triangle " +
                            std::to_string(f));
    }
  std::vector<int> next(nv, -1);
  std::size_t edges = 0, boundary_edges = 0;
  for(const auto& kv : directed) {
    const int a = static_cast<int>(kv.first / nv), b = static_cast<int>(kv.first % nv);
    if(!directed.count(key(b, a))) {
      if(next[a] >= 0)
        throw Invalid_input("patch parametrization: the patch is not a disk (vertex " + std::to_string(a) +
                            " is on the boundary twice)");
      next[a] = b;
      ++boundary_edges;
      ++edges;
    } else if(a < b) {
      ++edges;
    }
  }
  if(boundary_edges == 0) throw Invalid_input("patch parametrization: the patch is closed (no boundary)");
  const long long chi = static_cast<long long>(nv) - static_cast<long long>(edges) + static_cast<long long>(tris.size());
  int start = -1;
  for(int v = 0; v < nv && start < 0; ++v)
    if(next[v] >= 0) start = v;
  std::vector<int> loop;
  int v = start;
  do {
    loop.push_back(v);
    v = next[v];
  } while(v != start && v >= 0 && loop.size() <= boundary_edges);
  if(v != start || loop.size() != boundary_edges || chi != 1)
    throw Invalid_input("patch parametrization: the patch is not a disk (" + std::to_string(boundary_edges) +
                        " boundary edges, first loop has " + std::to_string(loop.size()) +
                        ", Euler characteristic " + std::to_string(chi) + ")");
  return loop;
}

inline double angle_at(const Vec3& a, const Vec3& b, const Vec3& c) {
  using namespace internal::layout;
  const Vec3 u = vsub(b, a), w = vsub(c, a);
  return std::atan2(vnorm(vcross(u, w)), vdot(u, w));
}

// Edge weights w(i, j) (row i) of the interior system, thesis 4.5.3 / [Flo03].
inline void add_triangle_weights(const std::array<int, 3>& t, const std::vector<Vec3>& x, Parametrization_weights w,
                                 std::vector<std::unordered_map<int, double>>& W) {
  using namespace internal::layout;
  for(int c = 0; c < 3; ++c) {
    const int i = t[c], j = t[(c + 1) % 3], k = t[(c + 2) % 3];
    if(w == Parametrization_weights::uniform) {
      // Each interior edge is seen from both triangles: 1/2 each.
      W[i][j] += 0.5;
      W[j][i] += 0.5;
    } else if(w == Parametrization_weights::cotangent) {
      const double theta = angle_at(x[k], x[i], x[j]);
      const double cot = std::cos(theta) / std::max(std::sin(theta), 1e-300);
      W[i][j] += 0.5 * cot;
      W[j][i] += 0.5 * cot;
    } else {
      const double theta = angle_at(x[i], x[j], x[k]);
      const double t2 = std::tan(theta / 2);
      W[i][j] += t2 / std::max(vdist(x[i], x[j]), 1e-300);
      W[i][k] += t2 / std::max(vdist(x[i], x[k]), 1e-300);
    }
  }
}

// Corners onto polygon vertices, arc length in between (thesis 4.5.3: "Tutte-embed each
// patch to a planar rectangle").
inline void map_boundary(Patch_parametrization& p, const std::vector<Vec3>& x) {
  const std::size_t nb = p.boundary.size(), k = p.corner_positions.size();
  for(std::size_t c = 0; c < k; ++c) {
    const std::size_t b0 = static_cast<std::size_t>(p.corner_positions[c]);
    const std::size_t b1 = c + 1 < k ? static_cast<std::size_t>(p.corner_positions[c + 1]) : nb;
    double total = 0;
    std::vector<double> acc{0.0};
    for(std::size_t b = b0; b < b1; ++b) {
      total += internal::layout::vdist(x[p.boundary[b]], x[p.boundary[(b + 1) % nb]]);
      acc.push_back(total);
    }
    const Uv& A = p.polygon[c];
    const Uv& B = p.polygon[(c + 1) % k];
    for(std::size_t b = b0; b < b1; ++b) {
      const double t = total > 0 ? acc[b - b0] / total : double(b - b0) / double(b1 - b0);
      p.uv[p.boundary[b]] = {{A[0] + t * (B[0] - A[0]), A[1] + t * (B[1] - A[1])}};
    }
    p.uv[p.boundary[b0]] = A;  // corners exactly on polygon vertices
  }
}

inline void check_convex_polygon(const std::vector<Uv>& poly) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const std::size_t k = poly.size();
  if(k < 3) throw Invalid_input("patch parametrization: the polygon has " + std::to_string(k) + " vertices (at least 3 expected)");
  for(std::size_t i = 0; i < k; ++i) {
    const K::Point_2 a(poly[i][0], poly[i][1]), b(poly[(i + 1) % k][0], poly[(i + 1) % k][1]),
        c(poly[(i + 2) % k][0], poly[(i + 2) % k][1]);
    if(CGAL::orientation(a, b, c) != CGAL::LEFT_TURN)
      throw Invalid_input("patch parametrization: the polygon is not strictly convex and counterclockwise at vertex " +
                          std::to_string((i + 1) % k));
  }
}

} // namespace patch
} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Parametrizes a disk-topology triangle patch onto a convex polygon (thesis 4.5.3, 4.5.4).
/// The boundary loop is found from the triangles; corner `i` goes to `polygon[i]`, the boundary
/// between corners by arc length onto the polygon side, the interior vertices by one sparse
/// LU solve of sum_j w_ij (u_i - u_j) = 0. Injectivity is then checked exactly (see
/// `check_injectivity()`).
/// \param points positions indexed by the caller's vertex indices
/// \param triangles the patch, caller's vertex indices, counterclockwise as seen from outside
/// \param face_ids the caller's id of each triangle (stored in the result)
/// \param corners caller's vertex indices of the corners, in counterclockwise boundary order
/// \param polygon strictly convex, counterclockwise, `polygon.size() == corners.size()`
/// \param options weights, and whether a non-injective result throws
/// \pre the triangles form a disk; every corner is a distinct boundary vertex.
/// Throws `Invalid_input` naming the violated precondition, `Numerical_error` if the solve fails.
/// Complexity: one sparse LU factorization of the interior system (near-linear for patches).
/// \return the parametrization, with its injectivity counts
inline Patch_parametrization parametrize_disk(const std::vector<internal::layout::Vec3>& points,
                                              const std::vector<std::array<int, 3>>& triangles,
                                              const std::vector<int>& face_ids, const std::vector<int>& corners,
                                              const std::vector<Uv>& polygon,
                                              const Parametrization_options& options = Parametrization_options()) {
  using namespace internal::patch;
  if(corners.size() != polygon.size())
    throw Invalid_input("patch parametrization: " + std::to_string(corners.size()) + " corners but the polygon has " +
                        std::to_string(polygon.size()) + " vertices");
  if(face_ids.size() != triangles.size())
    throw Invalid_input("patch parametrization: face id count differs from triangle count");
  check_convex_polygon(polygon);
  Patch_parametrization p;
  p.weights = options.weights;
  p.faces = face_ids;
  p.polygon = polygon;
  // Local vertices in increasing caller index: the system, hence the result, does not depend
  // on the face order or on the halfedge a FaceGraph model returns for a face.
  for(const auto& t : triangles)
    for(int c = 0; c < 3; ++c) {
      if(t[c] < 0 || static_cast<std::size_t>(t[c]) >= points.size())
        throw Invalid_input("patch parametrization: vertex index " + std::to_string(t[c]) + " out of range");
      p.vertices.push_back(t[c]);
    }
  std::sort(p.vertices.begin(), p.vertices.end());
  p.vertices.erase(std::unique(p.vertices.begin(), p.vertices.end()), p.vertices.end());
  for(std::size_t i = 0; i < p.vertices.size(); ++i) p.local_.emplace(p.vertices[i], static_cast<int>(i));
  for(const auto& t : triangles) p.triangles.push_back({{p.local_index(t[0]), p.local_index(t[1]), p.local_index(t[2])}});
  const int nv = p.number_of_vertices();
  std::vector<Vec3> x(nv);
  for(int i = 0; i < nv; ++i) x[i] = points[p.vertices[i]];
  p.boundary = boundary_loop(nv, p.triangles);
  // Rotate the loop to start at corner 0 and find the corners in order.
  std::vector<int> pos(nv, -1);
  for(std::size_t b = 0; b < p.boundary.size(); ++b) pos[p.boundary[b]] = static_cast<int>(b);
  for(std::size_t c = 0; c < corners.size(); ++c) {
    const int l = p.local_index(corners[c]);
    if(l < 0 || pos[l] < 0)
      throw Invalid_input("patch parametrization: corner " + std::to_string(c) + " (vertex " + std::to_string(corners[c]) +
                          ") is not a boundary vertex of the patch");
  }
  std::rotate(p.boundary.begin(), p.boundary.begin() + pos[p.local_index(corners[0])], p.boundary.end());
  for(std::size_t b = 0; b < p.boundary.size(); ++b) pos[p.boundary[b]] = static_cast<int>(b);
  for(std::size_t c = 0; c < corners.size(); ++c) {
    const int q = pos[p.local_index(corners[c])];
    if(c > 0 && q <= p.corner_positions.back())
      throw Invalid_input("patch parametrization: corner " + std::to_string(c) + " (vertex " + std::to_string(corners[c]) +
                          ") is out of counterclockwise boundary order (or repeated)");
    p.corner_positions.push_back(q);
  }
  p.uv.assign(nv, Uv{{0., 0.}});
  map_boundary(p, x);
  // Interior system.
  std::vector<int> unknown(nv, -1);
  int ni = 0;
  for(int i = 0; i < nv; ++i)
    if(pos[i] < 0) unknown[i] = ni++;
  if(ni > 0) {
    std::vector<std::unordered_map<int, double>> W(nv);
    for(const auto& t : p.triangles) add_triangle_weights(t, x, options.weights, W);
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(ni, 2);
    for(int i = 0; i < nv; ++i) {
      if(unknown[i] < 0) continue;
      // Sorted neighbour order: the sums, hence the result, do not depend on hashing.
      std::vector<std::pair<int, double>> row(W[i].begin(), W[i].end());
      std::sort(row.begin(), row.end());
      double diag = 0;
      for(const auto& jw : row) {
        diag += jw.second;
        if(unknown[jw.first] >= 0) {
          trip.emplace_back(unknown[i], unknown[jw.first], -jw.second);
        } else {
          rhs(unknown[i], 0) += jw.second * p.uv[jw.first][0];
          rhs(unknown[i], 1) += jw.second * p.uv[jw.first][1];
        }
      }
      trip.emplace_back(unknown[i], unknown[i], diag);
    }
    Eigen::SparseMatrix<double> A(ni, ni);
    A.setFromTriplets(trip.begin(), trip.end());
    A.makeCompressed();
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(A);
    if(lu.info() != Eigen::Success)
      throw Numerical_error("patch parametrization: the interior system (" + std::to_string(ni) +
                            " unknowns) could not be factorized");
    const Eigen::MatrixXd sol = lu.solve(rhs);
    if(lu.info() != Eigen::Success || !sol.allFinite())
      throw Numerical_error("patch parametrization: the interior solve failed");
    for(int i = 0; i < nv; ++i)
      if(unknown[i] >= 0) p.uv[i] = {{sol(unknown[i], 0), sol(unknown[i], 1)}};
  }
  check_injectivity(p);
  if(options.require_injective && !p.is_injective())
    throw Numerical_error("patch parametrization is not injective: " + std::to_string(p.inverted_faces) +
                          " inverted and " + std::to_string(p.degenerate_faces) + " degenerate triangles (exact test)");
  return p;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Splits every refined target edge of `m` that is not embedded but has both ends on embedded
/// paths or landmarks (a chord of a patch). Without this, a triangle whose three vertices lie
/// on the same path is mapped to a segment of one polygon side, that is degenerately.
/// \param m a complete embedding (refined in place; its paths and patches are unchanged)
/// \return the number of splits
/// Complexity O(number of edges).
inline int split_patch_chords(Layout_embedding& m) {
  const auto& T = m.mesh();
  std::vector<std::pair<int, int>> chords;
  for(int e = 0; e < T.number_of_edges(); ++e) {
    const int a = T.to[2 * e], b = T.to[2 * e + 1];
    if(!m.is_edge_embedded(e) && !T.is_boundary_edge(e) && m.is_vertex_blocked(a) && m.is_vertex_blocked(b))
      chords.emplace_back(a, b);
  }
  // Splitting a chord only creates edges at the new (unblocked) vertex, so one pass suffices.
  for(const auto& c : chords) m.split_target_edge(c.first, c.second);
  return static_cast<int>(chords.size());
}

/// \ingroup PkgSurfaceMapTopologyRef
/// The landmarks (refined target vertices) of the corners of layout face `f`, in the
/// counterclockwise order of the face starting at the source of its first halfedge.
/// \param m a complete embedding
/// \param f a layout face
/// \return the refined target vertex of each corner, in face order
/// Complexity: O(number of corners of `f`).
inline std::vector<int> layout_face_corners(const Layout_embedding& m, int f) {
  const auto& L = m.layout().mesh;
  std::vector<int> corners;
  const int h0 = L.face_he[f];
  int h = h0;
  do {
    corners.push_back(m.landmark(L.from(h)));
    h = L.next[h];
  } while(h != h0);
  return corners;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Parametrizes the patch of layout face `f` of a complete embedding (faces from
/// `Layout_embedding::face_patch()`, corners from `layout_face_corners()`) onto `polygon`.
/// Vertex and face ids of the result are those of `m.mesh()`.
/// \param m a complete embedding whose layout faces are disks (genus 0 targets)
/// \param f a layout face
/// \param polygon strictly convex, counterclockwise, one vertex per corner of `f`
/// \param options see `parametrize_disk()`
/// \pre `m.is_complete()`. Call `split_patch_chords()` first for an injective result.
/// \return the parametrization of the face's patch
/// Complexity: as `parametrize_disk()` on the patch of `f`.
inline Patch_parametrization parametrize_layout_face(const Layout_embedding& m, int f, const std::vector<Uv>& polygon,
                                                     const Parametrization_options& options = Parametrization_options()) {
  if(!m.is_complete()) throw Invalid_input("parametrize_layout_face: the embedding is not complete");
  if(f < 0 || f >= m.number_of_layout_faces())
    throw Invalid_input("parametrize_layout_face: layout face " + std::to_string(f) + " out of range");
  const auto& T = m.mesh();
  std::vector<int> faces = m.face_patch(f);
  std::vector<std::array<int, 3>> tris;
  for(int g : faces) {
    const int h = T.face_he[g];
    tris.push_back({{T.from(h), T.to[h], T.to[T.next[h]]}});
  }
  return parametrize_disk(T.point, tris, faces, layout_face_corners(m, f), polygon, options);
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Parametrizes the triangles `patch_faces` of any FaceGraph `g` onto `polygon`. Vertex ids of
/// the result are `get(vertex_index_map, v)`, face ids the positions in `patch_faces`.
/// \tparam FaceGraph a model of `FaceGraph` (triangles)
/// \tparam FaceRange a range of `face_descriptor`
/// \param g the mesh
/// \param patch_faces faces forming a disk
/// \param corners corner vertices, counterclockwise along the patch boundary
/// \param polygon strictly convex, counterclockwise, one vertex per corner
/// \param options see `parametrize_disk()`
/// \param np optional named parameters among those below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of `g`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<FaceGraph>::vertex_descriptor` as key type and a point type whose `p[0]`, `p[1]`, `p[2]` convert with `CGAL::to_double()` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index in [0, `num_vertices(g)`) of each vertex of `g`, which vertex ids in inputs and results refer to}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<FaceGraph>::vertex_descriptor` as key type and `std::size_t` as value type}
///     \cgalParamDefault{an initialized vertex index map (the order of `vertices(g)`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return the parametrization of the patch
/// \tparam NamedParameters a sequence of named parameters
/// Complexity: as `parametrize_disk()`, plus O(size of the patch) to collect it.
/// Throws `Invalid_input` if a face of `patch_faces` is not a triangle, and as `parametrize_disk()`.
template <class FaceGraph, class FaceRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Patch_parametrization parametrize_patch(
    const FaceGraph& g, const FaceRange& patch_faces,
    const std::vector<typename boost::graph_traits<FaceGraph>::vertex_descriptor>& corners,
    const std::vector<Uv>& polygon, const Parametrization_options& options = Parametrization_options(),
    const NamedParameters& np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::get;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, g));
  auto vim = CGAL::get_initialized_vertex_index_map(g, np);
  std::vector<internal::layout::Vec3> points(num_vertices(g));
  for(auto v : vertices(g)) {
    const auto& q = get(vpm, v);
    points[static_cast<std::size_t>(get(vim, v))] = {{CGAL::to_double(q[0]), CGAL::to_double(q[1]), CGAL::to_double(q[2])}};
  }
  std::vector<std::array<int, 3>> tris;
  std::vector<int> ids;
  for(auto f : patch_faces) {
    std::array<int, 3> t;
    int k = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, g), g)) {
      if(k == 3) throw Invalid_input("parametrize_patch: face " + std::to_string(ids.size()) + " is not a triangle");
      t[k++] = static_cast<int>(get(vim, v));
    }
    if(k != 3) throw Invalid_input("parametrize_patch: face " + std::to_string(ids.size()) + " is not a triangle");
    ids.push_back(static_cast<int>(ids.size()));
    tris.push_back(t);
  }
  std::vector<int> c;
  for(auto v : corners) c.push_back(static_cast<int>(get(vim, v)));
  return parametrize_disk(points, tris, ids, c, polygon, options);
}

/// \ingroup PkgSurfaceMapTopologyRef
/// The answer of `Patch_point_locator::locate()`.
struct Patch_location {
  int triangle = -1;                      ///< index into `Patch_parametrization::triangles`
  int face = -1;                          ///< the caller's face id
  std::array<int, 3> vertices{{-1, -1, -1}}; ///< the caller's vertex ids of the triangle
  std::array<double, 3> weights{{0, 0, 0}};  ///< barycentric coordinates (non-negative, sum 1)
  bool inside = false;  ///< contained by the exact test (else: nearest triangle, clamped)
  /// Whether a triangle was found.
  /// \return `triangle >= 0`
  bool is_valid() const { return triangle >= 0; }
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Point location in the parameter domain of a `Patch_parametrization`: a uniform grid of
/// triangle boxes, and exact `orientation_2` tests for containment (a point on a shared edge
/// goes to the triangle of smallest index). Points outside every triangle (rounding at the
/// polygon boundary) get the nearest triangle with clamped weights and `inside == false`.
/// The parametrization must outlive the locator.
class Patch_point_locator {
public:
  /// Builds the grid (about one triangle per cell). Complexity O(number of triangles).
  /// \param p the parametrization (kept by pointer)
  explicit Patch_point_locator(const Patch_parametrization& p) : p_(&p) {
    lo_ = {{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()}};
    hi_ = {{-lo_[0], -lo_[1]}};
    for(const Uv& q : p.uv)
      for(int d = 0; d < 2; ++d) { lo_[d] = std::min(lo_[d], q[d]); hi_[d] = std::max(hi_[d], q[d]); }
    const double n = std::max<double>(1.0, static_cast<double>(p.triangles.size()));
    cells_ = std::max(1, static_cast<int>(std::sqrt(n)));
    grid_.assign(static_cast<std::size_t>(cells_) * cells_, {});
    for(std::size_t t = 0; t < p.triangles.size(); ++t) {
      Uv a = p.uv[p.triangles[t][0]], b = a;
      for(int c = 1; c < 3; ++c)
        for(int d = 0; d < 2; ++d) {
          a[d] = std::min(a[d], p.uv[p.triangles[t][c]][d]);
          b[d] = std::max(b[d], p.uv[p.triangles[t][c]][d]);
        }
      const auto c0 = cell(a), c1 = cell(b);
      for(int i = c0.first; i <= c1.first; ++i)
        for(int j = c0.second; j <= c1.second; ++j) grid_[static_cast<std::size_t>(i) * cells_ + j].push_back(static_cast<int>(t));
    }
  }

  /// Locates `q`. Complexity O(triangles per cell) when `q` is inside; O(number of triangles) otherwise.
  /// \param q a point of the parameter domain
  /// \return the triangle, its vertices and barycentric coordinates
  Patch_location locate(const Uv& q) const {
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    const K::Point_2 x(q[0], q[1]);
    const auto c = cell(q);
    for(int t : grid_[static_cast<std::size_t>(c.first) * cells_ + c.second]) {
      const auto& tri = p_->triangles[t];
      bool in = true;
      for(int k = 0; k < 3 && in; ++k) {
        const Uv& a = p_->uv[tri[k]];
        const Uv& b = p_->uv[tri[(k + 1) % 3]];
        in = CGAL::orientation(K::Point_2(a[0], a[1]), K::Point_2(b[0], b[1]), x) != CGAL::RIGHT_TURN;
      }
      if(in) return make(t, q, true);
    }
    // Fallback: the triangle nearest to q (smallest violation of the barycentric bounds).
    int best = -1;
    double best_violation = std::numeric_limits<double>::infinity();
    for(std::size_t t = 0; t < p_->triangles.size(); ++t) {
      const auto w = weights(static_cast<int>(t), q);
      const double v = std::max({-w[0], -w[1], -w[2], 0.0});
      if(v < best_violation) { best_violation = v; best = static_cast<int>(t); }
    }
    if(best < 0) return Patch_location();
    return make(best, q, false);
  }

private:
  std::pair<int, int> cell(const Uv& q) const {
    auto idx = [&](int d) {
      const double w = hi_[d] - lo_[d];
      const double r = w > 0 ? (q[d] - lo_[d]) / w : 0.0;
      return std::min(cells_ - 1, std::max(0, static_cast<int>(std::floor(r * cells_))));
    };
    return {idx(0), idx(1)};
  }

  std::array<double, 3> weights(int t, const Uv& q) const {
    const auto& tri = p_->triangles[t];
    const Uv &a = p_->uv[tri[0]], &b = p_->uv[tri[1]], &c = p_->uv[tri[2]];
    auto cross = [](const Uv& o, const Uv& u, const Uv& v) { return (u[0] - o[0]) * (v[1] - o[1]) - (u[1] - o[1]) * (v[0] - o[0]); };
    const double area = cross(a, b, c);
    if(area == 0) return {{1.0 / 3, 1.0 / 3, 1.0 / 3}};
    return {{cross(q, b, c) / area, cross(a, q, c) / area, cross(a, b, q) / area}};
  }

  Patch_location make(int t, const Uv& q, bool inside) const {
    Patch_location r;
    r.triangle = t;
    r.face = p_->faces[t];
    for(int k = 0; k < 3; ++k) r.vertices[k] = p_->vertices[p_->triangles[t][k]];
    auto w = weights(t, q);
    double s = 0;
    for(double& x : w) { x = std::max(0.0, x); s += x; }
    for(double& x : w) x = s > 0 ? x / s : 1.0 / 3;
    r.weights = w;
    r.inside = inside;
    return r;
  }

  const Patch_parametrization* p_;
  Uv lo_, hi_;
  int cells_ = 1;
  std::vector<std::vector<int>> grid_;
};

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_PATCH_PARAMETRIZATION_H
