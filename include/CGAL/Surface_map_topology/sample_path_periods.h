// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Periods of the transferred cohomology basis from geodesic cycles between the samples of a
// sparse map (thesis 5.5.2, sparsity; an alternative to the field transfer of 5.4.4-5.4.5).
//
// With a few samples the harmonic least-squares interpolation of 5.4.5 fits the periodic fields
// exactly at the samples and joins them by the smoothest field, which does not wind around a
// handle on which fewer than three samples fall: the transferred class is lost although the
// samples do surround the handle. Path integrals keep that information: the integral of A's
// harmonic form eta^A_j along the shortest path between samples p_s and p_t is a real number,
// not a phase mod 1, so summed around the geodesic triangle (p_s, p_t, p_u) it gives the exact
// integer coordinates h_A of the triangle's class on A's basis loops; so does the bigon of the
// shortest path from p_s to p_t and the shortest one of another class (around the other side of
// a handle, which needs only two samples near it). The cycle of the corresponding samples
// (q_s, q_t, q_u) on B has the coordinates h_B on B's basis loops. When the map sends every such
// cycle of A to a loop homotopic to the corresponding cycle of B (a near-isometric map, whose
// shortest paths correspond), the cohomology map Mbar satisfies h_B^T Mbar = h_A for every
// cycle: exact integer equations, one per cycle, solved in the least-squares sense over
// symplectic integer matrices by the package's solver. With few samples a handle may have no
// cycle around it; the combined transfer then adds the field objective of 5.4.6 to the cycle
// equations (solve_combined_periods()), so that the fields decide what the cycles leave open.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_SAMPLE_PATH_PERIODS_H
#define CGAL_SURFACE_MAP_TOPOLOGY_SAMPLE_PATH_PERIODS_H

#include <CGAL/Surface_map_topology/cohomology_basis.h>
#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/homology_basis.h>
#include <CGAL/Surface_map_topology/integer_matrix.h>
#include <CGAL/Surface_map_topology/surface_maps.h>
#include <CGAL/Surface_map_topology/symplectic_matching.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// How `infer_homology_map()` carries A's cohomology basis over to B.
enum class Period_transfer {
  /// Periodic fields transferred through `map.transfer()` and decoded on B (5.4.4, 5.4.5): the
  /// thesis pipeline, for every kind of map (the default).
  fields,
  /// Geodesic triangles between the samples of a sparse map (`sample_path_periods()`): only for
  /// maps with `sample_correspondences()` and at most `sample_path_max_samples` samples whose
  /// triangles span H_1 of B; otherwise `infer_homology_map()` throws `Invalid_input`.
  sample_paths,
  /// `combined` when the map has 3 to `sample_path_max_samples` sample correspondences, `fields`
  /// otherwise.
  automatic,
  /// The geodesic cycles and the transferred fields in one objective (`solve_combined_periods()`):
  /// the cycles decide the directions of H_1 they span, the fields the others (a handle near
  /// which no cycle winds) and the ties between the cycles' candidates. Only for maps with 3 to
  /// `sample_path_max_samples` sample correspondences (else `Invalid_input`); the cycles need not
  /// span H_1.
  combined
};

