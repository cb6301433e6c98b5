// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the face-capacity (crossing) Lagrangian relaxation of the branch-and-bound bound
// (issue 7): segment classification in a triangle against exact integer geometry, face
// penalties of the path search (none: identical searches; positive: costs add up), soundness of
// LB(mu) at every prefix of a brute-force enumeration (and violations without the subtracted
// prices, so the check can fail), branch-and-bound optimum with the relaxation equal to the
// brute-force minimum, and equal bounds on Surface_mesh, Polyhedron_3 and OpenMesh targets.
#include "smt_meshes.h"  // mesh types: Surface_mesh, Polyhedron, Open_mesh
#include "smt_soup.h"
#include "smt_insertion_orders.h"
#include "smt_random_landmarks.h"

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/branch_and_bound.h>
#include <CGAL/Surface_map_topology/internal/layout/Crossing_relaxation.h>
#include <CGAL/Surface_map_topology/internal/layout/Rotation_bound.h>
#include <CGAL/Surface_map_topology/shortest_paths.h>

#include <smt_test.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace SMT = CGAL::Surface_map_topology;
namespace SL = CGAL::Surface_map_topology::internal::layout;
using smt_test::Polyhedron;
using smt_test::Soup;
using smt_test::Surface_mesh;
using smt_test::read_soup;
using smt_test::to_cgal_mesh;

