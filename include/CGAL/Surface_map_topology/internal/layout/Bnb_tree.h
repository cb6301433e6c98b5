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
#include <limits>
#include <stdexcept>
#include <string>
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

/// Registered states by embedding hash (4.4.4): open addressing with linear probing, the
/// hashes and the nodes in two arrays (12 bytes a slot; a struct of both pads to 16) at a
/// load of at most three quarters, about 16-32 bytes per state (a map of vectors costs about
/// 100). Entries are never removed.
class Bnb_state_hash {
public:
  /// Calls `f(node)` for the states registered under hash `h` until it returns true.
  template <class F>
  bool find_if(std::uint64_t h, F&& f) const {
    if(nodes_.empty()) return false;
    for(std::size_t i = home(h);; i = (i + 1) & (nodes_.size() - 1)) {
      if(nodes_[i] < 0) return false;
      if(hashes_[i] == h && f(nodes_[i])) return true;
    }
  }
  void insert(std::uint64_t h, int node) {
    if(4 * (count_ + 1) > 3 * nodes_.size()) grow();
    place(h, node);
    ++count_;
  }
  std::size_t size() const { return count_; }
  std::size_t bytes() const { return hashes_.capacity() * sizeof(std::uint64_t) + nodes_.capacity() * sizeof(std::int32_t); }

private:
  std::size_t home(std::uint64_t h) const {
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    return static_cast<std::size_t>(h) & (nodes_.size() - 1);
  }
  void place(std::uint64_t h, int node) {
    std::size_t i = home(h);
    while(nodes_[i] >= 0) i = (i + 1) & (nodes_.size() - 1);
    hashes_[i] = h;
    nodes_[i] = node;
  }
  void grow() {
    std::vector<std::uint64_t> old_hashes;
    std::vector<std::int32_t> old_nodes;
    old_hashes.swap(hashes_);
    old_nodes.swap(nodes_);
    const std::size_t n = old_nodes.empty() ? 64 : 2 * old_nodes.size();
    hashes_.assign(n, 0);
    nodes_.assign(n, -1);
    for(std::size_t i = 0; i < old_nodes.size(); ++i)
      if(old_nodes[i] >= 0) place(old_hashes[i], old_nodes[i]);
  }
  std::vector<std::uint64_t> hashes_;
  std::vector<std::int32_t> nodes_;
  std::size_t count_ = 0;
};

/// Sequences of `Bnb_point_table` ids, appended and never removed, in a compact code: the
/// length, then each id as the zigzag varint of its difference to the previous one (the ids
/// of a path's vertices are mostly consecutive: they are numbered as first seen, along paths),
/// about 1.3 bytes an id instead of 4. Exact: decoding gives the ids back.
class Bnb_id_arena {
public:
  /// Appends `ids`; returns the offset to read them from.
  std::size_t append(const std::vector<int>& ids) {
    const std::size_t at = bytes_.size();
    put(ids.size());
    long long prev = 0;
    for(int id : ids) {
      const long long d = id - prev;
      put(d < 0 ? ((static_cast<std::uint64_t>(-d) << 1) - 1) : (static_cast<std::uint64_t>(d) << 1));
      prev = id;
    }
    return at;
  }
  /// Reads the sequence at `at` through `f(count)` once, then `f_id(id)` for each id until one
  /// returns false; returns whether all were accepted.
  template <class Count, class Id>
  bool read(std::size_t at, Count&& f, Id&& f_id) const {
    const std::size_t n = static_cast<std::size_t>(get(at));
    if(!f(n)) return false;
    long long prev = 0;
    for(std::size_t i = 0; i < n; ++i) {
      const std::uint64_t z = get(at);
      prev += (z & 1) ? -static_cast<long long>((z + 1) >> 1) : static_cast<long long>(z >> 1);
      if(!f_id(static_cast<int>(prev))) return false;
    }
    return true;
  }
  std::size_t bytes() const { return bytes_.size(); }

private:
  void put(std::uint64_t x) {
    while(x >= 0x80) {
      bytes_.push_back(static_cast<std::uint8_t>(x | 0x80));
      x >>= 7;
    }
    bytes_.push_back(static_cast<std::uint8_t>(x));
  }
  std::uint64_t get(std::size_t& at) const {
    std::uint64_t x = 0;
    for(int shift = 0;; shift += 7) {
      const std::uint8_t b = bytes_[at++];
      x |= static_cast<std::uint64_t>(b & 0x7f) << shift;
      if(!(b & 0x80)) return x;
    }
  }
  // A deque: no capacity slack and no copy when it grows.
  std::deque<std::uint8_t> bytes_;
};

