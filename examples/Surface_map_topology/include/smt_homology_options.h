// Command-line options of homology inference shared by the tool `infer_homology_map` and the
// benchmark drivers, so that an option reads and fails the same way everywhere.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef SMT_HOMOLOGY_OPTIONS_H
#define SMT_HOMOLOGY_OPTIONS_H

#include "smt_tool.h"

#include <CGAL/Surface_map_topology/sample_path_periods.h>

#include <string>

namespace smt_tool {

/// `--transfer fields|paths|combined|automatic` (default `fields`): how the periods reach the target
/// (`CGAL::Surface_map_topology::Period_transfer`). Throws `Usage_error` naming the value found.
inline CGAL::Surface_map_topology::Period_transfer period_transfer_option(const Arguments& args) {
  using CGAL::Surface_map_topology::Period_transfer;
  const std::string t = args.value("--transfer", "fields");
  if(t == "fields") return Period_transfer::fields;
  if(t == "paths") return Period_transfer::sample_paths;
  if(t == "combined") return Period_transfer::combined;
  if(t == "automatic") return Period_transfer::automatic;
  throw Usage_error("--transfer expects 'fields', 'paths', 'combined' or 'automatic', found '" + t + "'");
}

} // namespace smt_tool

#endif // SMT_HOMOLOGY_OPTIONS_H
