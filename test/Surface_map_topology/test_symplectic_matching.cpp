// Tests of the exact symplectic cohomology matching solver (thesis 5.4.6).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Instances are synthetic: random symplectic matrices (products of symplectic transvections,
// fixed seeds) for the standard form J and for non-standard forms P^T J P, targets = true
// matrix + noise. Optima of small instances are compared with independent brute force.
#include <CGAL/Surface_map_topology/symplectic_matching.h>

#include "smt_test.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <random>
#include <vector>

namespace SMT = CGAL::Surface_map_topology;
using SMT::Integer_matrix;
using SMT::Integer_vector;

namespace {

Integer_matrix random_unimodular(int n, int steps, std::mt19937_64& rng) {
  Integer_matrix P = Integer_matrix::Identity(n, n);
  std::uniform_int_distribution<int> idx(0, n - 1), coin(0, 1);
  for(int s = 0; s < steps; ++s) {
    const int i = idx(rng);
    int j = idx(rng);
    if(j == i) j = (i + 1) % n;
    const Integer_matrix next = [&] {
      Integer_matrix Q = P;
      Q.row(i) += (coin(rng) ? 1 : -1) * P.row(j);
      return Q;
    }();
    if(next.cwiseAbs().maxCoeff() <= 3) P = next;
  }
  for(int i = n - 1; i > 0; --i) P.row(i).swap(P.row(std::uniform_int_distribution<int>(0, i)(rng)));
  for(int i = 0; i < n; ++i)
    if(coin(rng)) P.row(i) *= -1;
  return P;
}

struct Instance {
  Integer_matrix omega_a, omega_b, Mbar; // Mbar omega_a Mbar^T = omega_b
  Eigen::MatrixXd G, T;
};

Eigen::MatrixXd random_spd(int n, double spread, std::mt19937_64& rng) {
  std::normal_distribution<double> N(0.0, 1.0);
  Eigen::MatrixXd A(n, n);
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) A(i, j) = N(rng);
  Eigen::MatrixXd G = spread * A.transpose() * A / n + Eigen::MatrixXd::Identity(n, n);
  return 0.5 * (G + G.transpose());
}

// standard: both forms J; otherwise omega = P^T J P with random unimodular P, Mbar = P_B^T S P_A^{-T}.
Instance make_instance(int g, bool standard, bool identity_gram, double noise, std::uint64_t seed,
                       std::int64_t max_entry = 3) {
  std::mt19937_64 rng(seed);
  const int n = 2 * g;
  const Integer_matrix J = SMT::standard_symplectic_form(g);
  Instance in;
  const Integer_matrix S = SMT::random_symplectic_matrix(J, 6 * n, max_entry, rng);
  if(standard) {
    in.omega_a = J;
    in.omega_b = J;
    in.Mbar = S;
  } else {
    const Integer_matrix PA = random_unimodular(n, 2 * n, rng), PB = random_unimodular(n, 2 * n, rng);
    in.omega_a = PA.transpose() * J * PA;
    in.omega_b = PB.transpose() * J * PB;
    in.Mbar = PB.transpose() * S * SMT::exact_inverse_unimodular(PA).transpose();
  }
  in.G = identity_gram ? Eigen::MatrixXd::Identity(n, n) : random_spd(n, 2.0, rng);
  std::normal_distribution<double> N(0.0, noise);
  in.T = in.Mbar.cast<double>();
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) in.T(i, j) += N(rng);
  return in;
}

SMT::Symplectic_matching_parameters quiet(double time_limit = 20.0) {
  SMT::Symplectic_matching_parameters p;
  p.verbosity = 0;
  p.time_limit_s = time_limit;
  return p;
}

double smallest_eigenvalue(const Eigen::MatrixXd& G) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(G);
  return es.eigenvalues().minCoeff();
}

// All integer vectors m with (m - t)^T G (m - t) <= radius, by scanning the box
// |m_i - t_i| <= sqrt(radius / lambda_min(G)) (every such m lies in it since
// (m - t)^T G (m - t) >= lambda_min ||m - t||^2). Independent of the solver's sphere decoder.
std::vector<std::pair<double, Integer_vector>> box_candidates(const Eigen::MatrixXd& G, const Eigen::VectorXd& t,
                                                              double radius) {
  const int n = static_cast<int>(t.size());
  const double r = std::sqrt(std::max(0.0, radius) / smallest_eigenvalue(G));
  std::vector<std::int64_t> lo(n), hi(n);
  for(int i = 0; i < n; ++i) {
    lo[i] = static_cast<std::int64_t>(std::ceil(t[i] - r));
    hi[i] = static_cast<std::int64_t>(std::floor(t[i] + r));
  }
  std::vector<std::pair<double, Integer_vector>> out;
  Integer_vector m(n);
  std::function<void(int)> rec = [&](int i) {
    if(i == n) {
      const Eigen::VectorXd d = m.cast<double>() - t;
      const double c = d.dot(G * d);
      if(c <= radius) out.emplace_back(c, m);
      return;
    }
    for(std::int64_t v = lo[i]; v <= hi[i]; ++v) {
      m[i] = v;
      rec(i + 1);
    }
  };
  rec(0);
  return out;
}

