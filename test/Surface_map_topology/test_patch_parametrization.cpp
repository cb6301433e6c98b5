// Tests of the disk patch parametrization (patch_parametrization.h), the surface maps from
// compatible layouts (surface_map_from_layouts.h, thesis 4.5.4) and the quad meshing with a
// prescribed base complex (quad_mesh_from_layout.h, thesis 4.5.3), on Surface_mesh,
// Polyhedron_3 and OpenMesh.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "smt_meshes.h"
#include "smt_test.h"

#include <CGAL/Surface_map_topology/patch_parametrization.h>
#include <CGAL/Surface_map_topology/greedy_embedding.h>
#include <CGAL/Surface_map_topology/surface_map_from_layouts.h>
#include <CGAL/Surface_map_topology/infer_homology_map.h>
#include <CGAL/Surface_map_topology/quad_mesh_from_layout.h>
#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace SMT = CGAL::Surface_map_topology;
using smt_test::Polyhedron;
using smt_test::Surface_mesh;
#ifdef SMT_HAS_OPENMESH
using smt_test::Open_mesh;
#endif

// Builds any of the three mesh types from a soup, keeping double coordinates (CGAL's generic
// builder goes through float points for OpenMesh).
template <class Mesh>
static void build(const SMT::IO::Polygon_soup& s, Mesh& m) {
  smt_test::build_mesh(s, m);
}
#ifdef SMT_HAS_OPENMESH
static void build(const SMT::IO::Polygon_soup& s, Open_mesh& m) {
  std::vector<Open_mesh::VertexHandle> vh;
  for(const auto& p : s.points) vh.push_back(m.add_vertex(OpenMesh::Vec3d(p[0], p[1], p[2])));
  for(const auto& poly : s.polygons) {
    std::vector<Open_mesh::VertexHandle> f;
    for(int i : poly) f.push_back(vh[static_cast<std::size_t>(i)]);
    m.add_face(f);
  }
}
#endif

// ------------------------------------------------------------------------------------------
// A bumpy n x n grid over [0,1]^2: a disk with the four grid corners as corners.
static SMT::IO::Polygon_soup bumpy_grid(int n) {
  SMT::IO::Polygon_soup s;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      const double x = double(i) / n, y = double(j) / n;
      s.points.push_back({x, y, 0.3 * std::sin(3 * x) * std::cos(2 * y)});
    }
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      s.polygons.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.polygons.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}

template <class Mesh>
static SMT::Patch_parametrization grid_parametrization(int n, SMT::Parametrization_weights w) {
  Mesh m;
  build(bumpy_grid(n), m);
  using vd = typename boost::graph_traits<Mesh>::vertex_descriptor;
  std::vector<vd> vs(vertices(m).begin(), vertices(m).end());
  std::vector<typename boost::graph_traits<Mesh>::face_descriptor> fs(faces(m).begin(), faces(m).end());
  const std::vector<vd> corners = {vs[0], vs[n], vs[(n + 1) * (n + 1) - 1], vs[n * (n + 1)]};
  SMT::Parametrization_options o;
  o.weights = w;
  return SMT::parametrize_patch(m, fs, corners, SMT::unit_square(), o);
}

