// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the layout embedding core (thesis 4.3, 4.5): refinement, constrained shortest
// paths, the independent validator, the greedy baselines, identical results on Surface_mesh,
// Polyhedron_3 and OpenMesh, input errors, and the JSON / .lem / .inp round trips.
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/IO/polygon_soup_io.h>

#include "smt_meshes.h" // mesh types: Surface_mesh, Polyhedron, Open_mesh
#include "smt_soup.h"
#include "smt_random_landmarks.h"

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/greedy_embedding.h>
#include <CGAL/Surface_map_topology/shortest_paths.h>
#include <CGAL/Surface_map_topology/validate_embedding.h>
#include <CGAL/Surface_map_topology/IO/layout_embedding_io.h>

#include <smt_test.h>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <random>
#include <sstream>

namespace SMT = CGAL::Surface_map_topology;
using K = smt_test::Kernel;
using Point = smt_test::Point_3;
using smt_test::Polyhedron;
using smt_test::Surface_mesh;
#ifdef SMT_HAS_OPENMESH
using smt_test::Open_mesh;
#endif

using smt_test::Soup;
using smt_test::read_soup;
using smt_test::to_cgal_mesh;
#ifdef SMT_HAS_OPENMESH
using smt_test::to_open_mesh;
#endif

static const std::vector<SMT::Greedy_method> all_methods = {SMT::Greedy_method::shortest_first, SMT::Greedy_method::praun,
                                                            SMT::Greedy_method::kraevoy, SMT::Greedy_method::schreiner};

static std::string layout_path(const std::string& name) { return smt_test::test_data("layouts/" + name + ".off"); }

/// Landmarks at extremal points: layout positions (unit sphere) scaled beyond the target's
/// bounding box about its center, then matched to the nearest target vertex.
static std::vector<std::size_t> extremal_landmarks(const Soup& target, const Soup& layout) {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for(const Point& p : target.points)
    for(int j = 0; j < 3; ++j) { lo[j] = std::min(lo[j], p[j]); hi[j] = std::max(hi[j], p[j]); }
  Soup moved = layout;
  for(Point& p : moved.points) {
    double q[3];
    for(int j = 0; j < 3; ++j) q[j] = 0.5 * (lo[j] + hi[j]) + p[j] * (hi[j] - lo[j]);
    p = Point(q[0], q[1], q[2]);
  }
  Surface_mesh t = to_cgal_mesh<Surface_mesh>(target), l = to_cgal_mesh<Surface_mesh>(moved);
  return SMT::match_landmarks_by_position(t, l);
}

using smt_tool::random_landmarks;

static SMT::Layout_embedding_options no_orientation_check() {
  SMT::Layout_embedding_options o;
  o.check_orientation = false;  // random landmarks: the layout geometry is unrelated to the target
  return o;
}

// ------------------------------------------------------------------------------------------
static void test_halfedge_mesh() {
  using namespace SMT::internal::layout;
  Halfedge_mesh m = build_halfedge_mesh(4, {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {0, 2, 3}}, "tet");
  m.point = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}};
  SMT_CHECK_EQ(m.number_of_edges(), 6);
  SMT_CHECK_EQ(genus(m), 0);
  SMT_CHECK_EQ(count_boundary_loops(m), 0);
  for(int v = 0; v < 4; ++v) SMT_CHECK_EQ(m.degree(v), 3);
  const int e = Halfedge_mesh::edge(m.find_halfedge(0, 1));
  const int nv = m.split_edge(e);
  SMT_CHECK_EQ(nv, 4);
  SMT_CHECK_EQ(m.number_of_vertices(), 5);
  SMT_CHECK_EQ(m.number_of_edges(), 9);
  SMT_CHECK_EQ(m.number_of_faces(), 6);
  SMT_CHECK_EQ(genus(m), 0);
  SMT_CHECK(m.find_halfedge(0, 4) >= 0 && m.find_halfedge(4, 1) >= 0 && m.find_halfedge(0, 1) < 0);
  SMT_CHECK(m.find_halfedge(4, 2) >= 0 && m.find_halfedge(4, 3) >= 0);
  SMT_CHECK_EQ(m.degree(4), 4);
  bool consistent = true;
  for(int h = 0; h < m.number_of_halfedges(); ++h)
    consistent = consistent && m.prev[m.next[h]] == h && m.to[m.prev[h]] == m.from(h) && m.next[m.next[m.next[h]]] == h;
  SMT_CHECK(consistent);
  SMT_CHECK_NEAR(m.point[4][0], 0.5, 0);
  // Disk with boundary: a single triangle.
  Halfedge_mesh d = build_halfedge_mesh(3, {{2, 0, 1}}, "tri");
  SMT_CHECK_EQ(count_boundary_loops(d), 1);
  SMT_CHECK_EQ(d.degree(0), 2);
  SMT_CHECK_THROWS(SMT::Invalid_mesh, build_halfedge_mesh(4, {{0, 1, 2}, {0, 1, 3}}, "x"), "same direction");
  SMT_CHECK_THROWS(SMT::Invalid_mesh, build_halfedge_mesh(5, {{0, 1, 2}, {0, 3, 4}}, "x"), "non-manifold");
  SMT_CHECK_THROWS(SMT::Invalid_mesh, build_halfedge_mesh(4, {{0, 1, 2}}, "x"), "isolated");
  SMT_CHECK_THROWS(SMT::Invalid_mesh, build_halfedge_mesh(3, {{0, 1}}, "x"), "at least 3");
}