/// The paths of an embedding as the hash and the exact comparison of 4.4.4 read them: which
/// edges are embedded, and the positions along each path.
class Bnb_embedding_points {
public:
  explicit Bnb_embedding_points(const Layout_embedding& M) : M_(M) {}
  int number_of_layout_edges() const { return M_.number_of_layout_edges(); }
  int number_of_embedded_edges() const { return M_.number_of_embedded_edges(); }
  bool is_embedded(int f) const { return M_.is_embedded(f); }
  std::size_t path_size(int f) const { return M_.path(f).size(); }
  const Vec3& path_point(int f, std::size_t k) const { return M_.mesh().point[M_.path(f)[k]]; }
  std::uint64_t hash() const { return M_.hash(); }

private:
  const Layout_embedding& M_;
};

/// A child M(s) + p(M(s), e) as `Bnb_embedding_points` would read it, without the child's copy
/// of the refined target (issue 7: eight such copies, ~4 MB each at 26k vertices, were alive
/// while a chunk of children was deduplicated). Inserting a path splits edges at their
/// midpoints and moves no vertex, so the child's paths are the parent's, and the new one's
/// vertices lie at its nodes' positions in the parent's mesh: a vertex's point, or the midpoint
/// of a parent edge (`Halfedge_mesh::split_edge` computes the same sum, IEEE addition being
/// commutative). Hash and comparisons are therefore those of the child, bit for bit.
class Bnb_child_view {
public:
  Bnb_child_view(const Layout_embedding& parent, int edge, const std::vector<int>& nodes) : parent_(parent), edge_(edge) {
    points_.reserve(nodes.size());
    for(int n : nodes) points_.push_back(Embedding_path_search::node_point(parent.mesh(), n));
  }
  int number_of_layout_edges() const { return parent_.number_of_layout_edges(); }
  int number_of_embedded_edges() const { return parent_.number_of_embedded_edges() + 1; }
  bool is_embedded(int f) const { return f == edge_ || parent_.is_embedded(f); }
  std::size_t path_size(int f) const { return f == edge_ ? points_.size() : parent_.path(f).size(); }
  const Vec3& path_point(int f, std::size_t k) const { return f == edge_ ? points_[k] : parent_.mesh().point[parent_.path(f)[k]]; }
  std::uint64_t hash() const {
    return embedding_hash(
        number_of_layout_edges(), [&](int f) { return path_size(f); }, [&](int f, std::size_t k) -> const Vec3& { return path_point(f, k); });
  }

private:
  const Layout_embedding& parent_;
  int edge_;
  std::vector<Vec3> points_;
};

/// The decision tree. Every state created (generated, not redundant) has a 16-byte record
/// (parent, inserted edge, offset of its positions) that stays for the whole search, as the
/// hash comparison of 4.4.4 walks the branches of registered states; what only the states
/// still in play need (bounds, the path replayed by `rebuild()`, candidates) lives in a pool
/// of `Node`s whose slots are reused once a state is released. The search keeps a few hundred
/// such states against 10^6 records (issue 7: 92 bytes for every generated state before).
class Bnb_tree {
public:
  /// Data of a state still in play: queued, being expanded, or expanded with children not
  /// released yet.
  struct Node {
    double lb = 0;
    double priority = 0;        // queue priority while queued (4.4.6)
    int live_children = 0;      // children not yet released
    bool expanded = false;
    // The paths of `candidates` were dropped to respect the cache cap; their edges, costs and
    // bounds are kept and the paths are traced again when the state is expanded.
    bool paths_dropped = false;
    std::vector<int> path;       // inserted path (Path_node encoding of the parent's mesh)
    std::vector<Bnb_candidate> candidates;  // candidates recomputed in this state
  };

