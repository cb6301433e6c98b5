// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the branch-and-bound layout embedding (thesis 4.4): optimum equal to brute-force
// enumeration of all insertion orders (same path search) for every ablation setting, exact
// validity of results, never worse than the greedy baselines, sound bounds, collision
// handling, determinism across runs and thread counts, memory guard and time limit.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include "smt_meshes.h"  // mesh types: Polyhedron, Open_mesh
#include "smt_soup.h"
#include "smt_random_landmarks.h"

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/branch_and_bound.h>
#include <CGAL/Surface_map_topology/greedy_embedding.h>
#include <CGAL/Surface_map_topology/shortest_paths.h>
#include <CGAL/Surface_map_topology/validate_embedding.h>
#include <CGAL/Surface_map_topology/internal/layout/Cycle_bound.h>
#include <CGAL/Surface_map_topology/internal/layout/Original_node.h>

#include <smt_test.h>

#include <algorithm>
#include <atomic>
#include <bitset>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

namespace SMT = CGAL::Surface_map_topology;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Surface_mesh = CGAL::Surface_mesh<Point>;

namespace {

using smt_test::Soup;
using smt_test::read_soup;

Surface_mesh to_mesh(const Soup& s) { return smt_test::to_cgal_mesh<Surface_mesh>(s); }

// Random layouts with 7 or 8 edges: the tetrahedron, then random edge splits and face
// diagonals (each keeps a valid genus-0 cell complex without multi-edges).
Soup random_layout(int extra_edges, unsigned seed) {
  Soup s = read_soup(smt_test::test_data("layouts/tetrahedron.off"));
  std::mt19937 rng(seed);
  auto has_edge = [&](std::size_t a, std::size_t b) {
    for(const auto& f : s.polygons)
      for(std::size_t i = 0; i < f.size(); ++i) {
        const std::size_t u = f[i], v = f[(i + 1) % f.size()];
        if((u == a && v == b) || (u == b && v == a)) return true;
      }
    return false;
  };
  int added = 0, guard = 0;
  while(added < extra_edges && ++guard < 1000) {
    if(rng() % 2 == 0) {
      // Split a random edge (u, v) of a random face with a new vertex.
      auto& f = s.polygons[rng() % s.polygons.size()];
      const std::size_t i = rng() % f.size();
      const std::size_t u = f[i], v = f[(i + 1) % f.size()];
      const std::size_t w = s.points.size();
      s.points.push_back(Point(0, 0, 0));
      for(auto& g : s.polygons)
        for(std::size_t k = 0; k < g.size(); ++k) {
          const std::size_t a = g[k], b = g[(k + 1) % g.size()];
          if((a == u && b == v) || (a == v && b == u)) { g.insert(g.begin() + static_cast<long>(k) + 1, w); break; }
        }
      ++added;
    } else {
      // A diagonal in a face with at least four corners.
      std::vector<std::size_t> big;
      for(std::size_t k = 0; k < s.polygons.size(); ++k)
        if(s.polygons[k].size() >= 4) big.push_back(k);
      if(big.empty()) continue;
      const std::size_t fi = big[rng() % big.size()];
      const std::vector<std::size_t> f = s.polygons[fi];
      const std::size_t n = f.size(), i = rng() % n, j = (i + 2 + rng() % (n - 3)) % n;
      if(has_edge(f[i], f[j])) continue;
      std::vector<std::size_t> a, b;
      for(std::size_t k = i;; k = (k + 1) % n) { a.push_back(f[k]); if(k == j) break; }
      for(std::size_t k = j;; k = (k + 1) % n) { b.push_back(f[k]); if(k == i) break; }
      s.polygons[fi] = a;
      s.polygons.push_back(b);
      ++added;
    }
  }
  return s;
}

using smt_tool::random_landmarks;

// LB(lambda) of the Lagrangian node-capacity bound recomputed here from its definition (the
// library's formula is not used): c(M) + the penalized shortest path costs, minus the sum of
// all prices when `subtract` (every priced node counted, free or not: a weaker bound than the
// library's, which counts the free nodes only). Without the subtraction the value is no bound.
double lagrangian_lb_here(const SMT::Layout_embedding& M, const SMT::Node_prices& prices, bool subtract, SMT::Embedding_path_search& search) {
  const int n = M.original_target().number_of_vertices() + M.original_target().number_of_edges();
  std::vector<double> dense(n, 0.0);
  double sum_prices = 0;
  for(const auto& p : prices) { dense[p.first] = p.second; sum_prices += p.second; }
  search.set_node_penalties(&dense);
  double lb = M.cost();
  for(int e = 0; e < M.number_of_layout_edges() && std::isfinite(lb); ++e) {
    if(M.is_embedded(e)) continue;
    const SMT::Traced_path p = search.find_graph_path(M, e);
    lb = p.found ? lb + p.cost : std::numeric_limits<double>::infinity();
  }
  search.set_node_penalties(nullptr);
  return subtract ? lb - sum_prices : lb;
}

// Brute force over all insertion orders with the same path search (depth-first, prefixes
// shared). With `check_bounds`, it also verifies at every prefix that the candidate lower bound
// of 4.4.3 does not exceed the cheapest completion below it (soundness, refinement included),
// and that no child's bound is below its parent's (monotonicity). Both hold by construction
// with Path_model::original_midpoints; with the thesis model (refined_midpoints) refinement
// opens shortcuts and the checks find violations, which the counters report.
struct Brute_force {
  static bool close_to(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }
  explicit Brute_force(SMT::Path_model m) : search(m), unchecked(m), lagrangian(m), here(m) {}
  double best = std::numeric_limits<double>::infinity();
  long leaves = 0, dead = 0, bound_checks = 0, bound_violations = 0, monotone_checks = 0, decreases = 0;
  double worst_violation = 0, worst_decrease = 0, required_slack = 0;
  SMT::Embedding_path_search search, unchecked, lagrangian, here;
  std::uint64_t closed_goals = 0;  // searches failed at the goal test
  bool check_bounds = false;
  // Lagrangian checks (sound model): at every prefix, LB(lambda) for the ascent's prices (a few
  // steps toward `upper_bound`), for `root_prices` and for `random_prices` (drawn once per
  // instance on the root candidates' nodes) never exceeds the cheapest completion; without the
  // subtraction of the prices the same values exceed it at some prefixes (`unsubtracted_above`).
  bool check_lagrangian = false;
  double upper_bound = std::numeric_limits<double>::infinity();
  SMT::Node_prices root_prices, random_prices;
  long lagrangian_checks = 0, lagrangian_violations = 0, unsubtracted_checks = 0, unsubtracted_above = 0, lagrangian_tighter = 0;

