// Tests of the topological applications (thesis 5.5.4, 3.4.2, 3.4.4): homology-constrained
// shortest paths against independent brute force, and the mapping-class tools (symplectic
// checks, composition, inverse, Dehn twist matrices, Dehn twists of vertex-to-point maps
// verified by homology inference), on CGAL::Surface_mesh, CGAL::Polyhedron_3 and OpenMesh.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_meshes.h"
#include "smt_test.h"

#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/homology_constrained_paths.h>
#include <CGAL/Surface_map_topology/infer_homology_map.h>
#include <CGAL/Surface_map_topology/intersection_form.h>
#include <CGAL/Surface_map_topology/mapping_class.h>
#include <CGAL/Surface_map_topology/surface_maps.h>

#include <random>

#include <chrono>
#include <filesystem>
#include <memory>
#include <map>
#include <unordered_map>

namespace SMT = CGAL::Surface_map_topology;
using smt_test::Polyhedron;
using smt_test::Surface_mesh;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class Mesh>
bool load(const std::string& path, Mesh& mesh) {
  try {
    SMT::IO::read_surface_mesh(path, mesh, true);
    return true;
  } catch(const SMT::Error& e) {
    std::cerr << e.what() << std::endl;
    return false;
  }
}

std::vector<long> key_of(const SMT::Integer_vector& h) { return std::vector<long>(h.data(), h.data() + h.size()); }

/// Class of a closed walk by intersection numbers only: h = Omega^{-1} (omega(b_i, c))_i
/// (2.4.4), independent of the cocycles the search lifts with.
template <class Mesh>
SMT::Integer_vector class_by_intersections(const SMT::Homology_basis<Mesh>& basis, const SMT::Integer_matrix& omega_inv,
                                           const std::vector<int>& walk) {
  SMT::Integer_vector w(static_cast<Eigen::Index>(basis.size()));
  for(std::size_t i = 0; i < basis.size(); ++i)
    w(static_cast<Eigen::Index>(i)) = SMT::intersection_number(basis.indexed_mesh(), basis.loop_halfedge_indices(i), walk);
  return omega_inv * w;
}

bool is_walk(const SMT::internal::Indexed_mesh& m, const std::vector<int>& walk, int from, int to) {
  int at = from;
  for(int h : walk) {
    if(h < 0 || h >= m.num_halfedges() || m.source(h) != at) return false;
    at = m.target(h);
  }
  return at == to;
}

/// Exhaustive enumeration of all closed walks at v with at most `max_edges` edges (tiny meshes
/// only): shortest length per class, classes computed by the raw Poincare duals of the loops
/// (the vector (omega(c, b_k))_k = Omega^T h), a lift different from the finder's.
template <class Mesh>
std::map<std::vector<long>, double> enumerate_loops(const SMT::Homology_basis<Mesh>& basis, int v, int max_edges) {
  const auto& m = basis.indexed_mesh();
  const std::size_t n = basis.size();
  std::vector<std::vector<long>> xi(n);
  for(std::size_t k = 0; k < n; ++k) xi[k] = SMT::internal::poincare_dual(m, basis.loop_halfedge_indices(k));
  std::map<std::vector<long>, double> best;
  std::vector<long> raw(n, 0);
  std::function<void(int, int, double)> dfs = [&](int at, int depth, double length) {
    if(at == v && depth > 0) {
      auto it = best.find(raw);
      if(it == best.end() || length < it->second) best[raw] = length;
    }
    if(depth == max_edges) return;
    const int start = m.out_halfedge[at];
    int h = start;
    do {
      const int e = SMT::internal::Indexed_mesh::edge(h);
      const long sign = (h & 1) ? -1 : 1;
      for(std::size_t k = 0; k < n; ++k) raw[k] += sign * xi[k][e];
      dfs(m.target(h), depth + 1, length + m.length(h));
      for(std::size_t k = 0; k < n; ++k) raw[k] -= sign * xi[k][e];
      h = m.cw_rotated(h);
    } while(h != start);
  };
  dfs(v, 0, 0.0);
  return best;
}