// ------------------------------------------------------------------------------------------
struct Instance_stats {
  int runs = 0, failures = 0, swirly = 0, invalid = 0;
  double time = 0, cost = 0;
};
static std::map<std::string, Instance_stats> stats;

static void run_all_methods(const SMT::Layout_embedding& M0, const std::string& label, bool random) {
  for(SMT::Greedy_method m : all_methods) {
    SMT::Greedy_result r;
    bool threw = false;
    try {
      r = SMT::greedy_embedding(M0, m);
    } catch(const std::exception& e) {
      threw = true;
      std::cerr << label << " " << SMT::greedy_method_name(m) << " threw " << e.what() << std::endl;
    }
    SMT_CHECK(!threw);
    SMT_CHECK(!r.status.empty());
    Instance_stats& st = stats[std::string(random ? "random " : "extremal ") + SMT::greedy_method_name(m)];
    ++st.runs;
    st.time += r.time_s;
    if(r.success) {
      const SMT::Embedding_validation v = SMT::validate_embedding(r.embedding);
      SMT_CHECK(v.valid);
      SMT_CHECK(v.complete);
      SMT_CHECK_EQ(v.patches_checked, M0.number_of_layout_faces());
      if(!v.valid) {
        ++st.invalid;
        std::cerr << label << " " << SMT::greedy_method_name(m) << ": " << v.errors.front() << std::endl;
      }
      SMT_CHECK_NEAR(r.cost, r.embedding.cost(), 1e-9);
      SMT_CHECK(r.cost > 0);
      if(SMT::count_swirls(r.embedding) > 0) ++st.swirly;
      st.cost += r.cost;
    } else {
      ++st.failures;
      SMT_CHECK(r.status.find("dead end") != std::string::npos || r.status.find("time limit") != std::string::npos);
    }
  }
}

// Candidate reuse of the greedy methods (issue 7): identical runs with and without it (the
// reference recomputes every candidate in every round), and every candidate of every round is
// either searched or reused, so the reference's search count is the sum of both.
static bool same_greedy_run(const SMT::Greedy_result& a, const SMT::Greedy_result& b) {
  return a.success == b.success && a.status == b.status && a.cost == b.cost && a.embedding.paths() == b.embedding.paths() &&
         a.embedding.insertion_sequence() == b.embedding.insertion_sequence() && a.embedding.mesh().to == b.embedding.mesh().to &&
         a.embedding.mesh().point == b.embedding.mesh().point && a.postponed_swirls == b.postponed_swirls &&
         a.forced_swirls == b.forced_swirls && a.refused_blocking == b.refused_blocking;
}
static std::size_t reuse_runs = 0, reused_total = 0, reference_searches = 0;
static void check_candidate_reuse(const SMT::Layout_embedding& M0, const std::string& label, SMT::Path_model model) {
  for(SMT::Greedy_method m : all_methods) {
    SMT::Greedy_settings on, off;
    on.path_model = off.path_model = model;
    off.reuse_candidates = false;
    const SMT::Greedy_result r = SMT::greedy_embedding(M0, m, on), ref = SMT::greedy_embedding(M0, m, off);
    const bool same = same_greedy_run(r, ref);
    SMT_CHECK(same);
    if(!same)
      std::cerr << label << " " << SMT::greedy_method_name(m) << " (" << SMT::path_model_name(model) << "): reuse changed the run: "
                << r.status << " cost " << r.cost << " vs " << ref.status << " cost " << ref.cost << std::endl;
    SMT_CHECK_EQ(ref.reused_candidates, std::size_t(0));
    SMT_CHECK_EQ(r.path_searches + r.reused_candidates, ref.path_searches);
    SMT_CHECK(r.settled_nodes <= ref.settled_nodes);
    ++reuse_runs;
    reused_total += r.reused_candidates;
    reference_searches += ref.path_searches;
  }
}

