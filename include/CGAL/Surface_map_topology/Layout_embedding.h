// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Layout embedding state (thesis 4.3): a layout (abstract cell complex with its rotation
// system), a refined working copy of the target triangle mesh, landmarks, and the paths
// embedded so far. Built from any FaceGraph target and any polygon FaceGraph layout, with
// the input checks of 4.3 (counts, landmarks, topology, orientation).
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_LAYOUT_EMBEDDING_H
#define CGAL_SURFACE_MAP_TOPOLOGY_LAYOUT_EMBEDDING_H

#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/internal/layout/Halfedge_mesh.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// A node of a path being traced (thesis 4.3.4, Fig. 4.7a): a target vertex or the midpoint
/// of a target edge. Encoded in one int: `v >= 0` is vertex `v`, `-1 - e` the midpoint of edge `e`.
struct Path_node {
  /// \param v a target vertex index
  /// \return the node of vertex `v` (`v` itself)
  static int vertex(int v) { return v; }
  /// \param e a target edge index
  /// \return the node of the midpoint of edge `e` (`-1 - e`)
  static int midpoint(int e) { return -1 - e; }
  /// \param n a node
  /// \return whether `n` is an edge midpoint
  static bool is_midpoint(int n) { return n < 0; }
  /// \param n a midpoint node
  /// \return the edge of the midpoint `n`
  /// \pre `is_midpoint(n)`
  static int edge_of(int n) { return -1 - n; }
};

namespace internal {
namespace layout {

/// The layout: a polygon mesh (positions optional) whose halfedge order at each vertex is the
/// rotation system sigma_v of thesis 4.3.1. Layout edge `e` runs from `mesh.from(2e)` to `mesh.to[2e]`.
struct Layout_data {
  Halfedge_mesh mesh;
  bool has_positions = false;
  int genus = 0;
  int boundary_loops = 0;
  int number_of_vertices() const { return mesh.number_of_vertices(); }
  int number_of_edges() const { return mesh.number_of_edges(); }
  int number_of_faces() const { return mesh.number_of_faces(); }
  int edge_source(int e) const { return mesh.from(2 * e); }
  int edge_target(int e) const { return mesh.to[2 * e]; }
};

/// Reads any FaceListGraph into the compact structure. Vertex indices follow `vertices(g)`.
template <class FaceGraph, class NamedParameters>
Halfedge_mesh face_graph_to_halfedge_mesh(const FaceGraph& g, const NamedParameters& np, const std::string& what) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using vertex_descriptor = typename boost::graph_traits<FaceGraph>::vertex_descriptor;
  using CGAL::get;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, g));
  // Positions by the vertex index map, renumbered to iteration order of vertices(g).
  auto vim = CGAL::get_initialized_vertex_index_map(g, np);
  std::vector<int> order(num_vertices(g), -1);
  std::vector<Vec3> points;
  int i = 0;
  for(vertex_descriptor v : vertices(g)) {
    const std::size_t k = static_cast<std::size_t>(get(vim, v));
    if(k >= order.size()) throw Invalid_mesh(what + ": vertex index map out of range");
    order[k] = i++;
    const auto& p = get(vpm, v);
    Vec3 q{{CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2])}};
    if(!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2]))
      throw Invalid_mesh(what + ": vertex " + std::to_string(i - 1) + " has a non-finite coordinate");
    points.push_back(q);
  }
  std::vector<std::vector<int>> polygons;
  for(auto f : faces(g)) {
    std::vector<int> poly;
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, g), g))
      poly.push_back(order[static_cast<std::size_t>(get(vim, v))]);
    polygons.push_back(std::move(poly));
  }
  if(polygons.empty()) throw Invalid_mesh(what + ": the mesh has no faces");
  Halfedge_mesh m = build_halfedge_mesh(i, std::move(polygons), what);
  m.point = std::move(points);
  return m;
}

/// Signed volume enclosed by a closed mesh (fan triangulation of polygons), for the
/// orientation check between layout and target.
inline double signed_volume(const Halfedge_mesh& m) {
  double vol = 0;
  for(int f = 0; f < m.number_of_faces(); ++f) {
    const int h0 = m.face_he[f];
    const Vec3& a = m.point[m.from(h0)];
    for(int h = m.next[h0]; m.next[h] != h0; h = m.next[h])
      vol += vdot(a, vcross(m.point[m.from(h)], m.point[m.to[h]])) / 6.0;
  }
  return vol;
}

/// The boundary loops of `m`, each as its cycle of boundary halfedges (face -1, following
/// `next`), loops ordered by their smallest halfedge. A loop's halfedges run around it like
/// the halfedges of the face that would cap it.
inline std::vector<std::vector<int>> boundary_loop_halfedges(const Halfedge_mesh& m) {
  std::vector<std::vector<int>> loops;
  std::vector<char> seen(m.number_of_halfedges(), 0);
  for(int h = 0; h < m.number_of_halfedges(); ++h) {
    if(m.face[h] >= 0 || seen[h]) continue;
    loops.emplace_back();
    int g = h;
    do { seen[g] = 1; loops.back().push_back(g); g = m.next[g]; } while(g != h);
  }
  return loops;
}

