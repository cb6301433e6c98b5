// Tests of the topology kernel: validation, genus, tree-cotree homology basis, intersection
// form, cohomology bases and periodic encoding (thesis 2.2-2.5, 5.4.3-5.4.4), on
// CGAL::Surface_mesh, CGAL::Polyhedron_3 and OpenMesh.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_meshes.h"
#include "smt_test.h"

#include <CGAL/Surface_map_topology/cohomology_basis.h>
#include <CGAL/Surface_map_topology/homology_basis.h>
#include <CGAL/Surface_map_topology/intersection_form.h>
#include <CGAL/Surface_map_topology/periodic_potential.h>
#include <CGAL/Surface_map_topology/topology.h>

#include <CGAL/Curves_on_surface_topology.h>
#include <CGAL/Path_on_surface.h>

#include <random>

namespace SMT = CGAL::Surface_map_topology;
using smt_test::Polyhedron;
using smt_test::Surface_mesh;

namespace {

struct Kernel_summary {
  int genus = -1;
  SMT::Integer_matrix omega;
  std::vector<double> lengths;
  std::vector<std::vector<int>> loops;
};

template <class Mesh>
Kernel_summary summarize_kernel(const Mesh& mesh, int base = 0) {
  Kernel_summary s;
  const auto basis = SMT::compute_homology_basis(mesh, SMT::parameters::base_vertex(base));
  s.genus = basis.genus();
  s.omega = SMT::intersection_form(basis);
  for(std::size_t i = 0; i < basis.size(); ++i) {
    s.lengths.push_back(basis.loop_length(i));
    s.loops.push_back(basis.loop_halfedge_indices(i));
  }
  return s;
}

template <class Mesh>
bool read(const std::string& path, Mesh& mesh) {
  try {
    SMT::IO::read_surface_mesh(path, mesh);
    return true;
  } catch(const std::exception& e) {
    std::cerr << e.what() << std::endl;
    return false;
  }
}

// J-like standard form check for genus 1: Omega = +-[[0,1],[-1,0]].
bool is_standard_torus_form(const SMT::Integer_matrix& omega) {
  return omega.rows() == 2 && omega(0, 0) == 0 && omega(1, 1) == 0 && std::abs(omega(0, 1)) == 1 &&
         omega(1, 0) == -omega(0, 1);
}

void test_genus_on_cgal_meshes() {
  const std::vector<std::pair<std::string, int>> meshes = {
      {"sphere.off", 0}, {"knot1.off", 1}, {"eight.off", 2}, {"elephant.off", 3},
      {"anchor.off", 4}, {"couplingdown.off", 9}, {"turbine.off", 11}};
  for(const auto& [name, expected] : meshes) {
    const std::string path = smt_test::cgal_mesh_or_skip(name);
    if(path.empty()) continue;
    Surface_mesh sm;
    Polyhedron poly;
    SMT_CHECK(read(path, sm));
    SMT_CHECK(read(path, poly));
    SMT_CHECK_EQ(SMT::genus(sm), expected);
    SMT_CHECK_EQ(SMT::genus(poly), expected);
    const SMT::Topology_summary t = SMT::analyze_topology(sm);
    SMT_CHECK(t.is_closed() && t.is_manifold() && t.is_connected() && t.is_triangle_mesh());
    SMT_CHECK_EQ(t.euler_characteristic, 2L - 2L * expected);

    const Kernel_summary a = summarize_kernel(sm), b = summarize_kernel(poly);
    SMT_CHECK_EQ(a.genus, expected);
    SMT_CHECK_EQ(static_cast<int>(a.lengths.size()), 2 * expected);
    SMT_CHECK(a.omega == b.omega);
    SMT_CHECK(a.loops == b.loops);
    SMT_CHECK(a.lengths == b.lengths);
    SMT_CHECK(SMT::is_antisymmetric(a.omega));
    SMT_CHECK(SMT::exact_determinant(a.omega) == 1);
    if(expected == 1) SMT_CHECK(is_standard_torus_form(a.omega));
#ifdef SMT_HAS_OPENMESH
    smt_test::Open_mesh om;
    SMT_CHECK(read(path, om));
    SMT_CHECK_EQ(SMT::genus(om), expected);
    const Kernel_summary c = summarize_kernel(om);
    SMT_CHECK(a.omega == c.omega);
    SMT_CHECK(a.loops == c.loops);
    SMT_CHECK(a.lengths == c.lengths);
#else
    smt_test::skip("OpenMesh not found");
#endif
  }
}

void test_torus_forms() {
  for(bool quads : {false, true}) {
    Surface_mesh torus;
    smt_test::build_mesh(smt_test::torus_soup(12, 7, quads), torus);
    const auto basis = SMT::compute_homology_basis(torus);
    SMT_CHECK_EQ(basis.genus(), 1);
    SMT_CHECK_EQ(basis.size(), std::size_t(2));
    SMT_CHECK(is_standard_torus_form(SMT::intersection_form(basis)));
    // Every loop starts and ends at the base vertex.
    for(std::size_t i = 0; i < basis.size(); ++i) {
      const auto& walk = basis.loop_halfedge_indices(i);
      SMT_CHECK_EQ(basis.indexed_mesh().source(walk.front()), basis.base_vertex_index());
      SMT_CHECK_EQ(basis.indexed_mesh().target(walk.back()), basis.base_vertex_index());
      SMT_CHECK(CGAL::source(basis.loop(i).front(), torus) == basis.base_vertex());
    }
  }
  // Grid loops with known intersections: a row loop (u direction) and a column loop meet once;
  // two row loops never; a loop with itself gives 0; shared edges are handled.
  Surface_mesh torus;
  const int n = 10, m = 6;
  smt_test::build_mesh(smt_test::torus_soup(n, m, true), torus);
  const SMT::internal::Indexed_face_graph<Surface_mesh> indexed(torus);
  const auto& mesh = indexed.mesh();
  auto id = [&](int i, int j) { return ((i % n + n) % n) * m + ((j % m + m) % m); };
  auto row_loop = [&](int j) {
    std::vector<int> w;
    for(int i = 0; i < n; ++i) w.push_back(mesh.find_halfedge(id(i, j), id(i + 1, j)));
    return w;
  };
  auto column_loop = [&](int i) {
    std::vector<int> w;
    for(int j = 0; j < m; ++j) w.push_back(mesh.find_halfedge(id(i, j), id(i, j + 1)));
    return w;
  };
  const long rc = SMT::intersection_number(mesh, row_loop(0), column_loop(0));
  SMT_CHECK_EQ(std::abs(rc), 1L);
  SMT_CHECK_EQ(SMT::intersection_number(mesh, column_loop(0), row_loop(0)), -rc);
  SMT_CHECK_EQ(SMT::intersection_number(mesh, row_loop(2), column_loop(5)), rc);
  SMT_CHECK_EQ(SMT::intersection_number(mesh, row_loop(0), row_loop(3)), 0L);
  SMT_CHECK_EQ(SMT::intersection_number(mesh, row_loop(1), row_loop(1)), 0L);
  // A staircase loop that shares edges with the row loop: homologous to row + column.
  std::vector<int> stair;
  for(int i = 0; i < n; ++i) stair.push_back(mesh.find_halfedge(id(i, 0), id(i + 1, 0)));
  for(int j = 0; j < m; ++j) stair.push_back(mesh.find_halfedge(id(0, j), id(0, j + 1)));
  SMT_CHECK_EQ(SMT::intersection_number(mesh, stair, row_loop(0)), -rc);
  SMT_CHECK_EQ(SMT::intersection_number(mesh, stair, column_loop(3)), rc);
  SMT_CHECK_EQ(SMT::intersection_number(mesh, stair, stair), 0L);
  // Chains: twice the row against the column.
  SMT::Integer_chain twice = SMT::internal::chain_of_walk(row_loop(0));
  for(auto& t : twice) t.second *= 2;
  SMT_CHECK_EQ(SMT::intersection_number(mesh, twice, SMT::internal::chain_of_walk(column_loop(4))), 2 * rc);
  // Not a cycle, not a walk.
  std::vector<int> open = row_loop(0);
  open.pop_back();
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::intersection_number(mesh, open, row_loop(1)), "not a closed walk");
  SMT::Integer_chain broken = SMT::internal::chain_of_walk(open);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::intersection_number(mesh, broken, broken), "not a cycle");
}

