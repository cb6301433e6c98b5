// Outside program built against the installed package: the genus and intersection form of a
// torus made of 4 x 3 quads.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_map_topology/homology_basis.h>
#include <CGAL/Surface_map_topology/intersection_form.h>
#include <cmath>
#include <iostream>

int main() {
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  CGAL::Surface_mesh<Point> torus;
  const int n = 4, m = 3;
  std::vector<CGAL::Surface_mesh<Point>::Vertex_index> v;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, w = 2 * M_PI * j / m;
      v.push_back(torus.add_vertex(Point((2 + std::cos(w)) * std::cos(u), (2 + std::cos(w)) * std::sin(u), std::sin(w))));
    }
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j)
      torus.add_face(v[i * m + j], v[((i + 1) % n) * m + j], v[((i + 1) % n) * m + (j + 1) % m], v[i * m + (j + 1) % m]);
  namespace SMT = CGAL::Surface_map_topology;
  const auto basis = SMT::compute_homology_basis(torus);
  std::cout << "genus " << basis.genus() << "\n" << SMT::intersection_form(basis) << std::endl;
  return basis.genus() == 1 ? 0 : 1;
}
