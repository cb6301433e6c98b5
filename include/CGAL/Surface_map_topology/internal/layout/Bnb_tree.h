// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Decision tree of the branch-and-bound layout embedding (thesis 4.4.7): each node caches the
// path inserted on the tree edge from its parent and the candidate paths it recomputed, so a
// state is rebuilt by replaying its branch and its candidates are found by walking to the root.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_BNB_TREE_H
#define CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_BNB_TREE_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/shortest_paths.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {
namespace internal {
namespace layout {

/// A candidate path p(M(s), e) (thesis 4.4.3) as cached in the decision tree.
struct Bnb_candidate {
  int edge = -1;
  double cost = 0;   // cost of the path
  double bound = 0;  // shortest distance in the search graph (Traced_path::graph_cost), <= cost
  std::vector<int> nodes;  // Path_node encoding of the mesh of the state that computed it
};

class Bnb_tree {
public:
  struct Node {
    int parent = -1;
    int edge = -1;              // layout edge inserted from the parent
    int live_children = 0;      // children not yet released
    double lb = 0;
    bool expanded = false, released = false, registered = false;
    std::vector<int> path;      // inserted path (Path_node encoding of the parent's mesh)
    std::vector<Vec3> points;   // its positions after insertion (exact comparison, 4.4.4)
    std::vector<Bnb_candidate> candidates;  // candidates recomputed in this state
  };

  explicit Bnb_tree(int layout_edges) : ne_(layout_edges) {}

  int add_root(std::vector<Bnb_candidate> cand) {
    nodes_.emplace_back();
    nodes_.back().candidates = std::move(cand);
    nodes_.back().registered = true;
    account(nodes_.back(), +1);
    return 0;
  }

  /// Adds the child of `parent` obtained by inserting `path` for layout edge `e`; `M` is the
  /// child's embedding (for the positions of the new path when `keep_points`).
  int add_child(int parent, int e, std::vector<int> path, const Layout_embedding& M, bool keep_points) {
    Node n;
    n.parent = parent;
    n.edge = e;
    n.path = std::move(path);
    if(keep_points) n.points = M.path_points(e);
    n.registered = keep_points;
    account(n, +1);
    nodes_.push_back(std::move(n));
    ++nodes_[parent].live_children;
    return static_cast<int>(nodes_.size()) - 1;
  }

  Node& node(int id) { return nodes_[id]; }
  std::size_t size() const { return nodes_.size(); }

  void set_candidates(int id, std::vector<Bnb_candidate> cand) {
    account(nodes_[id], -1);
    nodes_[id].candidates = std::move(cand);
    account(nodes_[id], +1);
  }

  /// The state is discarded (pruned, redundant, dead end, solution, or its subtree is done):
  /// its candidates go; its path stays only while the hash table may compare against it.
  void release(int id) {
    while(id >= 0) {
      Node& n = nodes_[id];
      if(n.released) return;
      n.released = true;
      account(n, -1);
      std::vector<Bnb_candidate>().swap(n.candidates);
      if(!n.registered) {
        std::vector<int>().swap(n.path);
        std::vector<Vec3>().swap(n.points);
      }
      account(n, +1);
      const int p = n.parent;
      if(p < 0) return;
      Node& pn = nodes_[p];
      --pn.live_children;
      if(!(pn.expanded && pn.live_children == 0)) return;
      id = p;
    }
  }

  /// All children of `id` have been created.
  void expanded(int id) {
    nodes_[id].expanded = true;
    if(nodes_[id].live_children == 0) release(id);
  }

  /// Rebuilds M(s) by replaying the cached paths of the branch from `start` (4.4.7).
  Layout_embedding rebuild(const Layout_embedding& start, int id) const {
    std::vector<int> chain;
    for(int k = id; k > 0; k = nodes_[k].parent) chain.push_back(k);
    Layout_embedding M = start;
    for(auto it = chain.rbegin(); it != chain.rend(); ++it) M.insert_path(nodes_[*it].edge, nodes_[*it].path);
    return M;
  }

