#pragma once
// A benchmark problem with a known Pareto front, for tests, IGD and the
// pagmo comparison. Not used by design problems.
#include <cstddef>
#include <vector>

#include "ga/problem.hpp"

namespace sptune::ga {

class TestProblem : public Problem {
 public:
  // About n points spread along the analytic Pareto front, rows of
  // num_objectives() values (disconnected fronts keep only the
  // non-dominated part of an n-point sample, so may return fewer).
  virtual std::vector<double> pareto_front(std::size_t n) const = 0;
  // The hypervolume reference point used by sptune for this problem.
  virtual std::vector<double> reference_point() const = 0;
};

}  // namespace sptune::ga