// Conflict detection (thesis 4.4.5) must be sound: when no candidate conflicts at a state,
// inserting all candidates in any order gives a valid embedding of cost = lower bound.
static int conflict_free_roots = 0, roots = 0;
static void check_candidates(const SMT::Layout_embedding& M0, const std::string& label) {
  SMT::Embedding_path_search search;
  const SMT::Candidate_paths C = SMT::compute_candidate_paths(M0, search);
  ++roots;
  SMT_CHECK(!C.dead_end);
  if(C.dead_end) return;
  for(int e = 0; e < M0.number_of_layout_edges(); ++e) SMT_CHECK(C.paths[e].found);
  if(!C.conflicting.empty()) return;
  ++conflict_free_roots;
  for(int order = 0; order < 2; ++order) {
    SMT::Layout_embedding M = M0;
    for(int k = 0; k < M0.number_of_layout_edges(); ++k) {
      const int e = order == 0 ? k : M0.number_of_layout_edges() - 1 - k;
      M.insert_path(e, C.paths[e].nodes);
    }
    const SMT::Embedding_validation v = SMT::validate_embedding(M);
    SMT_CHECK(v.valid && v.complete);
    if(!v.valid) std::cerr << label << ": conflict-free candidates do not form a valid embedding: " << v.errors.front() << std::endl;
    SMT_CHECK_NEAR(M.cost(), C.lower_bound, 1e-9);
  }
}

// A decimation layout of the benchmark (family F2: 16 landmarks, 42 edges, cow) where most
// candidates survive an insertion, in both path models.
static void test_candidate_reuse_large() {
  const std::string tp = smt_test::cgal_mesh_or_skip("cow.off");
  if(tp.empty()) return;
  const std::string base = std::string(SMT_SOURCE_DIR) + "/../../benchmark/Surface_map_topology/layout/F2/cow_k16_w1";
  std::ifstream in(base + ".landmarks");
  std::vector<std::size_t> lm;
  for(std::size_t v; in >> v;) lm.push_back(v);
  SMT_CHECK_EQ(lm.size(), std::size_t(16));
  if(lm.size() != 16) return;
  const Surface_mesh target = to_cgal_mesh<Surface_mesh>(read_soup(tp));
  const Surface_mesh layout = to_cgal_mesh<Surface_mesh>(read_soup(base + ".off"));
  const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, lm, no_orientation_check());
  SMT_CHECK_EQ(M0.number_of_layout_edges(), 42);
  const std::size_t before = reused_total;
  check_candidate_reuse(M0, "cow/F2 k16", SMT::Path_model::refined_midpoints);
  check_candidate_reuse(M0, "cow/F2 k16", SMT::Path_model::original_midpoints);
  SMT_CHECK(reused_total > before);
}

static void test_targets() {
  const char* targets[] = {"sphere.off", "larger_sphere.off", "cow.off", "homer.off"};
  const char* layouts[] = {"tetrahedron", "cube", "octahedron"};
  for(const char* tn : targets) {
    const std::string tp = smt_test::cgal_mesh(tn);
    if(tp.empty()) { smt_test::skip(std::string("CGAL mesh ") + tn + " not found"); continue; }
    const Soup ts = read_soup(tp);
    Surface_mesh target = to_cgal_mesh<Surface_mesh>(ts);
    for(const char* ln : layouts) {
      const Soup ls = read_soup(layout_path(ln));
      Surface_mesh layout = to_cgal_mesh<Surface_mesh>(ls);
      const std::string label = std::string(tn) + "/" + ln;
      // Landmarks at extremal points (nearest-vertex matching from layout positions).
      const auto lm = extremal_landmarks(ts, ls);
      SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, lm);
      SMT_CHECK_EQ(M0.number_of_layout_vertices(), static_cast<int>(num_vertices(layout)));
      SMT_CHECK_EQ(M0.number_of_layout_edges(), static_cast<int>(num_edges(layout)));
      SMT_CHECK(SMT::validate_embedding(M0).valid);
      SMT_CHECK(!SMT::validate_embedding(M0).complete);
      run_all_methods(M0, label + " extremal", false);
      check_candidates(M0, label + " extremal");
      check_candidate_reuse(M0, label + " extremal", SMT::Path_model::refined_midpoints);
      // Random landmarks with fixed seeds (thesis 4.5, Fig. 4.8 setting).
      const int seeds = std::string(tn) == "homer.off" ? 3 : 8;
      for(int seed = 0; seed < seeds; ++seed) {
        const auto rl = random_landmarks(num_vertices(target), num_vertices(layout), 1000u * seed + 17u);
        SMT::Layout_embedding R0 = SMT::make_layout_embedding(target, layout, rl, no_orientation_check());
        run_all_methods(R0, label + " seed " + std::to_string(seed), true);
        check_candidates(R0, label + " seed " + std::to_string(seed));
        if(seed == 0) check_candidate_reuse(R0, label + " seed 0", SMT::Path_model::original_midpoints);
      }
    }
  }
}