// omega(B h1, B h2) = h1^T Omega h2 for random integer combinations of the basis cycles.
template <class Mesh>
void check_bilinearity(const Mesh& mesh, const std::string& name) {
  const auto basis = SMT::compute_homology_basis(mesh);
  const SMT::Integer_matrix omega = SMT::intersection_form(basis);
  const auto& m = basis.indexed_mesh();
  std::mt19937 random(12345);
  std::uniform_int_distribution<int> coefficient(-3, 3);
  const int n = static_cast<int>(basis.size());
  int agreed = 0;
  const int trials = 20;
  for(int t = 0; t < trials; ++t) {
    SMT::Integer_vector h1(n), h2(n);
    for(int i = 0; i < n; ++i) h1(i) = coefficient(random), h2(i) = coefficient(random);
    std::map<int, long> c1, c2;
    for(int i = 0; i < n; ++i)
      for(const auto& [e, k] : basis.loop_chain(i)) c1[e] += h1(i) * k, c2[e] += h2(i) * k;
    SMT::Integer_chain d1(c1.begin(), c1.end()), d2(c2.begin(), c2.end());
    const long expected = (h1.transpose() * omega * h2)(0, 0);
    if(SMT::intersection_number(m, d1, d2) == expected) ++agreed;
  }
  SMT_CHECK_EQ(agreed, trials);
  if(agreed != trials) std::cerr << "bilinearity failed on " << name << std::endl;
}

