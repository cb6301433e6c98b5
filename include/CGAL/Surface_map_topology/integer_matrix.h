// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Small dense integer matrices (intersection forms, homology and cohomology maps) and the
// exact arithmetic that checks them. Entries are stored as 64-bit integers; every product,
// determinant and inverse is computed with arbitrary-precision integers so that no check can
// be fooled by overflow or rounding.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_INTEGER_MATRIX_H
#define CGAL_SURFACE_MAP_TOPOLOGY_INTEGER_MATRIX_H

#include <CGAL/Surface_map_topology/exceptions.h>

#include <boost/multiprecision/cpp_int.hpp>
#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// Dense integer matrix used for intersection forms and homology maps.
using Integer_matrix = Eigen::Matrix<std::int64_t, Eigen::Dynamic, Eigen::Dynamic>;
/// \ingroup PkgSurfaceMapTopologyRef
/// Dense integer column vector (coefficients of a homology class in a basis).
using Integer_vector = Eigen::Matrix<std::int64_t, Eigen::Dynamic, 1>;

/// Arbitrary-precision integer used by the exact checks.
using Exact_integer = boost::multiprecision::cpp_int;

namespace internal {

using Exact_matrix = std::vector<std::vector<Exact_integer>>;

inline Exact_matrix to_exact(const Integer_matrix& m) {
  Exact_matrix e(m.rows(), std::vector<Exact_integer>(m.cols()));
  for(Eigen::Index i = 0; i < m.rows(); ++i)
    for(Eigen::Index j = 0; j < m.cols(); ++j) e[i][j] = m(i, j);
  return e;
}

inline Exact_matrix exact_product(const Exact_matrix& a, const Exact_matrix& b) {
  const std::size_t n = a.size(), k = b.size(), m = k ? b[0].size() : 0;
  Exact_matrix c(n, std::vector<Exact_integer>(m));
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t l = 0; l < k; ++l) {
      if(a[i][l] == 0) continue;
      for(std::size_t j = 0; j < m; ++j) c[i][j] += a[i][l] * b[l][j];
    }
  return c;
}

inline Exact_matrix exact_transpose(const Exact_matrix& a) {
  const std::size_t n = a.size(), m = n ? a[0].size() : 0;
  Exact_matrix t(m, std::vector<Exact_integer>(n));
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < m; ++j) t[j][i] = a[i][j];
  return t;
}