/// Name of a period transfer, as used by the tools and in JSON output.
/// \param t a period transfer
/// \return "fields", "sample_paths", "automatic" or "combined"
/// Complexity: constant.
inline std::string to_string(Period_transfer t) {
  switch(t) {
  case Period_transfer::fields: return "fields";
  case Period_transfer::sample_paths: return "sample_paths";
  case Period_transfer::automatic: return "automatic";
  default: return "combined";
  }
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Most samples the geodesic-triangle transfer uses: it builds all C(N, 3) triangles (4960 for
/// N = 32) and 2N shortest-path trees. Denser maps are the field transfer's domain.
constexpr std::size_t sample_path_max_samples = 32;

/// \ingroup PkgSurfaceMapTopologyRef
/// A source vertex of A and the target vertex of B it corresponds to.
struct Sample_correspondence {
  int source = -1; ///< vertex index of A
  int target = -1; ///< vertex index of B
};

/// \ingroup PkgSurfaceMapTopologyRef
/// The landmark pairs of a landmark map, in their order.
/// \param map a landmark map
/// \return one correspondence per pair
/// Complexity: linear in the number of pairs.
inline std::vector<Sample_correspondence> sample_correspondences(const Landmark_map& map) {
  std::vector<Sample_correspondence> result;
  for(std::size_t i = 0; i < map.number_of_landmarks(); ++i)
    result.push_back({map.source_landmarks()[i], map.target_landmarks()[i]});
  return result;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// The mapped source vertices of a vertex-to-point map, each with the corner of its target
/// triangle of largest barycentric weight (the first of from, to, third on ties), in the order of
/// the source vertices.
/// \param map a vertex-to-point map (or a closest-point map)
/// \return one correspondence per mapped source vertex
/// Complexity: linear in the number of source vertices.
inline std::vector<Sample_correspondence> sample_correspondences(const Vertex_to_point_map& map) {
  std::vector<Sample_correspondence> result;
  for(std::size_t v = 0; v < map.number_of_source_vertices(); ++v) {
    if(!map.point(v).is_mapped()) continue;
    const std::array<int, 3> t = map.triangle(v);
    const std::array<double, 3> w = map.weights(v);
    int best = 0;
    for(int k = 1; k < 3; ++k)
      if(w[k] > w[best]) best = k;
    result.push_back({static_cast<int>(v), t[best]});
  }
  return result;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Options of `sample_path_periods()`.
struct Sample_path_options {
  /// Whether the bigons are used besides the triangles: for each pair of samples, the loop made
  /// of the shortest path between them and the shortest path in another homology class (the way
  /// around the other side of a handle). A bigon needs only two samples near a handle, where a
  /// triangle needs three that surround it.
  bool bigons = true;
  /// Relative length margin below which two paths of different classes count as a near-tie: a
  /// pair whose shortest path is within this margin of a path of another class is left out of the
  /// triangles and bigons on both surfaces (the map may send it either way), and a bigon whose
  /// second path is within it of a third class is left out too.
  double tie_margin = 0.0;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// The classes of the geodesic cycles between the samples of a sparse map, on both surfaces, and
/// the integer least-squares problem they pose for the cohomology map (see
/// `sample_path_periods()`).
struct Sample_path_periods {
  /// Samples used (the correspondences given).
  std::size_t samples = 0;
  /// Triangles s < t < u used (all three pairs without near-ties on both surfaces).
  std::size_t triangles = 0;
  /// Bigons used (see `Sample_path_options::bigons`).
  std::size_t bigons = 0;
  /// Pairs of samples left out because of a near-tie of their shortest paths on A or on B.
  std::size_t tied_pairs = 0;
  /// Row c: coordinates of cycle c of A (triangles first, then bigons) on A's basis loops
  /// (integrals of A's harmonic basis around it, rounded).
  Integer_matrix source_classes;
  /// Row c: coordinates of the corresponding cycle of B on B's basis loops.
  Integer_matrix target_classes;
  /// Largest distance of a cycle integral to its rounded value (closedness of the harmonic
  /// forms; near 0).
  double integrality_error = 0;
  /// Exact rank of `target_classes`.
  int rank = 0;
  /// Whether the cycle classes span H_1 of B (`rank == 2g`): only then is the problem defined.
  bool spans = false;
  /// Exact H_B^T H_B (`target_classes` transposed times itself).
  Integer_matrix gram;
  /// Exact H_B^T H_A.
  Integer_matrix moments;
  /// Pairs of samples each cycle is made of (index s * samples + t, s < t; -1 for the unused third
  /// entry of a bigon): a pair whose paths the map does not send onto each other spoils exactly
  /// the cycles that use it.
  std::vector<std::array<int, 3>> cycle_pairs;

  /// Number of cycles (rows of the classes).
  /// \return `triangles + bigons`
  std::size_t cycles() const { return triangles + bigons; }

  /// The integer least-squares problem sum_c sum_j (h_B(c) . m_j - h_A(c)_j)^2 over the columns
  /// m_j of Mbar, in the form of `solve_symplectic_matching()`: Gram matrix H_B^T H_B / C and
  /// target (H_B^T H_B)^{-1} H_B^T H_A (C cycles; the scale does not change the optimum).
  /// \pre `spans`
  /// \return the problem
  /// Complexity: O(g^3).
  Symplectic_matching_problem problem() const { return problem_of(gram, moments, cycles()); }

  /// The same problem on the cycles c with `active[c]` only.
  /// \param active one flag per cycle
  /// \param rank set to the exact rank of the active cycles' classes on B
  /// \return the problem (defined when `rank == 2g`)
  /// Complexity: O(C g^2).
  Symplectic_matching_problem problem(const std::vector<char>& active, int& rank) const {
    Integer_matrix g, m;
    const std::size_t count = active_sums(active, g, m);
    rank = internal_rank(g);
    return problem_of(g, m, count);
  }

  /// The active cycles and a field problem in one objective: sum_c sum_j (h_B(c) . m_j -
  /// h_A(c)_j)^2 + w sum_j (m_j - f_j)^T F (m_j - f_j) (F, f_j: `fields`), i.e. Gram matrix
  /// H_B^T H_B + w F and target its inverse times H_B^T H_A + w F f. The cycle part is left
  /// unscaled: its value is an integer, so a matrix that violates one more cycle costs at least 1
  /// more (see `solve_combined_periods()` for the weight).
  /// \param active one flag per cycle
  /// \param fields the problem of the transferred fields (`field_alignment_problem()` or
  ///   `integral_matching_problem()`), positive definite
  /// \param weight the weight w > 0 of the fields
  /// \return the problem, positive definite whatever the rank of the cycles
  /// Complexity: O(C g^2 + g^3).
  Symplectic_matching_problem combined_problem(const std::vector<char>& active, const Symplectic_matching_problem& fields,
                                               double weight) const {
    Integer_matrix g, m;
    active_sums(active, g, m);
    Symplectic_matching_problem p;
    p.gram = g.cast<double>() + weight * fields.gram;
    p.target = p.gram.ldlt().solve(m.cast<double>() + weight * fields.gram * fields.target);
    return p;
  }

  /// Cycles whose equation h_B(c)^T Mbar = h_A(c) holds exactly for `Mbar`.
  /// \param Mbar a cohomology matrix (2g x 2g)
  /// \return the number of rows c with `target_classes.row(c) * Mbar == source_classes.row(c)`
  /// Complexity: O(C g^2) exact integer operations.
  std::size_t consistent_cycles(const Integer_matrix& Mbar) const {
    std::size_t count = 0;
    for(Eigen::Index c = 0; c < target_classes.rows(); ++c) count += is_consistent(c, Mbar);
    return count;
  }

  /// Whether cycle c satisfies h_B(c)^T Mbar = h_A(c) exactly.
  /// \param c a cycle index
  /// \param Mbar a cohomology matrix
  /// \return the exact check
  /// Complexity: O(g^2).
  bool is_consistent(Eigen::Index c, const Integer_matrix& Mbar) const {
    return exact_product(Integer_matrix(target_classes.row(c)), Mbar) == Integer_matrix(source_classes.row(c));
  }

private:
  // H_B^T H_B and H_B^T H_A over the active cycles; returns their number.
  std::size_t active_sums(const std::vector<char>& active, Integer_matrix& g, Integer_matrix& m) const {
    const Eigen::Index n = target_classes.cols();
    g = Integer_matrix::Zero(n, n), m = Integer_matrix::Zero(n, n);
    std::size_t count = 0;
    for(Eigen::Index c = 0; c < target_classes.rows(); ++c)
      if(active[static_cast<std::size_t>(c)]) {
        g += target_classes.row(c).transpose() * target_classes.row(c);
        m += target_classes.row(c).transpose() * source_classes.row(c);
        ++count;
      }
    return count;
  }
  static int internal_rank(const Integer_matrix& g);
  static Symplectic_matching_problem problem_of(const Integer_matrix& g, const Integer_matrix& m, std::size_t count) {
    Symplectic_matching_problem p;
    p.gram = g.cast<double>() / static_cast<double>(std::max<std::size_t>(1, count));
    p.target = g.cast<double>().ldlt().solve(m.cast<double>());
    return p;
  }
};

namespace internal {

/// Exact rank of an integer matrix (fraction-free elimination on big integers).
inline int exact_rank(const Integer_matrix& m) {
  Exact_matrix a = to_exact(m);
  const std::size_t rows = a.size(), cols = rows ? a[0].size() : 0;
  std::size_t rank = 0;
  for(std::size_t col = 0; col < cols && rank < rows; ++col) {
    std::size_t p = rank;
    while(p < rows && a[p][col] == 0) ++p;
    if(p == rows) continue;
    std::swap(a[rank], a[p]);
    for(std::size_t i = rank + 1; i < rows; ++i) {
      const Exact_integer f = a[i][col], pivot = a[rank][col];
      for(std::size_t j = col; j < cols; ++j) a[i][j] = a[i][j] * pivot - a[rank][j] * f;
    }
    ++rank;
  }
  return static_cast<int>(rank);
}

} // namespace internal

inline int Sample_path_periods::internal_rank(const Integer_matrix& g) { return internal::exact_rank(g); }

namespace internal {

/// Throws unless `v` is a used vertex of `m`, naming the correspondence.
inline void check_sample_vertex(const Indexed_mesh& m, int v, std::size_t i, const char* side) {
  if(v >= 0 && v < m.num_vertices() && !m.is_isolated(v)) return;
  std::ostringstream s;
  s << "sample-path transfer: correspondence " << i << " has the " << side << " vertex " << v << ", "
    << (v >= 0 && v < m.num_vertices() ? "an isolated vertex" : "out of range") << " (the " << side << " mesh has "
    << m.num_vertices() << " vertices)";
  throw Invalid_input(s.str());
}

/// Value of the edge 1-forms along halfedge h (rows along halfedge 2e).
inline Eigen::RowVectorXd form_along(const Eigen::MatrixXd& forms, int h) {
  return (h & 1) ? Eigen::RowVectorXd(-forms.row(Indexed_mesh::edge(h))) : Eigen::RowVectorXd(forms.row(Indexed_mesh::edge(h)));
}

/// Shortest-path tree of a sample (Dijkstra, ties broken by vertex index) with the integrals of
/// the forms from the sample along the tree to every vertex.
struct Sample_tree {
  std::vector<double> distance;
  Eigen::MatrixXd potential; // one row per vertex
};

inline Sample_tree sample_tree(const Indexed_mesh& m, int root, const Eigen::MatrixXd& forms) {
  const Shortest_path_tree t = shortest_path_tree(m, root);
  std::vector<std::vector<int>> children(m.num_vertices());
  for(int v = 0; v < m.num_vertices(); ++v)
    if(t.parent_halfedge[v] != Indexed_mesh::null) children[m.source(t.parent_halfedge[v])].push_back(v);
  Sample_tree s{t.distance, Eigen::MatrixXd::Zero(m.num_vertices(), forms.cols())};
  std::vector<int> stack{root};
  while(!stack.empty()) { // parents before children (zero-length edges make distances useless for that)
    const int v = stack.back();
    stack.pop_back();
    for(int w : children[v]) {
      s.potential.row(w) = s.potential.row(v) + form_along(forms, t.parent_halfedge[w]);
      stack.push_back(w);
    }
  }
  return s;
}

/// The paths between two samples s and t on one surface: the shortest one (length, integral of
/// the forms) and, among the paths T_s(u) + (u -> v) + T_t(v)^{-1} through one halfedge (which
/// contain a shortest path of every class the cut locus separates), the shortest of a class
/// other than the shortest path's, and the shortest of yet another class: with them the pair's
/// near-ties are known.
struct Sample_pair_paths {
  double length = 0;            // shortest path
  Eigen::RowVectorXd integral;  // along the shortest path
  double second_length = std::numeric_limits<double>::infinity(); // shortest of another class
  Integer_vector second_class;  // its class minus the shortest path's
  double third_length = std::numeric_limits<double>::infinity();  // shortest of a third class
  double error = 0;             // largest rounding distance of the classes
};

inline Sample_pair_paths sample_pair_paths(const Indexed_mesh& m, const Eigen::MatrixXd& forms, const Sample_tree& s,
                                           const Sample_tree& t, int target) {
  Sample_pair_paths p;
  p.length = s.distance[target];
  p.integral = s.potential.row(target);
  p.second_class = Integer_vector::Zero(forms.cols());
  Integer_vector c(forms.cols());
  for(int h = 0; h < m.num_halfedges(); ++h) {
    if(m.is_boundary(h)) continue;
    const int u = m.source(h), v = m.target(h);
    const double length = s.distance[u] + m.length(h) + t.distance[v];
    if(!(length < p.third_length)) continue;
    const int e = Indexed_mesh::edge(h);
    const double sign = (h & 1) ? -1.0 : 1.0;
    for(Eigen::Index j = 0; j < forms.cols(); ++j) { // the closed loop (this path) - (shortest path)
      const double x = s.potential(u, j) + sign * forms(e, j) - t.potential(v, j) - p.integral(j);
      c(j) = static_cast<std::int64_t>(std::round(x));
      p.error = std::max(p.error, std::abs(x - static_cast<double>(c(j))));
    }
    if(c.isZero()) continue; // the class of the shortest path
    if(c == p.second_class)
      p.second_length = std::min(p.second_length, length);
    else if(length < p.second_length) { // the old second becomes the third (min over other classes)
      p.third_length = p.second_length;
      p.second_length = length;
      p.second_class = c;
    } else
      p.third_length = length;
  }
  return p;
}

/// Paths between all pairs of samples on one surface; entry s * n + t for s < t.
inline std::vector<Sample_pair_paths> all_sample_pair_paths(const Indexed_mesh& m, const std::vector<int>& points,
                                                            const Eigen::MatrixXd& forms) {
  const std::size_t n = points.size();
  std::vector<Sample_tree> trees;
  for(int p : points) trees.push_back(sample_tree(m, p, forms));
  std::vector<Sample_pair_paths> paths(n * n);
  for(std::size_t s = 0; s < n; ++s)
    for(std::size_t t = s + 1; t < n; ++t) {
      if(!std::isfinite(trees[s].distance[points[t]])) {
        std::ostringstream e;
        e << "sample-path transfer: vertices " << points[s] << " and " << points[t]
          << " lie on different components of the surface";
        throw Invalid_input(e.str());
      }
      paths[s * n + t] = sample_pair_paths(m, forms, trees[s], trees[t], points[t]);
    }
  return paths;
}

/// Whether the shortest path of a pair is clear of every path of another class by `margin`.
inline bool clear_shortest(const Sample_pair_paths& p, double margin) {
  return p.second_length > (1 + margin) * p.length;
}

/// Appends the integer rounding of `x` as a row of `rows`; the rounding distance goes to `error`.
inline void append_rounded(std::vector<Integer_vector>& rows, const Eigen::RowVectorXd& x, double& error) {
  Integer_vector c(x.size());
  for(Eigen::Index j = 0; j < x.size(); ++j) {
    c(j) = static_cast<std::int64_t>(std::round(x(j)));
    error = std::max(error, std::abs(x(j) - static_cast<double>(c(j))));
  }
  rows.push_back(c);
}

inline Integer_matrix stack_rows(const std::vector<Integer_vector>& rows, Eigen::Index cols) {
  Integer_matrix m(static_cast<Eigen::Index>(rows.size()), cols);
  for(std::size_t i = 0; i < rows.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
  return m;
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Classes of the geodesic cycles between the samples of a sparse map on A and between their
/// partners on B, and the exact integer equations they give for the cohomology map (thesis
/// 5.5.2, sparsity; see the header comment and the manual page on robustness).
///
/// For every pair of samples s < t the shortest path (Dijkstra over the edges, ties broken by
/// vertex index) from p_s to p_t on A and from q_s to q_t on B is integrated against the harmonic
/// basis of each surface; around each triangle s < t < u the integrals sum to the integer
/// coordinates of its class. With `Sample_path_options::bigons`, each pair also gives the class
/// of the loop made of its shortest path and its shortest path of another class. Assumes that
/// the map sends these cycles of A to loops homotopic to the corresponding cycles of B (true for
/// near-isometric maps away from near-ties of path lengths, which are left out: see
/// `Sample_path_options::tie_margin`); cycles that break it are outvoted in the least-squares
/// problem (`Sample_path_periods::problem()`) and counted by `Sample_path_periods::consistent_cycles()`.
///
/// \tparam SourceMesh the mesh type of the basis of A
/// \tparam TargetMesh the mesh type of the basis of B
/// \param basis_a homology basis of A
/// \param harmonic_a harmonic cohomology basis of A dual to `basis_a` (`harmonic_cohomology_basis()`)
/// \param basis_b homology basis of B
/// \param harmonic_b harmonic cohomology basis of B dual to `basis_b`
/// \param samples the correspondences (vertex indices of A and of B)
/// \param options bigons and the near-tie margin
/// \return the cycle classes, their exact rank and the least-squares problem
/// \throws Invalid_input if the bases have different sizes, a correspondence names a vertex out of
///   range or isolated, two correspondences share a source vertex, there are fewer than 3, or two
///   samples lie on different components.
/// Complexity: 2N Dijkstra searches, O(N^2 |E| g) for the bigons (every halfedge for every pair)
/// and O(N^3 g^2) for the C(N, 3) triangles of N samples.
template <class SourceMesh, class TargetMesh>
Sample_path_periods sample_path_periods(const Homology_basis<SourceMesh>& basis_a, const Harmonic_basis& harmonic_a,
                                        const Homology_basis<TargetMesh>& basis_b, const Harmonic_basis& harmonic_b,
                                        const std::vector<Sample_correspondence>& samples,
                                        const Sample_path_options& options = Sample_path_options()) {
  const internal::Indexed_mesh& ma = basis_a.indexed_mesh();
  const internal::Indexed_mesh& mb = basis_b.indexed_mesh();
  if(harmonic_a.forms.cols() != harmonic_b.forms.cols() || harmonic_a.forms.rows() != ma.num_edges() ||
     harmonic_b.forms.rows() != mb.num_edges())
    throw Invalid_input("sample-path transfer: the harmonic bases do not fit the homology bases (sizes differ)");
  if(samples.size() < 3) {
    std::ostringstream s;
    s << "sample-path transfer: " << samples.size() << " correspondences, at least 3 are needed (one triangle)";
    throw Invalid_input(s.str());
  }
  std::vector<int> pa, pb;
  std::vector<char> used(ma.num_vertices(), 0);
  for(std::size_t i = 0; i < samples.size(); ++i) {
    internal::check_sample_vertex(ma, samples[i].source, i, "source");
    internal::check_sample_vertex(mb, samples[i].target, i, "target");
    if(used[samples[i].source]) {
      std::ostringstream s;
      s << "sample-path transfer: source vertex " << samples[i].source << " has two correspondences (the second is "
        << i << ")";
      throw Invalid_input(s.str());
    }
    used[samples[i].source] = 1;
    pa.push_back(samples[i].source);
    pb.push_back(samples[i].target);
  }
  const std::size_t n = samples.size();
  const auto paths_a = internal::all_sample_pair_paths(ma, pa, harmonic_a.forms);
  const auto paths_b = internal::all_sample_pair_paths(mb, pb, harmonic_b.forms);
  Sample_path_periods p;
  p.samples = n;
  std::vector<char> clear(n * n, 0);
  for(std::size_t s = 0; s < n; ++s)
    for(std::size_t t = s + 1; t < n; ++t) {
      const std::size_t k = s * n + t;
      clear[k] = internal::clear_shortest(paths_a[k], options.tie_margin) && internal::clear_shortest(paths_b[k], options.tie_margin);
      p.tied_pairs += !clear[k];
      p.integrality_error = std::max({p.integrality_error, paths_a[k].error, paths_b[k].error});
    }
  std::vector<Integer_vector> rows_a, rows_b;
  for(std::size_t s = 0; s < n; ++s)
    for(std::size_t t = s + 1; t < n; ++t)
      for(std::size_t u = t + 1; u < n; ++u) {
        const std::size_t st = s * n + t, tu = t * n + u, su = s * n + u;
        if(!(clear[st] && clear[tu] && clear[su])) continue;
        internal::append_rounded(rows_a, paths_a[st].integral + paths_a[tu].integral - paths_a[su].integral, p.integrality_error);
        internal::append_rounded(rows_b, paths_b[st].integral + paths_b[tu].integral - paths_b[su].integral, p.integrality_error);
        p.cycle_pairs.push_back({static_cast<int>(st), static_cast<int>(tu), static_cast<int>(su)});
        ++p.triangles;
      }
  if(options.bigons)
    for(std::size_t k = 0; k < n * n; ++k) {
      if(!clear[k]) continue;
      const internal::Sample_pair_paths &a = paths_a[k], &b = paths_b[k];
      const double m = 1 + options.tie_margin;
      if(!(a.third_length > m * a.second_length && b.third_length > m * b.second_length)) continue;
      rows_a.push_back(a.second_class);
      rows_b.push_back(b.second_class);
      p.cycle_pairs.push_back({static_cast<int>(k), -1, -1});
      ++p.bigons;
    }
  const Eigen::Index cols = harmonic_a.forms.cols();
  p.source_classes = internal::stack_rows(rows_a, cols);
  p.target_classes = internal::stack_rows(rows_b, cols);
  p.gram = p.target_classes.transpose() * p.target_classes;
  p.moments = p.target_classes.transpose() * p.source_classes;
  p.rank = internal::exact_rank(p.gram); // rank(H^T H) = rank(H)
  p.spans = p.rank == p.gram.rows();
  return p;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Result of `solve_sample_path_periods()`.
struct Sample_path_solution {
  /// The solver's result for the chosen set of cycles (its objective and bound refer to them).
  Symplectic_matching_result result;
  /// Cycles of all the cycles consistent with `result.Mbar` (exact check).
  std::size_t consistent_cycles = 0;
  /// Pairs of samples whose cycles were left out for the chosen solve.
  std::size_t dropped_pairs = 0;
  /// Solves of the integer program done.
  std::size_t solves = 0;
};

namespace internal {

/// The pair of samples used by the most active cycles that `Mbar` violates (the smallest index on
/// ties), or -1 when `Mbar` satisfies every active cycle.
inline int most_violated_pair(const Sample_path_periods& periods, const std::vector<char>& active, const Integer_matrix& Mbar) {
  std::vector<std::size_t> violated(periods.samples * periods.samples, 0);
  for(std::size_t c = 0; c < periods.cycles(); ++c)
    if(active[c] && !periods.is_consistent(static_cast<Eigen::Index>(c), Mbar))
      for(int pair : periods.cycle_pairs[c])
        if(pair >= 0) ++violated[static_cast<std::size_t>(pair)];
  if(violated.empty()) return -1;
  const auto worst = std::max_element(violated.begin(), violated.end());
  return *worst == 0 ? -1 : static_cast<int>(worst - violated.begin());
}

/// The rounds of `solve_sample_path_periods()` and `solve_combined_periods()`: `problem_of(active,
/// p)` sets the problem of the active cycles and says whether it is defined; among the solutions
/// of the rounds, the most consistent cycles win, then the smallest `tie_value(Mbar)`, then the
/// earliest.
template <class Problem_of, class Tie_value>
Sample_path_solution solve_in_rounds(const Sample_path_periods& periods, const Integer_matrix& omega_a,
                                     const Integer_matrix& omega_b, const Symplectic_matching_parameters& params,
                                     const Problem_of& problem_of, const Tie_value& tie_value) {
  std::vector<char> active(periods.cycles(), 1);
  Sample_path_solution best;
  double best_tie = 0;
  for(std::size_t dropped = 0;; ++dropped) {
    Symplectic_matching_problem problem;
    if(!problem_of(active, problem)) break;
    Symplectic_matching_result r = solve_symplectic_matching(problem, omega_a, omega_b, params);
    ++best.solves;
    if(!r.symplectic_verified) break;
    const Integer_matrix current = r.Mbar;
    const std::size_t score = periods.consistent_cycles(current);
    const double tie = tie_value(current);
    if(best.solves == 1 || score > best.consistent_cycles || (score == best.consistent_cycles && tie < best_tie)) {
      best.result = std::move(r);
      best.consistent_cycles = score;
      best.dropped_pairs = dropped;
      best_tie = tie;
    }
    const int worst = most_violated_pair(periods, active, current);
    if(worst < 0) break;
    for(std::size_t c = 0; c < periods.cycles(); ++c)
      for(int pair : periods.cycle_pairs[c])
        if(pair == worst) active[c] = 0;
  }
  return best;
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Solves the cycle equations of `periods` robustly: a pair of samples whose shortest paths the
/// map does not send onto each other (the two surfaces route it around different sides of a
/// handle) spoils every cycle that uses it, and the plain least squares can then be outvoted.
/// Starting from all cycles, each round solves the integer program (`solve_symplectic_matching()`)
/// on the active cycles, scores the solution by the number of ALL cycles it satisfies exactly, and
/// leaves out the pair used by the most active cycles that the solution violates (the smallest
/// index on ties); it stops when the active cycles are all satisfied or no longer span H_1. The
/// solution of the best score wins (the earliest on ties), so the result is deterministic and
/// never scores below the plain least squares.
/// \param periods the cycle classes, spanning H_1 (`Sample_path_periods::spans`)
/// \param omega_a the intersection form of A's basis
/// \param omega_b the intersection form of B's basis
/// \param params limits of each solve
/// \return the chosen solution with its score
/// \throws Invalid_input if the cycles do not span H_1.
/// Complexity: at most one solve per pair of samples, each followed by O(C g^2) exact checks.
inline Sample_path_solution solve_sample_path_periods(const Sample_path_periods& periods, const Integer_matrix& omega_a,
                                                      const Integer_matrix& omega_b,
                                                      const Symplectic_matching_parameters& params =
                                                          Symplectic_matching_parameters()) {
  if(!periods.spans) throw Invalid_input("sample-path transfer: the cycles do not span H_1 of the target");
  const int full = static_cast<int>(periods.gram.rows());
  return internal::solve_in_rounds(
      periods, omega_a, omega_b, params,
      [&](const std::vector<char>& active, Symplectic_matching_problem& p) {
        int rank = 0;
        p = periods.problem(active, rank);
        return rank == full;
      },
      [](const Integer_matrix&) { return 0.0; });
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Weight of the fields in the combined objective of N samples (`solve_combined_periods()`): N - 1,
/// the number of cycles through one pair of samples (N - 2 triangles and one bigon). A unit error
/// of a field column costs about 1 (the field Gram matrix is the L2 Gram matrix of B's harmonic
/// basis, of order 1 and invariant under scaling), so the fields weigh as much as one pair of
/// samples: they outvote no consistent set of cycles that pins a direction, and they decide the
/// directions that no cycle pins.
/// \param samples the number N of samples
/// \return N - 1 (1 for fewer than 2 samples)
/// Complexity: constant.
inline double combined_field_weight(std::size_t samples) { return samples > 1 ? static_cast<double>(samples - 1) : 1.0; }

/// \ingroup PkgSurfaceMapTopologyRef
/// Solves the cycle equations of `periods` and the transferred fields together (thesis 5.5.2,
/// sparsity): the combined objective of `Sample_path_periods::combined_problem()` with the weight
/// `combined_field_weight()`, in the rounds of `solve_sample_path_periods()` (leave out the pair
/// of samples used by the most violated active cycles, keep the solution satisfying the most
/// cycles). The cycles need not span H_1: the fields make every round's problem positive definite,
/// so a handle without a cycle gets the fields' answer, and when two rounds' solutions satisfy
/// as many cycles, the one closer to the fields wins (smaller field objective; the earliest on
/// ties). Deterministic.
/// \param periods the cycle classes (any rank)
/// \param fields the problem of the transferred fields on B (positive definite)
/// \param omega_a the intersection form of A's basis
/// \param omega_b the intersection form of B's basis
/// \param params limits of each solve
/// \return the chosen solution with its score (its objective is the combined one)
/// \throws Invalid_input if the sizes of `fields` do not match the cycle classes.
/// Complexity: at most one solve per pair of samples, each followed by O(C g^2) exact checks.
inline Sample_path_solution solve_combined_periods(const Sample_path_periods& periods,
                                                   const Symplectic_matching_problem& fields,
                                                   const Integer_matrix& omega_a, const Integer_matrix& omega_b,
                                                   const Symplectic_matching_parameters& params =
                                                       Symplectic_matching_parameters()) {
  if(fields.gram.rows() != periods.gram.rows() || fields.target.rows() != periods.gram.rows())
    throw Invalid_input("combined transfer: the field problem and the cycle classes have different sizes");
  const double weight = combined_field_weight(periods.samples);
  return internal::solve_in_rounds(
      periods, omega_a, omega_b, params,
      [&](const std::vector<char>& active, Symplectic_matching_problem& p) {
        p = periods.combined_problem(active, fields, weight);
        return true;
      },
      [&](const Integer_matrix& Mbar) { return symplectic_matching_objective(fields.gram, fields.target, Mbar); });
}

namespace internal {

/// Whether `sample_correspondences(map)` is declared for the map type (found by ADL).
template <class Map, class = void>
struct Has_sample_correspondences : std::false_type {};
template <class Map>
struct Has_sample_correspondences<Map, std::void_t<decltype(sample_correspondences(std::declval<const Map&>()))>>
    : std::true_type {};

/// The correspondences of `map`, or none (with `available` false) for maps without samples.
template <class Map>
std::vector<Sample_correspondence> correspondences_if_any(const Map& map, bool& available) {
  if constexpr(Has_sample_correspondences<Map>::value) {
    available = true;
    return sample_correspondences(map);
  } else {
    (void)map;
    available = false;
    return {};
  }
}

} // namespace internal

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_SAMPLE_PATH_PERIODS_H