/// Signed volume added by capping every boundary loop of `m` with a fan from the loop's
/// centroid (0 for closed meshes), so that targets with holes get an orientation too.
inline double signed_cap_volume(const Halfedge_mesh& m) {
  double vol = 0;
  for(const std::vector<int>& loop : boundary_loop_halfedges(m)) {
    Vec3 c{{0, 0, 0}};
    for(int h : loop) c = vadd(c, m.point[m.from(h)]);
    c = vscale(c, 1.0 / static_cast<double>(loop.size()));
    for(int h : loop) vol += vdot(c, vcross(m.point[m.from(h)], m.point[m.to[h]])) / 6.0;
  }
  return vol;
}

/// The hash of `Layout_embedding::hash()` over `paths` paths, path f having `size(f)` vertices
/// at the positions `point(f, k)`: shared with the branch-and-bound's view of a child state
/// (`Bnb_child_view`), whose hash must be that of the child it stands for, bit for bit.
template <class Size, class Point>
std::uint64_t embedding_hash(int paths, const Size& size, const Point& point) {
  std::uint64_t x = 1469598103934665603ull;
  auto mix = [&x](std::uint64_t v) { x ^= v + 0x9e3779b97f4a7c15ull + (x << 6) + (x >> 2); x *= 1099511628211ull; };
  for(int f = 0; f < paths; ++f) {
    const std::size_t n = size(f);
    mix(n);
    for(std::size_t k = 0; k < n; ++k) {
      // Positions, not indices: different insertion orders refine the mesh differently.
      const Vec3& q = point(f, k);
      for(double c : q) { std::uint64_t b; std::memcpy(&b, &c, sizeof b); mix(b); }
    }
  }
  return x;
}

/// The smallest vertex on a boundary of `m`, or -1 (for error messages).
inline int first_boundary_vertex(const Halfedge_mesh& m) {
  for(int h = 0; h < m.number_of_halfedges(); ++h)
    if(m.face[h] < 0) return m.from(h) < m.to[h] ? m.from(h) : m.to[h];
  return -1;
}

} // namespace layout
} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Options of `make_layout_embedding()`.
struct Layout_embedding_options {
  /// Reverse the orientation of the layout before embedding (when it disagrees with the target).
  bool flip_layout_orientation = false;
  /// Compare the orientation of layout and target (signed volumes of both closed meshes, using
  /// the layout's own positions) and throw if they disagree.
  bool check_orientation = true;
  /// Throw on exactly degenerate (collinear) target triangles, tested with exact predicates.
  bool reject_degenerate_faces = true;
  /// Accept targets with boundary loops (a disk, or a sphere with several holes; thesis 4.1):
  /// each boundary loop is treated as capped by a virtual disk that paths can neither enter
  /// nor cross, so it ends up inside one layout face (see `Embedding_validation::boundary_faces`).
  /// That face's patch on the target is then not a disk (it surrounds the hole), which the
  /// consumers that parametrize patches cannot handle: they keep the default, `false`, under
  /// which such targets are refused with a clear error.
  bool allow_target_boundary = false;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// A (partial) layout embedding M (thesis 4.3.1): landmarks of all layout vertices, embedded
/// paths of some layout edges, on a working copy of the target that is refined by edge splits
/// as paths are inserted (4.3.4). Copying is cheap (flat arrays, layout and original target
/// shared); inserting the same paths in the same order into a fresh copy reproduces the same
/// mesh and indices, so a search can either copy states or replay insertion sequences (4.4.7).
class Layout_embedding {
public:
  /// The halfedge mesh of the target and of its refined working copy (flat index arrays).
  using Mesh = internal::layout::Halfedge_mesh;
  /// The layout: its halfedge mesh, whose rotation at each vertex is sigma_v (thesis 4.3.1).
  using Layout = internal::layout::Layout_data;

  Layout_embedding() = default;

  /// Builds the empty embedding M_0 from already converted data (see `make_layout_embedding()`).
  /// \param layout the converted layout
  /// \param target the converted target
  /// \param landmarks the target vertex of every layout vertex
  /// \pre the data passed the checks of `make_layout_embedding()` (they are not repeated here).
  Layout_embedding(std::shared_ptr<const Layout> layout, std::shared_ptr<const Mesh> target,
                   std::vector<int> landmarks)
      : layout_(std::move(layout)), original_(std::move(target)), landmark_(std::move(landmarks)) {
    reset();
  }

  /// Genus of the target (boundary loops capped). Above 0 the embedding is still computed,
  /// but layout faces need not map to disks (thesis 4.6.1); results say so.
  /// \return the genus
  int target_genus() const { return internal::layout::genus(*original_); }