  double run(const SMT::Layout_embedding& M, double parent_lb = -1) {
    if(M.is_complete()) {
      ++leaves;
      best = std::min(best, M.cost());
      return M.cost();
    }
    double lb = -1, cand_sum = 0;
    if(check_bounds) {
      const SMT::Candidate_paths C = SMT::compute_candidate_paths(M, search, SMT::Path_metric(), false);
      lb = C.lower_bound;
      cand_sum = C.lower_bound - M.cost();
      if(parent_lb >= 0 && std::isfinite(lb)) {
        ++monotone_checks;
        if(lb < parent_lb * (1 - 1e-10)) {
          ++decreases;
          worst_decrease = std::max(worst_decrease, (parent_lb - lb) / parent_lb);
        }
      }
    }
    std::vector<double> lagrangian_lbs, unsubtracted;
    double candidate_lb = -1;
    if(check_lagrangian) {
      const SMT::Lagrangian_node_bound L = SMT::lagrangian_node_bound(M, upper_bound, 4, lagrangian);
      // The ascent's first evaluation (no prices) is the candidate bound of 4.4.3.
      const SMT::Candidate_paths C = SMT::compute_candidate_paths(M, search, SMT::Path_metric(), false);
      candidate_lb = C.lower_bound;
      SMT_CHECK_EQ(L.blocked, C.dead_end);
      if(!C.dead_end) SMT_CHECK(close_to(L.start_bound, C.lower_bound));
      lagrangian_lbs.push_back(L.bound);
      const SMT::Node_prices* price_sets[] = {&L.prices, &root_prices, &random_prices};
      for(const SMT::Node_prices* P : price_sets) {
        const double with = lagrangian_lb_here(M, *P, true, here);
        // The library counts only the free nodes' prices: at least the bound recomputed here.
        if(P == &L.prices && std::isfinite(L.bound)) SMT_CHECK(with <= L.bound + 1e-9 * std::abs(L.bound));
        lagrangian_lbs.push_back(with);
        unsubtracted.push_back(lagrangian_lb_here(M, *P, false, here));
      }
    }
    double sub = std::numeric_limits<double>::infinity();
    for(int e = 0; e < M.number_of_layout_edges(); ++e) {
      if(M.is_embedded(e)) continue;
      SMT::Traced_path p = search.find(M, e);
      if(!p.found) {
        // A search failing at the goal test fails without it too.
        const std::uint64_t closed = search.statistics().closed_goals;
        unchecked.set_goal_check(false);
        SMT_CHECK(!unchecked.find(M, e).found);
        if(closed > 0) closed_goals = closed;
        ++dead;
        continue;
      }
      SMT::Layout_embedding child = M;
      child.insert_path(e, p.nodes);
      sub = std::min(sub, run(child, lb));
    }
    if(check_lagrangian && std::isfinite(sub)) {
      for(double lb_lambda : lagrangian_lbs) {
        ++lagrangian_checks;
        if(lb_lambda > sub * (1 + 1e-10)) ++lagrangian_violations;
      }
      if(lagrangian_lbs.front() > candidate_lb * (1 + 1e-10)) ++lagrangian_tighter;
      for(double value : unsubtracted) {
        ++unsubtracted_checks;
        if(value > sub * (1 + 1e-10)) ++unsubtracted_above;
      }
    }
    if(check_bounds && std::isfinite(sub)) {
      ++bound_checks;
      if(lb > sub * (1 + 1e-10)) {
        ++bound_violations;
        worst_violation = std::max(worst_violation, (lb - sub) / sub);
        required_slack = std::max(required_slack, (lb - sub) / cand_sum);
      }
    }
    return sub;
  }
};

// The slack that makes the thesis model's bound hold on these instances (measured by the
// brute force below: at most 3.2% of the candidate sum); the sound model needs none.
const double refined_slack = 0.05;

SMT::Branch_and_bound_settings exact_settings(SMT::Path_model model = SMT::Path_model::original_midpoints) {
  SMT::Branch_and_bound_settings s;
  s.relative_gap = 0;  // prove optimality
  s.path_model = model;
  s.bound_slack = model == SMT::Path_model::original_midpoints ? 0.0 : refined_slack;
  s.complete_dead_ends = false;  // incumbents from the model itself only: cost == its optimum
  s.time_limit = 30;
  s.greedy_initialization = false;
  s.progress = false;
  s.lagrangian_root_iterations = 20;  // on (fewer evaluations than the default: test time)
  s.neighbourhood_search = false;     // incumbents of the search only (cost == its optimum)
  return s;
}

struct Config {
  const char* name;
  void (*apply)(SMT::Branch_and_bound_settings&);
};

const Config configs[] = {
    {"full", [](SMT::Branch_and_bound_settings&) {}},
    {"no hashing", [](SMT::Branch_and_bound_settings& s) { s.use_hashing = false; }},
    {"no delayed insertions", [](SMT::Branch_and_bound_settings& s) { s.use_delayed_insertions = false; }},
    {"no mixed priority", [](SMT::Branch_and_bound_settings& s) { s.use_mixed_priority = false; }},
    {"no candidate bounds", [](SMT::Branch_and_bound_settings& s) { s.use_candidate_path_bounds = false; }},
    {"no candidate cache", [](SMT::Branch_and_bound_settings& s) { s.cache_candidate_paths = false; }},
    {"2 threads", [](SMT::Branch_and_bound_settings& s) { s.threads = 2; }},
    {"4-bit hash (collisions)", [](SMT::Branch_and_bound_settings& s) { s.hash_bits = 4; }},
    {"straight-line A* heuristic", [](SMT::Branch_and_bound_settings& s) { s.use_landmark_heuristic = false; }},
    {"uncapped searches", [](SMT::Branch_and_bound_settings& s) { s.capped_searches = false; }},
    // Memory (issue 7): every queued state's candidate paths dropped and traced again when
    // it is popped; compared field by field with "full" (and the next two with each other).
    {"candidate cache cap 0", [](SMT::Branch_and_bound_settings& s) { s.candidate_cache_mb = 0; }},
    {"best-bound interval 2", [](SMT::Branch_and_bound_settings& s) { s.best_bound_interval = 2; }},
    {"best-bound interval 2, cache cap 0", [](SMT::Branch_and_bound_settings& s) {
       s.best_bound_interval = 2;
       s.candidate_cache_mb = 0;
     }},
    {"best-bound interval 1 (bound order only)", [](SMT::Branch_and_bound_settings& s) { s.best_bound_interval = 1; }},
    {"no Lagrangian bound", [](SMT::Branch_and_bound_settings& s) { s.lagrangian_root_iterations = 0; }},
    {"Lagrangian bound, 2 threads", [](SMT::Branch_and_bound_settings& s) { s.threads = 2; }},
    {"Lagrangian bound at every popped state", [](SMT::Branch_and_bound_settings& s) {
       s.lagrangian_state_iterations = 3;
       s.lagrangian_state_window = 1.0;
     }},
};

// The candidate cache cap changes nothing but memory: the same search, state by state.
long cache_comparisons = 0, total_dropped_caches = 0, total_recomputed = 0;
void check_same_search(const SMT::Branch_and_bound_result& r, const SMT::Branch_and_bound_result& ref, const std::string& label) {
  ++cache_comparisons;
  total_dropped_caches += static_cast<long>(r.dropped_caches);
  total_recomputed += static_cast<long>(r.recomputed_candidates);
  SMT_CHECK_EQ(ref.dropped_caches, std::size_t(0));  // the default cap is far above these runs
  SMT_CHECK(r.dropped_caches > 0 || r.peak_queue == 0);
  const bool same = r.insertion_sequence == ref.insertion_sequence && r.cost == ref.cost && r.lower_bound == ref.lower_bound &&
                    r.states_explored == ref.states_explored && r.states_generated == ref.states_generated && r.pruned == ref.pruned &&
                    r.redundant == ref.redundant && r.dead_ends == ref.dead_ends && r.path_searches == ref.path_searches &&
                    r.settled_nodes == ref.settled_nodes && r.peak_queue == ref.peak_queue &&
                    r.lower_bound_events.size() == ref.lower_bound_events.size();
  SMT_CHECK(same);
  if(!same)
    std::cerr << label << ": with cache cap 0: " << r.states_explored << " states, cost " << r.cost << ", bound " << r.lower_bound << ", "
              << r.path_searches << " searches; without: " << ref.states_explored << ", " << ref.cost << ", " << ref.lower_bound << ", "
              << ref.path_searches << std::endl;
}

// Two runs of the same search: the same incumbent, bound and counts of the search.
void check_same_run(const SMT::Branch_and_bound_result& r, const SMT::Branch_and_bound_result& ref, const std::string& label) {
  const bool same = r.insertion_sequence == ref.insertion_sequence && r.cost == ref.cost && r.lower_bound == ref.lower_bound &&
                    r.states_explored == ref.states_explored && r.states_generated == ref.states_generated && r.pruned == ref.pruned &&
                    r.dead_ends == ref.dead_ends && r.path_searches == ref.path_searches && r.settled_nodes == ref.settled_nodes &&
                    r.upper_bound_events.size() == ref.upper_bound_events.size();
  SMT_CHECK(same);
  if(!same)
    std::cerr << label << ": " << r.states_explored << " states, cost " << r.cost << ", bound " << r.lower_bound << ", " << r.path_searches
              << " searches; reference: " << ref.states_explored << ", " << ref.cost << ", " << ref.lower_bound << ", " << ref.path_searches
              << std::endl;
}

bool close(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

// Candidate searches of the sound model along one insertion sequence (index order): with the
// landmark table (arc lengths read from it) the costs equal those of the plain straight-line
// search; a cap below the cost stops the search with a bound in [cap, cost], a cap above it
// changes nothing.
long capped_checks = 0, reference_capped = 0, total_closed_goals = 0, penalty_checks = 0, penalty_detours = 0;

// Node penalties (the Lagrangian bound's searches): a searcher whose penalties were set and
// cleared again finds exactly (bit for bit) what a searcher never given any finds; zero
// penalties give the same path; a penalty p on an interior node x of the path gives a path of
// penalized cost in [cost, cost + p] that avoids x or pays p, and `find_graph_path` returns the
// first search of `find` (its `graph_cost`).
void check_penalties(const SMT::Layout_embedding& M, int e, const SMT::Traced_path& ref, std::shared_ptr<const SMT::Landmark_distances> table) {
  SMT::Embedding_path_search s(SMT::Path_model::original_midpoints);
  s.set_landmark_distances(table);
  const int n0 = M.original_target().number_of_vertices();
  std::vector<double> pen(static_cast<std::size_t>(n0 + M.original_target().number_of_edges()), 0.0);
  s.set_node_penalties(&pen);
  const SMT::Traced_path zero = s.find(M, e);
  SMT_CHECK(zero.found && zero.nodes == ref.nodes && std::abs(zero.cost - ref.cost) <= 1e-12 * ref.cost);
  const int x_node = ref.nodes[ref.nodes.size() / 2];
  const bool interior = ref.nodes.size() > 2;
  const int x = SMT::Path_node::is_midpoint(x_node) ? n0 + SMT::Path_node::edge_of(x_node) : x_node;
  const double p = 0.5 * ref.length;
  if(interior) pen[x] = p;
  const SMT::Traced_path g = s.find_graph_path(M, e);
  s.set_node_penalties(nullptr);
  const SMT::Traced_path again = s.find(M, e), graph = s.find_graph_path(M, e);
  SMT_CHECK(again.found && again.nodes == ref.nodes && again.cost == ref.cost && again.graph_cost == ref.graph_cost &&
            again.length == ref.length);
  SMT_CHECK(graph.found && graph.graph_cost == ref.graph_cost);
  ++penalty_checks;
  if(!interior) return;
  SMT_CHECK(g.found && g.cost >= ref.graph_cost * (1 - 1e-12) && g.cost <= (ref.graph_cost + p) * (1 + 1e-12));
  const bool uses_x = std::find(g.nodes.begin(), g.nodes.end(), x_node) != g.nodes.end();
  SMT_CHECK(!uses_x || std::abs(g.cost - (g.length + p)) <= 1e-9 * g.cost);
  SMT_CHECK(uses_x || std::abs(g.cost - g.length) <= 1e-9 * g.cost);
  if(!uses_x) ++penalty_detours;
}
void check_searches(const SMT::Layout_embedding& M0, const std::string& label) {
  std::vector<char> all(M0.number_of_layout_vertices(), 1);
  auto table = std::make_shared<const SMT::Landmark_distances>(M0, all);
  SMT::Embedding_path_search plain(SMT::Path_model::original_midpoints), fast(SMT::Path_model::original_midpoints);
  fast.set_landmark_distances(table);
  SMT::Layout_embedding M = M0;
  for(int step = 0; step < M0.number_of_layout_edges(); ++step) {
    int next = -1;
    std::vector<int> next_nodes;
    for(int e = 0; e < M.number_of_layout_edges(); ++e) {
      if(M.is_embedded(e)) continue;
      const SMT::Traced_path a = plain.find(M, e), b = fast.find(M, e);
      SMT_CHECK_EQ(a.found, b.found);
      if(!a.found || !b.found) continue;
      check_penalties(M, e, b, table);
      SMT_CHECK(close(a.cost, b.cost) && close(a.graph_cost, b.graph_cost));
      if(!close(a.cost, b.cost)) std::cerr << label << ": edge " << e << " cost " << b.cost << " with the table, " << a.cost << " without" << std::endl;
      const SMT::Traced_path below = fast.find(M, e, SMT::Path_metric(), 0.999 * b.graph_cost);
      SMT_CHECK(below.capped && !below.found);
      SMT_CHECK(below.graph_cost >= 0.999 * b.graph_cost && below.graph_cost <= b.graph_cost * (1 + 1e-12));
      const SMT::Traced_path above = fast.find(M, e, SMT::Path_metric(), 1.001 * b.graph_cost);
      SMT_CHECK(above.found && !above.capped && above.nodes == b.nodes);
      ++capped_checks;
      if(next < 0) { next = e; next_nodes = b.nodes; }
    }
    if(next < 0) break;
    M.insert_path(next, next_nodes);
  }
}

long total_bound_decreases = 0, instances = 0, total_improvements = 0;
long lns_improvements[2] = {0, 0}, lns_tried = 0, lns_sound_checks = 0;
long lagrangian_checks = 0, lagrangian_violations = 0, unsubtracted_checks = 0, unsubtracted_above = 0, lagrangian_tighter = 0;
long state_lagrangian_runs = 0, state_lagrangian_pruned = 0, released_trees = 0;
long lagrangian_prefixes = 0, root_lagrangian_tighter = 0, root_lagrangian_runs = 0, root_lagrangian_raised = 0;

// Soundness of the Lagrangian bound at every prefix of the enumeration (see Brute_force).
void check_lagrangian_prefixes(const SMT::Layout_embedding& M0, double optimum, const std::string& label) {
  Brute_force bl(SMT::Path_model::original_midpoints);
  bl.check_lagrangian = true;
  bl.upper_bound = 1.02 * optimum;  // the steps aim a little above the optimum, like an incumbent's
  SMT::Embedding_path_search s(SMT::Path_model::original_midpoints);
  const SMT::Lagrangian_node_bound root = SMT::lagrangian_node_bound(M0, bl.upper_bound, 40, s);
  SMT_CHECK(root.bound <= optimum * (1 + 1e-12));
  SMT_CHECK(root.bound >= root.start_bound);
  if(root.bound > root.start_bound * (1 + 1e-10)) ++root_lagrangian_tighter;
  bl.root_prices = root.prices;
  // Random prices on the root candidates' interior nodes, up to half a mean arc length.
  std::mt19937 rng(7);
  const SMT::Candidate_paths C = SMT::compute_candidate_paths(M0, s, SMT::Path_metric(), false);
  const int n0 = M0.original_target().number_of_vertices();
  std::vector<int> nodes;
  double length = 0;
  for(const auto& p : C.paths) {
    for(std::size_t k = 1; k + 1 < p.nodes.size(); ++k)
      nodes.push_back(SMT::Path_node::is_midpoint(p.nodes[k]) ? n0 + SMT::Path_node::edge_of(p.nodes[k]) : p.nodes[k]);
    length += p.length;
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  const double scale = 0.5 * length / std::max<std::size_t>(1, nodes.size());
  for(int x : nodes) bl.random_prices.push_back({x, scale * std::uniform_real_distribution<double>(0, 1)(rng)});
  bl.run(M0);
  lagrangian_checks += bl.lagrangian_checks;
  lagrangian_violations += bl.lagrangian_violations;
  unsubtracted_checks += bl.unsubtracted_checks;
  unsubtracted_above += bl.unsubtracted_above;
  lagrangian_tighter += bl.lagrangian_tighter;
  ++lagrangian_prefixes;
  SMT_CHECK(bl.lagrangian_checks > 0);
  SMT_CHECK_EQ(bl.lagrangian_violations, 0L);
  if(bl.lagrangian_violations) std::cerr << label << ": " << bl.lagrangian_violations << " Lagrangian bounds above the best completion" << std::endl;
}
long refined_violations = 0, refined_decreases = 0, refined_checks = 0;
double max_required_slack = 0;
double total_bnb_s = 0;

// Upper-bound events of `r` from `source`.
std::size_t events_of(const SMT::Branch_and_bound_result& r, const std::string& source) {
  std::size_t n = 0;
  for(const auto& ev : r.upper_bound_events)
    if(ev.source == source) ++n;
  return n;
}

// The run of `r` again with settings `s` on two threads: the same sequence, cost and states.
SMT::Branch_and_bound_result rerun_on_two_threads(const SMT::Layout_embedding& M0, SMT::Branch_and_bound_settings s,
                                                  const SMT::Branch_and_bound_result& r) {
  s.threads = 2;
  const SMT::Branch_and_bound_result again = SMT::branch_and_bound_embedding(M0, s);
  SMT_CHECK(again.insertion_sequence == r.insertion_sequence);
  SMT_CHECK_EQ(again.cost, r.cost);
  SMT_CHECK_EQ(again.states_explored, r.states_explored);
  return again;
}

// Large-neighbourhood search on incumbents (`neighbourhood_search`, session 7), in both path
// models: only incumbents change, so the proof and the bound stay those of the sound model and
// the cost is never above the optimum the search without it proves; every improvement is an
// upper-bound event of its own and passed the validator; deterministic across runs and threads.
// Off (the default), it runs no search.
void check_neighbourhood_search(const SMT::Layout_embedding& M0, double optimum, const SMT::Branch_and_bound_result& without,
                                const std::string& label) {
  SMT_CHECK_EQ(without.neighbourhood_searches, std::size_t(0));
  SMT_CHECK_EQ(without.neighbourhoods_tried, std::size_t(0));
  for(int m = 0; m < 2; ++m) {
    SMT::Branch_and_bound_settings s = exact_settings();
    s.neighbourhood_search = s.neighbourhood_from_root = true;
    s.neighbourhood_share = 1.0;
    s.neighbourhood_path_model = m == 0 ? SMT::Path_model::original_midpoints : SMT::Path_model::refined_midpoints;
    const SMT::Branch_and_bound_result r = SMT::branch_and_bound_embedding(M0, s);
    SMT_CHECK(r.found && r.proven);
    SMT_CHECK_LE(r.cost, optimum * (1 + 1e-12));
    SMT_CHECK_LE(r.cost, without.cost * (1 + 1e-12));
    SMT_CHECK(r.lower_bound <= optimum * (1 + 1e-12));
    SMT_CHECK_NEAR(r.embedding.cost(), r.cost, 1e-9);
    const SMT::Embedding_validation v = SMT::validate_embedding(r.embedding);
    SMT_CHECK(v.valid && v.complete);
    SMT_CHECK_EQ(r.neighbourhood_rejected, std::size_t(0));
    SMT_CHECK(r.neighbourhood_searches > 0 && r.neighbourhood_searches <= r.path_searches);
    SMT_CHECK_EQ(events_of(r, "bnb-neighbourhood"), r.neighbourhood_improvements);
    // In the sound model the result is an embedding of that model: optimal there.
    if(m == 0) SMT_CHECK(close(r.cost, optimum));
    lns_improvements[m] += static_cast<long>(r.neighbourhood_improvements);
    lns_tried += static_cast<long>(r.neighbourhoods_tried);
    const SMT::Branch_and_bound_result again = rerun_on_two_threads(M0, s, r);
    SMT_CHECK_EQ(again.neighbourhood_improvements, r.neighbourhood_improvements);
    SMT_CHECK_EQ(again.neighbourhood_searches, r.neighbourhood_searches);
    if(r.neighbourhood_improvements)
      std::cout << label << ": " << r.neighbourhood_improvements << " incumbents improved by the neighbourhood search ("
                << (m == 0 ? "sound" : "thesis") << " model), cost " << r.cost << " vs sound optimum " << optimum << std::endl;
  }
  // The paths of a sound-model result, read back in the original target's encoding and inserted
  // into the empty embedding in its order, give the same embedding.
  std::vector<std::vector<int>> nodes = SMT::internal::layout::lns_sound_part(without.embedding);
  SMT::Layout_embedding C = M0;
  bool all = true;
  for(int e : without.embedding.insertion_sequence()) {
    all = all && !nodes[e].empty();
    if(!nodes[e].empty()) C.insert_path(e, nodes[e]);
  }
  SMT_CHECK(all && C.same_embedding(without.embedding));
  ++lns_sound_checks;
}

// The separating-cycle bound's variants against an optimum found without it (defined below).
void check_cycle_bound_below(const SMT::Layout_embedding& M0, double optimum, const std::string& label);

void check_instance(const SMT::Layout_embedding& M0, const std::string& label, bool check_bounds, bool all_configs) {
  ++instances;
  check_searches(M0, label);
  Brute_force bf(SMT::Path_model::original_midpoints);
  bf.check_bounds = check_bounds;
  bf.run(M0);
  total_closed_goals += static_cast<long>(bf.closed_goals);
  SMT_CHECK(std::isfinite(bf.best));
  if(!std::isfinite(bf.best)) { std::cerr << label << ": brute force found no embedding" << std::endl; return; }
  check_cycle_bound_below(M0, bf.best, label);  // the brute force is independent of every bound
  if(check_bounds) {
    // Sound model: the bound never exceeds the cheapest completion, and never decreases.
    SMT_CHECK(bf.bound_checks > 0 && bf.monotone_checks > 0);
    SMT_CHECK_EQ(bf.bound_violations, 0L);
    SMT_CHECK_EQ(bf.decreases, 0L);
    if(bf.bound_violations || bf.decreases)
      std::cerr << label << " [original]: " << bf.bound_violations << " of " << bf.bound_checks << " prefix bounds above the best completion (worst "
                << bf.worst_violation << "), " << bf.decreases << " of " << bf.monotone_checks << " children below their parent" << std::endl;
    if(M0.number_of_layout_edges() <= 6) check_lagrangian_prefixes(M0, bf.best, label);  // 6 edges: 1957 prefixes
    // Thesis model, same checks: refinement shortcuts make both fail (reported, and required
    // to happen on some instance below, which shows that the checks can fail).
    Brute_force br(SMT::Path_model::refined_midpoints);
    br.check_bounds = true;
    br.run(M0);
    refined_violations += br.bound_violations;
    refined_decreases += br.decreases;
    refined_checks += br.monotone_checks;
    max_required_slack = std::max(max_required_slack, br.required_slack);
    std::cout << label << ": sound model optimum " << bf.best << " (" << bf.leaves << " leaves, " << bf.dead << " dead ends), thesis model "
              << br.best << " (" << br.leaves << " leaves, " << br.dead << " dead ends); thesis bound above the best completion at "
              << br.bound_violations << " of " << br.bound_checks << " prefixes (worst " << br.worst_violation << ", slack needed "
              << br.required_slack << "), child below parent at " << br.decreases << " of " << br.monotone_checks << " (worst "
              << br.worst_decrease << ")" << std::endl;
    // The thesis model with a measured slack still finds its own brute-force optimum.
    SMT::Branch_and_bound_settings s = exact_settings(SMT::Path_model::refined_midpoints);
    const SMT::Branch_and_bound_result r = SMT::branch_and_bound_embedding(M0, s);
    SMT_CHECK(r.found && close(r.cost, br.best));
    SMT_CHECK(r.gap_reached && !r.proven);  // never "proven" from the thesis model's bound
    if(!(r.found && close(r.cost, br.best)))
      std::cerr << label << " [refined, slack]: bnb cost " << r.cost << " vs brute force " << br.best << std::endl;
    SMT::Branch_and_bound_settings s0 = s;
    s0.candidate_cache_mb = 0;
    check_same_search(SMT::branch_and_bound_embedding(M0, s0), r, label + " [refined, cache cap 0]");
  }
  SMT::Branch_and_bound_result reference, bound_pops, no_mixed;
  bool first = true;
  for(const Config& c : configs) {
    if(!all_configs && std::string(c.name) != "full" && std::string(c.name) != "no delayed insertions") continue;
    SMT::Branch_and_bound_settings s = exact_settings();
    c.apply(s);
    const SMT::Branch_and_bound_result r = SMT::branch_and_bound_embedding(M0, s);
    total_bnb_s += r.time_s;
    total_bound_decreases += static_cast<long>(r.bound_decreases);
    SMT_CHECK_EQ(r.bound_decreases, std::size_t(0));  // monotone by construction (sound model)
    if(r.bound_decreases) std::cerr << label << " [" << c.name << "]: max decrease " << r.max_bound_decrease << std::endl;
    SMT_CHECK(r.found);
    if(!r.found) continue;
    const bool same = close(r.cost, bf.best);
    SMT_CHECK(same);
    if(!same) std::cerr << label << " [" << c.name << "]: bnb cost " << r.cost << " vs brute force " << bf.best << " (" << r.status << ")" << std::endl;
    SMT_CHECK(r.proven);
    SMT_CHECK(r.status == "optimal" || r.status == "gap");
    // The root's Lagrangian bound (default on; with the candidate bounds only) is a bound.
    const bool with_lagrangian = s.lagrangian_root_iterations > 0 && s.use_candidate_path_bounds;
    if(!with_lagrangian) SMT_CHECK(!std::isfinite(r.root_lagrangian_bound) && r.lagrangian_searches == 0);
    SMT_CHECK(!std::isfinite(r.root_lagrangian_bound) || r.root_lagrangian_bound <= bf.best * (1 + 1e-12));
    SMT_CHECK_EQ(r.lagrangian_searches > 0, std::isfinite(r.root_lagrangian_bound));
    if(s.lagrangian_state_iterations > 0) {
      state_lagrangian_runs += static_cast<long>(r.lagrangian_states);
      state_lagrangian_pruned += static_cast<long>(r.lagrangian_pruned);
    } else {
      SMT_CHECK_EQ(r.lagrangian_states, std::size_t(0));
    }
    if(std::isfinite(r.root_lagrangian_bound)) {
      ++root_lagrangian_runs;
      if(r.root_lagrangian_bound > r.root_candidate_bound * (1 + 1e-10)) ++root_lagrangian_raised;
    }
    SMT_CHECK(r.lower_bound <= bf.best * (1 + 1e-12));  // sound global lower bound
    SMT_CHECK(r.gap <= 1e-12);
    SMT_CHECK_NEAR(r.embedding.cost(), r.cost, 1e-9);
    SMT_CHECK_EQ(static_cast<int>(r.insertion_sequence.size()), M0.number_of_layout_edges());
    const SMT::Embedding_validation v = SMT::validate_embedding(r.embedding);
    SMT_CHECK(v.valid && v.complete);
    if(!v.valid) std::cerr << label << " [" << c.name << "]: " << v.errors.front() << std::endl;
    SMT_CHECK(!r.upper_bound_events.empty());
    for(std::size_t k = 1; k < r.upper_bound_events.size(); ++k)
      SMT_CHECK(r.upper_bound_events[k].value < r.upper_bound_events[k - 1].value);
    for(std::size_t k = 1; k < r.lower_bound_events.size(); ++k)
      SMT_CHECK(r.lower_bound_events[k].value >= r.lower_bound_events[k - 1].value);
    if(std::string(c.name) == "4-bit hash (collisions)") SMT_CHECK(r.hash_collisions > 0 || r.redundant == 0);
    // Memory (session 7): a tree node for the root and each generated child that is not
    // redundant; released states leave the pool, so none is in play once the queue is empty.
    SMT_CHECK_EQ(r.tree_nodes, r.states_generated - r.redundant);
    SMT_CHECK_LE(r.tree_nodes_in_play, r.tree_nodes);
    if(r.status == "optimal") SMT_CHECK_EQ(r.tree_nodes_in_play, std::size_t(0));
    if(r.status == "optimal" && r.tree_nodes > 1) ++released_trees;
    if(std::string(c.name) == "candidate cache cap 0") check_same_search(r, reference, label + " [cache cap 0]");
    if(std::string(c.name) == "best-bound interval 2") bound_pops = r;
    if(std::string(c.name) == "best-bound interval 2, cache cap 0") check_same_search(r, bound_pops, label + " [best bound, cache cap 0]");
    // Interval 1 takes every state by smallest (bound, age) from the bound index: exactly the
    // order of the bound-only priority.
    if(std::string(c.name) == "no mixed priority") no_mixed = r;
    if(std::string(c.name) == "best-bound interval 1 (bound order only)") {
      SMT_CHECK(r.insertion_sequence == no_mixed.insertion_sequence);
      SMT_CHECK_EQ(r.states_explored, no_mixed.states_explored);
      SMT_CHECK_EQ(r.states_generated, no_mixed.states_generated);
      SMT_CHECK_EQ(r.peak_queue, no_mixed.peak_queue);
      if(r.states_explored != no_mixed.states_explored)
        std::cerr << label << " [" << c.name << "]: " << r.states_explored << " states vs " << no_mixed.states_explored << " by bound priority" << std::endl;
    }
    // Determinism: same embedding as the full configuration when nothing but threads differs.
    if(first) { reference = r; first = false; }
    else if(std::string(c.name) == "2 threads" || std::string(c.name) == "4-bit hash (collisions)" ||
            std::string(c.name) == "Lagrangian bound, 2 threads" ||
            std::string(c.name) == "uncapped searches") {
      // Capped searches prune the same children; the embedding can be reached by another
      // insertion order when a pruned child would have completed it again with a cost a
      // rounding error below the incumbent's (summed in another order).
      const bool uncapped = std::string(c.name) == "uncapped searches";
      if(uncapped) {
        SMT_CHECK_EQ(r.capped_searches, std::size_t(0));
        reference_capped += static_cast<long>(reference.capped_searches);
      }
      SMT_CHECK(uncapped || r.insertion_sequence == reference.insertion_sequence);
      SMT_CHECK(r.states_explored == reference.states_explored);
      SMT_CHECK(r.embedding.same_embedding(reference.embedding));
      if((!uncapped && r.insertion_sequence != reference.insertion_sequence) || r.states_explored != reference.states_explored)
        std::cerr << label << " [" << c.name << "]: " << r.states_explored << " states vs " << reference.states_explored
                  << " in the full configuration, cost " << r.cost << " vs " << reference.cost << std::endl;
    }
  }
  // Dead ends completed in the thesis model: incumbents can only get better, the bound and
  // the proof are those of the sound model.
  {
    SMT::Branch_and_bound_settings s = exact_settings();
    s.complete_dead_ends = true;
    const SMT::Branch_and_bound_result r = SMT::branch_and_bound_embedding(M0, s);
    SMT_CHECK(r.found && r.proven);
    SMT_CHECK_LE(r.cost, bf.best * (1 + 1e-12));
    SMT_CHECK(r.lower_bound <= bf.best * (1 + 1e-12));
    SMT_CHECK(validate_embedding(r.embedding).valid && validate_embedding(r.embedding).complete);
    if(r.dead_ends > 0) std::cout << label << ": " << r.dead_end_completions << " of " << r.dead_ends << " dead ends completed, cost "
                                  << r.cost << " vs sound optimum " << bf.best << std::endl;
  }
  // Improvement of incumbents by reordered replays (thesis model): only incumbents change, so
  // the proof and the bound stay those of the sound model, the cost can only get lower, every
  // improvement is an upper-bound event of its own, and the run is deterministic.
  {
    SMT::Branch_and_bound_settings s = exact_settings();
    s.improve_incumbents = true;
    s.improvement_share = 1.0;
    const SMT::Branch_and_bound_result r = SMT::branch_and_bound_embedding(M0, s);
    SMT_CHECK(r.found && r.proven);
    SMT_CHECK_LE(r.cost, bf.best * (1 + 1e-12));
    SMT_CHECK(r.lower_bound <= bf.best * (1 + 1e-12));
    SMT_CHECK_NEAR(r.embedding.cost(), r.cost, 1e-9);
    const SMT::Embedding_validation v = SMT::validate_embedding(r.embedding);
    SMT_CHECK(v.valid && v.complete);
    SMT_CHECK_EQ(events_of(r, "bnb-improvement"), r.improvements);
    total_improvements += static_cast<long>(r.improvements);
    const SMT::Branch_and_bound_result again = rerun_on_two_threads(M0, s, r);
    SMT_CHECK_EQ(again.improvements, r.improvements);
    if(r.improvements) std::cout << label << ": " << r.improvements << " incumbents improved by replays, cost " << r.cost << " vs sound optimum " << bf.best << std::endl;
  }
  check_neighbourhood_search(M0, bf.best, reference, label);
  // Repeated run: identical result.
  {
    const SMT::Branch_and_bound_result again = SMT::branch_and_bound_embedding(M0, exact_settings());
    SMT_CHECK(again.insertion_sequence == reference.insertion_sequence);
    SMT_CHECK(again.states_explored == reference.states_explored);
    SMT_CHECK(again.cost == reference.cost);
  }
  // Greedy initialization on, default 1% gap: never worse than the best greedy method, and
  // within the tolerance of the optimum over insertion orders. Greedy fraction 0: the search
  // starts at once, greedy runs finishing later are offered at the end (`late_greedy`).
  for(const double fraction : {0.5, 0.0}) {
    SMT::Branch_and_bound_settings s;
    s.progress = false;
    s.time_limit = 30;
    s.greedy_time_fraction = fraction;
    const SMT::Branch_and_bound_result r = SMT::branch_and_bound_embedding(M0, s);
    SMT_CHECK(r.found);
    double best_greedy = std::numeric_limits<double>::infinity();
    for(const auto& g : r.greedy)
      if(g.success) best_greedy = std::min(best_greedy, g.cost);
    SMT_CHECK_EQ(r.greedy.size(), s.greedy_methods.size());
    SMT_CHECK_LE(r.cost, best_greedy);
    // Proven 1% gap with a sound bound: UB <= LB / (1 - alpha) <= optimum / 0.99.
    SMT_CHECK_LE(r.cost, bf.best / 0.99 + 1e-12);
    SMT_CHECK(r.lower_bound <= std::min(bf.best, r.cost) * (1 + 1e-12));
    SMT_CHECK(r.proven);
    SMT_CHECK(validate_embedding(r.embedding).valid && validate_embedding(r.embedding).complete);
    // The neighbourhood search switched on but its trigger (session 9) not reached: these
    // instances have at most 6 edges and are proven before its thresholds, so what this checks is
    // that a waiting neighbourhood search has no side effect: the run is the one without it (with
    // the greedy results taken before the search: at fraction 0 that depends on timing).
    if(fraction > 0) {
      s.neighbourhood_search = true;
      const SMT::Branch_and_bound_result t = SMT::branch_and_bound_embedding(M0, s);
      SMT_CHECK(!t.neighbourhood_started && t.neighbourhood_searches == 0);
      check_same_run(t, r, label + " [trigger not fired]");
    }
  }
}

// Whether `A` and `B` are the same refinement of the target vertex for vertex (connectivity,
// positions bit for bit, split history) with the same paths through the same vertices, inserted
// in the same order at the same cost: stricter than `same_embedding()`, which compares the
// paths' positions only.
bool same_refinement(const SMT::Layout_embedding& A, const SMT::Layout_embedding& B) {
  const auto& a = A.mesh();
  const auto& b = B.mesh();
  if(a.to != b.to || a.next != b.next || a.prev != b.prev || a.face != b.face || a.point != b.point) return false;
  if(a.original_vertices != b.original_vertices || a.parent_a != b.parent_a || a.parent_b != b.parent_b) return false;
  for(int e = 0; e < A.number_of_layout_edges(); ++e)
    if(A.is_embedded(e) != B.is_embedded(e) || (A.is_embedded(e) && (A.path(e) != B.path(e) || A.path_length(e) != B.path_length(e)))) return false;
  return A.insertion_sequence() == B.insertion_sequence() && A.cost() == B.cost();
}

// Whether the path inserted from `parent` to `child` split an edge that an earlier path's split
// made: one of its new vertices has a parent (an end of the edge split) that is itself a split
// vertex of `parent`.
bool splits_a_split_edge(const SMT::Layout_embedding& parent, const SMT::Layout_embedding& child) {
  const auto& m = child.mesh();
  const int n0 = m.original_vertices, before = parent.mesh().number_of_vertices();
  for(int v = before; v < m.number_of_vertices(); ++v)
    for(const int u : {m.parent_a[v - n0], m.parent_b[v - n0]})
      if(u >= n0 && u < before) return true;
  return false;
}

// The decision tree's storage (issue 7, session 7): every state of a three-level tree of
// insertion orders is registered; `same_embedding()` against every state must agree with
// `Layout_embedding::same_embedding()` (the varint-coded positions decode exactly), also after
// the states are released (the positions stay for the hash); releasing frees the states'
// pool slots and bytes, and new states reuse the slots. A child read through its parent and
// path (`Bnb_child_view`, session 9: no copy of the target) has the child's hash, registers the
// same positions and compares alike. Every state rebuilt from the tree (`rebuild()`: the stored
// paths replayed from the root) is the state itself refinement for refinement
// (`same_refinement()`), which matters in the thesis model, where a path's nodes may be midpoints
// of edges that an earlier path's split made (thesis 4.3.4): the stored node then names an edge
// that exists only once the earlier split is replayed. Returns the number of states whose last
// path splits such an edge (0 in the sound model, whose paths only use original edges).
long check_tree_storage(const SMT::Layout_embedding& M0, SMT::Path_model model) {
  using SMT::internal::layout::Bnb_tree;
  using SMT::internal::layout::Bnb_child_view;
  const int ne = M0.number_of_layout_edges();
  SMT::Embedding_path_search search(model);
  Bnb_tree tree(ne);
  tree.set_base_embedded(M0.number_of_embedded_edges());
  std::vector<SMT::Layout_embedding> state{M0};
  std::vector<int> parent_of{-1}, edge_of{-1};
  std::vector<std::vector<int>> path_of{{}};
  std::vector<int> level{tree.add_root({})};
  long resplit = 0;
  for(int depth = 0; depth < 3; ++depth) {
    std::vector<int> next;
    for(int id : level) {
      for(int e = 0; e < ne; ++e) {
        if(state[id].is_embedded(e)) continue;
        const SMT::Traced_path p = search.find(state[id], e);
        if(!p.found) continue;
        const int c = tree.add_child(id, e, p.nodes);
        SMT_CHECK_EQ(c, static_cast<int>(state.size()));
        state.push_back(state[id]);
        state.back().insert_path(e, p.nodes);
        resplit += splits_a_split_edge(state[id], state.back());
        const Bnb_child_view view(state[id], e, p.nodes);
        SMT_CHECK_EQ(view.hash(), state.back().hash());
        SMT_CHECK_EQ(view.number_of_embedded_edges(), state.back().number_of_embedded_edges());
        // Registered through the view or the copy, alternately: both must store the same.
        if(c % 2) tree.register_points(c, view);
        else tree.register_points(c, state.back());
        parent_of.push_back(id);
        edge_of.push_back(e);
        path_of.push_back(p.nodes);
        next.push_back(c);
      }
      tree.expanded(id);
    }
    level = next;
  }
  const int n = static_cast<int>(state.size());
  SMT_CHECK(n > 50);
  SMT_CHECK_EQ(tree.size(), static_cast<std::size_t>(n));
  SMT_CHECK_EQ(tree.live_size(), static_cast<std::size_t>(n));  // all in play: each inner state has live leaves
  long agree = 0, equal_pairs = 0;
  auto compare_all = [&] {
    for(int a = 0; a < n; ++a)
      for(int b = 0; b < n; ++b) {
        const bool expected = state[a].same_embedding(state[b]);
        const bool got = tree.same_embedding(a, state[b]);
        if(b > 0) SMT_CHECK_EQ(tree.same_embedding(a, Bnb_child_view(state[parent_of[b]], edge_of[b], path_of[b])), expected);
        agree += expected == got;
        equal_pairs += expected && a != b;
        SMT_CHECK_EQ(got, expected);
      }
  };
  compare_all();
  for(int id = 0; id < n; ++id) SMT_CHECK(same_refinement(tree.rebuild(M0, id), state[id]));
  const std::size_t held = tree.bytes(), pool = tree.pool_size();
  for(int id : level) tree.release(id);
  SMT_CHECK_EQ(tree.live_size(), std::size_t(0));  // the leaves' release ends every branch
  SMT_CHECK_EQ(tree.size(), static_cast<std::size_t>(n));
  SMT_CHECK(tree.bytes() < held);
  compare_all();  // the positions outlive the release
  SMT_CHECK_EQ(agree, 2L * n * n);
  SMT_CHECK(equal_pairs > 0);  // orders of non-interfering paths reach the same embedding
  // New states reuse the released slots.
  const int root2 = tree.add_root({});
  for(int e = 0; e < ne && tree.live_size() < pool; ++e) tree.add_child(root2, e, {});
  SMT_CHECK_EQ(tree.pool_size(), pool);
  return resplit;
}

// The open states' queue (session 8: live entries by pool slot): random pushes with many ties
// of priority and bound, pops, removals of any queued state, re-pushes, and releases whose pool
// slots new states reuse while stale entries of the released ones are still in the heap; every
// pop must be the smallest live (priority, lb, id) of a reference set, and the live count and
// the scan (`for_each`) must match it.
void check_queue_order() {
  using SMT::internal::layout::Bnb_entry;
  using SMT::internal::layout::Bnb_queue;
  using SMT::internal::layout::Bnb_tree;
  Bnb_tree tree(4);
  const int root = tree.add_root({});
  Bnb_queue queue(tree);
  std::set<std::tuple<double, double, int>> ref;
  std::vector<int> unqueued;  // live nodes not queued (pushed again or released)
  std::mt19937 rng(20261224u);
  auto value = [&] { return static_cast<double>(rng() % 4); };
  long pops = 0, removals = 0;
  for(int step = 0; step < 4000; ++step) {
    const unsigned op = rng() % 10;
    if(op < 4 || ref.empty()) {
      int id;
      if(!unqueued.empty() && rng() % 2) { id = unqueued.back(); unqueued.pop_back(); }
      else id = tree.add_child(root, 0, {});
      const Bnb_entry e{value(), value(), id};
      queue.push(e);
      ref.insert({e.priority, e.lb, id});
    } else if(op < 7) {
      const auto expected = *ref.begin();
      const Bnb_entry top = queue.top();
      SMT_CHECK(std::make_tuple(top.priority, top.lb, top.id) == expected);
      queue.pop();
      ref.erase(ref.begin());
      ++pops;
      if(rng() % 2) tree.release(top.id);  // its slot goes to a later node
      else unqueued.push_back(top.id);
    } else {
      auto it = ref.begin();
      std::advance(it, static_cast<long>(rng() % ref.size()));
      const int id = std::get<2>(*it);
      queue.remove(id);
      ref.erase(it);
      ++removals;
      if(rng() % 2) tree.release(id);
      else unqueued.push_back(id);
    }
    SMT_CHECK_EQ(queue.size(), ref.size());
  }
  // Mass removals: the heap is rebuilt once stale entries outnumber the live ones (the path the
  // best-bound pops take), and the order survives it.
  std::vector<int> mass;
  for(int i = 0; i < 300; ++i) {
    const Bnb_entry e{value(), value(), tree.add_child(root, 0, {})};
    queue.push(e);
    ref.insert({e.priority, e.lb, e.id});
    mass.push_back(e.id);
  }
  std::shuffle(mass.begin(), mass.end(), rng);
  for(int i = 0; i < 250; ++i) {
    const int id = mass[static_cast<std::size_t>(i)];
    const auto it = std::find_if(ref.begin(), ref.end(), [&](const auto& r) { return std::get<2>(r) == id; });
    queue.remove(id);
    ref.erase(it);
    if(i % 2) tree.release(id);
  }
  SMT_CHECK_EQ(queue.size(), ref.size());
  SMT_CHECK(queue.entries() <= 2 * queue.size() + 64);  // rebuilt
  SMT_CHECK_THROWS(std::logic_error, queue.push(Bnb_entry{0.0, 0.0, mass[1]}), "was released");  // released above
  std::size_t scanned = 0;
  queue.for_each([&](const Bnb_entry& e) { scanned += ref.count({e.priority, e.lb, e.id}); });
  SMT_CHECK_EQ(scanned, ref.size());
  while(!ref.empty()) {
    SMT_CHECK(std::make_tuple(queue.top().priority, queue.top().lb, queue.top().id) == *ref.begin());
    queue.pop();
    ref.erase(ref.begin());
  }
  SMT_CHECK(queue.empty());
  SMT_CHECK(pops > 500 && removals > 500);
  SMT_CHECK(tree.pool_size() < tree.size());  // slots were reused
}

// The compact codes of the tree (session 7), at their edges: position ids decode exactly for
// any differences (signs, the int range, empty sequences), and the hash table finds every
// node registered under a hash, through its growths (64 to 4096 slots) with long runs of
// equal hashes (few distinct ones, as with `Branch_and_bound_settings::hash_bits` small).
void check_tree_codes() {
  using SMT::internal::layout::Bnb_id_arena;
  using SMT::internal::layout::Bnb_state_hash;
  const int lo = std::numeric_limits<int>::min(), hi = std::numeric_limits<int>::max();
  std::vector<std::vector<int>> seqs{{}, {0}, {hi}, {lo}, {hi, lo, hi, 0, -1, 1, lo}, {5, 4, 3, 2, 1, 0}};
  std::mt19937 rng(7u);
  for(int k = 0; k < 200; ++k) {
    std::vector<int> v(rng() % 12);
    for(int& x : v) x = static_cast<int>(rng());
    seqs.push_back(v);
  }
  Bnb_id_arena arena;
  std::vector<std::size_t> at;
  for(const auto& v : seqs) at.push_back(arena.append(v));
  for(std::size_t k = 0; k < seqs.size(); ++k) {
    std::vector<int> got;
    std::size_t n = 0;
    SMT_CHECK(arena.read(at[k], [&](std::size_t c) { n = c; return true; }, [&](int id) { got.push_back(id); return true; }));
    SMT_CHECK_EQ(n, seqs[k].size());
    SMT_CHECK(got == seqs[k]);
  }
  Bnb_state_hash known;
  std::vector<std::vector<int>> by_hash(9);  // hashes 0..7 repeated, 8: never inserted
  for(int id = 0; id < 3000; ++id) {
    const std::uint64_t h = (id % 3 == 0) ? static_cast<std::uint64_t>(rng() % 8) : (std::uint64_t(1) << 40) + static_cast<std::uint64_t>(id);
    known.insert(h, id);
    if(h < 8) by_hash[h].push_back(id);
  }
  SMT_CHECK_EQ(known.size(), std::size_t(3000));
  for(std::uint64_t h = 0; h < 9; ++h) {
    std::vector<int> found;
    SMT_CHECK(!known.find_if(h, [&](int node) { found.push_back(node); return false; }));
    std::sort(found.begin(), found.end());
    SMT_CHECK(found == by_hash[h]);
  }
  for(int id = 1; id < 3000; id += 3) {
    int hits = 0;
    SMT_CHECK(known.find_if((std::uint64_t(1) << 40) + static_cast<std::uint64_t>(id), [&](int node) { ++hits; return node == id; }));
    SMT_CHECK_EQ(hits, 1);
  }
}

// A kicked base cheaper than the incumbent is offered as incumbent (`neighbourhood_kicks`;
// session 10's review fix, tested in session 11). The layout is a bipyramid over a 7-gon: the
// wheel of a pole (its star and the 7-gon, 14 edges) is larger than any neighbourhood (at most
// `Neighbourhood_search::max_size` = 9 edges), so a kick can reach local optima that the descent
// cannot. (On the test's tetrahedra, whose wheels are all 6 edges, 2720 kicks of 68 instances
// never beat the best base by more than the last bits, session 11.) The iterated local search is
// driven here by hand as the branch-and-bound drives it on one thread (the incumbent of the run
// without it offered, batches of `bnb_child_chunk` neighbourhoods, the cheapest result of a batch
// accepted, ties to the first; a kick when none is left) up to the first kick whose base is
// cheaper than every incumbent so far. The branch-and-bound with the same search must report
// that base's cost as an upper-bound event of the neighbourhood search: the descent from it
// offers only strictly cheaper embeddings (by `min_gain`), so without the offer of the kicked
// base that cost never becomes an incumbent. Also on two threads.
void check_kicked_incumbent(const Surface_mesh& target, const SMT::Layout_embedding_options& opt) {
  using SMT::internal::layout::Neighbourhood_search;
  const std::size_t n = 7;
  Soup bipyramid;
  for(std::size_t i = 0; i < n; ++i) {
    const double a = 2 * CGAL_PI * static_cast<double>(i) / static_cast<double>(n);
    bipyramid.points.push_back(Point(std::cos(a), std::sin(a), 0));
  }
  bipyramid.points.push_back(Point(0, 0, 1));
  bipyramid.points.push_back(Point(0, 0, -1));
  for(std::size_t i = 0; i < n; ++i) {
    bipyramid.polygons.push_back({n, i, (i + 1) % n});
    bipyramid.polygons.push_back({n + 1, (i + 1) % n, i});
  }
  const Surface_mesh layout = to_mesh(bipyramid);
  SMT_CHECK_EQ(static_cast<int>(num_edges(layout)), 3 * static_cast<int>(n));
  const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, random_landmarks(num_vertices(target), n + 2, 0u), opt);
  SMT::Branch_and_bound_settings b;
  b.max_states = 1;
  b.time_limit = 600;  // never reached: the runs are counted
  b.threads = 1;
  // The incumbent the neighbourhood search starts from (at the root): that of the run without it,
  // which finds none in its one expansion.
  const SMT::Branch_and_bound_result off = SMT::branch_and_bound_embedding(M0, b);
  SMT_CHECK(off.found && !off.upper_bound_events.empty());
  if(!off.found || off.upper_bound_events.empty()) return;
  SMT_CHECK_EQ(off.upper_bound_events.back().states, std::size_t(0));
  // Kicks are made in the thesis model only (`neighbourhood_kicks`), the default model of the
  // neighbourhood search.
  SMT_CHECK(b.neighbourhood_path_model == SMT::Path_model::refined_midpoints);
  Neighbourhood_search lns(M0, b.neighbourhood_path_model, b.neighbourhood_compact_above);
  lns.enable_kicks(b.neighbourhood_kick_seed, b.neighbourhood_kick_rings, b.neighbourhood_kick_accept);
  SMT::Embedding_path_search search(b.neighbourhood_path_model);
  const std::function<bool()> never = [] { return false; };
  lns.offer(off.embedding, search, never);
  SMT_CHECK(lns.has_base());
  double incumbent = std::min(off.cost, lns.base().cost());
  double kicked = -1;
  std::size_t kicks = 0, improvements = 0;
  while(kicked < 0 && kicks < 25) {
    const std::vector<int> batch = lns.next(SMT::internal::layout::bnb_child_chunk);
    if(batch.empty()) {
      SMT_CHECK(lns.kick(search, never));
      ++kicks;
      if(lns.base().cost() < incumbent) kicked = lns.base().cost();
      continue;
    }
    int w = -1;
    SMT::Layout_embedding W;
    for(std::size_t i = 0; i < batch.size(); ++i) {
      SMT::internal::layout::Lns_outcome o = lns.try_neighbourhood(batch[i], search, never);
      if(o.improved && (w < 0 || o.M.cost() < W.cost())) {
        w = static_cast<int>(i);
        W = std::move(o.M);
      }
    }
    for(int i : batch) lns.tried(i);
    if(w >= 0 && lns.accept(W) && W.cost() < incumbent) {
      incumbent = W.cost();
      ++improvements;
    }
  }
  // The case is reached: a kick (not the first, so after a descent to a local optimum) beats
  // the incumbent, by more than the last bits.
  SMT_CHECK(kicked > 0 && kicks > 1 && improvements > 0);
  SMT_CHECK(kicked < incumbent * (1 - 1e-4));
  b.neighbourhood_search = b.neighbourhood_from_root = b.neighbourhood_kicks = true;
  b.neighbourhood_share = 10;  // enough searches for that kick within the two calls of the search
  for(const int threads : {1, 2}) {
    b.threads = threads;
    const SMT::Branch_and_bound_result r = SMT::branch_and_bound_embedding(M0, b);
    SMT_CHECK(r.found && r.neighbourhood_kicks >= kicks);
    SMT_CHECK(validate_embedding(r.embedding).valid && validate_embedding(r.embedding).complete);
    std::size_t at_kicked = 0;
    for(const auto& ev : r.upper_bound_events)
      if(ev.source == "bnb-neighbourhood" && ev.value == kicked) ++at_kicked;
    SMT_CHECK_EQ(at_kicked, std::size_t(1));
    SMT_CHECK_LE(r.cost, kicked);
    if(threads == 1)
      std::cout << "bipyramid over a 7-gon: kick " << kicks << " gives " << kicked << " < incumbent " << incumbent << " (start " << off.cost
                << "); branch-and-bound " << r.cost << " after " << r.neighbourhood_kicks << " kicks, " << r.neighbourhood_searches
                << " searches" << std::endl;
  }
}

// Start order of the greedy initialization (issue 7): list order on one thread; with more,
// Praun's method first, the others in list order (results are offered in list order).
void check_greedy_start_order() {
  using G = SMT::Greedy_method;
  const std::vector<G> methods = SMT::Branch_and_bound_settings().greedy_methods;
  SMT_CHECK(SMT::internal::layout::bnb_greedy_start_order(methods, 1) == std::vector<int>({0, 1, 2, 3}));
  SMT_CHECK(SMT::internal::layout::bnb_greedy_start_order(methods, 2) == std::vector<int>({3, 0, 1, 2}));
  SMT_CHECK(SMT::internal::layout::bnb_greedy_start_order({G::praun, G::kraevoy, G::praun}, 2) == std::vector<int>({0, 2, 1}));
  SMT_CHECK(SMT::internal::layout::bnb_greedy_start_order({G::kraevoy, G::schreiner}, 3) == std::vector<int>({0, 1}));
}

// ---------------------------------------------------------------------------------------------
// The separating-cycle bound (internal/layout/Cycle_bound.h, session 12; manual "Soundness of
// the bound (Path_model::original_midpoints)" for the sound model whose root graph G_0 it uses).

namespace SL = SMT::internal::layout;

// Runners of `separating_cycle_bound()`: serial, and two std::threads taking indices in turn.
struct Serial_runner {
  template <class F>
  void operator()(int n, const F& f) const {
    for(int i = 0; i < n; ++i) f(i, 0);
  }
};
struct Two_thread_runner {
  template <class F>
  void operator()(int n, const F& f) const {
    std::atomic<int> next(0);
    auto work = [&](int thread) {
      for(int i = next++; i < n; i = next++) f(i, thread);
    };
    std::thread other(work, 1);
    work(0);
    other.join();
  }
};

SL::Cycle_bound cycle_bound(const SMT::Layout_embedding& M, int max_set_size, int threads = 1) {
  if(threads == 2) return SL::separating_cycle_bound(M, max_set_size, 20, 2, Two_thread_runner(), [] { return false; });
  return SL::separating_cycle_bound(M, max_set_size, 20, 1, Serial_runner(), [] { return false; });
}

// The bound's variants the default search uses or can fall back to, each against an optimum
// that no bound produced (brute force; a search with the bound off): the full bound at set
// size 3; priced by random prices (on landmarks and non-free nodes too, which the bound must
// drop); searches stopped at 200 settled states (the frontier's bounds) and covers of one cut
// (weaker, so also at most the full bound).
long cycle_below_checks = 0, cycle_below_capped = 0, cycle_below_raised = 0;
void check_cycle_bound_below(const SMT::Layout_embedding& M0, double optimum, const std::string& label) {
  const double tol = optimum * 1e-12 + 1e-12;
  const SL::Cycle_bound full = cycle_bound(M0, 3);
  if(!full.applicable || full.blocked) return;
  std::vector<SL::Cycle_bound> variants;
  std::mt19937 rng(static_cast<unsigned>(M0.landmark(0)) * 7919u + 17u);
  SL::Node_price_list prices;
  const int nodes = M0.original_target().number_of_vertices() + M0.original_target().number_of_edges();
  const double scale = full.distance_sum / std::max(1, M0.number_of_layout_edges()) * 0.05;
  for(int x = 0; x < nodes; ++x)
    if(rng() % 4 == 0) prices.push_back({x, scale * (rng() % 1000) / 1000.0});
  for(int l = 0; l < M0.number_of_layout_vertices(); ++l) prices.push_back({M0.landmark(l), scale});  // dropped: corners
  const auto never = [] { return false; };
  variants.push_back(SL::separating_cycle_bound(M0, 3, 20, 1, Serial_runner(), never, 1000000, &prices));
  variants.push_back(SL::separating_cycle_bound(M0, 3, 20, 1, Serial_runner(), never, 200));
  variants.push_back(SL::separating_cycle_bound(M0, 3, 1, 1, Serial_runner(), never));
  ++cycle_below_checks;
  SMT_CHECK_LE(full.bound, optimum + tol);
  cycle_below_raised += full.bound > full.distance_sum + tol;
  for(std::size_t v = 0; v < variants.size(); ++v) {
    SMT_CHECK_LE(variants[v].bound, optimum + tol);
    if(v > 0) SMT_CHECK_LE(variants[v].bound, full.bound + tol);  // fewer constraints, weaker
    if(variants[v].bound > optimum + tol)
      std::cerr << label << ": cycle bound variant " << v << " " << variants[v].bound << " above the optimum " << optimum << std::endl;
  }
  cycle_below_capped += variants[1].capped;
}

// Faces of a layout reached from `seeds` without crossing the edges in `wall` (flood fill).
std::vector<char> flood_faces(const SL::Halfedge_mesh& L, const std::vector<int>& seeds, const std::vector<char>& wall) {
  std::vector<char> reached(L.number_of_faces(), 0);
  std::vector<int> stack;
  for(int f : seeds)
    if(!reached[f]) { reached[f] = 1; stack.push_back(f); }
  while(!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    int h = L.face_he[f];
    do {
      const int g = L.face[h ^ 1];
      if(!wall[SL::Halfedge_mesh::edge(h)] && g >= 0 && !reached[g]) { reached[g] = 1; stack.push_back(g); }
      h = L.next[h];
    } while(h != L.face_he[f]);
  }
  return reached;
}

// One cycle of `separating_cycles()`: closed and simple, `side` -1 exactly on it, the left side
// the vertices of the faces a flood fill from the faces left of its halfedges reaches (the right
// ones from the faces on their right; Jordan: the two fills are disjoint and cover the layout),
// at least two vertices off it. Returns the number of vertices on its left.
int check_separating_cycle(const SL::Halfedge_mesh& L, const SL::Separating_cycle& Z, const std::string& label) {
  const int k = static_cast<int>(Z.halfedges.size()), nv = L.number_of_vertices();
  SMT_CHECK(k >= 3);
  SMT_CHECK_EQ(static_cast<int>(Z.side.size()), nv);
  std::vector<int> visits(nv, 0);
  std::vector<char> wall(L.number_of_edges(), 0);
  std::vector<int> left_seeds, right_seeds;
  for(int i = 0; i < k; ++i) {
    const int h = Z.halfedges[i];
    SMT_CHECK_EQ(L.to[h], L.from(Z.halfedges[(i + 1) % k]));  // consecutive halfedges meet
    ++visits[L.from(h)];
    wall[SL::Halfedge_mesh::edge(h)] = 1;
    left_seeds.push_back(L.face[h]);
    right_seeds.push_back(L.face[h ^ 1]);
  }
  const std::vector<char> left = flood_faces(L, left_seeds, wall), right = flood_faces(L, right_seeds, wall);
  std::vector<char> left_vertex(nv, 0), right_vertex(nv, 0);
  for(int f = 0; f < L.number_of_faces(); ++f) {
    SMT_CHECK(left[f] != right[f]);  // each face on exactly one side
    int h = L.face_he[f];
    do {
      (left[f] ? left_vertex : right_vertex)[L.to[h]] = 1;
      h = L.next[h];
    } while(h != L.face_he[f]);
  }
  int off = 0, on_left = 0, failures = 0;
  for(int v = 0; v < nv; ++v) {
    failures += visits[v] > 1;  // no repeated vertex
    if(visits[v] > 0) { failures += Z.side[v] != -1; continue; }
    ++off;
    failures += left_vertex[v] && right_vertex[v];  // a vertex off the cycle is on one side
    failures += Z.side[v] != (left_vertex[v] ? 1 : 0);
    on_left += Z.side[v] == 1;
  }
  if(failures) std::cout << label << ": " << failures << " wrong vertices" << std::endl;
  SMT_CHECK_EQ(failures, 0);
  SMT_CHECK(off >= 2);
  return on_left;
}

// A prism over an n-gon (two n-gons, n squares) whose polygons at vertex 0 all start at vertex
// 0: a walk over a face's corners that skips its first one (the source of `face_he`) never sees
// vertex 0, so it exposes the polygonal faces' corners beyond the third.
Soup prism_layout(int n) {
  Soup s;
  for(int z = 0; z < 2; ++z)
    for(int i = 0; i < n; ++i) s.points.push_back(Point(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), z));
  auto from_zero = [](std::vector<std::size_t> f) {
    const auto zero = std::find(f.begin(), f.end(), std::size_t(0));
    if(zero != f.end()) std::rotate(f.begin(), zero, f.end());
    return f;
  };
  std::vector<std::size_t> bottom, top;
  for(int i = n - 1; i >= 0; --i) bottom.push_back(i);
  for(int i = 0; i < n; ++i) top.push_back(n + i);
  s.polygons.push_back(from_zero(bottom));
  s.polygons.push_back(top);
  for(int i = 0; i < n; ++i)
    s.polygons.push_back(from_zero({std::size_t(i), std::size_t((i + 1) % n), std::size_t(n + (i + 1) % n), std::size_t(n + i)}));
  return s;
}

// Test 1: the cycles of the icosahedron layout (and of the octahedron, the cube and prisms, with
// polygonal faces).
void check_separating_cycles(const std::vector<std::pair<std::string, Surface_mesh>>& layouts, const Surface_mesh& target) {
  SMT::Layout_embedding_options opt;
  opt.check_orientation = false;
  for(const auto& named : layouts) {
    const auto lm = random_landmarks(num_vertices(target), num_vertices(named.second), 7u);
    const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, named.second, lm, opt);
    const SL::Halfedge_mesh& L = M0.layout().mesh;
    for(int size = 0; size <= 4; ++size) {
      const std::vector<SL::Separating_cycle> cycles = SL::separating_cycles(L, size);
      std::set<std::vector<int>> edge_sets;
      std::vector<int> by_left(L.number_of_vertices() + 1, 0);
      for(std::size_t z = 0; z < cycles.size(); ++z) {
        ++by_left[check_separating_cycle(L, cycles[z], named.first + " size " + std::to_string(size) + " cycle " + std::to_string(z))];
        std::vector<int> key;
        for(int h : cycles[z].halfedges) key.push_back(SL::Halfedge_mesh::edge(h));
        std::sort(key.begin(), key.end());
        edge_sets.insert(key);
      }
      SMT_CHECK_EQ(edge_sets.size(), cycles.size());  // edge sets distinct
      // Deterministic: the same cycles in the same order again.
      const std::vector<SL::Separating_cycle> again = SL::separating_cycles(L, size);
      bool same = again.size() == cycles.size();
      for(std::size_t z = 0; same && z < cycles.size(); ++z) same = again[z].halfedges == cycles[z].halfedges && again[z].side == cycles[z].side;
      SMT_CHECK(same);
      const int F = L.number_of_faces(), V = L.number_of_vertices(), E = L.number_of_edges();
      if((named.first == "octahedron" || named.first == "cube") && size <= 2) {
        // The octahedron and the cube: the link of a vertex (the boundary of its faces) is that
        // of the opposite vertex, so V / 2 links; the boundary of the faces at an edge's two ends
        // (the octahedron's 6 triangles, the cube's 4 squares) is the boundary of the faces at
        // the opposite edge's ends seen from the other side, a different edge set: E of them.
        SMT_CHECK_EQ(static_cast<int>(cycles.size()), F + (size >= 1 ? V / 2 : 0) + (size >= 2 ? E : 0));
      }
      if(named.first != "icosahedron" || size > 2) continue;
      // The icosahedron (F = 20, V = 12, E = 30, all vertices of degree 5, no separating
      // triangle): the face boundaries have no vertex on their left; the link of a vertex (5
      // edges) has it alone on its left; the boundary of the star of an edge (8 faces, 6 edges)
      // has the edge's two ends. Each family is kept whole (9, 7 and 4 vertices on the right).
      SMT_CHECK_EQ(F, 20);
      SMT_CHECK_EQ(static_cast<int>(cycles.size()), F + (size >= 1 ? V : 0) + (size >= 2 ? E : 0));
      SMT_CHECK_EQ(by_left[0], F);
      SMT_CHECK_EQ(by_left[1], size >= 1 ? V : 0);
      SMT_CHECK_EQ(by_left[2], size >= 2 ? E : 0);
      for(const auto& Z : cycles) {
        int left = 0;
        for(int s : Z.side) left += s == 1;
        SMT_CHECK_EQ(static_cast<int>(Z.halfedges.size()), left == 0 ? 3 : left == 1 ? 5 : 6);
      }
    }
  }
}