void test_bilinearity() {
  Surface_mesh torus;
  smt_test::build_mesh(smt_test::torus_soup(9, 5), torus);
  check_bilinearity(torus, "torus");
  for(const std::string name : {"eight.off", "anchor.off", "elephant.off"}) {
    const std::string path = smt_test::cgal_mesh_or_skip(name);
    if(path.empty()) continue;
    Surface_mesh sm;
    read(path, sm);
    check_bilinearity(sm, name);
  }
}

// Independent oracle: CGAL's Surface_mesh_topology decides contractibility and free homotopy.
void check_loops_with_oracle(const Surface_mesh& sm, const std::string& name) {
  const auto basis = SMT::compute_homology_basis(sm);
  CGAL::Surface_mesh_topology::Curves_on_surface_topology<Surface_mesh> oracle(sm);
  std::vector<CGAL::Surface_mesh_topology::Path_on_surface<Surface_mesh>> paths;
  for(std::size_t i = 0; i < basis.size(); ++i) {
    CGAL::Surface_mesh_topology::Path_on_surface<Surface_mesh> p(sm);
    for(auto h : basis.loop(i)) p.push_back(h);
    SMT_CHECK(p.is_closed());
    SMT_CHECK(!oracle.is_contractible(p));
    paths.push_back(p);
  }
  int homotopic_pairs = 0;
  for(std::size_t i = 0; i < paths.size(); ++i)
    for(std::size_t j = i + 1; j < paths.size(); ++j) {
      CGAL::Surface_mesh_topology::Path_on_surface<Surface_mesh> reversed(paths[j]);
      reversed.reverse();
      if(oracle.are_freely_homotopic(paths[i], paths[j]) || oracle.are_freely_homotopic(paths[i], reversed))
        ++homotopic_pairs;
    }
  SMT_CHECK_EQ(homotopic_pairs, 0);
  if(homotopic_pairs) std::cerr << "homotopic loops on " << name << std::endl;
}

void test_homotopy_oracle() {
  Surface_mesh torus;
  smt_test::build_mesh(smt_test::torus_soup(8, 5), torus);
  check_loops_with_oracle(torus, "torus");
  for(const std::string name : {"eight.off", "anchor.off", "knot1.off", "elephant.off"}) {
    const std::string path = smt_test::cgal_mesh_or_skip(name);
    if(path.empty()) continue;
    Surface_mesh sm;
    read(path, sm);
    check_loops_with_oracle(sm, name);
  }
}

void test_base_vertex() {
  const std::string path = smt_test::cgal_mesh("eight.off");
  if(path.empty()) return smt_test::skip("eight.off");
  Surface_mesh sm;
  read(path, sm);
  for(int base : {0, 17, 100, 250}) {
    const auto basis = SMT::compute_homology_basis(sm, SMT::parameters::base_vertex(base));
    SMT_CHECK_EQ(basis.base_vertex_index(), base);
    SMT_CHECK_EQ(basis.indexed_mesh().source(basis.loop_halfedge_indices(0).front()), base);
    SMT_CHECK(SMT::exact_determinant(SMT::intersection_form(basis)) == 1);
  }
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::compute_homology_basis(sm, SMT::parameters::base_vertex(100000)),
                   "base vertex 100000");
}

