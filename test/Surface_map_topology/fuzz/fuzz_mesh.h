// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Mesh-file harness body (OFF and OBJ): read the soup, validate it, check the invariants of
// the indexed mesh, and compare its topology with analyze_topology() on a CGAL::Surface_mesh
// built by read_surface_mesh() from the same file.
#ifndef SMT_FUZZ_MESH_H
#define SMT_FUZZ_MESH_H

#include "fuzz_common.h"

#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

namespace smt_fuzz {

/// Structural invariants of an indexed mesh that every algorithm relies on.
inline void check_indexed_mesh(const CGAL::Surface_map_topology::internal::Indexed_mesh& m) {
  const int nh = m.num_halfedges();
  SMT_FUZZ_CHECK(nh % 2 == 0);
  SMT_FUZZ_CHECK(static_cast<int>(m.next_of.size()) == nh && static_cast<int>(m.prev_of.size()) == nh);
  SMT_FUZZ_CHECK(static_cast<int>(m.face_of.size()) == nh);
  SMT_FUZZ_CHECK(static_cast<int>(m.out_halfedge.size()) == m.num_vertices());
  for(int h = 0; h < nh; ++h) {
    SMT_FUZZ_CHECK(m.target_of[h] >= 0 && m.target_of[h] < m.num_vertices());
    SMT_FUZZ_CHECK(m.source(h) != m.target(h));
    SMT_FUZZ_CHECK(m.next_of[h] >= 0 && m.next_of[h] < nh && m.prev_of[h] >= 0 && m.prev_of[h] < nh);
    SMT_FUZZ_CHECK(m.prev(m.next(h)) == h);
    SMT_FUZZ_CHECK(m.source(m.next(h)) == m.target(h));
    SMT_FUZZ_CHECK(m.face(m.next(h)) == m.face(h));
    SMT_FUZZ_CHECK(m.face(h) >= -1 && m.face(h) < m.num_faces());
  }
  for(int v = 0; v < m.num_vertices(); ++v)
    if(m.out_halfedge[v] != m.null) SMT_FUZZ_CHECK(m.source(m.out_halfedge[v]) == v);
  for(int f = 0; f < m.num_faces(); ++f) SMT_FUZZ_CHECK(m.face(m.face_halfedge[f]) == f);
  if(nh <= 2000 && m.diagnostics.non_manifold_vertices == 0)
    for(int h = 0; h < nh; ++h) SMT_FUZZ_CHECK(m.find_halfedge(m.source(h), m.target(h)) == h);
  const auto s = CGAL::Surface_map_topology::internal::summarize(m);
  SMT_FUZZ_CHECK(s.vertices + s.isolated_vertices == static_cast<std::size_t>(m.num_vertices()));
  SMT_FUZZ_CHECK(s.boundary_edges <= static_cast<std::size_t>(m.num_edges()));
  SMT_FUZZ_CHECK(s.components <= static_cast<std::size_t>(m.num_vertices()));
}

inline int fuzz_mesh_file(const char* extension, const std::uint8_t* data, std::size_t size) {
  namespace SMT = CGAL::Surface_map_topology;
  if(size > 64 * 1024) return 0;
  const std::string path = write_file(std::string("input.") + extension, data, size);
  return run([&] {
    const SMT::IO::Polygon_soup soup = SMT::IO::read_polygon_soup(path);
    for(const auto& polygon : soup.polygons)
      for(int i : polygon) SMT_FUZZ_CHECK(i >= 0 && static_cast<std::size_t>(i) < soup.points.size());
    const SMT::internal::Indexed_mesh m = SMT::IO::check_polygon_soup(soup, path);
    check_indexed_mesh(m);
    SMT_FUZZ_CHECK(m.diagnostics.non_manifold_vertices == 0);
    const SMT::Topology_summary expected = SMT::internal::summarize(m);
    // The same file through CGAL's soup-to-mesh conversion (its preconditions are asserted:
    // the harness is built without NDEBUG) and the FaceGraph entry point.
    using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
    // A soup that check_polygon_soup() accepted must build: the reader's own last-resort
    // refusal (is_polygon_soup_a_polygon_mesh) would mean the two checks disagree.
    Mesh sm;
    try {
      SMT::IO::read_surface_mesh(path, sm);
    } catch(const SMT::Error& e) {
      std::fprintf(stderr, "accepted soup not read: %s\n", e.what());
      SMT_FUZZ_CHECK(false);
    }
    SMT_FUZZ_CHECK(num_vertices(sm) == soup.points.size());
    SMT_FUZZ_CHECK(num_faces(sm) == soup.polygons.size());
    const SMT::Topology_summary t = SMT::analyze_topology(sm);
    SMT_FUZZ_CHECK(t.vertices == expected.vertices && t.isolated_vertices == expected.isolated_vertices);
    SMT_FUZZ_CHECK(t.edges == expected.edges && t.faces == expected.faces);
    SMT_FUZZ_CHECK(t.boundary_edges == expected.boundary_edges && t.boundary_cycles == expected.boundary_cycles);
    SMT_FUZZ_CHECK(t.components == expected.components && t.genus == expected.genus);
    SMT_FUZZ_CHECK(t.euler_characteristic == expected.euler_characteristic);
    // Triangulated reading keeps the vertices and the topology, or refuses a fan whose diagonal
    // is already an edge (and only that).
    Mesh tri;
    try {
      SMT::IO::read_surface_mesh(path, tri, true);
    } catch(const SMT::Invalid_mesh& e) {
      if(std::string(e.what()).find("cannot be split into a triangle fan") != std::string::npos) return;
      std::fprintf(stderr, "accepted soup not triangulated: %s\n", e.what());
      SMT_FUZZ_CHECK(false);
    }
    const SMT::Topology_summary tt = SMT::analyze_topology(tri);
    SMT_FUZZ_CHECK(tt.is_triangle_mesh() && tt.vertices == t.vertices && tt.components == t.components);
    SMT_FUZZ_CHECK(tt.euler_characteristic == t.euler_characteristic && tt.boundary_cycles == t.boundary_cycles);
    if(t.is_closed() && t.is_connected() && t.is_triangle_mesh()) SMT_FUZZ_CHECK(SMT::genus(sm) == t.genus);
  });
}

} // namespace smt_fuzz

#endif // SMT_FUZZ_MESH_H
