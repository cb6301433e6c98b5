// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer harness: .ply mesh files (ASCII and binary) through IO::read_polygon_soup (the
// package's own PLY reader), IO::check_polygon_soup, IO::read_surface_mesh and
// analyze_topology (see fuzz_mesh.h).
#include "fuzz_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return smt_fuzz::fuzz_mesh_file("ply", data, size);
}
