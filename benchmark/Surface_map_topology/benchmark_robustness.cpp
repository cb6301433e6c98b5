// Robustness of homology inference to map defects, after the protocol of thesis 5.5.2: a
// dense reference map is degraded by geodesic noise (mean displacement as a fraction of the
// bounding-box diagonal), by outliers (a fraction of the samples randomly permuted) or by
// sparsity (only N samples kept), over several seeds; for each level the benchmark reports
// the fraction of seeds whose inferred homology map equals the one of the undegraded map, and
// finally the first level at which it changes.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_synthetic.h"
#include "smt_homology_options.h"
#include "smt_tool.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/infer_homology_map.h>
#include <CGAL/Surface_map_topology/surface_maps.h>

#include <iostream>
#include <sstream>

namespace SMT = CGAL::Surface_map_topology;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

namespace {

const char* const usage =
    "usage: benchmark_robustness [--map-case double_torus_id|bob_tri_on_donut] [--defect noise|outliers|sparsity]\n"
    "                            [--seeds N] [--levels L1,L2,...] [--time-limit S] [--smoothness W]\n"
    "                            [--decades K] [--robust-iterations R] [--center 0|1]\n"
    "                            [--transfer fields|paths|combined|automatic] [--details]\n"
    "Prints one JSON line per level (level, measured, fraction_equal, the seeds that kept the map,\n"
    "mean_time_s) and a summary line with the first level at which the inferred map changed and the\n"
    "last level before it. --smoothness, --decades and --robust-iterations set the map's\n"
    "Interpolation_options smoothness_weight, smoothness_decades (0: no cross-validated choice of\n"
    "the weight) and robust_iterations; --center 0 turns off the named parameter center_fields of\n"
    "infer_homology_map (default 1, as in the library). --transfer sets its named parameter\n"
    "period_transfer: fields (default, as in the library), paths (geodesic cycles between the\n"
    "samples; levels above 32 samples fail), combined (cycles and fields in one objective; levels\n"
    "above 32 samples fail) or automatic (combined for at most 32 samples, else fields);\n"
    "seeds_by_paths counts the seeds on which the cycles were used. --details adds one line per\n"
    "seed with the inferred result\n"
    "(matrices, unconstrained solution, objective).";

std::string reference_path(const std::string& name) { return std::string(SMT_SHARED_DATA_DIR) + "/homology_inference/" + name; }

std::vector<double> parse_levels(const std::string& s) {
  std::vector<double> levels;
  std::stringstream in(s);
  for(std::string item; std::getline(in, item, ',');) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if(item.empty() || end != item.c_str() + item.size()) throw smt_tool::Usage_error("bad level '" + item + "'");
    levels.push_back(x);
  }
  return levels;
}

