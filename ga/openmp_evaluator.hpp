#pragma once
// Evaluates a batch on an OpenMP team. Individuals are handed out one at a
// time (schedule(dynamic, 1)) because design evaluations are expensive and
// uneven: a static split would leave a core idle behind one slow simulation.
// Each thread builds one workspace per batch and reuses it for its individuals.
// A batch of fewer than four candidates per thread is evaluated by parts
// (Problem::num_parts: a design's simulations), then combined, so a node of
// many cores keeps them all busy on a small population; the values are the
// same bits either way.
// Lives in its own target, sptune_ga_openmp, so sptune_ga needs no OpenMP.
#include "ga/evaluator.hpp"

namespace sptune::ga {

class OpenMpEvaluator final : public Evaluator {
 public:
  // threads <= 0: the OpenMP default (OMP_NUM_THREADS or the core count).
  // The count is passed per region, never set globally.
  explicit OpenMpEvaluator(int threads = 0) : threads_(threads) {}

  std::string name() const override;
  int threads() const;  // the team size a batch will use
  void evaluate(const Problem& problem, const EvaluationBatch& batch, EvaluationResults& results) override;
  // Parts of the batch's candidates (Problem::num_parts): unit u is part
  // u % num_parts() of candidate u / num_parts() of the batch; units
  // [first_unit, first_unit + count) fill `values` (count * part_size(),
  // unit-major). On an exception, `failed_unit` (if given) is the lowest
  // unit that threw, and the exception of that unit is rethrown.
  void evaluate_parts(const Problem& problem, const EvaluationBatch& batch, std::size_t first_unit, std::size_t count,
                      std::span<double> values, std::size_t* failed_unit = nullptr);

 private:
  int threads_;
};

}  // namespace sptune::ga
