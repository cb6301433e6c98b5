// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Cohomology bases dual to a homology basis (thesis 2.5.3, 5.4.3):
// - integral combinatorial cocycles a^j with  int_{b_i} a^j = delta_ij, built exactly from the
//   Poincare duals of the basis loops and the inverse of the intersection form;
// - the harmonic representatives h^j = a^j + d phi^j of the same classes, closed on faces and
//   co-closed with respect to the cotangent Hodge star (Gu and Yau), from one sparse Cholesky
//   factorization of the cotangent Laplacian (supernodal, internal/Supernodal_cholesky.h) and
//   2g solves.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_COHOMOLOGY_BASIS_H
#define CGAL_SURFACE_MAP_TOPOLOGY_COHOMOLOGY_BASIS_H

#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/homology_basis.h>
#include <CGAL/Surface_map_topology/integer_matrix.h>
#include <CGAL/Surface_map_topology/intersection_form.h>
#include <CGAL/Surface_map_topology/internal/Indexed_mesh.h>
#include <CGAL/Surface_map_topology/internal/Supernodal_cholesky.h>
#include <CGAL/Surface_map_topology/topology.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// Integer cocycles, one column per basis element, one row per edge of the indexed mesh (value
/// along the edge's reference halfedge 2e).
using Integer_cochains = Eigen::Matrix<long, Eigen::Dynamic, Eigen::Dynamic>;

