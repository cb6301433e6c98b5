// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Layout embedding benchmark driver (thesis 4.5): runs the instances of a manifest with the
// branch-and-bound optimizer (4.4), its ablation configurations and the greedy baselines,
// writes one TSV row per instance and method, and prints a summary table.
//
// Manifest: one instance per line, tab- or space-separated, '#' starts a comment:
//   name  family  target  layout  landmarks
// target "cgal:NAME" is NAME.off among CGAL's sample meshes, other paths are relative to the
// manifest; landmarks "random:SEED" (distinct random target vertices, std::mt19937),
// "extremal" (layout positions scaled to the target's bounding box, nearest vertices: the same
// semantic corners on every mesh of a collection, family F3), or "file:PATH" (PATH relative to
// the manifest: one target vertex index per line, in layout vertex order).
//
// Methods: greedy, praun, kraevoy, schreiner, bnb (all features, greedy init, default
// threads), bnb_t1 / bnb_t2 (one / two threads), bnb_thesis (the configuration of the thesis and
// its public code: one thread, `Path_model::refined_midpoints`, greedy methods run to their end
// before the search; the root bounds of issue 7 need the other path model, so they are off; no
// ":original" suffix), bnb_euclid (straight-line A* heuristic instead of the landmark distances),
// bnb_nocomplete (no completion of dead ends), bnb_nocap (candidate
// searches not capped at the pruning threshold), bnb_nocachecap / bnb_cachecap0 (candidate path
// cache without cap / with cap 0), bnb_bbN (every N-th pop by smallest bound, N = 0: never),
// bnb_improve (`improve_incumbents`), bnb_lagN (N evaluations of the Lagrangian bound at the
// root, `lagrangian_root_iterations`; bnb_lag0: off), bnb_lagsN (N evaluations at popped states
// near the pruning threshold, `lagrangian_state_iterations`), bnb_crossN (N evaluations of the
// face-capacity Lagrangian relaxation at the root, `crossing_lagrangian_iterations`), bnb_rot /
// bnb_rotN (rotation bound at the root with first steps / with disks of up to N rings,
// `rotation_bound_rings`; bnb_rot0: off), bnb_rotsN (the disk part in every state too,
// `rotation_bound_every_state`), bnb_ascN (N evaluations of the combined ascent at the root,
// `rotation_ascent_iterations`), bnb_lnst (large-neighbourhood search on the incumbent,
// `neighbourhood_search`, started by its trigger), bnb_nolns (without it, as bnb), bnb_lns /
// bnb_lnsN (that search from the root, `neighbourhood_from_root`, with `neighbourhood_share` N
// percent; bnb_lns: the default share), bnb_lnsqN (its trigger at a queue of N states,
// `neighbourhood_trigger_queue`), bnb_lnscN (its base compacted above N times the original
// vertices, `neighbourhood_compact_above`), bnb_ils / bnb_ilsseedN (bnb_lns with kicks out of
// its local optima, `neighbourhood_kicks`, seed N `neighbourhood_kick_seed`), bnb_ilsringsN
// (kicks of N rings, `neighbourhood_kick_rings`), bnb_ilsaccN (kicks from a base within N per
// mille of the best, `neighbourhood_kick_accept`), bnb_nocyc (without the separating-cycle bound,
// `use_separating_cycle_bound`), bnb_cycN (its cycles around vertex sets of up to N vertices,
// `separating_cycle_set_size`), bnb_cycwN (N thousand settled states per cycle search,
// `separating_cycle_work`),
// variants joined by "+" (bnb_lags5+bb2: both settings), and the
// ablation configurations of Fig. 4.13,
// all without greedy initialization as in the thesis: abl_full, abl_nohash, abl_nodelay,
// abl_nomixed, abl_nobounds, abl_nocache. A suffix ":original" or ":refined" selects the path
// model (SMT::Path_model) of any method; without it each method uses its library default.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/branch_and_bound.h>
#include <CGAL/Surface_map_topology/greedy_embedding.h>
#include <CGAL/Surface_map_topology/validate_embedding.h>

#include "smt_layout_input.h" // read_landmark_file
#include "smt_random_landmarks.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace SMT = CGAL::Surface_map_topology;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {

