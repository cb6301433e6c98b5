// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Layout embedding into targets with boundary (thesis 4.1, issue 4): disks cut from CGAL's
// sample meshes and a planar grid, a sphere with two holes. Every method (greedy baselines and
// branch-and-bound) returns a valid embedding or a reported failure; the validator caps every
// boundary loop virtually and reports which layout face holds it; results are identical on
// Surface_mesh, Polyhedron_3 and OpenMesh; round trips; bad inputs; brute-force agreement.
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/IO/polygon_soup_io.h>

#include "smt_insertion_orders.h"
#include "smt_meshes.h" // mesh types: Surface_mesh, Polyhedron, Open_mesh
#include "smt_soup.h"
#include "smt_random_landmarks.h"

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/branch_and_bound.h>
#include <CGAL/Surface_map_topology/greedy_embedding.h>
#include <CGAL/Surface_map_topology/shortest_paths.h>
#include <CGAL/Surface_map_topology/validate_embedding.h>
#include <CGAL/Surface_map_topology/IO/layout_embedding_io.h>

#include <smt_test.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>

namespace SMT = CGAL::Surface_map_topology;
using Point = smt_test::Point_3;
using smt_test::Polyhedron;
using smt_test::Surface_mesh;
#ifdef SMT_HAS_OPENMESH
using smt_test::Open_mesh;
#endif
using SMT::internal::layout::Halfedge_mesh;

