// Forward kinematics, one estimate from leg lengths on random workspace
// poses: the committed 25-35-6 network alone, the hybrid (network + Newton
// from a cold start), Newton-Raphson warm-started from a pose 1 mm / 1 mrad
// away (a loop's previous estimate) and cold from the home pose; all in one
// benchmark so the ratios are not skewed by machine load. And the training
// wall time of `sptune fk-train` with its defaults; and Levenberg-Marquardt
// against L-BFGS on the same data (25-35, 6000 poses, 2 threads): the test
// errors each reaches and the wall time it took, for budgets that take
// about as long (args: LM iterations, L-BFGS evaluations; the 10-minute pair
// is left out of the smoke run). With SPTUNE_TRAINING_CURVES=FILE the
// training MSE against time of both is written to FILE (CSV).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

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

void BM_TrainLmVsLbfgs(benchmark::State& state) {
  struct Run {
    double seconds = 0.0, max_position = 0.0, max_angle = 0.0, train_mse = 0.0;
    std::vector<std::pair<double, double>> curve;  // (s, best training MSE)
  };
  const auto train = [&](const std::string& trainer, int budget) {
    FkTrainingOptions o;
    o.threads = 2;
    o.trainer = trainer;
    o.max_evaluations = budget;
    Run r;
    const auto t0 = std::chrono::steady_clock::now();
    o.progress = [&](int, double mse) {
      r.curve.emplace_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), mse);
    };
    const FkNetwork net = train_fk_network(platform(), o);
    r.seconds = net.training()->seconds;
    r.max_position = net.training()->test_max_position_error;
    r.max_angle = net.training()->test_max_angle_error;
    r.train_mse = net.training()->train_mse;
    return r;
  };
  Run lm, lbfgs;
  for (auto _ : state) {
    lm = train("lm", static_cast<int>(state.range(0)));
    lbfgs = train("lbfgs", static_cast<int>(state.range(1)));
  }
  state.counters["lm_s"] = lm.seconds;
  state.counters["lm_test_max_mm"] = lm.max_position * 1e3;
  state.counters["lm_test_max_mrad"] = lm.max_angle * 1e3;
  state.counters["lm_train_mse"] = lm.train_mse;
  state.counters["lbfgs_s"] = lbfgs.seconds;
  state.counters["lbfgs_test_max_mm"] = lbfgs.max_position * 1e3;
  state.counters["lbfgs_test_max_mrad"] = lbfgs.max_angle * 1e3;
  state.counters["lbfgs_train_mse"] = lbfgs.train_mse;
  if (const char* file = std::getenv("SPTUNE_TRAINING_CURVES")) {
    std::ofstream out(file);
    out << "trainer,seconds,train_mse\n";
    for (const auto& [t, mse] : lm.curve) out << "lm," << t << "," << mse << "\n";
    for (const auto& [t, mse] : lbfgs.curve) out << "lbfgs," << t << "," << mse << "\n";
  }
}
BENCHMARK(BM_TrainLmVsLbfgs)->Args({1, 50})->Args({20, 12000})->Args({140, 100000})->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace sptune

BENCHMARK_MAIN();
