// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Readers and writers of the map files of the homology-inference reference data (see
// data/homology_inference/SOURCE.md): vertex-to-point maps (.vtpm), landmark lists (.pinned,
// .vts, plain id lists) and dense matrices (.mat). Readers check everything a later algorithm
// relies on and throw File_error naming the file, the line and what was expected versus found
// ("map.vtpm:17: halfedge (12, 40) is not in the target mesh"). Writers are atomic: they write
// a temporary file in the destination's folder and rename it, so that a failure never leaves a
// half-written file; numbers are written with 17 significant digits, so that reading back gives
// the same doubles.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_IO_MAP_FILES_H
#define CGAL_SURFACE_MAP_TOPOLOGY_IO_MAP_FILES_H

#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/internal/Indexed_face_graph.h>
#include <CGAL/Surface_map_topology/internal/Indexed_mesh.h>
#include <CGAL/Surface_map_topology/surface_maps.h>

#include <Eigen/Core>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <locale>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {
namespace IO {

/// \ingroup PkgSurfaceMapTopologyIO
/// The contents of a `.vtpm` file: the two vertex counts of its header and one point per
/// source vertex, with the line each came from (for error messages of later checks).
struct Vertex_to_point_file {
  std::size_t source_vertices = 0; ///< line 1
  std::size_t target_vertices = 0; ///< line 2
  /// One point per source vertex, in file order.
  std::vector<Barycentric_point> points;
  std::vector<std::size_t> lines; ///< line number of each point
};

/// \ingroup PkgSurfaceMapTopologyIO
/// The contents of a landmark file: vertex ids in file order, their lines and, for `.vts`,
/// the coordinates the file gives for them.
struct Landmark_file {
  /// The vertex ids, in file order.
  std::vector<int> ids;
  /// The line of each id (1-based), for error messages.
  std::vector<std::size_t> lines;
  std::vector<std::array<double, 3>> points; ///< only for .vts
  /// Whether the file gave coordinates (`.vts`).
  bool has_points = false;
};

namespace internal {

// The lines of a file with their numbers, comments ('#') and blank lines removed.
struct Content_line {
  std::size_t number;
  std::vector<std::string> tokens;
};

inline std::vector<Content_line> content_lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if(!in) throw File_error(path + ": cannot open file");
  if(in.peek() == std::ifstream::traits_type::eof()) throw File_error(path + ": file is empty");
  std::vector<Content_line> lines;
  std::string line;
  std::size_t number = 0;
  while(next_content_line(in, line, number)) lines.push_back({number, tokens(line)});
  if(in.bad()) throw File_error(path + ": read error");
  if(lines.empty()) throw File_error(path + ": file has no content (only blank lines or comments)");
  return lines;
}

inline std::string quoted(const std::string& token) { return "'" + token + "'"; }

inline int read_index(const std::string& token, const std::string& where, const char* what) {
  long value = 0;
  if(!parse_int(token, value)) throw File_error(where + "cannot read " + what + " " + quoted(token) + " (expected an integer)");
  if(value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max())
    throw File_error(where + what + " " + token + " is out of range");
  return static_cast<int>(value);
}

inline double read_real(const std::string& token, const std::string& where, const char* what) {
  double value = 0;
  if(!parse_double(token, value)) throw File_error(where + "cannot read " + what + " " + quoted(token) + " (expected a number)");
  if(!std::isfinite(value)) throw File_error(where + what + " " + token + " is not finite");
  return value;
}

inline std::size_t read_count(const Content_line& line, const std::string& path, const char* what) {
  const std::string where = at_line(path, line.number);
  if(line.tokens.size() != 1) {
    std::ostringstream s;
    s << where << "expected the " << what << " alone on the line, found " << line.tokens.size() << " values";
    throw File_error(s.str());
  }
  long value = 0;
  if(!parse_int(line.tokens[0], value) || value < 0)
    throw File_error(where + "expected the " + what + ", found " + quoted(line.tokens[0]));
  return static_cast<std::size_t>(value);
}

inline std::atomic<unsigned>& temporary_counter() {
  static std::atomic<unsigned> counter{0};
  return counter;
}

// Writes through `write(std::ostream&)` into a temporary file beside `path`, then renames it
// onto `path` (atomic on POSIX file systems): readers never see a partial file, and a failed
// write leaves the old file untouched.
template <class Writer>
void write_atomically(const std::string& path, Writer&& write) {
  std::ostringstream name;
  name << path << ".tmp-" << std::chrono::steady_clock::now().time_since_epoch().count() << "-" << temporary_counter()++;
  const std::string tmp = name.str();
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if(!out) throw File_error(path + ": cannot create a temporary file in its folder");
    out.imbue(std::locale::classic());
    out.precision(17);
    write(out);
    out.flush();
    if(!out) {
      out.close();
      std::remove(tmp.c_str());
      throw File_error(path + ": write failed");
    }
  }
  if(std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw File_error(path + ": cannot replace the file (rename failed)");
  }
}

} // namespace internal

