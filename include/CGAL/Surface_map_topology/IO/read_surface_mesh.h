// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading meshes with precise error messages. OFF and OBJ are parsed here, line by line, so
// that a malformed file is reported with its line number; PLY and STL go through CGAL's
// readers. The polygons are checked (indices, finite coordinates, orientation, manifold edges
// and vertices) before the user's mesh is built, because CGAL's soup-to-mesh conversion has
// preconditions that must not be violated by user files.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_IO_READ_SURFACE_MESH_H
#define CGAL_SURFACE_MAP_TOPOLOGY_IO_READ_SURFACE_MESH_H

#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/internal/Indexed_mesh.h>
#include <CGAL/Surface_map_topology/topology.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cerrno>
#include <limits>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {
namespace IO {

/// \ingroup PkgSurfaceMapTopologyIO
/// A polygon soup as read from a file: points and polygons given by 0-based point indices.
struct Polygon_soup {
  /// The point coordinates.
  std::vector<std::array<double, 3>> points;
  /// The polygons, as 0-based point indices.
  std::vector<std::vector<int>> polygons;
};

namespace internal {

inline std::string lower_extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  if(dot == std::string::npos) return std::string();
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

inline std::string at_line(const std::string& path, std::size_t line) {
  std::ostringstream s;
  s << path << ":" << line << ": ";
  return s.str();
}

// Parses a real number; accepts what strtod accepts (so "nan" and "inf" are read and then
// rejected by the finiteness check with a message that names the vertex).
inline bool parse_double(const std::string& token, double& value) {
  if(token.empty()) return false;
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size();
}

// Parses an integer; fails on overflow (strtol would clamp it silently).
inline bool parse_int(const std::string& token, long& value) {
  if(token.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtol(token.c_str(), &end, 10);
  return end == token.c_str() + token.size() && errno != ERANGE;
}

// Reads the next line that is not blank or a comment; returns false at the end of the file.
inline bool next_content_line(std::istream& in, std::string& line, std::size_t& number) {
  while(std::getline(in, line)) {
    ++number;
    const std::size_t hash = line.find('#');
    if(hash != std::string::npos) line.erase(hash);
    // Content means a character that is not white space of any kind (\f and \v included),
    // so that tokens() of a content line is never empty.
    if(std::any_of(line.begin(), line.end(), [](unsigned char c) { return !std::isspace(c); })) return true;
  }
  return false;
}

inline std::vector<std::string> tokens(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> t;
  for(std::string w; s >> w;) t.push_back(w);
  return t;
}

inline void read_point(const std::vector<std::string>& t, std::size_t first, const std::string& where,
                       std::array<double, 3>& p) {
  if(t.size() < first + 3) throw File_error(where + "expected three coordinates");
  for(int c = 0; c < 3; ++c)
    if(!parse_double(t[first + c], p[c])) throw File_error(where + "cannot read coordinate '" + t[first + c] + "'");
}

inline Polygon_soup read_off(std::istream& in, const std::string& path) {
  Polygon_soup soup;
  std::string line;
  std::size_t n = 0;
  if(!next_content_line(in, line, n)) throw File_error(path + ": file is empty");
  std::vector<std::string> t = tokens(line);
  if(t[0] != "OFF" && t[0] != "COFF" && t[0] != "NOFF" && t[0] != "CNOFF")
    throw File_error(at_line(path, n) + "expected the OFF header, found '" + t[0] + "'");
  t.erase(t.begin());
  if(t.empty()) {
    if(!next_content_line(in, line, n)) throw File_error(at_line(path, n) + "missing vertex and face counts");
    t = tokens(line);
  }
  long nv = 0, nf = 0;
  if(t.size() < 2 || !parse_int(t[0], nv) || !parse_int(t[1], nf) || nv < 0 || nf < 0)
    throw File_error(at_line(path, n) + "expected 'vertices faces edges' counts");
  if(nv > std::numeric_limits<int>::max() || nf > std::numeric_limits<int>::max())
    throw File_error(at_line(path, n) + "vertex or face count too large");
  // Storage grows with what is actually read: a header must not make us allocate terabytes.
  constexpr long chunk = 1 << 20;
  soup.points.reserve(static_cast<std::size_t>(std::min(nv, chunk)));
  for(long v = 0; v < nv; ++v) {
    if(!next_content_line(in, line, n)) {
      std::ostringstream s;
      s << path << ": file ends after " << v << " of " << nv << " vertices";
      throw File_error(s.str());
    }
    soup.points.emplace_back();
    read_point(tokens(line), 0, at_line(path, n), soup.points.back());
  }
  soup.polygons.reserve(static_cast<std::size_t>(std::min(nf, chunk)));
  for(long f = 0; f < nf; ++f) {
    if(!next_content_line(in, line, n)) {
      std::ostringstream s;
      s << path << ": file ends after " << f << " of " << nf << " faces";
      throw File_error(s.str());
    }
    t = tokens(line);
    long k = 0;
    if(!parse_int(t[0], k) || k < 3 || t.size() < static_cast<std::size_t>(k) + 1)
      throw File_error(at_line(path, n) + "expected a face: a vertex count of at least 3 and that many indices");
    soup.polygons.emplace_back();
    auto& polygon = soup.polygons.back();
    for(long i = 1; i <= k; ++i) {
      long index = 0;
      if(!parse_int(t[i], index)) throw File_error(at_line(path, n) + "cannot read vertex index '" + t[i] + "'");
      if(index < 0 || index >= nv) {
        std::ostringstream s;
        s << at_line(path, n) << "vertex index " << index << " out of range [0, " << nv << ")";
        throw File_error(s.str());
      }
      polygon.push_back(static_cast<int>(index));
    }
  }
  return soup;
}

inline Polygon_soup read_obj(std::istream& in, const std::string& path) {
  Polygon_soup soup;
  std::string line;
  std::size_t n = 0;
  std::vector<std::pair<std::size_t, std::vector<long>>> faces; // line, raw indices
  while(next_content_line(in, line, n)) {
    const std::vector<std::string> t = tokens(line);
    if(t[0] == "v") {
      soup.points.emplace_back();
      read_point(t, 1, at_line(path, n), soup.points.back());
    } else if(t[0] == "f") {
      if(t.size() < 4) throw File_error(at_line(path, n) + "a face needs at least 3 vertices");
      std::vector<long> face;
      for(std::size_t i = 1; i < t.size(); ++i) {
        long index = 0;
        if(!parse_int(t[i].substr(0, t[i].find('/')), index) || index == 0)
          throw File_error(at_line(path, n) + "cannot read vertex index '" + t[i] + "'");
        face.push_back(index);
      }
      faces.emplace_back(n, std::move(face));
    }
  }
  if(soup.points.empty() && faces.empty()) throw File_error(path + ": file has no vertices and no faces");
  const long nv = static_cast<long>(soup.points.size());
  for(const auto& [line_number, face] : faces) {
    std::vector<int> polygon;
    for(long index : face) {
      const long i = index > 0 ? index - 1 : nv + index; // OBJ: 1-based, negative = relative
      if(i < 0 || i >= nv) {
        std::ostringstream s;
        s << at_line(path, line_number) << "vertex index " << index << " out of range (file has " << nv
          << " vertices)";
        throw File_error(s.str());
      }
      polygon.push_back(static_cast<int>(i));
    }
    soup.polygons.push_back(std::move(polygon));
  }
  return soup;
}

inline Polygon_soup read_with_cgal(const std::string& path) {
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  if(!CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false)))
    throw File_error(path + ": not a valid " + lower_extension(path) + " file");
  Polygon_soup soup;
  for(const Point& p : points) soup.points.push_back({p.x(), p.y(), p.z()});
  for(const auto& polygon : polygons) {
    std::vector<int> q;
    for(std::size_t i : polygon) {
      if(i >= points.size()) throw File_error(path + ": vertex index out of range");
      q.push_back(static_cast<int>(i));
    }
    soup.polygons.push_back(std::move(q));
  }
  return soup;
}

// CGAL 5.5's point map for OpenMesh rounds coordinates to float on put(); meshes that offer
// OpenMesh's set_point() get the exact coordinates written again through it.
template <class Graph>
auto rewrite_point_exactly(Graph& g, typename boost::graph_traits<Graph>::vertex_descriptor v,
                           const std::array<double, 3>& p, int)
    -> decltype(g.set_point(v, typename Graph::Point(p[0], p[1], p[2])), void()) {
  g.set_point(v, typename Graph::Point(p[0], p[1], p[2]));
}
template <class Graph>
void rewrite_point_exactly(Graph&, typename boost::graph_traits<Graph>::vertex_descriptor, const std::array<double, 3>&,
                           long) {}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyIO
/// Reads a polygon soup from an OFF, OBJ, PLY or STL file. Throws `File_error` naming the file
/// (and the line, for OFF and OBJ) when it is missing, empty or malformed.
/// \param path the mesh file; the format is chosen by the extension
/// \return the soup, in file order
/// Complexity: linear in the file size.
inline Polygon_soup read_polygon_soup(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if(!in) throw File_error(path + ": cannot open file");
  if(in.peek() == std::ifstream::traits_type::eof()) throw File_error(path + ": file is empty");
  const std::string ext = internal::lower_extension(path);
  if(ext == "off") return internal::read_off(in, path);
  if(ext == "obj") return internal::read_obj(in, path);
  if(ext == "ply" || ext == "stl") return internal::read_with_cgal(path);
  throw File_error(path + ": unsupported mesh format '" + ext + "' (expected off, obj, ply or stl)");
}

/// \ingroup PkgSurfaceMapTopologyIO
/// Checks a polygon soup: finite coordinates, indices in range, no degenerate face, every edge
/// used at most twice and in opposite directions, manifold vertices. Throws `Invalid_mesh`
/// naming the file, the face, the vertex or the edge. Returns the indexed mesh of the soup.
/// \param soup the soup
/// \param path the file name used in the messages
/// \return the indexed mesh, vertices in soup order
inline Surface_map_topology::internal::Indexed_mesh check_polygon_soup(const Polygon_soup& soup,
                                                                       const std::string& path) {
  auto m = Surface_map_topology::internal::build_indexed_mesh(soup.points, soup.polygons, false, path + ": ");
  if(m.diagnostics.non_manifold_vertices > 0) {
    std::ostringstream s;
    s << path << ": vertex " << m.diagnostics.first_non_manifold_vertex << " is non-manifold ("
      << m.diagnostics.non_manifold_vertices << " such vertices)";
    throw Invalid_mesh(s.str());
  }
  return m;
}

namespace internal {

// Builds `g` from a checked soup, keeping the soup's vertex order and its exact coordinates.
template <class FaceGraph>
void soup_to_face_graph(Polygon_soup& soup, FaceGraph& g, bool triangulate) {
  if(triangulate) soup.polygons = Surface_map_topology::internal::fan_triangulate(soup.polygons);
  using Point = typename boost::property_traits<
      typename boost::property_map<FaceGraph, CGAL::vertex_point_t>::type>::value_type;
  std::vector<Point> points;
  points.reserve(soup.points.size());
  for(const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
  CGAL::clear(g);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, soup.polygons, g);
  std::size_t i = 0;
  for(auto v : vertices(g)) rewrite_point_exactly(g, v, soup.points[i++], 0);
}

} // namespace internal

/// \ingroup PkgSurfaceMapTopologyIO
/// Reads a surface mesh from `path` into `g` (any model of `MutableFaceGraph` with a vertex
/// point map), keeping the file's vertex order, so that vertex indices of the file are the
/// indices of the mesh (maps and landmark files refer to them). Isolated vertices are kept.
/// With `triangulate`, polygons are split into triangle fans from their first vertex (as
/// OpenMesh does), which changes face indices but never vertex indices.
/// Throws `File_error` or `Invalid_mesh` with a precise message; `g` is left empty then.
/// \tparam FaceGraph a model of `MutableFaceGraph` whose vertex point map has a point type
///         constructible from three doubles
/// \param path the file (OFF, OBJ, PLY or STL, by its extension)
/// \param g the mesh to fill (cleared first)
/// \param triangulate split polygons into triangle fans
/// Complexity: O(n log n) for a file of n vertices and faces.
template <class FaceGraph>
void read_surface_mesh(const std::string& path, FaceGraph& g, bool triangulate = false) {
  Polygon_soup soup = read_polygon_soup(path);
  check_polygon_soup(soup, path);
  internal::soup_to_face_graph(soup, g, triangulate);
}

/// \ingroup PkgSurfaceMapTopologyIO
/// Like `read_surface_mesh()`, and also requires a closed, connected, manifold surface (the
/// input of the homology algorithms, thesis 2.2): otherwise throws `Invalid_mesh` whose
/// message starts with the file name, for example `a.off: mesh has 2 connected components;
/// homology basis needs a connected surface`. Duplicated vertices that open the surface are
/// named as such (their indices), not as a boundary.
/// \tparam FaceGraph as for `read_surface_mesh()`
/// \param path the file (OFF, OBJ, PLY or STL)
/// \param g the mesh to fill (cleared first; left empty on error)
/// \param needed_by what needs the closed surface, for the message (for example "homology basis")
/// \param triangulate split polygons into triangle fans (otherwise polygon faces are accepted)
/// Complexity: O(n log n) for a file of n vertices and faces.
template <class FaceGraph>
void read_closed_surface_mesh(const std::string& path, FaceGraph& g, const std::string& needed_by,
                              bool triangulate = false) {
  Polygon_soup soup = read_polygon_soup(path);
  const auto indexed = check_polygon_soup(soup, path);
  CGAL::clear(g);
  Surface_map_topology::internal::require_closed_surface(indexed, needed_by, path + ": ", false);
  internal::soup_to_face_graph(soup, g, triangulate);
}

} // namespace IO
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_IO_READ_SURFACE_MESH_H
