#pragma once
// The batch-evaluation axis, separate from the algorithm (as pagmo's bfe):
// the engine hands over a whole population with seeds already fixed, an
// evaluator fills in every row. Any schedule is allowed — serial, threads,
// MPI ranks — because nothing an evaluation computes depends on it.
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

}  // namespace sptune::ga
