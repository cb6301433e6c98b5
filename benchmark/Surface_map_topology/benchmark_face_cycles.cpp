// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Go/no-go probe of a face-cycle lower bound (issue 7, session 7; manual: "Session 7:
// landmark-free faces"). In an embedding of a genus-0 layout the three paths of every layout
// face (a, b, c) (counterclockwise) form a simple closed curve whose left side is a disk holding
// no other landmark, so (1/2) sum_F T_F <= every completion, T_F any lower bound of the shortest
// such curve. Relaxations measured (per face, empty embedding's graph G_0 of
// Path_model::original_midpoints, other landmarks blocked):
//  - corners: the shortest closed walk a -> b -> c -> a whose crossings with cut paths from a to
//    the landmarks of a set K have even parity (a Z_2 cover per cut), each corner where a cut
//    ends cut on the left (so the corner lies on the right side with the other landmarks: this
//    sees the orientation); "corner a only": cuts to the landmarks not in F; "corners a b c":
//    also to b and c. K grows by the cuts the current walk violates (all of them if needed).
//  - disks: the corners replaced by the disks of the rotation bound (first exit, last entry,
//    distances inside the disk, the cuts crossing each disk boundary once): at a only, or at
//    a, b and c (pairwise disjoint disks).
// Parities are exact (integer coordinates in each triangle). The tool also checks the relaxations
// against the faces of a sound-model incumbent (--sound-incumbent 1: no greedy start, no
// thesis-model completions): their walks satisfy every parity and are never below the
// relaxation, the reversed walks are caught.
// Session 8 (--prices 1; manual: "Session 8: simple face walks"): the corner walks (and with
// --disks 1 the disk walks) priced by global node prices and per-walk simplicity prices on nodes
// and triangles, L = (1/2) sum_F [walk - sum mu_F] - sum lambda, projected subgradient ascents;
// checked against the incumbent's faces, wrong variants (no subtracted sums) must fail.
// Session 9 (--simple 1; manual: "Session 9: exact simple face walks"): the exact shortest simple
// walk of the corner and disk variants by best-first branching on a reused element (node, edge
// midpoint passed along the edge, triangle), bounded at any budget by the open subproblems; checked
// against the sound incumbent's faces, a wrong branching (--wrong-branch 1) must fail.
// Session 12 (--cycles 1; manual: "Separating-cycle bound"): every simple cycle of the layout
// (faces, boundaries of the regions around connected vertex sets, --cycle-families f/v/e/t/c,
// --cycle-set-size N) relaxed to the shortest closed walk of G_0 through its corners with the
// crossing parities of cuts from a reference landmark that the sides require, combined by the
// library's packing LP; an implementation of its own (this file's cuts), checked against the
// library's `separating_cycle_bound()` cycle by cycle with --cycle-debug 1 (on a sphere a closed
// walk's parity with a curve from r to x does not depend on the curve's route).
//
// Usage: benchmark_face_cycles --manifest F --only NAME,... [--time-limit S] [--kmax K] [--sound-incumbent 1] [--rotations 3]
//        [--prices 1 [--iterations I] [--max-states N] [--lag-iterations I] [--disks 1] [--variants 012345 6]
//         [--theta0 T] [--target-gap G] [--trace 1]]  (session 8: priced walks)
//        [--simple 1 [--simple-cap RUNS] [--simple-variants cd] [--rotations R] [--edge-points 0] [--wrong-branch 1]
//         [--simple-verbose 1]]  (session 9: exact simple walks)
//        [--cycles 1 [--cycle-families fvetc] [--cycle-set-size N] [--cycle-debug 1]]  (session 12: separating cycles)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/branch_and_bound.h>
#include <CGAL/Surface_map_topology/internal/layout/Cycle_bound.h>

#include "smt_layout_input.h"  // read_layout_mesh
#include "smt_random_landmarks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <queue>
#include <sstream>
#include <unordered_map>
#include <functional>
#include <string>
#include <set>
#include <map>
#include <vector>

