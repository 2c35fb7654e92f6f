#include "ga/openmp_evaluator.hpp"

#include <omp.h>

#include <exception>
#include <limits>
#include <memory>
#include <span>
#include <vector>

namespace sptune::ga {

int OpenMpEvaluator::threads() const { return threads_ > 0 ? threads_ : omp_get_max_threads(); }

std::string OpenMpEvaluator::name() const { return "openmp(" + std::to_string(threads()) + ")"; }

void OpenMpEvaluator::evaluate(const Problem& problem, const EvaluationBatch& batch, EvaluationResults& results) {
  // Fewer than four candidates per thread: the candidates' parts, so that
  // every thread has work to the end (the values are the same either way).
  if (problem.num_parts() > 1 && batch.size() < 4 * static_cast<std::size_t>(threads())) {
    const std::size_t parts = problem.num_parts(), width = problem.part_size();
    std::vector<double> values(batch.size() * parts * width);
    evaluate_parts(problem, batch, 0, batch.size() * parts, values);
    const std::span<const double> all(values);
    for (std::size_t i = 0; i < batch.size(); ++i)
      problem.combine_parts(batch.x(i), all.subspan(i * parts * width, parts * width), results.f(i), results.g(i));
    return;
  }
  const auto n = static_cast<long>(batch.size());
  // An exception must not leave a parallel region; keep the one of the lowest
  // index so the error reported does not depend on the schedule either.
  std::exception_ptr first_error;
  long first_error_index = std::numeric_limits<long>::max();
#pragma omp parallel num_threads(threads())
  {
    std::unique_ptr<ProblemWorkspace> workspace;
    bool have_workspace = false;
#pragma omp for schedule(dynamic, 1)
    for (long i = 0; i < n; ++i) {
      try {
        if (!have_workspace) {
          workspace = problem.make_workspace();
          have_workspace = true;
        }
        const auto k = static_cast<std::size_t>(i);
        const EvaluationContext context{batch.seeds[k], batch.generation, batch.first_index + k, workspace.get()};
        problem.evaluate(batch.x(k), context, results.f(k), results.g(k));
      } catch (...) {
#pragma omp critical(sptune_ga_openmp_error)
        if (i < first_error_index) {
          first_error_index = i;
          first_error = std::current_exception();
        }
      }
    }
  }
  if (first_error) std::rethrow_exception(first_error);
}

void OpenMpEvaluator::evaluate_parts(const Problem& problem, const EvaluationBatch& batch, std::size_t first_unit,
                                     std::size_t count, std::span<double> values, std::size_t* failed_unit) {
  const std::size_t parts = problem.num_parts(), width = problem.part_size();
  const auto n = static_cast<long>(count);
  std::exception_ptr first_error;
  long first_error_index = std::numeric_limits<long>::max();
#pragma omp parallel num_threads(threads())
  {
    std::unique_ptr<ProblemWorkspace> workspace;
    bool have_workspace = false;
#pragma omp for schedule(dynamic, 1)
    for (long i = 0; i < n; ++i) {
      try {
        if (!have_workspace) {
          workspace = problem.make_workspace();
          have_workspace = true;
        }
        const std::size_t u = first_unit + static_cast<std::size_t>(i), k = u / parts;
        const EvaluationContext context{batch.seeds.at(k), batch.generation, batch.first_index + k, workspace.get()};
        problem.evaluate_part(batch.x(k), context, u % parts,
                              values.subspan(static_cast<std::size_t>(i) * width, width));
      } catch (...) {
#pragma omp critical(sptune_ga_openmp_error)
        if (i < first_error_index) {
          first_error_index = i;
          first_error = std::current_exception();
        }
      }
    }
  }
  if (!first_error) return;
  if (failed_unit) *failed_unit = first_unit + static_cast<std::size_t>(first_error_index);
  std::rethrow_exception(first_error);
}

}  // namespace sptune::ga
