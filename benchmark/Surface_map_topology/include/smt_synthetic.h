// Synthetic inputs for the homology-inference benchmarks: closed surfaces of any genus (the
// boundary of a voxel plate with g holes) and degradations of vertex-to-point maps following
// the protocol of thesis 5.5.2 (geodesic noise, outliers, sparsity).
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef SMT_SYNTHETIC_H
#define SMT_SYNTHETIC_H

#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/internal/Indexed_mesh.h>
#include <CGAL/Surface_map_topology/surface_maps.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <vector>

namespace smt_synthetic {

namespace SMT = CGAL::Surface_map_topology;

/// Boundary of a plate of (2g+1) x 3 cells with g square holes, each cell made of s^3 voxels,
/// as a closed triangle soup of genus g (cells never touch only along an edge or a corner, so
/// the boundary is a manifold).
inline SMT::IO::Polygon_soup genus_plate(int g, int s) {
  const int nx = (2 * g + 1) * s, ny = 3 * s, nz = s;
  auto solid = [&](int x, int y, int z) {
    if(x < 0 || y < 0 || z < 0 || x >= nx || y >= ny || z >= nz) return false;
    const int cx = x / s, cy = y / s;
    return !(cy == 1 && cx % 2 == 1);
  };
  SMT::IO::Polygon_soup soup;
  std::map<std::array<int, 3>, int> index;
  auto vertex = [&](int x, int y, int z) {
    auto [it, inserted] = index.emplace(std::array<int, 3>{x, y, z}, static_cast<int>(soup.points.size()));
    if(inserted) soup.points.push_back({double(x) / s, double(y) / s, double(z) / s});
    return it->second;
  };
  // Each boundary face of a solid voxel, as a quad oriented outward, split into two triangles.
  const int dirs[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for(int x = 0; x < nx; ++x)
    for(int y = 0; y < ny; ++y)
      for(int z = 0; z < nz; ++z) {
        if(!solid(x, y, z)) continue;
        for(const auto& d : dirs) {
          if(solid(x + d[0], y + d[1], z + d[2])) continue;
          const int axis = d[0] ? 0 : (d[1] ? 1 : 2);
          const int sign = d[0] + d[1] + d[2];
          const int u = (axis + 1) % 3, v = (axis + 2) % 3;
          std::array<int, 3> base{x, y, z};
          if(sign > 0) base[axis] += 1;
          std::array<std::array<int, 3>, 4> c;
          for(int k = 0; k < 4; ++k) {
            c[k] = base;
            c[k][u] += (k == 1 || k == 2);
            c[k][v] += (k >= 2);
          }
          // (u, v, axis) is a right-handed frame: corners 0,1,2,3 run counterclockwise seen
          // from +axis; reverse them for faces looking along -axis.
          int q[4];
          for(int k = 0; k < 4; ++k) q[k] = vertex(c[k][0], c[k][1], c[k][2]);
          if(sign > 0) {
            soup.polygons.push_back({q[0], q[1], q[2]});
            soup.polygons.push_back({q[0], q[2], q[3]});
          } else {
            soup.polygons.push_back({q[0], q[2], q[1]});
            soup.polygons.push_back({q[0], q[3], q[2]});
          }
        }
      }
  return soup;
}

inline double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

inline double bounding_box_diagonal(const SMT::internal::Indexed_mesh& m) {
  std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for(const auto& p : m.points)
    for(int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], p[c]), hi[c] = std::max(hi[c], p[c]);
  return distance(lo, hi);
}

/// The target vertex with the largest barycentric weight of a mapped point.
inline int nearest_vertex(const SMT::internal::Indexed_mesh& m, const SMT::Barycentric_point& p) {
  const int h = m.find_halfedge(p.from, p.to);
  const int third = m.target(m.next(h));
  const double w_from = 1 - p.alpha - p.beta;
  if(p.alpha >= p.beta && p.alpha >= w_from) return p.to;
  return p.beta >= w_from ? third : p.from;
}

inline SMT::Barycentric_point at_vertex(const SMT::internal::Indexed_mesh& m, int w) {
  const int h = SMT::internal::Indexed_mesh::opposite(m.out_halfedge[w]);
  return SMT::Barycentric_point{m.source(h), w, 1.0, 0.0};
}

/// Geodesic noise: every mapped point moves, along the edges of the target, away from where it
/// was, until its Euclidean displacement reaches a target drawn uniformly from [0, 2 level D]
/// (D = bounding-box diagonal), so the mean requested displacement is level * D. Returns the
/// measured mean displacement as a fraction of D.
inline double add_geodesic_noise(const SMT::internal::Indexed_mesh& m, std::vector<SMT::Barycentric_point>& points,
                                 double level, std::mt19937& random) {
  const double diagonal = bounding_box_diagonal(m);
  std::uniform_real_distribution<double> goal(0.0, 2.0 * level * diagonal);
  double total = 0;
  std::size_t moved = 0;
  for(auto& p : points) {
    if(!p.is_mapped()) continue;
    const int start = nearest_vertex(m, p);
    const double wanted = goal(random);
    int v = start;
    double reached = 0;
    while(reached < wanted) { // step to a random neighbour farther from the start
      std::vector<int> farther;
      const int first = m.out_halfedge[v];
      int h = first;
      do {
        if(distance(m.points[m.target(h)], m.points[start]) > reached) farther.push_back(m.target(h));
        h = m.cw_rotated(h);
      } while(h != first);
      if(farther.empty()) break;
      v = farther[std::uniform_int_distribution<std::size_t>(0, farther.size() - 1)(random)];
      reached = distance(m.points[v], m.points[start]);
    }
    p = at_vertex(m, v);
    total += reached;
    ++moved;
  }
  return moved ? total / moved / diagonal : 0.0;
}

/// Outliers: a fraction of the mapped points is permuted randomly among themselves.
inline void add_outliers(std::vector<SMT::Barycentric_point>& points, double fraction, std::mt19937& random) {
  std::vector<std::size_t> mapped;
  for(std::size_t v = 0; v < points.size(); ++v)
    if(points[v].is_mapped()) mapped.push_back(v);
  std::shuffle(mapped.begin(), mapped.end(), random);
  mapped.resize(static_cast<std::size_t>(std::llround(fraction * mapped.size())));
  std::vector<SMT::Barycentric_point> moved;
  for(std::size_t v : mapped) moved.push_back(points[v]);
  std::shuffle(moved.begin(), moved.end(), random);
  for(std::size_t k = 0; k < mapped.size(); ++k) points[mapped[k]] = moved[k];
}

/// Sparsity: keep `count` randomly chosen mapped points, unmap the others.
inline void keep_samples(std::vector<SMT::Barycentric_point>& points, std::size_t count, std::mt19937& random) {
  std::vector<std::size_t> mapped;
  for(std::size_t v = 0; v < points.size(); ++v)
    if(points[v].is_mapped()) mapped.push_back(v);
  std::shuffle(mapped.begin(), mapped.end(), random);
  for(std::size_t k = count; k < mapped.size(); ++k) points[mapped[k]] = SMT::Barycentric_point();
}

} // namespace smt_synthetic

#endif // SMT_SYNTHETIC_H