namespace {

using smt_test::Soup;
using smt_test::read_soup;
using smt_test::to_cgal_mesh;
#ifdef SMT_HAS_OPENMESH
using smt_test::to_open_mesh;
#endif

// Removes the faces whose vertices all lie beyond the plane coordinate[axis] = lo + t (hi - lo)
// (a cap of the mesh, or two caps with `both_ends`), dropping the unused vertices.
Soup cut(const Soup& s, int axis, double t, bool both_ends = false) {
  double lo = 1e300, hi = -1e300;
  for(const Point& p : s.points) { lo = std::min(lo, p[axis]); hi = std::max(hi, p[axis]); }
  const double above = lo + t * (hi - lo), below = lo + (1 - t) * (hi - lo);
  Soup r;
  std::vector<std::size_t> id(s.points.size(), static_cast<std::size_t>(-1));
  for(const auto& poly : s.polygons) {
    bool up = true, down = both_ends;
    for(std::size_t v : poly) { up = up && s.points[v][axis] > above; down = down && s.points[v][axis] < below; }
    if(up || down) continue;
    std::vector<std::size_t> q;
    for(std::size_t v : poly) {
      if(id[v] == static_cast<std::size_t>(-1)) { id[v] = r.points.size(); r.points.push_back(s.points[v]); }
      q.push_back(id[v]);
    }
    r.polygons.push_back(q);
  }
  return r;
}

// A planar n x n grid of squares split into triangles (a disk in the plane z = 0, normal +z).
Soup grid_disk(int n) {
  Soup s;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) s.points.emplace_back(double(i) / n, double(j) / n, 0.0);
  auto id = [n](int i, int j) { return static_cast<std::size_t>(j * (n + 1) + i); };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      // Alternate the diagonals so that the grid has no preferred direction.
      if((i + j) % 2 == 0) {
        s.polygons.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        s.polygons.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        s.polygons.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        s.polygons.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  return s;
}

std::string layout_path(const std::string& name) { return smt_test::test_data("layouts/" + name + ".off"); }

using smt_tool::random_landmarks;

SMT::Layout_embedding_options disk_options() {
  SMT::Layout_embedding_options o;
  o.check_orientation = false;  // random landmarks: the layout geometry is unrelated to the target
  o.allow_target_boundary = true;
  return o;
}

SMT::Branch_and_bound_settings bnb_settings() {
  SMT::Branch_and_bound_settings s;
  s.time_limit = 60;   // a safety net only: the state limit keeps the runs deterministic
  s.max_states = 400;
  s.progress = false;
  return s;
}

// The layout face holding each boundary loop, recomputed from the embedder's own face
// patches (not from the validator): the face whose patch contains a face across an unembedded
// boundary edge of the loop; -1 if paths cover the whole loop.
std::vector<int> outer_faces_from_patches(const SMT::Layout_embedding& M) {
  const Halfedge_mesh& m = M.mesh();
  std::vector<int> face_owner(m.number_of_faces(), -1);
  for(int f = 0; f < M.number_of_layout_faces(); ++f)
    for(int g : M.face_patch(f)) face_owner[g] = f;
  std::vector<int> out;
  for(const auto& loop : SMT::internal::layout::boundary_loop_halfedges(m)) {
    int owner = -1;
    for(int h : loop)
      if(!M.is_edge_embedded(Halfedge_mesh::edge(h))) { owner = face_owner[m.face[h ^ 1]]; break; }
    out.push_back(owner);
  }
  return out;
}

struct Method_stats {
  int runs = 0, solved = 0, failed = 0;
};
std::map<std::string, Method_stats> stats;

// Checks one result: a complete embedding accepted by the validator, with the boundary loops
// in the faces the patches say, or a reported failure.
void check_result(const SMT::Layout_embedding& E, bool success, const std::string& status, const std::string& label,
                  const std::string& method) {
  Method_stats& st = stats[method];
  ++st.runs;
  SMT_CHECK(!status.empty());
  if(!success) {
    ++st.failed;
    std::cout << label << " " << method << ": reported failure: " << status << std::endl;
    return;
  }
  ++st.solved;
  const SMT::Embedding_validation v = SMT::validate_embedding(E);
  SMT_CHECK(v.valid && v.complete);
  if(!v.valid) std::cerr << label << " " << method << ": " << v.errors.front() << std::endl;
  SMT_CHECK_EQ(v.patches_checked, E.number_of_layout_faces());
  const int loops = SMT::internal::layout::count_boundary_loops(E.original_target());
  SMT_CHECK_EQ(static_cast<int>(v.boundary_faces.size()), loops);
  const std::vector<int> from_patches = outer_faces_from_patches(E);
  for(int k = 0; k < static_cast<int>(v.boundary_faces.size()); ++k) {
    SMT_CHECK(v.boundary_faces[k] >= 0 && v.boundary_faces[k] < E.number_of_layout_faces());
    if(from_patches[k] >= 0) SMT_CHECK_EQ(v.boundary_faces[k], from_patches[k]);
  }
  // The working copy keeps the user's vertices first, unchanged: no apex, no cap.
  const Halfedge_mesh& T = E.original_target();
  SMT_CHECK_EQ(SMT::internal::layout::count_boundary_loops(E.mesh()), loops);
  bool same = true;
  for(int u = 0; u < T.number_of_vertices(); ++u) same = same && E.mesh().point[u] == T.point[u];
  SMT_CHECK(same);
}

void run_all_methods(const SMT::Layout_embedding& M0, const std::string& label) {
  for(SMT::Greedy_method m : {SMT::Greedy_method::shortest_first, SMT::Greedy_method::praun, SMT::Greedy_method::kraevoy,
                              SMT::Greedy_method::schreiner}) {
    SMT::Greedy_result r;
    bool threw = false;
    try {
      r = SMT::greedy_embedding(M0, m);
    } catch(const std::exception& e) {
      threw = true;
      std::cerr << label << " " << SMT::greedy_method_name(m) << " threw " << e.what() << std::endl;
    }
    SMT_CHECK(!threw);
    if(!threw) check_result(r.embedding, r.success, r.status, label, SMT::greedy_method_name(m));
    if(!threw && !r.success) SMT_CHECK(r.status.find("dead end") != std::string::npos);
  }
  SMT::Branch_and_bound_result b;
  bool threw = false;
  try {
    b = SMT::branch_and_bound_embedding(M0, bnb_settings());
  } catch(const std::exception& e) {
    threw = true;
    std::cerr << label << " bnb threw " << e.what() << std::endl;
  }
  SMT_CHECK(!threw);
  if(!threw) check_result(b.embedding, b.found, b.status, label, "bnb");
}

struct Disk_target {
  std::string name;
  Soup soup;
};

std::vector<Disk_target> disk_targets() {
  std::vector<Disk_target> out;
  for(const char* name : {"sphere.off", "cow.off"}) {
    const std::string p = smt_test::cgal_mesh(name);
    if(p.empty()) { smt_test::skip(std::string("CGAL mesh ") + name + " not found"); continue; }
    out.push_back({std::string(name) + " cut", cut(read_soup(p), name == std::string("cow.off") ? 0 : 2, 0.8)});
  }
  out.push_back({"grid 12x12", grid_disk(12)});
  return out;
}

// ------------------------------------------------------------------------------------------
void test_disk_topology_of_inputs() {
  for(const Disk_target& d : disk_targets()) {
    const Surface_mesh t = to_cgal_mesh<Surface_mesh>(d.soup);
    const Halfedge_mesh T = SMT::internal::layout::face_graph_to_halfedge_mesh(t, CGAL::parameters::default_values(), d.name);
    SMT_CHECK_EQ(SMT::internal::layout::count_boundary_loops(T), 1);
    SMT_CHECK_EQ(SMT::internal::layout::genus(T), 0);
    SMT_CHECK_EQ(SMT::internal::layout::count_components(T), 1);
  }
}

void test_all_methods_on_disks() {
  for(const Disk_target& d : disk_targets()) {
    const Surface_mesh target = to_cgal_mesh<Surface_mesh>(d.soup);
    for(const char* ln : {"tetrahedron", "cube"}) {
      const Surface_mesh layout = to_cgal_mesh<Surface_mesh>(read_soup(layout_path(ln)));
      const int seeds = std::string(ln) == "cube" ? 4 : 6;
      for(int seed = 0; seed < seeds; ++seed) {
        const auto lm = random_landmarks(num_vertices(target), num_vertices(layout), 7919u * seed + 3u);
        const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, lm, disk_options());
        SMT_CHECK(SMT::validate_embedding(M0).valid);
        run_all_methods(M0, d.name + "/" + ln + " seed " + std::to_string(seed));
      }
    }
  }
  // A sphere with two holes: one virtual cap per loop.
  const std::string p = smt_test::cgal_mesh("sphere.off");
  if(p.empty()) return;
  const Surface_mesh two = to_cgal_mesh<Surface_mesh>(cut(read_soup(p), 2, 0.85, true));
  const Surface_mesh cube = to_cgal_mesh<Surface_mesh>(read_soup(layout_path("cube")));
  for(int seed = 0; seed < 3; ++seed) {
    const auto lm = random_landmarks(num_vertices(two), 8, 31u * seed + 5u);
    const SMT::Layout_embedding M0 = SMT::make_layout_embedding(two, cube, lm, disk_options());
    SMT_CHECK_EQ(SMT::internal::layout::count_boundary_loops(M0.original_target()), 2);
    run_all_methods(M0, "sphere two holes/cube seed " + std::to_string(seed));
  }
}