// The maximum of c.w over A w <= 1, w >= 0 by enumeration of the vertices of the polytope (n
// of the m + n constraints tight, Gaussian elimination with partial pivoting).
double packing_lp_brute_force(const std::vector<std::vector<int>>& rows_of, int m, const std::vector<double>& c) {
  const int n = static_cast<int>(c.size()), total = m + n;
  auto coefficient = [&](int constraint, int j) {
    if(constraint >= m) return constraint - m == j ? -1.0 : 0.0;  // -w_j <= 0
    return std::count(rows_of[j].begin(), rows_of[j].end(), constraint) ? 1.0 : 0.0;
  };
  double best = -std::numeric_limits<double>::infinity();
  for(unsigned subset = 0; subset < (1u << total); ++subset) {
    if(static_cast<int>(std::bitset<32>(subset).count()) != n) continue;
    std::vector<std::vector<double>> a;
    for(int i = 0; i < total; ++i) {
      if(!(subset >> i & 1u)) continue;
      std::vector<double> row(n + 1);
      for(int j = 0; j < n; ++j) row[j] = coefficient(i, j);
      row[n] = i < m ? 1.0 : 0.0;
      a.push_back(row);
    }
    bool singular = false;
    for(int col = 0; col < n && !singular; ++col) {
      int pivot = col;
      for(int i = col + 1; i < n; ++i)
        if(std::abs(a[i][col]) > std::abs(a[pivot][col])) pivot = i;
      if(std::abs(a[pivot][col]) < 1e-9) { singular = true; break; }
      std::swap(a[col], a[pivot]);
      for(int i = 0; i < n; ++i) {
        if(i == col) continue;
        const double f = a[i][col] / a[col][col];
        for(int j = col; j <= n; ++j) a[i][j] -= f * a[col][j];
      }
    }
    if(singular) continue;
    std::vector<double> w(n);
    for(int j = 0; j < n; ++j) w[j] = a[j][n] / a[j][j];
    bool feasible = true;
    for(int i = 0; i < total && feasible; ++i) {
      double lhs = 0;
      for(int j = 0; j < n; ++j) lhs += coefficient(i, j) * w[j];
      feasible = lhs <= (i < m ? 1.0 : 0.0) + 1e-9;
    }
    if(!feasible) continue;
    double value = 0;
    for(int j = 0; j < n; ++j) value += c[j] * w[j];
    best = std::max(best, value);
  }
  return best;
}

