// Fuzzy inference cost: the compiled evaluator against fuzzylite's own
// Engine::process() on the thesis' two systems (7-term SISO switching, 25-rule
// two-input PID tuner), and what the fuzzy switching adds to a closed-loop
// simulation (task_fsmc_pi vs task_smc, 5 s of ch5_fast, Ts = 0.1 ms). Each
// pair runs in one benchmark, so the ratio is not skewed by machine load.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "bench/ch5_fast_pair.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/fuzzy/compiled_fuzzy.hpp"
#include "lib/scenario/prepared_scenario.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "lib/sim/closed_loop.hpp"

namespace sptune {
namespace {

FuzzySystem thesis_system(const char* name) {
  const auto path = std::filesystem::path(SPTUNE_SCENARIO_DIR) / "thesis/controllers" / name;
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return FuzzySystem::parse(s.str(), FuzzyFormat::fis, path.string());
}

// ns per inference of both, on the same 4096 inputs spread over the ranges.
void compare(benchmark::State& state, const FuzzySystem& system) {
  const CompiledFuzzy compiled(system);
  auto ws = compiled.workspace();
  FuzzyReference reference(system);
  std::mt19937_64 rng(3);
  const std::size_t n = system.input_count();
  std::vector<double> inputs(4096 * n), out(system.output_count());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const auto r = system.input_range(i % n);
    inputs[i] = std::uniform_real_distribution<double>(r.min, r.max)(rng);
  }
  using clock = std::chrono::steady_clock;
  double t_compiled = 0, t_fuzzylite = 0;
  long calls = 0;
  for (auto _ : state) {
    auto t0 = clock::now();
    for (std::size_t k = 0; k < 4096; ++k) {
      compiled.evaluate(std::span<const double>(&inputs[k * n], n), out, ws);
      benchmark::DoNotOptimize(out.data());
    }
    auto t1 = clock::now();
    for (std::size_t k = 0; k < 4096; ++k) {
      reference.process(std::span<const double>(&inputs[k * n], n), out);
      benchmark::DoNotOptimize(out.data());
    }
    auto t2 = clock::now();
    t_compiled += std::chrono::duration<double>(t1 - t0).count();
    t_fuzzylite += std::chrono::duration<double>(t2 - t1).count();
    calls += 4096;
  }
  state.counters["compiled_ns"] = 1e9 * t_compiled / static_cast<double>(calls);
  state.counters["fuzzylite_ns"] = 1e9 * t_fuzzylite / static_cast<double>(calls);
  state.counters["speedup"] = t_fuzzylite / t_compiled;
}

void BM_Switching7Terms(benchmark::State& state) { compare(state, thesis_system("task_fsmc_switching.fis")); }
BENCHMARK(BM_Switching7Terms)->Unit(benchmark::kMillisecond)->Iterations(20);

void BM_PidTuner25Rules(benchmark::State& state) { compare(state, thesis_system("fuzzy_pid_tuner.fis")); }
BENCHMARK(BM_PidTuner25Rules)->Unit(benchmark::kMillisecond)->Iterations(20);

// 5 s of ch5_fast, 200 kg + friction + 50 N, Ts = 0.1 ms, rk4: FSMCIP (six
// fuzzy inferences a sample) against the task-space SMC with a boundary
// layer (the same law with sat() instead).
void BM_Ch5FastFsmcPiVsTaskSmc(benchmark::State& state) {
  time_ch5_fast_pair(state, thesis_preset("task_fsmc_pi"), "fsmc_pi", {"task_smc", {{"lambda", 6}, {"k", 6000}, {"psi", 0.05}}},
                     "task_smc");
}
BENCHMARK(BM_Ch5FastFsmcPiVsTaskSmc)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace sptune

BENCHMARK_MAIN();
