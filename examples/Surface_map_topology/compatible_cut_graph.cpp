// compatible_cut_graph: infers the homology map M of a vertex-to-point map F from A to B,
// cuts A and B into disks along compatible systems of 2g loops at a root (loop i in class e_i
// on A, in class M e_i on B, same cyclic order at the roots; thesis 5.5.4), parametrizes both
// disks onto the regular 4g-gon and writes their overlay, a homeomorphism A -> B, as a .vtpm
// file that infer_homology_map reads back. By default the homology map of the written map is
// inferred again and compared with M (the self-consistency check).
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_tool.h"

// svg_snapshot.h first: it names CGAL::parameters as `parameters::` (see dehn_twist_map.cpp).
#include <CGAL/Surface_map_topology/IO/svg_snapshot.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/compatible_cut_graph.h>

#include <chrono>
#include <iostream>

namespace SMT = CGAL::Surface_map_topology;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

namespace {

const char* const usage =
    "usage: compatible_cut_graph --source A --target B --vtpm F --output-vtpm G [options]\n"
    "\n"
    "Infers the homology map M of the vertex-to-point map F (as infer_homology_map, base vertices 0),\n"
    "cuts A and B into disks along 2g simple loops at a root that meet only there, in the same\n"
    "cyclic order on both surfaces, loop i in class e_i of A's basis and M e_i of B's basis; maps\n"
    "both disks onto the regular 4g-gon and writes the overlay, a homeomorphism A -> B, to G.\n"
    "\n"
    "options:\n"
    "  --time-limit S   seconds for each homology inference (default 60)\n"
    "  --max-states N   cover states per loop search (default 1000000)\n"
    "  --weights W      disk parametrization: uniform, mean_value (default) or cotangent\n"
    "  --output-inverse-vtpm H  also write the inverse homeomorphism B -> A to H\n"
    "  --no-check       do not infer the homology maps of G (and H) again (by default they must\n"
    "                   equal M and M^-1)\n"
    "  --svg F          SVG snapshot of A with its loops\n"
    "  --svg-target F   SVG snapshot of B with its loops\n"
    "  --json           print one JSON object\n"
    "  --quiet          print nothing but errors (and the JSON object with --json)\n"
    "  --help           this text\n"
    "\n"
    "Exit codes: 0 success, 1 usage or input error, 2 no loop system within the limits, a\n"
    "parametrization that is not injective, or a map G (H) whose homology map is not M (M^-1).";

SMT::Parametrization_weights parse_weights(const std::string& w) {
  if(w == "uniform") return SMT::Parametrization_weights::uniform;
  if(w == "mean_value") return SMT::Parametrization_weights::mean_value;
  if(w == "cotangent") return SMT::Parametrization_weights::cotangent;
  throw smt_tool::Usage_error("--weights must be uniform, mean_value or cotangent, not '" + w + "'");
}

void write_svg(const std::string& path, const Mesh& mesh, const SMT::Cut_loop_system& loops, const std::string& title) {
  SMT::IO::Svg_snapshot svg;
  SMT::IO::Svg_style style;
  style.title = title;
  svg.set_style(style);
  svg.set_face_graph(mesh);
  for(std::size_t i = 0; i < loops.polylines.size(); ++i)
    svg.add_polyline(loops.polylines[i], SMT::IO::palette_color(i), 3.0, true);
  if(!loops.polylines.empty()) svg.add_marker(loops.polylines.front().front(), "#000000", 5.0);
  svg.write_file(path);
}

int run(int argc, char** argv) {
  const smt_tool::Arguments args(argc, argv, {"--json", "--quiet", "--help", "-h", "--no-check"},
                                 {"--source", "--target", "--vtpm", "--output-vtpm", "--time-limit", "--max-states",
                                  "--weights", "--svg", "--svg-target", "--output-inverse-vtpm"});
  if(args.flag("--help") || args.flag("-h")) {
    std::cout << usage << std::endl;
    return smt_tool::success;
  }
  if(!args.positional().empty()) throw smt_tool::Usage_error("unexpected argument '" + args.positional().front() + "'");
  for(const char* required : {"--source", "--target", "--vtpm", "--output-vtpm"})
    if(!args.has(required)) throw smt_tool::Usage_error(std::string(required) + " is required");
  const double time_limit = args.number("--time-limit", 60.0);
  if(!(time_limit > 0)) throw smt_tool::Usage_error("--time-limit must be positive");
  const long max_states = args.integer("--max-states", 1000000);
  if(max_states < 1) throw smt_tool::Usage_error("--max-states must be positive");
  const SMT::Parametrization_weights weights = parse_weights(args.value("--weights", "mean_value"));
  const bool quiet = args.flag("--quiet");
  const auto t0 = std::chrono::steady_clock::now();

  Mesh a, b;
  SMT::IO::read_closed_surface_mesh(args.value("--source"), a, "compatible cut graphs", true);
  SMT::IO::read_closed_surface_mesh(args.value("--target"), b, "compatible cut graphs", true);
  const SMT::Vertex_to_point_map F = SMT::IO::read_vertex_to_point_map(args.value("--vtpm"), a, b);
  const auto np = SMT::parameters::time_limit(time_limit)
                      .node_limit(static_cast<std::size_t>(max_states))
                      .parametrization_weights(weights)
                      .progress(!quiet && !args.flag("--json"));
  const SMT::Compatible_cut_graph_result r = SMT::compatible_cut_graph(a, b, F, np);
  if(!r.success) {
    std::cerr << "compatible_cut_graph: " << r.status << std::endl;
    return smt_tool::no_solution;
  }
  if(!r.is_homeomorphism()) {
    std::cerr << "compatible_cut_graph: the disk parametrizations are not injective (" << r.inverted_faces << " inverted, "
              << r.degenerate_faces << " degenerate triangles, exact test)" << std::endl;
    return smt_tool::no_solution;
  }
  const SMT::Vertex_to_point_map G(a, b, r.forward);
  const bool inverse = args.has("--output-inverse-vtpm");
  const SMT::Vertex_to_point_map H(b, a, r.inverse);
  bool check_equal = true, check_inverse_equal = true;
  SMT::Integer_matrix check, check_inverse;
  const auto t_check = std::chrono::steady_clock::now();
  if(!args.flag("--no-check")) {
    check = SMT::infer_homology_map(a, b, G, SMT::parameters::time_limit(time_limit)).homology_matrix;
    check_equal = check == r.homology_matrix;
    if(!check_equal) {
      std::cerr << "compatible_cut_graph: the homology map of the constructed map is " << SMT::to_json(check)
                << ", not M = " << SMT::to_json(r.homology_matrix) << std::endl;
      return smt_tool::no_solution;
    }
    if(inverse) {
      const SMT::Integer_matrix expected = SMT::exact_inverse_unimodular(r.homology_matrix);
      check_inverse = SMT::infer_homology_map(b, a, H, SMT::parameters::time_limit(time_limit)).homology_matrix;
      check_inverse_equal = check_inverse == expected;
      if(!check_inverse_equal) {
        std::cerr << "compatible_cut_graph: the homology map of the constructed inverse is " << SMT::to_json(check_inverse)
                  << ", not M^-1 = " << SMT::to_json(expected) << std::endl;
        return smt_tool::no_solution;
      }
    }
  }
  const double check_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_check).count();
  smt_tool::Output_files outputs;
  outputs.add(args.value("--output-vtpm"));
  SMT::IO::write_vertex_to_point_map(args.value("--output-vtpm"), G);
  if(inverse) {
    outputs.add(args.value("--output-inverse-vtpm"));
    SMT::IO::write_vertex_to_point_map(args.value("--output-inverse-vtpm"), H);
  }
  if(args.has("--svg")) {
    outputs.add(args.value("--svg"));
    write_svg(args.value("--svg"), a, r.on_a, "A: loops in classes e_i");
  }
  if(args.has("--svg-target")) {
    outputs.add(args.value("--svg-target"));
    write_svg(args.value("--svg-target"), b, r.on_b, "B: loops in classes M e_i");
  }
  outputs.commit();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::vector<double> lengths_a = r.on_a.lengths, lengths_b = r.on_b.lengths;
  if(args.flag("--json")) {
    smt_tool::Json_object json;
    json.add("source", args.value("--source"))
        .add("target", args.value("--target"))
        .add("vtpm", args.value("--vtpm"))
        .add("output_vtpm", args.value("--output-vtpm"))
        .raw("output_inverse_vtpm", inverse ? "\"" + smt_tool::json_escape(args.value("--output-inverse-vtpm")) + "\"" : std::string("null"))
        .add("genus", r.genus)
        .raw("homology_matrix", SMT::to_json(r.homology_matrix))
        .add_array("rotation", r.rotation)
        .add("root_a", r.on_a.root)
        .add("root_b", r.on_b.root)
        .add_array("loop_lengths_a", lengths_a)
        .add_array("loop_lengths_b", lengths_b)
        .add("states_a", r.on_a.states)
        .add("states_b", r.on_b.states)
        .add("inference_s", r.inference_seconds)
        .add("search_s", r.search_seconds)
        .add("overlay_s", r.overlay_seconds)
        .add("check_s", check_seconds)
        .add("simplicity_retries", r.on_a.simplicity_retries + r.on_b.simplicity_retries)
        .add("simple_searches", r.on_a.simple_searches + r.on_b.simple_searches)
        .add("touching_vertices", r.on_a.touching_vertices + r.on_b.touching_vertices)
        .add("doubled_edges", r.on_a.doubled_edges + r.on_b.doubled_edges)
        .add("intersections_match", r.intersections_match)
        .add("root_splits_a", r.root_splits_a)
        .add("root_splits_b", r.root_splits_b)
        .add("wall_splits_a", r.wall_splits_a)
        .add("wall_splits_b", r.wall_splits_b)
        .add("chord_splits_a", r.chord_splits_a)
        .add("chord_splits_b", r.chord_splits_b)
        .add("disk_triangles_a", r.disk_triangles_a)
        .add("disk_triangles_b", r.disk_triangles_b)
        .add("inverted_faces", r.inverted_faces)
        .add("degenerate_faces", r.degenerate_faces)
        .add("outside_locations", r.outside_locations)
        .add("inverse_outside_locations", r.inverse_outside_locations)
        .add("checked", !args.flag("--no-check"))
        .raw("check_homology_matrix", args.flag("--no-check") ? std::string("null") : SMT::to_json(check))
        .add("check_equal", check_equal)
        .raw("check_inverse_homology_matrix", args.flag("--no-check") || !inverse ? std::string("null") : SMT::to_json(check_inverse))
        .add("check_inverse_equal", check_inverse_equal)
        .add("time_s", seconds);
    std::cout << json.str() << std::endl;
  } else if(!quiet) {
    std::cout << "genus " << r.genus << ", homology map M = " << SMT::to_json(r.homology_matrix) << "\n"
              << "loops on A (root " << r.on_a.root << ") and B (root " << r.on_b.root << "), cyclic order "
              << "at the roots:";
    for(int c : r.rotation) std::cout << " " << (c / 2) << (c % 2 ? "-" : "+");
    std::cout << "\n";
    for(std::size_t i = 0; i < lengths_a.size(); ++i)
      std::cout << "  loop " << i << ": length " << lengths_a[i] << " on A, " << lengths_b[i] << " on B\n";
    std::cout << "intersection numbers match: " << (r.intersections_match ? "yes" : "no") << "; disks of "
              << r.disk_triangles_a << " and " << r.disk_triangles_b << " triangles, " << r.inverted_faces << " inverted, "
              << r.degenerate_faces << " degenerate\n";
    if(!args.flag("--no-check")) std::cout << "homology map of the constructed map: " << SMT::to_json(check) << " (equal to M)\n";
    if(!args.flag("--no-check") && inverse)
      std::cout << "homology map of the constructed inverse: " << SMT::to_json(check_inverse) << " (equal to M^-1)\n";
    std::cout << "wrote " << args.value("--output-vtpm") << " in " << seconds << " s" << std::endl;
  }
  return smt_tool::success;
}

} // namespace

int main(int argc, char** argv) {
  return smt_tool::run("compatible_cut_graph", usage, [&] { return run(argc, argv); });
}
