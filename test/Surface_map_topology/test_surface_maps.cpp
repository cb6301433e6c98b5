// Tests of the input maps of the homology inference (thesis 5.1, 5.4.5) and of their files:
// parsing of every reference .vtpm/.pinned/.vts/.mat file, round trips, harmonic transfer by
// vertex-to-point, landmark, functional and closest-point maps, rigid alignment, Laplacian
// eigenbases, bad inputs (data/bad_maps/), and identical results on CGAL::Surface_mesh,
// CGAL::Polyhedron_3 and OpenMesh.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_meshes.h"
#include "smt_test.h"

#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/cohomology_basis.h>
#include <CGAL/Surface_map_topology/homology_basis.h>
#include <CGAL/Surface_map_topology/periodic_potential.h>
#include <CGAL/Surface_map_topology/surface_maps.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <numeric>
#include <random>

namespace SMT = CGAL::Surface_map_topology;
namespace SIO = CGAL::Surface_map_topology::IO;
using smt_test::Polyhedron;
using smt_test::Surface_mesh;

namespace {

std::string data(const std::string& name) { return smt_test::shared_data("homology_inference/" + name); }
std::string bad(const std::string& name) { return smt_test::test_data("bad_maps/" + name); }

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class Mesh>
Mesh read_mesh(const std::string& path) {
  Mesh m;
  SIO::read_surface_mesh(path, m);
  return m;
}

template <class Mesh>
Mesh mesh_of(const SIO::Polygon_soup& soup) {
  Mesh m;
  smt_test::build_mesh(soup, m);
  return m;
}

// Periodic encodings of the harmonic cohomology basis (5.4.3, 5.4.4): smooth unit fields.
template <class Mesh>
SMT::Periodic_fields harmonic_fields(const Mesh& mesh) {
  const auto basis = SMT::compute_homology_basis(mesh);
  const SMT::Harmonic_basis h = SMT::harmonic_cohomology_basis(basis);
  return SMT::encode_periodic(basis.indexed_mesh(), h.forms, basis.base_vertex_index());
}

double max_difference(const SMT::Periodic_fields& a, const SMT::Periodic_fields& b) {
  if(a.rows() != b.rows() || a.cols() != b.cols()) return std::numeric_limits<double>::infinity();
  return (a - b).cwiseAbs().maxCoeff();
}

std::filesystem::path scratch_dir() {
  std::filesystem::path p = std::filesystem::temp_directory_path() / ("smt_test_surface_maps_" + std::to_string(::getpid()));
  std::filesystem::create_directories(p);
  return p;
}

// ---------------------------------------------------------------------------------------------

struct Vtpm_case {
  const char* source;
  const char* target;
  const char* map;
  std::size_t unmapped;
};

const Vtpm_case vtpm_cases[] = {
    {"bob_tri.obj", "donut.obj", "bob_tri_on_donut.vtpm", 0},
    {"dog_on_box.obj", "elephant_on_box.obj", "dog_on_elephant.vtpm", 3033},
    {"double_torus_round_iso.obj", "double_torus_blocky.obj", "double_torus_round_iso_on_blocky_id.vtpm", 0},
    {"double_torus_round_iso.obj", "double_torus_blocky.obj", "double_torus_round_iso_on_blocky_handle_twist.vtpm", 0},
    {"double_torus_round_iso.obj", "double_torus_blocky.obj", "double_torus_round_iso_on_blocky_half_twist.vtpm", 0},
    {"double_torus_round_iso.obj", "double_torus_blocky.obj", "double_torus_round_iso_on_blocky_full_twist.vtpm", 0},
    {"mac_blocky.obj", "mac_smooth.obj", "mac_blocky_on_smooth_noisy.vtpm", 0},
    {"mac_blocky.obj", "mac_smooth.obj", "mac_blocky_on_smooth_twisted.vtpm", 0},
    {"pretzel.obj", "three_hole_smooth.obj", "pretzel_on_three_hole_smooth.vtpm", 0},
};

void test_reference_files() {
  if(data("SOURCE.md").empty()) {
    smt_test::skip("reference data homology_inference/ not found");
    return;
  }
  const std::filesystem::path dir = scratch_dir();
  std::map<std::string, Surface_mesh> meshes;
  auto mesh = [&](const std::string& name) -> const Surface_mesh& {
    auto it = meshes.find(name);
    if(it == meshes.end()) it = meshes.emplace(name, read_mesh<Surface_mesh>(data(name))).first;
    return it->second;
  };
  for(const Vtpm_case& c : vtpm_cases) {
    const Surface_mesh& a = mesh(c.source);
    const Surface_mesh& b = mesh(c.target);
    const auto t0 = std::chrono::steady_clock::now();
    const SMT::Vertex_to_point_map map = SIO::read_vertex_to_point_map(data(c.map), a, b);
    const double t = seconds_since(t0);
    std::cout << c.map << ": " << map.description() << ", read in " << t << " s" << std::endl;
    SMT_CHECK_EQ(map.number_of_source_vertices(), num_vertices(a));
    SMT_CHECK_EQ(map.number_of_target_vertices(), num_vertices(b));
    SMT_CHECK_EQ(map.number_of_source_vertices() - map.number_of_mapped_vertices(), c.unmapped);
    SMT_CHECK_EQ(map.is_dense(), c.unmapped == 0);
    // Round trip: writing and reading back gives the same points.
    const std::string copy = (dir / c.map).string();
    SIO::write_vertex_to_point_map(copy, map);
    const SMT::Vertex_to_point_map back = SIO::read_vertex_to_point_map(copy, a, b);
    SMT_CHECK(back.points() == map.points());
    const SIO::Vertex_to_point_file raw = SIO::read_vtpm(data(c.map));
    SMT_CHECK(raw.points == map.points());
    SMT_CHECK_EQ(raw.lines.front(), std::size_t(3));
  }

  // bob_tri_on_donut.vtpm sends every bob_tri_donut.pinned landmark to within 0.001 of its
  // partner in donut_bob.pinned (SOURCE.md): this checks the halfedge / alpha / beta convention.
  {
    const Surface_mesh& bob = mesh("bob_tri.obj");
    const Surface_mesh& donut = mesh("donut.obj");
    const std::vector<int> lb = SIO::read_landmarks(data("bob_tri_donut.pinned"), bob);
    const std::vector<int> ld = SIO::read_landmarks(data("donut_bob.pinned"), donut);
    SMT_CHECK_EQ(lb.size(), std::size_t(9));
    SMT_CHECK_EQ(ld.size(), std::size_t(9));
    const SMT::Vertex_to_point_map map = SIO::read_vertex_to_point_map(data("bob_tri_on_donut.vtpm"), bob, donut);
    double worst = 0;
    for(std::size_t i = 0; i < lb.size() && i < ld.size(); ++i) {
      const auto p = map.position(static_cast<std::size_t>(lb[i]));
      const auto& q = map.target_mesh().points[ld[i]];
      worst = std::max(worst, std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2])));
    }
    SMT_CHECK_LE(worst, 1e-3);
    const SMT::Landmark_map lm = SIO::read_landmark_map(data("bob_tri_donut.pinned"), data("donut_bob.pinned"), bob, donut);
    SMT_CHECK_EQ(lm.number_of_landmarks(), std::size_t(9));
  }
  {
    const Surface_mesh& pyramid = mesh("pyramid_frame.obj");
    const Surface_mesh& eiffel = mesh("eiffel_tower.obj");
    const SMT::Landmark_map lm = SIO::read_landmark_map(data("pyramid_frame.pinned"), data("eiffel_tower.pinned"), pyramid, eiffel);
    SMT_CHECK_EQ(lm.number_of_landmarks(), std::size_t(29));
    SMT_CHECK_EQ(lm.number_of_source_vertices(), std::size_t(5626));
    SMT_CHECK_EQ(lm.number_of_target_vertices(), std::size_t(8043));
    const std::string copy = (dir / "pyramid_frame.pinned").string();
    SIO::write_landmarks(copy, lm.source_landmarks());
    SMT_CHECK(SIO::read_landmarks(copy, pyramid) == lm.source_landmarks());
  }
  {
    const Surface_mesh& s108 = mesh("shrec07_108.off");
    const Surface_mesh& s105 = mesh("shrec07_105.off");
    const SIO::Landmark_file f108 = SIO::read_landmark_file(data("shrec07_108.vts"));
    SMT_CHECK_EQ(f108.ids.size(), std::size_t(17));
    SMT_CHECK(f108.has_points);
    const std::vector<int> l108 = SIO::read_landmarks(data("shrec07_108.vts"), s108);
    const std::vector<int> l105 = SIO::read_landmarks(data("shrec07_105.vts"), s105);
    SMT_CHECK_EQ(l105.size(), std::size_t(17));
    const std::string copy = (dir / "shrec07_108.vts").string();
    SIO::write_vts(copy, l108, s108);
    const SIO::Landmark_file back = SIO::read_landmark_file(copy);
    SMT_CHECK(back.ids == f108.ids);
    SMT_CHECK_EQ(SIO::read_landmarks(copy, s108).size(), std::size_t(17));

    // Extrinsic registration (Fig. 5.7): align 108 onto 105 by the landmarks, then project.
    const SMT::Similarity_transformation t = SMT::rigid_alignment(s108, s105, l108, l105, true);
    const SMT::Similarity_transformation none = SMT::rigid_alignment(s108, s105, l108, l105, false);
    SMT_CHECK(t.rms_error <= none.rms_error + 1e-12);
    SMT_CHECK_NEAR(t.rotation.determinant(), 1.0, 1e-12);
    const auto t0 = std::chrono::steady_clock::now();
    const SMT::Closest_point_map cp(s108, s105, t);
    std::cout << cp.description() << ", built in " << seconds_since(t0) << " s (projection " << cp.projection_time_s()
              << " s), landmark rms after alignment " << t.rms_error << std::endl;
    SMT_CHECK(cp.is_dense());
    SMT_CHECK_EQ(cp.number_of_source_vertices(), std::size_t(10500));
    SMT_CHECK(cp.max_distance() < 1.0);
  }
  {
    const Eigen::MatrixXd c = SIO::read_matrix(data("komainu_fmap.mat"));
    SMT_CHECK_EQ(c.rows(), 50);
    SMT_CHECK_EQ(c.cols(), 50);
    SMT_CHECK(c.allFinite());
    SMT_CHECK_NEAR(c(0, 0), 1.00577, 1e-12);
    SMT_CHECK_EQ(SIO::read_matrix(data("komainu_fmap.mat"), 50, 50).rows(), 50);
    SMT_CHECK_THROWS(SMT::File_error, SIO::read_matrix(data("komainu_fmap.mat"), 50, 40), "matrix is 50 x 50, expected 50 x 40");
    const std::string copy = (dir / "komainu_fmap.mat").string();
    SIO::write_matrix(copy, c);
    SMT_CHECK(SIO::read_matrix(copy) == c);
  }
  // Atomic writers leave no temporary files behind, and fail cleanly.
  std::size_t leftovers = 0;
  for(const auto& entry : std::filesystem::directory_iterator(dir))
    if(entry.path().string().find(".tmp-") != std::string::npos) ++leftovers;
  SMT_CHECK_EQ(leftovers, std::size_t(0));
  SMT_CHECK_THROWS(SMT::File_error, SIO::write_landmarks((dir / "missing_folder" / "x.pinned").string(), {1, 2, 3}),
                   "cannot create a temporary file");
  SMT_CHECK(!std::filesystem::exists(dir / "missing_folder"));
  std::filesystem::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------

