// `sptune ga-bench --problem zdt1 --pop 100 --generations 250 --seed 7
// [--threads N]`: one NSGA-II run on a test problem with an analytic front;
// prints one JSON line with the final hypervolume (at the problem's reference
// point) and the time split between the engine and the evaluations.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "ga/config_error.hpp"
#include "ga/hypervolume.hpp"
#include "ga/nsga2.hpp"
#include "ga/openmp_evaluator.hpp"
#include "ga/problems/registry.hpp"
#include "lib/config/input_error.hpp"

namespace sptune::cli {
namespace {

struct GaBenchRequest {
  std::string problem = "zdt1";
  std::size_t population = 100;
  std::size_t generations = 250;
  std::uint64_t seed = 1;
  // The test functions take microseconds, far less than waking a thread team.
  int threads = 1;
};

void run_ga_bench(const GaBenchRequest& req) {
  try {
    const auto problem = ga::make_test_problem(req.problem);
    ga::Nsga2Options options;
    options.population = req.population;
    options.termination.max_generations = req.generations;
    options.seed = req.seed;
    ga::OpenMpEvaluator evaluator(req.threads);
    const auto result = ga::run_nsga2(*problem, evaluator, options);
    const auto reference = problem->reference_point();
    nlohmann::json out;
    out["problem"] = req.problem;
    out["seed"] = req.seed;
    out["population"] = req.population;
    out["generations"] = result.summary.generations;
    out["evaluations"] = result.summary.evaluations;
    out["threads"] = evaluator.threads();
    out["reference_point"] = reference;
    out["hypervolume"] = ga::hypervolume(result.population.front_objectives(), reference);
    out["front_size"] = result.population.front().size();
    out["non_finite_evaluations"] = result.summary.non_finite_evaluations;
    out["engine_seconds"] = result.summary.engine_seconds;
    out["wall_seconds"] = result.summary.wall_seconds;
    std::cout << out.dump() << '\n';
  } catch (const ga::ConfigError& e) {
    throw InputError("ga-bench", e.what());  // bad input: exit status 2
  }
}

}  // namespace

void add_ga_bench_command(CLI::App& app, GlobalOptions&) {
  auto* cmd = app.add_subcommand("ga-bench", "run NSGA-II on a test problem (ZDT, DTLZ2, ...), print one JSON line");
  auto req = std::make_shared<GaBenchRequest>();
  cmd->add_option("--problem", req->problem, "test problem")
      ->check(CLI::IsMember(ga::test_problem_names()))
      ->capture_default_str();
  cmd->add_option("--pop", req->population, "population size (even, >= 4)")
      ->check(CLI::Range(std::size_t{4}, std::size_t{1000000}))
      ->capture_default_str();
  cmd->add_option("--generations", req->generations, "generations after the initial population")
      ->check(CLI::Range(std::size_t{1}, std::size_t{10000000}))
      ->capture_default_str();
  cmd->add_option("--seed", req->seed, "random seed")->capture_default_str();
  cmd->add_option("--threads", req->threads,
                  "OpenMP threads for the evaluations (0: the OpenMP default; test problems are too cheap to gain)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  cmd->callback([req] { run_ga_bench(*req); });
}

}  // namespace sptune::cli
