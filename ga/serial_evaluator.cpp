#include "ga/serial_evaluator.hpp"

namespace sptune::ga {

void SerialEvaluator::evaluate(const Problem& problem, const EvaluationBatch& batch, EvaluationResults& results) {
  const auto workspace = problem.make_workspace();
  for (std::size_t i = 0; i < batch.size(); ++i) {
    const EvaluationContext context{batch.seeds[i], batch.generation, i, workspace.get()};
    problem.evaluate(batch.x(i), context, results.f(i), results.g(i));
  }
}

}  // namespace sptune::ga
