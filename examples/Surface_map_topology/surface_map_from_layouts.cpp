// surface_map_from_layouts: embeds one layout into two genus-0 meshes at corresponding
// landmarks and composes the patch parametrizations into a bijective map A -> B (thesis
// 4.5.4), written as a .vtpm vertex-to-point map (and its inverse) that infer_homology_map reads.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_layout_options.h"
#include "smt_tool.h"
#include "smt_tool_start.h"

// svg_snapshot.h first (see dehn_twist_map.cpp).
#include <CGAL/Surface_map_topology/IO/svg_snapshot.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/surface_map_from_layouts.h>

#include <chrono>
#include <cmath>
#include <iostream>

namespace SMT = CGAL::Surface_map_topology;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

namespace {

const char* const usage =
    "usage: surface_map_from_layouts --source A --target B --layout L --landmarks-source FA\n"
    "                                --landmarks-target FB --output-vtpm F [options]\n"
    "\n"
    "Embeds the layout L (polygon mesh) into the genus-0 triangle meshes A and B, with the\n"
    "landmarks of FA and FB (one vertex index per line, i-th line = layout vertex i), maps each\n"
    "patch of A and the corresponding patch of B onto the same regular polygon, and writes the\n"
    "composed map A -> B as a .vtpm file (every vertex of A -> halfedge + barycentric point of B).\n"
    "options:\n"
    "  --method M               bnb (default, thesis 4.4) | greedy | praun | kraevoy | schreiner\n"
    "  --time-limit S           seconds per embedding for bnb (default 10)\n"
    "  --weights W              mean-value (default) | uniform (Tutte) | cotangent\n"
    "  --output-inverse-vtpm G  also write the inverse map B -> A\n"
    "  --svg F                  SVG snapshot of B with a checkerboard of A pulled back through the map\n"
    "  --json                   print one JSON object\n"
    "  --quiet                  print nothing but errors (and the JSON object with --json)\n"
    "  --help                   this text\n"
    "\n"
    "Exit codes: 0 success, 1 usage or input error, 2 no embedding within the limits or a\n"
    "non-injective patch parametrization (nothing is written then).";

std::vector<std::size_t> landmarks(const std::string& path, const Mesh& g) {
  std::vector<std::size_t> r;
  for(int v : SMT::IO::read_landmarks(path, g)) r.push_back(static_cast<std::size_t>(v));
  return r;
}

// B's faces colored by a 3D checkerboard of A evaluated at the inverse images of their corners
// (the texture transfer of thesis Fig. 4.17), with the embedded layout paths of B on top.
void write_svg(const std::string& path, const Mesh& b, const SMT::Surface_map_from_layouts_result& r) {
  using SMT::internal::layout::Vec3;
  const auto& A = r.embedding_a.original_target();
  const auto& B = r.embedding_b.original_target();
  double lo = 1e300, hi = -1e300;
  for(const Vec3& p : A.point) for(double c : p) { lo = std::min(lo, c); hi = std::max(hi, c); }
  const double cell = (hi - lo) / 4;
  std::vector<std::string> colors;
  for(int f = 0; f < B.number_of_faces(); ++f) {
    Vec3 c{{0, 0, 0}};
    int h = B.face_he[f];
    for(int k = 0; k < 3; ++k, h = B.next[h])
      c = SMT::internal::layout::vadd(c, SMT::internal::layout::vscale(SMT::internal::layout_map::evaluate(A, r.inverse[B.to[h]]), 1.0 / 3));
    long parity = 0;
    for(double x : c) parity += static_cast<long>(std::floor((x - lo) / cell));
    colors.push_back(parity % 2 ? "#e6b35a" : "#4c6a92");
  }
  SMT::IO::Svg_snapshot svg;
  svg.set_face_graph(b);
  // Faces of `b` and of the package's copy are in the same order (faces(b) of a Surface_mesh).
  svg.set_face_colors(colors);
  for(int e = 0; e < r.embedding_b.number_of_layout_edges(); ++e)
    svg.add_polyline(r.embedding_b.path_points(e), "#d62728", 2.0);
  svg.write_file(path);
}

int run(int argc, char** argv) {
  const smt_tool::Arguments args(argc, argv, {"--json", "--quiet", "--help", "-h"},
                                 {"--source", "--target", "--layout", "--landmarks-source", "--landmarks-target",
                                  "--method", "--time-limit", "--weights", "--output-vtpm", "--output-inverse-vtpm", "--svg"});
  if(smt_tool::help_or_check_required(args, usage, {"--source", "--target", "--layout", "--landmarks-source", "--landmarks-target", "--output-vtpm"})) return smt_tool::success;
  SMT::Surface_map_from_layouts_options options;
  options.method = smt_tool::layout_embedding_method(args);
  options.weights = smt_tool::parametrization_weights(args);
  const auto t0 = std::chrono::steady_clock::now();

  Mesh a, b, layout;
  SMT::IO::read_closed_surface_mesh(args.value("--source"), a, "a surface map from layouts");
  SMT::IO::read_closed_surface_mesh(args.value("--target"), b, "a surface map from layouts");
  SMT::IO::read_surface_mesh(args.value("--layout"), layout);
  const auto la = landmarks(args.value("--landmarks-source"), a);
  const auto lb = landmarks(args.value("--landmarks-target"), b);
  if(!args.flag("--quiet") && !args.flag("--json"))
    std::cerr << "embedding the layout (" << num_vertices(layout) << " vertices) into both meshes..." << std::endl;
  const SMT::Surface_map_from_layouts_result r = SMT::surface_map_from_layouts(a, b, layout, la, lb, options);
  if(!r.success) {
    std::cerr << "surface_map_from_layouts: no map: " << r.status << std::endl;
    return smt_tool::no_solution;
  }
  if(!r.is_injective()) {
    std::cerr << "surface_map_from_layouts: a patch parametrization is not injective: " << r.inverted_faces
              << " inverted and " << r.degenerate_faces << " degenerate triangles (exact test); try --weights uniform"
              << std::endl;
    return smt_tool::no_solution;
  }
  const auto err_ab = SMT::map_round_trip_error(r.embedding_a.original_target(), r.embedding_b.original_target(), r.forward, r.inverse);
  const auto err_ba = SMT::map_round_trip_error(r.embedding_b.original_target(), r.embedding_a.original_target(), r.inverse, r.forward);
  smt_tool::Output_files outputs;
  outputs.add(args.value("--output-vtpm"));
  SMT::IO::write_vtpm(args.value("--output-vtpm"), r.source_vertices, r.target_vertices, r.forward);
  if(args.has("--output-inverse-vtpm")) {
    outputs.add(args.value("--output-inverse-vtpm"));
    SMT::IO::write_vtpm(args.value("--output-inverse-vtpm"), r.target_vertices, r.source_vertices, r.inverse);
  }
  if(args.has("--svg")) {
    outputs.add(args.value("--svg"));
    write_svg(args.value("--svg"), b, r);
  }
  outputs.commit();
  const double seconds = smt_tool::seconds_since(t0);
  if(args.flag("--json")) {
    smt_tool::Json_object json;
    json.add("source", args.value("--source"))
        .add("target", args.value("--target"))
        .add("layout", args.value("--layout"))
        .add("method", args.value("--method", "bnb"))
        .add("weights", args.value("--weights", "mean-value"))
        .add("status", r.status)
        .add("patches", r.patches)
        .add("source_vertices", r.source_vertices)
        .add("target_vertices", r.target_vertices)
        .add("injective", r.is_injective())
        .add("inverted_faces", r.inverted_faces)
        .add("degenerate_faces", r.degenerate_faces)
        .add("outside_locations", r.outside_locations)
        .add("chord_splits", r.chord_splits)
        .add("cost_source", r.cost_a)
        .add("cost_target", r.cost_b)
        .add("round_trip_source_max", err_ab.first)
        .add("round_trip_source_mean", err_ab.second)
        .add("round_trip_target_max", err_ba.first)
        .add("round_trip_target_mean", err_ba.second)
        .add("output_vtpm", args.value("--output-vtpm"))
        .add("time_s", seconds);
    std::cout << json.str() << std::endl;
  } else if(!args.flag("--quiet")) {
    std::cout << "map " << args.value("--source") << " -> " << args.value("--target") << " from " << r.patches
              << " patches: injective (0 inverted triangles), " << r.chord_splits << " chord splits; round trip A->B->A max "
              << err_ab.first << " mean " << err_ab.second << ", B->A->B max " << err_ba.first << " mean " << err_ba.second
              << "\nwrote " << args.value("--output-vtpm") << " in " << seconds << " s" << std::endl;
  }
  return smt_tool::success;
}

} // namespace

int main(int argc, char** argv) {
  return smt_tool::run("surface_map_from_layouts", usage, [&] { return run(argc, argv); });
}