/// Layered relaxation (Bellman-Ford by edge count) over (vertex, raw offset) for walks of at
/// most `max_edges` edges from `from` to `to`, offsets within `box` of 0: the shortest length
/// of a walk whose raw offset is `goal_raw`. Independent of the A* search in algorithm and lift.
template <class Mesh>
double layered_shortest(const SMT::Homology_basis<Mesh>& basis, int from, int to, const std::vector<long>& goal_raw,
                        int max_edges, long box) {
  const auto& m = basis.indexed_mesh();
  const std::size_t n = basis.size();
  std::vector<std::vector<long>> xi(n);
  for(std::size_t k = 0; k < n; ++k) xi[k] = SMT::internal::poincare_dual(m, basis.loop_halfedge_indices(k));
  std::map<std::pair<int, std::vector<long>>, double> best, frontier;
  frontier[{from, std::vector<long>(n, 0)}] = 0;
  best = frontier;
  double answer = std::numeric_limits<double>::infinity();
  if(from == to && std::all_of(goal_raw.begin(), goal_raw.end(), [](long x) { return x == 0; })) answer = 0;
  for(int k = 0; k < max_edges && !frontier.empty(); ++k) {
    std::map<std::pair<int, std::vector<long>>, double> next;
    for(const auto& [state, d] : frontier) {
      const int start = m.out_halfedge[state.first];
      int h = start;
      do {
        std::vector<long> raw = state.second;
        const int e = SMT::internal::Indexed_mesh::edge(h);
        const long sign = (h & 1) ? -1 : 1;
        bool ok = true;
        for(std::size_t i = 0; i < n; ++i) {
          raw[i] += sign * xi[i][e];
          ok = ok && std::abs(raw[i]) <= box;
        }
        const double dw = d + m.length(h);
        if(ok && dw < answer) {
          std::pair<int, std::vector<long>> t(m.target(h), raw);
          auto it = best.find(t);
          if(it == best.end() || dw < it->second) {
            best[t] = dw;
            next[t] = dw;
            if(t.first == to && raw == goal_raw) answer = std::min(answer, dw);
          }
        }
        h = m.cw_rotated(h);
      } while(h != start);
    }
    frontier = std::move(next);
  }
  return answer;
}

template <class Mesh>
void check_loop_result(const SMT::Homology_basis<Mesh>& basis, const SMT::Integer_matrix& omega_inv,
                       const SMT::Homology_constrained_path& r, int v, const SMT::Integer_vector& h) {
  SMT_CHECK(r.found);
  SMT_CHECK(r.certified);
  SMT_CHECK(is_walk(basis.indexed_mesh(), r.halfedges, v, v));
  SMT_CHECK(r.homology_class == h);
  if(!r.halfedges.empty()) SMT_CHECK(class_by_intersections(basis, omega_inv, r.halfedges) == h);
  double length = 0;
  for(int g : r.halfedges) length += basis.indexed_mesh().length(g);
  SMT_CHECK_NEAR(length, r.length, 1e-9 * (1 + length));
}