/// Converts back to 64-bit entries; throws if an entry does not fit.
inline Integer_matrix from_exact(const Exact_matrix& e) {
  const Eigen::Index n = static_cast<Eigen::Index>(e.size());
  const Eigen::Index m = n ? static_cast<Eigen::Index>(e[0].size()) : 0;
  Integer_matrix r(n, m);
  const Exact_integer lo = std::numeric_limits<std::int64_t>::min();
  const Exact_integer hi = std::numeric_limits<std::int64_t>::max();
  for(Eigen::Index i = 0; i < n; ++i)
    for(Eigen::Index j = 0; j < m; ++j) {
      if(e[i][j] < lo || e[i][j] > hi)
        throw Numerical_error("integer matrix entry does not fit into 64 bits");
      r(i, j) = static_cast<std::int64_t>(e[i][j]);
    }
  return r;
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Exact determinant of a square integer matrix (fraction-free Bareiss elimination).
/// \pre `m` is square. Complexity: O(n^3) big-integer operations.
/// \param m a square integer matrix
/// \return det(m), exact
inline Exact_integer exact_determinant(const Integer_matrix& m) {
  if(m.rows() != m.cols()) throw Invalid_input("determinant of a non-square matrix");
  const std::size_t n = static_cast<std::size_t>(m.rows());
  if(n == 0) return 1;
  internal::Exact_matrix a = internal::to_exact(m);
  Exact_integer sign = 1, previous = 1;
  for(std::size_t k = 0; k + 1 < n; ++k) {
    if(a[k][k] == 0) { // pivot: swap in a row with a non-zero entry in column k
      std::size_t p = k + 1;
      while(p < n && a[p][k] == 0) ++p;
      if(p == n) return 0;
      std::swap(a[k], a[p]);
      sign = -sign;
    }
    for(std::size_t i = k + 1; i < n; ++i)
      for(std::size_t j = k + 1; j < n; ++j)
        a[i][j] = (a[i][j] * a[k][k] - a[i][k] * a[k][j]) / previous; // exact division
    previous = a[k][k];
  }
  return sign * a[n - 1][n - 1];
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Whether `m` is square and `m^T == -m` (exactly).
/// \param m an integer matrix
/// \return whether `m` is antisymmetric
/// Complexity: O(n^2).
inline bool is_antisymmetric(const Integer_matrix& m) {
  return m.rows() == m.cols() && (m + m.transpose()).isZero();
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Exact product `a * b`; throws `Numerical_error` if an entry of the result exceeds 64 bits.
/// \param a an n x k integer matrix
/// \param b a k x m integer matrix
/// \return `a * b`, exact. Complexity: O(n k m) with exact intermediate sums.
inline Integer_matrix exact_product(const Integer_matrix& a, const Integer_matrix& b) {
  if(a.cols() != b.rows()) throw Invalid_input("matrix product with mismatched sizes");
  return internal::from_exact(internal::exact_product(internal::to_exact(a), internal::to_exact(b)));
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Exact inverse of a unimodular integer matrix (determinant +1 or -1).
/// Throws `Invalid_input` if `m` is not square or not unimodular.
/// Complexity: O(n^3) big-integer operations (fraction-free Gauss-Jordan elimination).
/// \param m a square integer matrix
/// \return m^{-1}, an integer matrix
inline Integer_matrix exact_inverse_unimodular(const Integer_matrix& m) {
  if(m.rows() != m.cols()) throw Invalid_input("inverse of a non-square matrix");
  const Exact_integer det = exact_determinant(m);
  if(det != 1 && det != -1) {
    std::ostringstream s;
    s << "matrix is not unimodular (determinant " << det << ", expected +1 or -1)";
    throw Invalid_input(s.str());
  }
  // Adjugate via Gauss-Jordan on rationals kept as (numerator row, common denominator):
  // with |det| = 1 every entry of the inverse is an integer, so exact rational elimination
  // with big integers and a final exact division by det suffices.
  const std::size_t n = static_cast<std::size_t>(m.rows());
  internal::Exact_matrix a = internal::to_exact(m);
  internal::Exact_matrix inv(n, std::vector<Exact_integer>(n));
  for(std::size_t i = 0; i < n; ++i) inv[i][i] = 1;
  // Integer row reduction (extended Euclid on columns) keeps everything integral.
  for(std::size_t k = 0; k < n; ++k) {
    for(std::size_t i = k + 1; i < n; ++i) {
      while(a[i][k] != 0) { // Euclid between rows k and i on column k
        Exact_integer q = a[k][k] / a[i][k];
        for(std::size_t j = 0; j < n; ++j) {
          a[k][j] -= q * a[i][j];
          inv[k][j] -= q * inv[i][j];
        }
        std::swap(a[k], a[i]);
        std::swap(inv[k], inv[i]);
      }
    }
    // a[k][k] is now +-1 since the matrix is unimodular.
    if(a[k][k] < 0)
      for(std::size_t j = 0; j < n; ++j) { a[k][j] = -a[k][j]; inv[k][j] = -inv[k][j]; }
  }
  for(std::size_t k = n; k-- > 0;) // back substitution on the unit upper-triangular matrix
    for(std::size_t i = 0; i < k; ++i) {
      Exact_integer q = a[i][k];
      if(q == 0) continue;
      for(std::size_t j = 0; j < n; ++j) {
        a[i][j] -= q * a[k][j];
        inv[i][j] -= q * inv[k][j];
      }
    }
  return internal::from_exact(inv);
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Exact check of the symplectic constraint `M^T * omega_b * M == omega_a` (thesis Eq. 3.3/5.5)
/// for a homology map `M` from a surface with intersection form `omega_a` to one with `omega_b`.
/// \param M the 2g x 2g homology map
/// \param omega_a the intersection form of the source basis
/// \param omega_b the intersection form of the target basis
/// \return whether the constraint holds (false for mismatched sizes). Complexity: O(g^3).
inline bool is_symplectic(const Integer_matrix& M, const Integer_matrix& omega_a, const Integer_matrix& omega_b) {
  if(M.rows() != M.cols() || M.rows() != omega_a.rows() || M.rows() != omega_b.rows()) return false;
  const internal::Exact_matrix e = internal::to_exact(M);
  const internal::Exact_matrix lhs =
      internal::exact_product(internal::exact_product(internal::exact_transpose(e), internal::to_exact(omega_b)), e);
  return lhs == internal::to_exact(omega_a);
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Exact check of the dual symplectic constraint `Mbar * omega_a * Mbar^T == omega_b` (thesis Eq. 5.8)
/// for a cohomology map `Mbar`.
/// \param Mbar the cohomology map
/// \param omega_a the intersection form of the source basis
/// \param omega_b the intersection form of the target basis
/// \return whether the constraint holds (false for mismatched sizes). Complexity: O(g^3).
inline bool is_dual_symplectic(const Integer_matrix& Mbar, const Integer_matrix& omega_a, const Integer_matrix& omega_b) {
  if(Mbar.rows() != Mbar.cols() || Mbar.rows() != omega_a.rows() || Mbar.rows() != omega_b.rows()) return false;
  const internal::Exact_matrix e = internal::to_exact(Mbar);
  const internal::Exact_matrix lhs =
      internal::exact_product(internal::exact_product(e, internal::to_exact(omega_a)), internal::exact_transpose(e));
  return lhs == internal::to_exact(omega_b);
}

/// \ingroup PkgSurfaceMapTopologyRef
/// The standard symplectic form J = [[0, I], [-I, 0]] of genus g (2g x 2g).
/// \param g the genus
/// \return J, 2g x 2g
/// Complexity: O(g^2).
inline Integer_matrix standard_symplectic_form(int g) {
  Integer_matrix J = Integer_matrix::Zero(2 * g, 2 * g);
  for(int i = 0; i < g; ++i) {
    J(i, g + i) = 1;
    J(g + i, i) = -1;
  }
  return J;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// A random element S of the symplectic group of `omega` (S omega S^T = omega): a product of
/// `steps` transvections I + l v v^T omega^{-1} with v = e_i or e_i +- e_k and l = +-1, keeping
/// entries at most `max_entry` in absolute value (a step that would exceed it is skipped).
/// For tests and benchmarks; deterministic for a given generator state.
/// \tparam Random a uniform random bit generator such as std::mt19937_64
/// \param omega an antisymmetric unimodular intersection form
/// \param steps the number of transvections
/// \param max_entry the largest absolute value of an entry
/// \param rng the generator
/// \return an integer matrix M with M^T omega M == omega
/// Complexity: O(steps n^2) exact integer operations for a 2g x 2g `omega` (n = 2g); entries grow
///   with `steps`.
template <class Random>
Integer_matrix random_symplectic_matrix(const Integer_matrix& omega, int steps, std::int64_t max_entry, Random& rng) {
  const int n = static_cast<int>(omega.rows());
  const Integer_matrix W = exact_inverse_unimodular(omega);
  Integer_matrix S = Integer_matrix::Identity(n, n);
  std::uniform_int_distribution<int> idx(0, n - 1), coin(0, 1), kind(0, 2);
  for(int s = 0; s < steps; ++s) {
    Integer_vector v = Integer_vector::Zero(n);
    const int i = idx(rng);
    v[i] = 1;
    const int k = kind(rng);
    if(k > 0) {
      int j = idx(rng);
      if(j == i) j = (i + 1) % n;
      v[j] = k == 1 ? 1 : -1;
    }
    const std::int64_t l = coin(rng) ? 1 : -1;
    const Integer_matrix next = (Integer_matrix::Identity(n, n) + l * v * (v.transpose() * W)) * S;
    if(next.cwiseAbs().maxCoeff() <= max_entry) S = next;
  }
  return S;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Writes the matrix as a JSON array of rows.
/// \param m an integer matrix
/// \return the JSON text, for example `[[0,1],[-1,0]]`
/// Complexity: linear in the number of entries.
inline std::string to_json(const Integer_matrix& m) {
  std::ostringstream s;
  s << "[";
  for(Eigen::Index i = 0; i < m.rows(); ++i) {
    s << (i ? ",[" : "[");
    for(Eigen::Index j = 0; j < m.cols(); ++j) s << (j ? "," : "") << m(i, j);
    s << "]";
  }
  s << "]";
  return s.str();
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_INTEGER_MATRIX_H
