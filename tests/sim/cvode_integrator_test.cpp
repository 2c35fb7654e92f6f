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

namespace sptune {
namespace {

constexpr double kW = 40.0, kZ = 0.1;

struct HeldOscillator final : OdeSystem {
  double u = 0.0;
  int rhs(double, const double* y, double* dy) override {
    dy[0] = y[1];
    dy[1] = u - 2 * kZ * kW * y[1] - kW * kW * y[0];
    return 0;
  }
};

// Exact step of the linear system over dt with u held: x relative to the
// static deflection u/w^2 oscillates freely.
void exact_step(double u, double dt, double& x, double& v) {
  const double xs = u / (kW * kW), wd = kW * std::sqrt(1 - kZ * kZ), a = kZ * kW;
  const double x0 = x - xs, v0 = v;
  const double e = std::exp(-a * dt), c = std::cos(wd * dt), s = std::sin(wd * dt);
  x = xs + e * (x0 * c + (v0 + a * x0) / wd * s);
  v = e * (v0 * c - (a * v0 + kW * kW * x0) / wd * s);
}

// 200 samples of 1 ms; the input changes every sample when `jumps`, else it
// is held (the loop then continues instead of restarting).
struct HeldRun {
  std::vector<double> x;
  IntegratorStats stats;
};

HeldRun run(PlantIntegrator& integrator, bool jumps, bool restart_always) {
  HeldOscillator plant;
  double y[2] = {0.01, 0.0};
  HeldRun out;
  integrator.begin_run();
  const IntegratorStats before = integrator.stats();
  for (int k = 0; k < 200; ++k) {
    const double t = 1e-3 * k, u = jumps ? 50.0 * std::sin(0.37 * k) : 30.0;
    if (k > 0 && !jumps && !restart_always) {
      integrator.extend(t + 1e-3);
    } else {
      plant.u = u;
      integrator.reset(plant, t, y, t + 1e-3);
    }
    EXPECT_TRUE(integrator.advance(t + 1e-3, y)) << integrator.last_error();
    out.x.push_back(y[0]);
  }
  out.stats = integrator.stats() - before;
  return out;
}

std::vector<double> exact(bool jumps) {
  double x = 0.01, v = 0.0;
  std::vector<double> out;
  for (int k = 0; k < 200; ++k) {
    exact_step(jumps ? 50.0 * std::sin(0.37 * k) : 30.0, 1e-3, x, v);
    out.push_back(x);
  }
  return out;
}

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