namespace SMT = CGAL::Surface_map_topology;
using HM = SMT::internal::layout::Halfedge_mesh;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {

struct P2 { long long x, y; };
long long orient(const P2& a, const P2& b, const P2& c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }
int sgn(long long v) { return (v > 0) - (v < 0); }

// Each original triangle in its own frame: corners c0 = from(face_he), c1, c2 at (0,0), (60,0),
// (0,60) (counterclockwise, as the face); E_i the edge opposite c_i, M_i its midpoint. Chords
// (the segments of G_0 inside the face): s = i median c_i - M_i, s = 3 + i midline M_{i+1} - M_{i+2}.
const P2 corner2[3] = {{0, 0}, {60, 0}, {0, 60}};
P2 mid2(int i) { const P2 &p = corner2[(i + 1) % 3], &q = corner2[(i + 2) % 3]; return {(p.x + q.x) / 2, (p.y + q.y) / 2}; }
const P2 q_interior = {21, 12};  // barycentric (9, 7, 4) / 20: on no chord

struct Frame { int c[3]; int E[3]; };

struct Probe {
  const HM& T;
  int n0, e0, N;
  std::vector<Frame> frame;
  std::vector<int> lm_of;  // per original vertex: layout vertex or -1
  std::vector<SMT::internal::layout::Vec3> pos;
  Probe(const HM& t, const std::vector<int>& landmarks) : T(t), n0(t.number_of_vertices()), e0(t.number_of_edges()), N(n0 + e0) {
    frame.resize(T.number_of_faces());
    for(int f = 0; f < T.number_of_faces(); ++f) {
      int h = T.face_he[f];
      Frame& F = frame[f];
      F.c[0] = T.from(h); F.c[1] = T.to[h]; F.c[2] = T.to[T.next[h]];
      // E_i opposite c_i: E_2 = edge(h) (c0 c1), E_0 = edge(next h) (c1 c2), E_1 = edge(prev h) (c2 c0)
      F.E[2] = HM::edge(h); F.E[0] = HM::edge(T.next[h]); F.E[1] = HM::edge(T.next[T.next[h]]);
    }
    lm_of.assign(n0, -1);
    for(std::size_t l = 0; l < landmarks.size(); ++l) lm_of[landmarks[l]] = static_cast<int>(l);
    pos.resize(N);
    for(int v = 0; v < n0; ++v) pos[v] = T.point[v];
    for(int e = 0; e < e0; ++e) pos[n0 + e] = T.midpoint(e);
  }
  int corner_index(int f, int v) const { for(int i = 0; i < 3; ++i) if(frame[f].c[i] == v) return i; return -1; }
  int edge_index(int f, int e) const { for(int i = 0; i < 3; ++i) if(frame[f].E[i] == e) return i; return -1; }
  // Arc ids: edge arc along e: e; chord s of face f: e0 + 6 f + s.
  template <class F> void arcs(int u, F&& fn) const {
    if(u < n0) {
      int h = T.vertex_out[u], h0 = h;
      do {
        fn(T.to[h], HM::edge(h));
        if(T.face[h] >= 0) { const int f = T.face[h]; fn(n0 + HM::edge(T.next[h]), e0 + 6 * f + corner_index(f, u)); }
        h = T.ccw(h);
      } while(h != h0);
    } else {
      const int e = u - n0;
      for(int side = 0; side < 2; ++side) {
        const int k = 2 * e + side, f = T.face[k];
        if(f < 0) continue;
        const int i = edge_index(f, e);
        fn(T.to[T.next[k]], e0 + 6 * f + i);                 // median to the apex c_i
        for(int j = 1; j <= 2; ++j) {                        // midlines to M_{i+j}
          const int other = (i + j) % 3, third = 3 - i - other;
          fn(n0 + frame[f].E[other], e0 + 6 * f + 3 + third);
        }
      }
    }
  }
  void chord2(int s, P2& A, P2& B) const {
    if(s < 3) { A = corner2[s]; B = mid2(s); }
    else { A = mid2((s - 3 + 1) % 3); B = mid2((s - 3 + 2) % 3); }
  }
};

// A cut path from landmark vertex a to landmark vertex z: faces f_0..f_k (dual BFS), polyline
// a -> q_f0 -> p_e1 -> q_f1 -> ... -> q_fk -> z, p_e at 1/3 of edge e from its smaller vertex.
struct Cut { std::vector<int> faces, edges; int a, z; };

// The cut through the given faces (consecutive ones share an edge), its crossed edges.
Cut cut_through(const HM& T, int a, int z, const std::vector<int>& faces) {
  Cut c; c.a = a; c.z = z; c.faces = faces;
  for(std::size_t i = 0; i + 1 < c.faces.size(); ++i) {
    const int f = c.faces[i], g = c.faces[i + 1];
    int h = T.face_he[f], e = -1;
    for(int k = 0; k < 3; ++k, h = T.next[h]) if(T.face[h ^ 1] == g) e = HM::edge(h);
    c.edges.push_back(e);
  }
  return c;
}

Cut route_cut(const Probe& P, int a, int z) {
  const HM& T = P.T;
  std::vector<int> from(T.number_of_faces(), -2), queue;
  std::vector<int> target(T.number_of_faces(), 0);
  { int h = T.vertex_out[z], h0 = h; do { if(T.face[h] >= 0) target[T.face[h]] = 1; h = T.ccw(h); } while(h != h0); }
  { int h = T.vertex_out[a], h0 = h; do { if(T.face[h] >= 0 && from[T.face[h]] == -2) { from[T.face[h]] = -1; queue.push_back(T.face[h]); } h = T.ccw(h); } while(h != h0); }
  int end = -1;
  for(std::size_t q = 0; q < queue.size() && end < 0; ++q) {
    const int f = queue[q];
    if(target[f]) { end = f; break; }
    int h = T.face_he[f];
    for(int k = 0; k < 3; ++k, h = T.next[h]) {
      const int g = T.face[h ^ 1];
      if(g >= 0 && from[g] == -2) { from[g] = f; queue.push_back(g); }
    }
  }
  std::vector<int> faces;
  for(int f = end; f >= 0; f = from[f]) faces.push_back(f);
  std::reverse(faces.begin(), faces.end());
  return cut_through(T, a, z, faces);
}

P2 edge_point(const Probe& P, int f, int e) {
  const int i = P.edge_index(f, e);
  const int u = P.frame[f].c[(i + 1) % 3], v = P.frame[f].c[(i + 2) % 3];
  const P2 pu = corner2[(i + 1) % 3], pv = corner2[(i + 2) % 3];
  const P2 lo = u < v ? pu : pv, hi = u < v ? pv : pu;
  return {(2 * lo.x + hi.x) / 3, (2 * lo.y + hi.y) / 3};
}

long long degenerate = 0;

// Toggles bit `bit` of the arcs the cut crosses (parity), corners at a, z excluded.
void add_cut(const Probe& P, const Cut& c, int bit, std::vector<unsigned>& mask) {
  for(int e : c.edges) mask[e] ^= 1u << bit;
  for(std::size_t i = 0; i < c.faces.size(); ++i) {
    const int f = c.faces[i];
    P2 in = i == 0 ? corner2[P.corner_index(f, c.a)] : edge_point(P, f, c.edges[i - 1]);
    P2 out = i + 1 == c.faces.size() ? corner2[P.corner_index(f, c.z)] : edge_point(P, f, c.edges[i]);
    const bool in_corner = i == 0, out_corner = i + 1 == c.faces.size();
    const P2 segs[2][2] = {{in, q_interior}, {q_interior, out}};
    for(int s = 0; s < 6; ++s) {
      P2 A, B;
      P.chord2(s, A, B);
      int count = 0;
      for(int k = 0; k < 2; ++k) {
        const P2 C = segs[k][0], D = segs[k][1];
        auto same = [](const P2& x, const P2& y) { return x.x == y.x && x.y == y.y; };
        if((k == 0 && in_corner && (same(C, A) || same(C, B))) || (k == 1 && out_corner && (same(D, A) || same(D, B)))) continue;
        const int o1 = sgn(orient(A, B, C)), o2 = sgn(orient(A, B, D)), o3 = sgn(orient(C, D, A)), o4 = sgn(orient(C, D, B));
        if(o1 == 0 || o2 == 0 || o3 == 0 || o4 == 0) {
          // Only the corner touching case is allowed (handled above); anything else is degenerate.
          if(!(o1 * o2 > 0 || o3 * o4 > 0)) ++degenerate;
          continue;
        }
        if(o1 != o2 && o3 != o4) ++count;
      }
      if(count & 1) mask[P.e0 + 6 * f + s] ^= 1u << bit;
    }
  }
}

// Angular key of a direction at vertex a: (index of halfedge in a's ccw ring, 0 = along it /
// 1 = inside its face, direction in that face's frame).
struct Key { int i, kind; P2 d; };
struct Ring {
  std::vector<int> he;  // ccw from vertex_out
  int index(int h) const { for(std::size_t i = 0; i < he.size(); ++i) if(he[i] == h) return static_cast<int>(i); return -1; }
};
int cmp(const Key& x, const Key& y) {
  if(x.i != y.i) return x.i < y.i ? -1 : 1;
  if(x.kind != y.kind) return x.kind < y.kind ? -1 : 1;
  if(x.kind == 0) return 0;
  const long long c = x.d.x * y.d.y - x.d.y * y.d.x;
  return c > 0 ? -1 : (c < 0 ? 1 : 0);
}
// Direction at a of the arc between a and node u (arc id).
Key arc_key(const Probe& P, const Ring& R, int a, int u, int arc) {
  if(arc < P.e0) return {R.index(P.T.find_halfedge(a, u)), 0, {0, 0}};
  const int f = (arc - P.e0) / 6;
  const int ci = P.corner_index(f, a);
  int h = P.T.vertex_out[a], h0 = h;
  do { if(P.T.face[h] == f) break; h = P.T.ccw(h); } while(h != h0);
  const P2 c = corner2[ci], m = mid2(ci);
  return {R.index(h), 1, {m.x - c.x, m.y - c.y}};
}
Key cut_key(const Probe& P, const Ring& R, const Cut& c, bool at_z = false) {
  const int f = at_z ? c.faces.back() : c.faces[0];
  const int v = at_z ? c.z : c.a;
  const int ci = P.corner_index(f, v);
  int h = P.T.vertex_out[v], h0 = h;
  do { if(P.T.face[h] == f) break; h = P.T.ccw(h); } while(h != h0);
  const P2 cc = corner2[ci];
  return {R.index(h), 1, {q_interior.x - cc.x, q_interior.y - cc.y}};
}
// Is t strictly inside the ccw sector from o to i?
bool in_sector(const Key& o, const Key& i, const Key& t) {
  const int oi = cmp(o, i), ot = cmp(o, t), ti = cmp(t, i);
  if(oi < 0) return ot < 0 && ti < 0;
  if(oi > 0) return ot < 0 || ti < 0;
  return false;
}

struct Walk { double cost = std::numeric_limits<double>::infinity(); std::vector<int> nodes, arcs; };

// ---- Session 9: branching constraints of the exact simple walk (manual: "Session 9: exact simple
// face walks") ----
// A use of an element by a walk: a node n (elem n, tail = head = -1) entered at the cover state
// (layer, sheet), or an arc from node `tail` to node `head` in the class of its tail state (of its
// head state when the tail is a landmark): a chord of triangle t uses elem N + t, an arc along
// original edge e uses the midpoint node n0 + e (the arc passes through that point). Sheets are in
// cut ids.
struct Use_class { int elem, tail, head, layer; unsigned sheet; };
// A branch constraint: the element's uses in the class (sheet compared on the cuts of cmask, the
// cover when the branching was made) are forbidden (only = false), or its uses in every other
// class are (only = true).
struct Constraint { Use_class c; unsigned cmask; bool only; };
bool constraint_hit(const Constraint& k, int elem, int tail, int head, int layer, unsigned sheet) {
  return k.c.elem == elem && k.c.tail == tail && k.c.head == head && k.c.layer == layer && (sheet & k.cmask) == k.c.sheet;
}
bool use_allowed(const std::vector<Constraint>& cons, int elem, int tail, int head, int layer, unsigned sheet) {
  for(const Constraint& k : cons)
    if(k.c.elem == elem && (k.only != constraint_hit(k, elem, tail, head, layer, sheet))) return false;
  return true;
}
// The constraints of one A* run: flag marks the constrained elements (dense, for speed), full maps
// the run's compressed sheet (bits of the cover) to cut ids.
bool g_edge_points = true;  // --edge-points 0: arcs along edges use no element (the (N) and (T) of session 8 only)
int arc_element(const Probe& P, int arc) { return arc >= P.e0 ? P.N + (arc - P.e0) / 6 : (g_edge_points ? P.n0 + arc : -1); }
struct Walk_filter {
  const std::vector<Constraint>* cons = nullptr;
  const std::vector<char>* flag = nullptr;
  std::vector<unsigned> full;
  bool ok(int elem, int tail, int head, int layer, unsigned m) const {
    return !(*flag)[elem] || use_allowed(*cons, elem, tail, head, layer, full[m]);
  }
};

// Shortest closed walk a -> b -> c -> a (layers 0, 1, 2) in the cover given by the cut bits
// `bits` (masks restricted to them), corner at a cut on the left; other landmarks blocked.

// The disk variant: a's disk D (rotation bound's `ring_disk`, no landmark but a in it). The arcs
// of a true face from a to its first exit x_o and from its last entry x_i to a are disjoint
// simple arcs in D; they split D so that a cut from a that leaves D once, at p, and never comes
// back crosses them an odd number of times exactly when its start lies in the left sector at a
// XOR p lies on the counterclockwise boundary arc from x_o to x_i. With the corner cut on the
// left at a, the start terms cancel: only [p in arc(x_o, x_i)] is left, and the walk is replaced
// by its part W from x_o to x_i (cost of the arcs in D at least the disk distances to x_o, x_i).
struct Disk {
  std::vector<int> exits;       // ccw along the boundary
  std::vector<int> exit_index;  // per node: index in exits or -1
  std::vector<char> inside;     // per face
  std::vector<double> din;      // per node: distance from a inside D
  std::vector<int> cut_pos;     // per cut: 2 j + 1 when it leaves D between exits j and j + 1
};

// Cut from a to z with disks at the face's corners: inside D_a to its boundary, across once, then
// outside every disk (the arms in D_b, D_c are not modelled) to z, or, if z is a corner with a disk
// D_z, across D_z's boundary once and inside it to z. pos_a, pos_z: crossings as in cut_pos.
Cut route_cut_disks(const Probe& P, const Disk& Da, int a, int z, const Disk* Dz, const std::vector<char>& forbidden, int& pos_a, int& pos_z) {
  const HM& T = P.T;
  const int nf = T.number_of_faces();
  auto bfs = [&](std::vector<int> starts, const std::function<bool(int)>& allowed, const std::function<bool(int)>& goal) {
    std::vector<int> from(nf, -2), order;
    for(int f : starts) if(allowed(f) && from[f] == -2) { from[f] = -1; order.push_back(f); }
    for(std::size_t q = 0; q < order.size(); ++q) {
      const int f = order[q];
      if(goal(f)) { std::vector<int> path; for(int g = f; g >= 0; g = from[g]) path.push_back(g); std::reverse(path.begin(), path.end()); return path; }
      int h = T.face_he[f];
      for(int k = 0; k < 3; ++k, h = T.next[h]) { const int g = T.face[h ^ 1]; if(g >= 0 && allowed(g) && from[g] == -2) { from[g] = f; order.push_back(g); } }
    }
    return std::vector<int>();
  };
  auto faces_around = [&](int v) { std::vector<int> out; int h = T.vertex_out[v], h0 = h; do { if(T.face[h] >= 0) out.push_back(T.face[h]); h = T.ccw(h); } while(h != h0); return out; };
  std::vector<char> around_z(nf, 0);
  for(int f : faces_around(z)) around_z[f] = 1;
  auto crossing = [&](const Disk& D, int f_in, int f_out, int& pos) {
    int h = T.face_he[f_in];
    for(int k = 0; k < 3; ++k, h = T.next[h]) if(T.face[h ^ 1] == f_out) break;
    const int u = T.from(h), v = T.to[h];
    pos = u < v ? 2 * D.exit_index[u] + 1 : 2 * D.exit_index[P.n0 + HM::edge(h)] + 1;
  };
  auto adjacent_to = [&](int f, const std::vector<char>& set) { int h = T.face_he[f]; for(int k = 0; k < 3; ++k, h = T.next[h]) if(T.face[h ^ 1] >= 0 && set[T.face[h ^ 1]]) return T.face[h ^ 1]; return -1; };
  auto outside_ok = [&](int f) { return !Da.inside[f] && !forbidden[f]; };
  std::vector<char> not_a(nf);
  for(int f = 0; f < nf; ++f) not_a[f] = outside_ok(f);
  const std::vector<int> in_path = bfs(faces_around(a), [&](int f) { return Da.inside[f] != 0; }, [&](int f) { return adjacent_to(f, not_a) >= 0; });
  if(in_path.empty()) { pos_a = -1; return Cut(); }
  const int f_exit = in_path.back(), g_first = adjacent_to(f_exit, not_a);
  crossing(Da, f_exit, g_first, pos_a);
  std::vector<int> path = in_path;
  if(Dz) {
    const std::vector<int> out_path = bfs({g_first}, outside_ok, [&](int f) { return adjacent_to(f, Dz->inside) >= 0; });
    if(out_path.empty()) { pos_a = -1; return Cut(); }
    const int g_last = out_path.back(), f_enter = adjacent_to(g_last, Dz->inside);
    crossing(*Dz, f_enter, g_last, pos_z);
    const std::vector<int> z_path = bfs({f_enter}, [&](int f) { return Dz->inside[f] != 0; }, [&](int f) { return around_z[f] != 0; });
    path.insert(path.end(), out_path.begin(), out_path.end());
    path.insert(path.end(), z_path.begin(), z_path.end());
  } else {
    const std::vector<int> out_path = bfs({g_first}, outside_ok, [&](int f) { return around_z[f] != 0; });
    if(out_path.empty()) { pos_a = -1; return Cut(); }
    path.insert(path.end(), out_path.begin(), out_path.end());
  }
  return cut_through(T, a, z, path);
}

// p (doubled position pc, odd) strictly on the ccw boundary arc from exit index io to ii.
bool on_arc(int io, int ii, int pc) {
  const int o = 2 * io, i = 2 * ii;
  return o < i ? (o < pc && pc < i) : (pc > o || pc < i);
}

Walk face_walk(const Probe& P, const std::array<int, 3>& abc, const std::vector<unsigned>& mask, const std::vector<int>& bits,
               const std::vector<Key>& cut_keys, const std::vector<std::vector<double>>& dist_from,
               const std::array<int, 3>& end_cut = {{-1, -1, -1}}, const std::array<Key, 3>& end_key = {}, const Disk* disk = nullptr,
               const Disk* disk_b = nullptr, const Disk* disk_c = nullptr, const double* node_price = nullptr, const double* tri_price = nullptr,
               const Walk_filter* filter = nullptr, int only_first = -1, double cutoff = std::numeric_limits<double>::infinity(),
               double* lb_out = nullptr) {
  const double inf = std::numeric_limits<double>::infinity();
  // Session 9: the uses the branch constraints forbid (filter), one first step only, and a cutoff:
  // the search stops once its frontier reaches `cutoff`; *lb_out is then a lower bound of the
  // walks of this first step (the frontier's f, A* with an admissible heuristic), else the cost.
  auto node_ok = [&](int v, int layer, unsigned m) { return !filter || filter->ok(v, -1, -1, layer, m); };
  auto chord_ok = [&](int arc, int tail, int head, int layer, unsigned m) {
    const int elem = arc_element(P, arc);
    return !filter || elem < 0 || filter->ok(elem, tail, head, layer, m);
  };
  if(lb_out) *lb_out = inf;
  // Session 8: prices for entering a node (not a landmark) and for a chord inside an original
  // triangle (outside the disks in the disk variant). Non-negative, so the A* heuristic stays admissible.
  auto nodep = [&](int v) { return node_price && !(v < P.n0 && P.lm_of[v] >= 0) ? node_price[v] : 0.0; };
  auto arcp = [&](int arc) { return tri_price && arc >= P.e0 ? tri_price[(arc - P.e0) / 6] : 0.0; };
  const int nb = static_cast<int>(bits.size()), S = 1 << nb;
  auto sub = [&](unsigned m) { unsigned r = 0; for(int k = 0; k < nb; ++k) if(m >> bits[k] & 1u) r |= 1u << k; return r; };
  const int a = abc[0];
  Ring R;
  { int h = P.T.vertex_out[a], h0 = h; do { R.he.push_back(h); h = P.T.ccw(h); } while(h != h0); }
  // Remaining-distance lower bounds for A*.
  const int la = P.lm_of[abc[0]], lb = P.lm_of[abc[1]], lc = P.lm_of[abc[2]];
  const double dbc = dist_from[lb][abc[2]], dca = dist_from[lc][abc[0]];
  auto heur = [&](int layer, int u) {
    if(layer == 0) return dist_from[lb][u] + dbc + dca;
    if(layer == 1) return dist_from[lc][u] + dca;
    return dist_from[la][u];
  };
  // Sparse labels: A* settles few of the N x 3 x 2^|K| states.
  struct Label { double d = std::numeric_limits<double>::infinity(); long long pred = -1; int arc = -1, mid = -1; };
  std::unordered_map<long long, Label> lab;
  Walk best;
  // One run per first arc out of a: the corner's contribution needs the first and last arcs.
  std::vector<std::pair<int, int>> firsts;
  if(disk) for(int x : disk->exits) firsts.push_back({x, -1});
  else P.arcs(a, [&](int u, int arc) { firsts.push_back({u, arc}); });
  for(std::size_t fi = 0; fi < firsts.size(); ++fi) {
    if(only_first >= 0 && static_cast<int>(fi) != only_first) continue;
    const auto& fa = firsts[fi];
    const int u1 = fa.first;
    if(u1 < P.n0 && P.lm_of[u1] >= 0 && u1 != abc[1]) continue;
    const Key ko = disk ? Key{} : arc_key(P, R, a, u1, fa.second);
    lab.clear();
    using Item = std::pair<double, long long>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    auto id = [&](int u, int layer, unsigned m) { return (static_cast<long long>(u) * 3 + layer) * S + m; };
    int layer0 = 0;
    if(u1 == abc[1]) continue;  // a -> b along one edge: excluded, reported by the caller
    const double l1 = disk ? disk->din[u1] : SMT::internal::layout::vdist(P.pos[a], P.pos[u1]) + nodep(u1) + arcp(fa.second);
    if(!(l1 < inf)) continue;
    const long long s0 = id(u1, layer0, disk ? 0u : sub(mask[fa.second]));
    if(!node_ok(u1, layer0, static_cast<unsigned>(s0 % S)) || (!disk && !chord_ok(fa.second, a, u1, layer0, static_cast<unsigned>(s0 % S)))) continue;
    { Label& L0 = lab[s0]; L0.d = l1; L0.pred = -1; L0.arc = fa.second; }
    q.emplace(l1 + heur(layer0, u1), s0);
    double found = inf; long long found_state = -1; int found_arc = -1;
    while(!q.empty()) {
      const Item it = q.top();
      q.pop();
      if(it.first >= found || it.first >= best.cost || it.first >= cutoff) {
        if(lb_out && found > it.first) *lb_out = std::min(*lb_out, it.first);
        break;
      }
      const long long s = it.second;
      const int m = static_cast<int>(s % S), layer = static_cast<int>((s / S) % 3), u = static_cast<int>(s / S / 3);
      const double du = lab[s].d;
      if(it.first > du + heur(layer, u) + 1e-12) continue;
      const Disk* corner_disk = layer == 0 ? disk_b : (layer == 1 ? disk_c : nullptr);
      if(corner_disk && corner_disk->exit_index[u] >= 0) {
        // Last entry into the next corner's disk: leave it by another exit, next layer; the
        // cut to that corner enters its disk once, at cut_pos (its bit as at a).
        const Disk& Dc = *corner_disk;
        const int kc2 = end_cut[layer + 1];
        for(int x : Dc.exits) {
          if(x == u || !(Dc.din[x] < inf)) continue;
          unsigned mw = static_cast<unsigned>(m);
          for(int k = 0; k < nb; ++k) if(bits[k] == kc2 && on_arc(Dc.exit_index[x], Dc.exit_index[u], Dc.cut_pos[kc2])) mw ^= 1u << k;
          if(!node_ok(x, layer + 1, mw)) continue;
          const long long t = id(x, layer + 1, mw);
          const double dt = du + Dc.din[u] + Dc.din[x];
          Label& Lt = lab[t];
          if(dt < Lt.d) { Lt.d = dt; Lt.pred = -2 - s; Lt.arc = -1; Lt.mid = -1; q.emplace(dt + heur(layer + 1, x), t); }
        }
      }
      if(disk && layer == 2 && u != u1 && disk->exit_index[u] >= 0) {
        // End at the last entry into D: the boundary arc's bits close the walk.
        unsigned arcbits = 0;
        for(int k = 0; k < nb; ++k) if(on_arc(disk->exit_index[u1], disk->exit_index[u], disk->cut_pos[bits[k]])) arcbits |= 1u << k;
        const double tot = du + disk->din[u];
        if((static_cast<unsigned>(m) ^ arcbits) == 0 && tot < found) { found = tot; found_state = s; found_arc = -1; }
      }
      P.arcs(u, [&](int v, int arc) {
        const double len = SMT::internal::layout::vdist(P.pos[u], P.pos[v]) + nodep(v) + arcp(arc);
        const unsigned mv = static_cast<unsigned>(m) ^ sub(mask[arc]);
        if(!chord_ok(arc, u, v, layer, static_cast<unsigned>(m))) return;
        if(v < P.n0 && P.lm_of[v] >= 0) {
          // A landmark: the goal of this layer only.
          if(layer == 2 && v == a && !disk) {
            unsigned corner = 0;
            const Key ki = arc_key(P, R, a, u, arc);
            for(int k = 0; k < nb; ++k) if(in_sector(ko, ki, cut_keys[bits[k]])) corner |= 1u << k;
            if(arc != fa.second && (mv ^ corner) == 0 && du + len < found) { found = du + len; found_state = s; found_arc = arc; }
            return;
          }
          if(((layer == 0 && v == abc[1] && !disk_b) || (layer == 1 && v == abc[2] && !disk_c))) {
            // Corner at v: the next arc out of v is chosen here, so that the corner's left
            // sector (from the out arc ccw to the in arc) is known; the same arc back is no corner.
            const int corner_of = layer + 1, kb = end_cut[corner_of];
            Ring Rv;
            { int hh = P.T.vertex_out[v], h0 = hh; do { Rv.he.push_back(hh); hh = P.T.ccw(hh); } while(hh != h0); }
            const Key ki = arc_key(P, Rv, v, u, arc);
            P.arcs(v, [&](int w2, int arc2) {
              if(arc2 == arc) return;
              unsigned mw = mv ^ sub(mask[arc2]);
              if(kb >= 0) {
                const Key ko2 = arc_key(P, Rv, v, w2, arc2);
                for(int k = 0; k < nb; ++k) if(bits[k] == kb && in_sector(ko2, ki, end_key[corner_of])) mw ^= 1u << k;
              }
              const int nl2 = layer + 1;
              if(!node_ok(w2, nl2, mw) || !chord_ok(arc2, v, w2, nl2, mw)) return;
              const double len2 = SMT::internal::layout::vdist(P.pos[v], P.pos[w2]) + nodep(w2) + arcp(arc2);
              if(w2 < P.n0 && P.lm_of[w2] >= 0) {
                if(nl2 == 1 && w2 == abc[2]) return;  // b -> c along one edge: not handled (rare)
                if(!(nl2 == 2 && w2 == a)) return;
                return;  // c -> a along one edge: not handled (rare)
              }
              const long long t = id(w2, nl2, mw);
              const double dt = du + len + len2;
              Label& Lt = lab[t];
              if(dt < Lt.d) { Lt.d = dt; Lt.pred = -2 - s; Lt.arc = arc2; Lt.mid = arc; q.emplace(dt + heur(nl2, w2), t); }
            });
          }
          return;
        }
        if(!node_ok(v, layer, mv)) return;
        const long long t = id(v, layer, mv);
        Label& Lt = lab[t];
        if(du + len < Lt.d) { Lt.d = du + len; Lt.pred = s; Lt.arc = arc; q.emplace(du + len + heur(layer, v), t); }
      });
    }
    if(found < best.cost) {
      best.cost = found;
      best.nodes.clear();
      best.arcs.clear();
      if(!disk) { best.nodes.assign(1, a); best.arcs.assign(1, found_arc); }
      for(long long s = found_state; s >= 0;) {
        best.nodes.push_back(static_cast<int>(s / S / 3));
        const Label& Ls = lab[s];
        best.arcs.push_back(Ls.arc);
        long long p = Ls.pred;
        if(p <= -2 && Ls.arc < 0) { p = -2 - p; best.nodes.push_back(-1); }  // across a corner's disk
        else if(p <= -2) {  // through a corner landmark
          p = -2 - p;
          const int u = static_cast<int>(s / S / 3);
          int corner = -1;
          P.arcs(u, [&](int v, int arc) { if(arc == Ls.arc && v < P.n0 && P.lm_of[v] >= 0) corner = v; });
          best.nodes.push_back(corner);
          best.arcs.push_back(Ls.mid);
        }
        s = p;
      }
      if(!disk) best.nodes.push_back(a);
      std::reverse(best.nodes.begin(), best.nodes.end());
      std::reverse(best.arcs.begin(), best.arcs.end());
      // nodes[0] = a, nodes[k] -> nodes[k+1] by arcs[k]; layer switch nodes b, c appear twice.
      std::vector<int> n2;
      for(std::size_t k = 0; k < best.nodes.size(); ++k)
        if(n2.empty() || n2.back() != best.nodes[k]) n2.push_back(best.nodes[k]);
      best.nodes = n2;
    }
  }
  return best;
}

// Parity of the walk's crossings with every cut (bit per cut), corner at a cut on the left.
unsigned walk_parity(const Probe& P, const std::vector<int>& nodes, const std::vector<unsigned>& mask, const std::vector<Key>& cut_keys,
                     const std::vector<int>& end_vertex, const std::vector<Key>& end_keys) {
  unsigned m = 0;
  std::vector<int> arcs;
  for(std::size_t k = 0; k + 1 < nodes.size(); ++k) {
    int found = -1;
    P.arcs(nodes[k], [&](int v, int arc) { if(v == nodes[k + 1] && found < 0) found = arc; });
    if(found < 0) { std::cerr << "walk not in G_0\n"; return ~0u; }
    arcs.push_back(found);
    m ^= mask[found];
  }
  const int a = nodes[0];
  Ring R;
  { int h = P.T.vertex_out[a], h0 = h; do { R.he.push_back(h); h = P.T.ccw(h); } while(h != h0); }
  const Key ko = arc_key(P, R, a, nodes[1], arcs.front());
  const Key ki = arc_key(P, R, a, nodes[nodes.size() - 2], arcs.back());
  for(std::size_t k = 0; k < cut_keys.size(); ++k) if(in_sector(ko, ki, cut_keys[k])) m ^= 1u << k;
  // Corners at the cuts' other ends on the walk (b, c).
  for(std::size_t j = 1; j + 1 < nodes.size(); ++j)
    for(std::size_t k = 0; k < end_keys.size(); ++k)
      if(end_vertex[k] == nodes[j]) {
        Ring Rv;
        { int h = P.T.vertex_out[nodes[j]], h0 = h; do { Rv.he.push_back(h); h = P.T.ccw(h); } while(h != h0); }
        const Key o2 = arc_key(P, Rv, nodes[j], nodes[j + 1], arcs[j]);
        const Key i2 = arc_key(P, Rv, nodes[j], nodes[j - 1], arcs[j - 1]);
        if(in_sector(o2, i2, end_keys[k])) m ^= 1u << k;
      }
  return m;
}

} // namespace