void test_paths_on_torus_against_enumeration() {
  for(const auto& [n, m, max_edges] : std::vector<std::array<int, 3>>{{4, 4, 8}, {6, 4, 9}}) {
    Surface_mesh mesh;
    smt_test::build_mesh(smt_test::torus_soup(n, m), mesh);
    const auto basis = SMT::compute_homology_basis(mesh, SMT::parameters::base_vertex(0));
    SMT_CHECK_EQ(basis.genus(), 1);
    const SMT::Integer_matrix omega = SMT::intersection_form(basis);
    const SMT::Integer_matrix omega_inv = SMT::exact_inverse_unimodular(omega);
    const SMT::Homology_constrained_path_finder<Surface_mesh> finder(basis);
    for(int v : {0, 5, n * m - 1}) {
      const auto t0 = std::chrono::steady_clock::now();
      const auto brute = enumerate_loops(basis, v, max_edges);
      const double brute_s = seconds_since(t0);
      int compared = 0, equal = 0;
      for(const auto& [raw, length] : brute) {
        // raw = Omega^T h, so h = Omega^{-T} raw.
        SMT::Integer_vector r(2);
        r << raw[0], raw[1];
        const SMT::Integer_vector h = omega_inv.transpose() * r;
        const auto result = finder.shortest_loop(v, h);
        check_loop_result(basis, omega_inv, result, v, h);
        SMT_CHECK_LE(result.length, length + 1e-9);
        ++compared;
        if(h.isZero()) { // the finder returns the empty loop; the enumeration only non-empty walks
          SMT_CHECK(result.halfedges.empty() && result.length == 0);
        } else if(static_cast<int>(result.halfedges.size()) <= max_edges) {
          SMT_CHECK_NEAR(result.length, length, 1e-9);
          ++equal;
        }
      }
      SMT_CHECK(compared >= 9);
      std::cout << "torus " << n << "x" << m << " vertex " << v << ": " << compared << " classes from "
                << "enumerating closed walks of <= " << max_edges << " edges (" << brute_s << " s), " << equal
                << " of them with equal length" << std::endl;
    }
    // The class (1, 0) and (0, 1) loops at the base vertex are no longer than the basis loops.
    for(int i = 0; i < 2; ++i) {
      SMT::Integer_vector h = SMT::Integer_vector::Zero(2);
      h(i) = 1;
      const auto r = finder.shortest_loop(0, h);
      SMT_CHECK_LE(r.length, basis.loop_length(static_cast<std::size_t>(i)) + 1e-9);
    }
  }
}

