// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Input maps of the homology inference (thesis 5.1, 5.4.5): imperfect maps from a surface A to
// a surface B that can transfer vertex fields, in particular the periodic potentials
// z = exp(2 pi i phi) of 5.4.4, from A to B. All models follow the concept SurfaceMap:
// - Vertex_to_point_map: per source vertex a barycentric point on B (or nothing), as in .vtpm
//   files; vertex-to-vertex maps are the special case of points at vertices;
// - Landmark_map: sparse landmark pairs (.pinned, .vts, plain id lists);
// - Functional_map: a coefficient matrix C between eigenbases Phi_A and Phi_B, with an optional
//   Laplacian eigenbasis computed here (Spectra, when available);
// - Closest_point_map: an extrinsic registration, optional similarity alignment from landmark
//   pairs, then closest-point projection of A's vertices onto B (CGAL's AABB tree).
// Sampled maps (the first, second and fourth) transfer fields by the harmonic least-squares
// interpolation of 5.4.5; functional maps transfer them directly. All models work on the
// package's Indexed_mesh of B, so that any FaceGraph (Surface_mesh, Polyhedron_3, OpenMesh)
// gives bitwise the same results when its vertices come in the same order.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_SURFACE_MAPS_H
#define CGAL_SURFACE_MAP_TOPOLOGY_SURFACE_MAPS_H

#include <CGAL/Surface_map_topology/cohomology_basis.h>
#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/internal/Indexed_face_graph.h>
#include <CGAL/Surface_map_topology/internal/Indexed_mesh.h>
#include <CGAL/Surface_map_topology/internal/Supernodal_cholesky.h>
#include <CGAL/Surface_map_topology/parameters.h>
#include <CGAL/Surface_map_topology/periodic_potential.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#if __has_include(<Spectra/SymGEigsShiftSolver.h>)
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
/// Defined to 1 when the Spectra eigensolver is available, so that `laplacian_eigenbasis()` exists.
#define CGAL_SURFACE_MAP_TOPOLOGY_HAS_SPECTRA 1
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// A point on a triangle of a target mesh, in the convention of the `.vtpm` files of the
/// reference implementation: `from -> to` is a directed halfedge of the target mesh, the point
/// lies in the face to the left of it, with barycentric weight `alpha` on vertex `to`, `beta`
/// on the third vertex of that face and `1 - alpha - beta` on vertex `from`.
/// `from == to == -1` (and zero weights) means "not mapped".
struct Barycentric_point {
  /// Source vertex of the directed target halfedge `from -> to` (-1: not mapped).
  int from = -1;
  /// Target vertex of that halfedge; gets the weight `alpha` (-1: not mapped).
  int to = -1;
  /// Barycentric weight of vertex `to`.
  double alpha = 0;
  /// Barycentric weight of the third vertex of the face left of `from -> to`.
  double beta = 0;

  /// Whether the point lies on the target mesh (`from >= 0`).
  /// \return `from >= 0`
  bool is_mapped() const { return from >= 0; }
  /// Exact comparison of all four fields (no tolerance: used to compare what was read back).
  /// \param p the first point
  /// \param q the second point
  /// \return whether `p` and `q` have the same halfedge and weights
  friend bool operator==(const Barycentric_point& p, const Barycentric_point& q) {
    return p.from == q.from && p.to == q.to && p.alpha == q.alpha && p.beta == q.beta;
  }
  /// Negation of `operator==()`.
  /// \param p the first point
  /// \param q the second point
  /// \return whether `p` and `q` differ in a field
  friend bool operator!=(const Barycentric_point& p, const Barycentric_point& q) { return !(p == q); }
};

/// \ingroup PkgSurfaceMapTopologyRef
/// The smoothness term of the harmonic least-squares interpolation (5.4.5).
enum class Smoothness_energy {
  /// `dirichlet` for dense samples on large targets, `squared_laplacian` otherwise; see
  /// `Interpolation_options::dense_coverage` and `Interpolation_options::dirichlet_min_vertices`.
  automatic,
  /// ||Delta z~||^2, the term of the thesis: regular for point constraints (landmarks).
  squared_laplacian,
  /// The Dirichlet energy int |grad z~|^2: a Laplacian (1-ring) instead of a squared Laplacian
  /// (2-ring) system, several times cheaper to factorize; for dense maps only, where every
  /// vertex is near a sample (its Green's function log r makes isolated point constraints singular).
  dirichlet
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Options of the harmonic least-squares interpolation of sampled maps (5.4.5).
struct Interpolation_options {
  /// Weight lambda of the smoothness term (1e-3 in the thesis). The energy is normalized so that
  /// lambda is a ratio of means and does not depend on the scale of B, its resolution or the
  /// number of samples; see `Vertex_to_point_map::transfer()`.
  double smoothness_weight = 1e-3;
  /// Transferred values whose modulus is below `weak_modulus` times the RMS modulus of the
  /// sampled input values (1 for unit periodic fields) are counted as weak: their phase, and
  /// therefore the decoded cocycle near them, is unreliable.
  double weak_modulus = 0.1;
  /// Which smoothness term to use.
  Smoothness_energy smoothness_energy = Smoothness_energy::automatic;
  /// With `Smoothness_energy::automatic`, the Dirichlet energy is used when at least this
  /// fraction of the used target vertices are corners of sampled triangles (dense maps) ...
  double dense_coverage = 0.5;
  /// ... and the target has at least this many used vertices (below, the squared Laplacian costs
  /// under 0.3 s and is kept: it is the thesis' term, and the Dirichlet energy changes the
  /// inferred map of the 9k-vertex closest-point case `shrec07_108_on_105`).
  int dirichlet_min_vertices = 20000;
  /// Rounds of robust reweighting of the fit terms after the first solve (0: plain least
  /// squares); see `internal::phase_agreement_weights()`. Each round refactorizes the system.
  int robust_iterations = 0;
  /// Smallest weight a sample keeps in the reweighting.
  double robust_floor = 1e-3;
  /// Decades of smoothness weights chosen among by cross-validation: lambda is the weight among
  /// `smoothness_weight` times 10^k, k = 0, ..., `smoothness_decades`, whose fit to half of the
  /// samples (even positions) best predicts the other half (least held-out squared error, the
  /// smallest weight on ties); 0 keeps `smoothness_weight`. Defects that scatter the values
  /// (noise, outliers, 5.5.2) need more smoothing than a clean map; see
  /// `internal::cross_validated_smoothness()`. Needs at least `cross_validation_min_samples`.
  int smoothness_decades = 0;
  /// Fewest samples for the cross-validation (sparser maps keep `smoothness_weight`: their fit
  /// is an exact interpolation, on which lambda has no effect).
  std::size_t cross_validation_min_samples = 100;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// What a transfer did and how reliable its result is.
struct Transfer_statistics {
  /// Vertices of the source mesh A (rows of the input fields).
  std::size_t source_vertices = 0;
  /// Vertices of the target mesh B (rows of the result).
  std::size_t target_vertices = 0;
  /// Fit terms: mapped source vertices or landmark pairs (0 for functional maps).
  std::size_t samples = 0;
  /// Used target vertices in no sampled triangle: their values come from the smoothness term alone.
  std::size_t uncovered_target_vertices = 0;
  /// The smoothness weight lambda used, after the cross-validated choice if any (0 for functional maps).
  double smoothness_weight = 0;
  /// The smoothness term used (after the automatic choice).
  Smoothness_energy smoothness_energy = Smoothness_energy::squared_laplacian;
  /// Rounds of robust reweighting done.
  int robust_iterations = 0;
  /// \var mean_modulus
  /// Mean modulus of the transferred values over all used target vertices and all columns.

  /// \var max_modulus
  /// Largest modulus of the transferred values over all used target vertices and all columns.

  /// Moduli of the transferred values over all used target vertices and all columns.
  double min_modulus = 0, mean_modulus = 0, max_modulus = 0;
  /// The absolute weak threshold used (see `Interpolation_options::weak_modulus`).
  double weak_threshold = 0;
  /// Used target vertices where some column has a modulus below `weak_threshold`.
  std::size_t weak_vertices = 0;
  /// Root mean square of the fit residuals |z~(p_B) - z(p_A)| over samples and columns.
  double fit_rms = 0;
  /// \var factorization_time_s
  /// Seconds spent factorizing the system (0 for functional maps).

  /// \var solve_time_s
  /// Seconds spent solving (or projecting, for functional maps).

