// The SISO ISMC benchmark (thesis 6.3.5): wall time of one 5 s closed-loop
// simulation (thesis design, Ts = 1 ms and 0.1 ms, RK4 and CVODE), of one
// certified-decay-rate feasibility SDP and of the whole bisection, of the
// LMI design, and of the whole `compare-lmi` study with default settings.
#include <benchmark/benchmark.h>

#include "lib/siso/siso_simulation.hpp"
#include "optim/siso/choi_lmi_design.hpp"
#include "optim/siso/lmi_comparison.hpp"
#include "optim/siso/sliding_decay_rate.hpp"

namespace {

using namespace sptune;

siso::SisoIsmcParams thesis_design() {
  siso::SisoIsmcParams p;
  p.K = siso::Row3(0.117620107, 1.296593455, 1.895570339);
  p.G = siso::Row3(1.12, 0.188, 0.577);
  p.K1 = 6.9109;
  return p;
}

// range(0): 0 = Ts 1 ms, 1 = Ts 0.1 ms; range(1): 0 = RK4, 1 = CVODE.
void BM_SisoSimulation(benchmark::State& state) {
  siso::SisoSimOptions o;
  o.sample_period = state.range(0) == 0 ? 1e-3 : 1e-4;
  o.rk4_max_step = std::min(2.5e-4, o.sample_period);
  o.integrator = state.range(1) == 0 ? siso::SisoIntegrator::rk4 : siso::SisoIntegrator::cvode;
  o.cvode_rtol = 1e-8;
  const auto p = thesis_design();
  for (auto _ : state) benchmark::DoNotOptimize(siso::simulate_siso(p, o).metrics.ise);
  state.SetLabel(std::string(state.range(0) == 0 ? "Ts=1ms" : "Ts=0.1ms") +
                 (state.range(1) == 0 ? " rk4" : " cvode"));
}
BENCHMARK(BM_SisoSimulation)->Args({0, 0})->Args({1, 0})->Args({0, 1})->Unit(benchmark::kMillisecond);

void BM_DecayFeasibilitySdp(benchmark::State& state) {
  const auto p = thesis_design();
  for (auto _ : state) benchmark::DoNotOptimize(decay_rate_certified(p.K, p.G, 0.2));
}
BENCHMARK(BM_DecayFeasibilitySdp)->Unit(benchmark::kMillisecond);

void BM_DecayRateBisection(benchmark::State& state) {
  const auto p = thesis_design();
  for (auto _ : state) benchmark::DoNotOptimize(certified_decay_rate(p.K, p.G).alpha);
}
BENCHMARK(BM_DecayRateBisection)->Unit(benchmark::kMillisecond);

void BM_ChoiLmiDesign(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(design_choi_lmi().feasible);
}
BENCHMARK(BM_ChoiLmiDesign)->Unit(benchmark::kMillisecond);

void BM_WholeComparison(benchmark::State& state) {
  LmiComparisonOptions o;
  o.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(run_lmi_comparison(o).seconds);
  state.SetLabel(std::to_string(state.range(0)) + " thread(s), default settings");
}
BENCHMARK(BM_WholeComparison)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
