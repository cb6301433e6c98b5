// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quad meshing with a prescribed base complex (thesis 4.5.3): a quad layout embedded into a
// triangle mesh, a number of subdivisions per dual loop, each patch parametrized onto the unit
// square and resampled on a regular grid; boundary samples are shared between adjacent patches,
// so the result is a conforming quad mesh whose connectivity is the subdivided layout.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_QUAD_MESH_FROM_LAYOUT_H
#define CGAL_SURFACE_MAP_TOPOLOGY_QUAD_MESH_FROM_LAYOUT_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/patch_parametrization.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// Options of `quad_mesh_from_layout()`.
struct Quad_mesh_options {
  /// When positive, the subdivisions of a dual loop are its mean embedded path length divided
  /// by this length, rounded, at least 1. Otherwise `subdivisions` is used for every loop.
  double target_edge_length = 0;
  /// Subdivisions of every dual loop when `target_edge_length <= 0` (at least 1).
  int subdivisions = 4;
  /// Weights of the patch parametrizations onto the unit square.
  Parametrization_weights weights = Parametrization_weights::mean_value;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// A conforming quad mesh as a polygon soup, with the subdivision data it was made from.
/// Vertex numbering: the layout vertices first (at their landmarks), then the interior samples
/// of each layout edge (edge order, from its source), then the interior grid points of each
/// layout face (face order, row by row).
struct Quad_mesh {
  std::vector<std::array<double, 3>> points; ///< vertex positions on the target surface
  std::vector<std::array<int, 4>> quads;     ///< counterclockwise quads
  std::vector<int> patch_of_quad;            ///< layout face of each quad
  std::vector<int> loop_of_edge;             ///< dual loop of each layout edge
  std::vector<int> loop_subdivisions;        ///< subdivisions of each dual loop
  std::vector<int> edge_subdivisions;        ///< n_e of each layout edge
  std::size_t inverted_faces = 0;            ///< inverted triangles over the patch domains
  std::size_t degenerate_faces = 0;          ///< degenerate triangles over the patch domains
  std::size_t outside_locations = 0;         ///< grid points located outside every triangle
  int chord_splits = 0;                      ///< refinement by `split_patch_chords()`
  /// Number of dual loops.
  /// \return `loop_subdivisions.size()`
  int number_of_loops() const { return static_cast<int>(loop_subdivisions.size()); }
  /// All patch domains injective (exact test): every grid point has a unique preimage.
  /// \return whether no patch domain has an inverted or degenerate triangle
  bool is_injective() const { return inverted_faces == 0 && degenerate_faces == 0; }
};

namespace internal {
namespace quad {

inline int find_root(std::vector<int>& parent, int x) {
  while(parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// The four layout halfedges of face f, counterclockwise from face_he[f]; throws unless a quad.
inline std::array<int, 4> quad_sides(const internal::layout::Halfedge_mesh& L, int f) {
  std::vector<int> hs;
  int h = L.face_he[f];
  do {
    hs.push_back(h);
    h = L.next[h];
  } while(h != L.face_he[f] && hs.size() <= 4);
  if(hs.size() != 4)
    throw Invalid_input("quad meshing needs a quad layout: layout face " + std::to_string(f) + " has " +
                        (hs.size() > 4 ? "more than 4" : std::to_string(hs.size())) + " sides");
  return {{hs[0], hs[1], hs[2], hs[3]}};
}

// Point at relative arc length t along the path of layout edge e (from its source).
inline internal::layout::Vec3 path_point(const Layout_embedding& M, int e, double t) {
  using namespace internal::layout;
  const auto& P = M.path(e);
  const auto& X = M.mesh().point;
  std::vector<double> acc{0.0};
  for(std::size_t k = 1; k < P.size(); ++k) acc.push_back(acc.back() + vdist(X[P[k - 1]], X[P[k]]));
  const double s = t * acc.back();
  std::size_t k = 1;
  while(k + 1 < P.size() && acc[k] < s) ++k;
  const double len = acc[k] - acc[k - 1];
  const double u = len > 0 ? std::min(1.0, std::max(0.0, (s - acc[k - 1]) / len)) : 0.0;
  return vadd(vscale(X[P[k - 1]], 1 - u), vscale(X[P[k]], u));
}

} // namespace quad
} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Groups the edges of a quad layout into dual loops: opposite sides of every quad are in the
/// same loop (their subdivision counts must agree for a conforming mesh, thesis 4.5.3).
/// \param layout the layout of an embedding
/// \return the loop index of each layout edge (loops numbered by their smallest edge)
/// Throws `Invalid_input` if a face is not a quad.
/// Complexity: near-linear in the number of layout edges (union-find).
inline std::vector<int> dual_loops(const internal::layout::Layout_data& layout) {
  const auto& L = layout.mesh;
  const int ne = L.number_of_edges();
  std::vector<int> parent(ne);
  std::iota(parent.begin(), parent.end(), 0);
  for(int f = 0; f < L.number_of_faces(); ++f) {
    const auto s = internal::quad::quad_sides(L, f);
    for(int k = 0; k < 2; ++k) {
      const int a = internal::quad::find_root(parent, s[k] >> 1), b = internal::quad::find_root(parent, s[k + 2] >> 1);
      parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<int> id(ne, -1), loop(ne);
  int n = 0;
  for(int e = 0; e < ne; ++e) {
    const int r = internal::quad::find_root(parent, e);
    if(id[r] < 0) id[r] = n++;
    loop[e] = id[r];
  }
  return loop;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Builds a conforming quad mesh from a complete embedding of a quad layout (thesis 4.5.3):
/// subdivisions per dual loop (`dual_loops()`), each patch parametrized onto the unit square
/// (corner i of the face onto (0,0), (1,0), (1,1), (0,1)), the (n_a + 1) x (n_b + 1) grid
/// sampled and mapped back to the surface by exact point location; the samples on each
/// embedded path are taken once, by arc length, and shared by its two patches.
/// \param embedding a complete embedding of a quad layout into a genus-0 triangle mesh
/// \param options subdivisions or target edge length, parametrization weights
/// \return the quad soup with |V| = |V_L| + sum_e (n_e - 1) + sum_f (n_a - 1)(n_b - 1)
/// Throws `Invalid_input` if the embedding is incomplete, a face is not a quad, or the target
/// has genus > 0. Complexity: one sparse solve per patch plus point location of the grid.
inline Quad_mesh quad_mesh_from_layout(const Layout_embedding& embedding, const Quad_mesh_options& options = Quad_mesh_options()) {
  using namespace internal::layout;
  if(!embedding.is_complete()) throw Invalid_input("quad meshing: the layout embedding is not complete");
  if(embedding.target_genus() != 0)
    throw Invalid_mesh("quad meshing: the target has genus " + std::to_string(embedding.target_genus()) +
                       "; layout faces are disks only on genus-0 meshes (thesis 4.6.1)");
  if(options.target_edge_length <= 0 && options.subdivisions < 1)
    throw Invalid_input("quad meshing: subdivisions must be at least 1, got " + std::to_string(options.subdivisions));
  Quad_mesh q;
  Layout_embedding M = embedding;
  q.chord_splits = split_patch_chords(M);
  const auto& L = M.layout().mesh;
  q.loop_of_edge = dual_loops(M.layout());
  const int nloops = q.loop_of_edge.empty() ? 0 : *std::max_element(q.loop_of_edge.begin(), q.loop_of_edge.end()) + 1;
  std::vector<double> sum(nloops, 0.0);
  std::vector<int> count(nloops, 0);
  for(int e = 0; e < L.number_of_edges(); ++e) {
    sum[q.loop_of_edge[e]] += M.path_length(e);
    ++count[q.loop_of_edge[e]];
  }
  for(int l = 0; l < nloops; ++l)
    q.loop_subdivisions.push_back(options.target_edge_length > 0
                                      ? std::max(1, static_cast<int>(std::lround(sum[l] / count[l] / options.target_edge_length)))
                                      : options.subdivisions);
  for(int e = 0; e < L.number_of_edges(); ++e) q.edge_subdivisions.push_back(q.loop_subdivisions[q.loop_of_edge[e]]);
  // Layout vertices, then the shared samples of every path.
  for(int v = 0; v < L.number_of_vertices(); ++v) q.points.push_back(M.mesh().point[M.landmark(v)]);
  std::vector<int> edge_base(L.number_of_edges());
  for(int e = 0; e < L.number_of_edges(); ++e) {
    edge_base[e] = static_cast<int>(q.points.size());
    const int n = q.edge_subdivisions[e];
    for(int k = 1; k < n; ++k) q.points.push_back(internal::quad::path_point(M, e, double(k) / n));
  }
  // Vertex of sample k (0..n_e) along layout halfedge h, counted from the source of h.
  auto sample = [&](int h, int k) {
    const int e = h >> 1, n = q.edge_subdivisions[e];
    const int j = (h & 1) ? n - k : k;  // position along edge e from its source
    if(j == 0) return M.layout().edge_source(e);
    if(j == n) return M.layout().edge_target(e);
    return edge_base[e] + j - 1;
  };
  Parametrization_options po;
  po.weights = options.weights;
  for(int f = 0; f < L.number_of_faces(); ++f) {
    const auto s = internal::quad::quad_sides(L, f);
    const int na = q.edge_subdivisions[s[0] >> 1], nb = q.edge_subdivisions[s[1] >> 1];
    const Patch_parametrization p = parametrize_layout_face(M, f, unit_square(), po);
    q.inverted_faces += p.inverted_faces;
    q.degenerate_faces += p.degenerate_faces;
    const Patch_point_locator locator(p);
    std::vector<int> grid(static_cast<std::size_t>((na + 1) * (nb + 1)));
    auto at = [&](int i, int j) -> int& { return grid[static_cast<std::size_t>(j * (na + 1) + i)]; };
    for(int i = 0; i <= na; ++i) {
      at(i, 0) = sample(s[0], i);            // bottom: corner 0 -> corner 1
      at(na - i, nb) = sample(s[2], i);      // top: corner 2 -> corner 3
    }
    for(int j = 0; j <= nb; ++j) {
      at(na, j) = sample(s[1], j);           // right: corner 1 -> corner 2
      at(0, nb - j) = sample(s[3], j);       // left: corner 3 -> corner 0
    }
    for(int j = 1; j < nb; ++j)
      for(int i = 1; i < na; ++i) {
        const Patch_location loc = locator.locate({{double(i) / na, double(j) / nb}});
        if(!loc.inside) ++q.outside_locations;
        Vec3 x{{0, 0, 0}};
        for(int k = 0; k < 3; ++k) x = vadd(x, vscale(M.mesh().point[loc.vertices[k]], loc.weights[k]));
        at(i, j) = static_cast<int>(q.points.size());
        q.points.push_back(x);
      }
    for(int j = 0; j < nb; ++j)
      for(int i = 0; i < na; ++i) {
        q.quads.push_back({{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}});
        q.patch_of_quad.push_back(f);
      }
  }
  return q;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Builds the quad mesh into any `MutableFaceGraph` (through CGAL's
/// `Polygon_mesh_processing::polygon_soup_to_polygon_mesh()`), for writing as OFF or OBJ with
/// `CGAL::IO::write_polygon_mesh()`.
/// \tparam PolygonMesh a model of `MutableFaceGraph` whose point type is constructible from 3 doubles
/// \param q the quad mesh
/// \param out the mesh to fill (cleared first)
/// Complexity: linear in the size of `q` (CGAL's soup-to-mesh conversion).
template <class PolygonMesh>
void build_quad_mesh(const Quad_mesh& q, PolygonMesh& out) {
  using Point = typename boost::property_traits<typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type;
  std::vector<Point> pts;
  for(const auto& p : q.points) pts.push_back(Point(p[0], p[1], p[2]));
  std::vector<std::vector<std::size_t>> polys;
  for(const auto& f : q.quads) polys.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2]), std::size_t(f[3])});
  CGAL::clear(out);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, out);
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_QUAD_MESH_FROM_LAYOUT_H
