// Benchmark of the harmonic cohomology basis (thesis 5.4.3): for each mesh, the time of
// harmonic_cohomology_basis() and its ratio to a bare Eigen factorization plus 2g solves of
// the same cotangent Laplacian, measured in the same run (best of several repetitions).
// Prints one JSON line per mesh: mesh, vertices, genus, time_s, eigen_time_s, ratio_to_eigen,
// with the assembly / factorization / solve split.
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/cohomology_basis.h>
#include <CGAL/Surface_map_topology/homology_basis.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace SMT = CGAL::Surface_map_topology;
using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

namespace {

double bare_eigen_seconds(const SMT::internal::Indexed_mesh& m, int pinned, int columns) {
  const auto cot = SMT::internal::cotangent_weights(m);
  std::vector<int> row(m.num_vertices(), -1);
  int rows = 0;
  for(int v = 0; v < m.num_vertices(); ++v)
    if(!m.is_isolated(v) && v != pinned) row[v] = rows++;
  const Eigen::SparseMatrix<double> L = SMT::internal::cotangent_laplacian(m, cot.weights, row, rows);
  const Eigen::MatrixXd rhs = Eigen::MatrixXd::Ones(rows, columns);
  const auto t0 = std::chrono::steady_clock::now();
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(L);
  const Eigen::MatrixXd x = solver.solve(rhs);
  const double t = SMT::internal::seconds_since(t0);
  if(!x.allFinite()) std::cerr << "bare solve failed" << std::endl;
  return t;
}

void run(const std::string& name, const std::string& path, int repetitions) {
  std::ifstream probe(path);
  if(!probe) {
    std::cerr << "skipping " << name << ": " << path << " not found" << std::endl;
    return;
  }
  Mesh mesh;
  SMT::IO::read_surface_mesh(path, mesh);
  const auto basis = SMT::compute_homology_basis(mesh);
  double best = 1e100, best_eigen = 1e100;
  SMT::Harmonic_basis best_result;
  for(int r = 0; r < repetitions; ++r) {
    // Alternate the two measurements so that machine noise affects both alike.
    const auto t0 = std::chrono::steady_clock::now();
    SMT::Harmonic_basis hb = SMT::harmonic_cohomology_basis(basis);
    const double t = SMT::internal::seconds_since(t0);
    if(t < best) best = t, best_result = std::move(hb);
    best_eigen = std::min(best_eigen, bare_eigen_seconds(basis.indexed_mesh(), basis.base_vertex_index(),
                                                         static_cast<int>(basis.size())));
  }
  std::cout << "{\"mesh\":\"" << name << "\",\"vertices\":" << basis.indexed_mesh().num_vertices()
            << ",\"genus\":" << basis.genus() << ",\"time_s\":" << best << ",\"assembly_s\":"
            << best_result.assembly_time_s << ",\"factorization_s\":" << best_result.factorization_time_s
            << ",\"solve_s\":" << best_result.solve_time_s << ",\"eigen_time_s\":" << best_eigen
            << ",\"ratio_to_eigen\":" << best / best_eigen << ",\"period_residual\":" << best_result.period_residual
            << "}" << std::endl;
}

} // namespace

int main(int argc, char** argv) {
  int repetitions = 5;
  std::vector<std::pair<std::string, std::string>> meshes;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--help" || a == "-h") {
      std::cout << "usage: benchmark_cohomology [--repetitions N] [mesh files...]\n"
                   "Without files: komainu_b_31k (shared data) and refined_elephant (CGAL data).\n";
      return 0;
    }
    if(a == "--repetitions" && i + 1 < argc)
      repetitions = std::max(1, std::atoi(argv[++i]));
    else
      meshes.emplace_back(a, a);
  }
  if(meshes.empty()) {
    meshes = {{"komainu_b_31k", std::string(SMT_SHARED_DATA_DIR) + "/homology_inference/komainu_b_31k.obj"},
              {"refined_elephant", std::string(SMT_CGAL_MESH_DIR) + "/refined_elephant.off"}};
  }
  try {
    for(const auto& [name, path] : meshes) run(name, path, repetitions);
  } catch(const std::exception& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