// Exhaustive optimum by independent code: columns from box scans, all combinations checked
// against Mbar omega_a Mbar^T = omega_b. `ub` must be the objective of a feasible matrix, so
// every better matrix has column j costing at most ub - sum of the other columns' minima.
double brute_force_optimum(const Instance& in, double ub) {
  const int n = static_cast<int>(in.T.cols());
  std::vector<double> mins(n);
  for(int j = 0; j < n; ++j) {
    auto all = box_candidates(in.G, in.T.col(j), ub);
    mins[j] = std::numeric_limits<double>::infinity();
    for(auto& c : all) mins[j] = std::min(mins[j], c.first);
  }
  double sum_min = 0;
  for(double v : mins) sum_min += v;
  std::vector<std::vector<std::pair<double, Integer_vector>>> cols(n);
  for(int j = 0; j < n; ++j) cols[j] = box_candidates(in.G, in.T.col(j), ub - (sum_min - mins[j]) + 1e-9);
  double best = std::numeric_limits<double>::infinity();
  Integer_matrix M(n, n);
  std::function<void(int, double)> rec = [&](int j, double partial) {
    if(j == n) {
      if(SMT::is_dual_symplectic(M, in.omega_a, in.omega_b)) best = std::min(best, partial);
      return;
    }
    for(auto& c : cols[j]) {
      if(partial + c.first > ub + 1e-9) continue;
      M.col(j) = c.second;
      rec(j + 1, partial + c.first);
    }
  };
  rec(0, 0.0);
  return best;
}

void check_result_valid(const SMT::Symplectic_matching_result& r, const Instance& in) {
  SMT_CHECK(r.symplectic_verified);
  SMT_CHECK(SMT::is_dual_symplectic(r.Mbar, in.omega_a, in.omega_b));
  SMT_CHECK_NEAR(r.objective, SMT::symplectic_matching_objective(in.G, in.T, r.Mbar), 1e-9 * (1 + r.objective));
  SMT_CHECK_LE(r.lower_bound, r.objective + 1e-12);
}

// ------------------------------------------------------------------------------------------

void test_symplectic_basis() {
  for(int g = 1; g <= 4; ++g)
    for(std::uint64_t seed = 1; seed <= 3; ++seed) {
      std::mt19937_64 rng(seed * 31 + g);
      const Integer_matrix P = random_unimodular(2 * g, 4 * g, rng);
      const Integer_matrix omega = P.transpose() * SMT::standard_symplectic_form(g) * P;
      const Integer_matrix S = SMT::internal::symplectic_basis(omega);
      SMT_CHECK(S * omega * S.transpose() == SMT::standard_symplectic_form(g));
    }
}

void test_lattice_reduction() {
  std::mt19937_64 rng(7);
  for(int n : {2, 4, 8, 16}) {
    const Eigen::MatrixXd G = random_spd(n, 50.0, rng);
    const auto lat = SMT::internal::make_reduced_lattice(G);
    const SMT::Exact_integer det = SMT::exact_determinant(lat.U);
    SMT_CHECK(det == 1 || det == -1);
    SMT_CHECK(lat.U * lat.U_inverse == Integer_matrix::Identity(n, n));
    // R^T R must reproduce U^T G U.
    Eigen::MatrixXd R(n, n);
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < n; ++j) R(i, j) = static_cast<double>(lat.R[i][j]);
    const Eigen::MatrixXd Gr = lat.U.cast<double>().transpose() * G * lat.U.cast<double>();
    SMT_CHECK((R.transpose() * R - Gr).norm() <= 1e-9 * Gr.norm());
  }
}

// Cosets of the pairing equations: x0 satisfies every equation, K spans their integer kernel,
// and a known integer solution stays in the coset.
void test_cosets() {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> coef(-3, 3);
  for(int trial = 0; trial < 20; ++trial) {
    const int n = 8;
    Integer_vector known(n);
    for(int i = 0; i < n; ++i) known[i] = coef(rng);
    auto c = SMT::internal::full_coset(n);
    std::vector<std::vector<std::int64_t>> rows;
    std::vector<std::int64_t> rhs;
    for(int e = 0; e < 5; ++e) {
      std::vector<std::int64_t> a(n);
      std::int64_t beta = 0;
      for(int i = 0; i < n; ++i) { a[i] = coef(rng); beta += a[i] * known[i]; }
      SMT_CHECK(SMT::internal::coset_add_equation(c, a, beta));
      rows.push_back(a);
      rhs.push_back(beta);
    }
    SMT_CHECK_EQ(int(c.K.cols()), n - 5);
    for(std::size_t e = 0; e < rows.size(); ++e) {
      std::int64_t s = 0;
      for(int i = 0; i < n; ++i) s += rows[e][i] * c.x0[i];
      SMT_CHECK_EQ(s, rhs[e]);
      for(int j = 0; j < c.K.cols(); ++j) {
        std::int64_t z = 0;
        for(int i = 0; i < n; ++i) z += rows[e][i] * c.K(i, j);
        SMT_CHECK_EQ(z, std::int64_t(0));
      }
    }
    // known - x0 must be an integer combination of the kernel basis: Smith-free check through
    // the closest coset vector to `known`, which must be `known` itself at cost 0.
    SMT::Symplectic_matching_parameters p = quiet();
    SMT::internal::Solve_budget budget(p);
    const auto best = SMT::internal::coset_best(c, Eigen::MatrixXd::Identity(n, n), known.cast<double>(), 1, budget);
    SMT_CHECK(!best.empty() && best[0].first < 1e-12);
    // An equation with no integer solution empties the coset: 2 x_0 = 1 in the kernel direction.
    auto c2 = SMT::internal::full_coset(n);
    std::vector<std::int64_t> a(n, 0);
    a[0] = 2;
    SMT_CHECK(!SMT::internal::coset_add_equation(c2, a, 1));
    SMT_CHECK(c2.empty);
  }
}