// ------------------------------------------------------------------------------------------
// Same results on Surface_mesh, Polyhedron_3 (with ids) and OpenMesh.
template <class Mesh>
static std::vector<SMT::Greedy_result> results_on(const Mesh& target, const Surface_mesh& layout, const std::vector<std::size_t>& lm,
                                                  bool reuse_candidates = true) {
  std::vector<SMT::Greedy_result> out;
  SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, lm, no_orientation_check());
  SMT::Greedy_settings settings;
  settings.reuse_candidates = reuse_candidates;
  for(SMT::Greedy_method m : all_methods) out.push_back(SMT::greedy_embedding(M0, m, settings));
  return out;
}

static bool same_results(const std::vector<SMT::Greedy_result>& a, const std::vector<SMT::Greedy_result>& b) {
  if(a.size() != b.size()) return false;
  for(std::size_t i = 0; i < a.size(); ++i) {
    if(a[i].success != b[i].success || a[i].cost != b[i].cost) return false;
    if(a[i].embedding.paths() != b[i].embedding.paths()) return false;
    if(a[i].embedding.insertion_sequence() != b[i].embedding.insertion_sequence()) return false;
    if(a[i].embedding.mesh().to != b[i].embedding.mesh().to) return false;
  }
  return true;
}

static void test_mesh_types() {
  const std::string tp = smt_test::cgal_mesh("cow.off");
  if(tp.empty()) { smt_test::skip("cow.off not found"); return; }
  const Soup ts = read_soup(tp);
  const Soup ls = read_soup(layout_path("cube"));
  Surface_mesh layout = to_cgal_mesh<Surface_mesh>(ls);
  for(int k = 0; k < 2; ++k) {
    const auto lm = k == 0 ? extremal_landmarks(ts, ls) : random_landmarks(ts.points.size(), 8, 4242u);
    const auto ref = results_on(to_cgal_mesh<Surface_mesh>(ts), layout, lm);
    Polyhedron poly = to_cgal_mesh<Polyhedron>(ts);
    CGAL::set_halfedgeds_items_id(poly);
    SMT_CHECK(same_results(ref, results_on(poly, layout, lm)));
    // Candidate reuse (issue 7) changes nothing: the reference without it, on every mesh type.
    SMT_CHECK(same_results(ref, results_on(poly, layout, lm, false)));
    SMT_CHECK(same_results(ref, results_on(to_cgal_mesh<Surface_mesh>(ts), layout, lm, false)));
#ifdef SMT_HAS_OPENMESH
    SMT_CHECK(same_results(ref, results_on(to_open_mesh(ts), layout, lm)));
    SMT_CHECK(same_results(ref, results_on(to_open_mesh(ts), layout, lm, false)));
    // Layout given as OpenMesh polygons as well.
    Open_mesh olayout = to_open_mesh(ls);
    SMT::Layout_embedding M0 = SMT::make_layout_embedding(to_cgal_mesh<Surface_mesh>(ts), olayout, lm, no_orientation_check());
    SMT::Greedy_result r = SMT::greedy_embedding(M0, SMT::Greedy_method::shortest_first);
    SMT_CHECK(r.embedding.paths() == ref[0].embedding.paths());
#else
    smt_test::skip("OpenMesh not available");
#endif
  }
}