  explicit Bnb_tree(int layout_edges) : ne_(layout_edges) {}

  int add_root(std::vector<Bnb_candidate> cand) {
    const int id = add_record(-1, -1);
    Node& n = node(id);
    n.candidates = std::move(cand);
    account(n, +1);
    return id;
  }

  /// Adds the child of `parent` obtained by inserting `path` for layout edge `e`.
  int add_child(int parent, int e, std::vector<int> path) {
    const int id = add_record(parent, e);
    Node& n = node(id);
    n.path = std::move(path);
    account(n, +1);
    ++node(parent).live_children;
    return id;
  }

  /// Keeps the positions of the path inserted into node `id` (not the root), whose embedding
  /// is `M`, for `same_embedding()`: the node enters the hash table (4.4.4). Registered nodes
  /// stay there for good, so their positions stay too (also once the node is released).
  void register_points(int id, const Layout_embedding& M) { register_points(id, Bnb_embedding_points(M)); }
  /// As above, for `M` read through `Bnb_embedding_points` or `Bnb_child_view`.
  template <class Paths>
  void register_points(int id, const Paths& M) {
    if(id == 0) return;  // the root's paths are those of the start state
    const int e = records_[id].edge;
    point_ids_.clear();  // a buffer kept across calls: no allocation per child
    for(std::size_t k = 0; k < M.path_size(e); ++k) point_ids_.push_back(points_.id(M.path_point(e, k)));
    if(ids_.bytes() > std::numeric_limits<std::uint32_t>::max()) throw std::length_error("Bnb_tree: more than 4 GB of positions");
    records_[id].points_at = static_cast<std::uint32_t>(ids_.append(point_ids_));
  }

  /// The data of node `id`. \pre `id` is not released.
  Node& node(int id) { return live_[records_[id].live]; }
  const Node& node(int id) const { return live_[records_[id].live]; }
  /// Nodes created (the records kept).
  std::size_t size() const { return records_.size(); }
  /// The pool slot of node `id` (stable until it is released). \pre `id` is not released.
  int slot(int id) const { return records_[id].live; }
  /// Nodes not released (the pool slots in use).
  std::size_t live_size() const { return live_.size() - free_.size(); }
  /// Pool slots ever allocated (the largest number of nodes in play at once).
  std::size_t pool_size() const { return live_.size(); }

  void set_candidates(int id, std::vector<Bnb_candidate> cand) {
    Node& n = node(id);
    account(n, -1);
    n.candidates = std::move(cand);
    n.paths_dropped = false;
    account(n, +1);
  }

  /// Bytes of the candidate paths held by node `id` (what `drop_candidate_paths()` frees).
  std::size_t candidate_path_bytes(int id) const {
    std::size_t b = 0;
    for(const Bnb_candidate& c : node(id).candidates) b += c.nodes.capacity() * sizeof(int);
    return b;
  }
  /// Whether node `id` holds candidate paths that `drop_candidate_paths()` could free.
  bool holds_candidate_paths(int id) const { return !node(id).paths_dropped && !node(id).candidates.empty(); }
  /// Frees the paths of the candidates of node `id` (a queued state: no descendant uses
  /// them), keeping edge, cost and bound; returns the bytes freed.
  std::size_t drop_candidate_paths(int id) {
    Node& n = node(id);
    const std::size_t b = candidate_path_bytes(id);
    for(Bnb_candidate& c : n.candidates) std::vector<int>().swap(c.nodes);
    n.paths_dropped = true;
    bytes_ -= b;
    return b;
  }

  /// The state is discarded (pruned, redundant, dead end, solution, or its subtree is done):
  /// its `Node` goes back to the pool (no live descendant needs its candidates or path); the
  /// record and the positions stay, as the hash table may compare against them.
  void release(int id) {
    while(id >= 0) {
      Record& r = records_[id];
      if(r.live < 0) return;
      Node& n = live_[r.live];
      account(n, -1);
      n = Node();
      free_.push_back(r.live);
      r.live = -1;
      const int p = r.parent;
      if(p < 0) return;
      Node& pn = node(p);
      --pn.live_children;
      if(!(pn.expanded && pn.live_children == 0)) return;
      id = p;
    }
  }

