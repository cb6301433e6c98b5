// Layout generation by constrained decimation (thesis 4.5.1): valid layouts whose vertices are
// exactly the landmarks in order, identical on Surface_mesh, Polyhedron_3 and OpenMesh,
// embedded back into their mesh by the greedy method and by branch-and-bound (validated
// independently), farthest-point sampling, random walks (4.5.2) and bad inputs; on surfaces of
// genus 1 and 2 the layouts have the genus of the mesh and embed back with every edge in the
// class of its decimation walk and every face a disk (4.6.1).
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_meshes.h" // mesh types: Surface_mesh, Polyhedron, Open_mesh

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/branch_and_bound.h>
#include <CGAL/Surface_map_topology/generate_layout.h>
#include <CGAL/Surface_map_topology/greedy_embedding.h>
#include <CGAL/Surface_map_topology/topology.h>
#include <CGAL/Surface_map_topology/transfer_layout.h>
#include <CGAL/Surface_map_topology/validate_embedding.h>

#include <smt_test.h>

#include <set>
#include <string>
#include <vector>

namespace SMT = CGAL::Surface_map_topology;
using smt_test::Polyhedron;
using smt_test::Surface_mesh;
#ifdef SMT_HAS_OPENMESH
using smt_test::Open_mesh;
#endif

namespace {

template <class Mesh>
Mesh read(const std::string& path) {
  Mesh m;
  SMT::IO::read_surface_mesh(path, m);
  return m;
}

/// The layout as a Surface_mesh through the generic builder, checked as a surface: closed,
/// manifold, connected, of the given genus, triangles only, one vertex per landmark at its
/// position, one decimation walk per edge from its first to its second landmark.
template <class Target>
Surface_mesh check_layout(const Target& target, const SMT::Generated_layout<Target>& L,
                          const std::vector<std::size_t>& landmarks, const std::string& what, int genus = 0) {
  SMT_CHECK(L.landmarks == landmarks);
  SMT_CHECK_EQ(L.genus, genus);
  SMT_CHECK_EQ(L.number_of_vertices(), landmarks.size());
  SMT_CHECK_EQ(L.number_of_faces(), 2 * landmarks.size() - 4 + 4 * static_cast<std::size_t>(genus));
  SMT_CHECK_EQ(L.edge_walks.size(), 3 * L.number_of_faces() / 2);
  bool walks_ok = true;
  for(const auto& [ij, walk] : L.edge_walks)
    walks_ok = walks_ok && ij.first < ij.second && walk.size() >= 2 && walk.front() == landmarks[ij.first] &&
               walk.back() == landmarks[ij.second];
  SMT_CHECK(walks_ok);
  Surface_mesh out;
  const auto vs = SMT::copy_layout_to_face_graph(L, out);
  SMT_CHECK_EQ(vs.size(), landmarks.size());
  const SMT::Topology_summary s = SMT::analyze_topology(out);
  SMT_CHECK(s.is_closed() && s.is_manifold() && s.is_connected() && s.is_triangle_mesh());
  SMT_CHECK_EQ(s.genus, genus);
  SMT_CHECK_EQ(s.vertices, landmarks.size());
  // Vertex i of the output is landmark i, at the landmark's position.
  auto vpm = get(CGAL::vertex_point, target);
  bool positions = true;
  for(std::size_t i = 0; i < landmarks.size(); ++i) {
    const auto& p = get(vpm, L.landmark_vertices[i]);
    const auto& q = out.point(vs[i]);
    positions = positions && CGAL::to_double(p[0]) == q.x() && CGAL::to_double(p[1]) == q.y() && CGAL::to_double(p[2]) == q.z();
  }
  if(!positions) std::cerr << what << ": layout vertex positions differ from the landmarks" << std::endl;
  SMT_CHECK(positions);
  return out;
}

/// Embeds the layout back into its mesh (greedy, and branch-and-bound when asked) and validates
/// the embeddings with the exact validator.
void embed_back(const Surface_mesh& target, const Surface_mesh& layout, const std::vector<std::size_t>& landmarks,
                bool bnb, const std::string& what) {
  const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, landmarks);
  const SMT::Greedy_result g = SMT::greedy_embedding(M0, SMT::Greedy_method::shortest_first);
  if(!g.success) std::cerr << what << ": greedy failed: " << g.status << std::endl;
  SMT_CHECK(g.success);
  if(g.success) {
    const SMT::Embedding_validation v = SMT::validate_embedding(g.embedding);
    SMT_CHECK(v.valid && v.complete);
  }
  if(!bnb) return;
  SMT::Branch_and_bound_settings s;
  s.time_limit = 5;
  s.max_states = 400;  // reproducible across machines
  s.progress = false;
  const SMT::Branch_and_bound_result r = SMT::branch_and_bound_embedding(M0, s);
  SMT_CHECK(r.found);
  if(r.found) {
    const SMT::Embedding_validation v = SMT::validate_embedding(r.embedding);
    SMT_CHECK(v.valid && v.complete);
    if(g.success) SMT_CHECK_LE(r.cost, g.cost * (1 + 1e-12));
  }
}

