// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the path smoothing of [PSS01] (thesis 4.3.4, Fig. 4.7c) and of the exact polyline
// validator: smoothed embeddings are valid (both validators), never longer than the input
// beyond the tolerance, identical on Surface_mesh, Polyhedron_3 and OpenMesh; the polyline
// validator rejects crossing and touching polylines; bad inputs.
#include "smt_meshes.h" // mesh types: Surface_mesh, Polyhedron, Open_mesh

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/greedy_embedding.h>
#include <CGAL/Surface_map_topology/smooth_embedding.h>
#include <CGAL/Surface_map_topology/validate_embedding.h>
#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>

#include <smt_test.h>

#include <iomanip>
#include <map>
#include <random>

namespace SMT = CGAL::Surface_map_topology;
using smt_test::Polyhedron;
using smt_test::Surface_mesh;
#ifdef SMT_HAS_OPENMESH
using smt_test::Open_mesh;
#endif

static std::string layout_path(const std::string& name) { return smt_test::test_data("layouts/" + name + ".off"); }

/// Landmarks at extremal points: the layout (around the origin) scaled to the target's
/// bounding box about its center, each vertex matched to the nearest target vertex.
static std::vector<std::size_t> extremal_landmarks(const Surface_mesh& target, Surface_mesh layout) {
  CGAL::Bbox_3 box;
  for(auto v : vertices(target)) box += target.point(v).bbox();
  for(auto v : vertices(layout)) {
    const auto& p = layout.point(v);
    layout.point(v) = smt_test::Point_3(0.5 * (box.xmin() + box.xmax()) + p.x() * (box.xmax() - box.xmin()),
                                        0.5 * (box.ymin() + box.ymax()) + p.y() * (box.ymax() - box.ymin()),
                                        0.5 * (box.zmin() + box.zmax()) + p.z() * (box.zmax() - box.zmin()));
  }
  return SMT::match_landmarks_by_position(target, layout);
}

static SMT::Layout_embedding embed(const SMT::Layout_embedding& M0) {
  const SMT::Greedy_result g = SMT::greedy_embedding(M0, SMT::Greedy_method::shortest_first);
  SMT_CHECK(g.success);
  return g.embedding;
}

