#include "ga/non_dominated_sort.hpp"

#include <algorithm>

#include "ga/dominance.hpp"

namespace sptune::ga {

const Fronts& NonDominatedSorter::sort(std::span<const double> objectives, std::size_t m,
                                       std::span<const double> violation, std::span<int> rank) {
  const std::size_t n = violation.size();
  dominates_.assign(n * n, 0);
  count_.assign(n, 0);

  auto row = [&](std::size_t i) { return objectives.subspan(i * m, m); };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const int c = compare_dominance(row(i), violation[i], row(j), violation[j]);
      if (c > 0) {
        dominates_[i * n + j] = 1;
        ++count_[j];
      } else if (c < 0) {
        dominates_[j * n + i] = 1;
        ++count_[i];
      }
    }
  }
  fronts_.clear();
  std::vector<std::size_t> current;
  for (std::size_t i = 0; i < n; ++i)
    if (count_[i] == 0) current.push_back(i);
  while (!current.empty()) {
    std::vector<std::size_t> next;
    for (std::size_t p : current) {
      rank[p] = static_cast<int>(fronts_.size());
      const unsigned char* dom = dominates_.data() + p * n;
      for (std::size_t q = 0; q < n; ++q)
        if (dom[q] && --count_[q] == 0) next.push_back(q);
    }
    std::sort(next.begin(), next.end());
    fronts_.push_back(std::move(current));
    current = std::move(next);
  }
  return fronts_;
}

Fronts non_dominated_sort(std::span<const double> objectives, std::size_t m, std::span<const double> violation) {
  NonDominatedSorter sorter;
  std::vector<int> rank(violation.size());
  return sorter.sort(objectives, m, violation, rank);
}

}  // namespace sptune::ga