template <class Layout_a, class Layout_b>
bool same_layout(const Layout_a& a, const Layout_b& b) {
  return a.triangles == b.triangles && a.landmarks == b.landmarks && a.points == b.points && a.collapses == b.collapses &&
         a.flips == b.flips && a.retriangulations == b.retriangulations && a.edge_walks == b.edge_walks;
}

/// Surfaces of positive genus: the layout has the mesh's genus, the same on the three mesh
/// types; embedded back with every edge in the class of its decimation walk
/// (`embed_generated_layout()`), it is valid, has those classes and only disk faces (4.6.1).
template <class Mesh_b, class Mesh_c>
void test_genus(const Surface_mesh& sm, const Mesh_b& other_b, const Mesh_c& other_c, std::size_t k, int genus,
                const std::string& what) {
  const std::vector<std::size_t> lm = SMT::farthest_point_landmarks(sm, k);
  SMT_CHECK(SMT::farthest_point_landmarks(other_b, k) == lm);
  const auto L = SMT::generate_layout(sm, lm);
  const Surface_mesh layout = check_layout(sm, L, lm, what, genus);
  SMT_CHECK(SMT::farthest_point_landmarks(other_c, k) == lm);
  SMT_CHECK(same_layout(L, SMT::generate_layout(other_b, lm)));
  SMT_CHECK(same_layout(L, SMT::generate_layout(other_c, lm)));
  const SMT::Homology_basis<Surface_mesh> basis(sm);
  // The layout's triangles have the input's orientation by construction; the signed-volume test
  // of make_layout_embedding() is not meaningful for a coarse layout of a torus (whose
  // polyhedron may self-intersect).
  SMT::Layout_embedding_options opt;
  opt.check_orientation = false;
  const SMT::Layout_transfer_result R = SMT::embed_generated_layout(L, basis, SMT::make_layout_embedding(sm, layout, lm, opt));
  int disks = 0, in_class = 0;
  for(const auto& f : R.faces) disks += f.disk;
  for(std::size_t e = 0; e < R.prescribed_offsets.size(); ++e) in_class += R.achieved_offsets[e] == R.prescribed_offsets[e];
  std::cout << what << ": genus " << L.genus << ", " << L.number_of_faces() << " faces, " << L.collapses << " collapses ("
            << L.unchecked_collapses << " unchecked), " << L.flips << " flips (" << L.searched_flips << " searched), "
            << L.retriangulations << " retriangulations (" << L.unchecked_retriangulations << " unchecked); embedded back: " << R.status << ", " << disks
            << " disk faces, " << in_class << " of " << R.prescribed_offsets.size() << " edges in their class, length "
            << R.length << "; plain shortest paths: " << (R.shortest_path_embedding_complete ? "complete" : "incomplete")
            << ", " << R.edges_in_other_class << " edges in another class" << std::endl;
  SMT_CHECK(R.success);
  SMT_CHECK(R.validation.valid && R.validation.complete);
  SMT_CHECK_EQ(R.faces.size(), L.number_of_faces());
  SMT_CHECK_EQ(disks, static_cast<int>(L.number_of_faces()));
  SMT_CHECK_EQ(in_class, static_cast<int>(R.prescribed_offsets.size()));
}

