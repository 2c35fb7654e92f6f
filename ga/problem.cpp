#include "ga/problem.hpp"

#include <stdexcept>

namespace sptune::ga {

void Problem::evaluate(std::span<const double> x, const EvaluationContext& context, std::span<double> objectives,
                       std::span<double> constraints) const {
  // Checked here once so no problem implementation has to repeat it. The gene
  // count is not re-queried (genes() may allocate); evaluators pass batches
  // built from it.
  if (objectives.size() != num_objectives() || constraints.size() != num_constraints() || x.empty())
    throw std::invalid_argument("Problem::evaluate(" + name() + "): got " + std::to_string(x.size()) + " genes, " +
                                std::to_string(objectives.size()) + " objective and " +
                                std::to_string(constraints.size()) + " constraint slots; expected " +
                                std::to_string(num_objectives()) + " objectives, " +
                                std::to_string(num_constraints()) + " constraints");
  do_evaluate(x, context, objectives, constraints);
}

}  // namespace sptune::ga
