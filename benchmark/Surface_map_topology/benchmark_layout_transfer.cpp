// Benchmark of the cover searches of layout transfer (thesis 5.5.5, 5.5.4): the layout generated
// on double_torus_round_iso from 24 farthest-point landmarks (as in test_layout_transfer) is
// transferred to double_torus_blocky through the reference identity map, the reference map with
// a full twist and the identity composed with the Dehn twist along each basis loop of B, with
// the plain A* bound (distance to the target landmark, which ignores embedded paths and the
// class; the baseline) and with the projected bound (distance through free points, and per
// cocycle the distance on its one-dimensional cover), alternately in the same process, best of
// N. Prints one JSON line per map and bound: status, embedded edges, cover states, states
// settled for the bounds, seconds, total length, and the ratios projected / plain.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/generate_layout.h>
#include <CGAL/Surface_map_topology/mapping_class.h>
#include <CGAL/Surface_map_topology/transfer_layout.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace SMT = CGAL::Surface_map_topology;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

namespace {

struct Run {
  SMT::Layout_transfer_result result;
  double seconds = 1e100;
};

std::string json_run(const Run& r) {
  const auto& R = r.result;
  return "{\"ok\":" + std::string(R.success ? "true" : "false") + ",\"embedded\":" +
         std::to_string(R.embedding.number_of_embedded_edges()) + ",\"states\":" + std::to_string(R.search.states) +
         ",\"bound_states\":" + std::to_string(R.search.bound_states) + ",\"retries\":" + std::to_string(R.search.retries) +
         ",\"restarts\":" + std::to_string(R.restarts) +
         ",\"seconds\":" + std::to_string(r.seconds) + ",\"length\":" + std::to_string(R.length) + ",\"status\":\"" + R.status + "\"}";
}

} // namespace

int main(int argc, char** argv) {
  int repetitions = 1, rings = 3, restarts = 0;
  long max_states = 4000000;
  std::string dir = std::string(SMT_SHARED_DATA_DIR) + "/homology_inference";
  std::vector<std::string> maps = {"id", "full_twist", "T0", "T1", "T2", "T3"};
  bool only_projected = false, order_by_length = false;
  for(int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if(arg == "--help" || arg == "-h") {
      std::cout << "usage: benchmark_layout_transfer [--repetitions N] [--data DIR] [--rings R] [--max-states N]\n"
                   "                                 [--maps id,full_twist,T0,T1,T2,T3] [--only-projected] [--order-by-length]\n"
                   "                                 [--restarts N]\n"
                   "Layout transfer from double_torus_round_iso to double_torus_blocky (24 generated landmarks)\n"
                   "with the plain and the projected A* bound of the cover search; Tk: the identity map\n"
                   "composed with the Dehn twist along basis loop k of B on a ribbon of R rings (default 3).\n";
      return 0;
    }
    if(arg == "--repetitions" && i + 1 < argc) repetitions = std::max(1, std::atoi(argv[++i]));
    else if(arg == "--data" && i + 1 < argc) dir = argv[++i];
    else if(arg == "--rings" && i + 1 < argc) rings = std::max(1, std::atoi(argv[++i]));
    else if(arg == "--max-states" && i + 1 < argc) max_states = std::max(1L, std::atol(argv[++i]));
    else if(arg == "--only-projected") only_projected = true;
    else if(arg == "--order-by-length") order_by_length = true;
    else if(arg == "--restarts" && i + 1 < argc) restarts = std::max(0, std::atoi(argv[++i]));
    else if(arg == "--maps" && i + 1 < argc) {
      maps.clear();
      std::string list = argv[++i];
      for(std::size_t p = 0; p <= list.size();) {
        const std::size_t q = std::min(list.find(',', p), list.size());
        if(q > p) maps.push_back(list.substr(p, q - p));
        p = q + 1;
      }
    } else {
      std::cerr << "benchmark_layout_transfer: unknown argument '" << arg << "'" << std::endl;
      return 1;
    }
  }
  const std::string pa = dir + "/double_torus_round_iso.obj", pb = dir + "/double_torus_blocky.obj";
  if(!std::ifstream(pa) || !std::ifstream(pb)) {
    std::cerr << "benchmark_layout_transfer: reference data not found in " << dir << std::endl;
    return 1;
  }
  Mesh a, b, layout;
  SMT::IO::read_surface_mesh(pa, a, true);
  SMT::IO::read_surface_mesh(pb, b, true);
  const std::vector<std::size_t> lm = SMT::farthest_point_landmarks(a, 24);
  const auto L = SMT::generate_layout(a, lm);
  SMT::copy_layout_to_face_graph(L, layout);
  const SMT::Homology_basis<Mesh> basis_a(a), basis_b(b);
  const SMT::Layout_transfer_result on_a = SMT::embed_generated_layout(L, basis_a, SMT::make_layout_embedding(a, layout, lm));
  if(!on_a.success) {
    std::cerr << "benchmark_layout_transfer: the layout could not be embedded on A: " << on_a.status << std::endl;
    return 2;
  }
  const SMT::Vertex_to_point_map F_id = SMT::IO::read_vertex_to_point_map(dir + "/double_torus_round_iso_on_blocky_id.vtpm", a, b);
  for(const std::string& name : maps) {
    SMT::Vertex_to_point_map F = F_id;
    if(name == "full_twist") {
      F = SMT::IO::read_vertex_to_point_map(dir + "/double_torus_round_iso_on_blocky_full_twist.vtpm", a, b);
    } else if(name.size() == 2 && name[0] == 'T') {
      F = SMT::dehn_twist_of_map(F_id, basis_b, name[1] - '0', 1, rings);
    } else if(name != "id") {
      std::cerr << "benchmark_layout_transfer: unknown map '" << name << "'" << std::endl;
      return 1;
    }
    const std::vector<int> lm_b = SMT::transferred_landmarks(on_a.embedding, F);
    const SMT::Layout_embedding start_b = SMT::make_layout_embedding(b, layout, std::vector<std::size_t>(lm_b.begin(), lm_b.end()));
    Run plain, projected;
    for(int r = 0; r < repetitions; ++r) {
      // Alternate the two so that machine noise affects both alike.
      for(const SMT::Cover_search_bound bound : {SMT::Cover_search_bound::distance, SMT::Cover_search_bound::projected}) {
        if(only_projected && bound == SMT::Cover_search_bound::distance) continue;
        SMT::Layout_transfer_options o;
        o.bound = bound;
        o.max_states = static_cast<std::size_t>(max_states);
        o.compare_with_shortest_paths = false;
        o.order_by_image_length = order_by_length;
        o.restarts = restarts;
        Run run;
        run.result = SMT::transfer_layout(on_a.embedding, basis_a, F, basis_b, start_b, o);
        run.seconds = run.result.time_s;
        Run& best = bound == SMT::Cover_search_bound::distance ? plain : projected;
        if(run.seconds < best.seconds) best = run;
      }
    }
    std::cout << "{\"map\":\"" << name << "\",\"rings\":" << rings << ",\"projected\":" << json_run(projected);
    if(!only_projected)
      std::cout << ",\"plain\":" << json_run(plain) << ",\"state_ratio\":"
                << static_cast<double>(projected.result.search.states) / static_cast<double>(std::max<std::uint64_t>(1, plain.result.search.states))
                << ",\"time_ratio\":" << projected.seconds / plain.seconds;
    std::cout << "}" << std::endl;
  }
  return 0;
}
