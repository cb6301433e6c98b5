// generate_layout: a triangular layout of a closed triangle mesh (any genus) by constrained
// decimation (thesis 4.5.1): halfedge collapses of non-landmark vertices until only the given or
// farthest-point-sampled landmarks remain. Writes the layout (OFF; vertex i = landmark i) and
// the landmark list in the format `embed_layout --landmarks` reads, so that
//   generate_layout --mesh M --samples 16 --output L.off --output-landmarks L.txt
//   embed_layout --target M --layout L.off --landmarks L.txt
// embeds the generated layout back. Optionally moves the landmarks by random walks (4.5.2).
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_tool.h"
#include "smt_tool_start.h"

// svg_snapshot.h first (see homology_constrained_path.cpp).
#include <CGAL/Surface_map_topology/IO/svg_snapshot.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/generate_layout.h>

#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>

namespace SMT = CGAL::Surface_map_topology;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

namespace {

const char* const usage =
    "usage: generate_layout --mesh M (--landmarks F | --samples K) --output L.off [options]\n"
    "\n"
    "Decimates the closed triangle mesh M (any genus g) by halfedge collapses of non-landmark\n"
    "vertices (link condition, no flipped or degenerate faces: exact test) until only the\n"
    "landmarks are left (thesis 4.5.1). Layout vertex i is landmark i. The layout is a simplicial\n"
    "triangulation, so it needs at least 4 (g = 0), 7 (g = 1), 10 (g = 2, 3), 11 (g = 4) ... landmarks.\n"
    "\n"
    "options:\n"
    "  --mesh M                 closed triangle mesh (OFF, OBJ, PLY, STL)\n"
    "  --landmarks F            landmark vertex indices of M, one per line ('#' comments)\n"
    "  --samples K              K landmarks by geodesic farthest-point sampling instead\n"
    "  --seed S                 seed of the sampling's start vertex (default 0; with --samples)\n"
    "  --priority P             regions (default: collapse towards the geodesically nearest\n"
    "                           landmark, farthest vertices first) | shortest (shortest edge first)\n"
    "  --output L.off           the layout (OFF, vertices = landmark positions in order)\n"
    "  --output-landmarks F     the landmark list (the format of embed_layout --landmarks)\n"
    "  --walk-length W          also move every landmark by a random walk of walked length\n"
    "                           W x (bounding-box diagonal of M) (thesis 4.5.2)\n"
    "  --walk-seed S            seed of the random walks (default 0)\n"
    "  --output-walked-landmarks F  the moved landmarks (requires --walk-length)\n"
    "  --svg F                  SVG snapshot of the layout with numbered landmarks\n"
    "  --json                   print one JSON object\n"
    "  --quiet                  no progress or summary (errors only)\n"
    "  --help                   this text\n"
    "\n"
    "Exit codes: 0 success, 1 usage or input error, 2 the decimation got stuck (no valid collapse).";

std::vector<std::size_t> to_size_t(const std::vector<int>& ids) { return std::vector<std::size_t>(ids.begin(), ids.end()); }
std::vector<int> to_int(const std::vector<std::size_t>& ids) { return std::vector<int>(ids.begin(), ids.end()); }

double bounding_box_diagonal(const Mesh& mesh) {
  std::array<double, 3> lo{{1e300, 1e300, 1e300}}, hi{{-1e300, -1e300, -1e300}};
  for(auto v : mesh.vertices())
    for(int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], mesh.point(v)[c]);
      hi[c] = std::max(hi[c], mesh.point(v)[c]);
    }
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

void write_layout_off(const std::string& path, const SMT::Generated_layout<Mesh>& layout) {
  std::ofstream out(path);
  if(!out) throw SMT::File_error("cannot write layout file " + path);
  out << "OFF\n" << layout.number_of_vertices() << " " << layout.number_of_faces() << " 0\n" << std::setprecision(17);
  for(const auto& p : layout.points) out << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(const auto& t : layout.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  if(!out) throw SMT::File_error("cannot write layout file " + path);
}

void write_svg(const std::string& path, const SMT::Generated_layout<Mesh>& layout) {
  SMT::IO::Svg_snapshot svg;
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::string> colors;
  for(const auto& t : layout.triangles) {
    triangles.push_back({static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2])});
    colors.push_back(SMT::IO::palette_color(colors.size()));
  }
  svg.set_mesh(layout.points, triangles);
  svg.set_face_colors(colors);
  for(std::size_t i = 0; i < layout.points.size(); ++i) svg.add_marker(layout.points[i], "#000000", 4.0, std::to_string(i));
  svg.write_file(path);
}

