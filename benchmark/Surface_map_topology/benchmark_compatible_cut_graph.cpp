// Benchmark of the loop searches of compatible cut graphs (thesis 5.5.4): for each reference map,
// the homology map M is inferred once, then the 2g loops of A (classes e_i) and of B (classes
// M e_i) are traced with the plain A* bound (distance to the root, which ignores the class; the
// baseline) and with the projected bound (maximum over the coordinates of the exact distance
// on the one-dimensional cover of that cocycle), alternately in the same process, best of N.
// Prints one JSON line per map: cover states created, states settled for the bounds, seconds,
// and the ratios projected / plain; total loop lengths of both (equal when both searches are
// optimal and break ties alike); the searches for simple loops, run when a shortest walk touched
// itself (the half twist).
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/compatible_cut_graph.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace SMT = CGAL::Surface_map_topology;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

namespace {

struct Run {
  bool ok = false;
  std::size_t states = 0, bound_states = 0;
  int simple_searches = 0;
  double seconds = 1e100, length = 0;
  std::string status;
};

// Both loop systems (A and B) with one choice of bound.
template <class Basis_a, class Basis_b>
Run trace(const Basis_a& basis_a, const Basis_b& basis_b, const SMT::Integer_matrix& M, int root_b, bool projected) {
  namespace cg = SMT::internal::cut_graph;
  const std::vector<int> rotation = SMT::tree_cotree_rotation(basis_a);
  const SMT::Integer_matrix identity = SMT::Integer_matrix::Identity(M.rows(), M.cols());
  Run run;
  const auto t0 = std::chrono::steady_clock::now();
  cg::Refined_surface sa, sb;
  SMT::Cut_loop_system la, lb;
  run.ok = cg::find_loop_system(cg::make_cover(basis_a), basis_a.base_vertex_index(), rotation, identity, 1000000, 200, projected,
                                false, "A", sa, la, run.status) &&
           cg::find_loop_system(cg::make_cover(basis_b), root_b, rotation, M, 1000000, 200, projected, false, "B", sb, lb, run.status);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.states = la.states + lb.states;
  run.bound_states = la.bound_states + lb.bound_states;
  run.simple_searches = la.simple_searches + lb.simple_searches;
  for(double l : la.lengths) run.length += l;
  for(double l : lb.lengths) run.length += l;
  return run;
}

void measure(const std::string& dir, const std::string& a_name, const std::string& b_name, const std::string& map_name,
             int repetitions) {
  const std::string pa = dir + "/" + a_name, pb = dir + "/" + b_name, pm = dir + "/" + map_name;
  if(!std::ifstream(pa) || !std::ifstream(pb) || !std::ifstream(pm)) {
    std::cerr << "skipping " << map_name << ": reference data not found in " << dir << std::endl;
    return;
  }
  Mesh a, b;
  SMT::IO::read_surface_mesh(pa, a, true);
  SMT::IO::read_surface_mesh(pb, b, true);
  const SMT::Vertex_to_point_map F = SMT::IO::read_vertex_to_point_map(pm, a, b);
  const auto inferred = SMT::infer_homology_map(a, b, F, SMT::parameters::time_limit(60.0));
  // The root on B as compatible_cut_graph() chooses it: the corner of A's root image with the largest weight.
  const int root_a = inferred.basis_a.base_vertex_index();
  const std::array<int, 3> t = F.triangle(static_cast<std::size_t>(root_a));
  const std::array<double, 3> w = F.weights(static_cast<std::size_t>(root_a));
  const int root_b = t[static_cast<std::size_t>(std::max_element(w.begin(), w.end()) - w.begin())];
  Run plain, projected;
  for(int r = 0; r < repetitions; ++r) {
    // Alternate the two so that machine noise affects both alike.
    const Run x = trace(inferred.basis_a, inferred.basis_b, inferred.homology_matrix, root_b, false);
    const Run y = trace(inferred.basis_a, inferred.basis_b, inferred.homology_matrix, root_b, true);
    if(x.seconds < plain.seconds) plain = x;
    if(y.seconds < projected.seconds) projected = y;
  }
  std::cout << "{\"map\":\"" << map_name << "\",\"genus\":" << inferred.genus << ",\"plain_ok\":" << (plain.ok ? "true" : "false")
            << ",\"projected_ok\":" << (projected.ok ? "true" : "false") << ",\"plain_states\":" << plain.states
            << ",\"projected_states\":" << projected.states << ",\"projected_bound_states\":" << projected.bound_states
            << ",\"plain_s\":" << plain.seconds << ",\"projected_s\":" << projected.seconds
            << ",\"state_ratio\":" << static_cast<double>(projected.states) / static_cast<double>(std::max<std::size_t>(1, plain.states))
            << ",\"time_ratio\":" << projected.seconds / plain.seconds << ",\"plain_length\":" << plain.length
            << ",\"projected_length\":" << projected.length << ",\"plain_simple_searches\":" << plain.simple_searches
            << ",\"projected_simple_searches\":" << projected.simple_searches << "}" << std::endl;
  if(!plain.ok) std::cerr << map_name << " (plain): " << plain.status << std::endl;
  if(!projected.ok) std::cerr << map_name << " (projected): " << projected.status << std::endl;
}

} // namespace

int main(int argc, char** argv) {
  int repetitions = 3;
  std::string dir = std::string(SMT_SHARED_DATA_DIR) + "/homology_inference";
  for(int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if(arg == "--help" || arg == "-h") {
      std::cout << "usage: benchmark_compatible_cut_graph [--repetitions N] [--data DIR]\n"
                   "Loop searches of compatible_cut_graph with the plain and the projected A* bound, on\n"
                   "bob_tri -> donut and the four double-torus maps of DIR (default: the shared\n"
                   "homology-inference data).\n";
      return 0;
    }
    if(arg == "--repetitions" && i + 1 < argc) repetitions = std::max(1, std::atoi(argv[++i]));
    else if(arg == "--data" && i + 1 < argc) dir = argv[++i];
    else {
      std::cerr << "benchmark_compatible_cut_graph: unknown argument '" << arg << "'" << std::endl;
      return 1;
    }
  }
  measure(dir, "bob_tri.obj", "donut.obj", "bob_tri_on_donut.vtpm", repetitions);
  for(const char* twist : {"id", "handle_twist", "half_twist", "full_twist"})
    measure(dir, "double_torus_round_iso.obj", "double_torus_blocky.obj",
            std::string("double_torus_round_iso_on_blocky_") + twist + ".vtpm", repetitions);
  return 0;
}
