// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer harness: reference .lem file sets through IO::read_lem. The input holds up to four
// files separated by lines "=====": the .lem file, its .inp file, the layout OBJ and the
// refined target OBJ, written as a.lem, a.inp, a_layout.obj and a_target.obj in a scratch
// folder. File names in the lem/inp files other than these four are not followed (so that the
// fuzzer does not read arbitrary files of the machine such as /dev/zero).
#include "fuzz_layout.h"

#include <CGAL/Surface_map_topology/validate_embedding.h>

#include <sstream>

namespace {

bool names_are_ours(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while(std::getline(in, line)) {
    std::istringstream ss(line);
    std::string tag, name;
    if(!(ss >> tag)) continue;
    if(tag != "inp" && tag != "tf" && tag != "lf" && tag != "tif") continue;
    if(!(ss >> name)) continue;
    if(name != "a.inp" && name != "a_layout.obj" && name != "a_target.obj" && name != "a_target_input.obj") return false;
  }
  return true;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace SMT = CGAL::Surface_map_topology;
  if(size > 64 * 1024) return 0;
  const std::string all(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> parts;
  const std::string separator = "\n=====\n";
  for(std::size_t at = 0;;) {
    const std::size_t k = all.find(separator, at);
    if(k == std::string::npos || parts.size() == 3) { parts.push_back(all.substr(at)); break; }
    parts.push_back(all.substr(at, k - at));
    at = k + separator.size();
  }
  parts.resize(4);
  if(!names_are_ours(parts[0]) || !names_are_ours(parts[1])) return 0;
  const char* const names[] = {"a.lem", "a.inp", "a_layout.obj", "a_target.obj"};
  std::string lem;
  for(int i = 0; i < 4; ++i) {
    const std::string p = smt_fuzz::write_file(names[i], parts[i]);
    if(i == 0) lem = p;
  }
  return smt_fuzz::run([&] {
    const SMT::Layout_embedding M = SMT::IO::read_lem(lem);
    // read_lem() validates what it returns (crashes/lem_open_target_invalid_embedding was a
    // target with a hole whose embedding the validator rejected): check that it did.
    smt_fuzz::check_valid(SMT::validate_embedding(M));
  });
}
