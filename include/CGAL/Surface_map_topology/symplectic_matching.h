// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact integer solver for symplectic cohomology matching (thesis Section 5.4.6, Eqs. 5.15 and
// 5.16): find the integer cohomology matrix Mbar closest to a real target under a Gram metric,
// subject to the dual symplectic constraint Mbar * Omega_A * Mbar^T = Omega_B (Eq. 5.8).
//
// The published implementation hands the problem to a commercial MIQP solver with every entry
// boxed into [-4, 4]. Here no box is assumed: every bound follows from the objective. The
// solver combines an LLL-reduced sphere decoder per column (one Gram matrix for all columns),
// lazily grown candidate lists sorted by cost, and a depth-first branch-and-bound over columns
// with exact integer forward checking of the pairings between columns. See
// doc/Surface_map_topology/symplectic_matching.md for the algorithm.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_SYMPLECTIC_MATCHING_H
#define CGAL_SURFACE_MAP_TOPOLOGY_SYMPLECTIC_MATCHING_H

#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/integer_matrix.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// Outcome of `solve_symplectic_matching()`.
enum class Symplectic_matching_status {
  optimal,          ///< `Mbar` is optimal up to the requested gap.
  time_limit,       ///< Stopped by the time limit; `Mbar` is the best matrix found, `lower_bound` is proven.
  node_limit,       ///< Stopped by the node limit; as for `time_limit`.
  candidate_limit,  ///< The candidate lists would exceed `Symplectic_matching_parameters::candidate_limit`.
  infeasible,       ///< Proven: no integer matrix satisfies the constraint (impossible for valid forms).
  no_solution_found ///< A limit was hit before any feasible matrix was known.
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Name of a status, for messages and JSON output.
/// \param s a status
/// \return its name, for example "optimal"
/// Complexity: constant.
inline std::string to_string(Symplectic_matching_status s) {
  switch(s) {
  case Symplectic_matching_status::optimal: return "optimal";
  case Symplectic_matching_status::time_limit: return "time_limit";
  case Symplectic_matching_status::node_limit: return "node_limit";
  case Symplectic_matching_status::candidate_limit: return "candidate_limit";
  case Symplectic_matching_status::infeasible: return "infeasible";
  case Symplectic_matching_status::no_solution_found: return "no_solution_found";
  }
  return "unknown";
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Parameters of `solve_symplectic_matching()`.
struct Symplectic_matching_parameters {
  /// Wall-clock limit in seconds for the whole solve (checked in every phase).
  double time_limit_s = 60.0;
  /// The solve stops as optimal once `objective - lower_bound <= max(absolute_gap, relative_gap * objective)`.
  double relative_gap = 1e-9;
  /// See `relative_gap`.
  double absolute_gap = 1e-9;
  /// Maximal number of branch-and-bound nodes.
  std::uint64_t node_limit = std::numeric_limits<std::uint64_t>::max();
  /// Maximal total number of candidate column vectors held in memory (about `4 * 2g` bytes each).
  std::size_t candidate_limit = 1000000;
  /// 0: silent; 1: a progress line on `std::cerr` every `progress_interval_s` seconds, and a
  /// summary if the solve took longer than that; 2: also every new incumbent and search round.
  int verbosity = 1;
  /// Seconds between two progress lines.
  double progress_interval_s = 2.0;
  /// Improve every feasible matrix by a descent over symplectic transvections (cheap).
  bool local_search = true;
  /// Share of the work given to the limited-discrepancy dive (the primal heuristic) once the
  /// branch-and-bound has done `heuristic_checkpoint` domain computations: the dive may then
  /// do `heuristic_share / (1 - heuristic_share)` times as many coset searches as the
  /// branch-and-bound does domain computations (clamped to 0.95). 0 turns it off. Work is
  /// counted, not timed, so the result stays deterministic.
  double heuristic_share = 0.5;
  /// Branch-and-bound work (domain computations) before the first share of the dive; later
  /// shares follow at twice, four times, ... this amount.
  std::uint64_t heuristic_checkpoint = 4096;
  /// A column domain of the branch-and-bound is computed by enumerating the affine sublattice
  /// of the vectors that satisfy the pairing constraints when the parent domain holds more than
  /// this many vectors, and by filtering the parent domain otherwise. Both give the same set,
  /// so this only changes speed and memory; the maximum value gives pure filtering of
  /// candidate lists of every column.
  std::size_t sublattice_threshold = 65536;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Result of `solve_symplectic_matching()`. Every returned matrix has been checked exactly
/// with `is_dual_symplectic()`; a matrix that fails the check is never returned.
struct Symplectic_matching_result {
  /// How the search ended (see `Symplectic_matching_status`).
  Symplectic_matching_status status = Symplectic_matching_status::no_solution_found;
  /// Best cohomology matrix found (0 x 0 if none); satisfies `Mbar * omega_a * Mbar^T == omega_b`.
  Integer_matrix Mbar;
  /// Objective `sum_j (m_j - t_j)^T G (m_j - t_j)` of `Mbar` (+infinity if none).
  double objective = std::numeric_limits<double>::infinity();
  /// Proven lower bound on the optimal objective.
  double lower_bound = 0.0;
  /// Relative gap `(objective - lower_bound) / max(objective, 1e-300)`, 0 when optimal and exact.
  double gap = std::numeric_limits<double>::infinity();
  /// Branch-and-bound nodes explored.
  std::uint64_t nodes = 0;
  /// Wall-clock seconds.
  double time_s = 0.0;
  /// Entry-wise rounding of the target, and whether it already satisfies the constraint.
  Integer_matrix rounded;
  /// Whether `rounded` satisfies the constraint exactly.
  bool rounded_is_symplectic = false;
  /// Unconstrained integer optimum (closest lattice vector per column; equals `rounded` when G = I),
  /// its objective (the root lower bound) and whether it already satisfies the constraint.
  Integer_matrix unconstrained;
  /// Objective of `unconstrained`: the root lower bound.
  double unconstrained_objective = std::numeric_limits<double>::infinity();
  /// Whether `unconstrained` satisfies the constraint exactly.
  bool unconstrained_is_symplectic = false;
  /// True iff `Mbar` is non-empty and passed the exact check `is_dual_symplectic`.
  bool symplectic_verified = false;
  /// Number of search rounds (see the user manual) and candidate vectors generated.
  int rounds = 0;
  /// Candidate column vectors generated.
  std::size_t candidates = 0;
  /// Work units (coset searches) spent by the dive's share of the work
  /// (`Symplectic_matching_parameters::heuristic_share`); 0 if the share was never due.
  std::size_t heuristic_work = 0;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// A matching problem in reduced form: minimize `sum_j (m_j - t_j)^T gram (m_j - t_j) + constant`.
struct Symplectic_matching_problem {
  Eigen::MatrixXd gram;   ///< symmetric positive definite, n x n
  Eigen::MatrixXd target; ///< n x n, column j is t_j
  double constant = 0.0;  ///< add to the objective to obtain the original residual
};

namespace internal {

// ------------------------------------------------------------------------------------------
// Clock, limits and progress output shared by all phases of a solve.
// ------------------------------------------------------------------------------------------

class Solve_budget {
public:
  explicit Solve_budget(const Symplectic_matching_parameters& p)
      : params_(p), start_(std::chrono::steady_clock::now()), last_print_(0.0) {}

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  // The time limit is the only time-dependent decision: it stops, it never steers the search.
  bool out_of_time() {
    if(stopped_time_) return true;
    if(elapsed() >= params_.time_limit_s) stopped_time_ = true;
    return stopped_time_;
  }
  bool timed_out() const { return stopped_time_; }
  const Symplectic_matching_parameters& params() const { return params_; }

  // Prints a progress line when one is due (verbosity >= 1).
  void progress(std::uint64_t nodes, double best, double bound, bool force = false) {
    if(params_.verbosity < 1) return;
    const double t = elapsed();
    if(!force && t - last_print_ < params_.progress_interval_s) return;
    if(force && t < params_.progress_interval_s && params_.verbosity < 2) return;
    last_print_ = t;
    std::ostringstream s;
    s << "[symplectic_matching] " << std::fixed << std::setprecision(2) << t << " s, nodes " << nodes
      << ", best " << std::setprecision(6) << best << ", bound " << bound << ", gap ";
    if(std::isfinite(best) && best > 0)
      s << std::setprecision(3) << 100.0 * (best - bound) / best << " %";
    else
      s << (std::isfinite(best) ? "0 %" : "inf");
    std::cerr << s.str() << std::endl;
  }
  void note(const std::string& what) {
    if(params_.verbosity >= 2)
      std::cerr << "[symplectic_matching] " << std::fixed << std::setprecision(3) << elapsed() << " s: " << what
                << std::endl;
  }

private:
  const Symplectic_matching_parameters& params_;
  std::chrono::steady_clock::time_point start_;
  double last_print_;
  bool stopped_time_ = false;
};

// ------------------------------------------------------------------------------------------
// Input validation. User input never aborts: every violation is an Invalid_input naming it.
// ------------------------------------------------------------------------------------------

inline std::string matrix_size(Eigen::Index r, Eigen::Index c) {
  std::ostringstream s;
  s << r << " x " << c;
  return s.str();
}

inline void check_form(const Integer_matrix& omega, const char* name, Eigen::Index n) {
  if(omega.rows() != n || omega.cols() != n)
    throw Invalid_input(std::string(name) + " has size " + matrix_size(omega.rows(), omega.cols()) +
                        ", expected " + matrix_size(n, n));
  for(Eigen::Index i = 0; i < n; ++i)
    for(Eigen::Index j = i; j < n; ++j)
      if(omega(i, j) != -omega(j, i)) {
        std::ostringstream s;
        s << name << " is not antisymmetric: entry (" << i << "," << j << ") = " << omega(i, j) << ", entry ("
          << j << "," << i << ") = " << omega(j, i);
        throw Invalid_input(s.str());
      }
  const Exact_integer det = exact_determinant(omega);
  if(det != 1) { // an antisymmetric determinant is a square, so unimodular means exactly 1
    std::ostringstream s;
    s << name << " is not unimodular (determinant " << det << ", expected 1)";
    throw Invalid_input(s.str());
  }
}

inline void check_finite(const Eigen::MatrixXd& m, const char* name) {
  for(Eigen::Index j = 0; j < m.cols(); ++j)
    for(Eigen::Index i = 0; i < m.rows(); ++i)
      if(!std::isfinite(m(i, j))) {
        std::ostringstream s;
        s << name << " has a non-finite entry at (" << i << "," << j << "): " << m(i, j);
        throw Invalid_input(s.str());
      }
}

inline void validate_matching_input(const Eigen::MatrixXd& gram, const Eigen::MatrixXd& target,
                                    const Integer_matrix& omega_a, const Integer_matrix& omega_b) {
  const Eigen::Index n = gram.rows();
  if(n == 0 || n % 2 != 0 || gram.cols() != n)
    throw Invalid_input("Gram matrix has size " + matrix_size(gram.rows(), gram.cols()) +
                        ", expected n x n with n = 2g > 0");
  if(target.rows() != n || target.cols() != n)
    throw Invalid_input("target has size " + matrix_size(target.rows(), target.cols()) + ", expected " +
                        matrix_size(n, n) + " (size of the Gram matrix)");
  check_finite(gram, "Gram matrix");
  check_finite(target, "target");
  for(Eigen::Index j = 0; j < n; ++j)
    for(Eigen::Index i = 0; i < n; ++i)
      if(std::abs(target(i, j)) > double(1 << 28)) {
        std::ostringstream s;
        s << "target entry (" << i << "," << j << ") = " << target(i, j) << " is too large (limit 2^28)";
        throw Invalid_input(s.str());
      }
  const double scale = std::max(1.0, gram.cwiseAbs().maxCoeff());
  for(Eigen::Index i = 0; i < n; ++i)
    for(Eigen::Index j = i + 1; j < n; ++j)
      if(std::abs(gram(i, j) - gram(j, i)) > 1e-10 * scale) {
        std::ostringstream s;
        s << "Gram matrix is not symmetric: entry (" << i << "," << j << ") = " << gram(i, j) << ", entry (" << j
          << "," << i << ") = " << gram(j, i);
        throw Invalid_input(s.str());
      }
  check_form(omega_a, "omega_a", n);
  check_form(omega_b, "omega_b", n);
}

// ------------------------------------------------------------------------------------------
// The lattice of one column: cost(m) = (m - t)^T G (m - t) = || L^T (m - t) ||^2.
// LLL-reduce the basis L^T (columns) to L^T U; enumerate z with m = U z in the reduced basis,
// where the Gram matrix U^T G U has a well-conditioned Cholesky factor (fewer enumeration
// nodes and stable centers). U is an exact unimodular integer matrix.
// ------------------------------------------------------------------------------------------

using Real = long double;

struct Reduced_lattice {
  int n = 0;
  Integer_matrix U, U_inverse;           // m = U z, z = U^{-1} m
  std::vector<std::vector<Real>> R;      // upper triangular, U^T G U = R^T R
  std::vector<Real> r2;                  // R(i,i)^2
  std::vector<std::vector<Real>> ratio;  // R(i,k) / R(i,i), k > i
  Eigen::MatrixXd gram;                  // the original G (for direct cost evaluation)
  double shortest = 0;                   // min_i (U^T G U)_ii, the scale of one lattice step
};

// Cholesky of a symmetric matrix in long double; returns false if not positive definite.
inline bool cholesky_upper(const std::vector<std::vector<Real>>& A, std::vector<std::vector<Real>>& R) {
  const std::size_t n = A.size();
  R.assign(n, std::vector<Real>(n, 0));
  Real max_diag = 0;
  for(std::size_t i = 0; i < n; ++i) max_diag = std::max(max_diag, A[i][i]);
  for(std::size_t i = 0; i < n; ++i) {
    Real d = A[i][i];
    for(std::size_t k = 0; k < i; ++k) d -= R[k][i] * R[k][i];
    // Relative pivot test: a numerically singular G gives unbounded candidate sets.
    if(!(d > max_diag * Real(1e-14))) return false;
    R[i][i] = std::sqrt(d);
    for(std::size_t j = i + 1; j < n; ++j) {
      Real s = A[i][j];
      for(std::size_t k = 0; k < i; ++k) s -= R[k][i] * R[k][j];
      R[i][j] = s / R[i][i];
    }
  }
  return true;
}

// LLL (delta = 0.99) on the Gram matrix A = B^T B of a basis, in long double, with the
// exact unimodular transform tracked in U (Cohen, A Course in Computational Algebraic Number
// Theory, Algorithm 2.6.3, floating-point form). Size reduction and swaps update the
// Gram-Schmidt coefficients mu and the squared norms of the Gram-Schmidt vectors in O(n)
// each, so lattices of the sublattice enumeration are reduced cheaply. Returns false if U
// would leave a safe range (the caller then falls back to U = I: LLL only improves speed,
// never correctness).
inline bool lll_reduce(std::vector<std::vector<Real>> A, Integer_matrix& U, Integer_matrix& U_inverse) {
  const int n = static_cast<int>(A.size());
  U = Integer_matrix::Identity(n, n);
  U_inverse = Integer_matrix::Identity(n, n); // column operation E on U is E^{-1} on the rows of U^{-1}
  if(n <= 1) return true;
  std::vector<std::vector<Real>> mu(n, std::vector<Real>(n, 0));
  std::vector<Real> B(n, 0);
  const std::int64_t safe = std::int64_t(1) << 30;
  auto reduce = [&](int k, int l) { // b_k -= q b_l
    if(std::abs(mu[k][l]) <= 0.5L) return true;
    const Real qr = std::round(mu[k][l]);
    if(std::abs(qr) > Real(safe)) return false;
    const std::int64_t q = static_cast<std::int64_t>(qr);
    for(int r = 0; r < n; ++r) {
      U(r, k) -= q * U(r, l);
      U_inverse(l, r) += q * U_inverse(k, r);
      if(std::abs(U(r, k)) > safe || std::abs(U_inverse(l, r)) > safe) return false;
    }
    const Real akl = A[k][l];
    for(int i = 0; i < n; ++i) A[k][i] -= qr * A[l][i];
    A[k][k] -= qr * (akl - qr * A[l][l]); // the row update used the old A[k][l]; fix the diagonal
    for(int i = 0; i < n; ++i) A[i][k] = A[k][i];
    mu[k][l] -= qr;
    for(int i = 0; i < l; ++i) mu[k][i] -= qr * mu[l][i];
    return true;
  };
  auto gram_schmidt_row = [&](int k) {
    for(int j = 0; j < k; ++j) {
      Real s = A[k][j];
      for(int i = 0; i < j; ++i) s -= mu[j][i] * mu[k][i] * B[i];
      mu[k][j] = s / B[j];
    }
    Real s = A[k][k];
    for(int j = 0; j < k; ++j) s -= mu[k][j] * mu[k][j] * B[j];
    B[k] = s;
  };
  B[0] = A[0][0];
  const Real delta = 0.99L;
  int k = 1, kmax = 0;
  for(long iterations = 0; k < n; ++iterations) {
    if(iterations > 200000L) return false;
    if(k > kmax) {
      kmax = k;
      gram_schmidt_row(k);
    }
    if(!reduce(k, k - 1)) return false;
    if(B[k] < (delta - mu[k][k - 1] * mu[k][k - 1]) * B[k - 1]) {
      // Swap b_k and b_{k-1}.
      U.col(k).swap(U.col(k - 1));
      U_inverse.row(k).swap(U_inverse.row(k - 1));
      std::swap(A[k], A[k - 1]);
      for(int i = 0; i < n; ++i) std::swap(A[i][k], A[i][k - 1]);
      for(int j = 0; j < k - 1; ++j) std::swap(mu[k][j], mu[k - 1][j]);
      const Real m = mu[k][k - 1];
      const Real Bn = B[k] + m * m * B[k - 1];
      if(!(Bn > 0)) return false;
      mu[k][k - 1] = m * B[k - 1] / Bn;
      B[k] = B[k - 1] * B[k] / Bn;
      B[k - 1] = Bn;
      for(int i = k + 1; i <= kmax; ++i) {
        const Real t = mu[i][k];
        mu[i][k] = mu[i][k - 1] - m * t;
        mu[i][k - 1] = t + mu[k][k - 1] * mu[i][k];
      }
      k = std::max(1, k - 1);
    } else {
      for(int l = k - 2; l >= 0; --l)
        if(!reduce(k, l)) return false;
      ++k;
    }
  }
  return true;
}

inline Reduced_lattice make_reduced_lattice(const Eigen::MatrixXd& gram) {
  const int n = static_cast<int>(gram.rows());
  Reduced_lattice lat;
  lat.n = n;
  lat.gram = 0.5 * (gram + gram.transpose());
  std::vector<std::vector<Real>> A(n, std::vector<Real>(n)), R0;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) A[i][j] = lat.gram(i, j);
  if(!cholesky_upper(A, R0)) throw Invalid_input("Gram matrix is not positive definite");
  // The basis: columns of R0 with G = R0^T R0 (cost = ||R0 (m - t)||^2), given by its Gram matrix G.
  if(!lll_reduce(A, lat.U, lat.U_inverse)) lat.U = lat.U_inverse = Integer_matrix::Identity(n, n);
  // Reduced Gram matrix from the exact U (not from the drifting floating-point basis).
  std::vector<std::vector<Real>> GU(n, std::vector<Real>(n, 0)), Gr(n, std::vector<Real>(n, 0));
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
      for(int k = 0; k < n; ++k) GU[i][j] += A[i][k] * Real(lat.U(k, j));
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
      for(int k = 0; k < n; ++k) Gr[i][j] += Real(lat.U(k, i)) * GU[k][j];
  if(!cholesky_upper(Gr, lat.R)) throw Invalid_input("Gram matrix is not positive definite");
  lat.r2.resize(n);
  lat.ratio.assign(n, std::vector<Real>(n, 0));
  lat.shortest = std::numeric_limits<double>::infinity();
  for(int i = 0; i < n; ++i) {
    lat.r2[i] = lat.R[i][i] * lat.R[i][i];
    for(int k = i + 1; k < n; ++k) lat.ratio[i][k] = lat.R[i][k] / lat.R[i][i];
    lat.shortest = std::min(lat.shortest, static_cast<double>(Gr[i][i]));
  }
  return lat;
}

// Direct objective of one column, evaluated in the original coordinates so that every
// reported cost is computed the same way, whatever path produced the vector.
template <class IntVec>
double column_cost(const Eigen::MatrixXd& gram, const IntVec& m, const Eigen::VectorXd& t) {
  const Eigen::Index n = t.size();
  Eigen::VectorXd d(n);
  for(Eigen::Index i = 0; i < n; ++i) d[i] = static_cast<double>(m[i]) - t[i];
  return d.dot(gram * d);
}

inline double matrix_cost(const Eigen::MatrixXd& gram, const Integer_matrix& M, const Eigen::MatrixXd& T) {
  double c = 0;
  for(Eigen::Index j = 0; j < M.cols(); ++j) {
    Eigen::VectorXd col = T.col(j);
    c += column_cost(gram, M.col(j), col);
  }
  return c;
}

// Schnorr-Euchner enumeration of all z with ||R (z - s)||^2 <= radius, visiting each level in
// order of increasing distance to its center, so a failed level ends that level (thesis-free
// classic: Schnorr & Euchner 1994; Agrell et al. 2002). `visit(z, dist)` returns the new radius
// (CVP search shrinks it); a negative return aborts. `keep_going()` is polled periodically.
template <class Visit, class Keep_going>
void schnorr_euchner(const Reduced_lattice& lat, const std::vector<Real>& s, Real radius, Visit visit,
                     Keep_going keep_going) {
  const int n = lat.n;
  std::vector<Real> center(n), dist(n + 1, 0);
  std::vector<std::int64_t> z(n), base(n), step(n);
  std::vector<int> dir(n);
  auto init_level = [&](int i) {
    Real c = s[i];
    for(int k = i + 1; k < n; ++k) c -= lat.ratio[i][k] * (Real(z[k]) - s[k]);
    center[i] = c;
    base[i] = static_cast<std::int64_t>(std::llround(c));
    dir[i] = (c >= Real(base[i])) ? 1 : -1;
    step[i] = 0;
    z[i] = base[i];
  };
  auto next_sibling = [&](int i) { // offsets 0, +d, -d, +2d, -2d, ... (d toward the center)
    ++step[i];
    const std::int64_t k = (step[i] + 1) / 2;
    z[i] = base[i] + ((step[i] % 2 == 1) ? dir[i] * k : -dir[i] * k);
  };
  int i = n - 1;
  init_level(i);
  std::uint64_t counter = 0;
  for(;;) {
    if((++counter & 0x3fff) == 0 && !keep_going()) return;
    const Real y = Real(z[i]) - center[i];
    const Real d = dist[i + 1] + lat.r2[i] * y * y;
    if(d <= radius) {
      if(i == 0) {
        radius = visit(z, d);
        if(radius < 0) return;
        next_sibling(0);
      } else {
        dist[i] = d;
        --i;
        init_level(i);
      }
    } else {
      if(++i == n) return;
      next_sibling(i);
    }
  }
}

// Target of column t in reduced coordinates: s = U^{-1} t.
inline std::vector<Real> reduced_target(const Reduced_lattice& lat, const Eigen::VectorXd& t) {
  std::vector<Real> s(lat.n, 0);
  for(int i = 0; i < lat.n; ++i)
    for(int k = 0; k < lat.n; ++k) s[i] += Real(lat.U_inverse(i, k)) * Real(t[k]);
  return s;
}

// m = U z, exactly; returns false if an entry would exceed the candidate entry range.
inline bool lift(const Reduced_lattice& lat, const std::vector<std::int64_t>& z, std::vector<std::int64_t>& m) {
  const std::int64_t limit = std::int64_t(1) << 30;
  m.assign(lat.n, 0);
  for(int i = 0; i < lat.n; ++i) {
    Real approx = 0, magnitude = 0;
    for(int k = 0; k < lat.n; ++k) {
      approx += Real(lat.U(i, k)) * Real(z[k]);
      magnitude += std::abs(Real(lat.U(i, k)) * Real(z[k]));
    }
    // Every partial sum is bounded by `magnitude`, so the exact int64 sum below cannot overflow.
    if(std::abs(approx) > Real(limit) || magnitude > Real(4.0e18)) return false;
    std::int64_t v = 0;
    for(int k = 0; k < lat.n; ++k) v += lat.U(i, k) * z[k];
    m[i] = v;
  }
  return true;
}

// Closest lattice point of one column (the unconstrained optimum): cost and vector.
inline std::pair<double, std::vector<std::int64_t>> closest_vector(const Reduced_lattice& lat, const Eigen::VectorXd& t,
                                                                   Solve_budget& budget) {
  const std::vector<Real> s = reduced_target(lat, t);
  std::vector<std::int64_t> best_z;
  schnorr_euchner(
      lat, s, std::numeric_limits<Real>::infinity(),
      [&](const std::vector<std::int64_t>& z, Real d) {
        best_z = z;
        return d * (1 - Real(1e-12)); // shrink: only strictly better points from now on
      },
      [&] { return !budget.out_of_time(); });
  std::vector<std::int64_t> m;
  if(best_z.empty() || !lift(lat, best_z, m)) {
    if(budget.timed_out()) return {std::numeric_limits<double>::infinity(), {}};
    throw Numerical_error("closest-vector search failed (target too large for 32-bit candidates)");
  }
  return {column_cost(lat.gram, m, t), m};
}

// ------------------------------------------------------------------------------------------
// Candidate lists: all integer vectors of one column with cost <= `complete`, sorted by cost.
// Grown lazily by re-enumerating with a larger radius and appending only the new shell.
// ------------------------------------------------------------------------------------------

struct Candidate_list {
  int n = 0;
  std::vector<std::int32_t> coords; // candidate i occupies coords[i*n .. i*n+n)
  std::vector<double> cost;         // ascending
  double complete = -std::numeric_limits<double>::infinity();
  double min_cost = 0;
  std::int64_t max_abs = 0;
  std::size_t size() const { return cost.size(); }
  const std::int32_t* at(std::size_t i) const { return coords.data() + i * std::size_t(n); }
};

enum class Grow_result { ok, candidate_limit, time_limit };

// Makes `list` complete up to cost `level`. `room` is the number of candidates that may still
// be added overall.
inline Grow_result grow_candidates(Candidate_list& list, const Reduced_lattice& lat, const Eigen::VectorXd& t,
                                   double level, std::size_t room, Solve_budget& budget) {
  if(level <= list.complete) return Grow_result::ok;
  const int n = lat.n;
  const std::vector<Real> s = reduced_target(lat, t);
  // Inflate the enumeration radius a little: the enumeration cost (reduced coordinates) and
  // the direct cost differ by rounding; membership is decided on the direct cost only.
  const Real radius = Real(level) * (1 + Real(1e-9)) + Real(1e-12);
  std::vector<double> shell_cost;
  std::vector<std::int32_t> shell_coords;
  std::vector<std::int64_t> m;
  Grow_result status = Grow_result::ok;
  schnorr_euchner(
      lat, s, radius,
      [&](const std::vector<std::int64_t>& z, Real) -> Real {
        if(!lift(lat, z, m)) { status = Grow_result::candidate_limit; return -1; }
        const double c = column_cost(lat.gram, m, t);
        if(c > list.complete && c <= level) {
          if(shell_cost.size() >= room) { status = Grow_result::candidate_limit; return -1; }
          shell_cost.push_back(c);
          for(int i = 0; i < n; ++i) shell_coords.push_back(static_cast<std::int32_t>(m[i]));
        }
        return radius;
      },
      [&] { return !budget.out_of_time(); });
  if(budget.timed_out()) return Grow_result::time_limit;
  if(status != Grow_result::ok) return status;
  // Sort by cost, ties by lexicographic vector, so that the order is deterministic.
  std::vector<std::uint32_t> order(shell_cost.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    if(shell_cost[a] != shell_cost[b]) return shell_cost[a] < shell_cost[b];
    return std::lexicographical_compare(shell_coords.begin() + std::size_t(a) * n,
                                        shell_coords.begin() + std::size_t(a) * n + n,
                                        shell_coords.begin() + std::size_t(b) * n,
                                        shell_coords.begin() + std::size_t(b) * n + n);
  });
  list.n = n;
  list.cost.reserve(list.cost.size() + order.size());
  list.coords.reserve(list.coords.size() + order.size() * std::size_t(n));
  for(std::uint32_t o : order) {
    list.cost.push_back(shell_cost[o]);
    for(int i = 0; i < n; ++i) {
      const std::int32_t v = shell_coords[std::size_t(o) * n + i];
      list.coords.push_back(v);
      list.max_abs = std::max<std::int64_t>(list.max_abs, std::abs(std::int64_t(v)));
    }
  }
  list.complete = level;
  return Grow_result::ok;
}

// ------------------------------------------------------------------------------------------
// Exact pairing arithmetic. Column form of Eq. 5.8: Mbar Omega_A Mbar^T = Omega_B iff
// Mbar^T P Mbar = Q with P = Omega_B^{-1}, Q = Omega_A^{-1} (both integer since the forms are
// unimodular), i.e. m_j^T P m_k = Q_jk for all j < k.
// ------------------------------------------------------------------------------------------

struct Pairing {
  int n = 0;
  Integer_matrix P, Q;
  std::int64_t p_max = 0;
  // Whether sums of products u . x with |x| <= x_max, u = P^T c, |c| <= x_max fit in 63 bits.
  bool fast_ok(std::int64_t x_max) const {
    const long double bound = (long double)n * n * (long double)p_max * x_max * x_max;
    return bound < 4.0e18L;
  }
};

inline Exact_integer exact_pairing(const Integer_matrix& P, const std::int32_t* c, const std::int32_t* x, int n) {
  Exact_integer s = 0;
  for(int i = 0; i < n; ++i)
    for(int k = 0; k < n; ++k)
      if(P(i, k) != 0) s += Exact_integer(c[i]) * P(i, k) * x[k];
  return s;
}

// ------------------------------------------------------------------------------------------
// Symplectic basis over Z: S with S Omega S^T = J = [[0, I], [-I, 0]] (Gram-Schmidt with
// Euclid's algorithm; exists for every unimodular antisymmetric form). Used to build one
// feasible matrix, so the solver always has an incumbent (Mbar0 = S_B^{-1} S_A).
// ------------------------------------------------------------------------------------------

inline Integer_matrix symplectic_basis(const Integer_matrix& omega) {
  using Row = std::vector<Exact_integer>;
  const int n = static_cast<int>(omega.rows());
  const internal::Exact_matrix W = internal::to_exact(omega);
  auto form = [&](const Row& x, const Row& y) {
    Exact_integer s = 0;
    for(int i = 0; i < n; ++i) {
      if(x[i] == 0) continue;
      for(int k = 0; k < n; ++k)
        if(W[i][k] != 0) s += x[i] * W[i][k] * y[k];
    }
    return s;
  };
  std::vector<Row> rest(n, Row(n, 0)), E, F;
  for(int i = 0; i < n; ++i) rest[i][i] = 1;
  while(!rest.empty()) {
    Row e = rest.front();
    rest.erase(rest.begin());
    std::vector<Exact_integer> a(rest.size());
    for(std::size_t i = 0; i < rest.size(); ++i) a[i] = form(e, rest[i]);
    for(;;) { // Euclid on the values omega(e, w_i) by unimodular row operations
      std::size_t p = rest.size();
      int nonzero = 0;
      for(std::size_t i = 0; i < rest.size(); ++i)
        if(a[i] != 0) {
          ++nonzero;
          if(p == rest.size() || abs(a[i]) < abs(a[p])) p = i;
        }
      if(nonzero == 0) throw Invalid_input("intersection form is degenerate");
      if(nonzero == 1) {
        if(abs(a[p]) != 1) throw Invalid_input("intersection form is not unimodular");
        Row f = rest[p];
        if(a[p] < 0)
          for(auto& v : f) v = -v;
        rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(p));
        for(Row& w : rest) { // w <- w + omega(f,w) e - omega(e,w) f: orthogonal to e and f
          const Exact_integer fw = form(f, w), ew = form(e, w);
          for(int i = 0; i < n; ++i) w[i] += fw * e[i] - ew * f[i];
        }
        E.push_back(e);
        F.push_back(f);
        break;
      }
      for(std::size_t i = 0; i < rest.size(); ++i)
        if(i != p && a[i] != 0) {
          const Exact_integer q = a[i] / a[p];
          for(int k = 0; k < n; ++k) rest[i][k] -= q * rest[p][k];
          a[i] -= q * a[p];
        }
    }
  }
  internal::Exact_matrix S;
  for(const Row& e : E) S.push_back(e);
  for(const Row& f : F) S.push_back(f);
  return internal::from_exact(S);
}

// ------------------------------------------------------------------------------------------
// Local search: descent over symplectic transvections. Left moves Y = I + l v v^T P preserve
// Omega_B (Y Omega_B Y^T = Omega_B), right moves X = I + l u u^T Q preserve Omega_A, so
// Y Mbar X stays feasible. Vectors v, u range over e_i and e_i +- e_k, l = +-1. Only strict
// improvements are taken, so the descent terminates.
// ------------------------------------------------------------------------------------------

inline void local_search(Integer_matrix& M, double& cost, const Eigen::MatrixXd& gram, const Eigen::MatrixXd& T,
                         const Pairing& pairing, Solve_budget& budget) {
  const int n = static_cast<int>(M.rows());
  const Integer_matrix& P = pairing.P;
  const Integer_matrix& Q = pairing.Q;
  const std::int64_t entry_limit = std::int64_t(1) << 24;
  if(M.cwiseAbs().maxCoeff() > entry_limit) return;
  Eigen::MatrixXd H = gram * (M.cast<double>() - T); // column j: G (m_j - t_j)
  Integer_matrix PM = P * M;
  struct Move { int i, k, sign; }; // v = e_i + sign * e_k (k < 0: v = e_i)
  std::vector<Move> moves;
  for(int i = 0; i < n; ++i) moves.push_back({i, -1, 0});
  for(int i = 0; i < n; ++i)
    for(int k = i + 1; k < n; ++k) { moves.push_back({i, k, 1}); moves.push_back({i, k, -1}); }
  const double eps = 1e-12;
  bool improved = true;
  for(int sweep = 0; improved && sweep < 1000; ++sweep) {
    improved = false;
    if(budget.out_of_time()) return;
    for(const Move& mv : moves) {
      auto vdot = [&](auto&& row_of) { // v^T x for x given by an accessor of its entries
        return mv.k < 0 ? row_of(mv.i) : row_of(mv.i) + mv.sign * row_of(mv.k);
      };
      // Left move: m_j += alpha_j v with alpha_j = l * v^T P m_j.
      const double vGv = mv.k < 0 ? gram(mv.i, mv.i)
                                  : gram(mv.i, mv.i) + gram(mv.k, mv.k) + 2.0 * mv.sign * gram(mv.i, mv.k);
      for(int l = -1; l <= 1; l += 2) {
        double delta = 0;
        std::vector<std::int64_t> alpha(n);
        for(int j = 0; j < n; ++j) {
          alpha[j] = l * vdot([&](int r) { return PM(r, j); });
          const double a = static_cast<double>(alpha[j]);
          delta += 2.0 * a * vdot([&](int r) { return H(r, j); }) + a * a * vGv;
        }
        if(delta < -eps * (1.0 + std::abs(cost))) {
          Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
          Integer_vector vi = Integer_vector::Zero(n);
          vi[mv.i] = 1;
          if(mv.k >= 0) vi[mv.k] = mv.sign;
          v = vi.cast<double>();
          for(int j = 0; j < n; ++j) M.col(j) += alpha[j] * vi;
          if(M.cwiseAbs().maxCoeff() > entry_limit) return;
          const Integer_vector Pv = P * vi;
          const Eigen::VectorXd Gv = gram * v;
          for(int j = 0; j < n; ++j) {
            PM.col(j) += alpha[j] * Pv;
            H.col(j) += static_cast<double>(alpha[j]) * Gv;
          }
          cost += delta;
          improved = true;
        }
      }
      // Right move: m_j += beta_j w with w = M u, beta_j = l * (u^T Q)_j.
      Integer_vector wi = M.col(mv.i);
      if(mv.k >= 0) wi += mv.sign * M.col(mv.k);
      const Eigen::VectorXd w = wi.cast<double>();
      const Eigen::VectorXd Gw = gram * w;
      const double wGw = w.dot(Gw);
      const Eigen::VectorXd wH = H.transpose() * w;
      for(int l = -1; l <= 1; l += 2) {
        double delta = 0;
        std::vector<std::int64_t> beta(n);
        for(int j = 0; j < n; ++j) {
          beta[j] = l * (mv.k < 0 ? Q(mv.i, j) : Q(mv.i, j) + mv.sign * Q(mv.k, j));
          const double bj = static_cast<double>(beta[j]);
          delta += 2.0 * bj * wH[j] + bj * bj * wGw;
        }
        if(delta < -eps * (1.0 + std::abs(cost))) {
          for(int j = 0; j < n; ++j) M.col(j) += beta[j] * wi;
          if(M.cwiseAbs().maxCoeff() > entry_limit) return;
          const Integer_vector Pw = P * wi;
          for(int j = 0; j < n; ++j) {
            PM.col(j) += beta[j] * Pw;
            H.col(j) += static_cast<double>(beta[j]) * Gw;
          }
          cost += delta;
          improved = true;
          break; // w changed with M: recompute before trying the other sign
        }
      }
    }
  }
}

// ------------------------------------------------------------------------------------------
// Cosets {x0 + K w : w in Z^r} of the integer vectors satisfying the linear pairing equations
// a_j . x = beta_j with already fixed columns (a_j = P^T m_j, beta_j = Q_jk). One equation is
// added at a time by extended-gcd column operations on K (an exact integer kernel basis), so
// the coset of a column is always exact. Used by the constructive heuristic below.
// ------------------------------------------------------------------------------------------

struct Coset {
  std::vector<std::int64_t> x0;
  Integer_matrix K; // n x r
  bool empty = false;
  bool overflow = false; // entries left the safe range: the coset is unusable (heuristic only)
};

inline Coset full_coset(int n) {
  Coset c;
  c.x0.assign(n, 0);
  c.K = Integer_matrix::Identity(n, n);
  return c;
}

inline bool coset_add_equation(Coset& c, const std::vector<std::int64_t>& a, std::int64_t beta) {
  if(c.empty || c.overflow) return false;
  const int n = static_cast<int>(c.K.rows()), r = static_cast<int>(c.K.cols());
  const std::int64_t safe = std::int64_t(1) << 40;
  long double rhs_ld = (long double)beta;
  std::int64_t rhs = beta;
  for(int i = 0; i < n; ++i) {
    rhs_ld -= (long double)a[i] * c.x0[i];
    rhs -= a[i] * c.x0[i];
  }
  std::vector<std::int64_t> v(r);
  for(int j = 0; j < r; ++j) {
    long double s_ld = 0;
    std::int64_t s = 0;
    for(int i = 0; i < n; ++i) {
      s_ld += (long double)a[i] * c.K(i, j);
      s += a[i] * c.K(i, j);
    }
    if(std::abs(s_ld) > (long double)safe) { c.overflow = true; return false; }
    v[j] = s;
  }
  if(std::abs(rhs_ld) > (long double)safe) { c.overflow = true; return false; }
  for(;;) { // Euclid on v by column operations on K
    int p = -1, nonzero = 0;
    for(int j = 0; j < r; ++j)
      if(v[j] != 0) {
        ++nonzero;
        if(p < 0 || std::abs(v[j]) < std::abs(v[p])) p = j;
      }
    if(nonzero == 0) {
      if(rhs != 0) c.empty = true;
      return !c.empty;
    }
    if(nonzero == 1) {
      if(rhs % v[p] != 0) { c.empty = true; return false; }
      const std::int64_t f = rhs / v[p];
      for(int i = 0; i < n; ++i) {
        c.x0[i] += f * c.K(i, p);
        if(std::abs(c.x0[i]) > safe) { c.overflow = true; return false; }
      }
      Integer_matrix K2(n, r - 1);
      for(int j = 0, o = 0; j < r; ++j)
        if(j != p) K2.col(o++) = c.K.col(j);
      c.K = K2;
      return true;
    }
    for(int j = 0; j < r; ++j)
      if(j != p && v[j] != 0) {
        const std::int64_t q = v[j] / v[p];
        v[j] -= q * v[p];
        c.K.col(j) -= q * c.K.col(p);
        if(c.K.col(j).cwiseAbs().maxCoeff() > safe) { c.overflow = true; return false; }
      }
  }
}

// The k cheapest vectors of a coset for target t (k-best Schnorr-Euchner in the LLL-reduced
// coset lattice with Gram K^T G K). Returns (cost, vector) pairs sorted by cost; empty if the
// coset is empty or numerically unusable.
inline std::vector<std::pair<double, std::vector<std::int64_t>>>
coset_best(const Coset& c, const Eigen::MatrixXd& G, const Eigen::VectorXd& t, std::size_t k, Solve_budget& budget) {
  std::vector<std::pair<double, std::vector<std::int64_t>>> out;
  if(c.empty || c.overflow) return out;
  const int n = static_cast<int>(c.K.rows()), r = static_cast<int>(c.K.cols());
  if(r == 0) {
    out.emplace_back(column_cost(G, c.x0, t), c.x0);
    return out;
  }
  const Eigen::MatrixXd Kd = c.K.cast<double>();
  Eigen::VectorXd d(n);
  for(int i = 0; i < n; ++i) d[i] = t[i] - double(c.x0[i]);
  const Eigen::MatrixXd Gk = Kd.transpose() * G * Kd;
  Eigen::LLT<Eigen::MatrixXd> llt(Gk);
  if(llt.info() != Eigen::Success) return out;
  const Eigen::VectorXd w_star = llt.solve(Kd.transpose() * (G * d)); // real optimum in the coset
  Reduced_lattice lat;
  try {
    lat = make_reduced_lattice(Gk);
  } catch(const Error&) {
    return out; // numerically unusable: the heuristic simply skips this branch
  }
  const std::vector<Real> s = reduced_target(lat, w_star);
  std::vector<std::pair<Real, std::vector<std::int64_t>>> best; // k best z, by enumeration cost
  schnorr_euchner(
      lat, s, std::numeric_limits<Real>::infinity(),
      [&](const std::vector<std::int64_t>& z, Real dist) -> Real {
        best.emplace_back(dist, z);
        std::sort(best.begin(), best.end());
        if(best.size() > k) best.pop_back();
        return best.size() < k ? std::numeric_limits<Real>::infinity() : best.back().first;
      },
      [&] { return !budget.out_of_time(); });
  std::vector<std::int64_t> w;
  for(const auto& b : best) {
    if(!lift(lat, b.second, w)) continue;
    std::vector<std::int64_t> x = c.x0;
    bool ok = true;
    for(int i = 0; i < n && ok; ++i) {
      long double s_ld = (long double)x[i];
      for(int j = 0; j < r; ++j) s_ld += (long double)c.K(i, j) * w[j];
      if(std::abs(s_ld) > (long double)(std::int64_t(1) << 30)) ok = false;
      for(int j = 0; j < r && ok; ++j) x[i] += c.K(i, j) * w[j];
    }
    if(ok) out.emplace_back(column_cost(G, x, t), x);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Constructive heuristic: a dive over columns. Each step fixes the free column whose coset
// optimum is most certain (largest margin to its second-best coset vector, the ordering of
// successive-cancellation decoders); pairing equations with the new column then shrink every
// other coset. Limited discrepancy search (Harvey & Ginsberg 1995): a pass with discrepancy D
// explores the paths that take, in total, D steps away from the cheapest coset vector
// (choosing the i-th cheapest costs i), so early, least informed decisions are revisited first.
// A node is pruned when the fixed cost plus a lower bound of the free columns reaches the
// incumbent: the cheapest vector of each free coset, and for two free symplectic partners at
// least their pair minimum (Pair_bounds below), when `partner` / `pair_min` are given.
struct Dive_pass {
  std::size_t max_fixings = std::numeric_limits<std::size_t>::max(); // columns fixed in this pass
  std::size_t max_work = std::numeric_limits<std::size_t>::max();    // work units (see `work`)
  std::size_t fixings = 0;
  // Work units spent: one per coset closest-vector search, n per complete matrix offered (the
  // offer polishes it by transvection descent, which costs about as much as n searches).
  std::size_t work = 0;
  bool complete = false; // every path of the pass was explored (no limit stopped it)
};

// Lower bound of the free columns other than `skip_a`, `skip_b` (fixed[l] false) from lower
// bounds lb of the single columns: two free partners (partner[l], empty if none are known)
// cost at least their pair minimum pair_min[l].
inline double free_columns_bound(const std::vector<char>& fixed, const std::vector<double>& lb,
                                 const std::vector<int>& partner, const std::vector<double>& pair_min, int skip_a,
                                 int skip_b = -1) {
  const int n = static_cast<int>(fixed.size());
  double s = 0;
  for(int l = 0; l < n; ++l) {
    if(fixed[l] || l == skip_a || l == skip_b) continue;
    const int p = partner.empty() ? -1 : partner[l];
    if(p >= 0 && !fixed[p] && p != skip_a && p != skip_b) {
      if(p > l) s += std::max(lb[l] + lb[p], pair_min[l]);
    } else {
      s += lb[l];
    }
  }
  return s;
}

// One pass. `exact`: only paths with exactly D discrepancies (improved LDS, Korf 1996, so that
// consecutive passes do not repeat each other); otherwise at most D.
template <class Offer>
void coset_dive_pass(const Eigen::MatrixXd& G, const Eigen::MatrixXd& T, const Pairing& pairing,
                     const std::vector<int>& partner, const std::vector<double>& pair_min, const double& incumbent,
                     std::size_t width, int discrepancy, bool exact, Dive_pass& pass, Offer offer,
                     Solve_budget& budget) {
  const int n = pairing.n;
  const int max_step = static_cast<int>(std::max<std::size_t>(width, 1)) - 1; // largest discrepancy of one step
  std::vector<char> fixed(n, 0);
  std::vector<double> lb(n, 0.0);
  Integer_matrix M = Integer_matrix::Zero(n, n);
  bool stopped = false;
  // Lower bound of the free columns other than `skip`, from the coset minima in `lb`.
  auto free_bound = [&](int skip) { return free_columns_bound(fixed, lb, partner, pair_min, skip); };
  std::function<void(int, double, std::vector<Coset>&, int)> rec = [&](int depth, double partial,
                                                                        std::vector<Coset>& cs, int left) {
    if(depth == n) {
      if(exact && left != 0) return;
      pass.work += std::size_t(n);
      offer(M);
      return;
    }
    if(exact && left > (n - depth) * max_step) return; // the discrepancies left cannot be spent
    if(pass.fixings >= pass.max_fixings || pass.work >= pass.max_work || budget.out_of_time()) {
      stopped = true;
      return;
    }
    int k = -1;
    double best_margin = -1;
    std::vector<std::pair<double, std::vector<std::int64_t>>> options;
    for(int l = 0; l < n; ++l) {
      if(fixed[l]) continue;
      auto b = coset_best(cs[l], G, T.col(l), std::max<std::size_t>(width, 2), budget);
      ++pass.work;
      if(b.empty()) return; // dead end (or unusable coset)
      lb[l] = b[0].first;
      const double margin = b.size() > 1 ? b[1].first - b[0].first : std::numeric_limits<double>::max();
      if(margin > best_margin) { best_margin = margin; k = l; options = std::move(b); }
    }
    if(partial + free_bound(-1) >= incumbent) return; // coset optima bound every free column
    const double rest_k = free_bound(k);
    fixed[k] = 1;
    for(std::size_t i = 0; i < options.size() && i < width && int(i) <= left; ++i) {
      if(exact && left - int(i) > (n - depth - 1) * max_step) continue;
      const auto& opt = options[i];
      if(partial + opt.first + rest_k >= incumbent) break;
      if(++pass.fixings > pass.max_fixings) { stopped = true; break; }
      std::vector<std::int64_t> u(n, 0); // u = P^T m_k: pairing with column k is u . x
      for(int a = 0; a < n; ++a)
        for(int r = 0; r < n; ++r) u[a] += pairing.P(r, a) * opt.second[r];
      std::vector<Coset> next = cs;
      bool ok = true;
      for(int l = 0; l < n && ok; ++l)
        if(!fixed[l]) ok = coset_add_equation(next[l], u, pairing.Q(k, l));
      if(!ok) continue;
      for(int a = 0; a < n; ++a) M(a, k) = opt.second[a];
      const std::vector<double> saved = lb; // the child overwrites the bounds of the free columns
      rec(depth + 1, partial + opt.first, next, left - int(i));
      lb = saved;
      if(stopped) break;
    }
    fixed[k] = 0;
  };
  std::vector<Coset> cosets(n, full_coset(n));
  rec(0, 0.0, cosets, discrepancy);
  pass.complete = !stopped && !budget.timed_out();
}

// Passes D = 0, 1, ..., max_discrepancy (each with at most D discrepancies), sharing the bound
// `node_budget` on the total number of fixed columns.
template <class Offer>
void coset_dive(const Eigen::MatrixXd& G, const Eigen::MatrixXd& T, const Pairing& pairing, double& incumbent,
                std::size_t node_budget, std::size_t width, int max_discrepancy, Offer offer, Solve_budget& budget) {
  std::size_t used = 0;
  for(int D = 0; D <= max_discrepancy && used < node_budget && !budget.out_of_time(); ++D) {
    Dive_pass pass;
    pass.max_fixings = node_budget - used;
    coset_dive_pass(G, T, pairing, {}, {}, incumbent, width, D, false, pass, offer, budget);
    used += pass.fixings;
  }
}

// ------------------------------------------------------------------------------------------
// Explicit candidate set of one column at one search node, sorted by (cost, lexicographic).
// ------------------------------------------------------------------------------------------

struct Column_domain {
  int n = 0;
  std::vector<std::int32_t> coords; // entry i occupies coords[i*n .. i*n+n)
  std::vector<double> cost;         // ascending
  std::int64_t max_abs = 0;
  std::size_t size() const { return cost.size(); }
  const std::int32_t* at(std::size_t i) const { return coords.data() + i * std::size_t(n); }
  void clear() {
    coords.clear();
    cost.clear();
    max_abs = 0;
  }
  void push(const std::int32_t* x, double c) {
    cost.push_back(c);
    for(int i = 0; i < n; ++i) {
      coords.push_back(x[i]);
      max_abs = std::max<std::int64_t>(max_abs, std::abs(std::int64_t(x[i])));
    }
  }
};

enum class Enumeration_result { ok, unusable, too_many, time_limit };

// Sublattice enumeration: every vector x of the coset c with column_cost(G, x, t) <= limit,
// sorted by (cost, lexicographic). This is exactly the set that filtering a complete candidate
// list (cost <= limit) by the coset's pairing equations gives, in the same order, but its work
// is proportional to the size of the result, not to the size of the list: the coset lattice
// K Z^r has Gram matrix K^T G K, and cost(x0 + K w) = c0 + (w - w*)^T K^T G K (w - w*) with w*
// the real optimum in the coset and c0 its cost, so Schnorr-Euchner enumeration in the
// LLL-reduced coset lattice with radius limit - c0 visits only the coset's ellipsoid.
// Membership is decided on the direct cost, as for the lists. `unusable`: the coset basis left
// the safe integer range or K^T G K is numerically singular; the caller then filters instead.
// `too_many`: more than `max_count` vectors. On success, the basis K is replaced by its
// LLL-reduced form K U (same coset), so that the cosets derived from it stay well conditioned.
inline Enumeration_result coset_enumerate(Coset& c, const Eigen::MatrixXd& G, const Eigen::VectorXd& t, double limit,
                                          std::size_t max_count, Column_domain& out, Solve_budget& budget) {
  const int n = static_cast<int>(c.K.rows()), r = static_cast<int>(c.K.cols());
  out.n = n;
  out.clear();
  if(c.overflow) return Enumeration_result::unusable;
  if(c.empty) return Enumeration_result::ok;
  const std::int64_t entry_limit = std::int64_t(1) << 30;
  std::vector<std::int32_t> x32(n);
  auto offer = [&](const std::vector<std::int64_t>& x) {
    for(int i = 0; i < n; ++i) {
      if(std::abs(x[i]) > entry_limit) return Enumeration_result::unusable;
      x32[i] = static_cast<std::int32_t>(x[i]);
    }
    const double cost = column_cost(G, x, t);
    if(cost > limit) return Enumeration_result::ok;
    if(out.size() >= max_count) return Enumeration_result::too_many;
    out.push(x32.data(), cost);
    return Enumeration_result::ok;
  };
  if(r == 0) return offer(c.x0);
  const Eigen::MatrixXd Kd = c.K.cast<double>();
  Eigen::VectorXd d(n);
  for(int i = 0; i < n; ++i) d[i] = t[i] - double(c.x0[i]);
  const Eigen::MatrixXd Gk = Kd.transpose() * G * Kd;
  Eigen::LLT<Eigen::MatrixXd> llt(Gk);
  if(llt.info() != Eigen::Success) return Enumeration_result::unusable;
  const Eigen::VectorXd w_star = llt.solve(Kd.transpose() * (G * d));
  const Eigen::VectorXd e = Kd * w_star - d;
  const double c0 = e.dot(G * e);
  // The radius is inflated by the rounding error of c0 and of the reduced coordinates
  // (relative to the magnitudes involved); extra points are removed by the direct cost.
  const double slack = 1e-9 * (1.0 + std::abs(limit) + d.dot(G * d));
  if(limit + slack < c0) return Enumeration_result::ok; // the coset's real optimum is too expensive
  Reduced_lattice lat;
  try {
    lat = make_reduced_lattice(Gk);
  } catch(const Error&) {
    return Enumeration_result::unusable;
  }
  const std::vector<Real> s = reduced_target(lat, w_star);
  const Real radius = Real(std::max(0.0, limit - c0)) * (1 + Real(1e-9)) + Real(slack);
  Enumeration_result status = Enumeration_result::ok;
  std::vector<std::int64_t> w, x(n);
  schnorr_euchner(
      lat, s, radius,
      [&](const std::vector<std::int64_t>& z, Real) -> Real {
        if(!lift(lat, z, w)) { status = Enumeration_result::unusable; return -1; }
        for(int i = 0; i < n; ++i) {
          long double s_ld = (long double)c.x0[i];
          for(int j = 0; j < r; ++j) s_ld += (long double)c.K(i, j) * w[j];
          if(std::abs(s_ld) > (long double)entry_limit) { status = Enumeration_result::unusable; return -1; }
          std::int64_t v = c.x0[i];
          for(int j = 0; j < r; ++j) v += c.K(i, j) * w[j];
          x[i] = v;
        }
        status = offer(x);
        return status == Enumeration_result::ok ? radius : Real(-1);
      },
      [&] { return !budget.out_of_time(); });
  if(budget.timed_out()) return Enumeration_result::time_limit;
  if(status != Enumeration_result::ok) return status;
  // Sort by cost, ties by lexicographic vector: the order of the candidate lists.
  std::vector<std::uint32_t> order(out.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    if(out.cost[a] != out.cost[b]) return out.cost[a] < out.cost[b];
    return std::lexicographical_compare(out.at(a), out.at(a) + n, out.at(b), out.at(b) + n);
  });
  Column_domain sorted;
  sorted.n = n;
  sorted.cost.reserve(out.size());
  sorted.coords.reserve(out.coords.size());
  for(std::uint32_t o : order) sorted.push(out.at(o), out.cost[o]);
  out = std::move(sorted);
  // Keep the reduced basis K U (exact) for the cosets derived from this one.
  const Integer_matrix KU = c.K * lat.U;
  if(KU.cwiseAbs().maxCoeff() <= (std::int64_t(1) << 40) && c.K.cwiseAbs().maxCoeff() <= (std::int64_t(1) << 20) &&
     lat.U.cwiseAbs().maxCoeff() <= (std::int64_t(1) << 20))
    c.K = KU;
  return Enumeration_result::ok;
}

// ------------------------------------------------------------------------------------------
// Pair bounds. The constraint couples column j with its symplectic partner k (Q_jk != 0) by
// m_j^T P m_k = Q_jk, so no feasible matrix has cost_j + cost_k below
//   pm_jk = min { cost_j(x) + cost_k(y) : x, y integer, x^T P y = Q_jk }.
// For a disjoint set of partner pairs, the sum of the pm_jk (plus the column minima of the
// unpaired columns) is a lower bound on the objective. It is much stronger than the sum of the
// column minima when the target is shrunk (noisy transfers pull every t_j towards 0, whose
// closest lattice vector may be 0, which pairs with nothing). pm_jk is computed exactly:
// Schnorr-Euchner over x in column j with a shrinking radius best - min_k; each x is first
// bounded by cost_j(x) + max(min_k, c0(x)), c0 the real minimum of cost_k on the hyperplane
// (P^T x) . y = Q_jk, and only then solved exactly in that coset (closest vector of the coset).
// ------------------------------------------------------------------------------------------

struct Pair_bounds {
  std::vector<int> partner;     // partner column of each column, -1 if unpaired
  std::vector<double> pair_min; // pm of the pair of each column (both entries of a pair), or 0
  double total = 0;             // the lower bound
};

// Exact pm_jk, or min_j + min_k (always valid) if the enumeration needs more than
// `visit_limit` points or a coset is numerically unusable. `best` is a known pair cost.
inline double pair_minimum(const Reduced_lattice& lat, const Eigen::MatrixXd& T, const Pairing& pairing, int j, int k,
                           double min_j, double min_k, double best, std::size_t visit_limit, Solve_budget& budget) {
  const int n = lat.n;
  const Eigen::MatrixXd& G = lat.gram;
  const Eigen::VectorXd tj = T.col(j), tk = T.col(k);
  const std::int64_t q = pairing.Q(j, k);
  const Eigen::LLT<Eigen::MatrixXd> llt(G);
  const std::vector<Real> s = reduced_target(lat, tj);
  std::vector<std::int64_t> x, a(n);
  std::size_t visited = 0;
  bool exact = true;
  auto radius = [&] { return Real(best - min_k) * (1 + Real(1e-9)) + Real(1e-12); };
  schnorr_euchner(
      lat, s, radius(),
      [&](const std::vector<std::int64_t>& z, Real) -> Real {
        if(++visited > visit_limit || !lift(lat, z, x)) { exact = false; return -1; }
        const double cj = column_cost(G, x, tj);
        if(cj + min_k >= best) return radius();
        long double a_max = 0;
        for(int i = 0; i < n; ++i) {
          long double s_ld = 0;
          a[i] = 0;
          for(int r = 0; r < n; ++r) {
            s_ld += (long double)pairing.P(r, i) * x[r];
            a[i] += pairing.P(r, i) * x[r];
          }
          a_max = std::max(a_max, std::abs(s_ld));
        }
        if(a_max > (long double)(std::int64_t(1) << 40)) { exact = false; return -1; }
        Eigen::VectorXd ad(n);
        for(int i = 0; i < n; ++i) ad[i] = double(a[i]);
        const double residual = double(q) - ad.dot(tk), norm = ad.dot(llt.solve(ad));
        if(norm > 0 && cj + std::max(min_k, residual * residual / norm) * (1 - 1e-9) >= best) return radius();
        Coset c = full_coset(n);
        c.K = lat.U;
        coset_add_equation(c, a, q);
        if(c.overflow) { exact = false; return -1; }
        if(c.empty) return radius();
        const auto b = coset_best(c, G, tk, 1, budget);
        if(b.empty()) { exact = false; return -1; }
        best = std::min(best, cj + b[0].first);
        return radius();
      },
      [&] { return !budget.out_of_time(); });
  if(!exact || budget.timed_out() || !std::isfinite(best)) return min_j + min_k;
  return best * (1 - 1e-12) - 1e-12; // margin for the rounding of the costs
}

// Greedy disjoint partner pairs (first free partner in index order) and their pair minima,
// starting from the pair costs of a feasible matrix M (if any).
inline Pair_bounds pair_bounds(const Reduced_lattice& lat, const Eigen::MatrixXd& T, const Pairing& pairing,
                               const std::vector<double>& min_cost, const Integer_matrix& M, std::size_t visit_limit,
                               Solve_budget& budget) {
  const int n = pairing.n;
  Pair_bounds pb;
  pb.partner.assign(n, -1);
  pb.pair_min.assign(n, 0.0);
  for(int j = 0; j < n; ++j)
    for(int k = j + 1; k < n && pb.partner[j] < 0; ++k)
      if(pb.partner[k] < 0 && pairing.Q(j, k) != 0) { pb.partner[j] = k; pb.partner[k] = j; }
  for(int j = 0; j < n; ++j) {
    const int k = pb.partner[j];
    if(k < 0) { pb.total += min_cost[j]; continue; }
    if(k < j) continue;
    double best = std::numeric_limits<double>::infinity();
    if(M.size() != 0) {
      const Eigen::VectorXd tj = T.col(j), tk = T.col(k);
      best = column_cost(lat.gram, M.col(j), tj) + column_cost(lat.gram, M.col(k), tk);
      best = best * (1 + 1e-12) + 1e-12;
    }
    const double pm = std::max(min_cost[j] + min_cost[k],
                               pair_minimum(lat, T, pairing, j, k, min_cost[j], min_cost[k], best, visit_limit, budget));
    pb.pair_min[j] = pb.pair_min[k] = pm;
    pb.total += pm;
  }
  return pb;
}

// ------------------------------------------------------------------------------------------
// Share of the primal heuristic. A branch-and-bound round below the incumbent proves a lower
// bound but cannot improve the incumbent, so on hard instances (a large excess, see the
// manual) the best matrix would stay the one of the first dive for the whole time limit. The
// schedule gives the limited-discrepancy dive a fixed share s of the work: once the
// branch-and-bound has done W units of work (domain computations), the dive may have done
// s / (1 - s) W units (coset searches). It is consulted at checkpoints W = c, 2c, 4c, ..., so
// easy instances, solved before the first checkpoint, never see it. Its passes run with
// exactly D = 0, 1, 2, ... discrepancies; a pass stopped by its quota is restarted with the
// next quota, which is about as large as all earlier ones together, so restarts cost at most
// a constant factor. Work is counted, never timed: the schedule is deterministic.
// ------------------------------------------------------------------------------------------

class Dive_schedule {
public:
  using Offer = std::function<void(const Integer_matrix&)>;
  Dive_schedule(const Eigen::MatrixXd& G, const Eigen::MatrixXd& T, const Pairing& pairing, const Pair_bounds& pairs,
                const double& incumbent, Offer offer, double share, std::uint64_t first_checkpoint, Solve_budget& budget)
      : G_(G), T_(T), pairing_(pairing), pairs_(pairs), incumbent_(incumbent), offer_(std::move(offer)),
        ratio_(share > 0 ? std::min(share, 0.95) / (1 - std::min(share, 0.95)) : 0.0),
        next_(std::max<std::uint64_t>(first_checkpoint, 1)), max_pass_(pairing.n * (int(width_) - 1)), budget_(budget) {}

  // Called with the branch-and-bound work done so far; runs the dive when a checkpoint is due.
  // Returns the work at which the next checkpoint is due.
  std::uint64_t at(std::uint64_t bnb_work) {
    if(bnb_work < next_ || ratio_ <= 0) return next_;
    while(next_ <= bnb_work) next_ *= 2;
    const double allowed = ratio_ * double(bnb_work);
    if(allowed > double(work_)) spend(static_cast<std::size_t>(allowed - double(work_)));
    return next_;
  }
  // Runs passes until `quota` work units are spent or every pass is done.
  void spend(std::size_t quota) {
    const double start = budget_.elapsed(); // for the progress notes only, never for a decision
    std::size_t spent = 0;
    while(spent < quota && pass_ <= max_pass_ && !budget_.out_of_time()) {
      Dive_pass p;
      p.max_work = quota - spent;
      coset_dive_pass(G_, T_, pairing_, pairs_.partner, pairs_.pair_min, incumbent_, width_, pass_, true, p, offer_,
                      budget_);
      spent += p.work;
      work_ += p.work;
      if(!p.complete) break;
      ++pass_;
    }
    seconds_ += budget_.elapsed() - start;
  }
  std::uint64_t next() const { return next_; }
  std::size_t work() const { return work_; }
  int pass() const { return pass_; }
  double seconds() const { return seconds_; }

private:
  static constexpr std::size_t width_ = 3;
  const Eigen::MatrixXd& G_;
  const Eigen::MatrixXd& T_;
  const Pairing& pairing_;
  const Pair_bounds& pairs_;
  const double& incumbent_;
  Offer offer_;
  double ratio_;
  std::uint64_t next_;
  int max_pass_;
  Solve_budget& budget_;
  int pass_ = 0;
  std::size_t work_ = 0;
  double seconds_ = 0;
};

// ------------------------------------------------------------------------------------------
// Depth-first branch-and-bound over columns (thesis 5.4.6 replaced by an exact method).
// A node fixes some columns; every free column keeps its domain: the integer vectors that pair
// correctly (exactly, in integers) with all fixed columns and whose cost fits the remaining
// budget. Bound = fixed cost + sum of the cheapest domain entry of each free column (forward
// checking). Branch on the free column with the smallest domain.
//
// A domain is computed either by filtering the parent's domain (cheap when it is small) or,
// when the parent's domain holds more than `sublattice_threshold` vectors, by enumerating the
// coset x0 + K Z^r of the vectors that satisfy the pairing equations with the fixed columns
// (`coset_enumerate`). Both give the same set in the same order, so the search tree does not
// depend on the choice. Root domains are the candidate lists; only the list of the column
// branched on at the root is stored, the others are counted (to choose that column) and, one
// level deeper, enumerated in their cosets, so that no global list of every column is needed.
// ------------------------------------------------------------------------------------------

class Column_search {
public:
  enum class Stop { none, time, nodes, candidates };

  Column_search(std::vector<Candidate_list>& lists, const Reduced_lattice& lat, const Eigen::MatrixXd& target,
                const Pairing& pairing, const Pair_bounds& pairs, std::size_t& list_total, Solve_budget& budget)
      : lists_(lists), lat_(lat), target_(target), pairing_(pairing), pairs_(pairs), list_total_(list_total),
        budget_(budget), n_(pairing.n) {
    lb_.assign(n_ + 1, std::vector<double>(n_, 0.0));
    threshold_sublattice_ = budget.params().sublattice_threshold;
    domains_.assign(n_ + 1, std::vector<Column_domain>(n_));
    for(auto& level : domains_)
      for(auto& d : level) d.n = n_;
    cosets_.assign(n_ + 1, std::vector<Coset>(n_));
    for(auto& c : cosets_[0]) { // Z^n in the LLL-reduced basis U: derived cosets start almost reduced
      c = full_coset(n_);
      c.K = lat.U;
    }
    free_.assign(n_, true);
    chosen_.assign(std::size_t(n_) * n_, 0);
    u_.assign(n_, 0);
  }

  // Searches for matrices with objective <= level (and < incumbent - tolerance).
  // `on_solution(M, cost)` verifies and records a matrix, returning the new incumbent cost.
  template <class On_solution>
  Stop run(double level, double& incumbent, std::uint64_t& nodes, On_solution on_solution) {
    level_ = level;
    incumbent_ = &incumbent;
    nodes_ = &nodes;
    stop_ = Stop::none;
    std::fill(free_.begin(), free_.end(), true);
    dfs(0, 0.0, on_solution);
    return stop_;
  }

  // Largest number of domain vectors held at once (besides the lists).
  std::size_t peak_stored() const { return peak_stored_; }
  // Number of domains computed by sublattice enumeration and by filtering.
  std::uint64_t enumerated() const { return enumerated_; }
  std::uint64_t filtered() const { return filtered_; }
  // Work of this search: domain computations (enumerations and filterings).
  std::uint64_t work() const { return enumerated_ + filtered_; }
  // `hook(offset + work())` is called once the work reaches `next`, and returns the next
  // threshold (the checkpoints of Dive_schedule). It may improve the incumbent.
  void set_work_hook(std::uint64_t offset, std::uint64_t next, std::function<std::uint64_t(std::uint64_t)> hook) {
    work_offset_ = offset;
    next_work_ = next;
    work_hook_ = std::move(hook);
  }

  double progress_bound_ = 0; // bound shown in progress lines

private:
  double tolerance(double ub) const {
    const auto& p = budget_.params();
    return std::max(p.absolute_gap, p.relative_gap * std::abs(ub));
  }
  double threshold() const {
    const double ub = *incumbent_;
    return std::min(level_, std::isfinite(ub) ? ub - tolerance(ub) : ub);
  }
  // Cheapest vector of the domain of free column l at `depth` (root: the closest vector).
  double lower(int depth, int l) const { return depth == 0 ? lists_[l].min_cost : domains_[depth][l].cost[0]; }
  // Lower bound on the cost of the free columns other than `skip_a`, `skip_b`, given lower bounds
  // lb of the single columns: a pair of free partners costs at least max(lb_j + lb_k, pm_jk).
  double free_bound(const std::vector<double>& lb, int skip_a, int skip_b = -1) const {
    double sum = 0;
    for(int l = 0; l < n_; ++l) {
      if(!free_[l] || l == skip_a || l == skip_b) continue;
      const int p = pairs_.partner[l];
      if(p >= 0 && free_[p] && p != skip_a && p != skip_b) {
        if(p > l) sum += std::max(lb[l] + lb[p], pairs_.pair_min[l]);
      } else {
        sum += lb[l];
      }
    }
    return sum;
  }
  void load_bounds(int depth, std::vector<double>& lb) const {
    for(int l = 0; l < n_; ++l)
      if(free_[l]) lb[l] = lower(depth, l);
  }

  std::size_t room() const {
    const std::size_t used = list_total_ + stored_;
    const std::size_t cap = budget_.params().candidate_limit;
    return cap > used ? cap - used : 0;
  }

  bool grow_list(int l, double limit) {
    Candidate_list& L = lists_[l];
    const std::size_t before = L.size();
    const Eigen::VectorXd t = target_.col(l);
    const Grow_result g = grow_candidates(L, lat_, t, limit, room(), budget_);
    list_total_ += L.size() - before;
    if(g == Grow_result::time_limit) stop_ = Stop::time;
    if(g == Grow_result::candidate_limit) stop_ = Stop::candidates;
    return g == Grow_result::ok;
  }

  // Number of vectors of column l with cost <= limit, counted up to `cap` (from the list if it
  // is complete that far, else by enumeration without storing them).
  std::size_t count_column(int l, double limit, std::size_t cap) {
    const Candidate_list& L = lists_[l];
    if(L.complete >= limit)
      return std::size_t(std::upper_bound(L.cost.begin(), L.cost.end(), limit) - L.cost.begin());
    const Eigen::VectorXd t = target_.col(l);
    const std::vector<Real> s = reduced_target(lat_, t);
    const Real radius = Real(limit) * (1 + Real(1e-9)) + Real(1e-12);
    std::size_t count = 0;
    std::vector<std::int64_t> m;
    schnorr_euchner(
        lat_, s, radius,
        [&](const std::vector<std::int64_t>& z, Real) -> Real {
          if(!lift(lat_, z, m)) { count = cap; return -1; } // not storable: never preferred
          if(column_cost(lat_.gram, m, t) <= limit && ++count >= cap) return -1;
          return radius;
        },
        [&] { return !budget_.out_of_time(); });
    return count;
  }

  // Size of the root domain of column l (its list up to `limit`) if that list is complete so
  // far, else the maximum (unknown, not stored).
  std::size_t root_size(int l, double limit) const {
    const Candidate_list& L = lists_[l];
    if(L.complete < limit) return std::numeric_limits<std::size_t>::max();
    return std::size_t(std::upper_bound(L.cost.begin(), L.cost.end(), limit) - L.cost.begin());
  }

  // The root branches on the column with the fewest vectors in its root domain (first index on
  // ties), whose list is then made complete up to its root limit. Returns -1 on a stop.
  int root_branch(double& limit) {
    const double thr = threshold();
    std::vector<double>& lb = lb_[0];
    load_bounds(0, lb);
    int branch = -1;
    std::size_t best = std::numeric_limits<std::size_t>::max();
    // Columns whose list is complete are compared by their list sizes; the others are
    // counted by enumeration (without storing) only if no list is complete.
    bool any_complete = false;
    for(int k = 0; k < n_; ++k) any_complete |= lists_[k].complete >= thr - free_bound(lb, k);
    // Counting stops at an n-th of the room left for candidates: all counts together then visit
    // at most that many vectors (a hard round used to spend its whole time limit counting the
    // vectors of columns whose lists could not be stored anyway). No column under the cap:
    // the candidate limit stops the exact search.
    const std::size_t cap = room() / std::size_t(n_) + 1;
    for(int k = 0; k < n_; ++k) {
      const double limit_k = thr - free_bound(lb, k);
      if(any_complete && lists_[k].complete < limit_k) continue;
      const bool stored = lists_[k].complete >= limit_k;
      const std::size_t c = count_column(k, limit_k, stored ? best : std::min(best, cap));
      if(budget_.out_of_time()) { stop_ = Stop::time; return -1; }
      if(c < best && (stored || c < cap)) { best = c; branch = k; limit = limit_k; }
    }
    if(branch < 0) { stop_ = Stop::candidates; return -1; } // no list could be stored
    if(!grow_list(branch, limit)) return -1;
    return branch;
  }

  template <class On_solution>
  void dfs(int depth, double partial, On_solution& on_solution) {
    if(depth == n_) {
      Integer_matrix M(n_, n_);
      for(int k = 0; k < n_; ++k)
        for(int i = 0; i < n_; ++i) M(i, k) = chosen_[std::size_t(k) * n_ + i];
      *incumbent_ = on_solution(M, partial);
      return;
    }
    std::vector<double>& lb = lb_[depth];
    load_bounds(depth, lb);
    if(partial + free_bound(lb, -1) > threshold()) return;
    int branch = -1;
    double root_limit = 0;
    if(depth == 0) {
      branch = root_branch(root_limit);
      if(branch < 0) return;
    } else {
      for(int l = 0; l < n_; ++l)
        if(free_[l] && (branch < 0 || domains_[depth][l].size() < domains_[depth][branch].size())) branch = l;
    }
    load_bounds(depth, lb); // (root_branch used the same array)
    const double rest_lb = free_bound(lb, branch);
    free_[branch] = false;
    const Candidate_list& list = lists_[branch];
    const Column_domain& dom = domains_[depth][branch];
    const std::size_t count =
        depth == 0 ? std::size_t(std::upper_bound(list.cost.begin(), list.cost.end(), root_limit) - list.cost.begin())
                   : dom.size();
    for(std::size_t idx = 0; idx < count; ++idx) {
      const double c_cost = depth == 0 ? list.cost[idx] : dom.cost[idx];
      const std::int32_t* c = depth == 0 ? list.at(idx) : dom.at(idx);
      if(partial + c_cost + rest_lb > threshold()) break; // domains are sorted by cost
      if(++*nodes_ >= budget_.params().node_limit) { stop_ = Stop::nodes; break; }
      if((*nodes_ & 0x7) == 0) {
        if(budget_.out_of_time()) { stop_ = Stop::time; break; }
        budget_.progress(*nodes_, *incumbent_, progress_bound_);
        if(work_hook_ && work_offset_ + work() >= next_work_) next_work_ = work_hook_(work_offset_ + work());
      }
      const bool feasible = filter_children(depth, branch, c, partial + c_cost);
      if(stop_ != Stop::none) break;
      if(feasible) {
        std::copy(c, c + n_, chosen_.begin() + std::ptrdiff_t(branch) * n_);
        dfs(depth + 1, partial + c_cost, on_solution);
        if(stop_ != Stop::none) break;
      }
    }
    free_[branch] = true;
  }

  // u = P^T c in 64 bits (u . x = c^T P x); false if that could overflow.
  bool pairing_vector(const std::int32_t* c, std::int64_t c_max) {
    if((long double)n_ * pairing_.p_max * c_max >= 4.0e18L) return false;
    for(int i = 0; i < n_; ++i) {
      std::int64_t s = 0;
      for(int r = 0; r < n_; ++r) s += pairing_.P(r, i) * c[r];
      u_[i] = s;
    }
    return true;
  }

  // Appends to `out` the entries of a sorted source (list or parent domain) with cost <= limit
  // that pair with c to q: the filtering form of the forward check.
  template <class Source>
  void filter(const Source& src, std::size_t src_size, const std::int32_t* c, std::int64_t c_max, bool u_ok,
              std::int64_t q, double limit, Column_domain& out) {
    const bool fast = u_ok && pairing_.fast_ok(std::max(c_max, src.max_abs));
    for(std::size_t i = 0; i < src_size && src.cost[i] <= limit; ++i) {
      const std::int32_t* x = src.at(i);
      bool ok;
      if(fast) {
        std::int64_t s = 0;
        for(int a = 0; a < n_; ++a) s += u_[a] * x[a];
        ok = s == q;
      } else {
        ok = exact_pairing(pairing_.P, c, x, n_) == q;
      }
      if(ok) out.push(x, src.cost[i]);
    }
    ++filtered_;
  }

  // Builds the domains of depth+1 after fixing column `k` to vector c; false if a domain
  // empties or the bound exceeds the threshold (or on a stop, see stop_).
  bool filter_children(int depth, int k, const std::int32_t* c, double fixed_cost) {
    std::int64_t c_max = 0;
    for(int i = 0; i < n_; ++i) c_max = std::max<std::int64_t>(c_max, std::abs(std::int64_t(c[i])));
    const bool u_ok = pairing_vector(c, c_max);
    // `lb` holds the best known lower bound of every free column: already tightened for the
    // columns filtered so far, inherited from the parent for the others.
    std::vector<double>& lb = lb_[depth + 1];
    load_bounds(depth, lb);
    for(int l = 0; l < n_; ++l) {
      if(!free_[l]) continue;
      const double limit = threshold() - fixed_cost - free_bound(lb, l);
      const std::int64_t q = pairing_.Q(k, l);
      Column_domain& out = domains_[depth + 1][l];
      stored_ -= out.size();
      out.clear();
      const std::size_t parent_size = depth > 0 ? domains_[depth][l].size() : root_size(l, limit);
      bool done = false;
      if(parent_size > threshold_sublattice_) {
        // Large parent: enumerate in the child's coset (kept only here, where it may be used).
        Coset& child = cosets_[depth + 1][l];
        child = cosets_[depth][l];
        if(!u_ok || child.overflow)
          child.overflow = true;
        else
          coset_add_equation(child, u_, q);
        const Enumeration_result e =
            coset_enumerate(child, lat_.gram, target_.col(l), limit, room(), out, budget_);
        if(e == Enumeration_result::time_limit) { stop_ = Stop::time; return false; }
        if(e == Enumeration_result::too_many) { stop_ = Stop::candidates; return false; }
        done = e == Enumeration_result::ok;
        if(done) ++enumerated_;
        else out.clear();
      }
      if(!done) {
        if(depth == 0) { // the root domain is the list: make it complete that far
          if(!grow_list(l, limit)) return false;
          filter(lists_[l], lists_[l].size(), c, c_max, u_ok, q, limit, out);
        } else {
          filter(domains_[depth][l], domains_[depth][l].size(), c, c_max, u_ok, q, limit, out);
        }
      }
      stored_ += out.size();
      peak_stored_ = std::max(peak_stored_, stored_);
      if(list_total_ + stored_ > budget_.params().candidate_limit) { stop_ = Stop::candidates; return false; }
      if(out.size() == 0) return false; // domain wipe-out
      lb[l] = out.cost[0];
      if(fixed_cost + free_bound(lb, -1) > threshold()) return false;
    }
    return true;
  }

  std::vector<Candidate_list>& lists_;
  const Reduced_lattice& lat_;
  const Eigen::MatrixXd& target_;
  const Pairing& pairing_;
  const Pair_bounds& pairs_;
  std::size_t& list_total_;
  Solve_budget& budget_;
  int n_;
  std::size_t threshold_sublattice_ = 0;
  double level_ = 0;
  double* incumbent_ = nullptr;
  std::uint64_t* nodes_ = nullptr;
  Stop stop_ = Stop::none;
  std::vector<std::vector<Column_domain>> domains_; // [depth][column]; depth 0 unused (lists)
  std::vector<std::vector<Coset>> cosets_;          // [depth][column]
  std::vector<std::vector<double>> lb_;             // [depth][column]: working lower bounds in filter_children
  std::vector<bool> free_;
  std::vector<std::int32_t> chosen_; // column k of the current matrix at [k*n, k*n+n)
  std::vector<std::int64_t> u_;      // P^T c of the column just fixed
  std::size_t stored_ = 0, peak_stored_ = 0;
  std::uint64_t enumerated_ = 0, filtered_ = 0;
  std::function<std::uint64_t(std::uint64_t)> work_hook_;
  std::uint64_t work_offset_ = 0, next_work_ = std::numeric_limits<std::uint64_t>::max();
};

inline Integer_matrix round_matrix(const Eigen::MatrixXd& T) {
  Integer_matrix R(T.rows(), T.cols());
  for(Eigen::Index j = 0; j < T.cols(); ++j)
    for(Eigen::Index i = 0; i < T.rows(); ++i) {
      if(std::abs(T(i, j)) > 1e15) throw Invalid_input("target entry too large for an integer matrix");
      R(i, j) = static_cast<std::int64_t>(std::llround(T(i, j)));
    }
  return R;
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Objective `sum_j (m_j - t_j)^T gram (m_j - t_j)` of an integer matrix (columns m_j) against
/// a target (columns t_j).
/// \param gram the Gram matrix G, n x n
/// \param target the target T, n x n
/// \param Mbar an n x n integer matrix
/// \return the objective (without any constant part). Complexity: O(n^3).
/// Throws `Invalid_input` if the sizes do not match.
inline double symplectic_matching_objective(const Eigen::MatrixXd& gram, const Eigen::MatrixXd& target,
                                            const Integer_matrix& Mbar) {
  if(gram.rows() != gram.cols() || target.rows() != gram.rows() || Mbar.rows() != target.rows() ||
     Mbar.cols() != target.cols())
    throw Invalid_input("symplectic_matching_objective: size mismatch");
  return internal::matrix_cost(gram, Mbar, target);
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Reduced form of the field-alignment problem (thesis Eq. 5.16):
/// `||B^B Mbar - F||_W^2 = sum_j (m_j - t_j)^T G (m_j - t_j) + constant` with
/// `G = B^T W B`, `t_j = G^{-1} B^T W f_j` (the unconstrained real solution).
/// \param cohomology_basis `B^B`, |E| x 2g, the harmonic cohomology basis of surface B (5.4.3)
/// \param mapped_cocycles `F`, |E| x 2g, the transferred cocycles of surface A (5.4.5)
/// \param weights per-edge weights W (diagonal), empty for W = I
/// \return the reduced problem (G, T and the constant part)
/// Complexity: O(|E| g^2 + g^3).
/// Throws `Invalid_input` for mismatched sizes, a wrong number of weights or non-finite entries.
inline Symplectic_matching_problem field_alignment_problem(const Eigen::MatrixXd& cohomology_basis,
                                                           const Eigen::MatrixXd& mapped_cocycles,
                                                           const Eigen::VectorXd& weights = Eigen::VectorXd()) {
  const Eigen::MatrixXd& B = cohomology_basis;
  const Eigen::MatrixXd& F = mapped_cocycles;
  if(B.rows() != F.rows() || B.cols() != F.cols())
    throw Invalid_input("field alignment: cohomology basis is " + internal::matrix_size(B.rows(), B.cols()) +
                        " but mapped cocycles are " + internal::matrix_size(F.rows(), F.cols()));
  if(weights.size() != 0 && weights.size() != B.rows())
    throw Invalid_input("field alignment: " + std::to_string(weights.size()) + " weights for " +
                        std::to_string(B.rows()) + " edges");
  internal::check_finite(B, "cohomology basis");
  internal::check_finite(F, "mapped cocycles");
  Eigen::VectorXd w = weights.size() ? weights : Eigen::VectorXd::Ones(B.rows());
  for(Eigen::Index e = 0; e < w.size(); ++e)
    if(!(w[e] > 0) || !std::isfinite(w[e]))
      throw Invalid_input("field alignment: weight " + std::to_string(e) + " is not positive and finite");
  const Eigen::MatrixXd WB = w.asDiagonal() * B;
  Symplectic_matching_problem p;
  p.gram = B.transpose() * WB;
  p.gram = 0.5 * (p.gram + p.gram.transpose());
  Eigen::LLT<Eigen::MatrixXd> llt(p.gram);
  if(llt.info() != Eigen::Success)
    throw Invalid_input("field alignment: the cohomology basis does not have full column rank");
  p.target = llt.solve(WB.transpose() * F);
  p.constant = (F.transpose() * w.asDiagonal() * F).trace() - (p.target.transpose() * p.gram * p.target).trace();
  return p;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Reduced form of the integral-matching problem (thesis Eq. 5.15): `G = I`, `T = B_B f(B^A)`,
/// the real matrix of cycle integrals of the mapped cocycles (Eq. 5.14).
/// \param integrals the n x n matrix of cycle integrals
/// \return the reduced problem (G = I, T = integrals, constant 0)
/// Complexity: O(g^2).
inline Symplectic_matching_problem integral_matching_problem(const Eigen::MatrixXd& integrals) {
  Symplectic_matching_problem p;
  p.gram = Eigen::MatrixXd::Identity(integrals.rows(), integrals.rows());
  p.target = integrals;
  return p;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Exact integer solver for symplectic cohomology matching (thesis 5.4.6):
/// minimize `sum_j (m_j - t_j)^T gram (m_j - t_j)` over integer matrices `Mbar` (columns m_j)
/// subject to `Mbar * omega_a * Mbar^T == omega_b` (Eq. 5.8).
///
/// No a-priori box on the entries is assumed. The returned matrix is always verified exactly.
/// Deterministic: the same input gives the same result, unless the time limit stops the search.
///
/// \param gram symmetric positive definite n x n Gram matrix, n = 2g
/// \param target n x n real target, column j is t_j
/// \param omega_a, omega_b antisymmetric unimodular integer intersection forms (n x n)
/// \param params time, node and candidate limits, gap tolerances, verbosity
/// \throws Invalid_input for size mismatches, non-finite entries, a non-symmetric or non positive
///   definite Gram matrix, non-antisymmetric or non-unimodular forms.
/// \return the best matrix found, with its certificate (bound, gap, status, node count)
/// Complexity: exponential in the genus in the worst case (an integer program), bounded by the
/// time, node and candidate limits of `params`.
inline Symplectic_matching_result solve_symplectic_matching(const Eigen::MatrixXd& gram,
                                                            const Eigen::MatrixXd& target,
                                                            const Integer_matrix& omega_a,
                                                            const Integer_matrix& omega_b,
                                                            const Symplectic_matching_parameters& params =
                                                                Symplectic_matching_parameters()) {
  using namespace internal;
  Solve_budget budget(params);
  validate_matching_input(gram, target, omega_a, omega_b);
  const int n = static_cast<int>(gram.rows());
  Symplectic_matching_result res;

  Pairing pairing;
  pairing.n = n;
  pairing.P = exact_inverse_unimodular(omega_b);
  pairing.Q = exact_inverse_unimodular(omega_a);
  pairing.p_max = pairing.P.cwiseAbs().maxCoeff();

  res.rounded = round_matrix(target);
  res.rounded_is_symplectic = is_dual_symplectic(res.rounded, omega_a, omega_b);

  const Reduced_lattice lat = make_reduced_lattice(gram);
  const Eigen::MatrixXd& G = lat.gram;

  // Incumbent bookkeeping: every candidate matrix goes through `offer`, which verifies it.
  double ub = std::numeric_limits<double>::infinity();
  auto offer = [&](Integer_matrix M, bool polish) {
    if(!is_dual_symplectic(M, omega_a, omega_b)) return; // never keep an unverified matrix
    double c = matrix_cost(G, M, target);
    if(polish && params.local_search) {
      Integer_matrix N = M;
      double cn = c;
      local_search(N, cn, G, target, pairing, budget);
      if(is_dual_symplectic(N, omega_a, omega_b)) {
        cn = matrix_cost(G, N, target);
        if(cn < c) { M = N; c = cn; }
      }
    }
    if(c < ub) {
      ub = c;
      res.Mbar = M;
      res.objective = c;
      res.symplectic_verified = true;
      budget.note("incumbent " + std::to_string(c));
    }
  };

  std::size_t heuristic_work = 0; // copied from the dive schedule (declared below) into the result
  auto finish = [&](Symplectic_matching_status status, double lower_bound) {
    res.status = status;
    res.lower_bound = std::min(lower_bound, res.objective);
    if(res.Mbar.size() == 0 && status != Symplectic_matching_status::infeasible)
      res.status = Symplectic_matching_status::no_solution_found; // a limit stopped us before any matrix
    if(std::isfinite(res.objective)) {
      const double diff = std::max(0.0, res.objective - res.lower_bound);
      res.gap = diff == 0 ? 0.0 : diff / std::max(std::abs(res.objective), 1e-300);
    }
    res.symplectic_verified = res.Mbar.size() != 0 && is_dual_symplectic(res.Mbar, omega_a, omega_b);
    res.time_s = budget.elapsed();
    res.heuristic_work = heuristic_work;
    budget.progress(res.nodes, res.objective, res.lower_bound, true);
    return res;
  };

  // (1) Unconstrained optimum: closest lattice vector of every column; its cost is the root bound.
  res.unconstrained = Integer_matrix(n, n);
  std::vector<Candidate_list> lists(n);
  double root_bound = 0;
  for(int j = 0; j < n; ++j) {
    const Eigen::VectorXd t = target.col(j);
    auto cv = closest_vector(lat, t, budget);
    if(budget.timed_out()) return finish(Symplectic_matching_status::time_limit, 0.0);
    for(int i = 0; i < n; ++i) res.unconstrained(i, j) = cv.second[i];
    lists[j].n = n;
    lists[j].min_cost = cv.first;
    root_bound += cv.first;
  }
  res.unconstrained_objective = root_bound;
  res.unconstrained_is_symplectic = is_dual_symplectic(res.unconstrained, omega_a, omega_b);
  if(res.unconstrained_is_symplectic) { // the relaxation is feasible: proven optimal at once
    offer(res.unconstrained, false);
    return finish(Symplectic_matching_status::optimal, root_bound);
  }

  // (2) Incumbents: the rounding if feasible, and a symplectic-basis matrix (always feasible),
  // both polished by transvection descent.
  if(res.rounded_is_symplectic) offer(res.rounded, true);
  {
    const Integer_matrix SA = symplectic_basis(omega_a), SB = symplectic_basis(omega_b);
    offer(exact_product(exact_inverse_unimodular(SB), SA), true);
  }
  if(budget.out_of_time()) return finish(Symplectic_matching_status::time_limit, root_bound);
  std::vector<double> mins(n);
  for(int j = 0; j < n; ++j) mins[j] = lists[j].min_cost;
  bool dived = false;
  // The dive costs about n^2 coset closest-vector searches; informative data is solved by the
  // first, tiny rounds, so it runs only once they did not suffice.
  auto dive_once = [&] {
    if(dived) return;
    dived = true;
    coset_dive(G, target, pairing, ub, std::size_t(64) * n, 3, 2, [&](const Integer_matrix& M) { offer(M, true); },
               budget);
    budget.note("after the coset dive: incumbent " + std::to_string(ub));
  };

  // (3) Rounds of branch-and-bound with growing excess Delta over the root bound: lists are
  // complete up to min_j + Delta, which is exactly what a solution of cost <= bound + Delta
  // needs in column j (the other columns cost at least their minima). A round that finds no
  // solution proves lower bound + Delta; the final round (Delta >= ub - bound) proves optimality.
  // The pair bounds replace the sum of the column minima as the root bound.
  const Pair_bounds pairs = pair_bounds(lat, target, pairing, mins, res.Mbar, 200000, budget);
  if(budget.out_of_time()) return finish(Symplectic_matching_status::time_limit, root_bound);
  budget.note("pair bound " + std::to_string(pairs.total) + " (column minima " + std::to_string(root_bound) + ")");
  root_bound = std::max(root_bound, pairs.total);
  // A good incumbent keeps the rounds short: the dive runs before the first round whenever the
  // pair bound is not already attained.
  if(ub - root_bound > std::max(params.absolute_gap, params.relative_gap * std::abs(ub))) dive_once();
  // Lower bound on the cost of all columns but j, at the root.
  auto others = [&](int j) {
    const int k = pairs.partner[j];
    return k >= 0 ? root_bound - pairs.pair_min[j] + mins[k] : root_bound - mins[j];
  };
  double proven = root_bound;
  double delta = std::max(lat.shortest / 8.0, 1e-6 * std::max(1.0, root_bound));
  std::size_t total = 0, list_total = 0;
  auto record = [&](const Integer_matrix& M, double) {
    offer(M, true);
    return ub;
  };
  // The dive's share of the work, consulted at checkpoints of the branch-and-bound work (also
  // inside a round: one round may take the whole time limit).
  Dive_schedule schedule(G, target, pairing, pairs, ub, [&](const Integer_matrix& M) { offer(M, true); },
                         params.heuristic_share, params.heuristic_checkpoint, budget);
  std::uint64_t bnb_work = 0;
  auto dive_share = [&](std::uint64_t work) {
    const double before = ub;
    const std::size_t work_before = schedule.work();
    const std::uint64_t next = schedule.at(work);
    heuristic_work = schedule.work();
    if(heuristic_work != work_before)
      budget.note("dive share at " + std::to_string(work) + " branch-and-bound units: pass " +
                  std::to_string(schedule.pass()) + ", " + std::to_string(schedule.work()) + " units, " +
                  std::to_string(schedule.seconds()) + " s in the dive, incumbent " + std::to_string(ub) +
                  (ub < before ? " (improved)" : ""));
    return next;
  };
  for(;;) {
    const double tol = std::max(params.absolute_gap, params.relative_gap * std::abs(ub));
    if(ub - proven <= tol) return finish(Symplectic_matching_status::optimal, std::max(proven, ub - tol));
    if(res.rounds >= 6 || total > std::size_t(200) * n) dive_once();
    if(budget.out_of_time()) return finish(Symplectic_matching_status::time_limit, proven);
    const bool final_round = root_bound + delta >= ub;
    const double level = final_round ? ub : root_bound + delta;
    ++res.rounds;
    // Lists complete up to min_j + (level - root_bound), as long as they fit into half of the
    // candidate limit. The domains of a column whose list does not fit are enumerated in their
    // sublattices from depth 1 on (and its list grows inside the search only if it is branched
    // on at the root or its sublattice is numerically unusable).
    for(int j = 0; j < n; ++j) {
      const std::size_t half = params.candidate_limit / 2;
      const std::size_t room = half > list_total ? half - list_total : 0;
      const std::size_t before = lists[j].size();
      const double limit = level - others(j);
      const Grow_result g = grow_candidates(lists[j], lat, target.col(j), limit + 1e-12 * std::abs(limit), room, budget);
      list_total += lists[j].size() - before;
      if(g == Grow_result::time_limit) return finish(Symplectic_matching_status::time_limit, proven);
    }
    Column_search search(lists, lat, target, pairing, pairs, list_total, budget);
    search.progress_bound_ = proven;
    search.set_work_hook(bnb_work, schedule.next(), dive_share);
    const Column_search::Stop stop = search.run(level, ub, res.nodes, record);
    bnb_work += search.work();
    total = list_total + search.peak_stored();
    res.candidates = std::max(res.candidates, total);
    budget.note("round " + std::to_string(res.rounds) + ": level " + std::to_string(level) + ", " +
                std::to_string(list_total) + " list vectors, peak " + std::to_string(search.peak_stored()) +
                " domain vectors, " + std::to_string(search.enumerated()) + " sublattice enumerations, " +
                std::to_string(search.filtered()) + " filterings");
    if(stop == Column_search::Stop::candidates) {
      // The exact search ran out of memory for its candidates: spend the remaining time on
      // wider dives, which need no lists, so the best matrix keeps improving until the time limit.
      schedule.spend(std::numeric_limits<std::size_t>::max());
      heuristic_work = schedule.work();
      return finish(Symplectic_matching_status::candidate_limit, proven);
    }
    if(stop == Column_search::Stop::time) return finish(Symplectic_matching_status::time_limit, proven);
    if(stop == Column_search::Stop::nodes) return finish(Symplectic_matching_status::node_limit, proven);
    if(final_round || ub <= level) {
      // Completed with the incumbent as cutoff: nothing below ub - tol exists.
      if(!std::isfinite(ub)) return finish(Symplectic_matching_status::infeasible, proven);
      const double t2 = std::max(params.absolute_gap, params.relative_gap * std::abs(ub));
      return finish(Symplectic_matching_status::optimal, std::max(proven, ub - t2));
    }
    proven = std::max(proven, level); // no feasible matrix costs less than `level`
    budget.progress(res.nodes, ub, proven);
    dive_share(bnb_work);
    delta *= 2.0;
  }
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Same as above for a problem in reduced form (see `field_alignment_problem()`,
/// `integral_matching_problem()`). The reported objective and bound exclude `problem.constant`.
/// \param problem the reduced problem
/// \param omega_a the intersection form of the source basis
/// \param omega_b the intersection form of the target basis
/// \param params the limits and tolerances
/// \return the result, as for the other overload
/// Complexity: as the other overload.
inline Symplectic_matching_result solve_symplectic_matching(const Symplectic_matching_problem& problem,
                                                            const Integer_matrix& omega_a,
                                                            const Integer_matrix& omega_b,
                                                            const Symplectic_matching_parameters& params =
                                                                Symplectic_matching_parameters()) {
  return solve_symplectic_matching(problem.gram, problem.target, omega_a, omega_b, params);
}

/// \ingroup PkgSurfaceMapTopologyRef
/// One-line JSON summary of a result (status, objective, bound, gap, nodes, time, matrix).
/// \param r a result
/// \return the JSON text (one object)
/// Complexity: linear in the number of matrix entries of the result.
inline std::string to_json(const Symplectic_matching_result& r) {
  std::ostringstream s;
  s << std::setprecision(17);
  auto num = [&](double x) {
    if(std::isfinite(x)) s << x; else s << "null";
  };
  s << "{\"status\":\"" << to_string(r.status) << "\",\"objective\":";
  num(r.objective);
  s << ",\"lower_bound\":";
  num(r.lower_bound);
  s << ",\"gap\":";
  num(r.gap);
  s << ",\"nodes\":" << r.nodes << ",\"time_s\":" << r.time_s << ",\"rounds\":" << r.rounds
    << ",\"candidates\":" << r.candidates << ",\"heuristic_work\":" << r.heuristic_work
    << ",\"rounded_is_symplectic\":" << (r.rounded_is_symplectic ? "true" : "false")
    << ",\"symplectic_verified\":" << (r.symplectic_verified ? "true" : "false") << ",\"Mbar\":" << to_json(r.Mbar)
    << "}";
  return s.str();
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_SYMPLECTIC_MATCHING_H