// ------------------------------------------------------------------------------------------
// The polyline validator on a hand-made octahedron: a valid pair of paths, then a crossing and
// a touching one.
static void test_polyline_validator() {
  using namespace SMT::internal::layout;
  // Octahedron: 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z.
  Halfedge_mesh oct = build_halfedge_mesh(6, {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                              {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}}, "octahedron");
  oct.point = {{{1, 0, 0}}, {{-1, 0, 0}}, {{0, 1, 0}}, {{0, -1, 0}}, {{0, 0, 1}}, {{0, 0, -1}}};
  SMT::internal::layout::Layout_data tet;
  tet.mesh = build_halfedge_mesh(4, {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {0, 2, 3}}, "tetrahedron");
  const std::vector<int> landmarks{0, 2, 4, 5};  // layout vertex i -> octahedron vertex
  auto layout_edge = [&](int u, int v) {
    for(int e = 0; e < tet.number_of_edges(); ++e)
      if((tet.edge_source(e) == u && tet.edge_target(e) == v) || (tet.edge_source(e) == v && tet.edge_target(e) == u)) return e;
    return -1;
  };
  auto oriented = [&](int e, std::vector<SMT::Surface_point> p) {
    if(p.front() != SMT::Surface_point::vertex(landmarks[tet.edge_source(e)])) std::reverse(p.begin(), p.end());
    return p;
  };
  using SP = SMT::Surface_point;
  const int e23 = layout_edge(2, 3), e01 = layout_edge(0, 1);
  SMT_CHECK(e23 >= 0 && e01 >= 0);
  std::vector<std::vector<SP>> polylines(tet.number_of_edges());
  // +z -> middle of edge (+x, +y) -> -z.
  polylines[e23] = oriented(e23, {SP::vertex(4), SP::edge(0, 2, 0.5), SP::vertex(5)});
  // +x -> -y -> -x -> +y, around the other side: valid.
  polylines[e01] = oriented(e01, {SP::vertex(0), SP::vertex(3), SP::vertex(1), SP::vertex(2)});
  SMT::Embedding_validation v = SMT::validate_polylines(oct, tet, landmarks, polylines);
  SMT_CHECK(v.valid);
  SMT_CHECK(!v.complete);
  // +x -> a point inside face (+x, +y, +z) -> +y: crosses the first path in face 0.
  polylines[e01] = oriented(e01, {SP::vertex(0), SP::face(0, 0.1, 0.5), SP::vertex(2)});
  v = SMT::validate_polylines(oct, tet, landmarks, polylines);
  SMT_CHECK(!v.valid);
  SMT_CHECK(!v.errors.empty() && v.errors.front().find("cross or touch in face 0") != std::string::npos);
  // Crossing inside face 0 by a hair: the exact test still sees it.
  polylines[e01] = oriented(e01, {SP::vertex(0), SP::face(0, 0.5 - 1e-15, 1e-15 * 4), SP::vertex(2)});
  v = SMT::validate_polylines(oct, tet, landmarks, polylines);
  SMT_CHECK(!v.valid);
  // Along the edge (+x, +y) itself: touches the first path's edge point.
  polylines[e01] = oriented(e01, {SP::vertex(0), SP::vertex(2)});
  v = SMT::validate_polylines(oct, tet, landmarks, polylines);
  SMT_CHECK(!v.valid);
  // Through edge points of (+x, +y) on either side of the first path's point: the segment
  // (0.25 -> 0.75) along the edge contains the point 0.5.
  polylines[e01] = oriented(e01, {SP::vertex(0), SP::edge(0, 2, 0.25), SP::edge(0, 2, 0.75), SP::vertex(2)});
  v = SMT::validate_polylines(oct, tet, landmarks, polylines);
  SMT_CHECK(!v.valid);
  // Malformed points and polylines are named.
  polylines[e01] = oriented(e01, {SP::vertex(0), SP::edge(0, 1, 0.5), SP::vertex(2)});  // 0-1 is not an edge
  v = SMT::validate_polylines(oct, tet, landmarks, polylines);
  SMT_CHECK(!v.valid && v.errors.front().find("not adjacent") != std::string::npos);
  polylines[e01] = oriented(e01, {SP::vertex(0), SP::vertex(1), SP::vertex(2)});  // +x and -x share no face
  v = SMT::validate_polylines(oct, tet, landmarks, polylines);
  SMT_CHECK(!v.valid && v.errors.front().find("no common face") != std::string::npos);
  polylines[e01] = oriented(e01, {SP::vertex(0), SP::vertex(4), SP::vertex(2)});  // through a landmark
  v = SMT::validate_polylines(oct, tet, landmarks, polylines);
  SMT_CHECK(!v.valid && v.errors.front().find("landmark") != std::string::npos);
  polylines[e01] = {SP::vertex(3), SP::vertex(2)};  // wrong ends
  v = SMT::validate_polylines(oct, tet, landmarks, polylines);
  SMT_CHECK(!v.valid && v.errors.front().find("does not join") != std::string::npos);
  polylines[e01] = oriented(e01, {SP::vertex(0), SP::face(0, 0.7, 0.4), SP::vertex(2)});  // outside the face
  v = SMT::validate_polylines(oct, tet, landmarks, polylines);
  SMT_CHECK(!v.valid && v.errors.front().find("barycentric") != std::string::npos);
}

// ------------------------------------------------------------------------------------------
struct Reduction_stats {
  int runs = 0;
  double sum_percent = 0, min_percent = 1e300, max_percent = -1e300;
  int accepted = 0, retraced_candidates = 0;
};
static std::map<std::string, Reduction_stats> reductions;