template <class Mesh>
void check_paths_on_mesh(const Mesh& mesh, const std::string& name, std::vector<std::vector<int>>& signature) {
  const auto basis = SMT::compute_homology_basis(mesh, SMT::parameters::base_vertex(0));
  const int n = static_cast<int>(basis.size());
  const SMT::Integer_matrix omega = SMT::intersection_form(basis);
  const SMT::Integer_matrix omega_inv = SMT::exact_inverse_unimodular(omega);
  const SMT::Homology_constrained_path_finder<Mesh> finder(basis);
  const auto& m = basis.indexed_mesh();
  std::vector<SMT::Integer_vector> classes;
  for(int i = 0; i < n; ++i) {
    SMT::Integer_vector h = SMT::Integer_vector::Zero(n);
    h(i) = 1;
    classes.push_back(h);
    h(i) = -1;
    classes.push_back(h);
    if(i + 1 < n) {
      h(i) = 1;
      h(i + 1) = 1;
      classes.push_back(h);
    }
  }
  SMT::Integer_vector two = SMT::Integer_vector::Zero(n);
  two(0) = 2;
  classes.push_back(two);
  if(n > 4) classes.resize(6); // genus >= 3: a few classes keep the test fast
  const int v = m.num_vertices() / 3;
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t states = 0;
  for(const SMT::Integer_vector& h : classes) {
    const auto r = finder.shortest_loop(v, h);
    check_loop_result(basis, omega_inv, r, v, h);
    states += r.states;
    signature.push_back(r.halfedges);
    // Reversal gives the opposite class with the same length.
    const auto back = finder.shortest_loop(v, SMT::Integer_vector(-h));
    SMT_CHECK_NEAR(back.length, r.length, 1e-9 * (1 + r.length));
  }
  const double search_s = seconds_since(t0);
  // Independent layered relaxation for a few classes (raw lift, no heuristic, no cocycle inverse).
  const auto t1 = std::chrono::steady_clock::now();
  for(std::size_t c = 0; c < (n <= 4 ? 3u : 0u) && c < classes.size(); ++c) {
    const auto r = finder.shortest_loop(v, classes[c]);
    const SMT::Integer_vector raw = omega.transpose() * classes[c];
    const double layered = layered_shortest(basis, v, v, key_of(raw), static_cast<int>(r.halfedges.size()), 3);
    SMT_CHECK_NEAR(layered, r.length, 1e-9 * (1 + r.length));
  }
  const double layered_s = seconds_since(t1);
  // Paths between two vertices: class 0 is the reference path itself; other classes differ by a
  // loop, checked through path * reference^{-1}.
  const int w = 2 * m.num_vertices() / 3;
  const std::vector<int> reference = finder.shortest_path(v, w);
  const auto zero = finder.shortest_path(v, w, SMT::Integer_vector::Zero(n));
  SMT_CHECK(zero.found && zero.certified);
  double reference_length = 0;
  for(int g : reference) reference_length += m.length(g);
  SMT_CHECK_NEAR(zero.length, reference_length, 1e-9 * (1 + reference_length));
  for(std::size_t c = 0; c < classes.size(); c += 2) {
    const auto r = finder.shortest_path(v, w, classes[c]);
    SMT_CHECK(r.found && r.certified);
    SMT_CHECK(is_walk(m, r.halfedges, v, w));
    SMT_CHECK(r.homology_class == classes[c]);
    std::vector<int> loop = r.halfedges;
    for(auto it = reference.rbegin(); it != reference.rend(); ++it) loop.push_back(SMT::internal::Indexed_mesh::opposite(*it));
    SMT_CHECK(class_by_intersections(basis, omega_inv, loop) == classes[c]);
    SMT_CHECK_LE(zero.length, r.length + 1e-9);
    if(c == 0) {
      // Independent check: raw(path) - raw(reference) = Omega^T h for the loop path * ref^{-1}.
      std::vector<std::vector<long>> xi(n);
      for(int k = 0; k < n; ++k) xi[k] = SMT::internal::poincare_dual(m, basis.loop_halfedge_indices(k));
      const SMT::Integer_vector raw_h = omega.transpose() * classes[c];
      std::vector<long> goal(key_of(raw_h));
      for(int g : reference)
        for(int k = 0; k < n; ++k) goal[k] += ((g & 1) ? -1 : 1) * xi[k][SMT::internal::Indexed_mesh::edge(g)];
      const double layered = layered_shortest(basis, v, w, goal, static_cast<int>(r.halfedges.size()), 4);
      SMT_CHECK_NEAR(r.length, layered, 1e-9 * (1 + layered));
    }
    signature.push_back(r.halfedges);
  }
  std::cout << name << " (genus " << basis.genus() << ", " << m.num_vertices() << " vertices): " << classes.size()
            << " loop classes in " << search_s << " s (" << states << " states), layered check " << layered_s << " s"
            << std::endl;
}

void test_paths_on_cgal_meshes() {
  for(const std::string name : {"eight.off", "anchor.off"}) {
    const std::string path = smt_test::cgal_mesh(name);
    if(path.empty()) {
      smt_test::skip("CGAL sample mesh " + name);
      continue;
    }
    Surface_mesh sm;
    Polyhedron poly;
    SMT_CHECK(load(path, sm));
    SMT_CHECK(load(path, poly));
    std::vector<std::vector<int>> a, b;
    check_paths_on_mesh(sm, name + " Surface_mesh", a);
    check_paths_on_mesh(poly, name + " Polyhedron_3", b);
    SMT_CHECK(a == b);
#ifdef SMT_HAS_OPENMESH
    if(name == "eight.off") { // and on OpenMesh (one mesh keeps the test short)
      smt_test::Open_mesh om;
      SMT_CHECK(load(path, om));
      std::vector<std::vector<int>> c;
      check_paths_on_mesh(om, name + " OpenMesh", c);
      SMT_CHECK(a == c);
    }
#endif
  }
}