void test_identity_and_landmark_transfer() {
  const Surface_mesh torus = mesh_of<Surface_mesh>(smt_test::torus_soup(48, 24));
  const SMT::Periodic_fields z = harmonic_fields(torus);
  SMT_CHECK_EQ(z.cols(), 2);
  const std::size_t n = num_vertices(torus);
  std::vector<int> identity(n);
  std::iota(identity.begin(), identity.end(), 0);

  // Identity vertex-to-vertex map: transfers the smooth field back to itself.
  const SMT::Vertex_to_point_map id = SMT::Vertex_to_point_map::from_vertex_map(torus, torus, identity);
  SMT_CHECK(id.is_dense());
  SMT::Transfer_statistics st;
  const SMT::Periodic_fields zt = id.transfer(z, st);
  std::cout << "identity transfer: max error " << max_difference(z, zt) << ", fit rms " << st.fit_rms << ", |z| in ["
            << st.min_modulus << ", " << st.max_modulus << "], " << st.total_time_s() << " s" << std::endl;
  SMT_CHECK_LE(max_difference(z, zt), 1e-2);
  SMT_CHECK_EQ(st.samples, n);
  SMT_CHECK_EQ(st.uncovered_target_vertices, std::size_t(0));
  SMT_CHECK_EQ(st.weak_vertices, std::size_t(0));
  SMT_CHECK(st.min_modulus > 0.9);
  // The decoded cocycles agree (5.4.4): the transfer keeps the cohomology.
  const SMT::internal::Indexed_mesh& m = id.target_mesh();
  const SMT::Decoded_cocycles d0 = SMT::decode_periodic(m, z), d1 = SMT::decode_periodic(m, zt);
  SMT_CHECK_LE((d0.forms - d1.forms).cwiseAbs().maxCoeff(), 1e-3);
  SMT_CHECK_EQ(d1.unreliable_edges, std::size_t(0));

  // A map given on a third of the vertices: the others get smooth values from the smoothness term.
  std::vector<int> sparse_image(n, -1);
  for(std::size_t v = 0; v < n; v += 3) sparse_image[v] = static_cast<int>(v);
  const SMT::Vertex_to_point_map partial = SMT::Vertex_to_point_map::from_vertex_map(torus, torus, sparse_image);
  SMT_CHECK(!partial.is_dense());
  const SMT::Periodic_fields zp = partial.transfer(z, st);
  std::cout << "partial transfer: max error " << max_difference(z, zp) << ", " << st.uncovered_target_vertices
            << " uncovered vertices, " << st.weak_vertices << " weak" << std::endl;
  SMT_CHECK_LE(max_difference(z, zp), 5e-2);
  SMT_CHECK(st.uncovered_target_vertices > 0);
  SMT_CHECK_EQ(st.weak_vertices, std::size_t(0));

  // The smoothness weight is a named parameter.
  const SMT::Vertex_to_point_map smoother =
      SMT::Vertex_to_point_map::from_vertex_map(torus, torus, identity, SMT::parameters::smoothness_weight(0.5));
  SMT_CHECK_EQ(smoother.options().smoothness_weight, 0.5);
  const SMT::Periodic_fields zs = smoother.transfer(z, st);
  SMT_CHECK(max_difference(z, zs) > max_difference(z, zt));
  SMT_CHECK_EQ(st.smoothness_weight, 0.5);

  // Smoothness energy: automatic keeps the squared Laplacian on this small target; the
  // Dirichlet energy (dense maps) transfers the smooth field just as well.
  SMT_CHECK(st.smoothness_energy == SMT::Smoothness_energy::squared_laplacian);
  const SMT::Vertex_to_point_map dirichlet = SMT::Vertex_to_point_map::from_vertex_map(
      torus, torus, identity, SMT::parameters::smoothness_energy(SMT::Smoothness_energy::dirichlet));
  const SMT::Periodic_fields zd = dirichlet.transfer(z, st);
  SMT_CHECK(st.smoothness_energy == SMT::Smoothness_energy::dirichlet);
  SMT_CHECK_LE(max_difference(z, zd), 1e-2);
  SMT_CHECK_LE((SMT::decode_periodic(m, zd).forms - d0.forms).cwiseAbs().maxCoeff(), 1e-3);
  SMT::Interpolation_options forced = dirichlet.options();
  forced.dirichlet_min_vertices = 0; // automatic now sees a large enough dense target
  forced.smoothness_energy = SMT::Smoothness_energy::automatic;
  SMT::Vertex_to_point_map automatic = dirichlet;
  automatic.set_options(forced);
  SMT_CHECK(automatic.transfer(z, st) == zd);
  SMT_CHECK(st.smoothness_energy == SMT::Smoothness_energy::dirichlet);
  forced.dense_coverage = 1.01; // no map covers more than all vertices: squared Laplacian
  automatic.set_options(forced);
  automatic.transfer(z, st);
  SMT_CHECK(st.smoothness_energy == SMT::Smoothness_energy::squared_laplacian);

  // Robust reweighting (IRLS): with a fifth of the samples sent to random vertices, the
  // reweighted transfer is closer to the field than plain least squares, and 0 rounds is the
  // plain transfer.
  std::vector<int> noisy = identity;
  std::mt19937 random(5);
  for(std::size_t v = 0; v < n; v += 5) noisy[v] = static_cast<int>(random() % n);
  SMT::Vertex_to_point_map with_outliers = SMT::Vertex_to_point_map::from_vertex_map(torus, torus, noisy);
  const SMT::Periodic_fields plain = with_outliers.transfer(z, st);
  SMT_CHECK_EQ(st.robust_iterations, 0);
  SMT::Interpolation_options robust = with_outliers.options();
  robust.robust_iterations = 2;
  with_outliers.set_options(robust);
  const SMT::Periodic_fields reweighted = with_outliers.transfer(z, st);
  SMT_CHECK_EQ(st.robust_iterations, 2);
  const double plain_error = (plain - z).norm(), robust_error = (reweighted - z).norm();
  std::cout << "transfer with 20% outliers: error " << plain_error << " plain, " << robust_error << " reweighted"
            << std::endl;
  SMT_CHECK(robust_error < plain_error); // measured: 17.4 against 18.7 (the tie between a sample and an
  // outlier on the same vertex is broken only by the weak smoothness term)

  // Landmarks: 40 pairs of the identity. The interpolation reproduces the values there.
  std::vector<int> landmarks;
  for(int k = 0; k < 40; ++k) landmarks.push_back(static_cast<int>((997 * k) % n));
  const SMT::Landmark_map lm(torus, torus, landmarks, landmarks);
  const SMT::Periodic_fields zl = lm.transfer(z, st);
  double at_landmarks = 0;
  for(int v : landmarks) at_landmarks = std::max(at_landmarks, (zl.row(v) - z.row(v)).cwiseAbs().maxCoeff());
  std::cout << "landmark transfer: error at landmarks " << at_landmarks << ", fit rms " << st.fit_rms << ", |z| in ["
            << st.min_modulus << ", " << st.max_modulus << "], " << st.weak_vertices << " weak vertices" << std::endl;
  SMT_CHECK_LE(at_landmarks, 2e-2);
  SMT_CHECK_EQ(st.samples, std::size_t(40));
  SMT_CHECK(st.uncovered_target_vertices == n - 40);
  SMT_CHECK(zl.allFinite());

  // Landmark errors.
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::Landmark_map(torus, torus, {1, 2, 3}, {1, 2}), "3 source landmarks but 2 target landmarks");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::Landmark_map(torus, torus, {1, 2}, {1, 2}), "at least 3 are needed");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::Landmark_map(torus, torus, {1, 2, 1}, {1, 2, 3}), "duplicate landmark");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::Landmark_map(torus, torus, {1, 2, 3}, {1, 2, 5000}), "out of range");
  SMT_CHECK_THROWS(SMT::Invalid_input, lm.transfer(SMT::Periodic_fields::Ones(5, 2)), "the fields have 5 rows");

  // Vertex-to-point errors.
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::Vertex_to_point_map(torus, torus, std::vector<SMT::Barycentric_point>(3)),
                   "3 points given, expected one per source vertex (1152)");
  std::vector<SMT::Barycentric_point> points = id.points();
  points[7] = SMT::Barycentric_point{0, 500, 0.2, 0.2};
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::Vertex_to_point_map(torus, torus, points),
                   "source vertex 7: halfedge (0, 500) is not in the target mesh");
  points = id.points();
  points[9].alpha = 1.5;
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::Vertex_to_point_map(torus, torus, points), "source vertex 9: barycentric weights (1.5, 0) out of range");
  const SMT::Vertex_to_point_map empty(torus, torus, std::vector<SMT::Barycentric_point>(n));
  SMT_CHECK_EQ(empty.number_of_mapped_vertices(), std::size_t(0));
  SMT_CHECK_THROWS(SMT::Invalid_input, empty.transfer(z), "the map has no samples");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::Vertex_to_point_map::from_vertex_map(torus, torus, std::vector<int>(n, 5000)),
                   "source vertex 0 is sent to 5000");
  SMT::Vertex_to_point_map bad_weight = id;
  bad_weight.set_options(SMT::Interpolation_options{0.0, 0.1});
  SMT_CHECK_THROWS(SMT::Invalid_input, bad_weight.transfer(z), "smoothness weight must be positive");
}