// ---------------------------------------------------------------------------------------------
// .vtpm

/// \ingroup PkgSurfaceMapTopologyIO
/// Reads a `.vtpm` file: line 1 the number of source vertices, line 2 the number of target
/// vertices, then one line `i j alpha beta` per source vertex (`-1 -1 0 0` = unmapped).
/// Checks the syntax, the count of lines, finiteness and the range of the weights
/// (alpha, beta >= 0, alpha + beta <= 1, with a tolerance of 1e-5 for the six digits the
/// reference files print). Blank lines and '#' comments are skipped. The mesh-dependent checks
/// are in `check_vtpm()`. Throws `File_error`.
/// \param path the `.vtpm` file
/// \return its contents. Complexity: linear in the file size.
inline Vertex_to_point_file read_vtpm(const std::string& path) {
  const std::vector<internal::Content_line> lines = internal::content_lines(path);
  Vertex_to_point_file file;
  file.source_vertices = internal::read_count(lines[0], path, "number of source vertices");
  if(lines.size() < 2) throw File_error(path + ": file ends after line " + std::to_string(lines[0].number) +
                                        ", expected the number of target vertices");
  file.target_vertices = internal::read_count(lines[1], path, "number of target vertices");
  const std::size_t expected = file.source_vertices;
  if(lines.size() - 2 < expected) {
    std::ostringstream s;
    s << path << ": file ends after " << lines.size() - 2 << " of " << expected << " vertex lines (truncated?)";
    throw File_error(s.str());
  }
  if(lines.size() - 2 > expected) {
    std::ostringstream s;
    s << internal::at_line(path, lines[2 + expected].number) << "unexpected content after the " << expected
      << " vertex lines the header announces";
    throw File_error(s.str());
  }
  file.points.resize(expected);
  file.lines.resize(expected);
  for(std::size_t k = 0; k < expected; ++k) {
    const internal::Content_line& line = lines[2 + k];
    const std::string where = internal::at_line(path, line.number);
    if(line.tokens.size() != 4) {
      std::ostringstream s;
      s << where << "expected 'i j alpha beta', found " << line.tokens.size() << " values";
      throw File_error(s.str());
    }
    Barycentric_point& p = file.points[k];
    p.from = internal::read_index(line.tokens[0], where, "vertex index");
    p.to = internal::read_index(line.tokens[1], where, "vertex index");
    double w[2];
    for(int i = 0; i < 2; ++i) {
      if(!internal::parse_double(line.tokens[2 + i], w[i]))
        throw File_error(where + "cannot read barycentric weight " + internal::quoted(line.tokens[2 + i]) +
                         " (expected a number)");
    }
    p.alpha = w[0];
    p.beta = w[1];
    std::ostringstream s;
    if(!std::isfinite(p.alpha) || !std::isfinite(p.beta))
      s << where << "barycentric weights (" << line.tokens[2] << ", " << line.tokens[3] << ") are not finite";
    else if(p.from == -1 || p.to == -1) {
      if(p.from != -1 || p.to != -1 || p.alpha != 0 || p.beta != 0)
        s << where << "unmapped vertices must be written '-1 -1 0 0', found '" << line.tokens[0] << " " << line.tokens[1]
          << " " << line.tokens[2] << " " << line.tokens[3] << "'";
    } else if(p.from < 0 || p.to < 0)
      s << where << "vertex index " << std::min(p.from, p.to) << " is negative";
    else if(p.from == p.to)
      s << where << "halfedge " << Surface_map_topology::internal::vertex_pair(p.from, p.to) << " is a loop";
    else {
      const double t = Surface_map_topology::internal::barycentric_tolerance;
      if(p.alpha < -t || p.beta < -t || p.alpha + p.beta > 1 + t)
        s << where << "barycentric weights (" << line.tokens[2] << ", " << line.tokens[3]
          << ") out of range (need alpha >= 0, beta >= 0, alpha + beta <= 1)";
    }
    if(!s.str().empty()) throw File_error(s.str());
    file.lines[k] = line.number;
  }
  return file;
}