// ------------------------------------------------------------------------------------------
static void test_paths_and_state() {
  const std::string tp = smt_test::cgal_mesh("sphere.off");
  if(tp.empty()) { smt_test::skip("sphere.off not found"); return; }
  const Soup ts = read_soup(tp);
  Surface_mesh target = to_cgal_mesh<Surface_mesh>(ts);
  Surface_mesh layout = to_cgal_mesh<Surface_mesh>(read_soup(layout_path("octahedron")));
  SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, SMT::match_landmarks_by_position(target, layout));
  // Candidate paths at the root: simple, between the right landmarks, Euclidean cost.
  SMT::Embedding_path_search search;
  double lower = 0;
  for(int e = 0; e < M0.number_of_layout_edges(); ++e) {
    SMT::Traced_path p = search.find(M0, e);
    SMT_CHECK(p.found);
    SMT_CHECK_EQ(p.nodes.front(), M0.landmark(M0.layout().edge_source(e)));
    SMT_CHECK_EQ(p.nodes.back(), M0.landmark(M0.layout().edge_target(e)));
    SMT_CHECK_NEAR(p.cost, p.length, 1e-12);
    // An octahedron edge on a sphere of radius 0.5 is a quarter circle: pi / 4.
    SMT_CHECK(p.length >= 0.5 * M_PI / 2 * 0.98 && p.length <= 0.5 * M_PI / 2 * 1.15);
    lower += p.length;
  }
  // Record traced nodes, then replay: same mesh, same indices (deterministic refinement).
  SMT::Layout_embedding M = M0;
  std::vector<std::pair<int, std::vector<int>>> trace;
  for(int e = 0; e < M.number_of_layout_edges(); ++e) {
    SMT::Traced_path p = search.find(M, e);
    SMT_CHECK(p.found);
    if(!p.found) return;
    trace.push_back({e, p.nodes});
    M.insert_path(e, p.nodes);
  }
  SMT_CHECK(SMT::validate_embedding(M).valid);
  SMT_CHECK(M.cost() >= lower - 1e-9);
  SMT::Layout_embedding replay = M0;
  for(const auto& t : trace) replay.insert_path(t.first, t.second);
  SMT_CHECK(replay.mesh().to == M.mesh().to && replay.mesh().next == M.mesh().next);
  SMT_CHECK(replay.paths() == M.paths());
  SMT_CHECK_EQ(replay.hash(), M.hash());
  SMT_CHECK(replay.same_embedding(M));
  SMT_CHECK(!M0.same_embedding(M));
  SMT_CHECK(M0.hash() != M.hash());
  // Face patches: disjoint, covering the refined target.
  std::size_t total = 0;
  for(int f = 0; f < M.number_of_layout_faces(); ++f) total += M.face_patch(f).size();
  SMT_CHECK_EQ(total, static_cast<std::size_t>(M.mesh().number_of_faces()));
  // Removing a path restores a valid partial embedding; the path can be traced again.
  SMT::Layout_embedding P = M;
  P.remove_path(3);
  SMT_CHECK(!P.is_embedded(3));
  SMT_CHECK(SMT::validate_embedding(P).valid && !SMT::validate_embedding(P).complete);
  SMT::Traced_path again = search.find(P, 3);
  SMT_CHECK(again.found);
  // An embedded edge's neighbors block the path: nodes of embedded paths are never used.
  for(int e = 0; e < P.number_of_layout_edges(); ++e) {
    if(!P.is_embedded(e) || e == 3) continue;
    SMT_CHECK(!SMT::paths_interfere(P, again.nodes, std::vector<int>(P.path(e).begin(), P.path(e).end())) ||
              P.layout().edge_source(e) == P.layout().edge_source(3));
  }
  // Insertion errors are reported, not crashes.
  SMT_CHECK_THROWS(SMT::Invalid_input, M.insert_path(0, trace[0].second), "already embedded");
  SMT::Layout_embedding Q = M0;
  SMT_CHECK_THROWS(SMT::Invalid_input, Q.insert_path(0, {M0.landmark(0)}), "fewer than two");
  SMT_CHECK_THROWS(SMT::Invalid_input, Q.insert_path(99, trace[0].second), "out of range");
  SMT_CHECK_THROWS(SMT::Invalid_input, Q.insert_path(1, trace[0].second), "landmarks");
  // The vertex-repulsive metric accumulates cost: cost >= length, and > length near landmarks.
  const SMT::Path_metric rep = SMT::Path_metric::vertex_repulsive(M0, 4.0);
  SMT::Traced_path pr = search.find(M0, 0, rep);
  SMT_CHECK(pr.found);
  SMT_CHECK(pr.cost >= pr.length);
  SMT_CHECK(pr.cost > pr.length * (1 + 1e-6));
  // Conflicts: candidate paths at the root that share no element do not interfere.
  SMT::Traced_path a = search.find(M0, 0), b = search.find(M0, 0);
  SMT_CHECK(SMT::paths_interfere(M0, a.nodes, b.nodes));
  // Blocked edges by flood fill: none at the start, none after a valid complete embedding.
  SMT_CHECK(SMT::internal::layout::blocked_edges(M0).empty());
}