static void test_grid_parametrization() {
  const int n = 12;
  for(auto w : {SMT::Parametrization_weights::uniform, SMT::Parametrization_weights::mean_value,
                SMT::Parametrization_weights::cotangent}) {
    const SMT::Patch_parametrization p = grid_parametrization<Surface_mesh>(n, w);
    SMT_CHECK_EQ(p.number_of_vertices(), (n + 1) * (n + 1));
    SMT_CHECK_EQ(p.boundary.size(), std::size_t(4 * n));
    SMT_CHECK(p.is_injective());
    SMT_CHECK_EQ(p.inverted_faces, std::size_t(0));
    // Corners exactly on the square's vertices, boundary on its sides.
    SMT_CHECK(p.uv_of(0) == (SMT::Uv{{0., 0.}}));
    SMT_CHECK(p.uv_of(n) == (SMT::Uv{{1., 0.}}));
    bool on_sides = true;
    for(int b : p.boundary) {
      const SMT::Uv& q = p.uv[b];
      on_sides = on_sides && (q[0] == 0 || q[0] == 1 || q[1] == 0 || q[1] == 1);
    }
    SMT_CHECK(on_sides);
    // Point location: every triangle centroid is found in its own triangle, weights 1/3.
    SMT::Patch_point_locator loc(p);
    bool all_found = true;
    double max_dev = 0;
    for(std::size_t t = 0; t < p.triangles.size(); ++t) {
      SMT::Uv c{{0., 0.}};
      for(int k = 0; k < 3; ++k)
        for(int d = 0; d < 2; ++d) c[d] += p.uv[p.triangles[t][k]][d] / 3;
      const SMT::Patch_location l = loc.locate(c);
      all_found = all_found && l.inside && l.triangle == int(t);
      for(double x : l.weights) max_dev = std::max(max_dev, std::abs(x - 1.0 / 3));
    }
    SMT_CHECK(all_found);
    SMT_CHECK_LE(max_dev, 1e-9);
    // A point outside the square falls back to the nearest triangle, flagged as outside.
    const SMT::Patch_location out = loc.locate({{1.5, 0.5}});
    SMT_CHECK(out.is_valid() && !out.inside);
  }
  // Tutte on a flat grid with uniform weights reproduces the grid itself.
  {
    SMT::IO::Polygon_soup s = bumpy_grid(4);
    for(auto& q : s.points) q[2] = 0;
    Surface_mesh m;
    build(s, m);
    std::vector<Surface_mesh::Vertex_index> vs(vertices(m).begin(), vertices(m).end());
    std::vector<Surface_mesh::Face_index> fs(faces(m).begin(), faces(m).end());
    SMT::Parametrization_options o;
    o.weights = SMT::Parametrization_weights::cotangent;
    const auto p = SMT::parametrize_patch(m, fs, {vs[0], vs[4], vs[24], vs[20]}, SMT::unit_square(), o);
    double err = 0;
    for(int v = 0; v < 25; ++v) err = std::max({err, std::abs(p.uv_of(v)[0] - s.points[v][0]), std::abs(p.uv_of(v)[1] - s.points[v][1])});
    SMT_CHECK_LE(err, 1e-12);
  }
  // Identical on the three mesh types.
  const auto ref = grid_parametrization<Surface_mesh>(n, SMT::Parametrization_weights::mean_value);
  const auto poly = grid_parametrization<Polyhedron>(n, SMT::Parametrization_weights::mean_value);
  SMT_CHECK(ref.uv == poly.uv && ref.vertices == poly.vertices);
#ifdef SMT_HAS_OPENMESH
  const auto om = grid_parametrization<Open_mesh>(n, SMT::Parametrization_weights::mean_value);
  SMT_CHECK(ref.vertices == om.vertices);
  double om_diff = 0;
  for(std::size_t i = 0; i < ref.uv.size() && i < om.uv.size(); ++i)
    om_diff = std::max({om_diff, std::abs(ref.uv[i][0] - om.uv[i][0]), std::abs(ref.uv[i][1] - om.uv[i][1])});
  SMT_CHECK_EQ(om_diff, 0.0);
#endif
}

static void test_parametrization_errors() {
  Surface_mesh m;
  build(bumpy_grid(3), m);
  std::vector<Surface_mesh::Vertex_index> vs(vertices(m).begin(), vertices(m).end());
  std::vector<Surface_mesh::Face_index> fs(faces(m).begin(), faces(m).end());
  const SMT::Parametrization_options o;
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::parametrize_patch(m, fs, {vs[0], vs[3], vs[15]}, SMT::unit_square(), o),
                   "3 corners but the polygon has 4");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::parametrize_patch(m, fs, {vs[0], vs[3], vs[15], vs[5]}, SMT::unit_square(), o),
                   "is not a boundary vertex");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::parametrize_patch(m, fs, {vs[0], vs[12], vs[15], vs[3]}, SMT::unit_square(), o),
                   "out of counterclockwise boundary order");
  std::vector<SMT::Uv> bad = SMT::unit_square();
  std::swap(bad[1], bad[3]);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::parametrize_patch(m, fs, {vs[0], vs[3], vs[15], vs[12]}, bad, o),
                   "not strictly convex");
  // A closed mesh is not a disk.
  const std::string sp = smt_test::cgal_mesh_or_skip("sphere.off");
  if(!sp.empty()) {
    Surface_mesh s;
    SMT::IO::read_surface_mesh(sp, s);
    std::vector<Surface_mesh::Face_index> sf(faces(s).begin(), faces(s).end());
    auto v0 = *vertices(s).begin();
    SMT_CHECK_THROWS(SMT::Invalid_input, SMT::parametrize_patch(s, sf, {v0, v0, v0}, SMT::regular_polygon(3), o), "closed");
  }
  // Injectivity is never silently accepted: a flipped interior vertex is counted.
  SMT::Patch_parametrization p = SMT::parametrize_patch(m, fs, {vs[0], vs[3], vs[15], vs[12]}, SMT::unit_square(), o);
  SMT_CHECK(p.is_injective());
  const int inner = p.local_index(5);
  p.uv[inner] = {{0.9, 0.9}};
  SMT_CHECK(!SMT::check_injectivity(p));
  SMT_CHECK(p.inverted_faces > 0);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::regular_polygon(2), "at least 3");
}

