#pragma once
// Evaluates a batch on an OpenMP team. Individuals are handed out one at a
// time (schedule(dynamic, 1)) because design evaluations are expensive and
// uneven: a static split would leave a core idle behind one slow simulation.
// Each thread builds one workspace per batch and reuses it for its individuals.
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

 private:
  int threads_;
};

}  // namespace sptune::ga
