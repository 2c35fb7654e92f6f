#include "ga/problem.hpp"

#include <algorithm>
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

void Problem::evaluate_part(std::span<const double> x, const EvaluationContext& context, std::size_t part,
                            std::span<double> values) const {
  if (part >= num_parts() || values.size() != part_size() || x.empty())
    throw std::invalid_argument("Problem::evaluate_part(" + name() + "): part " + std::to_string(part) + " of " +
                                std::to_string(num_parts()) + ", " + std::to_string(values.size()) +
                                " value slots (expected " + std::to_string(part_size()) + ")");
  do_evaluate_part(x, context, part, values);
}

void Problem::combine_parts(std::span<const double> x, std::span<const double> values, std::span<double> objectives,
                            std::span<double> constraints) const {
  if (values.size() != num_parts() * part_size() || objectives.size() != num_objectives() ||
      constraints.size() != num_constraints())
    throw std::invalid_argument("Problem::combine_parts(" + name() + "): got " + std::to_string(values.size()) +
                                " values, expected " + std::to_string(num_parts() * part_size()));
  do_combine_parts(x, values, objectives, constraints);
}

void Problem::do_evaluate_part(std::span<const double> x, const EvaluationContext& context, std::size_t,
                               std::span<double> values) const {
  const std::size_t m = num_objectives();
  do_evaluate(x, context, values.first(m), values.subspan(m));
}

void Problem::do_combine_parts(std::span<const double>, std::span<const double> values, std::span<double> objectives,
                               std::span<double> constraints) const {
  const std::size_t m = num_objectives();
  std::copy(values.begin(), values.begin() + static_cast<long>(m), objectives.begin());
  std::copy(values.begin() + static_cast<long>(m), values.end(), constraints.begin());
}

}  // namespace sptune::ga
