// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Branch-and-bound layout embedding (thesis 4.4): searches insertion sequences for the
// shortest shortest-path embedding, with candidate-path lower bounds, redundant-state hashing,
// delayed non-conflicting insertions, mixed priority, a decision-tree cache, greedy
// initialization and a deterministic two-thread evaluation of children.
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_BRANCH_AND_BOUND_H
#define CGAL_SURFACE_MAP_TOPOLOGY_BRANCH_AND_BOUND_H

#include <CGAL/Surface_map_topology/Layout_embedding.h>
#include <CGAL/Surface_map_topology/greedy_embedding.h>
#include <CGAL/Surface_map_topology/shortest_paths.h>
#include <CGAL/Surface_map_topology/internal/layout/Bnb_tree.h>
#include <CGAL/Surface_map_topology/internal/layout/Crossing_relaxation.h>
#include <CGAL/Surface_map_topology/internal/layout/Cycle_bound.h>
#include <CGAL/Surface_map_topology/internal/layout/Neighbourhood_search.h>
#include <CGAL/Surface_map_topology/internal/layout/Rotation_bound.h>
#include <CGAL/Surface_map_topology/internal/layout/Subgradient_ascent.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <queue>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {

/// \ingroup PkgSurfaceMapTopologyRef
/// Default worker count of `Branch_and_bound_settings::threads`: min(2, hardware threads), 1
/// when the hardware concurrency is unknown.
/// \return 1 or 2. Complexity: constant.
inline int default_bnb_threads() {
  const unsigned hw = std::thread::hardware_concurrency();
  return hw >= 2 ? 2 : 1;
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Settings of `branch_and_bound_embedding()`. The four `use_*` switches disable one feature
/// each for the ablation study of thesis Fig. 4.13.
struct Branch_and_bound_settings {
  /// Wall-clock limit in seconds for the whole call, greedy initialization included.
  double time_limit = 60.0;
  /// Relative optimality gap alpha (4.4.2): stop when (UB - LB) / UB <= alpha, and prune every
  /// state whose lower bound is at least (1 - alpha) UB. 0 asks for a proof of optimality.
  double relative_gap = 0.01;
  /// Initial incumbent and upper bound from the greedy baselines (4.5).
  bool greedy_initialization = true;
  /// The greedy methods run for the initialization (in parallel when `threads > 1`).
  /// Default order: the fast methods first, Praun's (slowest, often failing on large targets)
  /// last, so that with one thread the initialization's budget is not spent on it first. With
  /// two or more threads Praun's method is started first, next to the others run one after
  /// another (it takes about as long as they do together on 26k vertex targets); results are
  /// offered in list order either way.
  std::vector<Greedy_method> greedy_methods = {Greedy_method::shortest_first, Greedy_method::kraevoy,
                                               Greedy_method::schreiner, Greedy_method::praun};
  /// Path model of the greedy initialization. Any complete embedding is a valid incumbent, so
  /// the default runs the greedy baselines exactly as they run alone (thesis model).
  Path_model greedy_path_model = Path_model::refined_midpoints;
  /// Share of `time_limit` after which the search starts even if greedy methods are still
  /// running (wall clock). Methods are started in the order of `greedy_methods` (Praun's first
  /// with two or more threads) on up to `threads` threads of
  /// their own, also after the search has started (as threads free up), and run until they
  /// end, the time limit or the end of the search (see `finish_greedy`); a result finished
  /// after the start of the search is offered as incumbent at its end (it does not influence
  /// the search). The published code runs all greedy methods one after another without such
  /// a cap.
  double greedy_time_fraction = 0.5;
  /// When the search ends before the time limit (proof, gap, exhausted queue, state or memory
  /// limit), the greedy methods still running or not started yet run to their end (each within
  /// the time limit) before the result is returned, so that it is never worse than any greedy
  /// method that completes within the limit. False: they are stopped at once (and those not
  /// started are skipped).
  bool finish_greedy = true;
  /// Redundant states by embedding hash, compared exactly on equal hashes (4.4.4).
  bool use_hashing = true;
  /// Delay non-conflicting insertions and close conflict-free branches (4.4.5).
  bool use_delayed_insertions = true;
  /// Priority |C(s)| x lower bound (4.4.6); otherwise the lower bound alone.
  bool use_mixed_priority = true;
  /// Lower bound c(M) + sum of candidate path costs (4.4.3); otherwise c(M) alone.
  bool use_candidate_path_bounds = true;
  /// Nodes the traced paths may use. With `Path_model::original_midpoints` (default) the
  /// search graph of a state is a subgraph of its parent's, so the bound of 4.4.3 is a proven
  /// lower bound of every completion and a reported proof is a proof; with the thesis model
  /// `Path_model::refined_midpoints` refinement can open shortcuts and the bound can exceed
  /// the cheapest completion (by up to 2% measured, see the manual): proofs are then heuristic.
  Path_model path_model = Path_model::original_midpoints;
  /// Share of the candidate path sum left out of the lower bound: c(M) + (1 - slack) sum.
  /// Only useful with `Path_model::refined_midpoints`, where a slack at least as large as
  /// the shortcut gain makes the bound hold on the measured instances. 0 is the thesis bound.
  double bound_slack = 0.0;
  /// Children reuse the parent's candidate paths of edges not in conflict with the inserted
  /// edge (4.4.7); otherwise every child recomputes all its candidate paths. With
  /// `Path_model::original_midpoints` a reused candidate is still a shortest path (the paths
  /// inserted since share no element with it and the graph only shrinks), so it is also
  /// inserted as is, and a conflict-free state (4.4.5) is completed with its candidates as
  /// they are; the thesis model retraces candidates cached by an ancestor.
  bool cache_candidate_paths = true;
  /// Early pruning inside the candidate searches: each search of a child stops as soon as the
  /// child's bound is known to reach the pruning threshold (1 - alpha) UB (A* keys bound the
  /// cost of every path through the open nodes), counting the candidates still to be traced
  /// with their parent's bound in the sound model (a lower bound there). The same children are
  /// pruned as when all their searches run to the end, except that a child whose search would
  /// have ended blocked may be counted as pruned instead of a dead end (and then gets no
  /// `complete_dead_ends` completion). Off: the searches of session 3 (speed comparisons).
  bool capped_searches = true;
  /// With `Path_model::original_midpoints`: A* guided by the distances to the landmarks in the
  /// empty embedding (`Landmark_distances`, computed once per call), exact like the straight-line
  /// heuristic but settling far fewer nodes. Off: straight-line distances (for benchmarks).
  bool use_landmark_heuristic = true;
  /// With `Path_model::original_midpoints`: a child that is a dead end (an edge blocked in that
  /// model) is completed once in the thesis model (the blocked edge first, then the others by
  /// increasing index) and offered as incumbent. A primal heuristic only: bounds and pruning
  /// are unchanged, it finds shorter incumbents where the sound model is crowded. Its path
  /// searches are capped at `completion_share` of the other searches (counted, so runs stay
  /// deterministic).
  bool complete_dead_ends = true;
  /// Cap of the completions' path searches relative to all other path searches.
  double completion_share = 0.1;
  /// Worker threads (a pool created once per call) for evaluating children and greedy
  /// methods; results are merged in child order, so the outcome does not depend on the thread
  /// count. Default min(2, hardware threads): 1.3-1.6x faster proofs with 2 threads on an idle
  /// 2-core machine (manual); more threads are allowed but were not measured.
  int threads = default_bnb_threads();
  /// Memory guard: the search stops with status "memory_limit" when its own data (decision
  /// tree, queue, hash table) exceeds this many megabytes.
  double memory_limit_mb = 1024.0;
  /// Soft cap, in megabytes, on the candidate paths cached by queued states (4.4.7). When
  /// they exceed it, the paths of the queued states of worst priority (the last to be popped)
  /// are dropped down to 3/4 of the cap, keeping their edges, costs and bounds; a state whose
  /// paths were dropped traces them again when it is popped, in the same embedding with the
  /// same searches, so the paths are the same and the search (states, bounds, costs,
  /// sequence) does not depend on the cap (tested with a cap of 0). Counted from the data,
  /// never from the operating system, so runs stay deterministic. Infinite: no cap.
  double candidate_cache_mb = 32.0;
  /// Every `best_bound_interval`-th state taken from the queue is the one of smallest lower
  /// bound (the state that holds the global lower bound, 4.4.2) instead of the one of best
  /// priority (4.4.6), so that the global bound rises while the priority dives for incumbents.
  /// 0: always the priority (the thesis' rule).
  std::size_t best_bound_interval = 0;
  /// Progress lines (elapsed, UB, LB, gap, queue size) on `progress_stream` (std::cerr if null).
  bool progress = false;
  /// Seconds between progress lines.
  double progress_interval_s = 1.0;
  /// Stream for progress lines; std::cerr when null.
  std::ostream* progress_stream = nullptr;
  /// Bits of the embedding hash kept (1..64). Fewer bits force collisions: used by the tests
  /// to check that collisions are resolved by exact comparison.
  int hash_bits = 64;
  /// Stop after this many expanded states (0: no limit); makes runs reproducible across machines.
  std::size_t max_states = 0;
  /// Primal heuristic on the incumbent before the first expansion and on those found by the
  /// search: its insertion sequence is replayed in `greedy_path_model` as it is and with each
  /// edge moved to the front (fresh shortest paths, in parallel, the cheapest complete result
  /// offered as incumbent, repeated while it improves). Only incumbents change; bounds,
  /// pruning and the proof are untouched (as for greedy incumbents, the result may then be
  /// shorter than the optimum of `path_model`). Its path searches are capped at
  /// `improvement_share` of the other searches plus one round (counted, so runs stay
  /// deterministic). Off by default: on F2 it shortened 2 of 5 incumbents by 0.1% (manual).
  bool improve_incumbents = false;
  /// Cap of the improvement's path searches relative to all other path searches.
  double improvement_share = 0.2;
  /// Large-neighbourhood search on the incumbent (manual, "Session 7: large-neighbourhood
  /// search"): the paths of a small set of layout edges (an edge, a face, a vertex star, the two
  /// faces at an edge, the stars of both ends of an edge) are removed from the incumbent and
  /// inserted again by a small depth-first branch-and-bound over their insertion orders in
  /// `neighbourhood_path_model`; a cheaper result that the exact validator accepts is offered as
  /// incumbent. Only incumbents change; bounds, pruning and the proof are untouched (as for
  /// greedy incumbents, with the thesis model the result may be shorter than the optimum of
  /// `path_model`). Its path searches are capped at `neighbourhood_share` of the other searches
  /// plus E (E + 1) for E layout edges (counted, so runs stay deterministic). When on, it is
  /// started by a trigger that spares the proofs the search makes by itself
  /// (`neighbourhood_from_root`). Off by default: with it, the process RSS on the homer
  /// icosahedron reaches 200 MB within 800 expansions (manual, "Session 9: the neighbourhood
  /// search's trigger").
  bool neighbourhood_search = false;
  /// Cap of the neighbourhood search's path searches relative to all other path searches.
  double neighbourhood_share = 0.2;
  /// With `neighbourhood_search` in the thesis model: iterated local search (manual, "Session 10:
  /// diversified incumbents"). Once every neighbourhood has been tried on the base (a local
  /// optimum), a kick re-inserts the paths of the wheel of a landmark (its star and the edges of
  /// the faces around it) one by one in a seeded random order on the cheapest base seen, and the
  /// result becomes the base whatever its cost, so that the descent goes on from another
  /// arrangement; incumbents are still offered only when cheaper (never a costlier result).
  /// Counted within `neighbourhood_share`, deterministic. Off: the neighbourhood search stops at
  /// its local optimum (sessions 7-9). Ignored when `neighbourhood_path_model` is
  /// `Path_model::original_midpoints` (kicks are made in the thesis model only).
  bool neighbourhood_kicks = false;
  /// Seed of the kicks' insertion orders (`neighbourhood_kicks`).
  std::uint64_t neighbourhood_kick_seed = 1;
  /// Size of a kick (`neighbourhood_kicks`): the edges of the layout faces at the layout
  /// vertices within this many rings minus one of a landmark (1: its wheel; values below 1
  /// count as 1).
  int neighbourhood_kick_rings = 1;
  /// Kicks start from the current base (a local optimum reached after earlier kicks) when it
  /// costs at most this much more than the best base (relative), otherwise from the best.
  /// 0 (and negative values): always from the best.
  double neighbourhood_kick_accept = 0;
  /// The neighbourhood search starts at the root (session 7's schedule). False (default): it
  /// does nothing until the search stalls (`neighbourhood_trigger_states`,
  /// `neighbourhood_trigger_queue`, `neighbourhood_stall_states`; manual, "Session 9: the
  /// neighbourhood search's trigger"), so that the proofs the search makes by itself run exactly
  /// as without it.
  bool neighbourhood_from_root = false;
  /// Trigger of the neighbourhood search (counted in expansions, deterministic): after at least
  /// this many expanded states, a queue of at least `neighbourhood_trigger_queue` states starts
  /// it. The first expansions fill the queue on instances with many conflicting candidates (the
  /// root queues a child for each edge whose candidate conflicts, less the pruned, redundant and
  /// dead ones); the search proves the instances it proves quickly within them.
  std::size_t neighbourhood_trigger_states = 30;
  /// Queue size that starts the neighbourhood search (see `neighbourhood_trigger_states`): the
  /// open states a proof by the search must still close. 0: it starts after
  /// `neighbourhood_trigger_states` expansions.
  std::size_t neighbourhood_trigger_queue = 100;
  /// The neighbourhood search also starts once the global lower bound has not risen during this
  /// many expansions (0: never by this rule).
  std::size_t neighbourhood_stall_states = 5000;
  /// Thesis model: the neighbourhood search's base is compacted once its refined target has more
  /// than this many times the original vertices (`internal::layout::Neighbourhood_search`'s
  /// `compact_above`; less memory, slightly costlier incumbents at equal work: manual, "Session 8:
  /// the neighbourhood search as a default").
  double neighbourhood_compact_above = 4;
  /// Path model of the paths inserted by the neighbourhood search. The thesis model (default)
  /// works on the incumbent as it is (the greedy methods and the completions of dead ends
  /// produce it in that model). `Path_model::original_midpoints` keeps every incumbent in the
  /// model of the bounds (an incumbent of the thesis model is first repaired: its paths of the
  /// other model are inserted again), and needs a `start` without paths.
  Path_model neighbourhood_path_model = Path_model::refined_midpoints;
  /// With `Path_model::original_midpoints` and the candidate bounds: evaluations of the
  /// Lagrangian node-capacity bound at the root (`lagrangian_node_bound()`, subgradient
  /// ascent toward the incumbent). The root's bound is the larger of the candidate bound and
  /// the best Lagrangian bound; every state inherits it (its completions are completions of
  /// the root). 0: off, the search without it exactly.
  int lagrangian_root_iterations = 100;
  /// Evaluations of the Lagrangian bound at each popped state whose bound is within
  /// `lagrangian_state_window` of the pruning threshold, on the state's own search graph,
  /// warm-started from the root's best prices (needs the root's: `lagrangian_root_iterations`
  /// > 0). The state is pruned when the bound reaches the threshold; otherwise its children
  /// inherit the bound. 0: off.
  int lagrangian_state_iterations = 0;
  /// Relative window of `lagrangian_state_iterations`: popped states whose bound is at least
  /// (1 - relative_gap - window) UB get the state Lagrangian.
  double lagrangian_state_window = 0.03;
  /// With `Path_model::original_midpoints` and candidate bounds: evaluations of the Lagrangian
  /// relaxation of the face capacities at the root (issue 7; every intact original triangle is
  /// used at most once by the paths of a completion, which the independently traced candidates
  /// ignore). The root's bound becomes max(candidate bound, best relaxation bound) and every
  /// state inherits it (bounds are monotone along branches). 0: off, the search is unchanged.
  int crossing_lagrangian_iterations = 0;
  /// With `Path_model::original_midpoints` and candidate bounds, 1 or more: the rotation bound at the root
  /// (issue 7): the paths of a completion leave each landmark through distinct first steps in
  /// the layout's cyclic order, which the candidates ignore; per landmark the cheapest ordered
  /// choice of first steps bounds half of its edges' costs. Taken into the root's bound like
  /// the relaxation above. With r >= 2, also the first exits from disks of up to r rings of
  /// target vertices around each landmark (stronger on fine meshes; the disks stop before the
  /// next landmark, so 30 rings are never reached on the benchmark meshes). Default 30: sound,
  /// 0.04-0.7 s at the root, F2 instances proven with one expansion 8 -> 18 of 24 (manual).
  /// 0: off, the search is unchanged.
  int rotation_bound_rings = 30;
  /// With `rotation_bound_rings` >= 2: the disk part of the rotation bound in every state too,
  /// from the state's candidates and distances computed once (no further searches; the embedded
  /// paths keep their own first exits). False: at the root only.
  bool rotation_bound_every_state = false;
  /// With `rotation_bound_rings` >= 1: evaluations of the combined ascent at the root (issue 7,
  /// manual "Session 7: combined ascent"): the rotation bound's candidates, restricted searches
  /// and disk distances priced by node prices (the node-capacity Lagrangian's argument), warm-
  /// started from the root Lagrangian's best prices; taken into the root floor like the bounds
  /// above. Default 1: one evaluation at the Lagrangian's prices (nearly all of the gain:
  /// +0.08-0.94% on the icosahedra, +0.15-0.81% on the open F2 k = 16 instances, F2 bull k = 16
  /// walk 1 proven; 0.1-0.7 s there, 3 s on the 26k-vertex armadillo). 0: off, the search is
  /// unchanged.
  int rotation_ascent_iterations = 1;
  /// With `Path_model::original_midpoints` and candidate bounds: the separating-cycle bound at
  /// the root (issue 7, manual "Separating-cycle bound"). Every simple cycle of a genus-0 layout
  /// is a simple closed curve in every embedding and separates the landmarks off it as the layout
  /// does; the shortest closed walk of the root graph through its corners with those sides (a
  /// search in a Z_2 cover of cut parities) bounds its perimeter, and an LP over the layout
  /// edges combines the cycles. Taken into the root floor like the bounds above; needs a closed
  /// genus-0 layout and target (otherwise skipped). Measured: +3.8 to +9.9% over the floor of
  /// the six F1 icosahedra, priced by the root Lagrangian's prices. False: off, the search is
  /// unchanged.
  bool use_separating_cycle_bound = true;
  /// The cycles of the separating-cycle bound: every layout face and the boundary of the
  /// region around every connected set of at most this many layout vertices (1: the links of
  /// the vertices, 2: also of the edges' two ends, ...); more cycles, a higher bound, more time.
  int separating_cycle_set_size = 2;
  /// The most cover states one search of the separating-cycle bound settles (then the smallest
  /// bound of its frontier is taken, still a bound): caps time and memory (about 30 bytes per
  /// labelled state and thread) on large targets.
  std::size_t separating_cycle_work = 1000000;
  /// The most cuts in the cover of one cycle of the separating-cycle bound (at most 20; a cycle
  /// whose walk still violates a side then keeps the value of the cuts it has, a weaker bound).
  int separating_cycle_cuts = 12;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// A change of the global upper or lower bound during the search.
struct Bound_event {
  double time_s = 0;         ///< seconds since the start of the call
  double value = 0;          ///< new bound
  std::size_t states = 0;    ///< states expanded so far
  std::string source;        ///< what produced it ("greedy", "praun", "bnb", ...)
};

/// \ingroup PkgSurfaceMapTopologyRef
/// One greedy method run for the initialization.
struct Greedy_summary {
  Greedy_method method = Greedy_method::shortest_first;  ///< which method
  bool success = false;                                   ///< a complete embedding was found
  double cost = std::numeric_limits<double>::infinity();  ///< its cost
  double time_s = 0;                                      ///< its run time
  std::string status;                                     ///< its status message
  /// It ran to its end (a complete embedding or a dead end); false when it was not started,
  /// was stopped by the time limit or failed with an exception: the result of the
  /// branch-and-bound is then not compared with what the method would have found.
  bool completed = false;
};

/// \ingroup PkgSurfaceMapTopologyRef
/// Outcome of `branch_and_bound_embedding()`.
struct Branch_and_bound_result {
  bool found = false;  ///< a complete embedding is available
  /// "optimal" (queue exhausted), "gap" (relative gap reached), "time_limit", "state_limit",
  /// "memory_limit" or "no_solution"; "queue_exhausted" instead of "optimal" with
  /// `Path_model::refined_midpoints`, whose bound is not sound.
  std::string status;
  std::string message;                      ///< human-readable explanation of `status`
  Layout_embedding embedding;               ///< the incumbent (empty M_0 if none)
  std::vector<int> insertion_sequence;      ///< its insertion sequence
  double cost = std::numeric_limits<double>::infinity();  ///< c(M) of the incumbent
  /// Global lower bound at the end: min over the queue and over states pruned by the tolerance.
  double lower_bound = 0;
  /// Reached relative gap (UB - LB) / UB (not the tolerance); infinite without incumbent.
  double gap = std::numeric_limits<double>::infinity();
  /// The gap reached is within `relative_gap` and the bound is a proven one: only with
  /// `Path_model::original_midpoints` (the thesis model's bound is not sound, issue 7). The
  /// statement proven: no insertion order of this path model gives an embedding shorter
  /// than (1 - relative_gap) `cost`.
  bool proven = false;
  bool gap_reached = false;                 ///< gap <= relative_gap (for either path model)
  std::string best_source;                  ///< method that produced the incumbent
  double time_to_best_s = 0;                ///< when the incumbent was found
  double time_s = 0;                        ///< total wall-clock time
  double greedy_time_s = 0;                 ///< wall-clock time of the greedy initialization
  std::vector<Greedy_summary> greedy;       ///< the greedy runs of the initialization
  std::vector<Bound_event> upper_bound_events;  ///< incumbent improvements
  std::vector<Bound_event> lower_bound_events;  ///< global lower bound increases
  std::size_t states_explored = 0;   ///< states taken from the queue and expanded
  std::size_t states_generated = 0;  ///< child states evaluated
  std::size_t pruned = 0;            ///< states discarded by the bound (at creation or pop)
  std::size_t redundant = 0;         ///< states discarded as duplicates (4.4.4)
  std::size_t hash_collisions = 0;   ///< equal hashes of different embeddings (resolved)
  std::size_t dead_ends = 0;         ///< states with a blocked candidate (infinite bound)
  std::size_t closed_branches = 0;   ///< conflict-free states completed at once (4.4.5)
  std::size_t dead_end_completions = 0;  ///< dead ends completed in the thesis model (`complete_dead_ends`)
  std::size_t improvements = 0;  ///< incumbents improved by replaying reordered sequences (`improve_incumbents`)
  /// Incumbents improved by the large-neighbourhood search (`neighbourhood_search`).
  std::size_t neighbourhood_improvements = 0;
  std::size_t neighbourhoods_tried = 0;  ///< neighbourhoods re-inserted by that search
  /// Path searches of that search (also counted in `path_searches`).
  std::size_t neighbourhood_searches = 0;
  /// Cheaper re-insertions of that search refused by the exact validator (0 unless a bug).
  std::size_t neighbourhood_rejected = 0;
  /// Kicks of that search (`Branch_and_bound_settings::neighbourhood_kicks`).
  std::size_t neighbourhood_kicks = 0;
  /// Whether the neighbourhood search started (`Branch_and_bound_settings::neighbourhood_trigger_states`).
  bool neighbourhood_started = false;
  /// States expanded when it started (0 if it did not or if it started at the root: see
  /// `neighbourhood_started`).
  std::size_t neighbourhood_start_states = 0;
  /// Greedy runs that finished after the search had started and improved the final incumbent.
  std::size_t late_greedy = 0;
  /// Lowest cost of the greedy runs that succeeded (infinite if none). Guarantee: with greedy
  /// initialization, `cost <= best_greedy_cost` (every completed greedy result is offered).
  double best_greedy_cost = std::numeric_limits<double>::infinity();
  /// Bound of 4.4.3 at the root (c(M) + candidate path costs); 0 when not computed.
  double root_candidate_bound = 0;
  /// Best Lagrangian node-capacity bound at the root (`lagrangian_root_iterations`); minus
  /// infinity when not computed.
  double root_lagrangian_bound = -std::numeric_limits<double>::infinity();
  std::size_t lagrangian_searches = 0;  ///< path searches of the Lagrangian bounds (not in `path_searches`)
  std::size_t lagrangian_states = 0;    ///< popped states that got the state Lagrangian (`lagrangian_state_iterations`)
  std::size_t lagrangian_pruned = 0;    ///< of those, pruned by it
  double lagrangian_time_s = 0;         ///< wall-clock seconds of the Lagrangian bounds
  /// Greedy methods that did not run to their end (`Greedy_summary::completed` false): not
  /// started or stopped by the time limit; the guarantee above does not cover them.
  std::size_t greedy_incomplete = 0;
  std::size_t solutions = 0;         ///< complete embeddings reached by the search
  std::size_t path_searches = 0;     ///< constrained shortest path searches
  std::size_t settled_nodes = 0;     ///< nodes settled by those searches (machine-independent work)
  /// Candidates reused from the parent (exactly: the inserted path leaves them valid and shortest).
  std::size_t reused_candidates = 0;
  /// Candidate searches stopped at their cost cap (`capped_searches`): the child was pruned.
  std::size_t capped_searches = 0;
  /// States dropped without a proof that they have no completion (no realizable path although
  /// the search graph had one, or a failed completion of a conflict-free state); their parent's
  /// bound stays in the global lower bound.
  std::size_t unrealizable = 0;
  /// Children whose freshly computed bound was below their parent's (refinement shortcuts;
  /// always 0 with `Path_model::original_midpoints`).
  std::size_t bound_decreases = 0;
  double max_bound_decrease = 0;     ///< largest such decrease, relative to the parent's bound
  std::size_t peak_queue = 0;        ///< largest queue size
  /// Queued states whose candidate paths were dropped by `Branch_and_bound_settings::candidate_cache_mb`.
  std::size_t dropped_caches = 0;
  /// Candidate paths traced again when such states were popped (not counted in
  /// `path_searches` and `settled_nodes`, which are the same for every cap).
  std::size_t recomputed_candidates = 0;
  double peak_memory_mb = 0;         ///< largest size of the search's own data
  /// States kept in the decision tree at the end: the root and the generated children that
  /// were not redundant (each keeps 16 bytes and, with hashing, its path's positions).
  std::size_t tree_nodes = 0;
  /// Of those, the states still in play at the end (queued, or expanded with such
  /// descendants), which hold bounds, paths and candidates; 0 when the queue is exhausted.
  std::size_t tree_nodes_in_play = 0;
  int threads = 1;                   ///< threads used
  Path_model path_model = Path_model::original_midpoints;  ///< path model of the search
  /// \var time_insert_s
  /// Seconds spent making children: the wall time of tracing their paths in the parent's mesh
  /// plus the thread seconds of copying the parent for the children that are kept (session 9:
  /// children are deduplicated before any copy, so this is not comparable with earlier sessions'
  /// figures, which timed one copy and insertion per child).

  /// \var time_candidates_s
  /// Seconds spent tracing candidate paths.

  /// \var time_conflicts_s
  /// Seconds spent computing conflicts.

  /// \var time_closure_s
  /// Seconds spent completing conflict-free states.

  /// Seconds spent in the parts of the search (profile): rebuilding states, inserting child
  /// paths, tracing candidate paths, conflicts, completing conflict-free states.
  double time_rebuild_s = 0, time_insert_s = 0, time_candidates_s = 0, time_conflicts_s = 0, time_closure_s = 0;
  /// Root bound of the face-capacity relaxation (`crossing_lagrangian_iterations`; 0 when off).
  double root_crossing_bound = 0;
  /// Root bound of `rotation_bound_rings` (0 when off).
  double root_rotation_bound = 0;
  /// Path searches of the root-only bounds (face relaxation and rotation bound; not counted in
  /// `path_searches`).
  std::size_t crossing_searches = 0;
  /// Wall-clock seconds of the root-only bounds.
  double crossing_time_s = 0;
  /// Root bound of the combined ascent (`rotation_ascent_iterations`; 0 when off).
  double root_rotation_ascent_bound = 0;
  /// Wall-clock seconds of the combined ascent (also in `crossing_time_s`, its searches in
  /// `crossing_searches`).
  double rotation_ascent_time_s = 0;
  /// Root bound of the separating-cycle bound (`use_separating_cycle_bound`; 0 when off or not
  /// applicable).
  double root_cycle_bound = 0;
  /// Cycles the separating-cycle bound evaluated.
  int cycle_bound_cycles = 0;
  /// Cycles with a positive weight in the separating-cycle bound's LP.
  int cycle_bound_cycles_used = 0;
  /// Cycles of the separating-cycle bound whose search stopped at a cap (`separating_cycle_work`,
  /// `separating_cycle_cuts`, the time limit) and keep a weaker value.
  int cycle_bound_capped = 0;
  /// Whether the separating-cycle bound evaluated every cycle (false: the time limit came first;
  /// the others count with their distances).
  bool cycle_bound_complete = true;
  /// Wall-clock seconds of the separating-cycle bound.
  double cycle_bound_time_s = 0;
};

namespace internal {
namespace layout {

inline double bnb_now_s(const std::chrono::steady_clock::time_point& t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// A persistent pool of worker threads for the branch-and-bound (created once per call:
/// spawning threads per expansion cost more than it gained). `run(n, f)` calls `f(i, worker)`
/// for every i in [0, n), the calling thread being worker 0, and returns when all are done.
/// Items are taken dynamically; callers write results to slot i and merge them in index
/// order, and per-worker state (path searchers) never influences a result, so the outcome does
/// not depend on the number of threads or on scheduling.
class Bnb_worker_pool {
public:
  explicit Bnb_worker_pool(int threads) {
    for(int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
  }
  ~Bnb_worker_pool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for(auto& w : workers_) w.join();
  }
  Bnb_worker_pool(const Bnb_worker_pool&) = delete;
  Bnb_worker_pool& operator=(const Bnb_worker_pool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }
  /// Workers taking part in later `run()` calls (at least the calling thread): fewer while
  /// greedy runs share the cores; results do not depend on it.
  void set_active(int n) { active_ = std::max(1, std::min(n, size())); }

  template <class F>
  void run(int n, F&& f) {
    if(workers_.empty() || n <= 1) {
      for(int i = 0; i < n; ++i) f(i, 0);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job_ = [&f](int i, int t) { f(i, t); };
      n_ = n;
      next_ = 0;
      busy_ = static_cast<int>(workers_.size());
      error_ = nullptr;
      ++generation_;
    }
    wake_.notify_all();
    drain(0);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return busy_ == 0; });
    job_ = nullptr;
    if(error_) std::rethrow_exception(error_);
  }

private:
  void drain(int t) {
    if(t >= active_) return;
    for(int i = next_++; i < n_; i = next_++) {
      try {
        job_(i, t);
      } catch(...) {
        std::lock_guard<std::mutex> lock(mutex_);
        if(!error_) error_ = std::current_exception();
      }
    }
  }
  void work(int t) {
    std::uint64_t seen = 0;
    while(true) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if(stop_) return;
        seen = generation_;
      }
      drain(t);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        --busy_;
      }
      done_.notify_one();
    }
  }

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::function<void(int, int)> job_;
  int n_ = 0, busy_ = 0;
  std::atomic<int> next_{0};
  std::atomic<int> active_{1 << 30};
  std::uint64_t generation_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

/// The greedy initialization's runs (4.4.1): each method on a thread of its own, at most
/// `slots` at a time, started in the given order. `wait_until()` returns when all are done or the
/// initialization budget is spent; the threads go on starting methods next to the search until
/// every method has run or `stop` is set (results finished after `wait_until()` are taken when
/// the search ends, so they never influence the search itself, which stays deterministic).
/// Exceptions of a method end that method only (reported in its status).
class Bnb_greedy_runs {
public:
  /// Starts the runs, methods `order[0]`, `order[1]`, ... (a permutation of 0..m-1); `stop` is
  /// the flag the jobs watch (set by the destructor, so an exception leaving the search does
  /// not wait for the greedy runs' time limit).
  Bnb_greedy_runs(int m, int slots, std::atomic<bool>& stop, std::function<void(int)> job, std::vector<int> order)
      : job_(std::move(job)), stop_(stop), done_(m, 0), started_(m, 0), error_(m), order_(std::move(order)) {
    for(int t = 0; t < std::max(1, std::min(slots, m)); ++t) threads_.emplace_back([this, m] { work(m); });
  }
  ~Bnb_greedy_runs() {
    stop_ = true;
    join();
  }
  Bnb_greedy_runs(const Bnb_greedy_runs&) = delete;
  Bnb_greedy_runs& operator=(const Bnb_greedy_runs&) = delete;

  /// Waits until every method is done or `until`.
  void wait_until(std::chrono::steady_clock::time_point until) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_until(lock, until, [this] { return finished_ == static_cast<int>(done_.size()); });
  }
  /// Waits for the threads: every method has run, or was skipped after `stop` was set.
  void join() {
    for(auto& t : threads_)
      if(t.joinable()) t.join();
  }
  /// State of method i (call under no concurrent `work`, i.e. after `wait_until` or `join`).
  bool done(int i) {
    std::lock_guard<std::mutex> lock(mutex_);
    return done_[i] != 0;
  }
  bool started(int i) {
    std::lock_guard<std::mutex> lock(mutex_);
    return started_[i] != 0;
  }
  /// Methods started and not finished.
  int running() {
    std::lock_guard<std::mutex> lock(mutex_);
    return next_ - finished_;
  }
  /// Message of the exception that ended method i, empty if none.
  std::string error(int i) {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_[i];
  }

private:
  void work(int m) {
    while(true) {
      int i;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if(stop_ || next_ >= m) return;
        i = order_[next_++];
        started_[i] = 1;
      }
      std::string err;
      try {
        job_(i);
      } catch(const std::exception& ex) {
        err = ex.what();
      } catch(...) {
        err = "unknown exception";
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        done_[i] = 1;
        error_[i] = err;
        ++finished_;
      }
      cv_.notify_all();
    }
  }

  std::function<void(int)> job_;
  std::atomic<bool>& stop_;
  std::vector<char> done_, started_;
  std::vector<std::string> error_;
  std::vector<int> order_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable cv_;
  int next_ = 0, finished_ = 0;
};

