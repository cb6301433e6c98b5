// transfer_harmonic_field: transfers a harmonic vector field from surface A to surface B through
// the cohomology map of a vertex-to-point map (thesis 5.5.3): the field is given by its
// periods along A's basis loops (--coefficients) or as a per-face vector field whose harmonic
// part is taken (--field); on B it is the harmonic field with the periods Mbar c. With --field
// the tool also measures the field's turning numbers along A's loops (as an N-direction field)
// and prints the turning numbers the homology map prescribes on B's loops.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_tool.h"
#include "smt_tool_start.h"

// svg_snapshot.h first: it names CGAL::parameters as `parameters::` (see dehn_twist_map.cpp).
#include <CGAL/Surface_map_topology/IO/svg_snapshot.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_map_topology/IO/face_vector_field_io.h>
#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/infer_homology_map.h>
#include <CGAL/Surface_map_topology/surface_maps.h>
#include <CGAL/Surface_map_topology/transfer_harmonic_field.h>
#include <CGAL/Surface_map_topology/turning_numbers.h>

#include <chrono>
#include <iostream>
#include <limits>
#include <optional>
#include <set>

namespace SMT = CGAL::Surface_map_topology;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

namespace {

const char* const usage =
    "usage: transfer_harmonic_field --source A --target B --vtpm F (--coefficients C | --field FILE) [options]\n"
    "\n"
    "Infers the homology map M of the vertex-to-point map F from A to B and transfers a harmonic\n"
    "vector field through the cohomology map Mbar = M^-T: the field with periods c along A's basis\n"
    "loops becomes the harmonic field with periods Mbar c along B's loops.\n"
    "  --coefficients C   the periods c1,...,c2g along A's loops (comma-separated numbers)\n"
    "  --field FILE       a tangent vector per face of A (format below); its harmonic part is\n"
    "                     transferred, and its turning numbers along A's loops are measured and\n"
    "                     transferred through M (exact law on the torus; see the manual)\n"
    "\n"
    "options:\n"
    "  --rosy N           read --field as an N-direction field for the turning numbers (default 1)\n"
    "  --base-vertices VA VB  base vertices of the homology bases (default 0 0)\n"
    "  --time-limit S     time limit of the homology inference's integer program (default 60)\n"
    "  --output-field G   write the transferred field on B (one vector per face, format below)\n"
    "  --svg F            SVG snapshot of B with the transferred field (arrows) and B's loops\n"
    "  --svg-source F     SVG snapshot of A with the source field and A's loops\n"
    "  --arrows K         about K arrows per snapshot, spread evenly (default 600)\n"
    "  --json             print one JSON object\n"
    "  --quiet            print nothing but errors (and the JSON object with --json)\n"
    "  --help             this text\n"
    "\n"
    "Field files: comment lines start with '#'; the first line is 'face_vector_field F' with F the\n"
    "number of faces of the (triangulated) mesh; then F lines 'x y z', one vector per face in the\n"
    "mesh file's face order.\n"
    "\n"
    "Exit codes: 0 success, 1 usage or input error, 2 no homology map within the time limit.";

std::vector<double> parse_list(const std::string& text, const std::string& option) {
  std::vector<double> values;
  std::size_t start = 0;
  while(start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string token = text.substr(start, comma - start);
    char* end = nullptr;
    const double x = std::strtod(token.c_str(), &end);
    if(token.empty() || end != token.c_str() + token.size() || !std::isfinite(x))
      throw smt_tool::Usage_error(option + " expects finite numbers separated by commas, found '" + token + "'");
    values.push_back(x);
    start = comma + 1;
  }
  return values;
}

/// Arrows of a face vector field on about `limit` faces spread evenly over the surface (the
/// first face of each cell of a grid of cubes whose size gives `limit` cells of surface area),
/// each centred at the face's centroid, its length proportional to the vector.
void add_arrows(SMT::IO::Svg_snapshot& svg, const SMT::internal::Indexed_mesh& m, const SMT::Face_vector_field& x,
                std::size_t limit, const std::string& color) {
  using namespace SMT::internal::face_field;
  double longest = 0, area = 0;
  for(const auto& v : x) longest = std::max(longest, norm3(v));
  for(int f = 0; f < m.num_faces(); ++f) {
    const int h = m.face_halfedge[f];
    area += 0.5 * norm3(cross3(halfedge_vector(m, h), halfedge_vector(m, m.next(h))));
  }
  if(!(longest > 0) || !(area > 0)) return;
  const double cell = std::sqrt(area / static_cast<double>(std::max<std::size_t>(1, limit)));
  std::set<std::array<long, 3>> used;
  for(int f = 0; f < m.num_faces(); ++f) {
    const auto t = m.triangle(f);
    const Vec3 c = (1.0 / 3.0) * (m.points[t[0]] + m.points[t[1]] + m.points[t[2]]);
    const std::array<long, 3> key{{std::lround(std::floor(c[0] / cell)), std::lround(std::floor(c[1] / cell)),
                                   std::lround(std::floor(c[2] / cell))}};
    if(!used.insert(key).second) continue;
    const Vec3 d = (0.8 * cell / longest) * x[f];
    if(!(norm3(d) > 0.05 * cell)) continue; // too short to draw
    const Vec3 side = 0.18 * cross3(face_normal(m, f), d);
    const Vec3 tail = c - 0.5 * d, tip = c + 0.5 * d, back = tip - 0.35 * d;
    svg.add_polyline({tail, tip, back + side, tip, back - side}, color, 1.3, false);
  }
}

void add_loops(SMT::IO::Svg_snapshot& svg, const SMT::Homology_basis<Mesh>& basis) {
  const auto& m = basis.indexed_mesh();
  for(std::size_t i = 0; i < basis.size(); ++i) {
    std::vector<std::array<double, 3>> pts;
    for(int h : basis.loop_halfedge_indices(i)) pts.push_back(m.points[m.source(h)]);
    svg.add_polyline(pts, SMT::IO::palette_color(i + 1), 2.5, true);
  }
}

std::string json_vector(const Eigen::VectorXd& v) {
  std::string s = "[";
  for(Eigen::Index i = 0; i < v.size(); ++i) s += (i ? "," : "") + smt_tool::Json_object::number(v[i]);
  return s + "]";
}

std::string json_integers(const SMT::Integer_vector& v) {
  std::string s = "[";
  for(Eigen::Index i = 0; i < v.size(); ++i) s += (i ? "," : "") + std::to_string(v[i]);
  return s + "]";
}

void add_field_json(smt_tool::Json_object& json, const std::string& prefix, const SMT::Harmonic_field& x) {
  json.raw(prefix + "coefficients", json_vector(x.coefficients))
      .raw(prefix + "measured_periods", json_vector(x.measured_periods))
      .add(prefix + "period_residual", x.period_residual)
      .add(prefix + "closedness_residual", x.closedness_residual)
      .add(prefix + "tangential_residual", x.tangential_residual)
      .add(prefix + "coclosedness_residual", x.coclosedness_residual);
}

int run(int argc, char** argv) {
  const smt_tool::Arguments args(argc, argv, {"--json", "--quiet", "--help", "-h"},
                                 {"--source", "--target", "--vtpm", "--coefficients", "--field", "--rosy", "--time-limit",
                                  "--output-field", "--svg", "--svg-source", "--arrows"},
                                 {{"--base-vertices", 2}});
  if(smt_tool::help_or_check_required(args, usage, {"--source", "--target", "--vtpm"})) return smt_tool::success;
  if(args.has("--coefficients") == args.has("--field"))
    throw smt_tool::Usage_error("give exactly one of --coefficients C and --field FILE");
  const long rosy = args.integer("--rosy", 1);
  if(rosy < 1 || rosy > 64) throw smt_tool::Usage_error("--rosy must be between 1 and 64");
  if(args.has("--rosy") && !args.has("--field")) throw smt_tool::Usage_error("--rosy needs --field");
  const long arrows = args.integer("--arrows", 600);
  if(arrows < 1) throw smt_tool::Usage_error("--arrows must be at least 1");
  const double time_limit = args.number("--time-limit", 60.0);
  if(time_limit <= 0) throw smt_tool::Usage_error("--time-limit must be positive");
  std::pair<int, int> bases(0, 0);
  if(args.has("--base-vertices")) {
    const auto& v = args.values("--base-vertices");
    int parsed[2];
    for(int k = 0; k < 2; ++k) {
      char* end = nullptr;
      const long x = std::strtol(v[k].c_str(), &end, 10);
      if(v[k].empty() || end != v[k].c_str() + v[k].size() || x < 0 || x > std::numeric_limits<int>::max())
        throw smt_tool::Usage_error("--base-vertices expects two vertex indices, found '" + v[k] + "'");
      parsed[k] = static_cast<int>(x);
    }
    bases = {parsed[0], parsed[1]};
  }
  std::vector<double> given;
  if(args.has("--coefficients")) given = parse_list(args.value("--coefficients"), "--coefficients");
  const auto t0 = std::chrono::steady_clock::now();

  Mesh a, b;
  SMT::IO::read_surface_mesh(args.value("--source"), a, true); // the harmonic bases need triangles
  SMT::IO::read_surface_mesh(args.value("--target"), b, true);
  const SMT::Vertex_to_point_map map = SMT::IO::read_vertex_to_point_map(args.value("--vtpm"), a, b);
  std::optional<SMT::Face_vector_field> field;
  if(args.has("--field")) field = SMT::IO::read_face_vector_field(args.value("--field"), num_faces(a));
  const bool quiet = args.flag("--quiet");
  if(!quiet && !args.flag("--json")) std::cerr << "inferring the homology map ..." << std::endl;
  const auto r = SMT::infer_homology_map(a, b, map, SMT::parameters::base_vertex(bases).time_limit(time_limit));
  if(!r.symplectic) {
    std::cerr << "transfer_harmonic_field: no homology map within the time limit (status " << r.status << ")" << std::endl;
    return smt_tool::no_solution;
  }
  Eigen::VectorXd c;
  if(field) {
    c = SMT::harmonic_coefficients_of_field(r.basis_a, r.harmonic_a, *field);
  } else {
    if(static_cast<int>(given.size()) != 2 * r.genus)
      throw SMT::Invalid_input("--coefficients: " + std::to_string(given.size()) + " values given, expected 2g = " +
                               std::to_string(2 * r.genus) + " (one period per basis loop of A)");
    c = Eigen::Map<const Eigen::VectorXd>(given.data(), static_cast<Eigen::Index>(given.size()));
  }
  const SMT::Harmonic_field_transfer t = SMT::transfer_harmonic_field(r, c);
  std::optional<SMT::Turning_numbers> turning_a;
  SMT::Integer_vector turning_b;
  std::string turning_note;
  if(field) {
    try {
      turning_a = SMT::turning_numbers(r.basis_a, *field, static_cast<int>(rosy));
      turning_b = SMT::prescribed_turning_numbers(r.homology_matrix, turning_a->numerators);
    } catch(const SMT::Invalid_input& e) {
      turning_note = e.what(); // a field vanishing on a loop has no turning number there
    }
  }

  smt_tool::Output_files outputs; // a failed later output removes the earlier ones
  if(args.has("--output-field")) {
    outputs.add(args.value("--output-field"));
    SMT::IO::write_face_vector_field(args.value("--output-field"), t.target.face_vectors);
  }
  const auto snapshot = [&](const std::string& path, const Mesh& mesh, const SMT::Homology_basis<Mesh>& basis,
                            const SMT::Face_vector_field& x, const std::string& title) {
    SMT::IO::Svg_style style;
    style.edges = SMT::IO::Svg_edge_mode::never;
    style.hidden = SMT::IO::Svg_hidden_mode::omitted;
    style.title = title;
    SMT::IO::Svg_snapshot svg(style);
    svg.set_face_graph(mesh);
    add_loops(svg, basis);
    add_arrows(svg, basis.indexed_mesh(), x, static_cast<std::size_t>(arrows), "#1f3b73");
    outputs.add(path);
    svg.write_file(path);
  };
  if(args.has("--svg"))
    snapshot(args.value("--svg"), b, r.basis_b, t.target.face_vectors, "B: periods " + json_vector(t.target.coefficients));
  if(args.has("--svg-source"))
    snapshot(args.value("--svg-source"), a, r.basis_a, t.source.face_vectors, "A: periods " + json_vector(t.source.coefficients));
  outputs.commit();
  const double seconds = smt_tool::seconds_since(t0);

  if(args.flag("--json")) {
    smt_tool::Json_object json;
    json.add("source", args.value("--source"))
        .add("target", args.value("--target"))
        .add("vtpm", args.value("--vtpm"))
        .add("genus", r.genus)
        .add("input", field ? "field" : "coefficients")
        .raw("homology_matrix", SMT::to_json(r.homology_matrix))
        .raw("cohomology_matrix", SMT::to_json(r.cohomology_matrix))
        .add("inference_status", r.status);
    add_field_json(json, "source_", t.source);
    add_field_json(json, "target_", t.target);
    if(turning_a) {
      json.add("symmetry", turning_a->symmetry)
          .raw("turning_numerators_a", json_integers(turning_a->numerators))
          .raw("prescribed_turning_numerators_b", json_integers(turning_b))
          .add("turning_rounding_residual", turning_a->rounding_residual)
          .add("turning_matching_margin", turning_a->matching_margin)
          .add("turning_law_exact", r.genus == 1);
    } else if(!turning_note.empty()) {
      json.add("turning_numbers_error", turning_note);
    }
    json.add("time_s", seconds);
    std::cout << json.str() << std::endl;
  } else if(!quiet) {
    std::cout << "genus " << r.genus << "; homology matrix M = " << SMT::to_json(r.homology_matrix)
              << ", cohomology matrix Mbar = " << SMT::to_json(r.cohomology_matrix) << "\n"
              << "periods on A's loops: " << json_vector(t.source.coefficients) << "\n"
              << "periods on B's loops (Mbar c): " << json_vector(t.target.coefficients) << ", measured "
              << json_vector(t.target.measured_periods) << "\n"
              << "residuals on B: periods " << t.target.period_residual << ", closedness " << t.target.closedness_residual
              << ", co-closedness " << t.target.coclosedness_residual << "\n";
    if(turning_a) {
      const std::string unit = rosy > 1 ? " (in 1/" + std::to_string(rosy) + " turns)" : "";
      std::cout << "turning numbers along A's loops" << unit << ": " << json_integers(turning_a->numerators)
                << "; prescribed on B's loops: " << json_integers(turning_b)
                << (r.genus == 1 ? "" : " (genus >= 2: exact for differences of fields with the same singularities)") << "\n";
    } else if(!turning_note.empty()) {
      std::cout << "no turning numbers: " << turning_note << "\n";
    }
    std::cout << "time " << seconds << " s" << std::endl;
  }
  return smt_tool::success;
}

} // namespace

int main(int argc, char** argv) {
  return smt_tool::run("transfer_harmonic_field", usage, [&] { return run(argc, argv); });
}