// Patches of a cube layout embedded into a sphere: every patch onto the square, injective
// with uniform and mean-value weights once the chords are split.
static void test_layout_patches() {
  const std::string sp = smt_test::cgal_mesh_or_skip("sphere.off");
  if(sp.empty()) return;
  Surface_mesh target, layout;
  SMT::IO::read_surface_mesh(sp, target);
  SMT::IO::read_surface_mesh(smt_test::test_data("layouts/cube.off"), layout);
  const auto lm = SMT::match_landmarks_by_position(target, layout);
  SMT::Greedy_result g = SMT::greedy_embedding(SMT::make_layout_embedding(target, layout, lm), SMT::Greedy_method::shortest_first);
  SMT_CHECK(g.success);
  if(!g.success) return;
  SMT::Layout_embedding M = g.embedding;
  const int before = M.mesh().number_of_vertices();
  const int splits = SMT::split_patch_chords(M);
  SMT_CHECK_EQ(M.mesh().number_of_vertices(), before + splits);
  std::size_t covered = 0;
  for(int f = 0; f < M.number_of_layout_faces(); ++f) {
    for(auto w : {SMT::Parametrization_weights::uniform, SMT::Parametrization_weights::mean_value}) {
      SMT::Parametrization_options o;
      o.weights = w;
      const SMT::Patch_parametrization p = SMT::parametrize_layout_face(M, f, SMT::unit_square(), o);
      SMT_CHECK(p.is_injective());
      if(w == SMT::Parametrization_weights::uniform) covered += p.faces.size();
      // Corners are the landmarks of the face, on the square's vertices in order.
      const auto corners = SMT::layout_face_corners(M, f);
      SMT_CHECK_EQ(corners.size(), std::size_t(4));
      for(std::size_t c = 0; c < corners.size() && c < 4; ++c) SMT_CHECK(p.uv_of(corners[c]) == SMT::unit_square()[c]);
    }
  }
  SMT_CHECK_EQ(covered, std::size_t(M.mesh().number_of_faces()));
}

// ------------------------------------------------------------------------------------------
// Surface maps from compatible layouts (4.5.4)

/// Landmarks at extremal points: layout positions (unit cube corners) scaled to the bounding
/// box of the mesh about its center, then matched to the nearest vertex.
static std::vector<std::size_t> extremal_landmarks(const Surface_mesh& mesh, const Surface_mesh& layout) {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for(auto v : vertices(mesh))
    for(int j = 0; j < 3; ++j) { lo[j] = std::min(lo[j], mesh.point(v)[j]); hi[j] = std::max(hi[j], mesh.point(v)[j]); }
  Surface_mesh moved = layout;
  for(auto v : vertices(moved)) {
    const auto p = moved.point(v);
    double q[3];
    for(int j = 0; j < 3; ++j) q[j] = 0.5 * (lo[j] + hi[j]) + p[j] * (hi[j] - lo[j]);
    moved.point(v) = smt_test::Point_3(q[0], q[1], q[2]);
  }
  return SMT::match_landmarks_by_position(mesh, moved);
}

static SMT::Surface_map_from_layouts_options greedy_options() {
  SMT::Surface_map_from_layouts_options o;
  o.method.branch_and_bound = false;  // deterministic and fast; B&B is exercised by its own test
  return o;
}

struct Map_case {
  std::string a, b;
  std::vector<std::size_t> la, lb;
};

template <class Mesh>
static SMT::Surface_map_from_layouts_result map_on(const Map_case& c, const Surface_mesh& layout) {
  Mesh a, b;
  SMT::IO::read_surface_mesh(c.a, a);
  SMT::IO::read_surface_mesh(c.b, b);
  return SMT::surface_map_from_layouts(a, b, layout, c.la, c.lb, greedy_options());
}