/// Order in which the greedy initialization starts its methods on `slots` threads: the list
/// order with one thread; with more, Praun's method first (it took about as long as the three
/// others together on the 26k vertex armadillo, issue 7: started last, it ran after a fast
/// method and the initialization took both times), then the others in list order. Results are
/// offered in list order whatever the start order, so it changes only when they are ready.
inline std::vector<int> bnb_greedy_start_order(const std::vector<Greedy_method>& methods, int slots) {
  std::vector<int> order;
  const int m = static_cast<int>(methods.size());
  if(slots >= 2)
    for(int i = 0; i < m; ++i)
      if(methods[i] == Greedy_method::praun) order.push_back(i);
  for(int i = 0; i < m; ++i)
    if(slots < 2 || methods[i] != Greedy_method::praun) order.push_back(i);
  return order;
}

/// Children of an expansion evaluated together (bounds the number of state copies alive; a
/// constant, so that results do not depend on the thread count).
constexpr std::size_t bnb_child_chunk = 8;

/// Accumulates wall-clock seconds of a scope into `target` (profile of the search).
class Bnb_timer {
public:
  explicit Bnb_timer(double& target) : target_(target), t0_(std::chrono::steady_clock::now()) {}
  ~Bnb_timer() { target_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  Bnb_timer(const Bnb_timer&) = delete;
  Bnb_timer& operator=(const Bnb_timer&) = delete;

private:
  double& target_;
  std::chrono::steady_clock::time_point t0_;
};

} // namespace layout
} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Sparse node prices of the Lagrangian bound (`lagrangian_node_bound()`): pairs (node, price),
/// prices > 0, sorted by node; nodes are indexed as the rows of `Landmark_distances` (x < V:
/// original vertex x, V + e: midpoint of original edge e).
// The same type as `internal::layout::Node_price_list`, spelled out for the reference manual.
using Node_prices = std::vector<std::pair<int, double>>;
static_assert(std::is_same<Node_prices, internal::layout::Node_price_list>::value, "one price list type");