// Sublattice enumeration (the domains of deep columns) returns exactly the filtered candidate
// list: every vector of cost <= limit that pairs correctly with the fixed columns, in the same
// order (cost, then lexicographic). Cross-checked against an independent box scan.
void test_sublattice_enumeration() {
  std::mt19937_64 rng(23);
  int nonempty = 0;
  for(int trial = 0; trial < 30; ++trial) {
    const int g = 2 + trial % 2, n = 2 * g;
    const Instance in = make_instance(g, trial % 3 != 0, false, 0.3, 500 + trial);
    const Integer_matrix P = SMT::exact_inverse_unimodular(in.omega_b), Q = SMT::exact_inverse_unimodular(in.omega_a);
    const int l = static_cast<int>(rng() % n);
    const Eigen::VectorXd t = in.T.col(l);
    const auto lat = SMT::internal::make_reduced_lattice(in.G);
    SMT::Symplectic_matching_parameters p = quiet();
    SMT::internal::Solve_budget budget(p);
    // Fixed columns: a random subset of the true matrix's other columns.
    std::vector<int> fixed;
    for(int k = 0; k < n; ++k)
      if(k != l && rng() % 2) fixed.push_back(k);
    if(fixed.empty()) fixed.push_back((l + 1) % n);
    SMT::internal::Coset coset = SMT::internal::full_coset(n);
    if(trial % 2) coset.K = lat.U; // the solver starts from the reduced basis
    for(int k : fixed) {
      std::vector<std::int64_t> u(n, 0);
      for(int i = 0; i < n; ++i)
        for(int r = 0; r < n; ++r) u[i] += P(r, i) * in.Mbar(r, k);
      SMT_CHECK(SMT::internal::coset_add_equation(coset, u, Q(k, l)));
    }
    const double limit = SMT::internal::column_cost(in.G, in.Mbar.col(l), t) + 2.0 * (trial % 4) * lat.shortest;
    SMT::internal::Column_domain enumerated;
    SMT_CHECK(SMT::internal::coset_enumerate(coset, in.G, t, limit, 1000000, enumerated, budget) ==
              SMT::internal::Enumeration_result::ok);
    // Filtered: the complete candidate list up to `limit`, restricted by the pairings.
    SMT::internal::Candidate_list list;
    SMT_CHECK(SMT::internal::grow_candidates(list, lat, t, limit, 10000000, budget) == SMT::internal::Grow_result::ok);
    std::vector<std::size_t> kept;
    for(std::size_t i = 0; i < list.size(); ++i) {
      bool ok = true;
      for(int k : fixed) {
        std::vector<std::int32_t> mk(n);
        for(int r = 0; r < n; ++r) mk[r] = static_cast<std::int32_t>(in.Mbar(r, k));
        ok = ok && SMT::internal::exact_pairing(P, mk.data(), list.at(i), n) == Q(k, l);
      }
      if(ok) kept.push_back(i);
    }
    SMT_CHECK_EQ(enumerated.size(), kept.size());
    bool same = enumerated.size() == kept.size();
    for(std::size_t i = 0; same && i < kept.size(); ++i) {
      same = enumerated.cost[i] == list.cost[kept[i]];
      for(int a = 0; a < n; ++a) same = same && enumerated.at(i)[a] == list.at(kept[i])[a];
    }
    SMT_CHECK(same);
    // Independent count: box scan, pairing checked with Eigen integer products.
    std::size_t box = 0;
    for(const auto& [c, m] : box_candidates(in.G, t, limit)) {
      bool ok = true;
      for(int k : fixed) ok = ok && Integer_vector(in.Mbar.col(k)).dot(P * m) == Q(k, l);
      box += ok;
    }
    SMT_CHECK_EQ(enumerated.size(), box);
    nonempty += enumerated.size() > 1; // the true column is always in it; usually more
  }
  SMT_CHECK(nonempty >= 10);
}

