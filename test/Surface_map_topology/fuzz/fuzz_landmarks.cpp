// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer harness: landmark files (.pinned id lists and .vts 'id x y z' records) through
// IO::read_landmark_file and IO::check_landmarks against a fixed mesh (the octahedron).
// The first byte chooses the extension; the rest is the file.
#include "fuzz_common.h"

#include <CGAL/Surface_map_topology/IO/map_files.h>

#include <set>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace SMT = CGAL::Surface_map_topology;
  if(size == 0 || size > 64 * 1024) return 0;
  static const char* const extensions[] = {"pinned", "vts", "txt", "VTS"};
  const std::string path = smt_fuzz::write_file(std::string("input.") + extensions[data[0] % 4], data + 1, size - 1);
  return smt_fuzz::run([&] {
    const SMT::IO::Landmark_file file = SMT::IO::read_landmark_file(path);
    SMT_FUZZ_CHECK(file.ids.size() == file.lines.size());
    SMT_FUZZ_CHECK(!file.has_points || file.points.size() == file.ids.size());
    for(int id : file.ids) SMT_FUZZ_CHECK(id >= 0);
    SMT::IO::check_landmarks(file, path, smt_fuzz::octahedron());
    // Accepted: distinct ids of vertices of the mesh.
    std::set<int> seen(file.ids.begin(), file.ids.end());
    SMT_FUZZ_CHECK(seen.size() == file.ids.size());
    for(int id : file.ids) SMT_FUZZ_CHECK(id < smt_fuzz::octahedron().num_vertices());
  });
}
