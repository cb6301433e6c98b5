// The start every tool of the applications (generate_layout, transfer_layout,
// quad_mesh_from_layout, surface_map_from_layouts, transfer_harmonic_field) shares: --help,
// no positional arguments, the required options; and the elapsed time of their JSON summaries.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef SMT_TOOL_START_H
#define SMT_TOOL_START_H

#include "smt_tool.h"

#include <chrono>
#include <initializer_list>
#include <iostream>
#include <string>

namespace smt_tool {

/// Prints `usage` and returns true when --help or -h is given (the tool then exits with
/// `success`); otherwise throws `Usage_error` for a positional argument or for the first
/// missing option of `required`, and returns false.
inline bool help_or_check_required(const Arguments& args, const char* usage, std::initializer_list<const char*> required) {
  if(args.flag("--help") || args.flag("-h")) {
    std::cout << usage << std::endl;
    return true;
  }
  if(!args.positional().empty()) throw Usage_error("unexpected argument '" + args.positional().front() + "'");
  for(const char* option : required)
    if(!args.has(option)) throw Usage_error(std::string(option) + " is required");
  return false;
}

/// Seconds since `t0` (the `time_s` of the JSON summaries).
inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace smt_tool

#endif // SMT_TOOL_START_H