// The pair bound of two partner columns equals the exhaustive minimum over pairs (x, y) with
// x^T P y = Q_jk (box scans), so the root bound of the search is valid and exact.
void test_pair_bound() {
  for(int trial = 0; trial < 12; ++trial) {
    const int g = 1 + trial % 2, n = 2 * g;
    const Instance in = make_instance(g, trial % 2 == 0, trial % 3 == 0, 0.45, 900 + trial);
    const Integer_matrix P = SMT::exact_inverse_unimodular(in.omega_b), Q = SMT::exact_inverse_unimodular(in.omega_a);
    const auto lat = SMT::internal::make_reduced_lattice(in.G);
    SMT::Symplectic_matching_parameters p = quiet();
    SMT::internal::Solve_budget budget(p);
    SMT::internal::Pairing pairing;
    pairing.n = n;
    pairing.P = P;
    pairing.Q = Q;
    pairing.p_max = P.cwiseAbs().maxCoeff();
    std::vector<double> mins(n);
    for(int j = 0; j < n; ++j) mins[j] = SMT::internal::closest_vector(lat, in.T.col(j), budget).first;
    const auto pb = SMT::internal::pair_bounds(lat, in.T, pairing, mins, in.Mbar, 200000, budget);
    double total = 0;
    for(int j = 0; j < n; ++j) {
      const int k = pb.partner[j];
      if(k < 0) { total += mins[j]; continue; }
      SMT_CHECK(Q(j, k) != 0);
      if(k < j) continue;
      const Eigen::VectorXd tj = in.T.col(j), tk = in.T.col(k);
      const double ub = SMT::internal::column_cost(in.G, in.Mbar.col(j), tj) +
                        SMT::internal::column_cost(in.G, in.Mbar.col(k), tk);
      double best = std::numeric_limits<double>::infinity();
      const auto xs = box_candidates(in.G, tj, ub - mins[k] + 1e-9), ys = box_candidates(in.G, tk, ub - mins[j] + 1e-9);
      for(const auto& [cx, x] : xs)
        for(const auto& [cy, y] : ys)
          if(cx + cy < best && Integer_vector(P.transpose() * x).dot(y) == Q(j, k)) best = cx + cy;
      SMT_CHECK(std::abs(pb.pair_min[j] - best) <= 1e-9 * (1 + best));
      total += pb.pair_min[j];
    }
    SMT_CHECK(std::abs(pb.total - total) <= 1e-9 * (1 + total));
    const auto r = SMT::solve_symplectic_matching(in.G, in.T, in.omega_a, in.omega_b, p);
    SMT_CHECK(r.status == SMT::Symplectic_matching_status::optimal && pb.total <= r.objective + 1e-9);
  }
}

// The search gives the same optimum whether column domains are always enumerated in their
// sublattices (threshold 0), chosen by size (default) or always filtered (maximum).
void test_sublattice_search_modes() {
  for(int trial = 0; trial < 6; ++trial) {
    const int g = 2 + trial % 2;
    const Instance in = make_instance(g, trial % 2 == 0, false, 0.35, 1300 + trial);
    std::vector<SMT::Symplectic_matching_result> results;
    for(std::size_t threshold : {std::size_t(0), SMT::Symplectic_matching_parameters().sublattice_threshold,
                                 std::numeric_limits<std::size_t>::max()}) {
      SMT::Symplectic_matching_parameters p = quiet(60);
      p.sublattice_threshold = threshold;
      results.push_back(SMT::solve_symplectic_matching(in.G, in.T, in.omega_a, in.omega_b, p));
      SMT_CHECK(results.back().status == SMT::Symplectic_matching_status::optimal);
      SMT_CHECK(results.back().symplectic_verified);
    }
    for(std::size_t i = 1; i < results.size(); ++i) {
      SMT_CHECK(results[i].Mbar == results[0].Mbar);
      SMT_CHECK_EQ(results[i].objective, results[0].objective);
    }
  }
}

// The coset dive alone produces feasible (verified) matrices; with informative data the
// greedy pass already finds the true matrix.
void test_coset_dive() {
  for(int g = 2; g <= 4; ++g) {
    const Instance in = make_instance(g, false, false, 0.1, 7000 + g);
    const int n = 2 * g;
    SMT::Symplectic_matching_parameters p = quiet();
    SMT::internal::Solve_budget budget(p);
    SMT::internal::Pairing pairing;
    pairing.n = n;
    pairing.P = SMT::exact_inverse_unimodular(in.omega_b);
    pairing.Q = SMT::exact_inverse_unimodular(in.omega_a);
    pairing.p_max = pairing.P.cwiseAbs().maxCoeff();
    const auto lat = SMT::internal::make_reduced_lattice(in.G);
    std::vector<double> mins(n);
    for(int j = 0; j < n; ++j) mins[j] = SMT::internal::closest_vector(lat, in.T.col(j), budget).first;
    double ub = std::numeric_limits<double>::infinity();
    int leaves = 0, valid = 0;
    Integer_matrix best;
    SMT::internal::coset_dive(in.G, in.T, pairing, ub, 1000, 2, 1, [&](const Integer_matrix& M) {
      ++leaves;
      if(SMT::is_dual_symplectic(M, in.omega_a, in.omega_b)) {
        ++valid;
        const double c = SMT::symplectic_matching_objective(in.G, in.T, M);
        if(c < ub) { ub = c; best = M; }
      }
    }, budget);
    SMT_CHECK(leaves > 0);
    SMT_CHECK_EQ(valid, leaves);
    SMT_CHECK(best == in.Mbar);
  }
}

SMT::internal::Pairing make_pairing(const Instance& in) {
  SMT::internal::Pairing pairing;
  pairing.n = static_cast<int>(in.G.rows());
  pairing.P = SMT::exact_inverse_unimodular(in.omega_b);
  pairing.Q = SMT::exact_inverse_unimodular(in.omega_a);
  pairing.p_max = pairing.P.cwiseAbs().maxCoeff();
  return pairing;
}

bool matrix_less(const Integer_matrix& a, const Integer_matrix& b) {
  return std::lexicographical_compare(a.data(), a.data() + a.size(), b.data(), b.data() + b.size());
}

