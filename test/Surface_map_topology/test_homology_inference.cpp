// Tests of surface map homology inference (thesis chapter 5) against ground truth that does
// not depend on the choice of bases:
// - torus maps f(u, v) = A (u, v) mod 1 for many A in SL(2, Z) give back A up to the change of
//   basis between the loops and the (u, v) lattice, computed independently from winding numbers;
// - the identity of a mesh with two different base vertices gives the change of basis computed
//   from intersection numbers;
// - the reference double-torus maps: full twist = identity, half twist = involution, handle
//   twist = transvection, relative to the id map;
// - a map whose rounded unconstrained solution is not symplectic still gets a proven
//   symplectic optimum.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_meshes.h"
#include "smt_test.h"
#include "smt_torus_grid.h"

#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/infer_homology_map.h>
#include <CGAL/Surface_map_topology/surface_maps.h>

#include <cmath>
#include <map>
#include <random>

namespace SMT = CGAL::Surface_map_topology;
using smt_test::Surface_mesh;

namespace {

using smt_test::Identity_map;
using smt_test::Pullback_map;
using Grid_torus = smt_test::Torus_grid<Surface_mesh>;

std::vector<SMT::Integer_matrix> sl2z_matrices(int bound, std::size_t count) {
  std::vector<SMT::Integer_matrix> result;
  for(int a = -bound; a <= bound; ++a)
    for(int b = -bound; b <= bound; ++b)
      for(int c = -bound; c <= bound; ++c)
        for(int d = -bound; d <= bound; ++d)
          if(a * d - b * c == 1) {
            SMT::Integer_matrix x(2, 2);
            x << a, b, c, d;
            result.push_back(x);
          }
  // A deterministic spread over the whole list.
  std::vector<SMT::Integer_matrix> picked;
  for(std::size_t k = 0; k < count && k < result.size(); ++k) picked.push_back(result[k * result.size() / count]);
  return picked;
}

void test_torus_sl2z() {
  const Grid_torus source(26, 18, 2.0, 0.8), target(34, 22, 2.5, 0.9);
  const auto basis_a = SMT::compute_homology_basis(source.mesh);
  const auto basis_b = SMT::compute_homology_basis(target.mesh);
  const SMT::Integer_matrix pa = source.lattice_basis(basis_a), pb = target.lattice_basis(basis_b);
  SMT_CHECK(std::abs(static_cast<long>(SMT::exact_determinant(pa))) == 1);
  SMT_CHECK(std::abs(static_cast<long>(SMT::exact_determinant(pb))) == 1);
  const SMT::Integer_matrix pb_inverse = SMT::exact_inverse_unimodular(pb);
  std::vector<SMT::Integer_matrix> maps = sl2z_matrices(2, 14);
  SMT::Integer_matrix identity = SMT::Integer_matrix::Identity(2, 2);
  maps.insert(maps.begin(), identity);
  int recovered = 0;
  for(const SMT::Integer_matrix& A : maps) {
    // f(u, v) = A (u, v): each target vertex pulls back to A^{-1} (u', v') on the source.
    const SMT::Integer_matrix A_inverse = SMT::exact_inverse_unimodular(A);
    Pullback_map map;
    for(int v = 0; v < static_cast<int>(num_vertices(target.mesh)); ++v) {
      const auto [i, j] = target.coords(v);
      const double u = double(i) / target.n, w = double(j) / target.m;
      map.preimage.push_back(source.locate(A_inverse(0, 0) * u + A_inverse(0, 1) * w, A_inverse(1, 0) * u + A_inverse(1, 1) * w));
    }
    for(SMT::Homology_objective objective : {SMT::Homology_objective::field_alignment, SMT::Homology_objective::integral_matching}) {
      const auto r = SMT::infer_homology_map(source.mesh, target.mesh, map, SMT::parameters::objective(objective));
      const SMT::Integer_matrix expected = SMT::exact_product(SMT::exact_product(pb_inverse, A), pa);
      SMT_CHECK_EQ(r.genus, 1);
      SMT_CHECK(r.symplectic);
      SMT_CHECK_EQ(r.status, std::string("optimal"));
      const bool ok = r.homology_matrix == expected;
      SMT_CHECK(ok);
      if(!ok)
        std::cerr << "A = " << SMT::to_json(A) << " " << SMT::to_string(objective) << ": expected "
                  << SMT::to_json(expected) << ", inferred " << SMT::to_json(r.homology_matrix) << std::endl;
      recovered += ok;
    }
  }
  std::cout << "torus SL(2,Z): " << recovered << " of " << 2 * maps.size() << " maps recovered" << std::endl;
}

// [a_j] = sum_k h_k [b_k] with omega(b_i, a_j) = sum_k Omega_B(i,k) h_k: h = Omega_B^{-1} w.
template <class Mesh>
SMT::Integer_matrix change_of_basis(const SMT::Homology_basis<Mesh>& a, const SMT::Homology_basis<Mesh>& b) {
  const auto& m = a.indexed_mesh();
  const Eigen::Index n = static_cast<Eigen::Index>(a.size());
  SMT::Integer_matrix w(n, n);
  for(Eigen::Index i = 0; i < n; ++i)
    for(Eigen::Index j = 0; j < n; ++j)
      w(i, j) = SMT::intersection_number(m, b.loop_halfedge_indices(i), a.loop_halfedge_indices(j));
  return SMT::exact_product(SMT::exact_inverse_unimodular(SMT::intersection_form(b)), w);
}

void test_identity_with_two_base_vertices() {
  for(const std::string name : {"eight.off", "elephant.off"}) {
    const std::string path = smt_test::cgal_mesh_or_skip(name);
    if(path.empty()) continue;
    Surface_mesh mesh;
    SMT::IO::read_surface_mesh(path, mesh);
    for(int base_b : {0, 101, 211}) {
      const auto r = SMT::infer_homology_map(mesh, mesh, Identity_map(),
                                             SMT::parameters::base_vertex(std::make_pair(0, base_b)));
      const SMT::Integer_matrix expected = change_of_basis(r.basis_a, r.basis_b);
      SMT_CHECK(r.symplectic);
      SMT_CHECK_EQ(r.status, std::string("optimal"));
      SMT_CHECK(r.homology_matrix == expected);
      if(base_b == 0) SMT_CHECK(r.homology_matrix == SMT::Integer_matrix::Identity(r.homology_matrix.rows(), r.homology_matrix.cols()));
    }
  }
}

void test_genus_mismatch_and_trivial() {
  Surface_mesh torus, sphere;
  smt_test::build_mesh(smt_test::torus_soup(8, 6), torus);
  const std::string path = smt_test::cgal_mesh("sphere.off");
  if(path.empty()) return smt_test::skip("sphere.off");
  SMT::IO::read_surface_mesh(path, sphere);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::infer_homology_map(torus, sphere, Identity_map()),
                   "genus mismatch: the source surface has genus 1, the target genus 0");
  const auto r = SMT::infer_homology_map(sphere, sphere, Identity_map());
  SMT_CHECK_EQ(r.status, std::string("trivial"));
  SMT_CHECK_EQ(r.homology_matrix.size(), Eigen::Index(0));
  // A map that returns fields of the wrong size.
  struct Wrong_size_map {
    SMT::Periodic_fields transfer(const SMT::Periodic_fields& z) const { return z.topRows(5); }
  };
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::infer_homology_map(torus, torus, Wrong_size_map()),
                   "expected 2 fields on the target's 48 vertices");
}