static bool is_vertex_point(const SMT::Barycentric_point& p, int v) { return p.from == v && p.alpha == 0 && p.beta == 0; }

// `bound`: generous bounds on the round-trip error relative to the bounding-box diagonals
// (max, mean); the cow's legs are squeezed into small regions of the sphere, so that pair only
// gets a loose bound.
static void test_surface_map_from_layouts(const char* name_a, const char* name_b, double max_bound, double mean_bound,
                                          bool all_mesh_types) {
  const std::string pa = smt_test::cgal_mesh_or_skip(name_a), pb = smt_test::cgal_mesh_or_skip(name_b);
  if(pa.empty() || pb.empty()) return;
  Surface_mesh a, b, layout;
  SMT::IO::read_surface_mesh(pa, a);
  SMT::IO::read_surface_mesh(pb, b);
  SMT::IO::read_surface_mesh(smt_test::test_data("layouts/cube.off"), layout);
  const Map_case c{pa, pb, extremal_landmarks(a, layout), extremal_landmarks(b, layout)};
  const SMT::Surface_map_from_layouts_result r = map_on<Surface_mesh>(c, layout);
  SMT_CHECK(r.success);
  if(!r.success) return;
  SMT_CHECK(r.is_injective());
  SMT_CHECK_EQ(r.inverted_faces, std::size_t(0));
  SMT_CHECK_EQ(r.degenerate_faces, std::size_t(0));
  SMT_CHECK_EQ(r.patches, 6);
  SMT_CHECK_EQ(r.forward.size(), std::size_t(num_vertices(a)));
  SMT_CHECK_EQ(r.inverse.size(), std::size_t(num_vertices(b)));
  for(std::size_t i = 0; i < c.la.size(); ++i) {
    SMT_CHECK(is_vertex_point(r.forward[c.la[i]], int(c.lb[i])));
    SMT_CHECK(is_vertex_point(r.inverse[c.lb[i]], int(c.la[i])));
  }
  // Round trip A -> B -> A (inverse interpolated on B's triangles): close to every vertex.
  const SMT::Layout_embedding Ea = SMT::make_layout_embedding(a, layout, c.la);
  const SMT::Layout_embedding Eb = SMT::make_layout_embedding(b, layout, c.lb);
  const auto err_ab = SMT::map_round_trip_error(Ea.original_target(), Eb.original_target(), r.forward, r.inverse);
  const auto err_ba = SMT::map_round_trip_error(Eb.original_target(), Ea.original_target(), r.inverse, r.forward);
  std::cerr << name_a << " -> " << name_b << ": round trip A->B->A: max " << err_ab.first << " mean " << err_ab.second << "; B->A->B: max " << err_ba.first
            << " mean " << err_ba.second << "; outside " << r.outside_locations << ", chord splits " << r.chord_splits << "\n";
  double diag_a = 0, diag_b = 0;
  {
    auto bb = CGAL::bbox_3(a.points().begin(), a.points().end());
    diag_a = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) + CGAL::square(bb.zmax() - bb.zmin()));
    auto cb = CGAL::bbox_3(b.points().begin(), b.points().end());
    diag_b = std::sqrt(CGAL::square(cb.xmax() - cb.xmin()) + CGAL::square(cb.ymax() - cb.ymin()) + CGAL::square(cb.zmax() - cb.zmin()));
  }
  std::cerr << "  relative to the diagonals: A->B->A max " << err_ab.first / diag_a << " mean " << err_ab.second / diag_a
            << "; B->A->B max " << err_ba.first / diag_b << " mean " << err_ba.second / diag_b << "\n";
  SMT_CHECK_LE(err_ab.first, max_bound * diag_a);
  SMT_CHECK_LE(err_ab.second, mean_bound * diag_a);
  SMT_CHECK_LE(err_ba.first, max_bound * diag_b);
  SMT_CHECK_LE(err_ba.second, mean_bound * diag_b);
  // The map is a valid vertex-to-point map; written and read back as .vtpm it is unchanged;
  // its homology map (genus 0) is the empty matrix.
  const std::string file = "test_patch_parametrization_map.vtpm";
  SMT::IO::write_vtpm(file, r.source_vertices, r.target_vertices, r.forward);
  const SMT::Vertex_to_point_map back = SMT::IO::read_vertex_to_point_map(file, a, b);
  SMT_CHECK(back.points() == r.forward);
  std::remove(file.c_str());
  const auto h = SMT::infer_homology_map(a, b, back);
  SMT_CHECK_EQ(h.genus, 0);
  SMT_CHECK_EQ(h.homology_matrix.rows(), 0);
  SMT::Vertex_to_point_map inverse(b, a, r.inverse);
  SMT_CHECK_EQ(inverse.number_of_source_vertices(), std::size_t(num_vertices(b)));
  if(!all_mesh_types) return;
  // Identical on the three mesh types.
  const auto rp = map_on<Polyhedron>(c, layout);
  SMT_CHECK(rp.forward == r.forward && rp.inverse == r.inverse);
