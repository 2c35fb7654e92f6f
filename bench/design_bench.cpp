// Design-run throughput in simulated samples per second for the example
// designs (task-space ISMC, FSMC + PI, fuzzy PID, NFSMC), population of the
// scenario for 2 generations without refinement, on 1 and 2 threads, and the
// GA engine's share of the wall time (target < 1 %). Compare the four designs'
// per-sample cost and each one's 2-thread scaling within one run. And the
// main job whole (the embedded default scenario's design, 2 threads) with its
// fixed-step certificate: the certificate's share of the wall time (target
// <= 5 %).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "lib/config/json_loader.hpp"
#include "lib/scenario/case_selection.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/design_certificate.hpp"
#include "optim/design_run.hpp"
#include "optim/design_samples.hpp"

namespace {

using namespace sptune;

void design_throughput(benchmark::State& state, const std::string& file) {
  const std::string path = std::string(SPTUNE_SCENARIO_DIR) + "/examples/" + file;
  const ScenarioSpec spec = load_scenario_file(path);
  DesignSpec design = load_from_json<DesignSpec>(*spec.design, JsonPath{path, "/design"});  // files relative to it
  design.ga.generations = 2;
  design.refine.enabled = false;
  const PreparedScenario prepared = prepare_scenario(spec, path);
  std::vector<std::size_t> cases;
  double samples_per_candidate = 0.0;
  for (std::size_t i = 0; i < prepared.cases.size(); ++i) {
    const auto& names = design.cases;  // none named: every case
    if (!names.empty() && std::find(names.begin(), names.end(), prepared.cases[i].name) == names.end()) continue;
    cases.push_back(i);
    const SimOptions& o = prepared.cases[i].options;
    samples_per_candidate += std::round(o.horizon / o.sample_period);
  }
  const DesignProblem problem(design, prepared, cases, 1, spec.name);
  DesignRunOptions opt;
  opt.threads = static_cast<int>(state.range(0));
  double samples = 0.0, wall = 0.0, engine = 0.0;
  for (auto _ : state) {
    const DesignResult r = run_design(problem, opt);
    samples += samples_per_candidate * static_cast<double>(r.ga.summary.evaluations);
    wall += r.ga.summary.wall_seconds;
    engine += r.ga.summary.engine_seconds;
  }
  state.counters["samples_per_second"] = samples / wall;
  state.counters["ns_per_sample"] = 1e9 * wall / samples * static_cast<double>(state.range(0));
  state.counters["engine_share_percent"] = 100.0 * engine / wall;
}

void BM_TaskIsmcDesign(benchmark::State& s) { design_throughput(s, "robust_task_ismc.json"); }
void BM_FsmcPiDesign(benchmark::State& s) { design_throughput(s, "robust_fsmc_pi.json"); }
void BM_FuzzyPidDesign(benchmark::State& s) { design_throughput(s, "robust_fuzzy_pid.json"); }
void BM_NfsmcDesign(benchmark::State& s) { design_throughput(s, "robust_nfsmc.json"); }

// The default design as `sptune design` runs it (seed 1, 2 threads), then its
// certificate; the proof on unseen samples and the plots are left out, so the
// share is of the design and certificate alone (a larger share than of the
// whole command).
void BM_DefaultDesignCertificateShare(benchmark::State& state) {
  const ScenarioSpec spec = embedded_scenario("design");
  const std::string source = embedded_scenario_source("design");
  const DesignSpec design = load_from_json<DesignSpec>(*spec.design, JsonPath{source, "/design"});
  const auto cases = case_indices(spec, design.cases, JsonPath{source, "/design/cases"}, "no case");
  const PreparedScenario prepared = prepare_scenario(spec, source);
  const DesignProblem problem(design, prepared, cases, 1, spec.name, draw_design_samples(spec, source, design, cases, 1),
                              source);
  DesignRunOptions opt;
  opt.threads = 2;
  opt.seed = 1;
  double design_seconds = 0.0, ga_seconds = 0.0, certificate_seconds = 0.0, candidates = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const DesignResult r = run_design(problem, opt);  // the GA and the refinement
    design_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto certificate = certify_design(problem, r, opt.threads);
    if (!certificate) {
      state.SkipWithError("the default design gave no certificate");
      return;
    }
    ga_seconds += r.ga.summary.wall_seconds;
    certificate_seconds += certificate->wall_seconds;
    candidates += static_cast<double>(certificate->candidates.size());
  }
  state.counters["design_s"] = design_seconds;
  state.counters["ga_s"] = ga_seconds;
  state.counters["certificate_s"] = certificate_seconds;
  state.counters["certificate_share_percent"] = 100.0 * certificate_seconds / (design_seconds + certificate_seconds);
  state.counters["candidates"] = candidates;
}
BENCHMARK(BM_DefaultDesignCertificateShare)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

#define SPTUNE_DESIGN_BENCH(fn) \
  BENCHMARK(fn)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime()
SPTUNE_DESIGN_BENCH(BM_TaskIsmcDesign);
SPTUNE_DESIGN_BENCH(BM_FsmcPiDesign);
SPTUNE_DESIGN_BENCH(BM_FuzzyPidDesign);
SPTUNE_DESIGN_BENCH(BM_NfsmcDesign);

}  // namespace

BENCHMARK_MAIN();