std::string reference(const std::string& name) { return smt_test::shared_data("homology_inference/" + name); }

bool is_identity(const SMT::Integer_matrix& t) { return t == SMT::Integer_matrix::Identity(t.rows(), t.cols()); }

// rank(T - I) = 1: T - I is non-zero and all its 2 x 2 minors vanish.
bool is_transvection(const SMT::Integer_matrix& t) {
  const SMT::Integer_matrix d = t - SMT::Integer_matrix::Identity(t.rows(), t.cols());
  if(d.isZero()) return false;
  for(Eigen::Index i = 0; i < d.rows(); ++i)
    for(Eigen::Index k = i + 1; k < d.rows(); ++k)
      for(Eigen::Index j = 0; j < d.cols(); ++j)
        for(Eigen::Index l = j + 1; l < d.cols(); ++l)
          if(d(i, j) * d(k, l) - d(i, l) * d(k, j) != 0) return false;
  return true;
}

// The double-torus pair of the reference data (round_iso -> blocky); false when it is absent.
bool read_double_torus_pair(Surface_mesh& a, Surface_mesh& b) {
  const std::string a_path = reference("double_torus_round_iso.obj"), b_path = reference("double_torus_blocky.obj");
  if(a_path.empty() || b_path.empty()) return false;
  SMT::IO::read_surface_mesh(a_path, a, true);
  SMT::IO::read_surface_mesh(b_path, b, true);
  return true;
}

