// Tests of homological data transfer (thesis 5.5.3) against answers known without the code
// under test, on CGAL::Surface_mesh, CGAL::Polyhedron_3 and OpenMesh:
// - torus maps f(u, v) = A (u, v) mod 1, A in SL(2, Z): a harmonic field with periods c on A's
//   loops has, after transfer, the periods lambda A^{-1} n'_j on B's loops (lambda: periods of
//   the (u, v) generators, n'_j: lattice class of loop b_j); a field turning p times along u and
//   q times along v turns (p, q) A^{-1} n'_j times along b_j on B. Both are computed from the
//   lattice, not from the inferred matrix, and they tell Mbar c apart from M c, M^T c, M^-1 c;
// - the identity of a genus-2 surface with two base vertices reproduces the field, and turning
//   numbers of fields differing by an integral rotation transfer by Mbar;
// - harmonic projection of a field with an added gradient gives back its coefficients;
// - the field file format (round trip, bad files with file:line messages) and bad arguments.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_meshes.h"
#include "smt_test.h"
#include "smt_torus_grid.h"

#include <CGAL/Surface_map_topology/IO/face_vector_field_io.h>
#include <CGAL/Surface_map_topology/infer_homology_map.h>
#include <CGAL/Surface_map_topology/transfer_harmonic_field.h>
#include <CGAL/Surface_map_topology/turning_numbers.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <queue>

namespace SMT = CGAL::Surface_map_topology;
using SMT::internal::Indexed_mesh;
using smt_test::Polyhedron;
using smt_test::Surface_mesh;

namespace {

using smt_test::Identity_map;
using smt_test::Pullback_map;

/// The torus grid of smt_torus_grid.h with its lattice coordinates (u, v) in [0, 1)^2, plus
/// lattice vector fields pushed onto its faces.
template <class Mesh>
struct Param_torus : smt_test::Torus_grid<Mesh> {
  using smt_test::Torus_grid<Mesh>::Torus_grid;
  using smt_test::Torus_grid<Mesh>::uv;

  static Eigen::Vector2d unwrap(Eigen::Vector2d d) {
    for(int k = 0; k < 2; ++k) d[k] -= std::round(d[k]);
    return d;
  }

  /// Lattice coordinates of the centroid of face f (unwrapped from its first vertex).
  Eigen::Vector2d centroid_uv(const Indexed_mesh& im, int f) const {
    const auto t = im.triangle(f);
    const Eigen::Vector2d q0 = uv(t[0]);
    return q0 + (unwrap(uv(t[1]) - q0) + unwrap(uv(t[2]) - q0)) / 3.0;
  }