// Parity of a disk-variant walk W (first exit ... last entry), corners at b, c as in walk_parity.
unsigned walk_parity_disk(const Probe& P, const std::vector<int>& W, const std::vector<unsigned>& mask, const std::vector<int>& end_vertex,
                          const std::vector<Key>& end_keys, const Disk& D, const Disk* Db = nullptr, const Disk* Dcc = nullptr, int kb = -1, int kcc = -1) {
  if(W.size() < 2 || D.exit_index[W.front()] < 0 || D.exit_index[W.back()] < 0 || W.front() == W.back()) return ~0u;
  unsigned m = 0;
  std::vector<int> arcs;
  for(std::size_t k = 0; k + 1 < W.size(); ++k) {
    if(W[k] < 0 || W[k + 1] < 0) { arcs.push_back(-1); continue; }  // across a corner's disk (-1 separates)
    int found = -1;
    P.arcs(W[k], [&](int v, int arc) { if(v == W[k + 1] && found < 0) found = arc; });
    if(found < 0) return ~0u;
    arcs.push_back(found);
    m ^= mask[found];
  }
  for(std::size_t k = 0; k < D.cut_pos.size(); ++k) if(on_arc(D.exit_index[W.front()], D.exit_index[W.back()], D.cut_pos[k])) m ^= 1u << k;
  std::vector<std::pair<const Disk*, int>> seps;
  if(Db) seps.push_back({Db, kb});
  if(Dcc) seps.push_back({Dcc, kcc});
  std::size_t corner = 0;
  for(std::size_t j = 1; j + 1 < W.size(); ++j)
    if(W[j] < 0) {
      if(corner >= seps.size()) return ~0u;
      const Disk* Dc = seps[corner].first;
      const int kc2 = seps[corner].second;
      ++corner;
      if(!Dc || Dc->exit_index[W[j - 1]] < 0 || Dc->exit_index[W[j + 1]] < 0 || W[j - 1] == W[j + 1]) return ~0u;
      if(on_arc(Dc->exit_index[W[j + 1]], Dc->exit_index[W[j - 1]], Dc->cut_pos[kc2])) m ^= 1u << kc2;
    }
  for(std::size_t j = 1; j + 1 < W.size(); ++j)
    for(std::size_t k = 0; k < end_keys.size(); ++k)
      if(end_vertex[k] == W[j] && arcs[j] >= 0 && arcs[j - 1] >= 0) {
        Ring Rv;
        { int h = P.T.vertex_out[W[j]], h0 = h; do { Rv.he.push_back(h); h = P.T.ccw(h); } while(h != h0); }
        if(in_sector(arc_key(P, Rv, W[j], W[j + 1], arcs[j]), arc_key(P, Rv, W[j], W[j - 1], arcs[j - 1]), end_keys[k])) m ^= 1u << k;
      }
  return m;
}

// The part of a closed walk a ... a from its first exit of D to its last entry.
// With disks at b and c too, the arms inside them are replaced by a separator -1 (last entry,
// -1, first exit).
std::vector<int> cut_corner(const std::vector<int>& W, int corner, const Disk& Dc) {
  std::size_t at = 0;
  while(at < W.size() && W[at] != corner) ++at;
  if(at == W.size()) return std::vector<int>();
  std::size_t i = at, j = at;
  while(i > 0 && (W[i] < 0 || Dc.exit_index[W[i]] < 0 || i == at)) --i;
  while(j + 1 < W.size() && (W[j] < 0 || Dc.exit_index[W[j]] < 0 || j == at)) ++j;
  std::vector<int> out(W.begin(), W.begin() + i + 1);
  out.push_back(-1);
  out.insert(out.end(), W.begin() + j, W.end());
  return out;
}

std::vector<int> disk_part(const std::vector<int>& cyc, const Disk& D) {
  std::size_t i = 1, j = cyc.size() - 2;
  while(i < cyc.size() && (cyc[i] < 0 || D.exit_index[cyc[i]] < 0)) ++i;
  while(j > 0 && (cyc[j] < 0 || D.exit_index[cyc[j]] < 0)) --j;
  if(i >= j) return std::vector<int>();
  return std::vector<int>(cyc.begin() + i, cyc.begin() + j + 1);
}


// The disk of `rings` rings (or fewer) around v, with `ring_disk`'s validity; false if none.
bool build_disk(const Probe& P, int v, int rings, Disk& D, int& used) {
  std::vector<int> exits;
  std::vector<char> inside;
  int r = rings;
  while(r >= 2 && !SMT::internal::layout::ring_disk(P.T, v, r, P.lm_of, exits, inside)) --r;
  used = r;
  if(r < 2) return false;
  D.exits = exits;
  D.inside = inside;
  D.exit_index.assign(P.N, -1);
  for(std::size_t j = 0; j < exits.size(); ++j) D.exit_index[exits[j]] = static_cast<int>(j);
  D.din = SMT::internal::layout::disk_distances(P.T, v, inside);
  D.cut_pos.clear();
  return true;
}
bool disks_meet(const Disk& x, const Disk& y) {
  for(std::size_t f = 0; f < x.inside.size(); ++f) if(x.inside[f] && y.inside[f]) return true;
  for(int e : x.exits) if(y.exit_index[e] >= 0) return true;
  return false;
}

// ---- Session 8: simple face walks by prices (manual: "Session 8: simple face walks") ----
// A layout face's true walk (its three paths) uses every node of G_0 (original vertex, midpoint
// of an original edge; landmarks aside) and every original triangle at most once (node and face
// capacities of Path_model::original_midpoints), and the faces together use each node at most
// twice (every path lies on two faces). Prices on these capacities give lower bounds:
//   L(lambda, mu) = (1/2) sum_F [min_W (len W + (lambda + mu_F).use_W + mu_F^tri.use_W) - sum mu_F]
//                   - sum_n lambda_n.

// One layout face's relaxation data (corners a, b, c variant of session 7).
struct Face_setup {
  std::array<int, 3> abc;
  std::array<int, 3> ledges;  // the face's layout edges
  bool adj = false;           // two landmarks adjacent in the target: walks miss the single edge
  std::vector<unsigned> mask;
  std::vector<Key> keys, end_keys;
  std::vector<int> end_vertex;
  std::array<int, 3> end_cut;
  std::array<Key, 3> end_key;
  std::vector<int> bits;  // cuts of the cover (grown, kept between evaluations)
  std::vector<int> cyc;   // the incumbent's walk in G_0 (a ... a), if mapped
  bool mapped = false;
  // Disks at a, b, c (session 7's best variant; b's or c's may be missing): walks from a's first
  // exit to its last entry, the arms inside the disks replaced by disk distances (not priced).
  bool has_disk = false;
  Disk D3[3];
  bool hb = false, hc = false;  // disks at b, c (pointers into D3 on use: faces are copied)
  const Disk* pb() const { return hb ? &D3[1] : nullptr; }
  const Disk* pc() const { return hc ? &D3[2] : nullptr; }
  std::vector<unsigned> mask3;
  std::vector<Key> end3;
  std::vector<int> bits3;
  std::vector<int> W3;  // the incumbent's walk, its parts in the disks cut out
};

// Priced elements: node x in [0, N), triangle t as N + t.
struct Walk_use {
  double len = 0;
  std::vector<int> elems;  // with multiplicity
  bool ok = true;          // every step an arc of G_0
};
Walk_use walk_use(const Probe& P, const std::vector<int>& nodes) {
  Walk_use u;
  // The elements whose prices the walk search charges: the triangle of every chord and every
  // node entered by an arc (not the first node, not the first exit after a disk, -1).
  for(std::size_t k = 0; k + 1 < nodes.size(); ++k) {
    if(nodes[k] < 0 || nodes[k + 1] < 0) continue;
    int found = -1;
    P.arcs(nodes[k], [&](int v, int arc) { if(v == nodes[k + 1] && found < 0) found = arc; });
    if(found < 0) { u.ok = false; continue; }
    u.len += SMT::internal::layout::vdist(P.pos[nodes[k]], P.pos[nodes[k + 1]]);
    if(found >= P.e0) u.elems.push_back(P.N + (found - P.e0) / 6);
    const int v = nodes[k + 1];
    if(!(v < P.n0 && P.lm_of[v] >= 0)) u.elems.push_back(v);
  }
  std::sort(u.elems.begin(), u.elems.end());
  return u;
}
bool simple_use(const Walk_use& u) { return std::adjacent_find(u.elems.begin(), u.elems.end()) == u.elems.end(); }

// The relaxed walk of face F at the given prices (dense, nodes then triangles), its cover grown
// by the cuts it violates (cap on the cuts as in session 7).
Walk priced_walk(const Probe& P, Face_setup& F, const std::vector<std::vector<double>>& dist_from, const std::vector<double>& price, int cap,
                 int& left) {
  Walk x = face_walk(P, F.abc, F.mask, F.bits, F.keys, dist_from, F.end_cut, F.end_key, nullptr, nullptr, nullptr, price.data(), price.data() + P.N);
  unsigned pr = walk_parity(P, x.nodes, F.mask, F.keys, F.end_vertex, F.end_keys);
  for(int it = 0; it < 12 && pr && static_cast<int>(F.bits.size()) < cap; ++it) {
    for(int k = 0; k < static_cast<int>(F.keys.size()) && static_cast<int>(F.bits.size()) < cap; ++k)
      if((pr >> k & 1u) && std::find(F.bits.begin(), F.bits.end(), k) == F.bits.end()) F.bits.push_back(k);
    x = face_walk(P, F.abc, F.mask, F.bits, F.keys, dist_from, F.end_cut, F.end_key, nullptr, nullptr, nullptr, price.data(), price.data() + P.N);
    pr = walk_parity(P, x.nodes, F.mask, F.keys, F.end_vertex, F.end_keys);
  }
  left = __builtin_popcount(pr);
  return x;
}

double g_theta0 = 1.0;  // --theta0: first Polyak factor of the session 8 ascents
bool g_trace = false;  // --trace 1: every evaluation's L
std::string g_variants;  // --variants: the digits of the session 8 variants to run (0: plain; empty: all)
double g_target_gap = 0.02;  // --target-gap: Polyak target relative to the best bound (0: the incumbent)

// The disk variant's walk at the given prices (arcs outside the disks priced), cover grown.
Walk priced_walk_disk(const Probe& P, Face_setup& F, const std::vector<std::vector<double>>& dist_from, const std::vector<double>& price, int cap,
                      int& left) {
  const std::array<Key, 3> ek3 = {{Key{}, F.end3[F.end_cut[1]], F.end3[F.end_cut[2]]}};
  auto walk = [&] {
    return face_walk(P, F.abc, F.mask3, F.bits3, F.keys, dist_from, F.end_cut, ek3, &F.D3[0], F.pb(), F.pc(), price.data(), price.data() + P.N);
  };
  auto parity = [&](const Walk& x) { return walk_parity_disk(P, x.nodes, F.mask3, F.end_vertex, F.end3, F.D3[0], F.pb(), F.pc(), F.end_cut[1], F.end_cut[2]); };
  Walk x = walk();
  unsigned pr = parity(x);
  for(int it = 0; it < 12 && pr && x.cost < std::numeric_limits<double>::infinity() && static_cast<int>(F.bits3.size()) < cap; ++it) {
    for(int k = 0; k < static_cast<int>(F.keys.size()) && static_cast<int>(F.bits3.size()) < cap; ++k)
      if((pr >> k & 1u) && std::find(F.bits3.begin(), F.bits3.end(), k) == F.bits3.end()) F.bits3.push_back(k);
    x = walk();
    pr = parity(x);
  }
  left = __builtin_popcount(pr);
  return x;
}

struct Variant_result {
  double best = -std::numeric_limits<double>::infinity(), first = 0, root_lag_first = 0;
  int evaluations = 0, nonsimple = 0, left = 0, dominated_violations = 0;
  double cpu = 0;
  // Soundness checks against the incumbent's faces (summed over evaluations).
  int inc_faces = 0, inc_nonsimple = 0, inc_parity = 0, inc_rev_caught = 0, inc_over2 = 0, face_above = 0, wrong_face_above = 0;
  int global_above = 0, wrong_global_above = 0;
};

