#pragma once
// Evaluates a batch in order on the calling thread, with one workspace.
#include "ga/evaluator.hpp"

namespace sptune::ga {

class SerialEvaluator final : public Evaluator {
 public:
  std::string name() const override { return "serial"; }
  void evaluate(const Problem& problem, const EvaluationBatch& batch, EvaluationResults& results) override;
};

}  // namespace sptune::ga