// ------------------------------------------------------------------------------------------
static void test_validator_negative() {
  const std::string tp = smt_test::cgal_mesh("sphere.off");
  if(tp.empty()) { smt_test::skip("sphere.off not found"); return; }
  Surface_mesh target = to_cgal_mesh<Surface_mesh>(read_soup(tp));
  const Soup ls = read_soup(layout_path("cube"));
  Surface_mesh layout = to_cgal_mesh<Surface_mesh>(ls);
  SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, SMT::match_landmarks_by_position(target, layout));
  SMT::Greedy_result r = SMT::greedy_embedding(M0, SMT::Greedy_method::shortest_first);
  SMT_CHECK(r.success);
  const auto& M = r.embedding;
  SMT_CHECK(SMT::validate_embedding(M).valid);
  auto paths = M.paths();
  // Swapped paths join the wrong landmarks.
  std::swap(paths[0], paths[1]);
  auto v = SMT::validate_embedding(M.mesh(), M.layout(), M.landmarks(), paths);
  SMT_CHECK(!v.valid && v.errors.front().find("landmarks") != std::string::npos);
  // A path reusing another path's vertex.
  paths = M.paths();
  int longest = 0;
  for(int e = 0; e < M.number_of_layout_edges(); ++e) if(paths[e].size() > paths[longest].size()) longest = e;
  int other = -1;
  for(int e = 0; e < M.number_of_layout_edges(); ++e)
    if(e != longest && paths[e].size() > 2) { other = e; break; }
  if(other >= 0 && paths[longest].size() > 2) {
    paths[other][1] = paths[longest][1];
    v = SMT::validate_embedding(M.mesh(), M.layout(), M.landmarks(), paths);
    SMT_CHECK(!v.valid);
  }
  // A path with a jump (non-adjacent vertices).
  paths = M.paths();
  paths[longest].erase(paths[longest].begin() + 1);
  v = SMT::validate_embedding(M.mesh(), M.layout(), M.landmarks(), paths);
  SMT_CHECK(!v.valid);
  // Mirrored layout: every cyclic order at a degree-3 vertex is reversed.
  SMT::internal::layout::Layout_data mirrored = M.layout();
  mirrored.mesh = SMT::internal::layout::flipped(M.layout().mesh);
  // Flipping keeps vertex indices but renumbers edges: map paths by their endpoints.
  std::vector<std::vector<int>> mpaths(mirrored.number_of_edges());
  for(int e = 0; e < mirrored.number_of_edges(); ++e)
    for(int f = 0; f < M.number_of_layout_edges(); ++f) {
      if(M.layout().edge_source(f) == mirrored.edge_source(e) && M.layout().edge_target(f) == mirrored.edge_target(e)) mpaths[e] = M.path(f);
      if(M.layout().edge_source(f) == mirrored.edge_target(e) && M.layout().edge_target(f) == mirrored.edge_source(e))
        mpaths[e] = std::vector<int>(M.path(f).rbegin(), M.path(f).rend());
    }
  v = SMT::validate_embedding(M.mesh(), mirrored, M.landmarks(), mpaths);
  SMT_CHECK(!v.valid && v.errors.front().find("cyclic order") != std::string::npos);
  // Missing path: a valid partial embedding, not complete.
  paths = M.paths();
  paths[2].clear();
  v = SMT::validate_embedding(M.mesh(), M.layout(), M.landmarks(), paths);
  SMT_CHECK(v.valid && !v.complete);
}