// Ascent of L over the global node prices (`global`) and/or the per-walk prices (`per_walk`),
// from `start` (root Lagrangian prices or none); projected subgradient with the library's
// step control (Polyak steps toward the incumbent `ub`).
Variant_result run_priced(const Probe& P, const SMT::Layout_embedding& M0, std::vector<Face_setup>& faces,
                          const std::vector<std::vector<double>>& dist_from, const SMT::Node_prices& start, bool global, bool per_walk,
                          int iterations, int cap, double ub, double inc_cost, bool disks = false, double adversarial = 0) {
  namespace IL = SMT::internal::layout;
  const int N = P.N, NT = P.T.number_of_faces(), W = N + NT, nf = static_cast<int>(faces.size());
  const int ne = M0.number_of_layout_edges();
  Variant_result R;
  const std::clock_t c0 = std::clock();
  // One dense vector: lambda on [0, N), mu_F on [N + F W, N + (F + 1) W).
  std::vector<double> price(N + static_cast<std::size_t>(nf) * W, 0.0);
  std::vector<char> in_support(price.size(), 0);
  std::vector<int> support;
  auto add_support = [&](int k) { if(!in_support[k]) { in_support[k] = 1; support.push_back(k); } };
  for(const auto& p : start) { price[p.first] = p.second; add_support(p.first); }
  std::vector<std::vector<int>> face_support(nf);  // per face: its elements in the support
  if(adversarial > 0) {
    // Check of the checks: the per-walk price `adversarial` (above any walk's length) on every
    // element of the incumbent's walk of each face. The sound values stay below the incumbent's
    // faces; without the subtracted sums a walk pays for every element it shares with the
    // incumbent's, or avoids them all, which the checks must see.
    for(int fi = 0; fi < nf; ++fi) {
      if(!faces[fi].mapped || faces[fi].adj) continue;
      for(int k : walk_use(P, faces[fi].cyc).elems) {
        const int key = N + fi * W + k;
        if(!in_support[key]) { price[key] = adversarial; add_support(key); face_support[fi].push_back(k); }
      }
    }
  }
  IL::Subgradient_step_control control(g_theta0);
  std::vector<std::pair<int, double>> g, best_g, best_prices;
  SMT::Embedding_path_search search(SMT::Path_model::original_midpoints);
  std::vector<double> lambda(N), fp(W);
  std::vector<double> sum_use(N);
  for(int it = 0; it < iterations; ++it) {
    std::copy(price.begin(), price.begin() + N, lambda.begin());
    // The root Lagrangian at the same node prices (library searches): LB(lambda), and the
    // adjacent faces' terms sum_{e in F} d^lambda(e).
    std::vector<double> d(ne);
    std::vector<std::vector<int>> dn(ne);
    search.set_node_penalties(&lambda);
    double lag = 0;
    for(int e = 0; e < ne; ++e) {
      const SMT::Traced_path tp = search.find_graph_path(M0, e);
      d[e] = tp.cost;
      lag += tp.cost;
      for(std::size_t k = 1; k + 1 < tp.nodes.size(); ++k) dn[e].push_back(IL::lagrangian_node_key(tp.nodes[k], P.n0));
    }
    search.set_node_penalties(nullptr);
    double sum_lambda = 0;
    for(int x = 0; x < N; ++x) if(lambda[x] > 0 && IL::lagrangian_node_free(M0, x, P.n0)) sum_lambda += lambda[x];
    lag -= sum_lambda;
    std::fill(sum_use.begin(), sum_use.end(), 0.0);
    double total = 0;
    int nonsimple = 0, left_total = 0, inc_nodes_over = 0;
    std::vector<double> inc_sum(N, 0.0);
    g.clear();
    for(int fi = 0; fi < nf; ++fi) {
      Face_setup& F = faces[fi];
      const double dF = d[F.ledges[0]] + d[F.ledges[1]] + d[F.ledges[2]];
      double* mu = price.data() + N + static_cast<std::size_t>(fi) * W;
      if(F.adj) {
        // Valid term (shortest paths of the face's edges); its uses are those paths' nodes.
        total += dF;
        for(int k = 0; k < 3; ++k) for(int x : dn[F.ledges[k]]) sum_use[x] += 1;
        continue;
      }
      for(int x = 0; x < N; ++x) fp[x] = lambda[x];
      for(int t = 0; t < NT; ++t) fp[N + t] = 0;
      double sum_mu = 0;
      for(int k : face_support[fi]) { fp[k] += mu[k]; sum_mu += mu[k]; }
      int left = 0;
      // With disks: the better of the two relaxed walks at the same prices (both are bounds of the
      // true walk's priced value; the disk walk alone charges no price inside the disks).
      Walk w = priced_walk(P, F, dist_from, fp, cap, left);
      bool use_disk = false;
      if(disks && F.has_disk) {
        int left_d = 0;
        Walk wd = priced_walk_disk(P, F, dist_from, fp, cap, left_d);
        if(wd.cost > w.cost) { w = std::move(wd); left = left_d; use_disk = true; }
      }
      left_total += left > 0;
      const double TF = w.cost - sum_mu;
      total += TF;
      if(!use_disk && TF < dF - 1e-9 && face_support[fi].empty()) ++R.dominated_violations;
      const Walk_use u = walk_use(P, w.nodes);
      if(!simple_use(u)) ++nonsimple;
      for(int k : u.elems) if(k < N) sum_use[k] += 1;
      if(per_walk) {
        // Lazy support: elements the walk reuses; g = (1/2)(use - 1) on the support.
        for(std::size_t j = 0; j + 1 < u.elems.size(); ++j)
          if(u.elems[j] == u.elems[j + 1] && !in_support[N + static_cast<std::size_t>(fi) * W + u.elems[j]]) {
            add_support(N + fi * W + u.elems[j]);
            face_support[fi].push_back(u.elems[j]);
          }
        for(int k : face_support[fi]) {
          const int use = static_cast<int>(std::upper_bound(u.elems.begin(), u.elems.end(), k) - std::lower_bound(u.elems.begin(), u.elems.end(), k));
          const double gk = 0.5 * (use - 1);
          if(gk > 0 || (gk < 0 && mu[k] > 0)) g.push_back({N + fi * W + k, gk});
        }
      }
      // Soundness: the incumbent's walk of F at the same prices.
      if(F.mapped) {
        const Walk_use iu = walk_use(P, F.cyc);
        if(!iu.ok) continue;
        ++R.inc_faces;
        if(!simple_use(iu)) ++R.inc_nonsimple;
        const unsigned other = (1u << (F.keys.size() - 2)) - 1;
        if(use_disk) {
          std::vector<int> cr(F.cyc.rbegin(), F.cyc.rend());
          std::vector<int> Wr = disk_part(cr, F.D3[0]);
          if(F.pb()) Wr = cut_corner(Wr, F.abc[1], *F.pb());
          if(F.pc()) Wr = cut_corner(Wr, F.abc[2], *F.pc());
          if(walk_parity_disk(P, F.W3, F.mask3, F.end_vertex, F.end3, F.D3[0], F.pb(), F.pc(), F.end_cut[1], F.end_cut[2])) ++R.inc_parity;
          // Reversed, c comes first: its disk is the first separator.
          if(walk_parity_disk(P, Wr, F.mask3, F.end_vertex, F.end3, F.D3[0], F.pc(), F.pb(), F.end_cut[2], F.end_cut[1]) & other) ++R.inc_rev_caught;
        } else {
          if(walk_parity(P, F.cyc, F.mask, F.keys, F.end_vertex, F.end_keys)) ++R.inc_parity;
          std::vector<int> rev(F.cyc.rbegin(), F.cyc.rend());
          if(walk_parity(P, rev, F.mask, F.keys, F.end_vertex, F.end_keys) & other) ++R.inc_rev_caught;
        }
        double lam_use = 0;
        for(int k : iu.elems) if(k < N) { lam_use += lambda[k]; inc_sum[k] += 1; }
        // Sound claim T_F <= len + lambda.use (the mu terms are <= 0 on a simple walk); the wrong
        // variant drops the subtracted sum of mu_F.
        if(TF > iu.len + lam_use + 1e-9) ++R.face_above;
        if(TF + sum_mu > iu.len + lam_use + 1e-9) ++R.wrong_face_above;
      }
    }
    for(int x = 0; x < N; ++x) if(inc_sum[x] > 2) ++inc_nodes_over;
    R.inc_over2 += inc_nodes_over;
    const double L = 0.5 * total - sum_lambda;
    // Every completion costs at least L (the incumbent is one with --sound-incumbent 1); the wrong
    // variant drops the subtracted sum of lambda.
    if(L > inc_cost + 1e-9) ++R.global_above;
    if(0.5 * total > inc_cost + 1e-9) ++R.wrong_global_above;
    if(global) {
      for(int x = 0; x < N; ++x) if(sum_use[x] > 0) add_support(x);
      for(int k : support) {
        if(k >= N) continue;
        const double gk = 0.5 * sum_use[k] - 1;
        if(gk > 0 || (gk < 0 && price[k] > 0)) g.push_back({k, gk});
      }
    }
    ++R.evaluations;
    if(g_trace) std::cout << "    evaluation " << it << " L " << std::setprecision(7) << L << " root Lagrangian " << lag << " non-simple " << nonsimple << " |g| entries " << g.size() << " theta " << control.theta() << "\n";
    if(it == 0) { R.first = L; R.root_lag_first = lag; }
    if(L > R.best) { R.nonsimple = nonsimple; R.left = left_total; }
    if(!global && !per_walk) { R.best = L; break; }
    // Polyak target: g_target_gap above the best bound so far (the incumbent, often 15-30% above,
    // makes the steps overshoot), capped by the incumbent.
    const double best_so_far = std::max(R.best, L);
    const double target = g_target_gap > 0 ? std::min(ub, best_so_far + g_target_gap * std::abs(best_so_far)) : ub;
    const auto step = control.step(L, target, std::numeric_limits<double>::infinity(), support, price, R.best, best_prices, g, best_g);
    if(step != IL::Subgradient_step_control::stepped) break;
  }
  R.cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  return R;
}

// Session 7's disks at a, b, c for face F (pairwise disjoint; b's or c's dropped when too close),
// its cuts routed through them, and the incumbent's walk with the arms cut out.
void build_face_disks(const Probe& P, const HM& T, Face_setup& F, const std::vector<Cut>& cuts, int kb, int kc) {
  int r[3] = {30, 30, 30}, used[3];
  bool has[3] = {true, true, true};
  for(int i = 0; i < 3; ++i) { has[i] = build_disk(P, F.abc[i], r[i], F.D3[i], used[i]); r[i] = used[i]; }
  if(!has[0]) return;
  bool separate = false;
  for(int guard = 0; guard < 400; ++guard) {
    int bad_i = -1, bad_j = -1;
    for(int i = 0; i < 3 && bad_i < 0; ++i)
      for(int j = i + 1; j < 3; ++j)
        if(has[i] && has[j] && disks_meet(F.D3[i], F.D3[j])) { bad_i = r[i] >= r[j] ? i : j; bad_j = i + j - bad_i; break; }
    if(bad_i < 0) { separate = true; break; }
    if(r[bad_i] - 1 >= 2 && build_disk(P, F.abc[bad_i], r[bad_i] - 1, F.D3[bad_i], used[bad_i])) { r[bad_i] = used[bad_i]; continue; }
    const int drop = bad_i != 0 ? bad_i : bad_j;
    build_disk(P, F.abc[bad_i], r[bad_i], F.D3[bad_i], used[bad_i]);
    has[drop] = false;
  }
  if(!separate) return;
  std::vector<char> forb(T.number_of_faces(), 0);
  for(int f = 0; f < T.number_of_faces(); ++f) forb[f] = (has[1] && F.D3[1].inside[f]) || (has[2] && F.D3[2].inside[f]);
  const int ncuts = static_cast<int>(cuts.size());
  F.D3[1].cut_pos.assign(ncuts, -1);
  F.D3[2].cut_pos.assign(ncuts, -1);
  std::vector<Cut> c3;
  for(int k = 0; k < ncuts; ++k) {
    const Disk* Dz = k == kb && has[1] ? &F.D3[1] : (k == kc && has[2] ? &F.D3[2] : nullptr);
    int pa = -1, pz = -1;
    c3.push_back(route_cut_disks(P, F.D3[0], F.abc[0], cuts[k].z, Dz, forb, pa, pz));
    if(pa < 0) return;
    F.D3[0].cut_pos.push_back(pa);
    if(k == kb) F.D3[1].cut_pos[k] = pz;
    if(k == kc) F.D3[2].cut_pos[k] = pz;
  }
  F.mask3.assign(P.e0 + 6 * T.number_of_faces(), 0u);
  for(int k = 0; k < ncuts; ++k) {
    add_cut(P, c3[k], k, F.mask3);
    Ring Rz;
    { int hh = T.vertex_out[c3[k].z], h0 = hh; do { Rz.he.push_back(hh); hh = T.ccw(hh); } while(hh != h0); }
    F.end3.push_back(cut_key(P, Rz, c3[k], true));
  }
  F.hb = has[1];
  F.hc = has[2];
  F.has_disk = true;
  if(F.mapped) {
    F.W3 = disk_part(F.cyc, F.D3[0]);
    if(F.pb()) F.W3 = cut_corner(F.W3, F.abc[1], *F.pb());
    if(F.pc()) F.W3 = cut_corner(F.W3, F.abc[2], *F.pc());
  }
}

// The setup of layout face f (session 7's corners a, b, c variant; with_disks: also its disks at
// a, b, c), its corner number `rotation` taking the place of a (session 7's --rotations).
template <class G0>
Face_setup make_face(const Probe& P, const SMT::Layout_embedding& M0, const HM& T, const HM& L, const SMT::Branch_and_bound_result& r,
                     const G0& g0_node, int f, int rotation, bool with_disks) {
  const SMT::Layout_embedding& E = r.embedding;
  int h = L.face_he[f];
  for(int k = 0; k < rotation; ++k) h = L.next[h];
  const int lab[3] = {L.from(h), L.to[h], L.to[L.next[h]]};
  Face_setup F;
  F.abc = {{M0.landmark(lab[0]), M0.landmark(lab[1]), M0.landmark(lab[2])}};
  std::vector<Cut> cuts;
  for(int l = 0; l < M0.number_of_layout_vertices(); ++l)
    if(l != lab[0] && l != lab[1] && l != lab[2]) cuts.push_back(route_cut(P, F.abc[0], M0.landmark(l)));
  const int n_other = static_cast<int>(cuts.size()), kb = n_other, kc = n_other + 1;
  cuts.push_back(route_cut(P, F.abc[0], F.abc[1]));
  cuts.push_back(route_cut(P, F.abc[0], F.abc[2]));
  F.mask.assign(P.e0 + 6 * T.number_of_faces(), 0u);
  Ring R;
  { int hh = T.vertex_out[F.abc[0]], h0 = hh; do { R.he.push_back(hh); hh = T.ccw(hh); } while(hh != h0); }
  for(std::size_t k = 0; k < cuts.size(); ++k) {
    add_cut(P, cuts[k], static_cast<int>(k), F.mask);
    F.keys.push_back(cut_key(P, R, cuts[k]));
    F.end_vertex.push_back(static_cast<int>(k) >= n_other ? cuts[k].z : -1);
    Ring Rz;
    { int hh = T.vertex_out[cuts[k].z], h0 = hh; do { Rz.he.push_back(hh); hh = T.ccw(hh); } while(hh != h0); }
    F.end_keys.push_back(cut_key(P, Rz, cuts[k], true));
  }
  F.end_cut = {{-1, kb, kc}};
  F.end_key = {{Key{}, F.end_keys[kb], F.end_keys[kc]}};
  F.bits = F.bits3 = {kb, kc};
  F.adj = T.find_halfedge(F.abc[0], F.abc[1]) >= 0 || T.find_halfedge(F.abc[1], F.abc[2]) >= 0 || T.find_halfedge(F.abc[2], F.abc[0]) >= 0;
  F.mapped = r.found;
  for(int k = 0, lh = h; k < 3; ++k, lh = L.next[lh]) {
    const int e = lh >> 1;
    F.ledges[k] = e;
    std::vector<int> p = E.path(e);
    if(lh & 1) std::reverse(p.begin(), p.end());
    for(std::size_t j = (k == 0 ? 0 : 1); j < p.size() && F.mapped; ++j) {
      const int g = g0_node(p[j]);
      if(g < 0) F.mapped = false;
      F.cyc.push_back(g);
    }
  }
  if(with_disks && !F.adj) build_face_disks(P, T, F, cuts, kb, kc);
  return F;
}

// The face setups (session 7's corners a, b, c variant), the incumbent's walks, and the four
// measurements of session 8, printed as one line per variant.
template <class G0>
void run_prices(const Probe& P, const SMT::Layout_embedding& M0, const HM& T, const HM& L, const SMT::Branch_and_bound_result& r, double floor,
                const std::vector<std::vector<double>>& dist_from, const G0& g0_node, const std::string& name, int iterations, int cap,
                int lag_iterations, bool with_disks) {
  std::vector<Face_setup> faces;
  for(int f = 0; f < L.number_of_faces(); ++f) faces.push_back(make_face(P, M0, T, L, r, g0_node, f, 0, with_disks));
  // The root Lagrangian ascent of the library (its prices are reused; its time is the baseline).
  SMT::Embedding_path_search search(SMT::Path_model::original_midpoints);
  const std::clock_t c0 = std::clock();
  const SMT::Lagrangian_node_bound lag = SMT::lagrangian_node_bound(M0, r.found ? r.cost : std::numeric_limits<double>::infinity(), lag_iterations, search);
  const double lag_cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  const double ub = r.found ? r.cost : std::numeric_limits<double>::infinity();
  // The root floor of the search includes the combined ascent (session 7).
  floor = std::max(floor, r.root_rotation_ascent_bound);
  std::cout << std::setprecision(7) << name << ": root floor " << floor << " [search lb " << r.lower_bound << ", root bounds wall "
            << r.lagrangian_time_s + r.crossing_time_s << " s] (candidates " << r.root_candidate_bound << ", lag " << r.root_lagrangian_bound
            << ", rot " << r.root_rotation_bound << ", crossing " << r.root_crossing_bound << "), incumbent " << r.cost << " (found " << r.found
            << "), this run's root Lagrangian " << lag.bound << " (" << lag.evaluations << " evaluations, cpu " << lag_cpu << " s, "
            << lag.prices.size() << " priced nodes), cuts cap " << cap << ", iterations " << iterations << "\n" << std::flush;
  struct V { const char* label; bool start_root, global, per_walk; int its; };
  const V variants[] = {{"plain (no prices)", false, false, false, 1},
                        {"1a root prices", true, false, false, 1},
                        {"1b global ascent", true, true, false, iterations},
                        {"2 per-walk ascent", false, false, true, iterations},
                        {"3 both", true, true, true, iterations},
                        {"4 disks, no prices", false, false, false, 1},
                        {"5 disks, both", true, true, true, iterations},
                        {"6 check of the checks: prices on the incumbent's walks", false, false, true, 1}};
  for(const V& v : variants) {
    const bool disk_variant = v.label[0] == '4' || v.label[0] == '5';
    if(disk_variant && !with_disks) continue;
    if(!g_variants.empty() && g_variants.find(v.label[0] == 'p' ? '0' : v.label[0]) == std::string::npos) continue;
    // Every variant starts from the cuts to b and c only (independent, deterministic runs).
    for(Face_setup& F : faces) F.bits = F.bits3 = {static_cast<int>(F.keys.size()) - 2, static_cast<int>(F.keys.size()) - 1};
    const bool adversarial = v.label[0] == '6';
    if(adversarial && !r.found) continue;
    const Variant_result x = run_priced(P, M0, faces, dist_from, v.start_root ? lag.prices : SMT::Node_prices(), v.global, v.per_walk, v.its, cap,
                                        ub, ub, disk_variant, adversarial ? 10 * r.cost : 0);
    std::cout << std::setprecision(7) << name << ": " << v.label << " L " << x.best << " (" << std::setprecision(4) << 100 * (x.best / floor - 1)
              << "% over floor) first " << std::setprecision(7) << x.first << " root Lagrangian at the first prices " << x.root_lag_first
              << ", evaluations " << x.evaluations << ", cpu " << x.cpu << " s (" << std::setprecision(3) << x.cpu / lag_cpu << " x root Lagrangian), non-simple walks "
              << x.nonsimple << "/" << faces.size() << ", walks at the cut cap " << x.left << ", walks below the root Lagrangian's face terms " << x.dominated_violations
              << "; checks: incumbent faces " << x.inc_faces << " non-simple " << x.inc_nonsimple << " parity " << x.inc_parity << " reversed caught " << x.inc_rev_caught
              << " nodes over 2 " << x.inc_over2 << " face above incumbent " << x.face_above << " (wrong variant " << x.wrong_face_above << "), L above incumbent "
              << x.global_above << " (wrong variant " << x.wrong_global_above << ")\n" << std::flush;
  }
}

