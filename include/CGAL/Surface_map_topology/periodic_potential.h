// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Periodic encoding of integral cocycles as unit complex fields on vertices and decoding by
// angle differences (thesis 5.4.4): phi integrates the cocycle along a spanning tree, and
// z = exp(2 pi i phi) is continuous and independent of the tree (up to a constant phase)
// because the cocycle is closed and has integer periods. Decoding recovers the cocycle on an
// edge pq as arg(z_q / z_p) / (2 pi), exactly where its value is below 1/2 in magnitude.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_PERIODIC_POTENTIAL_H
#define CGAL_SURFACE_MAP_TOPOLOGY_PERIODIC_POTENTIAL_H

#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/internal/Indexed_mesh.h>

#include <Eigen/Core>

#include <cmath>
#include <complex>
#include <queue>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// Complex fields on vertices, one column per encoded cocycle.
using Periodic_fields = Eigen::MatrixXcd;

/// \ingroup PkgSurfaceMapTopologyRef
/// Result of decoding periodic fields into 1-forms on edges.
struct Decoded_cocycles {
  Eigen::MatrixXd forms;          ///< one column per field, one row per edge (along halfedge 2e)
  std::size_t unreliable_edges = 0; ///< edges where an endpoint had |z| below the tolerance (value set to 0)
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Integrates edge 1-forms (rows = edges, along halfedge 2e) to vertex potentials along a
/// breadth-first spanning tree from `root`; phi(root) = 0. Isolated vertices get 0.
/// \param m the indexed mesh
/// \param forms one row per edge of `m`, one column per form
/// \param root the vertex where the potentials are 0
/// \return one row per vertex of `m`, one column per form. Complexity: O((|V| + |E|) columns).
/// Throws `Invalid_input` if `forms` does not have one row per edge or `root` is not a used vertex.
inline Eigen::MatrixXd integrate_potentials(const internal::Indexed_mesh& m, const Eigen::MatrixXd& forms, int root) {
  if(forms.rows() != m.num_edges()) {
    std::ostringstream s;
    s << "1-forms have " << forms.rows() << " rows, expected one per edge (" << m.num_edges() << ")";
    throw Invalid_input(s.str());
  }
  if(root < 0 || root >= m.num_vertices() || m.is_isolated(root)) throw Invalid_input("invalid root vertex for integration");
  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(m.num_vertices(), forms.cols());
  std::vector<char> reached(m.num_vertices(), 0);
  std::queue<int> queue;
  queue.push(root);
  reached[root] = 1;
  while(!queue.empty()) {
    const int v = queue.front();
    queue.pop();
    const int start = m.out_halfedge[v];
    int h = start;
    do {
      const int w = m.target(h);
      if(!reached[w]) {
        reached[w] = 1;
        const int e = internal::Indexed_mesh::edge(h);
        phi.row(w) = phi.row(v);
        if(h & 1)
          phi.row(w) -= forms.row(e);
        else
          phi.row(w) += forms.row(e);
        queue.push(w);
      }
      h = m.cw_rotated(h);
    } while(h != start);
  }
  return phi;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Periodic encoding z^j = exp(2 pi i phi^j) of integral cocycles (5.4.4).
/// \param m the indexed mesh
/// \param cocycles one row per edge of `m`, one column per cocycle (integral periods)
/// \param root the vertex where the potentials are 0
/// \return z, one row per vertex, one column per cocycle; |z| = 1
/// Complexity: O((|V| + |E|) k) for k cocycles.
inline Periodic_fields encode_periodic(const internal::Indexed_mesh& m, const Eigen::MatrixXd& cocycles, int root) {
  const Eigen::MatrixXd phi = integrate_potentials(m, cocycles, root);
  Periodic_fields z(phi.rows(), phi.cols());
  for(Eigen::Index i = 0; i < phi.rows(); ++i)
    for(Eigen::Index j = 0; j < phi.cols(); ++j) z(i, j) = std::polar(1.0, 2.0 * M_PI * phi(i, j));
  return z;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Decodes periodic fields into 1-forms by the smallest angle difference on each edge (5.12).
/// Where |z| falls below `min_modulus` at an endpoint (which interpolated fields can do), the
/// angle carries no information: the edge value is set to 0 and counted as unreliable.
/// \param m the indexed mesh
/// \param z one row per vertex of `m`, one column per field
/// \param min_modulus the modulus below which a vertex value is unreliable
/// \return the 1-forms and the number of unreliable edges. Throws `Invalid_input` for a wrong row count.
/// Complexity: O(|E| k) for k fields.
inline Decoded_cocycles decode_periodic(const internal::Indexed_mesh& m, const Periodic_fields& z,
                                        double min_modulus = 1e-8) {
  if(z.rows() != m.num_vertices()) {
    std::ostringstream s;
    s << "periodic fields have " << z.rows() << " rows, expected one per vertex (" << m.num_vertices() << ")";
    throw Invalid_input(s.str());
  }
  Decoded_cocycles d;
  d.forms = Eigen::MatrixXd::Zero(m.num_edges(), z.cols());
  std::vector<char> unreliable(m.num_edges(), 0);
  for(int e = 0; e < m.num_edges(); ++e) {
    const int h = internal::Indexed_mesh::halfedge(e);
    for(Eigen::Index j = 0; j < z.cols(); ++j) {
      const std::complex<double> zp = z(m.source(h), j), zq = z(m.target(h), j);
      if(!(std::abs(zp) >= min_modulus && std::abs(zq) >= min_modulus)) { // also catches NaN
        unreliable[e] = 1;
        continue;
      }
      d.forms(e, j) = std::arg(zq * std::conj(zp)) / (2.0 * M_PI);
    }
  }
  for(char u : unreliable) d.unreliable_edges += u;
  return d;
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_PERIODIC_POTENTIAL_H