/// \ingroup PkgSurfaceMapTopologyIO
/// Checks a `.vtpm` file against its meshes: the header counts against the vertex counts, and
/// every point's halfedge `i -> j` against the (triangulated) target mesh, which must have it
/// with a face on its left. Throws `File_error` ("map.vtpm:1: header says 5344 source
/// vertices, the source mesh has 5000").
/// \param file the contents read by `read_vtpm()`
/// \param path the file name used in the messages
/// \param source_vertices the vertex count of the source mesh
/// \param target the indexed (triangulated) target mesh
/// Complexity: O(|V_A| + |H_B|).
inline void check_vtpm(const Vertex_to_point_file& file, const std::string& path, std::size_t source_vertices,
                       const Surface_map_topology::internal::Indexed_mesh& target) {
  if(file.source_vertices != source_vertices) {
    std::ostringstream s;
    s << path << ":1: header says " << file.source_vertices << " source vertices, the source mesh has " << source_vertices;
    throw File_error(s.str());
  }
  if(file.target_vertices != static_cast<std::size_t>(target.num_vertices())) {
    std::ostringstream s;
    s << path << ":2: header says " << file.target_vertices << " target vertices, the target mesh has "
      << target.num_vertices();
    throw File_error(s.str());
  }
  for(std::size_t k = 0; k < file.points.size(); ++k) {
    const std::string problem = Surface_map_topology::internal::barycentric_point_problem(target, file.points[k]);
    if(!problem.empty())
      throw File_error(internal::at_line(path, k < file.lines.size() ? file.lines[k] : 0) + problem);
  }
}

/// \ingroup PkgSurfaceMapTopologyIO
/// Reads a `.vtpm` file as a map from `a` to `b` (vertex order = the meshes' vertex index
/// maps, which `read_surface_mesh()` makes the file order). Throws `File_error`.
/// \param path the `.vtpm` file
/// \param a the source mesh
/// \param b the target mesh
/// \param np optional named parameters among those below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{smoothness_weight}
///     \cgalParamDescription{the weight lambda of the smoothness term of the interpolation (5.4.5)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1e-3}
///   \cgalParamNEnd
///   \cgalParamNBegin{smoothness_energy}
///     \cgalParamDescription{the smoothness term of the interpolation}
///     \cgalParamType{`Smoothness_energy`}
///     \cgalParamDefault{`Smoothness_energy::automatic`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of `b`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TargetGraph>::vertex_descriptor` as key type and a point type with `x()`, `y()`, `z()` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, b)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index in [0, `num_vertices(b)`) of each vertex of `b`, which vertex ids in inputs and results refer to}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TargetGraph>::vertex_descriptor` as key type and `std::size_t` as value type}
///     \cgalParamDefault{an initialized vertex index map (the order of `vertices(b)`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return the map. Complexity: linear in the file size plus the checks of `check_vtpm()`.
/// \tparam SourceGraph a model of `FaceListGraph`
/// \tparam TargetGraph a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of named parameters
template <class SourceGraph, class TargetGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
Vertex_to_point_map read_vertex_to_point_map(const std::string& path, const SourceGraph& a, const TargetGraph& b,
                                             const NamedParameters& np = parameters::default_values()) {
  Vertex_to_point_file file = read_vtpm(path);
  auto target = Surface_map_topology::internal::indexed_target(b, np);
  const std::size_t na = static_cast<std::size_t>(num_vertices(a));
  check_vtpm(file, path, na, *target);
  return Vertex_to_point_map(na, std::move(target), std::move(file.points),
                             Surface_map_topology::internal::interpolation_options(np));
}

