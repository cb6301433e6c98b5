// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer harness: the mesh validation entry point internal::build_indexed_mesh() on
// arbitrary polygon soups (decoded from the bytes, see decode()), then summarize(),
// require_closed_surface(), and, for soups it accepts as manifold, analyze_topology() on a
// CGAL::Surface_mesh built from the same soup, which must agree.
#include "fuzz_mesh.h"

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <cmath>
#include <limits>

namespace {

namespace SMT = CGAL::Surface_map_topology;

// Byte layout: [flags] [number of points] [3 bytes per point] then polygons as
// [length] [length index bytes]... Coordinates are small multiples of 1/8, or NaN, infinities,
// huge, -0 and denormals; indices are mostly in range, sometimes -1, n, INT_MAX, INT_MIN.
struct Decoded {
  bool triangulate = false;
  std::vector<SMT::internal::Point> points;
  std::vector<std::vector<int>> polygons;
};

double coordinate(std::uint8_t b) {
  switch(b) {
    case 250: return std::numeric_limits<double>::quiet_NaN();
    case 251: return std::numeric_limits<double>::infinity();
    case 252: return -std::numeric_limits<double>::infinity();
    case 253: return 1e308;
    case 254: return -0.0;
    case 255: return std::numeric_limits<double>::denorm_min();
    default: return (static_cast<int>(b) - 125) / 8.0;
  }
}

int index(std::uint8_t b, int n) {
  switch(b) {
    case 250: return -1;
    case 251: return n;
    case 252: return n + 1;
    case 253: return std::numeric_limits<int>::max();
    case 254: return std::numeric_limits<int>::min();
    case 255: return -2;
    default: return n > 0 ? b % n : b;
  }
}

Decoded decode(const std::uint8_t* data, std::size_t size) {
  Decoded d;
  std::size_t i = 0;
  auto next = [&](std::uint8_t& b) { if(i >= size) return false; b = data[i++]; return true; };
  std::uint8_t b = 0;
  if(!next(b)) return d;
  d.triangulate = b & 1;
  if(!next(b)) return d;
  const int n = b % 128;
  for(int v = 0; v < n; ++v) {
    SMT::internal::Point p{0, 0, 0};
    for(int c = 0; c < 3; ++c) { std::uint8_t x = 0; if(next(x)) p[c] = coordinate(x); }
    d.points.push_back(p);
  }
  while(next(b)) {
    const int length = b % 9;
    std::vector<int> polygon;
    for(int k = 0; k < length && next(b); ++k) polygon.push_back(index(b, n));
    d.polygons.push_back(std::move(polygon));
  }
  return d;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if(size > 16 * 1024) return 0;
  const Decoded d = decode(data, size);
  return smt_fuzz::run([&] {
    const SMT::internal::Indexed_mesh m = SMT::internal::build_indexed_mesh(d.points, d.polygons, d.triangulate, "soup: ");
    smt_fuzz::check_indexed_mesh(m);
    const SMT::Topology_summary s = SMT::internal::summarize(m);
    if(d.triangulate) SMT_FUZZ_CHECK(s.is_triangle_mesh());
    bool closed = true;
    try {
      SMT::internal::require_closed_surface(m, "fuzzing", "soup: ", true);
    } catch(const SMT::Invalid_mesh&) {
      closed = false;
    }
    if(closed) SMT_FUZZ_CHECK(s.is_closed() && s.is_connected() && s.is_manifold() && s.genus >= 0);
    if(m.diagnostics.non_manifold_vertices != 0) return;
    // Same soup as a CGAL::Surface_mesh: the validation must have ensured that CGAL's
    // preconditions hold, and the FaceGraph entry point must agree.
    using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
    std::vector<Point> points;
    for(const auto& p : d.points) points.emplace_back(p[0], p[1], p[2]);
    // Triangulated exactly as build_indexed_mesh() does: fans from each polygon's smallest index.
    std::vector<std::vector<int>> polygons = d.polygons;
    if(d.triangulate) {
      for(auto& p : polygons) SMT::internal::rotate_to_smallest(p);
      polygons = SMT::internal::fan_triangulate(polygons);
    }
    SMT_FUZZ_CHECK(CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons));
    CGAL::Surface_mesh<Point> sm;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, sm);
    const SMT::Topology_summary t = SMT::analyze_topology(sm);
    SMT_FUZZ_CHECK(t.vertices == s.vertices && t.edges == s.edges && t.faces == s.faces);
    SMT_FUZZ_CHECK(t.boundary_edges == s.boundary_edges && t.boundary_cycles == s.boundary_cycles);
    SMT_FUZZ_CHECK(t.components == s.components && t.genus == s.genus);
  });
}
