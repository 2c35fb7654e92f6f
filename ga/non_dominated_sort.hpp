#pragma once
// Fast non-dominated sorting (Deb et al. 2002, O(M N^2)) under
// constraint-domination. Each front lists its members in ascending index
// order, so everything computed from a front depends only on the population's
// order, never on the library's sort.
#include <cstddef>
#include <span>
#include <vector>

namespace sptune::ga {

using Fronts = std::vector<std::vector<std::size_t>>;

// Reusable buffers, so a run does not allocate a dominance matrix per generation.
class NonDominatedSorter {
 public:
  // objectives: n rows of m values; violation: n values (0 = feasible).
  // Writes rank[i] (0 = first front) and returns the fronts.
  const Fronts& sort(std::span<const double> objectives, std::size_t m, std::span<const double> violation,
                     std::span<int> rank);

 private:
  std::vector<unsigned char> dominates_;  // n x n, row i: whom i dominates
  std::vector<std::size_t> count_;        // how many dominate i
  Fronts fronts_;
};

// Convenience for callers without a sorter to keep (tests, metrics).
Fronts non_dominated_sort(std::span<const double> objectives, std::size_t m, std::span<const double> violation);

}  // namespace sptune::ga