/// \ingroup PkgSurfaceMapTopologyIO
/// Writes a `.vtpm` file (atomically; 17 significant digits, so reading it back gives the same
/// points). Throws `File_error` when the file cannot be written.
/// \param path the output file
/// \param source_vertices the header's source vertex count
/// \param target_vertices the header's target vertex count
/// \param points one point per source vertex
/// \pre `points.size() == source_vertices` (otherwise `Invalid_input`)
/// Complexity: O(number of points).
inline void write_vtpm(const std::string& path, std::size_t source_vertices, std::size_t target_vertices,
                       const std::vector<Barycentric_point>& points) {
  if(points.size() != source_vertices) {
    std::ostringstream s;
    s << path << ": " << points.size() << " points for " << source_vertices << " source vertices";
    throw Invalid_input(s.str());
  }
  internal::write_atomically(path, [&](std::ostream& out) {
    out << source_vertices << "\n" << target_vertices << "\n";
    for(const Barycentric_point& p : points) {
      if(p.is_mapped())
        out << p.from << " " << p.to << " " << p.alpha << " " << p.beta << "\n";
      else
        out << "-1 -1 0 0\n";
    }
  });
}

/// \ingroup PkgSurfaceMapTopologyIO
/// Writes the points of a vertex-to-point map as a `.vtpm` file (atomically).
/// \param path the output file
/// \param map the map
/// Complexity: O(number of source vertices).
/// Throws `File_error` if the file cannot be written (no partial file is left).
inline void write_vertex_to_point_map(const std::string& path, const Vertex_to_point_map& map) {
  write_vtpm(path, map.number_of_source_vertices(), map.number_of_target_vertices(), map.points());
}

// ---------------------------------------------------------------------------------------------
// Landmarks: .pinned, plain id lists, .vts

/// \ingroup PkgSurfaceMapTopologyIO
/// Reads a list of 0-based vertex ids. `.vts` files hold records `id x y z` (whitespace
/// separated; one per line in practice); any other file (`.pinned`, `.txt`, ...) holds ids
/// separated by whitespace or newlines, with '#' comments and blank lines skipped. Checks the
/// syntax only (ids are non-negative integers, coordinates finite); see `read_landmarks()`
/// for the checks against a mesh. Throws `File_error`.
/// \param path the landmark file
/// \return the ids, their lines and the coordinates of a `.vts` file
/// Complexity: linear in the file size.
inline Landmark_file read_landmark_file(const std::string& path) {
  const std::vector<internal::Content_line> lines = internal::content_lines(path);
  Landmark_file file;
  file.has_points = internal::lower_extension(path) == "vts";
  std::vector<std::pair<std::string, std::size_t>> all; // token, line
  for(const auto& line : lines)
    for(const auto& t : line.tokens) all.emplace_back(t, line.number);
  const std::size_t record = file.has_points ? 4 : 1;
  if(all.size() % record != 0) {
    std::ostringstream s;
    s << internal::at_line(path, all.back().second) << "incomplete record: a .vts file holds records 'id x y z', found "
      << all.size() << " values, not a multiple of 4 (truncated?)";
    throw File_error(s.str());
  }
  for(std::size_t k = 0; k < all.size(); k += record) {
    const std::string where = internal::at_line(path, all[k].second);
    const int id = internal::read_index(all[k].first, where, "vertex id");
    if(id < 0) throw File_error(where + "vertex id " + all[k].first + " is negative");
    file.ids.push_back(id);
    file.lines.push_back(all[k].second);
    if(file.has_points) {
      std::array<double, 3> p;
      for(int c = 0; c < 3; ++c)
        p[c] = internal::read_real(all[k + 1 + c].first, internal::at_line(path, all[k + 1 + c].second), "coordinate");
      file.points.push_back(p);
    }
  }
  return file;
}

