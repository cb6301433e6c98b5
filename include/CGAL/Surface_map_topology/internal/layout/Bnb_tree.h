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
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <deque>
#include <functional>
#include <unordered_map>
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

/// Positions of path vertices by id (exact: equal ids if and only if equal coordinates), so
/// that the tree stores one `int` per path vertex for the comparison of 4.4.4 instead of a
/// `Vec3` (24 bytes). Negative zero is stored as zero, as `==` on coordinates treats them.
class Bnb_point_table {
public:
  int id(const Vec3& p) {
    Key k;
    for(int i = 0; i < 3; ++i) {
      const double c = p[i] + 0.0;  // -0.0 + 0.0 == +0.0
      std::memcpy(&k[i], &c, sizeof c);
    }
    auto it = ids_.find(k);
    if(it != ids_.end()) return it->second;
    const int n = static_cast<int>(points_.size());
    ids_.emplace(k, n);
    points_.push_back(p);
    return n;
  }
  const Vec3& point(int id) const { return points_[id]; }
  /// Approximate bytes (entries of the map with their node overhead, the point array).
  std::size_t bytes() const { return ids_.size() * (sizeof(Key) + 2 * sizeof(void*) + 16) + ids_.bucket_count() * sizeof(void*) + points_.capacity() * sizeof(Vec3); }

private:
  using Key = std::array<std::uint64_t, 3>;
  struct Key_hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t x = k[0] * 0x9e3779b97f4a7c15ull;
      x ^= (k[1] + 0x632be59bd9b4e019ull) * 0xbf58476d1ce4e5b9ull;
      x ^= (k[2] + 0x94d049bb133111ebull) * 0x94d049bb133111ebull;
      return static_cast<std::size_t>(x ^ (x >> 31));
    }
  };
  std::unordered_map<Key, int, Key_hash> ids_;
  std::vector<Vec3> points_;
};

/// Registered states by embedding hash (4.4.4): open addressing with linear probing over
/// (hash, node) slots, about 24 bytes per state at the maximum load of one half (a map of
/// vectors costs about 100). Entries are never removed.
class Bnb_state_hash {
public:
  /// Calls `f(node)` for the states registered under hash `h` until it returns true.
  template <class F>
  bool find_if(std::uint64_t h, F&& f) const {
    if(slots_.empty()) return false;
    for(std::size_t i = home(h);; i = (i + 1) & (slots_.size() - 1)) {
      const Slot& s = slots_[i];
      if(s.node < 0) return false;
      if(s.hash == h && f(s.node)) return true;
    }
  }
  void insert(std::uint64_t h, int node) {
    if(2 * (count_ + 1) > slots_.size()) grow();
    place(h, node);
    ++count_;
  }
  std::size_t size() const { return count_; }
  std::size_t bytes() const { return slots_.capacity() * sizeof(Slot); }

private:
  struct Slot {
    std::uint64_t hash = 0;
    int node = -1;
  };
  std::size_t home(std::uint64_t h) const {
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    return static_cast<std::size_t>(h) & (slots_.size() - 1);
  }
  void place(std::uint64_t h, int node) {
    std::size_t i = home(h);
    while(slots_[i].node >= 0) i = (i + 1) & (slots_.size() - 1);
    slots_[i] = {h, node};
  }
  void grow() {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(old.empty() ? 64 : 2 * old.size(), Slot());
    for(const Slot& s : old)
      if(s.node >= 0) place(s.hash, s.node);
  }
  std::vector<Slot> slots_;
  std::size_t count_ = 0;
};

class Bnb_tree {
public:
  struct Node {
    double lb = 0;
    double priority = 0;        // queue priority while queued (4.4.6)
    int parent = -1;
    int edge = -1;              // layout edge inserted from the parent
    int live_children = 0;      // children not yet released
    // Positions of the inserted path after insertion (4.4.4), as `Bnb_point_table` ids:
    // `points` ids from `points_at` in the tree's id arena (registered nodes only).
    int points = 0;
    std::size_t points_at = 0;
    bool expanded = false, released = false, registered = false;
    // The paths of `candidates` were dropped to respect the cache cap; their edges, costs and
    // bounds are kept and the paths are traced again when the state is expanded.
    bool paths_dropped = false;
    std::vector<int> path;       // inserted path (Path_node encoding of the parent's mesh), until released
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

