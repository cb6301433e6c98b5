// homology_basis: computes a tree-cotree homology basis of a closed surface (thesis 2.3.4),
// its intersection form (2.4.4) and the dual harmonic cohomology basis (5.4.3); prints genus,
// loop lengths and Omega, and optionally writes an SVG picture of the mesh with its loops.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_tool.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/IO/svg_snapshot.h>
#include <CGAL/Surface_map_topology/cohomology_basis.h>
#include <CGAL/Surface_map_topology/homology_basis.h>
#include <CGAL/Surface_map_topology/intersection_form.h>

#include <iostream>

namespace SMT = CGAL::Surface_map_topology;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

namespace {

const char* const usage =
    "usage: homology_basis MESH [--base-vertex V] [--svg FILE] [--view X,Y,Z] [--json] [--quiet]\n"
    "\n"
    "Computes a homology basis of the closed surface MESH (OFF, OBJ, PLY, STL) by tree-cotree\n"
    "decomposition, its intersection form Omega (checked exactly: antisymmetric, det 1) and the\n"
    "dual harmonic cohomology basis.\n"
    "\n"
    "  --base-vertex V  root of the system of loops (default: vertex 0)\n"
    "  --svg FILE       write a picture of the mesh with its loops\n"
    "  --view X,Y,Z     view direction of the picture (default -0.35,-0.3,-1)\n"
    "  --json           print one JSON object (genus, omega, loop_lengths, harmonic_time_s,\n"
    "                   period_residual, ...) instead of text\n"
    "  --quiet          print nothing but errors (and the JSON object with --json)\n"
    "  --help           this text\n"
    "\n"
    "Exit codes: 0 success, 1 usage or input error.";

std::array<double, 3> parse_direction(const std::string& s) {
  std::array<double, 3> d{};
  std::istringstream in(s);
  char comma1 = 0, comma2 = 0;
  if(!(in >> d[0] >> comma1 >> d[1] >> comma2 >> d[2]) || comma1 != ',' || comma2 != ',')
    throw smt_tool::Usage_error("--view expects X,Y,Z, found '" + s + "'");
  return d;
}

void write_picture(const Mesh& mesh, const SMT::Homology_basis<Mesh>& basis, const std::string& path,
                   const std::string& view) {
  SMT::IO::Svg_style style;
  if(!view.empty()) style.view_direction = parse_direction(view);
  style.title = "homology basis: genus " + std::to_string(basis.genus());
  SMT::IO::Svg_snapshot svg(style);
  svg.set_face_graph(mesh);
  const auto& m = basis.indexed_mesh();
  for(std::size_t i = 0; i < basis.size(); ++i) {
    std::vector<std::array<double, 3>> points;
    for(int h : basis.loop_halfedge_indices(i)) points.push_back(m.points[m.source(h)]);
    svg.add_polyline(points, SMT::IO::palette_color(i), 3.0, true);
  }
  svg.add_marker(m.points[basis.base_vertex_index()], "#000000", 5, "base");
  svg.write_file(path);
}

int run(int argc, char** argv) {
  const smt_tool::Arguments args(argc, argv, {"--json", "--quiet", "--help", "-h"}, {"--base-vertex", "--svg", "--view"});
  if(args.flag("--help") || args.flag("-h")) {
    std::cout << usage << std::endl;
    return smt_tool::success;
  }
  if(args.positional().size() != 1) throw smt_tool::Usage_error("expected exactly one mesh file");
  const std::string path = args.positional().front();
  Mesh mesh;
  SMT::IO::read_closed_surface_mesh(path, mesh, "homology basis");
  const int base = static_cast<int>(args.integer("--base-vertex", 0));
  const auto basis = SMT::compute_homology_basis(mesh, SMT::parameters::base_vertex(base));
  const SMT::Integer_matrix omega = SMT::intersection_form(basis);
  const SMT::Harmonic_basis harmonic = SMT::harmonic_cohomology_basis(basis);
  if(args.has("--svg")) write_picture(mesh, basis, args.value("--svg"), args.value("--view"));

  std::vector<double> lengths;
  for(std::size_t i = 0; i < basis.size(); ++i) lengths.push_back(basis.loop_length(i));
  if(args.flag("--json")) {
    smt_tool::Json_object json;
    json.add("mesh", path)
        .add("vertices", basis.indexed_mesh().num_used_vertices())
        .add("faces", basis.indexed_mesh().num_faces())
        .add("genus", basis.genus())
        .add("base_vertex", basis.base_vertex_index())
        .raw("omega", SMT::to_json(omega))
        .add("omega_determinant", static_cast<long>(SMT::exact_determinant(omega)))
        .add_array("loop_lengths", lengths)
        .add("harmonic_time_s", harmonic.total_time_s())
        .add("period_residual", harmonic.period_residual)
        .add("closedness_residual", harmonic.closedness_residual)
        .add("coclosedness_residual", harmonic.coclosedness_residual)
        .add("degenerate_triangles", harmonic.degenerate_triangles);
    if(args.has("--svg")) json.add("svg", args.value("--svg"));
    std::cout << json.str() << std::endl;
  } else if(!args.flag("--quiet")) {
    std::cout << path << ": " << basis.indexed_mesh().num_used_vertices() << " vertices, genus " << basis.genus()
              << ", base vertex " << basis.base_vertex_index() << "\n";
    for(std::size_t i = 0; i < basis.size(); ++i)
      std::cout << "  loop " << i << ": " << basis.loop_halfedge_indices(i).size() << " edges, length "
                << basis.loop_length(i) << "\n";
    std::cout << "intersection form Omega (exact; antisymmetric, determinant "
              << SMT::exact_determinant(omega) << "):\n";
    for(Eigen::Index i = 0; i < omega.rows(); ++i) {
      std::cout << "  ";
      for(Eigen::Index j = 0; j < omega.cols(); ++j) std::cout << std::setw(3) << omega(i, j);
      std::cout << "\n";
    }
    std::cout << "harmonic cohomology basis: " << harmonic.total_time_s() << " s, period residual "
              << harmonic.period_residual << ", co-closedness residual " << harmonic.coclosedness_residual;
    if(harmonic.degenerate_triangles)
      std::cout << "\n  warning: " << harmonic.degenerate_triangles
                << " degenerate triangles; edge lengths mollified by " << harmonic.mollification;
    std::cout << std::endl;
    if(args.has("--svg")) std::cout << "picture written to " << args.value("--svg") << std::endl;
  }
  return smt_tool::success;
}

} // namespace

int main(int argc, char** argv) {
  return smt_tool::run("homology_basis", usage, [&] { return run(argc, argv); });
}
