// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Piecewise constant tangent vector fields on triangle meshes: one vector per face, in the
// face's plane. They are the per-face form of discrete 1-forms (thesis 2.5: a closed 1-form
// on a triangle is the differential of a linear function, whose gradient is the face vector)
// and the discrete direction fields whose turning numbers thesis 5.5.3 transfers. Vectors
// of neighbouring faces are compared by the discrete Levi-Civita transport, which unfolds one
// face onto the other about their common edge.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_FACE_VECTOR_FIELD_H
#define CGAL_SURFACE_MAP_TOPOLOGY_FACE_VECTOR_FIELD_H

#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/internal/Indexed_mesh.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// A tangent vector field, constant on each face: entry f is the vector (x, y, z) of face f of
/// the package's indexed mesh (the faces in the order of `faces(g)` of the input graph).
using Face_vector_field = std::vector<std::array<double, 3>>;

namespace internal {
namespace face_field {

using Vec3 = std::array<double, 3>;

inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross3(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm3(const Vec3& a) { return std::sqrt(dot3(a, a)); }

/// Vector of halfedge h, from its source to its target.
inline Vec3 halfedge_vector(const Indexed_mesh& m, int h) { return m.points[m.target(h)] - m.points[m.source(h)]; }

/// Unit normal of face f, oriented by the face's counterclockwise halfedge order (zero for a
/// face of zero area).
inline Vec3 face_normal(const Indexed_mesh& m, int f) {
  const int h = m.face_halfedge[f];
  const Vec3 n = cross3(halfedge_vector(m, h), halfedge_vector(m, m.next(h)));
  const double l = norm3(n);
  return l > 0 ? (1.0 / l) * n : Vec3{0, 0, 0};
}

/// Signed angle from a to b, both in the plane with unit normal n, in (-pi, pi].
inline double signed_angle(const Vec3& a, const Vec3& b, const Vec3& n) {
  return std::atan2(dot3(n, cross3(a, b)), dot3(a, b));
}

/// Discrete Levi-Civita transport of a vector of face(opposite(h)) into the plane of face(h),
/// unfolding about the common edge: the component along the edge is kept, the component
/// orthogonal to it in one plane becomes the orthogonal component in the other.
inline Vec3 transport_across(const Indexed_mesh& m, int h, const Vec3& v, const Vec3& n_to, const Vec3& n_from) {
  Vec3 e = halfedge_vector(m, h);
  e = (1.0 / norm3(e)) * e;
  const double along = dot3(v, e), across = dot3(v, cross3(n_from, e));
  return along * e + across * cross3(n_to, e);
}

/// Value of an edge 1-form (one value per edge, along the reference halfedge 2e) on halfedge h.
inline double form_on_halfedge(const Eigen::VectorXd& form, int h) {
  return (h & 1) ? -form[Indexed_mesh::edge(h)] : form[Indexed_mesh::edge(h)];
}

/// Throws unless `field` has one finite vector per face of `m`.
inline void require_face_field(const Indexed_mesh& m, const Face_vector_field& field, const char* what) {
  if(static_cast<int>(field.size()) != m.num_faces()) {
    std::ostringstream s;
    s << what << ": the field has " << field.size() << " vectors, expected one per face (" << m.num_faces() << " faces)";
    throw Invalid_input(s.str());
  }
  for(std::size_t f = 0; f < field.size(); ++f)
    for(int c = 0; c < 3; ++c)
      if(!std::isfinite(field[f][c])) {
        std::ostringstream s;
        s << what << ": the vector of face " << f << " has a non-finite coordinate";
        throw Invalid_input(s.str());
      }
}

} // namespace face_field
} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Projects every vector of `field` onto the plane of its face (removes the normal component).
/// \param m the indexed mesh the field lives on (a triangle mesh)
/// \param field one vector per face of `m`
/// \throws Invalid_input if the size differs from the number of faces or a vector is not finite.
/// Complexity: O(|F|).
/// \return the tangential field
inline Face_vector_field tangential_part(const internal::Indexed_mesh& m, const Face_vector_field& field) {
  internal::face_field::require_face_field(m, field, "tangential_part");
  Face_vector_field out(field.size());
  for(int f = 0; f < m.num_faces(); ++f) {
    using namespace internal::face_field;
    const Vec3 n = face_normal(m, f);
    out[f] = field[f] - dot3(field[f], n) * n;
  }
  return out;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// The face vectors of an edge 1-form (thesis 2.5): on each triangle, the tangent vector X_f
/// whose integrals X_f . e along the three edge vectors fit the form's values best in the
/// least-squares sense. For a form that is closed on the face (values summing to 0) the fit is
/// exact and X_f is the gradient of the linear function the form is the differential of.
/// \param m a triangle mesh (indexed)
/// \param form one value per edge, along the edge's reference halfedge 2e
/// \pre `form.size() == m.num_edges()` (else `Invalid_input`).
/// Complexity: O(|F|).
/// \return one vector per face of `m`
inline Face_vector_field face_vectors_of_one_form(const internal::Indexed_mesh& m, const Eigen::VectorXd& form) {
  using namespace internal::face_field;
  using internal::Indexed_mesh;
  if(form.size() != m.num_edges()) {
    std::ostringstream s;
    s << "face_vectors_of_one_form: the form has " << form.size() << " values, expected one per edge (" << m.num_edges() << ")";
    throw Invalid_input(s.str());
  }
  Face_vector_field out(m.num_faces(), Vec3{0, 0, 0});
  for(int f = 0; f < m.num_faces(); ++f) {
    const int h0 = m.face_halfedge[f];
    const Vec3 n = face_normal(m, f);
    Vec3 e1 = halfedge_vector(m, h0);
    const double l = norm3(e1);
    if(l == 0 || norm3(n) == 0) continue; // degenerate face: no plane, the zero vector
    e1 = (1.0 / l) * e1;
    const Vec3 e2 = cross3(n, e1);
    // Normal equations of min sum_k (x . d_k - w_k)^2 over x = a e1 + b e2.
    double A11 = 0, A12 = 0, A22 = 0, r1 = 0, r2 = 0;
    int h = h0;
    for(int k = 0; k < 3; ++k, h = m.next(h)) {
      const Vec3 d = halfedge_vector(m, h);
      const double p = dot3(d, e1), q = dot3(d, e2), w = form_on_halfedge(form, h);
      A11 += p * p, A12 += p * q, A22 += q * q, r1 += p * w, r2 += q * w;
    }
    const double det = A11 * A22 - A12 * A12;
    if(!(std::abs(det) > 0)) continue;
    const double a = (A22 * r1 - A12 * r2) / det, b = (A11 * r2 - A12 * r1) / det;
    out[f] = a * e1 + b * e2;
  }
  return out;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// The edge 1-form of a face vector field: on each edge the mean of X_f . e over its two faces
/// (the integral of the field along the edge). It inverts `face_vectors_of_one_form()` on
/// closed forms.
/// \param m a closed triangle mesh (indexed)
/// \param field one vector per face of `m`
/// \throws Invalid_input if the size differs from the number of faces or a vector is not finite.
/// Complexity: O(|E|).
/// \return one value per edge of `m`, along its reference halfedge 2e
inline Eigen::VectorXd one_form_of_face_vectors(const internal::Indexed_mesh& m, const Face_vector_field& field) {
  using namespace internal::face_field;
  using internal::Indexed_mesh;
  require_face_field(m, field, "one_form_of_face_vectors");
  Eigen::VectorXd form = Eigen::VectorXd::Zero(m.num_edges());
  for(int e = 0; e < m.num_edges(); ++e) {
    const int h = Indexed_mesh::halfedge(e);
    const Vec3 d = halfedge_vector(m, h);
    double sum = 0;
    int count = 0;
    for(int g : {h, Indexed_mesh::opposite(h)})
      if(!m.is_boundary(g)) sum += dot3(field[m.face(g)], d), ++count;
    form[e] = count ? sum / count : 0.0;
  }
  return form;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Integral of a face vector field along a closed walk of halfedges (indices of `m`): each
/// halfedge h contributes X . (target - source) with X the vector of the face on its left,
/// face(h). For the face vectors of a closed 1-form this is the form's integral (its period).
/// Complexity: O(|walk|).
/// \param m the indexed mesh the field lives on
/// \param field one vector per face of `m`
/// \param walk halfedge indices of `m`
/// \return the integral
inline double integrate_face_field(const internal::Indexed_mesh& m, const Face_vector_field& field, const std::vector<int>& walk) {
  double sum = 0;
  for(int h : walk) sum += internal::face_field::dot3(field[m.face(h)], internal::face_field::halfedge_vector(m, h));
  return sum;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Largest mismatch of the tangential components of neighbouring face vectors along their
/// common edge, max_e |X_f . e - X_g . e|: zero exactly when the field is the face form of a
/// closed edge 1-form (tangential continuity is discrete closedness, thesis 2.5).
/// Complexity: O(|E|).
/// \param m the indexed mesh the field lives on
/// \param field one vector per face of `m`
/// \return the largest jump over the interior edges
/// \throws Invalid_input if the size differs from the number of faces or a vector is not finite.
inline double tangential_jump(const internal::Indexed_mesh& m, const Face_vector_field& field) {
  using namespace internal::face_field;
  using internal::Indexed_mesh;
  require_face_field(m, field, "tangential_jump");
  double worst = 0;
  for(int e = 0; e < m.num_edges(); ++e) {
    const int h = Indexed_mesh::halfedge(e), o = Indexed_mesh::opposite(h);
    if(m.is_boundary(h) || m.is_boundary(o)) continue;
    const Vec3 d = halfedge_vector(m, h);
    worst = std::max(worst, std::abs(dot3(field[m.face(h)], d) - dot3(field[m.face(o)], d)));
  }
  return worst;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Rotates the vector of each face f by `angles[f]` radians counterclockwise about the face's
/// normal (for example to turn a gradient field into its flow field with pi/2, or to change a
/// direction field by a rotation angle function).
/// \param m the indexed mesh, \param field one vector per face, \param angles one angle per face
/// \throws Invalid_input if a size differs from the number of faces.
/// Complexity: O(|F|).
/// \return the rotated field
inline Face_vector_field rotate_face_vectors(const internal::Indexed_mesh& m, const Face_vector_field& field,
                                             const std::vector<double>& angles) {
  using namespace internal::face_field;
  require_face_field(m, field, "rotate_face_vectors");
  if(static_cast<int>(angles.size()) != m.num_faces())
    throw Invalid_input("rotate_face_vectors: " + std::to_string(angles.size()) + " angles given for " +
                        std::to_string(m.num_faces()) + " faces");
  Face_vector_field out(field.size());
  for(int f = 0; f < m.num_faces(); ++f) {
    const Vec3 n = face_normal(m, f), x = field[f] - dot3(field[f], n) * n;
    out[f] = std::cos(angles[f]) * x + std::sin(angles[f]) * cross3(n, x);
  }
  return out;
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_FACE_VECTOR_FIELD_H
