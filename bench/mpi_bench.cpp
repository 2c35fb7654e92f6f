// The MPI task farm's cost (run under mpirun: `mpirun -n 2 build/release/bench/mpi_bench`;
// add --oversubscribe and -n 3 to measure two workers on this 2-core machine).
//   - BM_EmptyTaskRoundTrip: µs per task round trip (rank 0 -> worker -> rank 0)
//     for a batch of 20 000 tasks that compute nothing, one task per message.
//   - BM_DefaultDesignGeneration: one generation (population 40) of the
//     default design (the embedded robust design: one case under 13 design
//     samples, so 520 simulations) on the farm, one thread per worker, one
//     simulation per task: /0 a first generation (drawn uniformly from the
//     search box: many candidates diverge early), /1 the last generation of
//     the committed default design (results/default-design/checkpoint.json:
//     good candidates, every run to the horizon); its efficiency is t_serial / (workers x wall),
//     t_serial the same 520 simulations one by one on one thread of rank 0
//     (three interleaved rounds, medians: this machine is a VM whose speed
//     drifts by tens of percent). Each simulation's time is kept for the model.
//   - BM_PredictedEfficiency: the model below at 16, 64 and 256 workers, for
//     each of the two generations (second argument), with
//     one task per candidate (the farm before it split candidates) and one
//     per simulation, and the smallest population that reaches 0.9 with 1, 2
//     and 13 simulations per candidate.
// The model: a generation is a barrier, so its wall time is the makespan of
// greedy list scheduling (each free worker takes the next task, in candidate
// order) of P candidates drawn (bootstrap) from the 40 measured ones, each
// task costing the measured round-trip overhead on top; a candidate of s
// simulations offers its first s measured simulations as s tasks, or their
// sum as one; efficiency = sum of task times / (W x makespan), averaged over
// 200 draws. Rank 0's engine and combining time per generation (milliseconds)
// is left out.
#include <benchmark/benchmark.h>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>

#include "ga/checkpoint.hpp"
#include "ga/mpi_evaluator.hpp"
#include "ga/openmp_evaluator.hpp"
#include "ga/random.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/scenario/case_selection.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/design_problem.hpp"
#include "optim/design_samples.hpp"

namespace sptune {
namespace {

class EmptyProblem final : public ga::Problem {
 public:
  std::string name() const override { return "empty"; }
  std::vector<ga::Gene> genes() const override { return {{0.0, 1.0, ga::GeneKind::real}}; }
  std::size_t num_objectives() const override { return 1; }

 private:
  void do_evaluate(std::span<const double> x, const ga::EvaluationContext&, std::span<double> f,
                   std::span<double>) const override {
    f[0] = x[0];
  }
};

struct Setup {
  ScenarioSpec spec = embedded_scenario("design");
  std::string source = embedded_scenario_source("design");
  PreparedScenario prepared = prepare_scenario(spec, source);
  DesignSpec design = load_from_json<DesignSpec>(*spec.design, JsonPath{source, "/design"});
  std::vector<std::size_t> cases = case_indices(spec, design.cases, JsonPath{source, "/design/cases"}, "no case");
  DesignProblem problem{design, prepared, cases, 1, spec.name, draw_design_samples(spec, source, design, cases, 1),
                        source};
  EmptyProblem empty;
  std::vector<const ga::Problem*> served{&empty, &problem};
};

Setup& setup() {
  static Setup s;
  return s;
}
ga::MpiEvaluator* farm = nullptr;
double overhead_seconds = 0.0;
// Per generation kind, per candidate, per simulation: seconds on one thread.
std::vector<std::vector<double>> measured_seconds[2];

// The last population of the committed default design.
ga::EvaluationBatch last_generation() {
  const ga::Checkpoint c = ga::load_checkpoint(std::string(SPTUNE_SOURCE_DIR) + "/results/default-design/checkpoint.json");
  ga::EvaluationBatch b;
  b.dimension = c.population.dimension;
  b.decisions = c.population.decisions;
  for (std::size_t i = 0; i < c.population.size(); ++i) b.seeds.push_back(i + 1);
  return b;
}

ga::EvaluationBatch batch_of(const ga::Problem& p, std::size_t n, std::uint64_t seed) {
  ga::EvaluationBatch b;
  const auto genes = p.genes();
  b.dimension = genes.size();
  ga::Rng rng(seed);
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto& g : genes) b.decisions.push_back(g.lower + (g.upper - g.lower) * rng.uniform());
    b.seeds.push_back(i + 1);
  }
  return b;
}