/// \ingroup PkgSurfaceMapTopologyIO
/// Checks a landmark file against the indexed mesh it belongs to: ids in range, not isolated,
/// no id twice and, for `.vts`, coordinates that match the mesh vertex (within 1e-3 of the
/// bounding-box diagonal: a mismatch means the file belongs to another mesh or numbers its
/// vertices differently). Throws `File_error`.
/// \param file the contents read by `read_landmark_file()`
/// \param path the file name used in the messages
/// \param m the indexed mesh the ids refer to
/// Complexity: O(number of ids + number of vertices of the mesh).
inline void check_landmarks(const Landmark_file& file, const std::string& path,
                            const Surface_map_topology::internal::Indexed_mesh& m) {
  std::vector<std::size_t> first_line(m.num_vertices(), 0);
  double diagonal = 0;
  if(file.has_points && m.num_vertices() > 0) {
    std::array<double, 3> lo = m.points[0], hi = m.points[0];
    for(const auto& p : m.points)
      for(int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], p[c]), hi[c] = std::max(hi[c], p[c]);
    diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  }
  for(std::size_t k = 0; k < file.ids.size(); ++k) {
    const int v = file.ids[k];
    const std::string where = internal::at_line(path, file.lines[k]);
    std::ostringstream s;
    if(v < 0 || v >= m.num_vertices())
      s << where << "vertex id " << v << " out of range (the mesh has " << m.num_vertices() << " vertices)";
    else if(m.is_isolated(v))
      s << where << "vertex " << v << " is an isolated vertex of the mesh";
    else if(first_line[v] != 0)
      s << where << "duplicate landmark: vertex " << v << " is already listed on line " << first_line[v];
    else if(file.has_points) {
      const auto& p = file.points[k];
      const auto& q = m.points[v];
      const double d = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
      if(d > 1e-3 * diagonal)
        s << where << "the file places vertex " << v << " at (" << p[0] << " " << p[1] << " " << p[2]
          << "), the mesh has it at (" << q[0] << " " << q[1] << " " << q[2] << ")";
    }
    if(!s.str().empty()) throw File_error(s.str());
    first_line[v] = file.lines[k];
  }
}

/// \ingroup PkgSurfaceMapTopologyIO
/// Reads landmark vertex ids (syntax checks only; see `read_landmark_file()`).
/// \param path the landmark file
/// \return the ids, in file order
/// Complexity: linear in the file size.
inline std::vector<int> read_landmarks(const std::string& path) { return read_landmark_file(path).ids; }

/// \ingroup PkgSurfaceMapTopologyIO
/// Reads landmark vertex ids of the mesh `g` and checks them (see `check_landmarks()`).
/// \tparam FaceGraph a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of named parameters
/// \param path the landmark file
/// \param g the mesh the ids refer to
/// \param np optional named parameters among those below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of `g` (used for the coordinate check of `.vts` files)}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<FaceGraph>::vertex_descriptor` as key type and a point type with `x()`, `y()`, `z()` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index in [0, `num_vertices(g)`) of each vertex of `g`, which vertex ids in inputs and results refer to}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<FaceGraph>::vertex_descriptor` as key type and `std::size_t` as value type}
///     \cgalParamDefault{an initialized vertex index map (the order of `vertices(g)`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return the checked ids, in file order
/// Complexity: linear in the file size, plus the indexed copy of `g` (O(|V| + |E| + |F|)).
/// Throws `File_error` for a malformed file or ids that do not fit `g` (see `check_landmarks()`).
template <class FaceGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<int> read_landmarks(const std::string& path, const FaceGraph& g,
                                const NamedParameters& np = parameters::default_values()) {
  const Landmark_file file = read_landmark_file(path);
  check_landmarks(file, path, Surface_map_topology::internal::Indexed_face_graph<FaceGraph>(g, false, np).mesh());
  return file.ids;
}

