// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fixed layout-embedding problem of the layout harnesses: a tetrahedron layout on a
// once-subdivided octahedron projected to the unit sphere (18 vertices, 32 triangles),
// landmarks by position. make_layout_seeds.cpp writes an embedding of it as seeds.
#ifndef SMT_FUZZ_LAYOUT_H
#define SMT_FUZZ_LAYOUT_H

#include "fuzz_common.h"

#include <CGAL/Surface_map_topology/IO/layout_embedding_io.h>
#include <CGAL/Surface_map_topology/Layout_embedding.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <map>
#include <utility>

namespace smt_fuzz {

using Kernel_point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
using Fuzz_mesh = CGAL::Surface_mesh<Kernel_point>;

inline Fuzz_mesh mesh_of(const std::vector<std::array<double, 3>>& pts, const std::vector<std::vector<int>>& faces) {
  std::vector<Kernel_point> points;
  for(const auto& p : pts) points.emplace_back(p[0], p[1], p[2]);
  Fuzz_mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, m);
  return m;
}

/// The octahedron with every triangle split in four, vertices projected to the unit sphere.
inline Fuzz_mesh layout_target() {
  std::vector<std::array<double, 3>> pts = octahedron_points();
  std::vector<std::vector<int>> faces;
  std::map<std::pair<int, int>, int> mid;
  auto midpoint = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    auto it = mid.find(key);
    if(it != mid.end()) return it->second;
    std::array<double, 3> p;
    for(int c = 0; c < 3; ++c) p[c] = (pts[a][c] + pts[b][c]) / 2;
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for(double& x : p) x /= r;
    pts.push_back(p);
    return mid[key] = static_cast<int>(pts.size()) - 1;
  };
  for(const auto& f : octahedron_faces()) {
    const int a = f[0], b = f[1], c = f[2];
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    faces.push_back({a, ab, ca});
    faces.push_back({ab, b, bc});
    faces.push_back({ca, bc, c});
    faces.push_back({ab, bc, ca});
  }
  return mesh_of(pts, faces);
}

/// The tetrahedron layout of test/Surface_map_topology/data/layouts/tetrahedron.off.
inline Fuzz_mesh layout_tetrahedron() {
  const double s = 0.57735026918962584;
  return mesh_of({{s, s, s}, {s, -s, -s}, {-s, s, -s}, {-s, -s, s}}, {{0, 1, 2}, {3, 1, 0}, {0, 2, 3}, {3, 2, 1}});
}

/// The empty embedding M_0 of the fixed problem.
inline const CGAL::Surface_map_topology::Layout_embedding& layout_problem() {
  namespace SMT = CGAL::Surface_map_topology;
  static const SMT::Layout_embedding M0 = [] {
    const Fuzz_mesh target = layout_target();
    const Fuzz_mesh layout = layout_tetrahedron();
    return SMT::make_layout_embedding(target, layout, SMT::match_landmarks_by_position(target, layout));
  }();
  return M0;
}

} // namespace smt_fuzz

#endif // SMT_FUZZ_LAYOUT_H
