// Design-run throughput: simulations per second of the default robust design
// (task-space ISMC, no load + 200 kg, Ts = 1 ms, 3 s per case), population
// 40 for 3 generations, on 1 and 2 threads, and the GA engine's share of the
// wall time (target < 1 %).
#include <benchmark/benchmark.h>

#include "lib/config/json_loader.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/design_run.hpp"

namespace {

using namespace sptune;

void BM_DefaultDesignThroughput(benchmark::State& state) {
  const ScenarioSpec spec = embedded_scenario("design");
  DesignSpec design = load_from_json<DesignSpec>(*spec.design, JsonPath{"bench", "/design"});
  design.ga.generations = 3;
  design.refine.enabled = false;
  const PreparedScenario prepared = prepare_scenario(spec, "bench");
  const DesignProblem problem(design, prepared, {0, 1}, 1, spec.name);
  DesignRunOptions opt;
  opt.threads = static_cast<int>(state.range(0));
  double sims = 0.0, wall = 0.0, engine = 0.0;
  for (auto _ : state) {
    const DesignResult r = run_design(problem, opt);
    sims += 2.0 * static_cast<double>(r.ga.summary.evaluations);
    wall += r.ga.summary.wall_seconds;
    engine += r.ga.summary.engine_seconds;
  }
  state.counters["simulations_per_second"] = sims / wall;
  state.counters["engine_share_percent"] = 100.0 * engine / wall;
}
BENCHMARK(BM_DefaultDesignThroughput)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
