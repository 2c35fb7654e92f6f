// Closed-loop simulations of the task-space ISMC on ch5_fast at Ts = 0.1 ms
// and 1 ms with the fast RK4 integrator, with CVODE (Adams, BDF; this
// version's settings and the previous ones) and with ARKODE's explicit
// Runge-Kutta pairs (Dormand-Prince 5(4), Bogacki-Shampine 3(2)). Counters: plant RHS evaluations,
// steps, error-test failures and method order per control sample; wall time;
// the cost in units of one forward-dynamics evaluation per sample (measured in
// the same run), whose floor is 2 (one model evaluation for the controller,
// one for the plant); and the largest relative deviation of any metric from a
// CVODE run at rtol 1e-12.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "lib/control/controller_registry.hpp"
#include "lib/model/platform_dynamics.hpp"
#include "lib/scenario/prepared_scenario.hpp"
#include "lib/scenario/scenario_file.hpp"

namespace {

using namespace sptune;

double forward_dynamics_seconds() {
  static const double cost = [] {
    const Platform p = Platform::from_spec(default_scenario().platform);
    DynamicsData d;
    Vec6 acc, x = p.home_pose(), xd = Vec6::Constant(0.1), f = Vec6::Constant(500.0);
    const int n = 200000;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) {
      x(0) = 1e-7 * i;
      forward_dynamics(p, x, xd, f, d, acc);
      benchmark::DoNotOptimize(acc.data());
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / n;
  }();
  return cost;
}

// The integrator settings compared: RK4 at one step per sample; CVODE with
// this version's defaults; CVODE as the loop used it before (tolerances on the
// absolute state rtol 1e-8 / atol 1e-10, CVODE's own first-step estimate in
// every interval).
struct IntegratorChoice {
  const char* label;
  IntegratorSpec spec;
};

IntegratorSpec cvode(IntegratorMethod method, bool old_settings) {
  IntegratorSpec s;
  s.method = method;
  if (old_settings) {
    s.rtol = 1e-8;
    s.atol = 1e-10;
    s.first_step = "estimate";
  }
  return s;
}

IntegratorSpec arkode(const char* table, double rtol = 1e-4) {
  IntegratorSpec s;
  s.method = IntegratorMethod::arkode_erk;
  s.erk_table = table;
  s.rtol = rtol;
  return s;
}

const IntegratorChoice kChoices[] = {
    {"rk4", IntegratorSpec{}},
    {"cvode_adams", cvode(IntegratorMethod::cvode_adams, false)},
    {"cvode_adams old settings", cvode(IntegratorMethod::cvode_adams, true)},
    {"cvode_bdf", cvode(IntegratorMethod::cvode_bdf, false)},
    {"cvode_bdf old settings", cvode(IntegratorMethod::cvode_bdf, true)},
    {"arkode_erk dormand_prince", arkode("dormand_prince")},
    {"arkode_erk bogacki_shampine", arkode("bogacki_shampine")},
    {"arkode_erk dormand_prince rtol 1e-5", arkode("dormand_prince", 1e-5)},
    {"arkode_erk bogacki_shampine rtol 1e-5", arkode("bogacki_shampine", 1e-5)},
};

// Every metric the certificate and the designs look at, flattened.
std::vector<double> metric_vector(const SimMetrics& m) {
  std::vector<double> v;
  for (int i = 0; i < 6; ++i) {
    v.push_back(m.max_abs_error[i]);
    v.push_back(m.rms_error[i]);
  }
  v.push_back(m.effort.peak_force);
  v.push_back(m.effort.rms_force);
  v.push_back(m.effort.chattering);
  return v;
}

// Case 0: the thesis gains on ch5_fast, 200 kg + friction + 50 N (the loop
// chatters); case 1/2: the default design's no-load / loaded case with the
// gains it committed before the fixed-step certificate (its BOBYQA-refined
// point, where one RK4 step per sample misjudges the no-load chattering).
struct BenchCase {
  ScenarioSpec spec;
  std::size_t index = 0;
};

BenchCase bench_case(int which, double ts) {
  BenchCase b;
  if (which == 0) {
    b.spec = embedded_scenario("simulate");
  } else {
    b.spec = embedded_scenario("examples/robust_task_ismc");  // no load, 200 kg
    b.spec.controller->params = {{"g1", {117.0, 113.0, 87.0, 155.0, 157.0, 150.0}},
                                 {"k", 5781.276039495067},
                                 {"kd", 1169.7138879105241},
                                 {"kp", 75837.63655843599},
                                 {"phi", 0.7008070661340566}};
    b.index = which == 1 ? 0 : 1;
  }
  b.spec.cases[b.index].sample_period = ts;
  return b;
}

SimSummary run_case(const BenchCase& b, const IntegratorSpec& integrator, ClosedLoopSimulator& sim) {
  ScenarioSpec spec = b.spec;
  spec.simulation.integrator = integrator;
  const PreparedScenario prepared = prepare_scenario(spec, "bench");
  auto ctrl = make_controller(*spec.controller, prepared.nominal, {});
  return sim.run(prepared.cases[b.index].setup(prepared.nominal), *ctrl, 1);
}

// Args: Ts (0: 0.1 ms, 1: 1 ms), integrator (kChoices), case (bench_case).
void BM_Ch5FastTaskIsmc(benchmark::State& state) {
  const double ts = state.range(0) == 0 ? 1e-4 : 1e-3;
  const IntegratorChoice& choice = kChoices[state.range(1)];
  const BenchCase b = bench_case(static_cast<int>(state.range(2)), ts);
  ClosedLoopSimulator sim;
  // The reference: CVODE Adams at rtol 1e-12 (atol 1e-14 on every state).
  IntegratorSpec tight = cvode(IntegratorMethod::cvode_adams, false);
  tight.rtol = 1e-12;
  tight.atol = 1e-14;
  const std::vector<double> reference = metric_vector(run_case(b, tight, sim).metrics);
  IntegratorStats work;
  long samples = 0;
  double wall = 0.0, worst = 0.0;
  for (auto _ : state) {
    const SimSummary r = run_case(b, choice.spec, sim);
    if (!r.ok()) state.SkipWithError(r.reason.c_str());
    work = r.integrator;
    samples = r.samples;
    wall += r.wall_seconds;
    const std::vector<double> m = metric_vector(r.metrics);
    for (std::size_t i = 0; i < m.size(); ++i) worst = std::max(worst, std::abs(m[i] - reference[i]) / std::abs(reference[i]));
  }
  const double n = static_cast<double>(samples);
  state.counters["rhs_per_sample"] = static_cast<double>(work.rhs_evals) / n;
  state.counters["steps_per_sample"] = static_cast<double>(work.steps) / n;
  state.counters["error_test_failures_per_sample"] = static_cast<double>(work.error_test_failures) / n;
  state.counters["order_at_sample_end"] = static_cast<double>(work.order_sum) / n;
  state.counters["wall_ms_per_simulation"] = 1e3 * wall / static_cast<double>(state.iterations());
  state.counters["cost_in_fd_evals_per_sample"] = wall / static_cast<double>(state.iterations()) / n / forward_dynamics_seconds();
  state.counters["worst_metric_deviation"] = worst;
  static const char* cases[] = {"thesis gains 200kg", "design no_load", "design loaded_200kg"};
  state.SetLabel(std::string(choice.label) + (ts < 5e-4 ? " Ts=0.1ms " : " Ts=1ms ") + cases[state.range(2)]);
}
BENCHMARK(BM_Ch5FastTaskIsmc)
    ->ArgsProduct({{0, 1}, {0, 1, 2, 3, 4, 5, 6, 7, 8}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

// Leg sensors only (`legs` mode), 5 s ch5_fast at Ts = 0.1 ms, 200 kg +
// friction + 50 N: the hybrid SMC (reference-only model, no pose needed)
// against the task-space ISMC (model at the FK estimate). The sensor runs FK
// only for the ISMC (uses_measured_pose), so the ratio is the FK saved against
// the hybrid law's extra work. Both in one run, so load does not skew it.
void BM_LegSensorsHybridVsTaskIsmc(benchmark::State& state) {
  ScenarioSpec spec = embedded_scenario("simulate");
  spec.simulation.measurement.mode = MeasurementMode::legs;
  spec.cases[0].sample_period = 1e-4;
  const PreparedScenario prepared = prepare_scenario(spec, "bench");
  const PreparedCase& c = prepared.cases[0];
  const ControllerSpec hybrid{"hybrid_sync_smc",
                              {{"lambda1", 1000}, {"lambda3", 500}, {"k", 1000}, {"psi", 0.05}, {"c", 1}, {"mu", 1}}};
  ClosedLoopSimulator sim;
  double wall[2] = {0.0, 0.0};
  long samples[2] = {0, 0};
  for (auto _ : state) {
    for (int i = 0; i < 2; ++i) {
      auto ctrl = make_controller(i == 0 ? hybrid : *spec.controller, prepared.nominal, {});
      const SimSummary r = sim.run(c.setup(prepared.nominal), *ctrl, 1);
      if (!r.ok()) state.SkipWithError(r.reason.c_str());
      wall[i] += r.wall_seconds;
      samples[i] += r.samples;
    }
  }
  const double hybrid_us = 1e6 * wall[0] / samples[0], ismc_us = 1e6 * wall[1] / samples[1];
  state.counters["hybrid_us_per_sample"] = hybrid_us;
  state.counters["task_ismc_us_per_sample"] = ismc_us;
  state.counters["hybrid_over_task_ismc"] = hybrid_us / ismc_us;
  state.counters["fd_eval_ns"] = forward_dynamics_seconds() * 1e9;
  state.SetLabel("legs, rk4, Ts=0.1ms");
}
BENCHMARK(BM_LegSensorsHybridVsTaskIsmc)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
