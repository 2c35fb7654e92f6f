#pragma once
// What travels between the engine and an evaluator: a whole population of
// decision vectors with their seeds, and the objective/constraint values that
// come back. Flat row-major storage, which the MPI evaluator sends as is.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace sptune::ga {

struct EvaluationBatch {
  std::size_t dimension = 0;
  std::uint64_t generation = 0;
  std::vector<double> decisions;     // size() * dimension
  std::vector<std::uint64_t> seeds;  // one per individual, fixed before dispatch
  std::size_t first_index = 0;       // index of row 0 in the engine's batch (an evaluator's chunk of it)

  std::size_t size() const { return seeds.size(); }
  std::span<const double> x(std::size_t i) const { return {decisions.data() + i * dimension, dimension}; }
};

struct EvaluationResults {
  std::size_t num_objectives = 0;
  std::size_t num_constraints = 0;
  std::vector<double> objectives;   // size * num_objectives
  std::vector<double> constraints;  // size * num_constraints, g(x) <= 0 is satisfied

  void resize(std::size_t n, std::size_t m, std::size_t k) {
    num_objectives = m;
    num_constraints = k;
    objectives.assign(n * m, 0.0);
    constraints.assign(n * k, 0.0);
  }
  std::span<double> f(std::size_t i) { return {objectives.data() + i * num_objectives, num_objectives}; }
  std::span<double> g(std::size_t i) { return {constraints.data() + i * num_constraints, num_constraints}; }
};

}  // namespace sptune::ga
