// ns per inverse kinematics + Jacobian, and per forward-kinematics solve
// (warm start from a pose 0.1 mm / 0.1 mrad away, as in a 1 kHz loop).
#include <benchmark/benchmark.h>

#include <random>

#include "lib/model/forward_kinematics.hpp"
#include "lib/scenario/scenario_file.hpp"

namespace {

using namespace sptune;

Platform thesis() {
  const ScenarioSpec s = default_scenario();
  return Platform::from_spec(s.platform, s.payload);
}

std::vector<Vec6> poses(const Platform& p, int n) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec6> out(n);
  for (auto& x : out)
    for (int i = 0; i < 6; ++i)
      x(i) = p.workspace().lower(i) + u(rng) * (p.workspace().upper(i) - p.workspace().lower(i));
  return out;
}

void BM_LegKinematicsAndJacobian(benchmark::State& state) {
  const Platform p = thesis();
  const auto xs = poses(p, 1024);
  LegKinematics k;
  std::size_t i = 0;
  for (auto _ : state) {
    compute_leg_kinematics(p, xs[i++ & 1023], k);
    benchmark::DoNotOptimize(k.jacobian.data());
  }
}
BENCHMARK(BM_LegKinematicsAndJacobian);

void BM_LegLengthsOnly(benchmark::State& state) {
  const Platform p = thesis();
  const auto xs = poses(p, 1024);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(leg_lengths(p, xs[i++ & 1023]));
}
BENCHMARK(BM_LegLengthsOnly);

void BM_ForwardKinematicsWarmStart(benchmark::State& state) {
  const Platform p = thesis();
  const auto xs = poses(p, 1024);
  std::vector<Vec6> qs, starts;
  for (const auto& x : xs) {
    qs.push_back(leg_lengths(p, x));
    starts.push_back(x + Vec6::Constant(1e-4));
  }
  LegKinematics k;
  const FkOptions opt;
  std::size_t i = 0;
  long iterations = 0;
  for (auto _ : state) {
    const std::size_t j = i++ & 1023;
    const FkResult r = solve_forward_kinematics(p, qs[j], starts[j], opt, k);
    iterations += r.iterations;
    benchmark::DoNotOptimize(r.pose.data());
  }
  state.counters["newton_iters"] = benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ForwardKinematicsWarmStart);

void BM_ForwardKinematicsFromHome(benchmark::State& state) {
  const Platform p = thesis();
  const auto xs = poses(p, 1024);
  std::vector<Vec6> qs;
  for (const auto& x : xs) qs.push_back(leg_lengths(p, x));
  LegKinematics k;
  const FkOptions opt;
  std::size_t i = 0;
  for (auto _ : state) {
    const FkResult r = solve_forward_kinematics(p, qs[i++ & 1023], p.home_pose(), opt, k);
    benchmark::DoNotOptimize(r.pose.data());
  }
}
BENCHMARK(BM_ForwardKinematicsFromHome);

}  // namespace

BENCHMARK_MAIN();
