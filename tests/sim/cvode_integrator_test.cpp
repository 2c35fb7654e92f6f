// The sampled-loop CVODE path on a problem with a known answer: a damped
// oscillator driven by a zero-order-held input, x'' = u - 2 z w x' - w^2 x.
// Restarted intervals and continued ones must both follow the exact
// solution; continuing costs fewer evaluations; the learnt first step must
// not make a run depend on the runs before it.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lib/config/input_error.hpp"
#include "lib/sim/cvode_integrator.hpp"
#include "lib/sim/rk4_integrator.hpp"
#include "tests/sim/held_oscillator.hpp"

namespace sptune {
namespace {

using test::exact_held;
using test::HeldRun;

HeldRun run(PlantIntegrator& integrator, bool jumps, bool restart_always) {
  return test::run_held(integrator, jumps, restart_always);
}
std::vector<double> exact(bool jumps) { return exact_held(jumps); }

CvodeOptions sampled_options() {
  CvodeOptions o;
  o.rtol = 1e-6;
  o.atol = 1e-12;
  return o;
}

TEST(CvodeIntegrator, RestartedIntervalsFollowTheExactHeldInputSolution) {
  CvodeIntegrator cvode(2, sampled_options());
  const HeldRun r = run(cvode, true, true);
  const std::vector<double> x = exact(true);
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    worst = std::max(worst, std::abs(r.x[k] - x[k]));
    scale = std::max(scale, std::abs(x[k]));
  }
  EXPECT_LT(worst, 1e-6 * scale);
  EXPECT_EQ(r.stats.restarts, 200);
  EXPECT_EQ(r.stats.continued, 0);
  EXPECT_GT(r.stats.rhs_evals, r.stats.steps);  // stats see CVODE's counters across restarts
}

TEST(CvodeIntegrator, AHeldInputContinuesWithoutRestartAndCostsLess) {
  CvodeIntegrator cvode(2, sampled_options());
  const HeldRun restarted = run(cvode, false, true), continued = run(cvode, false, false);
  const std::vector<double> x = exact(false);
  for (std::size_t k = 0; k < x.size(); ++k) {
    EXPECT_NEAR(restarted.x[k], x[k], 1e-8) << k;
    EXPECT_NEAR(continued.x[k], x[k], 1e-8) << k;
  }
  EXPECT_EQ(continued.stats.restarts, 1);
  EXPECT_EQ(continued.stats.continued, 199);
  EXPECT_LT(continued.stats.rhs_evals, restarted.stats.rhs_evals / 2);
}

TEST(CvodeIntegrator, TheLearntFirstStepDoesNotCarryFromOneRunToTheNext) {
  // A run after another one (same integrator) is bit-identical to the same
  // run on a fresh integrator: begin_run forgets the learnt step.
  CvodeIntegrator used(2, sampled_options()), fresh(2, sampled_options());
  (void)run(used, false, true);
  const HeldRun a = run(used, true, true), b = run(fresh, true, true);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.stats.rhs_evals, b.stats.rhs_evals);
}

TEST(CvodeIntegrator, TheLearntFirstStepSavesCvodesOwnEstimate) {
  CvodeOptions estimate = sampled_options();
  estimate.first_step = CvodeFirstStep::estimate;
  CvodeIntegrator learnt(2, sampled_options()), estimating(2, estimate);
  const HeldRun a = run(learnt, true, true), b = run(estimating, true, true);
  EXPECT_LT(a.stats.rhs_evals, b.stats.rhs_evals);
  const std::vector<double> x = exact(true);
  for (std::size_t k = 0; k < x.size(); ++k) EXPECT_NEAR(a.x[k], x[k], 1e-8) << k;
}

TEST(CvodeIntegrator, PerStateToleranceNeedsOnePerState) {
  CvodeOptions o = sampled_options();
  o.atol_per_state = {1e-12};
  EXPECT_THROW(CvodeIntegrator(2, o), InputError);
  o.atol_per_state = {1e-12, -1.0};
  EXPECT_THROW(CvodeIntegrator(2, o), InputError);
}

TEST(Rk4Integrator, CountsStepsAndIntervals) {
  FixedStepRk4<2> small(5e-4);
  const HeldRun r = run(small, true, true);
  EXPECT_EQ(r.stats.steps, 400);  // two per 1 ms sample
  EXPECT_EQ(r.stats.rhs_evals, 1600);
  EXPECT_EQ(r.stats.restarts, 200);
}

}  // namespace
}  // namespace sptune