// The dive passes with exactly D discrepancies (used by the dive's share of the work) partition
// the paths of one pass with at most D_max: without an incumbent (no pruning), the leaves of
// the passes D = 0..D_max are those of the single pass, each exactly once.
void test_dive_passes_partition() {
  for(int g = 2; g <= 3; ++g) {
    const Instance in = make_instance(g, g == 2, false, 0.4, 7100 + g);
    const SMT::internal::Pairing pairing = make_pairing(in);
    SMT::Symplectic_matching_parameters p = quiet();
    SMT::internal::Solve_budget budget(p);
    const double none = std::numeric_limits<double>::infinity();
    const int d_max = 3;
    std::vector<Integer_matrix> at_most, exactly;
    SMT::internal::Dive_pass single;
    SMT::internal::coset_dive_pass(in.G, in.T, pairing, {}, {}, none, 3, d_max, false, single,
                                   [&](const Integer_matrix& M) { at_most.push_back(M); }, budget);
    SMT_CHECK(single.complete);
    std::size_t work = 0;
    int nonempty_passes = 0;
    for(int D = 0; D <= d_max; ++D) {
      SMT::internal::Dive_pass pass;
      const std::size_t before = exactly.size();
      SMT::internal::coset_dive_pass(in.G, in.T, pairing, {}, {}, none, 3, D, true, pass,
                                     [&](const Integer_matrix& M) { exactly.push_back(M); }, budget);
      SMT_CHECK(pass.complete);
      if(exactly.size() > before) ++nonempty_passes;
      work += pass.work;
    }
    SMT_CHECK(at_most.size() >= 10);
    SMT_CHECK(nonempty_passes >= 3);
    std::sort(at_most.begin(), at_most.end(), matrix_less);
    std::sort(exactly.begin(), exactly.end(), matrix_less);
    SMT_CHECK(std::adjacent_find(exactly.begin(), exactly.end()) == exactly.end()); // no leaf twice
    SMT_CHECK(at_most == exactly);
    for(const Integer_matrix& M : exactly) SMT_CHECK(SMT::is_dual_symplectic(M, in.omega_a, in.omega_b));
    // A work limit stops a pass: it is then reported incomplete.
    SMT::internal::Dive_pass limited;
    limited.max_work = work / 4;
    SMT::internal::coset_dive_pass(in.G, in.T, pairing, {}, {}, none, 3, d_max, true, limited,
                                   [](const Integer_matrix&) {}, budget);
    SMT_CHECK(!limited.complete);
  }
}

// Hard instances (isotropic noise comparable to the lattice spacing) stopped by a node limit:
// the dive's share of the work never makes the best matrix worse than the plain
// branch-and-bound (share 0) with the same node limit, improves it on some, is deterministic
// (node counts included), and stays out of the way of easy instances.
void test_dive_share() {
  int improved = 0;
  for(int trial = 0; trial < 4; ++trial) {
    const Instance in = make_instance(5 + trial % 2, false, false, 0.45, 7300 + trial);
    SMT::Symplectic_matching_parameters p = quiet(600);
    p.node_limit = 3000;
    p.heuristic_share = 0;
    const auto plain = SMT::solve_symplectic_matching(in.G, in.T, in.omega_a, in.omega_b, p);
    p.heuristic_share = SMT::Symplectic_matching_parameters().heuristic_share;
    const auto shared = SMT::solve_symplectic_matching(in.G, in.T, in.omega_a, in.omega_b, p);
    const auto again = SMT::solve_symplectic_matching(in.G, in.T, in.omega_a, in.omega_b, p);
    check_result_valid(plain, in);
    check_result_valid(shared, in);
    SMT_CHECK_EQ(plain.heuristic_work, std::size_t(0));
    SMT_CHECK(shared.heuristic_work > 0);
    SMT_CHECK_LE(shared.objective, plain.objective + 1e-9);
    if(shared.objective < plain.objective - 1e-9) ++improved;
    std::cout << "dive share, genus " << 5 + trial % 2 << ": objective " << plain.objective << " -> " << shared.objective
              << " (" << plain.nodes << ", " << shared.nodes << " nodes, dive work " << shared.heuristic_work << ")"
              << std::endl;
    SMT_CHECK(again.Mbar == shared.Mbar);
    SMT_CHECK_EQ(again.nodes, shared.nodes);
    SMT_CHECK_EQ(again.heuristic_work, shared.heuristic_work);
  }
  SMT_CHECK(improved > 0);
}

// Small noise: the true matrix is recovered and proven optimal.
void test_recovers_truth() {
  int count = 0;
  for(int g = 1; g <= 4; ++g)
    for(int variant = 0; variant < 4; ++variant) {
      const bool standard = variant % 2 == 0, identity = variant < 2;
      const Instance in = make_instance(g, standard, identity, 0.12, 1000 + 10 * g + variant);
      SMT_CHECK(SMT::is_dual_symplectic(in.Mbar, in.omega_a, in.omega_b)); // the generator itself
      const auto r = SMT::solve_symplectic_matching(in.G, in.T, in.omega_a, in.omega_b, quiet());
      SMT_CHECK(r.status == SMT::Symplectic_matching_status::optimal);
      SMT_CHECK(r.Mbar == in.Mbar);
      check_result_valid(r, in);
      SMT_CHECK_NEAR(r.gap, 0.0, 1e-8);
      SMT_CHECK_EQ(r.heuristic_work, std::size_t(0)); // solved before the dive's first share
      ++count;
    }
  SMT_CHECK_EQ(count, 16);
}

