// transfer_layout: embeds a layout given on a surface A into a surface B so that every layout
// edge lies, relative to its endpoints, in the homology class that a vertex-to-point map
// A -> B prescribes (thesis 5.5.5, Fig. 5.17), instead of along plain shortest paths, which
// miss twists of the map. The layout is first embedded on A by branch-and-bound or a greedy
// method (--method; by default the first of them whose embedding is cellular); both embeddings
// are checked to be cellular (every layout face a disk, thesis 4.6.1).
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_tool.h"
#include "smt_tool_start.h"

// svg_snapshot.h first (see dehn_twist_map.cpp).
#include <CGAL/Surface_map_topology/IO/svg_snapshot.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_map_topology/IO/layout_embedding_io.h>
#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/topology.h>
#include <CGAL/Surface_map_topology/transfer_layout.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

namespace SMT = CGAL::Surface_map_topology;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

namespace {

const char* const usage =
    "usage: transfer_layout --source A --target B --vtpm F --layout L --landmarks FA [options]\n"
    "\n"
    "Embeds the layout L (a polygon mesh of the genus of A and B) on A as non-crossing shortest\n"
    "paths (--method), with layout vertex i at vertex FA[i] of A, then on B so that every layout\n"
    "edge has, relative to its endpoints, the homology class of the image of its path on A\n"
    "under the map F (summed integer cocycles of B); each path is a constrained shortest path in\n"
    "the covering graph V x Z^2g. Both embeddings must cut their surface into disks (one per\n"
    "layout face).\n"
    "  --source A        source surface (OFF, OBJ, PLY, STL; closed triangle mesh)\n"
    "  --target B        target surface\n"
    "  --vtpm F          vertex-to-point map from A to B (.vtpm)\n"
    "  --layout L        the layout (polygon mesh; faces oriented like A)\n"
    "  --landmarks FA    vertex ids of A, one per layout vertex (.pinned / plain ids)\n"
    "\n"
    "options:\n"
    "  --output DIR      write source.json/.obj and transferred.json/.obj (embedding JSON and\n"
    "                    OBJ polylines) into DIR (created if missing)\n"
    "  --svg F           SVG snapshot of B with the transferred paths (red: in another class than\n"
    "                    the plain shortest path) and the landmarks\n"
    "  --method M        how the layout is embedded on A: auto (default: branch-and-bound, then\n"
    "                    greedy, kraevoy, schreiner, praun; the first embedding that is valid\n"
    "                    with every face a disk is used) | bnb | greedy | kraevoy | schreiner |\n"
    "                    praun (that method only)\n"
    "  --time-limit S    seconds for the embedding on A (branch-and-bound, and each greedy\n"
    "                    method; default 20)\n"
    "  --bnb-states N    stop branch-and-bound after N expanded states (0: no limit, default;\n"
    "                    a limit makes the result independent of the machine's speed)\n"
    "  --max-states N    largest number of cover states of one path search (default 4000000)\n"
    "  --bound B         A* bound of the cover searches: auto (default: distance first, projected\n"
    "                    for paths it does not settle within as many states as B has points) |\n"
    "                    distance (to the target landmark, ignoring the class) | projected\n"
    "                    (also the distances on the one-dimensional covers of the cocycles)\n"
    "  --no-compare      do not embed the layout on B by plain shortest paths for comparison\n"
    "  --json            print one JSON object\n"
    "  --quiet           print nothing but errors (and the JSON object with --json)\n"
    "  --help            this text\n"
    "\n"
    "Exit codes: 0 success, 1 usage or input error, 2 no (cellular) embedding found.";

std::string offsets_json(const std::vector<SMT::Integer_vector>& offsets) {
  std::string s = "[";
  for(std::size_t e = 0; e < offsets.size(); ++e) {
    s += e ? ",[" : "[";
    for(Eigen::Index i = 0; i < offsets[e].size(); ++i) s += (i ? "," : "") + std::to_string(offsets[e](i));
    s += "]";
  }
  return s + "]";
}

int run(int argc, char** argv) {
  const smt_tool::Arguments args(argc, argv, {"--json", "--quiet", "--help", "-h", "--no-compare"},
                                 {"--source", "--target", "--vtpm", "--layout", "--landmarks", "--output", "--svg", "--max-states",
                                  "--method", "--time-limit", "--bnb-states", "--bound"});
  if(smt_tool::help_or_check_required(args, usage, {"--source", "--target", "--vtpm", "--layout", "--landmarks"})) return smt_tool::success;
  const long max_states = args.integer("--max-states", 4000000);
  if(max_states < 1) throw smt_tool::Usage_error("--max-states must be positive");
  const std::string method_name = args.value("--method", "auto");
  const std::vector<std::pair<std::string, SMT::Cellular_embedding_method>> methods = {
      {"auto", SMT::Cellular_embedding_method::automatic},   {"bnb", SMT::Cellular_embedding_method::branch_and_bound},
      {"greedy", SMT::Cellular_embedding_method::shortest_first}, {"kraevoy", SMT::Cellular_embedding_method::kraevoy},
      {"schreiner", SMT::Cellular_embedding_method::schreiner}, {"praun", SMT::Cellular_embedding_method::praun}};
  const auto method = std::find_if(methods.begin(), methods.end(), [&](const auto& m) { return m.first == method_name; });
  if(method == methods.end())
    throw smt_tool::Usage_error("unknown --method '" + method_name + "' (expected auto, bnb, greedy, kraevoy, schreiner or praun)");
  const double time_limit = args.number("--time-limit", 20.0);
  if(!(time_limit > 0)) throw smt_tool::Usage_error("--time-limit must be a positive number of seconds");
  const std::string bound_name = args.value("--bound", "auto");
  const std::vector<std::pair<std::string, SMT::Cover_search_bound>> bounds = {
      {"auto", SMT::Cover_search_bound::automatic}, {"distance", SMT::Cover_search_bound::distance},
      {"projected", SMT::Cover_search_bound::projected}};
  const auto bound = std::find_if(bounds.begin(), bounds.end(), [&](const auto& b) { return b.first == bound_name; });
  if(bound == bounds.end()) throw smt_tool::Usage_error("unknown --bound '" + bound_name + "' (expected auto, distance or projected)");
  const long bnb_states = args.integer("--bnb-states", 0);
  if(bnb_states < 0) throw smt_tool::Usage_error("--bnb-states must be non-negative");
  const bool quiet = args.flag("--quiet") || args.flag("--json");
  const auto t0 = std::chrono::steady_clock::now();

  Mesh a, b, layout;
  SMT::IO::read_surface_mesh(args.value("--source"), a, true);
  SMT::IO::read_surface_mesh(args.value("--target"), b, true);
  SMT::IO::read_surface_mesh(args.value("--layout"), layout, false);
  const int genus_a = SMT::genus(a), genus_b = SMT::genus(b);
  if(genus_a != genus_b)
    throw SMT::Invalid_input("genus mismatch: the source " + args.value("--source") + " has genus " + std::to_string(genus_a) +
                             ", the target " + args.value("--target") + " genus " + std::to_string(genus_b));
  const SMT::Vertex_to_point_map F = SMT::IO::read_vertex_to_point_map(args.value("--vtpm"), a, b);
  const std::vector<int> ids = SMT::IO::read_landmarks(args.value("--landmarks"), a);
  const std::vector<std::size_t> landmarks(ids.begin(), ids.end());

  // Embedding on A by the chosen method(s); it must be valid and cellular (thesis 4.6.1).
  const SMT::Layout_embedding start_a = SMT::make_layout_embedding(a, layout, landmarks);
  SMT::Branch_and_bound_settings bnb;
  bnb.time_limit = time_limit;
  bnb.max_states = static_cast<std::size_t>(bnb_states);
  bnb.progress = !quiet;
  const SMT::Cellular_embedding_result on_a = SMT::cellular_layout_embedding(start_a, method->second, bnb);
  if(!quiet)
    for(const std::string& line : on_a.attempts) std::cerr << "transfer_layout: on the source, " << line << std::endl;
  if(!on_a.success) {
    std::cerr << "transfer_layout: no cellular embedding of the layout on the source (thesis 4.6.1) by --method "
              << method_name << ":";
    for(const std::string& line : on_a.attempts) std::cerr << " [" << line << "]";
    std::cerr << "; choose other landmarks, a finer layout or another method" << std::endl;
    return smt_tool::no_solution;
  }
  const SMT::Homology_basis<Mesh> basis_a(a), basis_b(b);
  const std::vector<int> lm_b = SMT::transferred_landmarks(on_a.embedding, F);
  const SMT::Layout_embedding start_b = SMT::make_layout_embedding(b, layout, std::vector<std::size_t>(lm_b.begin(), lm_b.end()));
  SMT::Layout_transfer_options options;
  options.max_states = static_cast<std::size_t>(max_states);
  options.compare_with_shortest_paths = !args.flag("--no-compare");
  options.bound = bound->second;
  if(!quiet) std::cerr << "transfer_layout: source embedded (length " << on_a.cost << "), transferring..." << std::endl;
  const SMT::Layout_transfer_result R = SMT::transfer_layout(on_a.embedding, basis_a, F, basis_b, start_b, options);
  if(!R.success) {
    std::cerr << "transfer_layout: " << R.status << std::endl;
    return smt_tool::no_solution;
  }

  // A failed run leaves nothing behind: Output_files removes the files, and a folder this run
  // created is removed as well.
  smt_tool::Output_files outputs;
  std::string created_dir;
  struct Folder_guard {
    const std::string& path;
    const bool& keep;
    ~Folder_guard() {
      std::error_code ec;
      if(!keep && !path.empty()) std::filesystem::remove_all(path, ec);
    }
  };
  bool committed = false;
  const Folder_guard folder_guard{created_dir, committed};
  if(args.has("--svg")) {
    SMT::IO::Svg_snapshot svg;
    svg.set_face_graph(b);
    // Edges whose prescribed class differs from that of their plain shortest path (the twist
    // shortest paths miss) in red, the others in blue.
    for(int e = 0; e < R.embedding.number_of_layout_edges(); ++e) {
      const auto pts = R.embedding.path_points(e);
      const auto& plain = R.shortest_path_offsets.empty() ? SMT::Integer_vector() : R.shortest_path_offsets[e];
      const bool other = plain.size() == R.prescribed_offsets[e].size() && plain != R.prescribed_offsets[e];
      svg.add_polyline(std::vector<std::array<double, 3>>(pts.begin(), pts.end()), other ? "#d62728" : "#1f77b4",
                       other ? 3.0 : 1.5, false);
    }
    for(int v : R.target_landmarks) svg.add_marker(R.embedding.mesh().point[v], "#000000", 3.0);
    outputs.add(args.value("--svg"));
    svg.write_file(args.value("--svg"));
  }
  if(args.has("--output")) {
    const std::string dir = args.value("--output");
    if(!std::filesystem::exists(dir)) {
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      if(ec) throw SMT::File_error(dir + ": cannot create the output folder (" + ec.message() + ")");
      created_dir = dir;
    }
    for(const char* name : {"source.json", "source.obj", "transferred.json", "transferred.obj"}) outputs.add(dir + "/" + name);
    SMT::IO::write_embedding_json(dir + "/source.json", on_a.embedding);
    SMT::IO::write_embedding_obj(dir + "/source.obj", on_a.embedding);
    SMT::IO::write_embedding_json(dir + "/transferred.json", R.embedding);
    SMT::IO::write_embedding_obj(dir + "/transferred.obj", R.embedding);
  }
  outputs.commit();
  committed = true;
  const double seconds = smt_tool::seconds_since(t0);
  int disks = 0;
  for(const auto& f : R.faces) disks += f.disk;
  if(args.flag("--json")) {
    smt_tool::Json_object json;
    json.add("source", args.value("--source"))
        .add("target", args.value("--target"))
        .add("vtpm", args.value("--vtpm"))
        .add("layout", args.value("--layout"))
        .add("genus", basis_b.genus())
        .add("layout_vertices", R.embedding.number_of_layout_vertices())
        .add("layout_edges", R.embedding.number_of_layout_edges())
        .add("layout_faces", R.embedding.number_of_layout_faces())
        .add("status", R.status)
        .add("valid", R.validation.valid)
        .add("disk_faces", disks)
        .add("source_method", on_a.method)
        .add("source_length", on_a.cost)
        .add("length", R.length)
        .add("compared", options.compare_with_shortest_paths)
        .add("shortest_path_embedding_complete", R.shortest_path_embedding_complete)
        .add("shortest_path_length", R.shortest_path_length)
        .add("edges_in_other_class", R.edges_in_other_class)
        .add_array("target_landmarks", R.target_landmarks)
        .raw("prescribed_offsets", offsets_json(R.prescribed_offsets))
        .raw("achieved_offsets", offsets_json(R.achieved_offsets))
        .raw("shortest_path_offsets", offsets_json(R.shortest_path_offsets))
        .add("cover_states", R.search.states)
        .add("retries", R.search.retries)
        .add("bound", bound_name)
        .add("bound_states", R.search.bound_states)
        .add("projected_searches", R.search.projected_searches)
        .add("time_s", seconds);
    std::cout << json.str() << std::endl;
  } else if(!args.flag("--quiet")) {
    std::cout << "layout of " << R.embedding.number_of_layout_vertices() << " vertices, " << R.embedding.number_of_layout_edges()
              << " edges, " << R.embedding.number_of_layout_faces() << " faces transferred to " << args.value("--target")
              << " (genus " << basis_b.genus() << "): valid, " << disks << " disk faces, length " << R.length
              << " (on the source: " << on_a.method << ", length " << on_a.cost << ")\n";
    if(options.compare_with_shortest_paths)
      std::cout << "plain shortest paths on the target: length " << R.shortest_path_length << ", "
                << R.edges_in_other_class << " edges in another class than the map prescribes\n";
    std::cout << "time " << seconds << " s" << std::endl;
  }
  return smt_tool::success;
}

} // namespace

int main(int argc, char** argv) {
  return smt_tool::run("transfer_layout", usage, [&] { return run(argc, argv); });
}