/// \ingroup PkgSurfaceMapTopologyIO
/// Reads two landmark files, the i-th entry of one corresponding to the i-th of the other,
/// as a `Landmark_map` from `a` to `b`. Throws `File_error` for bad files, lists of different
/// lengths, or fewer than `Landmark_map::minimum_landmarks` pairs.
/// \tparam SourceGraph a model of `FaceListGraph`
/// \tparam TargetGraph a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of named parameters
/// \param source_path the landmark file of `a`
/// \param target_path the landmark file of `b`
/// \param a the source mesh
/// \param b the target mesh
/// \param np optional named parameters, as for the constructor of `Landmark_map`
/// \return the landmark map
/// Complexity: linear in the file sizes, plus the indexed copies of the meshes.
template <class SourceGraph, class TargetGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
Landmark_map read_landmark_map(const std::string& source_path, const std::string& target_path, const SourceGraph& a,
                               const TargetGraph& b, const NamedParameters& np = parameters::default_values()) {
  const Landmark_file fa = read_landmark_file(source_path), fb = read_landmark_file(target_path);
  const Surface_map_topology::internal::Indexed_face_graph<SourceGraph> ia(a, false, np);
  auto target = Surface_map_topology::internal::indexed_target(b, np);
  check_landmarks(fa, source_path, ia.mesh());
  check_landmarks(fb, target_path, *target);
  if(fa.ids.size() != fb.ids.size()) {
    std::ostringstream s;
    s << source_path << " lists " << fa.ids.size() << " landmarks but " << target_path << " lists " << fb.ids.size();
    throw File_error(s.str());
  }
  if(fa.ids.size() < Landmark_map::minimum_landmarks) {
    std::ostringstream s;
    s << source_path << ": " << fa.ids.size() << " landmarks, at least " << Landmark_map::minimum_landmarks
      << " are needed";
    throw File_error(s.str());
  }
  return Landmark_map(ia.mesh(), std::move(target), fa.ids, fb.ids, Surface_map_topology::internal::interpolation_options(np));
}

/// \ingroup PkgSurfaceMapTopologyIO
/// Writes vertex ids one per line (the `.pinned` format and the plain id list), atomically.
/// \param path the output file
/// \param ids the vertex ids
/// Complexity: O(number of ids).
/// Throws `File_error` if the file cannot be written (no partial file is left).
inline void write_landmarks(const std::string& path, const std::vector<int>& ids) {
  internal::write_atomically(path, [&](std::ostream& out) {
    for(int v : ids) out << v << "\n";
  });
}

/// \ingroup PkgSurfaceMapTopologyIO
/// Writes a `.vts` file: one record `id x y z` per landmark, atomically.
/// \param path the output file
/// \param ids the vertex ids
/// \param points the coordinates of each id
/// \pre `ids.size() == points.size()`
/// Complexity: O(number of ids).
inline void write_vts(const std::string& path, const std::vector<int>& ids, const std::vector<std::array<double, 3>>& points) {
  if(ids.size() != points.size()) {
    std::ostringstream s;
    s << path << ": " << ids.size() << " ids but " << points.size() << " points";
    throw Invalid_input(s.str());
  }
  internal::write_atomically(path, [&](std::ostream& out) {
    for(std::size_t k = 0; k < ids.size(); ++k)
      out << ids[k] << " " << points[k][0] << " " << points[k][1] << " " << points[k][2] << "\n";
  });
}

/// \ingroup PkgSurfaceMapTopologyIO
/// Writes a `.vts` file with the coordinates of the landmark vertices of `g`.
/// \tparam FaceGraph a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of named parameters
/// \param path the output file
/// \param ids vertex ids of `g`
/// \param g the mesh
/// \param np optional named parameters among those below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices of `g` (the coordinates written)}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<FaceGraph>::vertex_descriptor` as key type and a point type with `x()`, `y()`, `z()` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the index in [0, `num_vertices(g)`) of each vertex of `g`, which vertex ids in inputs and results refer to}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<FaceGraph>::vertex_descriptor` as key type and `std::size_t` as value type}
///     \cgalParamDefault{an initialized vertex index map (the order of `vertices(g)`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// Complexity: O(number of ids), plus the indexed copy of `g`.
/// Throws `Invalid_input` for an id out of range, `File_error` if the file cannot be written.
template <class FaceGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
void write_vts(const std::string& path, const std::vector<int>& ids, const FaceGraph& g,
               const NamedParameters& np = parameters::default_values()) {
  const Surface_map_topology::internal::Indexed_face_graph<FaceGraph> ig(g, false, np);
  std::vector<std::array<double, 3>> points;
  for(int v : ids) {
    if(v < 0 || v >= ig.mesh().num_vertices()) {
      std::ostringstream s;
      s << path << ": vertex id " << v << " out of range (the mesh has " << ig.mesh().num_vertices() << " vertices)";
      throw Invalid_input(s.str());
    }
    points.push_back(ig.mesh().points[v]);
  }
  write_vts(path, ids, points);
}