  /// All children of `id` have been created.
  void expanded(int id) {
    node(id).expanded = true;
    if(node(id).live_children == 0) release(id);
  }

  /// Rebuilds M(s) by replaying the cached paths of the branch from `start` (4.4.7).
  /// \pre `id` is not released (nor, then, are its ancestors).
  Layout_embedding rebuild(const Layout_embedding& start, int id) const {
    std::vector<int> chain;
    for(int k = id; k > 0; k = records_[k].parent) chain.push_back(k);
    Layout_embedding M = start;
    for(auto it = chain.rbegin(); it != chain.rend(); ++it) M.insert_path(records_[*it].edge, node(*it).path);
    return M;
  }

  /// Candidate of every unembedded edge of M(s): the nearest cached one on the branch.
  /// `own[e]` tells whether the candidate of `e` was computed in this very state.
  /// \pre `id` is not released.
  std::vector<const Bnb_candidate*> candidates(int id, const Layout_embedding& M, std::vector<char>* own = nullptr) const {
    std::vector<const Bnb_candidate*> c(ne_, nullptr);
    if(own) own->assign(ne_, 0);
    int missing = 0;
    for(int e = 0; e < ne_; ++e)
      if(!M.is_embedded(e)) ++missing;
    for(int k = id; k >= 0 && missing > 0; k = records_[k].parent)
      for(const Bnb_candidate& b : node(k).candidates)
        if(!M.is_embedded(b.edge) && !c[b.edge]) {
          c[b.edge] = &b;
          --missing;
          if(own && k == id) (*own)[b.edge] = 1;
        }
    return c;
  }

  /// Whether node `id` (registered) has exactly the embedding `M` (thesis 4.4.4: compare on
  /// equal hashes): same embedded edges, and equal positions along every path.
  bool same_embedding(int id, const Layout_embedding& M) const { return same_embedding(id, Bnb_embedding_points(M)); }
  /// As above, for `M` read through `Bnb_embedding_points` or `Bnb_child_view`.
  template <class Paths>
  bool same_embedding(int id, const Paths& M) const {
    int count = 0;
    for(int k = id; k > 0; k = records_[k].parent) {
      const Record& r = records_[k];
      ++count;
      if(!M.is_embedded(r.edge)) return false;
      std::size_t i = 0;
      const bool equal = ids_.read(
          r.points_at, [&](std::size_t n) { return n == M.path_size(r.edge); },
          [&](int pid) { return M.path_point(r.edge, i++) == points_.point(pid); });
      if(!equal) return false;
    }
    return count == M.number_of_embedded_edges() - base_embedded_;
  }

  /// Edges embedded in the start state (their paths are shared by all nodes).
  void set_base_embedded(int k) { base_embedded_ = k; }

  /// Bytes held by the tree (records, pool, the vectors of the nodes in play, the positions),
  /// kept up to date incrementally. Counted from the data, so the same for every run of the
  /// same input.
  std::size_t bytes() const { return bytes_ + node_bytes() + point_bytes(); }
  /// Parts of `bytes()`: the records and the pool, and the positions kept for the hash
  /// comparisons.
  std::size_t node_bytes() const { return records_.size() * sizeof(Record) + live_.size() * sizeof(Node) + free_.capacity() * sizeof(int); }
  std::size_t point_bytes() const { return ids_.bytes() + points_.bytes(); }

private:
  // What every created state keeps (16 bytes): its place in the tree and its positions.
  struct Record {
    std::int32_t parent = -1;
    std::int32_t edge = -1;       // layout edge inserted from the parent
    std::int32_t live = -1;       // slot of its `Node` in the pool, -1 once released
    std::uint32_t points_at = 0;  // offset of its positions in `ids_` (registered nodes)
  };

