// The ARKODE explicit Runge-Kutta path of the sampled loop: on a damped
// oscillator driven by a zero-order-held input (a known answer), restarted
// and continued intervals follow the exact solution to the tolerance asked,
// for both tables; a restart costs no more than the step (one step per 1 ms
// sample once the step is learnt); runs do not depend on earlier runs; and on
// the platform the closed-loop metrics agree with tight CVODE.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "lib/config/input_error.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/scenario/prepared_scenario.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "lib/sim/arkode_erk_integrator.hpp"
#include "lib/sim/closed_loop.hpp"
#include "tests/sim/held_oscillator.hpp"

namespace sptune {
namespace {

using test::HeldRun;

HeldRun run(PlantIntegrator& integrator, bool jumps, bool restart_always, std::vector<double>* mid = nullptr) {
  return test::run_held(integrator, jumps, restart_always, mid);
}
std::vector<double> exact(bool jumps, std::vector<double>* mid = nullptr) { return test::exact_held(jumps, mid); }

ArkodeErkOptions options(ErkTable table, double rtol, bool dense = true) {
  ArkodeErkOptions o;
  o.table = table;
  o.rtol = rtol;
  o.dense_output = dense;
  o.atol_per_state = {1e-14, 1e-12};
  return o;
}

double worst_relative(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    worst = std::max(worst, std::abs(a[k] - b[k]));
    scale = std::max(scale, std::abs(b[k]));
  }
  return worst / scale;
}

class ArkodeErkTables : public ::testing::TestWithParam<ErkTable> {};

TEST_P(ArkodeErkTables, RestartedIntervalsFollowTheExactHeldInputSolutionToTheToleranceAsked) {
  for (double rtol : {1e-4, 1e-6, 1e-8}) {
    ArkodeErkIntegrator erk(2, options(GetParam(), rtol));
    std::vector<double> mid, mid_exact;
    const HeldRun r = run(erk, true, true, &mid);
    // The error relative to the motion within a sample, accumulated over 200
    // restarts, stays within a small multiple of rtol.
    EXPECT_LT(worst_relative(r.x, exact(true, &mid_exact)), 20 * rtol) << rtol;
    EXPECT_LT(worst_relative(mid, mid_exact), 20 * rtol) << rtol;  // the dense output too
    EXPECT_EQ(r.stats.restarts, 200);
    EXPECT_EQ(r.stats.continued, 0);
  }
}

TEST_P(ArkodeErkTables, AHeldInputContinuesWithoutRestart) {
  ArkodeErkIntegrator erk(2, options(GetParam(), 1e-8));
  const HeldRun continued = run(erk, false, false);
  const std::vector<double> x = exact(false);
  for (std::size_t k = 0; k < x.size(); ++k) EXPECT_NEAR(continued.x[k], x[k], 1e-9) << k;
  EXPECT_EQ(continued.stats.restarts, 1);
  EXPECT_EQ(continued.stats.continued, 199);
}

TEST_P(ArkodeErkTables, ARunDoesNotDependOnTheRunsBeforeIt) {
  ArkodeErkIntegrator used(2, options(GetParam(), 1e-6)), fresh(2, options(GetParam(), 1e-6));
  (void)run(used, false, true);
  const HeldRun a = run(used, true, true), b = run(fresh, true, true);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.stats.rhs_evals, b.stats.rhs_evals);
}

INSTANTIATE_TEST_SUITE_P(Tables, ArkodeErkTables, ::testing::Values(ErkTable::dormand_prince, ErkTable::bogacki_shampine));

