// Input files of the layout embedding tools (embed_layout, smooth_embedding): polygon meshes
// read as oriented 2-manifold Surface_mesh (the package's checked reader), and landmark files (one target vertex index per
// line, '#' comments), with errors naming the file and line.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef SMT_LAYOUT_INPUT_H
#define SMT_LAYOUT_INPUT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Surface_map_topology/IO/read_surface_mesh.h>
#include <CGAL/Surface_map_topology/exceptions.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace smt_tool {

using Layout_kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Layout_mesh = CGAL::Surface_mesh<Layout_kernel::Point_3>;

/// Reads a polygon mesh (OFF, OBJ, PLY, STL) with the package's reader, whose errors name the
/// file and line, or the offending vertex, edge or face (non-manifold edge, inconsistent
/// orientation, ...); `what` ("target", "layout") is put in front of the message.
inline Layout_mesh read_layout_mesh(const std::string& path, const std::string& what) {
  namespace SMT = CGAL::Surface_map_topology;
  Layout_mesh m;
  try {
    SMT::IO::read_surface_mesh(path, m);
  } catch(const SMT::File_error& e) {
    throw SMT::File_error(what + " " + e.what());
  } catch(const SMT::Invalid_mesh& e) {
    throw SMT::Invalid_mesh(what + " " + e.what());
  }
  return m;
}

/// Reads a landmark file: one non-negative target vertex index per line, '#' starts a comment.
inline std::vector<std::size_t> read_landmark_file(const std::string& path) {
  using CGAL::Surface_map_topology::File_error;
  std::ifstream in(path);
  if(!in) throw File_error("cannot open landmark file " + path);
  std::vector<std::size_t> lm;
  std::string line;
  int ln = 0;
  while(std::getline(in, line)) {
    ++ln;
    const auto hash = line.find('#');
    if(hash != std::string::npos) line.resize(hash);
    std::istringstream ss(line);
    long v;
    if(!(ss >> v)) {
      std::string rest;
      if(std::istringstream(line) >> rest) throw File_error(path + ":" + std::to_string(ln) + ": expected a vertex index");
      continue;
    }
    std::string rest;
    if(v < 0 || (ss >> rest)) throw File_error(path + ":" + std::to_string(ln) + ": expected one non-negative vertex index");
    lm.push_back(static_cast<std::size_t>(v));
  }
  return lm;
}

} // namespace smt_tool

#endif // SMT_LAYOUT_INPUT_H
