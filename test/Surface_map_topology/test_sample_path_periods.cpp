// Tests of the geodesic-cycle transfer of sparse maps (sample_path_periods.h, thesis 5.5.2
// sparsity):
// - the double-torus identity map of the reference data cut down to 8 samples: the triangles and
//   bigons between the samples give back the map of the dense correspondence where they span
//   H_1, and the cycles with the fields in one objective on every seed, where the field transfer
//   (the behaviour before) and the cycles alone lose it on some;
// - a landmark identity map of a torus on Surface_mesh, Polyhedron_3 and OpenMesh: the identity,
//   every cycle consistent, with the cycles alone and combined with the fields;
// - the named parameter `period_transfer` (fields, sample_paths, combined, automatic) and bad input:
//   too few samples, cycles that do not span H_1, maps without samples, bad correspondences.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_meshes.h"
#include "smt_test.h"

#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/infer_homology_map.h>
#include <CGAL/Surface_map_topology/sample_path_periods.h>
#include <CGAL/Surface_map_topology/surface_maps.h>

#include <random>

namespace SMT = CGAL::Surface_map_topology;
using smt_test::Surface_mesh;

namespace {

std::string reference(const std::string& name) { return smt_test::shared_data("homology_inference/" + name); }

// Keeps `count` mapped points drawn by an own Fisher-Yates shuffle on mt19937 (whose output the
// standard fixes, unlike std::shuffle's), as the sparsity defect of 5.5.2.
std::vector<SMT::Barycentric_point> keep_samples(std::vector<SMT::Barycentric_point> points, std::size_t count,
                                                 unsigned seed) {
  std::mt19937 random(seed);
  std::vector<std::size_t> mapped;
  for(std::size_t v = 0; v < points.size(); ++v)
    if(points[v].is_mapped()) mapped.push_back(v);
  for(std::size_t k = mapped.size(); k > 1; --k) std::swap(mapped[k - 1], mapped[random() % k]);
  for(std::size_t k = count; k < mapped.size(); ++k) points[mapped[k]] = SMT::Barycentric_point();
  return points;
}

// With 8 samples the interpolated fields of 5.4.5 do not wind around a handle that fewer than
// three samples surround, and the field transfer loses the map; the geodesic cycles keep it where
// they span H_1, and the cycles and the fields in one objective (Period_transfer::combined, what
// automatic uses now) keep it on every seed, also where the cycles leave a handle open.
void test_double_torus_eight_samples() {
  const std::string a_path = reference("double_torus_round_iso.obj"), b_path = reference("double_torus_blocky.obj");
  if(a_path.empty() || b_path.empty()) return smt_test::skip("double torus reference data");
  Surface_mesh a, b;
  SMT::IO::read_surface_mesh(a_path, a, true);
  SMT::IO::read_surface_mesh(b_path, b, true);
  const auto dense = SMT::IO::read_vertex_to_point_map(reference("double_torus_round_iso_on_blocky_id.vtpm"), a, b);
  const SMT::Integer_matrix expected = SMT::infer_homology_map(a, b, dense).homology_matrix;
  const auto paths = SMT::parameters::period_transfer(SMT::Period_transfer::sample_paths);
  // Seeds 1..12 (measured: the cycles span on 9 seeds and give the dense map on 8 of them; the
  // field transfer keeps it on 8 of the 12 seeds; the combined objective on all 12, among them the
  // 3 seeds where the cycles do not span and the fields fail, and seed 6, where the cycles alone
  // pick a wrong matrix that satisfies as many cycles as the right one and the fields break the
  // tie). The automatic transfer of before (cycles when they span, else fields) kept 8 of 12.
  int spanning = 0, paths_kept = 0, combined_kept = 0, open_handle_kept = 0, paths_lost_combined_kept = 0;
  for(unsigned seed = 1; seed <= 12; ++seed) {
    const SMT::Vertex_to_point_map sparse(a, b, keep_samples(dense.points(), 8, seed));
    SMT_CHECK_EQ(sparse.number_of_mapped_vertices(), std::size_t(8));
    const auto r = SMT::infer_homology_map(a, b, sparse, SMT::parameters::period_transfer(SMT::Period_transfer::automatic));
    const auto before = SMT::infer_homology_map(a, b, sparse);
    SMT_CHECK_EQ(before.period_transfer, std::string("fields"));
    SMT_CHECK_EQ(r.period_transfer, std::string("combined"));
    SMT_CHECK(r.symplectic);
    SMT_CHECK_EQ(r.status, std::string("optimal"));
    SMT_CHECK_LE(r.consistent_cycles, r.sample_cycles);
    const bool fields_kept = before.symplectic && before.homology_matrix == expected;
    const bool kept = r.homology_matrix == expected;
    combined_kept += kept;
    // Same input, same output; automatic is combined here.
    SMT_CHECK(SMT::infer_homology_map(a, b, sparse, SMT::parameters::period_transfer(SMT::Period_transfer::combined))
                  .homology_matrix == r.homology_matrix);
    std::cout << "double torus id, 8 samples, seed " << seed << ": rank " << r.sample_path_rank << ", combined: "
              << r.consistent_cycles << " of " << r.sample_cycles << " cycles consistent, map kept " << kept
              << "; fields keep the map: " << fields_kept;
    if(r.sample_path_rank < 4) { // a handle without a cycle: the cycles alone are not defined
      std::cout << std::endl;
      SMT_CHECK_LE(r.sample_path_rank, 3);
      SMT_CHECK_THROWS(SMT::Invalid_input, SMT::infer_homology_map(a, b, sparse, paths),
                       "part of H_1 of the target, rank 4 is needed");
      open_handle_kept += kept && !fields_kept;
      continue;
    }
    ++spanning;
    const auto by_paths = SMT::infer_homology_map(a, b, sparse, paths);
    SMT_CHECK_EQ(by_paths.period_transfer, std::string("sample_paths"));
    SMT_CHECK(by_paths.symplectic);
    SMT_CHECK_LE(by_paths.sample_cycles / 2, by_paths.consistent_cycles); // the map is consistent with most cycles
    const bool cycles_kept = by_paths.homology_matrix == expected;
    std::cout << "; cycles alone keep the map: " << cycles_kept << std::endl;
    paths_kept += cycles_kept;
    paths_lost_combined_kept += kept && !cycles_kept;
  }
  SMT_CHECK_LE(9, spanning);
  SMT_CHECK_LE(8, paths_kept);
  SMT_CHECK_EQ(combined_kept, 12);
  SMT_CHECK_LE(3, open_handle_kept);         // neither the cycles nor the fields alone keep these
  SMT_CHECK_LE(1, paths_lost_combined_kept); // the tie broken by the fields
}

template <class Mesh>
void test_torus_identity_on() {
  Mesh mesh;
  smt_test::build_mesh(smt_test::torus_soup(24, 12), mesh);
  std::vector<int> ids;
  for(int k = 0; k < 10; ++k) ids.push_back((k * 67 + 5) % 288); // spread over the 24 x 12 grid
  const SMT::Landmark_map map(mesh, mesh, ids, ids);
  const auto r = SMT::infer_homology_map(mesh, mesh, map, SMT::parameters::period_transfer(SMT::Period_transfer::sample_paths));
  SMT_CHECK_EQ(r.period_transfer, std::string("sample_paths"));
  SMT_CHECK(r.homology_matrix == SMT::Integer_matrix::Identity(2, 2));
  SMT_CHECK_LE(std::size_t(1), r.sample_cycles);
  SMT_CHECK_EQ(r.consistent_cycles, r.sample_cycles); // identical paths on both sides
  SMT_CHECK_EQ(r.sample_path_rank, 2);
  const SMT::Sample_path_periods p =
      SMT::sample_path_periods(r.basis_a, r.harmonic_a, r.basis_b, r.harmonic_b, SMT::sample_correspondences(map));
  SMT_CHECK(p.spans);
  SMT_CHECK(p.source_classes == p.target_classes);
  SMT_CHECK_LE(p.integrality_error, 1e-6);
  SMT_CHECK(!p.source_classes.isZero()); // some triangles wind around the torus
  const auto c = SMT::infer_homology_map(mesh, mesh, map, SMT::parameters::period_transfer(SMT::Period_transfer::combined));
  SMT_CHECK_EQ(c.period_transfer, std::string("combined"));
  SMT_CHECK(c.symplectic);
  SMT_CHECK(c.homology_matrix == SMT::Integer_matrix::Identity(2, 2));
  SMT_CHECK_EQ(c.consistent_cycles, c.sample_cycles);
}

void test_mesh_types() {
  test_torus_identity_on<Surface_mesh>();
  test_torus_identity_on<smt_test::Polyhedron>();
  test_torus_identity_on<smt_test::Open_mesh>();
}

// A map without sample correspondences (transfers the fields unchanged).
struct Identity_fields_map {
  SMT::Periodic_fields transfer(const SMT::Periodic_fields& z) const { return z; }
};

void test_modes_and_bad_input() {
  Surface_mesh torus;
  smt_test::build_mesh(smt_test::torus_soup(24, 12), torus);
  const auto paths = SMT::parameters::period_transfer(SMT::Period_transfer::sample_paths);
  const auto automatic = SMT::parameters::period_transfer(SMT::Period_transfer::automatic);
  // Three neighbouring landmarks: their one triangle is contractible, their bigons all go around
  // the tube (the other way around the big circle is much longer).
  const SMT::Landmark_map close(torus, torus, {0, 1, 12}, {0, 1, 12});
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::infer_homology_map(torus, torus, close, paths),
                   "between the 3 samples span a rank-1 part of H_1 of the target, rank 2 is needed");
  // automatic: the cycles and the fields in one objective; the fields decide the direction the
  // cycles leave open.
  const auto joint = SMT::infer_homology_map(torus, torus, close, automatic);
  SMT_CHECK_EQ(joint.period_transfer, std::string("combined"));
  SMT_CHECK_EQ(joint.sample_path_rank, 1); // the bigons: the way around the tube
  SMT_CHECK(joint.symplectic);
  SMT_CHECK(joint.homology_matrix == SMT::Integer_matrix::Identity(2, 2));
  SMT_CHECK_EQ(joint.consistent_cycles, joint.sample_cycles);
  const auto combined = SMT::parameters::period_transfer(SMT::Period_transfer::combined);
  SMT_CHECK(SMT::infer_homology_map(torus, torus, close, combined).homology_matrix == joint.homology_matrix);
  SMT_CHECK_EQ(SMT::to_string(SMT::Period_transfer::combined), std::string("combined"));
  SMT_CHECK_EQ(SMT::infer_homology_map(torus, torus, close).sample_cycles, std::size_t(0)); // default: fields, no cycles
  // No correspondences.
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::infer_homology_map(torus, torus, Identity_fields_map(), paths),
                   "sample-path transfer: the map has no sample correspondences");
  SMT_CHECK_EQ(SMT::infer_homology_map(torus, torus, Identity_fields_map(), automatic).period_transfer, std::string("fields"));
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::infer_homology_map(torus, torus, Identity_fields_map(), combined),
                   "sample-path transfer: the map has no sample correspondences");
  // Too many and too few samples: a dense vertex map (288 samples) and one of 2 samples.
  std::vector<int> image(288);
  for(int v = 0; v < 288; ++v) image[v] = v;
  const auto dense = SMT::Vertex_to_point_map::from_vertex_map(torus, torus, image);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::infer_homology_map(torus, torus, dense, paths),
                   "sample-path transfer: the map has 288 samples, the transfer uses 3 to 32");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::infer_homology_map(torus, torus, dense, combined),
                   "sample-path transfer: the map has 288 samples, the transfer uses 3 to 32");
  const auto r = SMT::infer_homology_map(torus, torus, dense, automatic);
  SMT_CHECK_EQ(r.period_transfer, std::string("fields"));
  SMT_CHECK(r.homology_matrix == SMT::Integer_matrix::Identity(2, 2));
  std::vector<int> two(288, -1);
  two[3] = 3, two[200] = 200;
  SMT_CHECK_THROWS(SMT::Invalid_input,
                   SMT::infer_homology_map(torus, torus, SMT::Vertex_to_point_map::from_vertex_map(torus, torus, two), paths),
                   "the map has 2 samples, the transfer uses 3 to 32");
  // The vertex-to-point map's samples: the corner of largest weight.
  const auto corners = SMT::sample_correspondences(SMT::Vertex_to_point_map::from_vertex_map(torus, torus, two));
  SMT_CHECK_EQ(corners.size(), std::size_t(2));
  SMT_CHECK_EQ(corners[1].source, 200);
  SMT_CHECK_EQ(corners[1].target, 200);
  // Bad correspondences given directly.
  const auto basis = SMT::compute_homology_basis(torus);
  const SMT::Harmonic_basis h = SMT::harmonic_cohomology_basis(basis);
  using Pairs = std::vector<SMT::Sample_correspondence>;
  const Pairs out_of_range{{0, 0}, {5, 9999}, {7, 7}}, repeated{{0, 0}, {5, 5}, {0, 7}}, few{{0, 0}, {5, 5}},
      fine{{0, 0}, {5, 5}, {7, 7}};
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::sample_path_periods(basis, h, basis, h, out_of_range),
                   "sample-path transfer: correspondence 1 has the target vertex 9999, out of range (the target mesh has 288 vertices)");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::sample_path_periods(basis, h, basis, h, repeated),
                   "sample-path transfer: source vertex 0 has two correspondences (the second is 2)");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::sample_path_periods(basis, h, basis, h, few),
                   "sample-path transfer: 2 correspondences, at least 3 are needed");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::sample_path_periods(basis, h, basis, SMT::Harmonic_basis(), fine),
                   "the harmonic bases do not fit the homology bases");
}

} // namespace

int main() {
  test_mesh_types();
  test_modes_and_bad_input();
  test_double_torus_eight_samples();
  return smt_test::summary();
}