// ---------------------------------------------------------------------------------------------

Eigen::Matrix3d rotation_about(Eigen::Vector3d axis, double angle) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

void test_alignment_and_closest_points() {
  const SIO::Polygon_soup soup = smt_test::torus_soup(40, 20);
  const Surface_mesh torus = mesh_of<Surface_mesh>(soup);
  const Eigen::Matrix3d R = rotation_about({0.3, -0.5, 0.8}, 1.1);
  const Eigen::Vector3d t(1, -2, 3);
  std::vector<std::array<double, 3>> moved, scaled;
  for(const auto& p : soup.points) {
    const Eigen::Vector3d x = R * Eigen::Vector3d(p[0], p[1], p[2]);
    moved.push_back({x[0] + t[0], x[1] + t[1], x[2] + t[2]});
    scaled.push_back({1.7 * x[0] + t[0], 1.7 * x[1] + t[1], 1.7 * x[2] + t[2]});
  }
  const SMT::Similarity_transformation rigid = SMT::rigid_alignment(soup.points, moved);
  SMT_CHECK_LE((rigid.rotation - R).cwiseAbs().maxCoeff(), 1e-10);
  SMT_CHECK_LE((rigid.translation - t).cwiseAbs().maxCoeff(), 1e-10);
  SMT_CHECK_EQ(rigid.scale, 1.0);
  SMT_CHECK_LE(rigid.rms_error, 1e-10);
  const SMT::Similarity_transformation similar = SMT::rigid_alignment(soup.points, scaled, true);
  SMT_CHECK_LE((similar.rotation - R).cwiseAbs().maxCoeff(), 1e-10);
  SMT_CHECK_NEAR(similar.scale, 1.7, 1e-10);
  SMT_CHECK_LE(similar.rms_error, 1e-9);
  const SMT::Similarity_transformation no_scale = SMT::rigid_alignment(soup.points, scaled, false);
  SMT_CHECK_LE((no_scale.rotation - R).cwiseAbs().maxCoeff(), 1e-10); // centered data: rotation still exact
  SMT_CHECK(no_scale.rms_error > 0.1);
  // A reflection is not a rotation: the best rotation has determinant +1.
  std::vector<std::array<double, 3>> mirrored;
  for(const auto& p : soup.points) mirrored.push_back({-p[0], p[1], p[2]});
  SMT_CHECK_NEAR(SMT::rigid_alignment(soup.points, mirrored).rotation.determinant(), 1.0, 1e-12);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::rigid_alignment({{0, 0, 0}, {1, 0, 0}}, {{0, 0, 0}, {1, 0, 0}}), "at least 3 are needed");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::rigid_alignment({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}),
                   "collinear");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::rigid_alignment({{0, 0, 0}}, {{0, 0, 0}, {1, 0, 0}}), "1 source points but 2 target points");

  // Closest points of a mesh onto itself: the identity.
  auto check_identity = [](const SMT::Vertex_to_point_map& map, const char* what) {
    std::size_t wrong = 0;
    double worst = 0;
    for(std::size_t v = 0; v < map.number_of_source_vertices(); ++v) {
      const std::array<int, 3> tri = map.triangle(v);
      const std::array<double, 3> w = map.weights(v);
      double on_v = 0;
      for(int k = 0; k < 3; ++k)
        if(tri[k] == static_cast<int>(v)) on_v += w[k];
      if(!(on_v >= 1 - 1e-9)) ++wrong;
      const auto p = map.position(v);
      const auto& q = map.target_mesh().points[v];
      worst = std::max(worst, std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]));
    }
    std::cout << what << ": " << wrong << " vertices not sent to themselves, worst position error " << worst << std::endl;
    SMT_CHECK_EQ(wrong, std::size_t(0));
    SMT_CHECK_LE(worst, 1e-9);
  };
  const SMT::Closest_point_map self(torus, torus);
  SMT_CHECK(self.is_dense());
  SMT_CHECK_LE(self.max_distance(), 1e-12);
  check_identity(self, "closest points of the torus onto itself");
  const SMT::Periodic_fields z = harmonic_fields(torus);
  SMT_CHECK_LE(max_difference(self.transfer(z), z), 1e-2);

  // The same after a known rigid motion, undone by the alignment from landmark pairs.
  SIO::Polygon_soup moved_soup = soup;
  moved_soup.points = moved;
  const Surface_mesh moved_torus = mesh_of<Surface_mesh>(moved_soup);
  std::vector<int> ids;
  for(int k = 0; k < 12; ++k) ids.push_back(67 * k);
  const SMT::Similarity_transformation back = SMT::rigid_alignment(moved_torus, torus, ids, ids);
  SMT_CHECK_LE((back.rotation - R.transpose()).cwiseAbs().maxCoeff(), 1e-10);
  const SMT::Closest_point_map aligned(moved_torus, torus, back);
  SMT_CHECK_LE(aligned.max_distance(), 1e-9);
  check_identity(aligned, "closest points after alignment");

  std::string donut = data("donut.obj");
  if(donut.empty()) {
    smt_test::skip("donut.obj not found: closest points on a scanned mesh");
    return;
  }
  const Surface_mesh d = read_mesh<Surface_mesh>(donut);
  const SMT::Closest_point_map dself(d, d);
  check_identity(dself, "closest points of donut.obj onto itself");
}