// Landmarks by position with the orientation check: the capped volume orients a disk.
void test_orientation_of_disks() {
  const std::string p = smt_test::cgal_mesh("sphere.off");
  if(p.empty()) { smt_test::skip("sphere.off not found"); return; }
  const Surface_mesh target = to_cgal_mesh<Surface_mesh>(cut(read_soup(p), 2, 0.8));
  const Soup ls = read_soup(layout_path("cube"));
  const Surface_mesh layout = to_cgal_mesh<Surface_mesh>(ls);
  SMT::Layout_embedding_options o;
  o.allow_target_boundary = true;
  const auto lm = SMT::match_landmarks_by_position(target, layout);
  const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, lm, o);
  run_all_methods(M0, "sphere cut/cube extremal");
  // The reversed layout is refused by the capped-volume test, and accepted when flipped.
  Soup rev = ls;
  for(auto& poly : rev.polygons) std::reverse(poly.begin(), poly.end());
  const Surface_mesh rlayout = to_cgal_mesh<Surface_mesh>(rev);
  bool refused = false;
  try {
    SMT::make_layout_embedding(target, rlayout, lm, o);
  } catch(const SMT::Invalid_input& e) {
    refused = std::string(e.what()).find("orientation mismatch") != std::string::npos;
  }
  SMT_CHECK(refused);
  o.flip_layout_orientation = true;
  SMT_CHECK(SMT::make_layout_embedding(target, rlayout, lm, o).number_of_layout_edges() == 12);
}

