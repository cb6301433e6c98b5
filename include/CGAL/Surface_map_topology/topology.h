// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Topological validation of surface meshes: closedness, manifoldness, connectivity, faces,
// Euler characteristic and genus (thesis 2.2). Algorithms that need a closed, connected,
// oriented triangle surface call require_closed_surface(), which throws a typed error naming
// the first problem it finds.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_TOPOLOGY_H
#define CGAL_SURFACE_MAP_TOPOLOGY_TOPOLOGY_H

#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/internal/Indexed_face_graph.h>
#include <CGAL/Surface_map_topology/internal/Indexed_mesh.h>
#include <CGAL/Surface_map_topology/parameters.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// Counts and flags describing the topology of a polygon mesh. Isolated vertices are counted
/// but play no role in the Euler characteristic or the genus.
struct Topology_summary {
  std::size_t vertices = 0;          ///< vertices with at least one incident edge
  std::size_t isolated_vertices = 0; ///< vertices without incident edges (ignored)
  /// Edges.
  std::size_t edges = 0;
  /// Faces.
  std::size_t faces = 0;
  /// Edges with a face on one side only.
  std::size_t boundary_edges = 0;
  /// Boundary cycles b.
  std::size_t boundary_cycles = 0;
  /// Connected components (isolated vertices not counted).
  std::size_t components = 0;
  /// Vertices at which the mesh is not a manifold (surface with boundary).
  std::size_t non_manifold_vertices = 0;
  /// Faces with more than three vertices.
  std::size_t non_triangle_faces = 0;
  /// chi = V - E + F (isolated vertices not counted).
  long euler_characteristic = 0;
  /// Genus of an orientable connected surface, from chi = 2 - 2g - b; -1 when undefined
  /// (several components or non-manifold vertices).
  int genus = -1;

  /// \return whether the mesh has no boundary edge
  bool is_closed() const { return boundary_edges == 0; }
  /// \return whether every vertex is manifold
  bool is_manifold() const { return non_manifold_vertices == 0; }
  /// \return whether the mesh has exactly one component
  bool is_connected() const { return components == 1; }
  /// \return whether every face is a triangle
  bool is_triangle_mesh() const { return non_triangle_faces == 0; }
};