// ---------------------------------------------------------------------------------------------
// .mat

/// \ingroup PkgSurfaceMapTopologyIO
/// Reads a dense matrix: `rows cols`, then rows * cols numbers in row-major order, separated
/// by whitespace or newlines. With `expected_rows` / `expected_cols` >= 0 the size is checked
/// too. Throws `File_error` for truncated files, extra values, non-numeric or non-finite values.
/// \param path the `.mat` file
/// \param expected_rows the required row count, or -1 for any
/// \param expected_cols the required column count, or -1 for any
/// \return the matrix
/// Complexity: linear in the file size.
inline Eigen::MatrixXd read_matrix(const std::string& path, long expected_rows = -1, long expected_cols = -1) {
  std::ifstream in(path, std::ios::binary);
  if(!in) throw File_error(path + ": cannot open file");
  if(in.peek() == std::ifstream::traits_type::eof()) throw File_error(path + ": file is empty");
  std::string line;
  std::size_t number = 0;
  std::vector<std::string> pending;
  std::size_t pending_at = 0, pending_line = 0;
  // Next token with its line; false at the end of the file.
  auto next = [&](std::string& token, std::size_t& token_line) {
    while(pending_at == pending.size()) {
      if(!internal::next_content_line(in, line, number)) return false;
      pending = internal::tokens(line);
      pending_at = 0;
      pending_line = number;
    }
    token = pending[pending_at++];
    token_line = pending_line;
    return true;
  };
  std::string token;
  std::size_t token_line = 0;
  long dims[2] = {0, 0};
  const char* names[2] = {"row count", "column count"};
  for(int d = 0; d < 2; ++d) {
    if(!next(token, token_line)) throw File_error(path + ": file ends before the matrix size ('rows cols')");
    if(!internal::parse_int(token, dims[d]) || dims[d] < 0)
      throw File_error(internal::at_line(path, token_line) + "expected the " + names[d] + ", found " + internal::quoted(token));
  }
  const std::size_t size_line = token_line;
  if((expected_rows >= 0 && dims[0] != expected_rows) || (expected_cols >= 0 && dims[1] != expected_cols)) {
    std::ostringstream s;
    s << internal::at_line(path, size_line) << "matrix is " << dims[0] << " x " << dims[1] << ", expected "
      << (expected_rows >= 0 ? std::to_string(expected_rows) : std::string("any")) << " x "
      << (expected_cols >= 0 ? std::to_string(expected_cols) : std::string("any"));
    throw File_error(s.str());
  }
  if(dims[0] > 0 && dims[1] > std::numeric_limits<Eigen::Index>::max() / 8 / dims[0])
    throw File_error(internal::at_line(path, size_line) + "matrix size is too large");
  // Every value takes at least two bytes (a digit and a separator): a header that promises more
  // values than the file can hold is refused before anything is allocated.
  std::error_code size_error;
  const auto file_bytes = std::filesystem::file_size(path, size_error);
  // Without its size (a pipe, a device) the header could not be bounded by the data.
  if(size_error) throw File_error(path + ": cannot determine the file size (" + size_error.message() + ")");
  if(dims[0] > 0 && static_cast<unsigned long long>(dims[1]) > (file_bytes / 2 + 1) / static_cast<unsigned long long>(dims[0])) {
    std::ostringstream s;
    s << internal::at_line(path, size_line) << "header says " << dims[0] << " x " << dims[1] << " values, but the file has only "
      << file_bytes << " bytes";
    throw File_error(s.str());
  }
  // An empty matrix (0 x n) holds no values, but every loop over its other dimension still runs
  // n times (found by fuzz_matrix: `0 399999999999999991` kept allFinite() busy past the 5 s time-out). No
  // dimension may exceed the file's size in bytes.
  if(static_cast<unsigned long long>(std::max(dims[0], dims[1])) > file_bytes) {
    std::ostringstream s;
    s << internal::at_line(path, size_line) << "matrix is " << dims[0] << " x " << dims[1]
      << ": a dimension larger than the file's " << file_bytes << " bytes is not backed by any data";
    throw File_error(s.str());
  }
  Eigen::MatrixXd m(dims[0], dims[1]);
  const long total = dims[0] * dims[1];
  for(long k = 0; k < total; ++k) {
    if(!next(token, token_line)) {
      std::ostringstream s;
      s << path << ": file ends after " << k << " of " << total << " values of the " << dims[0] << " x " << dims[1]
        << " matrix (truncated?)";
      throw File_error(s.str());
    }
    m(k / dims[1], k % dims[1]) = internal::read_real(token, internal::at_line(path, token_line), "matrix entry");
  }
  if(next(token, token_line)) {
    std::ostringstream s;
    s << internal::at_line(path, token_line) << "unexpected value " << internal::quoted(token) << " after the " << total
      << " values of the " << dims[0] << " x " << dims[1] << " matrix";
    throw File_error(s.str());
  }
  return m;
}