// Test 2: `packing_lp()` feasible and optimal on random small instances, degenerate ones among
// them (repeated columns, zero and equal costs, a column of every row, ties in the ratio test).
void check_packing_lp() {
  std::mt19937 rng(2026);
  int degenerate = 0, instances = 0;
  for(int trial = 0; trial < 400; ++trial) {
    const int m = 1 + static_cast<int>(rng() % 5), n = 1 + static_cast<int>(rng() % 5);
    std::vector<std::vector<int>> rows_of(n);
    std::vector<double> c(n);
    for(int j = 0; j < n; ++j) {
      const bool copy = j > 0 && rng() % 4 == 0;
      if(copy) rows_of[j] = rows_of[rng() % j];
      else if(rng() % 6 == 0) for(int i = 0; i < m; ++i) rows_of[j].push_back(i);
      else {
        for(int i = 0; i < m; ++i)
          if(rng() % 2) rows_of[j].push_back(i);
        if(rows_of[j].empty()) rows_of[j].push_back(static_cast<int>(rng() % m));
      }
      const unsigned kind = rng() % 4;
      c[j] = kind == 0 ? 0.0 : kind == 1 ? 1.0 : kind == 2 ? static_cast<double>(1 + rng() % 3) : std::uniform_real_distribution<double>(0, 2)(rng);
      degenerate += copy || kind < 3;
    }
    const std::vector<double> w = SL::packing_lp(rows_of, m, c);
    SMT_CHECK_EQ(static_cast<int>(w.size()), n);
    std::vector<double> load(m, 0.0);
    double value = 0;
    for(int j = 0; j < n; ++j) {
      SMT_CHECK(w[j] >= 0);
      for(int i : rows_of[j]) load[i] += w[j];
      value += c[j] * w[j];
    }
    for(int i = 0; i < m; ++i) SMT_CHECK_LE(load[i], 1.0 + 1e-12);
    const double best = packing_lp_brute_force(rows_of, m, c);
    SMT_CHECK_NEAR(value, best, 1e-9 * std::max(1.0, best));
    ++instances;
  }
  SMT_CHECK(degenerate > 100);
  std::cout << "packing LP: " << instances << " random instances optimal (" << degenerate << " degenerate columns)" << std::endl;
}