void test_higher_genus() {
  SMT_CHECK_EQ(SMT::minimum_triangulation_vertices(0), std::size_t(4));
  SMT_CHECK_EQ(SMT::minimum_triangulation_vertices(1), std::size_t(7));
  SMT_CHECK_EQ(SMT::minimum_triangulation_vertices(2), std::size_t(10));
  SMT_CHECK_EQ(SMT::minimum_triangulation_vertices(3), std::size_t(10));
  SMT_CHECK_EQ(SMT::minimum_triangulation_vertices(4), std::size_t(11));
  SMT_CHECK_EQ(SMT::minimum_triangulation_vertices(6), std::size_t(12));
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::minimum_triangulation_vertices(-1), "negative genus");
  {
    Surface_mesh sm;
    Polyhedron ph;
    smt_test::build_mesh(smt_test::torus_soup(24, 12), sm);
    smt_test::build_mesh(smt_test::torus_soup(24, 12), ph);
#ifdef SMT_HAS_OPENMESH
    // The grid's exactly equal edge lengths make every tie count: the three mesh types agree
    // because ties go by vertex index and the coordinates are the same doubles (CGAL 5.5's
    // OpenMesh point map rounds to float; smt_test::build_mesh writes them again exactly).
    Open_mesh om;
    smt_test::build_mesh(smt_test::torus_soup(24, 12), om);
    test_genus(sm, ph, om, 12, 1, "torus 24x12 k=12");
#else
    test_genus(sm, ph, ph, 12, 1, "torus 24x12 k=12");
#endif
  }
  const std::string path = smt_test::cgal_mesh_or_skip("eight.off");
  if(path.empty()) return;
  const Surface_mesh sm = read<Surface_mesh>(path);
  const Polyhedron ph = read<Polyhedron>(path);
#ifdef SMT_HAS_OPENMESH
  const Open_mesh om = read<Open_mesh>(path);
#else
  const Polyhedron& om = ph;
#endif
  // k = 10 is the least vertex count of a simplicial genus-2 triangulation: the coarse
  // triangulations are irreducible, removals need retriangulated links and flip searches.
  for(std::size_t k : {10, 12, 16, 20}) test_genus(sm, ph, om, k, 2, "eight k=" + std::to_string(k));
  // Too few landmarks for a simplicial triangulation of genus 2.
  std::vector<std::size_t> nine = SMT::farthest_point_landmarks(sm, 16);
  nine.resize(9);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::generate_layout(sm, nine),
                   "9 landmarks given, a triangular layout of this mesh needs 10 to");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::farthest_point_landmarks(sm, 9),
                   "a simplicial triangulation of genus 2 has at least 10 vertices, fewer would need loops or multi-edges");
}

void test_mesh(const std::string& name, bool bnb_all) {
  const std::string path = smt_test::cgal_mesh_or_skip(name + ".off");
  if(path.empty()) return;
  const Surface_mesh sm = read<Surface_mesh>(path);
  const Polyhedron ph = read<Polyhedron>(path);
#ifdef SMT_HAS_OPENMESH
  const Open_mesh om = read<Open_mesh>(path);
#endif
  for(std::size_t k : {8, 16, 24}) {
    const std::string what = name + " k=" + std::to_string(k);
    const std::vector<std::size_t> lm = SMT::farthest_point_landmarks(sm, k, SMT::parameters::seed(0u));
    SMT_CHECK_EQ(lm.size(), k);
    SMT_CHECK_EQ(std::set<std::size_t>(lm.begin(), lm.end()).size(), k);
    SMT_CHECK(SMT::farthest_point_landmarks(ph, k, SMT::parameters::seed(0u)) == lm);
    const auto L = SMT::generate_layout(sm, lm);
    const Surface_mesh layout = check_layout(sm, L, lm, what);
    SMT_CHECK(same_layout(L, SMT::generate_layout(ph, lm)));
#ifdef SMT_HAS_OPENMESH
    SMT_CHECK(SMT::farthest_point_landmarks(om, k, SMT::parameters::seed(0u)) == lm);
    SMT_CHECK(same_layout(L, SMT::generate_layout(om, lm)));
#endif
    // Landmarks in another order: the same surface, vertices renumbered accordingly.
    std::vector<std::size_t> reversed(lm.rbegin(), lm.rend());
    const auto R = SMT::generate_layout(sm, reversed);
    check_layout(sm, R, reversed, what + " reversed");
    embed_back(sm, layout, lm, bnb_all || k == 8, what);
  }
  // The other priority gives a valid layout as well.
  const std::vector<std::size_t> lm = SMT::farthest_point_landmarks(sm, 8);
  const auto S = SMT::generate_layout(sm, lm, SMT::parameters::collapse_priority(SMT::Collapse_priority::shortest_edge));
  embed_back(sm, check_layout(sm, S, lm, name + " shortest_edge"), lm, false, name + " shortest_edge");
}