// ------------------------------------------------------------------------------------------
// Same results on Surface_mesh, Polyhedron_3 (with ids) and OpenMesh.
struct Run_result {
  std::vector<bool> success;
  std::vector<std::vector<std::vector<int>>> paths;
  std::vector<std::vector<int>> meshes;
};

template <class Mesh>
Run_result results_on(const Mesh& target, const Surface_mesh& layout, const std::vector<std::size_t>& lm) {
  Run_result out;
  const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, lm, disk_options());
  auto keep = [&](bool ok, const SMT::Layout_embedding& E) {
    out.success.push_back(ok);
    out.paths.push_back(E.paths());
    out.meshes.push_back(E.mesh().to);
  };
  for(SMT::Greedy_method m : {SMT::Greedy_method::shortest_first, SMT::Greedy_method::praun, SMT::Greedy_method::kraevoy,
                              SMT::Greedy_method::schreiner}) {
    const SMT::Greedy_result r = SMT::greedy_embedding(M0, m);
    keep(r.success, r.embedding);
  }
  const SMT::Branch_and_bound_result b = SMT::branch_and_bound_embedding(M0, bnb_settings());
  keep(b.found, b.embedding);
  return out;
}

bool same(const Run_result& a, const Run_result& b) {
  return a.success == b.success && a.paths == b.paths && a.meshes == b.meshes;
}

void test_mesh_types() {
  for(const Disk_target& d : disk_targets()) {
    if(d.name == "cow.off cut") continue;  // the sphere and the grid suffice here
    const Surface_mesh layout = to_cgal_mesh<Surface_mesh>(read_soup(layout_path("cube")));
    const auto lm = random_landmarks(d.soup.points.size(), 8, 2024u);
    const Run_result ref = results_on(to_cgal_mesh<Surface_mesh>(d.soup), layout, lm);
    SMT_CHECK_EQ(ref.success.size(), std::size_t(5));
    Polyhedron poly = to_cgal_mesh<Polyhedron>(d.soup);
    CGAL::set_halfedgeds_items_id(poly);
    SMT_CHECK(same(ref, results_on(poly, layout, lm)));
#ifdef SMT_HAS_OPENMESH
    SMT_CHECK(same(ref, results_on(to_open_mesh(d.soup), layout, lm)));
#else
    smt_test::skip("OpenMesh not available");
#endif
  }
}

// ------------------------------------------------------------------------------------------
// The boundary loop of the grid, as vertex indices in order.
std::vector<int> boundary_cycle(const Halfedge_mesh& m) {
  std::vector<int> c;
  const auto loops = SMT::internal::layout::boundary_loop_halfedges(m);
  for(int h : loops.front()) c.push_back(m.from(h));
  return c;
}