void test_cohomology(const std::string& name, double max_coclosed) {
  const std::string path = name == "torus" ? std::string("torus") : smt_test::cgal_mesh(name);
  if(path.empty()) return smt_test::skip(name);
  Surface_mesh sm;
  if(name == "torus")
    smt_test::build_mesh(smt_test::torus_soup(30, 14), sm);
  else
    read(path, sm);
  const auto basis = SMT::compute_homology_basis(sm);
  const auto& m = basis.indexed_mesh();
  // Combinatorial cocycles: closed, integral, dual to the loops exactly.
  const SMT::Integer_cochains a = SMT::combinatorial_cohomology_basis(basis);
  bool dual = true, closed = true;
  for(std::size_t i = 0; i < basis.size(); ++i)
    for(Eigen::Index j = 0; j < a.cols(); ++j) {
      long p = 0;
      for(int h : basis.loop_halfedge_indices(i)) p += (h & 1) ? -a(h / 2, j) : a(h / 2, j);
      dual = dual && p == (static_cast<Eigen::Index>(i) == j ? 1 : 0);
    }
  for(int f = 0; f < m.num_faces(); ++f) {
    const int h = m.face_halfedge[f];
    for(Eigen::Index j = 0; j < a.cols(); ++j) {
      long s = 0;
      for(int g : {h, m.next(h), m.next(m.next(h))}) s += (g & 1) ? -a(g / 2, j) : a(g / 2, j);
      closed = closed && s == 0;
    }
  }
  SMT_CHECK(dual);
  SMT_CHECK(closed);
  // Harmonic basis.
  const SMT::Harmonic_basis hb = SMT::harmonic_cohomology_basis(basis);
  std::cout << name << ": V=" << m.num_vertices() << " g=" << basis.genus() << " period residual "
            << hb.period_residual << " closedness " << hb.closedness_residual << " co-closedness "
            << hb.coclosedness_residual << " degenerate " << hb.degenerate_triangles << " time "
            << hb.total_time_s() << " s" << std::endl;
  SMT_CHECK_LE(hb.period_residual, 1e-9);
  SMT_CHECK_LE(hb.closedness_residual, 1e-9);
  SMT_CHECK_LE(hb.coclosedness_residual, max_coclosed);
  SMT_CHECK(hb.forms.allFinite());
  // Periodic encoding round trip (5.4.4): exact where |h_e| < 1/2.
  if(hb.forms.cwiseAbs().maxCoeff() < 0.5) {
    const SMT::Periodic_fields z = SMT::encode_periodic(m, hb.forms, basis.base_vertex_index());
    const SMT::Decoded_cocycles d = SMT::decode_periodic(m, z);
    SMT_CHECK_EQ(d.unreliable_edges, std::size_t(0));
    SMT_CHECK_LE((d.forms - hb.forms).cwiseAbs().maxCoeff(), 1e-9);
    SMT_CHECK_LE((z.cwiseAbs().array() - 1.0).abs().maxCoeff(), 1e-12);
  }
}

// Genus 0: empty bases everywhere, no crash (H_1 = H^1 = 0).
void test_genus_zero() {
  const std::string path = smt_test::cgal_mesh("sphere.off");
  if(path.empty()) return smt_test::skip("sphere.off");
  Surface_mesh sphere;
  read(path, sphere);
  const auto basis = SMT::compute_homology_basis(sphere);
  SMT_CHECK_EQ(basis.size(), std::size_t(0));
  SMT_CHECK_EQ(SMT::intersection_form(basis).size(), Eigen::Index(0));
  SMT_CHECK_EQ(SMT::combinatorial_cohomology_basis(basis).cols(), Eigen::Index(0));
  const SMT::Harmonic_basis hb = SMT::harmonic_cohomology_basis(basis);
  SMT_CHECK_EQ(hb.forms.cols(), Eigen::Index(0));
  SMT_CHECK_EQ(hb.forms.rows(), Eigen::Index(basis.indexed_mesh().num_edges()));
  const SMT::Periodic_fields z = SMT::encode_periodic(basis.indexed_mesh(), hb.forms, 0);
  SMT_CHECK_EQ(SMT::decode_periodic(basis.indexed_mesh(), z).forms.cols(), Eigen::Index(0));
}

void test_periodic_guard() {
  Surface_mesh torus;
  smt_test::build_mesh(smt_test::torus_soup(10, 6), torus);
  const auto basis = SMT::compute_homology_basis(torus);
  const auto& m = basis.indexed_mesh();
  SMT::Periodic_fields z = SMT::Periodic_fields::Constant(m.num_vertices(), 2, std::complex<double>(1, 0));
  z(3, 0) = 0;
  z(4, 1) = std::complex<double>(std::nan(""), 0);
  const SMT::Decoded_cocycles d = SMT::decode_periodic(m, z);
  SMT_CHECK(d.unreliable_edges > 0);
  SMT_CHECK(d.forms.allFinite());
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::decode_periodic(m, SMT::Periodic_fields(3, 1)), "one per vertex");
}