void test_sampling_and_walks() {
  const std::string path = smt_test::cgal_mesh_or_skip("sphere.off");
  if(path.empty()) return;
  const Surface_mesh sm = read<Surface_mesh>(path);
  // Farthest-point sampling: each new landmark maximizes the distance to the previous ones,
  // so the distance of landmark i to landmarks 0..i-1 does not increase with i.
  const std::vector<std::size_t> lm = SMT::farthest_point_landmarks(sm, 12, SMT::parameters::seed(3u));
  SMT_CHECK(lm == SMT::farthest_point_landmarks(sm, 12, SMT::parameters::seed(3u)));
  const std::vector<std::size_t> prefix = SMT::farthest_point_landmarks(sm, 6, SMT::parameters::seed(3u));
  SMT_CHECK(std::equal(prefix.begin(), prefix.end(), lm.begin()));
  // Random walks: deterministic, distinct, and they move.
  const auto w1 = SMT::random_walk_landmarks(sm, lm, 0.5, SMT::parameters::seed(7u));
  SMT_CHECK(w1 == SMT::random_walk_landmarks(sm, lm, 0.5, SMT::parameters::seed(7u)));
  SMT_CHECK_EQ(std::set<std::size_t>(w1.begin(), w1.end()).size(), lm.size());
  std::size_t moved = 0;
  for(std::size_t i = 0; i < lm.size(); ++i) moved += w1[i] != lm[i];
  SMT_CHECK(moved > 0);
  SMT_CHECK(SMT::random_walk_landmarks(sm, lm, 0.0) == lm);
  // The generated layout embeds at the walked landmarks too (the F2 benchmark setting).
  const auto L = SMT::generate_layout(sm, lm);
  Surface_mesh layout;
  SMT::copy_layout_to_face_graph(L, layout);
  SMT::Layout_embedding_options opt;
  opt.check_orientation = false;
  const SMT::Layout_embedding M0 = SMT::make_layout_embedding(sm, layout, w1, opt);
  const SMT::Greedy_result g = SMT::greedy_embedding(M0, SMT::Greedy_method::shortest_first);
  SMT_CHECK(g.success && SMT::validate_embedding(g.embedding).valid);
  // k equal to the vertex count: nothing to collapse, the layout is the mesh.
  std::vector<std::size_t> all;
  for(std::size_t v = 0; v < num_vertices(sm); ++v) all.push_back(v);
  const auto A = SMT::generate_layout(sm, all);
  SMT_CHECK_EQ(A.collapses, std::size_t(0));
  SMT_CHECK_EQ(A.number_of_faces(), num_faces(sm));
}

void test_bad_inputs() {
  const std::string path = smt_test::cgal_mesh_or_skip("sphere.off");
  if(path.empty()) return;
  const Surface_mesh sm = read<Surface_mesh>(path);
  Surface_mesh torus;
  smt_test::build_mesh(smt_test::torus_soup(8, 6), torus);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::generate_layout(torus, {0, 1, 2, 3, 4, 5}),
                   "6 landmarks given, a triangular layout of this mesh needs 7 to 48 (its vertex count; a simplicial "
                   "triangulation of genus 1 has at least 7 vertices");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::farthest_point_landmarks(torus, 6), "6 landmarks requested, a triangular layout of this mesh needs 7 to 48");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::generate_layout(sm, {0, 1, 2, 162}),
                   "landmark 3 is out of range: vertex 162 (the mesh has 162 vertices)");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::generate_layout(sm, {0, 5, 9, 5}),
                   "duplicate landmark: landmarks 1 and 3 are both vertex 5");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::generate_layout(sm, {0, 5, 9}), "3 landmarks given, a triangular layout of this mesh needs 4 to 162");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::farthest_point_landmarks(sm, 163), "163 landmarks requested, a triangular layout of this mesh needs 4 to 162");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::farthest_point_landmarks(sm, 3), "3 landmarks requested");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::random_walk_landmarks(sm, {1, 1}, 1.0), "duplicate landmark: landmarks 0 and 1 are both vertex 1");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::random_walk_landmarks(sm, {1, 2}, -1.0), "finite and non-negative");
  // An open mesh (the sphere with one face removed).
  Surface_mesh open = sm;
  CGAL::Euler::remove_face(halfedge(*faces(open).begin(), open), open);
  SMT_CHECK_THROWS(SMT::Invalid_mesh, SMT::generate_layout(open, {0, 1, 2, 3}), "boundary");
  // The output mesh must be empty.
  const auto L = SMT::generate_layout(sm, SMT::farthest_point_landmarks(sm, 6));
  Surface_mesh nonempty = sm;
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::copy_layout_to_face_graph(L, nonempty), "not empty");
}

} // namespace

int main() {
  test_bad_inputs();
  test_higher_genus();
  test_sampling_and_walks();
  test_mesh("sphere", true);
  test_mesh("cow", false);
  test_mesh("homer", false);
  test_mesh("triceratops", false);
  return smt_test::summary();
}
