// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Turning numbers of direction fields along homology basis loops and their transfer through a
// homology map (thesis 5.5.3, Fig. 5.13 b).
//
// The turning number of a field X along a closed curve c is the number of turns X makes
// relative to the tangent of c: the winding of the angle from c' to X. Both rotations are
// measured against parallel transport (the holonomy of the curve cancels in the difference),
// so the result is an integer, k/N for an N-direction field (N-RoSy: X and its rotations by
// 2 pi/N are identified). Discretely, c is a closed walk of halfedges and the curve is its
// push-off to the left (as for intersection numbers, intersection_form.h): along halfedge h
// it runs through face(h); at a vertex it sweeps the faces of the left sector. There the
// tangent turns by pi - (sum of the left corner angles), the discrete geodesic curvature,
// and X turns by its rotation relative to the Levi-Civita transport across each crossed edge
// (the smallest rotation matching X_f to the unfolded X_g, for N-RoSy modulo 2 pi/N).
//
// Transfer. On a torus, a field without singularities has turning numbers that are linear in
// the homology class of simple loops: t(c) = <[c], tau> for a class tau in H^1(A; Z) (the
// winding of X against a parallel frame of a flat metric; simple non-contractible loops do not
// turn against it). A homeomorphism preserves turning numbers, t_Y(f(c)) = t_X(c), so the
// turning numbers prescribed on B's loops for the transported field Y satisfy M^T t_B = t_A:
// t_B = M^{-T} t_A = Mbar t_A. In genus g >= 2 a field has singularities of total index
// chi = 2 - 2g, and turning numbers of simple loops are not linear: for loops bounding a
// subsurface R without singularities on its boundary, sum over the boundary of t = (sum of the
// indices in R) - chi(R) (Poincare-Hopf with boundary; the Euler-characteristic correction).
// What stays linear in every genus is the difference t_Z - t_X of two fields with the same
// singularities: the winding of the angle from X to Z is an integral class, which transfers
// exactly by Mbar. `prescribed_turning_numbers()` applies this linear law.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_TURNING_NUMBERS_H
#define CGAL_SURFACE_MAP_TOPOLOGY_TURNING_NUMBERS_H

#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/face_vector_field.h>
#include <CGAL/Surface_map_topology/homology_basis.h>
#include <CGAL/Surface_map_topology/integer_matrix.h>
#include <CGAL/Surface_map_topology/intersection_form.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// Turning numbers of an N-direction field along the loops of a homology basis: loop i turns
/// `numerators[i] / symmetry` times, with the quantities that certify the rounding.
struct Turning_numbers {
  /// N: 1 for a vector field, 2 for a line field, 4 for a cross field.
  int symmetry = 1;
  /// Exact turning numbers times N, one per loop.
  Integer_vector numerators;
  /// The measured sums in turns, before rounding (numerators[i] is round(N * measured[i])).
  Eigen::VectorXd measured;
  /// max_i |N * measured[i] - numerators[i]|: the floating-point error of the angle sums (a
  /// value near 0.5 would mean the rounding is not trustworthy).
  double rounding_residual = 0;
  /// Smallest distance, over all crossed edges, of the matched rotation from the ambiguous
  /// value pi/N (radians). Near 0 the field turns by about half a period across an edge, i.e.
  /// it is (nearly) singular on the loop and the turning number is not well defined.
  double matching_margin = std::numeric_limits<double>::infinity();
  /// Number of edges crossed by the push-offs of all loops.
  std::size_t crossed_edges = 0;
};