void test_degenerate_triangles() {
  // A torus with one vertex moved onto the segment of two neighbours: zero-area triangles.
  auto soup = smt_test::torus_soup(10, 6);
  const auto& p = soup.points;
  soup.points[7] = {0.5 * (p[6][0] + p[8][0]), 0.5 * (p[6][1] + p[8][1]), 0.5 * (p[6][2] + p[8][2])};
  soup.points[13] = soup.points[14]; // and a collapsed edge
  Surface_mesh sm;
  smt_test::build_mesh(soup, sm);
  const auto basis = SMT::compute_homology_basis(sm);
  const SMT::Harmonic_basis hb = SMT::harmonic_cohomology_basis(basis);
  SMT_CHECK(hb.degenerate_triangles > 0);
  SMT_CHECK(hb.mollification > 0);
  SMT_CHECK(hb.forms.allFinite());
  SMT_CHECK(std::all_of(hb.edge_weights.begin(), hb.edge_weights.end(), [](double w) { return std::isfinite(w); }));
  SMT_CHECK_LE(hb.period_residual, 1e-9);
}

void test_bad_input() {
  const std::string dir = smt_test::test_data("bad/");
  Surface_mesh sm;
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_surface_mesh(dir + "missing.off", sm), "cannot open");
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_surface_mesh(dir + "empty.off", sm), "file is empty");
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_surface_mesh(dir + "not_a_mesh.off", sm), "expected the OFF header");
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_surface_mesh(dir + "points.xyz", sm), "unsupported mesh format");
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_surface_mesh(dir + "truncated.off", sm), "file ends after 3 of 4 vertices");
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_surface_mesh(dir + "bad_index.off", sm), "bad_index.off:8: vertex index 7 out of range");
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_surface_mesh(dir + "bad_index.obj", sm), "bad_index.obj:6: vertex index 9 out of range");
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::IO::read_surface_mesh(dir + "nan.off", sm), "vertex 2 has a non-finite coordinate");
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::IO::read_surface_mesh(dir + "inf.obj", sm), "vertex 1 has a non-finite coordinate");
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::IO::read_surface_mesh(dir + "non_manifold_edge.off", sm), "shared by more than two faces");
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::IO::read_surface_mesh(dir + "non_manifold_vertex.off", sm), "vertex 0 is non-manifold");
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::IO::read_surface_mesh(dir + "flipped_face.off", sm), "same direction");
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::IO::read_surface_mesh(dir + "degenerate_face.off", sm), "visits vertex 1 twice");
  // Valid files whose topology the algorithms refuse.
  Surface_mesh open_mesh, two, quads;
  SMT::IO::read_surface_mesh(dir + "open_tetrahedron.off", open_mesh);
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::compute_homology_basis(open_mesh), "mesh has 1 boundary cycle (first at vertex");
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::genus(open_mesh), "needs a closed surface");
  const SMT::Topology_summary t = SMT::analyze_topology(open_mesh);
  SMT_CHECK_EQ(t.boundary_cycles, std::size_t(1));
  SMT_CHECK_EQ(t.genus, 0);
  SMT::IO::read_surface_mesh(dir + "two_components.off", two);
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::compute_homology_basis(two), "mesh has 2 connected components");
  SMT_CHECK_EQ(SMT::analyze_topology(two).components, std::size_t(2));
  Surface_mesh empty_mesh;
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::compute_homology_basis(empty_mesh), "mesh has no faces");
  // Isolated vertices are ignored.
  Surface_mesh isolated;
  SMT::IO::read_surface_mesh(dir + "isolated_vertex.off", isolated);
  SMT_CHECK_EQ(SMT::genus(isolated), 0);
  SMT_CHECK_EQ(SMT::analyze_topology(isolated).isolated_vertices, std::size_t(1));
  // Quads: homology works on polygons, the harmonic basis needs triangles.
  smt_test::build_mesh(smt_test::torus_soup(6, 5, true), quads);
  const auto basis = SMT::compute_homology_basis(quads);
  SMT_CHECK_EQ(basis.genus(), 1);
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::harmonic_cohomology_basis(basis), "faces that are not triangles");
  SMT_CHECK_EQ(SMT::genus(quads), 1);
}

} // namespace

int main() {
  test_genus_on_cgal_meshes();
  test_torus_forms();
  test_bilinearity();
  test_homotopy_oracle();
  test_base_vertex();
  test_cohomology("torus", 1e-8);
  test_cohomology("eight.off", 1e-8);
  test_cohomology("elephant.off", 1e-8);
  test_cohomology("refined_elephant.off", 1e-7);
  test_genus_zero();
  test_periodic_guard();
  test_degenerate_triangles();
  test_bad_input();
  return smt_test::summary();
}
