// dehn_twist_map: composes a vertex-to-point map F: A -> B with a Dehn twist of B (thesis
// 3.4.2) along basis loop K of B, or along a separating cycle, realized by a 360 degree twist
// of a ribbon around the loop, and writes G = T o F as a .vtpm file that infer_homology_map
// reads back. The homology map of G is T_K M_F with T_K = I + e_K e_K^T Omega_B.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_tool.h"

// svg_snapshot.h first: it names CGAL::parameters as `parameters::`, which means
// Surface_map_topology::parameters once parameters.h has been included (reported upstream).
#include <CGAL/Surface_map_topology/IO/svg_snapshot.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/mapping_class.h>
#include <CGAL/Surface_map_topology/surface_maps.h>
#include <CGAL/Surface_map_topology/topology.h>

#include <chrono>
#include <iostream>
#include <memory>

namespace SMT = CGAL::Surface_map_topology;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

namespace {

const char* const usage =
    "usage: dehn_twist_map --source A --target B --vtpm F (--loop K | --separating) --output-vtpm G [options]\n"
    "\n"
    "Composes the vertex-to-point map F from A to B with a Dehn twist of B and writes G = T o F.\n"
    "The twist turns a ribbon of triangles around the twist curve by 360 degrees: points are moved\n"
    "along the curve by a fraction of its length rising from 0 to 1 across the ribbon.\n"
    "  --loop K        twist along basis loop K of B (tree-cotree basis at --base-vertex);\n"
    "                  the homology map becomes T_K M_F, T_K = I + e_K e_K^T Omega_B\n"
    "  --separating    twist along a separating cycle of B (genus >= 2); homology is unchanged\n"
    "\n"
    "options:\n"
    "  --base-vertex V   base vertex of B's homology basis (default 0, as infer_homology_map)\n"
    "  --rings R         largest ribbon width in rings of triangles on each side (default 6);\n"
    "                    inference resolves twists whose ribbon is wide compared with the loop\n"
    "  --inverse         apply the inverse twist\n"
    "  --svg F           SVG snapshot of B with the twist curve and the ribbon's moved points\n"
    "  --json            print one JSON object\n"
    "  --quiet           print nothing but errors (and the JSON object with --json)\n"
    "  --help            this text\n"
    "\n"
    "Exit codes: 0 success, 1 usage or input error, 2 no ribbon could be built around the curve.";

int run(int argc, char** argv) {
  const smt_tool::Arguments args(argc, argv, {"--json", "--quiet", "--help", "-h", "--separating", "--inverse"},
                                 {"--source", "--target", "--vtpm", "--loop", "--output-vtpm", "--base-vertex", "--rings",
                                  "--svg"});
  if(args.flag("--help") || args.flag("-h")) {
    std::cout << usage << std::endl;
    return smt_tool::success;
  }
  if(!args.positional().empty()) throw smt_tool::Usage_error("unexpected argument '" + args.positional().front() + "'");
  for(const char* required : {"--source", "--target", "--vtpm", "--output-vtpm"})
    if(!args.has(required)) throw smt_tool::Usage_error(std::string(required) + " is required");
  if(args.has("--loop") == args.flag("--separating"))
    throw smt_tool::Usage_error("give exactly one of --loop K and --separating");
  const long rings = args.integer("--rings", 6);
  if(rings < 1 || rings > 1000) throw smt_tool::Usage_error("--rings must be between 1 and 1000");
  const int direction = args.flag("--inverse") ? -1 : 1;
  const auto t0 = std::chrono::steady_clock::now();

  Mesh a, b;
  SMT::IO::read_closed_surface_mesh(args.value("--source"), a, "the Dehn twist", true);
  SMT::IO::read_closed_surface_mesh(args.value("--target"), b, "the Dehn twist", true);
  const SMT::Vertex_to_point_map F = SMT::IO::read_vertex_to_point_map(args.value("--vtpm"), a, b);
  const auto basis = SMT::compute_homology_basis(b, SMT::parameters::base_vertex(static_cast<int>(args.integer("--base-vertex", 0))));
  const int genus_a = SMT::genus(a);
  if(genus_a != basis.genus())
    throw SMT::Invalid_input("genus mismatch: the source " + args.value("--source") + " has genus " + std::to_string(genus_a) +
                             ", the target " + args.value("--target") + " genus " + std::to_string(basis.genus()));
  const SMT::Integer_matrix omega = SMT::intersection_form(basis);
  std::vector<int> curve;
  std::string curve_kind;
  int loop = -1;
  SMT::Integer_matrix action;
  if(args.has("--loop")) {
    loop = static_cast<int>(args.integer("--loop", 0));
    if(basis.genus() == 0) throw SMT::Invalid_input("the target has genus 0: it has no basis loops to twist along");
    curve = SMT::simple_basis_cycle(basis, loop); // throws for an index out of range
    curve_kind = "basis loop " + std::to_string(loop);
    action = SMT::dehn_twist_matrix_along_basis_loop(omega, loop, direction);
  } else {
    const SMT::Separating_cycle sc = SMT::separating_cycle(basis.indexed_mesh());
    curve = sc.halfedges;
    curve_kind = "separating cycle (genus " + std::to_string(sc.genus_left) + " | " +
                 std::to_string(basis.genus() - sc.genus_left) + ", " + sc.function + ")";
    action = SMT::Integer_matrix::Identity(omega.rows(), omega.cols());
  }
  std::unique_ptr<SMT::Ribbon_twist> twist;
  try {
    twist = std::make_unique<SMT::Ribbon_twist>(basis.indexed_mesh(), curve, static_cast<int>(rings));
  } catch(const SMT::Invalid_input& e) {
    std::cerr << "dehn_twist_map: " << e.what() << std::endl;
    return smt_tool::no_solution;
  }
  const SMT::Vertex_to_point_map G = twist->compose(F, direction);
  std::size_t moved = 0;
  for(std::size_t v = 0; v < G.points().size(); ++v) moved += G.point(v) != F.point(v);
  smt_tool::Output_files outputs; // a failed --svg removes the map written before it
  outputs.add(args.value("--output-vtpm"));
  SMT::IO::write_vertex_to_point_map(args.value("--output-vtpm"), G); // atomic: temporary file + rename
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  if(args.has("--svg")) {
    const auto& m = basis.indexed_mesh();
    SMT::IO::Svg_snapshot svg;
    svg.set_face_graph(b);
    std::vector<std::array<double, 3>> pts;
    for(int g : curve) pts.push_back(m.points[m.source(g)]);
    svg.add_polyline(pts, "#d62728", 3.0, true);
    for(std::size_t v = 0; v < G.points().size(); ++v)
      if(G.point(v) != F.point(v)) {
        svg.add_polyline({F.position(v), G.position(v)}, "#1f77b4", 1.0, false);
        svg.add_marker(G.position(v), "#1f77b4", 1.5);
      }
    outputs.add(args.value("--svg"));
    svg.write_file(args.value("--svg"));
  }
  outputs.commit();
  if(args.flag("--json")) {
    smt_tool::Json_object json;
    json.add("source", args.value("--source"))
        .add("target", args.value("--target"))
        .add("vtpm", args.value("--vtpm"))
        .add("output_vtpm", args.value("--output-vtpm"))
        .add("genus", basis.genus())
        .add("curve", curve_kind)
        .add("loop", loop)
        .add("direction", direction)
        .add("curve_edges", curve.size())
        .add("curve_length", twist->cycle_length())
        .add("ribbon_triangles", twist->faces().size())
        .add("ribbon_rings_left", twist->left_rings())
        .add("ribbon_rings_right", twist->right_rings())
        .add("moved_points", moved)
        .add("mapped_points", G.number_of_mapped_vertices())
        .raw("omega_b", SMT::to_json(omega))
        .raw("homology_action", SMT::to_json(action))
        .add("time_s", seconds);
    std::cout << json.str() << std::endl;
  } else if(!args.flag("--quiet")) {
    std::cout << "Dehn twist" << (direction < 0 ? " (inverse)" : "") << " along " << curve_kind << " of "
              << args.value("--target") << ": " << curve.size() << " edges, length " << twist->cycle_length()
              << "; ribbon of " << twist->faces().size() << " triangles (" << twist->left_rings() << " rings left, "
              << twist->right_rings() << " right); " << moved << " of " << G.number_of_mapped_vertices()
              << " points moved\nhomology action on B (G_* = T F_*): " << SMT::to_json(action) << "\nwrote "
              << args.value("--output-vtpm") << " in " << seconds << " s" << std::endl;
  }
  return smt_tool::success;
}

} // namespace

int main(int argc, char** argv) {
  return smt_tool::run("dehn_twist_map", usage, [&] { return run(argc, argv); });
}