  /// Candidate of every unembedded edge of M(s): the nearest cached one on the branch.
  /// `own[e]` tells whether the candidate of `e` was computed in this very state.
  std::vector<const Bnb_candidate*> candidates(int id, const Layout_embedding& M, std::vector<char>* own = nullptr) const {
    std::vector<const Bnb_candidate*> c(ne_, nullptr);
    if(own) own->assign(ne_, 0);
    int missing = 0;
    for(int e = 0; e < ne_; ++e)
      if(!M.is_embedded(e)) ++missing;
    for(int k = id; k >= 0 && missing > 0; k = nodes_[k].parent)
      for(const Bnb_candidate& b : nodes_[k].candidates)
        if(!M.is_embedded(b.edge) && !c[b.edge]) {
          c[b.edge] = &b;
          --missing;
          if(own && k == id) (*own)[b.edge] = 1;
        }
    return c;
  }

  /// Whether node `id` (registered) has exactly the embedding `M` (thesis 4.4.4: compare on
  /// equal hashes): same embedded edges, and equal positions along every path.
  bool same_embedding(int id, const Layout_embedding& M) const {
    int count = 0;
    for(int k = id; k > 0; k = nodes_[k].parent) {
      const Node& n = nodes_[k];
      ++count;
      if(!M.is_embedded(n.edge)) return false;
      const std::vector<int>& p = M.path(n.edge);
      if(p.size() != n.points.size()) return false;
      for(std::size_t i = 0; i < p.size(); ++i)
        if(M.mesh().point[p[i]] != n.points[i]) return false;
    }
    return count == M.number_of_embedded_edges() - base_embedded_;
  }

  /// Edges embedded in the start state (their paths are shared by all nodes).
  void set_base_embedded(int k) { base_embedded_ = k; }

  /// Bytes held by the tree (nodes and their vectors), kept up to date incrementally.
  std::size_t bytes() const { return bytes_ + nodes_.capacity() * sizeof(Node); }

private:
  void account(const Node& n, int sign) {
    std::size_t b = n.path.capacity() * sizeof(int) + n.points.capacity() * sizeof(Vec3) +
                    n.candidates.capacity() * sizeof(Bnb_candidate);
    for(const Bnb_candidate& c : n.candidates) b += c.nodes.capacity() * sizeof(int);
    if(sign > 0) bytes_ += b; else bytes_ -= b;
  }

  int ne_;
  int base_embedded_ = 0;
  std::vector<Node> nodes_;
  std::size_t bytes_ = 0;
};

/// Conflicts between the candidate paths of a state (thesis 4.4.5): interference of target
/// elements and wrong orders at landmarks, as in `compute_candidate_paths()`. Result: per
/// layout edge, the sorted layout edges in conflict with it.
inline std::vector<std::vector<int>> bnb_conflicts(const Layout_embedding& M, const std::vector<const Bnb_candidate*>& cand) {
  const int ne = M.number_of_layout_edges();
  std::vector<Traced_path> paths(ne);
  std::vector<std::vector<long long>> el(ne);
  for(int e = 0; e < ne; ++e) {
    if(!cand[e]) continue;
    paths[e].found = true;
    paths[e].nodes = cand[e]->nodes;
    paths[e].cost = paths[e].length = cand[e]->cost;
    el[e] = path_elements(M, cand[e]->nodes);
  }
  std::vector<std::pair<int, int>> pairs;
  for(int a = 0; a < ne; ++a)
    for(int b = a + 1; b < ne; ++b)
      if(cand[a] && cand[b] && sorted_lists_intersect(el[a], el[b])) pairs.push_back({a, b});
  ordering_conflicts(M, paths, pairs);
  std::vector<std::vector<int>> conf(ne);
  for(const auto& pr : pairs) {
    conf[pr.first].push_back(pr.second);
    conf[pr.second].push_back(pr.first);
  }
  for(auto& c : conf) {
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
  }
  return conf;
}

} // namespace layout
} // namespace internal
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_BNB_TREE_H