// Crossing parities of a closed walk of G_0 (a node sequence, the last node joined to the
// first) with the cuts of `C`; the arcs are looked up in G's adjacency (exactly one per step).
std::uint64_t walk_parity(const SL::Root_graph& G, const SL::Cut_masks& C, const std::vector<int>& nodes) {
  std::uint64_t parity = 0;
  for(std::size_t i = 0; i < nodes.size(); ++i) {
    const int u = nodes[i], v = nodes[(i + 1) % nodes.size()];
    int found = 0;
    for(int a = G.first[u]; a < G.first[u + 1]; ++a)
      if(G.head[a] == v) { parity ^= C.mask[G.id[a]]; ++found; }
    SMT_CHECK_EQ(found, 1);
  }
  return parity;
}

// Test 3a: Jordan. A simple closed walk of G_0 with vertices `inside` on one side (the others
// off it on the other, `-1` on it): for the cut from each of some references r to the vertices
// x off the walk, parity == [r and x on different sides]. Returns the number of odd parities.
int check_jordan(const SL::Halfedge_mesh& T, const SL::Root_graph& G, const std::vector<int>& walk, const std::vector<int>& side,
                 std::mt19937& rng, const std::string& label) {
  std::vector<int> off;
  for(int v = 0; v < T.number_of_vertices(); ++v)
    if(side[v] >= 0) off.push_back(v);
  int odd = 0, failures = 0;
  for(int trial = 0; trial < 3; ++trial) {
    // 63 targets off the walk (layout indices 0..62) and a reference among them.
    std::vector<int> targets;
    for(int i = 0; i < 63; ++i) targets.push_back(off[rng() % off.size()]);
    const int r = targets[rng() % targets.size()];
    const SL::Cut_masks C = SL::cut_masks(T, r, targets);
    const std::uint64_t parity = walk_parity(G, C, walk);
    for(int x = 0; x < 63; ++x) {
      if(targets[x] == r) continue;
      failures += !(C.routed >> x & 1u);  // 3c: every cut exists on a closed sphere
      const bool separated = side[targets[x]] != side[r];
      failures += static_cast<bool>(parity >> x & 1u) != separated;
      odd += separated;
    }
    failures += (C.routed >> 63) != 0;
  }
  if(failures) std::cout << label << ": " << failures << " wrong parities" << std::endl;
  SMT_CHECK_EQ(failures, 0);
  return odd;
}