namespace {

// Every pair of the 6 arcs of the search graph inside one triangle (3 corner-to-opposite-
// midpoint, 3 midpoint-to-midpoint) against an exact integer segment intersection test on the
// triangle (0,0), (4,0), (0,4) (midpoints on even coordinates).
void test_triangle_classification() {
  const SL::Halfedge_mesh m = SL::build_halfedge_mesh(3, {{0, 1, 2}}, "triangle");
  const std::array<std::array<long, 2>, 3> P{{{{0, 0}}, {{4, 0}}, {{0, 4}}}};
  auto coords = [&](int node) -> std::array<long, 2> {
    if(!SMT::Path_node::is_midpoint(node)) return P[node];
    const int e = SMT::Path_node::edge_of(node);
    const int a = m.to[2 * e], b = m.to[2 * e + 1];
    return {{(P[a][0] + P[b][0]) / 2, (P[a][1] + P[b][1]) / 2}};
  };
  auto orient = [](const std::array<long, 2>& a, const std::array<long, 2>& b, const std::array<long, 2>& c) {
    const long d = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    return (d > 0) - (d < 0);
  };
  std::vector<std::pair<int, int>> segs;
  int h = m.face_he[0];
  for(int k = 0; k < 3; ++k, h = m.next[h]) {
    const int g = m.next[h];
    segs.push_back({m.from(h), SMT::Path_node::midpoint(SL::Halfedge_mesh::edge(g))});                        // corner to opposite midpoint
    segs.push_back({SMT::Path_node::midpoint(SL::Halfedge_mesh::edge(h)), SMT::Path_node::midpoint(SL::Halfedge_mesh::edge(g))});  // midline
  }
  int crossing = 0, shared = 0;
  for(std::size_t i = 0; i < segs.size(); ++i)
    for(std::size_t j = i + 1; j < segs.size(); ++j) {
      const auto r = SL::segment_relation(m, 0, segs[i].first, segs[i].second, segs[j].first, segs[j].second);
      const auto a = coords(segs[i].first), b = coords(segs[i].second), c = coords(segs[j].first), d = coords(segs[j].second);
      const bool share = segs[i].first == segs[j].first || segs[i].first == segs[j].second || segs[i].second == segs[j].first ||
                         segs[i].second == segs[j].second;
      const bool proper = orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0;
      SMT_CHECK(r == (share ? SL::Segment_relation::shared_node : proper ? SL::Segment_relation::crossing : SL::Segment_relation::disjoint));
      // Two arcs of one triangle always touch or cross: the face capacity covers every pair.
      SMT_CHECK(share || proper);
      crossing += r == SL::Segment_relation::crossing;
      shared += r == SL::Segment_relation::shared_node;
    }
  SMT_CHECK_EQ(crossing, 6);  // the 3 median pairs, and each median with the midline it cuts
  SMT_CHECK_EQ(shared, 9);
}

// The cyclic assignment of the rotation bound against enumeration of all slot choices
// (distinct, cyclically increasing from the first item's slot) on random cost matrices.
void test_cyclic_assignment() {
  const double inf = std::numeric_limits<double>::infinity();
  std::mt19937 rng(7);
  int compared = 0;
  for(int trial = 0; trial < 300; ++trial) {
    const int m = 1 + static_cast<int>(rng() % 4), S = 1 + static_cast<int>(rng() % 6);
    std::vector<std::vector<double>> c(m, std::vector<double>(S));
    for(auto& row : c)
      for(double& x : row) x = rng() % 5 == 0 ? inf : static_cast<double>(rng() % 100);
    double best = inf;
    std::vector<int> slot(m, 0);
    while(true) {
      // Cyclically increasing: the offsets from the first slot strictly increase.
      bool ok = true;
      for(int i = 1; i < m && ok; ++i) ok = (slot[i] - slot[0] + S) % S > (slot[i - 1] - slot[0] + S) % S;
      if(ok) {
        double sum = 0;
        for(int i = 0; i < m; ++i) sum += c[i][slot[i]];
        best = std::min(best, sum);
      }
      int i = 0;
      while(i < m && ++slot[i] == S) slot[i++] = 0;
      if(i == m) break;
    }
    SMT_CHECK_EQ(SL::cheapest_cyclic_assignment(c), best);
    compared += best < inf;
  }
  SMT_CHECK(compared > 50);
}

// Face penalties: none (null, or after a reset) gives bit-identical searches; zero prices give
// the same paths; positive prices give graph costs at least the unpenalized ones, and each
// returned path costs its length plus the prices of the faces it runs through.
long penalty_checks = 0;
void check_penalties(const SMT::Layout_embedding& M, const std::shared_ptr<const SMT::Landmark_distances>& table) {
  SMT::Embedding_path_search plain(SMT::Path_model::original_midpoints), priced(SMT::Path_model::original_midpoints);
  plain.set_landmark_distances(table);
  priced.set_landmark_distances(table);
  const int nf = M.mesh().number_of_faces();
  std::vector<double> zero(nf, 0.0), mu(nf);
  for(int f = 0; f < nf; ++f) mu[f] = 1e-3 * ((f * 7919) % 13);
  for(int e = 0; e < M.number_of_layout_edges(); ++e) {
    if(M.is_embedded(e)) continue;
    const SMT::Traced_path ref = plain.find(M, e);
    priced.set_face_penalties(&zero);
    const SMT::Traced_path z = priced.find(M, e);
    priced.set_face_penalties(&mu);
    const SMT::Traced_path p = priced.find(M, e);
    priced.set_face_penalties(nullptr);
    const SMT::Traced_path back = priced.find(M, e);
    SMT_CHECK(back.found == ref.found && back.nodes == ref.nodes && back.cost == ref.cost && back.graph_cost == ref.graph_cost);
    SMT_CHECK(z.nodes == ref.nodes);
    if(!ref.found) continue;
    SMT_CHECK_NEAR(z.cost, ref.cost, 1e-12 * ref.cost);
    SMT_CHECK(p.graph_cost >= ref.graph_cost * (1 - 1e-12));
    if(p.found) {
      double priced_cost = p.length;
      for(const SL::Face_segment& s : SL::face_segments(M, p.nodes)) priced_cost += mu[s.face];
      SMT_CHECK_NEAR(p.cost, priced_cost, 1e-9 * priced_cost);
    }
    ++penalty_checks;
  }
}

// Brute force over all insertion orders (prefixes shared) with the branch-and-bound's path
// search; at every prefix with a completion, the relaxation's bound LB(mu) must not exceed the
// cheapest completion below it. The same prices without the subtracted sum (c(M) + sum of
// penalized distances) are not a bound: counted, and required to fail somewhere.
struct Brute_force {
  SMT::Embedding_path_search search{SMT::Path_model::original_midpoints};
  std::vector<SMT::Embedding_path_search> relax{1, SMT::Embedding_path_search(SMT::Path_model::original_midpoints)};
  double best = std::numeric_limits<double>::infinity();
  long leaves = 0, checks = 0, violations = 0, unsubtracted_violations = 0, raised = 0, over_candidates = 0;
  long rotation_violations = 0, rotation_raised = 0, mirrored_violations = 0, disk_raised = 0, state_raised = 0;
  long ascent_checks = 0, ascent_violations = 0, ascent_raised = 0, ascent_unsubtracted = 0;
  long rotation_calls = 0;  // every 8th prefix also checks the shared `Rotation_frame` (cheap)
  std::unique_ptr<SL::Disk_rotation_table> disk;