void test_double_torus_twists() {
  Surface_mesh a, b;
  if(!read_double_torus_pair(a, b)) return smt_test::skip("double torus reference data");
  std::map<std::string, SMT::Integer_matrix> M;
  for(const std::string twist : {"id", "full_twist", "half_twist", "handle_twist"}) {
    const auto map = SMT::IO::read_vertex_to_point_map(reference("double_torus_round_iso_on_blocky_" + twist + ".vtpm"), a, b);
    const auto r = SMT::infer_homology_map(a, b, map);
    SMT_CHECK_EQ(r.genus, 2);
    SMT_CHECK_EQ(r.status, std::string("optimal"));
    SMT_CHECK(r.symplectic);
    M[twist] = r.homology_matrix;
    // Same input, same output.
    SMT_CHECK(SMT::infer_homology_map(a, b, map).homology_matrix == r.homology_matrix);
  }
  const SMT::Integer_matrix id_inverse = SMT::exact_inverse_unimodular(M["id"]);
  const SMT::Integer_matrix full = SMT::exact_product(id_inverse, M["full_twist"]);
  const SMT::Integer_matrix half = SMT::exact_product(id_inverse, M["half_twist"]);
  const SMT::Integer_matrix handle = SMT::exact_product(id_inverse, M["handle_twist"]);
  SMT_CHECK(is_identity(full)); // a Dehn twist about a separating curve acts trivially (Fig. 5.18)
  SMT_CHECK(!is_identity(half));
  SMT_CHECK(is_identity(SMT::exact_product(half, half)));
  SMT_CHECK_EQ(half.trace(), std::int64_t(0)); // involution with eigenvalues (-1, -1, 1, 1)
  SMT_CHECK(is_transvection(handle));
}

void test_rounding_not_symplectic() {
  const std::string a_path = reference("dog_on_box.obj"), b_path = reference("elephant_on_box.obj");
  if(a_path.empty() || b_path.empty()) return smt_test::skip("dog_on_elephant reference data");
  Surface_mesh a, b;
  SMT::IO::read_surface_mesh(a_path, a, true);
  SMT::IO::read_surface_mesh(b_path, b, true);
  const auto map = SMT::IO::read_vertex_to_point_map(reference("dog_on_elephant.vtpm"), a, b);
  const auto r = SMT::infer_homology_map(a, b, map);
  SMT_CHECK_EQ(r.genus, 3);
  SMT_CHECK(!r.rounded_is_symplectic);
  SMT_CHECK_EQ(r.status, std::string("optimal"));
  SMT_CHECK(r.symplectic);
  SMT_CHECK_LE(r.objective - r.lower_bound, 1e-8 * r.objective); // proven within the solver tolerance
  SMT_CHECK_LE(r.lower_bound, r.objective);
}

void test_sparse_landmarks_agree_with_dense_map() {
  const std::string a_path = reference("bob_tri.obj"), b_path = reference("donut.obj");
  if(a_path.empty() || b_path.empty()) return smt_test::skip("bob_tri / donut reference data");
  Surface_mesh a, b;
  SMT::IO::read_surface_mesh(a_path, a, true);
  SMT::IO::read_surface_mesh(b_path, b, true);
  const auto dense = SMT::infer_homology_map(a, b, SMT::IO::read_vertex_to_point_map(reference("bob_tri_on_donut.vtpm"), a, b));
  const auto sparse = SMT::infer_homology_map(
      a, b, SMT::IO::read_landmark_map(reference("bob_tri_donut.pinned"), reference("donut_bob.pinned"), a, b));
  SMT_CHECK(dense.symplectic && sparse.symplectic);
  SMT_CHECK(dense.homology_matrix == sparse.homology_matrix);
  for(SMT::Homology_objective o : {SMT::Homology_objective::integral_matching}) {
    const auto r = SMT::infer_homology_map(a, b, SMT::IO::read_vertex_to_point_map(reference("bob_tri_on_donut.vtpm"), a, b),
                                           SMT::parameters::objective(o));
    SMT_CHECK(r.homology_matrix == dense.homology_matrix);
  }
}