namespace internal {

inline Topology_summary summarize(const Indexed_mesh& m) {
  const Build_diagnostics& d = m.diagnostics;
  Topology_summary s;
  s.vertices = static_cast<std::size_t>(m.num_used_vertices());
  s.isolated_vertices = d.isolated_vertices;
  s.edges = static_cast<std::size_t>(m.num_edges());
  s.faces = static_cast<std::size_t>(m.num_faces());
  s.boundary_edges = d.boundary_edges;
  s.boundary_cycles = d.boundary_cycles;
  s.components = d.components;
  s.non_manifold_vertices = d.non_manifold_vertices;
  s.non_triangle_faces = d.non_triangle_faces;
  s.euler_characteristic = m.euler_characteristic();
  if(s.components == 1 && s.non_manifold_vertices == 0)
    s.genus = static_cast<int>((2 - s.euler_characteristic - static_cast<long>(s.boundary_cycles)) / 2);
  return s;
}

/// Pairs of boundary vertices at the same position, sorted: duplicated vertices of a closed
/// surface (an unmerged seam) show up as a boundary, and the user needs their indices rather
/// than the boundary's. O(b log b) for b boundary vertices.
inline std::vector<std::pair<int, int>> coincident_boundary_vertices(const Indexed_mesh& m) {
  std::vector<int> boundary;
  for(int h = 0; h < m.num_halfedges(); ++h)
    if(m.face_of[h] == Indexed_mesh::null) boundary.push_back(m.target_of[h]);
  std::sort(boundary.begin(), boundary.end());
  boundary.erase(std::unique(boundary.begin(), boundary.end()), boundary.end());
  std::stable_sort(boundary.begin(), boundary.end(), [&](int a, int b) { return m.points[a] < m.points[b]; });
  std::vector<std::pair<int, int>> pairs;
  for(std::size_t i = 1; i < boundary.size(); ++i)
    if(m.points[boundary[i - 1]] == m.points[boundary[i]])
      pairs.emplace_back(std::min(boundary[i - 1], boundary[i]), std::max(boundary[i - 1], boundary[i]));
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

/// Throws Invalid_mesh unless the indexed mesh is a closed, connected, manifold surface (with
/// `need_triangles`, a triangle surface). `what` names the algorithm that needs it; `where`
/// prefixes the message.
inline void require_closed_surface(const Indexed_mesh& m, const std::string& what, const std::string& where = "",
                                   bool need_triangles = true) {
  const Build_diagnostics& d = m.diagnostics;
  std::ostringstream s;
  s << where;
  if(m.num_faces() == 0) {
    s << "mesh has no faces; " << what << " needs a closed surface";
    throw Invalid_mesh(s.str());
  }
  if(d.non_manifold_vertices > 0) {
    s << "mesh has " << d.non_manifold_vertices << " non-manifold vertices (first: vertex "
      << d.first_non_manifold_vertex << "); " << what << " needs a manifold surface";
    throw Invalid_mesh(s.str());
  }
  if(d.boundary_cycles > 0) {
    const auto duplicates = coincident_boundary_vertices(m);
    if(!duplicates.empty()) {
      const Point& p = m.points[duplicates.front().first];
      s << "mesh has duplicate vertices: vertices " << duplicates.front().first << " and " << duplicates.front().second
        << " both lie at (" << p[0] << " " << p[1] << " " << p[2] << ") (" << duplicates.size() << " such pair"
        << (duplicates.size() > 1 ? "s" : "") << "), which leaves " << d.boundary_cycles << " boundary cycle"
        << (d.boundary_cycles > 1 ? "s" : "") << "; merge them: " << what << " needs a closed surface";
      throw Invalid_mesh(s.str());
    }
    s << "mesh has " << d.boundary_cycles << " boundary cycle" << (d.boundary_cycles > 1 ? "s" : "")
      << " (first at vertex " << d.first_boundary_vertex << "); " << what << " needs a closed surface";
    throw Invalid_mesh(s.str());
  }
  if(d.components != 1) {
    s << "mesh has " << d.components << " connected components; " << what << " needs a connected surface";
    throw Invalid_mesh(s.str());
  }
  if(need_triangles && d.non_triangle_faces > 0) {
    s << "mesh has " << d.non_triangle_faces << " faces that are not triangles (first: face "
      << d.first_non_triangle_face << "); " << what << " needs a triangle mesh (or triangulate it first)";
    throw Invalid_mesh(s.str());
  }
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Analyzes the topology of `g`.
/// \tparam FaceGraph a model of `FaceListGraph`.
/// \param g the mesh
/// \param np optional named parameters among those below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of `g`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<FaceGraph>::vertex_descriptor` as key type and a point type with `x()`, `y()`, `z()` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index in [0, `num_vertices(g)`) of each vertex of `g`, which vertex ids in inputs and results refer to}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<FaceGraph>::vertex_descriptor` as key type and `std::size_t` as value type}
///     \cgalParamDefault{an initialized vertex index map (the order of `vertices(g)`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// Complexity: O(|V| + |E| + |F|) expected.
/// \return the summary
/// \tparam NamedParameters a sequence of named parameters
template <class FaceGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
Topology_summary analyze_topology(const FaceGraph& g, const NamedParameters& np = parameters::default_values()) {
  return internal::summarize(internal::Indexed_face_graph<FaceGraph>(g, false, np).mesh());
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Throws `Invalid_mesh` with a precise message unless `g` is a closed, connected, manifold
/// triangle surface (polygon faces are accepted with `triangulate(true)`).
/// \param g the mesh
/// \param np optional named parameters among those below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of `g`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<FaceGraph>::vertex_descriptor` as key type and a point type with `x()`, `y()`, `z()` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index in [0, `num_vertices(g)`) of each vertex of `g`, which vertex ids in inputs and results refer to}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<FaceGraph>::vertex_descriptor` as key type and `std::size_t` as value type}
///     \cgalParamDefault{an initialized vertex index map (the order of `vertices(g)`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{triangulate}
///     \cgalParamDescription{whether polygon faces are accepted (fan-triangulated) instead of rejected}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \tparam FaceGraph a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of named parameters
/// Complexity: O(|V| + |E| + |F|) expected.
template <class FaceGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
void require_closed_surface(const FaceGraph& g, const NamedParameters& np = parameters::default_values()) {
  const bool tri = internal::parameter_or(np, internal_np::triangulate, false);
  internal::require_closed_surface(internal::Indexed_face_graph<FaceGraph>(g, tri, np).mesh(), "this algorithm");
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Genus of a closed connected orientable surface, g = (2 - chi) / 2, isolated vertices
/// ignored. Throws `Invalid_mesh` if `g` is not closed, connected and manifold.
/// \tparam FaceGraph a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of named parameters
/// \param g the surface
/// \param np optional named parameters among those below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of `g`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<FaceGraph>::vertex_descriptor` as key type and a point type with `x()`, `y()`, `z()` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index in [0, `num_vertices(g)`) of each vertex of `g`, which vertex ids in inputs and results refer to}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<FaceGraph>::vertex_descriptor` as key type and `std::size_t` as value type}
///     \cgalParamDefault{an initialized vertex index map (the order of `vertices(g)`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return the genus. Complexity: O(|V| + |E| + |F|) expected.
template <class FaceGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
int genus(const FaceGraph& g, const NamedParameters& np = parameters::default_values()) {
  const internal::Indexed_face_graph<FaceGraph> indexed(g, true, np);
  internal::require_closed_surface(indexed.mesh(), "the genus");
  return internal::summarize(indexed.mesh()).genus;
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_TOPOLOGY_H