// ---------------------------------------------------------------------------------------------

void test_functional_maps() {
#ifdef CGAL_SURFACE_MAP_TOPOLOGY_HAS_SPECTRA
  const Surface_mesh torus = mesh_of<Surface_mesh>(smt_test::torus_soup(24, 12));
  const int k = 12;
  const auto t0 = std::chrono::steady_clock::now();
  const SMT::Laplacian_eigenbasis basis = SMT::laplacian_eigenbasis(torus, k);
  std::cout << "eigenbasis (288 vertices, k = 12): " << seconds_since(t0) << " s, eigenvalues " << basis.eigenvalues.transpose()
            << std::endl;
  SMT_CHECK_EQ(basis.eigenvectors.rows(), 288);
  SMT_CHECK_EQ(basis.eigenvectors.cols(), k);
  SMT_CHECK_LE(std::abs(basis.eigenvalues[0]), 1e-8 * basis.eigenvalues[k - 1]);
  bool ascending = true;
  for(int j = 1; j < k; ++j) ascending = ascending && basis.eigenvalues[j] >= basis.eigenvalues[j - 1];
  SMT_CHECK(ascending);
  const Eigen::MatrixXd gram = basis.eigenvectors.transpose() * basis.mass.asDiagonal() * basis.eigenvectors;
  SMT_CHECK_LE((gram - Eigen::MatrixXd::Identity(k, k)).cwiseAbs().maxCoeff(), 1e-8);
  {
    const SMT::internal::Indexed_face_graph<Surface_mesh> ig(torus);
    const auto cot = SMT::internal::cotangent_weights(ig.mesh());
    std::vector<int> rows(288);
    std::iota(rows.begin(), rows.end(), 0);
    const Eigen::SparseMatrix<double> L = SMT::internal::cotangent_laplacian(ig.mesh(), cot.weights, rows, 288);
    const Eigen::MatrixXd residual =
        L * basis.eigenvectors - basis.mass.asDiagonal() * basis.eigenvectors * basis.eigenvalues.asDiagonal();
    SMT_CHECK_LE(residual.cwiseAbs().maxCoeff(), 1e-7);
  }
  // Same eigenbasis on another mesh type, bit for bit.
  const Polyhedron ptorus = mesh_of<Polyhedron>(smt_test::torus_soup(24, 12));
  const SMT::Laplacian_eigenbasis pbasis = SMT::laplacian_eigenbasis(ptorus, k);
  SMT_CHECK(pbasis.eigenvalues == basis.eigenvalues);
  SMT_CHECK(pbasis.eigenvectors == basis.eigenvectors);

  // Identity C with the same basis: an (M-orthogonal) projection onto the span of the basis.
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(k, k);
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  SMT::Periodic_fields f(288, 3);
  for(Eigen::Index i = 0; i < f.rows(); ++i)
    for(Eigen::Index j = 0; j < f.cols(); ++j) f(i, j) = {normal(rng), normal(rng)};
  for(int weighted = 0; weighted < 2; ++weighted) {
    const SMT::Functional_map fm = weighted ? SMT::Functional_map(I, basis.eigenvectors, basis.eigenvectors, basis.mass)
                                            : SMT::Functional_map(I, basis.eigenvectors, basis.eigenvectors);
    SMT::Transfer_statistics st;
    const SMT::Periodic_fields g = fm.transfer(f, st);
    const SMT::Periodic_fields h = fm.transfer(g);
    SMT_CHECK_LE(max_difference(g, h), 1e-9 * g.cwiseAbs().maxCoeff());
    SMT_CHECK(g.norm() < 0.5 * f.norm());
    const SMT::Periodic_fields in_span = basis.eigenvectors.cast<std::complex<double>>() * f.topRows(k);
    SMT_CHECK_LE(max_difference(fm.transfer(in_span), in_span), 1e-9 * in_span.cwiseAbs().maxCoeff());
    SMT_CHECK_EQ(st.target_vertices, std::size_t(288));
  }
  // A permutation C maps basis function i to basis function p(i).
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(k, k);
  for(int j = 0; j < k; ++j) P((j + 1) % k, j) = 1;
  const SMT::Functional_map perm(P, basis.eigenvectors, basis.eigenvectors, basis.mass);
  const SMT::Periodic_fields e2 = basis.eigenvectors.col(2).cast<std::complex<double>>();
  SMT_CHECK_LE(max_difference(perm.transfer(e2), basis.eigenvectors.col(3).cast<std::complex<double>>()), 1e-9);

  // Reading a functional map from .mat files.
  const std::filesystem::path dir = scratch_dir();
  SIO::write_matrix((dir / "C.mat").string(), P);
  SIO::write_matrix((dir / "phi.mat").string(), basis.eigenvectors);
  const SMT::Functional_map read = SIO::read_functional_map((dir / "C.mat").string(), (dir / "phi.mat").string(),
                                                            (dir / "phi.mat").string(), 288, 288);
  SMT_CHECK(read.matrix() == P);
  SMT_CHECK(read.source_basis() == basis.eigenvectors);
  SMT_CHECK_THROWS(SMT::File_error,
                   SIO::read_functional_map((dir / "C.mat").string(), (dir / "phi.mat").string(), (dir / "phi.mat").string(), 288, 300),
                   "phi.mat:1: matrix is 288 x 12, expected 300 x any");
  std::filesystem::remove_all(dir);

  // Errors.
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::Functional_map(Eigen::MatrixXd::Identity(5, 5), basis.eigenvectors, basis.eigenvectors),
                   "C is 5 x 5, expected 12 x 12");
  Eigen::MatrixXd degenerate = basis.eigenvectors;
  degenerate.col(3) = degenerate.col(2);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::Functional_map(I, degenerate, basis.eigenvectors), "Phi_A has rank 11");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::Functional_map(I, basis.eigenvectors, basis.eigenvectors, Eigen::VectorXd::Ones(5)),
                   "the mass vector has 5 entries, expected 288");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::laplacian_eigenbasis(torus, 288), "need 1 <= k < 288");