/// \ingroup PkgSurfaceMapTopologyRef
/// Outcome of `lagrangian_node_bound()`.
struct Lagrangian_node_bound {
  /// Best LB(lambda) evaluated: a lower bound of the cost of every completion of the state in
  /// `Path_model::original_midpoints` (infinite when `blocked`; minus infinity when no
  /// evaluation ran).
  double bound = -std::numeric_limits<double>::infinity();
  /// LB at the start prices (with no start prices: c(M) + the sum of the candidates'
  /// `graph_cost`, the bound of 4.4.3).
  double start_bound = -std::numeric_limits<double>::infinity();
  Node_prices prices;        ///< the prices of `bound`
  int evaluations = 0;       ///< evaluations of LB(lambda), each one search per unembedded edge
  std::size_t searches = 0;  ///< path searches run
  bool blocked = false;      ///< some unembedded edge has no path in the search graph: no completion
  /// The ascent stopped at a zero projected subgradient: at `prices` the paths share no free
  /// node and every priced node is used, so LB(lambda) is the relaxation's optimum.
  bool stationary = false;
};

namespace internal {
namespace layout {

/// Projected subgradient ascent of the Lagrangian node-capacity bound (see
/// `lagrangian_node_bound()`). `run(n, f)` calls f(i, t) for i in [0, n) (t: the worker, whose
/// searcher `searcher(t)` is used); results are summed in edge order, so the outcome does not
/// depend on the workers. `stop()` is polled between evaluations; the ascent also ends once the
/// bound reaches `enough`.
template <class Run, class Searcher, class Stop>
Lagrangian_node_bound lagrangian_ascent(const Layout_embedding& M, double upper_bound, int iterations, const Node_prices& start,
                                        double enough, Run&& run, Searcher&& searcher, Stop&& stop) {
  Lagrangian_node_bound R;
  const int n0 = M.original_target().number_of_vertices();
  const int N = n0 + M.original_target().number_of_edges();
  std::vector<int> edges;
  for(int e = 0; e < M.number_of_layout_edges(); ++e)
    if(!M.is_embedded(e)) edges.push_back(e);
  if(edges.empty() || iterations <= 0) return R;
  // Dense prices for the searches; `support`: the nodes ever priced or used (sparse updates).
  std::vector<double> lambda(N, 0.0);
  std::vector<int> usage(N, 0);
  std::vector<char> in_support(N, 0);
  std::vector<int> support;
  auto add_support = [&](int x) {
    if(!in_support[x]) { in_support[x] = 1; support.push_back(x); }
  };
  for(const auto& p : start) { lambda[p.first] = p.second; add_support(p.first); }
  std::vector<Traced_path> paths(edges.size());
  std::vector<std::pair<int, double>> g, best_g;  // projected subgradient (node, g), nonzero entries
  Subgradient_step_control control;
  for(int it = 0; it < iterations && !stop(); ++it) {
    run(static_cast<int>(edges.size()), [&](int i, int t) {
      Embedding_path_search& s = searcher(t);
      s.set_node_penalties(&lambda);
      paths[i] = s.find_graph_path(M, edges[i]);
      s.set_node_penalties(nullptr);
    });
    ++R.evaluations;
    R.searches += edges.size();
    // LB(lambda) = c(M) + sum_e d^lambda(e) - sum of the prices of the free nodes.
    double lb = M.cost();
    for(const Traced_path& p : paths) {
      if(!p.found) { R.blocked = true; R.bound = std::numeric_limits<double>::infinity(); return R; }
      lb += p.cost;
      for(std::size_t k = 1; k + 1 < p.nodes.size(); ++k) {
        const int x = lagrangian_node_key(p.nodes[k], n0);
        ++usage[x];
        add_support(x);
      }
    }
    for(int x : support)
      if(lambda[x] > 0 && lagrangian_node_free(M, x, n0)) lb -= lambda[x];
    g.clear();
    for(int x : support) {
      const int gx = usage[x] - 1;
      usage[x] = 0;
      if(gx > 0 || (gx < 0 && lambda[x] > 0)) g.push_back({x, static_cast<double>(gx)});
    }
    if(it == 0) R.start_bound = lb;
    // Polyak steps toward the incumbent (a target 1% above the bound without one).
    const auto step = control.step(lb, upper_bound, enough, support, lambda, R.bound, R.prices, g, best_g);
    if(step == Subgradient_step_control::stationary) R.stationary = true;
    if(step != Subgradient_step_control::stepped) break;
  }
  std::sort(R.prices.begin(), R.prices.end());
  return R;
}

} // namespace layout
} // namespace internal

