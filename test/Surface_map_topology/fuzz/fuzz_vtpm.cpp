// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer harness: .vtpm vertex-to-point map files through IO::read_vtpm and IO::check_vtpm
// against a fixed target (the octahedron, 6 vertices), with the header's own source count.
#include "fuzz_common.h"

#include <CGAL/Surface_map_topology/IO/map_files.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace SMT = CGAL::Surface_map_topology;
  if(size > 64 * 1024) return 0;
  const std::string path = smt_fuzz::write_file("input.vtpm", data, size);
  return smt_fuzz::run([&] {
    const SMT::IO::Vertex_to_point_file file = SMT::IO::read_vtpm(path);
    SMT_FUZZ_CHECK(file.points.size() == file.source_vertices && file.lines.size() == file.source_vertices);
    for(const auto& p : file.points)
      SMT_FUZZ_CHECK((p.from == -1 && p.to == -1) || (p.from >= 0 && p.to >= 0 && p.from != p.to));
    SMT::IO::check_vtpm(file, path, file.source_vertices, smt_fuzz::octahedron());
    // Accepted: every mapped point lies on a halfedge of the target with a face on its left.
    for(const auto& p : file.points)
      if(p.is_mapped()) {
        const int h = smt_fuzz::octahedron().find_halfedge(p.from, p.to);
        SMT_FUZZ_CHECK(h >= 0 && !smt_fuzz::octahedron().is_boundary(h));
      }
  });
}