/// \ingroup PkgSurfaceMapTopologyRef
/// Computes integral cocycles dual to the basis: int_{b_i} a^j = delta_ij exactly (2.5.3).
/// They are A = Xi * Omega^{-1}, where the columns of Xi are the Poincare duals of the loops
/// (see intersection_form.h): int_{b_i} xi_k = omega(b_i, b_k), so int_{b_i} a^j = delta_ij.
/// Complexity: O(g * (|E| + total loop length)).
/// \tparam FaceGraph the mesh type of the basis
/// \param basis a homology basis
/// \return |E| x 2g integers, column j the cocycle a^j
template <class FaceGraph>
Integer_cochains combinatorial_cohomology_basis(const Homology_basis<FaceGraph>& basis) {
  const internal::Indexed_mesh& m = basis.indexed_mesh();
  const Integer_matrix omega_inverse = exact_inverse_unimodular(intersection_form(basis));
  const Eigen::Index n = static_cast<Eigen::Index>(basis.size());
  Integer_cochains xi(m.num_edges(), n);
  for(Eigen::Index k = 0; k < n; ++k) {
    const std::vector<long> d = internal::poincare_dual(m, basis.loop_halfedge_indices(static_cast<std::size_t>(k)));
    for(int e = 0; e < m.num_edges(); ++e) xi(e, k) = d[e];
  }
  return xi * omega_inverse.cast<long>();
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Harmonic cohomology basis dual to a homology basis (5.4.3), with the quantities that
/// certify it.
struct Harmonic_basis {
  /// One column per basis element, one row per edge of the indexed mesh: the value of the
  /// 1-form along the edge's reference halfedge 2e.
  Eigen::MatrixXd forms;
  /// Cotangent weights (discrete Hodge star on primal edges), one per edge.
  std::vector<double> edge_weights;
  /// max_ij |int_{b_i} h^j - delta_ij|.
  double period_residual = 0;
  /// max over faces and j of |sum of h^j around the face| (closedness).
  double closedness_residual = 0;
  /// max over vertices and j of |(d^T W h^j)_v| divided by max_v |(d^T W a^j)_v|
  /// (co-closedness relative to the combinatorial cocycle it started from).
  double coclosedness_residual = 0;
  /// Triangles whose shape was degenerate (area below the tolerance) before mollification.
  std::size_t degenerate_triangles = 0;
  /// Length added to every edge by the intrinsic mollification (0 if none was needed).
  double mollification = 0;
  /// \var factorization_time_s
  /// Seconds spent in the factorization.

  /// \var solve_time_s
  /// Seconds spent in the 2g solves.

  /// Seconds spent on weights and assembly, on the factorization, and on the solves.
  double assembly_time_s = 0, factorization_time_s = 0, solve_time_s = 0;
  /// \return the sum of the three times, in seconds
  double total_time_s() const { return assembly_time_s + factorization_time_s + solve_time_s; }
};

namespace internal {

/// Per-face corner cotangents from edge lengths, after intrinsic mollification: every edge is
/// lengthened by the same delta so that each triangle satisfies the triangle inequality with a
/// margin eps (Sharp and Crane 2020). Degenerate triangles thus get finite cotangents and the
/// Laplacian stays positive semi-definite, instead of producing NaN or infinite weights.
struct Cotangent_weights {
  std::vector<double> weights; // per edge: (cot alpha + cot beta) / 2
  std::size_t degenerate_triangles = 0;
  double delta = 0;
};

inline Cotangent_weights cotangent_weights(const Indexed_mesh& m, double relative_eps = 1e-6) {
  std::vector<double> length(m.num_edges());
  double mean = 0;
  for(int e = 0; e < m.num_edges(); ++e) mean += (length[e] = m.length(Indexed_mesh::halfedge(e)));
  mean /= std::max(1, m.num_edges());
  const double eps = relative_eps * mean;
  Cotangent_weights result;
  double worst_slack = std::numeric_limits<double>::infinity();
  for(int f = 0; f < m.num_faces(); ++f) {
    const int h0 = m.face_halfedge[f], h1 = m.next(h0), h2 = m.next(h1);
    const double a = length[Indexed_mesh::edge(h0)], b = length[Indexed_mesh::edge(h1)], c = length[Indexed_mesh::edge(h2)];
    const double slack = std::min({a + b - c, b + c - a, c + a - b});
    worst_slack = std::min(worst_slack, slack);
    if(slack < eps) ++result.degenerate_triangles;
  }
  result.delta = worst_slack < eps ? eps - worst_slack : 0.0;
  for(double& l : length) l += result.delta;
  result.weights.assign(m.num_edges(), 0.0);
  for(int f = 0; f < m.num_faces(); ++f) {
    const int h[3] = {m.face_halfedge[f], m.next(m.face_halfedge[f]), m.next(m.next(m.face_halfedge[f]))};
    const double l[3] = {length[Indexed_mesh::edge(h[0])], length[Indexed_mesh::edge(h[1])], length[Indexed_mesh::edge(h[2])]};
    // Heron's formula in the numerically stable form (Kahan): 16 A^2 = (a+b+c)(-a+b+c)(a-b+c)(a+b-c).
    const double s16 = (l[0] + l[1] + l[2]) * (-l[0] + l[1] + l[2]) * (l[0] - l[1] + l[2]) * (l[0] + l[1] - l[2]);
    const double area4 = std::sqrt(std::max(s16, 0.0)); // 4 * area
    for(int i = 0; i < 3; ++i) {
      // Angle opposite edge i: cot = (b^2 + c^2 - a^2) / (4 A).
      const double a = l[i], b = l[(i + 1) % 3], c = l[(i + 2) % 3];
      result.weights[Indexed_mesh::edge(h[i])] += 0.5 * (b * b + c * c - a * a) / area4;
    }
  }
  return result;
}

/// Cotangent Laplacian L = d^T W d restricted to the vertices `row` maps to a row (the pinned
/// vertex and isolated vertices map to -1).
inline Eigen::SparseMatrix<double> cotangent_laplacian(const Indexed_mesh& m, const std::vector<double>& w,
                                                       const std::vector<int>& row, int rows) {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(4 * static_cast<std::size_t>(m.num_edges()));
  for(int e = 0; e < m.num_edges(); ++e) {
    const int h = Indexed_mesh::halfedge(e);
    const int s = row[m.source(h)], t = row[m.target(h)];
    if(s >= 0) triplets.emplace_back(s, s, w[e]);
    if(t >= 0) triplets.emplace_back(t, t, w[e]);
    if(s >= 0 && t >= 0) {
      triplets.emplace_back(s, t, -w[e]);
      triplets.emplace_back(t, s, -w[e]);
    }
  }
  Eigen::SparseMatrix<double> L(rows, rows);
  L.setFromTriplets(triplets.begin(), triplets.end());
  return L;
}

/// Divergence d^T W x of an edge 1-form, per vertex.
inline Eigen::MatrixXd divergence(const Indexed_mesh& m, const std::vector<double>& w, const Eigen::MatrixXd& x) {
  Eigen::MatrixXd div = Eigen::MatrixXd::Zero(m.num_vertices(), x.cols());
  for(int e = 0; e < m.num_edges(); ++e) {
    const int h = Indexed_mesh::halfedge(e);
    div.row(m.target(h)) += w[e] * x.row(e);
    div.row(m.source(h)) -= w[e] * x.row(e);
  }
  return div;
}

/// Integral of an edge 1-form (one column per form) along a closed walk.
inline Eigen::RowVectorXd integrate_along(const std::vector<int>& walk, const Eigen::MatrixXd& forms) {
  Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(forms.cols());
  for(int h : walk) {
    if(h & 1)
      sum -= forms.row(Indexed_mesh::edge(h));
    else
      sum += forms.row(Indexed_mesh::edge(h));
  }
  return sum;
}

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Computes the harmonic cohomology basis dual to `basis` (5.4.3): for each loop b_j the
/// unique 1-form h^j with d h^j = 0 on faces (5.9), d^T W h^j = 0 on vertices (5.10, W the
/// cotangent Hodge star) and int_{b_i} h^j = delta_ij (5.11). It starts from the integral
/// cocycles of `combinatorial_cohomology_basis()` and removes their co-exact part by solving
/// L phi^j = -d^T W a^j with one sparse Cholesky factorization of the cotangent Laplacian L
/// (one vertex pinned) and 2g solves; h^j = a^j + d phi^j keeps the periods exactly.
/// \pre the mesh of `basis` is a closed triangle surface (else `Invalid_mesh`).
/// Complexity: one sparse factorization plus 2g solves.
/// \tparam FaceGraph the mesh type of the basis
/// \param basis a homology basis of a closed triangle surface
/// \return the forms with their residuals and timings. Throws `Numerical_error` if the
/// factorization fails.
template <class FaceGraph>
Harmonic_basis harmonic_cohomology_basis(const Homology_basis<FaceGraph>& basis) {
  const internal::Indexed_mesh& m = basis.indexed_mesh();
  internal::require_closed_surface(m, "harmonic cohomology basis");
  Harmonic_basis result;
  if(basis.size() == 0) { // genus 0: H^1 = 0, the basis is empty
    result.forms = Eigen::MatrixXd::Zero(m.num_edges(), 0);
    return result;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Eigen::MatrixXd a = combinatorial_cohomology_basis(basis).template cast<double>();
  internal::Cotangent_weights cot = internal::cotangent_weights(m);
  result.degenerate_triangles = cot.degenerate_triangles;
  result.mollification = cot.delta;
  // Unknowns: every used vertex but the pinned base vertex (the Laplacian's kernel is the
  // constants on a connected surface).
  std::vector<int> row(m.num_vertices(), -1);
  int rows = 0;
  for(int v = 0; v < m.num_vertices(); ++v)
    if(!m.is_isolated(v) && v != basis.base_vertex_index()) row[v] = rows++;
  const Eigen::SparseMatrix<double> L = internal::cotangent_laplacian(m, cot.weights, row, rows);
  const Eigen::MatrixXd div_a = internal::divergence(m, cot.weights, a);
  Eigen::MatrixXd rhs(rows, a.cols());
  for(int v = 0; v < m.num_vertices(); ++v)
    if(row[v] >= 0) rhs.row(row[v]) = -div_a.row(v);
  result.assembly_time_s = internal::seconds_since(t0);

  Eigen::MatrixXd phi_rows;
  if(!internal::solve_positive_definite(L, rhs, phi_rows, result.factorization_time_s, result.solve_time_s))
    throw Numerical_error("factorization of the cotangent Laplacian or the harmonic solve failed");
  const auto t2 = std::chrono::steady_clock::now();
  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(m.num_vertices(), a.cols());
  for(int v = 0; v < m.num_vertices(); ++v)
    if(row[v] >= 0) phi.row(v) = phi_rows.row(row[v]);
  result.forms = a;
  for(int e = 0; e < m.num_edges(); ++e) {
    const int h = internal::Indexed_mesh::halfedge(e);
    result.forms.row(e) += phi.row(m.target(h)) - phi.row(m.source(h));
  }
  result.solve_time_s += internal::seconds_since(t2);
  result.edge_weights = std::move(cot.weights);

  // Certificates: periods, closedness and co-closedness.
  for(std::size_t i = 0; i < basis.size(); ++i) {
    const Eigen::RowVectorXd p = internal::integrate_along(basis.loop_halfedge_indices(i), result.forms);
    for(Eigen::Index j = 0; j < p.size(); ++j)
      result.period_residual = std::max(result.period_residual, std::abs(p(j) - (static_cast<Eigen::Index>(i) == j ? 1.0 : 0.0)));
  }
  for(int f = 0; f < m.num_faces(); ++f) { // without a temporary walk and sum per face
    const int h[3] = {m.face_halfedge[f], m.next(m.face_halfedge[f]), m.next(m.next(m.face_halfedge[f]))};
    for(Eigen::Index j = 0; j < result.forms.cols(); ++j) {
      double sum = 0;
      for(int k = 0; k < 3; ++k)
        sum += (h[k] & 1 ? -1.0 : 1.0) * result.forms(internal::Indexed_mesh::edge(h[k]), j);
      result.closedness_residual = std::max(result.closedness_residual, std::abs(sum));
    }
  }
  const double scale = std::max(div_a.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
  result.coclosedness_residual = internal::divergence(m, result.edge_weights, result.forms).cwiseAbs().maxCoeff() / scale;
  return result;
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_COHOMOLOGY_BASIS_H