/// \ingroup PkgSurfaceMapTopologyRef
/// Lagrangian node-capacity lower bound of the completions of a state (issue 7). In
/// `Path_model::original_midpoints` every node of the search graph other than a landmark
/// (original vertices, midpoints of unsplit original edges) is used by at most one path of any
/// completion, and a completion's path of edge e is a path of the state's graph. For prices
/// lambda >= 0 on these nodes,
///   LB(lambda) = c(M) + sum over unembedded e of d^lambda(e) - sum over free nodes x of lambda_x,
/// where d^lambda(e) is the cost of the shortest path of e in the state's graph with lambda_x
/// added for entering node x, is a lower bound of every completion (proof in the
/// branch-and-bound manual page); lambda = 0 gives the bound of 4.4.3. The prices are raised by
/// projected subgradient ascent: g_x = (paths using x) - 1, lambda <- max(0, lambda + t g) with
/// the Polyak step t = theta (UB - LB(lambda)) / |g|^2, theta halved and the best prices restored
/// after 3 evaluations without improvement. Deterministic.
/// \param M the embedding state
/// \param upper_bound the cost the steps aim at (the incumbent; infinite: 1% above the bound)
/// \param iterations the most evaluations of LB(lambda)
/// \param search the searcher (its path model must be `Path_model::original_midpoints`; a
/// `Landmark_distances` table set on it speeds it up and changes no cost)
/// \param start the prices of the first evaluation (warm start; empty: lambda = 0)
/// \return the best bound, its prices and counts
/// \pre `search.path_model() == Path_model::original_midpoints`
/// Complexity: `iterations` times one search per unembedded edge.
inline Lagrangian_node_bound lagrangian_node_bound(const Layout_embedding& M, double upper_bound, int iterations,
                                                   Embedding_path_search& search, const Node_prices& start = Node_prices()) {
  if(search.path_model() != Path_model::original_midpoints)
    throw Invalid_input("lagrangian_node_bound: the bound holds in Path_model::original_midpoints only");
  return internal::layout::lagrangian_ascent(
      M, upper_bound, iterations, start, std::numeric_limits<double>::infinity(),
      [](int n, const auto& f) { for(int i = 0; i < n; ++i) f(i, 0); }, [&](int) -> Embedding_path_search& { return search; },
      [] { return false; });
}

