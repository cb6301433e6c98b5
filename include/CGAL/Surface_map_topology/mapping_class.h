// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Mapping-class tools (thesis 3.4.2, 3.4.4, chapter 6):
// - the symplectic representation: checks, composition and inverse of homology maps;
// - the homology action of a Dehn twist along a cycle c, the transvection x -> x + omega(c, x) c,
//   as a matrix in basis coordinates;
// - Dehn twists realized on a surface: a 360 degree twist of a thin ribbon (an annulus of
//   triangles beside a simple edge cycle) as a map of the target surface onto itself, and its
//   composition with a vertex-to-point map, G = T_gamma o F;
// - simple edge cycles to twist along: cyclically reduced basis loops, and separating cycles
//   (boundaries of subsurfaces), whose twists lie in the Torelli group (3.4.4, Fig. 3.10).
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_MAPPING_CLASS_H
#define CGAL_SURFACE_MAP_TOPOLOGY_MAPPING_CLASS_H

#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/homology_basis.h>
#include <CGAL/Surface_map_topology/integer_matrix.h>
#include <CGAL/Surface_map_topology/intersection_form.h>
#include <CGAL/Surface_map_topology/internal/Indexed_mesh.h>
#include <CGAL/Surface_map_topology/surface_maps.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

// ---------------------------------------------------------------------------------------------
// The symplectic representation (3.4.4)