  /// Removes all paths and restores the unrefined target.
  void reset() {
    mesh_ = *original_;
    const int nv = mesh_.number_of_vertices();
    vertex_landmark_.assign(nv, -1);
    for(int i = 0; i < static_cast<int>(landmark_.size()); ++i) vertex_landmark_[landmark_[i]] = i;
    vertex_path_.assign(nv, -1);
    edge_path_.assign(mesh_.number_of_edges(), -1);
    const int ne = layout_->number_of_edges();
    paths_.assign(ne, {});
    out_source_.assign(ne, -1);
    out_target_.assign(ne, -1);
    length_.assign(ne, 0.0);
    sequence_.clear();
    cost_ = 0;
  }

  /// \return the layout
  const Layout& layout() const { return *layout_; }
  /// \return the shared layout
  const std::shared_ptr<const Layout>& layout_ptr() const { return layout_; }
  /// \return the target before any refinement
  const Mesh& original_target() const { return *original_; }
  /// \return the shared unrefined target
  const std::shared_ptr<const Mesh>& original_target_ptr() const { return original_; }
  /// The refined working copy of the target.
  /// \return the refined mesh
  const Mesh& mesh() const { return mesh_; }

  /// \return the number of layout vertices
  int number_of_layout_vertices() const { return layout_->number_of_vertices(); }
  /// \return the number of layout edges
  int number_of_layout_edges() const { return layout_->number_of_edges(); }
  /// \return the number of layout faces
  int number_of_layout_faces() const { return layout_->number_of_faces(); }
  /// Target vertex of layout vertex `v`.
  /// \param v a layout vertex
  /// \return the target vertex index of its landmark
  int landmark(int v) const { return landmark_[v]; }
  /// \return the target vertex of every layout vertex
  const std::vector<int>& landmarks() const { return landmark_; }
  /// Layout vertex whose landmark is target vertex `t`, or -1.
  /// \param t a vertex of the refined target
  /// \return the layout vertex or -1
  int landmark_of_vertex(int t) const { return vertex_landmark_[t]; }
  /// Layout edge whose path passes through target vertex `t` (not counting endpoints), or -1.
  /// \param t a vertex of the refined target
  /// \return the layout edge or -1
  int path_through_vertex(int t) const { return vertex_path_[t]; }
  /// Layout edge embedded along target edge `e`, or -1.
  /// \param e an edge of the refined target
  /// \return the layout edge or -1
  int path_along_edge(int e) const { return edge_path_[e]; }
  /// \param t a vertex of the refined target
  /// \return whether no further path may pass through `t` (a landmark or on a path, 4.3.2)
  bool is_vertex_blocked(int t) const { return vertex_landmark_[t] >= 0 || vertex_path_[t] >= 0; }
  /// \param e an edge of the refined target
  /// \return whether a path runs along `e`
  bool is_edge_embedded(int e) const { return edge_path_[e] >= 0; }

  /// \param layout_edge a layout edge
  /// \return whether `layout_edge` has a path
  bool is_embedded(int layout_edge) const { return !paths_[layout_edge].empty(); }
  /// Target vertices of the path of `layout_edge`, from the landmark of its source to that of its target.
  /// \param layout_edge a layout edge
  /// \return the vertex sequence (empty if not embedded)
  const std::vector<int>& path(int layout_edge) const { return paths_[layout_edge]; }
  /// \return the path of every layout edge (empty if not embedded)
  const std::vector<std::vector<int>>& paths() const { return paths_; }
  /// Euclidean length of an embedded path.
  /// \param layout_edge a layout edge
  /// \return the length (0 if not embedded)
  double path_length(int layout_edge) const { return length_[layout_edge]; }
  /// c(M): the total length of the embedded paths.
  /// \return the cost c(M)
  double cost() const { return cost_; }
  /// \return the number of embedded layout edges
  int number_of_embedded_edges() const { return static_cast<int>(sequence_.size()); }
  /// \return whether every layout edge is embedded
  bool is_complete() const { return number_of_embedded_edges() == number_of_layout_edges(); }
  /// The insertion sequence s of M(s), in insertion order.
  /// \return the embedded layout edges in insertion order
  const std::vector<int>& insertion_sequence() const { return sequence_; }

  /// Target halfedge along which the path of layout halfedge `lh` leaves the landmark of its
  /// source (layout halfedge 2e runs along edge e, 2e+1 against it), or -1 if not embedded.
  /// \param lh a layout halfedge
  /// \return the target halfedge, or -1
  int outgoing_target_halfedge(int lh) const { return (lh & 1) ? out_target_[lh >> 1] : out_source_[lh >> 1]; }

