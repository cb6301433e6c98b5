// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Builds the package's Indexed_mesh from any model of FaceListGraph with a vertex point map,
// and keeps the correspondence with the user's descriptors so that results (loops, paths) can
// be reported as the user's own halfedges and vertices.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_INDEXED_FACE_GRAPH_H
#define CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_INDEXED_FACE_GRAPH_H

#include <CGAL/Surface_map_topology/internal/Indexed_mesh.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <vector>

namespace CGAL {
namespace Surface_map_topology {
namespace internal {

template <class FaceGraph>
class Indexed_face_graph {
public:
  using Graph_traits = boost::graph_traits<FaceGraph>;
  using vertex_descriptor = typename Graph_traits::vertex_descriptor;
  using halfedge_descriptor = typename Graph_traits::halfedge_descriptor;
  using face_descriptor = typename Graph_traits::face_descriptor;

  /// Builds the index structure. Vertex indices follow the graph's vertex index map (iteration
  /// order by default); faces follow `faces(g)`. Polygons are fan-triangulated on request.
  template <class NamedParameters = parameters::Default_named_parameters>
  Indexed_face_graph(const FaceGraph& g, bool triangulate = false,
                     const NamedParameters& np = parameters::default_values())
      : graph_(&g) {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(vertex_point, g));
    auto vim = CGAL::get_initialized_vertex_index_map(g, np);

    vertices_.assign(num_vertices(g), Graph_traits::null_vertex());
    std::vector<Point> points(num_vertices(g));
    // Unqualified calls: OpenMesh declares its graph functions in its own namespace.
    for(vertex_descriptor v : vertices(g)) {
      const std::size_t i = static_cast<std::size_t>(get(vim, v));
      vertices_[i] = v;
      const auto& p = get(vpm, v);
      points[i] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    }
    std::vector<std::vector<int>> polygons;
    polygons.reserve(num_faces(g));
    std::vector<int> polygon;
    for(face_descriptor f : faces(g)) {
      polygon.clear();
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, g), g))
        polygon.push_back(static_cast<int>(get(vim, target(h, g))));
      polygons.push_back(polygon);
    }
    mesh_ = build_indexed_mesh(std::move(points), std::move(polygons), triangulate);
    map_halfedges(g, vim);
  }

  const Indexed_mesh& mesh() const { return mesh_; }
  const FaceGraph& graph() const { return *graph_; }

  vertex_descriptor vertex(int v) const { return vertices_[v]; }
  /// The user's halfedge of compact halfedge h, or a null halfedge for a diagonal added by
  /// triangulation.
  halfedge_descriptor halfedge_of(int h) const { return halfedges_[h]; }
private:
  template <class VertexIndexMap>
  void map_halfedges(const FaceGraph& g, const VertexIndexMap& vim) {
    halfedges_.assign(mesh_.num_halfedges(), Graph_traits::null_halfedge());
    for(halfedge_descriptor h : halfedges(g)) {
      const int c = mesh_.find_halfedge(static_cast<int>(get(vim, source(h, g))), static_cast<int>(get(vim, target(h, g))));
      if(c != Indexed_mesh::null) halfedges_[c] = h;
    }
  }

  const FaceGraph* graph_;
  Indexed_mesh mesh_;
  std::vector<vertex_descriptor> vertices_;
  std::vector<halfedge_descriptor> halfedges_;
};

} // namespace internal
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_INDEXED_FACE_GRAPH_H
