// Copyright (c) 2026 Surface_map_topology contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step control shared by the projected subgradient ascents of the Lagrangian lower bounds of
// the branch-and-bound (issue 7, thesis 4.4.3): node prices (`lagrangian_node_bound()`, the
// combined ascent `rotation_ascent()`) and face prices (`Crossing_relaxation`). Both keep the best bound and its sparse prices, and return to
// them with half the Polyak factor after 3 evaluations without a better bound (the Polyak steps
// toward the incumbent overshoot once the bound is near the dual optimum).
#ifndef CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_SUBGRADIENT_ASCENT_H
#define CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_SUBGRADIENT_ASCENT_H

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_map_topology {
namespace internal {
namespace layout {

// Best bound and prices of an ascent; `price` is dense, nonzero only on `support`.
class Subgradient_step_control {
public:
  enum Outcome { improved, kept, restored };

  explicit Subgradient_step_control(double theta0 = 1.0) : theta_(theta0) {}

  // After an evaluation with bound `lb` at `price`: a better bound than `best` is recorded with
  // its prices (`best_prices`: the positive ones, in support order); after the third evaluation
  // in a row without one, `price` is reset to `best_prices` and the step factor halved.
  Outcome update(double lb, const std::vector<int>& support, std::vector<double>& price, double& best,
                 std::vector<std::pair<int, double>>& best_prices) {
    if(lb > best) {
      best = lb;
      best_prices.clear();
      for(int x : support)
        if(price[x] > 0) best_prices.push_back({x, price[x]});
      fails_ = 0;
      return improved;
    }
    if(++fails_ < 3) return kept;
    theta_ *= 0.5;
    fails_ = 0;
    for(int x : support) price[x] = 0;
    for(const auto& p : best_prices) price[p.first] = p.second;
    return restored;
  }

  // The Polyak factor theta of the step theta (target - LB) / |g|^2.
  double theta() const { return theta_; }

  enum Step { stepped, reached, stationary, no_target };

  // The rest of one iteration of a node-price ascent after an evaluation with bound `lb` and
  // projected subgradient `g` (nonzero entries): `update()` (a restore also restores the best
  // bound's subgradient), then stop once `best` reaches `enough` or at a zero subgradient, else
  // the projected Polyak step toward `upper_bound` (a target 1% above the bound without one).
  Step step(double lb, double upper_bound, double enough, const std::vector<int>& support, std::vector<double>& price,
            double& best, std::vector<std::pair<int, double>>& best_prices, std::vector<std::pair<int, double>>& g,
            std::vector<std::pair<int, double>>& best_g) {
    const Outcome outcome = update(lb, support, price, best, best_prices);
    if(outcome == improved) best_g = g;
    else if(outcome == restored) {
      g = best_g;
      lb = best;
    }
    if(best >= enough) return reached;
    return polyak_step(lb, upper_bound, g, price);
  }

  // The projected Polyak step theta (target - lb) / |g|^2 along the projected subgradient `g`
  // (its projected entries, zeros allowed, in a fixed order) toward `upper_bound` (infinite: 1% above `lb`):
  // stationary at a zero `g`, no target when `lb` reaches it. Used by `step()` and by the face
  // prices of `Crossing_relaxation`, which restores its paths rather than `g`.
  Step polyak_step(double lb, double upper_bound, const std::vector<std::pair<int, double>>& g, std::vector<double>& price) const {
    double norm2 = 0;
    for(const auto& gx : g) norm2 += gx.second * gx.second;
    if(norm2 == 0) return stationary;
    const double target = std::isfinite(upper_bound) ? upper_bound : lb + 0.01 * std::abs(lb);
    if(!(target > lb)) return no_target;
    const double t = theta_ * (target - lb) / norm2;
    for(const auto& gx : g) price[gx.first] = std::max(0.0, price[gx.first] + t * gx.second);
    return stepped;
  }

private:
  double theta_;
  int fails_ = 0;
};

} // namespace layout
} // namespace internal
} // namespace Surface_map_topology
} // namespace CGAL

#endif // CGAL_SURFACE_MAP_TOPOLOGY_INTERNAL_LAYOUT_SUBGRADIENT_ASCENT_H