// Moderate and large noise: proven optimal, never worse than the true matrix.
void test_noisy_optimal() {
  for(int g = 1; g <= 4; ++g)
    for(double noise : {0.3, 0.45})
      for(int variant = 0; variant < 2; ++variant) {
        const Instance in = make_instance(g, variant == 0, variant == 0, noise, 2000 + 97 * g + int(noise * 100) + variant);
        const auto r = SMT::solve_symplectic_matching(in.G, in.T, in.omega_a, in.omega_b, quiet());
        SMT_CHECK(r.status == SMT::Symplectic_matching_status::optimal);
        check_result_valid(r, in);
        SMT_CHECK_LE(r.objective, SMT::symplectic_matching_objective(in.G, in.T, in.Mbar) + 1e-9);
        SMT_CHECK_LE(r.unconstrained_objective, r.objective + 1e-12);
      }
}

// Genus 1: compare with brute force over all 2 x 2 integer matrices in a box that provably
// contains every matrix at least as good as the true one.
void test_brute_force_genus1() {
  int compared = 0, non_symplectic_rounding = 0;
  for(std::uint64_t seed = 0; seed < 24; ++seed) {
    const double noise = 0.3 + 0.1 * double(seed % 8);
    Instance in = make_instance(1, seed % 3 != 0, seed % 2 == 0, noise, 3000 + seed, 4);
    const double ub = SMT::symplectic_matching_objective(in.G, in.T, in.Mbar);
    // Box radius per entry: ||m_j - t_j||^2 <= f(M) / lambda_min(G) <= ub / lambda_min(G).
    const double r = std::sqrt(ub / smallest_eigenvalue(in.G));
    double best = std::numeric_limits<double>::infinity();
    Integer_matrix M(2, 2), best_M;
    for(std::int64_t a = std::ceil(in.T(0, 0) - r); a <= std::floor(in.T(0, 0) + r); ++a)
      for(std::int64_t b = std::ceil(in.T(0, 1) - r); b <= std::floor(in.T(0, 1) + r); ++b)
        for(std::int64_t c = std::ceil(in.T(1, 0) - r); c <= std::floor(in.T(1, 0) + r); ++c)
          for(std::int64_t d = std::ceil(in.T(1, 1) - r); d <= std::floor(in.T(1, 1) + r); ++d) {
            M << a, b, c, d;
            if(!SMT::is_dual_symplectic(M, in.omega_a, in.omega_b)) continue;
            const double f = SMT::symplectic_matching_objective(in.G, in.T, M);
            if(f < best) { best = f; best_M = M; }
          }
    const auto res = SMT::solve_symplectic_matching(in.G, in.T, in.omega_a, in.omega_b, quiet());
    SMT_CHECK(res.status == SMT::Symplectic_matching_status::optimal);
    check_result_valid(res, in);
    SMT_CHECK_NEAR(res.objective, best, 1e-9 * (1 + best));
    if(!res.rounded_is_symplectic) ++non_symplectic_rounding;
    ++compared;
  }
  SMT_CHECK_EQ(compared, 24);
  SMT_CHECK(non_symplectic_rounding > 0); // the noise is large enough to break rounding
}

// Genus 2: compare with an exhaustive column search that uses none of the solver's machinery.
void test_brute_force_genus2() {
  int non_symplectic_rounding = 0, shared_runs = 0;
  for(std::uint64_t seed = 0; seed < 8; ++seed) {
    const Instance in = make_instance(2, seed % 2 == 0, seed % 4 < 2, 0.3 + 0.03 * double(seed), 4000 + seed, 2);
    const double ub = SMT::symplectic_matching_objective(in.G, in.T, in.Mbar);
    const double best = brute_force_optimum(in, ub);
    const auto res = SMT::solve_symplectic_matching(in.G, in.T, in.omega_a, in.omega_b, quiet());
    SMT_CHECK(res.status == SMT::Symplectic_matching_status::optimal);
    check_result_valid(res, in);
    SMT_CHECK_NEAR(res.objective, best, 1e-9 * (1 + best));
    if(!res.rounded_is_symplectic) ++non_symplectic_rounding;
    // The dive's share interleaved from the first checkpoint on: same proven optimum.
    SMT::Symplectic_matching_parameters p = quiet();
    p.heuristic_checkpoint = 1;
    const auto interleaved = SMT::solve_symplectic_matching(in.G, in.T, in.omega_a, in.omega_b, p);
    SMT_CHECK(interleaved.status == SMT::Symplectic_matching_status::optimal);
    check_result_valid(interleaved, in);
    SMT_CHECK_NEAR(interleaved.objective, best, 1e-9 * (1 + best));
    if(interleaved.heuristic_work > 0) ++shared_runs;
  }
  SMT_CHECK(non_symplectic_rounding > 0);
  SMT_CHECK(shared_runs > 0); // some searches lasted past the first checkpoint
}

