// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Surface map homology inference (thesis chapter 5, pipeline of 5.4.2):
//  1. homology bases of A and B by tree-cotree (2.3.4) and their intersection forms (2.4.4);
//  2. harmonic cohomology bases dual to them (5.4.3);
//  3. periodic encoding z^j = exp(2 pi i phi^j) of A's basis (5.4.4);
//  4. transfer of the periodic fields to B through the input map (5.4.5), centered on their
//     mean over A (robust to outliers and noise, 5.5.2);
//  5. decoding of the transferred fields to cocycles on B (5.4.4);
//     (4-5 alternatively, for sparse maps: the classes of geodesic triangles and bigons between
//     the samples on both surfaces, alone or with the fields in one objective, sample_path_periods.h);
//  6. symplectic cohomology matching (5.4.6): the integer matrix Mbar with
//     Mbar Omega_A Mbar^T = Omega_B that best explains the transferred cocycles, solved to
//     proven optimality by the package's own solver (symplectic_matching.h);
//  7. the homology map M = Mbar^{-T} (5.7), checked exactly: M^T Omega_B M = Omega_A.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_INFER_HOMOLOGY_MAP_H
#define CGAL_SURFACE_MAP_TOPOLOGY_INFER_HOMOLOGY_MAP_H

#include <CGAL/Surface_map_topology/cohomology_basis.h>
#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/homology_basis.h>
#include <CGAL/Surface_map_topology/integer_matrix.h>
#include <CGAL/Surface_map_topology/intersection_form.h>
#include <CGAL/Surface_map_topology/parameters.h>
#include <CGAL/Surface_map_topology/periodic_potential.h>
#include <CGAL/Surface_map_topology/sample_path_periods.h>
#include <CGAL/Surface_map_topology/symplectic_matching.h>

#include <chrono>
#include <iomanip>
#include <sstream>
#include <string>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// Objective of the symplectic cohomology matching (thesis 5.4.6).
enum class Homology_objective {
  /// Eq. 5.16: align the transferred cocycles with combinations of B's harmonic basis, globally
  /// over all edges (the default: robust to local map defects).
  field_alignment,
  /// Eq. 5.15: match the cycle integrals of the transferred cocycles along B's basis loops.
  integral_matching
};