int run(int argc, char** argv) {
  const smt_tool::Arguments args(argc, argv, {"--help", "-h", "--details"}, {"--map-case", "--defect", "--seeds", "--levels", "--time-limit", "--smoothness",
                                                        "--robust-iterations", "--center", "--decades", "--transfer"});
  if(args.flag("--help") || args.flag("-h")) {
    std::cout << usage << std::endl;
    return 0;
  }
  const std::string map_case = args.value("--map-case", "double_torus_id");
  const std::string defect = args.value("--defect", "noise");
  const int seeds = static_cast<int>(args.integer("--seeds", 5));
  const double time_limit = args.number("--time-limit", 60);
  const auto map_np = SMT::parameters::smoothness_weight(args.number("--smoothness", SMT::Interpolation_options().smoothness_weight));
  std::string source, target, map_file;
  if(map_case == "double_torus_id")
    source = "double_torus_round_iso.obj", target = "double_torus_blocky.obj", map_file = "double_torus_round_iso_on_blocky_id.vtpm";
  else if(map_case == "bob_tri_on_donut")
    source = "bob_tri.obj", target = "donut.obj", map_file = "bob_tri_on_donut.vtpm";
  else
    throw smt_tool::Usage_error("unknown --map-case '" + map_case + "'");
  std::string default_levels;
  if(defect == "noise")
    default_levels = "0,0.05,0.1,0.15,0.2,0.25,0.3,0.35,0.4";
  else if(defect == "outliers")
    default_levels = "0,0.2,0.4,0.6,0.7,0.75,0.8,0.85,0.9,0.95";
  else if(defect == "sparsity")
    default_levels = "1000,100,30,16,12,10,8,6,4";
  else
    throw smt_tool::Usage_error("unknown --defect '" + defect + "' (noise, outliers or sparsity)");
  const std::vector<double> levels = parse_levels(args.value("--levels", default_levels));

  Mesh a, b;
  SMT::IO::read_surface_mesh(reference_path(source), a, true);
  SMT::IO::read_surface_mesh(reference_path(target), b, true);
  SMT::Vertex_to_point_map reference = SMT::IO::read_vertex_to_point_map(reference_path(map_file), a, b, map_np);
  SMT::Interpolation_options interpolation = reference.options();
  interpolation.robust_iterations = static_cast<int>(args.integer("--robust-iterations", interpolation.robust_iterations));
  interpolation.smoothness_decades = static_cast<int>(args.integer("--decades", interpolation.smoothness_decades));
  reference.set_options(interpolation);
  const bool details = args.flag("--details");
  const bool center = args.integer("--center", 1) != 0;
  const SMT::Period_transfer transfer = smt_tool::period_transfer_option(args);
  // The undegraded map is dense: it is always inferred by its fields.
  const auto undegraded = SMT::infer_homology_map(a, b, reference, SMT::parameters::time_limit(time_limit).center_fields(center));
  const auto np = SMT::parameters::time_limit(time_limit).center_fields(center).period_transfer(transfer);
  const SMT::Integer_matrix expected = undegraded.homology_matrix;
  {
    smt_tool::Json_object json;
    json.add("map_case", map_case).add("undegraded_status", undegraded.status).add("undegraded_symplectic", undegraded.symplectic)
        .add("field_mean_modulus", undegraded.field_mean.cwiseAbs().maxCoeff());
    std::cout << json.str() << std::endl;
  }

  double first_change = std::numeric_limits<double>::quiet_NaN(), last_kept = first_change;
  for(double level : levels) {
    int equal = 0, paths_used = 0, failed = 0;
    std::string kept;
    double measured = 0, time = 0;
    for(int seed = 0; seed < seeds; ++seed) {
      std::mt19937 random(static_cast<unsigned>(7919 * seed + 17));
      std::vector<SMT::Barycentric_point> points = reference.points();
      if(defect == "noise")
        measured += smt_synthetic::add_geodesic_noise(reference.target_mesh(), points, level, random);
      else if(defect == "outliers")
        smt_synthetic::add_outliers(points, level, random), measured += level;
      else
        smt_synthetic::keep_samples(points, static_cast<std::size_t>(level), random), measured += level;
      SMT::Vertex_to_point_map degraded(a, b, points, map_np);
      degraded.set_options(interpolation);
      bool same = false;
      std::string error;
      try {
        const auto r = SMT::infer_homology_map(a, b, degraded, np);
        same = r.symplectic && r.homology_matrix == expected;
        paths_used += r.period_transfer != "fields";
        if(details) { // the inferred matrices of each degraded map, to see how it went wrong
          smt_tool::Json_object seed_json;
          seed_json.add("level", level).add("seed", seed).add("same", same).merge(SMT::to_json(r));
          std::cout << seed_json.str() << std::endl;
        }
        time += r.total_time_s;
      } catch(const SMT::Invalid_input& e) { // --transfer paths on too many samples or non-spanning cycles
        error = e.what();
        ++failed;
      }
      if(details && !error.empty()) {
        smt_tool::Json_object seed_json;
        seed_json.add("level", level).add("seed", seed).add("same", false).add("error", error);
        std::cout << seed_json.str() << std::endl;
      }
      equal += same;
      kept += same ? '1' : '0';
    }
    const double fraction = double(equal) / seeds;
    if(fraction < 1 && std::isnan(first_change)) first_change = level;
    if(std::isnan(first_change)) last_kept = level;
    smt_tool::Json_object json;
    json.add("map_case", map_case)
        .add("defect", defect)
        .add("level", level)
        .add("measured", measured / seeds)
        .add("seeds", seeds)
        .add("fraction_equal", fraction)
        .add("seeds_kept", kept)
        .add("seeds_by_paths", paths_used)
        .add("seeds_failed", failed)
        .add("mean_time_s", time / seeds);
    std::cout << json.str() << std::endl;
  }
  smt_tool::Json_object summary;
  summary.add("map_case", map_case).add("defect", defect).add("first_level_changed", first_change).add("last_level_kept", last_kept);
  std::cout << summary.str() << std::endl;
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  return smt_tool::run("benchmark_robustness", usage, [&] { return run(argc, argv); });
}