// ---- Session 9: exact shortest simple face walks by branching (manual: "Session 9: exact simple
// face walks") ----
// A true face's walk uses every node of G_0 (landmarks aside) and every original triangle at most
// once (session 8's (N) and (T)). The relaxed walk of a face (corner or disk variant, in its Z_2
// cover) is made simple by branching: if the optimal walk uses an element e twice, at uses u1 and
// u2 of different classes (cover state; for a triangle also the chord), child A forbids e in u1's
// class and child B forbids e in every other class. Every simple walk survives in A or in B (it
// uses e at most once), the current walk in neither. Subproblems are (first step, constraints):
// the face's value is the minimum of the lower bounds of its open subproblems, a lower bound of
// every simple walk of the relaxation at any budget.

bool is_landmark(const Probe& P, int v) { return v >= 0 && v < P.n0 && P.lm_of[v] >= 0; }
int arc_between(const Probe& P, int u, int v) {
  int found = -1;
  P.arcs(u, [&](int w, int arc) { if(w == v && found < 0) found = arc; });
  return found;
}
Ring ring_of(const Probe& P, int v) {
  Ring R;
  int h = P.T.vertex_out[v], h0 = h;
  do { R.he.push_back(h); h = P.T.ccw(h); } while(h != h0);
  return R;
}
std::array<Key, 3> disk_end_keys(const Face_setup& F) { return {{Key{}, F.end3[F.end_cut[1]], F.end3[F.end_cut[2]]}}; }

// The uses of walk W in face F's variant (corner: a ... a; disk: the outer walk, -1 across a
// corner's disk), sheets on all cuts, computed as face_walk computes its cover states. False if W
// is no walk of the variant.
bool lift_walk(const Probe& P, const Face_setup& F, bool disk, const std::vector<int>& W, std::vector<Use_class>& uses) {
  uses.clear();
  if(W.size() < 2) return false;
  const std::vector<unsigned>& mask = disk ? F.mask3 : F.mask;
  const std::array<Key, 3> ek = disk ? disk_end_keys(F) : F.end_key;
  unsigned m = 0;
  int layer = 0;
  if(disk) {
    if(W[0] < 0 || is_landmark(P, W[0])) return false;
    uses.push_back({W[0], -1, -1, 0, 0u});
  }
  for(std::size_t k = 0; k + 1 < W.size(); ++k) {
    const int u = W[k], v = W[k + 1];
    if(u < 0) continue;
    if(v < 0) {
      // Across the next corner's disk: last entry u, first exit W[k + 2] (the cut to that corner
      // enters the disk once, at cut_pos).
      const Disk* Dc = layer == 0 ? F.pb() : (layer == 1 ? F.pc() : nullptr);
      if(!disk || !Dc || k + 2 >= W.size()) return false;
      const int x = W[k + 2], kc2 = F.end_cut[layer + 1];
      if(x < 0 || Dc->exit_index[u] < 0 || Dc->exit_index[x] < 0 || x == u) return false;
      if(on_arc(Dc->exit_index[x], Dc->exit_index[u], Dc->cut_pos[kc2])) m ^= 1u << kc2;
      ++layer;
      uses.push_back({x, -1, -1, layer, m});
      continue;
    }
    const int arc = arc_between(P, u, v);
    if(arc < 0) return false;
    const unsigned m_tail = m;
    const int layer_tail = layer;
    m ^= mask[arc];
    if(is_landmark(P, u) && k > 0) {
      // Leaving corner b or c: next layer, the corner's left sector toggles the cut ending there.
      if(++layer > 2 || W[k - 1] < 0) return false;
      const Ring Rv = ring_of(P, u);
      const int arc_in = arc_between(P, W[k - 1], u);
      if(in_sector(arc_key(P, Rv, u, v, arc), arc_key(P, Rv, u, W[k - 1], arc_in), ek[layer])) m ^= 1u << F.end_cut[layer];
    }
    const int t = arc_element(P, arc);
    if(t >= 0) uses.push_back(is_landmark(P, u) ? Use_class{t, u, v, layer, m} : Use_class{t, u, v, layer_tail, m_tail});
    if(!is_landmark(P, v)) uses.push_back({v, -1, -1, layer, m});
  }
  return true;
}

// The cost face_walk gives walk W (corner: its length; disk: plus the disk distances of its ends
// and jumps).
double relaxed_cost(const Probe& P, const Face_setup& F, bool disk, const std::vector<int>& W) {
  double c = 0;
  int layer = 0;
  for(std::size_t k = 0; k + 1 < W.size(); ++k) {
    if(W[k] < 0) continue;
    if(k > 0 && is_landmark(P, W[k])) ++layer;  // through corner b or c
    if(W[k + 1] < 0) {
      const Disk* Dc = layer == 0 ? F.pb() : F.pc();
      c += Dc->din[W[k]] + Dc->din[W[k + 2]];
      ++layer;
      continue;
    }
    c += SMT::internal::layout::vdist(P.pos[W[k]], P.pos[W[k + 1]]);
  }
  if(disk) c += F.D3[0].din[W.front()] + F.D3[0].din[W.back()];
  return c;
}

// First repeated element of the uses (walk order): indices of its first and second use, or -1.
std::pair<int, int> first_repeat(const std::vector<Use_class>& uses) {
  std::unordered_map<int, int> first;
  for(std::size_t k = 0; k < uses.size(); ++k) {
    const auto ins = first.emplace(uses[k].elem, static_cast<int>(k));
    if(!ins.second) return {ins.first->second, static_cast<int>(k)};
  }
  return {-1, -1};
}
bool uses_allowed(const std::vector<Constraint>& cons, const std::vector<Use_class>& uses) {
  for(const Use_class& u : uses) if(!use_allowed(cons, u.elem, u.tail, u.head, u.layer, u.sheet)) return false;
  return true;
}

int g_simple_cap = 200;        // --simple-cap: A* runs per face, rotation and variant
bool g_wrong_branch = false;    // --wrong-branch 1: child B forbids u1's class too (must fail the checks)
bool g_simple_verbose = false;  // --simple-verbose 1: one line per face, rotation and variant

struct Simple_result {
  double value = 0, unbranched = 0;
  bool proven = false, capped = false;
  int runs = 0, branchings = 0, max_constraints = 0;
  // Checks (must stay 0 but inc_*): the found walks' uses satisfy their constraints; the current
  // walk survives in no child; the incumbent's walk survives in exactly one child and no bound of
  // a subproblem holding it exceeds its relaxed cost; no walk violates a parity of its own cover.
  int lift_mismatch = 0, current_kept = 0, inc_branch_bad = 0, inc_above = 0, inc_dead = 0, parity_bug = 0;
  bool inc_checked = false, inc_nonsimple = false, inc_parity = false;
  int inc_branchings = 0;
};

// The exact shortest simple walk of face F's variant by best-first branching, at most
// g_simple_cap A* runs.
Simple_result simple_walk(const Probe& P, Face_setup& F, bool disk, const std::vector<std::vector<double>>& dist_from, std::vector<char>& flag) {
  const double inf = std::numeric_limits<double>::infinity();
  Simple_result R;
  std::vector<int>& bits = disk ? F.bits3 : F.bits;
  const int a = F.abc[0];
  const int lb = P.lm_of[F.abc[1]], lc = P.lm_of[F.abc[2]];
  const double dbc = dist_from[lb][F.abc[2]], dca = dist_from[lc][a];
  auto parity = [&](const std::vector<int>& W) {
    return disk ? walk_parity_disk(P, W, F.mask3, F.end_vertex, F.end3, F.D3[0], F.pb(), F.pc(), F.end_cut[1], F.end_cut[2])
                : walk_parity(P, W, F.mask, F.keys, F.end_vertex, F.end_keys);
  };
  // First steps as face_walk enumerates them, the A* start value their first bound (a landmark
  // as first step: closed, as in face_walk).
  std::vector<int> first_node;
  std::vector<double> first_lb;
  if(disk) for(int x : F.D3[0].exits) { first_node.push_back(x); first_lb.push_back(F.D3[0].din[x] + dist_from[lb][x] + dbc + dca); }
  else P.arcs(a, [&](int u, int) { first_node.push_back(u); first_lb.push_back(SMT::internal::layout::vdist(P.pos[a], P.pos[u]) + dist_from[lb][u] + dbc + dca); });
  const int nfirst = static_cast<int>(first_node.size());
  for(int i = 0; i < nfirst; ++i) if(is_landmark(P, first_node[i]) || !(first_lb[i] < inf)) first_lb[i] = inf;
  // The incumbent's walk in this variant (sound incumbents: all paths in G_0).
  std::vector<int> inc;
  if(F.mapped && !F.adj) inc = disk ? F.W3 : F.cyc;
  std::vector<Use_class> inc_uses;
  int inc_first = -1;
  double inc_cost = inf;
  if(!inc.empty() && lift_walk(P, F, disk, inc, inc_uses)) {
    R.inc_checked = true;
    R.inc_nonsimple = first_repeat(inc_uses).first >= 0;
    R.inc_parity = parity(inc) != 0;
    inc_cost = relaxed_cost(P, F, disk, inc);
    for(int i = 0; i < nfirst; ++i) if(first_node[i] == (disk ? inc[0] : inc[1])) { inc_first = i; break; }
  }
  // A subproblem: constraints, per first step a lower bound and, where it is exact, the walk.
  struct Sub { double value; bool evaluated; int best_first; std::vector<Constraint> cons; std::vector<double> lb; std::vector<Walk> walk; bool inc; };
  std::vector<Sub> subs;
  subs.push_back({0.0, false, -1, {}, first_lb, std::vector<Walk>(nfirst), R.inc_checked});
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  q.emplace(0.0, 0);
  std::vector<Use_class> uses;
  // Evaluates subproblem S: its first steps in the order of their bounds, each searched up to the
  // best walk so far (a stored walk still feasible is reused: it stays optimal for its first
  // step, the feasible set having shrunk); the cover grown until the best walk has every parity.
  auto evaluate = [&](Sub& S) {
    for(;;) {
      unsigned bm = 0;
      for(int k : bits) bm |= 1u << k;
      std::vector<int> order(nfirst);
      for(int i = 0; i < nfirst; ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return S.lb[x] < S.lb[y]; });
      double best = inf;
      int bi = -1;
      for(const Constraint& k : S.cons) flag[k.c.elem] = 1;
      Walk_filter filter;
      filter.cons = &S.cons;
      filter.flag = &flag;
      const int nb = static_cast<int>(bits.size());
      filter.full.assign(std::size_t(1) << nb, 0u);
      for(unsigned m = 0; m < filter.full.size(); ++m)
        for(int k = 0; k < nb; ++k) if(m >> k & 1u) filter.full[m] |= 1u << bits[k];
      for(int i : order) {
        if(!(S.lb[i] < best)) break;
        Walk& w = S.walk[i];
        if(!w.nodes.empty()) {
          if(lift_walk(P, F, disk, w.nodes, uses) && uses_allowed(S.cons, uses) && (parity(w.nodes) & bm) == 0) {
            if(w.cost < best) { best = w.cost; bi = i; }
            continue;
          }
          w = Walk();
        }
        double lbo = inf;
        Walk x = disk ? face_walk(P, F.abc, F.mask3, bits, F.keys, dist_from, F.end_cut, disk_end_keys(F), &F.D3[0], F.pb(), F.pc(), nullptr, nullptr, &filter,
                                  i, best, &lbo)
                      : face_walk(P, F.abc, F.mask, bits, F.keys, dist_from, F.end_cut, F.end_key, nullptr, nullptr, nullptr, nullptr, nullptr, &filter, i,
                                  best, &lbo);
        ++R.runs;
        if(x.cost <= lbo && x.cost < inf) {
          S.lb[i] = x.cost;
          w = std::move(x);
          if(w.cost < best) { best = w.cost; bi = i; }
        } else {
          S.lb[i] = std::max(S.lb[i], std::min(x.cost, lbo));
        }
      }
      for(const Constraint& k : S.cons) flag[k.c.elem] = 0;
      S.value = best;
      S.best_first = bi;
      S.evaluated = true;
      if(bi < 0) return;
      const unsigned pr = parity(S.walk[bi].nodes);
      if(!pr) return;
      if(pr & bm) { ++R.parity_bug; return; }
      for(int k = 0; k < static_cast<int>(F.keys.size()); ++k) if((pr >> k & 1u)) bits.push_back(k);
    }
  };
  bool have_unbranched = false;
  while(!q.empty()) {
    const int id = q.top().second;
    if(!subs[id].evaluated) {
      if(R.runs >= g_simple_cap) { R.capped = true; break; }
      q.pop();
      evaluate(subs[id]);
      Sub& S = subs[id];
      if(S.inc) {
        if(S.value > inc_cost + 1e-9) ++R.inc_above;
        if(inc_first >= 0 && S.lb[inc_first] > inc_cost + 1e-9) ++R.inc_above;
        if(!(S.value < inf)) ++R.inc_dead;
      }
      if(R.parity_bug) { q.emplace(S.value, id); break; }
      if(S.value < inf) q.emplace(S.value, id);
      continue;
    }
    q.pop();
    Sub& S = subs[id];
    if(!have_unbranched) { have_unbranched = true; R.unbranched = S.value; }
    const Walk& w = S.walk[S.best_first];
    if(!lift_walk(P, F, disk, w.nodes, uses)) { ++R.lift_mismatch; q.emplace(S.value, id); break; }
    if(!uses_allowed(S.cons, uses)) ++R.lift_mismatch;
    const std::pair<int, int> rep = first_repeat(uses);
    if(rep.first < 0) { R.proven = true; R.value = S.value; return R; }
    // Branch on the reused element at its first use u1 (class on the current cover).
    unsigned bm = 0;
    for(int k : bits) bm |= 1u << k;
    Use_class c1 = uses[rep.first];
    c1.sheet &= bm;
    Sub A = S;
    A.evaluated = false;
    A.cons.push_back({c1, bm, false});
    Sub B = S;
    B.evaluated = false;
    B.cons.push_back({c1, bm, true});
    if(g_wrong_branch) B.cons.push_back({c1, bm, false});
    if(uses_allowed(A.cons, uses) || uses_allowed(B.cons, uses)) ++R.current_kept;
    if(S.inc) {
      A.inc = uses_allowed(A.cons, inc_uses);
      B.inc = uses_allowed(B.cons, inc_uses);
      ++R.inc_branchings;
      // A simple walk using e survives in exactly one child, one avoiding e in both.
      const bool inc_uses_e = std::any_of(inc_uses.begin(), inc_uses.end(), [&](const Use_class& u) { return u.elem == c1.elem; });
      if(A.inc + B.inc != (inc_uses_e ? 1 : 2)) ++R.inc_branch_bad;
    }
    ++R.branchings;
    R.max_constraints = std::max(R.max_constraints, static_cast<int>(A.cons.size()));
    const double v = S.value;
    subs.push_back(std::move(A));
    q.emplace(v, static_cast<int>(subs.size()) - 1);
    subs.push_back(std::move(B));
    q.emplace(v, static_cast<int>(subs.size()) - 1);
  }
  R.value = q.empty() ? inf : q.top().first;
  if(!have_unbranched) R.unbranched = R.value;
  return R;
}