void BM_EmptyTaskRoundTrip(benchmark::State& state) {
  const auto& p = setup().empty;
  const std::size_t n = 20000;
  const auto batch = batch_of(p, n, 1);
  ga::EvaluationResults r;
  double wall = 0.0;
  for (auto _ : state) {
    r.resize(n, 1, 0);
    const auto t0 = std::chrono::steady_clock::now();
    farm->evaluate(p, batch, r);
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(wall);
  }
  // What one task costs a worker beyond its computation: the round trip
  // (two tasks in flight per worker hide part of it; counted whole here).
  overhead_seconds = wall / static_cast<double>(n) * std::max(1, farm->workers());
  state.counters["us_per_task"] = wall / static_cast<double>(n) * 1e6;
  state.counters["workers"] = farm->workers();
}
BENCHMARK(BM_EmptyTaskRoundTrip)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_DefaultDesignGeneration(benchmark::State& state) {
  const auto& p = setup().problem;
  const int kind = static_cast<int>(state.range(0));
  const auto batch = kind == 0 ? batch_of(p, 40, 7) : last_generation();
  const std::size_t n = batch.size(), parts = p.num_parts();
  ga::EvaluationResults r;
  // Three rounds of (the 40 x 13 simulations one by one on rank 0, then the
  // generation on the farm), interleaved so that both see the same machine;
  // medians of the rounds.
  std::vector<double> serial_rounds, farm_rounds;
  std::vector<std::vector<std::vector<double>>> rounds_of(n, std::vector<std::vector<double>>(parts));
  std::size_t tasks = 0;
  for (auto _ : state) {
    for (int round = 0; round < 3; ++round) {
      double serial = 0.0;
      const auto workspace = p.make_workspace();
      std::vector<double> values(p.part_size());
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t part = 0; part < parts; ++part) {
          const auto t0 = std::chrono::steady_clock::now();
          p.evaluate_part(batch.x(i), {batch.seeds[i], 0, i, workspace.get()}, part, values);
          const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          rounds_of[i][part].push_back(t);
          serial += t;
        }
      serial_rounds.push_back(serial);
      r.resize(n, p.num_objectives(), p.num_constraints());
      const auto t0 = std::chrono::steady_clock::now();
      farm->evaluate(p, batch, r);
      farm_rounds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      tasks = farm->last_batch_tasks();
    }
    std::sort(serial_rounds.begin(), serial_rounds.end());
    std::sort(farm_rounds.begin(), farm_rounds.end());
    state.SetIterationTime(farm_rounds[1]);
  }
  auto& simulation_seconds = measured_seconds[kind];
  simulation_seconds.assign(n, std::vector<double>(parts));
  std::vector<double> candidate_seconds, all;
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (std::size_t part = 0; part < parts; ++part) {
      auto& t = rounds_of[i][part];
      std::sort(t.begin(), t.end());
      simulation_seconds[i][part] = t[t.size() / 2];
      sum += t[t.size() / 2];
      all.push_back(t[t.size() / 2]);
    }
    candidate_seconds.push_back(sum);
  }
  const auto stats = [](const std::vector<double>& v) {
    const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
    double var = 0.0;
    for (double t : v) var += (t - mean) * (t - mean);
    return std::pair{mean, std::sqrt(var / static_cast<double>(v.size())) / mean};
  };
  const auto [candidate_mean, candidate_cv] = stats(candidate_seconds);
  const auto [simulation_mean, simulation_cv] = stats(all);
  const double serial = serial_rounds[1], wall = farm_rounds[1];
  const int workers = std::max(1, farm->workers());
  state.counters["workers"] = farm->workers();
  state.counters["simulations_per_candidate"] = static_cast<double>(parts);
  state.counters["tasks"] = static_cast<double>(tasks);
  state.counters["serial_s"] = serial;
  state.counters["farm_s"] = wall;
  state.counters["efficiency"] = serial / (workers * wall);
  state.counters["candidate_ms_mean"] = candidate_mean * 1e3;
  state.counters["candidate_cv"] = candidate_cv;
  state.counters["simulation_ms_mean"] = simulation_mean * 1e3;
  state.counters["simulation_ms_min"] = *std::min_element(all.begin(), all.end()) * 1e3;
  state.counters["simulation_ms_max"] = *std::max_element(all.begin(), all.end()) * 1e3;
  state.counters["simulation_cv"] = simulation_cv;
  if (overhead_seconds > 0.0) state.counters["overhead_percent"] = 100.0 * overhead_seconds / simulation_mean;
}
BENCHMARK(BM_DefaultDesignGeneration)->Arg(0)->Arg(1)->ArgName("last")->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