static void check_smoothed(const SMT::Layout_embedding& M, const SMT::Smoothing_result& r, double tol, const std::string& label,
                           const std::string& setting) {
  const SMT::Embedding_validation v = SMT::validate_smoothed_embedding(r);
  SMT_CHECK(v.valid);
  SMT_CHECK(v.complete);
  if(!v.valid) std::cerr << label << " " << setting << ": " << v.errors.front() << std::endl;
  SMT_CHECK_EQ(v.patches_checked, M.number_of_layout_faces());
  bool per_edge = true;
  for(int e = 0; e < M.number_of_layout_edges(); ++e)
    per_edge = per_edge && r.embedding.path_length(e) <= (1 + tol) * M.path_length(e);
  SMT_CHECK(per_edge);
  // Same summation order as the per-edge bound: exact for tolerance 0, one rounding otherwise.
  if(tol == 0) SMT_CHECK_LE(r.output_length(), r.input_length());
  else SMT_CHECK_LE(r.output_length(), (1 + tol) * r.input_length() * (1 + 1e-12));
  SMT_CHECK_NEAR(r.input_length(), M.cost(), 1e-9 * M.cost());
  SMT_CHECK_NEAR(r.output_length(), r.embedding.cost(), 1e-9 * M.cost());
  SMT_CHECK_EQ(r.round_lengths.size(), r.rounds.size() + 1);
  // The polylines on the unrefined target are those of the refined paths.
  SMT_CHECK(r.polylines == SMT::embedding_polylines(r.embedding, SMT::refined_vertex_locations(r.embedding)));
  Reduction_stats& s = reductions[setting];
  const double pct = 100.0 * (1 - r.output_length() / r.input_length());
  ++s.runs;
  s.sum_percent += pct;
  s.min_percent = std::min(s.min_percent, pct);
  s.max_percent = std::max(s.max_percent, pct);
  for(const auto& rd : r.rounds) s.accepted += rd.accepted;
  s.retraced_candidates += r.rounds.empty() ? 0 : M.number_of_layout_edges();
}

static void test_targets() {
  const char* targets[] = {"sphere.off", "cow.off", "homer.off"};
  const char* layouts[] = {"tetrahedron", "cube", "octahedron"};
  for(const char* tn : targets) {
    const std::string tp = smt_test::cgal_mesh_or_skip(tn);
    if(tp.empty()) continue;
    Surface_mesh target;
    SMT::IO::read_surface_mesh(tp, target);
    for(const char* ln : layouts) {
      Surface_mesh layout;
      SMT::IO::read_surface_mesh(layout_path(ln), layout);
      const std::string label = std::string(tn) + "/" + ln;
      const SMT::Layout_embedding M = embed(SMT::make_layout_embedding(target, layout, extremal_landmarks(target, layout)));
      SMT_CHECK(SMT::validate_embedding(M).valid);
      // The polylines of the unsmoothed embedding pass the exact polyline validator.
      const auto loc = SMT::refined_vertex_locations(M);
      SMT_CHECK(SMT::validate_polylines(M.original_target(), M.layout(), M.landmarks(), SMT::embedding_polylines(M, loc)).valid);
      // Plain straight lines of [PSS01], three rounds, tolerance 0 and 2%.
      const auto plain = SMT::smooth_embedding(M);
      check_smoothed(M, plain, 0, label, "pss01, tolerance 0");
      const auto loose = SMT::smooth_embedding(M, SMT::parameters::length_tolerance(0.02));
      check_smoothed(M, loose, 0.02, label, "pss01, tolerance 2%");
      // Pulled taut within the traced strip.
      const auto taut = SMT::smooth_embedding(M, CGAL::parameters::number_of_relaxation_steps(50));
      check_smoothed(M, taut, 0, label, "pss01 + taut, tolerance 0");
      SMT_CHECK_LE(taut.output_length(), taut.input_length());
      const auto tutte = SMT::smooth_embedding(
          M, SMT::parameters::parametrization_weights(SMT::Parametrization_weights::uniform).number_of_iterations(2));
      check_smoothed(M, tutte, 0, label, "tutte, 2 rounds, tolerance 0");
      SMT_CHECK_LE(tutte.rounds.size(), 2u);
      std::cout << label << ": length " << M.cost() << " -> pss01 " << plain.output_length() << ", 2% "
                << loose.output_length() << ", taut " << taut.output_length() << ", tutte " << tutte.output_length() << std::endl;
      for(const auto& n : plain.notes) std::cout << "  note: " << n << std::endl;
      // Random landmarks (fixed seeds): greedy paths are longer and more winding there.
      for(unsigned seed = 1; seed <= 2; ++seed) {
        std::mt19937 rng(7919u * seed + 13u);
        std::vector<std::size_t> lm;
        while(lm.size() < num_vertices(layout)) {
          const std::size_t v = rng() % num_vertices(target);
          if(std::find(lm.begin(), lm.end(), v) == lm.end()) lm.push_back(v);
        }
        SMT::Layout_embedding_options no_orientation;
        no_orientation.check_orientation = false;
        const SMT::Greedy_result g = SMT::greedy_embedding(SMT::make_layout_embedding(target, layout, lm, no_orientation),
                                                           SMT::Greedy_method::shortest_first);
        if(!g.success) continue;  // a reported greedy dead end: nothing to smooth
        const auto rs = SMT::smooth_embedding(g.embedding);
        check_smoothed(g.embedding, rs, 0, label + " seed " + std::to_string(seed), "pss01, random landmarks, tolerance 0");
      }
    }
  }
}

