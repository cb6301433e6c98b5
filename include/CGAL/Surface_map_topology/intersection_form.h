// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Algebraic intersection numbers of 1-cycles and the intersection form Omega of a homology
// basis (thesis 2.4.4), computed exactly with integers.
//
// Method: a closed walk d is pushed off to its left, into the faces beside it. The pushed-off
// curve d' is homologous to d, avoids all vertices, and crosses edges transversally; at each
// vertex of d it crosses the edges that lie strictly inside the left sector between the
// outgoing and the incoming halfedge. Recording these crossings with signs gives an integer
// cocycle xi_d (the Poincare dual of d), and omega(c, d) = omega(c, d') = <c, xi_d> for every
// 1-cycle c. This is exact, needs no general position, and is correct where the two cycles
// share edges and vertices (the half-counts of merging and diverging paths in 2.4.4 sum to
// the same integer).
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_INTERSECTION_FORM_H
#define CGAL_SURFACE_MAP_TOPOLOGY_INTERSECTION_FORM_H

#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/homology_basis.h>
#include <CGAL/Surface_map_topology/integer_matrix.h>
#include <CGAL/Surface_map_topology/internal/Indexed_mesh.h>

#include <sstream>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {
namespace internal {

/// Throws unless `walk` is a closed walk of consecutive halfedges of `m`.
inline void require_closed_walk(const Indexed_mesh& m, const std::vector<int>& walk, const char* name) {
  if(walk.empty()) {
    std::ostringstream s;
    s << name << " is empty";
    throw Invalid_input(s.str());
  }
  for(std::size_t i = 0; i < walk.size(); ++i) {
    const int h = walk[i];
    if(h < 0 || h >= m.num_halfedges()) {
      std::ostringstream s;
      s << name << ": halfedge index " << h << " at position " << i << " is not a halfedge of the mesh";
      throw Invalid_input(s.str());
    }
  }
  for(std::size_t i = 0; i < walk.size(); ++i) {
    const int h = walk[i], n = walk[(i + 1) % walk.size()];
    if(m.target(h) != m.source(n)) {
      std::ostringstream s;
      s << name << " is not a closed walk: halfedge " << i << " ends at vertex " << m.target(h) << " but halfedge "
        << (i + 1) % walk.size() << " starts at vertex " << m.source(n);
      throw Invalid_input(s.str());
    }
  }
}

/// Poincare dual cocycle of the closed walk `d`: an integer per edge (with respect to the
/// edge's reference halfedge 2e) such that omega(c, d) = sum_e c_e xi_e for every 1-cycle c.
/// Sign convention (2.4.4): omega(c, d) counts +1 where c crosses d from its left to its right.
inline std::vector<long> poincare_dual(const Indexed_mesh& m, const std::vector<int>& d) {
  std::vector<long> xi(m.num_edges(), 0);
  const std::size_t n = d.size();
  for(std::size_t i = 0; i < n; ++i) {
    const int incoming = d[i], outgoing = d[(i + 1) % n];
    const int stop = Indexed_mesh::opposite(incoming);
    // Outgoing halfedges strictly counterclockwise between `outgoing` and `stop` lie on the
    // left of d at this vertex; a cycle that runs out along one of them passes from the right
    // of d' to its left, which counts -1 (and +1 when it runs in along it).
    for(int g = m.ccw_rotated(outgoing); g != stop; g = m.ccw_rotated(g)) xi[Indexed_mesh::edge(g)] += (g & 1) ? 1 : -1;
  }
  return xi;
}

inline long pair_chain_cochain(const Integer_chain& c, const std::vector<long>& xi) {
  long sum = 0;
  for(const auto& [e, coefficient] : c) sum += coefficient * xi[e];
  return sum;
}

/// Splits an integer 1-cycle into closed walks (each edge used |coefficient| times in its
/// direction). Throws if the chain is not a cycle (its boundary is not zero).
inline std::vector<std::vector<int>> closed_walks_of_cycle(const Indexed_mesh& m, const Integer_chain& c) {
  std::vector<std::vector<int>> leaving(m.num_vertices()); // remaining halfedges to traverse per vertex
  std::vector<long> balance(m.num_vertices(), 0);
  for(const auto& [e, coefficient] : c) {
    if(e < 0 || e >= m.num_edges()) {
      std::ostringstream s;
      s << "chain refers to edge " << e << ", but the mesh has " << m.num_edges() << " edges";
      throw Invalid_input(s.str());
    }
    const int h = coefficient > 0 ? Indexed_mesh::halfedge(e) : Indexed_mesh::opposite(Indexed_mesh::halfedge(e));
    for(long k = 0; k < std::abs(coefficient); ++k) leaving[m.source(h)].push_back(h);
    balance[m.source(h)] -= std::abs(coefficient);
    balance[m.target(h)] += std::abs(coefficient);
  }
  for(int v = 0; v < m.num_vertices(); ++v)
    if(balance[v] != 0) {
      std::ostringstream s;
      s << "chain is not a cycle: its boundary has coefficient " << balance[v] << " at vertex " << v;
      throw Invalid_input(s.str());
    }
  std::vector<std::vector<int>> walks;
  for(int v = 0; v < m.num_vertices(); ++v)
    while(!leaving[v].empty()) { // follow unused halfedges until the walk returns to v
      std::vector<int> walk;
      int u = v;
      do {
        const int h = leaving[u].back();
        leaving[u].pop_back();
        walk.push_back(h);
        u = m.target(h);
      } while(u != v); // balanced in- and out-degrees: a walk can only get stuck at v
      walks.push_back(std::move(walk));
    }
  return walks;
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Algebraic intersection number omega(c, d) of two closed walks, given as halfedge indices
/// of the indexed mesh `m` (thesis 2.4.4): +1 for each crossing of c from the left of d to its
/// right, -1 for the other direction, halves where the walks merge or diverge.
/// Complexity: O(sum of the vertex degrees along d + |c|).
/// \param m the indexed mesh
/// \param c a closed walk (halfedge indices of `m`)
/// \param d a closed walk (halfedge indices of `m`)
/// \return omega(c, d)
/// Throws `Invalid_input` if `c` or `d` is not a closed walk of `m`.
inline long intersection_number(const internal::Indexed_mesh& m, const std::vector<int>& c, const std::vector<int>& d) {
  internal::require_closed_walk(m, c, "first cycle");
  internal::require_closed_walk(m, d, "second cycle");
  return internal::pair_chain_cochain(internal::chain_of_walk(c), internal::poincare_dual(m, d));
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Algebraic intersection number of two integer 1-cycles over the edges of `m`.
/// Throws `Invalid_input` if one of the chains is not a cycle.
/// \param m the indexed mesh
/// \param c a 1-cycle (one coefficient per edge of `m`)
/// \param d a 1-cycle (one coefficient per edge of `m`)
/// \return omega(c, d)
/// Complexity: O(|E|) for the Poincare dual of `d`, plus the support of `c`.
inline long intersection_number(const internal::Indexed_mesh& m, const Integer_chain& c, const Integer_chain& d) {
  internal::closed_walks_of_cycle(m, c); // validates c
  long sum = 0;
  for(const std::vector<int>& walk : internal::closed_walks_of_cycle(m, d))
    sum += internal::pair_chain_cochain(c, internal::poincare_dual(m, walk));
  return sum;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// The intersection form Omega of a homology basis: (Omega)_ij = omega(b_i, b_j) (2.4.4).
/// It is verified exactly: antisymmetric with determinant 1 (else `Numerical_error`, which
/// would indicate a bug, since a basis of loops always has a unimodular form).
/// \tparam FaceGraph the mesh type of the basis
/// \param basis a homology basis
/// \return the 2g x 2g integer matrix Omega. Complexity: O(g^2) intersection numbers of the loops.
template <class FaceGraph>
Integer_matrix intersection_form(const Homology_basis<FaceGraph>& basis) {
  const internal::Indexed_mesh& m = basis.indexed_mesh();
  const Eigen::Index n = static_cast<Eigen::Index>(basis.size());
  std::vector<Integer_chain> chains(basis.size());
  for(std::size_t i = 0; i < basis.size(); ++i) chains[i] = basis.loop_chain(i);
  Integer_matrix omega(n, n);
  for(Eigen::Index j = 0; j < n; ++j) {
    const std::vector<long> xi = internal::poincare_dual(m, basis.loop_halfedge_indices(static_cast<std::size_t>(j)));
    for(Eigen::Index i = 0; i < n; ++i) omega(i, j) = internal::pair_chain_cochain(chains[static_cast<std::size_t>(i)], xi);
  }
  if(!is_antisymmetric(omega) || exact_determinant(omega) != 1)
    throw Numerical_error("intersection form of the basis is not antisymmetric and unimodular:\n" + to_json(omega));
  return omega;
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_INTERSECTION_FORM_H
