// Neuro-fuzzy SMC cost: one control sample of the pendulum NFSMC (network
// forward + training step + fuzzy switching) against the fuzzy SMC alone
// and against the bare network step; and 5 s of ch5_fast (200 kg + friction
// + 50 N, Ts = 0.1 ms, rk4) with task_nfsmc (six networks) against
// task_ismc. Each pair runs in one benchmark, so ratios are not skewed by
// machine load.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/ch5_fast_pair.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/fuzzy/fuzzy_system.hpp"
#include "lib/nn/sliding_network.hpp"
#include "lib/scenario/prepared_scenario.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "lib/sim/closed_loop.hpp"
#include "lib/siso/pendulum_sliding_control.hpp"

namespace sptune {
namespace {

std::shared_ptr<const FuzzySystem> ch7_switching() {
  const auto path = std::filesystem::path(SPTUNE_SCENARIO_DIR) / "thesis/controllers/ch7_fsmc_switching.fis";
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return std::make_shared<const FuzzySystem>(FuzzySystem::parse(s.str(), FuzzyFormat::fis, path.string()));
}

// ns per control sample along a sine state trajectory (10^5 samples per pass).
void BM_PendulumSample(benchmark::State& state) {
  const auto sw = ch7_switching();
  constexpr int n = 100000;
  double ns[3] = {0, 0, 0};
  double sink = 0.0;
  for (auto _ : state) {
    for (int which = 0; which < 3; ++which) {
      siso::PendulumControlParams p;
      p.law = which == 0 ? siso::PendulumLaw::nfsmc : siso::PendulumLaw::fsmc;
      p.switching = sw;
      siso::PendulumSlidingControl c(p, 1e-3);
      SlidingNetwork net(p.network, 2);
      net.reset(1, 1e-3);
      const auto t0 = std::chrono::steady_clock::now();
      for (int k = 0; k < n; ++k) {
        const double t = 1e-3 * k;
        const siso::Vec2 x(0.98 * std::sin(t), 0.98 * std::cos(t));
        const Eigen::Vector3d ref(std::sin(t), std::cos(t), -std::sin(t));
        if (which < 2) {
          sink += c.compute(x, ref).u;
        } else {
          const double in[2] = {x(0), x(1)};
          sink += net.step(0.01 * std::sin(t), in);
        }
      }
      ns[which] += std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / n;
    }
  }
  benchmark::DoNotOptimize(sink);
  const double it = static_cast<double>(state.iterations());
  state.counters["nfsmc_ns"] = ns[0] / it;
  state.counters["fsmc_ns"] = ns[1] / it;
  state.counters["network_step_ns"] = ns[2] / it;
  state.counters["nfsmc_over_fsmc"] = ns[0] / ns[1];
  state.SetLabel("5 hidden neurons, 5-term switching");
}
BENCHMARK(BM_PendulumSample)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_Ch5FastNfsmcVsIsmc(benchmark::State& state) {
  // The embedded scenario's own controller is the thesis task-space ISMC (6.59)-(6.62).
  time_ch5_fast_pair(state, thesis_preset("task_nfsmc"), "task_nfsmc", embedded_scenario("simulate").controller.value(),
                     "task_ismc");
}
BENCHMARK(BM_Ch5FastNfsmcVsIsmc)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace sptune

BENCHMARK_MAIN();
