// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Homological transfer of harmonic vector fields (thesis 5.5.3, Fig. 5.13 a). A harmonic
// 1-form on a closed surface is determined by its cohomology class, i.e. by its periods along
// the loops of a homology basis; in the harmonic cohomology basis h^j dual to the basis
// (cohomology_basis.h, 5.4.3) the periods are the coefficients: x = sum_j c_j h^j has
// int_{a_i} x = c_i. A map f: A -> B acts on classes through the cohomology matrix
// Mbar = M^{-T} (Eqs. 5.6, 5.7): the image of [B^A c] is [B^B Mbar c]. The transferred field
// on B is the harmonic form with coefficients Mbar c; its periods along B's loops b_i are
// (Mbar c)_i, and along the image f(a_i) ~ B_B M e_i of a source loop they are
// <M e_i, Mbar c> = c_i, the periods of the original (integrals are preserved, 5.3.4).
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_TRANSFER_HARMONIC_FIELD_H
#define CGAL_SURFACE_MAP_TOPOLOGY_TRANSFER_HARMONIC_FIELD_H

#include <CGAL/Surface_map_topology/cohomology_basis.h>
#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/face_vector_field.h>
#include <CGAL/Surface_map_topology/homology_basis.h>
#include <CGAL/Surface_map_topology/infer_homology_map.h>
#include <CGAL/Surface_map_topology/integer_matrix.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// A harmonic 1-form x = sum_j c_j h^j of the harmonic cohomology basis dual to a homology
/// basis, as edge values and as a tangent vector field per face, with the measured quantities
/// that certify it.
struct Harmonic_field {
  /// Coefficients c in the harmonic basis: the prescribed periods along the basis loops.
  Eigen::VectorXd coefficients;
  /// The 1-form, one value per edge of the indexed mesh (along the reference halfedge 2e).
  Eigen::VectorXd edge_values;
  /// The tangent vector field per face (the face vectors of the 1-form: per triangle the
  /// gradient of the linear function whose differential the form is). Rotating each vector
  /// by 90 degrees in its face (n x X) gives the harmonic flow field, harmonic as well.
  Face_vector_field face_vectors;
  /// Periods of the face vector field along the basis loops, integrated face by face
  /// (`integrate_face_field()`), independently of the edge values.
  Eigen::VectorXd measured_periods;
  /// max_i |measured period i - c_i|.
  double period_residual = 0;
  /// max over faces of |sum of the form around the face| (closedness, Eq. 5.9).
  double closedness_residual = 0;
  /// `tangential_jump()` of the face vectors divided by the largest |edge value| (closedness
  /// of the per-face field: tangential components agree across every edge).
  double tangential_residual = 0;
  /// max_v |(d^T W x)_v| / max_v sum_e |w_e x_e| over the edges at v, with W the cotangent
  /// Hodge star (co-closedness, Eq. 5.10, relative to the size of the terms that cancel).
  double coclosedness_residual = 0;
};