TEST(ArkodeErkIntegrator, ARestartCostsOneStepOnceTheStepIsLearnt) {
  // At a loose tolerance one step covers each 1 ms sample. Dormand-Prince
  // has 7 stages, the first of which a restart evaluates afresh (the input
  // jumped); the Hermite dense output adds one evaluation at the step's end.
  // Bogacki-Shampine's 4 stages (its last is the next step's first, which a
  // restart throws away) cost what RK4's 4 do.
  struct Case {
    ErkTable table;
    bool dense;
    long rhs_per_step;
  };
  for (const Case c : {Case{ErkTable::dormand_prince, true, 8}, Case{ErkTable::dormand_prince, false, 7},
                       Case{ErkTable::bogacki_shampine, false, 4}}) {
    ArkodeErkIntegrator erk(2, options(c.table, 1e-3, c.dense));
    const HeldRun r = run(erk, true, true);
    EXPECT_LE(r.stats.steps, 230) << c.rhs_per_step;  // one step a sample, a few two
    EXPECT_LE(r.stats.rhs_evals, c.rhs_per_step * r.stats.steps + 10) << c.rhs_per_step;
    EXPECT_GE(r.stats.rhs_evals, c.rhs_per_step * 200) << c.rhs_per_step;
  }
}

TEST(ArkodeErkIntegrator, ToleranceErrorsNameTheField) {
  ArkodeErkOptions o = options(ErkTable::dormand_prince, 1e-6);
  o.atol_per_state = {1e-12};
  EXPECT_THROW(ArkodeErkIntegrator(2, o), InputError);
  o = options(ErkTable::dormand_prince, -1.0);
  EXPECT_THROW(ArkodeErkIntegrator(2, o), InputError);
}

// The platform: the thesis ISMC on ch5_fast with 200 kg + friction + 50 N at
// Ts = 1 ms, 1 s (the loop chatters): every metric of arkode_erk within
// 0.1 % of CVODE Adams at rtol 1e-12 from rtol 1e-5 down, and
// Bogacki-Shampine within 1e-5 at rtol 1e-7. (Measured: Bogacki-Shampine
// 8e-4, 9e-5, 9e-5, 3e-6 at rtol 1e-4 ... 1e-7; Dormand-Prince 3.1e-3,
// 7.3e-4, 8.4e-4, 3.2e-4: its error estimate, blind in a sample-long step
// to the friction's smoothed kink at rest, keeps it from converging as fast.)
TEST(ArkodeErkIntegrator, ClosedLoopMetricsAgreeWithTightCvode) {
  const auto metrics = [](const IntegratorSpec& integrator) {
    ScenarioSpec spec = embedded_scenario("simulate");
    spec.cases[0].sample_period = 1e-3;
    spec.cases[0].horizon = 1.0;
    spec.simulation.integrator = integrator;
    const PreparedScenario prepared = prepare_scenario(spec, "test");
    auto ctrl = make_controller(*spec.controller, prepared.nominal, {});
    ClosedLoopSimulator sim;
    const SimSummary r = sim.run(prepared.cases[0].setup(prepared.nominal), *ctrl, 1);
    EXPECT_TRUE(r.ok()) << r.reason;
    std::vector<double> v;
    for (int i = 0; i < 6; ++i) v.push_back(r.metrics.rms_error[i]), v.push_back(r.metrics.max_abs_error[i]);
    v.push_back(r.metrics.effort.peak_force);
    v.push_back(r.metrics.effort.rms_force);
    return v;
  };
  IntegratorSpec tight;
  tight.method = IntegratorMethod::cvode_adams;
  tight.rtol = 1e-12;
  tight.atol = 1e-14;
  const std::vector<double> reference = metrics(tight);
  for (const char* table : {"dormand_prince", "bogacki_shampine"})
    for (double rtol : {1e-5, 1e-6, 1e-7}) {
      IntegratorSpec erk;
      erk.method = IntegratorMethod::arkode_erk;
      erk.erk_table = table;
      erk.rtol = rtol;
      const std::vector<double> m = metrics(erk);
      double worst = 0;
      for (std::size_t i = 0; i < m.size(); ++i) worst = std::max(worst, std::abs(m[i] - reference[i]) / std::abs(reference[i]));
      EXPECT_LT(worst, 1e-3) << table << " rtol " << rtol;
      if (std::string(table) == "bogacki_shampine" && rtol == 1e-7) EXPECT_LT(worst, 1e-5);
    }
}

}  // namespace
}  // namespace sptune
