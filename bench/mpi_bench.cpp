// The MPI task farm's cost (run under mpirun: `mpirun -n 2 build/release/bench/mpi_bench`;
// add --oversubscribe and -n 3 to measure two workers on this 2-core machine).
//   - BM_EmptyTaskRoundTrip: µs per task round trip (rank 0 -> worker -> rank 0)
//     for a batch of 20 000 tasks that compute nothing, one task per message.
//   - BM_DefaultDesignGeneration: one generation (population 40) of the
//     default design on the farm, one thread per worker; its efficiency is
//     t_serial / (workers x wall), t_serial the same 40 candidates on one
//     thread of rank 0 (three interleaved rounds, medians: this machine is a
//     VM whose speed drifts by tens of percent).
//   - BM_PredictedEfficiency: the model below at 16, 64 and 256 workers.
// The model: a generation is a barrier, so its wall time is the makespan of
// greedy list scheduling (each free worker takes the next candidate) of P
// candidates whose times are drawn (bootstrap) from the measured per-candidate
// times, each task costing the measured round-trip overhead on top;
// efficiency = sum of task times / (W x makespan), averaged over 200 draws.
// Rank 0's engine time per generation (milliseconds) is left out.
#include <benchmark/benchmark.h>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <numeric>
#include <queue>

#include "ga/mpi_evaluator.hpp"
#include "ga/openmp_evaluator.hpp"
#include "ga/random.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/design_problem.hpp"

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
  ScenarioSpec spec = embedded_scenario("examples/robust_task_ismc");  // two fixed cases
  PreparedScenario prepared = prepare_scenario(spec, "bench");
  DesignSpec design = load_from_json<DesignSpec>(*spec.design, JsonPath{"bench", "/design"});
  DesignProblem problem{design, prepared, {0, 1}, 1, spec.name};
  EmptyProblem empty;
  std::vector<const ga::Problem*> served{&empty, &problem};
};

Setup& setup() {
  static Setup s;
  return s;
}
ga::MpiEvaluator* farm = nullptr;
double overhead_seconds = 0.0;
std::vector<double> task_seconds;  // per candidate, one thread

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
  const std::size_t n = 40;
  const auto batch = batch_of(p, n, 7);
  ga::EvaluationResults r;
  // Three rounds of (the 40 candidates one by one on rank 0, then on the farm),
  // interleaved so that both see the same machine; medians of the rounds.
  std::vector<double> serial_rounds, farm_rounds;
  std::vector<std::vector<double>> per_task(n);
  for (auto _ : state) {
    for (int round = 0; round < 3; ++round) {
      ga::OpenMpEvaluator one(1);
      double serial = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        ga::EvaluationBatch b;
        b.dimension = batch.dimension;
        b.decisions.assign(batch.x(i).begin(), batch.x(i).end());
        b.seeds = {batch.seeds[i]};
        ga::EvaluationResults ri;
        ri.resize(1, p.num_objectives(), p.num_constraints());
        const auto t0 = std::chrono::steady_clock::now();
        one.evaluate(p, b, ri);
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        per_task[i].push_back(t);
        serial += t;
      }
      serial_rounds.push_back(serial);
      r.resize(n, p.num_objectives(), p.num_constraints());
      const auto t0 = std::chrono::steady_clock::now();
      farm->evaluate(p, batch, r);
      farm_rounds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(serial_rounds.begin(), serial_rounds.end());
    std::sort(farm_rounds.begin(), farm_rounds.end());
    state.SetIterationTime(farm_rounds[1]);
  }
  task_seconds.clear();
  for (auto& t : per_task) {
    std::sort(t.begin(), t.end());
    task_seconds.push_back(t[t.size() / 2]);
  }
  const double serial = serial_rounds[1], wall = farm_rounds[1];
  const double mean = std::accumulate(task_seconds.begin(), task_seconds.end(), 0.0) / static_cast<double>(n);
  double var = 0.0;
  for (double t : task_seconds) var += (t - mean) * (t - mean);
  const int workers = std::max(1, farm->workers());
  state.counters["workers"] = farm->workers();
  state.counters["serial_s"] = serial;
  state.counters["farm_s"] = wall;
  state.counters["efficiency"] = serial / (workers * wall);
  state.counters["task_ms_mean"] = mean * 1e3;
  state.counters["task_ms_min"] = *std::min_element(task_seconds.begin(), task_seconds.end()) * 1e3;
  state.counters["task_ms_max"] = *std::max_element(task_seconds.begin(), task_seconds.end()) * 1e3;
  state.counters["task_cv"] = std::sqrt(var / static_cast<double>(n)) / mean;
  if (overhead_seconds > 0.0) state.counters["overhead_percent"] = 100.0 * overhead_seconds / mean;
}
BENCHMARK(BM_DefaultDesignGeneration)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

// Mean efficiency of greedy list scheduling of `population` bootstrap tasks on `workers`.
double predicted_efficiency(int workers, std::size_t population, double overhead) {
  ga::Rng rng(11);
  double sum = 0.0;
  const int draws = 200;
  for (int d = 0; d < draws; ++d) {
    std::priority_queue<double, std::vector<double>, std::greater<>> free_at;
    for (int w = 0; w < workers; ++w) free_at.push(0.0);
    double work = 0.0, makespan = 0.0;
    for (std::size_t i = 0; i < population; ++i) {
      const double t = task_seconds[std::min(task_seconds.size() - 1,
                                             static_cast<std::size_t>(rng.uniform() * task_seconds.size()))];
      const double start = free_at.top();
      free_at.pop();
      const double end = start + t + overhead;
      free_at.push(end);
      work += t;
      makespan = std::max(makespan, end);
    }
    sum += work / (workers * makespan);
  }
  return sum / draws;
}

void BM_PredictedEfficiency(benchmark::State& state) {
  const int workers = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(workers);
  if (task_seconds.empty()) {
    state.SkipWithError("run BM_DefaultDesignGeneration first");
    return;
  }
  state.counters["default_population_40"] = predicted_efficiency(workers, 40, overhead_seconds);
  state.counters["population_4W"] = predicted_efficiency(workers, 4 * static_cast<std::size_t>(workers), overhead_seconds);
  state.counters["population_16W"] = predicted_efficiency(workers, 16 * static_cast<std::size_t>(workers), overhead_seconds);
}
BENCHMARK(BM_PredictedEfficiency)->Arg(16)->Arg(64)->Arg(256)->ArgName("workers")->Iterations(1);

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