  /// Seconds spent assembling, factorizing and solving (or projecting, for functional maps).
  double assembly_time_s = 0, factorization_time_s = 0, solve_time_s = 0;
  /// Sum of the assembly, factorization and solve times, in seconds.
  /// \return `assembly_time_s + factorization_time_s + solve_time_s`
  double total_time_s() const { return assembly_time_s + factorization_time_s + solve_time_s; }
};

namespace internal {

/// One fit term of the interpolation: sum_k weights[k] z~(vertices[k]) = z_A(source).
struct Fit_sample {
  std::array<int, 3> vertices;
  std::array<double, 3> weights;
  int source;
};

inline double map_seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Lumped (barycentric) vertex areas: a third of the area of every incident triangle.
/// Vertices whose area vanishes (all incident triangles degenerate) get a tiny positive mass so
/// that the mass matrix stays invertible; isolated vertices get 0.
inline std::vector<double> lumped_mass(const Indexed_mesh& m) {
  std::vector<double> mass(m.num_vertices(), 0.0);
  double total = 0;
  for(int f = 0; f < m.num_faces(); ++f) {
    const std::array<int, 3> t = m.triangle(f);
    const Point &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double area = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for(int v3 : t) mass[v3] += area / 3.0;
    total += area;
  }
  const int used = std::max(1, m.num_used_vertices());
  const double floor = 1e-12 * std::max(total / used, std::numeric_limits<double>::min());
  for(int v = 0; v < m.num_vertices(); ++v)
    if(!m.is_isolated(v) && !(mass[v] > floor)) mass[v] = floor;
  return mass;
}

/// Throws unless `m` is a triangle mesh (the target of a sampled map must be one; polygon
/// targets are fan-triangulated by the constructors).
inline void require_triangles(const Indexed_mesh& m, const std::string& what) {
  if(!m.is_triangle_mesh()) {
    std::ostringstream s;
    s << what << ": the target mesh must be triangulated (face " << m.diagnostics.first_non_triangle_face
      << " is not a triangle)";
    throw Invalid_mesh(s.str());
  }
  if(m.num_faces() == 0) throw Invalid_mesh(what + ": the target mesh has no faces");
}

inline void modulus_statistics(const Indexed_mesh& target, const Periodic_fields& z, double threshold,
                               Transfer_statistics& st) {
  st.weak_threshold = threshold;
  st.min_modulus = std::numeric_limits<double>::infinity();
  st.max_modulus = 0;
  st.weak_vertices = 0;
  double sum = 0;
  std::size_t count = 0;
  for(int v = 0; v < target.num_vertices(); ++v) {
    if(target.is_isolated(v)) continue;
    bool weak = false;
    for(Eigen::Index j = 0; j < z.cols(); ++j) {
      const double r = std::abs(z(v, j));
      st.min_modulus = std::min(st.min_modulus, r);
      st.max_modulus = std::max(st.max_modulus, r);
      sum += r;
      ++count;
      if(!(r >= threshold)) weak = true; // also catches NaN
    }
    st.weak_vertices += weak;
  }
  if(count == 0) st.min_modulus = 0;
  st.mean_modulus = count ? sum / count : 0;
}

/// Assembles the normal matrix P^T P + c L D L + delta I of the interpolation (D diagonal), or
/// P^T P + c L + delta I when `squared` is false (the Dirichlet energy; `d` is then unused), in
/// compressed column form, one column at a time with a dense accumulator (Gustavson's
/// algorithm; the matrix is symmetric, so a column is computed as a row). This is an order of
/// magnitude faster than triplets and a generic sparse product on 31k-vertex meshes, and the
/// fixed summation order keeps the result deterministic. delta = 1e-12 times the mean diagonal
/// keeps the matrix definite on components of B that no sample reaches.
inline Eigen::SparseMatrix<double> interpolation_system(const Indexed_mesh& m, const std::vector<Fit_sample>& samples,
                                                        double c, const std::vector<double>& edge_weights,
                                                        const std::vector<double>& d, bool squared) {
  const int n = m.num_vertices();
  // Off-diagonal Laplacian entries -w_e per vertex (CSR), and the diagonal sums.
  std::vector<int> start(n + 1, 0);
  for(int e = 0; e < m.num_edges(); ++e) {
    ++start[m.source(2 * e) + 1];
    ++start[m.target(2 * e) + 1];
  }
  for(int v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<int> neighbour(start[n]), fill(start.begin(), start.end() - 1);
  std::vector<double> value(start[n]), diagonal(n, 0.0);
  for(int e = 0; e < m.num_edges(); ++e) {
    const int a = m.source(2 * e), b = m.target(2 * e);
    const double w = edge_weights[e];
    neighbour[fill[a]] = b;
    value[fill[a]++] = -w;
    neighbour[fill[b]] = a;
    value[fill[b]++] = -w;
    diagonal[a] += w;
    diagonal[b] += w;
  }
  // Samples touching each vertex (sample index, corner).
  std::vector<int> sample_start(n + 1, 0);
  for(const Fit_sample& s : samples)
    for(int a = 0; a < 3; ++a)
      if(s.weights[a] != 0) ++sample_start[s.vertices[a] + 1];
  for(int v = 0; v < n; ++v) sample_start[v + 1] += sample_start[v];
  std::vector<std::pair<int, int>> touching(sample_start[n]);
  {
    std::vector<int> at(sample_start.begin(), sample_start.end() - 1);
    for(std::size_t k = 0; k < samples.size(); ++k)
      for(int a = 0; a < 3; ++a)
        if(samples[k].weights[a] != 0) touching[at[samples[k].vertices[a]]++] = {static_cast<int>(k), a};
  }
  std::vector<int> outer(n + 1, 0), inner, diagonal_at(n);
  std::vector<double> values;
  inner.reserve(static_cast<std::size_t>(n) * 20);
  values.reserve(static_cast<std::size_t>(n) * 20);
  std::vector<double> accumulator(n, 0.0);
  std::vector<int> mark(n, -1), touched;
  double trace = 0;
  for(int u = 0; u < n; ++u) {
    touched.clear();
    auto add = [&](int v, double x) {
      if(mark[v] != u) {
        mark[v] = u;
        accumulator[v] = 0;
        touched.push_back(v);
      }
      accumulator[v] += x;
    };
    add(u, 0.0);
    // Row u of L D L = sum over w of L_uw d_w (row w of L), w = u and the neighbours of u.
    auto add_scaled_row = [&](int w, double l_uw) {
      const double f = c * l_uw * d[w];
      add(w, f * diagonal[w]);
      for(int k = start[w]; k < start[w + 1]; ++k) add(neighbour[k], f * value[k]);
    };
    if(squared) {
      add_scaled_row(u, diagonal[u]);
      for(int k = start[u]; k < start[u + 1]; ++k) add_scaled_row(neighbour[k], value[k]);
    } else { // row u of c L
      add(u, c * diagonal[u]);
      for(int k = start[u]; k < start[u + 1]; ++k) add(neighbour[k], c * value[k]);
    }
    for(int k = sample_start[u]; k < sample_start[u + 1]; ++k) {
      const Fit_sample& s = samples[touching[k].first];
      const double wa = s.weights[touching[k].second];
      for(int b = 0; b < 3; ++b)
        if(s.weights[b] != 0) add(s.vertices[b], wa * s.weights[b]);
    }
    std::sort(touched.begin(), touched.end());
    for(int v : touched) {
      if(v == u) {
        diagonal_at[u] = static_cast<int>(inner.size());
        trace += accumulator[v];
      }
      inner.push_back(v);
      values.push_back(accumulator[v]);
    }
    outer[u + 1] = static_cast<int>(inner.size());
  }
  const double delta = 1e-12 * std::max(trace / std::max(1, n), std::numeric_limits<double>::min());
  for(int u = 0; u < n; ++u) values[diagonal_at[u]] += delta;
  return Eigen::Map<const Eigen::SparseMatrix<double>>(n, n, static_cast<Eigen::Index>(inner.size()), outer.data(),
                                                       inner.data(), values.data());
}

/// The smoothness energy `options` ask for, given which target vertices a sample touches.
inline Smoothness_energy chosen_smoothness_energy(const Indexed_mesh& target, const std::vector<char>& covered,
                                                  const Interpolation_options& options) {
  if(options.smoothness_energy != Smoothness_energy::automatic) return options.smoothness_energy;
  const int used = target.num_used_vertices();
  if(used < options.dirichlet_min_vertices) return Smoothness_energy::squared_laplacian;
  std::size_t count = 0;
  for(int v = 0; v < target.num_vertices(); ++v) count += covered[v] && !target.is_isolated(v);
  return static_cast<double>(count) >= options.dense_coverage * used ? Smoothness_energy::dirichlet
                                                                      : Smoothness_energy::squared_laplacian;
}

/// The right-hand side P^T Omega b of the fit terms, real parts then imaginary parts; the
/// weights of `samples` already carry one factor sqrt(omega_s), `root` holds the other.
inline Eigen::MatrixXd fit_right_hand_side(int n, const std::vector<Fit_sample>& samples, const std::vector<double>& root,
                                           const Periodic_fields& z_a) {
  const Eigen::Index columns = z_a.cols();
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2 * columns);
  for(std::size_t k = 0; k < samples.size(); ++k) {
    const Fit_sample& s = samples[k];
    for(int a = 0; a < 3; ++a) {
      if(s.weights[a] == 0) continue;
      const double w = s.weights[a] * root[k];
      for(Eigen::Index j = 0; j < columns; ++j) {
        rhs(s.vertices[a], j) += w * z_a(s.source, j).real();
        rhs(s.vertices[a], columns + j) += w * z_a(s.source, j).imag();
      }
    }
  }
  return rhs;
}

/// Robust reweighting of the fit terms (iteratively reweighted least squares): a sample whose
/// value disagrees in phase with the field fitted to all samples is likely an outlier (its image
/// lies elsewhere, 5.5.2), so it gets the weight omega_s = prod_j (1 + cos phi_sj) / 2, phi_sj
/// the phase difference between the fitted and the sampled value of field j (1 for agreement,
/// 0 for opposite phases), at least `floor`. Writes sqrt(omega_s) into `root`.
inline void phase_agreement_weights(const std::vector<Fit_sample>& samples, const Eigen::MatrixXd& x,
                                    const Periodic_fields& z_a, double floor, std::vector<double>& root) {
  const Eigen::Index columns = z_a.cols();
  for(std::size_t k = 0; k < samples.size(); ++k) {
    const Fit_sample& s = samples[k];
    double omega = 1;
    for(Eigen::Index j = 0; j < columns; ++j) {
      std::complex<double> fitted = 0;
      for(int a = 0; a < 3; ++a)
        fitted += s.weights[a] * std::complex<double>(x(s.vertices[a], j), x(s.vertices[a], columns + j));
      const std::complex<double> b = z_a(s.source, j);
      const double scale = std::abs(fitted) * std::abs(b);
      const double cosine = scale > 0 ? std::real(std::conj(fitted) * b) / scale : 0.0;
      omega *= 0.5 * (1 + cosine);
    }
    root[k] = std::sqrt(std::max(floor, omega));
  }
}

/// The parts of the interpolation that do not depend on the samples' weights or on lambda.
struct Interpolation_operator {
  const Indexed_mesh& target;
  std::vector<double> cot_weights, scaled_inverse_mass;
  int used = 1;
  bool squared = true;
};

/// Solves the normal equations of the interpolation for the samples `samples` (weights already
/// scaled by sqrt(omega_s), `root[k]` = sqrt(omega_s)) with smoothness weight `lambda`; adds the
/// assembly, factorization and solve times to `st`. Returns real parts, then imaginary parts.
inline Eigen::MatrixXd solve_interpolation(const Interpolation_operator& op, const std::vector<Fit_sample>& samples,
                                           const std::vector<double>& root, const Periodic_fields& z_a, double lambda,
                                           Transfer_statistics& st) {
  const auto ta = std::chrono::steady_clock::now();
  const int n = op.target.num_vertices();
  const Eigen::MatrixXd rhs = fit_right_hand_side(n, samples, root, z_a);
  double total_weight = 0;
  for(double r : root) total_weight += r * r;
  const double c = lambda * total_weight / op.used;
  const Eigen::SparseMatrix<double> system =
      interpolation_system(op.target, samples, c, op.cot_weights, op.scaled_inverse_mass, op.squared);
  st.assembly_time_s += map_seconds_since(ta);
  Eigen::MatrixXd x;
  if(!solve_positive_definite(system, rhs, x, st.factorization_time_s, st.solve_time_s))
    throw Numerical_error("Cholesky factorization of the interpolation system or its solve failed");
  return x;
}

/// Squared error of the fitted field `x` (real parts, then imaginary parts) at the samples.
inline double fit_error(const std::vector<Fit_sample>& samples, const Eigen::MatrixXd& x, const Periodic_fields& z_a) {
  const Eigen::Index columns = z_a.cols();
  double error = 0;
  for(const Fit_sample& s : samples)
    for(Eigen::Index j = 0; j < columns; ++j) {
      std::complex<double> value = 0;
      for(int a = 0; a < 3; ++a) value += s.weights[a] * std::complex<double>(x(s.vertices[a], j), x(s.vertices[a], columns + j));
      error += std::norm(value - z_a(s.source, j));
    }
  return error;
}

/// Smoothness weight chosen by two-fold hold-out (thesis 5.4.5 fixes lambda = 1e-3; the
/// defects of 5.5.2 call for more): the samples at even positions are fitted with every
/// candidate lambda_0 10^k (k = 0, ..., decades), and the candidate whose field predicts the
/// samples at odd positions with the least squared error wins (the smaller on ties). On a clean
/// map the held-out samples agree with their neighbours and the least smoothing predicts them
/// best; when values are scattered (a displaced or permuted sample carries the value of another
/// place) averaging over more samples predicts better, which is the trade-off lambda sets. Costs
/// decades + 1 extra factorizations of a system with half the fit terms. Returns lambda_0 when
/// there are fewer than `min_samples` samples.
inline double cross_validated_smoothness(const Interpolation_operator& op, const std::vector<Fit_sample>& samples,
                                         const Periodic_fields& z_a, double lambda_0, int decades,
                                         std::size_t min_samples, Transfer_statistics& st) {
  if(decades <= 0 || samples.size() < std::max<std::size_t>(min_samples, 2)) return lambda_0;
  std::vector<Fit_sample> train, held_out;
  for(std::size_t k = 0; k < samples.size(); ++k) (k % 2 == 0 ? train : held_out).push_back(samples[k]);
  const std::vector<double> root(train.size(), 1.0);
  double best = lambda_0, best_error = std::numeric_limits<double>::infinity(), lambda = lambda_0;
  for(int k = 0; k <= decades; ++k, lambda *= 10) {
    const double error = fit_error(held_out, solve_interpolation(op, train, root, z_a, lambda, st), z_a);
    if(error < best_error) best_error = error, best = lambda;
  }
  return best;
}

/// Harmonic least-squares interpolation (5.4.5) of sampled values on the triangle mesh B:
///
///   minimize  (1/S) sum_s |sum_k w_sk z~(v_sk) - z_A(source_s)|^2
///             + lambda (1/n) abar sum_v |(L z~)_v|^2 / m_v
///
/// with L the cotangent Laplacian of B (weights (cot a + cot b)/2, scale invariant), m_v the
/// lumped vertex areas, abar their mean, S the number of samples and n the number of used
/// vertices of B. The second term is the discrete squared Laplacian energy int |Delta z~|^2
/// (Delta = M^{-1} L) times abar, which makes it dimensionless; on a uniform mesh it reduces to
/// ||L z~||^2, the form the thesis states. Dividing each term by its count makes lambda a ratio
/// of a mean squared Laplacian to a mean squared fit residual: the same lambda means the same
/// trade-off whatever the size of B, its resolution and the density of the samples.
/// (The reference implementation weights the fit terms by 1e-3 against the area-weighted
/// Laplacian rows on meshes scaled to unit area, which amounts to lambda ~ 1000 / S here.)
///
/// The squared Laplacian (rather than the Dirichlet energy) keeps point constraints regular:
/// its Green's function r^2 log r is bounded, so landmarks are fitted at any resolution, and
/// vertices far from every sample still get smooth (biharmonic) values. The normal equations
/// (P^T P + lambda S/n abar L M^{-1} L) z~ = P^T b are factorized once by sparse Cholesky and
/// solved for the real and imaginary parts of all columns together. A regularization of 1e-12
/// times the mean diagonal keeps the matrix definite when a component of B has no sample
/// (its values are then 0 and counted as weak).
///
/// Dense maps (thesis 5.4.5: "if f~ directly allows the transfer of scalar fields") need the
/// smoothness term only to fill the vertices between samples. For them `Smoothness_energy::
/// dirichlet` replaces it by the Dirichlet energy lambda (1/n) z~^H L z~ (normal matrix
/// P^T P + lambda S/n L + delta I): the 1-ring instead of the 2-ring sparsity, 0.13 s instead
/// of 1.1 s of factorization at 31k vertices. `Smoothness_energy::automatic` (the default)
/// chooses it when at least `options.dense_coverage` of the used target vertices are corners
/// of sampled triangles and the target has at least `options.dirichlet_min_vertices` vertices.
/// `st` is reset and filled; `source_vertices` is recorded in it.
inline Periodic_fields harmonic_interpolation(const Indexed_mesh& target, const std::vector<Fit_sample>& samples,
                                              const Periodic_fields& z_a, const Interpolation_options& options,
                                              std::size_t source_vertices, Transfer_statistics& st) {
  const auto t0 = std::chrono::steady_clock::now();
  st = Transfer_statistics();
  st.source_vertices = source_vertices;
  const double lambda_0 = options.smoothness_weight;
  if(!(lambda_0 > 0) || !std::isfinite(lambda_0)) {
    std::ostringstream s;
    s << "the smoothness weight must be positive and finite (got " << lambda_0 << ")";
    throw Invalid_input(s.str());
  }
  if(samples.empty()) throw Invalid_input("the map has no samples (every source vertex is unmapped): nothing to transfer");
  if(!z_a.allFinite()) throw Invalid_input("the fields to transfer have non-finite values");
  const int n = target.num_vertices();
  const Eigen::Index columns = z_a.cols();
  st.target_vertices = static_cast<std::size_t>(n);
  st.samples = samples.size();

  // Which vertices some sample touches.
  std::vector<char> covered(n, 0);
  double input_square_sum = 0;
  for(const Fit_sample& s : samples) {
    for(int a = 0; a < 3; ++a)
      if(s.weights[a] != 0) covered[s.vertices[a]] = 1;
    input_square_sum += z_a.row(s.source).squaredNorm();
  }
  const int used = std::max(1, target.num_used_vertices());
  st.smoothness_energy = chosen_smoothness_energy(target, covered, options);
  // Smoothness term abar L M^{-1} L (or L), scaled by lambda S / n, plus the fit terms P^T P.
  Interpolation_operator op{target, cotangent_weights(target).weights, std::vector<double>(n), used,
                            st.smoothness_energy == Smoothness_energy::squared_laplacian};
  const std::vector<double> mass = lumped_mass(target);
  double mean_mass = 0;
  for(int v = 0; v < n; ++v) mean_mass += mass[v];
  mean_mass /= used;
  for(int v = 0; v < n; ++v) op.scaled_inverse_mass[v] = mass[v] > 0 ? mean_mass / mass[v] : 0.0;
  st.assembly_time_s = map_seconds_since(t0);
  const double lambda = cross_validated_smoothness(op, samples, z_a, lambda_0, options.smoothness_decades,
                                                   options.cross_validation_min_samples, st);
  st.smoothness_weight = lambda;

  // Sample weights omega_s (1 in the first round), applied as sqrt(omega_s) to both sides.
  std::vector<Fit_sample> weighted = samples;
  std::vector<double> root(samples.size(), 1.0);
  Eigen::MatrixXd x;
  for(int round = 0;; ++round) {
    x = solve_interpolation(op, weighted, root, z_a, lambda, st);
    if(round == options.robust_iterations) break;
    const auto t3 = std::chrono::steady_clock::now();
    phase_agreement_weights(samples, x, z_a, options.robust_floor, root);
    for(std::size_t k = 0; k < samples.size(); ++k)
      for(int a = 0; a < 3; ++a) weighted[k].weights[a] = root[k] * samples[k].weights[a];
    st.assembly_time_s += map_seconds_since(t3);
  }
  st.robust_iterations = options.robust_iterations;
  const auto t4 = std::chrono::steady_clock::now();
  Periodic_fields z(n, columns);
  for(int v = 0; v < n; ++v)
    for(Eigen::Index j = 0; j < columns; ++j) z(v, j) = std::complex<double>(x(v, j), x(v, columns + j));
  st.solve_time_s += map_seconds_since(t4);

  // Reliability: uncovered vertices, fit residuals, moduli.
  st.uncovered_target_vertices = 0;
  for(int v = 0; v < n; ++v)
    if(!target.is_isolated(v) && !covered[v]) ++st.uncovered_target_vertices;
  double residual = 0;
  for(const Fit_sample& s : samples)
    for(Eigen::Index j = 0; j < columns; ++j) {
      std::complex<double> value = 0;
      for(int a = 0; a < 3; ++a) value += s.weights[a] * z(s.vertices[a], j);
      residual += std::norm(value - z_a(s.source, j));
    }
  const double entries = static_cast<double>(samples.size()) * std::max<Eigen::Index>(1, columns);
  st.fit_rms = std::sqrt(residual / entries);
  const double input_rms = std::sqrt(input_square_sum / entries);
  modulus_statistics(target, z, options.weak_modulus * input_rms, st);
  return z;
}

inline void check_field_rows(const Periodic_fields& z, std::size_t source_vertices, const char* what) {
  if(static_cast<std::size_t>(z.rows()) != source_vertices) {
    std::ostringstream s;
    s << what << ": the fields have " << z.rows() << " rows, expected one per source vertex (" << source_vertices << ")";
    throw Invalid_input(s.str());
  }
}

template <class TargetGraph, class NamedParameters>
std::shared_ptr<const Indexed_mesh> indexed_target(const TargetGraph& b, const NamedParameters& np) {
  auto m = std::make_shared<Indexed_mesh>(Indexed_face_graph<TargetGraph>(b, true, np).mesh());
  return m;
}

template <class NamedParameters>
Interpolation_options interpolation_options(const NamedParameters& np) {
  Interpolation_options o;
  o.smoothness_weight = parameter_or(np, internal_np::smoothness_weight, o.smoothness_weight);
  o.smoothness_energy = parameter_or(np, internal_np::smoothness_energy, o.smoothness_energy);
  return o;
}

/// The halfedge from -> to of `m` with a face on its left, or null.
inline int face_halfedge_of(const Indexed_mesh& m, int from, int to) {
  if(from < 0 || to < 0 || from >= m.num_vertices() || to >= m.num_vertices()) return Indexed_mesh::null;
  const int h = m.find_halfedge(from, to);
  return h != Indexed_mesh::null && !m.is_boundary(h) ? h : Indexed_mesh::null;
}

/// Tolerance on barycentric weights: .vtpm files print six significant digits, so weights of
/// points on an edge can sum to 1 + 1e-6.
constexpr double barycentric_tolerance = 1e-5;

/// Why a barycentric point is not valid on `m`, or an empty string.
inline std::string barycentric_point_problem(const Indexed_mesh& m, const Barycentric_point& p) {
  std::ostringstream s;
  if(!p.is_mapped()) {
    if(p.to != -1 || p.alpha != 0 || p.beta != 0)
      s << "unmapped entries must be (-1, -1, 0, 0), found (" << p.from << ", " << p.to << ", " << p.alpha << ", "
        << p.beta << ")";
    return s.str();
  }
  if(p.from >= m.num_vertices() || p.to < 0 || p.to >= m.num_vertices()) {
    s << "halfedge " << vertex_pair(p.from, p.to) << " refers to a vertex out of range (the target mesh has "
      << m.num_vertices() << " vertices)";
    return s.str();
  }
  const int h = m.find_halfedge(p.from, p.to);
  if(h == Indexed_mesh::null) {
    s << "halfedge " << vertex_pair(p.from, p.to) << " is not in the target mesh";
    return s.str();
  }
  if(m.is_boundary(h)) {
    s << "halfedge " << vertex_pair(p.from, p.to) << " is on the boundary of the target mesh (no face to its left)";
    return s.str();
  }
  if(!std::isfinite(p.alpha) || !std::isfinite(p.beta)) {
    s << "barycentric weights (" << p.alpha << ", " << p.beta << ") are not finite";
    return s.str();
  }
  const double t = barycentric_tolerance;
  if(p.alpha < -t || p.beta < -t || p.alpha + p.beta > 1 + t) {
    s << "barycentric weights (" << p.alpha << ", " << p.beta
      << ") out of range (need alpha >= 0, beta >= 0, alpha + beta <= 1)";
    return s.str();
  }
  return s.str();
}

/// Converts barycentric coordinates (wa, wb, wc) on triangle f = (a, b, c) of `m` into the
/// .vtpm convention, along the halfedge a -> b of the face.
inline Barycentric_point point_in_face(const Indexed_mesh& m, int f, const std::array<double, 3>& w) {
  const int h = m.face_halfedge[f];
  Barycentric_point p;
  p.from = m.source(h);
  p.to = m.target(h);
  p.alpha = w[1];
  p.beta = w[2];
  return p;
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// A sampled map from A to B (5.1.1): every source vertex is sent to a barycentric point on a
/// triangle of B, or is unmapped. Dense maps, partial maps (`dog_on_elephant.vtpm` leaves 3033
/// of 11482 vertices unmapped) and vertex-to-vertex maps (`from_vertex_map()`) are all of this
/// kind. Fields are transferred by harmonic least-squares interpolation on B (5.4.5).
/// Model of `SurfaceMap`.
class Vertex_to_point_map {
public:
  /// Builds the map from points given in the convention of `Barycentric_point`, one per vertex
  /// of the source mesh `a`, on the target mesh `b` (fan-triangulated if it has polygons).
  /// Throws `Invalid_input` naming the first source vertex whose point is invalid.
  /// \param a the source mesh (only its vertex count is used)
  /// \param b the target mesh
  /// \param points one per vertex of `a`
  /// \param np optional named parameters among those below
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{smoothness_weight}
  ///     \cgalParamDescription{the weight lambda of the smoothness term of the interpolation (5.4.5)}
  ///     \cgalParamType{`double`}
  ///     \cgalParamDefault{1e-3}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{smoothness_energy}
  ///     \cgalParamDescription{the smoothness term of the interpolation}
  ///     \cgalParamType{`Smoothness_energy`}
  ///     \cgalParamDefault{`Smoothness_energy::automatic`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{the positions of the vertices of `b`}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TargetGraph>::vertex_descriptor` as key type and a point type with `x()`, `y()`, `z()` as value type}
  ///     \cgalParamDefault{`boost::get(CGAL::vertex_point, b)`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_index_map}
  ///     \cgalParamDescription{the index in [0, `num_vertices(b)`) of each vertex of `b`, which vertex ids in inputs and results refer to}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TargetGraph>::vertex_descriptor` as key type and `std::size_t` as value type}
  ///     \cgalParamDefault{an initialized vertex index map (the order of `vertices(b)`)}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  /// \tparam SourceGraph a model of `FaceListGraph`
  /// \tparam TargetGraph a model of `FaceListGraph`
  /// \tparam NamedParameters a sequence of named parameters
  template <class SourceGraph, class TargetGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
  Vertex_to_point_map(const SourceGraph& a, const TargetGraph& b, std::vector<Barycentric_point> points,
                      const NamedParameters& np = parameters::default_values())
      : Vertex_to_point_map(static_cast<std::size_t>(num_vertices(a)), internal::indexed_target(b, np), std::move(points),
                            internal::interpolation_options(np)) {}

  /// Builds the map on the package's indexed mesh of the target (shared, not copied).
  /// \param source_vertices the number of vertices of A
  /// \param target the indexed target mesh, triangulated; must not be null
  /// \param points one per source vertex
  /// \param options the interpolation options used by `transfer()`
  /// \pre `points.size() == source_vertices`, every mapped point on a face of `target`
  /// (otherwise `Invalid_input` names the first bad source vertex). Complexity: O(|V_A|).
  Vertex_to_point_map(std::size_t source_vertices, std::shared_ptr<const internal::Indexed_mesh> target,
                      std::vector<Barycentric_point> points, const Interpolation_options& options = Interpolation_options())
      : source_vertices_(source_vertices), target_(std::move(target)), points_(std::move(points)), options_(options) {
    if(!target_) throw Invalid_input("vertex-to-point map: no target mesh");
    internal::require_triangles(*target_, "vertex-to-point map");
    if(points_.size() != source_vertices_) {
      std::ostringstream s;
      s << "vertex-to-point map: " << points_.size() << " points given, expected one per source vertex ("
        << source_vertices_ << ")";
      throw Invalid_input(s.str());
    }
    for(std::size_t v = 0; v < points_.size(); ++v) {
      const std::string problem = internal::barycentric_point_problem(*target_, points_[v]);
      if(!problem.empty()) {
        std::ostringstream s;
        s << "vertex-to-point map: source vertex " << v << ": " << problem;
        throw Invalid_input(s.str());
      }
      mapped_ += points_[v].is_mapped();
    }
  }

  /// A vertex-to-vertex map: source vertex v goes to target vertex `image[v]`, or nowhere when
  /// `image[v] == -1`. Throws `Invalid_input` for indices out of range or isolated.
  /// \tparam SourceGraph a model of `FaceListGraph`
  /// \tparam TargetGraph a model of `FaceListGraph`
  /// \tparam NamedParameters a sequence of named parameters
  /// \param a the source mesh (only its vertex count is used)
  /// \param b the target mesh
  /// \param image one target vertex index (or -1) per vertex of `a`
  /// \param np optional named parameters, as for the constructor of this class
  /// \return a map whose points are the target vertices themselves (weight 1 on `to`)
  /// \pre `image.size() == num_vertices(a)`, or `Invalid_input` is thrown when building the map.
  /// Complexity: O(|V_A| + |V_B|).
  template <class SourceGraph, class TargetGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
  static Vertex_to_point_map from_vertex_map(const SourceGraph& a, const TargetGraph& b, const std::vector<int>& image,
                                             const NamedParameters& np = parameters::default_values()) {
    return from_vertex_map(static_cast<std::size_t>(num_vertices(a)), internal::indexed_target(b, np), image,
                           internal::interpolation_options(np));
  }

  /// A vertex-to-vertex map on the package's indexed mesh of the target.
  /// \param source_vertices the number of vertices of A
  /// \param target the indexed target mesh, triangulated; must not be null
  /// \param image one target vertex index (or -1) per source vertex
  /// \param options the interpolation options used by `transfer()`
  /// \return the vertex-to-point map with the points on the target vertices
  static Vertex_to_point_map from_vertex_map(std::size_t source_vertices, std::shared_ptr<const internal::Indexed_mesh> target,
                                             const std::vector<int>& image,
                                             const Interpolation_options& options = Interpolation_options()) {
    if(!target) throw Invalid_input("vertex-to-vertex map: no target mesh");
    std::vector<Barycentric_point> points(image.size());
    for(std::size_t v = 0; v < image.size(); ++v) {
      const int w = image[v];
      if(w == -1) continue;
      if(w < 0 || w >= target->num_vertices() || target->is_isolated(w)) {
        std::ostringstream s;
        s << "vertex-to-vertex map: source vertex " << v << " is sent to " << w
          << (w >= 0 && w < target->num_vertices() ? ", an isolated vertex of the target mesh"
                                                   : ", which is not a vertex of the target mesh");
        throw Invalid_input(s.str());
      }
      // The halfedge entering w opposite to its outgoing halfedge always has a face on its
      // left (the outgoing one is the boundary halfedge at boundary vertices).
      const int h = internal::Indexed_mesh::opposite(target->out_halfedge[w]);
      points[v] = Barycentric_point{target->source(h), w, 1.0, 0.0};
    }
    return Vertex_to_point_map(source_vertices, std::move(target), std::move(points), options);
  }

  /// Number of vertices of A (see `SurfaceMap`).
  /// \return the number of vertices of A
  std::size_t number_of_source_vertices() const { return source_vertices_; }
  /// Number of vertices of B (see `SurfaceMap`).
  /// \return the number of vertices of B
  std::size_t number_of_target_vertices() const { return static_cast<std::size_t>(target_->num_vertices()); }
  /// Source vertices with a point on B.
  /// \return the number of mapped source vertices
  std::size_t number_of_mapped_vertices() const { return mapped_; }
  /// Whether every source vertex is mapped (the inference then uses the Dirichlet energy, 5.4.5).
  /// \return `number_of_mapped_vertices() == number_of_source_vertices()`
  bool is_dense() const { return mapped_ == source_vertices_; }
  /// A one-line description with the vertex counts (see `SurfaceMap`).
  /// \return the description
  std::string description() const {
    std::ostringstream s;
    s << "vertex-to-point map (" << source_vertices_ << " -> " << number_of_target_vertices() << " vertices, " << mapped_
      << " mapped)";
    return s.str();
  }

  /// The point of every source vertex.
  /// \return one point per source vertex
  const std::vector<Barycentric_point>& points() const { return points_; }
  /// The point of source vertex `v`.
  /// \param v a source vertex index
  /// \pre `v < number_of_source_vertices()`
  /// \return the point of `v` (not mapped if `!point(v).is_mapped()`)
  const Barycentric_point& point(std::size_t v) const { return points_[v]; }
  /// The triangle (from, to, third vertex) of the point of mapped source vertex v.
  /// \param v a mapped source vertex
  /// \return the target vertex indices (from, to, third)
  /// \pre `point(v).is_mapped()`
  std::array<int, 3> triangle(std::size_t v) const {
    const Barycentric_point& p = points_[v];
    const int h = target_->find_halfedge(p.from, p.to);
    return {p.from, p.to, target_->target(target_->next(h))};
  }
  /// The weights on `triangle(v)`: (1 - alpha - beta, alpha, beta).
  /// \param v a mapped source vertex
  /// \return the barycentric weights on `triangle(v)`
  std::array<double, 3> weights(std::size_t v) const {
    const Barycentric_point& p = points_[v];
    return {1.0 - p.alpha - p.beta, p.alpha, p.beta};
  }
  /// The position on B of the point of mapped source vertex v.
  /// \param v a mapped source vertex
  /// \return the point of `v` in the coordinates of B
  /// \pre `point(v).is_mapped()`
  std::array<double, 3> position(std::size_t v) const {
    const std::array<int, 3> t = triangle(v);
    const std::array<double, 3> w = weights(v);
    std::array<double, 3> x{0, 0, 0};
    for(int k = 0; k < 3; ++k)
      for(int c = 0; c < 3; ++c) x[c] += w[k] * target_->points[t[k]][c];
    return x;
  }

  /// The package's indexed mesh of B (fan-triangulated).
  /// \return the indexed mesh of B
  const internal::Indexed_mesh& target_mesh() const { return *target_; }
  /// The indexed mesh of B, shared with the maps built from it.
  /// \return a shared pointer to the indexed mesh of B
  std::shared_ptr<const internal::Indexed_mesh> shared_target_mesh() const { return target_; }
  /// The options of the interpolation used by `transfer()`.
  /// \return the current options
  const Interpolation_options& options() const { return options_; }
  /// Replaces the options of the interpolation used by `transfer()`.
  /// \param options the new options
  void set_options(const Interpolation_options& options) { options_ = options; }

  /// Transfers vertex fields from A to B (5.4.5): each mapped source vertex v gives the fit
  /// term |sum_k w_k z~(t_k) - z(v)|^2 on its triangle t of B; with the smoothness term
  /// described at `internal::harmonic_interpolation()` (weight `options().smoothness_weight`),
  /// the least-squares solution z~ is smooth everywhere on B, also where no sample lands.
  /// The result is not normalized: small |z~| flags unreliable phases (`Transfer_statistics`).
  /// \param z_on_a one row per source vertex, one column per field.
  /// \param stats filled with the sample counts, the moduli of the result and the timings.
  /// \return one row per target vertex. Complexity: one sparse Cholesky factorization of a
  /// |V_B| x |V_B| matrix with the sparsity of the 2-ring, and one solve for all columns.
  Periodic_fields transfer(const Periodic_fields& z_on_a, Transfer_statistics& stats) const {
    internal::check_field_rows(z_on_a, source_vertices_, "vertex-to-point map");
    std::vector<internal::Fit_sample> samples;
    samples.reserve(mapped_);
    for(std::size_t v = 0; v < points_.size(); ++v)
      if(points_[v].is_mapped()) samples.push_back({triangle(v), weights(v), static_cast<int>(v)});
    return internal::harmonic_interpolation(*target_, samples, z_on_a, options_, source_vertices_, stats);
  }
  /// `transfer()` without statistics (see `SurfaceMap`).
  /// \param z_on_a one row per source vertex, one column per field
  /// \return one row per target vertex
  Periodic_fields transfer(const Periodic_fields& z_on_a) const {
    Transfer_statistics stats;
    return transfer(z_on_a, stats);
  }

private:
  std::size_t source_vertices_ = 0;
  std::shared_ptr<const internal::Indexed_mesh> target_;
  std::vector<Barycentric_point> points_;
  Interpolation_options options_;
  std::size_t mapped_ = 0;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// A sparse map given by landmark pairs: source vertex `source_landmarks()[i]` corresponds to
/// target vertex `target_landmarks()[i]` (5.1.1, Fig. 5.9). Fields are transferred by the
/// harmonic least-squares interpolation of 5.4.5 with one fit term per pair.
/// Model of `SurfaceMap`.
class Landmark_map {
public:
  /// Fewest landmark pairs accepted.
  static constexpr std::size_t minimum_landmarks = 3;

  /// Throws `Invalid_input` if the lists differ in length, have fewer than
  /// `minimum_landmarks` entries, repeat a vertex, or name a vertex out of range or isolated.
  /// \param a the source mesh
  /// \param b the target mesh
  /// \param source_landmarks vertex ids of `a`
  /// \param target_landmarks vertex ids of `b`, the i-th the partner of the i-th source landmark
  /// \param np optional named parameters among those below
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{smoothness_weight}
  ///     \cgalParamDescription{the weight lambda of the smoothness term of the interpolation (5.4.5)}
  ///     \cgalParamType{`double`}
  ///     \cgalParamDefault{1e-3}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{smoothness_energy}
  ///     \cgalParamDescription{the smoothness term of the interpolation}
  ///     \cgalParamType{`Smoothness_energy`}
  ///     \cgalParamDefault{`Smoothness_energy::automatic`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{the positions of the vertices of `b` (the same map is applied to `a`)}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TargetGraph>::vertex_descriptor` as key type and a point type with `x()`, `y()`, `z()` as value type}
  ///     \cgalParamDefault{`boost::get(CGAL::vertex_point, b)`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_index_map}
  ///     \cgalParamDescription{the index in [0, `num_vertices(b)`) of each vertex of `b`, which vertex ids in inputs and results refer to; the same map is applied to `a`}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TargetGraph>::vertex_descriptor` as key type and `std::size_t` as value type}
  ///     \cgalParamDefault{an initialized vertex index map (the order of `vertices(b)`)}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  /// \tparam SourceGraph a model of `FaceListGraph`
  /// \tparam TargetGraph a model of `FaceListGraph`
  /// \tparam NamedParameters a sequence of named parameters
  template <class SourceGraph, class TargetGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
  Landmark_map(const SourceGraph& a, const TargetGraph& b, std::vector<int> source_landmarks,
               std::vector<int> target_landmarks, const NamedParameters& np = parameters::default_values())
      : Landmark_map(internal::Indexed_face_graph<SourceGraph>(a, false, np).mesh(), internal::indexed_target(b, np),
                     std::move(source_landmarks), std::move(target_landmarks), internal::interpolation_options(np)) {}

  /// Builds the map from the package's indexed meshes (the source one is only used for checks).
  /// \param source the indexed source mesh (checks the source ids)
  /// \param target the indexed target mesh, triangulated; must not be null
  /// \param source_landmarks vertex ids of the source
  /// \param target_landmarks vertex ids of the target, the i-th the partner of the i-th source landmark
  /// \param options the interpolation options used by `transfer()`
  Landmark_map(const internal::Indexed_mesh& source, std::shared_ptr<const internal::Indexed_mesh> target,
               std::vector<int> source_landmarks, std::vector<int> target_landmarks,
               const Interpolation_options& options = Interpolation_options())
      : source_vertices_(static_cast<std::size_t>(source.num_vertices())), target_(std::move(target)),
        source_(std::move(source_landmarks)), target_ids_(std::move(target_landmarks)), options_(options) {
    if(!target_) throw Invalid_input("landmark map: no target mesh");
    internal::require_triangles(*target_, "landmark map");
    if(source_.size() != target_ids_.size()) {
      std::ostringstream s;
      s << "landmark map: " << source_.size() << " source landmarks but " << target_ids_.size() << " target landmarks";
      throw Invalid_input(s.str());
    }
    if(source_.size() < minimum_landmarks) {
      std::ostringstream s;
      s << "landmark map: " << source_.size() << " landmark pairs, at least " << minimum_landmarks << " are needed";
      throw Invalid_input(s.str());
    }
    check_ids(source_, source, "source");
    check_ids(target_ids_, *target_, "target");
  }

  /// Number of vertices of A (see `SurfaceMap`).
  /// \return the number of vertices of A
  std::size_t number_of_source_vertices() const { return source_vertices_; }
  /// Number of vertices of B (see `SurfaceMap`).
  /// \return the number of vertices of B
  std::size_t number_of_target_vertices() const { return static_cast<std::size_t>(target_->num_vertices()); }
  /// Number of landmark pairs.
  /// \return the number of pairs
  std::size_t number_of_landmarks() const { return source_.size(); }
  /// A one-line description with the vertex and pair counts (see `SurfaceMap`).
  /// \return the description
  std::string description() const {
    std::ostringstream s;
    s << "landmark map (" << source_vertices_ << " -> " << number_of_target_vertices() << " vertices, " << source_.size()
      << " pairs)";
    return s.str();
  }
  /// Vertex indices of the landmarks on A.
  /// \return the source vertex ids
  const std::vector<int>& source_landmarks() const { return source_; }
  /// Vertex indices of the landmarks on B, in the order of `source_landmarks()`.
  /// \return the target vertex ids
  const std::vector<int>& target_landmarks() const { return target_ids_; }
  /// The package's indexed mesh of B (fan-triangulated).
  /// \return the indexed mesh of B
  const internal::Indexed_mesh& target_mesh() const { return *target_; }
  /// The options of the interpolation used by `transfer()`.
  /// \return the current options
  const Interpolation_options& options() const { return options_; }
  /// Replaces the options of the interpolation used by `transfer()`.
  /// \param options the new options
  void set_options(const Interpolation_options& options) { options_ = options; }

  /// Transfers vertex fields from A to B by harmonic least-squares interpolation of the
  /// landmark values (5.4.5); see `Vertex_to_point_map::transfer()`.
  /// \param z_on_a one row per source vertex, one column per field
  /// \param stats filled with the sample counts, the moduli of the result and the timings
  /// \return one row per target vertex.
  /// Complexity: one sparse Cholesky factorization of a |V_B| x |V_B| matrix and one solve for
  /// all columns, as for `Vertex_to_point_map::transfer()`.
  Periodic_fields transfer(const Periodic_fields& z_on_a, Transfer_statistics& stats) const {
    internal::check_field_rows(z_on_a, source_vertices_, "landmark map");
    std::vector<internal::Fit_sample> samples;
    for(std::size_t i = 0; i < source_.size(); ++i)
      samples.push_back({{target_ids_[i], target_ids_[i], target_ids_[i]}, {1.0, 0.0, 0.0}, source_[i]});
    return internal::harmonic_interpolation(*target_, samples, z_on_a, options_, source_vertices_, stats);
  }
  /// `transfer()` without statistics (see `SurfaceMap`).
  /// \param z_on_a one row per source vertex, one column per field
  /// \return one row per target vertex
  Periodic_fields transfer(const Periodic_fields& z_on_a) const {
    Transfer_statistics stats;
    return transfer(z_on_a, stats);
  }

private:
  static void check_ids(const std::vector<int>& ids, const internal::Indexed_mesh& m, const char* side) {
    std::vector<int> first(m.num_vertices(), -1);
    for(std::size_t i = 0; i < ids.size(); ++i) {
      const int v = ids[i];
      std::ostringstream s;
      if(v < 0 || v >= m.num_vertices()) {
        s << "landmark map: " << side << " landmark " << i << " is vertex " << v << ", out of range (the " << side
          << " mesh has " << m.num_vertices() << " vertices)";
        throw Invalid_input(s.str());
      }
      if(m.is_isolated(v)) {
        s << "landmark map: " << side << " landmark " << i << " is vertex " << v << ", an isolated vertex";
        throw Invalid_input(s.str());
      }
      if(first[v] >= 0) {
        s << "landmark map: " << side << " landmarks " << first[v] << " and " << i << " are both vertex " << v
          << " (duplicate landmark)";
        throw Invalid_input(s.str());
      }
      first[v] = static_cast<int>(i);
    }
  }

  std::size_t source_vertices_ = 0;
  std::shared_ptr<const internal::Indexed_mesh> target_;
  std::vector<int> source_, target_ids_;
  Interpolation_options options_;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// A functional map (5.1.1, [OBS+12]): functions on A are expanded in a basis Phi_A
/// (|V_A| x k_A, for example Laplacian eigenfunctions), their coefficients are mapped by
/// C (k_B x k_A), and the result is synthesized with Phi_B (|V_B| x k_B):
/// f_B = Phi_B C pinv(Phi_A) f_A (as in the reference implementation). The pseudo-inverse is
/// the least-squares projection: with a mass vector M_A it minimizes the M_A-norm of the
/// residual (coefficients (Phi_A^T M_A Phi_A)^{-1} Phi_A^T M_A f_A), otherwise the Euclidean
/// one (column-pivoting QR of Phi_A). Both are computed once, in the constructor.
/// Model of `SurfaceMap`.
class Functional_map {
public:
  /// Throws `Invalid_input` when the sizes do not match, values are not finite, the mass is
  /// not positive, or Phi_A does not have full column rank.
  /// \param c the coefficient map C, k_B x k_A
  /// \param phi_a the basis Phi_A of A, |V_A| x k_A
  /// \param phi_b the basis Phi_B of B, |V_B| x k_B
  /// \param mass_a the (lumped) vertex masses of A, or empty for the Euclidean projection
  /// \pre `c.rows() == phi_b.cols()`, `c.cols() == phi_a.cols()`, `phi_a.rows() >= phi_a.cols()`.
  /// Complexity: one factorization of a k_A x k_A Gram matrix (O(|V_A| k_A^2)), or a QR of Phi_A.
  Functional_map(Eigen::MatrixXd c, Eigen::MatrixXd phi_a, Eigen::MatrixXd phi_b,
                 Eigen::VectorXd mass_a = Eigen::VectorXd())
      : c_(std::move(c)), phi_a_(std::move(phi_a)), phi_b_(std::move(phi_b)), mass_a_(std::move(mass_a)) {
    std::ostringstream s;
    if(c_.cols() != phi_a_.cols() || c_.rows() != phi_b_.cols())
      s << "functional map: C is " << c_.rows() << " x " << c_.cols() << ", expected " << phi_b_.cols() << " x "
        << phi_a_.cols() << " (columns of Phi_B x columns of Phi_A)";
    else if(phi_a_.cols() == 0)
      s << "functional map: the bases are empty";
    else if(phi_a_.rows() < phi_a_.cols())
      s << "functional map: Phi_A has " << phi_a_.rows() << " rows, fewer than its " << phi_a_.cols() << " columns";
    else if(!c_.allFinite() || !phi_a_.allFinite() || !phi_b_.allFinite())
      s << "functional map: C, Phi_A or Phi_B has non-finite entries";
    else if(mass_a_.size() != 0 && mass_a_.size() != phi_a_.rows())
      s << "functional map: the mass vector has " << mass_a_.size() << " entries, expected " << phi_a_.rows();
    else if(mass_a_.size() != 0 && !(mass_a_.minCoeff() > 0 && mass_a_.allFinite()))
      s << "functional map: the mass vector must be positive and finite";
    if(!s.str().empty()) throw Invalid_input(s.str());
    if(mass_a_.size() != 0) {
      gram_.compute(phi_a_.transpose() * mass_a_.asDiagonal() * phi_a_);
      if(gram_.info() != Eigen::Success || !(gram_.vectorD().minCoeff() > 1e-12 * gram_.vectorD().maxCoeff()))
        throw Invalid_input("functional map: Phi_A does not have full rank in the mass inner product");
    } else {
      qr_.compute(phi_a_);
      if(qr_.rank() < phi_a_.cols()) {
        std::ostringstream r;
        r << "functional map: Phi_A has rank " << qr_.rank() << ", less than its " << phi_a_.cols() << " columns";
        throw Invalid_input(r.str());
      }
    }
  }

  /// Number of vertices of A: the rows of Phi_A (see `SurfaceMap`).
  /// \return the number of vertices of A
  std::size_t number_of_source_vertices() const { return static_cast<std::size_t>(phi_a_.rows()); }
  /// Number of vertices of B: the rows of Phi_B (see `SurfaceMap`).
  /// \return the number of vertices of B
  std::size_t number_of_target_vertices() const { return static_cast<std::size_t>(phi_b_.rows()); }
  /// A one-line description with the sizes and the kind of projection (see `SurfaceMap`).
  /// \return the description
  std::string description() const {
    std::ostringstream s;
    s << "functional map (" << phi_a_.rows() << " -> " << phi_b_.rows() << " vertices, C " << c_.rows() << " x "
      << c_.cols() << (mass_a_.size() ? ", mass-weighted projection" : ", least-squares projection") << ")";
    return s.str();
  }
  /// The coefficient map C (k_B x k_A).
  /// \return C
  const Eigen::MatrixXd& matrix() const { return c_; }
  /// The basis Phi_A of A (|V_A| x k_A).
  /// \return Phi_A
  const Eigen::MatrixXd& source_basis() const { return phi_a_; }
  /// The basis Phi_B of B (|V_B| x k_B).
  /// \return Phi_B
  const Eigen::MatrixXd& target_basis() const { return phi_b_; }

  /// Coefficients pinv(Phi_A) f of real fields on A (one column per field).
  /// \param f_on_a real fields on A, |V_A| rows
  /// \return the k_A x (columns of `f_on_a`) coefficients. Complexity: O(|V_A| k_A) per column.
  Eigen::MatrixXd coefficients(const Eigen::MatrixXd& f_on_a) const {
    if(mass_a_.size() != 0) return gram_.solve(phi_a_.transpose() * (mass_a_.asDiagonal() * f_on_a));
    return qr_.solve(f_on_a);
  }

  /// f_B = Phi_B C pinv(Phi_A) f_A, for the real and imaginary parts of every column.
  /// \param z_on_a one row per source vertex, one column per field
  /// \param stats filled with the moduli of the result and the time of the projection
  /// \return one row per target vertex. Throws `Invalid_input` for a wrong row count or
  /// non-finite values. Complexity: O((|V_A| + |V_B|) (k_A + k_B)) per column.
  Periodic_fields transfer(const Periodic_fields& z_on_a, Transfer_statistics& stats) const {
    internal::check_field_rows(z_on_a, number_of_source_vertices(), "functional map");
    if(!z_on_a.allFinite()) throw Invalid_input("functional map: the fields to transfer have non-finite values");
    stats = Transfer_statistics();
    stats.source_vertices = number_of_source_vertices();
    stats.target_vertices = number_of_target_vertices();
    const auto t0 = std::chrono::steady_clock::now();
    const Eigen::Index m = z_on_a.cols();
    Eigen::MatrixXd parts(z_on_a.rows(), 2 * m);
    parts.leftCols(m) = z_on_a.real();
    parts.rightCols(m) = z_on_a.imag();
    const Eigen::MatrixXd x = phi_b_ * (c_ * coefficients(parts));
    Periodic_fields z(x.rows(), m);
    z.real() = x.leftCols(m);
    z.imag() = x.rightCols(m);
    stats.solve_time_s = internal::map_seconds_since(t0);
    // Every target vertex is "used" here; the indexed mesh is not needed for the statistics.
    double square_sum = z_on_a.squaredNorm() / std::max<double>(1.0, static_cast<double>(z_on_a.size()));
    const double threshold = weak_modulus_ * std::sqrt(square_sum);
    stats.weak_threshold = threshold;
    stats.min_modulus = z.size() ? z.cwiseAbs().minCoeff() : 0;
    stats.max_modulus = z.size() ? z.cwiseAbs().maxCoeff() : 0;
    stats.mean_modulus = z.size() ? z.cwiseAbs().mean() : 0;
    for(Eigen::Index v = 0; v < z.rows(); ++v)
      if(m > 0 && !(z.row(v).cwiseAbs().minCoeff() >= threshold)) ++stats.weak_vertices;
    return z;
  }
  /// `transfer()` without statistics (see `SurfaceMap`).
  /// \param z_on_a one row per source vertex, one column per field
  /// \return one row per target vertex
  Periodic_fields transfer(const Periodic_fields& z_on_a) const {
    Transfer_statistics stats;
    return transfer(z_on_a, stats);
  }

  /// Threshold (relative to the RMS modulus of the input) below which values count as weak.
  /// \param w the relative threshold (default 0.1, as `Interpolation_options::weak_modulus`)
  void set_weak_modulus(double w) { weak_modulus_ = w; }

private:
  Eigen::MatrixXd c_, phi_a_, phi_b_;
  Eigen::VectorXd mass_a_;
  Eigen::LDLT<Eigen::MatrixXd> gram_;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_;
  double weak_modulus_ = Interpolation_options().weak_modulus;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Eigenpairs of the generalized problem L phi = mu M phi (cotangent Laplacian L, lumped mass
/// M), for the k smallest mu, ascending. Eigenvectors are M-orthonormal. Their signs are
/// normalized (the entry of largest magnitude is positive) but they, and the order within
/// (near-)repeated eigenvalues, differ from other implementations: a matrix C computed against
/// another program's eigenbases (such as the reference `komainu_fmap.mat`, whose eigenbasis
/// files are not available) cannot be used with these bases.
struct Laplacian_eigenbasis {
  Eigen::VectorXd eigenvalues;  ///< k values mu, ascending (the first is 0 up to rounding)
  Eigen::MatrixXd eigenvectors; ///< |V| x k, M-orthonormal
  Eigen::VectorXd mass;         ///< lumped vertex areas (the diagonal of M)
  int iterations = 0;           ///< Lanczos restarts used by the eigensolver
};

#if defined(CGAL_SURFACE_MAP_TOPOLOGY_HAS_SPECTRA) || defined(DOXYGEN_RUNNING)
namespace internal {

// y = (L - sigma M)^{-1} x for Spectra's shift-and-invert mode, with a sparse Cholesky
// factorization (L - sigma M is positive definite for sigma < 0) instead of Spectra's default
// sparse LU.
class Laplacian_shift_invert {
public:
  using Scalar = double;
  Laplacian_shift_invert(const Eigen::SparseMatrix<double>& L, const Eigen::SparseMatrix<double>& M) : L_(L), M_(M) {}
  Eigen::Index rows() const { return L_.rows(); }
  Eigen::Index cols() const { return L_.cols(); }
  void set_shift(double sigma) {
    solver_.compute(L_ - sigma * M_);
    if(solver_.info() != Eigen::Success) throw Numerical_error("factorization of L - sigma M failed");
  }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, L_.rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, L_.rows());
    y.noalias() = solver_.solve(x);
  }

private:
  const Eigen::SparseMatrix<double>& L_;
  const Eigen::SparseMatrix<double>& M_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
};

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Computes the k smallest eigenpairs of the cotangent Laplacian of the triangle mesh `m`
/// against its lumped mass matrix, with Spectra's generalized shift-and-invert Lanczos solver
/// (shift slightly below 0, so that L - sigma M is positive definite and the eigenvalues
/// nearest to the shift are the smallest). Only with Spectra (`CGAL_SURFACE_MAP_TOPOLOGY_HAS_SPECTRA`).
/// \pre `m` is a triangle mesh without isolated vertices; 1 <= k < |V|.
/// Complexity: one sparse LDLT factorization of L - sigma M, then Spectra's Lanczos iterations,
///   each a pair of sparse triangular solves with that factor; O(|V| k) memory for the basis.
inline Laplacian_eigenbasis laplacian_eigenbasis(const internal::Indexed_mesh& m, int k) {
  internal::require_triangles(m, "Laplacian eigenbasis");
  const int n = m.num_vertices();
  if(m.diagnostics.isolated_vertices > 0) {
    std::ostringstream s;
    s << "Laplacian eigenbasis: the mesh has " << m.diagnostics.isolated_vertices << " isolated vertices";
    throw Invalid_mesh(s.str());
  }
  if(k < 1 || k >= n) {
    std::ostringstream s;
    s << "Laplacian eigenbasis: " << k << " eigenpairs requested, need 1 <= k < " << n << " (the vertex count)";
    throw Invalid_input(s.str());
  }
  const internal::Cotangent_weights cot = internal::cotangent_weights(m);
  std::vector<int> identity(n);
  std::iota(identity.begin(), identity.end(), 0);
  const Eigen::SparseMatrix<double> L = internal::cotangent_laplacian(m, cot.weights, identity, n);
  const std::vector<double> mass = internal::lumped_mass(m);
  Eigen::SparseMatrix<double> M(n, n);
  {
    std::vector<Eigen::Triplet<double>> t;
    for(int v = 0; v < n; ++v) t.emplace_back(v, v, mass[v]);
    M.setFromTriplets(t.begin(), t.end());
  }
  // The shift scales like the eigenvalues (1 / area): a tiny fraction of trace(L) / trace(M).
  const double sigma = -1e-6 * L.diagonal().sum() / M.diagonal().sum();
  internal::Laplacian_shift_invert op(L, M);
  Spectra::SparseSymMatProd<double> bop(M);
  const Eigen::Index ncv = std::min<Eigen::Index>(n, std::max(2 * k + 1, k + 20));
  Spectra::SymGEigsShiftSolver<internal::Laplacian_shift_invert, Spectra::SparseSymMatProd<double>,
                               Spectra::GEigsMode::ShiftInvert>
      solver(op, bop, k, ncv, sigma);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10);
  if(solver.info() != Spectra::CompInfo::Successful)
    throw Numerical_error("Laplacian eigenbasis: the eigensolver did not converge");
  Eigen::VectorXd values = solver.eigenvalues();
  Eigen::MatrixXd vectors = solver.eigenvectors();
  std::vector<Eigen::Index> order(values.size());
  std::iota(order.begin(), order.end(), Eigen::Index(0));
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return values[a] < values[b]; });
  Laplacian_eigenbasis result;
  result.eigenvalues.resize(k);
  result.eigenvectors.resize(n, k);
  result.mass = Eigen::Map<const Eigen::VectorXd>(mass.data(), n);
  for(int j = 0; j < k; ++j) {
    Eigen::VectorXd x = vectors.col(order[j]);
    x /= std::sqrt(x.dot(result.mass.asDiagonal() * x)); // M-normalize
    Eigen::Index at = 0;
    x.cwiseAbs().maxCoeff(&at);
    if(x[at] < 0) x = -x;
    result.eigenvalues[j] = values[order[j]];
    result.eigenvectors.col(j) = x;
  }
  result.iterations = static_cast<int>(solver.num_iterations());
  return result;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// `laplacian_eigenbasis()` of any FaceGraph (fan-triangulated if it has polygons); vertex
/// order as in its vertex index map.
/// Complexity: that of the overload on the indexed mesh, plus O(|V| + |F|) to index `g`.
template <class FaceGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
Laplacian_eigenbasis laplacian_eigenbasis(const FaceGraph& g, int k, const NamedParameters& np = parameters::default_values()) {
  return laplacian_eigenbasis(internal::Indexed_face_graph<FaceGraph>(g, true, np).mesh(), k);
}
#endif

/// \ingroup PkgSurfaceMapTopologyRef
/// A similarity transformation x -> scale * rotation * x + translation.
struct Similarity_transformation {
  /// The rotation (a proper orthogonal matrix).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  /// The translation, applied after rotating and scaling.
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  /// The scale factor (1 for rigid motions).
  double scale = 1;
  /// Root mean square distance between the transformed points and their partners (0 if not fitted).
  double rms_error = 0;

  /// Applies the transformation.
  /// \param p a point
  /// \return `scale * rotation * p + translation`
  std::array<double, 3> operator()(const std::array<double, 3>& p) const {
    const Eigen::Vector3d x = scale * (rotation * Eigen::Vector3d(p[0], p[1], p[2])) + translation;
    return {x[0], x[1], x[2]};
  }
};

/// \ingroup PkgSurfaceMapTopologyRef
/// The rigid motion (with `allow_scaling`, the similarity) that best maps `from[i]` onto `to[i]`
/// in the least-squares sense (Umeyama 1991: SVD of the cross-covariance, with the reflection
/// removed). Throws `Invalid_input` for fewer than 3 pairs, mismatched counts or points that
/// are all collinear (the rotation is then not determined).
/// \param from the points to move
/// \param to their partners, `to[i]` the partner of `from[i]`
/// \param allow_scaling whether a uniform scale is fitted as well
/// \return the transformation, with its `rms_error`
/// \pre `from.size() == to.size() >= 3`, finite coordinates, `from` not collinear
/// (otherwise `Invalid_input` is thrown). Complexity: O(n) for n pairs.
inline Similarity_transformation rigid_alignment(const std::vector<std::array<double, 3>>& from,
                                                 const std::vector<std::array<double, 3>>& to,
                                                 bool allow_scaling = false) {
  if(from.size() != to.size()) {
    std::ostringstream s;
    s << "rigid alignment: " << from.size() << " source points but " << to.size() << " target points";
    throw Invalid_input(s.str());
  }
  if(from.size() < 3) {
    std::ostringstream s;
    s << "rigid alignment: " << from.size() << " point pairs, at least 3 are needed";
    throw Invalid_input(s.str());
  }
  const Eigen::Index n = static_cast<Eigen::Index>(from.size());
  Eigen::Matrix3Xd a(3, n), b(3, n);
  for(Eigen::Index i = 0; i < n; ++i) {
    a.col(i) = Eigen::Vector3d(from[i][0], from[i][1], from[i][2]);
    b.col(i) = Eigen::Vector3d(to[i][0], to[i][1], to[i][2]);
  }
  if(!a.allFinite() || !b.allFinite()) throw Invalid_input("rigid alignment: non-finite point coordinates");
  const Eigen::Vector3d ca = a.rowwise().mean(), cb = b.rowwise().mean();
  const Eigen::Matrix3Xd a0 = a.colwise() - ca, b0 = b.colwise() - cb;
  const Eigen::JacobiSVD<Eigen::Matrix3d> spread(a0 * a0.transpose());
  const Eigen::Vector3d sv = spread.singularValues();
  if(!(sv[1] > 1e-12 * sv[0]) || !(sv[0] > 0)) throw Invalid_input("rigid alignment: the source points are collinear");
  // Cross-covariance b0 a0^T = U S V^T; R = U D V^T with D = diag(1, 1, det(U V^T)).
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(b0 * a0.transpose(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Vector3d d(1, 1, (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1);
  Similarity_transformation t;
  t.rotation = svd.matrixU() * d.asDiagonal() * svd.matrixV().transpose();
  t.scale = allow_scaling ? svd.singularValues().dot(d) / a0.squaredNorm() : 1.0;
  t.translation = cb - t.scale * t.rotation * ca;
  t.rms_error = std::sqrt(((t.scale * t.rotation * a).colwise() + t.translation - b).squaredNorm() / n);
  return t;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// `rigid_alignment()` of landmark vertices of two meshes: source landmark i of `a` onto target
/// landmark i of `b`. Throws `Invalid_input` for out-of-range ids.
/// \tparam SourceGraph a model of `FaceListGraph`
/// \tparam TargetGraph a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of named parameters
/// \param a the source mesh
/// \param b the target mesh
/// \param source_landmarks vertex indices of `a`
/// \param target_landmarks vertex indices of `b`, the i-th the partner of the i-th source landmark
/// \param allow_scaling whether a uniform scale is fitted as well
/// \param np optional named parameters described below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of both meshes}
///     \cgalParamType{a model of `ReadablePropertyMap` with the vertex descriptor of the mesh as key type and a point type with `x()`, `y()`, `z()` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the vertex indices the landmark ids refer to}
///     \cgalParamType{a model of `ReadablePropertyMap` with the vertex descriptor of the mesh as key type and `std::size_t` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_index, g)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return the transformation, with its `rms_error`
/// \pre as for the other overload; ids in range
/// Complexity: O(|V_A| + |V_B|) for the indexed copies, plus O(n) for n pairs.
template <class SourceGraph, class TargetGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
Similarity_transformation rigid_alignment(const SourceGraph& a, const TargetGraph& b, const std::vector<int>& source_landmarks,
                                          const std::vector<int>& target_landmarks, bool allow_scaling = false,
                                          const NamedParameters& np = parameters::default_values()) {
  const internal::Indexed_face_graph<SourceGraph> ia(a, false, np);
  const internal::Indexed_face_graph<TargetGraph> ib(b, false, np);
  auto collect = [](const internal::Indexed_mesh& m, const std::vector<int>& ids, const char* side) {
    std::vector<std::array<double, 3>> p;
    for(int v : ids) {
      if(v < 0 || v >= m.num_vertices()) {
        std::ostringstream s;
        s << "rigid alignment: " << side << " landmark " << v << " out of range (the mesh has " << m.num_vertices()
          << " vertices)";
        throw Invalid_input(s.str());
      }
      p.push_back(m.points[v]);
    }
    return p;
  };
  return rigid_alignment(collect(ia.mesh(), source_landmarks, "source"), collect(ib.mesh(), target_landmarks, "target"),
                         allow_scaling);
}

namespace internal {

/// Barycentric coordinates of a point x (on or near the plane of triangle abc) by the normal
/// equations of x - a = v (b - a) + w (c - a), clamped to the triangle; a degenerate triangle
/// gives its nearest corner.
inline std::array<double, 3> barycentric_coordinates(const Point& x, const Point& a, const Point& b, const Point& c) {
  const Eigen::Vector3d pa(a[0], a[1], a[2]);
  const Eigen::Vector3d e0 = Eigen::Vector3d(b[0], b[1], b[2]) - pa, e1 = Eigen::Vector3d(c[0], c[1], c[2]) - pa;
  const Eigen::Vector3d e2 = Eigen::Vector3d(x[0], x[1], x[2]) - pa;
  const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1), d20 = e2.dot(e0), d21 = e2.dot(e1);
  const double det = d00 * d11 - d01 * d01;
  std::array<double, 3> w;
  if(!(det > 1e-14 * d00 * d11) || !std::isfinite(det)) {
    const Point* corners[3] = {&a, &b, &c};
    int best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for(int k = 0; k < 3; ++k) {
      const double d = (Eigen::Vector3d((*corners[k])[0], (*corners[k])[1], (*corners[k])[2]) - Eigen::Vector3d(x[0], x[1], x[2])).squaredNorm();
      if(d < best_d) best_d = d, best = k;
    }
    w = {0, 0, 0};
    w[best] = 1;
    return w;
  }
  const double v = (d11 * d20 - d01 * d21) / det, u = (d00 * d21 - d01 * d20) / det;
  w = {std::max(0.0, 1.0 - v - u), std::max(0.0, v), std::max(0.0, u)};
  const double sum = w[0] + w[1] + w[2];
  for(double& x_ : w) x_ /= sum;
  return w;
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// An extrinsic registration turned into a sampled map (5.1.1, 5.5.1, Fig. 5.7): every vertex
/// of A, moved by `alignment()` (identity by default; see `rigid_alignment()`), is projected
/// onto the closest point of B, found with CGAL's AABB tree over B's triangles. The result is
/// a dense `Vertex_to_point_map`, typically discontinuous and non-injective, which the
/// inference tolerates. Model of `SurfaceMap`.
class Closest_point_map : public Vertex_to_point_map {
public:
  /// \param a the source mesh, whose vertices are projected
  /// \param b the target mesh
  /// \param alignment applied to A's vertices before projecting.
  /// \param np optional named parameters among those below
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{smoothness_weight}
  ///     \cgalParamDescription{the weight lambda of the smoothness term of the interpolation (5.4.5)}
  ///     \cgalParamType{`double`}
  ///     \cgalParamDefault{1e-3}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{smoothness_energy}
  ///     \cgalParamDescription{the smoothness term of the interpolation}
  ///     \cgalParamType{`Smoothness_energy`}
  ///     \cgalParamDefault{`Smoothness_energy::automatic`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{the positions of the vertices of `b` (the same map is applied to `a`)}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TargetGraph>::vertex_descriptor` as key type and a point type with `x()`, `y()`, `z()` as value type}
  ///     \cgalParamDefault{`boost::get(CGAL::vertex_point, b)`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_index_map}
  ///     \cgalParamDescription{the index in [0, `num_vertices(b)`) of each vertex of `b`, which vertex ids in inputs and results refer to; the same map is applied to `a`}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TargetGraph>::vertex_descriptor` as key type and `std::size_t` as value type}
  ///     \cgalParamDefault{an initialized vertex index map (the order of `vertices(b)`)}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  /// \tparam SourceGraph a model of `FaceListGraph`
  /// \tparam TargetGraph a model of `FaceListGraph`
  /// \tparam NamedParameters a sequence of named parameters
  template <class SourceGraph, class TargetGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
  Closest_point_map(const SourceGraph& a, const TargetGraph& b,
                    const Similarity_transformation& alignment = Similarity_transformation(),
                    const NamedParameters& np = parameters::default_values())
      : Closest_point_map(internal::Indexed_face_graph<SourceGraph>(a, false, np).mesh(), internal::indexed_target(b, np),
                          alignment, internal::interpolation_options(np)) {}

  /// Projects the vertices of the indexed mesh `source` onto `target`.
  /// \param source the indexed source mesh
  /// \param target the indexed target mesh, triangulated; must not be null
  /// \param alignment applied to the source vertices before projecting
  /// \param options the interpolation options used by `transfer()`
  /// Complexity: O(|F_B| log |F_B|) to build the AABB tree, then about O(log |F_B|) per source
  ///   vertex.
  Closest_point_map(const internal::Indexed_mesh& source, std::shared_ptr<const internal::Indexed_mesh> target,
                    const Similarity_transformation& alignment = Similarity_transformation(),
                    const Interpolation_options& options = Interpolation_options())
      : Closest_point_map(project(source, target, alignment), target, alignment, options) {}

  /// The transformation applied to A's vertices before projecting.
  /// \return the alignment
  const Similarity_transformation& alignment() const { return alignment_; }
  /// Distance from every aligned source vertex to its closest point on B.
  /// \return one distance per source vertex
  const std::vector<double>& distances() const { return distances_; }
  /// Largest distance in `distances()` (0 if A has no vertex).
  /// \return the largest distance
  double max_distance() const { return distances_.empty() ? 0 : *std::max_element(distances_.begin(), distances_.end()); }
  /// Mean of `distances()` (0 if A has no vertex).
  /// \return the mean distance
  double mean_distance() const {
    return distances_.empty() ? 0 : std::accumulate(distances_.begin(), distances_.end(), 0.0) / distances_.size();
  }
  /// Seconds spent building the tree and projecting.
  /// \return the seconds
  double projection_time_s() const { return time_s_; }
  /// A one-line description with the vertex counts and the mean distance (see `SurfaceMap`).
  /// \return the description
  std::string description() const {
    std::ostringstream s;
    s << "closest-point map (" << number_of_source_vertices() << " -> " << number_of_target_vertices()
      << " vertices, mean distance " << mean_distance() << ")";
    return s.str();
  }

private:
  struct Projection {
    std::vector<Barycentric_point> points;
    std::vector<double> distances;
    double time_s = 0;
  };

  Closest_point_map(Projection p, std::shared_ptr<const internal::Indexed_mesh> target,
                    const Similarity_transformation& alignment, const Interpolation_options& options)
      // The count comes from `distances`: `points` may be moved from before another argument is evaluated.
      : Vertex_to_point_map(p.distances.size(), std::move(target), std::move(p.points), options), alignment_(alignment),
        distances_(std::move(p.distances)), time_s_(p.time_s) {}

  static Projection project(const internal::Indexed_mesh& source, const std::shared_ptr<const internal::Indexed_mesh>& target,
                            const Similarity_transformation& alignment) {
    if(!target) throw Invalid_input("closest-point map: no target mesh");
    internal::require_triangles(*target, "closest-point map");
    const auto t0 = std::chrono::steady_clock::now();
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    using Triangles = std::vector<K::Triangle_3>;
    using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
    using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
    const internal::Indexed_mesh& m = *target;
    Triangles triangles;
    triangles.reserve(m.num_faces());
    auto point = [&](int v) { return K::Point_3(m.points[v][0], m.points[v][1], m.points[v][2]); };
    for(int f = 0; f < m.num_faces(); ++f) {
      const std::array<int, 3> t = m.triangle(f);
      triangles.emplace_back(point(t[0]), point(t[1]), point(t[2]));
    }
    Tree tree(triangles.cbegin(), triangles.cend());
    tree.accelerate_distance_queries();
    Projection p;
    p.points.resize(source.num_vertices());
    p.distances.assign(source.num_vertices(), 0.0);
    for(int v = 0; v < source.num_vertices(); ++v) {
      const std::array<double, 3> x = alignment(source.points[v]);
      if(!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2])) {
        std::ostringstream s;
        s << "closest-point map: source vertex " << v << " has non-finite aligned coordinates";
        throw Invalid_input(s.str());
      }
      const K::Point_3 q(x[0], x[1], x[2]);
      const auto hit = tree.closest_point_and_primitive(q);
      const int f = static_cast<int>(hit.second - triangles.cbegin());
      const std::array<int, 3> t = m.triangle(f);
      const internal::Point c{hit.first.x(), hit.first.y(), hit.first.z()};
      p.points[v] = internal::point_in_face(m, f, internal::barycentric_coordinates(c, m.points[t[0]], m.points[t[1]], m.points[t[2]]));
      p.distances[v] = std::sqrt(CGAL::squared_distance(q, hit.first));
    }
    p.time_s = internal::map_seconds_since(t0);
    return p;
  }

  Similarity_transformation alignment_;
  std::vector<double> distances_;
  double time_s_ = 0;
};

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_SURFACE_MAPS_H
