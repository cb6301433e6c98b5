// homology_constrained_path: shortest edge loop through a vertex, or shortest path between two
// vertices, in a prescribed homology class of the tree-cotree basis (thesis 5.5.4), by Dijkstra
// (A*) on the covering graph V x Z^{2g}.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_tool.h"

// svg_snapshot.h first: it names CGAL::parameters as `parameters::`, which means
// Surface_map_topology::parameters once parameters.h has been included (reported upstream).
#include <CGAL/Surface_map_topology/IO/svg_snapshot.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/homology_constrained_paths.h>
#include <CGAL/Surface_map_topology/intersection_form.h>

#include <chrono>
#include <iostream>

namespace SMT = CGAL::Surface_map_topology;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

namespace {

const char* const usage =
    "usage: homology_constrained_path MESH --from V [--to W] --class h1,h2,... [options]\n"
    "\n"
    "Finds the shortest edge loop through vertex V (or path from V to W) whose homology class is\n"
    "h = (h1, ..., h2g) in the tree-cotree basis rooted at --base-vertex. For a path the class is\n"
    "that of the loop path * reference^-1, the reference being the shortest path from V to W.\n"
    "Mesh: a closed surface (OFF, OBJ, PLY, STL).\n"
    "\n"
    "options:\n"
    "  --base-vertex B     base vertex of the homology basis (default 0)\n"
    "  --max-offset K      confine lattice offsets to a box widened by K (default: no box)\n"
    "  --max-states N      give up after N states of the cover (default 20000000)\n"
    "  --svg F             write an SVG snapshot of the mesh, the basis loops and the path\n"
    "  --json              print one JSON object\n"
    "  --quiet             print nothing but errors (and the JSON object with --json)\n"
    "  --help              this text\n"
    "\n"
    "Exit codes: 0 success, 1 usage or input error, 2 no path within the limits.";

SMT::Integer_vector parse_class(const std::string& text, int expected) {
  std::vector<long> values;
  std::size_t start = 0;
  while(start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string token = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    const long x = std::strtol(token.c_str(), &end, 10);
    if(token.empty() || end != token.c_str() + token.size())
      throw smt_tool::Usage_error("--class expects comma-separated integers, found '" + token + "'");
    values.push_back(x);
    if(comma == std::string::npos) break;
    start = comma + 1;
  }
  if(static_cast<int>(values.size()) != expected)
    throw smt_tool::Usage_error("--class has " + std::to_string(values.size()) + " coefficients, the surface needs 2g = " +
                                std::to_string(expected));
  SMT::Integer_vector h(expected);
  for(int i = 0; i < expected; ++i) h(i) = values[static_cast<std::size_t>(i)];
  return h;
}

std::string vector_json(const SMT::Integer_vector& h) {
  std::string s = "[";
  for(Eigen::Index i = 0; i < h.size(); ++i) s += (i ? "," : "") + std::to_string(h(i));
  return s + "]";
}

int run(int argc, char** argv) {
  const smt_tool::Arguments args(argc, argv, {"--json", "--quiet", "--help", "-h"},
                                 {"--from", "--to", "--class", "--base-vertex", "--max-offset", "--max-states", "--svg"});
  if(args.flag("--help") || args.flag("-h")) {
    std::cout << usage << std::endl;
    return smt_tool::success;
  }
  if(args.positional().size() != 1) throw smt_tool::Usage_error("expected exactly one mesh file");
  if(!args.has("--from") || !args.has("--class")) throw smt_tool::Usage_error("--from and --class are required");
  const auto t0 = std::chrono::steady_clock::now();
  Mesh mesh;
  SMT::IO::read_closed_surface_mesh(args.positional()[0], mesh, "homology basis");
  const auto basis = SMT::compute_homology_basis(mesh, SMT::parameters::base_vertex(static_cast<int>(args.integer("--base-vertex", 0))));
  const SMT::Integer_vector h = parse_class(args.value("--class"), static_cast<int>(basis.size()));
  SMT::Homology_constrained_path_options options;
  options.max_offset = args.integer("--max-offset", -1);
  const long max_states = args.integer("--max-states", 20000000);
  if(max_states <= 0) throw smt_tool::Usage_error("--max-states must be positive");
  options.max_states = static_cast<std::size_t>(max_states);
  const SMT::Homology_constrained_path_finder<Mesh> finder(basis, options);
  const int from = static_cast<int>(args.integer("--from", 0));
  const int to = static_cast<int>(args.integer("--to", from));
  const bool loop = to == from;
  const SMT::Homology_constrained_path r = loop ? finder.shortest_loop(from, h) : finder.shortest_path(from, to, h);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& m = basis.indexed_mesh();
  // Independent check of the class of a loop: h = Omega^{-1} (omega(b_i, c))_i.
  bool verified = r.found;
  if(r.found && loop && !r.halfedges.empty()) {
    const SMT::Integer_matrix omega_inv = SMT::exact_inverse_unimodular(SMT::intersection_form(basis));
    SMT::Integer_vector w(static_cast<Eigen::Index>(basis.size()));
    for(std::size_t i = 0; i < basis.size(); ++i)
      w(static_cast<Eigen::Index>(i)) = SMT::intersection_number(m, basis.loop_halfedge_indices(i), r.halfedges);
    verified = omega_inv * w == h;
  }
  if(args.has("--svg") && r.found) {
    SMT::IO::Svg_snapshot svg;
    svg.set_face_graph(mesh);
    for(std::size_t i = 0; i < basis.size(); ++i) {
      std::vector<std::array<double, 3>> pts;
      for(int g : basis.loop_halfedge_indices(i)) pts.push_back(m.points[m.source(g)]);
      svg.add_polyline(pts, SMT::IO::palette_color(i + 1), 1.5, true);
    }
    if(r.vertices.size() >= 2) {
      std::vector<std::array<double, 3>> pts;
      for(int v : r.vertices) pts.push_back(m.points[v]);
      svg.add_polyline(pts, "#d62728", 4.0, false);
    }
    svg.add_marker(m.points[from], "#000000", 5.0, "v" + std::to_string(from));
    if(!loop) svg.add_marker(m.points[to], "#000000", 5.0, "v" + std::to_string(to));
    svg.write_file(args.value("--svg"));
  }
  if(args.flag("--json")) {
    smt_tool::Json_object json;
    json.add("mesh", args.positional()[0])
        .add("genus", basis.genus())
        .add("from", from)
        .add("to", to)
        .raw("class", vector_json(h))
        .add("status", r.found ? "found" : "no_path_within_limits")
        .add("found", r.found)
        .add("certified", r.certified)
        .add("class_verified", verified)
        .add("length", r.length)
        .add("edges", r.halfedges.size())
        .add_array("vertices", r.vertices)
        .add("states", r.states)
        .add("expanded", r.expanded)
        .add("pruned", r.pruned)
        .add("time_s", seconds);
    if(r.found) json.raw("achieved_class", vector_json(r.homology_class));
    std::cout << json.str() << std::endl;
  } else if(!args.flag("--quiet") && r.found) {
    std::cout << (loop ? "loop" : "path") << " from " << from << (loop ? "" : " to " + std::to_string(to)) << " in class "
              << vector_json(h) << ": " << r.halfedges.size() << " edges, length " << r.length
              << (r.certified ? " (shortest)" : " (shortest within the offset box)") << "\nvertices:";
    for(int v : r.vertices) std::cout << " " << v;
    std::cout << "\n"
              << r.states << " states, " << r.expanded << " expanded; class check by intersection numbers: "
              << (loop ? (verified ? "ok" : "FAILED") : "n/a for paths") << "; " << seconds << " s" << std::endl;
  }
  // Not finding a path is a failure of the run (exit 2): said on stderr, also with --quiet/--json.
  if(!r.found)
    std::cerr << "homology_constrained_path: no path found within " << options.max_states << " states"
              << (options.max_offset >= 0 ? " and offset box " + std::to_string(options.max_offset) : std::string())
              << " (raise --max-states or --max-offset)" << std::endl;
  return r.found ? smt_tool::success : smt_tool::no_solution;
}

} // namespace

int main(int argc, char** argv) {
  return smt_tool::run("homology_constrained_path", usage, [&] { return run(argc, argv); });
}
