// `sptune verify`'s cost: 1000 Monte-Carlo samples of the embedded verify
// scenario (the default design's platform, ch5_fast, Ts = 1 ms, 3 s) with the
// default design's gains (results/default-design/gains.json), on 1 and 2
// threads in one run, so the speed-up is a ratio of the same build and load.
// Target: 1000 samples in <= 60 s on 2 threads. The sensitivity (11 runs) is
// not included.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "lib/config/json_file.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/verify/verification_run.hpp"

namespace sptune {
namespace {

void BM_ThousandSamples(benchmark::State& state) {
  const ScenarioSpec s = embedded_scenario("verify");
  const auto gains = read_json_file(std::filesystem::path(SPTUNE_SOURCE_DIR) / "results/default-design/gains.json");
  const auto controller = load_from_json<ControllerSpec>(gains["controller"], JsonPath{"gains.json", "/controller"});
  const auto u = load_from_json<UncertaintySpec>(*s.uncertainty, JsonPath{"verify", "/uncertainty"});
  const VerificationProblem problem(s, "verify", u, {0}, controller);
  VerifyOptions o;
  o.samples = 1000;
  o.threads = static_cast<int>(state.range(0));
  o.sensitivity = false;
  long failures = 0;
  double wall = 0.0;
  for (auto _ : state) {
    const VerificationResult r = run_verification(problem, o);
    failures = r.failures;
    wall = r.wall_seconds;
    state.SetIterationTime(r.wall_seconds);
  }
  state.counters["ms_per_sample"] = wall * 1e3 / static_cast<double>(o.samples);
  state.counters["failures"] = static_cast<double>(failures);
}
BENCHMARK(BM_ThousandSamples)->Arg(1)->Arg(2)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace sptune

BENCHMARK_MAIN();