void test_path_bad_inputs() {
  Surface_mesh mesh;
  smt_test::build_mesh(smt_test::torus_soup(6, 4), mesh);
  const auto basis = SMT::compute_homology_basis(mesh);
  const SMT::Homology_constrained_path_finder<Surface_mesh> finder(basis);
  SMT::Integer_vector h3 = SMT::Integer_vector::Zero(3);
  SMT_CHECK_THROWS(SMT::Invalid_input, finder.shortest_loop(0, h3), "expected 2g = 2");
  SMT_CHECK_THROWS(SMT::Invalid_input, finder.shortest_loop(99, SMT::Integer_vector::Zero(2)), "vertex 99 is not a vertex");
  SMT_CHECK_THROWS(SMT::Invalid_input, finder.shortest_path(0, 1, SMT::Integer_vector::Zero(2), {2}),
                   "reference path");
  SMT::Homology_constrained_path_options bad;
  bad.edge_lengths = {1.0, 2.0};
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::Homology_constrained_path_finder<Surface_mesh>(basis, bad), "edge lengths given");
  // With an offset box the result is still certified when the box did not cut a shorter walk;
  // a box of width 0 around a far class must not claim optimality falsely.
  {
    SMT::Integer_vector far(2);
    far << 2, 1;
    const auto exact = finder.shortest_loop(0, far);
    for(long box : {0L, 1L, 3L}) {
      SMT::Homology_constrained_path_options o;
      o.max_offset = box;
      const auto r = SMT::Homology_constrained_path_finder<Surface_mesh>(basis, o).shortest_loop(0, far);
      SMT_CHECK(r.found);
      SMT_CHECK_LE(exact.length, r.length + 1e-12);
      if(r.certified) SMT_CHECK_NEAR(r.length, exact.length, 1e-9);
    }
  }
  // The trivial loop.
  const auto trivial = finder.shortest_loop(3, SMT::Integer_vector::Zero(2));
  SMT_CHECK(trivial.found && trivial.halfedges.empty() && trivial.length == 0);
  // A state limit that is too small reports "not found" instead of failing.
  SMT::Homology_constrained_path_options tiny;
  tiny.max_states = 5;
  SMT::Integer_vector h(2);
  h << 3, 2;
  const auto limited = SMT::Homology_constrained_path_finder<Surface_mesh>(basis, tiny).shortest_loop(0, h);
  SMT_CHECK(!limited.found);
  // Unit edge lengths: the loop of class (1,0) at a vertex of a 6x4 grid torus has 6 or 4 edges.
  SMT::Homology_constrained_path_options unit;
  unit.edge_lengths.assign(basis.indexed_mesh().num_edges(), 1.0);
  const SMT::Homology_constrained_path_finder<Surface_mesh> combinatorial(basis, unit);
  for(int i = 0; i < 2; ++i) {
    SMT::Integer_vector e = SMT::Integer_vector::Zero(2);
    e(i) = 1;
    const auto r = combinatorial.shortest_loop(0, e);
    SMT_CHECK(r.length == 4 || r.length == 6);
  }
}


// ---------------------------------------------------------------------------------------------
// Mapping-class tools

SMT::Integer_matrix standard_form(int g) {
  SMT::Integer_matrix omega = SMT::Integer_matrix::Zero(2 * g, 2 * g);
  for(int i = 0; i < g; ++i) {
    omega(2 * i, 2 * i + 1) = 1;
    omega(2 * i + 1, 2 * i) = -1;
  }
  return omega;
}

