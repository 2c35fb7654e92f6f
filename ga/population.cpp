#include "ga/population.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sptune::ga {

Population::Population(std::size_t dim, std::size_t m, std::size_t k, std::size_t n)
    : dimension(dim), num_objectives(m), num_constraints(k) {
  resize(n);
}

void Population::resize(std::size_t n) {
  decisions.resize(n * dimension);
  objectives.resize(n * num_objectives);
  constraints.resize(n * num_constraints);
  violation.resize(n);
  rank.resize(n);
  crowding.resize(n);
}

void Population::copy_row(std::size_t to, const Population& source, std::size_t from) {
  std::copy_n(source.decisions.begin() + static_cast<std::ptrdiff_t>(from * dimension), dimension,
              decisions.begin() + static_cast<std::ptrdiff_t>(to * dimension));
  std::copy_n(source.objectives.begin() + static_cast<std::ptrdiff_t>(from * num_objectives), num_objectives,
              objectives.begin() + static_cast<std::ptrdiff_t>(to * num_objectives));
  std::copy_n(source.constraints.begin() + static_cast<std::ptrdiff_t>(from * num_constraints), num_constraints,
              constraints.begin() + static_cast<std::ptrdiff_t>(to * num_constraints));
  violation[to] = source.violation[from];
  rank[to] = source.rank[from];
  crowding[to] = source.crowding[from];
}

bool Population::update_violation(std::size_t i) {
  double total = 0.0;
  bool valid = true;
  for (double v : f(i)) valid = valid && std::isfinite(v);
  for (double v : g(i)) {
    if (std::isnan(v)) valid = false;
    else if (v > 0.0) total += v;
  }
  // An infinite violation is the same verdict as a non-finite output.
  valid = valid && std::isfinite(total);
  violation[i] = valid ? total : std::numeric_limits<double>::infinity();
  return valid;
}

std::vector<std::size_t> Population::front() const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < size(); ++i)
    if (rank[i] == 0 && feasible(i)) out.push_back(i);
  return out;
}

std::vector<double> Population::front_objectives() const {
  std::vector<double> out;
  for (std::size_t i : front()) out.insert(out.end(), f(i).begin(), f(i).end());
  return out;
}

}  // namespace sptune::ga
