// Random landmark choice of the benchmark manifest ("random:SEED"), shared by the benchmark
// drivers and the tests so that an instance named by its seed means the same landmarks everywhere.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef SMT_RANDOM_LANDMARKS_H
#define SMT_RANDOM_LANDMARKS_H

#include <algorithm>
#include <cstddef>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace smt_tool {

/// `count` distinct vertex indices below `vertices`, in drawing order: `std::mt19937(seed)() %
/// vertices`, repeats skipped. std::mt19937's sequence is fixed by the standard, so the choice is
/// the same on every platform. Throws `std::invalid_argument` when `count > vertices` (the loop
/// could never end).
inline std::vector<std::size_t> random_landmarks(std::size_t vertices, std::size_t count, unsigned seed) {
  if(count > vertices)
    throw std::invalid_argument(std::to_string(count) + " distinct landmarks requested on a mesh of " +
                                std::to_string(vertices) + " vertices");
  std::mt19937 rng(seed);
  std::vector<std::size_t> lm;
  while(lm.size() < count) {
    const std::size_t v = static_cast<std::size_t>(rng() % vertices);
    if(std::find(lm.begin(), lm.end(), v) == lm.end()) lm.push_back(v);
  }
  return lm;
}

}  // namespace smt_tool

#endif