  void run(const SMT::Layout_embedding& M0) {
    best = smt_test::cheapest_completion(M0, search, leaves, [&](const SMT::Layout_embedding& M, double sub) { check(M, sub); });
  }
  void check(const SMT::Layout_embedding& M, double sub) {
    // Polyak target: the cheapest completion itself (the strongest steps toward it).
    const SL::Crossing_bound cb = SL::Crossing_relaxation(8).run(M, sub, relax);
    ++checks;
    if(cb.bound > sub * (1 + 1e-10)) ++violations;
    if(cb.bound > cb.zero_price_bound * (1 + 1e-12)) ++raised;
    if(cb.bound < cb.zero_price_bound * (1 - 1e-12)) ++over_candidates;  // the best is at least LB(0)
    std::vector<double> mu(M.mesh().number_of_faces(), 0.0);
    for(const auto& fp : cb.prices) mu[fp.first] = fp.second;
    relax[0].set_face_penalties(&mu);
    double unsubtracted = M.cost();
    for(int e = 0; e < M.number_of_layout_edges(); ++e)
      if(!M.is_embedded(e)) unsubtracted += relax[0].find(M, e).graph_cost;
    relax[0].set_face_penalties(nullptr);
    if(unsubtracted > sub * (1 + 1e-10)) ++unsubtracted_violations;
    check_rotation(M, sub);
  }
  // The rotation bound never exceeds the cheapest completion; the same computation with each
  // landmark's rotation reversed (a wrong order) does at some prefixes: the order matters.
  void check_rotation(const SMT::Layout_embedding& M, double sub) {
    const SL::Rotation_bound rb = SL::rotation_bound(M, relax);
    if(rb.bound > sub * (1 + 1e-10)) ++rotation_violations;
    if(rb.bound > rb.candidate_bound * (1 + 1e-12)) ++rotation_raised;
    // With disks of up to 3 rings (first exits instead of first steps): at least as high.
    const SL::Rotation_bound rd = SL::rotation_bound(M, relax, SL::Rotation_runner(), 3);
    if(rd.bound > sub * (1 + 1e-10)) ++rotation_violations;
    if(rd.bound < rb.bound) ++rotation_violations;
    if(rd.bound > rb.bound * (1 + 1e-12)) ++disk_raised;
    // One `Rotation_frame` shared by the bound and the ascent (as at the root of the search)
    // gives the same numbers as the tasks and disks each builds for itself.
    const bool check_frame = rotation_calls++ % 8 == 0;
    const SL::Rotation_frame F = check_frame ? SL::rotation_frame(M, 3) : SL::Rotation_frame();
    if(check_frame) {
      const SL::Rotation_bound rf = SL::rotation_bound(M, relax, SL::Rotation_runner(), 3, &F);
      SMT_CHECK(rf.bound == rd.bound && rf.candidate_bound == rd.candidate_bound);
      SMT_CHECK(rf.searches == rd.searches && rf.raised_landmarks == rd.raised_landmarks && rf.blocked == rd.blocked);
      // A frame without disks must not be used for disks (it has none to index).
      const SL::Rotation_frame thin = SL::rotation_frame(M, 1);
      SMT_CHECK_THROWS(std::invalid_argument, SL::rotation_bound(M, relax, SL::Rotation_runner(), 3, &thin), "rotation frame built for 1 rings");
    }
    // The per-state form (candidates and the state-independent disk table, 3 rings).
    if(!disk) disk.reset(new SL::Disk_rotation_table(SL::disk_rotation_table(M, 3, SMT::Landmark_distances(M, std::vector<char>()))));
    std::vector<double> b(M.number_of_layout_edges(), 0.0);
    for(int e = 0; e < M.number_of_layout_edges(); ++e)
      if(!M.is_embedded(e)) b[e] = relax[0].find(M, e).graph_cost;
    const double state_bound = SL::disk_rotation_state_bound(*disk, M, b);
    if(state_bound > sub * (1 + 1e-10)) ++rotation_violations;
    if(state_bound > rb.candidate_bound * (1 + 1e-12)) ++state_raised;
    SL::Rotation_costs C = SL::rotation_costs(M, relax);
    double half = 0;
    for(std::size_t v = 0; v < C.cost.size(); ++v) {
      std::reverse(C.cost[v].begin(), C.cost[v].end());
      half += std::max(C.candidate_sum[v], SL::cheapest_cyclic_assignment(C.cost[v]));
    }
    for(double x : C.loops) half += 2 * x;
    if(M.cost() + 0.5 * half > sub * (1 + 1e-10)) ++mirrored_violations;
    check_ascent(M, sub, rd.bound, check_frame ? &F : nullptr);
  }
  // The combined ascent (the rotation bound with 3-ring disks, priced by node prices) never
  // exceeds the cheapest completion: from zero prices (where it is the rotation bound), 2
  // evaluations (Polyak target: the cheapest completion), and at fixed prices on the nodes of
  // the candidates; the latter without the subtracted prices does exceed it somewhere.
  void check_ascent(const SMT::Layout_embedding& M, double sub, double rotation, const SL::Rotation_frame* frame) {
    const SL::Rotation_ascent_bound ab =
        SL::rotation_ascent(M, sub, 2, {}, std::numeric_limits<double>::infinity(), 3, relax, SL::Rotation_runner(), [] { return false; });
    if(frame) {
      const SL::Rotation_ascent_bound af = SL::rotation_ascent(M, sub, 2, {}, std::numeric_limits<double>::infinity(), 3, relax,
                                                               SL::Rotation_runner(), [] { return false; }, frame);
      SMT_CHECK(af.bound == ab.bound && af.start_bound == ab.start_bound && af.prices == ab.prices && af.searches == ab.searches);
    }
    ++ascent_checks;
    if(ab.bound > sub * (1 + 1e-10)) ++ascent_violations;
    if(std::abs(ab.start_bound - rotation) > 1e-8 * rotation) ++ascent_violations;
    if(ab.bound > rotation * (1 + 1e-12)) ++ascent_raised;
    SL::Rotation_ascent_evaluator E(M, 3);
    const int n0 = M.original_target().number_of_vertices();
    std::vector<double> fixed(E.nodes(), 0.0), usage(E.nodes(), 0.0);
    for(int e = 0; e < M.number_of_layout_edges(); ++e) {
      if(M.is_embedded(e)) continue;
      const SMT::Traced_path p = relax[0].find_graph_path(M, e);
      for(std::size_t k = 1; k + 1 < p.nodes.size(); ++k) {
        const int x = SL::lagrangian_node_key(p.nodes[k], n0);
        fixed[x] = 0.01 * (1 + (x * 7919) % 5);
      }
    }
    std::vector<int> used;
    const double lb = E.evaluate(fixed, relax, SL::Rotation_runner(), usage, used);
    if(lb > sub * (1 + 1e-10)) ++ascent_violations;
    double unsubtracted = lb;
    for(int x = 0; x < E.nodes(); ++x)
      if(fixed[x] > 0 && SL::lagrangian_node_free(M, x, n0)) unsubtracted += fixed[x];
    if(unsubtracted > sub * (1 + 1e-10)) ++ascent_unsubtracted;
  }
};

SMT::Branch_and_bound_settings exact_settings(int iterations) {
  SMT::Branch_and_bound_settings s;
  s.relative_gap = 0;
  s.complete_dead_ends = false;
  s.time_limit = 30;
  s.greedy_initialization = false;
  s.crossing_lagrangian_iterations = iterations;
  s.rotation_bound_rings = 0;  // on by default; each run below sets the bound it tests
  return s;
}

long total_state_raised = 0, total_disk_raised = 0, total_rotation_raised = 0, total_mirrored = 0, rotation_roots = 0;
long total_ascent_checks = 0, total_ascent_raised = 0, total_ascent_unsubtracted = 0, ascent_roots = 0;
long relaxed_roots = 0, total_checks = 0, total_violations = 0, total_unsubtracted = 0, total_raised = 0, bnb_runs = 0;

// One branch-and-bound run with a root bound (`root`: its result field): the brute-force
// optimum, proven; the root bound, when computed (not when the root is closed at once by 4.4.5),
// between the candidate bound and the optimum.
SMT::Branch_and_bound_result check_bnb(const SMT::Layout_embedding& M0, const SMT::Branch_and_bound_settings& s, double best,
                                       long& computed, double SMT::Branch_and_bound_result::*root) {
  const SMT::Branch_and_bound_result r = SMT::branch_and_bound_embedding(M0, s);
  ++bnb_runs;
  SMT_CHECK(r.found && r.proven);
  SMT_CHECK_NEAR(r.cost, best, 1e-9 * best);
  SMT_CHECK(r.lower_bound <= best * (1 + 1e-12));
  if(r.crossing_searches > 0) {
    ++computed;
    SMT_CHECK(r.*root >= r.root_candidate_bound * (1 - 1e-12));
    SMT_CHECK(r.*root <= best * (1 + 1e-12));
  }
  return r;
}

void check_instance(const SMT::Layout_embedding& M0, const std::string& label) {
  auto table = std::make_shared<const SMT::Landmark_distances>(M0, std::vector<char>());
  check_penalties(M0, table);
  Brute_force bf;
  bf.relax[0].set_landmark_distances(table);
  bf.run(M0);
  SMT_CHECK(std::isfinite(bf.best));
  SMT_CHECK_EQ(bf.violations, 0L);
  SMT_CHECK_EQ(bf.over_candidates, 0L);
  total_checks += bf.checks;
  total_violations += bf.violations;
  total_unsubtracted += bf.unsubtracted_violations;
  total_raised += bf.raised;
  SMT_CHECK_EQ(bf.rotation_violations, 0L);
  total_rotation_raised += bf.rotation_raised;
  total_disk_raised += bf.disk_raised;
  total_state_raised += bf.state_raised;
  total_mirrored += bf.mirrored_violations;
  SMT_CHECK_EQ(bf.ascent_violations, 0L);
  total_ascent_checks += bf.ascent_checks;
  total_ascent_raised += bf.ascent_raised;
  total_ascent_unsubtracted += bf.ascent_unsubtracted;
  // The branch-and-bound with each root bound finds the brute-force optimum, with a root bound
  // between the candidate bound and the optimum; off, the search is the old one.
  const SMT::Branch_and_bound_result r = check_bnb(M0, exact_settings(20), bf.best, relaxed_roots, &SMT::Branch_and_bound_result::root_crossing_bound);
  SMT::Branch_and_bound_settings rs = exact_settings(0);
  rs.rotation_bound_rings = 4;
  const SMT::Branch_and_bound_result rr = check_bnb(M0, rs, bf.best, rotation_roots, &SMT::Branch_and_bound_result::root_rotation_bound);
  rs.rotation_bound_every_state = true;
  check_bnb(M0, rs, bf.best, rotation_roots, &SMT::Branch_and_bound_result::root_rotation_bound);
  rs.rotation_bound_every_state = false;
  rs.rotation_ascent_iterations = 3;
  const SMT::Branch_and_bound_result ra = check_bnb(M0, rs, bf.best, ascent_roots, &SMT::Branch_and_bound_result::root_rotation_ascent_bound);
  // Warm-started from the node Lagrangian's best prices, where its candidate part alone is that bound.
  if(std::isfinite(ra.root_lagrangian_bound)) SMT_CHECK(ra.root_rotation_ascent_bound >= ra.root_lagrangian_bound * (1 - 1e-9));
  const SMT::Branch_and_bound_result off = SMT::branch_and_bound_embedding(M0, exact_settings(0));
  SMT_CHECK_EQ(off.crossing_searches, std::size_t(0));
  SMT_CHECK_EQ(off.root_crossing_bound, 0.0);
  SMT_CHECK_EQ(off.root_rotation_bound, 0.0);
  SMT_CHECK_EQ(off.root_candidate_bound, r.root_candidate_bound);
  std::cout << label << ": optimum " << bf.best << ", root candidate bound " << r.root_candidate_bound << ", relaxation "
            << r.root_crossing_bound << "; " << bf.checks << " prefixes checked, " << bf.raised << " raised by the prices, "
            << bf.unsubtracted_violations << " violated without the subtracted prices; rotation bound at the root "
            << rr.root_rotation_bound << ", " << bf.rotation_raised << " prefixes raised, " << bf.mirrored_violations
            << " violated with reversed rotations" << std::endl;
}

template <class Mesh>
SL::Rotation_bound root_rotation(const Mesh& target, const Surface_mesh& layout, const std::vector<std::size_t>& lm) {
  SMT::Layout_embedding_options opt;
  opt.check_orientation = false;
  std::vector<SMT::Embedding_path_search> s(1, SMT::Embedding_path_search(SMT::Path_model::original_midpoints));
  return SL::rotation_bound(SMT::make_layout_embedding(target, layout, lm, opt), s);
}

// The combined ascent at the root (4 evaluations from small prices on every 7th node, 3-ring
// disks), so that its prices are positive.
template <class Mesh>
SL::Rotation_ascent_bound root_ascent(const Mesh& target, const Surface_mesh& layout, const std::vector<std::size_t>& lm) {
  SMT::Layout_embedding_options opt;
  opt.check_orientation = false;
  std::vector<SMT::Embedding_path_search> s(1, SMT::Embedding_path_search(SMT::Path_model::original_midpoints));
  const double inf = std::numeric_limits<double>::infinity();
  const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, lm, opt);
  SL::Node_price_list start;
  for(int x = 0; x < M0.original_target().number_of_vertices() + M0.original_target().number_of_edges(); x += 7) start.push_back({x, 1e-3});
  return SL::rotation_ascent(M0, inf, 4, start, inf, 3, s, SL::Rotation_runner(), [] { return false; });
}