  /// The sector in which layout halfedge `lh` must leave its source landmark (thesis 4.3.4):
  /// the counterclockwise range of target directions strictly between the embedded paths that
  /// precede and follow `lh` in the rotation of its layout vertex. Returns {-1, -1} when no
  /// other incident edge is embedded (every direction is allowed), else the target halfedges
  /// {previous, next} (equal when exactly one incident edge is embedded).
  /// \param lh a layout halfedge
  /// \return the pair of target halfedges bounding the sector, or {-1, -1}
  std::pair<int, int> sector(int lh) const {
    const Mesh& L = layout_->mesh;
    int nxt = -1, prv = -1;
    for(int h = L.ccw(lh); h != lh; h = L.ccw(h))
      if(outgoing_target_halfedge(h) >= 0) { nxt = h; break; }
    if(nxt < 0) return {-1, -1};
    for(int h = L.cw(lh); h != lh; h = L.cw(h))
      if(outgoing_target_halfedge(h) >= 0) { prv = h; break; }
    return {outgoing_target_halfedge(prv), outgoing_target_halfedge(nxt)};
  }

  /// Inserts a traced path for `layout_edge` (nodes from `Path_node`, from the landmark of its
  /// source to that of its target), splitting every crossed target edge at its midpoint in path
  /// order (thesis 4.3.4, Fig. 4.7b). Throws Error if the path is not a valid extension of the
  /// current embedding (the search never produces such paths; replay of foreign data might).
  /// \param layout_edge a layout edge without a path
  /// \param nodes the path, as `Path_node` values
  /// \pre `!is_embedded(layout_edge)`; the path starts and ends at the landmarks of the edge,
  /// stays inside the sectors and crosses no embedded path.
  /// Complexity: O(length of the path) plus one edge split per crossed edge.
  void insert_path(int layout_edge, const std::vector<int>& nodes) {
    check_insertable(layout_edge, nodes);
    std::vector<int> verts;
    verts.reserve(nodes.size());
    for(int n : nodes) {
      if(Path_node::is_midpoint(n)) {
        verts.push_back(split(Path_node::edge_of(n)));
      } else {
        verts.push_back(n);
      }
    }
    double len = 0;
    std::vector<int> hes(verts.size() - 1);
    for(std::size_t k = 0; k + 1 < verts.size(); ++k) {
      const int h = mesh_.find_halfedge(verts[k], verts[k + 1]);
      if(h < 0) throw Error("internal error: inserted path of layout edge " + std::to_string(layout_edge) +
                            " is not connected after refinement (self-crossing path)");
      hes[k] = h;
      len += internal::layout::vdist(mesh_.point[verts[k]], mesh_.point[verts[k + 1]]);
    }
    for(std::size_t k = 0; k < hes.size(); ++k) edge_path_[Mesh::edge(hes[k])] = layout_edge;
    for(std::size_t k = 1; k + 1 < verts.size(); ++k) vertex_path_[verts[k]] = layout_edge;
    out_source_[layout_edge] = hes.front();
    out_target_[layout_edge] = Mesh::opposite(hes.back());
    paths_[layout_edge] = std::move(verts);
    length_[layout_edge] = len;
    cost_ += len;
    sequence_.push_back(layout_edge);
  }

  /// Splits the unembedded interior target edge between vertices `u` and `v` at its midpoint
  /// and returns the new vertex. Replaying the splits recorded in `mesh().parent_a/parent_b`
  /// in order reproduces the refinement (used by the readers of stored embeddings).
  /// \param u a vertex of the refined target
  /// \param v a vertex adjacent to `u`
  /// \return the index of the new vertex. Throws `Invalid_input` when the vertices are out of
  /// range or not adjacent, or the edge is embedded or on the boundary.
  int split_target_edge(int u, int v) {
    const int n = mesh_.number_of_vertices();
    if(u < 0 || v < 0 || u >= n || v >= n)  // stored refinements come from files (fuzzing found this)
      throw Invalid_input("split_target_edge: vertex pair (" + std::to_string(u) + ", " + std::to_string(v) +
                          ") out of range: the refined target has " + std::to_string(n) + " vertices");
    const int h = mesh_.find_halfedge(u, v);
    if(h < 0) throw Invalid_input("split_target_edge: vertices " + std::to_string(u) + " and " + std::to_string(v) + " are not adjacent");
    if(edge_path_[Mesh::edge(h)] >= 0) throw Invalid_input("split_target_edge: the edge is embedded");
    if(mesh_.is_boundary_edge(Mesh::edge(h))) throw Invalid_input("split_target_edge: the edge is on the boundary");
    return split(Mesh::edge(h));
  }