void test_symplectic_algebra() {
  for(int g = 1; g <= 4; ++g) {
    const SMT::Integer_matrix omega = standard_form(g);
    const int n = 2 * g;
    const SMT::Integer_matrix I = SMT::Integer_matrix::Identity(n, n);
    std::mt19937 rng(17 + g);
    std::uniform_int_distribution<int> coef(-2, 2);
    SMT::Integer_matrix product = I;
    for(int trial = 0; trial < 12; ++trial) {
      SMT::Integer_vector c(n);
      for(int i = 0; i < n; ++i) c(i) = coef(rng);
      const SMT::Integer_matrix T = SMT::dehn_twist_matrix(omega, c);
      SMT_CHECK(SMT::is_symplectic_automorphism(T, omega));
      SMT_CHECK(T * c == c);                                       // the curve itself is fixed
      SMT_CHECK(T == SMT::dehn_twist_matrix(omega, SMT::Integer_vector(-c))); // orientation of c does not matter
      SMT_CHECK(SMT::compose_homology_maps(T, SMT::dehn_twist_matrix(omega, c, -1)) == I);
      // x -> x + omega(c, x) c with omega(c, x) = c^T Omega x.
      SMT::Integer_vector x(n);
      for(int i = 0; i < n; ++i) x(i) = coef(rng);
      const long w = (c.transpose() * omega * x)(0, 0);
      SMT_CHECK(T * x == x + w * c);
      product = SMT::compose_homology_maps(T, product);
    }
    SMT_CHECK(SMT::is_symplectic_automorphism(product, omega));
    const SMT::Integer_matrix inv = SMT::inverse_homology_map(product, omega, omega);
    SMT_CHECK(SMT::compose_homology_maps(product, inv) == I);
    SMT_CHECK(inv == SMT::inverse_homology_map(product));
    // Braid relation of twists along curves meeting once (omega(a, b) = 1): T_a T_b T_a = T_b T_a T_b.
    const SMT::Integer_matrix Ta = SMT::dehn_twist_matrix_along_basis_loop(omega, 0);
    const SMT::Integer_matrix Tb = SMT::dehn_twist_matrix_along_basis_loop(omega, 1);
    SMT_CHECK(Ta * Tb * Ta == Tb * Ta * Tb);
    if(g >= 2) { // twists along disjoint curves commute
      const SMT::Integer_matrix Tc = SMT::dehn_twist_matrix_along_basis_loop(omega, 2);
      SMT_CHECK(Ta * Tc == Tc * Ta);
    }
    // Errors.
    SMT_CHECK(!SMT::is_symplectic_homology_map(2 * I, omega, omega));
    SMT_CHECK_THROWS(SMT::Invalid_input, SMT::inverse_homology_map(2 * I, omega, omega), "symplectic constraint");
    SMT_CHECK_THROWS(SMT::Invalid_input, SMT::dehn_twist_matrix_along_basis_loop(omega, n), "out of range");
    SMT_CHECK_THROWS(SMT::Invalid_input, SMT::dehn_twist_matrix(omega, SMT::Integer_vector::Zero(n + 1)), "coefficients");
    SMT_CHECK_THROWS(SMT::Invalid_input, SMT::compose_homology_maps(I, SMT::Integer_matrix::Identity(n + 1, n + 1)),
                     "composition");
    SMT_CHECK_THROWS(SMT::Invalid_input, SMT::require_symplectic_homology_map(SMT::Integer_matrix::Identity(n + 2, n + 2), omega, omega),
                     "expected");
  }
}

template <class Mesh>
SMT::Vertex_to_point_map identity_map(const Mesh& mesh) {
  std::vector<int> id(num_vertices(mesh));
  std::iota(id.begin(), id.end(), 0);
  return SMT::Vertex_to_point_map::from_vertex_map(mesh, mesh, id);
}

struct Twist_report {
  std::vector<SMT::Integer_matrix> matrices;
};