const char* usage =
    "usage: benchmark_layout_embedding --manifest F [options]\n"
    "  --manifest F      instance list (see the header of this file)\n"
    "  --time-limit S    seconds per instance and method (default 60)\n"
    "  --gap G           relative gap tolerance of bnb (default 0.01)\n"
    "  --methods LIST    comma-separated (default bnb,greedy,praun,kraevoy,schreiner);\n"
    "                    also bnb_t1, bnb_t2, bnb_euclid, bnb_nocomplete, bnb_nocap, bnb_nocachecap, bnb_cachecap0, bnb_bbN\n"
    "                    (N: best_bound_interval), bnb_thesis (the thesis' configuration: one\n"
    "                    thread, refined path model, greedy methods before the search),\n"
    "                    bnb_improve (reordered replays of incumbents),\n"
    "                    bnb_crossN (N evaluations of the face-capacity relaxation at the root),\n"
    "                    bnb_rot / bnb_rotN (rotation bound at the root, first steps / disks of N rings),\n"
    "                    bnb_rotsN (as bnb_rotN, and the disk part in every state),\n"
    "                    bnb_ascN (N evaluations of the combined ascent at the root),\n"
    "                    bnb_lnst (large-neighbourhood search on incumbents, started by its trigger),\n"
    "                    bnb_nolns (without it, as bnb), bnb_lns / bnb_lnsN (that search from the\n"
    "                    root, N: share of the searches in percent), bnb_lnsqN (its trigger at a\n"
    "                    queue of N states),\n"
    "                    bnb_lnscN (its base compacted above N times the target's vertices),\n"
    "                    bnb_ils / bnb_ilsseedN (bnb_lns with kicks out of its local optima,\n"
    "                    iterated local search; N: their seed), bnb_ilsringsN (kicks of N\n"
    "                    rings), bnb_ilsaccN (kicks from a base within N per mille of the best),\n"
    "                    bnb_lagN (N: lagrangian_root_iterations, 0: off), bnb_lagsN (N:\n"
    "                    lagrangian_state_iterations), bnb_nocyc (no separating-cycle bound),\n"
    "                    bnb_cycN (its cycles around up to N layout vertices), bnb_cycwN (N\n"
    "                    thousand settled states per cycle search); variants join\n"
    "                    with '+' (bnb_lags5+bb2)\n"
    "                    and abl_full,abl_nohash,abl_nodelay,abl_nomixed,abl_nobounds,abl_nocache;\n"
    "                    METHOD:original or METHOD:refined selects the path model\n"
    "  --shard K/N       run the instances with index i % N == K (0-based)\n"
    "  --output F.tsv    TSV output (default: stdout only)\n"
    "  --only NAME,...   run only these instances\n"
    "  --progress        bnb progress on stderr\n"
    "  --max-states N    stop bnb after N expanded states (fixed work for speed comparisons)\n";

struct Instance {
  std::string name, family, target, layout, landmarks;
};

std::string dir_of(const std::string& p) {
  const auto k = p.find_last_of('/');
  return k == std::string::npos ? std::string() : p.substr(0, k + 1);
}

std::vector<Instance> read_manifest(const std::string& path) {
  std::ifstream in(path);
  if(!in) throw SMT::File_error("cannot open manifest " + path);
  std::vector<Instance> out;
  std::string line;
  int ln = 0;
  while(std::getline(in, line)) {
    ++ln;
    const auto h = line.find('#');
    if(h != std::string::npos) line.resize(h);
    std::istringstream ss(line);
    Instance I;
    if(!(ss >> I.name)) continue;
    if(!(ss >> I.family >> I.target >> I.layout >> I.landmarks))
      throw SMT::File_error(path + ":" + std::to_string(ln) + ": expected 5 fields: name family target layout landmarks");
    const std::string d = dir_of(path);
    if(I.target.rfind("cgal:", 0) == 0) I.target = std::string(SMT_CGAL_MESH_DIR) + "/" + I.target.substr(5) + ".off";
    else if(I.target[0] != '/') I.target = d + I.target;
    if(I.layout[0] != '/') I.layout = d + I.layout;
    if(I.landmarks.rfind("file:", 0) == 0 && I.landmarks.size() > 5 && I.landmarks[5] != '/') I.landmarks = "file:" + d + I.landmarks.substr(5);
    out.push_back(I);
  }
  return out;
}

Mesh read_mesh(const std::string& path) {
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t>> polys;
  if(!CGAL::IO::read_polygon_soup(path, pts, polys) || pts.empty()) throw SMT::File_error("cannot read mesh " + path);
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, m);
  return m;
}