// ------------------------------------------------------------------------------------------
// Same smoothing on Surface_mesh, Polyhedron_3 and OpenMesh.
template <class Mesh>
static SMT::Smoothing_result smoothed_on(const std::string& tp, const Surface_mesh& layout, const std::vector<std::size_t>& lm) {
  Mesh target;
  SMT::IO::read_surface_mesh(tp, target);
  const SMT::Layout_embedding M = embed(SMT::make_layout_embedding(target, layout, lm));
  return SMT::smooth_embedding(M, CGAL::parameters::number_of_relaxation_steps(10));
}

static bool same_result(const SMT::Smoothing_result& a, const SMT::Smoothing_result& b) {
  return a.embedding.paths() == b.embedding.paths() && a.embedding.mesh().to == b.embedding.mesh().to &&
         a.embedding.mesh().point == b.embedding.mesh().point && a.round_lengths == b.round_lengths &&
         a.polylines == b.polylines;
}

static void test_mesh_types() {
  for(const char* tn : {"sphere.off", "cow.off"})
  for(const char* ln : {"tetrahedron", "cube", "octahedron"}) {
    const std::string tp = smt_test::cgal_mesh_or_skip(tn);
    if(tp.empty()) continue;
    Surface_mesh target, layout;
    SMT::IO::read_surface_mesh(tp, target);
    SMT::IO::read_surface_mesh(layout_path(ln), layout);
    const auto lm = extremal_landmarks(target, layout);
    const auto a = smoothed_on<Surface_mesh>(tp, layout, lm);
    const auto b = smoothed_on<Polyhedron>(tp, layout, lm);
    SMT_CHECK(same_result(a, b));
#ifdef SMT_HAS_OPENMESH
    const auto c = smoothed_on<Open_mesh>(tp, layout, lm);
    SMT_CHECK(same_result(a, c));
#else
    smt_test::skip("OpenMesh not available");
#endif
    // Deterministic: a second run gives the same result.
    SMT_CHECK(same_result(a, smoothed_on<Surface_mesh>(tp, layout, lm)));
  }
}

// ------------------------------------------------------------------------------------------
// Layout_embedding::split_target_edge_at: position, numbering, refusals.
static void test_split_at() {
  const std::string tp = smt_test::cgal_mesh_or_skip("sphere.off");
  if(tp.empty()) return;
  Surface_mesh target, layout;
  SMT::IO::read_surface_mesh(tp, target);
  SMT::IO::read_surface_mesh(layout_path("tetrahedron"), layout);
  SMT::Layout_embedding M = embed(SMT::make_layout_embedding(target, layout, extremal_landmarks(target, layout)));
  const auto& T = M.mesh();
  int u = -1, v = -1;
  for(int e = 0; e < T.number_of_edges() && u < 0; ++e)
    if(!M.is_edge_embedded(e)) { u = T.to[2 * e + 1]; v = T.to[2 * e]; }
  const int nv = T.number_of_vertices(), ne = T.number_of_edges();
  const auto pu = T.point[u], pv = T.point[v];
  const int m = M.split_target_edge_at(u, v, 0.25);
  SMT_CHECK_EQ(m, nv);
  SMT_CHECK_EQ(M.mesh().number_of_edges(), ne + 3);
  for(int k = 0; k < 3; ++k) SMT_CHECK_EQ(M.mesh().point[m][k], 0.75 * pu[k] + 0.25 * pv[k]);
  SMT_CHECK(M.mesh().find_halfedge(u, m) >= 0 && M.mesh().find_halfedge(m, v) >= 0 && M.mesh().find_halfedge(u, v) < 0);
  SMT_CHECK(SMT::validate_embedding(M).valid);
  // The location of the new vertex on the unrefined target is the edge point at 1/4.
  const SMT::Surface_point loc = SMT::refined_vertex_locations(M)[m];
  SMT_CHECK(loc.type == SMT::Surface_point::ON_EDGE || loc.type == SMT::Surface_point::IN_FACE);
  SMT_CHECK_THROWS(SMT::Invalid_input, M.split_target_edge_at(u, m, 1.0), "not in (0, 1)");
  SMT_CHECK_THROWS(SMT::Invalid_input, M.split_target_edge_at(u, v, 0.5), "not adjacent");
  const auto& p = M.path(0);
  SMT_CHECK_THROWS(SMT::Invalid_input, M.split_target_edge_at(p[0], p[1], 0.5), "embedded");
}