#ifdef SMT_HAS_OPENMESH
  const auto ro = map_on<Open_mesh>(c, layout);
  SMT_CHECK(ro.forward == r.forward && ro.inverse == r.inverse);
#endif
  // Bad input: landmark count mismatch, genus > 0.
  std::vector<std::size_t> short_lm(c.la.begin(), c.la.end() - 1);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::surface_map_from_layouts(a, b, layout, short_lm, c.lb, greedy_options()),
                   "landmark count mismatch");
  const std::string torus = smt_test::cgal_mesh_or_skip("knot1.off");
  if(!torus.empty()) {
    Surface_mesh t;
    SMT::IO::read_surface_mesh(torus, t);
    SMT_CHECK_THROWS(SMT::Invalid_input, SMT::surface_map_from_layouts(t, b, layout, extremal_landmarks(t, layout), c.lb, greedy_options()),
                     "genus");
  }
}

// ------------------------------------------------------------------------------------------
// Quad meshing with a prescribed base complex (4.5.3)

template <class Mesh>
static SMT::Quad_mesh quad_mesh_on(const std::string& path, const Surface_mesh& layout, const std::vector<std::size_t>& lm,
                                   const SMT::Quad_mesh_options& o) {
  Mesh t;
  SMT::IO::read_surface_mesh(path, t);
  const SMT::Greedy_result g = SMT::greedy_embedding(SMT::make_layout_embedding(t, layout, lm), SMT::Greedy_method::shortest_first);
  if(!g.success) throw std::runtime_error("greedy embedding failed on " + path);
  return SMT::quad_mesh_from_layout(g.embedding, o);
}

// The quad mesh is a closed manifold of quads whose counts and valences are those of the
// layout with edge e subdivided n_e times and face f into an n_a x n_b grid.
static void check_quad_mesh(const SMT::Quad_mesh& q, const Surface_mesh& layout) {
  Surface_mesh m;
  SMT::build_quad_mesh(q, m);
  SMT_CHECK(CGAL::is_valid_polygon_mesh(m));
  SMT_CHECK(CGAL::is_closed(m));
  SMT_CHECK_EQ(num_faces(m), q.quads.size());
  bool all_quads = true;
  for(auto f : faces(m)) all_quads = all_quads && CGAL::degree(f, m) == 4;
  SMT_CHECK(all_quads);
  // Expected counts from the layout alone.
  std::size_t v = num_vertices(layout), e = 0, f = 0;
  int edge = 0;
  std::vector<int> n(num_edges(layout));
  for(auto ed : edges(layout)) {
    (void)ed;
    n[edge] = q.edge_subdivisions[edge];
    v += std::size_t(n[edge] - 1);
    e += std::size_t(n[edge]);
    ++edge;
  }
  // The layout's halfedge structure, numbered as in every embedding of it.
  const auto H = SMT::internal::layout::face_graph_to_halfedge_mesh(layout, CGAL::parameters::default_values(), "layout");
  for(int lf = 0; lf < H.number_of_faces(); ++lf) {
    const int h = H.face_he[lf];
    const int na = q.edge_subdivisions[h >> 1], nb = q.edge_subdivisions[H.next[h] >> 1];
    // Opposite sides of each quad have the same count (dual loops).
    SMT_CHECK_EQ(q.edge_subdivisions[H.next[H.next[h]] >> 1], na);
    SMT_CHECK_EQ(q.edge_subdivisions[H.prev[h] >> 1], nb);
    v += std::size_t((na - 1) * (nb - 1));
    e += std::size_t((na - 1) * nb + na * (nb - 1));
    f += std::size_t(na * nb);
  }
  SMT_CHECK_EQ(num_vertices(m), v);
  SMT_CHECK_EQ(num_edges(m), e);
  SMT_CHECK_EQ(num_faces(m), f);
  // Valences: layout vertices keep theirs, every other vertex has 4.
  bool valences = true;
  for(auto x : vertices(m)) {
    const std::size_t i = std::size_t(x);
    const std::size_t expected = i < num_vertices(layout) ? CGAL::degree(*std::next(vertices(layout).begin(), long(i)), layout) : 4;
    valences = valences && CGAL::degree(x, m) == expected;
  }
  SMT_CHECK(valences);
  // No degenerate quad: distinct corners and non-zero area (cross product of the diagonals).
  bool non_degenerate = true;
  for(const auto& quad : q.quads) {
    std::array<int, 4> c = quad;
    std::sort(c.begin(), c.end());
    non_degenerate = non_degenerate && std::unique(c.begin(), c.end()) == c.end();
    using namespace SMT::internal::layout;
    const Vec3 d1 = vsub(q.points[quad[2]], q.points[quad[0]]), d2 = vsub(q.points[quad[3]], q.points[quad[1]]);
    non_degenerate = non_degenerate && vnorm(vcross(d1, d2)) > 1e-12 * (vdot(d1, d1) + vdot(d2, d2));
  }
  SMT_CHECK(non_degenerate);
  SMT_CHECK(q.is_injective());
}