  /// Splits the unembedded interior target edge between adjacent vertices `u` and `v` at the
  /// point `(1 - t) p(u) + t p(v)`, `0 < t < 1`, and returns the new vertex (numbered as by
  /// `split_target_edge()`). Used to insert smoothed paths that cross edges at arbitrary
  /// positions (thesis 4.3.4, Fig. 4.7c).
  /// \param u a vertex of the refined target
  /// \param v a vertex adjacent to `u`
  /// \param t the position of the new vertex on the edge, in (0, 1)
  /// \return the index of the new vertex. Throws `Invalid_input` as `split_target_edge()`, and
  /// for `t` outside (0, 1).
  int split_target_edge_at(int u, int v, double t) {
    const int h = mesh_.find_halfedge(u, v);
    if(h < 0) throw Invalid_input("split_target_edge_at: vertices " + std::to_string(u) + " and " + std::to_string(v) + " are not adjacent");
    if(edge_path_[Mesh::edge(h)] >= 0) throw Invalid_input("split_target_edge_at: the edge is embedded");
    if(mesh_.is_boundary_edge(Mesh::edge(h))) throw Invalid_input("split_target_edge_at: the edge is on the boundary");
    if(!(t > 0 && t < 1)) throw Invalid_input("split_target_edge_at: parameter " + std::to_string(t) + " is not in (0, 1)");
    using internal::layout::vadd;
    using internal::layout::vscale;
    const int m = mesh_.split_edge_at(Mesh::edge(h), vadd(vscale(mesh_.point[u], 1 - t), vscale(mesh_.point[v], t)));
    vertex_landmark_.push_back(-1);
    vertex_path_.push_back(-1);
    edge_path_.resize(mesh_.number_of_edges(), -1);
    return m;
  }

  /// Removes the path of `layout_edge` (the refinement stays). Used by retracing (Praun's
  /// final geodesic pass) and by tentative insertions.
  /// \param layout_edge a layout edge (nothing happens if it is not embedded)
  void remove_path(int layout_edge) {
    auto& p = paths_[layout_edge];
    if(p.empty()) return;
    for(std::size_t k = 0; k + 1 < p.size(); ++k) edge_path_[Mesh::edge(mesh_.find_halfedge(p[k], p[k + 1]))] = -1;
    for(std::size_t k = 1; k + 1 < p.size(); ++k) vertex_path_[p[k]] = -1;
    p.clear();
    out_source_[layout_edge] = out_target_[layout_edge] = -1;
    cost_ -= length_[layout_edge];
    length_[layout_edge] = 0;
    sequence_.erase(std::find(sequence_.begin(), sequence_.end(), layout_edge));
    if(sequence_.empty()) cost_ = 0;
  }

  /// Faces of the refined target inside the patch of layout face `f` (left of its boundary
  /// paths), by flood fill across non-embedded edges. Requires a complete embedding. On a
  /// target with boundary, the patch of the face holding a boundary loop surrounds the hole
  /// (and is empty if paths run along the whole loop and the face holds nothing else).
  /// \param f a layout face
  /// \return the sorted face indices (empty if the embedding is not complete).
  /// Complexity: O(number of faces of the refined target).
  std::vector<int> face_patch(int f) const {
    std::vector<int> result;
    if(!is_complete()) return result;
    const int seed = patch_seed(f);
    if(seed < 0) return result;
    std::vector<char> seen(mesh_.number_of_faces(), 0);
    std::vector<int> stack{seed};
    seen[seed] = 1;
    while(!stack.empty()) {
      const int g = stack.back();
      stack.pop_back();
      result.push_back(g);
      const int h0 = mesh_.face_he[g];
      int h = h0;
      do {
        const int o = mesh_.face[h ^ 1];
        if(o >= 0 && !seen[o] && edge_path_[Mesh::edge(h)] < 0) { seen[o] = 1; stack.push_back(o); }
        h = mesh_.next[h];
      } while(h != h0);
    }
    std::sort(result.begin(), result.end());
    return result;
  }

  /// Hash of the embedding (thesis 4.4.4) over the vertex sequences of all paths, with
  /// `same_embedding()` to compare on equal hashes (collisions are handled by the caller).
  /// \return the 64-bit hash. Complexity: O(total path length).
  std::uint64_t hash() const {
    return internal::layout::embedding_hash(
        static_cast<int>(paths_.size()), [&](int f) { return paths_[f].size(); },
        [&](int f, std::size_t k) -> const internal::layout::Vec3& { return mesh_.point[paths_[f][k]]; });
  }

  /// Whether two embeddings of the same problem have geometrically identical paths.
  /// \param o an embedding of the same layout into the same target
  /// \return whether every path of `o` visits the same positions as the path of the same layout edge here
  bool same_embedding(const Layout_embedding& o) const {
    if(paths_.size() != o.paths_.size()) return false;
    for(std::size_t e = 0; e < paths_.size(); ++e)
      if(!same_path(o, static_cast<int>(e))) return false;
    return true;
  }

  /// Whether the path of layout edge `layout_edge` runs through the same positions here and in
  /// `o` (exact coordinates; both unembedded counts as equal).
  /// \param o an embedding of a layout with at least `layout_edge` + 1 edges
  /// \param layout_edge a layout edge
  /// \return true if both paths have the same vertex positions in the same order
  bool same_path(const Layout_embedding& o, int layout_edge) const {
    const std::vector<int>& p = paths_[layout_edge];
    const std::vector<int>& q = o.paths_[layout_edge];
    if(p.size() != q.size()) return false;
    for(std::size_t k = 0; k < p.size(); ++k)
      if(mesh_.point[p[k]] != o.mesh_.point[q[k]]) return false;
    return true;
  }