int run(int argc, char** argv) {
  const smt_tool::Arguments args(argc, argv, {"--json", "--quiet", "--help", "-h"},
                                 {"--mesh", "--landmarks", "--samples", "--seed", "--priority", "--output",
                                  "--output-landmarks", "--walk-length", "--walk-seed", "--output-walked-landmarks", "--svg"});
  if(smt_tool::help_or_check_required(args, usage, {"--mesh", "--output"})) return smt_tool::success;
  if(args.has("--landmarks") == args.has("--samples")) throw smt_tool::Usage_error("give exactly one of --landmarks and --samples");
  if(args.has("--seed") && !args.has("--samples")) throw smt_tool::Usage_error("--seed applies to --samples only");
  if((args.has("--walk-seed") || args.has("--output-walked-landmarks")) && !args.has("--walk-length"))
    throw smt_tool::Usage_error("--walk-seed and --output-walked-landmarks need --walk-length");
  const std::string priority_name = args.value("--priority", "regions");
  if(priority_name != "regions" && priority_name != "shortest")
    throw smt_tool::Usage_error("--priority expects regions or shortest, found '" + priority_name + "'");
  const SMT::Collapse_priority priority =
      priority_name == "regions" ? SMT::Collapse_priority::geodesic_regions : SMT::Collapse_priority::shortest_edge;
  const long samples = args.integer("--samples", 0), seed = args.integer("--seed", 0), walk_seed = args.integer("--walk-seed", 0);
  if(args.has("--samples") && samples <= 0) throw smt_tool::Usage_error("--samples must be positive");
  if(seed < 0 || walk_seed < 0) throw smt_tool::Usage_error("seeds must be non-negative");
  const double walk_length = args.number("--walk-length", 0);
  if(walk_length < 0) throw smt_tool::Usage_error("--walk-length must be non-negative");
  const bool quiet = args.flag("--quiet") || args.flag("--json");

  const auto t0 = std::chrono::steady_clock::now();
  const std::string mesh_file = args.value("--mesh");
  Mesh mesh;
  SMT::IO::read_surface_mesh(mesh_file, mesh);
  const std::vector<std::size_t> landmarks =
      args.has("--landmarks")
          ? to_size_t(SMT::IO::read_landmarks(args.value("--landmarks"), mesh))
          : SMT::farthest_point_landmarks(mesh, static_cast<std::size_t>(samples), SMT::parameters::seed(static_cast<unsigned>(seed)));
  SMT::Generated_layout<Mesh> layout;
  try {
    layout = SMT::generate_layout(mesh, landmarks, SMT::parameters::collapse_priority(priority).progress(!quiet));
  } catch(const SMT::Decimation_stuck& e) {
    std::cerr << "generate_layout: no layout: " << e.what() << std::endl;
    return smt_tool::no_solution;
  }
  std::vector<std::size_t> walked;
  if(args.has("--walk-length"))
    walked = SMT::random_walk_landmarks(mesh, landmarks, walk_length * bounding_box_diagonal(mesh),
                                        SMT::parameters::seed(static_cast<unsigned>(walk_seed)));
  const double seconds = smt_tool::seconds_since(t0);

  smt_tool::Output_files outputs;
  outputs.add(args.value("--output"));
  write_layout_off(args.value("--output"), layout);
  if(args.has("--output-landmarks")) {
    outputs.add(args.value("--output-landmarks"));
    SMT::IO::write_landmarks(args.value("--output-landmarks"), to_int(layout.landmarks));
  }
  if(args.has("--output-walked-landmarks")) {
    outputs.add(args.value("--output-walked-landmarks"));
    SMT::IO::write_landmarks(args.value("--output-walked-landmarks"), to_int(walked));
  }
  if(args.has("--svg")) {
    outputs.add(args.value("--svg"));
    write_svg(args.value("--svg"), layout);
  }
  outputs.commit();

  const std::size_t edges = layout.number_of_vertices() + layout.number_of_faces() - 2 + 2 * static_cast<std::size_t>(layout.genus);
  if(args.flag("--json")) {
    smt_tool::Json_object json;
    json.add("mesh", mesh_file)
        .add("genus", layout.genus)
        .add("target_vertices", layout.target_vertices)
        .add("layout_vertices", layout.number_of_vertices())
        .add("layout_edges", edges)
        .add("layout_faces", layout.number_of_faces())
        .add("priority", priority_name)
        .add("collapses", layout.collapses)
        .add("fallback_collapses", layout.fallback_collapses)
        .add("link_rejections", layout.link_rejections)
        .add("geometry_rejections", layout.geometry_rejections)
        .add("retry_rounds", layout.retry_rounds)
        .add("flips", layout.flips)
        .add("unchecked_flips", layout.unchecked_flips)
        .add("unchecked_collapses", layout.unchecked_collapses)
        .add("retriangulations", layout.retriangulations)
        .add("unchecked_retriangulations", layout.unchecked_retriangulations)
        .add("searched_flips", layout.searched_flips)
        .add_array("landmarks", layout.landmarks)
        .add("time_s", seconds);
    if(!walked.empty()) json.add_array("walked_landmarks", walked);
    std::cout << json.str() << std::endl;
  } else if(!args.flag("--quiet")) {
    std::cout << "layout: " << layout.number_of_vertices() << " vertices, " << edges << " edges, "
              << layout.number_of_faces() << " triangles from " << layout.target_vertices << " vertices ("
              << layout.collapses << " collapses, " << layout.fallback_collapses << " fallback, "
              << layout.link_rejections << " link / " << layout.geometry_rejections << " normal rejections, "
              << layout.retry_rounds << " retry rounds, " << layout.flips << " flips); " << seconds << " s" << std::endl;
  }
  return smt_tool::success;
}

} // namespace

int main(int argc, char** argv) {
  return smt_tool::run("generate_layout", usage, [&] { return run(argc, argv); });
}
