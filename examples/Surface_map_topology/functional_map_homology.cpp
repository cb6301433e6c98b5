// functional_map_homology: homology inference through a functional map (thesis 5.1, 5.4.5),
// on data a fresh checkout has. The reference functional map of the komainu statues needs
// eigenbases that are not distributed, so this example builds its own: Laplacian eigenbases
// of both surfaces (Spectra), and the k x k functional map C that a pointwise map induces,
// C = (Phi_A^T M_A P Phi_B)^T, where P pulls functions on B back to A through the map. The
// periodic fields of A's cohomology basis are then transferred as Phi_B C Phi_A^+ z and the
// homology map is inferred from them, and compared with the one inferred from the pointwise
// map directly.
// SPDX-License-Identifier: GPL-3.0-or-later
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
    "usage: functional_map_homology [--source A --target B --vtpm F] [--k K] [--output-c C.mat] [--json] [--quiet]\n"
    "\n"
    "Computes Laplacian eigenbases (K eigenvectors, default 40) of A and B, the functional map C\n"
    "induced by the vertex-to-point map F, and infers the homology map through C.\n"
    "Default input: bob_tri -> donut of the shared reference data.\n"
    "  --output-c C.mat  also write C in the reference .mat format\n"
    "Exit codes: 0 success, 1 usage or input error, 2 no solution.";

#ifdef CGAL_SURFACE_MAP_TOPOLOGY_HAS_SPECTRA
/// C = (Phi_A^T M_A P Phi_B)^T: P samples a function on B at the image of every vertex of A
/// (barycentric weights), Phi_A^T M_A projects onto A's basis; transposing turns this
/// representation of the pullback B -> A into the transfer A -> B (exact for isometries, where
/// the functional map is orthogonal).
Eigen::MatrixXd induced_functional_map(const SMT::Vertex_to_point_map& map, const SMT::Laplacian_eigenbasis& a,
                                       const SMT::Laplacian_eigenbasis& b) {
  Eigen::MatrixXd pulled = Eigen::MatrixXd::Zero(a.eigenvectors.rows(), b.eigenvectors.cols());
  for(std::size_t v = 0; v < map.number_of_source_vertices(); ++v) {
    if(!map.points()[v].is_mapped()) continue;
    const auto t = map.triangle(v);
    const auto w = map.weights(v);
    for(int k = 0; k < 3; ++k) pulled.row(static_cast<Eigen::Index>(v)) += w[k] * b.eigenvectors.row(t[k]);
  }
  return (a.eigenvectors.transpose() * a.mass.asDiagonal() * pulled).transpose();
}
#endif

int run(int argc, char** argv) {
  const smt_tool::Arguments args(argc, argv, {"--json", "--quiet", "--help", "-h"},
                                 {"--source", "--target", "--vtpm", "--k", "--output-c"});
  if(args.flag("--help") || args.flag("-h")) {
    std::cout << usage << std::endl;
    return smt_tool::success;
  }
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_HAS_SPECTRA
  throw SMT::Error("this build has no Spectra (Debian package libspectra-dev): eigenbases are not available");
#else
  const std::string data = std::string(SMT_SHARED_DATA_DIR) + "/homology_inference/";
  const std::string source = args.value("--source", data + "bob_tri.obj");
  const std::string target = args.value("--target", data + "donut.obj");
  const std::string vtpm = args.value("--vtpm", data + "bob_tri_on_donut.vtpm");
  const int k = static_cast<int>(args.integer("--k", 40));
  if(k < 2) throw smt_tool::Usage_error("--k must be at least 2");
  Mesh a, b;
  SMT::IO::read_closed_surface_mesh(source, a, "homology inference", true);
  SMT::IO::read_closed_surface_mesh(target, b, "homology inference", true);
  const SMT::Vertex_to_point_map pointwise = SMT::IO::read_vertex_to_point_map(vtpm, a, b);

  const auto t0 = std::chrono::steady_clock::now();
  const SMT::Laplacian_eigenbasis basis_a = SMT::laplacian_eigenbasis(a, k);
  const SMT::Laplacian_eigenbasis basis_b = SMT::laplacian_eigenbasis(b, k);
  const Eigen::MatrixXd C = induced_functional_map(pointwise, basis_a, basis_b);
  const double eigen_time = SMT::internal::seconds_since(t0);
  if(args.has("--output-c")) SMT::IO::write_matrix(args.value("--output-c"), C);
  const SMT::Functional_map functional(C, basis_a.eigenvectors, basis_b.eigenvectors, basis_a.mass);

  const auto through_c = SMT::infer_homology_map(a, b, functional);
  const auto direct = SMT::infer_homology_map(a, b, pointwise);
  const bool agree = through_c.homology_matrix == direct.homology_matrix;
  if(args.flag("--json")) {
    smt_tool::Json_object json;
    json.add("source", source).add("target", target).add("k", k).add("eigenbases_time_s", eigen_time)
        .add("agrees_with_pointwise_map", agree).raw("pointwise_homology_matrix", SMT::to_json(direct.homology_matrix))
        .merge(SMT::to_json(through_c));
    std::cout << json.str() << std::endl;
  } else if(!args.flag("--quiet")) {
    std::cout << "eigenbases (k = " << k << ") and functional map: " << eigen_time << " s\n"
              << "homology map through the functional map: " << SMT::to_json(through_c.homology_matrix) << " ("
              << through_c.status << ", symplectic " << (through_c.symplectic ? "yes" : "no") << ")\n"
              << "homology map from the pointwise map:     " << SMT::to_json(direct.homology_matrix) << "\n"
              << (agree ? "they agree" : "they DIFFER") << std::endl;
  }
  return through_c.symplectic ? smt_tool::success : smt_tool::no_solution;
#endif
}

} // namespace

int main(int argc, char** argv) {
  return smt_tool::run("functional_map_homology", usage, [&] { return run(argc, argv); });
}
