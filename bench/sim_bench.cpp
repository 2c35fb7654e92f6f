// One 5 s ch5_fast closed-loop simulation with the task-space ISMC (thesis
// gains, 200 kg + friction + 50 N disturbance) at Ts = 0.1 ms and 1 ms, with
// the fast RK4 integrator and with CVODE (Adams, BDF). Counters: plant RHS
// evaluations per control sample, and the cost in units of one forward-
// dynamics evaluation per sample (measured in the same run), whose floor is
// 2 (one model evaluation for the controller, one for the plant).
#include <benchmark/benchmark.h>

#include <random>

#include <chrono>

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

void BM_Ch5FastTaskIsmc(benchmark::State& state) {
  const double ts = state.range(0) == 0 ? 1e-4 : 1e-3;
  const char* methods[] = {"rk4", "cvode_adams", "cvode_bdf"};
  ScenarioSpec spec = embedded_scenario("simulate");
  spec.simulation.integrator.method = methods[state.range(1)];
  spec.cases[0].sample_period = ts;
  const PreparedScenario prepared = prepare_scenario(spec, "bench");
  const PreparedCase& c = prepared.cases[0];
  ClosedLoopSimulator sim;
  long rhs = 0, samples = 0;
  double wall = 0.0;
  for (auto _ : state) {
    auto ctrl = make_controller(*spec.controller, prepared.nominal, {});
    const SimSummary r = sim.run(c.setup(prepared.nominal), *ctrl, 1);
    rhs += r.rhs_evaluations;
    samples += r.samples;
    wall += r.wall_seconds;
  }
  state.counters["rhs_per_sample"] = static_cast<double>(rhs) / samples;
  state.counters["cost_in_fd_evals_per_sample"] = wall / samples / forward_dynamics_seconds();
  state.counters["fd_eval_ns"] = forward_dynamics_seconds() * 1e9;
  state.SetLabel(std::string(methods[state.range(1)]) + (ts < 5e-4 ? " Ts=0.1ms" : " Ts=1ms"));
}
BENCHMARK(BM_Ch5FastTaskIsmc)
    ->ArgsProduct({{0, 1}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

// Leg sensors only (`legs` mode), 5 s ch5_fast at Ts = 0.1 ms, 200 kg +
// friction + 50 N: the hybrid SMC (reference-only model, no pose needed)
// against the task-space ISMC (model at the FK estimate). The sensor runs FK
// only for the ISMC (uses_measured_pose), so the ratio is the FK saved against
// the hybrid law's extra work. Both in one run, so load does not skew it.
void BM_LegSensorsHybridVsTaskIsmc(benchmark::State& state) {
  ScenarioSpec spec = embedded_scenario("simulate");
  spec.simulation.measurement.mode = "legs";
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