#else
  smt_test::skip("Spectra not available: Laplacian eigenbases");
#endif
}

// ---------------------------------------------------------------------------------------------

void test_bad_files() {
  const Surface_mesh torus = mesh_of<Surface_mesh>(smt_test::torus_soup(6, 4));
  auto read_map = [&](const char* name) { return SIO::read_vertex_to_point_map(bad(name), torus, torus); };
  // A correct file for comparison: the bad ones differ from it in one place.
  SMT_CHECK_THROWS(SMT::File_error, read_map("empty.vtpm"), "empty.vtpm: file is empty");
  SMT_CHECK_THROWS(SMT::File_error, read_map("does_not_exist.vtpm"), "does_not_exist.vtpm: cannot open file");
  SMT_CHECK_THROWS(SMT::File_error, read_map("truncated.vtpm"), "truncated.vtpm: file ends after 10 of 24 vertex lines");
  SMT_CHECK_THROWS(SMT::File_error, read_map("header_mismatch.vtpm"),
                   "header_mismatch.vtpm:1: header says 25 source vertices, the source mesh has 24");
  SMT_CHECK_THROWS(SMT::File_error, read_map("target_header_mismatch.vtpm"),
                   "target_header_mismatch.vtpm:2: header says 30 target vertices, the target mesh has 24");
  SMT_CHECK_THROWS(SMT::File_error, read_map("missing_halfedge.vtpm"), "missing_halfedge.vtpm:17: halfedge (0, 13) is not in the target mesh");
  SMT_CHECK_THROWS(SMT::File_error, read_map("weights_out_of_range.vtpm"),
                   "weights_out_of_range.vtpm:9: barycentric weights (0.7, 0.6) out of range");
  SMT_CHECK_THROWS(SMT::File_error, read_map("nan.vtpm"), "nan.vtpm:6: barycentric weights (nan, 0.1) are not finite");
  SMT_CHECK_THROWS(SMT::File_error, read_map("non_numeric.vtpm"), "non_numeric.vtpm:7: cannot read barycentric weight 'abc'");
  SMT_CHECK_THROWS(SMT::File_error, read_map("non_numeric_index.vtpm"), "non_numeric_index.vtpm:8: cannot read vertex index 'x5'");
  SMT_CHECK_THROWS(SMT::File_error, read_map("token_count.vtpm"), "token_count.vtpm:5: expected 'i j alpha beta', found 3 values");
  SMT_CHECK_THROWS(SMT::File_error, read_map("bad_unmapped.vtpm"), "bad_unmapped.vtpm:10: unmapped vertices must be written '-1 -1 0 0'");
  SMT_CHECK_THROWS(SMT::File_error, read_map("vertex_out_of_range.vtpm"),
                   "vertex_out_of_range.vtpm:11: halfedge (8, 99) refers to a vertex out of range (the target mesh has 24 vertices)");
  SMT_CHECK_THROWS(SMT::File_error, read_map("extra_lines.vtpm"), "extra_lines.vtpm:27: unexpected content after the 24 vertex lines");
  SMT_CHECK_THROWS(SMT::File_error, read_map("bad_header.vtpm"), "bad_header.vtpm:1: expected the number of source vertices, found 'twenty-four'");
  // File_error is an Invalid_input: tools can catch either.
  SMT_CHECK_THROWS(SMT::Invalid_input, read_map("truncated.vtpm"), "truncated");

  SMT_CHECK_THROWS(SMT::File_error, SIO::read_matrix(bad("empty.mat")), "empty.mat: file is empty");
  SMT_CHECK_THROWS(SMT::File_error, SIO::read_matrix(bad("truncated.mat")), "truncated.mat: file ends after 8 of 9 values");
  SMT_CHECK_THROWS(SMT::File_error, SIO::read_matrix(bad("extra_values.mat")), "extra_values.mat:4: unexpected value '5'");
  SMT_CHECK_THROWS(SMT::File_error, SIO::read_matrix(bad("nan.mat")), "nan.mat:3: matrix entry nan is not finite");
  SMT_CHECK_THROWS(SMT::File_error, SIO::read_matrix(bad("non_numeric.mat")), "non_numeric.mat:3: cannot read matrix entry 'four'");
  SMT_CHECK_THROWS(SMT::File_error, SIO::read_matrix(bad("wrong_size.mat"), 3, 3), "wrong_size.mat:1: matrix is 2 x 3, expected 3 x 3");
  SMT_CHECK_EQ(SIO::read_matrix(bad("wrong_size.mat")).cols(), 3);

  SMT_CHECK_THROWS(SMT::File_error, SIO::read_landmarks(bad("out_of_range.pinned"), torus),
                   "out_of_range.pinned:4: vertex id 24 out of range (the mesh has 24 vertices)");
  SMT_CHECK_EQ(SIO::read_landmarks(bad("out_of_range.pinned")).size(), std::size_t(4)); // syntax alone is fine
  SMT_CHECK_THROWS(SMT::File_error, SIO::read_landmarks(bad("duplicate.pinned"), torus),
                   "duplicate.pinned:4: duplicate landmark: vertex 2 is already listed on line 2");
  SMT_CHECK_THROWS(SMT::File_error, SIO::read_landmarks(bad("negative.pinned")), "negative.pinned:2: vertex id -2 is negative");
  SMT_CHECK_THROWS(SMT::File_error, SIO::read_landmarks(bad("non_numeric.pinned")), "non_numeric.pinned:3: cannot read vertex id 'three'");
  SMT_CHECK_THROWS(SMT::File_error, SIO::read_landmarks(bad("empty.pinned")), "empty.pinned: file has no content");
  SMT_CHECK_THROWS(SMT::File_error, SIO::read_landmark_map(bad("too_few.pinned"), bad("too_few.pinned"), torus, torus),
                   "too_few.pinned: 2 landmarks, at least 3 are needed");
  SMT_CHECK_THROWS(SMT::File_error, SIO::read_landmark_map(bad("four.pinned"), bad("three.pinned"), torus, torus),
                   "four.pinned lists 4 landmarks but");
  SMT_CHECK_EQ(SIO::read_landmark_map(bad("three.pinned"), bad("three.pinned"), torus, torus).number_of_landmarks(), std::size_t(3));
  SMT_CHECK_THROWS(SMT::File_error, SIO::read_landmarks(bad("truncated.vts")), "truncated.vts:2: incomplete record");
  SMT_CHECK_THROWS(SMT::File_error, SIO::read_landmarks(bad("wrong_point.vts"), torus), "wrong_point.vts:2: the file places vertex 1 at (5 5 5)");
}

