// quad_mesh_from_layout: quad meshing with a prescribed base complex (thesis 4.5.3): embeds a
// quad layout into a genus-0 triangle mesh, chooses subdivisions per dual loop, parametrizes
// each patch onto the unit square and resamples it into a conforming quad mesh (OFF or OBJ).
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_layout_options.h"
#include "smt_tool.h"
#include "smt_tool_start.h"

// svg_snapshot.h first (see dehn_twist_map.cpp).
#include <CGAL/Surface_map_topology/IO/svg_snapshot.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/quad_mesh_from_layout.h>
#include <CGAL/Surface_map_topology/smooth_embedding.h>
#include <CGAL/Surface_map_topology/validate_embedding.h>

#include <chrono>
#include <iostream>
#include <set>
#include <utility>

namespace SMT = CGAL::Surface_map_topology;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

namespace {

const char* const usage =
    "usage: quad_mesh_from_layout --target T --layout L --landmarks F --output Q.off [options]\n"
    "\n"
    "Embeds the quad layout L (polygon mesh of quads) into the genus-0 triangle mesh T at the\n"
    "landmarks of F (one vertex index per line, i-th line = layout vertex i), subdivides every dual\n"
    "loop of the layout, maps each patch onto the unit square and writes the resampled conforming\n"
    "quad mesh (.off or .obj).\n"
    "options:\n"
    "  --subdivisions N   subdivisions of every dual loop (default 4)\n"
    "  --edge-length H    instead: subdivisions per loop = mean path length of the loop / H\n"
    "  --method M         bnb (default, thesis 4.4) | greedy | praun | kraevoy | schreiner\n"
    "  --time-limit S     seconds for bnb (default 10)\n"
    "  --weights W        mean-value (default) | uniform (Tutte) | cotangent\n"
    "  --smooth           smooth the embedded paths before resampling (straight lines in\n"
    "                     harmonic parametrizations of their two patches, thesis 4.3.4; every\n"
    "                     path stays valid and gets no longer)\n"
    "  --svg F            SVG snapshot of the quad mesh, quads colored by patch\n"
    "  --json             print one JSON object\n"
    "  --quiet            print nothing but errors (and the JSON object with --json)\n"
    "  --help             this text\n"
    "\n"
    "Exit codes: 0 success, 1 usage or input error, 2 no embedding within the limits or a\n"
    "non-injective patch parametrization (nothing is written then).";

int run(int argc, char** argv) {
  const smt_tool::Arguments args(argc, argv, {"--json", "--quiet", "--help", "-h", "--smooth"},
                                 {"--target", "--layout", "--landmarks", "--output", "--subdivisions", "--edge-length",
                                  "--method", "--time-limit", "--weights", "--svg"});
  if(smt_tool::help_or_check_required(args, usage, {"--target", "--layout", "--landmarks", "--output"})) return smt_tool::success;
  if(args.has("--subdivisions") && args.has("--edge-length"))
    throw smt_tool::Usage_error("give --subdivisions or --edge-length, not both");
  SMT::Quad_mesh_options options;
  options.subdivisions = static_cast<int>(args.integer("--subdivisions", 4));
  if(options.subdivisions < 1 || options.subdivisions > 10000) throw smt_tool::Usage_error("--subdivisions must be between 1 and 10000");
  options.target_edge_length = args.number("--edge-length", 0.0);
  if(args.has("--edge-length") && !(options.target_edge_length > 0)) throw smt_tool::Usage_error("--edge-length must be positive");
  options.weights = smt_tool::parametrization_weights(args);
  const std::string method = args.value("--method", "bnb");
  const SMT::Layout_embedding_method embedding_method = smt_tool::layout_embedding_method(args);
  const std::string out_path = args.value("--output");
  const std::string ext = SMT::IO::internal::lower_extension(out_path);
  if(ext != "off" && ext != "obj") throw smt_tool::Usage_error("--output must end in .off or .obj, found '" + out_path + "'");
  const auto t0 = std::chrono::steady_clock::now();

  Mesh target, layout;
  SMT::IO::read_closed_surface_mesh(args.value("--target"), target, "quad meshing");
  SMT::IO::read_surface_mesh(args.value("--layout"), layout);
  std::vector<std::size_t> landmarks;
  for(int v : SMT::IO::read_landmarks(args.value("--landmarks"), target)) landmarks.push_back(static_cast<std::size_t>(v));
  const SMT::Layout_embedding M0 = SMT::make_layout_embedding(target, layout, landmarks);
  if(M0.target_genus() != 0)
    throw SMT::Invalid_mesh(args.value("--target") + " has genus " + std::to_string(M0.target_genus()) +
                            "; quad meshing from a layout needs a genus-0 target");
  SMT::dual_loops(M0.layout()); // throws for a layout that is not made of quads, before embedding
  if(!args.flag("--quiet") && !args.flag("--json")) std::cerr << "embedding the layout (" << method << ")..." << std::endl;
  std::string status;
  SMT::Layout_embedding M = SMT::embed_with_method(M0, embedding_method, status);
  if(!M.is_complete()) {
    std::cerr << "quad_mesh_from_layout: no embedding: " << status << std::endl;
    return smt_tool::no_solution;
  }
  const double embedded_length = M.cost();
  if(args.flag("--smooth")) {
    // Straighter patch boundaries give less sheared quads along them (thesis 4.3.4, [PSS01]).
    SMT::Smoothing_result smoothed = SMT::smooth_embedding(M);
    if(!SMT::validate_embedding(smoothed.embedding).valid)
      throw SMT::Error("internal error: the smoothed embedding is not valid");
    M = std::move(smoothed.embedding);
  }
  const SMT::Quad_mesh q = SMT::quad_mesh_from_layout(M, options);
  if(!q.is_injective()) {
    std::cerr << "quad_mesh_from_layout: a patch parametrization is not injective: " << q.inverted_faces << " inverted and "
              << q.degenerate_faces << " degenerate triangles (exact test); try --weights uniform" << std::endl;
    return smt_tool::no_solution;
  }
  Mesh quads;
  SMT::build_quad_mesh(q, quads);
  smt_tool::Output_files outputs;
  outputs.add(out_path);
  if(!CGAL::IO::write_polygon_mesh(out_path, quads, CGAL::parameters::stream_precision(17)))
    throw SMT::File_error("cannot write " + out_path);
  if(args.has("--svg")) {
    SMT::IO::Svg_style style;
    style.edges = SMT::IO::Svg_edge_mode::never; // the display triangulation's diagonals are no quad edges
    SMT::IO::Svg_snapshot svg(style);
    svg.set_face_graph(quads);
    std::set<std::pair<int, int>> drawn;
    for(const auto& f : q.quads)
      for(int k = 0; k < 4; ++k) {
        const int u = f[k], v = f[(k + 1) % 4];
        if(drawn.insert({std::min(u, v), std::max(u, v)}).second)
          svg.add_polyline({q.points[u], q.points[v]}, "#30333a", 0.8);
      }
    std::vector<std::string> colors;
    // faces(quads) of a Surface_mesh built from the soup follow the soup order
    for(int f : q.patch_of_quad) colors.push_back(SMT::IO::palette_color(static_cast<std::size_t>(f)));
    svg.set_face_colors(colors);
    outputs.add(args.value("--svg"));
    svg.write_file(args.value("--svg"));
  }
  outputs.commit();
  const double seconds = smt_tool::seconds_since(t0);
  if(args.flag("--json")) {
    smt_tool::Json_object json;
    json.add("target", args.value("--target"))
        .add("layout", args.value("--layout"))
        .add("method", method)
        .add("weights", args.value("--weights", "mean-value"))
        .add("embedding_cost", embedded_length)
        .add("smoothed", args.flag("--smooth"))
        .add("path_length", M.cost())
        .add("loops", q.number_of_loops())
        .add_array("loop_subdivisions", q.loop_subdivisions)
        .add("vertices", q.points.size())
        .add("quads", q.quads.size())
        .add("injective", q.is_injective())
        .add("outside_locations", q.outside_locations)
        .add("chord_splits", q.chord_splits)
        .add("output", out_path)
        .add("time_s", seconds);
    std::cout << json.str() << std::endl;
  } else if(!args.flag("--quiet")) {
    std::cout << "quad mesh: " << q.points.size() << " vertices, " << q.quads.size() << " quads, " << q.number_of_loops()
              << " dual loops; wrote " << out_path << " in " << seconds << " s" << std::endl;
  }
  return smt_tool::success;
}

} // namespace

int main(int argc, char** argv) {
  return smt_tool::run("quad_mesh_from_layout", usage, [&] { return run(argc, argv); });
}
