// ns per M, Cv, G evaluation and per forward-dynamics call (the plant's
// right-hand side and a model-based controller's model both cost one).
#include <benchmark/benchmark.h>

#include <random>

#include "lib/model/platform_dynamics.hpp"
#include "lib/scenario/scenario_file.hpp"

namespace {

using namespace sptune;

struct States {
  std::vector<Vec6> x, xd, f;
};

States make_states(const Platform& p) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(0.0, 1.0), v(-0.5, 0.5), f(-3000.0, 3000.0);
  States s;
  for (int n = 0; n < 1024; ++n) {
    Vec6 x, xd, ff;
    for (int i = 0; i < 6; ++i) {
      x(i) = p.workspace().lower(i) + u(rng) * (p.workspace().upper(i) - p.workspace().lower(i));
      xd(i) = v(rng);
      ff(i) = f(rng);
    }
    s.x.push_back(x);
    s.xd.push_back(xd);
    s.f.push_back(ff);
  }
  return s;
}

Platform platform(bool payload) {
  const ScenarioSpec s = default_scenario();
  std::optional<RigidBodySpec> load;
  if (payload) {
    load = RigidBodySpec{};
    load->mass = 200.0;
    load->inertia = Vec3(12.5, 12.5, 25.0).asDiagonal();
  }
  return Platform::from_spec(s.platform, load);
}

void BM_MassCoriolisGravity(benchmark::State& state) {
  const Platform p = platform(state.range(0) != 0);
  const States s = make_states(p);
  DynamicsData d;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t j = i++ & 1023;
    compute_dynamics(p, s.x[j], s.xd[j], d);
    benchmark::DoNotOptimize(d.coriolis.data());
  }
}
BENCHMARK(BM_MassCoriolisGravity)->Arg(0)->Arg(1)->ArgName("payload");

void BM_ForwardDynamics(benchmark::State& state) {
  const Platform p = platform(state.range(0) != 0);
  const States s = make_states(p);
  DynamicsData d;
  Vec6 acc;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t j = i++ & 1023;
    forward_dynamics(p, s.x[j], s.xd[j], s.f[j], d, acc);
    benchmark::DoNotOptimize(acc.data());
  }
}
BENCHMARK(BM_ForwardDynamics)->Arg(0)->Arg(1)->ArgName("payload");

}  // namespace

BENCHMARK_MAIN();