  int add_record(int parent, int e) {
    if(records_.size() >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
      throw std::length_error("Bnb_tree: more than 2^31 nodes");
    Record r;
    r.parent = parent;
    r.edge = e;
    if(free_.empty()) {
      r.live = static_cast<std::int32_t>(live_.size());
      live_.emplace_back();
    } else {
      r.live = free_.back();
      free_.pop_back();
    }
    records_.push_back(r);
    return static_cast<int>(records_.size()) - 1;
  }

  void account(const Node& n, int sign) {
    std::size_t b = n.path.capacity() * sizeof(int) + n.candidates.capacity() * sizeof(Bnb_candidate);
    for(const Bnb_candidate& c : n.candidates) b += c.nodes.capacity() * sizeof(int);
    if(sign > 0) bytes_ += b; else bytes_ -= b;
  }

  int ne_;
  int base_embedded_ = 0;
  // Deques: references stay valid as elements are added, and growing never holds two copies
  // of the array (a vector's reallocation did, at up to 10^6 nodes).
  std::deque<Record> records_;
  std::deque<Node> live_;
  std::vector<int> free_;  // released pool slots
  Bnb_id_arena ids_;
  Bnb_point_table points_;
  std::vector<int> point_ids_;  // `register_points()`'s buffer
  std::size_t bytes_ = 0;
};

/// A queued state (4.4.6): ordered by priority, then bound, then creation order (a total order,
/// so the pop sequence does not depend on how the heap is laid out).
struct Bnb_entry {
  double priority, lb;
  int id;
  std::uint32_t seq = 0;  // set by `Bnb_queue::push()` (tells a live entry from a removed one)
  int slot = -1;          // set by `Bnb_queue::push()`: the pool slot of `id` (`Bnb_tree::slot()`)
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
/// A queued node is not released, so its pool slot in `tree` names it while it is queued.
class Bnb_queue {
public:
  /// \param tree the tree whose pool slots name the queued states (it must outlive the queue)
  explicit Bnb_queue(const Bnb_tree& tree) : tree_(tree) {}
  bool empty() const { return live_ == 0; }
  std::size_t size() const { return live_; }
  const Bnb_entry& top() {
    skip_removed();
    return heap_.front();
  }
  void push(Bnb_entry e) {
    e.seq = ++seq_;
    e.slot = checked_slot(e.id);
    if(static_cast<std::size_t>(e.slot) >= queued_.size()) queued_.resize(e.slot + 1, 0);
    queued_[e.slot] = e.seq;
    ++live_;
    heap_.push_back(e);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<Bnb_entry>());
  }
  void pop() {
    skip_removed();
    queued_[heap_.front().slot] = 0;
    --live_;
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<Bnb_entry>());
    heap_.pop_back();
  }
  /// Removes the queued state `id` (not the top one necessarily).
  void remove(int id) {
    const int slot = checked_slot(id);
    if(static_cast<std::size_t>(slot) >= queued_.size() || queued_[slot] == 0)
      throw std::logic_error("Bnb_queue: state " + std::to_string(id) + " is not queued");
    queued_[slot] = 0;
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
  /// Entries in the heap, skipped (removed) ones included.
  std::size_t entries() const { return heap_.size(); }
  /// Approximate bytes (the heap and the sequence numbers by slot).
  std::size_t bytes() const { return heap_.capacity() * sizeof(Bnb_entry) + queued_.capacity() * sizeof(std::uint32_t); }

private:
  // A released node has no slot; queueing one would break the invariant above.
  int checked_slot(int id) const {
    const int slot = tree_.slot(id);
    if(slot < 0) throw std::logic_error("Bnb_queue: state " + std::to_string(id) + " was released");
    return slot;
  }
  // Sequence numbers are unique (from 1) and a slot holds 0 when its node is not queued, so an
  // entry of a popped, removed or re-pushed node never matches.
  bool live(const Bnb_entry& e) const { return queued_[e.slot] == e.seq; }
  void skip_removed() {
    while(!live(heap_.front())) {
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<Bnb_entry>());
      heap_.pop_back();
    }
  }
  const Bnb_tree& tree_;
  std::vector<Bnb_entry> heap_;
  // Pool slot -> `seq` of the live entry of its node (0: none): indexed by slot, as the pool
  // holds the few nodes in play, not the 10^6 tree nodes (an array over those cost 4-8 MB,
  // issue 7), and a vector read replaces a hash lookup per push, pop and top.
  std::vector<std::uint32_t> queued_;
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
