#pragma once
// Constraint-domination (Deb 2000): a feasible point beats an infeasible one;
// of two infeasible points the smaller total violation wins; of two feasible
// points Pareto dominance decides. Invalid points carry violation = +inf, so
// they lose to everything valid and tie with each other — their objectives,
// which may be NaN, are never read.
#include <cstddef>
#include <span>

namespace sptune::ga {

// a dominates b: no objective worse, at least one better (all minimised).
inline bool pareto_dominates(std::span<const double> a, std::span<const double> b) {
  bool better = false;
  for (std::size_t j = 0; j < a.size(); ++j) {
    if (a[j] > b[j]) return false;
    if (a[j] < b[j]) better = true;
  }
  return better;
}

inline bool constraint_dominates(std::span<const double> fa, double violation_a, std::span<const double> fb,
                                 double violation_b) {
  if (violation_a > 0.0 || violation_b > 0.0) return violation_a < violation_b;
  return pareto_dominates(fa, fb);
}

// Both directions in one pass: +1 if a dominates b, -1 if b dominates a, else 0.
inline int compare_dominance(std::span<const double> fa, double violation_a, std::span<const double> fb,
                             double violation_b) {
  if (violation_a > 0.0 || violation_b > 0.0)
    return violation_a < violation_b ? 1 : (violation_b < violation_a ? -1 : 0);
  bool a_better = false, b_better = false;
  for (std::size_t j = 0; j < fa.size(); ++j) {
    if (fa[j] < fb[j]) a_better = true;
    else if (fb[j] < fa[j]) b_better = true;
  }
  if (a_better == b_better) return 0;
  return a_better ? 1 : -1;
}

}  // namespace sptune::ga