// Permutes `fraction` of the mapped points among themselves: the outliers of thesis 5.5.2. Own
// Fisher-Yates shuffles on mt19937 (whose output the standard fixes, unlike std::shuffle's).
std::vector<SMT::Barycentric_point> with_outliers(std::vector<SMT::Barycentric_point> points, double fraction,
                                                  unsigned seed) {
  std::mt19937 random(seed);
  auto shuffle = [&](auto& v) {
    for(std::size_t k = v.size(); k > 1; --k) std::swap(v[k - 1], v[random() % k]);
  };
  std::vector<std::size_t> mapped;
  for(std::size_t v = 0; v < points.size(); ++v)
    if(points[v].is_mapped()) mapped.push_back(v);
  shuffle(mapped);
  mapped.resize(static_cast<std::size_t>(std::llround(fraction * mapped.size())));
  std::vector<SMT::Barycentric_point> moved;
  for(std::size_t v : mapped) moved.push_back(points[v]);
  shuffle(moved);
  for(std::size_t k = 0; k < mapped.size(); ++k) points[mapped[k]] = moved[k];
  return points;
}

// Outliers mix every transferred field with the mean of the field over A (a permuted sample
// carries the value of a random vertex): the transfer gives about (1 - p) z + p mu, whose
// winding about 0 is lost once p |mu| > 1 - p. Centering the fields (`center_fields`) makes
// the mixture (1 - p)(z - mu), which keeps the periods for every p < 1, and the
// cross-validated smoothness weight (`Interpolation_options::smoothness_decades`) averages the
// scattered values over more samples. The double torus id map with 80% outliers: both together
// keep the undegraded map; without them (the behaviour before) the inference does not.
void test_outlier_robustness() {
  Surface_mesh a, b;
  if(!read_double_torus_pair(a, b)) return smt_test::skip("double torus reference data");
  const auto map = SMT::IO::read_vertex_to_point_map(reference("double_torus_round_iso_on_blocky_id.vtpm"), a, b);
  const SMT::Integer_matrix expected = SMT::infer_homology_map(a, b, map).homology_matrix;
  SMT_CHECK(expected == SMT::infer_homology_map(a, b, map, SMT::parameters::center_fields(false)).homology_matrix);
  SMT::Interpolation_options robust = map.options(), fixed = map.options();
  robust.smoothness_decades = 3; // lambda cross-validated among 1e-3, ..., 1
  fixed.smoothness_decades = 0;  // lambda = 1e-3
  for(unsigned seed : {1u, 2u}) {
    SMT::Vertex_to_point_map degraded(a, b, with_outliers(map.points(), 0.8, seed));
    degraded.set_options(robust);
    const auto r = SMT::infer_homology_map(a, b, degraded, SMT::parameters::center_fields(true));
    SMT_CHECK(r.symplectic);
    SMT_CHECK(r.homology_matrix == expected);
    SMT::Transfer_statistics stats;
    SMT::Periodic_fields z = SMT::encode_periodic(r.basis_a.indexed_mesh(), r.harmonic_a.forms, r.basis_a.base_vertex_index());
    z.rowwise() -= r.field_mean;
    degraded.transfer(z, stats);
    SMT_CHECK(stats.smoothness_weight > 1e-3); // the hold-out chose more smoothing
    degraded.set_options(fixed);
    const auto before = SMT::infer_homology_map(a, b, degraded, SMT::parameters::center_fields(false));
    SMT_CHECK(!(before.homology_matrix == expected));
    std::cout << "double torus id, 80% outliers, seed " << seed << ": field means |mu| up to "
              << r.field_mean.cwiseAbs().maxCoeff() << "; kept " << (r.homology_matrix == expected) << ", before "
              << (before.homology_matrix == expected) << std::endl;
  }
}

} // namespace

int main() {
  test_double_torus_twists();
  test_rounding_not_symplectic();
  test_sparse_landmarks_agree_with_dense_map();
  test_outlier_robustness();
  test_torus_sl2z();
  test_identity_with_two_base_vertices();
  test_genus_mismatch_and_trivial();
  return smt_test::summary();
}
