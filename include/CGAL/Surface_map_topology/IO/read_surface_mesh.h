// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading meshes with precise error messages. OFF and OBJ are parsed here, line by line, so
// that a malformed file is reported with its line number; so is PLY (ASCII and binary: CGAL's
// reader trusts its counts); STL goes through CGAL's reader. The polygons are checked (indices,
// finite coordinates, orientation, manifold edges and vertices) before the user's mesh is built,
// because CGAL's soup-to-mesh conversion has preconditions that must not be violated by user
// files.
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
#include <map>
#include <cctype>
#include <cstdint>
#include <cstring>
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

// ---- PLY (ASCII and binary), read here rather than by CGAL's reader: CGAL 5.5 sizes a face's
// index list by the count the file gives before reading it (`property list uint ...` with a
// count of 4e9 allocates 16 GB: std::bad_alloc) and runs through the item count of an element
// that has no properties (`element junk 99999999999` loops for minutes). Here storage grows
// only with what is actually read, and every count is checked against the data that follows.

struct Ply_property {
  std::string name;
  std::string type;        // scalar type, or the item type of a list
  std::string count_type;  // empty for a scalar
};

struct Ply_element {
  std::string name;
  long count = 0;
  std::size_t line = 0;    // header line, for messages
  std::vector<Ply_property> properties;
};