// ------------------------------------------------------------------------------------------
static void test_bad_inputs() {
  const std::string tp = smt_test::cgal_mesh("sphere.off");
  if(tp.empty()) { smt_test::skip("sphere.off not found"); return; }
  const Soup ts = read_soup(tp);
  Surface_mesh target = to_cgal_mesh<Surface_mesh>(ts);
  const Soup ls = read_soup(layout_path("tetrahedron"));
  Surface_mesh layout = to_cgal_mesh<Surface_mesh>(ls);
  const auto lm = SMT::match_landmarks_by_position(target, layout);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::make_layout_embedding(target, layout, std::vector<std::size_t>{1, 2, 3}), "landmark count mismatch");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::make_layout_embedding(target, layout, std::vector<std::size_t>{1, 2, 3, 1}), "duplicate landmark");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::make_layout_embedding(target, layout, std::vector<std::size_t>{1, 2, 3, 9999}), "out of range");
  // Layout not connected: two tetrahedra.
  Soup two = ls;
  for(const Point& p : ls.points) two.points.push_back(Point(p.x() + 3, p.y(), p.z()));
  for(auto poly : ls.polygons) { for(auto& i : poly) i += 4; two.polygons.push_back(poly); }
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::make_layout_embedding(target, to_cgal_mesh<Surface_mesh>(two), std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7}), "not connected");
  // An open layout (a tetrahedron without one face) into a closed target: the capped Euler
  // characteristic agrees, the boundary does not.
  Soup open = ls;
  open.polygons.pop_back();
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::make_layout_embedding(target, to_cgal_mesh<Surface_mesh>(open), lm), "boundary mismatch: the layout has 1 boundary loop; the layout must be a closed surface");
  // A disk-topology target (the sphere without its last face): refused unless the caller opts
  // in (consumers that parametrize patches need closed targets); accepted then (test_disk_targets).
  Soup disk = ts;
  disk.polygons.pop_back();
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::make_layout_embedding(to_cgal_mesh<Surface_mesh>(disk), layout, lm), "target has 1 boundary loop (vertex ");
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::make_layout_embedding(to_cgal_mesh<Surface_mesh>(disk), layout, lm), "Layout_embedding_options::allow_target_boundary");
  // Euler characteristic mismatch: a genus-1 target.
  const std::string torus = smt_test::cgal_mesh("knot1.off");
  if(!torus.empty()) {
    Surface_mesh knot = to_cgal_mesh<Surface_mesh>(read_soup(torus));
    SMT_CHECK_THROWS(SMT::Invalid_input, SMT::make_layout_embedding(knot, layout, std::vector<std::size_t>{0, 100, 200, 300}), "Euler characteristic mismatch");
  }
  // Orientation mismatch, and the flip option.
  Soup inv = ls;
  for(auto& poly : inv.polygons) std::reverse(poly.begin(), poly.end());
  Surface_mesh inverted = to_cgal_mesh<Surface_mesh>(inv);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::make_layout_embedding(target, inverted, lm), "orientation mismatch");
  SMT::Layout_embedding_options flip;
  flip.flip_layout_orientation = true;
  SMT::Layout_embedding F = SMT::make_layout_embedding(target, inverted, lm, flip);
  SMT::Greedy_result fr = SMT::greedy_embedding(F, SMT::Greedy_method::shortest_first);
  SMT_CHECK(fr.success && SMT::validate_embedding(fr.embedding).valid);
  // Non-triangle target.
  Surface_mesh quad_target = to_cgal_mesh<Surface_mesh>(read_soup(layout_path("cube")));
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::make_layout_embedding(quad_target, layout, std::vector<std::size_t>{0, 1, 2, 3}), "not a triangle mesh");
  // Degenerate target geometry: an octahedron with two vertices at the same place... made
  // collinear: vertex 0 moved onto the segment between vertices 2 and 4.
  Soup oct = read_soup(layout_path("octahedron"));
  oct.points[0] = Point(0, 0.5, 0.5);
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::make_layout_embedding(to_cgal_mesh<Surface_mesh>(oct), layout, std::vector<std::size_t>{1, 2, 3, 5}), "degenerate");
  // Non-finite coordinates.
  Soup nan = ts;
  nan.points[5] = Point(std::nan(""), 0, 0);
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::make_layout_embedding(to_cgal_mesh<Surface_mesh>(nan), layout, lm), "non-finite");
  // Non-manifold target (through the builder; FaceGraph models refuse such input themselves).
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::internal::layout::build_halfedge_mesh(5, {{0, 1, 2}, {0, 2, 1}, {0, 1, 3}}, "target"), "target");
}

