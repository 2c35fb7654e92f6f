#include "ga/openmp_evaluator.hpp"

#include <omp.h>

#include <exception>
#include <limits>
#include <memory>
#include <span>
#include <vector>

namespace sptune::ga {
namespace {

// body(i, workspace) for every i in [0, n) on a team of `threads`, handed out
// one at a time, each thread with one workspace. An exception must not leave
// a parallel region: the one of the lowest index is kept (so the error
// reported does not depend on the schedule either) and returned with it.
template <class Body>
std::exception_ptr on_team(int threads, const Problem& problem, long n, long& failed, Body body) {
  std::exception_ptr first_error;
  failed = std::numeric_limits<long>::max();
#pragma omp parallel num_threads(threads)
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
        body(static_cast<std::size_t>(i), workspace.get());
      } catch (...) {
#pragma omp critical(sptune_ga_openmp_error)
        if (i < failed) {
          failed = i;
          first_error = std::current_exception();
        }
      }
    }
  }
  return first_error;
}

}  // namespace

int OpenMpEvaluator::threads() const { return threads_ > 0 ? threads_ : omp_get_max_threads(); }

std::string OpenMpEvaluator::name() const { return "openmp(" + std::to_string(threads()) + ")"; }

void OpenMpEvaluator::evaluate(const Problem& problem, const EvaluationBatch& batch, EvaluationResults& results) {
  // Fewer than four candidates per thread: the candidates' parts, so that
  // every thread has work to the end (the values are the same either way).
  if (problem.num_parts() > 1 && batch.size() < 4 * static_cast<std::size_t>(threads())) {
    const std::size_t parts = problem.num_parts(), width = problem.part_size();
    std::vector<double> values(batch.size() * parts * width);
    evaluate_parts(problem, batch, 0, batch.size() * parts, values);
    combine_batch(problem, batch, values, results);
    return;
  }
  long failed = 0;
  const std::exception_ptr error =
      on_team(threads(), problem, static_cast<long>(batch.size()), failed, [&](std::size_t k, ProblemWorkspace* ws) {
        const EvaluationContext context{batch.seeds[k], batch.generation, batch.first_index + k, ws};
        problem.evaluate(batch.x(k), context, results.f(k), results.g(k));
      });
  if (error) std::rethrow_exception(error);
}

void OpenMpEvaluator::evaluate_parts(const Problem& problem, const EvaluationBatch& batch, std::size_t first_unit,
                                     std::size_t count, std::span<double> values, std::size_t* failed_unit) {
  const std::size_t parts = problem.num_parts(), width = problem.part_size();
  long failed = 0;
  const std::exception_ptr error =
      on_team(threads(), problem, static_cast<long>(count), failed, [&](std::size_t i, ProblemWorkspace* ws) {
        const std::size_t u = first_unit + i, k = u / parts;
        const EvaluationContext context{batch.seeds.at(k), batch.generation, batch.first_index + k, ws};
        problem.evaluate_part(batch.x(k), context, u % parts, values.subspan(i * width, width));
      });
  if (!error) return;
  if (failed_unit) *failed_unit = first_unit + static_cast<std::size_t>(failed);
  std::rethrow_exception(error);
}

}  // namespace sptune::ga