void test_validator_on_disks() {
  const Surface_mesh grid = to_cgal_mesh<Surface_mesh>(grid_disk(8));
  const Surface_mesh tet = to_cgal_mesh<Surface_mesh>(read_soup(layout_path("tetrahedron")));
  const Halfedge_mesh G = SMT::internal::layout::face_graph_to_halfedge_mesh(grid, CGAL::parameters::default_values(), "grid");
  const std::vector<int> ring = boundary_cycle(G);
  const int nb = static_cast<int>(ring.size());
  SMT_CHECK_EQ(nb, 32);
  // Three landmarks on the boundary and one inside: a valid embedding exists, with the hole in
  // the face of the three boundary landmarks.
  std::vector<std::size_t> lm3 = {static_cast<std::size_t>(ring[0]), static_cast<std::size_t>(ring[nb / 3]),
                                  static_cast<std::size_t>(ring[2 * nb / 3]), 4 * 9 + 4};
  const SMT::Layout_embedding M3 = SMT::make_layout_embedding(grid, tet, lm3, disk_options());
  const SMT::Greedy_result r = SMT::greedy_embedding(M3, SMT::Greedy_method::shortest_first);
  SMT_CHECK(r.success);
  if(r.success) {
    const SMT::Embedding_validation v = SMT::validate_embedding(r.embedding);
    SMT_CHECK(v.valid && v.complete);
    SMT_CHECK_EQ(v.boundary_faces.size(), std::size_t(1));
    // The face holding the hole has the three boundary landmarks as its corners.
    if(v.boundary_faces.size() == 1) {
      const auto& L = M3.layout().mesh;
      std::set<int> corners;
      int lh = L.face_he[v.boundary_faces[0]];
      do { corners.insert(L.from(lh)); lh = L.next[lh]; } while(lh != L.face_he[v.boundary_faces[0]]);
      SMT_CHECK(corners == std::set<int>({0, 1, 2}));
    }
    // Without the virtual cap the patch around the hole is an annulus: its open cell has Euler
    // characteristic 0, which the capped validation turns into a disk.
    const auto patch = r.embedding.face_patch(v.boundary_faces.empty() ? 0 : v.boundary_faces[0]);
    SMT_CHECK(!patch.empty());
    {
      const Halfedge_mesh& m = r.embedding.mesh();
      std::vector<char> in(m.number_of_faces(), 0);
      for(int g : patch) in[g] = 1;
      long chi = static_cast<long>(patch.size());
      for(int ed = 0; ed < m.number_of_edges(); ++ed)
        if(!r.embedding.is_edge_embedded(ed) && ((m.face[2 * ed] >= 0 && in[m.face[2 * ed]]) || (m.face[2 * ed + 1] >= 0 && in[m.face[2 * ed + 1]])))
          --chi;
      for(int u = 0; u < m.number_of_vertices(); ++u) {
        if(r.embedding.is_vertex_blocked(u)) continue;
        bool touches = false;
        int h = m.vertex_out[u];
        do { touches = touches || (m.face[h] >= 0 && in[m.face[h]]); h = m.ccw(h); } while(h != m.vertex_out[u]);
        if(touches) ++chi;
      }
      SMT_CHECK_EQ(chi, 0L);
    }
    // Mirrored rotation at the landmarks: the validator rejects it (the check can fail).
    SMT::internal::layout::Layout_data mirrored = r.embedding.layout();
    mirrored.mesh = SMT::internal::layout::flipped(r.embedding.layout().mesh);
    std::vector<std::vector<int>> mpaths(mirrored.number_of_edges());
    for(int e = 0; e < mirrored.number_of_edges(); ++e)
      for(int f = 0; f < r.embedding.number_of_layout_edges(); ++f) {
        const auto& lay = r.embedding.layout();
        if(lay.edge_source(f) == mirrored.edge_source(e) && lay.edge_target(f) == mirrored.edge_target(e)) mpaths[e] = r.embedding.path(f);
        if(lay.edge_source(f) == mirrored.edge_target(e) && lay.edge_target(f) == mirrored.edge_source(e))
          mpaths[e] = std::vector<int>(r.embedding.path(f).rbegin(), r.embedding.path(f).rend());
      }
    const auto vm = SMT::validate_embedding(r.embedding.mesh(), mirrored, r.embedding.landmarks(), mpaths);
    SMT_CHECK(!vm.valid && vm.errors.front().find("cyclic order") != std::string::npos);
  }
  // A hand-made path that jumps across the hole between two boundary landmarks (through the
  // cap, outside the target) is rejected, naming the boundary.
  std::vector<std::vector<int>> paths(M3.number_of_layout_edges());
  for(int e = 0; e < M3.number_of_layout_edges(); ++e) {
    const int a = M3.layout().edge_source(e), b = M3.layout().edge_target(e);
    if(a < 3 && b < 3) { paths[e] = {M3.landmark(a), M3.landmark(b)}; break; }
  }
  const auto vj = SMT::validate_embedding(M3.mesh(), M3.layout(), M3.landmarks(), paths);
  SMT_CHECK(!vj.valid && vj.errors.front().find("cross the hole") != std::string::npos);
  // Four landmarks on the boundary: every face of the tetrahedron is a triangle, but the face
  // holding the hole would need all four on its border, so no embedding exists. Every method
  // reports a failure; the search space is small enough for bnb to exhaust it.
  std::vector<std::size_t> lm4;
  for(int k = 0; k < 4; ++k) lm4.push_back(static_cast<std::size_t>(ring[k * nb / 4 + 1]));
  const SMT::Layout_embedding M4 = SMT::make_layout_embedding(grid, tet, lm4, disk_options());
  for(SMT::Greedy_method m : {SMT::Greedy_method::shortest_first, SMT::Greedy_method::praun, SMT::Greedy_method::kraevoy,
                              SMT::Greedy_method::schreiner}) {
    const SMT::Greedy_result g = SMT::greedy_embedding(M4, m);
    SMT_CHECK(!g.success && g.status.find("dead end") != std::string::npos);
  }
  SMT::Branch_and_bound_settings s = bnb_settings();
  s.max_states = 0;
  s.path_model = SMT::Path_model::original_midpoints;
  const SMT::Branch_and_bound_result b4 = SMT::branch_and_bound_embedding(M4, s);
  SMT_CHECK(!b4.found);
  std::cout << "four boundary landmarks: bnb " << b4.status << " after " << b4.states_explored << " states" << std::endl;
}