/// Landmarks spec "file:PATH" (PATH relative to the manifest, resolved by read_manifest): the
/// landmark file format of the tools (smt_tool::read_landmark_file), one landmark per layout
/// vertex, distinct and in range.
std::vector<std::size_t> landmarks_from_file(const Instance& I, std::size_t nt, std::size_t nl) {
  const std::string path = I.landmarks.substr(5);
  const std::vector<std::size_t> lm = smt_tool::read_landmark_file(path);
  for(std::size_t i = 0; i < lm.size(); ++i) {
    if(lm[i] >= nt)
      throw SMT::File_error(path + ": landmark " + std::to_string(i) + ": vertex index " + std::to_string(lm[i]) +
                            " out of range [0, " + std::to_string(nt) + ")");
    if(std::find(lm.begin(), lm.begin() + i, lm[i]) != lm.begin() + i)
      throw SMT::File_error(path + ": landmark " + std::to_string(i) + ": vertex " + std::to_string(lm[i]) +
                            " is already the landmark of an earlier layout vertex");
  }
  if(lm.size() != nl)
    throw SMT::File_error(path + ": " + std::to_string(lm.size()) + " landmarks, expected one per layout vertex (" + std::to_string(nl) + ")");
  return lm;
}

std::vector<std::size_t> landmarks_for(const Instance& I, const Mesh& target, const Mesh& layout) {
  const std::size_t nt = num_vertices(target), nl = num_vertices(layout);
  if(I.landmarks.rfind("random:", 0) == 0)
    return smt_tool::random_landmarks(nt, nl, static_cast<unsigned>(std::stoul(I.landmarks.substr(7))));
  if(I.landmarks == "extremal") {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for(auto v : vertices(target))
      for(int j = 0; j < 3; ++j) {
        lo[j] = std::min(lo[j], target.point(v)[j]);
        hi[j] = std::max(hi[j], target.point(v)[j]);
      }
    Mesh moved = layout;
    for(auto v : vertices(moved)) {
      const Point& p = moved.point(v);
      double q[3];
      for(int j = 0; j < 3; ++j) q[j] = 0.5 * (lo[j] + hi[j]) + p[j] * (hi[j] - lo[j]);
      moved.point(v) = Point(q[0], q[1], q[2]);
    }
    return SMT::match_landmarks_by_position(target, moved);
  }
  if(I.landmarks.rfind("file:", 0) == 0) return landmarks_from_file(I, nt, nl);
  throw SMT::Invalid_input("instance " + I.name + ": unknown landmark spec '" + I.landmarks +
                           "' (expected random:SEED, extremal or file:PATH)");
}

/// Peak resident set size of the process in MB since the last reset (Linux; 0 elsewhere).
double peak_rss_mb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while(in >> key) {
    if(key == "VmHWM:") {
      double kb;
      in >> kb;
      return kb / 1024.0;
    }
  }
  return 0;
}
void reset_peak_rss() {
  std::ofstream out("/proc/self/clear_refs");
  if(out) out << "5";
}

struct Row {
  std::string instance, family, method, status;
  int target_vertices = 0, layout_edges = 0;
  double cost = NAN, lower_bound = NAN, gap = NAN, time_to_best = NAN, time = NAN, memory = 0, rss = 0;
  bool proven = false, valid = false;
  std::size_t states = 0, generated = 0, dead_ends = 0, bound_decreases = 0;
  std::string path_model;
  double greedy_time = 0;  // bnb: seconds of the greedy initialization
  // bnb: root bounds (candidate sum, Lagrangian), Lagrangian searches and seconds
  double root_candidate_bound = NAN, root_lagrangian_bound = NAN, lagrangian_time = 0;
  std::size_t lagrangian_searches = 0;
  std::string profile;  // bnb: seconds in rebuild/insert/candidates/conflicts/closure
};

std::string num(double x, int prec = 6) {
  if(!std::isfinite(x)) return "nan";
  std::ostringstream o;
  o << std::setprecision(prec) << x;
  return o.str();
}

