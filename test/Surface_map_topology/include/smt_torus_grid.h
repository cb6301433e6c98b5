// A torus of revolution meshed by an n x m grid with its lattice coordinates, and maps given
// by barycentric preimages: the parametric torus maps of the homology-inference and data-transfer
// tests (exact lattice classes of loops, maps of a known homology matrix).
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef SMT_TEST_TORUS_GRID_H
#define SMT_TEST_TORUS_GRID_H

#include "smt_meshes.h"

#include <CGAL/Surface_map_topology/homology_basis.h>
#include <CGAL/Surface_map_topology/integer_matrix.h>
#include <CGAL/Surface_map_topology/periodic_potential.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace smt_test {

/// A map given by, for every target vertex, a point of the source surface (three vertices and
/// barycentric weights): fields transfer by barycentric interpolation of the source values.
struct Pullback_map {
  struct Sample {
    std::array<int, 3> vertices;
    std::array<double, 3> weights;
  };
  std::vector<Sample> preimage; // per target vertex

  CGAL::Surface_map_topology::Periodic_fields transfer(const CGAL::Surface_map_topology::Periodic_fields& z) const {
    CGAL::Surface_map_topology::Periodic_fields out(static_cast<Eigen::Index>(preimage.size()), z.cols());
    for(std::size_t v = 0; v < preimage.size(); ++v) {
      const Sample& s = preimage[v];
      out.row(static_cast<Eigen::Index>(v)) =
          s.weights[0] * z.row(s.vertices[0]) + s.weights[1] * z.row(s.vertices[1]) + s.weights[2] * z.row(s.vertices[2]);
    }
    return out;
  }
};

/// Identity on the same mesh.
struct Identity_map {
  CGAL::Surface_map_topology::Periodic_fields transfer(const CGAL::Surface_map_topology::Periodic_fields& z) const { return z; }
};

/// A torus of revolution meshed by an n x m grid (`torus_soup()`): vertex (i, j) has index
/// i m + j and lattice coordinates (i/n, j/m) in [0, 1)^2.
template <class Mesh>
struct Torus_grid {
  int n, m;
  Mesh mesh;
  Torus_grid(int n_, int m_, double R, double r) : n(n_), m(m_) { build_mesh(torus_soup(n, m, false, R, r), mesh); }
  int id(int i, int j) const { return ((i % n + n) % n) * m + ((j % m + m) % m); }
  std::pair<int, int> coords(int v) const { return {v / m, v % m}; }
  Eigen::Vector2d uv(int v) const { return {double(v / m) / n, double(v % m) / m}; }

  /// Point of the grid at lattice coordinates (u, v) (torus_soup triangulation: quads
  /// (a, b, c, d) split into (a, b, c) and (a, c, d)).
  Pullback_map::Sample locate(double u, double v) const {
    u -= std::floor(u);
    v -= std::floor(v);
    const double x = u * n, y = v * m;
    const int i = std::min(static_cast<int>(x), n - 1), j = std::min(static_cast<int>(y), m - 1);
    const double s = x - i, t = y - j;
    const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
    if(s >= t) return {{a, b, c}, {1 - s, s - t, t}};
    return {{a, c, d}, {1 - t, s, t - s}};
  }

  /// Winding numbers (in u and v) of a closed walk given as halfedge indices, exact.
  std::array<long, 2> winding(const CGAL::Surface_map_topology::internal::Indexed_mesh& im, const std::vector<int>& walk) const {
    long du = 0, dv = 0;
    for(int h : walk) {
      const auto [i0, j0] = coords(im.source(h));
      const auto [i1, j1] = coords(im.target(h));
      int di = i1 - i0, dj = j1 - j0;
      if(di > 1) di -= n;
      if(di < -1) di += n;
      if(dj > 1) dj -= m;
      if(dj < -1) dj += m;
      du += di, dv += dj;
    }
    return {du / n, dv / m};
  }

  /// Columns: the lattice classes of the basis loops.
  template <class M>
  CGAL::Surface_map_topology::Integer_matrix lattice_basis(const CGAL::Surface_map_topology::Homology_basis<M>& basis) const {
    CGAL::Surface_map_topology::Integer_matrix p(2, 2);
    for(int i = 0; i < 2; ++i) {
      const auto w = winding(basis.indexed_mesh(), basis.loop_halfedge_indices(i));
      p(0, i) = w[0], p(1, i) = w[1];
    }
    return p;
  }
};

} // namespace smt_test

#endif // SMT_TEST_TORUS_GRID_H