// Session 9's measurement: per face the exact simple walk of the corner ('c') and disk ('d')
// variants for each rotation, the face's term the largest of them (all are lower bounds of the
// true face), bound (1/2) sum; the unbranched values of the same runs beside it.
template <class G0>
void run_simple(const Probe& P, const SMT::Layout_embedding& M0, const HM& T, const HM& L, const SMT::Branch_and_bound_result& r, double floor,
                double root_cpu, const std::vector<std::vector<double>>& dist_from, const G0& g0_node, const std::string& name, int rotations,
                const std::string& variants) {
  const std::clock_t c0 = std::clock();
  floor = std::max(floor, r.root_rotation_ascent_bound);
  std::vector<char> flag(P.N + P.T.number_of_faces(), 0);
  double sum = 0, sum_unbranched = 0;
  int faces_proven = 0, runs_proven = 0, runs_capped = 0, runs_total = 0, runs = 0, branchings = 0, max_cons = 0;
  Simple_result checks;
  int inc_faces = 0, inc_nonsimple = 0, inc_parity = 0, value_above = 0;
  std::ostringstream per_face;
  for(int f = 0; f < L.number_of_faces(); ++f) {
    double best = -std::numeric_limits<double>::infinity(), best_unbranched = best;
    bool best_proven = false;
    for(int rot = 0; rot < rotations; ++rot) {
      Face_setup F = make_face(P, M0, T, L, r, g0_node, f, rot, variants.find('d') != std::string::npos);
      if(F.adj) {
        // Walks miss the single-edge path: the unconstrained distances (valid).
        const double fb = dist_from[P.lm_of[F.abc[0]]][F.abc[1]] + dist_from[P.lm_of[F.abc[1]]][F.abc[2]] + dist_from[P.lm_of[F.abc[2]]][F.abc[0]];
        if(fb > best) { best = fb; best_proven = false; }
        best_unbranched = std::max(best_unbranched, fb);
        continue;
      }
      for(char v : variants) {
        const bool disk = v == 'd';
        if(disk && !F.has_disk) continue;
        const Simple_result x = simple_walk(P, F, disk, dist_from, flag);
        ++runs_total;
        runs += x.runs;
        branchings += x.branchings;
        max_cons = std::max(max_cons, x.max_constraints);
        runs_proven += x.proven;
        runs_capped += x.capped;
        checks.lift_mismatch += x.lift_mismatch;
        checks.current_kept += x.current_kept;
        checks.inc_branch_bad += x.inc_branch_bad;
        checks.inc_above += x.inc_above;
        checks.inc_dead += x.inc_dead;
        checks.parity_bug += x.parity_bug;
        checks.inc_branchings += x.inc_branchings;
        if(x.inc_checked) {
          ++inc_faces;
          inc_nonsimple += x.inc_nonsimple;
          inc_parity += x.inc_parity;
          double perimeter = 0;
          for(std::size_t k = 0; k + 1 < F.cyc.size(); ++k) perimeter += SMT::internal::layout::vdist(P.pos[F.cyc[k]], P.pos[F.cyc[k + 1]]);
          if(x.value > perimeter + 1e-9) ++value_above;
        }
        if(x.value > best || (x.value == best && x.proven)) { best = x.value; best_proven = x.proven; }
        best_unbranched = std::max(best_unbranched, x.unbranched);
        if(g_simple_verbose)
          per_face << std::setprecision(7) << "  face " << f << " rotation " << rot << " " << v << ": unbranched " << x.unbranched << " simple " << x.value
                   << (x.proven ? " (proven)" : (x.capped ? " (capped)" : " (exhausted)")) << " runs " << x.runs << " branchings " << x.branchings
                   << " cover " << (disk ? F.bits3.size() : F.bits.size()) << " cuts\n";
      }
    }
    sum += best;
    sum_unbranched += best_unbranched;
    faces_proven += best_proven;
  }
  const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  const double bound = sum / 2, unb = sum_unbranched / 2;
  std::cout << std::setprecision(7) << name << ": root floor " << floor << ", unbranched " << unb << " (" << std::setprecision(4) << 100 * (unb / floor - 1)
            << "%), simple walks " << std::setprecision(7) << bound << " (" << std::setprecision(4) << 100 * (bound / floor - 1) << "% over floor; max with floor "
            << std::setprecision(7) << std::max(bound, floor) << "), incumbent " << r.cost << " (found " << r.found << "); variants " << variants << ", rotations "
            << rotations << ", cap " << g_simple_cap << " A* runs per face, rotation and variant; faces whose term is proven simple-optimal " << faces_proven << "/"
            << L.number_of_faces() << ", runs proven " << runs_proven << " capped " << runs_capped << " of " << runs_total << ", A* runs " << runs << ", branchings "
            << branchings << " (deepest " << max_cons << " constraints), cpu " << cpu << " s = " << std::setprecision(3) << cpu / root_cpu
            << " x the root's (" << root_cpu << " s); checks: lift mismatches " << checks.lift_mismatch << ", current walk kept " << checks.current_kept
            << ", parity bugs " << checks.parity_bug << ", incumbent faces " << inc_faces << " non-simple " << inc_nonsimple << " parity " << inc_parity
            << ", branchings holding the incumbent " << checks.inc_branchings << " not in exactly one child " << checks.inc_branch_bad << ", bounds above it "
            << checks.inc_above << ", closed with it " << checks.inc_dead << ", face values above its perimeter " << value_above
            << (g_wrong_branch ? " [WRONG BRANCHING]" : "") << (g_edge_points ? "" : " [no edge points]") << "\n" << per_face.str() << std::flush;
}

// ---- Session 12: separating cycles (manual: "Session 12: separating cycles") ----
// Every simple cycle Z of a genus-0 layout is, in every embedding, a simple closed curve made of
// its paths, and it separates the landmarks off Z exactly as the layout's faces on its two sides
// do (Jordan). A closed walk of G_0 through Z's corners in order, each leg avoiding the other
// landmarks, crosses a cut from landmark r to landmark x (both off Z) an odd number of times
// exactly when r and x lie on different sides: these parities are the relaxation. No corner
// condition (session 7's cheap corner loops do not matter here: corners have no side). For any
// weights w >= 0 with sum over the cycles through each layout edge e of w_Z <= 1,
//   sum_e (1 - sum_{Z ni e} w_Z) d(e) + sum_Z w_Z T_Z <= c(C)   for every completion C,
// d(e) the root distance of e and T_Z the relaxation's optimum; the weights maximising it are
// those of a packing LP (solved below by a dense simplex; the bound is evaluated after scaling w
// to be exactly feasible).
struct Layout_cycle {
  std::vector<int> halfedges;  // layout halfedges in order, the cycle's left side first
  std::vector<int> side;       // per layout vertex: 1 left, 0 right, -1 on the cycle
  std::string kind;
};

// The boundary of the union of the faces around the layout vertices in X, if one simple cycle.
bool region_cycle(const HM& L, const std::vector<int>& X, Layout_cycle& Z) {
  const int nf = L.number_of_faces(), nv = L.number_of_vertices();
  std::vector<char> in(nf, 0), inX(nv, 0);
  for(int v : X) inX[v] = 1;
  for(int f = 0; f < nf; ++f) {
    int h = L.face_he[f];
    for(int k = 0; k < 3; ++k, h = L.next[h]) if(inX[L.to[h]]) in[f] = 1;
  }
  if(X.empty()) return false;
  std::vector<int> out_of(nv, -1);
  int count = 0, start = -1;
  for(int h = 0; h < L.number_of_halfedges(); ++h)
    if(L.face[h] >= 0 && in[L.face[h]] && (L.face[h ^ 1] < 0 || !in[L.face[h ^ 1]])) {
      if(out_of[L.from(h)] >= 0) return false;  // the boundary touches itself
      out_of[L.from(h)] = h;
      ++count;
      start = h;
    }
  if(count < 3) return false;
  Z.halfedges.clear();
  for(int h = start;;) {
    Z.halfedges.push_back(h);
    h = out_of[L.to[h]];
    if(h < 0) return false;
    if(h == start) break;
    if(static_cast<int>(Z.halfedges.size()) > count) return false;
  }
  if(static_cast<int>(Z.halfedges.size()) != count) return false;  // more than one boundary cycle
  Z.side.assign(nv, 0);
  for(int h : Z.halfedges) Z.side[L.from(h)] = -1;
  for(int f = 0; f < nf; ++f) {
    if(!in[f]) continue;
    int h = L.face_he[f];
    for(int k = 0; k < 3; ++k, h = L.next[h]) if(Z.side[L.to[h]] == 0) Z.side[L.to[h]] = 1;
  }
  return true;
}

// The shortest closed walk of G_0 through the cycle's corners in order with every parity
// (cuts from r to the other landmarks off the cycle; only the cuts in `bits` are in the cover).
Walk cycle_walk(const Probe& P, const std::vector<int>& corners, const std::vector<unsigned>& mask, const std::vector<int>& bits, unsigned target,
                const std::vector<std::vector<double>>& dist_from) {
  const double inf = std::numeric_limits<double>::infinity();
  const int k = static_cast<int>(corners.size()), nb = static_cast<int>(bits.size()), S = 1 << nb;
  auto sub = [&](unsigned m) { unsigned r = 0; for(int i = 0; i < nb; ++i) if(m >> bits[i] & 1u) r |= 1u << i; return r; };
  const unsigned goal = sub(target);
  std::vector<double> rest(k + 1, 0.0);  // distance of the legs after leg i (admissible)
  for(int i = k - 1; i >= 0; --i) rest[i] = rest[i + 1] + (i + 1 < k ? dist_from[P.lm_of[corners[(i + 2) % k]]][corners[i + 1]] : 0.0);
  auto heur = [&](int layer, int u) { return dist_from[P.lm_of[corners[(layer + 1) % k]]][u] + rest[layer]; };
  struct Label { double d = std::numeric_limits<double>::infinity(); long long pred = -1; };
  std::unordered_map<long long, Label> lab;
  auto id = [&](int u, int layer, unsigned m) { return (static_cast<long long>(u) * (k + 1) + layer) * S + m; };
  using Item = std::pair<double, long long>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  const long long s0 = id(corners[0], 0, 0u);
  lab[s0].d = 0;
  q.emplace(heur(0, corners[0]), s0);
  long long found = -1;
  while(!q.empty()) {
    const Item it = q.top();
    q.pop();
    const long long s = it.second;
    const unsigned m = static_cast<unsigned>(s % S);
    const int layer = static_cast<int>((s / S) % (k + 1)), u = static_cast<int>(s / S / (k + 1));
    const double du = lab[s].d;
    if(it.first > du + heur(layer, u) + 1e-12) continue;
    if(layer == k) { if(m == goal) { found = s; break; } continue; }
    const int next_corner = corners[(layer + 1) % k];
    P.arcs(u, [&](int v, int arc) {
      int nl = layer;
      if(v < P.n0 && P.lm_of[v] >= 0) {
        if(v != next_corner) return;  // the other landmarks are blocked
        nl = layer + 1;
      }
      const unsigned mv = m ^ sub(mask[arc]);
      const long long t = id(v, nl, mv);
      const double dt = du + SMT::internal::layout::vdist(P.pos[u], P.pos[v]);
      Label& Lt = lab[t];
      if(dt < Lt.d) { Lt.d = dt; Lt.pred = s; q.emplace(dt + (nl == k ? 0.0 : heur(nl, v)), t); }
    });
  }
  Walk w;
  if(found < 0) return w;
  w.cost = lab[found].d;
  for(long long s = found; s >= 0; s = lab[s].pred) w.nodes.push_back(static_cast<int>(s / S / (k + 1)));
  std::reverse(w.nodes.begin(), w.nodes.end());
  (void)inf;
  return w;
}

// Parity of a closed walk (node sequence) against every cut.
unsigned cycle_parity(const Probe& P, const std::vector<int>& nodes, const std::vector<unsigned>& mask, bool& ok) {
  unsigned m = 0;
  ok = true;
  for(std::size_t i = 0; i + 1 < nodes.size(); ++i) {
    int found = -1;
    P.arcs(nodes[i], [&](int v, int arc) { if(v == nodes[i + 1] && found < 0) found = arc; });
    if(found < 0) { ok = false; return 0; }
    m ^= mask[found];
  }
  return m;
}

int g_cycle_set_size = 4;
bool g_cycle_debug = false;  // --cycle-debug 1: each cycle against the library's cuts  // --cycle-set-size: the largest vertex set of family c