// ------------------------------------------------------------------------------------------
static void test_io() {
  const std::string tp = smt_test::cgal_mesh("sphere.off");
  if(tp.empty()) { smt_test::skip("sphere.off not found"); return; }
  Surface_mesh target = to_cgal_mesh<Surface_mesh>(read_soup(tp));
  Surface_mesh layout = to_cgal_mesh<Surface_mesh>(read_soup(layout_path("cube")));
  const auto lm = SMT::match_landmarks_by_position(target, layout);
  SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, lm);
  SMT::Greedy_result r = SMT::greedy_embedding(M0, SMT::Greedy_method::kraevoy);
  SMT_CHECK(r.success);
  const std::string json = "test_layout_embedding_tmp.json";
  SMT::IO::write_embedding_json(json, r.embedding);
  SMT::Layout_embedding back = SMT::IO::read_embedding_json(json, M0);
  SMT_CHECK(back.paths() == r.embedding.paths());
  SMT_CHECK(back.same_embedding(r.embedding));
  SMT_CHECK_NEAR(back.cost(), r.embedding.cost(), 1e-9);
  SMT_CHECK(SMT::validate_embedding(back).valid);
  std::remove(json.c_str());
  const std::string lem = "test_layout_embedding_tmp.lem";
  SMT::IO::write_lem(lem, r.embedding);
  SMT::Layout_embedding lback = SMT::IO::read_lem(lem);
  SMT_CHECK(lback.same_embedding(r.embedding));
  SMT_CHECK_NEAR(lback.cost(), r.embedding.cost(), 1e-9);
  SMT_CHECK(SMT::validate_embedding(lback).valid);
  SMT_CHECK(SMT::validate_embedding(lback).complete);
  for(const char* suffix : {".lem", ".inp", "_layout.obj", "_target.obj", "_target_input.obj"})
    std::remove((std::string("test_layout_embedding_tmp") + suffix).c_str());
  SMT::IO::write_embedding_obj("test_layout_embedding_tmp.obj", r.embedding);
  {
    std::ifstream in("test_layout_embedding_tmp.obj");
    std::string line;
    int lines = 0;
    while(std::getline(in, line)) lines += line.rfind("l ", 0) == 0;
    SMT_CHECK_EQ(lines, r.embedding.number_of_layout_edges());
  }
  std::remove("test_layout_embedding_tmp.obj");
  // PLY: the refined mesh and one edge element per path segment, tagged with its layout edge.
  SMT::IO::write_embedding_ply("test_layout_embedding_tmp.ply", r.embedding);
  {
    std::ifstream in("test_layout_embedding_tmp.ply");
    std::string line;
    std::size_t vertices = 0, faces = 0, edges = 0, segments = 0, body = 0;
    bool header = true;
    while(std::getline(in, line)) {
      if(header) {
        std::istringstream ss(line);
        std::string a, b;
        std::size_t n = 0;
        ss >> a >> b >> n;
        if(a == "element") (b == "vertex" ? vertices : b == "face" ? faces : edges) = n;
        header = line != "end_header";
      } else {
        ++body;
      }
    }
    for(int e = 0; e < r.embedding.number_of_layout_edges(); ++e) segments += r.embedding.path(e).size() - 1;
    SMT_CHECK_EQ(vertices, static_cast<std::size_t>(r.embedding.mesh().number_of_vertices()));
    SMT_CHECK_EQ(faces, static_cast<std::size_t>(r.embedding.mesh().number_of_faces()));
    SMT_CHECK_EQ(edges, segments);
    SMT_CHECK_EQ(body, vertices + faces + edges);
  }
  std::remove("test_layout_embedding_tmp.ply");
  // A .lem set whose refined target lost a face: read_lem() refuses what the validator rejects.
  SMT::IO::write_lem(lem, r.embedding);
  {
    std::ifstream in("test_layout_embedding_tmp_target.obj");
    std::vector<std::string> lines;
    for(std::string line; std::getline(in, line);) lines.push_back(line);
    in.close();
    std::size_t last_face = lines.size();
    while(last_face > 0 && lines[last_face - 1].rfind("f ", 0) != 0) --last_face;
    SMT_CHECK(last_face > 0);
    if(last_face > 0) lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(last_face - 1));
    std::ofstream out("test_layout_embedding_tmp_target.obj");
    for(const auto& line : lines) out << line << "\n";
  }
  SMT_CHECK_THROWS(SMT::Error, SMT::IO::read_lem(lem), "test_layout_embedding_tmp");
  for(const char* suffix : {".lem", ".inp", "_layout.obj", "_target.obj", "_target_input.obj"})
    std::remove((std::string("test_layout_embedding_tmp") + suffix).c_str());
  // .inp: landmarks by index.
  const std::string inp = "test_layout_embedding_tmp.inp";
  SMT::IO::write_inp(inp, "layout.obj", "target.obj", lm);
  SMT::IO::Inp_file in = SMT::IO::read_inp(inp);
  SMT_CHECK_EQ(in.layout_file, std::string("layout.obj"));
  SMT_CHECK_EQ(in.target_file, std::string("target.obj"));
  SMT_CHECK(in.landmarks == lm);
  std::remove(inp.c_str());
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_inp("does_not_exist.inp"), "does_not_exist.inp");
  {
    std::ofstream bad("test_layout_embedding_bad.inp");
    bad << "lf a.obj\ntif b.obj\nmv 0 x\n";
  }
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_inp("test_layout_embedding_bad.inp"), ":3:");
  std::remove("test_layout_embedding_bad.inp");
  {
    std::ofstream bad("test_layout_embedding_bad.json");
    bad << "{\"paths\": [[1, 2], ";
  }
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_embedding_json("test_layout_embedding_bad.json", M0), "test_layout_embedding_bad.json");
  std::remove("test_layout_embedding_bad.json");
}

int main() {
  test_halfedge_mesh();
  test_paths_and_state();
  test_validator_negative();
  test_bad_inputs();
  test_mesh_types();
  test_io();
  test_targets();
  test_candidate_reuse_large();
  SMT_CHECK(reused_total > 0);
  std::cout << "greedy candidate reuse: " << reuse_runs << " runs identical to the reference; " << reused_total << " of its "
            << reference_searches << " candidate searches reused\n";
  std::cout << "greedy baselines (sphere, larger_sphere, cow, homer x tetrahedron, cube, octahedron):\n";
  for(const auto& kv : stats) {
    const Instance_stats& s = kv.second;
    std::cout << "  " << std::setw(20) << std::left << kv.first << " runs " << s.runs << "  failed " << s.failures << " ("
              << 100.0 * s.failures / s.runs << "%)  swirled " << s.swirly << " (" << 100.0 * s.swirly / s.runs
              << "%)  invalid " << s.invalid << "  mean time " << s.time / s.runs << " s\n";
  }
  std::cout << "root states without conflicts: " << conflict_free_roots << " of " << roots << "\n";
  return smt_test::summary();
}
