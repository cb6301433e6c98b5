// Tests of compatible cut graphs (thesis 5.5.4): loop systems on A and B in the classes e_i
// and M e_i with the same cyclic order at the roots, their overlay into a homeomorphism, and
// the self-consistency check that the homology map inferred from the constructed map is M,
// on CGAL::Surface_mesh, CGAL::Polyhedron_3 and OpenMesh; bad inputs.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_meshes.h"
#include "smt_test.h"

#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/compatible_cut_graph.h>
#include <CGAL/Surface_map_topology/mapping_class.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>

namespace SMT = CGAL::Surface_map_topology;
using smt_test::Open_mesh;
using smt_test::Polyhedron;
using smt_test::Surface_mesh;

namespace {

template <class Mesh>
bool load(const std::string& path, Mesh& mesh) {
  try {
    SMT::IO::read_surface_mesh(path, mesh, true);
    return true;
  } catch(const SMT::Error& e) {
    std::cerr << e.what() << std::endl;
    return false;
  }
}

// Independent checks of one loop system: closed walks at the root, no vertex twice (the root
// apart), no vertex shared by two loops, 4g distinct ends.
bool loops_simple_and_disjoint(const SMT::Cut_loop_system& s) {
  std::set<std::array<double, 3>> seen;
  std::set<std::array<double, 3>> ends;
  for(const auto& p : s.polylines) {
    if(p.size() < 3 || p.front() != p.back()) return false;
    for(std::size_t k = 1; k + 1 < p.size(); ++k)
      if(p[k] == p.front() || !seen.insert(p[k]).second) return false;
    ends.insert(p[1]);
    ends.insert(p[p.size() - 2]);
  }
  return ends.size() == 2 * s.polylines.size();
}

// Runs the construction for the map F and checks everything the result claims.
template <class Mesh>
SMT::Compatible_cut_graph_result check_map(const Mesh& a, const Mesh& b, const SMT::Vertex_to_point_map& F, const std::string& name,
                                           bool check_inverse) {
  std::cerr << "== " << name << std::endl;
  const SMT::Compatible_cut_graph_result r = SMT::compatible_cut_graph(a, b, F, SMT::parameters::time_limit(60.0));
  SMT_CHECK(r.success);
  if(!r.success) {
    std::cerr << name << ": " << r.status << std::endl;
    return r;
  }
  SMT_CHECK(r.is_homeomorphism());
  SMT_CHECK_EQ(r.inverted_faces, std::size_t(0));
  SMT_CHECK_EQ(r.degenerate_faces, std::size_t(0));
  SMT_CHECK(r.intersections_match);
  SMT_CHECK(loops_simple_and_disjoint(r.on_a));
  SMT_CHECK(loops_simple_and_disjoint(r.on_b));
  SMT_CHECK_EQ(r.rotation.size(), std::size_t(4 * r.genus));
  for(int i = 0; i < 2 * r.genus; ++i) {
    SMT_CHECK(r.on_a.classes[i] == SMT::Integer_matrix::Identity(2 * r.genus, 2 * r.genus).col(i));
    SMT_CHECK(r.on_b.classes[i] == r.homology_matrix.col(i));
  }
  SMT_CHECK_EQ(r.forward.size(), static_cast<std::size_t>(num_vertices(a)));
  // Self-consistency: the homology map of the constructed homeomorphism is M, exactly.
  const SMT::Vertex_to_point_map G(a, b, r.forward);
  SMT_CHECK_EQ(G.number_of_mapped_vertices(), static_cast<std::size_t>(num_vertices(a)));
  const auto back = SMT::infer_homology_map(a, b, G, SMT::parameters::time_limit(60.0));
  SMT_CHECK(back.symplectic);
  SMT_CHECK(back.homology_matrix == r.homology_matrix);
  // The inverse overlay B -> A: its homology map is M^-1, exactly.
  SMT_CHECK_EQ(r.inverse.size(), static_cast<std::size_t>(num_vertices(b)));
  if(check_inverse) {
    const SMT::Vertex_to_point_map H(b, a, r.inverse);
    SMT_CHECK_EQ(H.number_of_mapped_vertices(), static_cast<std::size_t>(num_vertices(b)));
    const auto inverse = SMT::infer_homology_map(b, a, H, SMT::parameters::time_limit(60.0));
    SMT_CHECK(inverse.symplectic);
    SMT_CHECK(inverse.homology_matrix == SMT::inverse_homology_map(r.homology_matrix));
  }
  std::cerr << name << ": M = " << SMT::to_json(r.homology_matrix) << ", inferred from G " << SMT::to_json(back.homology_matrix)
            << ", loops A/B " << r.on_a.states << "/" << r.on_b.states << " states, " << r.wall_splits_a << "/" << r.wall_splits_b
            << " wall splits, " << r.outside_locations << "/" << r.inverse_outside_locations << " outside locations" << std::endl;
  return r;
}

template <class Mesh>
bool run_pair(const std::string& sa, const std::string& sb, const std::string& map, SMT::Compatible_cut_graph_result* out = nullptr,
              bool check_inverse = true) {
  const std::string pa = smt_test::shared_data("homology_inference/" + sa), pb = smt_test::shared_data("homology_inference/" + sb),
                    pm = smt_test::shared_data("homology_inference/" + map);
  if(pa.empty() || pb.empty() || pm.empty()) {
    smt_test::skip("shared data " + map);
    return false;
  }
  Mesh a, b;
  SMT_CHECK(load(pa, a));
  SMT_CHECK(load(pb, b));
  const SMT::Vertex_to_point_map F = SMT::IO::read_vertex_to_point_map(pm, a, b);
  auto r = check_map(a, b, F, map, check_inverse);
  if(out) *out = std::move(r);
  return true;
}

// A torus onto itself with the homology map of a Dehn twist, through the overload that takes
// the matrix: the construction must realize a map that is not the identity on homology.
// The map as sorted (source point, image point) pairs: comparable across mesh types whatever
// their vertex and halfedge numbering.
using Point_pairs = std::vector<std::array<double, 6>>;

template <class Mesh>
Point_pairs point_pairs(const Mesh& a, const SMT::Vertex_to_point_map& G) {
  const SMT::Homology_basis<Mesh> basis = SMT::compute_homology_basis(a);
  const auto& m = basis.indexed_mesh();
  Point_pairs pairs;
  for(std::size_t v = 0; v < G.points().size(); ++v) {
    const std::array<double, 3> q = G.position(v);
    pairs.push_back({{m.points[v][0], m.points[v][1], m.points[v][2], q[0], q[1], q[2]}});
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

bool same_pairs(const Point_pairs& x, const Point_pairs& y) {
  if(x.empty() || x.size() != y.size()) return false;
  for(std::size_t i = 0; i < x.size(); ++i)
    for(int c = 0; c < 6; ++c)
      if(std::abs(x[i][c] - y[i][c]) > 1e-9) return false;
  return true;
}

template <class Mesh>
Point_pairs twisted_torus() {
  Mesh a, b;
  smt_test::build_mesh(smt_test::torus_soup(30, 12), a);
  smt_test::build_mesh(smt_test::torus_soup(20, 10, false, 2.0, 0.9), b);
  const auto basis_a = SMT::compute_homology_basis(a);
  const auto basis_b = SMT::compute_homology_basis(b);
  const SMT::Integer_matrix omega_a = SMT::intersection_form(basis_a), omega_b = SMT::intersection_form(basis_b);
  // A symplectic M: the twist along loop 0 of B, times the sign flip that matches the forms.
  SMT::Integer_matrix M = SMT::dehn_twist_matrix_along_basis_loop(omega_b, 0, 1);
  if(omega_a != omega_b) M.col(1) = -M.col(1);
  SMT_CHECK(SMT::is_symplectic(M, omega_a, omega_b));
  const auto r = SMT::compatible_cut_graph(basis_a, basis_b, M, 0);
  SMT_CHECK(r.success);
  SMT_CHECK(r.is_homeomorphism());
  SMT_CHECK(r.intersections_match);
  if(!r.success) return {};
  const SMT::Vertex_to_point_map G(a, b, r.forward);
  const auto back = SMT::infer_homology_map(a, b, G, SMT::parameters::time_limit(30.0));
  SMT_CHECK(back.homology_matrix == M);
  SMT_CHECK(M != SMT::Integer_matrix::Identity(2, 2));
  const SMT::Vertex_to_point_map H(b, a, r.inverse);
  SMT_CHECK(SMT::infer_homology_map(b, a, H, SMT::parameters::time_limit(30.0)).homology_matrix == SMT::inverse_homology_map(M));
  return point_pairs(a, G);
}

void bad_inputs() {
  Surface_mesh torus, torus2, tetra;
  smt_test::build_mesh(smt_test::torus_soup(12, 6), torus);
  smt_test::build_mesh(smt_test::torus_soup(10, 5), torus2);
  SMT::IO::Polygon_soup t;
  t.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  t.polygons = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  smt_test::build_mesh(t, tetra);
  const auto bt = SMT::compute_homology_basis(torus), bt2 = SMT::compute_homology_basis(torus2), bs = SMT::compute_homology_basis(tetra);
  const SMT::Integer_matrix I2 = SMT::Integer_matrix::Identity(2, 2);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::compatible_cut_graph(bt, bs, I2, 0), "genus mismatch");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::compatible_cut_graph(bs, bs, SMT::Integer_matrix(0, 0), 0), "genus 0");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::compatible_cut_graph(bt, bt2, SMT::Integer_matrix::Identity(3, 3), 0),
                   "expected 2g x 2g = 2 x 2");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::compatible_cut_graph(bt, bt2, SMT::Integer_matrix(2 * I2), 0), "not symplectic");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::compatible_cut_graph(bt, bt2, I2, 100000), "is not a vertex of the target");
  // A map of the wrong size (from the smaller torus) and a map between surfaces of different genus.
  std::vector<int> image(num_vertices(torus2), 0);
  const SMT::Vertex_to_point_map small = SMT::Vertex_to_point_map::from_vertex_map(torus2, torus, image);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::compatible_cut_graph(torus, torus, small), "the map is from 50 to 72 vertices");
  const SMT::Vertex_to_point_map to_tetra =
      SMT::Vertex_to_point_map::from_vertex_map(torus, tetra, std::vector<int>(num_vertices(torus), 1));
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::compatible_cut_graph(torus, tetra, to_tetra), "genus mismatch");
}

} // namespace