  /// Adds the child of `parent` obtained by inserting `path` for layout edge `e`.
  int add_child(int parent, int e, std::vector<int> path) {
    Node n;
    n.parent = parent;
    n.edge = e;
    n.path = std::move(path);
    account(n, +1);
    nodes_.push_back(std::move(n));
    ++nodes_[parent].live_children;
    return static_cast<int>(nodes_.size()) - 1;
  }

  /// Keeps the positions of the path inserted into node `id` (not the root), whose embedding
  /// is `M`, for `same_embedding()`: the node enters the hash table (4.4.4). Registered nodes
  /// stay there for good, so their ids go to an arena (a deque: no capacity slack, no copy
  /// when it grows) and are never removed.
  void register_points(int id, const Layout_embedding& M) {
    Node& n = nodes_[id];
    n.registered = true;
    if(id == 0) return;  // the root's paths are those of the start state
    const std::vector<int>& verts = M.path(n.edge);
    n.points = static_cast<int>(verts.size());
    n.points_at = point_ids_.size();
    for(int v : verts) point_ids_.push_back(points_.id(M.mesh().point[v]));
  }

  Node& node(int id) { return nodes_[id]; }
  std::size_t size() const { return nodes_.size(); }

  void set_candidates(int id, std::vector<Bnb_candidate> cand) {
    account(nodes_[id], -1);
    nodes_[id].candidates = std::move(cand);
    nodes_[id].paths_dropped = false;
    account(nodes_[id], +1);
  }

  /// Bytes of the candidate paths held by node `id` (what `drop_candidate_paths()` frees).
  std::size_t candidate_path_bytes(int id) const {
    std::size_t b = 0;
    for(const Bnb_candidate& c : nodes_[id].candidates) b += c.nodes.capacity() * sizeof(int);
    return b;
  }
  /// Whether node `id` holds candidate paths that `drop_candidate_paths()` could free.
  bool holds_candidate_paths(int id) const { return !nodes_[id].paths_dropped && !nodes_[id].candidates.empty(); }
  /// Frees the paths of the candidates of node `id` (a queued state: no descendant uses
  /// them), keeping edge, cost and bound; returns the bytes freed.
  std::size_t drop_candidate_paths(int id) {
    Node& n = nodes_[id];
    const std::size_t b = candidate_path_bytes(id);
    for(Bnb_candidate& c : n.candidates) std::vector<int>().swap(c.nodes);
    n.paths_dropped = true;
    bytes_ -= b;
    return b;
  }

  /// The state is discarded (pruned, redundant, dead end, solution, or its subtree is done):
  /// its candidates and the path replayed by `rebuild()` go (no live descendant needs them);
  /// the positions stay (registered nodes), as the hash table may compare against them.
  void release(int id) {
    while(id >= 0) {
      Node& n = nodes_[id];
      if(n.released) return;
      n.released = true;
      account(n, -1);
      std::vector<Bnb_candidate>().swap(n.candidates);
      std::vector<int>().swap(n.path);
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
      if(p.size() != static_cast<std::size_t>(n.points)) return false;
      for(std::size_t i = 0; i < p.size(); ++i)
        if(M.mesh().point[p[i]] != points_.point(point_ids_[n.points_at + i])) return false;
    }
    return count == M.number_of_embedded_edges() - base_embedded_;
  }

  /// Edges embedded in the start state (their paths are shared by all nodes).
  void set_base_embedded(int k) { base_embedded_ = k; }

