// Polygon soups read with CGAL and turned into each tested mesh type (shared by the layout tests).
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef SMT_SOUP_H
#define SMT_SOUP_H

#include "smt_meshes.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace smt_test {

/// Points and polygons as read from a file (test inputs are known to be valid meshes).
struct Soup {
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
};

/// Reads `path` with CGAL's soup reader; throws if it cannot or the soup is empty.
inline Soup read_soup(const std::string& path) {
  Soup s;
  if(!CGAL::IO::read_polygon_soup(path, s.points, s.polygons) || s.points.empty())
    throw std::runtime_error("cannot read " + path);
  return s;
}

/// The soup as a CGAL mesh (Surface_mesh or Polyhedron).
template <class Mesh>
Mesh to_cgal_mesh(const Soup& s) {
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(s.points, s.polygons, m);
  return m;
}

#ifdef SMT_HAS_OPENMESH
/// The soup as an OpenMesh mesh, built directly so that its points keep double precision.
inline Open_mesh to_open_mesh(const Soup& s) {
  Open_mesh m;
  std::vector<Open_mesh::VertexHandle> vh;
  for(const Point_3& p : s.points) vh.push_back(m.add_vertex(OpenMesh::Vec3d(p.x(), p.y(), p.z())));
  for(const auto& poly : s.polygons) {
    std::vector<Open_mesh::VertexHandle> f;
    for(std::size_t i : poly) f.push_back(vh[i]);
    m.add_face(f);
  }
  return m;
}
#endif

} // namespace smt_test

#endif