// Mean efficiency of greedy list scheduling of `population` bootstrap
// candidates of `simulations` simulations each on `workers`, as that many
// tasks each (split) or one task each.
double predicted_efficiency(const std::vector<std::vector<double>>& simulation_seconds, int workers,
                            std::size_t population, std::size_t simulations, bool split, double overhead) {
  ga::Rng rng(11);
  double sum = 0.0;
  const int draws = 200;
  const std::size_t measured = simulation_seconds.size();
  for (int d = 0; d < draws; ++d) {
    std::priority_queue<double, std::vector<double>, std::greater<>> free_at;
    for (int w = 0; w < workers; ++w) free_at.push(0.0);
    double work = 0.0, makespan = 0.0;
    auto run = [&](double t) {
      const double end = free_at.top() + t + overhead;
      free_at.pop();
      free_at.push(end);
      work += t;
      makespan = std::max(makespan, end);
    };
    for (std::size_t i = 0; i < population; ++i) {
      const auto& c = simulation_seconds[std::min(measured - 1, static_cast<std::size_t>(rng.uniform() * measured))];
      const std::size_t s = std::min(simulations, c.size());
      if (split)
        for (std::size_t j = 0; j < s; ++j) run(c[j]);
      else
        run(std::accumulate(c.begin(), c.begin() + static_cast<long>(s), 0.0));
    }
    sum += work / (workers * makespan);
  }
  return sum / draws;
}

// The smallest population (a multiple of 8, at most 64 per worker) whose predicted efficiency reaches `target`.
double population_for(const std::vector<std::vector<double>>& times, int workers, std::size_t simulations,
                      double target) {
  for (std::size_t pop = 8; pop <= 64 * static_cast<std::size_t>(workers); pop += 8)
    if (predicted_efficiency(times, workers, pop, simulations, true, overhead_seconds) >= target)
      return static_cast<double>(pop);
  return std::numeric_limits<double>::quiet_NaN();
}

void BM_PredictedEfficiency(benchmark::State& state) {
  const int workers = static_cast<int>(state.range(0));
  const auto& times = measured_seconds[state.range(1)];
  for (auto _ : state) benchmark::DoNotOptimize(workers);
  if (times.empty()) {
    state.SkipWithError("run BM_DefaultDesignGeneration first");
    return;
  }
  const std::size_t parts = times.front().size();
  state.counters["pop40_task_per_candidate"] = predicted_efficiency(times, workers, 40, parts, false, overhead_seconds);
  state.counters["pop40_task_per_simulation"] = predicted_efficiency(times, workers, 40, parts, true, overhead_seconds);
  state.counters["pop_for_0.9_1sim"] = population_for(times, workers, 1, 0.9);
  state.counters["pop_for_0.9_2sims"] = population_for(times, workers, 2, 0.9);
  state.counters["pop_for_0.9_" + std::to_string(parts) + "sims"] = population_for(times, workers, parts, 0.9);
}
BENCHMARK(BM_PredictedEfficiency)
    ->ArgsProduct({{16, 64, 256}, {0, 1}})
    ->ArgNames({"workers", "last"})
    ->Iterations(1);

}  // namespace
}  // namespace sptune

int main(int argc, char** argv) {
  int provided = 0, rank = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank);
  auto& s = sptune::setup();
  if (rank > 0) {
    sptune::ga::serve_mpi_tasks(s.served, MPI_COMM_WORLD, 1);
  } else {
    sptune::ga::MpiEvaluator farm(MPI_COMM_WORLD, 1, s.served);
    sptune::farm = &farm;
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    farm.shutdown();
  }
  PMPI_Finalize();
  return 0;
}