namespace internal {

inline void require_coefficients(Eigen::Index expected, Eigen::Index found, const char* what) {
  if(expected != found) {
    std::ostringstream s;
    s << what << ": " << found << " coefficients given, expected 2g = " << expected;
    throw Invalid_input(s.str());
  }
}

inline void require_square_action(const Integer_matrix& Mbar, Eigen::Index n, const char* what) {
  if(Mbar.rows() != n || Mbar.cols() != n) {
    std::ostringstream s;
    s << what << ": the cohomology matrix is " << Mbar.rows() << " x " << Mbar.cols() << ", expected " << n << " x " << n;
    throw Invalid_input(s.str());
  }
}

/// Co-closedness of edge 1-forms relative to the magnitude of the terms summed at vertices.
inline double relative_divergence(const Indexed_mesh& m, const std::vector<double>& w, const Eigen::VectorXd& x) {
  Eigen::VectorXd div = Eigen::VectorXd::Zero(m.num_vertices()), mass = Eigen::VectorXd::Zero(m.num_vertices());
  for(int e = 0; e < m.num_edges(); ++e) {
    const int h = Indexed_mesh::halfedge(e);
    div[m.target(h)] += w[e] * x[e];
    div[m.source(h)] -= w[e] * x[e];
    mass[m.target(h)] += std::abs(w[e] * x[e]);
    mass[m.source(h)] += std::abs(w[e] * x[e]);
  }
  const double scale = mass.size() ? mass.maxCoeff() : 0.0;
  return scale > 0 ? div.cwiseAbs().maxCoeff() / scale : 0.0;
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Transfers the coefficients of a cohomology class from A's cohomology basis to B's (thesis
/// Eq. 5.6): returns Mbar c. Real coefficients (harmonic fields with arbitrary periods).
/// \param cohomology_matrix Mbar = M^{-T}, as in `Homology_inference_result::cohomology_matrix`
/// \param coefficients c, one per basis loop of A
/// \throws Invalid_input if Mbar is not square of the size of c.
/// Complexity: O(g^2).
/// \return Mbar c, the coefficients on B
inline Eigen::VectorXd transfer_cohomology_coefficients(const Integer_matrix& cohomology_matrix, const Eigen::VectorXd& coefficients) {
  internal::require_square_action(cohomology_matrix, coefficients.size(), "transfer_cohomology_coefficients");
  return cohomology_matrix.cast<double>() * coefficients;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Exact transfer of an integral cohomology class: returns Mbar h computed with integers
/// (the periods of the image class along B's basis loops).
/// \param cohomology_matrix Mbar = M^{-T}
/// \param h integer coefficients in A's cohomology basis
/// \throws Invalid_input if the sizes differ, `Numerical_error` if an entry overflows 64 bits.
/// Complexity: O(g^2) big-integer operations.
/// \return Mbar h, exact
inline Integer_vector transfer_cohomology_class(const Integer_matrix& cohomology_matrix, const Integer_vector& h) {
  internal::require_square_action(cohomology_matrix, h.size(), "transfer_cohomology_class");
  const Integer_matrix column = h;
  return exact_product(cohomology_matrix, column).col(0);
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Synthesizes the harmonic 1-form x = sum_j c_j h^j with prescribed periods c along the loops
/// of `basis`, as edge values and per-face vectors, and measures its periods (along the loops,
/// from the face vectors), closedness and co-closedness.
/// \tparam FaceGraph the mesh type of the basis
/// \param basis a homology basis (its indexed mesh must be a closed triangle mesh)
/// \param harmonic the harmonic basis of `basis` (`harmonic_cohomology_basis()`)
/// \param coefficients the periods c, one per loop
/// \throws Invalid_input if the number of coefficients is not 2g or `harmonic` does not belong
///   to a mesh with as many edges as the basis' mesh.
/// Complexity: O(g |E| + total loop length).
/// \return the field, with its edge values and face vectors
template <class FaceGraph>
Harmonic_field harmonic_field(const Homology_basis<FaceGraph>& basis, const Harmonic_basis& harmonic,
                              const Eigen::VectorXd& coefficients) {
  const internal::Indexed_mesh& m = basis.indexed_mesh();
  internal::require_coefficients(static_cast<Eigen::Index>(basis.size()), coefficients.size(), "harmonic_field");
  if(coefficients.size() && (harmonic.forms.rows() != m.num_edges() || harmonic.forms.cols() != coefficients.size())) {
    std::ostringstream s;
    s << "harmonic_field: the harmonic basis has " << harmonic.forms.cols() << " forms on " << harmonic.forms.rows()
      << " edges; the homology basis has " << basis.size() << " loops on " << m.num_edges() << " edges";
    throw Invalid_input(s.str());
  }
  Harmonic_field x;
  x.coefficients = coefficients;
  x.edge_values = coefficients.size() ? Eigen::VectorXd(harmonic.forms * coefficients) : Eigen::VectorXd::Zero(m.num_edges());
  x.face_vectors = face_vectors_of_one_form(m, x.edge_values);
  x.measured_periods.resize(coefficients.size());
  for(std::size_t i = 0; i < basis.size(); ++i) {
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    x.measured_periods[k] = integrate_face_field(m, x.face_vectors, basis.loop_halfedge_indices(i));
    x.period_residual = std::max(x.period_residual, std::abs(x.measured_periods[k] - coefficients[k]));
  }
  for(int f = 0; f < m.num_faces(); ++f) {
    const int h = m.face_halfedge[f];
    double sum = 0;
    for(int g : {h, m.next(h), m.next(m.next(h))}) sum += internal::face_field::form_on_halfedge(x.edge_values, g);
    x.closedness_residual = std::max(x.closedness_residual, std::abs(sum));
  }
  const double largest = x.edge_values.size() ? x.edge_values.cwiseAbs().maxCoeff() : 0.0;
  x.tangential_residual = largest > 0 ? tangential_jump(m, x.face_vectors) / largest : 0.0;
  if(!harmonic.edge_weights.empty()) x.coclosedness_residual = internal::relative_divergence(m, harmonic.edge_weights, x.edge_values);
  return x;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Coefficients of the harmonic part of a tangent vector field: the field is turned into its
/// edge 1-form (`one_form_of_face_vectors()`), and its harmonic component in the Hodge
/// decomposition x = dphi + coexact + sum_j c_j h^j is read off by orthogonal projection,
/// c = G^{-1} H^T W x with G = H^T W H, H the harmonic forms and W the cotangent Hodge star.
/// Exact forms and co-exact forms are W-orthogonal to harmonic forms (d^T W h = 0, h closed),
/// so only the harmonic part contributes. For a closed form c is its vector of periods.
/// \param basis a homology basis, \param harmonic its harmonic basis,
/// \param field one vector per face of the basis' indexed mesh
/// \throws Invalid_input for a field of the wrong size or with non-finite vectors,
///   `Numerical_error` if the Gram matrix is singular.
/// Complexity: O(g^2 |E|).
/// \return the 2g coefficients c of the harmonic part
/// \tparam FaceGraph the mesh type of the basis
template <class FaceGraph>
Eigen::VectorXd harmonic_coefficients_of_field(const Homology_basis<FaceGraph>& basis, const Harmonic_basis& harmonic,
                                               const Face_vector_field& field) {
  const internal::Indexed_mesh& m = basis.indexed_mesh();
  const Eigen::VectorXd x = one_form_of_face_vectors(m, field);
  if(basis.size() == 0) return Eigen::VectorXd(0);
  const Eigen::Map<const Eigen::VectorXd> w(harmonic.edge_weights.data(), static_cast<Eigen::Index>(harmonic.edge_weights.size()));
  const Eigen::MatrixXd WH = w.asDiagonal() * harmonic.forms;
  const Eigen::MatrixXd G = harmonic.forms.transpose() * WH;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(G);
  if(!lu.isInvertible()) throw Numerical_error("harmonic_coefficients_of_field: singular Gram matrix of the harmonic basis");
  return lu.solve(WH.transpose() * x);
}

/// \ingroup PkgSurfaceMapTopologyRef
/// A harmonic field on A and its transfer to B through a homology map.
struct Harmonic_field_transfer {
  Harmonic_field source; ///< the field on A, with coefficients c
  Harmonic_field target; ///< the field on B, with coefficients Mbar c
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Transfers the harmonic field with periods `coefficients` along A's basis loops to B through
/// the cohomology map of an inference result (thesis 5.5.3): the field on B is the harmonic
/// form with coefficients Mbar c in B's harmonic basis (Eq. 5.6).
/// \tparam SourceMesh, TargetMesh the mesh types of the inference
/// \param r a result of `infer_homology_map()` with a verified symplectic homology matrix
/// \param coefficients c, one per basis loop of A
/// \throws Invalid_input if the result carries no valid homology map or c has the wrong size.
/// Complexity: O(g |E_A| + g |E_B| + g^2).
/// \return the field on A and its transfer to B
template <class SourceMesh, class TargetMesh>
Harmonic_field_transfer transfer_harmonic_field(const Homology_inference_result<SourceMesh, TargetMesh>& r,
                                                const Eigen::VectorXd& coefficients) {
  internal::require_coefficients(2 * r.genus, coefficients.size(), "transfer_harmonic_field");
  if(!r.symplectic)
    throw Invalid_input("transfer_harmonic_field: the inference result has no verified homology map (status " + r.status + ")");
  Harmonic_field_transfer t;
  t.source = harmonic_field(r.basis_a, r.harmonic_a, coefficients);
  const Eigen::VectorXd mapped = r.genus ? transfer_cohomology_coefficients(r.cohomology_matrix, coefficients) : Eigen::VectorXd(0);
  t.target = harmonic_field(r.basis_b, r.harmonic_b, mapped);
  return t;
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_TRANSFER_HARMONIC_FIELD_H
