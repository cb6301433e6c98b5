// Benchmark of surface map homology inference end to end (thesis 5.5): every case of the
// reference data and synthetic high-genus cases. Meshes and maps are read before the clock
// starts; the time covers bases, harmonic bases, transfer, decoding and the integer program.
// One JSON line per case: case, genus, vertices, time_s, status, nodes, symplectic, and the
// split of the time; closest-point cases add projection_time_s, the time of building the map
// (the projection of A's vertices onto B), which time_s does not include.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_synthetic.h"
#include "smt_tool.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/infer_homology_map.h>
#include <CGAL/Surface_map_topology/surface_maps.h>

#include <fstream>
#include <functional>
#include <iostream>

namespace SMT = CGAL::Surface_map_topology;
using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {

const char* const usage =
    "usage: benchmark_homology_inference [--case NAME] [--time-limit S] [--synthetic-only] [--no-synthetic]\n"
    "                                    [--noise L] [--outliers F] [--compare-squared-laplacian]\n"
    "                                    [--robust-iterations R]\n"
    "Runs every reference-data case (from SMT_SHARED_DATA_DIR/homology_inference), the closest-point\n"
    "map komainu_a_25k -> komainu_b_31k and the synthetic genus 8 and 12 cases; prints one JSON line\n"
    "per case. --compare-squared-laplacian also runs every sampled map with the squared-Laplacian\n"
    "smoothness term (used for all maps before the automatic Dirichlet energy of large dense maps)\n"
    "right before the default run and adds its time (baseline_time_s) and whether both runs infer\n"
    "the same matrices (same_as_baseline). --robust-iterations R transfers with R rounds of robust\n"
    "reweighting of the fit terms (Interpolation_options::robust_iterations).";

struct Options {
  std::string only;
  double time_limit = 60;
  bool reference = true, synthetic = true;
  double noise = 0.02, outliers = 0.2;
  bool compare = false;
  int robust_iterations = 0;
};

std::string reference_path(const std::string& name) {
  return std::string(SMT_SHARED_DATA_DIR) + "/homology_inference/" + name;
}

bool exists(const std::string& path) { return static_cast<bool>(std::ifstream(path)); }

/// `expected`: the known homology map (synthetic cases), empty if unknown.
/// `projection_time_s`: seconds the closest-point projection took when the map was built
/// (before the clock of `infer_homology_map`; negative for the other kinds of maps).
template <class Map>
void report(const std::string& name, const Mesh& a, const Mesh& b, const Map& map, const Options& options,
            const SMT::Integer_matrix& expected = SMT::Integer_matrix(), double projection_time_s = -1) {
  const auto np = SMT::parameters::time_limit(options.time_limit);
  if(options.robust_iterations > 0) { // the same map with robust reweighting of its fit terms
    Map robust = map;
    SMT::Interpolation_options o = map.options();
    o.robust_iterations = options.robust_iterations;
    robust.set_options(o);
    Options plain = options;
    plain.robust_iterations = 0;
    report(name, a, b, robust, plain, expected, projection_time_s);
    return;
  }
  smt_tool::Json_object baseline_json;
  if(options.compare) {
    Map squared = map;
    SMT::Interpolation_options o = map.options();
    o.smoothness_energy = SMT::Smoothness_energy::squared_laplacian;
    squared.set_options(o);
    const auto baseline = SMT::infer_homology_map(a, b, squared, np);
    const auto r = SMT::infer_homology_map(a, b, map, np);
    baseline_json.add("baseline_time_s", baseline.total_time_s)
        .add("baseline_transfer_time_s", baseline.transfer_time_s)
        .add("same_as_baseline", r.homology_matrix == baseline.homology_matrix &&
                                     r.cohomology_matrix == baseline.cohomology_matrix && r.status == baseline.status);
  }
  const auto r = SMT::infer_homology_map(a, b, map, np);
  smt_tool::Json_object json;
  json.add("case", name).add("vertices", r.basis_a.indexed_mesh().num_used_vertices()).merge(SMT::to_json(r));
  if(projection_time_s >= 0) json.add("projection_time_s", projection_time_s);
  if(options.compare) json.merge(baseline_json.str());
  if(expected.size()) json.add("expected_map_recovered", r.homology_matrix == expected);
  std::cout << json.str() << std::endl;
}

struct Reference_case {
  std::string name, source, target, kind, file_a, file_b;
};

void run_reference(const Reference_case& c, const Options& options) {
  if(!exists(reference_path(c.source)) || !exists(reference_path(c.target)) || !exists(reference_path(c.file_a))) {
    std::cerr << "skipping " << c.name << ": reference data not found" << std::endl;
    return;
  }
  Mesh a, b;
  SMT::IO::read_surface_mesh(reference_path(c.source), a, true);
  SMT::IO::read_surface_mesh(reference_path(c.target), b, true);
  if(c.kind == "vtpm")
    report(c.name, a, b, SMT::IO::read_vertex_to_point_map(reference_path(c.file_a), a, b), options);
  else if(c.kind == "landmarks")
    report(c.name, a, b, SMT::IO::read_landmark_map(reference_path(c.file_a), reference_path(c.file_b), a, b), options);
  else if(c.kind == "closest") { // closest-point projection of the meshes as they are placed
    const SMT::Closest_point_map map(a, b);
    report(c.name, a, b, map, options, SMT::Integer_matrix(), map.projection_time_s());
  } else { // closest-point projection after rigid alignment from the landmark pairs
    const auto alignment =
        SMT::rigid_alignment(a, b, SMT::IO::read_landmarks(reference_path(c.file_a), a), SMT::IO::read_landmarks(reference_path(c.file_b), b));
    const SMT::Closest_point_map map(a, b, alignment);
    report(c.name, a, b, map, options, SMT::Integer_matrix(), map.projection_time_s());
  }
}

// A genus-g plate mapped to itself by the identity, degraded by geodesic noise (default 2% of
// the bounding-box diagonal) and outliers (default 20%) as in thesis 5.5.2, with a fixed seed.
void run_synthetic(int genus, int resolution, const Options& options) {
  const SMT::IO::Polygon_soup soup = smt_synthetic::genus_plate(genus, resolution);
  std::vector<Point> points;
  for(const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, soup.polygons, mesh);
  std::vector<int> identity(num_vertices(mesh));
  for(std::size_t v = 0; v < identity.size(); ++v) identity[v] = static_cast<int>(v);
  const auto exact = SMT::Vertex_to_point_map::from_vertex_map(mesh, mesh, identity);
  std::vector<SMT::Barycentric_point> degraded = exact.points();
  std::mt19937 random(1234 + genus);
  smt_synthetic::add_geodesic_noise(exact.target_mesh(), degraded, options.noise, random);
  smt_synthetic::add_outliers(degraded, options.outliers, random);
  const SMT::Vertex_to_point_map map(mesh, mesh, degraded);
  report("synthetic_genus_" + std::to_string(genus), mesh, mesh, map, options,
         SMT::Integer_matrix::Identity(2 * genus, 2 * genus));
}

int run(int argc, char** argv) {
  const smt_tool::Arguments args(argc, argv, {"--help", "-h", "--synthetic-only", "--no-synthetic", "--compare-squared-laplacian"}, {"--case", "--time-limit", "--noise", "--outliers", "--robust-iterations"});
  if(args.flag("--help") || args.flag("-h")) {
    std::cout << usage << std::endl;
    return 0;
  }
  Options options;
  options.only = args.value("--case");
  options.time_limit = args.number("--time-limit", 60);
  options.reference = !args.flag("--synthetic-only");
  options.synthetic = !args.flag("--no-synthetic");
  options.noise = args.number("--noise", options.noise);
  options.outliers = args.number("--outliers", options.outliers);
  options.compare = args.flag("--compare-squared-laplacian");
  options.robust_iterations = static_cast<int>(args.integer("--robust-iterations", 0));
  const std::vector<Reference_case> cases = {
      {"bob_tri_on_donut", "bob_tri.obj", "donut.obj", "vtpm", "bob_tri_on_donut.vtpm", ""},
      {"bob_tri_donut_landmarks", "bob_tri.obj", "donut.obj", "landmarks", "bob_tri_donut.pinned", "donut_bob.pinned"},
      {"double_torus_id", "double_torus_round_iso.obj", "double_torus_blocky.obj", "vtpm",
       "double_torus_round_iso_on_blocky_id.vtpm", ""},
      {"double_torus_full_twist", "double_torus_round_iso.obj", "double_torus_blocky.obj", "vtpm",
       "double_torus_round_iso_on_blocky_full_twist.vtpm", ""},
      {"double_torus_half_twist", "double_torus_round_iso.obj", "double_torus_blocky.obj", "vtpm",
       "double_torus_round_iso_on_blocky_half_twist.vtpm", ""},
      {"double_torus_handle_twist", "double_torus_round_iso.obj", "double_torus_blocky.obj", "vtpm",
       "double_torus_round_iso_on_blocky_handle_twist.vtpm", ""},
      {"mac_noisy", "mac_blocky.obj", "mac_smooth.obj", "vtpm", "mac_blocky_on_smooth_noisy.vtpm", ""},
      {"mac_twisted", "mac_blocky.obj", "mac_smooth.obj", "vtpm", "mac_blocky_on_smooth_twisted.vtpm", ""},
      {"dog_on_elephant", "dog_on_box.obj", "elephant_on_box.obj", "vtpm", "dog_on_elephant.vtpm", ""},
      {"pretzel_on_three_hole", "pretzel.obj", "three_hole_smooth.obj", "vtpm", "pretzel_on_three_hole_smooth.vtpm", ""},
      {"pyramid_frame_on_eiffel_tower", "pyramid_frame.obj", "eiffel_tower.obj", "landmarks", "pyramid_frame.pinned",
       "eiffel_tower.pinned"},
      {"shrec07_108_on_105", "shrec07_108.off", "shrec07_105.off", "projection", "shrec07_108.vts", "shrec07_105.vts"},
      // The 31k-vertex target of the data (its functional map comes without eigenbases).
      {"komainu_closest_point", "komainu_a_25k.obj", "komainu_b_31k.obj", "closest", "komainu_a_25k.obj", ""}};
  if(options.reference)
    for(const auto& c : cases)
      if(options.only.empty() || options.only == c.name) run_reference(c, options);
  if(options.synthetic)
    for(const auto& [genus, resolution] : std::vector<std::pair<int, int>>{{8, 6}, {12, 5}})
      if(options.only.empty() || options.only == "synthetic_genus_" + std::to_string(genus))
        run_synthetic(genus, resolution, options);
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  return smt_tool::run("benchmark_homology_inference", usage, [&] { return run(argc, argv); });
}