// ------------------------------------------------------------------------------------------
// Brute force over all insertion orders (sound path model) against bnb with gap 0.
double brute_force(const SMT::Layout_embedding& M, SMT::Embedding_path_search& search, long& leaves) {
  return smt_test::cheapest_completion(M, search, leaves, [](const SMT::Layout_embedding&, double) {});
}

void test_bnb_brute_force() {
  const Surface_mesh grid = to_cgal_mesh<Surface_mesh>(grid_disk(6));
  const Surface_mesh tet = to_cgal_mesh<Surface_mesh>(read_soup(layout_path("tetrahedron")));
  int agree = 0;
  for(int seed = 0; seed < 3; ++seed) {
    const auto lm = random_landmarks(num_vertices(grid), 4, 101u * seed + 9u);
    const SMT::Layout_embedding M0 = SMT::make_layout_embedding(grid, tet, lm, disk_options());
    SMT::Embedding_path_search search(SMT::Path_model::original_midpoints);
    long leaves = 0;
    const double best = brute_force(M0, search, leaves);
    SMT::Branch_and_bound_settings s;
    s.relative_gap = 0;
    s.path_model = SMT::Path_model::original_midpoints;
    s.complete_dead_ends = false;
    s.greedy_initialization = false;
    s.time_limit = 60;
    s.progress = false;
    const SMT::Branch_and_bound_result b = SMT::branch_and_bound_embedding(M0, s);
    SMT_CHECK_EQ(b.found, std::isfinite(best));
    if(b.found) {
      SMT_CHECK(b.proven);
      SMT_CHECK_NEAR(b.cost, best, 1e-9 * best);
      if(std::abs(b.cost - best) <= 1e-9 * best) ++agree;
      SMT_CHECK(SMT::validate_embedding(b.embedding).valid);
    }
    std::cout << "grid 6x6/tetrahedron seed " << seed << ": brute force " << best << " over " << leaves << " leaves, bnb "
              << b.cost << " (" << b.status << ")" << std::endl;
  }
  std::cout << "bnb agrees with brute force on " << agree << " of 3 disk instances" << std::endl;
}