// ---------------------------------------------------------------------------------------------

template <class Mesh>
SMT::Periodic_fields double_torus_transfer(SMT::Transfer_statistics& st) {
  const Mesh a = read_mesh<Mesh>(data("double_torus_round_iso.obj"));
  const Mesh b = read_mesh<Mesh>(data("double_torus_blocky.obj"));
  const SMT::Vertex_to_point_map map = SIO::read_vertex_to_point_map(data("double_torus_round_iso_on_blocky_id.vtpm"), a, b);
  return map.transfer(harmonic_fields(a), st);
}

void test_mesh_types() {
  if(data("double_torus_round_iso.obj").empty()) {
    smt_test::skip("reference data not found: vtpm transfer on three mesh types");
    return;
  }
  SMT::Transfer_statistics st;
  const SMT::Periodic_fields z_sm = double_torus_transfer<Surface_mesh>(st);
  std::cout << "double torus id map (3710 target vertices): transfer " << st.total_time_s() << " s (assembly "
            << st.assembly_time_s << ", factorization " << st.factorization_time_s << ", solve " << st.solve_time_s
            << "), |z| in [" << st.min_modulus << ", " << st.max_modulus << "], mean " << st.mean_modulus << ", "
            << st.weak_vertices << " weak, " << st.uncovered_target_vertices << " uncovered" << std::endl;
  SMT_CHECK_EQ(z_sm.rows(), 3710);
  SMT_CHECK_EQ(z_sm.cols(), 4);
  SMT_CHECK(st.min_modulus > 0.5); // biharmonic interpolation may overshoot 1 a little, but stays well away from 0
  const SMT::Periodic_fields z_p = double_torus_transfer<Polyhedron>(st);
  SMT_CHECK(z_p == z_sm);
#ifdef SMT_HAS_OPENMESH
  const SMT::Periodic_fields z_om = double_torus_transfer<smt_test::Open_mesh>(st);
  SMT_CHECK(z_om == z_sm);
#else
  smt_test::skip("OpenMesh not available");
#endif
}