/// \ingroup PkgSurfaceMapTopologyRef
/// Whether `M` is the matrix of a homology map of an orientation-preserving homeomorphism
/// between surfaces with intersection forms `omega_a` (source) and `omega_b` (target):
/// M^T Omega_B M = Omega_A exactly (Eq. 3.3).
/// \param M homology map, f_*[B_A h] = [B_B M h]
/// \param omega_a intersection form of the source basis
/// \param omega_b intersection form of the target basis
/// \return whether M^T Omega_B M == Omega_A. Complexity: O(g^3) exact integer operations.
inline bool is_symplectic_homology_map(const Integer_matrix& M, const Integer_matrix& omega_a,
                                       const Integer_matrix& omega_b) {
  return is_symplectic(M, omega_a, omega_b);
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Whether `M` is in Sp(2g, Z) with respect to `omega`: M^T Omega M = Omega (Eq. 3.4).
/// \param M a square integer matrix
/// \param omega an intersection form
/// \return whether M^T Omega M == Omega
/// Complexity: O(g^3) exact integer operations.
inline bool is_symplectic_automorphism(const Integer_matrix& M, const Integer_matrix& omega) {
  return is_symplectic(M, omega, omega);
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Throws `Invalid_input` with an explanation unless `M` satisfies M^T Omega_B M = Omega_A.
/// \param M homology map
/// \param omega_a intersection form of the source basis
/// \param omega_b intersection form of the target basis
/// \param what a name for `M` used in the message
/// Complexity: O(g^3) exact integer operations.
inline void require_symplectic_homology_map(const Integer_matrix& M, const Integer_matrix& omega_a,
                                            const Integer_matrix& omega_b, const std::string& what = "homology map") {
  std::ostringstream s;
  if(omega_a.rows() != omega_a.cols() || omega_b.rows() != omega_b.cols() || omega_a.rows() != omega_b.rows())
    s << what << ": intersection forms of sizes " << omega_a.rows() << "x" << omega_a.cols() << " and " << omega_b.rows()
      << "x" << omega_b.cols() << " do not belong to two surfaces of the same genus";
  else if(M.rows() != omega_a.rows() || M.cols() != omega_a.rows())
    s << what << " is " << M.rows() << "x" << M.cols() << ", expected " << omega_a.rows() << "x" << omega_a.rows();
  else if(!is_symplectic(M, omega_a, omega_b))
    s << what << " violates the symplectic constraint M^T Omega_B M = Omega_A (Eq. 3.3): it is not induced by an "
      << "orientation-preserving homeomorphism";
  if(!s.str().empty()) throw Invalid_input(s.str());
}

/// \ingroup PkgSurfaceMapTopologyRef
/// The homology map of a composition: for f: A -> B with matrix `M_f` and g: B -> C with
/// matrix `M_g` (in the same basis of B), (g o f)_* = M_g M_f. Exact; throws
/// `Invalid_input` for mismatched sizes and `Numerical_error` on 64-bit overflow.
/// \param M_g homology map of the second map
/// \param M_f homology map of the first map
/// \return M_g M_f, the homology map of g o f
/// Complexity: O(g^3) exact integer operations.
inline Integer_matrix compose_homology_maps(const Integer_matrix& M_g, const Integer_matrix& M_f) {
  if(M_g.cols() != M_f.rows()) {
    std::ostringstream s;
    s << "composition of homology maps of sizes " << M_g.rows() << "x" << M_g.cols() << " and " << M_f.rows() << "x"
      << M_f.cols();
    throw Invalid_input(s.str());
  }
  return exact_product(M_g, M_f);
}

/// \ingroup PkgSurfaceMapTopologyRef
/// The homology map of the inverse homeomorphism f^{-1}: B -> A. For a symplectic M
/// (M^T Omega_B M = Omega_A) it is M^{-1} = Omega_A^{-1} M^T Omega_B, which needs no
/// elimination; it is computed that way and checked exactly against M M^{-1} = I.
/// Throws `Invalid_input` unless M is symplectic with respect to the two forms.
/// \param M homology map of f
/// \param omega_a intersection form of the source basis
/// \param omega_b intersection form of the target basis
/// \return M^{-1} = Omega_A^{-1} M^T Omega_B, exact (checked: M M^{-1} = I)
/// Complexity: O(g^3) exact integer operations.
inline Integer_matrix inverse_homology_map(const Integer_matrix& M, const Integer_matrix& omega_a,
                                           const Integer_matrix& omega_b) {
  require_symplectic_homology_map(M, omega_a, omega_b);
  const Integer_matrix inv = exact_product(exact_product(exact_inverse_unimodular(omega_a), M.transpose()), omega_b);
  if(exact_product(M, inv) != Integer_matrix::Identity(M.rows(), M.cols()))
    throw Numerical_error("inverse of a symplectic homology map failed its exact check");
  return inv;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// The inverse of any unimodular homology map (no symplectic check), exact.
/// \param M a square integer matrix with determinant +1 or -1
/// \return M^{-1}, exact. Throws `Invalid_input` if `M` is not unimodular.
/// Complexity: O(g^3) big-integer operations.
inline Integer_matrix inverse_homology_map(const Integer_matrix& M) { return exact_inverse_unimodular(M); }

/// \ingroup PkgSurfaceMapTopologyRef
/// The homology action of the Dehn twist along a cycle of class c (thesis 3.4.2; [FM11,
/// Prop. 6.3]): T_c(x) = x + omega(c, x) c. In basis coordinates omega(c, x) = c^T Omega x
/// (Eq. 2.2), so T_c = I + c c^T Omega, a transvection: T_c is symplectic, T_c c = c, and
/// T_c^{-1} = I - c c^T Omega. It does not change when c is replaced by -c, as a twist does not
/// depend on the orientation of its curve; `dehn_twist_of_map()` realizes exactly this action
/// (verified numerically by homology inference in the tests). `direction` -1 gives the inverse
/// twist.
/// \param omega the intersection form of the basis
/// \param c the class of the twist curve, 2g coefficients
/// \param direction +1 (the twist of `dehn_twist_of_map()`) or -1 (its inverse)
/// \return the 2g x 2g matrix of T_c (or of its inverse)
/// Complexity: O(g^2).
/// Throws `Invalid_input` if `omega` is not square of the size of `c` or `direction` is not +1 or -1.
inline Integer_matrix dehn_twist_matrix(const Integer_matrix& omega, const Integer_vector& c, int direction = 1) {
  if(omega.rows() != omega.cols() || c.size() != omega.rows()) {
    std::ostringstream s;
    s << "Dehn twist: class with " << c.size() << " coefficients for an intersection form of size " << omega.rows() << "x"
      << omega.cols();
    throw Invalid_input(s.str());
  }
  if(direction != 1 && direction != -1) throw Invalid_input("Dehn twist: direction must be +1 or -1");
  const Integer_matrix cc = c;
  Integer_matrix t = exact_product(exact_product(cc, Integer_matrix(cc.transpose())), omega);
  return Integer_matrix::Identity(omega.rows(), omega.cols()) + direction * t;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// The Dehn twist matrix along basis loop `k`: the class e_k.
/// \param omega the intersection form of the basis
/// \param k index of the basis loop
/// \param direction +1 or -1, see `dehn_twist_matrix()`
/// \return the 2g x 2g matrix of the twist along loop `k` (or of its inverse)
/// Complexity: O(g^2).
/// Throws `Invalid_input` if `k` is not a loop index of `omega` or `direction` is not +1 or -1.
inline Integer_matrix dehn_twist_matrix_along_basis_loop(const Integer_matrix& omega, int k, int direction = 1) {
  if(k < 0 || k >= omega.rows()) {
    std::ostringstream s;
    s << "Dehn twist: loop index " << k << " out of range (the basis has " << omega.rows() << " loops)";
    throw Invalid_input(s.str());
  }
  Integer_vector e = Integer_vector::Zero(omega.rows());
  e(k) = 1;
  return dehn_twist_matrix(omega, e, direction);
}

// ---------------------------------------------------------------------------------------------
// Simple cycles to twist along

namespace internal {

/// Removes backtracking (h followed by its opposite), also across the end of the walk: the
/// cyclically reduced walk is freely homotopic to the input. Tree-cotree loops become simple
/// cycles: their stem (the common part of the two tree paths) cancels.
inline std::vector<int> cyclically_reduced(const std::vector<int>& walk) {
  std::vector<int> r;
  for(int h : walk) {
    if(!r.empty() && r.back() == Indexed_mesh::opposite(h))
      r.pop_back();
    else
      r.push_back(h);
  }
  std::size_t a = 0, b = r.size();
  while(b - a >= 2 && r[a] == Indexed_mesh::opposite(r[b - 1])) {
    ++a;
    --b;
  }
  return std::vector<int>(r.begin() + static_cast<std::ptrdiff_t>(a), r.begin() + static_cast<std::ptrdiff_t>(b));
}

inline bool is_simple_cycle(const Indexed_mesh& m, const std::vector<int>& cycle) {
  if(cycle.size() < 3) return false;
  std::vector<char> seen(m.num_vertices(), 0);
  for(std::size_t i = 0; i < cycle.size(); ++i) {
    if(m.target(cycle[i]) != m.source(cycle[(i + 1) % cycle.size()])) return false;
    if(seen[m.source(cycle[i])]++) return false;
  }
  return true;
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Basis loop `k` of `basis` as a simple edge cycle (halfedge indices of the basis' indexed
/// mesh): the cyclic reduction of the tree-cotree loop, freely homotopic to it, hence in the
/// same homology class. Throws `Invalid_input` for an index out of range, `Numerical_error` if
/// the reduced loop is not simple (which tree-cotree loops always are).
/// \param basis a homology basis
/// \param k index of the loop
/// \return the halfedges of the cycle, in order
/// \tparam FaceGraph the mesh type of the basis
/// Complexity: linear in the length of the loop.
template <class FaceGraph>
std::vector<int> simple_basis_cycle(const Homology_basis<FaceGraph>& basis, int k) {
  if(k < 0 || k >= static_cast<int>(basis.size())) {
    std::ostringstream s;
    s << "loop index " << k << " out of range: the target's homology basis has " << basis.size() << " loops (genus "
      << basis.genus() << ")";
    throw Invalid_input(s.str());
  }
  std::vector<int> c = internal::cyclically_reduced(basis.loop_halfedge_indices(static_cast<std::size_t>(k)));
  if(!internal::is_simple_cycle(basis.indexed_mesh(), c))
    throw Numerical_error("basis loop " + std::to_string(k) + " is not simple after cyclic reduction");
  return c;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// A separating simple cycle found by the search of `separating_cycle()`, with what it
/// separates.
struct Separating_cycle {
  std::vector<int> halfedges; ///< the cycle, with the subsurface on its left
  std::vector<int> faces;     ///< the faces of the subsurface on its left
  int genus_left = 0;         ///< genus of that subsurface (between 1 and g-1)
  std::string function;       ///< the sweep function whose sublevel set gave it
  double level = 0;           ///< the level
};

namespace internal {

// Boundary cycles of a face set: halfedges with the set on their left and the complement on the
// right, linked by rotating clockwise around their target until the next boundary halfedge.
inline std::vector<std::vector<int>> region_boundary(const Indexed_mesh& m, const std::vector<char>& in) {
  std::vector<std::vector<int>> cycles;
  std::vector<char> used(m.num_halfedges(), 0);
  auto on_boundary = [&](int h) { return in[m.face(h)] && !in[m.face(Indexed_mesh::opposite(h))]; };
  for(int h0 = 0; h0 < m.num_halfedges(); ++h0) {
    if(used[h0] || !on_boundary(h0)) continue;
    std::vector<int> cycle;
    int h = h0;
    while(!used[h]) {
      used[h] = 1;
      cycle.push_back(h);
      // Next: outgoing halfedges of target(h), turning from opposite(h) clockwise until one
      // with the region on its left and the complement on its right.
      int g = m.cw_rotated(Indexed_mesh::opposite(h));
      int guard = 0;
      while(!on_boundary(g) && guard++ < m.num_halfedges()) g = m.cw_rotated(g);
      h = g;
    }
    cycles.push_back(std::move(cycle));
  }
  return cycles;
}

inline int face_components(const Indexed_mesh& m, const std::vector<char>& in, char value) {
  std::vector<int> parent(m.num_faces());
  std::iota(parent.begin(), parent.end(), 0);
  for(int e = 0; e < m.num_edges(); ++e) {
    const int f = m.face(2 * e), g = m.face(2 * e + 1);
    if(in[f] == value && in[g] == value) {
      const int a = find_root(parent, f), b = find_root(parent, g);
      if(a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  int count = 0;
  for(int f = 0; f < m.num_faces(); ++f) count += in[f] == value && find_root(parent, f) == f;
  return count;
}

// Euler characteristic of the closure of a face set.
inline long region_euler_characteristic(const Indexed_mesh& m, const std::vector<char>& in) {
  std::vector<char> v(m.num_vertices(), 0), e(m.num_edges(), 0);
  long faces = 0;
  for(int f = 0; f < m.num_faces(); ++f) {
    if(!in[f]) continue;
    ++faces;
    int h = m.face_halfedge[f];
    do {
      v[m.target(h)] = 1;
      e[Indexed_mesh::edge(h)] = 1;
      h = m.next(h);
    } while(h != m.face_halfedge[f]);
  }
  return static_cast<long>(std::count(v.begin(), v.end(), 1)) - std::count(e.begin(), e.end(), 1) + faces;
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Finds a separating simple edge cycle that cuts a closed surface of genus g >= 2 into two
/// subsurfaces of positive genus (a Dehn twist along it is non-trivial but acts trivially on
/// homology, 3.4.4, Fig. 3.10). Method: sweep the surface with a function (the coordinates
/// along the principal axes of the vertex positions, then the distance from vertex 0) and take
/// the boundary of a sublevel set {faces with all vertices below the level} that is connected,
/// has a connected complement, a single boundary cycle that is a simple cycle, and genus
/// between 1 and g-1. Throws `Invalid_input` if the genus is below 2 or no level qualifies.
/// \param m a closed triangle surface
/// \return the cycle, the faces and the genus of the subsurface on its left, and the sweep that found it
/// Complexity: O(|V| log |V|) for the sweep functions, then at most 4 x 63 tested levels, each
///   O(|V| + |F|).
inline Separating_cycle separating_cycle(const internal::Indexed_mesh& m) {
  const long chi = m.euler_characteristic();
  const long genus = (2 - chi) / 2;
  if(genus < 2) {
    std::ostringstream s;
    s << "a separating cycle that is not contractible needs genus >= 2, the surface has genus " << genus;
    throw Invalid_input(s.str());
  }
  // Sweep functions: principal axes of the point cloud, then graph distance from vertex 0.
  const int n = m.num_vertices();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int used = 0;
  for(int v = 0; v < n; ++v)
    if(!m.is_isolated(v)) {
      mean += Eigen::Vector3d(m.points[v][0], m.points[v][1], m.points[v][2]);
      ++used;
    }
  mean /= std::max(1, used);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for(int v = 0; v < n; ++v)
    if(!m.is_isolated(v)) {
      const Eigen::Vector3d d = Eigen::Vector3d(m.points[v][0], m.points[v][1], m.points[v][2]) - mean;
      cov += d * d.transpose();
    }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  std::vector<std::pair<std::string, std::vector<double>>> functions;
  for(int k = 2; k >= 0; --k) {
    std::vector<double> f(n, 0);
    for(int v = 0; v < n; ++v)
      f[v] = eig.eigenvectors().col(k).dot(Eigen::Vector3d(m.points[v][0], m.points[v][1], m.points[v][2]) - mean);
    functions.emplace_back("principal axis " + std::to_string(2 - k), f);
  }
  {
    const internal::Shortest_path_tree t = internal::shortest_path_tree(m, 0);
    functions.emplace_back("distance from vertex 0", t.distance);
  }
  for(const auto& [name, f] : functions) {
    std::vector<double> levels;
    for(int v = 0; v < n; ++v)
      if(!m.is_isolated(v)) levels.push_back(f[v]);
    std::sort(levels.begin(), levels.end());
    // Prefer levels near the middle: try them in order of distance from the median.
    const int steps = 64;
    std::vector<int> order;
    for(int i = 1; i < steps; ++i) order.push_back(i);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return std::abs(2 * a - steps) < std::abs(2 * b - steps); });
    for(int i : order) {
      const double level = levels[static_cast<std::size_t>(i) * (levels.size() - 1) / steps];
      std::vector<char> in(m.num_faces(), 0);
      for(int fc = 0; fc < m.num_faces(); ++fc) {
        int h = m.face_halfedge[fc];
        bool below = true;
        do {
          below = below && f[m.target(h)] <= level;
          h = m.next(h);
        } while(h != m.face_halfedge[fc]);
        in[fc] = below;
      }
      if(internal::face_components(m, in, 1) != 1 || internal::face_components(m, in, 0) != 1) continue;
      const std::vector<std::vector<int>> cycles = internal::region_boundary(m, in);
      if(cycles.size() != 1 || !internal::is_simple_cycle(m, cycles[0])) continue;
      const long chi_in = internal::region_euler_characteristic(m, in);
      const long g_in = (1 - chi_in) / 2; // one boundary component: chi = 2 - 2g - 1
      if((1 - chi_in) % 2 != 0 || g_in < 1 || g_in > genus - 1) continue;
      Separating_cycle r;
      r.halfedges = cycles[0];
      for(int fc = 0; fc < m.num_faces(); ++fc)
        if(in[fc]) r.faces.push_back(fc);
      r.genus_left = static_cast<int>(g_in);
      r.function = name;
      r.level = level;
      return r;
    }
  }
  throw Invalid_input("no separating cycle found: no sublevel set of the sweep functions is a connected subsurface "
                      "of genus between 1 and g-1 bounded by one simple cycle (mesh too coarse?)");
}

// ---------------------------------------------------------------------------------------------
// Dehn twists on a ribbon (3.4.2)

/// \ingroup PkgSurfaceMapTopologyRef
/// A Dehn twist of a triangle surface along a simple edge cycle gamma, realized on a ribbon:
/// the annulus R of the triangles within a few rings beside gamma (on its left, or on its right
/// when the left side is not an annulus). It must be several triangles wide: maps sampled at
/// vertices only see the twist through the vertices inside the ribbon. R is parametrized over the flat cylinder by (s, u): s in R/Z along gamma,
/// proportional to arclength on gamma; u in [0, 1] across R, with u = 0 on the right boundary
/// and u = 1 on the left boundary (gamma is one of them); interior vertices of R are placed by
/// the convex-combination (Tutte) weights of the cylinder, and the map is checked to be
/// injective (all triangles positively oriented). The twist moves the point (s, u) to
/// (s + u, u): points rise from 0 to one full turn along gamma across the ribbon, both boundary
/// curves stay fixed, and the map is a homeomorphism of the surface (thesis Fig. 3.6).
/// Its homology action is x -> x + omega(c, x) c (`dehn_twist_matrix()`, verified in tests).
class Ribbon_twist {
public:
  /// Builds the ribbon. Throws `Invalid_input` if gamma is not a simple cycle of `m`, or if
  /// neither side of gamma gives an annulus of triangles with an injective parametrization
  /// (refine the mesh near the cycle then).
  /// \param m a closed triangle surface (the twist keeps a reference to it)
  /// \param gamma a simple cycle of halfedges of `m`
  /// \param rings the largest width of the ribbon in rings of triangles (thinner ribbons are
  ///   tried when a wide one is not an annulus)
  Ribbon_twist(const internal::Indexed_mesh& m, std::vector<int> gamma, int rings = 6)
      : m_(&m), gamma_(std::move(gamma)) {
    if(!m.is_triangle_mesh()) throw Invalid_mesh("Dehn twist: the surface must be a triangle mesh");
    if(!internal::is_simple_cycle(m, gamma_)) throw Invalid_input("Dehn twist: the twist curve is not a simple edge cycle");
    if(rings < 1) throw Invalid_input("Dehn twist: the ribbon needs at least one ring of triangles");
    // On each side of the cycle the widest annulus of at most `rings` rings: the twist must be
    // resolved by the vertices inside the ribbon, and a wide ribbon keeps the transferred
    // fields smooth (homology inference sees a thin twist as a local defect).
    std::string reasons;
    Side sides[2];
    for(int side = 0; side < 2; ++side)
      for(int k = rings; k >= 1; --k) {
        std::string why;
        if(build(side == 0, k, why, sides[side])) {
          sides[side].rings = k;
          break;
        }
        reasons += std::string(reasons.empty() ? "" : "; ") + (side == 0 ? "left" : "right") + " side, " +
                   std::to_string(k) + " ring" + (k > 1 ? "s" : "") + ": " + why;
      }
    if(sides[0].rings == 0 && sides[1].rings == 0)
      throw Invalid_input("Dehn twist: no ribbon beside the cycle (" + std::to_string(gamma_.size()) + " edges): " +
                          reasons + "; refine the mesh near the cycle");
    // Both sides if they do not overlap (the cycle then runs along the middle of the ribbon).
    bool both = sides[0].rings > 0 && sides[1].rings > 0;
    if(both) {
      std::vector<char> used(m.num_faces(), 0);
      for(int f : sides[0].faces) used[f] = 1;
      for(int f : sides[1].faces) both = both && !used[f];
    }
    left_rings_ = sides[0].rings;
    right_rings_ = sides[1].rings;
    if(!both) {
      if(sides[0].rings >= sides[1].rings)
        right_rings_ = 0;
      else
        left_rings_ = 0;
    }
    assemble(sides, both);
  }

  /// Width of the ribbon in rings of triangles, on the left and on the right of the cycle.
  /// \return the total number of rings
  int rings() const { return left_rings_ + right_rings_; }
  /// Rings of triangles on the left of the cycle (0: the ribbon is on its right only).
  /// \return the number of rings on the left
  int left_rings() const { return left_rings_; }
  /// Rings of triangles on the right of the cycle.
  /// \return the number of rings on the right
  int right_rings() const { return right_rings_; }

  /// The twist curve.
  /// \return the halfedges of the cycle, in order
  const std::vector<int>& cycle() const { return gamma_; }
  /// The faces of the ribbon.
  /// \return the face indices of the ribbon
  const std::vector<int>& faces() const { return faces_; }
  /// Whether the ribbon lies on the left of the cycle (at least partly).
  /// \return whether the left side has rings
  bool on_left() const { return left_rings_ > 0; }
  /// Length of the cycle.
  /// \return the Euclidean length of the cycle
  double cycle_length() const { return length_; }

  /// Whether face f belongs to the ribbon.
  /// \param f a face index of the mesh
  /// \return whether `f` is in the ribbon
  bool in_ribbon(int f) const { return slot_[f] >= 0; }

  /// The image of a point under the twist (`direction` -1: the inverse twist). Points outside
  /// the ribbon, and unmapped points, are returned unchanged.
  /// \param p a point on the mesh
  /// \param direction +1 or -1
  /// \return the twisted point
  Barycentric_point apply(const Barycentric_point& p, int direction = 1) const {
    if(!p.is_mapped()) return p;
    const internal::Indexed_mesh& m = *m_;
    const int h = m.find_halfedge(p.from, p.to);
    if(h == internal::Indexed_mesh::null || m.is_boundary(h)) throw Invalid_input("Dehn twist: point on no face of the surface");
    const int f = m.face(h);
    if(slot_[f] < 0) return p;
    // Cylinder coordinates by barycentric interpolation of the face's lifted corners.
    const int k = slot_[f];
    const int third = m.target(m.next(h));
    const double w[3] = {1.0 - p.alpha - p.beta, p.alpha, p.beta};
    const int corners[3] = {p.from, p.to, third};
    double s = 0, u = 0;
    for(int i = 0; i < 3; ++i) {
      const int c = corner_index(k, corners[i]);
      s += w[i] * tri_s_[3 * k + c];
      u += w[i] * tri_u_[3 * k + c];
    }
    u = std::min(1.0, std::max(0.0, u));
    return locate(s + direction * u, u, p);
  }

  /// Applies the twist to every point of a vertex-to-point map into the mesh: the map
  /// T_gamma o F (direction +1) or T_gamma^{-1} o F.
  /// \param F a map whose target is the mesh of the twist (same vertex and halfedge indices)
  /// \param direction +1 or -1
  /// \return the composed map, on the same target mesh. Complexity: O(|V_A|).
  Vertex_to_point_map compose(const Vertex_to_point_map& F, int direction = 1) const {
    const internal::Indexed_mesh& t = F.target_mesh();
    if(t.num_vertices() != m_->num_vertices() || t.num_halfedges() != m_->num_halfedges() ||
       t.target_of != m_->target_of) {
      std::ostringstream s;
      s << "Dehn twist: the map's target mesh (" << t.num_vertices() << " vertices) is not the twisted surface ("
        << m_->num_vertices() << " vertices)";
      throw Invalid_input(s.str());
    }
    std::vector<Barycentric_point> points(F.points().size());
    for(std::size_t v = 0; v < points.size(); ++v) points[v] = apply(F.point(v), direction);
    return Vertex_to_point_map(F.number_of_source_vertices(), F.shared_target_mesh(), std::move(points), F.options());
  }

  /// Number of points that `apply()` could not locate exactly and snapped to the nearest
  /// ribbon triangle (0 in exact arithmetic; rounding at triangle edges only).
  /// \return the number of snapped points
  std::size_t snapped() const { return snapped_; }

private:
  int corner_index(int k, int v) const {
    for(int c = 0; c < 3; ++c)
      if(tri_v_[3 * k + c] == v) return c;
    return 0;
  }

  // Builds the ribbon on one side; returns false with a reason if it is not an annulus or its
  // parametrization is not injective.
  // One side of the ribbon: its triangles, their corners and the corners' lifted coordinates
  // (s along gamma, t from 0 on gamma to 1 on the far boundary).
  struct Side {
    int rings = 0;
    std::vector<int> faces, corners;
    std::vector<double> s, t;
  };

  bool build(bool left, int rings, std::string& why, Side& out) {
    const internal::Indexed_mesh& m = *m_;
    out = Side();
    // Orient so that the ribbon is on the left of the working cycle c.
    std::vector<int> c = gamma_;
    if(!left) {
      std::reverse(c.begin(), c.end());
      for(int& h : c) h = internal::Indexed_mesh::opposite(h);
    }
    const std::size_t n = c.size();
    std::vector<int> on_cycle(m.num_vertices(), -1);
    for(std::size_t i = 0; i < n; ++i) on_cycle[m.source(c[i])] = static_cast<int>(i);
    // Faces in the left sector at every cycle vertex: from the outgoing halfedge c[i]
    // counterclockwise to the opposite of the incoming halfedge c[i-1].
    // Vertices within `rings` edges of the cycle on its left: breadth first from the left
    // neighbours of the cycle, never through the cycle itself.
    std::vector<char> in(m.num_faces(), 0), right_side(m.num_faces(), 0);
    std::vector<int> depth(m.num_vertices(), -1), queue;
    for(std::size_t i = 0; i < n; ++i) depth[m.source(c[i])] = 0;
    for(std::size_t i = 0; i < n; ++i) {
      const int out = c[i], stop = internal::Indexed_mesh::opposite(c[(i + n - 1) % n]);
      for(int g = out; g != stop; g = m.ccw_rotated(g)) {
        in[m.face(g)] = 1;
        if(g == out) continue;
        if(depth[m.target(g)] == 0) {
          why = "an edge beside the cycle joins two of its vertices";
          return false;
        }
        if(depth[m.target(g)] < 0) {
          depth[m.target(g)] = 1;
          queue.push_back(m.target(g));
        }
      }
      for(int g = stop; g != out; g = m.ccw_rotated(g)) right_side[m.face(g)] = 1;
    }
    for(std::size_t q = 0; q < queue.size(); ++q) {
      const int v = queue[q];
      if(depth[v] >= rings) continue;
      int g = m.out_halfedge[v], first = g;
      do {
        if(depth[m.target(g)] < 0) {
          depth[m.target(g)] = depth[v] + 1;
          queue.push_back(m.target(g));
        }
        g = m.cw_rotated(g);
      } while(g != first);
    }
    for(int f = 0; f < m.num_faces(); ++f) {
      const std::array<int, 3> tri = m.triangle(f);
      if(depth[tri[0]] >= 0 && depth[tri[1]] >= 0 && depth[tri[2]] >= 0 &&
         std::max({depth[tri[0]], depth[tri[1]], depth[tri[2]]}) > 0)
        in[f] = 1;
    }
    for(int f = 0; f < m.num_faces(); ++f)
      if(in[f] && right_side[f]) {
        why = "the ribbon reaches the cycle from its other side";
        return false;
      }
    // Annulus check: connected, Euler characteristic 0, two boundary cycles, one of them c.
    if(internal::face_components(m, in, 1) != 1) {
      why = "the triangles beside the cycle are not connected";
      return false;
    }
    if(internal::region_euler_characteristic(m, in) != 0) {
      why = "the triangles beside the cycle do not form an annulus (Euler characteristic " +
            std::to_string(internal::region_euler_characteristic(m, in)) + ")";
      return false;
    }
    const std::vector<std::vector<int>> boundary = internal::region_boundary(m, in);
    // The cycle c has the ribbon on its left: its halfedges are boundary halfedges of the region.
    if(boundary.size() != 2) {
      why = "the triangles beside the cycle have " + std::to_string(boundary.size()) + " boundary cycles, expected 2";
      return false;
    }
    int inner = -1;
    for(int b = 0; b < 2; ++b)
      if(std::find(boundary[b].begin(), boundary[b].end(), c[0]) != boundary[b].end()) inner = b;
    if(inner < 0 || boundary[inner].size() != n) {
      why = "the cycle is not a boundary of its ribbon";
      return false;
    }
    const std::vector<int>& outer = boundary[1 - inner];
    if(!internal::is_simple_cycle(m, outer)) {
      why = "the far boundary of the ribbon is not a simple cycle";
      return false;
    }
    for(int h : outer)
      if(on_cycle[m.source(h)] >= 0) {
        why = "the far boundary of the ribbon touches the cycle";
        return false;
      }

    // Parametrization over the cylinder in the lifted coordinate s (period 1), t = 0 on c,
    // t = 1 on the outer boundary. Cycle vertices: s by arclength on c.
    std::vector<double> cum(n + 1, 0.0);
    for(std::size_t i = 0; i < n; ++i) cum[i + 1] = cum[i] + m.length(c[i]);
    length_ = cum[n];
    if(!(length_ > 0)) {
      why = "the cycle has zero length";
      return false;
    }
    const int nv = m.num_vertices();
    std::vector<double> sigma(nv, 0.0), t(nv, 0.0);
    std::vector<int> role(nv, -1); // 0 cycle, 1 outer, 2 interior of the ribbon
    for(std::size_t i = 0; i < n; ++i) {
      sigma[m.source(c[i])] = cum[i] / length_;
      role[m.source(c[i])] = 0;
    }
    // Outer boundary: traversed with the ribbon on its left it runs against c; s decreases
    // along it by arclength, shifted to line up with its neighbours on c.
    const std::size_t no = outer.size();
    std::vector<double> ocum(no + 1, 0.0);
    for(std::size_t i = 0; i < no; ++i) ocum[i + 1] = ocum[i] + m.length(outer[i]);
    for(int h : outer) {
      role[m.source(h)] = 1;
      t[m.source(h)] = 1;
    }
    // Lift helpers: the circular mean of the cycle neighbours of each outer vertex.
    auto circular_mean = [](const std::vector<double>& xs) {
      double a = 0, b = 0;
      for(double x : xs) {
        a += std::cos(2 * M_PI * x);
        b += std::sin(2 * M_PI * x);
      }
      double r = std::atan2(b, a) / (2 * M_PI);
      return r < 0 ? r + 1 : r;
    };
    std::vector<double> shifts;
    for(std::size_t i = 0; i < no; ++i) {
      const int v = m.source(outer[i]);
      std::vector<double> nb;
      int g = m.out_halfedge[v], first = g;
      do {
        if(role[m.target(g)] == 0 && (in[m.face(g)] || in[m.face(internal::Indexed_mesh::opposite(g))]))
          nb.push_back(sigma[m.target(g)]);
        g = m.cw_rotated(g);
      } while(g != first);
      if(!nb.empty()) {
        double x = circular_mean(nb) + ocum[i] / ocum[no];
        shifts.push_back(x - std::floor(x));
      }
    }
    const double shift = shifts.empty() ? 0.0 : circular_mean(shifts);
    for(std::size_t i = 0; i < no; ++i) {
      double x = shift - ocum[i] / ocum[no];
      sigma[m.source(outer[i])] = x - std::floor(x);
    }
    // Interior vertices of the ribbon.
    std::vector<int> interior;
    for(int f = 0; f < m.num_faces(); ++f) {
      if(!in[f]) continue;
      for(int v : m.triangle(f))
        if(role[v] < 0) {
          role[v] = 2;
          interior.push_back(v);
        }
    }
    // Provisional circle values of interior vertices (for the branch choice only): circular
    // mean of their already placed neighbours, propagated breadth first.
    {
      std::vector<char> placed(nv, 0);
      for(int v = 0; v < nv; ++v) placed[v] = role[v] == 0 || role[v] == 1;
      bool progress = true;
      while(progress) {
        progress = false;
        for(int v : interior) {
          if(placed[v]) continue;
          std::vector<double> nb;
          int g = m.out_halfedge[v], first = g;
          do {
            if(placed[m.target(g)]) nb.push_back(sigma[m.target(g)]);
            g = m.cw_rotated(g);
          } while(g != first);
          if(!nb.empty()) {
            sigma[v] = circular_mean(nb);
            placed[v] = 1;
            progress = true;
          }
        }
      }
    }
    // The lifted difference of an edge u -> w of the ribbon: sigma_w - sigma_u + k, k integer,
    // the branch in [-1/2, 1/2); edges of c use their exact arclength fraction.
    std::vector<double> cycle_step(m.num_halfedges(), std::numeric_limits<double>::quiet_NaN());
    for(std::size_t i = 0; i < n; ++i) {
      cycle_step[c[i]] = m.length(c[i]) / length_;
      cycle_step[internal::Indexed_mesh::opposite(c[i])] = -m.length(c[i]) / length_;
    }
    auto lifted_step = [&](int h) {
      if(!std::isnan(cycle_step[h])) return cycle_step[h];
      const double d = sigma[m.target(h)] - sigma[m.source(h)];
      return d - std::floor(d + 0.5);
    };
    // Each ribbon triangle must be closed for the lifted steps (else the branch choice failed).
    for(int f = 0; f < m.num_faces(); ++f) {
      if(!in[f]) continue;
      const int h = m.face_halfedge[f];
      const double sum = lifted_step(h) + lifted_step(m.next(h)) + lifted_step(m.next(m.next(h)));
      if(std::abs(sum) > 1e-9) {
        why = "a triangle of the ribbon spans more than half the cycle (ribbon too wide)";
        return false;
      }
    }
    // Tutte solve on the universal cover: deg(v) s_v - sum_w (s_w + k_vw) = 0 for interior v,
    // with k_vw = lifted_step(v -> w) - (sigma_w - sigma_v); same for t without jumps.
    if(!interior.empty()) {
      std::vector<int> row(nv, -1);
      for(std::size_t i = 0; i < interior.size(); ++i) row[interior[i]] = static_cast<int>(i);
      std::vector<Eigen::Triplet<double>> trip;
      Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(interior.size()), 2);
      for(int v : interior) {
        int g = m.out_halfedge[v], first = g, deg = 0;
        do {
          const int w = m.target(g);
          ++deg;
          const double k = lifted_step(g) - (sigma[w] - sigma[v]);
          rhs(row[v], 0) += k;
          if(row[w] >= 0)
            trip.emplace_back(row[v], row[w], -1.0);
          else {
            rhs(row[v], 0) += sigma[w];
            rhs(row[v], 1) += t[w];
          }
          g = m.cw_rotated(g);
        } while(g != first);
        trip.emplace_back(row[v], row[v], static_cast<double>(deg));
      }
      // Interior vertices of the ribbon have all their neighbours in the ribbon's closure,
      // since all their faces are ribbon faces.
      Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(interior.size()), static_cast<Eigen::Index>(interior.size()));
      A.setFromTriplets(trip.begin(), trip.end());
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
      if(solver.info() != Eigen::Success) {
        why = "the ribbon's parametrization system is singular";
        return false;
      }
      const Eigen::MatrixXd x = solver.solve(rhs);
      for(int v : interior) {
        sigma[v] = x(row[v], 0); // lifted, may leave [0, 1): fine, steps are recomputed below
        t[v] = x(row[v], 1);
      }
      // Re-wrap the interior values and recompute steps from the solved positions.
      for(int v : interior) sigma[v] -= std::floor(sigma[v]);
    }
    // Per ribbon triangle: its corners and their lifted (s, t).
    for(int f = 0; f < m.num_faces(); ++f) {
      if(!in[f]) continue;
      const int h = m.face_halfedge[f];
      const int hs[3] = {h, m.next(h), m.next(m.next(h))};
      double s = sigma[m.source(hs[0])];
      double ss[3], tt[3];
      for(int i = 0; i < 3; ++i) {
        ss[i] = s;
        tt[i] = t[m.source(hs[i])];
        s += lifted_step(hs[i]);
      }
      // Orientation in the (s, t) plane must be positive (t grows to the left of c).
      const double area = (ss[1] - ss[0]) * (tt[2] - tt[0]) - (ss[2] - ss[0]) * (tt[1] - tt[0]);
      if(!(area > 0)) {
        why = "the ribbon's parametrization folds over (triangle " + std::to_string(f) + ")";
        return false;
      }
      out.faces.push_back(f);
      for(int i = 0; i < 3; ++i) {
        out.corners.push_back(m.source(hs[i]));
        // On the right side the working cycle runs against gamma: s along gamma is -s.
        out.s.push_back(left ? ss[i] : -ss[i]);
        out.t.push_back(tt[i]);
      }
    }
    return true;
  }

  // Joins the sides into one ribbon with the transversal coordinate u: 0 on the right boundary,
  // 1 on the left one; with both sides gamma runs along u = 1/2.
  void assemble(const Side* sides, bool both) {
    const internal::Indexed_mesh& m = *m_;
    faces_.clear();
    slot_.assign(m.num_faces(), -1);
    tri_v_.clear();
    tri_s_.clear();
    tri_u_.clear();
    for(int side = 0; side < 2; ++side) {
      if((side == 0 ? left_rings_ : right_rings_) == 0) continue;
      const Side& sd = sides[side];
      for(std::size_t k = 0; k < sd.faces.size(); ++k) {
        slot_[sd.faces[k]] = static_cast<int>(faces_.size());
        faces_.push_back(sd.faces[k]);
        for(int i = 0; i < 3; ++i) {
          const double t = sd.t[3 * k + i];
          tri_v_.push_back(sd.corners[3 * k + i]);
          tri_s_.push_back(sd.s[3 * k + i]);
          tri_u_.push_back(both ? (side == 0 ? 0.5 + 0.5 * t : 0.5 - 0.5 * t) : (side == 0 ? t : 1.0 - t));
        }
      }
    }
    // Buckets over s in [0, 1) for point location.
    buckets_.assign(bucket_count(), {});
    for(std::size_t k = 0; k < faces_.size(); ++k) {
      const double lo = std::min({tri_s_[3 * k], tri_s_[3 * k + 1], tri_s_[3 * k + 2]});
      const double hi = std::max({tri_s_[3 * k], tri_s_[3 * k + 1], tri_s_[3 * k + 2]});
      const long b0 = static_cast<long>(std::floor(lo * bucket_count())), b1 = static_cast<long>(std::floor(hi * bucket_count()));
      for(long b = b0; b <= b1; ++b) {
        const long wrapped = ((b % static_cast<long>(bucket_count())) + static_cast<long>(bucket_count())) % static_cast<long>(bucket_count());
        buckets_[static_cast<std::size_t>(wrapped)].push_back(static_cast<int>(k));
      }
    }
  }

  std::size_t bucket_count() const { return std::max<std::size_t>(16, faces_.size()); }

  // Finds the ribbon triangle containing (s mod 1, u) and returns the point there.
  Barycentric_point locate(double s, double u, const Barycentric_point& fallback) const {
    s -= std::floor(s);
    const std::size_t b = std::min(bucket_count() - 1, static_cast<std::size_t>(s * bucket_count()));
    double best = -std::numeric_limits<double>::infinity();
    int best_k = -1;
    double best_w[3] = {0, 0, 0};
    for(int k : buckets_[b]) {
      const double* S = &tri_s_[3 * static_cast<std::size_t>(k)];
      const double* U = &tri_u_[3 * static_cast<std::size_t>(k)];
      // The triangle's lift may sit one period off.
      const double base = std::floor(std::min({S[0], S[1], S[2]}));
      for(double shift : {-base, -base + 1.0, -base - 1.0}) {
        const double x = s - shift;
        const double det = (S[1] - S[0]) * (U[2] - U[0]) - (S[2] - S[0]) * (U[1] - U[0]);
        if(det == 0) continue;
        const double w1 = ((x - S[0]) * (U[2] - U[0]) - (S[2] - S[0]) * (u - U[0])) / det;
        const double w2 = ((S[1] - S[0]) * (u - U[0]) - (x - S[0]) * (U[1] - U[0])) / det;
        const double w0 = 1 - w1 - w2;
        const double worst = std::min({w0, w1, w2});
        if(worst > best) {
          best = worst;
          best_k = k;
          best_w[0] = w0;
          best_w[1] = w1;
          best_w[2] = w2;
        }
      }
    }
    if(best_k < 0) return fallback;
    if(best < -1e-9) ++snapped_;
    // Clamp into the triangle and express along the halfedge corner0 -> corner1.
    double w[3];
    double sum = 0;
    for(int i = 0; i < 3; ++i) sum += (w[i] = std::max(0.0, best_w[i]));
    for(double& x : w) x /= sum;
    Barycentric_point p;
    p.from = tri_v_[3 * static_cast<std::size_t>(best_k)];
    p.to = tri_v_[3 * static_cast<std::size_t>(best_k) + 1];
    p.alpha = w[1];
    p.beta = w[2];
    return p;
  }

  const internal::Indexed_mesh* m_;
  std::vector<int> gamma_;
  int left_rings_ = 0, right_rings_ = 0;
  double length_ = 0;
  std::vector<int> faces_, slot_;
  std::vector<int> tri_v_;          // 3 per ribbon triangle, in face order (halfedge h, next, next)
  std::vector<double> tri_s_, tri_u_; // lifted cylinder coordinates of the corners
  std::vector<std::vector<int>> buckets_;
  mutable std::size_t snapped_ = 0;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// The map T_gamma o F for a vertex-to-point map F from A into B and the Dehn twist of B along
/// basis loop `k` of `basis_b` (thesis 3.4.2): its homology map is T_{e_k} M_F with
/// `dehn_twist_matrix_along_basis_loop(omega_b, k)`. Throws `Invalid_input` for a loop index
/// out of range, a map whose target is not the mesh of `basis_b`, or no ribbon.
/// \param F the map from A into B
/// \param basis_b a homology basis of B
/// \param k index of the basis loop of B
/// \param direction +1 (the twist) or -1 (its inverse)
/// \param rings the largest ribbon width in rings of triangles
/// \return the twisted map T_gamma o F, on the target mesh of `F`
/// \tparam TargetGraph the mesh type of the basis of B
/// Complexity: O(size of the ribbon) to build it, then one bucketed point location in the ribbon
///   per mapped vertex of `F` (points outside it are copied).
template <class TargetGraph>
Vertex_to_point_map dehn_twist_of_map(const Vertex_to_point_map& F, const Homology_basis<TargetGraph>& basis_b, int k,
                                      int direction = 1, int rings = 6) {
  const Ribbon_twist twist(basis_b.indexed_mesh(), simple_basis_cycle(basis_b, k), rings);
  return twist.compose(F, direction);
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_MAPPING_CLASS_H
