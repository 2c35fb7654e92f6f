#pragma once
// A population in flat row-major arrays (decisions, objectives, constraints),
// plus what the sort derives: total constraint violation, validity, rank and
// crowding distance. Rows are individuals; row spans are views, not copies.
#include <cstddef>
#include <span>
#include <vector>

namespace sptune::ga {

struct Population {
  std::size_t dimension = 0;
  std::size_t num_objectives = 0;
  std::size_t num_constraints = 0;

  std::vector<double> decisions;    // size() * dimension, in the problem's coordinates
  std::vector<double> objectives;   // size() * num_objectives, minimised
  std::vector<double> constraints;  // size() * num_constraints, g <= 0 satisfied
  // Sum of max(0, g_j); 0 = feasible; +inf for an invalid individual (a
  // non-finite objective or constraint), which then only ever compares by it.
  std::vector<double> violation;
  std::vector<int> rank;          // 0 = first non-dominated front
  std::vector<double> crowding;   // within its front; +inf at the extremes

  Population() = default;
  Population(std::size_t dim, std::size_t m, std::size_t k, std::size_t n = 0);

  std::size_t size() const { return violation.size(); }
  void resize(std::size_t n);

  std::span<double> x(std::size_t i) { return {decisions.data() + i * dimension, dimension}; }
  std::span<const double> x(std::size_t i) const { return {decisions.data() + i * dimension, dimension}; }
  std::span<double> f(std::size_t i) { return {objectives.data() + i * num_objectives, num_objectives}; }
  std::span<const double> f(std::size_t i) const { return {objectives.data() + i * num_objectives, num_objectives}; }
  std::span<double> g(std::size_t i) { return {constraints.data() + i * num_constraints, num_constraints}; }
  std::span<const double> g(std::size_t i) const {
    return {constraints.data() + i * num_constraints, num_constraints};
  }

  bool feasible(std::size_t i) const { return violation[i] == 0.0; }
  // Copies row `from` of `source` (all fields) into row `to`.
  void copy_row(std::size_t to, const Population& source, std::size_t from);

  // Sets violation[i] from g(i) and f(i); returns false when the row is invalid.
  bool update_violation(std::size_t i);

  // Indices of the feasible first-front individuals (the result a caller wants).
  std::vector<std::size_t> front() const;
  // Their objective vectors, row-major.
  std::vector<double> front_objectives() const;
};

}  // namespace sptune::ga
