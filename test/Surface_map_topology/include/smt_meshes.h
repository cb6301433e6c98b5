// Mesh types and small generated meshes shared by the tests.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef SMT_MESHES_H
#define SMT_MESHES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#ifdef SMT_HAS_OPENMESH
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <CGAL/boost/graph/graph_traits_PolyMesh_ArrayKernelT.h>
#include <CGAL/boost/graph/properties_PolyMesh_ArrayKernelT.h>
#endif

#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>

#include <array>
#include <cmath>
#include <vector>

namespace smt_test {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = Kernel::Point_3;
using Surface_mesh = CGAL::Surface_mesh<Point_3>;
using Polyhedron = CGAL::Polyhedron_3<Kernel, CGAL::Polyhedron_items_with_id_3>;
#ifdef SMT_HAS_OPENMESH
struct Open_mesh_traits : public OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using Open_mesh = OpenMesh::PolyMesh_ArrayKernelT<Open_mesh_traits>;
#endif

/// A torus of n x m quads split into triangles, or kept as quads.
inline CGAL::Surface_map_topology::IO::Polygon_soup torus_soup(int n, int m, bool quads = false, double R = 2.0,
                                                              double r = 0.7) {
  CGAL::Surface_map_topology::IO::Polygon_soup soup;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      soup.points.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  auto id = [&](int i, int j) { return ((i % n + n) % n) * m + ((j % m + m) % m); };
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if(quads)
        soup.polygons.push_back({a, b, c, d});
      else {
        soup.polygons.push_back({a, b, c});
        soup.polygons.push_back({a, c, d});
      }
    }
  return soup;
}

template <class Mesh>
void build_mesh(const CGAL::Surface_map_topology::IO::Polygon_soup& soup, Mesh& mesh) {
  std::vector<Point_3> points;
  for(const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, soup.polygons, mesh);
  // CGAL 5.5's point map for OpenMesh rounds to float on put(): write the exact coordinates
  // again (else equal edge lengths of generated grids differ on OpenMesh and break ties).
  std::size_t i = 0;
  for(auto v : vertices(mesh)) CGAL::Surface_map_topology::IO::internal::rewrite_point_exactly(mesh, v, soup.points[i++], 0);
}

} // namespace smt_test

#endif // SMT_MESHES_H