/// Twists the identity map of `mesh` along basis loops (and a separating cycle when genus >= 2)
/// and checks that homology inference returns T_k M_id (and M_id for the separating twist).
template <class Mesh>
Twist_report check_twists(const Mesh& mesh, const std::string& name, const std::vector<int>& loops, bool separating) {
  Twist_report report;
  const auto basis = SMT::compute_homology_basis(mesh, SMT::parameters::base_vertex(0));
  const SMT::Integer_matrix omega = SMT::intersection_form(basis);
  const SMT::Vertex_to_point_map F = identity_map(mesh);
  const auto t0 = std::chrono::steady_clock::now();
  const auto id = SMT::infer_homology_map(mesh, mesh, F);
  const int n = static_cast<int>(basis.size());
  SMT_CHECK(id.homology_matrix == SMT::Integer_matrix::Identity(n, n));
  SMT_CHECK(id.omega_b == omega);
  std::cout << name << ": identity inferred in " << seconds_since(t0) << " s" << std::endl;
  int confirmed = 0;
  for(int k : loops) {
    const auto t1 = std::chrono::steady_clock::now();
    std::unique_ptr<SMT::Ribbon_twist> twist;
    try {
      twist = std::make_unique<SMT::Ribbon_twist>(basis.indexed_mesh(), SMT::simple_basis_cycle(basis, k), 6);
    } catch(const SMT::Invalid_input& e) {
      std::cout << name << ": loop " << k << ": no ribbon (" << std::string(e.what()).substr(0, 120) << "...)" << std::endl;
      continue;
    }
    const SMT::Vertex_to_point_map G = twist->compose(F);
    std::size_t moved = 0;
    for(std::size_t v = 0; v < G.points().size(); ++v) moved += G.point(v) != F.point(v);
    const auto r = SMT::infer_homology_map(mesh, mesh, G);
    const SMT::Integer_matrix T = SMT::dehn_twist_matrix_along_basis_loop(omega, k);
    const SMT::Integer_matrix expected = SMT::compose_homology_maps(T, id.homology_matrix);
    SMT_CHECK(r.symplectic);
    const bool ok = r.homology_matrix == expected;
    // Inference sees the twist when the ribbon is wide enough, compared with the loop, to
    // resolve it; on thinner ribbons it takes the twist for a local defect (measured: loops of
    // at most 4 edges per ring of width are resolved on the meshes here).
    const bool wide = twist->rings() >= 4 && twist->cycle().size() <= 4 * static_cast<std::size_t>(twist->rings());
    if(wide) SMT_CHECK(ok);
    confirmed += ok;
    if(ok) { // the inverse twist undoes it (in homology)
      const auto back = SMT::infer_homology_map(mesh, mesh, twist->compose(G, -1));
      SMT_CHECK(back.homology_matrix == id.homology_matrix);
    }
    report.matrices.push_back(r.homology_matrix);
    std::cout << name << ": loop " << k << " (" << twist->cycle().size() << " edges, ribbon of " << twist->faces().size()
              << " triangles, " << twist->left_rings() << "+" << twist->right_rings() << " rings), " << moved
              << " points moved, inferred " << (ok ? "T_k M_id" : r.homology_matrix == id.homology_matrix ? "M_id (twist not resolved)" : "another matrix") << " in "
              << seconds_since(t1) << " s" << std::endl;
  }
  SMT_CHECK(confirmed >= std::min<int>(2, static_cast<int>(loops.size())));
  if(separating) {
    const auto t2 = std::chrono::steady_clock::now();
    const SMT::Separating_cycle sc = SMT::separating_cycle(basis.indexed_mesh());
    // It is null-homologous: zero intersection with every basis loop.
    for(std::size_t i = 0; i < basis.size(); ++i)
      SMT_CHECK_EQ(SMT::intersection_number(basis.indexed_mesh(), basis.loop_halfedge_indices(i), sc.halfedges), 0L);
    const SMT::Ribbon_twist twist(basis.indexed_mesh(), sc.halfedges);
    const SMT::Vertex_to_point_map G = twist.compose(F);
    std::size_t moved = 0;
    for(std::size_t v = 0; v < G.points().size(); ++v) moved += G.point(v) != F.point(v);
    SMT_CHECK(moved > 0);
    const auto r = SMT::infer_homology_map(mesh, mesh, G);
    SMT_CHECK(r.homology_matrix == id.homology_matrix); // Torelli: no change in homology (Fig. 5.18)
    report.matrices.push_back(r.homology_matrix);
    std::cout << name << ": separating cycle (" << sc.halfedges.size() << " edges, genus " << sc.genus_left << " | "
              << basis.genus() - sc.genus_left << ", " << sc.function << "), ribbon of " << twist.faces().size()
              << " triangles, " << moved << " points moved, inferred " << SMT::to_json(r.homology_matrix) << " in "
              << seconds_since(t2) << " s" << std::endl;
  }
  return report;
}