// Size in bytes of a PLY scalar type (both the PLY 1.0 names and the sized aliases); 0 if unknown.
inline int ply_type_size(const std::string& t) {
  if(t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if(t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if(t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if(t == "double" || t == "float64") return 8;
  return 0;
}
inline bool ply_is_float(const std::string& t) { return t == "float" || t == "float32" || t == "double" || t == "float64"; }
inline bool ply_is_signed(const std::string& t) { return t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32"; }

// Reads the values of a PLY body, ASCII (tokens, with line numbers) or binary (either byte order).
class Ply_values {
public:
  Ply_values(std::istream& in, const std::string& path, int format, std::size_t header_lines)
      : in_(in), path_(path), format_(format), line_(header_lines) {}

  // The next value of type `type` as a double (exact for every PLY integer type); false at the
  // end of the data. Throws File_error on a token that is not a number of that type.
  bool next(const std::string& type, double& value) {
    if(format_ == 0) return next_token(type, value);
    const int size = ply_type_size(type);
    unsigned char b[8];
    if(!in_.read(reinterpret_cast<char*>(b), size)) return false;
    offset_ += static_cast<std::size_t>(size);
    const bool little = format_ == 1;
    const std::uint16_t probe = 1;
    const bool host_little = *reinterpret_cast<const unsigned char*>(&probe) == 1;
    if(little != host_little) std::reverse(b, b + size);
    value = decode(type, b);
    return true;
  }

  // "file:line: " (ASCII) or "file: byte B of the data: " (binary), for messages.
  std::string where() const {
    if(format_ == 0) return at_line(path_, line_);
    std::ostringstream s;
    s << path_ << ": byte " << offset_ << " of the binary data: ";
    return s.str();
  }

  // True if values remain (ASCII: a token; binary: a byte).
  bool more() {
    if(format_ != 0) return in_.peek() != std::istream::traits_type::eof();
    return fill();
  }

private:
  bool fill() {
    while(at_ == tokens_.size()) {
      if(!next_content_line(in_, text_, line_)) return false;
      tokens_ = tokens(text_);
      at_ = 0;
    }
    return true;
  }
  bool next_token(const std::string& type, double& value) {
    if(!fill()) return false;
    const std::string& t = tokens_[at_++];
    long integer = 0;
    if(ply_is_float(type) ? !parse_double(t, value) : !parse_int(t, integer))
      throw File_error(where() + "expected a PLY " + type + " value, found '" + t + "'");
    if(!ply_is_float(type)) {
      const int bits = 8 * ply_type_size(type);
      const long lo = ply_is_signed(type) ? -(1L << (bits - 1)) : 0;
      const long hi = ply_is_signed(type) ? (1L << (bits - 1)) - 1 : static_cast<long>((1ULL << bits) - 1);
      if(integer < lo || integer > hi) throw File_error(where() + "value " + t + " is out of the range of the PLY type " + type);
      value = static_cast<double>(integer);
    }
    return true;
  }
  template <class T>
  static double as(const unsigned char* b) {
    T v;
    std::memcpy(&v, b, sizeof(T));
    return static_cast<double>(v);
  }
  static double decode(const std::string& t, const unsigned char* b) {
    if(t == "char" || t == "int8") return as<std::int8_t>(b);
    if(t == "uchar" || t == "uint8") return as<std::uint8_t>(b);
    if(t == "short" || t == "int16") return as<std::int16_t>(b);
    if(t == "ushort" || t == "uint16") return as<std::uint16_t>(b);
    if(t == "int" || t == "int32") return as<std::int32_t>(b);
    if(t == "uint" || t == "uint32") return as<std::uint32_t>(b);
    if(t == "float" || t == "float32") return as<float>(b);
    return as<double>(b);
  }

  std::istream& in_;
  const std::string& path_;
  int format_;  // 0 ascii, 1 binary little endian, 2 binary big endian
  std::size_t line_;
  std::size_t offset_ = 0;
  std::string text_;
  std::vector<std::string> tokens_;
  std::size_t at_ = 0;
};

// Reads the PLY header up to `end_header`; returns the format (0 ascii, 1 little, 2 big endian).
inline int read_ply_header(std::istream& in, const std::string& path, std::vector<Ply_element>& elements,
                           std::size_t& line_number) {
  std::string line;
  auto next_line = [&]() {
    if(!std::getline(in, line)) throw File_error(path + ": file ends in the PLY header (no 'end_header' line)");
    ++line_number;
    if(!line.empty() && line.back() == '\r') line.pop_back();
  };
  next_line();
  if(line != "ply") throw File_error(at_line(path, line_number) + "expected 'ply', found '" + line + "'");
  int format = -1;
  for(;;) {
    next_line();
    const std::vector<std::string> t = tokens(line);
    const std::string where = at_line(path, line_number);
    if(t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    if(t[0] == "end_header") break;
    if(t[0] == "format") {
      if(t.size() != 3 || t[2] != "1.0" || (t[1] != "ascii" && t[1] != "binary_little_endian" && t[1] != "binary_big_endian"))
        throw File_error(where + "expected 'format ascii|binary_little_endian|binary_big_endian 1.0', found '" + line + "'");
      format = t[1] == "ascii" ? 0 : t[1] == "binary_little_endian" ? 1 : 2;
    } else if(t[0] == "element") {
      long count = 0;
      if(t.size() != 3 || !parse_int(t[2], count) || count < 0 || count > std::numeric_limits<int>::max())
        throw File_error(where + "expected 'element <name> <count>' with a count in [0, 2^31), found '" + line + "'");
      elements.push_back({t[1], count, line_number, {}});
    } else if(t[0] == "property") {
      if(elements.empty()) throw File_error(where + "property before any element");
      Ply_property p;
      if(t.size() == 5 && t[1] == "list" && ply_type_size(t[2]) > 0 && !ply_is_float(t[2]) && ply_type_size(t[3]) > 0)
        p = {t[4], t[3], t[2]};
      else if(t.size() == 3 && ply_type_size(t[1]) > 0)
        p = {t[2], t[1], ""};
      else
        throw File_error(where + "expected 'property <type> <name>' or 'property list <count type> <type> <name>', found '" + line + "'");
      elements.back().properties.push_back(p);
    } else {
      throw File_error(where + "unknown PLY header line '" + line + "'");
    }
  }
  if(format < 0) throw File_error(path + ": PLY header has no 'format' line");
  return format;
}

inline Polygon_soup read_ply(std::istream& in, const std::string& path) {
  std::vector<Ply_element> elements;
  std::size_t line_number = 0;
  const int format = read_ply_header(in, path, elements, line_number);
  Ply_values values(in, path, format, line_number);
  Polygon_soup soup;
  long num_points = -1;
  bool seen_faces = false;
  for(const Ply_element& e : elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    int coordinate[3] = {-1, -1, -1}, indices = -1;
    for(std::size_t k = 0; k < e.properties.size(); ++k) {
      const Ply_property& p = e.properties[k];
      for(int c = 0; c < 3; ++c)
        if(is_vertex && p.count_type.empty() && p.name == std::string(1, char('x' + c))) coordinate[c] = static_cast<int>(k);
      if(is_face && !p.count_type.empty() && (p.name == "vertex_indices" || p.name == "vertex_index")) indices = static_cast<int>(k);
    }
    if(is_vertex && (coordinate[0] < 0 || coordinate[1] < 0 || coordinate[2] < 0))
      throw File_error(at_line(path, e.line) + "element vertex needs the properties x, y and z");
    if(is_face && indices < 0 && e.count > 0)
      throw File_error(at_line(path, e.line) + "element face needs a list property vertex_indices");
    if(is_face && indices >= 0 && ply_is_float(e.properties[indices].type))
      throw File_error(at_line(path, e.line) + "face vertex indices must have an integer type");
    if((is_vertex && num_points >= 0) || (is_face && seen_faces))
      throw File_error(at_line(path, e.line) + "second element " + e.name);
    if(is_vertex) num_points = e.count;
    seen_faces = seen_faces || is_face;
    // An element without properties has no data: nothing to read, however large its count.
    if(e.properties.empty()) continue;
    for(long item = 0; item < e.count; ++item) {
      if(is_vertex) soup.points.emplace_back();
      if(is_face) soup.polygons.emplace_back();
      for(std::size_t k = 0; k < e.properties.size(); ++k) {
        const Ply_property& p = e.properties[k];
        auto need = [&](const std::string& type, double& v) {
          if(!values.next(type, v)) {
            std::ostringstream s;
            s << path << ": file ends in element " << e.name << " after " << item << " of " << e.count
              << " items (truncated?)";
            throw File_error(s.str());
          }
        };
        double v = 0;
        need(p.count_type.empty() ? p.type : p.count_type, v);
        if(p.count_type.empty()) {
          for(int c = 0; c < 3; ++c)
            if(is_vertex && coordinate[c] == static_cast<int>(k)) soup.points.back()[c] = v;
          continue;
        }
        const std::string where = values.where();
        const long n = static_cast<long>(v);
        if(n < 0) throw File_error(where + "negative list length " + std::to_string(n));
        const bool keep = is_face && indices == static_cast<int>(k);
        if(keep && n < 3) {
          std::ostringstream s;
          s << where << "face " << item << " has " << n << " vertices, at least 3 are needed";
          throw File_error(s.str());
        }
        for(long i = 0; i < n; ++i) {  // one value at a time: the length is not trusted
          if(!values.next(p.type, v)) {
            std::ostringstream s;
            s << path << ": file ends in the list " << p.name << " of item " << item << " of element " << e.name
              << " after " << i << " of the " << n << " values its length announces (truncated?)";
            throw File_error(s.str());
          }
          if(!keep) continue;
          if(v < 0 || v > std::numeric_limits<int>::max()) {
            std::ostringstream s;
            s << values.where() << "face " << item << ": vertex index " << v << " is out of range";
            throw File_error(s.str());
          }
          soup.polygons.back().push_back(static_cast<int>(v));
        }
      }
    }
  }
  if(values.more()) throw File_error(values.where() + "unexpected data after the last element of the PLY header");
  if(num_points < 0) throw File_error(path + ": PLY header has no element vertex");
  for(std::size_t f = 0; f < soup.polygons.size(); ++f)
    for(int i : soup.polygons[f])
      if(i >= num_points) {
        std::ostringstream s;
        s << path << ": face " << f << ": vertex index " << i << " out of range (file has " << num_points << " vertices)";
        throw File_error(s.str());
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
  if(ext == "ply") return internal::read_ply(in, path);
  if(ext == "stl") return internal::read_with_cgal(path);
  throw File_error(path + ": unsupported mesh format '" + ext + "' (expected off, obj, ply or stl)");
}

/// \ingroup PkgSurfaceMapTopologyIO
/// Checks a polygon soup: finite coordinates, indices in range, no degenerate face, every edge
/// used at most twice and in opposite directions, manifold vertices. Throws `Invalid_mesh`
/// naming the file, the face, the vertex or the edge. Returns the indexed mesh of the soup.
/// \param soup the soup
/// \param path the file name used in the messages
/// \return the indexed mesh, vertices in soup order
/// Complexity: expected O(total polygon size) (edges found through a hash table).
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

// A fan from the first vertex adds the diagonals (p[0], p[i]), 2 <= i <= k-2, of a k-gon. The
// fan of a checked soup is a polygon mesh again exactly when every diagonal is a new edge: one
// that is already an edge (or a diagonal of another face) would then bound three or four
// triangles, which CGAL's soup-to-mesh conversion has as a precondition violation (found by
// fuzz_mesh_obj: faces `f 1 3 2` and `f 1 2 3 4` share the fan diagonal (0, 2)).
inline void check_fan_triangulation(const Polygon_soup& soup, const std::string& path) {
  std::map<std::uint64_t, std::size_t> edge_face; // undirected edge -> a face having it
  for(std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const auto& p = soup.polygons[f];
    for(std::size_t i = 0; i < p.size(); ++i)
      edge_face.emplace(Surface_map_topology::internal::edge_key(p[i], p[(i + 1) % p.size()]), f);
  }
  std::map<std::uint64_t, std::size_t> diagonal_face;
  for(std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const auto& p = soup.polygons[f];
    for(std::size_t i = 2; i + 1 < p.size(); ++i) {
      const std::uint64_t key = Surface_map_topology::internal::edge_key(p[0], p[i]);
      const auto edge = edge_face.find(key);
      const auto diagonal = diagonal_face.emplace(key, f);
      if(edge == edge_face.end() && diagonal.second) continue;
      std::ostringstream s;
      s << path << ": face " << f << " cannot be split into a triangle fan from its first vertex: its diagonal "
        << Surface_map_topology::internal::vertex_pair(p[0], p[i]) << " is already "
        << (edge != edge_face.end() ? "an edge of face " : "a fan diagonal of face ")
        << (edge != edge_face.end() ? edge->second : diagonal.first->second)
        << " (read the mesh without triangulation, or triangulate it first)";
      throw Invalid_mesh(s.str());
    }
  }
}

// Builds `g` from a checked soup, keeping the soup's vertex order and its exact coordinates.
template <class FaceGraph>
void soup_to_face_graph(Polygon_soup& soup, FaceGraph& g, bool triangulate, const std::string& path) {
  CGAL::clear(g);
  if(triangulate) {
    check_fan_triangulation(soup, path);
    soup.polygons = Surface_map_topology::internal::fan_triangulate(soup.polygons);
  }
  // Last line of defence: CGAL's conversion asserts this precondition, and an uncaught
  // CGAL::Precondition_exception is no way to report a bad file (check_polygon_soup() and the
  // fan check above are meant to have refused every such soup already, with a precise message).
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(soup.polygons))
    throw Invalid_mesh(path + ": the polygons do not form an oriented polygon mesh "
                              "(CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh() fails)");
  using Point = typename boost::property_traits<
      typename boost::property_map<FaceGraph, CGAL::vertex_point_t>::type>::value_type;
  std::vector<Point> points;
  points.reserve(soup.points.size());
  for(const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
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
  CGAL::clear(g);  // empty on error, as documented
  Polygon_soup soup = read_polygon_soup(path);
  check_polygon_soup(soup, path);
  internal::soup_to_face_graph(soup, g, triangulate, path);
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
  internal::soup_to_face_graph(soup, g, triangulate, path);
}

} // namespace IO
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_IO_READ_SURFACE_MESH_H
