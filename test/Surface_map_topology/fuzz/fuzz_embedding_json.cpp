// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer harness: JSON embedding files through IO::read_embedding_json for the fixed
// problem of fuzz_layout.h (its JSON parser, the refinement replay and path insertion).
#include "fuzz_layout.h"

#include <CGAL/Surface_map_topology/validate_embedding.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace SMT = CGAL::Surface_map_topology;
  if(size > 64 * 1024) return 0;
  const SMT::Layout_embedding& M0 = smt_fuzz::layout_problem();
  const std::string path = smt_fuzz::write_file("input.json", data, size);
  return smt_fuzz::run([&] {
    const SMT::Layout_embedding M = SMT::IO::read_embedding_json(path, M0);
    // An accepted file gives an embedding that the independent validator accepts.
    smt_fuzz::check_valid(SMT::validate_embedding(M));
  });
}