// A target whose rounding is singular (hence not symplectic) still yields the proven optimum.
void test_rounding_not_symplectic() {
  Instance in;
  in.omega_a = in.omega_b = SMT::standard_symplectic_form(1);
  in.G = Eigen::MatrixXd::Identity(2, 2);
  in.T.resize(2, 2);
  in.T << 1.0, 0.6, 0.0, 0.45; // rounds to [[1,1],[0,0]], determinant 0
  const auto r = SMT::solve_symplectic_matching(in.G, in.T, in.omega_a, in.omega_b, quiet());
  SMT_CHECK(!r.rounded_is_symplectic);
  SMT_CHECK(!r.unconstrained_is_symplectic);
  SMT_CHECK(r.status == SMT::Symplectic_matching_status::optimal);
  check_result_valid(r, in);
  // Optimum: [[1,0],[0,1]] (cost 0.36 + 0.3025) or [[1,1],[0,1]] (0.16 + 0.3025).
  Integer_matrix expected(2, 2);
  expected << 1, 1, 0, 1;
  SMT_CHECK(r.Mbar == expected);
  SMT_CHECK_NEAR(r.objective, 0.16 + 0.3025, 1e-12);

  // Genus 3: break the rounding of a recovered instance by pushing two entries across 0.5.
  Instance big = make_instance(3, true, true, 0.05, 5000);
  big.T(0, 0) += big.T(0, 0) >= big.Mbar(0, 0) ? 0.55 : -0.55;
  big.T(3, 1) += 0.58;
  const auto rb = SMT::solve_symplectic_matching(big.G, big.T, big.omega_a, big.omega_b, quiet());
  SMT_CHECK(!rb.rounded_is_symplectic);
  SMT_CHECK(rb.status == SMT::Symplectic_matching_status::optimal);
  check_result_valid(rb, big);
  SMT_CHECK_LE(rb.objective, SMT::symplectic_matching_objective(big.G, big.T, big.Mbar) + 1e-12);
  SMT_CHECK(rb.objective > rb.unconstrained_objective);
}

// An uninformative target (uniform noise of amplitude 6) with a tiny time limit.
void test_time_limit() {
  std::mt19937_64 rng(77);
  const int g = 4, n = 8;
  Instance in;
  in.omega_a = SMT::standard_symplectic_form(g);
  std::mt19937_64 rng2(78);
  const Integer_matrix P = random_unimodular(n, 20, rng2);
  in.omega_b = P.transpose() * SMT::standard_symplectic_form(g) * P;
  in.G = random_spd(n, 20.0, rng);
  std::uniform_real_distribution<double> U(-6.0, 6.0);
  in.T.resize(n, n);
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) in.T(i, j) = U(rng);
  for(double limit : {0.05, 0.3}) {
    auto p = quiet(limit);
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = SMT::solve_symplectic_matching(in.G, in.T, in.omega_a, in.omega_b, p);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    SMT_CHECK_LE(wall, 1.1 * limit + 0.05);
    SMT_CHECK_LE(r.time_s, 1.1 * limit + 0.05);
    SMT_CHECK(r.status == SMT::Symplectic_matching_status::time_limit ||
              r.status == SMT::Symplectic_matching_status::no_solution_found);
    if(r.status == SMT::Symplectic_matching_status::time_limit) {
      check_result_valid(r, in);
      SMT_CHECK(r.gap > 0);
    } else {
      SMT_CHECK(r.Mbar.size() == 0);
      SMT_CHECK(!r.symplectic_verified);
    }
  }
  // Node and candidate limits stop the same instance with a valid best matrix.
  auto p = quiet(20.0);
  p.node_limit = 50;
  const auto rn = SMT::solve_symplectic_matching(in.G, in.T, in.omega_a, in.omega_b, p);
  SMT_CHECK(rn.status == SMT::Symplectic_matching_status::node_limit ||
            rn.status == SMT::Symplectic_matching_status::candidate_limit);
  SMT_CHECK_LE(rn.nodes, std::uint64_t(50));
  check_result_valid(rn, in);
  p.node_limit = std::numeric_limits<std::uint64_t>::max();
  p.candidate_limit = 100;
  const auto rc = SMT::solve_symplectic_matching(in.G, in.T, in.omega_a, in.omega_b, p);
  SMT_CHECK(rc.status == SMT::Symplectic_matching_status::candidate_limit);
  SMT_CHECK_LE(rc.candidates, std::size_t(100));
  check_result_valid(rc, in);
}

void test_determinism() {
  const Instance in = make_instance(3, false, false, 0.4, 6000);
  const auto a = SMT::solve_symplectic_matching(in.G, in.T, in.omega_a, in.omega_b, quiet());
  const auto b = SMT::solve_symplectic_matching(in.G, in.T, in.omega_a, in.omega_b, quiet());
  SMT_CHECK(a.Mbar == b.Mbar);
  SMT_CHECK_EQ(a.nodes, b.nodes);
  SMT_CHECK_EQ(a.objective, b.objective);
}