  /// Positions along the path of an embedded layout edge.
  /// \param layout_edge a layout edge
  /// \return the positions of the path vertices (empty if not embedded)
  std::vector<internal::layout::Vec3> path_points(int layout_edge) const {
    std::vector<internal::layout::Vec3> pts;
    for(int v : paths_[layout_edge]) pts.push_back(mesh_.point[v]);
    return pts;
  }

private:
  // A refined face left of a boundary path of layout face `f`: the first path segment of the
  // face that does not run along the target boundary (with the boundary on its left), or -1.
  int patch_seed(int f) const {
    const Mesh& L = layout_->mesh;
    int lh = L.face_he[f];
    do {
      const std::vector<int>& p = paths_[lh >> 1];
      for(std::size_t k = 0; k + 1 < p.size(); ++k) {
        const int a = (lh & 1) ? p[p.size() - 1 - k] : p[k], b = (lh & 1) ? p[p.size() - 2 - k] : p[k + 1];
        const int g = mesh_.face[mesh_.find_halfedge(a, b)];
        if(g >= 0) return g;
      }
      lh = L.next[lh];
    } while(lh != L.face_he[f]);
    return -1;
  }

  int split(int e) {
    const int m = mesh_.split_edge(e);
    vertex_landmark_.push_back(-1);
    vertex_path_.push_back(-1);
    edge_path_.resize(mesh_.number_of_edges(), -1);
    return m;
  }

  void check_insertable(int e, const std::vector<int>& nodes) const {
    const std::string who = "Layout_embedding::insert_path: layout edge " + std::to_string(e);
    if(e < 0 || e >= number_of_layout_edges()) throw Invalid_input(who + " out of range");
    if(is_embedded(e)) throw Invalid_input(who + " is already embedded");
    if(nodes.size() < 2) throw Invalid_input(who + ": path has fewer than two nodes");
    if(nodes.front() != landmark_[layout_->edge_source(e)] || nodes.back() != landmark_[layout_->edge_target(e)])
      throw Invalid_input(who + ": path does not join the landmarks of its endpoints");
    for(std::size_t k = 0; k < nodes.size(); ++k) {
      const int n = nodes[k];
      if(Path_node::is_midpoint(n)) {
        const int ed = Path_node::edge_of(n);
        if(ed >= mesh_.number_of_edges() || edge_path_[ed] >= 0 || mesh_.is_boundary_edge(ed))
          throw Invalid_input(who + ": path crosses an embedded or boundary edge");
      } else {
        if(n >= mesh_.number_of_vertices()) throw Invalid_input(who + ": vertex out of range");
        if(k > 0 && k + 1 < nodes.size() && is_vertex_blocked(n))
          throw Invalid_input(who + ": path touches a blocked vertex " + std::to_string(n));
      }
    }
  }