// ------------------------------------------------------------------------------------------
void test_bad_inputs() {
  const Surface_mesh tet = to_cgal_mesh<Surface_mesh>(read_soup(layout_path("tetrahedron")));
  const Surface_mesh grid = to_cgal_mesh<Surface_mesh>(grid_disk(4));
  const std::vector<std::size_t> lm = {0, 4, 20, 12};
  auto message = [&](const auto& target, const auto& layout, const SMT::Layout_embedding_options& o) {
    try {
      SMT::make_layout_embedding(target, layout, lm, o);
    } catch(const SMT::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // Without the option, targets with boundary are refused, naming the option.
  SMT::Layout_embedding_options closed_only;
  closed_only.check_orientation = false;
  SMT_CHECK(message(grid, tet, closed_only).find("allow_target_boundary") != std::string::npos);
  SMT_CHECK(message(grid, tet, closed_only).find("1 boundary loop") != std::string::npos);
  // A torus with a hole (genus 1 once capped) against a sphere layout.
  Soup torus;
  {
    const auto t = smt_test::torus_soup(12, 8);
    for(const auto& p : t.points) torus.points.emplace_back(p[0], p[1], p[2]);
    for(const auto& poly : t.polygons) torus.polygons.push_back(std::vector<std::size_t>(poly.begin(), poly.end()));
    torus.polygons.erase(torus.polygons.begin(), torus.polygons.begin() + 2);  // one quad removed: a hole
  }
  const Surface_mesh holed_torus = to_cgal_mesh<Surface_mesh>(torus);
  const std::string mt = message(holed_torus, tet, disk_options());
  SMT_CHECK(mt.find("Euler characteristic mismatch") != std::string::npos && mt.find("boundary loop capped") != std::string::npos &&
            mt.find("genus 1") != std::string::npos);
  // An open layout is refused although its capped Euler characteristic matches.
  Soup open_tet = read_soup(layout_path("tetrahedron"));
  open_tet.polygons.pop_back();
  const Surface_mesh open_layout = to_cgal_mesh<Surface_mesh>(open_tet);
  SMT_CHECK(message(grid, open_layout, disk_options()).find("boundary mismatch: the layout has 1 boundary loop") != std::string::npos);
}

// ------------------------------------------------------------------------------------------
std::size_t ply_vertex_count(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  while(std::getline(in, line))
    if(line.rfind("element vertex ", 0) == 0) return static_cast<std::size_t>(std::stoul(line.substr(15)));
  return 0;
}

void test_io_round_trips() {
  const std::string p = smt_test::cgal_mesh("sphere.off");
  if(p.empty()) { smt_test::skip("sphere.off not found"); return; }
  const Surface_mesh target = to_cgal_mesh<Surface_mesh>(cut(read_soup(p), 2, 0.8));
  const Surface_mesh cube = to_cgal_mesh<Surface_mesh>(read_soup(layout_path("cube")));
  // The first of a few fixed seeds that the shortest-first method solves.
  SMT::Layout_embedding M0;
  SMT::Greedy_result r;
  for(unsigned seed = 77; seed < 87 && !r.success; ++seed) {
    M0 = SMT::make_layout_embedding(target, cube, random_landmarks(num_vertices(target), 8, seed), disk_options());
    r = SMT::greedy_embedding(M0, SMT::Greedy_method::shortest_first);
  }
  SMT_CHECK(r.success);
  if(!r.success) return;
  const std::string dir = (std::filesystem::temp_directory_path() / "smt_test_disk_targets").string();
  std::filesystem::create_directories(dir);
  SMT::IO::write_embedding_json(dir + "/e.json", r.embedding);
  const SMT::Layout_embedding J = SMT::IO::read_embedding_json(dir + "/e.json", M0);
  SMT_CHECK(J.paths() == r.embedding.paths());
  SMT_CHECK(J.mesh().to == r.embedding.mesh().to);
  SMT::IO::write_lem(dir + "/e.lem", r.embedding);
  const SMT::Layout_embedding L = SMT::IO::read_lem(dir + "/e.lem");
  SMT_CHECK(L.same_embedding(r.embedding));
  SMT_CHECK_EQ(SMT::internal::layout::count_boundary_loops(L.original_target()), 1);
  SMT_CHECK(SMT::validate_embedding(L).valid);
  // Exported geometry: the refined target as is (no apex, no cap faces).
  SMT::IO::write_embedding_ply(dir + "/e.ply", r.embedding);
  SMT_CHECK_EQ(ply_vertex_count(dir + "/e.ply"), static_cast<std::size_t>(r.embedding.mesh().number_of_vertices()));
  std::filesystem::remove_all(dir);
}

} // namespace

int main() {
  test_disk_topology_of_inputs();
  test_all_methods_on_disks();
  test_orientation_of_disks();
  test_mesh_types();
  test_validator_on_disks();
  test_bnb_brute_force();
  test_bad_inputs();
  test_io_round_trips();
  for(const auto& [name, st] : stats)
    std::cout << "disk targets, " << name << ": solved " << st.solved << " of " << st.runs << ", reported failures " << st.failed
              << std::endl;
  return smt_test::summary();
}