// Test 3: `cut_masks()` on a closed sphere: (a) Jordan for three families of simple closed
// walks with sides known independently: boundaries of disks of triangles (along mesh edges,
// sides by flood fill), the interface of a ball of vertices (midlines between the midpoints of
// the edges with one end in the ball), and the link of a vertex through medians (corner ->
// midpoint of an edge at the vertex -> the next corner) and edges; (c) every cut routed;
// (b) random closed walks avoiding r, x, y: parity(r->x) + parity(x->y) + parity(r->y) even.
void check_cut_masks(const SMT::Layout_embedding& M) {
  const SL::Halfedge_mesh& T = M.original_target();
  const SL::Root_graph G(T);
  const int n0 = T.number_of_vertices(), nf = T.number_of_faces();
  std::mt19937 rng(12);
  int walks[3] = {0, 0, 0}, odd = 0;
  // Disks: faces added in breadth-first order from a seed; every prefix whose boundary is one
  // simple cycle.
  for(int seed = 0; seed < 6; ++seed) {
    std::vector<char> in(nf, 0);
    std::vector<int> order(1, static_cast<int>(rng() % nf));
    in[order[0]] = 1;
    for(std::size_t q = 0; q < order.size() && order.size() < 60; ++q) {
      int h = T.face_he[order[q]];
      for(int k = 0; k < 3; ++k, h = T.next[h])
        if(!in[T.face[h ^ 1]] && order.size() < 60) { in[T.face[h ^ 1]] = 1; order.push_back(T.face[h ^ 1]); }
    }
    for(int size = 1; size <= static_cast<int>(order.size()); size += 7) {
      std::vector<char> region(nf, 0);
      for(int i = 0; i < size; ++i) region[order[i]] = 1;
      std::vector<int> out_of(n0, -1);
      int count = 0, start = -1;
      bool simple = true;
      for(int h = 0; h < T.number_of_halfedges(); ++h) {
        if(!region[T.face[h]] || region[T.face[h ^ 1]]) continue;
        simple = simple && out_of[T.from(h)] < 0;
        out_of[T.from(h)] = h;
        ++count;
        start = h;
      }
      if(!simple) continue;
      std::vector<int> walk;
      std::vector<char> wall(T.number_of_edges(), 0);
      std::vector<int> inner;
      for(int h = start;;) {
        walk.push_back(T.from(h));
        wall[SL::Halfedge_mesh::edge(h)] = 1;
        inner.push_back(T.face[h]);
        h = out_of[T.to[h]];
        if(h == start) break;
      }
      if(static_cast<int>(walk.size()) != count) continue;  // several boundary cycles
      const std::vector<char> left = flood_faces(T, inner, wall);
      std::vector<int> side(n0, 0);
      for(int f = 0; f < nf; ++f) {
        if(!left[f]) continue;
        int h = T.face_he[f];
        for(int k = 0; k < 3; ++k, h = T.next[h]) side[T.to[h]] = 1;
      }
      for(int v : walk) side[v] = -1;
      int off[2] = {0, 0};
      for(int s : side) if(s >= 0) ++off[s];
      if(off[0] == 0 || off[1] == 0) continue;
      odd += check_jordan(T, G, walk, side, rng, "disk of " + std::to_string(size) + " faces");
      ++walks[0];
    }
  }
  // Interfaces of balls of vertices (breadth-first from a seed), when one closed curve.
  for(int seed = 0; seed < 6; ++seed) {
    std::vector<int> ball(1, static_cast<int>(rng() % n0));
    std::vector<char> in(n0, 0);
    in[ball[0]] = 1;
    for(std::size_t q = 0; q < ball.size() && ball.size() < 50; ++q) {
      int h = T.vertex_out[ball[q]];
      const int h0 = h;
      do {
        if(!in[T.to[h]] && ball.size() < 50) { in[T.to[h]] = 1; ball.push_back(T.to[h]); }
        h = T.ccw(h);
      } while(h != h0);
    }
    for(int size = 1; size <= static_cast<int>(ball.size()); size += 6) {
      std::vector<int> side(n0, 0);
      for(int i = 0; i < size; ++i) side[ball[i]] = 1;
      // The curve: per face with mixed corners, a midline between its two mixed edges; from a
      // midpoint node the walk continues into the other face of its edge.
      auto mixed = [&](int h) { return side[T.from(h)] != side[T.to[h]]; };
      int start = -1, count = 0;
      for(int h = 0; h < T.number_of_halfedges(); h += 2)
        if(mixed(h)) { ++count; start = h; }
      std::vector<int> walk;
      for(int h = start;;) {
        walk.push_back(n0 + SL::Halfedge_mesh::edge(h));
        int g = T.next[h];  // the other mixed edge of h's face
        if(!mixed(g)) g = T.next[g];
        h = g ^ 1;
        if(SL::Halfedge_mesh::edge(h) == SL::Halfedge_mesh::edge(start)) break;
      }
      if(static_cast<int>(walk.size()) != count) continue;  // several curves
      odd += check_jordan(T, G, walk, side, rng, "interface of a ball of " + std::to_string(size) + " vertices");
      ++walks[1];
    }
  }
  // Links of vertices through medians: neighbours w_0..w_{d-1} (ccw), from w_i either along the
  // edge to w_{i+1} or by two medians through the midpoint of edge (v, w_{i+1}) to w_{i+2}.
  for(int trial = 0; trial < 24; ++trial) {
    const int v = static_cast<int>(rng() % n0);
    std::vector<int> ring, spoke;  // w_i and the edge (v, w_i)
    int h = T.vertex_out[v];
    const int h0 = h;
    do { ring.push_back(T.to[h]); spoke.push_back(SL::Halfedge_mesh::edge(h)); h = T.ccw(h); } while(h != h0);
    const int d = static_cast<int>(ring.size());
    std::vector<int> walk, side(n0, 0);
    side[v] = 1;
    int medians = 0;
    for(int i = 0; i < d;) {
      walk.push_back(ring[i]);
      side[ring[i]] = -1;
      if(i + 2 <= d && rng() % 2) {
        walk.push_back(n0 + spoke[(i + 1) % d]);
        ++medians;
        i += 2;
      } else
        i += 1;
    }
    if(medians == 0) continue;
    odd += check_jordan(T, G, walk, side, rng, "median link of vertex " + std::to_string(v));
    ++walks[2];
  }
  SMT_CHECK(walks[0] >= 10 && walks[1] >= 10 && walks[2] >= 10);
  SMT_CHECK(odd > 0);  // separated pairs occur (a mask of zeros fails)
  // (b) Random closed walks: a random walk from a node, back along a breadth-first path, both
  // avoiding r, x and y; the cut from x to y comes from `cut_masks(T, x, ...)`.
  int triangles = 0, nonzero = 0;
  for(int trial = 0; trial < 40; ++trial) {
    const int r = static_cast<int>(rng() % n0);
    int x = static_cast<int>(rng() % n0), y = static_cast<int>(rng() % n0);
    if(x == r || y == r || x == y) continue;
    auto avoid = [&](int u) { return u == r || u == x || u == y; };
    int s = static_cast<int>(rng() % G.nodes());
    if(avoid(s)) continue;
    std::vector<int> walk(1, s);
    for(int step = 0; step < 60; ++step) {
      const int u = walk.back();
      std::vector<int> choices;
      for(int a = G.first[u]; a < G.first[u + 1]; ++a)
        if(!avoid(G.head[a])) choices.push_back(G.head[a]);
      walk.push_back(choices[rng() % choices.size()]);
    }
    if(walk.back() == s) walk.pop_back();  // it closes at s by itself
    std::vector<int> from(G.nodes(), -2), queue(1, walk.back());
    from[walk.back()] = -1;
    for(std::size_t q = 0; q < queue.size() && from[s] == -2; ++q)
      for(int a = G.first[queue[q]]; a < G.first[queue[q] + 1]; ++a)
        if(!avoid(G.head[a]) && from[G.head[a]] == -2) { from[G.head[a]] = queue[q]; queue.push_back(G.head[a]); }
    if(from[s] == -2) continue;
    std::vector<int> back;  // s, ..., the node after walk.back() on the path from it
    for(int u = s; u != walk.back(); u = from[u]) back.push_back(u);
    for(std::size_t i = back.size(); i-- > 1;) walk.push_back(back[i]);  // the walk closes at s
    const SL::Cut_masks Cr = SL::cut_masks(T, r, {x, y}), Cx = SL::cut_masks(T, x, {-1, y});
    SMT_CHECK_EQ(Cr.routed, std::uint64_t(3));
    SMT_CHECK_EQ(Cx.routed, std::uint64_t(2));
    const std::uint64_t pr = walk_parity(G, Cr, walk), px = walk_parity(G, Cx, walk);
    const int rx = pr & 1u, ry = pr >> 1 & 1u, xy = px >> 1 & 1u;
    SMT_CHECK_EQ(rx ^ xy ^ ry, 0);
    nonzero += rx | ry;
    ++triangles;
  }
  SMT_CHECK(triangles >= 30 && nonzero > 0);
  std::cout << "cut masks: Jordan on " << walks[0] << " disk boundaries, " << walks[1] << " ball interfaces, " << walks[2]
            << " median links (" << odd << " separated pairs); " << triangles << " random closed walks with even cut triangles ("
            << nonzero << " crossing a cut oddly)" << std::endl;
}

// Test 4: the bound against proven optima of the sound model (greedy initialization and the
// completion of dead ends off, gap 0, one thread: every incumbent is a shortest-path insertion
// order of that model, so the proven cost is its optimum). The optimum's cost is at least the
// bound; each cycle's value T_Z is at most the optimum's perimeter of the cycle; the optimum's
// closed walk (its paths as nodes of G_0) has every parity of the cycle's sides with the cuts
// from the reference (the first layout vertex off the cycle), and the sides swapped are
// violated; odd and even parities both occur (masks of zeros or of ones fail). Layouts with
// polygonal faces (the prism) check the sides of `separating_cycles()` as the bound uses them.
// Returns the number of instances proven.
int check_cycle_bound_soundness(const SMT::Layout_embedding& M0, int max_set_size, const std::string& label) {
  SMT::Branch_and_bound_settings s = exact_settings();
  s.threads = 1;
  s.use_separating_cycle_bound = false;  // an optimum the bound under test did not prune for
  s.time_limit = 600;                    // never reached (about a second each): proofs by work only
  const SMT::Branch_and_bound_result r = SMT::branch_and_bound_embedding(M0, s);
  const SL::Cycle_bound B = cycle_bound(M0, max_set_size);
  SMT_CHECK(B.applicable && !B.blocked && B.complete);
  if(!r.proven) {
    std::cout << label << ": not proven (" << r.status << "), skipped" << std::endl;
    return 0;
  }
  SMT_CHECK(r.found);
  SMT_CHECK(r.cost >= B.bound - 1e-9);
  check_cycle_bound_below(M0, r.cost, label);
  const SMT::Layout_embedding& E = r.embedding;
  const SL::Halfedge_mesh& L = M0.layout().mesh;
  const SL::Halfedge_mesh& T = M0.original_target();
  const SL::Root_graph G(T);
  const std::vector<SL::Separating_cycle> cycles = SL::separating_cycles(L, max_set_size);
  SMT_CHECK_EQ(static_cast<int>(cycles.size()), B.cycles);
  std::vector<int> landmarks(M0.number_of_layout_vertices());
  for(int l = 0; l < M0.number_of_layout_vertices(); ++l) landmarks[l] = M0.landmark(l);
  std::map<int, SL::Cut_masks> masks;
  int odd_targets = 0, even_targets = 0, tight = 0, failures = 0;
  for(std::size_t z = 0; z < cycles.size(); ++z) {
    const SL::Separating_cycle& Z = cycles[z];
    double perimeter = 0;
    std::vector<int> walk;
    for(int h : Z.halfedges) {
      const int e = SL::Halfedge_mesh::edge(h);
      perimeter += E.path_length(e);
      std::vector<int> p = E.path(e);  // from the source of e: reversed for the odd halfedge
      if(h & 1) std::reverse(p.begin(), p.end());
      for(std::size_t i = 0; i + 1 < p.size(); ++i) walk.push_back(SL::original_node_of_vertex(E, p[i]));
    }
    for(int u : walk) failures += u < 0;
    if(failures) break;
    SMT_CHECK_LE(B.values[z], perimeter * (1 + 1e-12));
    tight += B.values[z] >= perimeter * (1 - 1e-9);
    int ref = -1;
    for(int v = 0; v < static_cast<int>(Z.side.size()) && ref < 0; ++v)
      if(Z.side[v] >= 0) ref = v;
    if(!masks.count(ref)) masks[ref] = SL::cut_masks(T, landmarks[ref], landmarks);
    const SL::Cut_masks& C = masks[ref];
    const std::uint64_t parity = walk_parity(G, C, walk);
    std::uint64_t target = 0, relevant = 0;
    for(int x = 0; x < static_cast<int>(Z.side.size()); ++x) {
      if(x == ref || Z.side[x] < 0) continue;
      SMT_CHECK(C.routed >> x & 1u);
      relevant |= std::uint64_t(1) << x;
      if(Z.side[x] != Z.side[ref]) target |= std::uint64_t(1) << x;
    }
    failures += (parity & relevant) != target;
    // The sides swapped (the reference moved to the other side): every such target is violated.
    failures += relevant != 0 && (parity & relevant) == (~target & relevant);
    odd_targets += static_cast<int>(std::bitset<64>(parity & relevant).count());
    even_targets += static_cast<int>(std::bitset<64>(~parity & relevant).count());
  }
  SMT_CHECK_EQ(failures, 0);
  SMT_CHECK(odd_targets > 0 && even_targets > 0);  // masks of zeros or of ones fail
  std::cout << label << ": optimum " << r.cost << " >= cycle bound " << B.bound << " (distance sum " << B.distance_sum << ", " << B.cycles
            << " cycles, " << B.cycles_used << " used, " << tight << " with T_Z at the optimum's perimeter), " << r.states_explored
            << " states" << std::endl;
  return 1;
}

// Tests 5-7: the bound of targets given as Surface_mesh, Polyhedron_3 and OpenMesh is the same;
// not applicable on a torus (target and genus-1 layout); a runner with two threads gives the
// serial values, weights and bound.
void check_cycle_bound_variants(const Soup& ts, const Surface_mesh& target, const Surface_mesh& layout) {
  SMT::Layout_embedding_options opt;
  opt.check_orientation = false;
  const auto lm = random_landmarks(num_vertices(target), num_vertices(layout), 808u);
  const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, lm, opt);
  const SL::Cycle_bound B = cycle_bound(M0, 2);
  SMT_CHECK(B.applicable && B.bound > B.distance_sum);  // a bound the cycles raise (the comparisons see the LP)
  auto same = [&](const SL::Cycle_bound& A, const std::string& label) {
    const bool equal = A.bound == B.bound && A.values == B.values && A.weights == B.weights && A.distance_sum == B.distance_sum &&
                       A.cycles == B.cycles && A.cycles_used == B.cycles_used && A.capped == B.capped && A.settled == B.settled;
    if(!equal) std::cout << label << ": bound " << A.bound << " differs from " << B.bound << std::endl;
    SMT_CHECK(equal);
  };
  same(cycle_bound(M0, 2, 2), "two threads");
  same(cycle_bound(M0, 2, 2), "two threads again");
  smt_test::Polyhedron poly = smt_test::to_cgal_mesh<smt_test::Polyhedron>(ts);
  CGAL::set_halfedgeds_items_id(poly);
  same(cycle_bound(SMT::make_layout_embedding(poly, layout, lm, opt), 2), "Polyhedron_3");
