// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Independent validator of layout embeddings (thesis 4.3.1): it re-derives every property
// from the refined mesh connectivity, the landmarks and the vertex sequences of the paths,
// without using any bookkeeping of the embedder (blocked flags, stored sectors, costs).
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_VALIDATE_EMBEDDING_H
#define CGAL_SURFACE_MAP_TOPOLOGY_VALIDATE_EMBEDDING_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// Verdict of `validate_embedding()`: `valid` and the list of violations found (each naming
/// the layout element and the target element concerned).
struct Embedding_validation {
  bool valid = true;
  bool complete = false;        ///< every layout edge has a path
  int patches_checked = 0;      ///< layout faces verified to map to disk patches
  std::vector<std::string> errors;
  void fail(const std::string& s) {
    valid = false;
    if(errors.size() < 50) errors.push_back(s);
  }
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Checks an embedding given as raw data: `mesh` (refined triangle mesh), the layout, the
/// landmark of each layout vertex, and for each layout edge the target vertices of its path
/// (empty if not embedded). Checks, for embedded edges: a simple path along mesh edges between
/// the right landmarks; no two paths share a vertex or an edge except common landmarks; no
/// path passes through a landmark; at each landmark the counterclockwise order of the paths
/// equals the layout's rotation system (restricted to the embedded edges). For complete
/// embeddings: the paths cut the target into exactly one region per layout face, each an open
/// disk (Euler characteristic V - E + F = 1 of the open cell) lying to the left of all boundary
/// paths of its face. The refined triangles are checked to be non-degenerate with exact
/// predicates (Epick), so the combinatorial verdict corresponds to a geometric one.
inline Embedding_validation validate_embedding(const internal::layout::Halfedge_mesh& mesh,
                                               const internal::layout::Layout_data& layout,
                                               const std::vector<int>& landmarks,
                                               const std::vector<std::vector<int>>& paths) {
  using Mesh = internal::layout::Halfedge_mesh;
  Embedding_validation r;
  const int nv = mesh.number_of_vertices();
  const int ne = layout.number_of_edges();
  const Mesh& L = layout.mesh;
  if(static_cast<int>(landmarks.size()) != layout.number_of_vertices()) { r.fail("landmark count differs from layout vertex count"); return r; }
  if(static_cast<int>(paths.size()) != ne) { r.fail("path count differs from layout edge count"); return r; }
  // Mesh sanity: consistent halfedge pairs and triangle faces.
  for(int h = 0; h < mesh.number_of_halfedges(); ++h) {
    if(mesh.prev[mesh.next[h]] != h || mesh.to[mesh.prev[h]] != mesh.from(h)) { r.fail("refined mesh: inconsistent halfedge " + std::to_string(h)); return r; }
  }
  {
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    for(int f = 0; f < mesh.number_of_faces(); ++f) {
      const int h = mesh.face_he[f];
      if(mesh.next[mesh.next[mesh.next[h]]] != h) { r.fail("refined mesh: face " + std::to_string(f) + " is not a triangle"); continue; }
      auto P = [&](int v) { return K::Point_3(mesh.point[v][0], mesh.point[v][1], mesh.point[v][2]); };
      if(CGAL::collinear(P(mesh.from(h)), P(mesh.to[h]), P(mesh.to[mesh.next[h]])))
        r.fail("refined mesh: face " + std::to_string(f) + " is degenerate (exact test)");
    }
  }
  std::vector<int> is_landmark(nv, -1);
  for(int i = 0; i < static_cast<int>(landmarks.size()); ++i) {
    if(landmarks[i] < 0 || landmarks[i] >= nv) { r.fail("landmark " + std::to_string(i) + " out of range"); return r; }
    if(is_landmark[landmarks[i]] >= 0) r.fail("landmarks " + std::to_string(is_landmark[landmarks[i]]) + " and " + std::to_string(i) + " coincide");
    is_landmark[landmarks[i]] = i;
  }
  std::vector<int> vertex_user(nv, -1), edge_user(mesh.number_of_edges(), -1);
  // mesh halfedge leaving a landmark -> layout halfedge
  std::vector<std::pair<int, int>> leaving;
  int embedded = 0;
  for(int e = 0; e < ne; ++e) {
    const auto& p = paths[e];
    if(p.empty()) continue;
    ++embedded;
    const std::string who = "layout edge " + std::to_string(e);
    if(p.size() < 2) { r.fail(who + ": path has a single vertex"); continue; }
    if(p.front() != landmarks[layout.edge_source(e)] || p.back() != landmarks[layout.edge_target(e)]) {
      r.fail(who + ": path does not join the landmarks of layout vertices " + std::to_string(layout.edge_source(e)) +
             " and " + std::to_string(layout.edge_target(e)));
      continue;
    }
    bool ok = true;
    std::vector<int> hes;
    for(std::size_t k = 0; k + 1 < p.size(); ++k) {
      if(p[k] < 0 || p[k] >= nv || p[k + 1] < 0 || p[k + 1] >= nv) { ok = false; break; }
      const int h = mesh.find_halfedge(p[k], p[k + 1]);
      if(h < 0) { r.fail(who + ": vertices " + std::to_string(p[k]) + " and " + std::to_string(p[k + 1]) + " are not adjacent"); ok = false; break; }
      hes.push_back(h);
    }
    if(!ok) continue;
    for(std::size_t k = 1; k + 1 < p.size(); ++k) {
      const int v = p[k];
      if(is_landmark[v] >= 0) r.fail(who + ": passes through landmark of layout vertex " + std::to_string(is_landmark[v]));
      else if(vertex_user[v] >= 0)
        r.fail(who + ": shares target vertex " + std::to_string(v) + (vertex_user[v] == e ? " with itself" : " with layout edge " + std::to_string(vertex_user[v])));
      else vertex_user[v] = e;
    }
    for(int h : hes) {
      const int ed = Mesh::edge(h);
      if(edge_user[ed] >= 0) r.fail(who + ": shares target edge " + std::to_string(ed) + " with layout edge " + std::to_string(edge_user[ed]));
      else edge_user[ed] = e;
    }
    leaving.push_back({hes.front(), 2 * e});
    leaving.push_back({Mesh::opposite(hes.back()), 2 * e + 1});
  }
  r.complete = (embedded == ne);
  if(!r.valid) return r;
  // Cyclic order at each landmark (thesis 4.3.1, third condition).
  std::vector<int> layout_of_halfedge(mesh.number_of_halfedges(), -1);
  std::vector<char> lh_embedded(L.number_of_halfedges(), 0);
  for(const auto& pr : leaving) { layout_of_halfedge[pr.first] = pr.second; lh_embedded[pr.second] = 1; }
  for(int v = 0; v < layout.number_of_vertices(); ++v) {
    std::vector<int> expected, found;
    const int l0 = L.vertex_out[v];
    int lh = l0;
    do { if(lh_embedded[lh]) expected.push_back(lh); lh = L.ccw(lh); } while(lh != l0);
    const int w = landmarks[v];
    const int h0 = mesh.vertex_out[w];
    int h = h0;
    do { if(layout_of_halfedge[h] >= 0) found.push_back(layout_of_halfedge[h]); h = mesh.ccw(h); } while(h != h0);
    bool same = expected.size() == found.size();
    if(same && !expected.empty()) {
      auto it = std::find(found.begin(), found.end(), expected.front());
      if(it == found.end()) same = false;
      else {
        std::rotate(found.begin(), it, found.end());
        same = (found == expected);
      }
    }
    if(!same) r.fail("cyclic order of paths at the landmark of layout vertex " + std::to_string(v) + " (target vertex " +
                     std::to_string(w) + ") differs from the layout's rotation system");
  }
  if(!r.valid || !r.complete) return r;
  // Faces: flood fill across non-path edges, then one open disk per layout face.
  const int nf = mesh.number_of_faces();
  std::vector<int> comp(nf, -1);
  int ncomp = 0;
  for(int f0 = 0; f0 < nf; ++f0) {
    if(comp[f0] >= 0) continue;
    std::vector<int> stack{f0};
    comp[f0] = ncomp;
    while(!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      int h = mesh.face_he[f];
      do {
        const int o = mesh.face[h ^ 1];
        if(o >= 0 && comp[o] < 0 && edge_user[Mesh::edge(h)] < 0) { comp[o] = ncomp; stack.push_back(o); }
        h = mesh.next[h];
      } while(h != mesh.face_he[f]);
    }
    ++ncomp;
  }
  std::vector<long long> chi(ncomp, 0);
  for(int f = 0; f < nf; ++f) ++chi[comp[f]];
  for(int ed = 0; ed < mesh.number_of_edges(); ++ed) {
    if(edge_user[ed] >= 0) continue;
    const int f = mesh.face[2 * ed] >= 0 ? mesh.face[2 * ed] : mesh.face[2 * ed + 1];
    --chi[comp[f]];
  }
  for(int v = 0; v < nv; ++v) {
    if(vertex_user[v] >= 0 || is_landmark[v] >= 0) continue;
    const int h = mesh.vertex_out[v];
    const int f = mesh.face[h] >= 0 ? mesh.face[h] : mesh.face[mesh.ccw(h)];
    ++chi[comp[f]];
  }
  std::vector<int> owner(ncomp, -1);
  const int nlf = layout.number_of_faces();
  for(int lf = 0; lf < nlf; ++lf) {
    int c = -2;
    const int l0 = L.face_he[lf];
    int lh = l0;
    do {
      const int e = lh >> 1;
      std::vector<int> p = paths[e];
      if(lh & 1) std::reverse(p.begin(), p.end());
      for(std::size_t k = 0; k + 1 < p.size(); ++k) {
        const int f = mesh.face[mesh.find_halfedge(p[k], p[k + 1])];
        const int cf = f >= 0 ? comp[f] : -1;
        if(c == -2) c = cf;
        else if(c != cf) { c = -3; break; }
      }
      if(c == -3) break;
      lh = L.next[lh];
    } while(lh != l0);
    const std::string who = "layout face " + std::to_string(lf);
    if(c < 0) { r.fail(who + ": its boundary paths do not bound a single region on their left"); continue; }
    if(owner[c] >= 0) { r.fail(who + " and layout face " + std::to_string(owner[c]) + " map to the same region"); continue; }
    owner[c] = lf;
    if(chi[c] != 1) { r.fail(who + ": patch is not a disk (Euler characteristic " + std::to_string(chi[c]) + ")"); continue; }
    ++r.patches_checked;
  }
  const int expected_regions = nlf + layout.boundary_loops;
  if(ncomp != expected_regions)
    r.fail("the paths cut the target into " + std::to_string(ncomp) + " regions, the layout has " + std::to_string(expected_regions));
  return r;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Validates `M` from its refined mesh, landmarks and vertex paths only.
inline Embedding_validation validate_embedding(const Layout_embedding& M) {
  return validate_embedding(M.mesh(), M.layout(), M.landmarks(), M.paths());
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_VALIDATE_EMBEDDING_H