// Timings of the transfer at 11k and 31k target vertices.
void test_timings() {
  if(data("mac_smooth.obj").empty()) {
    smt_test::skip("reference data not found: timings");
    return;
  }
  {
    const Surface_mesh a = read_mesh<Surface_mesh>(data("mac_blocky.obj"));
    const Surface_mesh b = read_mesh<Surface_mesh>(data("mac_smooth.obj"));
    const SMT::Vertex_to_point_map map = SIO::read_vertex_to_point_map(data("mac_blocky_on_smooth_noisy.vtpm"), a, b);
    SMT::Transfer_statistics st;
    map.transfer(harmonic_fields(a), st);
    std::cout << "mac_blocky -> mac_smooth (11018 target vertices, 4 fields): transfer " << st.total_time_s()
              << " s (assembly " << st.assembly_time_s << ", factorization " << st.factorization_time_s << ", solve "
              << st.solve_time_s << "), |z| in [" << st.min_modulus << ", " << st.max_modulus << "], " << st.weak_vertices
              << " weak" << std::endl;
    SMT_CHECK_LE(st.total_time_s(), 5.0);
  }
  {
    const Surface_mesh a = read_mesh<Surface_mesh>(data("komainu_a_25k.obj"));
    const Surface_mesh b = read_mesh<Surface_mesh>(data("komainu_b_31k.obj"));
    const SMT::Closest_point_map map(a, b);
    SMT::Transfer_statistics st;
    map.transfer(harmonic_fields(a), st);
    std::cout << "komainu A -> B by closest points (projection " << map.projection_time_s() << " s, mean distance "
              << map.mean_distance() << "; 31165 target vertices): transfer " << st.total_time_s() << " s (assembly "
              << st.assembly_time_s << ", factorization " << st.factorization_time_s << ", solve " << st.solve_time_s
              << "), |z| in [" << st.min_modulus << ", " << st.max_modulus << "], " << st.weak_vertices << " weak, "
              << st.uncovered_target_vertices << " uncovered" << std::endl;
    SMT_CHECK_EQ(st.target_vertices, std::size_t(31165));
    SMT_CHECK(st.smoothness_energy == SMT::Smoothness_energy::dirichlet); // dense map, large target
    SMT_CHECK_LE(st.total_time_s(), 5.0);
  }
}

} // namespace

int main() {
  try {
    test_bad_files();
    test_identity_and_landmark_transfer();
    test_alignment_and_closest_points();
    test_functional_maps();
    test_reference_files();
    test_mesh_types();
    test_timings();
  } catch(const std::exception& e) {
    std::cerr << "unexpected exception: " << e.what() << std::endl;
    smt_test::report(false, "no unexpected exception", __FILE__, __LINE__, e.what());
  }
  return smt_test::summary();
}