/// \ingroup PkgSurfaceMapTopologyRef
/// Branch-and-bound search (thesis 4.4) for the insertion sequence whose shortest-path
/// embedding (4.3.2) has minimum total length, starting from the (usually empty) embedding
/// `start`. Paths are traced by `Embedding_path_search` in the geodesic metric.
///
/// The loop of 4.4.1 takes the state of best priority from the queue, rebuilds its embedding
/// from the decision tree (4.4.7), computes the conflicts of its candidate paths (4.4.5) and
/// evaluates its children (insert one conflicting edge's candidate path, then compute the
/// child's candidate paths and lower bound), in parallel and merged in child order. Children
/// that are complete or conflict-free give solutions; the others enter the queue unless their
/// bound is within the tolerance of the incumbent, or their embedding is already known.
///
/// Lower bounds are taken as the maximum along the branch, so they never decrease from parent
/// to child; the result counts how often the fresh bound of a child was lower (refinement
/// can open shortcuts) in `bound_decreases`. The run is deterministic for given input and
/// settings, except where a time limit interrupts it.
///
/// \param start the embedding to complete (all landmarks, usually no edges yet)
/// \param settings time limit, gap, switches, threads, memory cap and progress output
/// \return the best embedding found, with its certificate (bound, gap, status) and search statistics
/// Complexity: exponential in the number of layout edges in the worst case (a search over
/// insertion sequences), bounded by the time, node and memory limits of `settings`.
inline Branch_and_bound_result branch_and_bound_embedding(const Layout_embedding& start,
                                                          const Branch_and_bound_settings& settings = Branch_and_bound_settings()) {
  using namespace internal::layout;
  using Tree = Bnb_tree;
  const auto t0 = std::chrono::steady_clock::now();
  const double inf = std::numeric_limits<double>::infinity();
  const double alpha = std::max(0.0, settings.relative_gap);
  const int T = std::max(1, settings.threads);
  const double deadline = settings.time_limit > 0 ? settings.time_limit : inf;
  std::ostream& log = settings.progress_stream ? *settings.progress_stream : std::cerr;
  const int ne = start.number_of_layout_edges();
  const std::uint64_t hash_mask = settings.hash_bits >= 64 ? ~0ull : ((1ull << std::max(1, settings.hash_bits)) - 1);

  Branch_and_bound_result R;
  R.threads = T;
  R.path_model = settings.path_model;
  R.embedding = start;
  std::vector<Embedding_path_search> searches(T, Embedding_path_search(settings.path_model));
  Bnb_worker_pool pool(T);
  const bool sound_model = settings.path_model == Path_model::original_midpoints;
  const bool rescue = sound_model && settings.complete_dead_ends;
  std::vector<Embedding_path_search> rescue_searches(rescue ? T : 0, Embedding_path_search(Path_model::refined_midpoints));
  std::vector<Embedding_path_search> improve_searches(settings.improve_incumbents ? T : 0, Embedding_path_search(settings.greedy_path_model));
  // Large-neighbourhood search (`neighbourhood_search`): its own searchers, in the sound model.
  std::unique_ptr<Neighbourhood_search> lns;
  if(settings.neighbourhood_search && ne > 0) {
    lns.reset(new Neighbourhood_search(start, settings.neighbourhood_path_model, settings.neighbourhood_compact_above));
    if(!lns->enabled()) lns.reset();
    else if(settings.neighbourhood_kicks && settings.neighbourhood_path_model == Path_model::refined_midpoints)
      lns->enable_kicks(settings.neighbourhood_kick_seed, settings.neighbourhood_kick_rings,
                                                                settings.neighbourhood_kick_accept);
  }
  std::vector<Embedding_path_search> lns_searches(lns ? T : 0, Embedding_path_search(settings.neighbourhood_path_model));
  std::shared_ptr<const Landmark_distances> heuristic_table;
  if(sound_model && settings.use_landmark_heuristic && ne > 0) {
    // Rows only for the goals of the searches (edge targets).
    std::vector<char> goals(start.number_of_layout_vertices(), 0);
    for(int e = 0; e < ne; ++e) goals[start.layout().edge_target(e)] = 1;
    heuristic_table = std::make_shared<const Landmark_distances>(start, goals);
    for(auto& s : searches) s.set_landmark_distances(heuristic_table);
    for(auto& s : lns_searches) s.set_landmark_distances(heuristic_table);
  }
  // Searchers that trace dropped candidate paths again (their counts stay out of the counts
  // that steer the completions of dead ends, so the search does not depend on the cache cap).
  std::vector<Embedding_path_search> recompute_searches(T, Embedding_path_search(settings.path_model));
  for(auto& s : recompute_searches) s.set_landmark_distances(heuristic_table);
  // Searchers of the bounds beyond the candidate sum (Lagrangian, rotation, face relaxation; all
  // in the sound model). Their counts stay out of those that steer the search; each bound resets
  // the penalties and restrictions it sets.
  const bool extra_bounds = sound_model && settings.use_candidate_path_bounds;
  const bool lagrangian = extra_bounds && settings.bound_slack == 0;
  std::vector<Embedding_path_search> bound_searchers(extra_bounds ? T : 0, Embedding_path_search(Path_model::original_midpoints));
  for(auto& s : bound_searchers) s.set_landmark_distances(heuristic_table);
  // Disk part of the rotation bound for every state (`rotation_bound_every_state`).
  std::shared_ptr<const Disk_rotation_table> disk_table;
  if(sound_model && settings.use_candidate_path_bounds && settings.rotation_bound_every_state && settings.rotation_bound_rings >= 2 && ne > 0)
    disk_table = std::make_shared<const Disk_rotation_table>(
        disk_rotation_table(start, settings.rotation_bound_rings, Landmark_distances(start, std::vector<char>())));
  std::atomic<bool> out_of_time{false};
  auto time_up = [&] {
    if(out_of_time.load(std::memory_order_relaxed)) return true;
    if(bnb_now_s(t0) >= deadline) { out_of_time = true; return true; }
    return false;
  };

  // ---- incumbent and global upper bound (4.4.1) -------------------------------------------
  double UB = inf;
  auto offer = [&](const Layout_embedding& M, const std::string& source) {
    if(!M.is_complete() || !(M.cost() < UB)) return false;
    UB = M.cost();
    R.found = true;
    R.embedding = M;
    R.cost = UB;
    R.insertion_sequence = M.insertion_sequence();
    R.best_source = source;
    R.time_to_best_s = bnb_now_s(t0);
    R.upper_bound_events.push_back({R.time_to_best_s, UB, R.states_explored, source});
    return true;
  };

  // Bounded cost: the methods run in start order on up to `threads` threads of their own; the
  // search starts when all are done or `greedy_time_fraction` of the limit has elapsed (fixed
  // equal shares let every method time out on 6k-26k vertex targets where one of them alone
  // would have finished). A method still running then continues until the time limit or the
  // end of the search and is offered as incumbent at the end (`late_greedy`).
  const int m_greedy = settings.greedy_initialization && ne > 0 ? static_cast<int>(settings.greedy_methods.size()) : 0;
  std::vector<Greedy_result> gr(m_greedy);
  std::vector<char> greedy_taken(m_greedy, 0);  // finished within the budget, offered before the search
  std::atomic<bool> stop_greedy{false};
  std::unique_ptr<Bnb_greedy_runs> greedy_runs;
  if(m_greedy > 0) {
    greedy_runs.reset(new Bnb_greedy_runs(m_greedy, T, stop_greedy, [&](int i) {
      Greedy_settings gs;
      gs.time_limit = std::isfinite(deadline) ? std::max(0.0, deadline - bnb_now_s(t0)) : inf;
      gs.path_model = settings.greedy_path_model;
      gs.stop = &stop_greedy;
      gr[i] = greedy_embedding(start, settings.greedy_methods[i], gs);
    }, bnb_greedy_start_order(settings.greedy_methods, T)));
    const double greedy_end = std::isfinite(deadline) ? settings.greedy_time_fraction * deadline : inf;
    greedy_runs->wait_until(std::isfinite(greedy_end)
                                ? t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(greedy_end))
                                : std::chrono::steady_clock::time_point::max());
    for(int i = 0; i < m_greedy; ++i) {
      greedy_taken[i] = greedy_runs->done(i);
      // Ties keep the earlier method, so the result does not depend on thread timing.
      if(greedy_taken[i] && gr[i].success) offer(gr[i].embedding, greedy_method_name(gr[i].method));
      // Offered (the incumbent is a copy) or failed: only the summary is read later, so the
      // embedding (a refined target, ~7 MB at 26k vertices) is not kept through the search.
      if(greedy_taken[i]) gr[i].embedding = Layout_embedding();
    }
    R.greedy_time_s = bnb_now_s(t0);
  }
  // At the end of the search: collect the greedy runs that outlived the budget (stopped at once
  // at the time limit; otherwise, with `finish_greedy`, run to their end, the methods not
  // started yet included), offer their results (they do not change the search, only the final
  // incumbent), record all runs.
  auto collect_greedy = [&] {
    if(!greedy_runs) return;
    if(!settings.finish_greedy || time_up()) stop_greedy = true;
    greedy_runs->join();
    std::vector<char> late(m_greedy, 0);
    for(int i = 0; i < m_greedy; ++i) late[i] = greedy_runs->started(i) && !greedy_taken[i];
    for(int i = 0; i < m_greedy; ++i) {
      Greedy_summary g{settings.greedy_methods[i], false, inf, 0, "not started before the end of the search", false};
      if(greedy_runs->started(i)) {
        const std::string err = greedy_runs->error(i);
        g = {gr[i].method, gr[i].success && err.empty(), gr[i].cost, gr[i].time_s, err.empty() ? gr[i].status : "error: " + err,
             err.empty() && !gr[i].interrupted};
        if(late[i] && g.completed) g.status += " (finished after the search started)";
      }
      R.greedy.push_back(g);
      if(g.success) R.best_greedy_cost = std::min(R.best_greedy_cost, g.cost);
      if(!g.completed) ++R.greedy_incomplete;
      if(late[i] && g.success && offer(gr[i].embedding, std::string(greedy_method_name(gr[i].method)) + " (late)")) ++R.late_greedy;
    }
    greedy_runs.reset();
  };

  // ---- decision tree, queue, hash table ---------------------------------------------------
  Tree tree(ne);
  tree.set_base_embedded(start.number_of_embedded_edges());
  const bool want_candidates = settings.use_candidate_path_bounds || settings.use_delayed_insertions || settings.use_mixed_priority;
  const bool want_conflicts = settings.use_delayed_insertions || settings.use_mixed_priority;

  using Entry = Bnb_entry;
  Bnb_queue queue(tree);
  std::multiset<std::pair<double, int>> queue_bounds;  // for the global lower bound (4.4.2)
  Bnb_state_hash known;  // hash -> registered nodes (4.4.4)
  // Candidate paths held by queued states, kept under `candidate_cache_mb` (4.4.7).
  std::size_t queued_cache_bytes = 0;
  const double cache_cap = std::max(0.0, settings.candidate_cache_mb) * 1024.0 * 1024.0;
  auto enqueue = [&](const Entry& q) {
    tree.node(q.id).priority = q.priority;
    queue.push(q);
    queue_bounds.insert({q.lb, q.id});
    if(tree.holds_candidate_paths(q.id)) queued_cache_bytes += tree.candidate_path_bytes(q.id);
  };
  // Every `best_bound_interval`-th pop takes the state of smallest bound (the one that holds
  // the global lower bound, 4.4.2) instead of the one of best priority.
  std::size_t pops = 0;
  auto dequeue = [&] {
    Entry q;
    const std::size_t k = settings.best_bound_interval;
    if(k > 0 && ++pops % k == 0) {
      const int id = queue_bounds.begin()->second;
      q = {tree.node(id).priority, queue_bounds.begin()->first, id};
      queue.remove(id);
    } else {
      q = queue.top();
      queue.pop();
    }
    queue_bounds.erase({q.lb, q.id});
    if(tree.holds_candidate_paths(q.id)) queued_cache_bytes -= tree.candidate_path_bytes(q.id);
    return q;
  };
  // Over the cap: drop the paths of the queued states least likely to be popped (worst
  // priority first) down to 3/4 of the cap, so that a scan of the queue is needed only after
  // the cache has grown by a quarter of the cap. Depends on the data only: deterministic.
  auto trim_caches = [&] {
    if(!(static_cast<double>(queued_cache_bytes) > cache_cap)) return;
    std::vector<Entry> held;
    queue.for_each([&](const Entry& q) {
      if(tree.holds_candidate_paths(q.id)) held.push_back(q);
    });
    std::sort(held.begin(), held.end(), std::greater<Entry>());
    for(const Entry& q : held) {
      if(static_cast<double>(queued_cache_bytes) <= 0.75 * cache_cap) break;
      queued_cache_bytes -= tree.drop_candidate_paths(q.id);
      ++R.dropped_caches;
    }
  };
  double pruned_tolerance_min = inf;  // smallest bound of a state pruned only by the tolerance
  // Smallest valid bound of the states dropped without a proof that they have no completion
  // (no realizable path although the search graph has one): kept in the global lower bound.
  double dropped_min = inf;

  auto memory_bytes = [&] {
    return static_cast<double>(tree.bytes() + queue.bytes() + queue_bounds.size() * 64 + known.bytes() +
                               (heuristic_table ? heuristic_table->bytes() : 0));
  };
  // The root-only bounds (Lagrangian node-capacity bound, rotation bound, face-capacity
  // relaxation; the largest of them): a lower bound of every state, whose completions are
  // completions of the root. States keep their own bounds (candidate
  // bounds along the branch: priorities, order of expansions and bound statistics are those of
  // the search without it); pruning and the global bound use max(own bound, floor), and
  // min over states of max(bound, floor) = max(min over states, floor).
  double root_floor = -inf;
  Node_prices root_prices;  // its best prices (warm start of the states' ascents)
  auto global_lb = [&] {
    double lb = std::min(pruned_tolerance_min, dropped_min);
    if(!queue_bounds.empty()) lb = std::min(lb, queue_bounds.begin()->first);
    return std::min(UB, std::max(lb, root_floor));
  };
  // The pruning threshold (1 - alpha) UB (4.4.2); infinite without an incumbent.
  auto pruning_threshold = [&] { return std::isfinite(UB) ? (1.0 - alpha) * UB : inf; };
  auto prunable = [&](double lb) { return std::isfinite(UB) && std::max(lb, root_floor) >= pruning_threshold(); };
  auto note_pruned = [&](double lb) {
    ++R.pruned;
    lb = std::max(lb, root_floor);
    if(lb < UB) pruned_tolerance_min = std::min(pruned_tolerance_min, lb);
  };
  auto priority_of = [&](double lb, int nconf, int unembedded) {
    if(!settings.use_mixed_priority) return lb;
    return static_cast<double>(want_conflicts ? nconf : unembedded) * lb;
  };

  // Whether `M` (a new state) has an embedding already known (4.4.4).
  auto is_redundant = [&](const auto& M, std::uint64_t h) {
    return known.find_if(h & hash_mask, [&](int other) {
      if(tree.same_embedding(other, M)) return true;
      ++R.hash_collisions;
      return false;
    });
  };
  // Registers node `id`, whose embedding `M` has hash `h`, for the comparisons above.
  auto register_state = [&](const auto& M, std::uint64_t h, int id) {
    known.insert(h & hash_mask, id);
    tree.register_points(id, M);
  };

  double last_progress = -inf;
  double last_lb_event = -inf;
  auto progress = [&](bool force) {
    const double now = bnb_now_s(t0);
    const double lb = global_lb();
    if(lb > last_lb_event) {
      R.lower_bound_events.push_back({now, lb, R.states_explored, "bnb"});
      last_lb_event = lb;
    }
    R.peak_memory_mb = std::max(R.peak_memory_mb, memory_bytes() / (1024.0 * 1024.0));
    if(!settings.progress || (!force && now - last_progress < settings.progress_interval_s)) return;
    last_progress = now;
    const double gap = std::isfinite(UB) && UB > 0 ? (UB - lb) / UB : inf;
    log << "[bnb] " << std::fixed << std::setprecision(2) << now << " s  UB " << std::setprecision(6) << UB << "  LB " << lb
        << "  gap " << std::setprecision(2) << (std::isfinite(gap) ? 100.0 * gap : inf) << "%  queue " << queue.size()
        << "  states " << R.states_explored << "  memory " << std::setprecision(1) << memory_bytes() / (1024.0 * 1024.0) << " MB (cached paths "
        << queued_cache_bytes / (1024.0 * 1024.0) << " MB)" << std::defaultfloat << std::endl;
  };

  // Evaluation of one state: candidates (some reused from the parent), bound, conflicts, and
  // the completion of conflict-free states. Thread-safe given its own searcher.
  struct Eval {
    Layout_embedding M;
    std::vector<Bnb_candidate> fresh;  // recomputed candidates (stored in the tree)
    std::vector<const Bnb_candidate*> all;  // candidate of every unembedded edge
    bool dead = false, unrealizable = false, aborted = false, solution = false, rescued = false;
    bool pruned_early = false;  // bound reached the pruning threshold before all candidates were traced
    int blocked = -1;  // edge found blocked
    double raw_lb = 0;
    int nconf = 0;
    std::size_t searches = 0, reused = 0, capped = 0;
    double t_insert = 0, t_candidates = 0, t_conflicts = 0, t_closure = 0;  // profile (t_insert: the copy of M)
    int edge = -1;  // the layout edge inserted into the child
    Layout_embedding completed;
    // Kept after `M` is dropped (chunked children): M was complete, its embedded edges, and
    // whether `completed` is kept for the incumbent.
    bool complete_state = false, has_completed = false;
    int embedded = 0;
  };
  // Primal heuristic for dead ends of the sound model (`complete_dead_ends`): `ev.completed`
  // gets a complete embedding cheaper than the incumbent, if the thesis model finds one.
  auto complete_dead_end = [&](Eval& ev, Embedding_path_search& search) {
    Bnb_timer timer(ev.t_closure);
    Layout_embedding C = ev.M;
    std::vector<int> order{ev.blocked};
    for(int f = 0; f < ne; ++f)
      if(!C.is_embedded(f) && f != ev.blocked) order.push_back(f);
    for(int f : order) {
      if(time_up()) return;
      Traced_path p = search.find(C, f);
      ++ev.searches;
      if(!p.found) return;
      C.insert_path(f, p.nodes);
      if(!(C.cost() < UB)) return;
    }
    ev.rescued = true;
    ev.completed = std::move(C);
  };
  auto evaluate = [&](Eval& ev, const std::vector<const Bnb_candidate*>* parent_cand, const std::vector<int>* stale,
                      Embedding_path_search& search) {
    const Layout_embedding& M = ev.M;
    ev.all.assign(ne, nullptr);
    if(M.is_complete()) { ev.solution = true; ev.completed = M; return; }
    if(want_candidates) {
      Bnb_timer timer(ev.t_candidates);
      // Decide first which candidates are recomputed, so `fresh` never reallocates afterwards.
      std::vector<int> todo;
      for(int f = 0; f < ne; ++f) {
        if(M.is_embedded(f)) continue;
        const bool reuse = parent_cand && stale && settings.cache_candidate_paths && (*parent_cand)[f] &&
                           !std::binary_search(stale->begin(), stale->end(), f);
        if(reuse) { ev.all[f] = (*parent_cand)[f]; ++ev.reused; }
        else todo.push_back(f);
      }
      ev.fresh.resize(todo.size());
      // Early pruning: the bound only grows with each candidate (all costs >= 0), so once the
      // partial bound reaches the pruning threshold (1 - alpha) UB the child is pruned without
      // its remaining searches. UB does not change while children are evaluated, so this is
      // deterministic; the partial bound (<= the full one) enters the global lower bound.
      double partial = 0;
      const bool early = settings.use_candidate_path_bounds && settings.bound_slack == 0 && std::isfinite(UB);
      // With `capped_searches`, an edge still to be traced counts with the bound of its
      // parent's candidate in the sound model (the parent's graph contains the child's, so that
      // distance is a lower bound here too), and each search stops at the cost where the
      // child's bound would reach the pruning threshold: same pruning decisions, the searches
      // of pruned children (blocked ones among them) end early.
      const bool capped = early && settings.capped_searches;
      auto todo_lower = [&](int f) {
        return capped && sound_model && parent_cand && (*parent_cand)[f] ? (*parent_cand)[f]->bound : 0.0;
      };
      const double threshold = pruning_threshold();
      if(early) {
        partial = M.cost();
        for(int f = 0; f < ne; ++f)
          if(ev.all[f]) partial += ev.all[f]->bound;
        for(int f : todo) partial += todo_lower(f);
      }
      for(std::size_t k = 0; k < todo.size(); ++k) {
        if(early && prunable(partial)) { ev.pruned_early = true; ev.raw_lb = partial; return; }
        if(time_up()) { ev.aborted = true; return; }
        partial -= todo_lower(todo[k]);
        // The cap is raised by a rounding margin, so that a capped search always prunes.
        const double cap = capped ? (threshold - partial) + 1e-12 * threshold : inf;
        Traced_path p = search.find(M, todo[k], Path_metric(), cap);
        ++ev.searches;
        if(p.capped) { ev.pruned_early = true; ev.raw_lb = partial + p.graph_cost; ++ev.capped; return; }
        if(!p.found) { ev.dead = true; ev.unrealizable = p.unrealizable; ev.blocked = todo[k]; return; }
        ev.fresh[k].edge = todo[k];
        ev.fresh[k].cost = p.cost;
        ev.fresh[k].bound = p.graph_cost;
        ev.fresh[k].nodes = std::move(p.nodes);
        ev.all[todo[k]] = &ev.fresh[k];
        partial += ev.fresh[k].bound;
      }
      double cand_sum = 0;
      for(int f = 0; f < ne; ++f)
        if(ev.all[f]) cand_sum += ev.all[f]->bound;
      ev.raw_lb = settings.use_candidate_path_bounds ? M.cost() + (1.0 - settings.bound_slack) * cand_sum : M.cost();
      if(disk_table) {
        // The state's rotation bound from its candidates (manual, "Rotation bound").
        std::vector<double> b(ne, 0.0);
        for(int f = 0; f < ne; ++f)
          if(ev.all[f]) b[f] = ev.all[f]->bound;
        ev.raw_lb = std::max(ev.raw_lb, disk_rotation_state_bound(*disk_table, M, b));
      }
    } else {
      ev.raw_lb = M.cost();
    }
    if(want_conflicts) {
      {
        Bnb_timer timer(ev.t_conflicts);
        const std::vector<std::vector<int>> conf = bnb_conflicts(M, ev.all);
        for(int f = 0; f < ne; ++f)
          if(!conf[f].empty()) ++ev.nconf;
      }
      if(settings.use_delayed_insertions && ev.nconf == 0) {
        // No conflicts (4.4.5): every order of the remaining insertions gives this embedding;
        // insert them (increasing edge index) and close the branch. In the sound model with
        // the cache the candidates are inserted as they are: no two of them share an element
        // or leave a landmark in the wrong order, and the graph only shrinks, so each stays a
        // valid shortest path while the others are inserted (as a reused candidate of a
        // child, 4.4.7). Otherwise: fresh searches.
        Bnb_timer timer(ev.t_closure);
        Layout_embedding C = M;
        const bool as_is = sound_model && settings.cache_candidate_paths;
        for(int f = 0; f < ne; ++f) {
          if(C.is_embedded(f)) continue;
          if(as_is && ev.all[f]) { C.insert_path(f, ev.all[f]->nodes); continue; }
          if(time_up()) { ev.aborted = true; return; }
          Traced_path p = search.find(C, f);
          ++ev.searches;
          if(!p.found) { ev.dead = true; ev.unrealizable = true; return; }
          C.insert_path(f, p.nodes);
        }
        ev.solution = true;
        ev.completed = std::move(C);
      }
    }
  };

  // The candidate paths of a popped state whose paths were dropped (`candidate_cache_mb`):
  // traced again in the same embedding M(s) by the same search (capped searches that found
  // their path return what an uncapped one does), so they are the paths computed when the
  // state was created; checked on cost and bound.
  auto restore_candidate_paths = [&](int id, const Layout_embedding& M) {
    std::vector<Bnb_candidate> c = tree.node(id).candidates;
    pool.run(static_cast<int>(c.size()), [&](int i, int t) {
      Traced_path p = recompute_searches[t].find(M, c[i].edge);
      if(!p.found || p.cost != c[i].cost || p.graph_cost != c[i].bound)
        throw Error("internal error: the dropped candidate path of layout edge " + std::to_string(c[i].edge) +
                    " traced again differs from the cached one (cost " + std::to_string(p.cost) + " vs " + std::to_string(c[i].cost) + ")");
      c[i].nodes = std::move(p.nodes);
    });
    R.recomputed_candidates += c.size();
    tree.set_candidates(id, std::move(c));
  };

  // Lagrangian node-capacity bound of state M (its completions' lower bound), warm-started
  // from `start`; ends once the bound reaches the pruning threshold.
  auto lagrangian_bound = [&](const Layout_embedding& M, int iterations, const Node_prices& start) {
    Bnb_timer timer(R.lagrangian_time_s);
    Lagrangian_node_bound L = lagrangian_ascent(
        M, UB, iterations, start, pruning_threshold(), [&](int n, const auto& f) { pool.run(n, f); },
        [&](int t) -> Embedding_path_search& { return bound_searchers[t]; }, time_up);
    R.lagrangian_searches += L.searches;
    return L;
  };

  // Primal heuristic (`improve_incumbents`): replays of the incumbent's sequence, as it is and
  // with one edge moved to the front, each path a fresh shortest path; a replay stops once it
  // costs as much as the incumbent. Results are merged in trial order (ties: first trial), so
  // the outcome does not depend on the threads.
  auto replay = [&](const std::vector<int>& order, Embedding_path_search& search, Layout_embedding& C) {
    C = start;
    for(int f : order) {
      if(C.is_embedded(f)) continue;
      if(time_up()) return false;
      const Traced_path p = search.find(C, f);
      if(!p.found) return false;
      C.insert_path(f, p.nodes);
      if(!(C.cost() < UB)) return false;
    }
    return C.is_complete();
  };
  // The path searches a primal heuristic with searchers `own` may still spend: `share` of the
  // search's own (expansions and rescues) plus E (E + 1), for the work before the first
  // expansion, minus what `own` spent (counted, so deterministic).
  auto share_left = [&](double share, const std::vector<Embedding_path_search>& own) {
    std::uint64_t other = 0, spent = 0;
    for(const auto* group : {&searches, &rescue_searches})
      for(const auto& sr : *group) other += sr.statistics().searches;
    for(const auto& sr : own) spent += sr.statistics().searches;
    return share * static_cast<double>(other) + static_cast<double>(ne) * (ne + 1) - static_cast<double>(spent);
  };
  auto improve_incumbent = [&] {
    if(!settings.improve_incumbents || !R.found) return;
    while(!time_up()) {
      // A replay costs at most one search per edge: as many trials as the share allows (plus one
      // full round, for the greedy incumbent improved before the first expansion), the edges
      // inserted last (the most squeezed ones) moved first.
      const double allowed = share_left(settings.improvement_share, improve_searches);
      const std::size_t trials = static_cast<std::size_t>(std::max(0.0, allowed) / std::max(1, ne));
      if(trials == 0) return;
      const std::vector<int> seq = R.insertion_sequence;
      std::vector<std::vector<int>> orders{seq};
      for(auto it = seq.rbegin(); it != seq.rend() && orders.size() < trials; ++it) {
        const int f = *it;
        if(start.is_embedded(f)) continue;
        std::vector<int> o{f};
        for(int g : seq)
          if(g != f) o.push_back(g);
        orders.push_back(std::move(o));
      }
      // Each worker keeps its best (cost, trial) only: one copy of the target per worker.
      struct Best {
        double cost = std::numeric_limits<double>::infinity();
        int trial = -1;
        Layout_embedding M;
      };
      std::vector<Best> best(T);
      pool.run(static_cast<int>(orders.size()), [&](int i, int t) {
        Layout_embedding C;
        if(!replay(orders[i], improve_searches[t], C)) return;
        Best& b = best[t];
        if(C.cost() < b.cost || (C.cost() == b.cost && i < b.trial)) b = {C.cost(), i, std::move(C)};
      });
      int w = -1;
      for(int t = 0; t < T; ++t)
        if(best[t].trial >= 0 && (w < 0 || best[t].cost < best[w].cost || (best[t].cost == best[w].cost && best[t].trial < best[w].trial))) w = t;
      if(w < 0 || !offer(best[w].M, "bnb-improvement")) return;
      ++R.improvements;
    }
  };

  // Large-neighbourhood search (`neighbourhood_search`): the incumbent, when new, is offered as
  // base; then batches of untried neighbourhoods (a fixed size, evaluated in parallel, the
  // cheapest result of a batch taken, ties to the first: independent of the threads) while the
  // counted share of searches allows.
  double lns_seen = inf;  // UB when the incumbent was last offered to it
  const std::function<bool()> lns_stop = time_up;
  // Its trigger (`neighbourhood_from_root` false): nothing until the search stalls, judged on
  // counts only (expansions, queue size, rises of the global bound), so a run without the
  // trigger firing is the search without the neighbourhood search, state for state.
  double stall_lb = -inf;        // global lower bound at its last rise
  std::size_t stall_since = 0;   // expansions at that rise
  auto neighbourhoods_due = [&] {
    if(R.neighbourhood_started || settings.neighbourhood_from_root) return true;
    const double lb = global_lb();
    if(lb > stall_lb) { stall_lb = lb; stall_since = R.states_explored; }
    const std::size_t k = R.states_explored;
    if(settings.neighbourhood_stall_states > 0 && k - stall_since >= settings.neighbourhood_stall_states) return true;
    return k >= settings.neighbourhood_trigger_states && queue_bounds.size() >= settings.neighbourhood_trigger_queue;
  };
  // An embedding of the neighbourhood search offered as incumbent (counted when it is one).
  auto offer_from_neighbourhoods = [&](const Layout_embedding& M) {
    if(!offer(M, "bnb-neighbourhood")) return;
    ++R.neighbourhood_improvements;
    lns_seen = UB;
  };
  auto search_neighbourhoods = [&] {
    if(!lns || !R.found || !neighbourhoods_due()) return;
    if(!R.neighbourhood_started) {
      R.neighbourhood_started = true;
      R.neighbourhood_start_states = R.states_explored;
    }
    if(UB < lns_seen) {
      // A new incumbent; its repair in the sound model can be cheaper than it.
      lns_seen = UB;
      lns->offer(R.embedding, lns_searches[0], lns_stop);
      if(lns->has_base()) offer_from_neighbourhoods(lns->base());
    }
    // test_branch_and_bound's check_kicked_incumbent drives this loop by hand on one thread
    // (batches, the cheapest result, kicks): a change here may need the same change there.
    while(!time_up()) {
      if(share_left(settings.neighbourhood_share, lns_searches) <= 0) return;
      const std::vector<int> batch = lns->next(bnb_child_chunk);
      if(batch.empty()) {
        // A local optimum of the neighbourhoods: with `neighbourhood_kicks`, leave it by a kick
        // (its searches count in the share); the base may then be costlier than the incumbent.
        if(!settings.neighbourhood_kicks || !lns->kick(lns_searches[0], lns_stop)) return;
        ++R.neighbourhood_kicks;
        // A kicked base cheaper than the incumbent is a new incumbent (the descent from it may
        // end before it improves on it, by the share or the time limit).
        offer_from_neighbourhoods(lns->base());
        continue;
      }
      // Each worker keeps only its cheapest result, and the batch's is the cheapest of those,
      // ties to the first in the batch either way (thread-independent): at most two kept
      // results per worker instead of one per neighbourhood.
      struct Lns_trial {
        bool aborted = false;
        double cost = std::numeric_limits<double>::infinity();  // infinite: no improvement
      };
      struct Lns_best {
        int i = -1;
        Layout_embedding M;
      };
      std::vector<Lns_trial> trial(batch.size());
      auto cheaper = [&](int i, int j) { return j < 0 || trial[i].cost < trial[j].cost || (trial[i].cost == trial[j].cost && i < j); };
      std::vector<Lns_best> best(T);
      pool.run(static_cast<int>(batch.size()), [&](int i, int t) {
        Lns_outcome o = lns->try_neighbourhood(batch[i], lns_searches[t], lns_stop);
        trial[i] = {o.aborted, o.improved ? o.M.cost() : inf};
        if(o.improved && cheaper(i, best[t].i)) best[t] = {i, std::move(o.M)};
      });
      for(std::size_t i = 0; i < batch.size(); ++i) {
        if(trial[i].aborted) return;
        lns->tried(batch[i]);
        ++R.neighbourhoods_tried;
      }
      const Lns_best* winner = nullptr;
      for(const Lns_best& b : best)
        if(b.i >= 0 && (!winner || cheaper(b.i, winner->i))) winner = &b;
      if(!winner) continue;
      if(!lns->accept(winner->M)) { ++R.neighbourhood_rejected; continue; }
      offer_from_neighbourhoods(winner->M);
    }
  };

  auto finish = [&](const std::string& status, const std::string& message) {
    collect_greedy();
    R.status = status;
    R.message = message;
    R.lower_bound = R.found ? global_lb() : (queue_bounds.empty() ? inf : queue_bounds.begin()->first);
    if(status == "optimal") R.lower_bound = std::min(UB, std::max(std::min(pruned_tolerance_min, dropped_min), root_floor));
    R.gap = R.found && UB > 0 ? std::max(0.0, (UB - R.lower_bound) / UB) : (R.found ? 0.0 : inf);
    R.gap_reached = R.found && R.gap <= alpha + 1e-12;
    R.proven = R.gap_reached && settings.path_model == Path_model::original_midpoints;
    // In the thesis path model an exhausted queue proves nothing (refinement shortcuts make the
    // bound unsound, 4.4.3): do not call it optimal.
    if(status == "optimal" && settings.path_model != Path_model::original_midpoints) {
      R.status = "queue_exhausted";
      R.message += " (refined path model: the bound is not sound, nothing is proven)";
    }
    R.time_s = bnb_now_s(t0);
    R.peak_memory_mb = std::max(R.peak_memory_mb, memory_bytes() / (1024.0 * 1024.0));
    R.tree_nodes = tree.size();
    R.tree_nodes_in_play = tree.live_size();
    R.path_searches = 0;
    R.settled_nodes = 0;
    for(const auto* group : {&searches, &rescue_searches, &improve_searches, &lns_searches})
      for(const auto& s : *group) {
        R.path_searches += s.statistics().searches;
        R.settled_nodes += s.statistics().settled;
      }
    for(const auto& s : lns_searches) R.neighbourhood_searches += s.statistics().searches;
    if(settings.progress) {
      log << "[bnb] " << status << ": " << message << std::endl;
      const double mb = 1024.0 * 1024.0;
      log << std::fixed << std::setprecision(2) << "[bnb] memory at the end: " << memory_bytes() / mb << " MB: " << tree.size() << " tree nodes (" << tree.live_size() << " in play) " << tree.node_bytes() / mb
          << " MB, their paths and candidates " << (tree.bytes() - tree.node_bytes() - tree.point_bytes()) / mb << " MB (queued states' cached paths "
          << queued_cache_bytes / mb << " MB), positions for the hash " << tree.point_bytes() / mb << " MB, queue " << queue.size() << " states "
          << (queue.bytes() + queue_bounds.size() * 64) / mb << " MB, hash table " << known.bytes() / mb << " MB; peak " << R.peak_memory_mb
          << " MB" << std::defaultfloat << std::endl;
    }
    return R;
  };

  if(ne == 0) { offer(start, "bnb"); return finish("optimal", "the layout has no edges"); }

  // ---- root ---------------------------------------------------------------------------------
  {
    Eval root;
    root.M = start;
    evaluate(root, nullptr, nullptr, searches[0]);
    if(rescue && root.dead && !root.unrealizable && root.blocked >= 0 && !root.aborted) complete_dead_end(root, rescue_searches[0]);
    if(root.rescued) { ++R.dead_end_completions; offer(root.completed, "bnb-completion"); }
    R.root_candidate_bound = root.raw_lb;
    if(lagrangian && settings.lagrangian_root_iterations > 0 && !root.dead && !root.solution && !root.aborted && !root.pruned_early) {
      // A valid bound of every completion of the root, hence of every state (issue 7).
      const Lagrangian_node_bound L = lagrangian_bound(start, settings.lagrangian_root_iterations, Node_prices());
      R.root_lagrangian_bound = L.bound;
      root_floor = L.bound;
      root_prices = L.prices;
    }
    const int id = tree.add_root(std::move(root.fresh));
    if(root.aborted) return finish("time_limit", "time limit reached while evaluating the root state");
    const bool root_open = extra_bounds && !root.dead && !root.solution && !root.pruned_early;
    // The rotation bound's and the combined ascent's tasks and disks, built once (manual,
    // "Session 8: search-core speed").
    Rotation_frame root_frame;
    if(root_open && settings.rotation_bound_rings > 0) {
      // Rotation bound (manual, "Rotation bound"): a lower bound of every completion of the root.
      Bnb_timer timer(R.crossing_time_s);
      root_frame = rotation_frame(start, settings.rotation_bound_rings);
      const Rotation_bound rb = rotation_bound(start, bound_searchers, [&](int n, const std::function<void(int, int)>& f) { pool.run(n, f); },
                                               settings.rotation_bound_rings, &root_frame);
      R.crossing_searches += rb.searches;
      R.root_rotation_bound = rb.bound;
      if(!rb.blocked) root_floor = std::max(root_floor, rb.bound);
      if(settings.progress)
        log << "[bnb] rotation bound " << std::setprecision(8) << rb.bound << " (candidates " << rb.candidate_bound << "), raised at "
            << rb.raised_landmarks << " landmarks, " << rb.searches << " searches" << std::defaultfloat << std::endl;
    }
    if(root_open && settings.rotation_bound_rings > 0 && settings.rotation_ascent_iterations > 0 && !(root_floor >= pruning_threshold())) {
      // Combined ascent (manual, "Session 7: combined ascent"): a lower bound of every
      // completion of the root for any prices, so of every state.
      Bnb_timer timer(R.crossing_time_s);
      Bnb_timer own(R.rotation_ascent_time_s);
      const Rotation_ascent_bound ab = rotation_ascent(
          start, UB, settings.rotation_ascent_iterations, root_prices, pruning_threshold(), settings.rotation_bound_rings, bound_searchers,
          [&](int n, const std::function<void(int, int)>& f) { pool.run(n, f); }, time_up, &root_frame);
      R.crossing_searches += ab.searches;
      R.root_rotation_ascent_bound = ab.bound;
      if(!ab.blocked && ab.evaluations > 0) root_floor = std::max(root_floor, ab.bound);
      if(settings.progress)
        log << "[bnb] combined ascent " << std::setprecision(8) << ab.bound << " (start " << ab.start_bound << ") after " << ab.evaluations
            << " evaluations, " << ab.prices.size() << " priced nodes, " << ab.searches << " searches" << std::defaultfloat << std::endl;
    }
    if(root_open && settings.crossing_lagrangian_iterations > 0) {
      // Face-capacity relaxation (manual, "Crossing relaxation"): a lower bound of every
      // completion of the root, so of every state; inherited through the monotone bounds.
      Bnb_timer timer(R.crossing_time_s);
      const Crossing_bound cb = Crossing_relaxation(settings.crossing_lagrangian_iterations)
                                    .run(start, UB, bound_searchers, [&](int n, const std::function<void(int, int)>& f) { pool.run(n, f); }, time_up);
      R.crossing_searches += cb.searches;
      R.root_crossing_bound = cb.bound;
      if(!cb.blocked) root_floor = std::max(root_floor, cb.bound);
      if(settings.progress) {
        const Candidate_contacts& c = cb.contacts;
        log << "[bnb] root candidates meet in " << c.overused_faces << " faces: " << c.crossing_segment_pairs << " crossing segment pairs, "
            << c.shared_midpoint_pairs << " sharing a midpoint, " << c.disjoint_face_pairs << " disjoint in one face; " << c.shared_vertex_pairs
            << " path pairs share a vertex; " << c.ordering_pairs << " pairs leave a landmark out of the layout's order" << std::endl
            << "[bnb] face-capacity relaxation: bound " << std::setprecision(8) << cb.bound << " (zero prices " << cb.zero_price_bound << ") after "
            << cb.evaluations << " evaluations, " << cb.priced_faces << " priced faces" << std::defaultfloat << std::endl;
      }
    }
    if(root_open && settings.use_separating_cycle_bound && !(root_floor >= pruning_threshold())) {
      // Separating-cycle bound (manual, "Separating-cycle bound"): a lower bound of every
      // embedding of the sound model, so of every state.
      Bnb_timer timer(R.cycle_bound_time_s);
      // Priced by the root Lagrangian's best prices when it ran (a higher bound for any prices:
      // +0.2-1.2% on the F1 icosahedra, manual "Session 12").
      const Cycle_bound cb = separating_cycle_bound(start, settings.separating_cycle_set_size, settings.separating_cycle_cuts, T,
                                                    [&](int n, const std::function<void(int, int)>& f) { pool.run(n, f); }, time_up,
                                                    settings.separating_cycle_work,
                                                    root_prices.empty() ? nullptr : &root_prices, heuristic_table);
      if(cb.applicable && !cb.blocked) {
        R.root_cycle_bound = cb.bound;
        R.cycle_bound_cycles = cb.cycles;
        R.cycle_bound_cycles_used = cb.cycles_used;
        R.cycle_bound_capped = cb.capped;
        R.cycle_bound_complete = cb.complete;
        root_floor = std::max(root_floor, cb.bound);
      }
      if(settings.progress && cb.applicable)
        log << "[bnb] separating-cycle bound " << std::setprecision(8) << cb.bound << " (distances " << cb.distance_sum << "), " << cb.cycles
            << " cycles, " << cb.cycles_used << " in the LP, " << cb.capped << " capped, " << cb.settled << " cover states"
            << (cb.complete ? "" : ", stopped by the time limit") << std::defaultfloat
            << std::endl;
    }
    ++R.states_generated;
    if(settings.use_hashing) register_state(start, start.hash(), id);
    // A root that is not queued is done: nothing stays in play (`tree_nodes_in_play`).
    if(root.dead || root.solution || prunable(root.raw_lb)) tree.release(id);
    if(root.dead && root.unrealizable) {
      ++R.unrealizable;
      dropped_min = std::min(dropped_min, start.cost());
      if(!R.found) return finish("no_solution", "no realizable path at the root (not a proven dead end)");
    } else if(root.dead) {
      ++R.dead_ends;
      if(!R.found) return finish("no_solution", "dead end at the root: some layout edge has no valid path");
    } else if(root.solution) {
      ++R.solutions;
      if(root.completed.number_of_embedded_edges() > start.number_of_embedded_edges()) ++R.closed_branches;
      offer(root.completed, "bnb");
    } else if(prunable(root.raw_lb)) {
      note_pruned(root.raw_lb);
    } else {
      tree.node(id).lb = root.raw_lb;
      enqueue({priority_of(root.raw_lb, root.nconf, ne - start.number_of_embedded_edges()), root.raw_lb, id});
      trim_caches();
    }
  }

  // The bounds beyond the candidate sum ran at the root; later only the state Lagrangian
  // searches with these searchers. Fresh ones free the scratch arrays (~5 MB a searcher at 26k
  // vertices) before the search allocates its own (statistics of these are never read).
  if(!(lagrangian && settings.lagrangian_state_iterations > 0))
    for(auto& s : bound_searchers) {
      s = Embedding_path_search(Path_model::original_midpoints);
      s.set_landmark_distances(heuristic_table);
    }
  improve_incumbent();  // the greedy incumbent (or the root's completion)
  search_neighbourhoods();

  // ---- main loop (4.4.1) --------------------------------------------------------------------
  std::vector<Eval> evals;
  // One kept embedding per worker: a child's copy of M(s) is assigned into it, which reuses its
  // arrays (fresh copies allocated and faulted in ~4 MB of pages per child at 26k vertices,
  // issue 7 profile), and it is swapped into the child's `Eval` while the worker evaluates it.
  std::vector<Layout_embedding> child_buffers(static_cast<std::size_t>(pool.size()));
  while(true) {
    R.peak_queue = std::max(R.peak_queue, queue_bounds.size());
    progress(false);
    if(queue_bounds.empty()) {
      if(!R.found) return finish("no_solution", "every branch ends in a dead end");
      return finish("optimal", "queue exhausted");
    }
    if(R.found) {
      const double lb = global_lb();
      if(UB <= 0 || (UB - lb) / UB <= alpha)
        return finish("gap", "relative gap within the tolerance");
    }
    if(time_up()) return finish("time_limit", "time limit reached");
    if(settings.max_states && R.states_explored >= settings.max_states) return finish("state_limit", "state limit reached");
    if(memory_bytes() > settings.memory_limit_mb * 1024.0 * 1024.0) {
      std::ostringstream msg;
      msg << "memory limit of " << settings.memory_limit_mb << " MB reached (search data " << std::setprecision(4)
          << memory_bytes() / (1024.0 * 1024.0) << " MB, " << tree.size() << " tree nodes, " << queue_bounds.size()
          << " queued); stopped with the incumbent; raise Branch_and_bound_settings::memory_limit_mb";
      return finish("memory_limit", msg.str());
    }

    // Late greedy runs keep their cores: the search uses the others (at least one thread).
    if(greedy_runs) pool.set_active(T - greedy_runs->running());
    Entry top = dequeue();
    const int sid = top.id;
    if(prunable(top.lb)) {
      note_pruned(top.lb);
      tree.release(sid);
      continue;
    }
    // Rebuild M(s) and its candidates from the decision tree (4.4.7).
    Layout_embedding Ms;
    std::vector<char> own;
    std::vector<const Bnb_candidate*> cand;
    {
      Bnb_timer timer(R.time_rebuild_s);
      Ms = tree.rebuild(start, sid);
      if(tree.node(sid).paths_dropped) restore_candidate_paths(sid, Ms);
      cand = tree.candidates(sid, Ms, &own);
    }
    // The state's own Lagrangian bound where it can decide the state's fate (near the pruning
    // threshold): a valid bound of its subtree, inherited by its children through top.lb.
    if(lagrangian && settings.lagrangian_state_iterations > 0 && std::isfinite(R.root_lagrangian_bound) && std::isfinite(UB) &&
       std::max(top.lb, root_floor) >= (1.0 - alpha - settings.lagrangian_state_window) * UB) {
      const Lagrangian_node_bound L = lagrangian_bound(Ms, settings.lagrangian_state_iterations, root_prices);
      ++R.lagrangian_states;
      top.lb = std::max(top.lb, L.bound);
      if(prunable(top.lb)) {
        ++R.lagrangian_pruned;
        note_pruned(top.lb);
        tree.release(sid);
        continue;
      }
    }
    std::vector<int> children;
    std::vector<std::vector<int>> conf;
    if(want_conflicts) {
      Bnb_timer timer(R.time_conflicts_s);
      conf = bnb_conflicts(Ms, cand);
    }
    for(int e = 0; e < ne; ++e) {
      if(Ms.is_embedded(e)) continue;
      if(settings.use_delayed_insertions && conf[e].empty()) continue;  // delayed (4.4.5)
      children.push_back(e);
    }
    // Children in chunks of a fixed size (not the thread count; the outcome depends on neither):
    // only a chunk's children hold their candidates and completions at a time. Within a chunk,
    // phase 1 (parallel) traces p(M(s), e). In the thesis model a candidate cached from an
    // ancestor is valid here but may miss a shortcut opened by refinement since, so it is
    // retraced; in the sound model it is still shortest and inserted as is.
    evals.clear();
    evals.resize(children.size());
    std::vector<int> live;
    std::vector<int> child_id(children.size(), -1);
    // Completions of dead ends within their share of the searches so far (known counts of
    // finished expansions: deterministic).
    std::uint64_t searches_so_far = 0, completion_searches = 0;
    for(const auto& s : searches) searches_so_far += s.statistics().searches;
    for(const auto& s : rescue_searches) completion_searches += s.statistics().searches;
    const bool allow_completions =
        rescue && static_cast<double>(completion_searches) <= settings.completion_share * static_cast<double>(searches_so_far);
    // Complete embeddings are kept only while they beat every earlier one of this expansion
    // (exactly those that `offer` accepts in the merge below).
    double best_completion = UB;
    bool aborted = false;
    for(std::size_t c0 = 0; c0 < children.size() && !aborted; c0 += bnb_child_chunk) {
      const std::size_t c1 = std::min(children.size(), c0 + bnb_child_chunk);
      const int nc = static_cast<int>(c1 - c0);
      std::vector<std::vector<int>> child_path(nc);
      std::vector<char> child_dead(nc, 0);
      {
        Bnb_timer timer(R.time_insert_s);
        pool.run(nc, [&](int i, int t) {
          const std::size_t k = c0 + i;
          const int e = children[k];
          if(cand[e] && (own[e] || (sound_model && settings.cache_candidate_paths))) {
            child_path[i] = cand[e]->nodes;
          } else {
            Traced_path p = searches[t].find(Ms, e);
            if(!p.found) { child_dead[i] = p.unrealizable ? 2 : 1; return; }
            child_path[i] = std::move(p.nodes);
          }
        });
      }
      // Phase 2 (sequential, child order): deduplicate by hash (4.4.4), each child seen through
      // M(s) and its path (`Bnb_child_view`: the child's hash and positions without its copy).
      const std::size_t live_begin = live.size();
      for(std::size_t k = c0; k < c1; ++k) {
        const int e = children[k];
        Eval& ev = evals[k];
        const std::size_t i = k - c0;
        if(child_dead[i] == 2) { ++R.unrealizable; dropped_min = std::min(dropped_min, top.lb); continue; }
        if(child_dead[i]) { ++R.dead_ends; continue; }
        ++R.states_generated;
        // A redundant child gets no tree node (nothing ever refers to it); the others keep
        // their creation order, which breaks ties in the queue.
        if(settings.use_hashing) {
          const Bnb_child_view view(Ms, e, child_path[i]);
          const std::uint64_t h = view.hash();
          if(is_redundant(view, h)) { ++R.redundant; continue; }
          const int cid = tree.add_child(sid, e, std::move(child_path[i]));
          register_state(view, h, cid);
          child_id[k] = cid;
        } else {
          child_id[k] = tree.add_child(sid, e, std::move(child_path[i]));
        }
        ev.edge = e;
        live.push_back(static_cast<int>(k));
      }
      // Phase 3 (parallel): the child's copy (inserting the path kept by its tree node; the tree
      // does not change during the phase) in the worker's buffer, candidates, bounds, conflicts,
      // completion of conflict-free states and of dead ends; the copy goes back to the buffer.
      const int nl = static_cast<int>(live.size() - live_begin);
      pool.run(nl, [&](int i, int t) {
        const int k = live[live_begin + i];
        Eval& ev = evals[k];
        {
          Bnb_timer timer(ev.t_insert);
          Layout_embedding& C = child_buffers[static_cast<std::size_t>(t)];
          C = Ms;
          C.insert_path(ev.edge, tree.node(child_id[k]).path);
          std::swap(ev.M, C);
        }
        evaluate(ev, &cand, want_conflicts ? &conf[children[k]] : nullptr, searches[t]);
        if(allow_completions && ev.dead && !ev.unrealizable && ev.blocked >= 0 && !ev.aborted) complete_dead_end(ev, rescue_searches[t]);
        ev.complete_state = ev.M.is_complete();
        ev.embedded = ev.M.number_of_embedded_edges();
        std::swap(ev.M, child_buffers[static_cast<std::size_t>(t)]);
      });
      // Keep only what the merge needs.
      for(std::size_t i = live_begin; i < live.size(); ++i) {
        Eval& ev = evals[live[i]];
        aborted = aborted || ev.aborted;
        ev.all.clear();
        ev.all.shrink_to_fit();
        ev.has_completed = (ev.solution || ev.rescued) && ev.completed.is_complete() && ev.completed.cost() < best_completion;
        if(ev.has_completed) best_completion = ev.completed.cost();
        else ev.completed = Layout_embedding();
      }
    }
    for(int k : live) {
      R.time_insert_s += evals[k].t_insert;
      R.time_candidates_s += evals[k].t_candidates;
      R.time_conflicts_s += evals[k].t_conflicts;
      R.time_closure_s += evals[k].t_closure;
      R.reused_candidates += evals[k].reused;
      R.capped_searches += evals[k].capped;
    }
    if(aborted) {
      // Interrupted by the time limit: the parent stays unexpanded and keeps its bound.
      for(int k : live) tree.release(child_id[k]);
      enqueue(top);
      return finish("time_limit", "time limit reached");
    }
    ++R.states_explored;
    const double ub_before = UB;
    const double parent_own = tree.node(sid).lb;
    for(int k : live) {
      Eval& ev = evals[k];
      const int cid = child_id[k];
      if(ev.dead && ev.unrealizable) {
        // Not a proven dead end: the parent's bound still covers this subtree.
        ++R.unrealizable;
        dropped_min = std::min(dropped_min, top.lb);
        tree.release(cid);
        continue;
      }
      if(ev.dead) {
        ++R.dead_ends;
        if(ev.rescued) { ++R.dead_end_completions; if(ev.has_completed) offer(ev.completed, "bnb-completion"); }
        tree.release(cid);
        continue;
      }
      if(ev.solution) {
        ++R.solutions;
        if(!ev.complete_state) ++R.closed_branches;
        if(ev.has_completed) offer(ev.completed, "bnb");
        tree.release(cid);
        continue;
      }
      if(ev.pruned_early) { note_pruned(std::max(top.lb, ev.raw_lb)); tree.release(cid); continue; }
      // Decreases are counted against the parent's candidate bound along the branch (the tree's
      // `lb`), not against a state Lagrangian bound in top.lb.
      if(ev.raw_lb < parent_own * (1 - 1e-12)) {  // beyond rounding (sums in another order)
        ++R.bound_decreases;
        if(parent_own > 0) R.max_bound_decrease = std::max(R.max_bound_decrease, (parent_own - ev.raw_lb) / parent_own);
      }
      // Bounds are kept monotone along the branch (the parent's bound covers its subtree).
      const double lb = std::max(top.lb, ev.raw_lb);
      if(prunable(lb)) { note_pruned(lb); tree.release(cid); continue; }
      tree.set_candidates(cid, std::move(ev.fresh));
      tree.node(cid).lb = std::max(parent_own, ev.raw_lb);
      enqueue({priority_of(lb, ev.nconf, ne - ev.embedded), lb, cid});
    }
    tree.expanded(sid);
    trim_caches();
    if(UB < ub_before) improve_incumbent();
    search_neighbourhoods();
  }
}

} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_BRANCH_AND_BOUND_H