  /// The face field that is the image of the lattice vector field `w(u, v)` (per face at its
  /// centroid) under the affine map of each triangle from the lattice into space.
  SMT::Face_vector_field push_field(const Indexed_mesh& im, const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& w) const {
    SMT::Face_vector_field out(im.num_faces());
    for(int f = 0; f < im.num_faces(); ++f) {
      const auto t = im.triangle(f);
      const Eigen::Vector2d q0 = uv(t[0]), d1 = unwrap(uv(t[1]) - q0), d2 = unwrap(uv(t[2]) - q0);
      Eigen::Matrix<double, 3, 2> P;
      Eigen::Matrix2d Q;
      for(int k = 0; k < 3; ++k) P(k, 0) = im.points[t[1]][k] - im.points[t[0]][k], P(k, 1) = im.points[t[2]][k] - im.points[t[0]][k];
      Q.col(0) = d1, Q.col(1) = d2;
      const Eigen::Vector3d x = P * Q.inverse() * w(q0 + (d1 + d2) / 3.0);
      out[f] = {x[0], x[1], x[2]};
    }
    return out;
  }
};

Eigen::Vector2d rotated_e1(double angle) { return {std::cos(angle), std::sin(angle)}; }

SMT::Integer_matrix example_matrix(std::initializer_list<long> e) {
  SMT::Integer_matrix a(2, 2);
  auto it = e.begin();
  a << it[0], it[1], it[2], it[3];
  return a;
}

Eigen::VectorXd as_real(const SMT::Integer_vector& v) { return v.cast<double>(); }
double max_abs(const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

/// What one torus map gives, to compare the mesh types.
struct Torus_report {
  std::vector<long> numbers;
  std::vector<double> coefficients;
};

// f(u, v) = A (u, v) from `source` to `target`; checks the harmonic and turning-number transfer
// against the lattice answers. Returns the integer results for the comparison of mesh types.
template <class Mesh>
Torus_report check_torus_map(const Param_torus<Mesh>& source, const Param_torus<Mesh>& target, const SMT::Integer_matrix& A,
                             int& discriminating, double& margin) {
  Torus_report report;
  const SMT::Integer_matrix A_inv = SMT::exact_inverse_unimodular(A);
  Pullback_map map;
  for(int v = 0; v < static_cast<int>(num_vertices(target.mesh)); ++v) {
    const Eigen::Vector2d y = target.uv(v), x = A_inv.cast<double>() * y;
    map.preimage.push_back(source.locate(x[0], x[1]));
  }
  const auto r = SMT::infer_homology_map(source.mesh, target.mesh, map);
  const SMT::Integer_matrix pa = source.lattice_basis(r.basis_a), pb = target.lattice_basis(r.basis_b);
  const SMT::Integer_matrix expected_M = SMT::exact_product(SMT::exact_product(SMT::exact_inverse_unimodular(pb), A), pa);
  SMT_CHECK(r.symplectic);
  SMT_CHECK(r.homology_matrix == expected_M);
  const Eigen::MatrixXd Ad_inv = A_inv.cast<double>(), pa_d = pa.cast<double>(), pb_d = pb.cast<double>();

  // Harmonic field with periods c on A's loops; lambda = periods of the (u, v) generators.
  Eigen::VectorXd c(2);
  c << 0.7, -1.3;
  const Eigen::RowVectorXd lambda = c.transpose() * pa_d.inverse();
  const Eigen::VectorXd expected_b = (lambda * Ad_inv * pb_d).transpose();
  const SMT::Harmonic_field_transfer t = SMT::transfer_harmonic_field(r, c);
  SMT_CHECK_LE(max_abs(t.target.coefficients - expected_b), 1e-12);
  SMT_CHECK_LE(max_abs(t.target.measured_periods - expected_b), 1e-8);
  SMT_CHECK_LE(max_abs(t.source.measured_periods - c), 1e-8);
  SMT_CHECK_LE(t.target.period_residual, 1e-8);
  SMT_CHECK_LE(t.target.closedness_residual, 1e-10);
  SMT_CHECK_LE(t.target.tangential_residual, 1e-9);
  SMT_CHECK_LE(t.target.coclosedness_residual, 1e-8);
  SMT_CHECK_LE(t.source.coclosedness_residual, 1e-8);
  // The other candidate laws give other periods whenever the matrices differ: this test
  // fails for a transposed or inverted action.
  const Eigen::MatrixXd M = r.homology_matrix.template cast<double>();
  int wrong_laws_apart = 0;
  for(const Eigen::MatrixXd& wrong : {M, Eigen::MatrixXd(M.transpose()), Eigen::MatrixXd(M.inverse())})
    wrong_laws_apart += max_abs(wrong * c - expected_b) > 0.1;
  discriminating += wrong_laws_apart == 3;
  for(int i = 0; i < 2; ++i) report.coefficients.push_back(t.target.coefficients[i]);

  // Turning numbers: X turns p times along u and q times along v; its image Y = A X(A^{-1} y).
  const Eigen::RowVector2d pq(1, -2);
  const auto& ma = r.basis_a.indexed_mesh();
  const auto& mb = r.basis_b.indexed_mesh();
  const SMT::Face_vector_field X = source.push_field(ma, [&](const Eigen::Vector2d& x) { return rotated_e1(2 * M_PI * pq.dot(x)); });
  const SMT::Face_vector_field Y = target.push_field(mb, [&](const Eigen::Vector2d& y) {
    return Eigen::Vector2d(A.cast<double>() * rotated_e1(2 * M_PI * (pq * Ad_inv * y)(0)));
  });
  const SMT::Turning_numbers ta = SMT::turning_numbers(r.basis_a, X), tb = SMT::turning_numbers(r.basis_b, Y);
  const Eigen::VectorXd lattice_a = (pq * pa_d).transpose(), lattice_b = (pq * Ad_inv * pb_d).transpose();
  SMT_CHECK_LE(max_abs(as_real(ta.numerators) - lattice_a), 0.0);
  SMT_CHECK_LE(max_abs(as_real(tb.numerators) - lattice_b), 0.0);
  const SMT::Integer_vector prescribed = SMT::prescribed_turning_numbers(r.homology_matrix, ta.numerators);
  SMT_CHECK(prescribed == tb.numerators);
  SMT_CHECK_LE(std::max(ta.rounding_residual, tb.rounding_residual), 1e-6);

  // Cross fields (N = 4) turning by quarter turns: the image E of the lattice direction e1
  // (which does not turn along simple loops) rotated in each face by (pi/2)(p u + q v) on A and
  // by the corresponding angle on B. The rotation is taken in the surface's metric, so that the
  // four directions are exact rotations of each other there.
  const auto e1 = [](const Eigen::Vector2d&) { return Eigen::Vector2d(1, 0); };
  std::vector<double> angle_a(ma.num_faces()), angle_b(mb.num_faces());
  for(int f = 0; f < ma.num_faces(); ++f) angle_a[f] = 0.5 * M_PI * pq.dot(source.centroid_uv(ma, f));
  for(int f = 0; f < mb.num_faces(); ++f) angle_b[f] = 0.5 * M_PI * (pq * Ad_inv * target.centroid_uv(mb, f))(0);
  const SMT::Face_vector_field X4 = SMT::rotate_face_vectors(ma, source.push_field(ma, e1), angle_a);
  const SMT::Face_vector_field Y4 = SMT::rotate_face_vectors(mb, target.push_field(mb, e1), angle_b);
  const SMT::Turning_numbers ta4 = SMT::turning_numbers(r.basis_a, X4, 4), tb4 = SMT::turning_numbers(r.basis_b, Y4, 4);
  SMT_CHECK_LE(max_abs(as_real(ta4.numerators) - lattice_a), 0.0);
  SMT_CHECK(SMT::prescribed_turning_numbers(r.homology_matrix, ta4.numerators) == tb4.numerators);
  SMT_CHECK_LE(std::max(ta4.rounding_residual, tb4.rounding_residual), 1e-6);
  // The image A X(A^{-1} y) turns unevenly (up to the ratio of A's singular values, 6.9 for
  // [[2,1],[1,1]]), so its matching margin on B is smaller than on A (0.29 rad measured).
  SMT_CHECK(std::min(ta.matching_margin, tb.matching_margin) > 0.1);
  SMT_CHECK(std::min(ta4.matching_margin, tb4.matching_margin) > 0.1);
  margin = std::min({margin, ta.matching_margin, tb.matching_margin, ta4.matching_margin, tb4.matching_margin});
  for(const SMT::Integer_vector* v : {&ta.numerators, &tb.numerators, &ta4.numerators, &tb4.numerators})
    for(Eigen::Index i = 0; i < v->size(); ++i) report.numbers.push_back((*v)[i]);
  return report;
}

template <class Mesh>
std::vector<Torus_report> check_torus_maps(const std::string& name, const std::vector<SMT::Integer_matrix>& maps) {
  const Param_torus<Mesh> source(30, 20, 2.0, 0.8), target(36, 24, 2.5, 0.9);
  // The lattice coordinates rely on the vertex order of the soup; check it survived.
  const auto basis = SMT::compute_homology_basis(source.mesh);
  const auto soup = smt_test::torus_soup(30, 20, false, 2.0, 0.8);
  bool same_order = true;
  for(int v = 0; v < basis.indexed_mesh().num_vertices(); ++v)
    for(int k = 0; k < 3; ++k) same_order = same_order && std::abs(basis.indexed_mesh().points[v][k] - soup.points[v][k]) < 1e-6;
  SMT_CHECK(same_order);
  int discriminating = 0;
  double margin = M_PI;
  std::vector<Torus_report> reports;
  for(const SMT::Integer_matrix& A : maps) reports.push_back(check_torus_map(source, target, A, discriminating, margin));
  SMT_CHECK(discriminating >= 1);
  std::cout << name << ": " << maps.size() << " torus maps, " << discriminating
            << " of them tell Mbar apart from M, M^T and M^-1; smallest matching margin " << margin << " rad" << std::endl;
  return reports;
}

void test_torus_maps() {
  const std::vector<SMT::Integer_matrix> maps = {example_matrix({1, 0, 0, 1}), example_matrix({1, 1, 0, 1}),
                                                 example_matrix({2, 1, 1, 1}), example_matrix({0, -1, 1, 0}),
                                                 example_matrix({1, 0, -2, 1}), example_matrix({-1, 1, -2, 1})};
  const auto a = check_torus_maps<Surface_mesh>("Surface_mesh", maps);
  const std::vector<SMT::Integer_matrix> few(maps.begin(), maps.begin() + 3);
  const auto b = check_torus_maps<Polyhedron>("Polyhedron_3", few);
  for(std::size_t k = 0; k < few.size(); ++k) {
    SMT_CHECK(a[k].numbers == b[k].numbers);
    SMT_CHECK(a[k].coefficients == b[k].coefficients);
  }
#ifdef SMT_HAS_OPENMESH
  const auto c = check_torus_maps<smt_test::Open_mesh>("OpenMesh", few);
  for(std::size_t k = 0; k < few.size(); ++k) {
    SMT_CHECK(a[k].numbers == c[k].numbers);
    SMT_CHECK(a[k].coefficients == c[k].coefficients);
  }
#else
  smt_test::skip("OpenMesh not found");
#endif
}

/// Per-face angles 2 pi psi, with d psi the closed form `x` of integer periods: psi is the
/// potential of x, well defined modulo 1, evaluated at each face's centroid.
std::vector<double> angles_of_integral_form(const Indexed_mesh& m, const Eigen::VectorXd& x) {
  std::vector<double> phi(m.num_vertices(), 0.0);
  std::vector<char> seen(m.num_vertices(), 0);
  std::queue<int> queue;
  queue.push(0);
  seen[0] = 1;
  while(!queue.empty()) {
    const int v = queue.front();
    queue.pop();
    int h = m.out_halfedge[v];
    do {
      const int w = m.target(h);
      if(!seen[w]) seen[w] = 1, phi[w] = phi[v] + SMT::internal::face_field::form_on_halfedge(x, h), queue.push(w);
      h = m.cw_rotated(h);
    } while(h != m.out_halfedge[v]);
  }
  std::vector<double> angles(m.num_faces());
  for(int f = 0; f < m.num_faces(); ++f) {
    const int h = m.face_halfedge[f];
    const double a = phi[m.source(h)], b = SMT::internal::face_field::form_on_halfedge(x, h),
                 c = -SMT::internal::face_field::form_on_halfedge(x, m.prev(h));
    angles[f] = 2 * M_PI * (a + (b + c) / 3.0);
  }
  return angles;
}

struct Identity_report {
  std::vector<long> numbers;
  double field_difference = 0;
};

// Identity of a closed surface onto itself with another base vertex on B: the transferred
// field is the same field, and turning numbers of fields differing by an integral rotation
// transfer by Mbar.
template <class Mesh>
Identity_report check_identity(const Mesh& mesh, const std::string& name) {
  Identity_report report;
  const int other_base = static_cast<int>(num_vertices(mesh)) / 2;
  const auto same = SMT::infer_homology_map(mesh, mesh, Identity_map());
  const auto moved = SMT::infer_homology_map(mesh, mesh, Identity_map(), SMT::parameters::base_vertex(std::make_pair(0, other_base)));
  const int g = same.genus;
  SMT_CHECK(same.homology_matrix == SMT::Integer_matrix::Identity(2 * g, 2 * g));
  SMT_CHECK(moved.symplectic);
  SMT_CHECK(moved.homology_matrix != SMT::Integer_matrix::Identity(2 * g, 2 * g));
  Eigen::VectorXd c(2 * g);
  for(int i = 0; i < 2 * g; ++i) c[i] = 0.5 + 0.37 * i - 0.21 * i * i;
  const auto t0 = SMT::transfer_harmonic_field(same, c);
  SMT_CHECK(t0.target.edge_values == t0.source.edge_values);
  const auto t1 = SMT::transfer_harmonic_field(moved, c);
  report.field_difference = max_abs(t1.target.edge_values - t1.source.edge_values) / max_abs(t1.source.edge_values);
  SMT_CHECK_LE(report.field_difference, 1e-6);
  SMT_CHECK_LE(max_abs(t1.target.measured_periods - t1.target.coefficients), 1e-8);
  double face_difference = 0, face_norm = 0;
  for(std::size_t f = 0; f < t1.source.face_vectors.size(); ++f)
    for(int k = 0; k < 3; ++k) {
      face_difference = std::max(face_difference, std::abs(t1.source.face_vectors[f][k] - t1.target.face_vectors[f][k]));
      face_norm = std::max(face_norm, std::abs(t1.source.face_vectors[f][k]));
    }
  SMT_CHECK_LE(face_difference, 1e-6 * face_norm);
  // A wrong law (M, M^T or M^-1 instead of Mbar) would give another field.
  const Eigen::MatrixXd M = moved.homology_matrix.template cast<double>();
  int apart = 0;
  for(const Eigen::MatrixXd& wrong : {M, Eigen::MatrixXd(M.transpose()), Eigen::MatrixXd(M.inverse())})
    apart += max_abs(moved.harmonic_b.forms * (wrong * c) - t1.source.edge_values) > 1e-3 * max_abs(t1.source.edge_values);
  SMT_CHECK_EQ(apart, 3);

  // Turning numbers: X the harmonic field above, Z = X rotated by 2 pi psi with d psi the
  // harmonic form of the integral class k; t(Z) - t(X) = k on A and Mbar k on B.
  SMT::Integer_vector k(2 * g);
  for(int i = 0; i < 2 * g; ++i) k[i] = (i % 3) - 1;
  const auto& m = moved.basis_a.indexed_mesh();
  const Eigen::VectorXd form_k = moved.harmonic_a.forms * as_real(k);
  const SMT::Face_vector_field X = t1.source.face_vectors;
  const SMT::Face_vector_field Z = SMT::rotate_face_vectors(m, X, angles_of_integral_form(m, form_k));
  const SMT::Turning_numbers xa = SMT::turning_numbers(moved.basis_a, X), za = SMT::turning_numbers(moved.basis_a, Z);
  const SMT::Turning_numbers xb = SMT::turning_numbers(moved.basis_b, X), zb = SMT::turning_numbers(moved.basis_b, Z);
  SMT_CHECK(SMT::Integer_vector(za.numerators - xa.numerators) == k);
  const SMT::Integer_vector expected_b = SMT::transfer_cohomology_class(moved.cohomology_matrix, k);
  SMT_CHECK(SMT::Integer_vector(zb.numerators - xb.numerators) == expected_b);
  SMT_CHECK(SMT::prescribed_turning_numbers(moved.homology_matrix, za.numerators - xa.numerators) == expected_b);
  const double margin = std::min({xa.matching_margin, za.matching_margin, xb.matching_margin, zb.matching_margin});
  const double residual = std::max({xa.rounding_residual, za.rounding_residual, xb.rounding_residual, zb.rounding_residual});
  SMT_CHECK(margin > 0.3);
  SMT_CHECK_LE(residual, 1e-6);
  // Absolute turning numbers of a singular field (genus 2: indices sum to -2) need not follow the
  // linear law; report the Euler-characteristic correction measured on this pair of bases.
  const SMT::Integer_vector linear = SMT::prescribed_turning_numbers(moved.homology_matrix, xa.numerators);
  std::cout << name << ": identity with base vertices 0 / " << other_base << ", M = " << SMT::to_json(moved.homology_matrix)
            << "; field difference " << report.field_difference << "; t_X(A) = " << SMT::to_json(xa.numerators.transpose())
            << ", t_X(B) = " << SMT::to_json(xb.numerators.transpose()) << ", linear law " << SMT::to_json(linear.transpose())
            << "; t_Z - t_X on B = " << SMT::to_json(SMT::Integer_matrix(zb.numerators - xb.numerators).transpose())
            << "; margin " << margin << " rad, rounding " << residual << std::endl;
  for(const SMT::Integer_vector* v : {&xa.numerators, &za.numerators, &xb.numerators, &zb.numerators})
    for(Eigen::Index i = 0; i < v->size(); ++i) report.numbers.push_back((*v)[i]);

  // Harmonic projection: the face field of x + d phi has the harmonic part x.
  Eigen::VectorXd with_gradient = t1.source.edge_values;
  for(int e = 0; e < m.num_edges(); ++e) {
    const auto& p = m.points[m.target(2 * e)];
    const auto& q = m.points[m.source(2 * e)];
    auto phi = [](const std::array<double, 3>& x) { return std::sin(x[0]) + x[1] * x[2]; };
    with_gradient[e] += phi(p) - phi(q);
  }
  const Eigen::VectorXd projected =
      SMT::harmonic_coefficients_of_field(moved.basis_a, moved.harmonic_a, SMT::face_vectors_of_one_form(m, with_gradient));
  SMT_CHECK_LE(max_abs(projected - c), 1e-8);
  return report;
}

void test_identity_maps() {
  const std::string path = smt_test::cgal_mesh_or_skip("eight.off");
  if(path.empty()) return;
  Surface_mesh sm;
  Polyhedron poly;
  SMT::IO::read_surface_mesh(path, sm, true);
  SMT::IO::read_surface_mesh(path, poly, true);
  const Identity_report a = check_identity(sm, "eight.off Surface_mesh");
  const Identity_report b = check_identity(poly, "eight.off Polyhedron_3");
  SMT_CHECK(a.numbers == b.numbers);
#ifdef SMT_HAS_OPENMESH
  smt_test::Open_mesh om;
  SMT::IO::read_surface_mesh(path, om, true);
  const Identity_report c = check_identity(om, "eight.off OpenMesh");
  SMT_CHECK(a.numbers == c.numbers);
#else
  smt_test::skip("OpenMesh not found");
#endif
}

// The standard torus form: turning numbers along a loop and its reverse are opposite, and a
// walk around one vertex measures the field's index there.
void test_walk_turning() {
  const Param_torus<Surface_mesh> torus(16, 10, 2.0, 0.8);
  const auto basis = SMT::compute_homology_basis(torus.mesh);
  const auto& m = basis.indexed_mesh();
  const SMT::Face_vector_field X = torus.push_field(m, [](const Eigen::Vector2d& x) { return rotated_e1(2 * M_PI * x[0]); });
  std::vector<int> reversed;
  for(auto it = basis.loop_halfedge_indices(0).rbegin(); it != basis.loop_halfedge_indices(0).rend(); ++it)
    reversed.push_back(Indexed_mesh::opposite(*it));
  const double forward = SMT::turning_number_of_walk(m, basis.loop_halfedge_indices(0), X);
  const double backward = SMT::turning_number_of_walk(m, reversed, X);
  SMT_CHECK_NEAR(forward, -backward, 1e-9);
  // The link of a vertex, walked counterclockwise (the vertex on its left): the left push-off
  // is a small counterclockwise circle around the vertex, whose tangent turns once, so
  // t = (index of the field at the vertex) - 1 (Poincare-Hopf on the disk), -1 for a smooth field.
  const int v = torus.id(5, 5);
  std::vector<int> link;
  for(int h = m.out_halfedge[v], start = h;;) {
    link.push_back(m.next(h));
    h = m.ccw_rotated(h);
    if(h == start) break;
  }
  SMT_CHECK_NEAR(SMT::turning_number_of_walk(m, link, X), -1.0, 1e-9);
  // A field with an index +1 singularity at v (radial in the lattice) turns 0 times along it.
  const Eigen::Vector2d centre = torus.uv(v);
  const SMT::Face_vector_field radial =
      torus.push_field(m, [&](const Eigen::Vector2d& x) { return Eigen::Vector2d(Param_torus<Surface_mesh>::unwrap(x - centre)); });
  SMT_CHECK_NEAR(SMT::turning_number_of_walk(m, link, radial), 0.0, 1e-9);
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

void test_field_files_and_bad_inputs() {
  const Param_torus<Surface_mesh> torus(8, 6, 2.0, 0.8);
  const auto r = SMT::infer_homology_map(torus.mesh, torus.mesh, Identity_map());
  const auto& m = r.basis_a.indexed_mesh();
  Eigen::VectorXd c(2);
  c << 1.25, -0.5;
  const SMT::Face_vector_field X = SMT::harmonic_field(r.basis_a, r.harmonic_a, c).face_vectors;
  const std::string path = "test_data_transfer_roundtrip.field";
  SMT::IO::write_face_vector_field(path, X);
  const SMT::Face_vector_field back = SMT::IO::read_face_vector_field(path, X.size());
  SMT_CHECK(back == X);
  std::remove(path.c_str());

  const std::string dir = smt_test::test_data("bad_fields/");
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_face_vector_field(dir + "bad_header.field"), "bad_header.field:2: expected the header 'face_vector_field <number of faces>'");
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_face_vector_field(dir + "bad_count.field"), "bad_count.field:1: expected the number of faces, found '-3'");
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_face_vector_field(dir + "non_numeric.field"), "non_numeric.field:4: cannot read y coordinate 'abc' (expected a number)");
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_face_vector_field(dir + "nan.field"), "nan.field:3: z coordinate nan is not finite");
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_face_vector_field(dir + "two_values.field"), "two_values.field:5: expected 3 coordinates of the vector of face 2, found 2 values");
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_face_vector_field(dir + "truncated.field"), "truncated.field: truncated: the header declares 4 vectors, the file has 3");
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_face_vector_field(dir + "extra.field"), "extra.field:6: more vectors than the 3 the header declares");
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_face_vector_field(dir + "extra.field", 48), "extra.field:1: the field has 3 vectors, but the mesh has 48 faces");
  SMT_CHECK_THROWS(SMT::File_error, SMT::IO::read_face_vector_field(dir + "does_not_exist.field"), "does_not_exist.field: cannot open file");

  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::transfer_harmonic_field(r, Eigen::VectorXd::Zero(3)), "3 coefficients given, expected 2g = 2");
  auto unverified = r;
  unverified.symplectic = false;
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::transfer_harmonic_field(unverified, c), "no verified homology map");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::transfer_cohomology_coefficients(SMT::Integer_matrix::Identity(4, 4), c), "the cohomology matrix is 4 x 4, expected 2 x 2");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::turning_numbers(r.basis_a, SMT::Face_vector_field(5)), "the field has 5 vectors, expected one per face (96 faces)");
  SMT::Face_vector_field with_zero = X;
  with_zero[m.face(r.basis_a.loop_halfedge_indices(1)[0])] = {0, 0, 0};
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::turning_numbers(r.basis_a, with_zero), "(a singular face on the loop: its turning number is undefined)");
  SMT::Face_vector_field with_nan = X;
  with_nan[7][1] = std::nan("");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::turning_numbers(r.basis_a, with_nan), "the vector of face 7 has a non-finite coordinate");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::turning_numbers(r.basis_a, X, 0), "the symmetry N must be at least 1, found 0");
  SMT::Integer_vector t2(2);
  t2 << 1, 2;
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::prescribed_turning_numbers(SMT::Integer_matrix::Identity(4, 4), t2), "the homology matrix is 4 x 4, expected 2 x 2");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::prescribed_turning_numbers(example_matrix({2, 0, 0, 1}), t2), "unimodular");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::turning_number_of_walk(m, {0, 2}, X), "not a closed walk");

  // Genus 0: no coefficients, nothing to transfer.
  Surface_mesh sphere;
  SMT::IO::read_surface_mesh(smt_test::test_data("layouts/octahedron.off"), sphere, true);
  const auto r0 = SMT::infer_homology_map(sphere, sphere, Identity_map());
  const auto t0 = SMT::transfer_harmonic_field(r0, Eigen::VectorXd(0));
  SMT_CHECK_EQ(t0.target.coefficients.size(), Eigen::Index(0));
  SMT_CHECK_LE(max_abs(t0.target.edge_values), 0.0);
  SMT_CHECK_EQ(SMT::turning_numbers(r0.basis_a, SMT::Face_vector_field(num_faces(sphere), {1, 0, 0})).numerators.size(), Eigen::Index(0));
}

} // namespace

int main() {
  test_walk_turning();
  test_field_files_and_bad_inputs();
  test_torus_maps();
  test_identity_maps();
  return smt_test::summary();
}
