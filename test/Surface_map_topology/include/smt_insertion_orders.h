// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Brute force over all insertion orders of a layout embedding (thesis 4.4: the space the
// branch-and-bound searches), shared by the tests that compare against it.
#ifndef SMT_TEST_INSERTION_ORDERS_H
#define SMT_TEST_INSERTION_ORDERS_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/shortest_paths.h>

#include <algorithm>
#include <limits>

namespace smt_test {

// The cheapest complete embedding over all insertion orders from `M`, each edge getting the
// shortest path of `search` in the state it is inserted in (depth-first, prefixes shared);
// infinite if every order ends in a dead end. `leaves` counts the complete embeddings, and
// `at_prefix(state, cheapest completion)` is called for every incomplete state that has one.
template <class At_prefix>
double cheapest_completion(const CGAL::Surface_map_topology::Layout_embedding& M, CGAL::Surface_map_topology::Embedding_path_search& search,
                           long& leaves, At_prefix&& at_prefix) {
  if(M.is_complete()) { ++leaves; return M.cost(); }
  double best = std::numeric_limits<double>::infinity();
  for(int e = 0; e < M.number_of_layout_edges(); ++e) {
    if(M.is_embedded(e)) continue;
    const CGAL::Surface_map_topology::Traced_path p = search.find(M, e);
    if(!p.found) continue;
    CGAL::Surface_map_topology::Layout_embedding child = M;
    child.insert_path(e, p.nodes);
    best = std::min(best, cheapest_completion(child, search, leaves, at_prefix));
  }
  if(best < std::numeric_limits<double>::infinity()) at_prefix(M, best);
  return best;
}

} // namespace smt_test

#endif // SMT_TEST_INSERTION_ORDERS_H
