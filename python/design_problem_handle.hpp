#pragma once
// A scenario's design problem as the Python module holds it: the problem
// refers to its prepared scenario, so both live here, on the heap.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <functional>
#include <memory>

#include "optim/design_problem.hpp"
#include "python/scenario_handle.hpp"

namespace sptune::python {

class DesignProblemHandle {
 public:
  // `adjust` may change the design section before the problem is built (the
  // options of a design run).
  DesignProblemHandle(const ScenarioHandle& s, std::uint64_t seed, int threads,
                      const std::function<void(DesignSpec&)>& adjust = {});

  const DesignProblem& problem() const { return *problem_; }
  const PreparedScenario& prepared() const { return *prepared_; }
  std::uint64_t seed() const { return seed_; }
  int threads() const { return threads_; }

  // Rows of X -> (F, G), every row one candidate in the genes' own units.
  pybind11::tuple evaluate(const pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>& x) const;

 private:
  std::uint64_t seed_;
  int threads_;
  std::unique_ptr<PreparedScenario> prepared_;
  std::unique_ptr<DesignProblem> problem_;
};

}  // namespace sptune::python
