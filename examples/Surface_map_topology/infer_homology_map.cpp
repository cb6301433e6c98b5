// infer_homology_map: infers the homology map of an imperfect map between two closed surfaces
// of equal genus (thesis chapter 5) and prints it with the intersection forms, the solver's
// status and an exact symplectic check.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_homology_options.h"
#include "smt_tool.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/infer_homology_map.h>
#include <CGAL/Surface_map_topology/surface_maps.h>

#include <iostream>

namespace SMT = CGAL::Surface_map_topology;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

namespace {

const char* const usage =
    "usage: infer_homology_map --source A --target B MAP [options]\n"
    "\n"
    "Infers the homology map (a 2g x 2g integer symplectic matrix) of a map from the closed\n"
    "surface A to the closed surface B of the same genus (meshes: OFF, OBJ, PLY, STL).\n"
    "\n"
    "MAP, exactly one of:\n"
    "  --vtpm F                  vertex-to-point map A -> B (.vtpm)\n"
    "  --landmarks FA FB         corresponding landmark vertices (.pinned, .vts or id lists)\n"
    "  --fmap C PHI_A PHI_B      functional map C with eigenbases (.mat files)\n"
    "  --project                 closest-point projection of A onto B\n"
    "    --align FA FB           ... after a rigid alignment from landmark pairs\n"
    "\n"
    "options:\n"
    "  --objective field|integral  field alignment (5.16, default) or integral matching (5.15)\n"
    "  --base-vertices VA VB     base vertices of the homology bases (default 0 0)\n"
    "  --time-limit S            time limit of the integer program in seconds (default 60)\n"
    "  --smoothness W            weight of the Laplacian term of the interpolation\n"
    "  --transfer fields|paths|combined|automatic\n"
    "                            how A's cohomology basis reaches B: periodic fields (default),\n"
    "                            geodesic cycles between the samples of a sparse map (3 to 32\n"
    "                            landmarks or mapped vertices whose cycles span H_1; else exit 1),\n"
    "                            the cycles and the fields in one objective (3 to 32 samples;\n"
    "                            else exit 1), or combined when it applies and fields otherwise\n"
    "  --progress                solver progress on stderr\n"
    "  --json                    print one JSON object\n"
    "  --quiet                   print nothing but errors (and the JSON object with --json)\n"
    "  --help                    this text\n"
    "\n"
    "Exit codes: 0 success, 1 usage or input error, 2 no solution within the time limit.";

void print_matrix(const char* name, const SMT::Integer_matrix& m) {
  std::cout << name << ":\n";
  for(Eigen::Index i = 0; i < m.rows(); ++i) {
    std::cout << "  ";
    for(Eigen::Index j = 0; j < m.cols(); ++j) std::cout << std::setw(4) << m(i, j);
    std::cout << "\n";
  }
}

template <class Map, class Params>
int infer_and_report(const Mesh& a, const Mesh& b, const Map& map, const Params& np, const smt_tool::Arguments& args,
                     const std::string& map_kind) {
  const auto r = SMT::infer_homology_map(a, b, map, np);
  const bool solved = r.status == "optimal" || r.status == "trivial" || r.symplectic;
  if(args.flag("--json")) {
    smt_tool::Json_object json;
    json.add("source", args.value("--source")).add("target", args.value("--target")).add("map", map_kind).merge(SMT::to_json(r));
    std::cout << json.str() << std::endl;
  } else if(!args.flag("--quiet")) {
    std::cout << "genus " << r.genus << "; map: " << map_kind << "; transfer: " << r.period_transfer;
    if(r.period_transfer != "fields")
      std::cout << " (" << r.consistent_cycles << " of " << r.sample_cycles << " geodesic cycles consistent)";
    std::cout << "\n";
    print_matrix("homology matrix M (f_*[B_A h] = [B_B M h])", r.homology_matrix);
    print_matrix("cohomology matrix Mbar = M^-T", r.cohomology_matrix);
    print_matrix("Omega_A", r.omega_a);
    print_matrix("Omega_B", r.omega_b);
    std::cout << "objective " << SMT::to_string(r.objective_kind) << " = " << r.objective << ", lower bound "
              << r.lower_bound << ", status " << r.status << ", " << r.solver_nodes << " nodes\n"
              << "exact check M^T Omega_B M = Omega_A: " << (r.symplectic ? "yes" : "NO") << "\n"
              << "rounded unconstrained solution symplectic: " << (r.rounded_is_symplectic ? "yes" : "no") << "\n"
              << "time " << r.total_time_s << " s (bases " << r.basis_time_s << ", harmonic " << r.harmonic_time_s
              << ", transfer " << r.transfer_time_s << ", solve " << r.solve_time_s << ")" << std::endl;
  }
  return solved ? smt_tool::success : smt_tool::no_solution;
}

int run(int argc, char** argv) {
  const smt_tool::Arguments args(argc, argv, {"--json", "--quiet", "--help", "-h", "--project", "--progress"},
                                 {"--source", "--target", "--vtpm", "--objective", "--time-limit", "--smoothness", "--transfer"},
                                 {{"--landmarks", 2}, {"--fmap", 3}, {"--align", 2}, {"--base-vertices", 2}});
  if(args.flag("--help") || args.flag("-h")) {
    std::cout << usage << std::endl;
    return smt_tool::success;
  }
  if(!args.has("--source") || !args.has("--target")) throw smt_tool::Usage_error("--source and --target are required");
  if(!args.positional().empty()) throw smt_tool::Usage_error("unexpected argument '" + args.positional().front() + "'");
  const int kinds = args.has("--vtpm") + args.has("--landmarks") + args.has("--fmap") + args.flag("--project");
  if(kinds != 1) throw smt_tool::Usage_error("give exactly one map: --vtpm, --landmarks, --fmap or --project");
  if(args.has("--align") && !args.flag("--project")) throw smt_tool::Usage_error("--align needs --project");

  SMT::Homology_objective objective = SMT::Homology_objective::field_alignment;
  const std::string o = args.value("--objective", "field");
  if(o == "integral")
    objective = SMT::Homology_objective::integral_matching;
  else if(o != "field")
    throw smt_tool::Usage_error("--objective expects 'field' or 'integral', found '" + o + "'");
  std::pair<int, int> bases(0, 0);
  if(args.has("--base-vertices")) {
    const auto& v = args.values("--base-vertices");
    char* end = nullptr;
    bases.first = static_cast<int>(std::strtol(v[0].c_str(), &end, 10));
    bases.second = static_cast<int>(std::strtol(v[1].c_str(), &end, 10));
  }
  const SMT::Period_transfer transfer = smt_tool::period_transfer_option(args);
  const double time_limit = args.number("--time-limit", 60.0);
  if(time_limit <= 0) throw smt_tool::Usage_error("--time-limit must be positive");

  Mesh a, b;
  SMT::IO::read_closed_surface_mesh(args.value("--source"), a, "homology inference", true); // the harmonic basis needs triangles
  SMT::IO::read_closed_surface_mesh(args.value("--target"), b, "homology inference", true);
  const auto map_np = SMT::parameters::smoothness_weight(args.number("--smoothness", SMT::Interpolation_options().smoothness_weight));
  const auto np = SMT::parameters::base_vertex(bases)
                      .objective(objective)
                      .time_limit(time_limit)
                      .period_transfer(transfer)
                      .progress(args.flag("--progress") && !args.flag("--quiet"));
  if(args.has("--vtpm"))
    return infer_and_report(a, b, SMT::IO::read_vertex_to_point_map(args.value("--vtpm"), a, b, map_np), np, args, "vtpm");
  if(args.has("--landmarks")) {
    const auto& f = args.values("--landmarks");
    return infer_and_report(a, b, SMT::IO::read_landmark_map(f[0], f[1], a, b, map_np), np, args, "landmarks");
  }
  if(args.has("--fmap")) {
    const auto& f = args.values("--fmap");
    return infer_and_report(a, b, SMT::IO::read_functional_map(f[0], f[1], f[2], num_vertices(a), num_vertices(b)), np, args,
                            "functional map");
  }
  SMT::Similarity_transformation alignment;
  if(args.has("--align")) {
    const auto& f = args.values("--align");
    alignment = SMT::rigid_alignment(a, b, SMT::IO::read_landmarks(f[0], a), SMT::IO::read_landmarks(f[1], b));
  }
  return infer_and_report(a, b, SMT::Closest_point_map(a, b, alignment, map_np), np, args, "closest point");
}

} // namespace

int main(int argc, char** argv) {
  return smt_tool::run("infer_homology_map", usage, [&] { return run(argc, argv); });
}