#ifdef SMT_HAS_OPENMESH
  same(cycle_bound(SMT::make_layout_embedding(smt_test::to_open_mesh(ts), layout, lm, opt), 2), "OpenMesh");
#else
  smt_test::skip("OpenMesh not available");
#endif
  // A torus: target of 12 x 8 quads split, layout the 3 x 3 torus (genus 1 both).
  Surface_mesh torus, torus_layout;
  smt_test::build_mesh(smt_test::torus_soup(12, 8), torus);
  smt_test::build_mesh(smt_test::torus_soup(3, 3), torus_layout);
  const SMT::Layout_embedding N0 =
      SMT::make_layout_embedding(torus, torus_layout, random_landmarks(num_vertices(torus), num_vertices(torus_layout), 9u), opt);
  SMT_CHECK(!SL::is_closed_sphere(N0.original_target()) && !SL::is_closed_sphere(N0.layout().mesh));
  SMT_CHECK(SL::is_closed_sphere(M0.original_target()) && SL::is_closed_sphere(M0.layout().mesh));
  const SL::Cycle_bound U = cycle_bound(N0, 2);
  SMT_CHECK(!U.applicable);
  SMT_CHECK_EQ(U.bound, 0.0);
  SMT_CHECK(U.values.empty() && U.cycles == 0);
  std::cout << "cycle bound " << B.bound << " (distance sum " << B.distance_sum << "): the same on 2 threads, Polyhedron_3 and OpenMesh"
            << std::endl;
}

} // namespace

