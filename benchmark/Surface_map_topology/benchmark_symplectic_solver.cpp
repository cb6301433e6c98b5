// Timings of the exact symplectic matching solver (thesis 5.4.6) on synthetic instances.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// For each genus g = 1..gmax (and each seed): a random symplectic matrix (product of
// transvections, fixed seed) between a standard form and a random non-standard form
// P^T J P, a random SPD Gram matrix (or the identity), and a target = true matrix + Gaussian
// noise. Prints one JSON line per instance.
//
// Usage: benchmark_symplectic_solver [noise=0.25] [time_limit_s=60] [gmax=12] [seeds=1]
//                                    [gram=spd|identity|spd-correlated] [gmin=1] [share=default]
//                                    [node_limit=none] [verbosity=0]
// "share" is Symplectic_matching_parameters::heuristic_share (0: no dive share, the solver of
// session 3); "node_limit" makes hard instances stop at a machine-independent point.
// "spd-correlated" draws the noise with covariance noise^2 G^{-1}, the noise model of the
// field alignment (5.16), where T is a least-squares solution in the metric G.
#include <CGAL/Surface_map_topology/symplectic_matching.h>

#include <Eigen/Cholesky>

#include <cstdlib>
#include <iostream>
#include <random>
#include <string>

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
    Integer_matrix next = P;
    next.row(i) += (coin(rng) ? 1 : -1) * P.row(j);
    if(next.cwiseAbs().maxCoeff() <= 2) P = next;
  }
  return P;
}

} // namespace

int main(int argc, char** argv) {
  const double noise = argc > 1 ? std::atof(argv[1]) : 0.25;
  const double time_limit = argc > 2 ? std::atof(argv[2]) : 60.0;
  const int gmax = argc > 3 ? std::atoi(argv[3]) : 12;
  const int seeds = argc > 4 ? std::atoi(argv[4]) : 1;
  const std::string gram = argc > 5 ? argv[5] : "spd";
  const int gmin = argc > 6 ? std::atoi(argv[6]) : 1;
  const double share = argc > 7 ? std::atof(argv[7]) : SMT::Symplectic_matching_parameters().heuristic_share;
  const long long node_limit = argc > 8 ? std::atoll(argv[8]) : 0;
  const int verbosity = argc > 9 ? std::atoi(argv[9]) : 0;
  for(int g = gmin; g <= gmax; ++g)
    for(int seed = 0; seed < seeds; ++seed) {
      std::mt19937_64 rng(1000003ull * g + seed);
      const int n = 2 * g;
      const Integer_matrix J = SMT::standard_symplectic_form(g);
      const Integer_matrix S = SMT::random_symplectic_matrix(J, 6 * n, 3, rng);
      const Integer_matrix PB = random_unimodular(n, n, rng);
      const Integer_matrix omega_a = J, omega_b = PB.transpose() * J * PB;
      const Integer_matrix truth = PB.transpose() * S; // truth J truth^T = PB^T J PB
      std::normal_distribution<double> N(0.0, 1.0);
      Eigen::MatrixXd G = Eigen::MatrixXd::Identity(n, n);
      if(gram != "identity") {
        Eigen::MatrixXd A(n, n);
        for(int i = 0; i < n; ++i)
          for(int j = 0; j < n; ++j) A(i, j) = N(rng);
        G = 2.0 * A.transpose() * A / n + Eigen::MatrixXd::Identity(n, n);
        G = 0.5 * (G + G.transpose());
      }
      Eigen::MatrixXd E(n, n);
      for(int i = 0; i < n; ++i)
        for(int j = 0; j < n; ++j) E(i, j) = noise * N(rng);
      if(gram == "spd-correlated") // covariance noise^2 G^{-1}: E = L^{-T} Z with G = L L^T
        E = Eigen::LLT<Eigen::MatrixXd>(G).matrixU().solve(E);
      const Eigen::MatrixXd T = truth.cast<double>() + E;
      SMT::Symplectic_matching_parameters p;
      p.time_limit_s = time_limit;
      p.verbosity = verbosity;
      p.heuristic_share = share;
      if(node_limit > 0) p.node_limit = static_cast<std::uint64_t>(node_limit);
      const auto r = SMT::solve_symplectic_matching(G, T, omega_a, omega_b, p);
      std::cout << "{\"genus\":" << g << ",\"seed\":" << seed << ",\"noise\":" << noise << ",\"gram\":\"" << gram
                << "\",\"share\":" << share << ",\"time_s\":" << r.time_s << ",\"nodes\":" << r.nodes << ",\"status\":\""
                << SMT::to_string(r.status) << "\",\"objective\":" << r.objective << ",\"lower_bound\":" << r.lower_bound
                << ",\"gap\":" << r.gap << ",\"rounds\":" << r.rounds << ",\"candidates\":" << r.candidates << ",\"heuristic_work\":" << r.heuristic_work
                << ",\"rounded_is_symplectic\":" << (r.rounded_is_symplectic ? "true" : "false")
                << ",\"recovered_truth\":" << (r.Mbar == truth ? "true" : "false")
                << ",\"truth_objective\":" << SMT::symplectic_matching_objective(G, T, truth)
                << ",\"verified\":" << (r.symplectic_verified ? "true" : "false") << "}" << std::endl;
    }
  return 0;
}