/// \ingroup PkgSurfaceMapTopologyIO
/// Writes a dense matrix in the `.mat` format (atomically; one row per line, 17 digits).
/// \param path the output file
/// \param m the matrix (finite values)
/// Complexity: O(number of entries).
/// Throws `Invalid_input` for non-finite entries, `File_error` if the file cannot be written.
inline void write_matrix(const std::string& path, const Eigen::MatrixXd& m) {
  if(!m.allFinite()) throw Invalid_input(path + ": the matrix has non-finite entries");
  internal::write_atomically(path, [&](std::ostream& out) {
    out << m.rows() << " " << m.cols() << "\n";
    for(Eigen::Index i = 0; i < m.rows(); ++i) {
      for(Eigen::Index j = 0; j < m.cols(); ++j) out << (j ? " " : "") << m(i, j);
      out << "\n";
    }
  });
}

/// \ingroup PkgSurfaceMapTopologyIO
/// Reads a functional map from three `.mat` files: C (k_B x k_A), Phi_A (|V_A| x k_A) and
/// Phi_B (|V_B| x k_B), checking the sizes against each other and against the meshes
/// (`source_vertices`, `target_vertices`). Throws `File_error`.
/// \param c_path the `.mat` file of C
/// \param phi_a_path the `.mat` file of Phi_A
/// \param phi_b_path the `.mat` file of Phi_B
/// \param source_vertices |V_A|, the rows Phi_A must have
/// \param target_vertices |V_B|, the rows Phi_B must have
/// \return the functional map (with the Euclidean projection)
/// Complexity: linear in the file sizes, plus the factorization of the `Functional_map`
///   constructor.
inline Functional_map read_functional_map(const std::string& c_path, const std::string& phi_a_path,
                                          const std::string& phi_b_path, std::size_t source_vertices,
                                          std::size_t target_vertices) {
  Eigen::MatrixXd phi_a = read_matrix(phi_a_path, static_cast<long>(source_vertices), -1);
  Eigen::MatrixXd phi_b = read_matrix(phi_b_path, static_cast<long>(target_vertices), -1);
  Eigen::MatrixXd c = read_matrix(c_path, phi_b.cols(), phi_a.cols());
  try {
    return Functional_map(std::move(c), std::move(phi_a), std::move(phi_b));
  } catch(const Invalid_input& e) {
    throw File_error(c_path + ": " + e.what());
  }
}

} // namespace IO
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_IO_MAP_FILES_H