static void test_bad_inputs() {
  const std::string tp = smt_test::cgal_mesh_or_skip("sphere.off");
  if(tp.empty()) return;
  Surface_mesh target, layout;
  SMT::IO::read_surface_mesh(tp, target);
  SMT::IO::read_surface_mesh(layout_path("tetrahedron"), layout);
  const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, extremal_landmarks(target, layout));
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::smooth_embedding(M0), "not complete");
  const SMT::Layout_embedding M = embed(M0);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::smooth_embedding(M, SMT::parameters::length_tolerance(-0.5)), "non-negative");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::smooth_embedding(M, CGAL::parameters::number_of_iterations(-1)), "negative");
  // Zero rounds: the input unchanged.
  const auto r = SMT::smooth_embedding(M, CGAL::parameters::number_of_iterations(0));
  SMT_CHECK(r.embedding.paths() == M.paths());
  SMT_CHECK_EQ(r.round_lengths.size(), 1u);
  // A smoothed polyline made to cross itself inside a face: where it crosses face f from edge
  // point P to edge point Q, route it P -> Q2 -> P2 -> Q with P2, Q2 farther from the common
  // vertex of the two edges; segments P-Q2 and P2-Q cross in f (an X).
  SMT::Smoothing_result bad = SMT::smooth_embedding(M, CGAL::parameters::number_of_relaxation_steps(10));
  SMT_CHECK(SMT::validate_smoothed_embedding(bad).valid);
  using SP = SMT::Surface_point;
  bool made = false;
  for(auto& P : bad.polylines) {
    for(std::size_t k = 0; k + 1 < P.size() && !made; ++k) {
      const SP x = P[k], y = P[k + 1];
      if(x.type != SP::ON_EDGE || y.type != SP::ON_EDGE) continue;
      int w = -1;
      for(int c : {x.a, x.b})
        if(c == y.a || c == y.b) w = c;
      if(w < 0) continue;
      auto farther = [w](const SP& p) {
        const int other = p.a == w ? p.b : p.a;
        const double from_w = p.a == w ? p.s : 1 - p.s;
        return SP::edge(w, other, 0.5 * (from_w + 1));
      };
      P.insert(P.begin() + static_cast<std::ptrdiff_t>(k) + 1, {farther(y), farther(x)});
      made = true;
    }
    if(made) break;
  }
  SMT_CHECK(made);
  const SMT::Embedding_validation v = SMT::validate_smoothed_embedding(bad);
  SMT_CHECK(!v.valid);
  bool named = false;
  for(const auto& s : v.errors) named = named || s.find("intersect in face") != std::string::npos;
  SMT_CHECK(named);
}

int main() {
  test_polyline_validator();
  test_split_at();
  test_bad_inputs();
  test_mesh_types();
  test_targets();
  std::cout << "length reduction by smoothing (extremal landmarks, shortest-first greedy input):\n";
  for(const auto& kv : reductions) {
    const Reduction_stats& s = kv.second;
    std::cout << "  " << std::setw(28) << std::left << kv.first << " runs " << s.runs << ", mean " << std::fixed
              << std::setprecision(2) << s.sum_percent / std::max(1, s.runs) << "% shorter (min " << s.min_percent << "%, max "
              << s.max_percent << "%), paths replaced " << s.accepted << std::defaultfloat << std::endl;
  }
  return smt_test::summary();
}
