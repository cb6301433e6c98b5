// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Compact index-based halfedge structure used for the layout (any polygons) and for the
// refined working copy of the target (triangles, split at edge midpoints, thesis 4.3.4).
// Plain std::vector<int> arrays: copying a state is a handful of memcpy, which matters for the
// branch-and-bound of thesis 4.4 that copies or replays embeddings thousands of times.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_HALFEDGE_MESH_H
#define CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_HALFEDGE_MESH_H

#include <CGAL/Surface_map_topology/exceptions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {
namespace internal {
namespace layout {

using Vec3 = std::array<double, 3>;

inline Vec3 vsub(const Vec3& a, const Vec3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline Vec3 vadd(const Vec3& a, const Vec3& b) { return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}}; }
inline Vec3 vscale(const Vec3& a, double s) { return {{a[0] * s, a[1] * s, a[2] * s}}; }
inline double vdot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 vcross(const Vec3& a, const Vec3& b) {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
inline double vnorm(const Vec3& a) { return std::sqrt(vdot(a, a)); }
inline double vdist(const Vec3& a, const Vec3& b) { return vnorm(vsub(a, b)); }

/// Halfedges come in pairs: halfedge `h` and its opposite `h ^ 1` form edge `h / 2`.
/// `to[h]` is the target vertex, `face[h]` is -1 on the boundary, where `next`/`prev` run along
/// the boundary loop (as in CGAL), so the rotation `h -> opposite(prev(h))` visits all
/// outgoing halfedges of a vertex counterclockwise, the face `face[h]` lying between `h` and
/// its counterclockwise successor.
struct Halfedge_mesh {
  std::vector<int> to, next, prev, face;
  std::vector<int> vertex_out;  // one outgoing halfedge per vertex (a boundary one if any)
  std::vector<int> face_he;     // one halfedge per face
  std::vector<Vec3> point;      // vertex positions (may be empty for a layout without positions)
  // Split history: a vertex created by `split_edge` remembers the two ends of the split edge,
  // so any per-vertex field of the original mesh extends to refined vertices deterministically.
  std::vector<int> parent_a, parent_b;
  int original_vertices = 0;

  int number_of_vertices() const { return static_cast<int>(vertex_out.size()); }
  int number_of_halfedges() const { return static_cast<int>(to.size()); }
  int number_of_edges() const { return static_cast<int>(to.size() / 2); }
  int number_of_faces() const { return static_cast<int>(face_he.size()); }

  static int opposite(int h) { return h ^ 1; }
  static int edge(int h) { return h >> 1; }
  int from(int h) const { return to[h ^ 1]; }
  bool is_boundary_halfedge(int h) const { return face[h] < 0; }
  bool is_boundary_edge(int e) const { return face[2 * e] < 0 || face[2 * e + 1] < 0; }
  /// Counterclockwise successor of outgoing halfedge `h` around its source vertex.
  int ccw(int h) const { return prev[h] ^ 1; }
  /// Clockwise successor of outgoing halfedge `h` around its source vertex.
  int cw(int h) const { return next[h ^ 1]; }

  /// Halfedge from `u` to `v`, or -1.
  int find_halfedge(int u, int v) const {
    const int h0 = vertex_out[u];
    if(h0 < 0) return -1;
    int h = h0;
    do {
      if(to[h] == v) return h;
      h = ccw(h);
    } while(h != h0);
    return -1;
  }

  /// Appends the faces around vertex `v` (ccw from `vertex_out[v]`, holes skipped) to `out`.
  void append_faces_around(int v, std::vector<int>& out) const {
    const int h0 = vertex_out[v];
    int h = h0;
    do {
      if(face[h] >= 0) out.push_back(face[h]);
      h = ccw(h);
    } while(h != h0);
  }
  int degree(int v) const {
    int d = 0;
    const int h0 = vertex_out[v];
    if(h0 < 0) return 0;
    int h = h0;
    do { ++d; h = ccw(h); } while(h != h0);
    return d;
  }

  Vec3 midpoint(int e) const { return vscale(vadd(point[to[2 * e]], point[to[2 * e + 1]]), 0.5); }

  /// Splits interior edge `e` of two triangles at its midpoint (thesis 4.3.4, Fig. 4.7b).
  /// Deterministic numbering, which makes replaying the same paths give the same mesh:
  /// the new vertex gets index |V|, edge `e` keeps the half at its source `to[2e+1]`, the new
  /// edges |E| (other half), |E|+1 (to the apex of face[2e]) and |E|+2 (to the apex of
  /// face[2e+1]) are appended, and faces |F|, |F|+1 are appended. Every other element keeps
  /// its index. Returns the new vertex.
  int split_edge(int e) {
    return split_edge_at(e, vscale(vadd(point[to[2 * e + 1]], point[to[2 * e]]), 0.5));
  }

  /// Splits interior edge `e` like `split_edge()`, with the new vertex at position `p` (a point
  /// of the edge, e.g. where a smoothed path crosses it, thesis 4.3.4 Fig. 4.7c). Same numbering.
  int split_edge_at(int e, const Vec3& p) {
    const int h0 = 2 * e, h1 = 2 * e + 1;
    if(face[h0] < 0 || face[h1] < 0)
      throw Error("internal error: split of a boundary edge " + std::to_string(e));
    const int a = to[h1], b = to[h0];
    const int n0 = next[h0], p0 = next[n0];  // face f0 = (a, b, c)
    const int n1 = next[h1], p1 = next[n1];  // face f1 = (b, a, d)
    const int c = to[n0], d = to[n1];
    const int f0 = face[h0], f1 = face[h1];
    const int m = number_of_vertices();
    const int H = number_of_halfedges();
    const int h2 = H, h3 = H + 1, h4 = H + 2, h5 = H + 3, h6 = H + 4, h7 = H + 5;
    const int g0 = number_of_faces(), g1 = g0 + 1;
    to.resize(H + 6); next.resize(H + 6); prev.resize(H + 6); face.resize(H + 6);
    point.push_back(p);
    vertex_out.push_back(h2);
    parent_a.push_back(a);
    parent_b.push_back(b);
    face_he.push_back(h2);
    face_he.push_back(h3);
    to[h0] = m;  // a -> m
    to[h1] = a;  // m -> a
    to[h2] = b; to[h3] = m;
    to[h4] = c; to[h5] = m;
    to[h6] = d; to[h7] = m;
    auto link = [&](int x, int y, int z, int f) {
      next[x] = y; next[y] = z; next[z] = x;
      prev[y] = x; prev[z] = y; prev[x] = z;
      face[x] = face[y] = face[z] = f;
    };
    link(h0, h4, p0, f0);  // (a, m, c)
    link(h2, n0, h5, g0);  // (m, b, c)
    link(h1, n1, h7, f1);  // (m, a, d)
    link(h3, h6, p1, g1);  // (b, m, d)
    face_he[f0] = h0;
    face_he[f1] = h1;
    if(vertex_out[b] == h1) vertex_out[b] = h3;
    return m;
  }
};

/// Builds a halfedge structure from polygons given as vertex index lists. Each polygon is
/// first rotated so that its smallest vertex index comes first: the result then depends only
/// on the vertex order and the face order, not on the halfedge a FaceGraph model happens to
/// return for a face (Surface_mesh, Polyhedron_3 and OpenMesh differ there).
/// Throws Invalid_mesh naming the element when the polygons are not an oriented 2-manifold.
inline Halfedge_mesh build_halfedge_mesh(int nv, std::vector<std::vector<int>> polygons,
                                         const std::string& what) {
  Halfedge_mesh m;
  m.vertex_out.assign(nv, -1);
  m.original_vertices = nv;
  std::unordered_map<long long, int> directed;
  directed.reserve(polygons.size() * 4);
  auto key = [nv](int u, int v) { return static_cast<long long>(u) * nv + v; };
  for(std::size_t fi = 0; fi < polygons.size(); ++fi) {
    auto& poly = polygons[fi];
    if(poly.size() < 3)
      throw Invalid_mesh(what + ": face " + std::to_string(fi) + " has " + std::to_string(poly.size()) +
                         " vertices (at least 3 expected)");
    std::rotate(poly.begin(), std::min_element(poly.begin(), poly.end()), poly.end());
    for(std::size_t k = 0; k < poly.size(); ++k)
      for(std::size_t l = k + 1; l < poly.size(); ++l)
        if(poly[k] == poly[l])
          throw Invalid_mesh(what + ": face " + std::to_string(fi) + " repeats vertex " + std::to_string(poly[k]));
  }
  // Create the edges in a deterministic order (face order, then corner order).
  const int F = static_cast<int>(polygons.size());
  std::vector<int> first_he(F);
  for(int fi = 0; fi < F; ++fi) {
    const auto& poly = polygons[fi];
    const int k = static_cast<int>(poly.size());
    for(int c = 0; c < k; ++c) {
      const int u = poly[c], v = poly[(c + 1) % k];
      if(u < 0 || u >= nv || v < 0 || v >= nv)
        throw Invalid_mesh(what + ": face " + std::to_string(fi) + " references vertex out of range");
      if(directed.count(key(u, v)))
        throw Invalid_mesh(what + ": edge (" + std::to_string(u) + ", " + std::to_string(v) +
                           ") is used twice in the same direction (non-manifold edge or inconsistent orientation)");
      auto it = directed.find(key(v, u));
      int h;
      if(it != directed.end()) {
        h = it->second ^ 1;
        if(m.face[h] != -2)
          throw Invalid_mesh(what + ": edge (" + std::to_string(u) + ", " + std::to_string(v) + ") is non-manifold");
      } else {
        h = m.number_of_halfedges();
        m.to.push_back(v); m.to.push_back(u);
        m.face.push_back(-2); m.face.push_back(-2);
        m.next.push_back(-1); m.next.push_back(-1);
        m.prev.push_back(-1); m.prev.push_back(-1);
      }
      directed[key(u, v)] = h;
      m.face[h] = fi;
      if(c == 0) first_he[fi] = h;
    }
  }
  for(int fi = 0; fi < F; ++fi) {
    const auto& poly = polygons[fi];
    const int k = static_cast<int>(poly.size());
    for(int c = 0; c < k; ++c) {
      const int h = directed[key(poly[c], poly[(c + 1) % k])];
      const int hn = directed[key(poly[(c + 1) % k], poly[(c + 2) % k])];
      m.next[h] = hn;
      m.prev[hn] = h;
    }
    m.face_he.push_back(first_he[fi]);
  }
  // Boundary halfedges: face -1, linked along the boundary loop.
  std::vector<int> boundary_out(nv, -1);
  for(int h = 0; h < m.number_of_halfedges(); ++h) {
    if(m.face[h] == -2) {
      m.face[h] = -1;
      const int u = m.from(h);
      if(boundary_out[u] >= 0)
        throw Invalid_mesh(what + ": vertex " + std::to_string(u) + " is non-manifold (two boundary fans)");
      boundary_out[u] = h;
    }
  }
  for(int h = 0; h < m.number_of_halfedges(); ++h) {
    if(m.face[h] == -1) {
      const int hn = boundary_out[m.to[h]];
      m.next[h] = hn;
      m.prev[hn] = h;
    }
  }
  std::vector<int> out_count(nv, 0);
  for(int h = 0; h < m.number_of_halfedges(); ++h) {
    const int u = m.from(h);
    ++out_count[u];
    if(m.vertex_out[u] < 0 || m.face[h] < 0) m.vertex_out[u] = h;
  }
  for(int v = 0; v < nv; ++v) {
    if(m.vertex_out[v] < 0) throw Invalid_mesh(what + ": vertex " + std::to_string(v) + " is isolated");
    if(m.degree(v) != out_count[v])
      throw Invalid_mesh(what + ": vertex " + std::to_string(v) + " is non-manifold (its faces form several fans)");
  }
  return m;
}

/// Number of connected components (over edges) and of boundary loops.
inline int count_components(const Halfedge_mesh& m) {
  const int nv = m.number_of_vertices();
  std::vector<int> comp(nv, -1);
  int c = 0;
  std::vector<int> stack;
  for(int s = 0; s < nv; ++s) {
    if(comp[s] >= 0) continue;
    comp[s] = c;
    stack.push_back(s);
    while(!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      const int h0 = m.vertex_out[v];
      int h = h0;
      do {
        if(comp[m.to[h]] < 0) { comp[m.to[h]] = c; stack.push_back(m.to[h]); }
        h = m.ccw(h);
      } while(h != h0);
    }
    ++c;
  }
  return c;
}

inline int count_boundary_loops(const Halfedge_mesh& m) {
  std::vector<char> seen(m.number_of_halfedges(), 0);
  int loops = 0;
  for(int h = 0; h < m.number_of_halfedges(); ++h) {
    if(m.face[h] >= 0 || seen[h]) continue;
    ++loops;
    int g = h;
    do { seen[g] = 1; g = m.next[g]; } while(g != h);
  }
  return loops;
}

/// Genus of a connected mesh with its boundary loops capped by disks.
inline int genus(const Halfedge_mesh& m) {
  const int chi = m.number_of_vertices() - m.number_of_edges() + m.number_of_faces() + count_boundary_loops(m);
  return (2 - chi) / 2;
}

} // namespace layout
} // namespace internal
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_HALFEDGE_MESH_H