/// Name of an objective, as used by the tools and in JSON output.
/// \param o an objective
/// \return "field_alignment" or "integral_matching"
inline std::string to_string(Homology_objective o) {
  return o == Homology_objective::field_alignment ? "field_alignment" : "integral_matching";
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Result of `infer_homology_map()`.
/// \tparam SourceMesh the mesh type of A
/// \tparam TargetMesh the mesh type of B
template <class SourceMesh, class TargetMesh>
struct Homology_inference_result {
  /// Holds the two bases; every other member starts zero or empty.
  /// \param a the homology basis of the source
  /// \param b the homology basis of the target
  Homology_inference_result(Homology_basis<SourceMesh> a, Homology_basis<TargetMesh> b)
      : basis_a(std::move(a)), basis_b(std::move(b)) {}

  /// Genus g of both surfaces.
  int genus = 0;
  Homology_basis<SourceMesh> basis_a; ///< homology basis of the source (loops a_i)
  Homology_basis<TargetMesh> basis_b; ///< homology basis of the target (loops b_i)
  /// \var omega_a
  /// Intersection form of `basis_a`.

  Integer_matrix omega_a, omega_b;    ///< intersection forms of the two bases
  /// \var harmonic_b
  /// Harmonic cohomology basis of B, dual to `basis_b` (5.4.3).

  /// Harmonic cohomology basis of A, dual to `basis_a` (5.4.3).
  Harmonic_basis harmonic_a, harmonic_b;
  /// Homology map: f_*([B_A h]) = [B_B M h] (Eq. 5.4); M^T Omega_B M = Omega_A.
  Integer_matrix homology_matrix;
  /// Cohomology map Mbar = M^{-T} (Eq. 5.7); Mbar Omega_A Mbar^T = Omega_B.
  Integer_matrix cohomology_matrix;
  /// Unconstrained real solution of the matching (the target of the integer program) and the
  /// entry-wise rounding of it, which need not be symplectic.
  Eigen::MatrixXd unconstrained;
  /// Entry-wise rounding of `unconstrained`.
  Integer_matrix rounded;
  /// Whether `rounded` satisfies M^T Omega_B M = Omega_A exactly.
  bool rounded_is_symplectic = false;
  /// The objective used.
  Homology_objective objective_kind = Homology_objective::field_alignment;
  /// \var lower_bound
  /// Proven lower bound of the objective (the constant part left out).

  /// \var gap
  /// Relative gap between `objective` and `lower_bound`.

  /// Objective value of the returned matrix (without the constant part), its proven lower bound
  /// and the relative gap.
  double objective = 0, lower_bound = 0, gap = 0;
  /// "optimal", "time_limit", ... (see `Symplectic_matching_status`), "trivial" for genus 0.
  std::string status;
  /// Nodes of the branch-and-bound of the symplectic matching.
  std::uint64_t solver_nodes = 0;
  /// Exact check of M^T Omega_B M = Omega_A on the returned matrix.
  bool symplectic = false;
  /// Mean mu of each periodic field of A over its used vertices (transferred as z - mu with the
  /// named parameter `center_fields`, the default).
  Eigen::RowVectorXcd field_mean;
  /// Edges of B where a transferred field had a modulus near 0 (5.4.5); their values are 0.
  std::size_t unreliable_edges = 0;
  /// How the cohomology basis was carried over: "fields" (5.4.4-5.4.5), "sample_paths"
  /// (`sample_path_periods()`; the objective is then the cycle least squares of
  /// `Sample_path_periods::problem()`, whatever `objective_kind`) or "combined" (the cycles and
  /// the fields of `objective_kind` in one objective, `solve_combined_periods()`).
  std::string period_transfer = "fields";
  /// Geodesic cycles (triangles and bigons) between the samples, when they were built (named
  /// parameter `period_transfer` not `fields`), 0 otherwise.
  std::size_t sample_cycles = 0;
  /// Exact rank of the cycle classes on B (2g when they span H_1), when built.
  int sample_path_rank = 0;
  /// With "sample_paths" or "combined": cycles whose equation h_B^T Mbar = h_A holds exactly for
  /// the returned cohomology matrix.
  std::size_t consistent_cycles = 0;
  /// With "sample_paths" or "combined": pairs of samples left out by `solve_sample_path_periods()`
  /// or `solve_combined_periods()`.
  std::size_t sample_pairs_dropped = 0;
  /// \var harmonic_time_s
  /// Seconds spent on the harmonic bases.

  /// \var transfer_time_s
  /// Seconds spent transferring the fields through the map.

  /// \var solve_time_s
  /// Seconds spent in the symplectic matching.

  /// \var total_time_s
  /// Seconds in total.

  /// Seconds spent computing the homology bases.
  double basis_time_s = 0, harmonic_time_s = 0, transfer_time_s = 0, solve_time_s = 0, total_time_s = 0;
};

namespace internal {

/// Positive per-edge weights of a diagonal Hodge star for edge 1-forms: the area of the two
/// triangles beside the edge divided by the squared edge length. With them the least-squares
/// fit of 5.16 approximates the L2 norm of 1-forms, so it does not depend on how finely or
/// evenly the target is meshed (the published implementation uses unit weights). Unlike the
/// cotangent weights they are positive on obtuse triangles too.
inline Eigen::VectorXd one_form_mass(const Indexed_mesh& m) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(m.num_edges());
  for(int f = 0; f < m.num_faces(); ++f) {
    const auto t = m.triangle(f);
    const Point &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double area = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    int h = m.face_halfedge[f];
    for(int k = 0; k < 3; ++k, h = m.next(h)) w[Indexed_mesh::edge(h)] += area / 3.0;
  }
  double mean = 0;
  for(int e = 0; e < m.num_edges(); ++e) {
    const double l = m.length(Indexed_mesh::halfedge(e));
    w[e] = l > 0 ? w[e] / (l * l) : 0.0;
    mean += w[e];
  }
  mean /= std::max(1, m.num_edges());
  // Degenerate edges (zero length or area) get the mean weight instead of 0 or infinity.
  for(int e = 0; e < m.num_edges(); ++e)
    if(!(w[e] > 0) || !std::isfinite(w[e])) w[e] = mean > 0 ? mean : 1.0;
  return w;
}

/// Per-column mean of periodic fields over the used vertices of `m` (the mean value a sample
/// carries when the samples are the vertices). |mean| < 1 for unit fields that are not constant.
inline Eigen::RowVectorXcd periodic_mean(const Indexed_mesh& m, const Periodic_fields& z) {
  Eigen::RowVectorXcd mean = Eigen::RowVectorXcd::Zero(z.cols());
  int used = 0;
  for(int v = 0; v < m.num_vertices(); ++v)
    if(!m.is_isolated(v)) mean += z.row(v), ++used;
  return used ? Eigen::RowVectorXcd(mean / double(used)) : mean;
}

/// T_ij = integral of the transferred cocycle j along B's loop i (Eq. 5.14).
template <class Mesh>
Eigen::MatrixXd loop_integrals(const Homology_basis<Mesh>& basis, const Eigen::MatrixXd& forms) {
  Eigen::MatrixXd t(basis.size(), forms.cols());
  for(std::size_t i = 0; i < basis.size(); ++i) t.row(static_cast<Eigen::Index>(i)) = integrate_along(basis.loop_halfedge_indices(i), forms);
  return t;
}

/// Steps 3-5 of the pipeline: A's periodic fields (centered when `center`), transferred by `map`
/// and decoded to 1-forms on B (one column per field).
template <class SourceMesh, class TargetMesh, class SurfaceMap>
Eigen::MatrixXd transferred_cocycles(Homology_inference_result<SourceMesh, TargetMesh>& r, const SurfaceMap& map,
                                     bool center) {
  const Indexed_mesh& ma = r.basis_a.indexed_mesh();
  const Indexed_mesh& mb = r.basis_b.indexed_mesh();
  Periodic_fields z_a = encode_periodic(ma, r.harmonic_a.forms, r.basis_a.base_vertex_index());
  r.field_mean = periodic_mean(ma, z_a);
  if(center) z_a.rowwise() -= r.field_mean;
  const Periodic_fields z_b = map.transfer(z_a);
  if(z_b.rows() != mb.num_vertices() || z_b.cols() != z_a.cols()) {
    std::ostringstream s;
    s << "the map transferred " << z_b.cols() << " fields onto " << z_b.rows() << " vertices; expected "
      << z_a.cols() << " fields on the target's " << mb.num_vertices() << " vertices";
    throw Invalid_input(s.str());
  }
  Decoded_cocycles mapped = decode_periodic(mb, z_b);
  r.unreliable_edges = mapped.unreliable_edges;
  return std::move(mapped.forms);
}

/// The transfer used for the named parameter `period_transfer` (thesis 5.5.2, sparsity):
/// `Period_transfer::fields`, `sample_paths` or `combined`. `sample_paths` needs sample
/// correspondences, 3 to `sample_path_max_samples` of them, whose cycles span H_1 of B;
/// `combined` needs the samples only; `automatic` is `combined` when they apply and `fields`
/// otherwise. A required transfer that does not apply throws `Invalid_input` saying why. Fills
/// `paths` when the cycles are used.
template <class SourceMesh, class TargetMesh, class SurfaceMap>
Period_transfer transfer_in_use(Homology_inference_result<SourceMesh, TargetMesh>& r, const SurfaceMap& map,
                                Period_transfer mode, Sample_path_periods& paths) {
  if(mode == Period_transfer::fields) return mode;
  bool available = false;
  const std::vector<Sample_correspondence> samples = correspondences_if_any(map, available);
  std::ostringstream why;
  if(!available)
    why << "sample-path transfer: the map has no sample correspondences (landmark and vertex-to-point maps have them)";
  else if(samples.size() > sample_path_max_samples || samples.size() < 3)
    why << "sample-path transfer: the map has " << samples.size() << " samples, the transfer uses 3 to "
        << sample_path_max_samples << " (denser maps: Period_transfer::fields)";
  else {
    paths = sample_path_periods(r.basis_a, r.harmonic_a, r.basis_b, r.harmonic_b, samples);
    r.sample_cycles = paths.cycles();
    r.sample_path_rank = paths.rank;
    if(mode != Period_transfer::sample_paths) return Period_transfer::combined;
    if(paths.spans) return mode;
    why << "sample-path transfer: the " << paths.cycles() << " geodesic cycles (" << paths.triangles << " triangles, "
        << paths.bigons << " bigons) between the " << samples.size() << " samples span a rank-" << paths.rank
        << " part of H_1 of the target, rank " << 2 * r.genus << " is needed (too few samples, or none near some handle)";
  }
  if(mode != Period_transfer::automatic) throw Invalid_input(why.str());
  return Period_transfer::fields;
}

/// Step 6 for the transfer in use: the problem (whose target is reported as the unconstrained
/// solution) and the solver's result; with the cycles, their score goes to `r`.
template <class SourceMesh, class TargetMesh>
Symplectic_matching_result solve_transferred(Homology_inference_result<SourceMesh, TargetMesh>& r, Period_transfer used,
                                             const Sample_path_periods& paths, const Symplectic_matching_problem& fields,
                                             const Symplectic_matching_parameters& solver,
                                             Symplectic_matching_problem& problem) {
  if(used == Period_transfer::fields) {
    problem = fields;
    return solve_symplectic_matching(problem, r.omega_a, r.omega_b, solver);
  }
  Sample_path_solution robust;
  if(used == Period_transfer::sample_paths) {
    problem = paths.problem();
    robust = solve_sample_path_periods(paths, r.omega_a, r.omega_b, solver);
  } else {
    problem = paths.combined_problem(std::vector<char>(paths.cycles(), 1), fields, combined_field_weight(paths.samples));
    robust = solve_combined_periods(paths, fields, r.omega_a, r.omega_b, solver);
  }
  if(robust.result.symplectic_verified)
    r.consistent_cycles = robust.consistent_cycles, r.sample_pairs_dropped = robust.dropped_pairs;
  return robust.result;
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Infers the homology map of an imperfect map from surface A to surface B (thesis 5.4).
///
/// \tparam SourceMesh, TargetMesh models of `FaceListGraph` (closed triangle surfaces).
/// \tparam SurfaceMap a model of the concept `SurfaceMap`: `map.transfer(z)` takes complex
///   fields on A's vertices (one column per field) and returns fields on B's vertices.
/// \param mesh_a the source surface A
/// \param mesh_b the target surface B
/// \param map the imperfect map from A to B
/// \param np optional named parameters among those below (each mesh uses its internal vertex point map; `vertex_point_map` is not read)
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{base_vertex}
///     \cgalParamDescription{the base vertices of the homology bases of A and of B}
///     \cgalParamType{`std::pair<int, int>`}
///     \cgalParamDefault{(0, 0)}
///   \cgalParamNEnd
///   \cgalParamNBegin{objective}
///     \cgalParamDescription{the objective of the symplectic matching (Eq. 5.16 or 5.15)}
///     \cgalParamType{`Homology_objective`}
///     \cgalParamDefault{`Homology_objective::field_alignment`}
///   \cgalParamNEnd
///   \cgalParamNBegin{center_fields}
///     \cgalParamDescription{whether the periodic fields are transferred as z - mu, mu their mean
///       over A's vertices (`Homology_inference_result::field_mean`): a defect that moves samples to
///       unrelated places (outliers, large noise, thesis 5.5.2) mixes the transferred field with mu,
///       which erases its periods once p |mu| > 1 - p; the centered mixture (1 - p)(z - mu) keeps them
///       for every p < 1, and on a clean map the decoded cocycle changes only by an exact 1-form.
///       See the manual page on robustness.}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{period_transfer}
///     \cgalParamDescription{how A's cohomology basis is carried over to B: by the periodic fields
///       (5.4.4-5.4.5), or, for sparse maps (landmark and vertex-to-point maps with at most
///       `sample_path_max_samples` samples), by the exact classes of the geodesic triangles and
///       bigons between the samples (`sample_path_periods()`), which keep the handles that the
///       interpolated fields lose when few samples surround them; `Period_transfer::combined` uses
///       the cycles and the fields in one objective (the cycles need not span H_1: the fields
///       decide what they leave open); `Period_transfer::automatic` is `combined` when the map has
///       3 to `sample_path_max_samples` samples, `fields` otherwise. See the manual page on robustness.}
///     \cgalParamType{`Period_transfer`}
///     \cgalParamDefault{`Period_transfer::fields`}
///   \cgalParamNEnd
///   \cgalParamNBegin{time_limit}
///     \cgalParamDescription{seconds for the integer program}
///     \cgalParamType{`double`}
///     \cgalParamDefault{60}
///   \cgalParamNEnd
///   \cgalParamNBegin{progress}
///     \cgalParamDescription{whether the solver prints progress lines on stderr}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \throws Invalid_mesh if a mesh is not a closed triangle surface, Invalid_input if the genera
///   differ or the map does not fit the meshes, with `Period_transfer::sample_paths` or `combined`
///   if the map has no samples or too many or too few, and with `sample_paths` if the cycles do
///   not span H_1.
/// Complexity: two sparse factorizations, the transfer, and the integer program.
/// \return the inferred maps, the bases, the certificate of the solver and the timings
/// \tparam NamedParameters a sequence of named parameters
template <class SourceMesh, class TargetMesh, class SurfaceMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Homology_inference_result<SourceMesh, TargetMesh> infer_homology_map(const SourceMesh& mesh_a,
                                                                     const TargetMesh& mesh_b, const SurfaceMap& map,
                                                                     const NamedParameters& np = parameters::default_values()) {
  using internal::seconds_since;
  const auto t0 = std::chrono::steady_clock::now();
  const std::pair<int, int> bases = internal::parameter_or(np, internal_np::base_vertex, std::pair<int, int>(0, 0));
  Homology_inference_result<SourceMesh, TargetMesh> r(
      compute_homology_basis(mesh_a, parameters::base_vertex(bases.first)),
      compute_homology_basis(mesh_b, parameters::base_vertex(bases.second)));
  if(r.basis_a.genus() != r.basis_b.genus()) {
    std::ostringstream s;
    s << "genus mismatch: the source surface has genus " << r.basis_a.genus() << ", the target genus "
      << r.basis_b.genus() << "; a homeomorphism needs equal genus";
    throw Invalid_input(s.str());
  }
  r.genus = r.basis_a.genus();
  r.omega_a = intersection_form(r.basis_a);
  r.omega_b = intersection_form(r.basis_b);
  r.objective_kind = internal::parameter_or(np, internal_np::objective, Homology_objective::field_alignment);
  r.basis_time_s = seconds_since(t0);
  if(r.genus == 0) { // H_1 = 0: the homology map is the empty matrix
    r.status = "trivial";
    r.symplectic = true;
    r.total_time_s = seconds_since(t0);
    return r;
  }

  const auto t1 = std::chrono::steady_clock::now();
  r.harmonic_a = harmonic_cohomology_basis(r.basis_a);
  r.harmonic_b = harmonic_cohomology_basis(r.basis_b);
  r.harmonic_time_s = seconds_since(t1);

  const auto t2 = std::chrono::steady_clock::now();
  Sample_path_periods paths;
  const Period_transfer used = internal::transfer_in_use(
      r, map, internal::parameter_or(np, internal_np::period_transfer, Period_transfer::fields), paths);
  r.period_transfer = to_string(used);
  Eigen::MatrixXd mapped;
  if(used != Period_transfer::sample_paths)
    mapped = internal::transferred_cocycles(r, map, internal::parameter_or(np, internal_np::center_fields, true));
  r.transfer_time_s = seconds_since(t2);

  const auto t3 = std::chrono::steady_clock::now();
  Symplectic_matching_problem fields, problem;
  if(used != Period_transfer::sample_paths)
    fields = r.objective_kind == Homology_objective::field_alignment
                 ? field_alignment_problem(r.harmonic_b.forms, mapped, internal::one_form_mass(r.basis_b.indexed_mesh()))
                 : integral_matching_problem(internal::loop_integrals(r.basis_b, mapped));
  Symplectic_matching_parameters solver;
  solver.time_limit_s = internal::parameter_or(np, internal_np::time_limit, 60.0);
  solver.verbosity = internal::parameter_or(np, internal_np::progress, false) ? 1 : 0;
  const Symplectic_matching_result s = internal::solve_transferred(r, used, paths, fields, solver, problem);
  r.solve_time_s = seconds_since(t3);

  r.unconstrained = problem.target;
  r.rounded = s.rounded;
  r.rounded_is_symplectic = s.rounded_is_symplectic;
  r.status = to_string(s.status);
  r.objective = s.objective;
  r.lower_bound = s.lower_bound;
  r.gap = s.gap;
  r.solver_nodes = s.nodes;
  if(s.symplectic_verified) {
    r.cohomology_matrix = s.Mbar;
    r.homology_matrix = exact_inverse_unimodular(s.Mbar).transpose();
    r.symplectic = is_symplectic(r.homology_matrix, r.omega_a, r.omega_b);
  }
  r.total_time_s = seconds_since(t0);
  return r;
}

namespace internal {

inline std::string json_number(double x) {
  if(!std::isfinite(x)) return "null";
  std::ostringstream s;
  s << std::setprecision(12) << x;
  return s.str();
}

inline std::string json_real_matrix(const Eigen::MatrixXd& m) {
  std::string s = "[";
  for(Eigen::Index i = 0; i < m.rows(); ++i) {
    s += i ? ",[" : "[";
    for(Eigen::Index j = 0; j < m.cols(); ++j) s += (j ? "," : "") + json_number(m(i, j));
    s += "]";
  }
  return s + "]";
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// One JSON object with the result of `infer_homology_map()`: genus, homology_matrix,
/// cohomology_matrix, omega_a, omega_b, objective_kind, objective, lower_bound, gap, status,
/// symplectic (the exact check), solver_nodes, unconstrained, rounded_is_symplectic,
/// unreliable_edges, period_transfer, sample_cycles, sample_path_rank, consistent_cycles, sample_pairs_dropped,
/// source_vertices, target_vertices and the timings (time_s is the total).
/// \param r a result
/// \return the JSON text (one object, no trailing newline)
/// \tparam SourceMesh the mesh type of A
/// \tparam TargetMesh the mesh type of B
/// Complexity: linear in the size of the matrices and timings written (the bases are not written).
template <class SourceMesh, class TargetMesh>
std::string to_json(const Homology_inference_result<SourceMesh, TargetMesh>& r) {
  using internal::json_number;
  std::ostringstream s;
  s << "{\"genus\":" << r.genus << ",\"homology_matrix\":" << to_json(r.homology_matrix)
    << ",\"cohomology_matrix\":" << to_json(r.cohomology_matrix) << ",\"omega_a\":" << to_json(r.omega_a)
    << ",\"omega_b\":" << to_json(r.omega_b) << ",\"objective_kind\":\"" << to_string(r.objective_kind)
    << "\",\"objective\":" << json_number(r.objective) << ",\"lower_bound\":" << json_number(r.lower_bound)
    << ",\"gap\":" << json_number(r.gap) << ",\"status\":\"" << r.status << "\",\"symplectic\":"
    << (r.symplectic ? "true" : "false") << ",\"solver_nodes\":" << r.solver_nodes
    << ",\"unconstrained\":" << internal::json_real_matrix(r.unconstrained)
    << ",\"rounded_is_symplectic\":" << (r.rounded_is_symplectic ? "true" : "false")
    << ",\"unreliable_edges\":" << r.unreliable_edges << ",\"period_transfer\":\"" << r.period_transfer
    << "\",\"sample_cycles\":" << r.sample_cycles << ",\"sample_path_rank\":" << r.sample_path_rank
    << ",\"consistent_cycles\":" << r.consistent_cycles << ",\"sample_pairs_dropped\":" << r.sample_pairs_dropped
    << ",\"source_vertices\":" << r.basis_a.indexed_mesh().num_used_vertices()
    << ",\"target_vertices\":" << r.basis_b.indexed_mesh().num_used_vertices()
    << ",\"basis_time_s\":" << json_number(r.basis_time_s) << ",\"harmonic_time_s\":" << json_number(r.harmonic_time_s)
    << ",\"transfer_time_s\":" << json_number(r.transfer_time_s) << ",\"solve_time_s\":" << json_number(r.solve_time_s)
    << ",\"time_s\":" << json_number(r.total_time_s) << "}";
  return s.str();
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_INFER_HOMOLOGY_MAP_H