double median(std::vector<double> v) {
  if(v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

bool is_bnb(const std::string& m) { return m.rfind("bnb", 0) == 0 || m.rfind("abl_", 0) == 0; }

std::size_t max_states = 0;  // --max-states

Row run(const Instance& I, const SMT::Layout_embedding& M0, const std::string& method_arg, double time_limit, double gap, bool progress) {
  Row row;
  row.instance = I.name;
  row.family = I.family;
  row.method = method_arg;
  // Optional ":original" / ":refined" suffix: the path model.
  std::string method = method_arg;
  bool model_given = false;
  SMT::Path_model model = SMT::Path_model::original_midpoints;
  const auto colon = method_arg.find(':');
  if(colon != std::string::npos) {
    method = method_arg.substr(0, colon);
    const std::string m = method_arg.substr(colon + 1);
    if(m == "original") model = SMT::Path_model::original_midpoints;
    else if(m == "refined") model = SMT::Path_model::refined_midpoints;
    else throw SMT::Invalid_input("unknown path model '" + m + "' in method " + method_arg);
    model_given = true;
  }
  row.target_vertices = M0.original_target().number_of_vertices();
  row.layout_edges = M0.number_of_layout_edges();
  reset_peak_rss();
  const auto t0 = std::chrono::steady_clock::now();
  SMT::Layout_embedding result;
  if(is_bnb(method)) {
    SMT::Branch_and_bound_settings s;
    s.time_limit = time_limit;
    s.relative_gap = gap;
    s.progress = progress;
    s.max_states = max_states;
    if(model_given) s.path_model = model;
    // Variants combine with "+": bnb_lags5+bb2 is bnb_lags5 with the setting of bnb_bb2.
    std::stringstream parts(method);
    std::string part;
    bool first_part = true;
    while(std::getline(parts, part, '+')) {
      if(!first_part) part = "bnb_" + part;
      first_part = false;
      if(part == "bnb_t1") s.threads = 1;
      else if(part == "bnb_thesis") {
        // The configuration of the thesis and of its public code (4.4): one thread, the thesis'
        // path model, the greedy methods run to their end before the search starts. In the sound
        // model the root bounds of issue 7 would be on, so that would not be the thesis' search.
        if(model_given && model != SMT::Path_model::refined_midpoints)
          throw SMT::Invalid_input("method " + method_arg + ": bnb_thesis runs in the thesis' path model (refined), not " +
                                   SMT::path_model_name(model));
        s.threads = 1;
        s.path_model = SMT::Path_model::refined_midpoints;
        s.greedy_time_fraction = 1.0;
      }
      else if(part == "bnb_t2") s.threads = 2;
      else if(part == "bnb_euclid") s.use_landmark_heuristic = false;
      else if(part == "bnb_nocomplete") s.complete_dead_ends = false;
      else if(part == "bnb_nocap") s.capped_searches = false;
      else if(part == "bnb_nocachecap") s.candidate_cache_mb = std::numeric_limits<double>::infinity();
      else if(part == "bnb_cachecap0") s.candidate_cache_mb = 0;
      else if(part.rfind("bnb_bb", 0) == 0 && part.size() > 6 && part.find_first_not_of("0123456789", 6) == std::string::npos)
        s.best_bound_interval = static_cast<std::size_t>(std::stoul(part.substr(6)));
      else if(part == "bnb_improve") s.improve_incumbents = true;
      else if(part == "bnb_nolns") s.neighbourhood_search = false;
      else if(part == "bnb_lnst") s.neighbourhood_search = true;
      else if(part == "bnb_lns") s.neighbourhood_search = s.neighbourhood_from_root = true;
      else if(part == "bnb_ils") s.neighbourhood_search = s.neighbourhood_from_root = s.neighbourhood_kicks = true;
      else if(part.rfind("bnb_ilsrings", 0) == 0 && part.size() > 12 && part.find_first_not_of("0123456789", 12) == std::string::npos) {
        s.neighbourhood_search = s.neighbourhood_from_root = s.neighbourhood_kicks = true;
        s.neighbourhood_kick_rings = std::stoi(part.substr(12));
      }
      else if(part.rfind("bnb_ilsacc", 0) == 0 && part.size() > 10 && part.find_first_not_of("0123456789", 10) == std::string::npos) {
        s.neighbourhood_search = s.neighbourhood_from_root = s.neighbourhood_kicks = true;
        s.neighbourhood_kick_accept = std::stoi(part.substr(10)) / 1000.0;
      }
      else if(part.rfind("bnb_ilsseed", 0) == 0 && part.size() > 11 && part.find_first_not_of("0123456789", 11) == std::string::npos) {
        s.neighbourhood_search = s.neighbourhood_from_root = s.neighbourhood_kicks = true;
        s.neighbourhood_kick_seed = std::stoull(part.substr(11));
      }
      else if(part == "bnb_lnsorig") {
        s.neighbourhood_search = s.neighbourhood_from_root = true;
        s.neighbourhood_path_model = SMT::Path_model::original_midpoints;
      }
      else if(part.rfind("bnb_lns", 0) == 0 && part.size() > 7 && part.find_first_not_of("0123456789", 7) == std::string::npos) {
        s.neighbourhood_search = s.neighbourhood_from_root = true;
        s.neighbourhood_share = std::stoi(part.substr(7)) / 100.0;
      }
      else if(part.rfind("bnb_lnsc", 0) == 0 && part.size() > 8 && part.find_first_not_of("0123456789", 8) == std::string::npos) {
        s.neighbourhood_search = true;
        s.neighbourhood_compact_above = std::stoi(part.substr(8));
      }
      else if(part.rfind("bnb_lnsq", 0) == 0 && part.size() > 8 && part.find_first_not_of("0123456789", 8) == std::string::npos) {
        s.neighbourhood_search = true;
        s.neighbourhood_trigger_queue = static_cast<std::size_t>(std::stoul(part.substr(8)));
      }
      else if(part.rfind("bnb_lag", 0) == 0 && part.size() > 7 && part.find_first_not_of("0123456789", 7) == std::string::npos)
        s.lagrangian_root_iterations = std::stoi(part.substr(7));
      else if(part.rfind("bnb_lags", 0) == 0 && part.size() > 8 && part.find_first_not_of("0123456789", 8) == std::string::npos)
        s.lagrangian_state_iterations = std::stoi(part.substr(8));
      else if(part.rfind("bnb_rots", 0) == 0 && part.size() > 8 && part.find_first_not_of("0123456789", 8) == std::string::npos) {
        s.rotation_bound_rings = std::stoi(part.substr(8));
        s.rotation_bound_every_state = true;
      }
      else if(part.rfind("bnb_asc", 0) == 0 && part.size() > 7 && part.find_first_not_of("0123456789", 7) == std::string::npos)
        s.rotation_ascent_iterations = std::stoi(part.substr(7));
      else if(part == "bnb_rot") s.rotation_bound_rings = 1;
      else if(part.rfind("bnb_rot", 0) == 0 && part.size() > 7 && part.find_first_not_of("0123456789", 7) == std::string::npos)
        s.rotation_bound_rings = std::stoi(part.substr(7));
      else if(part == "bnb_nocyc") s.use_separating_cycle_bound = false;
      else if(part.rfind("bnb_cycw", 0) == 0 && part.size() > 8 && part.find_first_not_of("0123456789", 8) == std::string::npos)
        s.separating_cycle_work = static_cast<std::size_t>(std::stoul(part.substr(8))) * 1000;
      else if(part.rfind("bnb_cyc", 0) == 0 && part.size() > 7 && part.find_first_not_of("0123456789", 7) == std::string::npos)
        s.separating_cycle_set_size = std::stoi(part.substr(7));
      else if(part.rfind("bnb_cross", 0) == 0 && part.size() > 9 && part.find_first_not_of("0123456789", 9) == std::string::npos)
        s.crossing_lagrangian_iterations = std::stoi(part.substr(9));
      else if(part.rfind("abl_", 0) == 0) {
        s.greedy_initialization = false;  // as in the thesis' ablation study
        if(part == "abl_nohash") s.use_hashing = false;
        else if(part == "abl_nodelay") s.use_delayed_insertions = false;
        else if(part == "abl_nomixed") s.use_mixed_priority = false;
        else if(part == "abl_nobounds") s.use_candidate_path_bounds = false;
        else if(part == "abl_nocache") s.cache_candidate_paths = false;
        else if(part != "abl_full") throw SMT::Invalid_input("unknown method " + method_arg);
      } else if(part != "bnb") throw SMT::Invalid_input("unknown method " + method_arg);
    }
    row.path_model = SMT::path_model_name(s.path_model);
    const SMT::Branch_and_bound_result r = SMT::branch_and_bound_embedding(M0, s);
    row.status = r.status;
    row.cost = r.found ? r.cost : NAN;
    row.lower_bound = r.lower_bound;
    row.gap = r.gap;
    row.proven = r.proven;
    row.time_to_best = r.found ? r.time_to_best_s : NAN;
    row.states = r.states_explored;
    row.generated = r.states_generated;
    row.greedy_time = r.greedy_time_s;
    row.dead_ends = r.dead_ends;
    row.bound_decreases = r.bound_decreases;
    row.root_candidate_bound = r.root_candidate_bound;
    row.root_lagrangian_bound = r.root_lagrangian_bound;
    row.lagrangian_searches = r.lagrangian_searches;
    row.lagrangian_time = r.lagrangian_time_s;
    row.memory = r.peak_memory_mb;
    std::ostringstream prof;
    prof << std::setprecision(3) << "rebuild " << r.time_rebuild_s << " insert " << r.time_insert_s << " cand " << r.time_candidates_s
         << " conf " << r.time_conflicts_s << " close " << r.time_closure_s << " greedy " << r.greedy_time_s << " searches " << r.path_searches << " settled " << r.settled_nodes
         << " reused " << r.reused_candidates << " capped " << r.capped_searches << " completions " << r.dead_end_completions << " improvements " << r.improvements << " unrealizable " << r.unrealizable << " late_greedy " << r.late_greedy
         << " dropped_caches " << r.dropped_caches << " recomputed " << r.recomputed_candidates << " peak_queue " << r.peak_queue
         << std::setprecision(10) << " root_cand " << r.root_candidate_bound << " root_lag " << r.root_lagrangian_bound << std::setprecision(3)
         << " lag_searches " << r.lagrangian_searches << " lag_time " << r.lagrangian_time_s << " lag_states " << r.lagrangian_states
         << " lag_pruned " << r.lagrangian_pruned
         << std::setprecision(8) << " root_crossing_bound " << r.root_crossing_bound << " root_rotation_bound " << r.root_rotation_bound
         << std::setprecision(3) << " crossing_searches " << r.crossing_searches << " crossing_time " << r.crossing_time_s
         << std::setprecision(8) << " root_ascent_bound " << r.root_rotation_ascent_bound << std::setprecision(3) << " ascent_time "
         << r.rotation_ascent_time_s << std::setprecision(8) << " root_cycle_bound " << r.root_cycle_bound << std::setprecision(3) << " cycle_time "
         << r.cycle_bound_time_s << " cycles " << r.cycle_bound_cycles << " cycles_used " << r.cycle_bound_cycles_used << " cycles_capped " << r.cycle_bound_capped
         << " cycles_complete " << r.cycle_bound_complete
         << " lns_improvements " << r.neighbourhood_improvements << " lns_tried " << r.neighbourhoods_tried << " lns_searches "
         << r.neighbourhood_searches << " lns_rejected " << r.neighbourhood_rejected << " lns_kicks " << r.neighbourhood_kicks << " lns_start "
         << (r.neighbourhood_started ? std::to_string(r.neighbourhood_start_states) : std::string("-")) << " best_source " << r.best_source
         << " ub_events";
    // The incumbent's and the bound's histories: time, value (and source) of every change.
    for(const SMT::Bound_event& ev : r.upper_bound_events)
      prof << ' ' << std::setprecision(4) << ev.time_s << ':' << std::setprecision(8) << ev.value << ':' << ev.source;
    prof << " lb_events";
    for(const SMT::Bound_event& ev : r.lower_bound_events)
      prof << ' ' << ev.states << ':' << std::setprecision(8) << ev.value;
    row.profile = prof.str();
    result = r.embedding;
  } else {
    SMT::Greedy_method gm;
    if(method == "greedy") gm = SMT::Greedy_method::shortest_first;
    else if(method == "praun") gm = SMT::Greedy_method::praun;
    else if(method == "kraevoy") gm = SMT::Greedy_method::kraevoy;
    else if(method == "schreiner") gm = SMT::Greedy_method::schreiner;
    else throw SMT::Invalid_input("unknown method " + method);
    SMT::Greedy_settings gs;
    gs.time_limit = time_limit;
    if(model_given) gs.path_model = model;
    row.path_model = SMT::path_model_name(gs.path_model);
    const SMT::Greedy_result r = SMT::greedy_embedding(M0, gm, gs);
    row.status = r.success ? "ok" : "failed";
    // For the dead-end share, a greedy run is one state, and a dead end if it ended in one.
    row.generated = r.success ? 1 : 0;
    row.dead_ends = r.status.rfind("dead end", 0) == 0 ? 1 : 0;
    row.cost = r.success ? r.cost : NAN;
    row.time_to_best = r.success ? r.time_s : NAN;
    result = r.embedding;
  }
  row.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  row.rss = peak_rss_mb();
  if(std::isfinite(row.cost)) {
    const SMT::Embedding_validation v = SMT::validate_embedding(result);
    row.valid = v.valid && v.complete;
    if(!row.valid) row.status += ",INVALID";
  }
  return row;
}

} // namespace

int main(int argc, char** argv) {
  std::string manifest, output, methods_arg = "bnb,greedy,praun,kraevoy,schreiner", only;
  double time_limit = 60, gap = 0.01;
  int shard_k = 0, shard_n = 1;
  bool progress = false;
  try {
    for(int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if(i + 1 >= argc) throw SMT::Invalid_input("option " + a + " needs a value");
        return argv[++i];
      };
      if(a == "--manifest") manifest = value();
      else if(a == "--time-limit") time_limit = std::stod(value());
      else if(a == "--gap") gap = std::stod(value());
      else if(a == "--methods") methods_arg = value();
      else if(a == "--output") output = value();
      else if(a == "--only") only = "," + value() + ",";
      else if(a == "--progress") progress = true;
      else if(a == "--max-states") max_states = static_cast<std::size_t>(std::stoul(value()));
      else if(a == "--shard") {
        const std::string v = value();
        const auto slash = v.find('/');
        if(slash == std::string::npos) throw SMT::Invalid_input("--shard needs K/N");
        shard_k = std::stoi(v.substr(0, slash));
        shard_n = std::stoi(v.substr(slash + 1));
        if(shard_n < 1 || shard_k < 0 || shard_k >= shard_n) throw SMT::Invalid_input("--shard K/N needs 0 <= K < N");
      } else if(a == "--help" || a == "-h") { std::cout << usage; return 0; }
      else throw SMT::Invalid_input("unknown option " + a);
    }
    if(manifest.empty()) throw SMT::Invalid_input("--manifest is required");
    std::vector<std::string> methods;
    {
      std::stringstream ss(methods_arg);
      std::string m;
      while(std::getline(ss, m, ',')) if(!m.empty()) methods.push_back(m);
    }
    const std::vector<Instance> all = read_manifest(manifest);
    std::vector<Row> rows;
    std::ofstream tsv;
    const char* header = "instance\tfamily\tmethod\ttarget_vertices\tlayout_edges\tcost\tlower_bound\tgap\tproven\ttime_to_best_s\ttime_s\tstates\tpeak_memory_mb\tpeak_rss_mb\tvalid\tstatus\t"
                         "path_model\tstates_generated\tdead_ends\tbound_decreases\troot_candidate_bound\troot_lagrangian_bound\tlagrangian_searches\t"
                         "lagrangian_time_s\n";
    if(!output.empty()) {
      tsv.open(output + ".part");
      if(!tsv) throw SMT::File_error("cannot write " + output);
      tsv << header;
    }
    std::map<std::string, Mesh> meshes;
    for(std::size_t i = 0; i < all.size(); ++i) {
      if(static_cast<int>(i % static_cast<std::size_t>(shard_n)) != shard_k) continue;
      const Instance& I = all[i];
      if(!only.empty() && only.find("," + I.name + ",") == std::string::npos) continue;
      if(!meshes.count(I.target)) {
        std::ifstream probe(I.target);
        if(!probe) { std::cerr << "skip " << I.name << ": missing " << I.target << std::endl; continue; }
        meshes[I.target] = read_mesh(I.target);
      }
      const Mesh& target = meshes[I.target];
      const Mesh layout = read_mesh(I.layout);
      SMT::Layout_embedding_options opt;
      opt.check_orientation = false;  // random landmarks need not follow the layout geometry
      const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, landmarks_for(I, target, layout), opt);
      for(const std::string& m : methods) {
        const Row r = run(I, M0, m, time_limit, gap, progress);
        std::cerr << std::left << std::setw(28) << r.instance << std::setw(13) << r.method << " cost " << std::setw(10) << num(r.cost)
                  << " lb " << std::setw(10) << num(r.lower_bound) << " gap " << std::setw(9) << num(r.gap, 3) << (r.proven ? " proven" : "       ")
                  << " best@" << num(r.time_to_best, 3) << "s total " << num(r.time, 3) << "s states " << r.states << " mem "
                  << num(r.memory, 3) << "MB rss " << num(r.rss, 4) << "MB " << r.status << (r.profile.empty() ? "" : " [" + r.profile + "]")
                  << std::endl;
        if(tsv) {
          tsv << r.instance << '\t' << r.family << '\t' << r.method << '\t' << r.target_vertices << '\t' << r.layout_edges << '\t'
              << num(r.cost, 10) << '\t' << num(r.lower_bound, 10) << '\t' << num(r.gap, 6) << '\t' << (r.proven ? 1 : 0) << '\t'
              << num(r.time_to_best, 4) << '\t' << num(r.time, 4) << '\t' << r.states << '\t' << num(r.memory, 4) << '\t' << num(r.rss, 4)
              << '\t' << (r.valid ? 1 : 0) << '\t' << r.status << '\t' << r.path_model << '\t' << r.generated << '\t' << r.dead_ends
              << '\t' << r.bound_decreases << '\t' << num(r.root_candidate_bound, 10) << '\t' << num(r.root_lagrangian_bound, 10) << '\t'
              << r.lagrangian_searches << '\t' << num(r.lagrangian_time, 4) << '\n';
          tsv.flush();
        }
        rows.push_back(r);
      }
    }
    if(tsv) {
      tsv.close();
      std::rename((output + ".part").c_str(), output.c_str());
    }
    // Summary: per family and method, against the best cost found by any method.
    std::map<std::string, double> best;
    for(const Row& r : rows)
      if(r.valid) best[r.instance] = best.count(r.instance) ? std::min(best[r.instance], r.cost) : r.cost;
    std::vector<std::string> families;
    for(const Row& r : rows)
      if(std::find(families.begin(), families.end(), r.family) == families.end()) families.push_back(r.family);
    std::cout << "family\tmethod\tinstances\tvalid\tproven\tshare_proven\tmedian_time_to_best_s\tmedian_proof_time_s\tmedian_gap\t"
                 "mean_cost_over_best\tmax_cost_over_best\tworse_than_best_greedy\tmax_peak_memory_mb\tmax_peak_rss_mb\t"
                 "dead_end_share\tmedian_search_states_per_s\n";
    for(const std::string& fam : families)
      for(const std::string& m : methods) {
        int n = 0, valid = 0, proven = 0, worse = 0;
        std::vector<double> ttb, tt, gaps, rate;
        double ratio_sum = 0, ratio_max = 0, mem = 0, rss = 0, dead = 0, generated = 0;
        for(const Row& r : rows) {
          if(r.family != fam || r.method != m) continue;
          ++n;
          mem = std::max(mem, r.memory);
          rss = std::max(rss, r.rss);
          dead += static_cast<double>(r.dead_ends);
          generated += static_cast<double>(r.generated + r.dead_ends);
          // Search speed: states per second after the greedy initialization.
          if(is_bnb(r.method) && r.time > r.greedy_time) rate.push_back(static_cast<double>(r.states) / (r.time - r.greedy_time));
          if(!r.valid) continue;
          ++valid;
          if(r.proven) { ++proven; tt.push_back(r.time); }
          ttb.push_back(r.time_to_best);
          if(std::isfinite(r.gap)) gaps.push_back(r.gap);
          const double q = r.cost / best[r.instance];
          ratio_sum += q;
          ratio_max = std::max(ratio_max, q);
          double bg = INFINITY;
          for(const Row& g : rows)
            if(g.instance == r.instance && !is_bnb(g.method) && g.valid) bg = std::min(bg, g.cost);
          if(r.cost > bg * (1 + 1e-12)) ++worse;
        }
        if(n == 0) continue;
        std::cout << fam << '\t' << m << '\t' << n << '\t' << valid << '\t' << proven << '\t' << num(100.0 * proven / n, 3) << "%\t"
                  << num(median(ttb), 3) << '\t' << num(median(tt), 3) << '\t' << num(median(gaps), 3) << '\t'
                  << num(valid ? ratio_sum / valid : NAN, 5) << '\t' << num(ratio_max, 5) << '\t' << worse << '\t' << num(mem, 4) << '\t'
                  << num(rss, 4) << '\t' << (generated > 0 ? num(dead / generated, 3) : std::string("nan")) << '\t' << num(median(rate), 4)
                  << '\n';
      }
    return 0;
  } catch(const std::exception& e) {
    std::cerr << "benchmark_layout_embedding: error: " << e.what() << "\n" << usage;
    return 1;
  }
}