static void test_quad_mesh_from_layout() {
  Surface_mesh layout;
  SMT::IO::read_surface_mesh(smt_test::test_data("layouts/cube.off"), layout);
  for(const char* name : {"sphere966.off", "cow.off"}) {
    const std::string path = smt_test::cgal_mesh_or_skip(name);
    if(path.empty()) continue;
    Surface_mesh t;
    SMT::IO::read_surface_mesh(path, t);
    const auto lm = extremal_landmarks(t, layout);
    SMT::Quad_mesh_options o;
    o.subdivisions = 3;
    const SMT::Quad_mesh q = quad_mesh_on<Surface_mesh>(path, layout, lm, o);
    SMT_CHECK_EQ(q.number_of_loops(), 3);
    SMT_CHECK_EQ(q.quads.size(), std::size_t(6 * 9));
    check_quad_mesh(q, layout);
    // Subdivisions from a target edge length: loops of different lengths get their own n.
    SMT::Quad_mesh_options h;
    double diag = 0;
    {
      auto bb = CGAL::bbox_3(t.points().begin(), t.points().end());
      diag = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) + CGAL::square(bb.zmax() - bb.zmin()));
    }
    h.target_edge_length = diag / 40;
    const SMT::Quad_mesh qh = quad_mesh_on<Surface_mesh>(path, layout, lm, h);
    bool more = true;
    for(int n : qh.loop_subdivisions) more = more && n > 1;
    SMT_CHECK(more);
    check_quad_mesh(qh, layout);
    // Identical on the three mesh types.
    const SMT::Quad_mesh qp = quad_mesh_on<Polyhedron>(path, layout, lm, o);
    SMT_CHECK(qp.points == q.points && qp.quads == q.quads);
#ifdef SMT_HAS_OPENMESH
    const SMT::Quad_mesh qo = quad_mesh_on<Open_mesh>(path, layout, lm, o);
    SMT_CHECK(qo.points == q.points && qo.quads == q.quads);
#endif
  }
  // Bad input: a layout that is not made of quads.
  const std::string sp = smt_test::cgal_mesh_or_skip("sphere966.off");
  if(sp.empty()) return;
  Surface_mesh t, tet;
  SMT::IO::read_surface_mesh(sp, t);
  SMT::IO::read_surface_mesh(smt_test::test_data("layouts/tetrahedron.off"), tet);
  const SMT::Greedy_result g = SMT::greedy_embedding(SMT::make_layout_embedding(t, tet, extremal_landmarks(t, tet)),
                                                     SMT::Greedy_method::shortest_first);
  SMT_CHECK(g.success);
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::quad_mesh_from_layout(g.embedding), "needs a quad layout");
  SMT_CHECK_THROWS(SMT::Invalid_input, SMT::quad_mesh_from_layout(SMT::make_layout_embedding(t, layout, extremal_landmarks(t, layout))),
                   "not complete");
}

int main() {
  test_grid_parametrization();
  test_parametrization_errors();
  test_layout_patches();
  test_surface_map_from_layouts("sphere966.off", "larger_sphere.off", 0.05, 0.005, true);
  test_surface_map_from_layouts("sphere966.off", "cow.off", 0.5, 0.05, false);
  test_quad_mesh_from_layout();
  return smt_test::summary();
}