// Eq. 5.16 through field_alignment_problem: the reduced objective plus the constant equals the
// weighted residual ||B Mbar - F||_W^2, and the true matrix is recovered.
void test_field_alignment() {
  std::mt19937_64 rng(8000);
  const int g = 3, n = 6, edges = 60;
  const Instance base = make_instance(g, false, true, 0.0, 8001);
  std::normal_distribution<double> N(0.0, 1.0);
  Eigen::MatrixXd B(edges, n);
  for(int e = 0; e < edges; ++e)
    for(int j = 0; j < n; ++j) B(e, j) = N(rng);
  Eigen::VectorXd w(edges);
  for(int e = 0; e < edges; ++e) w[e] = 0.5 + std::abs(N(rng));
  Eigen::MatrixXd F = B * base.Mbar.cast<double>();
  for(int e = 0; e < edges; ++e)
    for(int j = 0; j < n; ++j) F(e, j) += 0.3 * N(rng);
  const auto problem = SMT::field_alignment_problem(B, F, w);
  const auto r = SMT::solve_symplectic_matching(problem, base.omega_a, base.omega_b, quiet());
  SMT_CHECK(r.status == SMT::Symplectic_matching_status::optimal);
  SMT_CHECK(r.Mbar == base.Mbar);
  SMT_CHECK(r.symplectic_verified);
  const Eigen::MatrixXd residual = B * r.Mbar.cast<double>() - F;
  const double direct = (residual.transpose() * w.asDiagonal() * residual).trace();
  SMT_CHECK_NEAR(r.objective + problem.constant, direct, 1e-8 * direct);

  const auto p15 = SMT::integral_matching_problem(base.Mbar.cast<double>() + 0.2 * Eigen::MatrixXd::Ones(n, n));
  const auto r15 = SMT::solve_symplectic_matching(p15, base.omega_a, base.omega_b, quiet());
  SMT_CHECK(r15.Mbar == base.Mbar);
  SMT_CHECK_NEAR(r15.objective, 0.04 * n * n, 1e-9);

  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::field_alignment_problem(B, F.leftCols(n - 1)), "mapped cocycles");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::field_alignment_problem(B, F, Eigen::VectorXd::Ones(3)), "weights");
  Eigen::MatrixXd B_rank = B;
  B_rank.col(1) = B_rank.col(0);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::field_alignment_problem(B_rank, F), "full column rank");
}

void test_bad_input() {
  const Instance in = make_instance(2, true, true, 0.1, 9000);
  const auto p = quiet();
  Integer_matrix not_anti = in.omega_a;
  not_anti(0, 1) = 2;
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::solve_symplectic_matching(in.G, in.T, not_anti, in.omega_b, p),
                   "omega_a is not antisymmetric");
  Integer_matrix not_unimodular = 2 * in.omega_b;
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::solve_symplectic_matching(in.G, in.T, in.omega_a, not_unimodular, p),
                   "omega_b is not unimodular (determinant 16");
  Integer_matrix singular = in.omega_a;
  singular.row(3).setZero();
  singular.col(3).setZero();
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::solve_symplectic_matching(in.G, in.T, singular, in.omega_b, p),
                   "not unimodular (determinant 0");
  SMT_CHECK_THROWS(SMT::Invalid_input,
                   SMT::solve_symplectic_matching(in.G, in.T, SMT::standard_symplectic_form(3), in.omega_b, p),
                   "omega_a has size 6 x 6, expected 4 x 4");
  SMT_CHECK_THROWS(SMT::Invalid_input,
                   SMT::solve_symplectic_matching(in.G, in.T.leftCols(3), in.omega_a, in.omega_b, p),
                   "target has size 4 x 3");
  SMT_CHECK_THROWS(SMT::Invalid_input,
                   SMT::solve_symplectic_matching(Eigen::MatrixXd::Identity(3, 3), in.T.topLeftCorner(3, 3),
                                                  in.omega_a, in.omega_b, p),
                   "expected n x n with n = 2g");
  Eigen::MatrixXd indefinite = in.G;
  indefinite(2, 2) = -1.0;
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::solve_symplectic_matching(indefinite, in.T, in.omega_a, in.omega_b, p),
                   "not positive definite");
  Eigen::MatrixXd semidefinite = Eigen::MatrixXd::Ones(4, 4);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::solve_symplectic_matching(semidefinite, in.T, in.omega_a, in.omega_b, p),
                   "not positive definite");
  Eigen::MatrixXd asym = in.G;
  asym(0, 1) += 0.5;
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::solve_symplectic_matching(asym, in.T, in.omega_a, in.omega_b, p),
                   "not symmetric");
  Eigen::MatrixXd nan_target = in.T;
  nan_target(1, 2) = std::numeric_limits<double>::quiet_NaN();
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::solve_symplectic_matching(in.G, nan_target, in.omega_a, in.omega_b, p),
                   "target has a non-finite entry at (1,2)");
  Eigen::MatrixXd inf_gram = in.G;
  inf_gram(0, 0) = std::numeric_limits<double>::infinity();
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::solve_symplectic_matching(inf_gram, in.T, in.omega_a, in.omega_b, p),
                   "Gram matrix has a non-finite entry");
}

} // namespace

int main() {
  const auto t0 = std::chrono::steady_clock::now();
  auto lap = [&](const char* what) {
    std::cout << what << ": " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
              << " s" << std::endl;
  };
  test_symplectic_basis();
  test_lattice_reduction();
  test_cosets();
  test_coset_dive();
  test_dive_passes_partition();
  lap("basis and lattice");
  test_sublattice_enumeration();
  test_pair_bound();
  test_sublattice_search_modes();
  lap("sublattice enumeration and pair bounds");
  test_recovers_truth();
  lap("recovers truth");
  test_noisy_optimal();
  lap("noisy optimal");
  test_brute_force_genus1();
  test_brute_force_genus2();
  lap("brute force");
  test_rounding_not_symplectic();
  test_dive_share();
  lap("dive share");
  test_time_limit();
  lap("limits");
  test_determinism();
  test_field_alignment();
  test_bad_input();
  lap("all");
  return smt_test::summary();
}