int main() {
  bad_inputs();
  // Genus 1 with a non-trivial M, identical on the three mesh types.
  const auto sm = twisted_torus<Surface_mesh>();
  const auto ph = twisted_torus<Polyhedron>();
  const auto om = twisted_torus<Open_mesh>();
  SMT_CHECK(same_pairs(sm, ph));
  // The OpenMesh copy is built through CGAL's soup conversion, which rounds points to float
  // (a known CGAL 5.5 issue; our readers avoid it): its map is checked inside twisted_torus()
  // (success, injective, M inferred again), not compared point by point. The double torus
  // below, read with our reader, is compared exactly on all three mesh types.
  SMT_CHECK(!om.empty());
  // The reference data: bob_tri to donut (genus 1), the four double-torus maps (genus 2).
  run_pair<Surface_mesh>("bob_tri.obj", "donut.obj", "bob_tri_on_donut.vtpm");
  const std::string round = "double_torus_round_iso.obj", blocky = "double_torus_blocky.obj";
  SMT::Compatible_cut_graph_result id, handle, full;
  run_pair<Surface_mesh>(round, blocky, "double_torus_round_iso_on_blocky_id.vtpm", &id, false);
  // The full twist failed before the on-demand refinement (earlier loops walled in a later
  // one); a Dehn twist about the separating waist, it acts on homology as the untwisted map.
  if(run_pair<Surface_mesh>(round, blocky, "double_torus_round_iso_on_blocky_full_twist.vtpm", &full) && id.success)
    SMT_CHECK(full.homology_matrix == id.homology_matrix);
  if(run_pair<Surface_mesh>(round, blocky, "double_torus_round_iso_on_blocky_handle_twist.vtpm", &handle, false)) {
    // The twists have different homology maps, so the constructed maps differ in topology.
    SMT_CHECK(id.homology_matrix != handle.homology_matrix);
    // The same map on the other two mesh types: identical results.
    SMT::Compatible_cut_graph_result on_polyhedron, on_openmesh;
    run_pair<Polyhedron>(round, blocky, "double_torus_round_iso_on_blocky_handle_twist.vtpm", &on_polyhedron, false);
    run_pair<Open_mesh>(round, blocky, "double_torus_round_iso_on_blocky_handle_twist.vtpm", &on_openmesh, false);
    SMT_CHECK(on_polyhedron.forward == handle.forward);
    SMT_CHECK(on_openmesh.forward == handle.forward);
    SMT_CHECK(on_polyhedron.inverse == handle.inverse);
  }
  // The half twist (one half turned by 180 degrees about the waist) failed before the
  // simple-loop search: on B the shortest walk in the class of loop 1 runs out to a handle and
  // back along the same path, and blocking the touching vertices only moves the doubled path.
  SMT::Compatible_cut_graph_result half;
  if(run_pair<Surface_mesh>(round, blocky, "double_torus_round_iso_on_blocky_half_twist.vtpm", &half) && id.success &&
     half.success) {
    // Relative to the untwisted map it acts on A's homology as an involution with eigenvalues
    // (-1, -1, 1, 1): not the identity, squares to it, trace 0.
    const SMT::Integer_matrix relative = SMT::exact_product(SMT::inverse_homology_map(id.homology_matrix), half.homology_matrix);
    const SMT::Integer_matrix I4 = SMT::Integer_matrix::Identity(4, 4);
    SMT_CHECK(relative != I4);
    SMT_CHECK(SMT::exact_product(relative, relative) == I4);
    SMT_CHECK_EQ(relative.trace(), std::int64_t(0));
    // The shortest walk touched itself somewhere, and the simple-loop search answered it.
    SMT_CHECK(half.on_a.simple_searches + half.on_b.simple_searches > 0);
  }
  return smt_test::summary();
}