template <class Mesh>
SL::Crossing_bound root_bound(const Mesh& target, const Surface_mesh& layout, const std::vector<std::size_t>& lm) {
  SMT::Layout_embedding_options opt;
  opt.check_orientation = false;
  const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, lm, opt);
  std::vector<SMT::Embedding_path_search> s(1, SMT::Embedding_path_search(SMT::Path_model::original_midpoints));
  return SL::Crossing_relaxation(40).run(M0, std::numeric_limits<double>::infinity(), s);
}

} // namespace

int main() {
  test_triangle_classification();
  test_cyclic_assignment();
  const std::string sphere = smt_test::cgal_mesh("sphere.off");
  if(sphere.empty()) {
    smt_test::skip("CGAL mesh sphere.off not found: relaxation tests need it");
    return smt_test::summary();
  }
  const Soup ts = read_soup(sphere);
  const Surface_mesh target = to_cgal_mesh<Surface_mesh>(ts);
  SMT::Layout_embedding_options opt;
  opt.check_orientation = false;  // random landmarks
  const Surface_mesh tet = to_cgal_mesh<Surface_mesh>(read_soup(smt_test::test_data("layouts/tetrahedron.off")));
  for(unsigned seed = 0; seed < 4; ++seed) {
    const auto lm = smt_tool::random_landmarks(num_vertices(target), 4, 31u + 7u * seed);
    check_instance(SMT::make_layout_embedding(target, tet, lm, opt), "tetrahedron seed " + std::to_string(seed));
  }
  SMT_CHECK(total_checks > 0);
  SMT_CHECK_EQ(total_violations, 0L);
  SMT_CHECK(total_raised > 0);       // the prices do raise the bound somewhere
  SMT_CHECK(total_unsubtracted > 0); // and the check fails without the subtracted prices
  SMT_CHECK(penalty_checks > 0);
  SMT_CHECK(relaxed_roots > 0);
  SMT_CHECK(rotation_roots > 0);
  SMT_CHECK(total_rotation_raised > 0);  // the rotation bound is above the candidates somewhere
  SMT_CHECK(total_mirrored > 0);         // and the prefix check fails for a wrong rotation
  SMT_CHECK(total_disk_raised > 0);      // the disks raise it further somewhere
  SMT_CHECK(total_state_raised > 0);     // and so does the per-state form
  SMT_CHECK(total_ascent_checks > 0);
  SMT_CHECK(total_ascent_raised > 0);        // the prices raise the rotation bound somewhere
  SMT_CHECK(total_ascent_unsubtracted > 0);  // and the check fails without the subtracted prices
  SMT_CHECK(ascent_roots > 0);
  // Same bound on every mesh type (the relaxation runs on the package's own halfedge copy).
  {
    const Surface_mesh cube = to_cgal_mesh<Surface_mesh>(read_soup(smt_test::test_data("layouts/cube.off")));
    const auto lm = smt_tool::random_landmarks(num_vertices(target), 8, 4242u);
    const SL::Crossing_bound ref = root_bound(target, cube, lm);
    Polyhedron poly = to_cgal_mesh<Polyhedron>(ts);
    CGAL::set_halfedgeds_items_id(poly);
    const SL::Crossing_bound p = root_bound(poly, cube, lm);
    SMT_CHECK(ref.priced_faces > 0);  // the comparison covers positive prices
    SMT_CHECK(p.bound == ref.bound && p.prices == ref.prices);
    const SL::Rotation_bound rref = root_rotation(target, cube, lm);
    SMT_CHECK(rref.bound > rref.candidate_bound);
    SMT_CHECK_EQ(root_rotation(poly, cube, lm).bound, rref.bound);
    const SL::Rotation_ascent_bound aref = root_ascent(target, cube, lm);
    SMT_CHECK(aref.evaluations == 4 && aref.bound >= aref.start_bound && !aref.prices.empty());
    SMT_CHECK(root_ascent(poly, cube, lm).bound == aref.bound && root_ascent(poly, cube, lm).prices == aref.prices);
#ifdef SMT_HAS_OPENMESH
    const SL::Rotation_ascent_bound ao = root_ascent(smt_test::to_open_mesh(ts), cube, lm);
    SMT_CHECK(ao.bound == aref.bound && ao.prices == aref.prices);
    const SL::Crossing_bound o = root_bound(smt_test::to_open_mesh(ts), cube, lm);
    SMT_CHECK(o.bound == ref.bound && o.prices == ref.prices);
    SMT_CHECK_EQ(root_rotation(smt_test::to_open_mesh(ts), cube, lm).bound, rref.bound);
#else
    smt_test::skip("OpenMesh not available");
#endif
    std::cout << "cube root: candidate bound " << ref.zero_price_bound << ", relaxation " << ref.bound << " (" << ref.priced_faces
              << " priced faces, " << ref.contacts.overused_faces << " faces shared by candidates), rotation bound " << rref.bound
              << ", combined ascent " << aref.bound << " (" << aref.prices.size() << " priced nodes)" << std::endl;
  }
  std::cout << total_checks << " prefix bounds checked, " << total_raised << " raised by the prices, " << total_unsubtracted
            << " violated without the subtracted prices; rotation bound: " << total_rotation_raised << " prefixes raised, "
            << total_mirrored << " violated with reversed rotations, " << total_disk_raised << " raised by 3-ring disks, " << total_state_raised
            << " by the per-state form; " << penalty_checks << " penalty checks; " << bnb_runs << " bnb runs" << std::endl
            << "combined ascent: " << total_ascent_checks << " prefixes, raised above the rotation bound at " << total_ascent_raised
            << ", violated without the subtracted prices at " << total_ascent_unsubtracted << std::endl;
  return smt_test::summary();
}
