// Tests of the supernodal sparse Cholesky factorization (internal/Supernodal_cholesky.h) that
// the harmonic cohomology basis (5.4.3) and the harmonic interpolation (5.4.5) use: solutions
// against Eigen's SimplicialLDLT, residuals, fill against Eigen's (a wrong ordering or a broken
// amalgamation shows up there), determinism, and failure on matrices that are not positive
// definite.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_test.h"

#include <CGAL/Surface_map_topology/internal/Supernodal_cholesky.h>

#include <Eigen/SparseCholesky>

#include <random>
#include <string>
#include <vector>

#define CHECK_MSG(cond, detail) ::smt_test::report(static_cast<bool>(cond), #cond, __FILE__, __LINE__, detail)

namespace {

using Sparse = Eigen::SparseMatrix<double>;
using CGAL::Surface_map_topology::internal::Supernodal_cholesky;

// Laplacian of the triangulated k x k torus grid (6 neighbours per vertex, the connectivity of
// a triangle mesh) with random positive edge weights, the first vertex pinned (removed) so
// that the matrix is positive definite like the cotangent Laplacians of cohomology_basis.h.
Sparse pinned_torus_laplacian(int k, std::mt19937& random) {
  std::uniform_real_distribution<double> weight(0.1, 2.0);
  std::vector<Eigen::Triplet<double>> t;
  const int n = k * k;
  auto id = [k](int i, int j) { return ((i + k) % k) * k + (j + k) % k; };
  auto add_edge = [&](int a, int b) {
    const double w = weight(random);
    const int ra = a - 1, rb = b - 1; // vertex 0 is pinned
    if(ra >= 0) t.emplace_back(ra, ra, w);
    if(rb >= 0) t.emplace_back(rb, rb, w);
    if(ra >= 0 && rb >= 0) t.emplace_back(ra, rb, -w), t.emplace_back(rb, ra, -w);
  };
  for(int i = 0; i < k; ++i)
    for(int j = 0; j < k; ++j) {
      add_edge(id(i, j), id(i + 1, j));
      add_edge(id(i, j), id(i, j + 1));
      add_edge(id(i, j), id(i + 1, j + 1));
    }
  Sparse a(n - 1, n - 1);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

// R^T R + I for a random sparse R: positive definite with an irregular pattern.
Sparse random_spd(int n, int per_column, std::mt19937& random) {
  std::uniform_int_distribution<int> row(0, n - 1);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<Eigen::Triplet<double>> t;
  for(int j = 0; j < n; ++j)
    for(int e = 0; e < per_column; ++e) t.emplace_back(row(random), j, value(random));
  Sparse r(n, n);
  r.setFromTriplets(t.begin(), t.end());
  Sparse identity(n, n);
  identity.setIdentity();
  Sparse a = Sparse(r.transpose() * r) + identity;
  a.makeCompressed();
  return a;
}

void check_against_eigen(const std::string& name, const Sparse& a, int rhs_columns, std::mt19937& random) {
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Eigen::MatrixXd b(a.rows(), rhs_columns);
  for(Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = value(random);
  const Supernodal_cholesky s(a);
  CHECK_MSG(s.info() == Eigen::Success, name);
  if(s.info() != Eigen::Success) return;
  const Eigen::MatrixXd x = s.solve(b);
  const double scale = std::max(b.norm(), 1e-300);
  CHECK_MSG((a * x - b).norm() / scale < 1e-10, name + ": residual " + std::to_string((a * x - b).norm() / scale));
  Eigen::SimplicialLDLT<Sparse> eigen(a);
  CHECK_MSG(eigen.info() == Eigen::Success, name + ": Eigen factorization");
  const Eigen::MatrixXd y = eigen.solve(b);
  CHECK_MSG((x - y).norm() <= 1e-9 * std::max(y.norm(), 1e-300), name + ": differs from Eigen's solution");
  // Same ordering family (minimum degree), so the fill is comparable to Eigen's; merged
  // supernodes add explicit zeros (at most 80% of a small block, 5-10% of a large one).
  const double eigen_entries = static_cast<double>(eigen.matrixL().nestedExpression().nonZeros() + a.rows());
  CHECK_MSG(static_cast<double>(s.factor_entries()) <= 2.0 * eigen_entries + 16,
                name + ": " + std::to_string(s.factor_entries()) + " factor entries, Eigen " +
                    std::to_string(static_cast<long>(eigen_entries)));
  // Deterministic: a second factorization gives the same solution bit for bit.
  const Supernodal_cholesky again(a);
  CHECK_MSG(again.solve(b) == x, name + ": not deterministic");
}

void test_solutions() {
  std::mt19937 random(7);
  for(int k : {2, 3, 5, 17, 60}) check_against_eigen("torus " + std::to_string(k), pinned_torus_laplacian(k, random), 4, random);
  for(int n : {1, 2, 10, 200, 3000}) check_against_eigen("random " + std::to_string(n), random_spd(n, 3, random), 3, random);
  check_against_eigen("dense-ish", random_spd(60, 30, random), 2, random);
  // One right-hand side, many right-hand sides.
  const Sparse a = pinned_torus_laplacian(30, random);
  check_against_eigen("torus 30, 1 column", a, 1, random);
  check_against_eigen("torus 30, 24 columns", a, 24, random);
  // Supernodes and fill: a 60 x 60 torus has far fewer supernodes than columns.
  const Supernodal_cholesky s(pinned_torus_laplacian(60, random));
  CHECK_MSG(s.supernodes() > 0 && s.supernodes() < 3599 / 2, std::to_string(s.supernodes()) + " supernodes");
}

void test_degenerate_input() {
  Supernodal_cholesky empty{Sparse(0, 0)};
  SMT_CHECK(empty.info() == Eigen::Success);
  SMT_CHECK(empty.solve(Eigen::MatrixXd(0, 2)).rows() == 0);
  SMT_CHECK(Supernodal_cholesky(Sparse(3, 4)).info() == Eigen::InvalidInput);
  // Not positive definite: a negative pivot, a zero matrix, a singular Laplacian (no vertex pinned).
  std::mt19937 random(3);
  Sparse indefinite = random_spd(50, 2, random);
  indefinite.coeffRef(17, 17) = -100.0;
  SMT_CHECK(Supernodal_cholesky(indefinite).info() == Eigen::NumericalIssue);
  Sparse zero(5, 5);
  zero.setZero();
  SMT_CHECK(Supernodal_cholesky(zero).info() == Eigen::NumericalIssue);
  std::vector<Eigen::Triplet<double>> t{{0, 0, 1}, {1, 1, 1}, {0, 1, -1}, {1, 0, -1}};
  Sparse singular(2, 2);
  singular.setFromTriplets(t.begin(), t.end());
  SMT_CHECK(Supernodal_cholesky(singular).info() == Eigen::NumericalIssue);
}

} // namespace

int main() {
  test_solutions();
  test_degenerate_input();
  return smt_test::summary();
}
