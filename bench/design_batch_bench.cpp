// One evaluation batch of the default design problem (the embedded "design"
// scenario: 13 design samples per candidate), 40 candidates on the log
// diagonal of the search box, on sptune's OpenMP evaluator with 2 threads:
// the C++ side of bench/python/evaluate_overhead.py, which times the same
// batch through the Python module. "Short" cuts the horizon to 20 ms, so
// that a fixed per-call cost would show.
#include <benchmark/benchmark.h>

#include <cmath>

#include "ga/openmp_evaluator.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/scenario/case_selection.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/design_problem.hpp"

namespace {

using namespace sptune;

// x_j = lower^(1 - t) * upper^t, t = (i + 1/2) / n: what the Python side evaluates too.
ga::EvaluationBatch diagonal_batch(const DesignProblem& problem, std::size_t n) {
  ga::EvaluationBatch batch;
  const auto genes = problem.genes();
  batch.dimension = genes.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double t = (static_cast<double>(i) + 0.5) / static_cast<double>(n);
    for (const ga::Gene& g : genes) batch.decisions.push_back(std::exp((1 - t) * std::log(g.lower) + t * std::log(g.upper)));
  }
  batch.seeds.assign(n, 1);
  return batch;
}

void default_design_batch(benchmark::State& state, double horizon) {
  ScenarioSpec spec = embedded_scenario("design");
  const std::string source = embedded_scenario_source("design");
  if (horizon > 0) spec.simulation.horizon = horizon;
  const DesignSpec design = load_from_json<DesignSpec>(*spec.design, JsonPath{source, "/design"});
  const auto cases = case_indices(spec, design.cases, JsonPath{source, "/design/cases"}, "no case");
  const PreparedScenario prepared = prepare_scenario(spec, source);
  const DesignProblem problem(design, prepared, cases, 1, spec.name,
                              draw_design_samples(spec, source, design, cases, 1), source);
  const ga::EvaluationBatch batch = diagonal_batch(problem, 40);
  ga::EvaluationResults results;
  ga::OpenMpEvaluator evaluator(2);
  for (auto _ : state) {
    results.resize(batch.size(), problem.num_objectives(), problem.num_constraints());
    evaluator.evaluate(problem, batch, results);
    benchmark::DoNotOptimize(results.objectives.data());
  }
  state.counters["first_objective_of_row_0"] = results.objectives.front();  // the Python side checks it is the same
}

void BM_DefaultDesignBatch40(benchmark::State& s) { default_design_batch(s, 0.0); }
void BM_DefaultDesignBatch40Short(benchmark::State& s) { default_design_batch(s, 0.02); }

BENCHMARK(BM_DefaultDesignBatch40)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(5);
BENCHMARK(BM_DefaultDesignBatch40Short)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(20)->Repetitions(5);

}  // namespace

BENCHMARK_MAIN();
