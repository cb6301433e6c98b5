// Options shared by the tools that embed a layout and parametrize its patches
// (surface_map_from_layouts, quad_mesh_from_layout): --method, --time-limit, --weights.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef SMT_LAYOUT_OPTIONS_H
#define SMT_LAYOUT_OPTIONS_H

#include "smt_tool.h"

#include <CGAL/Surface_map_topology/surface_map_from_layouts.h>

#include <string>

namespace smt_tool {

/// --weights mean-value (default) | uniform | cotangent.
inline CGAL::Surface_map_topology::Parametrization_weights parametrization_weights(const Arguments& args) {
  using W = CGAL::Surface_map_topology::Parametrization_weights;
  const std::string w = args.value("--weights", "mean-value");
  if(w == "mean-value") return W::mean_value;
  if(w == "uniform") return W::uniform;
  if(w == "cotangent") return W::cotangent;
  throw Usage_error("unknown --weights '" + w + "' (mean-value, uniform or cotangent)");
}

/// --method bnb (default) | greedy | praun | kraevoy | schreiner, --time-limit S (bnb, default 10).
inline CGAL::Surface_map_topology::Layout_embedding_method layout_embedding_method(const Arguments& args) {
  namespace SMT = CGAL::Surface_map_topology;
  const std::string m = args.value("--method", "bnb");
  SMT::Layout_embedding_method r;
  r.branch_and_bound = m == "bnb";
  r.settings.time_limit = args.number("--time-limit", 10.0);
  if(!(r.settings.time_limit > 0)) throw Usage_error("--time-limit must be positive");
  if(m == "greedy") r.greedy = SMT::Greedy_method::shortest_first;
  else if(m == "praun") r.greedy = SMT::Greedy_method::praun;
  else if(m == "kraevoy") r.greedy = SMT::Greedy_method::kraevoy;
  else if(m == "schreiner") r.greedy = SMT::Greedy_method::schreiner;
  else if(m != "bnb") throw Usage_error("unknown --method '" + m + "'");
  return r;
}

} // namespace smt_tool

#endif // SMT_LAYOUT_OPTIONS_H