template <class G0>
void run_cycles(const Probe& P, const SMT::Layout_embedding& M0, const HM& T, const HM& L, const SMT::Branch_and_bound_result& r, double floor,
                const std::vector<std::vector<double>>& dist_from, const G0& g0_node, const std::string& name, const std::string& families) {
  const std::clock_t c0 = std::clock();
  const int nl = M0.number_of_layout_vertices(), ne = M0.number_of_layout_edges();
  // Root distances d(e) of the library (the candidate bound's terms).
  SMT::Embedding_path_search search(SMT::Path_model::original_midpoints);
  std::vector<double> d(ne);
  double dsum = 0;
  for(int e = 0; e < ne; ++e) { d[e] = search.find_graph_path(M0, e).cost; dsum += d[e]; }
  // The cycles: faces (f), vertex stars (v), stars of adjacent pairs (e), stars of faces (t).
  std::vector<Layout_cycle> cycles;
  std::set<std::vector<int>> seen;
  auto add = [&](const std::vector<int>& X, const std::string& kind) {
    Layout_cycle Z;
    if(!region_cycle(L, X, Z)) return;
    std::vector<int> key;
    for(int h : Z.halfedges) key.push_back(h >> 1);
    std::sort(key.begin(), key.end());
    if(!seen.insert(key).second) return;
    int off = 0;
    for(int s : Z.side) off += s >= 0;
    if(off < 2) return;  // nothing to separate
    Z.kind = kind;
    cycles.push_back(Z);
  };
  if(families.find('f') != std::string::npos)
    for(int f = 0; f < L.number_of_faces(); ++f) {
      Layout_cycle Z;
      int h = L.face_he[f];
      for(int k = 0; k < 3; ++k, h = L.next[h]) Z.halfedges.push_back(h);
      Z.side.assign(nl, 0);
      for(int x : Z.halfedges) Z.side[L.from(x)] = -1;
      Z.kind = "face";
      std::vector<int> key;
      for(int x : Z.halfedges) key.push_back(x >> 1);
      std::sort(key.begin(), key.end());
      if(seen.insert(key).second) cycles.push_back(Z);
    }
  if(families.find('v') != std::string::npos) for(int v = 0; v < nl; ++v) add({v}, "star");
  if(families.find('e') != std::string::npos) for(int e = 0; e < ne; ++e) add({L.from(2 * e), L.to[2 * e]}, "edge star");
  if(families.find('t') != std::string::npos)
    for(int f = 0; f < L.number_of_faces(); ++f) {
      int h = L.face_he[f];
      add({L.from(h), L.to[h], L.to[L.next[h]]}, "face star");
    }
  // Connected sets of at most g_cycle_set_size layout vertices (c): every boundary that is one cycle.
  if(families.find('c') != std::string::npos && nl <= 30) {
    std::set<unsigned> sets, frontier;
    for(int v = 0; v < nl; ++v) frontier.insert(1u << v);
    for(int size = 1; size <= g_cycle_set_size && !frontier.empty(); ++size) {
      std::set<unsigned> next;
      for(unsigned X : frontier) {
        if(!sets.insert(X).second) continue;
        std::vector<int> xs;
        for(int v = 0; v < nl; ++v) if(X >> v & 1u) xs.push_back(v);
        add(xs, "set of " + std::to_string(size));
        for(int v : xs) {
          int h = L.vertex_out[v], h0 = h;
          do { if(!(X >> L.to[h] & 1u)) next.insert(X | 1u << L.to[h]); h = L.ccw(h); } while(h != h0);
        }
      }
      frontier = next;
    }
  }
  // --cycle-debug 1: the library's graph, landmarks and A* rows, built once for all cycles.
  namespace IL = SMT::internal::layout;
  const IL::Root_graph G(T);
  std::vector<int> lms(nl);
  std::vector<char> isl(T.number_of_vertices(), 0);
  std::vector<std::vector<double>> scaled(nl);
  std::vector<const std::vector<double>*> to(nl);
  for(int l = 0; l < nl; ++l) {
    lms[l] = M0.landmark(l);
    isl[lms[l]] = 1;
    scaled[l] = dist_from[l];
    for(double& x : scaled[l]) x *= 1 - 1e-9;  // as Landmark_distances
    to[l] = &scaled[l];
  }
  IL::Cycle_walk_search library_walks(G, isl, to);
  // Relaxation per cycle.
  std::vector<double> Tz(cycles.size()), Dz(cycles.size());
  std::vector<std::vector<int>> rows(cycles.size());
  int checked = 0, inc_wrong = 0, inc_below = 0, rev_ok = 0, capped = 0;
  for(std::size_t z = 0; z < cycles.size(); ++z) {
    const Layout_cycle& Z = cycles[z];
    std::vector<int> corners;
    for(int h : Z.halfedges) { corners.push_back(M0.landmark(L.from(h))); rows[z].push_back(h >> 1); Dz[z] += d[h >> 1]; }
    int ref = -1;
    for(int v = 0; v < nl && ref < 0; ++v) if(Z.side[v] == 0) ref = v;
    if(ref < 0) for(int v = 0; v < nl && ref < 0; ++v) if(Z.side[v] == 1) ref = v;
    std::vector<unsigned> mask(P.e0 + 6 * T.number_of_faces(), 0u);
    unsigned target = 0;
    int nc = 0;
    for(int v = 0; v < nl; ++v) {
      if(v == ref || Z.side[v] < 0) continue;
      add_cut(P, route_cut(P, M0.landmark(ref), M0.landmark(v)), nc, mask);
      if(Z.side[v] != Z.side[ref]) target |= 1u << nc;
      ++nc;
    }
    std::vector<int> bits;
    Walk w = cycle_walk(P, corners, mask, bits, target, dist_from);
    bool ok = true;
    unsigned bad = (cycle_parity(P, w.nodes, mask, ok) ^ target) & ((1u << nc) - 1);
    while(bad && w.cost < std::numeric_limits<double>::infinity()) {
      for(int k = 0; k < nc; ++k) if((bad >> k & 1u) && std::find(bits.begin(), bits.end(), k) == bits.end()) bits.push_back(k);
      w = cycle_walk(P, corners, mask, bits, target, dist_from);
      bad = (cycle_parity(P, w.nodes, mask, ok) ^ target) & ((1u << nc) - 1);
    }
    if(bad) ++capped;
    if(g_cycle_debug) {
      // The library's cuts from the same reference: its value, and the probe's walk under them.
      const IL::Cut_masks C = IL::cut_masks(T, lms[ref], lms);
      std::uint64_t tg = 0, all = 0;
      std::vector<int> act, cl;
      for(int v = 0; v < nl; ++v) if(v != ref && Z.side[v] >= 0 && (C.routed >> v & 1u)) { all |= 1ull << v; if(Z.side[v] != Z.side[ref]) tg |= 1ull << v; act.push_back(v); }
      for(int h : Z.halfedges) cl.push_back(L.from(h));
      const auto lw = library_walks.run(corners, cl, C.mask, act, tg);
      std::uint64_t par = 0;
      bool found_all = true;
      for(std::size_t i = 0; i + 1 < w.nodes.size(); ++i) {
        int id = -1;
        for(int a = G.first[w.nodes[i]]; a < G.first[w.nodes[i] + 1]; ++a) if(G.head[a] == w.nodes[i + 1]) id = G.id[a];
        if(id < 0) found_all = false; else par ^= C.mask[id];
      }
      if(std::abs(lw.cost - w.cost) > 1e-9 || ((par ^ tg) & all))
        std::cout << "  cycle " << z << " (" << Z.kind << ", " << corners.size() << " corners): probe " << w.cost << " library " << lw.cost
                  << " probe walk under library cuts violates " << __builtin_popcountll((par ^ tg) & all) << (found_all ? "" : " (arc missing)") << " routed " << __builtin_popcountll(C.routed) << "\n";
    }
    Tz[z] = std::max(w.cost, Dz[z]);  // the walk is never below the distances (checked below)
    if(w.cost < Dz[z] - 1e-9) std::cout << "  cycle " << z << ": walk " << w.cost << " below the distances " << Dz[z] << " (G_0 mismatch)\n";
    // The incumbent's cycle (sound model: its paths are walks of G_0): every parity, not below.
    if(r.found) {
      std::vector<int> cyc;
      bool mapped = true;
      double len = 0;
      for(std::size_t i = 0; i < Z.halfedges.size() && mapped; ++i) {
        const int h = Z.halfedges[i], e = h >> 1;
        std::vector<int> p = r.embedding.path(e);
        len += r.embedding.path_length(e);
        if(h & 1) std::reverse(p.begin(), p.end());
        for(std::size_t j = (i == 0 ? 0 : 1); j < p.size(); ++j) { const int g = g0_node(p[j]); if(g < 0) { mapped = false; break; } cyc.push_back(g); }
      }
      if(mapped) {
        bool ok2 = true;
        const unsigned pr = cycle_parity(P, cyc, mask, ok2);
        if(ok2) {
          ++checked;
          if((pr ^ target) & ((1u << nc) - 1)) ++inc_wrong;
          if(Tz[z] > len + 1e-9) ++inc_below;
          // The parity check can fail: the same cycle with r's side swapped is violated.
          if(((pr ^ target ^ ((1u << nc) - 1)) & ((1u << nc) - 1)) != 0) ++rev_ok;
        }
      }
    }
  }
  std::vector<double> gain(cycles.size());
  for(std::size_t z = 0; z < cycles.size(); ++z) gain[z] = Tz[z] - Dz[z];
  std::vector<double> w = SMT::internal::layout::packing_lp(rows, ne, gain);  // the library's LP (the cycle values are the probe's own)
  // Exactly feasible weights: scale by the largest row sum.
  std::vector<double> load(ne, 0.0);
  for(std::size_t z = 0; z < cycles.size(); ++z) for(int e : rows[z]) load[e] += w[z];
  double mx = 1;
  for(double x : load) mx = std::max(mx, x);
  double lb = dsum;
  for(std::size_t z = 0; z < cycles.size(); ++z) lb += w[z] / mx * gain[z];
  // Per family, the uniform weights (each edge on two faces / two stars) for comparison.
  std::map<std::string, double> fam_gain;
  std::map<std::string, int> fam_count, fam_used;
  for(std::size_t z = 0; z < cycles.size(); ++z) { fam_gain[cycles[z].kind] += gain[z]; ++fam_count[cycles[z].kind]; fam_used[cycles[z].kind] += w[z] > 1e-9; }
  {
    // Cross-check with the library's implementation (combinatorial cuts, other routes: on a
    // sphere a closed walk's crossing parity with a path from r to x does not depend on the path).
    const std::clock_t l0 = std::clock();
    const auto B = SMT::internal::layout::separating_cycle_bound(M0, g_cycle_set_size, 20, 1, [](int n, const auto& f) { for(int i = 0; i < n; ++i) f(i, 0); }, [] { return false; });
    if(g_cycle_debug) {
      const auto C = SMT::internal::layout::separating_cycles(L, g_cycle_set_size);
      for(std::size_t z = 0; z < C.size(); ++z)
        std::cout << "  library cycle " << z << ": " << C[z].halfedges.size() << " corners, value " << B.values[z] << " weight " << B.weights[z]
                  << " settled " << B.cycle_settled[z] << " runs " << B.cycle_runs[z] << "\n";
    }
    double worst = 0;
    for(std::size_t z = 0; z < cycles.size() && z < B.values.size(); ++z) worst = std::max(worst, std::abs(B.values[z] - Tz[z]));
    std::cout << std::setprecision(7) << "  library: bound " << B.bound << " distance sum " << B.distance_sum << " cycles " << B.cycles << " used " << B.cycles_used
              << " capped " << B.capped << " settled " << B.settled << " CPU " << double(std::clock() - l0) / CLOCKS_PER_SEC << " s; largest |T_Z difference| " << worst << "\n";
  }
  std::cout << std::setprecision(7) << name << ": candidate sum " << dsum << ", root floor " << floor << ", cycle LP bound " << lb << " ("
            << std::setprecision(4) << 100 * (lb / floor - 1) << "% over the floor), incumbent " << std::setprecision(7) << r.cost << ", cycles " << cycles.size()
            << ", capped " << capped << ", degenerate " << degenerate << ", CPU " << double(std::clock() - c0) / CLOCKS_PER_SEC << " s; incumbent cycles checked " << checked
            << " wrong parity " << inc_wrong << " below the relaxation " << inc_below << " swapped sides caught " << rev_ok << "\n";
  for(const auto& kv : fam_gain)
    std::cout << "  " << kv.first << ": " << fam_count[kv.first] << " cycles, summed gain over the distances " << kv.second << ", used by the LP " << fam_used[kv.first] << "\n";
}

