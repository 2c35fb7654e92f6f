#pragma once
// The batch-evaluation axis, separate from the algorithm (as pagmo's bfe):
// the engine hands over a whole population with seeds already fixed, an
// evaluator fills in every row. Any schedule is allowed — serial, threads,
// MPI ranks — because nothing an evaluation computes depends on it.
#include <span>
#include <string>

#include "ga/evaluation_batch.hpp"
#include "ga/problem.hpp"

namespace sptune::ga {

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  virtual std::string name() const = 0;
  // `results` is sized by the caller (batch.size() rows). Exceptions from the
  // problem propagate to the caller after the batch has stopped.
  virtual void evaluate(const Problem& problem, const EvaluationBatch& batch, EvaluationResults& results) = 0;
};

// Every candidate of `batch` combined from the values of its parts
// (Problem::combine_parts), `values` unit-major as evaluators fill them: what
// an evaluator that hands out parts does last, in candidate order.
inline void combine_batch(const Problem& problem, const EvaluationBatch& batch, std::span<const double> values,
                          EvaluationResults& results) {
  const std::size_t per_candidate = problem.num_parts() * problem.part_size();
  for (std::size_t i = 0; i < batch.size(); ++i)
    problem.combine_parts(batch.x(i), values.subspan(i * per_candidate, per_candidate), results.f(i), results.g(i));
}

}  // namespace sptune::ga
