// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Speed of the greedy layout embedding baselines with candidate reuse (issue 7,
// `Greedy_settings::reuse_candidates`) against the reference that recomputes every candidate
// path in every round, both run in this process on the same instance: one TSV row per method
// with both times, their ratio, the path searches and settled nodes (machine-independent
// work) and whether the two runs are identical (paths, insertion order, refined mesh, cost).
#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/greedy_embedding.h>

#include "smt_layout_input.h"
#include "smt_random_landmarks.h"
#include "smt_tool.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace SMT = CGAL::Surface_map_topology;

namespace {

const char* usage =
    "usage: benchmark_greedy_reuse --target T --layout L (--landmarks F | --random-landmarks SEED) [options]\n"
    "Runs each greedy method twice on one instance, without and with candidate reuse, and prints\n"
    "one TSV row per method (times, ratio, searches, settled nodes, costs, identical or not).\n"
    "  --target T              target triangle mesh\n"
    "  --layout L              layout polygon mesh\n"
    "  --landmarks F           landmark file (one target vertex index per layout vertex)\n"
    "  --random-landmarks SEED distinct random target vertices drawn with std::mt19937(SEED) as the\n"
    "                          layout benchmark's 'random:SEED' (same instances as its manifest)\n"
    "  --methods LIST          comma-separated among greedy,praun,kraevoy,schreiner (default all)\n"
    "  --path-model P          refined (default) or original\n"
    "  --time-limit S          seconds per run (default: none)\n"
    "  --name N                instance name for the rows (default: the target file)\n"
    "  --quiet                 no progress on stderr\n"
    "  --help                  this text\n"
    "Exit codes: 0 all runs identical, 1 usage or input error, 2 some run differs.";

bool same_run(const SMT::Greedy_result& a, const SMT::Greedy_result& b) {
  return a.success == b.success && a.status == b.status && a.cost == b.cost && a.embedding.paths() == b.embedding.paths() &&
         a.embedding.insertion_sequence() == b.embedding.insertion_sequence() && a.embedding.mesh().to == b.embedding.mesh().to;
}

SMT::Greedy_method method_of(const std::string& name) {
  for(SMT::Greedy_method m : {SMT::Greedy_method::shortest_first, SMT::Greedy_method::praun, SMT::Greedy_method::kraevoy,
                              SMT::Greedy_method::schreiner})
    if(name == SMT::greedy_method_name(m)) return m;
  throw smt_tool::Usage_error("unknown method '" + name + "' (expected greedy, praun, kraevoy or schreiner)");
}

using smt_tool::random_landmarks;

int run(int argc, char** argv) {
  const smt_tool::Arguments args(argc, argv, {"--help", "-h", "--quiet"},
                                 {"--target", "--layout", "--landmarks", "--random-landmarks", "--methods", "--path-model",
                                  "--time-limit", "--name"});
  if(args.flag("--help") || args.flag("-h")) {
    std::cout << usage << std::endl;
    return smt_tool::success;
  }
  if(!args.positional().empty()) throw smt_tool::Usage_error("unexpected argument '" + args.positional().front() + "'");
  const std::string target_file = args.value("--target"), layout_file = args.value("--layout");
  if(target_file.empty() || layout_file.empty()) throw smt_tool::Usage_error("--target and --layout are required");
  if(args.value("--landmarks").empty() == args.value("--random-landmarks").empty())
    throw smt_tool::Usage_error("give exactly one of --landmarks and --random-landmarks");
  const std::string model = args.value("--path-model", "refined");
  if(model != "refined" && model != "original") throw smt_tool::Usage_error("unknown --path-model '" + model + "'");
  std::vector<SMT::Greedy_method> methods;
  {
    std::istringstream list(args.value("--methods", "greedy,praun,kraevoy,schreiner"));
    for(std::string m; std::getline(list, m, ',');) methods.push_back(method_of(m));
  }
  const bool quiet = args.flag("--quiet");
  const smt_tool::Layout_mesh target = smt_tool::read_layout_mesh(target_file, "target");
  const smt_tool::Layout_mesh layout = smt_tool::read_layout_mesh(layout_file, "layout");
  const std::vector<std::size_t> lm =
      args.value("--landmarks").empty()
          ? random_landmarks(num_vertices(target), num_vertices(layout), static_cast<unsigned>(args.integer("--random-landmarks", 0)))
          : smt_tool::read_landmark_file(args.value("--landmarks"));
  SMT::Layout_embedding_options opt;
  opt.check_orientation = false;  // landmarks need not resemble the layout's geometry
  const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, lm, opt);
  const std::string name = args.value("--name", target_file);
  std::cout << "instance\tmethod\ttarget_vertices\tlayout_edges\tstatus\tcost_reference\tcost_reuse\tidentical\ttime_reference_s\t"
               "time_reuse_s\ttime_ratio\tsearches_reference\tsearches_reuse\treused\tsettled_reference\tsettled_reuse\tsettled_ratio\n";
  bool all_same = true;
  for(SMT::Greedy_method m : methods) {
    SMT::Greedy_settings gs;
    gs.path_model = model == "original" ? SMT::Path_model::original_midpoints : SMT::Path_model::refined_midpoints;
    gs.time_limit = args.number("--time-limit", std::numeric_limits<double>::infinity());
    SMT::Greedy_result r[2];
    for(int k = 0; k < 2; ++k) {
      gs.reuse_candidates = k == 1;
      r[k] = SMT::greedy_embedding(M0, m, gs);
      if(!quiet)
        std::cerr << name << " " << SMT::greedy_method_name(m) << (k ? " reuse: " : " reference: ") << r[k].status << ", "
                  << r[k].time_s << " s" << std::endl;
    }
    const bool same = same_run(r[0], r[1]);
    all_same = all_same && same;
    std::cout << std::setprecision(6) << name << "\t" << SMT::greedy_method_name(m) << "\t" << M0.original_target().number_of_vertices()
              << "\t" << M0.number_of_layout_edges() << "\t" << r[1].status << "\t" << r[0].cost << "\t" << r[1].cost << "\t"
              << (same ? "yes" : "NO") << "\t" << r[0].time_s << "\t" << r[1].time_s << "\t" << r[0].time_s / r[1].time_s << "\t"
              << r[0].path_searches << "\t" << r[1].path_searches << "\t" << r[1].reused_candidates << "\t" << r[0].settled_nodes
              << "\t" << r[1].settled_nodes << "\t"
              << static_cast<double>(r[0].settled_nodes) / static_cast<double>(std::max<std::size_t>(1, r[1].settled_nodes))
              << std::endl;
  }
  return all_same ? smt_tool::success : smt_tool::no_solution;
}

} // namespace

int main(int argc, char** argv) { return smt_tool::run("benchmark_greedy_reuse", usage, [&] { return run(argc, argv); }); }