namespace internal {

constexpr double turning_pi = 3.14159265358979323846;

struct Walk_turning {
  double turns = 0;
  double margin = std::numeric_limits<double>::infinity();
  std::size_t crossings = 0;
};

/// Corner angle of face(g) at the source of g (between g and the reversed previous halfedge).
inline double corner_angle(const Indexed_mesh& m, int g) {
  using namespace face_field;
  const Vec3 a = halfedge_vector(m, g), b = -1.0 * halfedge_vector(m, m.prev(g));
  return std::atan2(norm3(cross3(a, b)), dot3(a, b));
}

/// Rotation of the field from face(g) to the face across edge(g) clockwise around source(g),
/// relative to the Levi-Civita transport, reduced modulo 2 pi / N into (-pi/N, pi/N].
inline double matched_rotation(const Indexed_mesh& m, int g, const Face_vector_field& x,
                               const std::vector<face_field::Vec3>& normals, int symmetry) {
  using namespace face_field;
  const int f = m.face(g), h = m.cw_rotated(g), to = m.face(h);
  const Vec3 moved = transport_across(m, g, x[to], normals[f], normals[to]);
  const double alpha = signed_angle(x[f], moved, normals[f]);
  const double period = 2 * turning_pi / symmetry;
  return alpha - period * std::round(alpha / period);
}

/// Turns of an N-direction field relative to the tangent of the left push-off of a closed walk.
inline Walk_turning turning_of_walk(const Indexed_mesh& m, const std::vector<int>& walk, const Face_vector_field& x,
                                    const std::vector<face_field::Vec3>& normals, int symmetry) {
  Walk_turning t;
  double radians = 0;
  const std::size_t n = walk.size();
  for(std::size_t i = 0; i < n; ++i) {
    const int incoming = walk[i], outgoing = walk[(i + 1) % n];
    // Sweep the left sector of the vertex clockwise, from face(incoming) to face(outgoing).
    double sector = 0;
    int g = m.next(incoming);
    for(;;) {
      sector += corner_angle(m, g);
      if(g == outgoing) break;
      const double delta = matched_rotation(m, g, x, normals, symmetry);
      t.margin = std::min(t.margin, turning_pi / symmetry - std::abs(delta));
      ++t.crossings;
      radians += delta;
      g = m.cw_rotated(g);
    }
    radians -= turning_pi - sector; // the tangent turns by the discrete geodesic curvature
  }
  t.turns = radians / (2 * turning_pi);
  return t;
}

/// Throws unless every face the push-off of the walk visits has a nonzero tangent vector.
inline void require_nonzero_on_walk(const Indexed_mesh& m, const std::vector<int>& walk, const Face_vector_field& x,
                                    std::size_t loop) {
  const std::size_t n = walk.size();
  for(std::size_t i = 0; i < n; ++i)
    for(int g = m.next(walk[i]);; g = m.cw_rotated(g)) {
      if(!(face_field::norm3(x[m.face(g)]) > 0)) {
        std::ostringstream s;
        s << "turning_numbers: the field vanishes on face " << m.face(g) << ", which loop " << loop
          << " passes through (a singular face on the loop: its turning number is undefined)";
        throw Invalid_input(s.str());
      }
      if(g == walk[(i + 1) % n]) break;
    }
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Turning number, in turns, of an N-direction field along the left push-off of a closed walk
/// (halfedge indices of `m`): the rotation of the field relative to the walk's tangent divided
/// by 2 pi. It is a multiple of 1/N up to floating-point error; it is not rounded here.
/// \param m a closed triangle mesh (indexed)
/// \param walk a closed walk of halfedges
/// \param field one tangent vector per face, nonzero on the faces the push-off visits
/// \param symmetry N >= 1
/// \throws Invalid_input for a walk that is not closed, a field of the wrong size, a zero vector
///   on the walk or N < 1.
/// Complexity: O(sum of the vertex degrees along the walk).
/// \return the turning number in turns (a multiple of 1/N up to rounding)
inline double turning_number_of_walk(const internal::Indexed_mesh& m, const std::vector<int>& walk,
                                     const Face_vector_field& field, int symmetry = 1) {
  if(symmetry < 1) throw Invalid_input("turning_number_of_walk: the symmetry N must be at least 1, found " + std::to_string(symmetry));
  internal::require_closed_walk(m, walk, "walk");
  const Face_vector_field x = tangential_part(m, field);
  internal::require_nonzero_on_walk(m, walk, x, 0);
  std::vector<internal::face_field::Vec3> normals(m.num_faces());
  for(int f = 0; f < m.num_faces(); ++f) normals[f] = internal::face_field::face_normal(m, f);
  return internal::turning_of_walk(m, walk, x, normals, symmetry).turns;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Turning numbers of an N-direction field along every loop of a homology basis (5.5.3),
/// exact as integers times 1/N: the measured angle sums are rounded to the nearest multiple of
/// 1/N, and the result reports how far they were from it and how close the field comes to an
/// ambiguous matching across an edge on the loops.
/// \tparam FaceGraph the mesh type of the basis
/// \param basis a homology basis (of a closed triangle mesh)
/// \param field one tangent vector per face of the basis' indexed mesh (the normal component
///   is ignored); for N > 1 any one of the N directions
/// \param symmetry N >= 1 (1 vector field, 2 line field, 4 cross field)
/// \throws Invalid_input for a field of the wrong size, non-finite or zero vectors on a loop,
///   or N < 1.
/// Complexity: O(sum of the vertex degrees along the loops).
/// \return the numerators k_i (turning number k_i / N) and the certificate of the rounding
template <class FaceGraph>
Turning_numbers turning_numbers(const Homology_basis<FaceGraph>& basis, const Face_vector_field& field, int symmetry = 1) {
  if(symmetry < 1) throw Invalid_input("turning_numbers: the symmetry N must be at least 1, found " + std::to_string(symmetry));
  const internal::Indexed_mesh& m = basis.indexed_mesh();
  const Face_vector_field x = tangential_part(m, field);
  std::vector<internal::face_field::Vec3> normals(m.num_faces());
  for(int f = 0; f < m.num_faces(); ++f) normals[f] = internal::face_field::face_normal(m, f);
  Turning_numbers t;
  t.symmetry = symmetry;
  t.numerators = Integer_vector::Zero(static_cast<Eigen::Index>(basis.size()));
  t.measured = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(basis.size()));
  for(std::size_t i = 0; i < basis.size(); ++i) {
    const std::vector<int>& walk = basis.loop_halfedge_indices(i);
    internal::require_nonzero_on_walk(m, walk, x, i);
    const internal::Walk_turning w = internal::turning_of_walk(m, walk, x, normals, symmetry);
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    t.measured[k] = w.turns;
    t.numerators[k] = static_cast<std::int64_t>(std::llround(symmetry * w.turns));
    t.rounding_residual = std::max(t.rounding_residual, std::abs(symmetry * w.turns - static_cast<double>(t.numerators[k])));
    t.matching_margin = std::min(t.matching_margin, w.margin);
    t.crossed_edges += w.crossings;
  }
  return t;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Turning numbers prescribed on B's basis loops for the image of a field through a map with
/// homology matrix M (5.5.3): the solution of M^T t_B = t_A, i.e. t_B = M^{-T} t_A = Mbar t_A,
/// computed exactly with integers. Turning numbers are preserved by homeomorphisms,
/// t_Y(f(a_i)) = t_X(a_i), and f(a_i) is homologous to sum_j M_ji b_j; the law is linear for
/// fields without singularities on a torus, and in every genus for the difference of two fields
/// with the same singularities (see the file comment for the Euler-characteristic correction).
/// Works on numerators alike (k/N turns transfer as k).
/// \param homology_matrix M, as in `Homology_inference_result::homology_matrix`
/// \param turning_a turning numbers (or numerators) along A's basis loops
/// \throws Invalid_input if M is not square of the size of `turning_a` or not unimodular,
///   `Numerical_error` on 64-bit overflow.
/// Complexity: O(g^3) big-integer operations.
/// \return t_B, exact
inline Integer_vector prescribed_turning_numbers(const Integer_matrix& homology_matrix, const Integer_vector& turning_a) {
  if(homology_matrix.rows() != turning_a.size() || homology_matrix.cols() != turning_a.size()) {
    std::ostringstream s;
    s << "prescribed_turning_numbers: the homology matrix is " << homology_matrix.rows() << " x " << homology_matrix.cols()
      << ", expected " << turning_a.size() << " x " << turning_a.size() << " for " << turning_a.size() << " turning numbers";
    throw Invalid_input(s.str());
  }
  if(turning_a.size() == 0) return Integer_vector(0);
  const Integer_matrix column = turning_a;
  return exact_product(Integer_matrix(exact_inverse_unimodular(homology_matrix).transpose()), column).col(0);
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_TURNING_NUMBERS_H