  std::shared_ptr<const Layout> layout_;
  std::shared_ptr<const Mesh> original_;
  Mesh mesh_;
  std::vector<int> landmark_;
  std::vector<int> vertex_landmark_, vertex_path_, edge_path_;
  std::vector<std::vector<int>> paths_;
  std::vector<int> out_source_, out_target_;
  std::vector<double> length_;
  std::vector<int> sequence_;
  double cost_ = 0;
};

namespace internal {
namespace layout {

/// Topology and landmark checks of thesis 4.3 with messages naming the offending element.
inline void check_embedding_input(const Layout_data& L, const Halfedge_mesh& T, const std::vector<int>& lm,
                                  const Layout_embedding_options& opt) {
  const int nl = L.number_of_vertices();
  if(static_cast<int>(lm.size()) != nl)
    throw Invalid_input("landmark count mismatch: the layout has " + std::to_string(nl) + " vertices but " +
                        std::to_string(lm.size()) + " landmarks were given");
  std::vector<int> owner(T.number_of_vertices(), -1);
  for(int i = 0; i < nl; ++i) {
    if(lm[i] < 0 || lm[i] >= T.number_of_vertices())
      throw Invalid_input("landmark of layout vertex " + std::to_string(i) + " is out of range: " +
                          std::to_string(lm[i]) + " (the target has " + std::to_string(T.number_of_vertices()) +
                          " vertices)");
    if(owner[lm[i]] >= 0)
      throw Invalid_input("duplicate landmark: layout vertices " + std::to_string(owner[lm[i]]) + " and " +
                          std::to_string(i) + " both map to target vertex " + std::to_string(lm[i]));
    owner[lm[i]] = i;
  }
  for(int e = 0; e < L.number_of_edges(); ++e)
    if(L.edge_source(e) == L.edge_target(e))
      throw Invalid_input("layout edge " + std::to_string(e) + " is a loop at vertex " + std::to_string(L.edge_source(e)));
  if(count_components(L.mesh) != 1)
    throw Invalid_input("layout not connected: it has " + std::to_string(count_components(L.mesh)) + " components");
  for(int f = 0; f < T.number_of_faces(); ++f) {
    int k = 0, h = T.face_he[f];
    do { ++k; h = T.next[h]; } while(h != T.face_he[f]);
    if(k != 3)
      throw Invalid_mesh("target is not a triangle mesh: face " + std::to_string(f) + " has " + std::to_string(k) + " vertices");
  }
  if(count_components(T) != 1)
    throw Invalid_mesh("target not connected: it has " + std::to_string(count_components(T)) + " components");
  // Targets with boundary (thesis 4.1): every loop counts as capped by a virtual disk that paths
  // cannot enter, so the capped target must have the layout's genus (Euler test below). Opt-in,
  // since the patch of the layout face around a hole is not a disk of the target.
  const int bt = count_boundary_loops(T);
  if(bt > 0 && !opt.allow_target_boundary)
    throw Invalid_mesh("target has " + std::to_string(bt) + " boundary loop" + (bt > 1 ? "s" : "") + " (vertex " +
                       std::to_string(first_boundary_vertex(T)) +
                       " is on the boundary): targets with boundary need Layout_embedding_options::allow_target_boundary "
                       "(embed_layout accepts them); otherwise close the target (fill its holes)");
  // The Euler test below caps boundary loops: without this check an open layout would pass.
  if(const int bl = count_boundary_loops(L.mesh))
    throw Invalid_input("boundary mismatch: the layout has " + std::to_string(bl) + " boundary loop" + (bl > 1 ? "s" : "") +
                        "; the layout must be a closed surface of the target's genus (target boundary loops are capped)");
  const int chi_l = L.number_of_vertices() - L.number_of_edges() + L.number_of_faces() + count_boundary_loops(L.mesh);
  const int chi_t = T.number_of_vertices() - T.number_of_edges() + T.number_of_faces() + count_boundary_loops(T);
  if(chi_l != chi_t)
    throw Invalid_input("Euler characteristic mismatch: layout " + std::to_string(chi_l) + " (genus " +
                        std::to_string((2 - chi_l) / 2) + "), target " + std::to_string(chi_t) + " (genus " +
                        std::to_string((2 - chi_t) / 2) + (bt > 0 ? " with its " + std::to_string(bt) + " boundary loop" +
                        (bt > 1 ? "s" : "") + " capped" : std::string()) + ")");
  if(opt.reject_degenerate_faces) {
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    for(int f = 0; f < T.number_of_faces(); ++f) {
      const int h = T.face_he[f];
      auto P = [&](int v) { return K::Point_3(T.point[v][0], T.point[v][1], T.point[v][2]); };
      if(CGAL::collinear(P(T.from(h)), P(T.to[h]), P(T.to[T.next[h]])))
        throw Invalid_mesh("degenerate target geometry: face " + std::to_string(f) +
                           " is degenerate (collinear vertices, exact test)");
    }
  }
  if(opt.check_orientation && L.has_positions && L.boundary_loops == 0) {
    const double vl = signed_volume(L.mesh), vt = signed_volume(T) + signed_cap_volume(T);
    if(vl != 0 && vt != 0 && ((vl > 0) != (vt > 0)))
      throw Invalid_input(std::string("orientation mismatch: the layout encloses a ") + (vl > 0 ? "positive" : "negative") +
                          " volume and the target a " + (vt > 0 ? "positive" : "negative") +
                          " one; flip the layout (Layout_embedding_options::flip_layout_orientation, "
                          "embed_layout --flip-layout)");
  }
}

inline Halfedge_mesh flipped(const Halfedge_mesh& m) {
  std::vector<std::vector<int>> polys;
  for(int f = 0; f < m.number_of_faces(); ++f) {
    std::vector<int> p;
    int h = m.face_he[f];
    do { p.push_back(m.from(h)); h = m.next[h]; } while(h != m.face_he[f]);
    std::reverse(p.begin(), p.end());
    polys.push_back(p);
  }
  Halfedge_mesh r = build_halfedge_mesh(m.number_of_vertices(), polys, "layout");
  r.point = m.point;
  return r;
}

} // namespace layout
} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Builds the empty embedding M_0 of `layout` into `target` with `landmarks[i]` the index
/// (in `vertices(target)` order) of the target vertex of layout vertex `i` (in `vertices(layout)`
/// order). `target` is any FaceListGraph triangle mesh, `layout` any polygon FaceListGraph; both
/// are only read (the embedding refines its own copy). `np_target` and `np_layout` accept
/// `CGAL::parameters::vertex_point_map`. Throws Invalid_input / Invalid_mesh with a clear
/// message on landmark count mismatch, duplicate or out-of-range landmarks, a disconnected
/// layout, an Euler characteristic mismatch, an orientation mismatch, a non-triangle,
/// non-manifold or degenerate target.
/// \tparam TargetMesh a model of `FaceListGraph` (triangles)
/// \tparam LayoutMesh a model of `FaceListGraph` (polygons)
/// \tparam NPT a sequence of named parameters for `target`
/// \tparam NPL a sequence of named parameters for `layout`
/// \param target the target mesh
/// \param layout the layout mesh
/// \param landmarks the target vertex index of every layout vertex
/// \param options the checks and the orientation flip
/// \param np_target optional named parameters of `target` (below)
/// \param np_layout optional named parameters of `layout` (below)
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the vertex positions of the mesh}
///     \cgalParamType{a model of `ReadablePropertyMap` with the vertex descriptor of the mesh as key type and a point type whose `p[0]`, `p[1]`, `p[2]` convert with `CGAL::to_double()` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return the empty embedding M_0
/// \pre `landmarks.size() == num_vertices(layout)`; the landmarks are distinct vertices of `target`;
/// layout and target are connected, have equal Euler characteristic and the same orientation.
/// Complexity: O(|V| + |E| + |F|) of both meshes.
template <class TargetMesh, class LayoutMesh, class NPT = CGAL::parameters::Default_named_parameters,
          class NPL = CGAL::parameters::Default_named_parameters>