int main(int argc, char** argv) {
  std::string manifest, only;
  double time_limit = 30;
  int kmax = 4;
  bool sound = false;
  bool with_disks = false;   // session 8: also the disk variant, priced
  bool prices = false;        // session 8: the priced face walks instead of session 7's variants
  int iterations = 10;        // evaluations per ascent (session 8)
  std::size_t max_states = 0; // the branch-and-bound run's state cap (0: none)
  int lag_iterations = 100;   // evaluations of the root Lagrangian ascent whose prices are reused
  bool simple = false;        // session 9: exact simple face walks by branching
  std::string simple_variants = "cd";  // session 9: corner and/or disk variant
  bool cycles = false;        // session 12: separating cycles
  std::string cycle_families = "fvet";
  int rotations = 1;  // 3: each corner of a face as a (sums below are over all rotations)  // incumbents of the search alone (sound model): every face is checked
  for(int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if(a == "--manifest") manifest = v;
    else if(a == "--only") only = "," + v + ",";
    else if(a == "--time-limit") time_limit = std::stod(v);
    else if(a == "--kmax") kmax = std::stoi(v);
    else if(a == "--sound-incumbent") sound = v == "1";
    else if(a == "--rotations") rotations = std::stoi(v);
    else if(a == "--prices") prices = v == "1";
    else if(a == "--theta0") g_theta0 = std::stod(v);
    else if(a == "--disks") with_disks = v == "1";
    else if(a == "--trace") g_trace = v == "1";
    else if(a == "--variants") g_variants = v;
    else if(a == "--target-gap") g_target_gap = std::stod(v);
    else if(a == "--iterations") iterations = std::stoi(v);
    else if(a == "--max-states") max_states = std::stoul(v);
    else if(a == "--lag-iterations") lag_iterations = std::stoi(v);
    else if(a == "--simple") simple = v == "1";
    else if(a == "--cycles") cycles = v == "1";
    else if(a == "--cycle-families") cycle_families = v;
    else if(a == "--cycle-set-size") g_cycle_set_size = std::stoi(v);
    else if(a == "--cycle-debug") g_cycle_debug = v == "1";
    else if(a == "--simple-cap") g_simple_cap = std::stoi(v);
    else if(a == "--simple-variants") simple_variants = v;
    else if(a == "--wrong-branch") g_wrong_branch = v == "1";
    else if(a == "--simple-verbose") g_simple_verbose = v == "1";
    else if(a == "--edge-points") g_edge_points = v == "1";
  }
  std::ifstream in(manifest);
  std::string line, dir = manifest.substr(0, manifest.find_last_of('/') + 1);
  while(std::getline(in, line)) {
    if(line.find('#') != std::string::npos) line.resize(line.find('#'));
    std::istringstream ss(line);
    std::string name, family, target, layout, lms;
    if(!(ss >> name >> family >> target >> layout >> lms)) continue;
    if(only.find("," + name + ",") == std::string::npos) continue;
    if(target.rfind("cgal:", 0) == 0) target = std::string(SMT_CGAL_MESH_DIR) + "/" + target.substr(5) + ".off";
    else if(!target.empty() && target[0] != '/') target = dir + target;
    const Mesh tm = smt_tool::read_layout_mesh(target, "target"), lmesh = smt_tool::read_layout_mesh(dir + layout, "layout");
    SMT::Layout_embedding_options opt;
    opt.check_orientation = false;
    const SMT::Layout_embedding M0 = SMT::make_layout_embedding(
        tm, lmesh, smt_tool::random_landmarks(num_vertices(tm), num_vertices(lmesh), static_cast<unsigned>(std::stoul(lms.substr(7)))), opt);
    const HM& T = M0.original_target();
    const HM& L = M0.layout().mesh;
    const int nl = M0.number_of_layout_vertices();
    Probe P(T, M0.landmarks());
    std::vector<std::vector<double>> dist_from(nl);
    for(int l = 0; l < nl; ++l) dist_from[l] = SMT::internal::layout::original_graph_distances(T, M0.landmark(l), [](int) { return true; });

    // Incumbent and root floor of a default run.
    SMT::Branch_and_bound_settings s;
    s.time_limit = time_limit;
    s.threads = 1;
    if(sound) { s.greedy_initialization = false; s.complete_dead_ends = false; }
    s.max_states = max_states;
    const std::clock_t root_c0 = std::clock();
    const SMT::Branch_and_bound_result r = SMT::branch_and_bound_embedding(M0, s);
    const double root_cpu = double(std::clock() - root_c0) / CLOCKS_PER_SEC;
    const double floor = std::max({r.root_candidate_bound, r.root_lagrangian_bound, r.root_rotation_bound, r.root_crossing_bound});
    const SMT::Layout_embedding& E = r.embedding;
    auto g0_node = [&](int t) { return SMT::internal::layout::original_node_of_vertex(E, t); };

    if(prices) {
      run_prices(P, M0, T, L, r, floor, dist_from, g0_node, name, iterations, kmax + 2, lag_iterations, with_disks);
      continue;
    }
    if(cycles) {
      run_cycles(P, M0, T, L, r, floor, dist_from, g0_node, name, cycle_families);
      continue;
    }
    if(simple) {
      run_simple(P, M0, T, L, r, floor, root_cpu, dist_from, g0_node, name, rotations, simple_variants);
      continue;
    }
    double sum_root = 0, sum_bound = 0, sum_inc = 0, sum_a = 0;
    double sum_disk = 0, sum3 = 0;
    int n3_disks = 0;
    int no3_disk = 0, no3_sep = 0, no3_route = 0;
    int faces_no3 = 0, d3_checked = 0, d3_wrong = 0, d3_above = 0, d3_rev = 0;
    int disk_checked = 0, disk_wrong = 0, disk_above = 0, disk_rev_caught = 0;
    int adjacent = 0, faces_repeat = 0, faces_all_wrong = 0, faces_left = 0, faces_above_incumbent = 0, faces_reversed_caught = 0, faces_raised_repeat = 0;
    double excess_wrong = 0, excess_ok = 0;
    int faces_bad_root = 0, faces_bad_inc = 0, faces_inc_checked = 0, faces_raised = 0;
    std::ostringstream per_face;
    std::vector<double> best_rot(L.number_of_faces(), 0.0);
    for(int fr = 0; fr < L.number_of_faces() * rotations; ++fr) {
      // With --rotations 3 every corner of the face takes the place of a once.
      const int f = fr / rotations;
      int h = L.face_he[f];
      for(int k = 0; k < fr % rotations; ++k) h = L.next[h];
      const int lab[3] = {L.from(h), L.to[h], L.to[L.next[h]]};
      const std::array<int, 3> abc = {M0.landmark(lab[0]), M0.landmark(lab[1]), M0.landmark(lab[2])};
      // Cuts from a to every other landmark, then to b and to c (corners on the walk).
      std::vector<Cut> cuts;
      for(int l = 0; l < nl; ++l) if(l != lab[0] && l != lab[1] && l != lab[2]) cuts.push_back(route_cut(P, abc[0], M0.landmark(l)));
      const int n_other = static_cast<int>(cuts.size()), kb = n_other, kc = n_other + 1;
      cuts.push_back(route_cut(P, abc[0], abc[1]));
      cuts.push_back(route_cut(P, abc[0], abc[2]));
      std::vector<unsigned> mask(P.e0 + 6 * T.number_of_faces(), 0u);
      Ring R;
      { int hh = T.vertex_out[abc[0]], h0 = hh; do { R.he.push_back(hh); hh = T.ccw(hh); } while(hh != h0); }
      std::vector<Key> keys, end_keys;
      std::vector<int> end_vertex;
      for(std::size_t k = 0; k < cuts.size(); ++k) {
        add_cut(P, cuts[k], static_cast<int>(k), mask);
        keys.push_back(cut_key(P, R, cuts[k]));
        const bool on_walk = static_cast<int>(k) >= n_other;
        end_vertex.push_back(on_walk ? cuts[k].z : -1);
        Ring Rz;
        { int hh = T.vertex_out[cuts[k].z], h0 = hh; do { Rz.he.push_back(hh); hh = T.ccw(hh); } while(hh != h0); }
        end_keys.push_back(cut_key(P, Rz, cuts[k], true));
      }
      const std::array<int, 3> end_cut = {{-1, kb, kc}};
      const std::array<Key, 3> end_key = {{Key{}, end_keys[kb], end_keys[kc]}};
      if(T.find_halfedge(abc[0], abc[1]) >= 0 || T.find_halfedge(abc[1], abc[2]) >= 0 || T.find_halfedge(abc[2], abc[0]) >= 0) { ++adjacent; per_face << "  (face " << f << ": adjacent landmarks)\n"; }
      std::vector<int> bits;
      Walk w = face_walk(P, abc, mask, bits, keys, dist_from, end_cut, end_key);
      const double root = w.cost;
      unsigned par = walk_parity(P, w.nodes, mask, keys, end_vertex, end_keys);
      const unsigned other_mask = (1u << n_other) - 1;
      const int bad_root = __builtin_popcount(par & other_mask), bad_root_bc = __builtin_popcount(par & ~other_mask);
      if(par & other_mask) ++faces_bad_root;
      if((par & other_mask) == other_mask) ++faces_all_wrong;
      // Variant a: corner at a only, cuts to other landmarks added while violated.
      auto adaptive = [&](std::vector<int> bits0, unsigned allowed, int cap, unsigned& left) {
        Walk x = face_walk(P, abc, mask, bits0, keys, dist_from, end_cut, end_key);
        unsigned pr = walk_parity(P, x.nodes, mask, keys, end_vertex, end_keys) & allowed;
        for(int it = 0; it < 12 && pr && static_cast<int>(bits0.size()) < cap; ++it) {
          for(int k = 0; k < static_cast<int>(cuts.size()) && static_cast<int>(bits0.size()) < cap; ++k)
            if((pr >> k & 1u) && std::find(bits0.begin(), bits0.end(), k) == bits0.end()) bits0.push_back(k);
          x = face_walk(P, abc, mask, bits0, keys, dist_from, end_cut, end_key);
          pr = walk_parity(P, x.nodes, mask, keys, end_vertex, end_keys) & allowed;
        }
        left = pr;
        return x;
      };
      std::vector<unsigned> disk_mask_ptr;
      std::vector<Key> disk_end_ptr;
      unsigned left_a = 0, left_abc = 0;
      Walk wa = adaptive({}, other_mask, kmax, left_a);
      Walk wabc = adaptive({kb, kc}, ~0u, kmax + 2, left_abc);
      const bool adj = T.find_halfedge(abc[0], abc[1]) >= 0 || T.find_halfedge(abc[1], abc[2]) >= 0 || T.find_halfedge(abc[2], abc[0]) >= 0;
      if(adj) {
        // The walks exclude arcs between two landmarks: fall back to the unconstrained distances (valid).
        const double fb = dist_from[P.lm_of[abc[0]]][abc[1]] + dist_from[P.lm_of[abc[1]]][abc[2]] + dist_from[P.lm_of[abc[2]]][abc[0]];
        wa.cost = std::min(wa.cost, fb);
        wabc.cost = std::min(wabc.cost, fb);
      }
      {
        // A node visited twice: the relaxed walk is no simple curve (a true face's is).
        std::vector<int> seen(wabc.nodes.begin(), wabc.nodes.end() - 1);
        std::sort(seen.begin(), seen.end());
        bool twice = std::adjacent_find(seen.begin(), seen.end()) != seen.end();
        // Two chords in one triangle: no two paths of a completion do that (face capacity).
        std::vector<int> tri;
        for(std::size_t k = 0; k + 1 < wabc.nodes.size(); ++k)
          P.arcs(wabc.nodes[k], [&](int v, int arc) { if(v == wabc.nodes[k + 1] && arc >= P.e0) tri.push_back((arc - P.e0) / 6); });
        std::sort(tri.begin(), tri.end());
        twice = twice || std::adjacent_find(tri.begin(), tri.end()) != tri.end();
        if(twice) ++faces_repeat;
        if(twice && wabc.cost > root * (1 + 1e-12)) ++faces_raised_repeat;
      }
      // Disk variant (corner a replaced by its disk's first exit and last entry).
      double tdisk = -1;
      Disk D;
      {
        std::vector<int> exits;
        std::vector<char> inside;
        int rr = 30;
        while(rr >= 2 && !SMT::internal::layout::ring_disk(T, abc[0], rr, P.lm_of, exits, inside)) --rr;
        if(rr >= 2) {
          D.exits = exits;
          D.inside = inside;
          D.exit_index.assign(P.N, -1);
          for(std::size_t j = 0; j < exits.size(); ++j) D.exit_index[exits[j]] = static_cast<int>(j);
          D.din = SMT::internal::layout::disk_distances(T, abc[0], inside);
          std::vector<Cut> dcuts;
          const std::vector<char> none(T.number_of_faces(), 0);
          for(const Cut& c : cuts) {
            int pos = 0, unused = 0;
            dcuts.push_back(route_cut_disks(P, D, abc[0], c.z, nullptr, none, pos, unused));
            D.cut_pos.push_back(pos);
          }
          std::vector<unsigned> dmask(P.e0 + 6 * T.number_of_faces(), 0u);
          std::vector<Key> dend;
          for(std::size_t k = 0; k < dcuts.size(); ++k) {
            add_cut(P, dcuts[k], static_cast<int>(k), dmask);
            Ring Rz;
            { int hh = T.vertex_out[dcuts[k].z], h0 = hh; do { Rz.he.push_back(hh); hh = T.ccw(hh); } while(hh != h0); }
            dend.push_back(cut_key(P, Rz, dcuts[k], true));
          }
          const std::array<Key, 3> dend_key = {{Key{}, dend[kb], dend[kc]}};
          std::vector<int> dbits = {kb, kc};
          Walk x = face_walk(P, abc, dmask, dbits, keys, dist_from, end_cut, dend_key, &D);
          unsigned pr = walk_parity_disk(P, x.nodes, dmask, end_vertex, dend, D);
          for(int it = 0; it < 12 && pr && x.cost < std::numeric_limits<double>::infinity(); ++it) {
            for(int k = 0; k < static_cast<int>(dcuts.size()); ++k)
              if((pr >> k & 1u) && std::find(dbits.begin(), dbits.end(), k) == dbits.end()) dbits.push_back(k);
            x = face_walk(P, abc, dmask, dbits, keys, dist_from, end_cut, dend_key, &D);
            pr = walk_parity_disk(P, x.nodes, dmask, end_vertex, dend, D);
          }
          tdisk = x.cost;
          disk_mask_ptr = dmask;
          disk_end_ptr = dend;
        }
      }
      // Disks at all three corners, pairwise disjoint (the larger one shrunk while two meet).
      double t3 = -1;
      Disk D3[3];
      std::vector<unsigned> mask3;
      const Disk *pb = nullptr, *pc = nullptr;
      std::vector<Key> end3;
      {
        int r[3] = {30, 30, 30}, used[3];
        bool has[3] = {true, true, true};
        for(int i = 0; i < 3; ++i) { has[i] = build_disk(P, abc[i], r[i], D3[i], used[i]); r[i] = used[i]; }
        bool ok = has[0];
        bool separate = false;
        for(int guard = 0; ok && guard < 400; ++guard) {
          int bad_i = -1, bad_j = -1;
          for(int i = 0; i < 3 && bad_i < 0; ++i)
            for(int j = i + 1; j < 3; ++j)
              if(has[i] && has[j] && disks_meet(D3[i], D3[j])) { bad_i = r[i] >= r[j] ? i : j; bad_j = i + j - bad_i; break; }
          if(bad_i < 0) { separate = true; break; }
          if(r[bad_i] - 1 >= 2 && build_disk(P, abc[bad_i], r[bad_i] - 1, D3[bad_i], used[bad_i])) { r[bad_i] = used[bad_i]; continue; }
          // Too close for two disks: b's or c's is dropped (its corner by first steps).
          const int drop = bad_i != 0 ? bad_i : bad_j;
          build_disk(P, abc[bad_i], r[bad_i], D3[bad_i], used[bad_i]);
          has[drop] = false;
        }
        n3_disks += has[1] + has[2];
        if(!ok) ++no3_disk;
        else if(!separate) { ok = false; ++no3_sep; }
        if(ok && !adj) {
          std::vector<char> forb(T.number_of_faces(), 0);
          for(int f = 0; f < T.number_of_faces(); ++f) forb[f] = (has[1] && D3[1].inside[f]) || (has[2] && D3[2].inside[f]);
          const int ncuts = static_cast<int>(cuts.size());
          D3[1].cut_pos.assign(ncuts, -1);
          D3[2].cut_pos.assign(ncuts, -1);
          std::vector<Cut> c3;
          for(int k = 0; k < ncuts && ok; ++k) {
            const Disk* Dz = k == kb && has[1] ? &D3[1] : (k == kc && has[2] ? &D3[2] : nullptr);
            int pa = -1, pz = -1;
            c3.push_back(route_cut_disks(P, D3[0], abc[0], cuts[k].z, Dz, forb, pa, pz));
            if(pa < 0) { ok = false; ++no3_route; }
            D3[0].cut_pos.push_back(pa);
            if(k == kb) D3[1].cut_pos[k] = pz;
            if(k == kc) D3[2].cut_pos[k] = pz;
          }
          if(ok) {
            mask3.assign(P.e0 + 6 * T.number_of_faces(), 0u);
            for(int k = 0; k < ncuts; ++k) {
              add_cut(P, c3[k], k, mask3);
              Ring Rz;
              { int hh = T.vertex_out[c3[k].z], h0 = hh; do { Rz.he.push_back(hh); hh = T.ccw(hh); } while(hh != h0); }
              end3.push_back(cut_key(P, Rz, c3[k], true));
            }
            pb = has[1] ? &D3[1] : nullptr;
            pc = has[2] ? &D3[2] : nullptr;
            const std::array<Key, 3> ek3 = {{Key{}, end3[kb], end3[kc]}};
            std::vector<int> b3 = {kb, kc};
            Walk x = face_walk(P, abc, mask3, b3, keys, dist_from, end_cut, ek3, &D3[0], pb, pc);
            unsigned pr = walk_parity_disk(P, x.nodes, mask3, end_vertex, end3, D3[0], pb, pc, kb, kc);
            for(int it = 0; it < 12 && pr && x.cost < std::numeric_limits<double>::infinity(); ++it) {
              for(int k = 0; k < ncuts; ++k) if((pr >> k & 1u) && std::find(b3.begin(), b3.end(), k) == b3.end()) b3.push_back(k);
              x = face_walk(P, abc, mask3, b3, keys, dist_from, end_cut, ek3, &D3[0], pb, pc);
              pr = walk_parity_disk(P, x.nodes, mask3, end_vertex, end3, D3[0], pb, pc, kb, kc);
            }
            t3 = x.cost;
          }
        }
        if(t3 < 0) ++faces_no3;
      }
      sum3 += adj ? wabc.cost : std::max({wabc.cost, tdisk, t3});
      best_rot[f] = std::max(best_rot[f], adj ? wabc.cost : std::max({wabc.cost, tdisk, t3}));
      sum_disk += adj ? wabc.cost : std::max(wabc.cost, tdisk);
      sum_a += wa.cost;
      if(wabc.cost > root * (1 + 1e-12)) ++faces_raised;
      if(left_abc) ++faces_left;
      // Incumbent's face: the three paths, counterclockwise.
      double inc = 0;
      std::vector<int> cyc;
      bool mapped = r.found;
      for(int k = 0, lh = h; k < 3; ++k, lh = L.next[lh]) {
        const int e = lh >> 1;
        inc += E.path_length(e);
        std::vector<int> p = E.path(e);
        if(lh & 1) std::reverse(p.begin(), p.end());
        for(std::size_t j = (k == 0 ? 0 : 1); j < p.size(); ++j) {
          const int g = g0_node(p[j]);
          if(g < 0) mapped = false;
          cyc.push_back(g);
        }
      }
      int bad_inc = -1;
      if(mapped && wabc.cost > inc * (1 + 1e-9)) ++faces_above_incumbent;
      if(mapped && tdisk >= 0) {
        const std::vector<int> W = disk_part(cyc, D);
        std::vector<int> cr(cyc.rbegin(), cyc.rend());
        const std::vector<int> Wr = disk_part(cr, D);
        ++disk_checked;
        if(walk_parity_disk(P, W, disk_mask_ptr, end_vertex, disk_end_ptr, D)) ++disk_wrong;
        if(walk_parity_disk(P, Wr, disk_mask_ptr, end_vertex, disk_end_ptr, D) & other_mask) ++disk_rev_caught;
        if(tdisk > inc * (1 + 1e-9)) ++disk_above;
      }
      if(mapped && t3 >= 0) {
        std::vector<int> cr(cyc.rbegin(), cyc.rend());
        std::vector<int> W = disk_part(cyc, D3[0]), Wr = disk_part(cr, D3[0]);
        if(pb) { W = cut_corner(W, abc[1], *pb); Wr = cut_corner(Wr, abc[1], *pb); }
        if(pc) { W = cut_corner(W, abc[2], *pc); Wr = cut_corner(Wr, abc[2], *pc); }
        ++d3_checked;
        if(walk_parity_disk(P, W, mask3, end_vertex, end3, D3[0], pb, pc, kb, kc)) ++d3_wrong;
        // Reversed, c comes first: its disk is the first separator.
        if(walk_parity_disk(P, Wr, mask3, end_vertex, end3, D3[0], pc, pb, kc, kb) & other_mask) ++d3_rev;
        if(t3 > inc * (1 + 1e-9)) ++d3_above;
      }
      if(mapped) {
        // The same walk reversed bounds its landmark-free disk on the right: the check must see it.
        std::vector<int> rev(cyc.rbegin(), cyc.rend());
        const unsigned pr = walk_parity(P, rev, mask, keys, end_vertex, end_keys) & other_mask;
        if(pr) ++faces_reversed_caught;
      }
      if(mapped) { ++faces_inc_checked; bad_inc = __builtin_popcount(walk_parity(P, cyc, mask, keys, end_vertex, end_keys)); if(bad_inc) ++faces_bad_inc; }
      (bad_root ? excess_wrong : excess_ok) += inc - root;
      sum_root += adj ? std::min(root, wabc.cost) : root; sum_bound += wabc.cost; sum_inc += inc;
      per_face << "  face " << f << " root " << root << " wrong-side landmarks " << bad_root << " (b, c: " << bad_root_bc << ") T_a " << wa.cost
               << " (left " << __builtin_popcount(left_a) << ") T_abc " << wabc.cost << " (left " << __builtin_popcount(left_abc) << ")" << " incumbent " << inc << " incumbent wrong " << bad_inc << "\n";
    }
    std::cout << std::setprecision(7) << name << ": candidate bound (sum of shortest triangles / 2) " << sum_root / 2
              << " [bnb root_candidate " << r.root_candidate_bound << "], root floor " << floor << " (rot " << r.root_rotation_bound << ", lag "
              << r.root_lagrangian_bound << "), corner a only " << sum_a / 2 << " (" << std::setprecision(4) << 100 * (sum_a / 2 / floor - 1) << "% over floor), corners a b c " << std::setprecision(7) << sum_bound / 2 << " (" << std::setprecision(4)
              << 100 * (sum_bound / 2 / floor - 1) << "% over floor; with a's disk " << std::setprecision(7) << sum_disk / 2 << " (" << std::setprecision(4) << 100 * (sum_disk / 2 / floor - 1) << "% over floor, disk check: faces " << disk_checked << " wrong " << disk_wrong << " below " << disk_above << " reversed caught " << disk_rev_caught << "); disks at a, b, c " << std::setprecision(7) << sum3 / 2 << " (" << std::setprecision(4) << 100 * (sum3 / 2 / floor - 1) << "% over floor, faces without " << faces_no3 << " [no disk " << no3_disk << ", not separated " << no3_sep << ", no route " << no3_route << ", disks at b, c " << n3_disks << "]" << ", check: faces " << d3_checked << " wrong " << d3_wrong << " below " << d3_above << " reversed caught " << d3_rev << "), " << 100 * (sum_bound / 2 / (sum_root / 2) - 1) << "% over candidates), incumbent "
              << std::setprecision(7) << r.cost << " [faces/2 " << sum_inc / 2 << "] lb " << r.lower_bound << "; faces with wrong-side landmarks at root "
              << faces_bad_root << "/" << L.number_of_faces() << " (all others wrong: " << faces_all_wrong << "), incumbent perimeter minus shortest triangle: those faces " << excess_wrong << ", the others " << excess_ok << ", raised " << faces_raised << ", incumbent faces checked " << faces_inc_checked
              << " wrong " << faces_bad_inc << " below the relaxation " << faces_above_incumbent << " reversed and caught " << faces_reversed_caught << ", degenerate " << degenerate << ", faces with adjacent landmarks (unconstrained distances used) " << adjacent << ", relaxed walks using a node or triangle twice " << faces_repeat << " (raised ones " << faces_raised_repeat << ")" << ", relaxed walks still violating a parity (cap reached) " << faces_left << "\n" << per_face.str() << std::flush;
    if(rotations > 1) {
      double best = 0;
      for(double x : best_rot) best += x;
      std::cout << std::setprecision(7) << name << ": best corner as a, per face: " << best / 2 << " (" << std::setprecision(4) << 100 * (best / 2 / floor - 1)
                << "% over floor)\n" << std::flush;
    }
  }
  return 0;
}