int main() {
  check_greedy_start_order();
  check_tree_codes();
  check_queue_order();
  const std::string sphere = smt_test::cgal_mesh("sphere.off");
  if(sphere.empty()) {
    smt_test::skip("CGAL mesh sphere.off not found: branch-and-bound tests need it");
    return smt_test::summary();
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Soup ts = read_soup(sphere);
  const Surface_mesh target = to_mesh(ts);
  SMT::Layout_embedding_options opt;
  opt.check_orientation = false;  // random landmarks: the layout geometry is unrelated

  // The separating-cycle bound (session 12): cycles, packing LP, cut masks, soundness against
  // proven optima, mesh types, torus, threads.
  {
    const auto c0 = std::chrono::steady_clock::now();
    const std::string layouts_dir = std::string(SMT_SOURCE_DIR) + "/../../benchmark/Surface_map_topology/layout/";
    const Surface_mesh ico = to_mesh(read_soup(layouts_dir + "icosahedron.off"));
    const Surface_mesh octa = to_mesh(read_soup(smt_test::test_data("layouts/octahedron.off")));
    const Surface_mesh cube = to_mesh(read_soup(smt_test::test_data("layouts/cube.off")));
    const Surface_mesh prism5 = to_mesh(prism_layout(5)), prism6 = to_mesh(prism_layout(6));
    check_separating_cycles({{"icosahedron", ico}, {"octahedron", octa}, {"cube", cube}, {"pentagonal prism", prism5}, {"hexagonal prism", prism6}},
                            target);
    check_packing_lp();
    check_cut_masks(SMT::make_layout_embedding(target, octa, random_landmarks(num_vertices(target), 6, 1u), opt));
    int proven = 0;
    for(unsigned seed = 0; seed < 3; ++seed) {
      for(const auto& named : {std::make_pair(std::string("octahedron"), &octa), std::make_pair(std::string("cube"), &cube)}) {
        const auto lm = random_landmarks(num_vertices(target), num_vertices(*named.second), 3100u + 17u * seed);
        proven += check_cycle_bound_soundness(SMT::make_layout_embedding(target, *named.second, lm, opt), 2,
                                              named.first + " on the sphere, seed " + std::to_string(seed));
      }
    }
    for(unsigned seed = 0; seed < 2; ++seed) {
      const auto lm = random_landmarks(num_vertices(target), 10, 3300u + 17u * seed);
      proven += check_cycle_bound_soundness(SMT::make_layout_embedding(target, prism5, lm, opt), 4,
                                            "pentagonal prism on the sphere, seed " + std::to_string(seed));
    }
    SMT_CHECK_EQ(proven, 8);  // by work: no time limit is reached
    check_cycle_bound_variants(ts, target, ico);
    std::cout << "separating-cycle bound tests: " << std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count() << " s"
              << std::endl;
  }

  // Tetrahedron: 6 edges, 720 insertion orders; exhaustive bound soundness at every prefix.
  const Soup tet = read_soup(smt_test::test_data("layouts/tetrahedron.off"));
  const Surface_mesh tet_mesh = to_mesh(tet);
  for(unsigned seed = 0; seed < 4; ++seed) {
    const auto lm = random_landmarks(num_vertices(target), 4, 31u + 7u * seed);
    const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, tet_mesh, lm, opt);
    check_instance(M0, "tetrahedron seed " + std::to_string(seed), true, true);
    // The tree's storage in both path models; the sound model never splits a split edge. The
    // thesis model's paths do so on seed 1 (15 of its states, session 11), not
    // on seed 0: seed 1 exercises stored nodes that name edges made by earlier splits.
    if(seed == 0) {
      SMT_CHECK_EQ(check_tree_storage(M0, SMT::Path_model::original_midpoints), 0L);
      check_tree_storage(M0, SMT::Path_model::refined_midpoints);
    }
    if(seed == 1) {
      const long resplit = check_tree_storage(M0, SMT::Path_model::refined_midpoints);
      SMT_CHECK(resplit > 0);
      std::cout << "tree storage, thesis model, tetrahedron seed 1: " << resplit << " states split an edge of an earlier split" << std::endl;
    }
  }
  // Random 7- and 8-edge layouts.
  for(unsigned seed = 0; seed < 4; ++seed) {
    const int extra = seed < 2 ? 1 : 2;
    const Soup ls = random_layout(extra, 100u + seed);
    const Surface_mesh lmesh = to_mesh(ls);
    SMT_CHECK_EQ(static_cast<int>(num_edges(lmesh)), 6 + extra);
    const auto lm = random_landmarks(num_vertices(target), num_vertices(lmesh), 500u + 13u * seed);
    const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, lmesh, lm, opt);
    check_instance(M0, "random layout " + std::to_string(6 + extra) + " edges seed " + std::to_string(seed), extra == 1, true);
  }

  // Memory guard and time limit on the cube (12 edges: no brute force).
  {
    const Soup cube = read_soup(smt_test::test_data("layouts/cube.off"));
    const Surface_mesh cube_mesh = to_mesh(cube);
    const auto lm = random_landmarks(num_vertices(target), 8, 4242u);
    const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, cube_mesh, lm, opt);
    SMT::Branch_and_bound_settings s = exact_settings();
    s.memory_limit_mb = 1e-3;
    const SMT::Branch_and_bound_result r = SMT::branch_and_bound_embedding(M0, s);
    SMT_CHECK_EQ(r.status, std::string("memory_limit"));
    SMT_CHECK(r.message.find("memory limit of 0.001 MB reached") != std::string::npos);
    SMT_CHECK(r.message.find("memory_limit_mb") != std::string::npos);  // says what to raise
    SMT_CHECK(!r.proven);
    // Searches that cannot finish in time (all pruning off) stop within 10% of the limit
    // (plus 50 ms for the machine's load), measured outside the call; with and without the
    // greedy initialization, on 1 and 2 threads.
    for(int variant = 0; variant < 3; ++variant) {
      SMT::Branch_and_bound_settings t = exact_settings();
      t.use_hashing = t.use_delayed_insertions = t.use_candidate_path_bounds = false;
      t.time_limit = variant == 0 ? 0.5 : 0.8;
      t.greedy_initialization = variant > 0;
      t.threads = variant == 2 ? 2 : 1;
      const auto c0 = std::chrono::steady_clock::now();
      const SMT::Branch_and_bound_result q = SMT::branch_and_bound_embedding(M0, t);
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
      SMT_CHECK_EQ(q.status, std::string("time_limit"));
      SMT_CHECK_LE(elapsed, 1.1 * t.time_limit + 0.05);
      SMT_CHECK_LE(q.time_s, elapsed);
      SMT_CHECK(!q.proven);
    }
    // Issue 7 guarantee: with greedy initialization the cost is never above a greedy method
    // that completed, and the methods that did not are counted. The search starts at once and
    // stops after one state; with `finish_greedy` every method then runs to its end (none can
    // be left out), without it the ones cut short are reported as incomplete.
    for(const bool finish : {true, false}) {
      SMT::Branch_and_bound_settings g;
      g.time_limit = 30;
      g.greedy_time_fraction = 0.0;
      g.max_states = 1;
      g.finish_greedy = finish;
      const SMT::Branch_and_bound_result q = SMT::branch_and_bound_embedding(M0, g);
      double best = std::numeric_limits<double>::infinity();
      std::size_t incomplete = 0;
      for(const auto& run : q.greedy) {
        if(run.success) best = std::min(best, run.cost);
        if(!run.completed) ++incomplete;
        SMT_CHECK(!run.success || run.completed);
      }
      SMT_CHECK_EQ(q.greedy.size(), g.greedy_methods.size());
      SMT_CHECK_EQ(q.best_greedy_cost, best);
      SMT_CHECK_EQ(q.greedy_incomplete, incomplete);
      SMT_CHECK_LE(q.cost, q.best_greedy_cost);
      SMT_CHECK(q.status != "time_limit");  // the search ended early: `finish_greedy` applies
      if(finish) {
        SMT_CHECK_EQ(q.greedy_incomplete, std::size_t(0));
        SMT_CHECK(std::isfinite(q.best_greedy_cost));
        // The same greedy results as the methods run alone.
        for(const auto& run : q.greedy) {
          const SMT::Greedy_result alone = SMT::greedy_embedding(M0, run.method);
          SMT_CHECK_EQ(run.success, alone.success);
          if(run.success && alone.success) SMT_CHECK_EQ(run.cost, alone.cost);
        }
      }
    }
    // Neighbourhoods of the cube: 12 edges, 6 faces (4 edges), 8 stars (3), 12 pairs of faces at
    // an edge (7), 12 pairs of stars at an edge (5).
    {
      std::vector<int> level;
      const auto sets = SMT::internal::layout::lns_neighbourhoods(M0.layout(), 9, level);
      std::vector<int> count(3, 0), size7(3, 0);
      for(std::size_t i = 0; i < sets.size(); ++i) {
        ++count[level[i]];
        if(sets[i].size() == 7) ++size7[level[i]];
        SMT_CHECK(std::is_sorted(sets[i].begin(), sets[i].end()));
      }
      SMT_CHECK(count == std::vector<int>({12, 26, 12}));
      SMT_CHECK_EQ(size7[1], 12);
      SMT_CHECK_EQ(SMT::internal::layout::lns_neighbourhoods(M0.layout(), 4, level).size(), std::size_t(12 + 6 + 8));
    }
    // The neighbourhood search (thesis model, default) after the greedy initialization, 40 states:
    // never above the best greedy result (it starts from it and only accepts improvements), and
    // the same on Polyhedron_3 and OpenMesh targets.
    {
      SMT::Branch_and_bound_settings g;
      g.max_states = 40;
      g.time_limit = 60;
      g.neighbourhood_search = false;
      const SMT::Branch_and_bound_result off = SMT::branch_and_bound_embedding(M0, g);
      g.neighbourhood_search = g.neighbourhood_from_root = true;
      const SMT::Branch_and_bound_result on = SMT::branch_and_bound_embedding(M0, g);
      SMT_CHECK(on.found && off.found && on.cost < on.best_greedy_cost);
      SMT_CHECK(on.neighbourhood_improvements > 0);
      SMT_CHECK(validate_embedding(on.embedding).valid && validate_embedding(on.embedding).complete);
      std::cout << "cube, greedy initialization, 40 states: " << off.cost << " without, " << on.cost << " with the neighbourhood search ("
                << on.neighbourhood_improvements << " improvements, " << on.neighbourhood_searches << " searches)" << std::endl;
      // The compacted base (thesis model): an embedding whose refinement holds the vertices of a
      // replaced path, on a fresh copy refined only for its paths: the same paths at the same
      // positions and cost, fewer vertices, valid; compacting again changes nothing.
      {
        SMT::Layout_embedding N = on.embedding;
        const int e = N.insertion_sequence().back();
        N.remove_path(e);
        SMT::Embedding_path_search search(SMT::Path_model::refined_midpoints);
        const SMT::Traced_path p = search.find(N, e);
        SMT_CHECK(p.found);
        N.insert_path(e, p.nodes);
        SMT::Layout_embedding C, D;
        SMT_CHECK(SMT::internal::layout::lns_compact(N, C));
        SMT_CHECK(C.same_embedding(N));
        SMT_CHECK_NEAR(C.cost(), N.cost(), 1e-12 * N.cost());
        SMT_CHECK(C.insertion_sequence() == N.insertion_sequence());
        SMT_CHECK(validate_embedding(C).valid && validate_embedding(C).complete);
        SMT_CHECK_LE(C.mesh().number_of_vertices(), N.mesh().number_of_vertices());
        // A refined vertex on no path that is no parent of a later split is left out: none in
        // the copy, and if `N` has one the copy is smaller.
        auto orphans = [](const SMT::Layout_embedding& X) {
          const auto& m = X.mesh();
          const int n0 = m.original_vertices;
          std::vector<char> parent(m.number_of_vertices(), 0);
          for(int v = n0; v < m.number_of_vertices(); ++v) parent[m.parent_a[v - n0]] = parent[m.parent_b[v - n0]] = 1;
          int n = 0;
          for(int v = n0; v < m.number_of_vertices(); ++v)
            if(!parent[v] && X.path_through_vertex(v) < 0 && X.landmark_of_vertex(v) < 0) ++n;
          return n;
        };
        SMT_CHECK_EQ(orphans(C), 0);
        if(orphans(N) > 0) SMT_CHECK(C.mesh().number_of_vertices() < N.mesh().number_of_vertices());
        std::cout << "compacted base: " << N.mesh().number_of_vertices() << " -> " << C.mesh().number_of_vertices() << " vertices ("
                  << orphans(N) << " unused leaves)" << std::endl;
        SMT_CHECK(SMT::internal::layout::lns_compact(C, D));
        SMT_CHECK_EQ(D.mesh().number_of_vertices(), C.mesh().number_of_vertices());
        SMT_CHECK(D.same_embedding(C));
        // The search's own compaction (every base: threshold 0): the base offered is `N`, the base
        // kept its compact copy, and a neighbourhood re-inserted on it gives a valid embedding.
        SMT::internal::layout::Neighbourhood_search lns(M0, SMT::Path_model::refined_midpoints, 0.0);
        lns.offer(N, search, [] { return false; });
        SMT_CHECK(lns.has_base() && lns.base().same_embedding(N));
        SMT_CHECK_EQ(lns.base().mesh().number_of_vertices(), C.mesh().number_of_vertices());
        SMT_CHECK(lns.base().mesh().number_of_vertices() < N.mesh().number_of_vertices());  // compacted
        // Every neighbourhood on the compacted base: the improvements are valid and cheaper; one is
        // accepted, so a base holding a replaced path's vertices is compacted again.
        const std::vector<int> all = lns.next(std::numeric_limits<std::size_t>::max());
        SMT_CHECK(!all.empty());
        int improved = 0;
        SMT::Layout_embedding better;
        for(int i : all) {
          const SMT::internal::layout::Lns_outcome o = lns.try_neighbourhood(i, search, [] { return false; });
          if(!o.improved) continue;
          ++improved;
          SMT_CHECK(validate_embedding(o.M).valid && validate_embedding(o.M).complete);
          SMT_CHECK(o.M.cost() < lns.base().cost());
          if(improved == 1) better = o.M;
        }
        SMT_CHECK(improved > 0);
        if(improved > 0) {
          SMT_CHECK(lns.accept(better));
          SMT_CHECK(lns.base().same_embedding(better));
          SMT_CHECK_LE(lns.base().mesh().number_of_vertices(), better.mesh().number_of_vertices());
        }
        std::cout << "neighbourhood search on a compacted base: " << improved << " of " << all.size() << " neighbourhoods improve it" << std::endl;
        // `kick()` itself (session 10): a kick stopped inside counts as made and leaves the base as
        // it is; kicks that run keep the base valid and `best()` the cheapest base seen, and some
        // of them move the base (a kick rebuilding its start is not taken, so this can fail).
        {
          SMT::internal::layout::Neighbourhood_search ils(M0, SMT::Path_model::refined_midpoints);
          ils.enable_kicks(1);
          ils.offer(N, search, [] { return false; });
          SMT_CHECK(ils.has_base());
          const SMT::Layout_embedding first = ils.base();
          int calls = 0;
          SMT_CHECK(ils.kick(search, [&calls] { return ++calls > 1; }));  // stopped before its first search
          SMT_CHECK_EQ(ils.kicks(), std::size_t(1));
          SMT_CHECK(ils.base().same_embedding(first));
          int moved = 0;
          for(int k = 0; k < 16; ++k) {
            const SMT::Layout_embedding previous = ils.base();
            SMT_CHECK(ils.kick(search, [] { return false; }));
            moved += !ils.base().same_embedding(previous);
            SMT_CHECK(validate_embedding(ils.base()).valid && validate_embedding(ils.base()).complete);
            SMT_CHECK_LE(ils.best().cost(), ils.base().cost());
            SMT_CHECK_LE(ils.best().cost(), first.cost());
          }
          SMT_CHECK_EQ(ils.kicks(), std::size_t(17));
          SMT_CHECK(moved > 0);
          std::cout << "kicks on the cube: " << moved << " of 16 moved the base, best " << ils.best().cost() << " (start " << first.cost() << ")" << std::endl;
        }
      }
      auto same = [&](const SMT::Layout_embedding& N) {
        const SMT::Branch_and_bound_result q = SMT::branch_and_bound_embedding(N, g);
        SMT_CHECK_EQ(q.cost, on.cost);
        SMT_CHECK_EQ(q.neighbourhood_improvements, on.neighbourhood_improvements);
        SMT_CHECK(q.insertion_sequence == on.insertion_sequence);
      };
      // Two runs of the neighbourhood search (1 and 2 threads) are the same run.
      auto same_neighbourhood_run = [](const SMT::Branch_and_bound_result& a, const SMT::Branch_and_bound_result& b) {
        SMT_CHECK_EQ(a.cost, b.cost);
        SMT_CHECK(a.insertion_sequence == b.insertion_sequence);
        SMT_CHECK_EQ(a.states_explored, b.states_explored);
        SMT_CHECK_EQ(a.neighbourhood_start_states, b.neighbourhood_start_states);
        SMT_CHECK_EQ(a.neighbourhood_searches, b.neighbourhood_searches);
        SMT_CHECK_EQ(a.neighbourhood_improvements, b.neighbourhood_improvements);
        SMT_CHECK_EQ(a.neighbourhood_kicks, b.neighbourhood_kicks);
      };
      // The default schedule's trigger (session 9) where the bound stalls: with the stall rule at
      // 10 expansions (the queue rule off) the neighbourhood search starts once the global bound
      // has not risen for 10 expansions; before that the incumbents are those of the run without
      // it; afterwards it keeps or improves the incumbent it started from; valid; the same on 1
      // and 2 threads.
      {
        SMT::Branch_and_bound_settings t = g;
        t.neighbourhood_from_root = false;
        t.neighbourhood_trigger_queue = std::numeric_limits<std::size_t>::max();
        t.neighbourhood_stall_states = 10;
        t.threads = 1;
        const SMT::Branch_and_bound_result fired = SMT::branch_and_bound_embedding(M0, t);
        SMT_CHECK(fired.neighbourhood_started && fired.neighbourhood_start_states >= 10);
        SMT_CHECK(fired.neighbourhood_searches > 0 && fired.neighbourhoods_tried > 0);
        SMT_CHECK(validate_embedding(fired.embedding).valid && validate_embedding(fired.embedding).complete);
        SMT_CHECK_EQ(fired.neighbourhood_rejected, std::size_t(0));
        double at_start = std::numeric_limits<double>::infinity();
        std::vector<std::pair<double, std::string>> before, before_off;
        for(const auto& ev : fired.upper_bound_events)
          if(ev.states < fired.neighbourhood_start_states) { before.push_back({ev.value, ev.source}); at_start = ev.value; }
        for(const auto& ev : off.upper_bound_events)
          if(ev.states < fired.neighbourhood_start_states) before_off.push_back({ev.value, ev.source});
        SMT_CHECK(before == before_off);
        // It improves this cube's incumbent (3 times in session 10), never before it started.
        SMT_CHECK(fired.neighbourhood_improvements > 0);
        SMT_CHECK(fired.cost < at_start);
        for(const auto& ev : fired.upper_bound_events)
          if(ev.source == "bnb-neighbourhood") SMT_CHECK(ev.states >= fired.neighbourhood_start_states);
        SMT_CHECK_EQ(events_of(fired, "bnb-neighbourhood"), fired.neighbourhood_improvements);
        t.threads = 2;
        same_neighbourhood_run(SMT::branch_and_bound_embedding(M0, t), fired);
        std::cout << "cube, trigger by a stalled bound: started after " << fired.neighbourhood_start_states << " expansions at " << at_start
                  << ", " << fired.neighbourhood_improvements << " improvements, cost " << fired.cost << " (without: " << off.cost << ")"
                  << std::endl;
      }
      // The queue rule (the one that started it on the six icosahedra, session 9): with a queue
      // threshold of 0 it starts after exactly `neighbourhood_trigger_states` expansions; with a
      // threshold above the run's peak queue (and the stall rule off) it never starts, and the run
      // is the one without the neighbourhood search.
      {
        SMT::Branch_and_bound_settings t = g;
        t.neighbourhood_from_root = false;
        t.neighbourhood_stall_states = 0;
        t.neighbourhood_trigger_states = 5;
        t.neighbourhood_trigger_queue = 0;
        t.threads = 1;
        const SMT::Branch_and_bound_result early = SMT::branch_and_bound_embedding(M0, t);
        SMT_CHECK(early.neighbourhood_started);
        SMT_CHECK_EQ(early.neighbourhood_start_states, std::size_t(5));
        t.neighbourhood_trigger_queue = off.peak_queue + 1;
        const SMT::Branch_and_bound_result never = SMT::branch_and_bound_embedding(M0, t);
        SMT_CHECK(!never.neighbourhood_started && never.neighbourhood_searches == 0);
        check_same_run(never, off, "cube [queue rule above the peak queue]");
      }
      // Kicks out of the neighbourhood search's local optima (session 10, iterated local search):
      // with a large share of searches the search without kicks ends at a local optimum of
      // its neighbourhoods; with them it goes on from kicked bases. Valid, strictly cheaper here
      // (so the check can fail), the same on 1 and 2 threads; another seed is valid too; in the
      // sound model (no kicks there) the run is the one without them. The kick sets: the wheel of
      // a cube vertex holds the 9 edges of its 3 faces, two rings all 12; the compacted copy
      // without some paths keeps the others at their lengths.
      {
        SMT::Branch_and_bound_settings k = g;
        k.max_states = 100;
        k.neighbourhood_share = 20.0;  // enough for the search without kicks to reach its local optimum
        k.threads = 1;
        const SMT::Branch_and_bound_result plain = SMT::branch_and_bound_embedding(M0, k);
        SMT_CHECK_EQ(plain.neighbourhood_kicks, std::size_t(0));
        k.neighbourhood_kicks = true;
        const SMT::Branch_and_bound_result kicked = SMT::branch_and_bound_embedding(M0, k);
        SMT_CHECK(kicked.found && kicked.neighbourhood_kicks > 0);
        SMT_CHECK(validate_embedding(kicked.embedding).valid && validate_embedding(kicked.embedding).complete);
        SMT_CHECK_EQ(kicked.neighbourhood_rejected, std::size_t(0));
        SMT_CHECK(kicked.cost < plain.cost);
        SMT_CHECK_EQ(events_of(kicked, "bnb-neighbourhood"), kicked.neighbourhood_improvements);
        k.threads = 2;
        same_neighbourhood_run(SMT::branch_and_bound_embedding(M0, k), kicked);
        {
          SMT::Branch_and_bound_settings k2 = k;
          k2.neighbourhood_kick_seed = 2;
          const SMT::Branch_and_bound_result other = SMT::branch_and_bound_embedding(M0, k2);
          SMT_CHECK(other.found && other.neighbourhood_kicks > 0);
          SMT_CHECK(validate_embedding(other.embedding).valid && validate_embedding(other.embedding).complete);
          k2 = k;
          k2.neighbourhood_path_model = SMT::Path_model::original_midpoints;
          k2.neighbourhood_kicks = false;
          const SMT::Branch_and_bound_result sound_plain = SMT::branch_and_bound_embedding(M0, k2);
          k2.neighbourhood_kicks = true;
          const SMT::Branch_and_bound_result sound_kicked = SMT::branch_and_bound_embedding(M0, k2);
          SMT_CHECK_EQ(sound_kicked.neighbourhood_kicks, std::size_t(0));
          check_same_run(sound_kicked, sound_plain, "cube [kicks in the sound model]");
        }
        for(const int rings : {1, 2}) {
          const std::vector<std::vector<int>> wheels = SMT::internal::layout::lns_wheels(M0, rings);
          SMT_CHECK_EQ(wheels.size(), std::size_t(8));
          for(const auto& w : wheels) SMT_CHECK_EQ(w.size(), std::size_t(rings == 1 ? 9 : 12));
        }
        {
          const SMT::Layout_embedding& K = kicked.embedding;
          const std::vector<int> drop{K.insertion_sequence().front(), K.insertion_sequence().back()};
          SMT::Layout_embedding C;
          SMT_CHECK(SMT::internal::layout::lns_compact(K, C, drop));
          SMT_CHECK_EQ(C.number_of_embedded_edges(), K.number_of_embedded_edges() - 2);
          for(int e = 0; e < K.number_of_layout_edges(); ++e) {
            const bool dropped = e == drop[0] || e == drop[1];
            SMT_CHECK_EQ(C.is_embedded(e), !dropped);
            if(!dropped) SMT_CHECK(C.same_path(K, e) && C.path_length(e) == K.path_length(e));
          }
          SMT_CHECK(C.mesh().number_of_vertices() <= K.mesh().number_of_vertices());
        }
        std::cout << "cube, kicks (share 20, 100 states): " << kicked.cost << " after " << kicked.neighbourhood_kicks << " kicks, "
                  << plain.cost << " without (" << kicked.neighbourhood_searches << " / " << plain.neighbourhood_searches << " searches)"
                  << std::endl;
      }
      smt_test::Polyhedron poly = smt_test::to_cgal_mesh<smt_test::Polyhedron>(ts);
      CGAL::set_halfedgeds_items_id(poly);
      same(SMT::make_layout_embedding(poly, cube_mesh, lm, opt));
#ifdef SMT_HAS_OPENMESH
      same(SMT::make_layout_embedding(smt_test::to_open_mesh(ts), cube_mesh, lm, opt));
#else
      smt_test::skip("OpenMesh not available");
#endif
    }
    // Progress output goes to the given stream and can be silenced.
    std::ostringstream out;
    SMT::Branch_and_bound_settings p = exact_settings();
    p.progress = true;
    p.progress_stream = &out;
    p.progress_interval_s = 0;
    const SMT::Branch_and_bound_result pr = SMT::branch_and_bound_embedding(M0, p);
    SMT_CHECK(out.str().find("UB") != std::string::npos && out.str().find("queue") != std::string::npos);
    SMT_CHECK(pr.found && pr.proven);
    SMT_CHECK(validate_embedding(pr.embedding).valid);
  }
  check_kicked_incumbent(target, opt);
  // The monotonicity check fails for the thesis model on these instances (it can fail), and
  // the slack used for that model covers the measured overshoot.
  SMT_CHECK(refined_decreases > 0);
  SMT_CHECK(max_required_slack < refined_slack);
  SMT_CHECK(capped_checks > 0);
  SMT_CHECK(reference_capped > 0);    // the capped searches and the goal test
  SMT_CHECK(total_closed_goals > 0);  // are exercised by the configurations above
  SMT_CHECK(cache_comparisons > 0 && total_dropped_caches > 0 && total_recomputed > 0);
  std::cout << cache_comparisons << " runs with cache cap 0 identical to the uncapped ones: " << total_dropped_caches
            << " caches dropped, " << total_recomputed << " candidate paths traced again" << std::endl;
  SMT_CHECK(total_improvements > 0);  // the improvement of incumbents is exercised
  SMT_CHECK(lns_tried > 0 && lns_sound_checks > 0);
  SMT_CHECK(lns_improvements[0] > 0 && lns_improvements[1] > 0);  // both models improve some incumbent
  std::cout << "neighbourhood search: " << lns_tried << " neighbourhoods tried, " << lns_improvements[0] << " (sound model) and "
            << lns_improvements[1] << " (thesis model) incumbents improved" << std::endl;
  // The Lagrangian bound: never above the cheapest completion at any prefix; the same values
  // without the subtraction of the prices are above it at some prefixes (the check can fail);
  // the ascent raises the bound above the candidate bound somewhere.
  SMT_CHECK(lagrangian_checks > 0 && lagrangian_violations == 0);
  SMT_CHECK(unsubtracted_above > 0);
  SMT_CHECK(lagrangian_tighter > 0 && root_lagrangian_runs > 0);
  SMT_CHECK(released_trees > 0);  // exhausted searches with more than the root, all released
  SMT_CHECK(state_lagrangian_runs > 0);
  SMT_CHECK(penalty_checks > 0 && penalty_detours > 0);
  std::cout << "Lagrangian bound: " << lagrangian_checks << " prefix checks on " << lagrangian_prefixes << " instances, " << lagrangian_violations
            << " above the best completion; without subtracting the prices " << unsubtracted_above << " of " << unsubtracted_checks
            << " above it; ascent above the candidate bound at " << lagrangian_tighter << " prefixes, at the root of " << root_lagrangian_tighter
            << " instances; bnb root bound raised in " << root_lagrangian_raised << " of " << root_lagrangian_runs << " runs; " << penalty_checks
            << " penalty search checks (" << penalty_detours << " detours); state Lagrangian at " << state_lagrangian_runs
            << " popped states, " << state_lagrangian_pruned << " pruned by it" << std::endl;
  std::cout << capped_checks << " capped/table search comparisons; " << reference_capped << " capped searches in the full configuration; "
            << total_closed_goals << " brute-force searches failed at the goal test" << std::endl;
  std::cout << "thesis model: " << refined_violations << " prefix bounds above the best completion, " << refined_decreases << " of "
            << refined_checks << " children below their parent; slack needed " << max_required_slack << std::endl;
  std::cout << total_improvements << " incumbents improved by reordered replays" << std::endl;
  std::cout << instances << " instances; bnb total " << total_bnb_s << " s; children with a fresh bound below the parent's: "
            << total_bound_decreases << "; total "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s" << std::endl;
  // The separating-cycle bound against optima no bound produced: the comparisons see a raised
  // bound and stopped searches (else they could not fail).
  SMT_CHECK(cycle_below_checks > 0 && cycle_below_raised > 0 && cycle_below_capped > 0);
  std::cout << "separating-cycle bound below " << cycle_below_checks << " independent optima (" << cycle_below_raised
            << " raised above the distances, " << cycle_below_capped << " cycles stopped at 200 states)" << std::endl;
  return smt_test::summary();
}