Layout_embedding make_layout_embedding(const TargetMesh& target, const LayoutMesh& layout,
                                       const std::vector<std::size_t>& landmarks,
                                       const Layout_embedding_options& options = Layout_embedding_options(),
                                       const NPT& np_target = CGAL::parameters::default_values(),
                                       const NPL& np_layout = CGAL::parameters::default_values()) {
  using namespace internal::layout;
  auto L = std::make_shared<Layout_data>();
  L->mesh = face_graph_to_halfedge_mesh(layout, np_layout, "layout");
  if(options.flip_layout_orientation) L->mesh = flipped(L->mesh);
  L->has_positions = true;
  L->boundary_loops = count_boundary_loops(L->mesh);
  L->genus = genus(L->mesh);
  auto T = std::make_shared<Halfedge_mesh>(face_graph_to_halfedge_mesh(target, np_target, "target"));
  std::vector<int> lm;
  for(std::size_t v : landmarks)
    lm.push_back(v > static_cast<std::size_t>(std::numeric_limits<int>::max()) ? -1 : static_cast<int>(v));
  check_embedding_input(*L, *T, lm, options);
  return Layout_embedding(L, T, lm);
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Landmarks by nearest target vertex to each layout vertex position (ties to the smaller
/// index). Throws Invalid_input if two layout vertices fall on the same target vertex.
/// \tparam TargetMesh a model of `FaceListGraph`
/// \tparam LayoutMesh a model of `FaceListGraph`
/// \tparam NPT a sequence of named parameters for `target`
/// \tparam NPL a sequence of named parameters for `layout`
/// \param target the target mesh
/// \param layout the layout mesh, with vertex positions near the surface of `target`
/// \param np_target optional named parameters of `target` among those below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of `target`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TargetMesh>::vertex_descriptor` as key type and a point type whose `p[0]`, `p[1]`, `p[2]` convert with `CGAL::to_double()` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, target)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \param np_layout optional named parameters of `layout` among those below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of `layout`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<LayoutMesh>::vertex_descriptor` as key type and a point type whose `p[0]`, `p[1]`, `p[2]` convert with `CGAL::to_double()` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, layout)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return the target vertex index of every layout vertex, in `vertices(layout)` order.
/// Complexity: O(|V_layout| |V_target|).
template <class TargetMesh, class LayoutMesh, class NPT = CGAL::parameters::Default_named_parameters,
          class NPL = CGAL::parameters::Default_named_parameters>
std::vector<std::size_t> match_landmarks_by_position(const TargetMesh& target, const LayoutMesh& layout,
                                                     const NPT& np_target = CGAL::parameters::default_values(),
                                                     const NPL& np_layout = CGAL::parameters::default_values()) {
  using namespace internal::layout;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::get;
  auto vpt = choose_parameter(get_parameter(np_target, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, target));
  auto vpl = choose_parameter(get_parameter(np_layout, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, layout));
  std::vector<Vec3> tp;
  for(auto v : vertices(target)) {
    const auto& p = get(vpt, v);
    tp.push_back({{CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2])}});
  }
  std::vector<std::size_t> result;
  std::vector<int> owner(tp.size(), -1);
  int i = 0;
  for(auto v : vertices(layout)) {
    const auto& p = get(vpl, v);
    Vec3 q{{CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2])}};
    std::size_t best = 0;
    double bd = std::numeric_limits<double>::infinity();
    for(std::size_t k = 0; k < tp.size(); ++k) {
      const double d = vdot(vsub(tp[k], q), vsub(tp[k], q));
      if(d < bd) { bd = d; best = k; }
    }
    if(owner[best] >= 0)
      throw Invalid_input("landmark matching: layout vertices " + std::to_string(owner[best]) + " and " +
                          std::to_string(i) + " are both nearest to target vertex " + std::to_string(best));
    owner[best] = i++;
    result.push_back(best);
  }
  return result;
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_LAYOUT_EMBEDDING_H
