// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A compact, index-based halfedge structure that every algorithm of the package runs on.
// It is built once from any FaceGraph (or from a polygon soup) with a canonical numbering,
// so that results do not depend on the mesh type: CGAL::Surface_mesh, CGAL::Polyhedron_3 and
// OpenMesh give the same indices when their vertices and faces come in the same order.
// Halfedges come in pairs: halfedge 2e and 2e+1 are the two halves of edge e.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_INDEXED_MESH_H
#define CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_INDEXED_MESH_H

#include <CGAL/Surface_map_topology/exceptions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {
namespace internal {

using Point = std::array<double, 3>;

/// What the builder found wrong or noteworthy in the input polygons.
struct Build_diagnostics {
  std::size_t isolated_vertices = 0;
  std::size_t boundary_edges = 0;
  std::size_t boundary_cycles = 0;
  std::size_t components = 0;
  std::size_t non_manifold_vertices = 0;
  std::size_t non_triangle_faces = 0;
  long first_non_manifold_vertex = -1;
  long first_non_triangle_face = -1;
  long first_boundary_vertex = -1;
};

class Indexed_mesh {
public:
  static constexpr int null = -1;

  std::vector<Point> points;          // per vertex
  std::vector<int> target_of;         // per halfedge: vertex it points to
  std::vector<int> next_of;           // per halfedge: next halfedge around its face (or boundary)
  std::vector<int> prev_of;           // per halfedge
  std::vector<int> face_of;           // per halfedge: incident face, null on the boundary
  std::vector<int> out_halfedge;      // per vertex: one outgoing halfedge, null if isolated
  std::vector<int> face_halfedge;     // per face: its first halfedge (from its smallest vertex)
  Build_diagnostics diagnostics;

  int num_vertices() const { return static_cast<int>(points.size()); }
  int num_halfedges() const { return static_cast<int>(target_of.size()); }
  int num_edges() const { return num_halfedges() / 2; }
  int num_faces() const { return static_cast<int>(face_halfedge.size()); }
  int num_used_vertices() const { return num_vertices() - static_cast<int>(diagnostics.isolated_vertices); }

  static int opposite(int h) { return h ^ 1; }
  static int edge(int h) { return h >> 1; }
  static int halfedge(int e) { return 2 * e; }
  int target(int h) const { return target_of[h]; }
  int source(int h) const { return target_of[h ^ 1]; }
  int next(int h) const { return next_of[h]; }
  int prev(int h) const { return prev_of[h]; }
  int face(int h) const { return face_of[h]; }
  bool is_boundary(int h) const { return face_of[h] == null; }
  bool is_isolated(int v) const { return out_halfedge[v] == null; }

  /// Next outgoing halfedge of `source(h)` in counterclockwise order (turning through face(h)).
  /// Valid around manifold vertices; at a boundary vertex it passes over the outer region.
  int ccw_rotated(int h) const { return opposite(prev_of[h]); }
  /// Next outgoing halfedge of `source(h)` in clockwise order.
  int cw_rotated(int h) const { return next_of[opposite(h)]; }

  /// Whether all faces are triangles.
  bool is_triangle_mesh() const { return diagnostics.non_triangle_faces == 0; }
  bool is_closed() const { return diagnostics.boundary_edges == 0; }

  long euler_characteristic() const {
    return static_cast<long>(num_used_vertices()) - num_edges() + num_faces();
  }

  /// Length of the edge of halfedge h.
  double length(int h) const {
    const Point& a = points[source(h)];
    const Point& b = points[target(h)];
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  }

  /// Finds the halfedge from u to v, or null.
  int find_halfedge(int u, int v) const {
    if(u < 0 || u >= num_vertices() || out_halfedge[u] == null) return null;
    const int start = out_halfedge[u];
    int h = start;
    do {
      if(target(h) == v) return h;
      h = cw_rotated(h);
    } while(h != start);
    return null;
  }

  /// The three vertices of triangle f, starting at its smallest vertex index.
  std::array<int, 3> triangle(int f) const {
    const int h = face_halfedge[f];
    return {source(h), target(h), target(next(h))};
  }
};

inline std::uint64_t edge_key(int u, int v) {
  if(u > v) std::swap(u, v);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(u)) << 32) | static_cast<std::uint32_t>(v);
}

