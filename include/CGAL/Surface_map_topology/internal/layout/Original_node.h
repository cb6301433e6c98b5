// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The vertices of a refined target seen in the original target (issue 7): a path of the sound
// model (Path_model::original_midpoints, thesis 4.3.4) only crosses original edges, so each of its
// vertices is an original vertex or the midpoint of an original edge. Shared by the rotation
// bound (the exits of embedded paths) and the neighbourhood search (the sound part of an
// incumbent).
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_ORIGINAL_NODE_H
#define CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_ORIGINAL_NODE_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>

namespace CGAL {
namespace Surface_map_topology {
namespace internal {
namespace layout {

/// The original node (index as in `Landmark_distances`) of vertex `t` of the refined mesh of
/// `M`: `t` itself if original, else the midpoint of the original edge that its split cut (in
/// the sound model a path only crosses original edges); -1 if there is none.
/// \param M the state
/// \param t a vertex of `M.mesh()`
/// \return the node or -1
inline int original_node_of_vertex(const Layout_embedding& M, int t) {
  const Halfedge_mesh& mesh = M.mesh();
  const int n0 = mesh.original_vertices;
  if(t < n0) return t;
  const int a = mesh.parent_a[t - n0], b = mesh.parent_b[t - n0];
  if(a >= n0 || b >= n0) return -1;
  const int h = M.original_target().find_halfedge(a, b);
  return h < 0 ? -1 : n0 + Halfedge_mesh::edge(h);
}

} // namespace layout
} // namespace internal
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_ORIGINAL_NODE_H