  /// Bytes held by the tree (nodes, their vectors, the point table), kept up to date
  /// incrementally. Counted from the data, so the same for every run of the same input.
  std::size_t bytes() const { return bytes_ + node_bytes() + point_bytes(); }
  /// Parts of `bytes()`: the node records, and the positions kept for the hash comparisons.
  std::size_t node_bytes() const { return nodes_.size() * sizeof(Node); }
  std::size_t point_bytes() const { return point_ids_.size() * sizeof(int) + points_.bytes(); }

private:
  void account(const Node& n, int sign) {
    std::size_t b = n.path.capacity() * sizeof(int) + n.candidates.capacity() * sizeof(Bnb_candidate);
    for(const Bnb_candidate& c : n.candidates) b += c.nodes.capacity() * sizeof(int);
    if(sign > 0) bytes_ += b; else bytes_ -= b;
  }

  int ne_;
  int base_embedded_ = 0;
  // A deque: node references stay valid as nodes are added, and growing it never holds two
  // copies of the array (a vector's reallocation did, at up to 10^6 nodes).
  std::deque<Node> nodes_;
  std::deque<int> point_ids_;
  Bnb_point_table points_;
  std::size_t bytes_ = 0;
};

/// A queued state (4.4.6): ordered by priority, then bound, then creation order (a total order,
/// so the pop sequence does not depend on how the heap is laid out).
struct Bnb_entry {
  double priority, lb;
  int id;
  std::uint32_t seq = 0;  // set by `Bnb_queue::push()` (tells a live entry from a removed one)
  bool operator>(const Bnb_entry& o) const {
    if(priority != o.priority) return priority > o.priority;
    if(lb != o.lb) return lb > o.lb;
    return id > o.id;
  }
};

/// The open states: a binary min-heap (the same pops as `std::priority_queue` with
/// `std::greater`) that also removes a given state (lazily: its entry is skipped when it
/// reaches the top, and the heap is rebuilt when skipped entries outnumber the live ones), and
/// whose live entries can be scanned (cache cap, `Branch_and_bound_settings::candidate_cache_mb`).
class Bnb_queue {
public:
  bool empty() const { return live_ == 0; }
  std::size_t size() const { return live_; }
  const Bnb_entry& top() {
    skip_removed();
    return heap_.front();
  }
  void push(Bnb_entry e) {
    if(static_cast<std::size_t>(e.id) >= queued_.size()) queued_.resize(std::max<std::size_t>(2 * queued_.size(), e.id + 1), 0);
    e.seq = ++seq_;
    queued_[e.id] = e.seq;
    ++live_;
    heap_.push_back(e);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<Bnb_entry>());
  }
  void pop() {
    skip_removed();
    queued_[heap_.front().id] = 0;
    --live_;
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<Bnb_entry>());
    heap_.pop_back();
  }
  /// Removes the queued state `id` (not the top one necessarily).
  void remove(int id) {
    queued_[id] = 0;
    --live_;
    if(heap_.size() > 2 * live_ + 64) {
      heap_.erase(std::remove_if(heap_.begin(), heap_.end(), [&](const Bnb_entry& e) { return !live(e); }), heap_.end());
      std::make_heap(heap_.begin(), heap_.end(), std::greater<Bnb_entry>());
    }
  }
  /// Calls `f(entry)` for every queued state (in heap order).
  template <class F>
  void for_each(F&& f) const {
    for(const Bnb_entry& e : heap_)
      if(live(e)) f(e);
  }
  std::size_t bytes() const { return heap_.capacity() * sizeof(Bnb_entry) + queued_.capacity() * sizeof(std::uint32_t); }

private:
  bool live(const Bnb_entry& e) const { return queued_[e.id] == e.seq; }
  void skip_removed() {
    while(!live(heap_.front())) {
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<Bnb_entry>());
      heap_.pop_back();
    }
  }
  std::vector<Bnb_entry> heap_;
  std::vector<std::uint32_t> queued_;  // per tree node: `seq` of its live entry, 0 if none
  std::uint32_t seq_ = 0;
  std::size_t live_ = 0;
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