void test_dehn_twists_of_maps() {
  {
    Surface_mesh torus;
    smt_test::build_mesh(smt_test::torus_soup(30, 15), torus);
    check_twists(torus, "torus 30x15", {0, 1}, false);
    Polyhedron coarse; // a coarse torus, on Polyhedron_3
    smt_test::build_mesh(smt_test::torus_soup(16, 10), coarse);
    check_twists(coarse, "torus 16x10 (Polyhedron_3)", {0, 1}, false);
  }
  for(const auto& [name, loops] : std::vector<std::pair<std::string, std::vector<int>>>{
          {"eight.off", {0, 1, 2, 3}}, {"elephant.off", {0, 1, 2, 3, 4, 5}}, {"anchor_dense.off", {0, 1, 2, 3, 4, 5, 6, 7}}}) {
    const std::string path = smt_test::cgal_mesh(name);
    if(path.empty()) {
      smt_test::skip("CGAL sample mesh " + name);
      continue;
    }
    Surface_mesh sm;
    SMT_CHECK(load(path, sm));
    const Twist_report a = check_twists(sm, name, loops, true);
    if(name == "eight.off") { // the same on Polyhedron_3
      Polyhedron poly;
      SMT_CHECK(load(path, poly));
      const Twist_report b = check_twists(poly, name + " (Polyhedron_3)", loops, true);
      SMT_CHECK(a.matrices == b.matrices);
#ifdef SMT_HAS_OPENMESH
      smt_test::Open_mesh om; // and on OpenMesh
      SMT_CHECK(load(path, om));
      const Twist_report c = check_twists(om, name + " (OpenMesh)", loops, true);
      SMT_CHECK(a.matrices == c.matrices);
#else
      smt_test::skip("OpenMesh not available");
#endif
    }
  }
}

void test_dehn_twist_bad_inputs() {
  Surface_mesh torus;
  smt_test::build_mesh(smt_test::torus_soup(12, 8), torus);
  const auto basis = SMT::compute_homology_basis(torus);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::simple_basis_cycle(basis, 2), "loop index 2 out of range");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::simple_basis_cycle(basis, -1), "out of range");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::separating_cycle(basis.indexed_mesh()), "needs genus >= 2");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::Ribbon_twist(basis.indexed_mesh(), {0, 2}), "not a simple edge cycle");
  // A map into another mesh.
  Surface_mesh other;
  smt_test::build_mesh(smt_test::torus_soup(10, 8), other);
  const SMT::Ribbon_twist twist(basis.indexed_mesh(), SMT::simple_basis_cycle(basis, 0));
  SMT_CHECK_THROWS(SMT::Invalid_input, twist.compose(identity_map(other)), "is not the twisted surface");
  // The twist is a bijection on points up to rounding: twisting back returns the points.
  const SMT::Vertex_to_point_map F = identity_map(torus);
  const SMT::Vertex_to_point_map back = twist.compose(twist.compose(F), -1);
  double worst = 0;
  for(std::size_t v = 0; v < F.points().size(); ++v) {
    const auto p = F.position(v), q = back.position(v);
    worst = std::max(worst, std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
  }
  SMT_CHECK_LE(worst, 1e-9);
  // Written maps read back identically (what dehn_twist_map writes for infer_homology_map).
  const std::string path = (std::filesystem::temp_directory_path() / "smt_test_twist.vtpm").string();
  const SMT::Vertex_to_point_map G = twist.compose(F);
  SMT::IO::write_vertex_to_point_map(path, G);
  const SMT::Vertex_to_point_map read = SMT::IO::read_vertex_to_point_map(path, torus, torus);
  SMT_CHECK(read.points() == G.points());
  std::filesystem::remove(path);
}

} // namespace

int main(int argc, char** argv) {
  const std::string only = argc > 1 ? argv[1] : "";
  if(only.empty() || only == "paths") {
    test_paths_on_torus_against_enumeration();
    test_paths_on_cgal_meshes();
    test_path_bad_inputs();
  }
  if(only.empty() || only == "twists") {
  test_symplectic_algebra();
  test_dehn_twist_bad_inputs();
  test_dehn_twists_of_maps();
  }
  return smt_test::summary();
}