/// Rotates a polygon so that its smallest vertex index comes first; this canonical start makes
/// the halfedge numbering independent of which halfedge a mesh type reports for a face.
inline void rotate_to_smallest(std::vector<int>& polygon) {
  std::rotate(polygon.begin(), std::min_element(polygon.begin(), polygon.end()), polygon.end());
}

inline std::string vertex_pair(int u, int v) {
  std::ostringstream s;
  s << "(" << u << ", " << v << ")";
  return s.str();
}

/// Splits polygons into triangle fans from their first (smallest) vertex.
inline std::vector<std::vector<int>> fan_triangulate(const std::vector<std::vector<int>>& polygons) {
  std::vector<std::vector<int>> triangles;
  triangles.reserve(polygons.size());
  for(const auto& p : polygons)
    for(std::size_t i = 1; i + 1 < p.size(); ++i) triangles.push_back({p[0], p[i], p[i + 1]});
  return triangles;
}

/// Union-find root with path halving.
inline int find_root(std::vector<int>& parent, int x) {
  while(parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

namespace indexed_mesh_builder {

inline void check_polygons(std::size_t num_points, const std::vector<std::vector<int>>& polygons,
                           const std::string& where) {
  for(std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& p = polygons[f];
    if(p.size() < 3) {
      std::ostringstream s;
      s << where << "face " << f << " has " << p.size() << " vertices (expected at least 3)";
      throw Invalid_mesh(s.str());
    }
    for(std::size_t i = 0; i < p.size(); ++i) {
      if(p[i] < 0 || static_cast<std::size_t>(p[i]) >= num_points) {
        std::ostringstream s;
        s << where << "face " << f << " refers to vertex " << p[i] << ", but there are only " << num_points
          << " vertices";
        throw Invalid_mesh(s.str());
      }
      for(std::size_t j = 0; j < i; ++j)
        if(p[j] == p[i]) {
          std::ostringstream s;
          s << where << "face " << f << " visits vertex " << p[i] << " twice (degenerate face)";
          throw Invalid_mesh(s.str());
        }
    }
  }
}

inline void check_points(const std::vector<Point>& points, const std::string& where) {
  for(std::size_t v = 0; v < points.size(); ++v)
    for(int c = 0; c < 3; ++c)
      if(!std::isfinite(points[v][c])) {
        std::ostringstream s;
        s << where << "vertex " << v << " has a non-finite coordinate (" << points[v][0] << " " << points[v][1]
          << " " << points[v][2] << ")";
        throw Invalid_mesh(s.str());
      }
}

// Edge ids by their smaller endpoint: each vertex keeps its edges to larger neighbours in a
// short list with one slot per polygon side it is the smaller end of. Several times faster
// than a hash map on meshes of 10^5 edges (no scattered probes), same numbering.
class Edge_table {
public:
  Edge_table(std::size_t vertices, const std::vector<std::vector<int>>& polygons)
      : start_(vertices + 1, 0), used_(vertices, 0) {
    for(const auto& p : polygons)
      for(std::size_t i = 0; i < p.size(); ++i) ++start_[std::min(p[i], p[(i + 1) % p.size()]) + 1];
    for(std::size_t v = 0; v < vertices; ++v) start_[v + 1] += start_[v];
    slots_.resize(start_[vertices]);
  }
  /// The id of edge {u, v}, which gets id `fresh` if it is new (then `.second` is true).
  std::pair<int, bool> find_or_add(int u, int v, int fresh) {
    const int low = std::min(u, v), high = std::max(u, v);
    std::pair<int, int>* slot = slots_.data() + start_[low];
    for(int i = 0; i < used_[low]; ++i)
      if(slot[i].first == high) return {slot[i].second, false};
    slot[used_[low]++] = {high, fresh};
    return {fresh, true};
  }

private:
  std::vector<std::size_t> start_;
  std::vector<int> used_;
  std::vector<std::pair<int, int>> slots_; // (larger endpoint, edge id)
};

// Creates the halfedge pairs and the faces' next/prev links; throws on edges used more than
// twice or twice in one direction (the file or mesh is then not an oriented 2-manifold).
inline void create_face_halfedges(Indexed_mesh& m, const std::vector<std::vector<int>>& polygons,
                                  const std::string& where) {
  std::size_t corners = 0;
  for(const auto& p : polygons) corners += p.size();
  Edge_table edge_of_pair(m.points.size(), polygons);
  m.target_of.reserve(2 * corners);
  std::vector<int> face_using;
  face_using.reserve(2 * corners);
  m.face_halfedge.assign(polygons.size(), Indexed_mesh::null);
  std::vector<int> hs;
  for(std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& p = polygons[f];
    const int k = static_cast<int>(p.size());
    hs.assign(k, Indexed_mesh::null);
    for(int i = 0; i < k; ++i) {
      const int u = p[i], v = p[(i + 1) % k];
      const auto [e, inserted] = edge_of_pair.find_or_add(u, v, static_cast<int>(m.target_of.size() / 2));
      if(inserted) {
        m.target_of.push_back(v); // halfedge 2e: u -> v (direction of first use)
        m.target_of.push_back(u); // halfedge 2e+1: v -> u
        face_using.push_back(Indexed_mesh::null);
        face_using.push_back(Indexed_mesh::null);
      }
      const int h = m.target_of[2 * e] == v ? 2 * e : 2 * e + 1;
      if(face_using[h] != Indexed_mesh::null) {
        std::ostringstream s;
        if(face_using[h ^ 1] != Indexed_mesh::null)
          s << where << "edge " << vertex_pair(u, v) << " is shared by more than two faces (" << face_using[h]
            << ", " << face_using[h ^ 1] << ", " << f << "): non-manifold edge";
        else
          s << where << "faces " << face_using[h] << " and " << f << " both traverse edge " << vertex_pair(u, v)
            << " in the same direction: inconsistent orientation or non-manifold edge";
        throw Invalid_mesh(s.str());
      }
      face_using[h] = static_cast<int>(f);
      hs[i] = h;
    }
    m.face_halfedge[f] = hs[0];
    for(int i = 0; i < k; ++i) {
      if(m.next_of.size() < m.target_of.size()) {
        m.next_of.resize(m.target_of.size(), Indexed_mesh::null);
        m.prev_of.resize(m.target_of.size(), Indexed_mesh::null);
      }
      m.next_of[hs[i]] = hs[(i + 1) % k];
      m.prev_of[hs[(i + 1) % k]] = hs[i];
    }
  }
  m.face_of = std::move(face_using);
  m.next_of.resize(m.target_of.size(), Indexed_mesh::null);
  m.prev_of.resize(m.target_of.size(), Indexed_mesh::null);
}

// Links boundary halfedges into cycles and picks each vertex's outgoing halfedge (the boundary
// one for boundary vertices, so that rotations start on the boundary as in CGAL).
// Returns, per vertex, its number of outgoing boundary halfedges (more than one: several
// boundary fans meet at a non-manifold vertex).
inline std::vector<int> link_boundary(Indexed_mesh& m) {
  const int nh = m.num_halfedges();
  // Outgoing boundary halfedges per vertex, in increasing order; the k-th boundary halfedge
  // entering a vertex continues with the k-th one leaving it, so that next() stays a
  // permutation (and every rotation terminates) even at non-manifold vertices.
  std::vector<std::vector<int>> boundary_out(m.num_vertices());
  std::vector<int> entering_seen(m.num_vertices(), 0);
  m.out_halfedge.assign(m.num_vertices(), Indexed_mesh::null);
  for(int h = 0; h < nh; ++h) {
    const int s = m.source(h);
    if(m.out_halfedge[s] == Indexed_mesh::null) m.out_halfedge[s] = h;
    if(!m.is_boundary(h)) continue;
    ++m.diagnostics.boundary_edges;
    boundary_out[s].push_back(h);
  }
  for(int h = 0; h < nh; ++h) {
    if(!m.is_boundary(h)) continue;
    const int v = m.target(h);
    const int n = boundary_out[v][entering_seen[v]++];
    m.next_of[h] = n;
    m.prev_of[n] = h;
  }
  std::vector<int> count(m.num_vertices(), 0);
  for(int v = 0; v < m.num_vertices(); ++v) {
    count[v] = static_cast<int>(boundary_out[v].size());
    if(count[v] == 0) continue;
    m.out_halfedge[v] = boundary_out[v].front();
    if(m.diagnostics.first_boundary_vertex < 0) m.diagnostics.first_boundary_vertex = v;
  }
  return count;
}

// A vertex is manifold when rotating around it visits all its outgoing halfedges.
inline void count_non_manifold_vertices(Indexed_mesh& m, const std::vector<int>& boundary_out_count) {
  std::vector<int> degree(m.num_vertices(), 0);
  for(int h = 0; h < m.num_halfedges(); ++h) ++degree[m.source(h)];
  for(int v = 0; v < m.num_vertices(); ++v) {
    const int start = m.out_halfedge[v];
    if(start == Indexed_mesh::null) {
      ++m.diagnostics.isolated_vertices;
      continue;
    }
    int orbit = 0, h = start;
    do {
      ++orbit;
      h = m.cw_rotated(h);
    } while(h != start && orbit <= degree[v]);
    if(orbit != degree[v] || boundary_out_count[v] > 1) {
      ++m.diagnostics.non_manifold_vertices;
      if(m.diagnostics.first_non_manifold_vertex < 0) m.diagnostics.first_non_manifold_vertex = v;
    }
  }
}

inline void count_components_and_cycles(Indexed_mesh& m) {
  std::vector<int> parent(m.num_vertices());
  std::iota(parent.begin(), parent.end(), 0);
  for(int e = 0; e < m.num_edges(); ++e) {
    const int a = find_root(parent, m.source(2 * e)), b = find_root(parent, m.target(2 * e));
    if(a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  for(int v = 0; v < m.num_vertices(); ++v)
    if(!m.is_isolated(v) && find_root(parent, v) == v) ++m.diagnostics.components;
  std::vector<char> seen(m.num_halfedges(), 0);
  for(int h = 0; h < m.num_halfedges(); ++h) {
    if(!m.is_boundary(h) || seen[h]) continue;
    ++m.diagnostics.boundary_cycles;
    for(int g = h; !seen[g]; g = m.next(g)) seen[g] = 1;
  }
  for(int f = 0; f < m.num_faces(); ++f) {
    int k = 0, h = m.face_halfedge[f];
    do {
      ++k;
      h = m.next(h);
    } while(h != m.face_halfedge[f]);
    if(k != 3) {
      ++m.diagnostics.non_triangle_faces;
      if(m.diagnostics.first_non_triangle_face < 0) m.diagnostics.first_non_triangle_face = f;
    }
  }
}

} // namespace indexed_mesh_builder

/// Builds the indexed mesh of a polygon soup. Polygons are rotated to start at their smallest
/// vertex; with `triangulate` they are split into fans. `where` prefixes error messages
/// (for example "file.off: "). Throws Invalid_mesh on non-finite coordinates, bad indices,
/// degenerate faces, non-manifold edges and inconsistent orientation; other defects (boundary,
/// non-manifold vertices, several components) are recorded in `diagnostics`.
inline Indexed_mesh build_indexed_mesh(std::vector<Point> points, std::vector<std::vector<int>> polygons,
                                       bool triangulate = false, const std::string& where = std::string()) {
  namespace b = indexed_mesh_builder;
  b::check_points(points, where);
  b::check_polygons(points.size(), polygons, where);
  for(auto& p : polygons) rotate_to_smallest(p);
  if(triangulate) polygons = fan_triangulate(polygons);
  Indexed_mesh m;
  m.points = std::move(points);
  b::create_face_halfedges(m, polygons, where);
  b::count_non_manifold_vertices(m, b::link_boundary(m));
  b::count_components_and_cycles(m);
  return m;
}
} // namespace internal
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_INDEXED_MESH_H
