// Forward kinematics, one estimate from leg lengths on random workspace
// poses: the committed 25-35-6 network alone, the hybrid (network + Newton
// from a cold start), Newton-Raphson warm-started from a pose 1 mm / 1 mrad
// away (a loop's previous estimate) and cold from the home pose; all in one
// benchmark so the ratios are not skewed by machine load. And the training
// wall time of `sptune fk-train` with its defaults.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "lib/model/leg_kinematics.hpp"
#include "lib/model/random_stream.hpp"
#include "lib/nn/fk_training.hpp"
#include "lib/nn/network_forward_kinematics.hpp"
#include "lib/scenario/scenario_file.hpp"

namespace sptune {
namespace {

const Platform& platform() {
  static const Platform p = Platform::from_spec(default_scenario().platform);
  return p;
}

void BM_EstimatePerMethod(benchmark::State& state) {
  const FkNetwork net =
      load_fk_network_file(std::filesystem::path(SPTUNE_SCENARIO_DIR) / "thesis/fk/fk_network_25_35.json");
  constexpr int n = 20000;
  const Platform& p = platform();
  RandomStream rng(1);
  std::vector<Vec6> poses, legs, near;
  for (int k = 0; k < n; ++k) {
    Vec6 x;
    for (int i = 0; i < 6; ++i)
      x(i) = p.workspace().lower(i) + (p.workspace().upper(i) - p.workspace().lower(i)) * rng.uniform();
    poses.push_back(x);
    legs.push_back(leg_lengths(p, x));
    near.push_back(x + Vec6::Constant(1e-3));
  }
  LegKinematics k;
  MlpWorkspace ws(net.mlp());
  const FkOptions o;
  double ns[4] = {0, 0, 0, 0};
  long iterations[4] = {0, 0, 0, 0};
  double sink = 0.0;
  for (auto _ : state) {
    for (int method = 0; method < 4; ++method) {
      const auto t0 = std::chrono::steady_clock::now();
      for (int j = 0; j < n; ++j) {
        if (method == 0) {
          sink += net.estimate(legs[j], ws)(0);
        } else if (method == 1) {
          const NetworkFkResult r = network_forward_kinematics(p, net, FkMethod::hybrid, legs[j], o, k, ws);
          sink += r.fk.pose(0);
          iterations[1] += r.fk.iterations;
        } else {
          const FkResult r = solve_forward_kinematics(p, legs[j], method == 2 ? near[j] : p.home_pose(), o, k);
          sink += r.pose(0);
          iterations[method] += r.iterations;
        }
      }
      ns[method] += std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / n;
    }
  }
  benchmark::DoNotOptimize(sink);
  const double it = static_cast<double>(state.iterations());
  const char* names[4] = {"network", "hybrid", "nr_warm", "nr_cold"};
  for (int m = 0; m < 4; ++m) state.counters[std::string(names[m]) + "_ns"] = ns[m] / it;
  for (int m = 1; m < 4; ++m)
    state.counters[std::string(names[m]) + "_iterations"] = static_cast<double>(iterations[m]) / (it * n);
  state.counters["nr_cold_over_hybrid"] = ns[3] / ns[1];
  state.counters["nr_warm_over_network"] = ns[2] / ns[0];
  state.SetLabel("6-25-35-6, 1e-12 m tolerance, random workspace poses");
}
BENCHMARK(BM_EstimatePerMethod)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_TrainDefault(benchmark::State& state) {
  FkTrainingOptions o;  // the fk-train defaults: 25-35, 6000 poses, 10^4 evaluations
  o.threads = 2;
  double test_max = 0.0;
  for (auto _ : state) {
    const FkNetwork net = train_fk_network(platform(), o);
    test_max = net.training()->test_max_position_error;
  }
  state.counters["test_max_position_error_mm"] = test_max * 1e3;
  state.SetLabel("fk-train defaults, 2 threads");
}
BENCHMARK(BM_TrainDefault)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace sptune

BENCHMARK_MAIN();
