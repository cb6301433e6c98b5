// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer harness: reference layout-embedding input files (.inp: lf, tif, mv lines) through
// IO::read_inp.
#include "fuzz_common.h"

#include <CGAL/Surface_map_topology/IO/layout_embedding_io.h>

#include <limits>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace SMT = CGAL::Surface_map_topology;
  if(size > 64 * 1024) return 0;
  const std::string path = smt_fuzz::write_file("input.inp", data, size);
  return smt_fuzz::run([&] {
    const SMT::IO::Inp_file inp = SMT::IO::read_inp(path);
    SMT_FUZZ_CHECK(inp.landmarks.size() <= size / 4);  // one 'mv a b' line per landmark
    // Landmarks become int vertex indices (read_lem): an accepted one must fit.
    for(std::size_t v : inp.landmarks) SMT_FUZZ_CHECK(v <= static_cast<std::size_t>(std::numeric_limits<int>::max()));
  });
}
