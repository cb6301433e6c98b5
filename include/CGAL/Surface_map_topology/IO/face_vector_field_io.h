// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A plain-text format for tangent vector fields given per face (`Face_vector_field`):
//
//   # comments start with '#'; blank lines are ignored
//   face_vector_field F        header: the keyword and the number of faces
//   x y z                      one vector per line, F lines, in the order of the mesh's faces
//   ...
//
// The reader throws File_error naming the file, the line and what was expected versus found;
// the writer is atomic and writes 17 significant digits (reading back gives the same doubles).
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_IO_FACE_VECTOR_FIELD_IO_H
#define CGAL_SURFACE_MAP_TOPOLOGY_IO_FACE_VECTOR_FIELD_IO_H

#include <CGAL/Surface_map_topology/IO/map_files.h>
#include <CGAL/Surface_map_topology/exceptions.h>
#include <CGAL/Surface_map_topology/face_vector_field.h>

#include <cstddef>
#include <sstream>
#include <string>

namespace CGAL {
namespace Surface_map_topology {
namespace IO {

/// \ingroup PkgSurfaceMapTopologyIO
/// Reads a face vector field file (format in the header comment of this file).
/// \param path the file
/// \param expected_faces the number of faces of the mesh the field belongs to; a file with
///   another count is rejected (pass `std::size_t(-1)` to accept any count)
/// \throws File_error naming the file and line: missing or malformed header, a line without
///   exactly three numbers, a non-finite coordinate, fewer or more vectors than declared, a
///   count that differs from `expected_faces`.
/// Complexity: linear in the file size.
/// \return one vector per face, in file order
inline Face_vector_field read_face_vector_field(const std::string& path, std::size_t expected_faces = std::size_t(-1)) {
  using namespace IO::internal;
  const std::vector<Content_line> lines = content_lines(path);
  const Content_line& header = lines.front();
  const std::string where = at_line(path, header.number);
  if(header.tokens.size() != 2 || header.tokens[0] != "face_vector_field")
    throw File_error(where + "expected the header 'face_vector_field <number of faces>', found '" +
                     (header.tokens.empty() ? std::string() : header.tokens[0]) + "'" +
                     (header.tokens.size() > 2 ? " followed by " + std::to_string(header.tokens.size() - 1) + " values" : ""));
  long count = 0;
  if(!parse_int(header.tokens[1], count) || count < 0)
    throw File_error(where + "expected the number of faces, found " + quoted(header.tokens[1]));
  if(expected_faces != std::size_t(-1) && static_cast<std::size_t>(count) != expected_faces) {
    std::ostringstream s;
    s << where << "the field has " << count << " vectors, but the mesh has " << expected_faces << " faces";
    throw File_error(s.str());
  }
  if(lines.size() - 1 < static_cast<std::size_t>(count)) {
    std::ostringstream s;
    s << path << ": truncated: the header declares " << count << " vectors, the file has " << lines.size() - 1
      << " (last line " << lines.back().number << ")";
    throw File_error(s.str());
  }
  if(lines.size() - 1 > static_cast<std::size_t>(count)) {
    std::ostringstream s;
    s << at_line(path, lines[static_cast<std::size_t>(count) + 1].number) << "more vectors than the " << count
      << " the header declares";
    throw File_error(s.str());
  }
  Face_vector_field field(static_cast<std::size_t>(count));
  static const char* const names[3] = {"x coordinate", "y coordinate", "z coordinate"};
  for(std::size_t f = 0; f < field.size(); ++f) {
    const Content_line& line = lines[f + 1];
    const std::string at = at_line(path, line.number);
    if(line.tokens.size() != 3) {
      std::ostringstream s;
      s << at << "expected 3 coordinates of the vector of face " << f << ", found " << line.tokens.size() << " values";
      throw File_error(s.str());
    }
    for(int c = 0; c < 3; ++c) field[f][c] = read_real(line.tokens[c], at, names[c]);
  }
  return field;
}

/// \ingroup PkgSurfaceMapTopologyIO
/// Writes a face vector field file, atomically (no partial file on failure).
/// \param path the file
/// \param field the vectors, one per face
/// \throws File_error if the file cannot be written.
/// Complexity: O(|F|).
inline void write_face_vector_field(const std::string& path, const Face_vector_field& field) {
  IO::internal::write_atomically(path, [&](std::ostream& out) {
    out << "# tangent vector per face (Surface_map_topology face_vector_field)\n";
    out << "face_vector_field " << field.size() << "\n";
    for(const auto& v : field) out << v[0] << " " << v[1] << " " << v[2] << "\n";
  });
}

} // namespace IO
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_IO_FACE_VECTOR_FIELD_IO_H
