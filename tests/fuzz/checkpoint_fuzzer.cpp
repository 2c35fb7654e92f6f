// A design checkpoint as `design --resume` reads it: the file, the comparison
// with the run it would continue, and the resumed run itself, one more
// generation. The runs are the design problems of the example scenarios
// (scenarios/examples/*.json with a design section: every committed design's
// problem among them) on 20 ms of their trajectories, so that a resumed
// generation costs milliseconds, and a 30-gene ZDT1; the checkpoint's problem
// name chooses the run and its settings are taken from the checkpoint.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <vector>

#include "ga/checkpoint.hpp"
#include "ga/nsga2.hpp"
#include "ga/nsga2_options.hpp"
#include "ga/problems/registry.hpp"
#include "ga/serial_evaluator.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/scenario/case_selection.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/design_problem.hpp"
#include "optim/design_samples.hpp"
#include "tests/fuzz/only_input_errors.hpp"

using namespace sptune;

namespace {

// One resumable run per problem name; the prepared scenarios outlive their problems.
struct Runs {
  std::vector<std::unique_ptr<PreparedScenario>> prepared;
  std::map<std::string, std::unique_ptr<ga::Problem>> by_name;

  Runs() {
    by_name.emplace("zdt1", ga::make_test_problem("zdt1"));
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(SPTUNE_EXAMPLE_SCENARIOS))
      if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      const std::string path = file.string();
      ScenarioSpec spec = load_scenario_file(path);
      if (!spec.design) continue;
      spec.simulation.horizon = 0.02;
      for (CaseSpec& c : spec.cases) c.horizon.reset();
      const DesignSpec design = load_from_json<DesignSpec>(*spec.design, JsonPath{path, "/design"});
      const auto cases = case_indices(spec, design.cases, JsonPath{path, "/design/cases"}, "no cases");
      prepared.push_back(std::make_unique<PreparedScenario>(prepare_scenario(spec, path)));
      by_name.emplace(spec.name, std::make_unique<DesignProblem>(design, *prepared.back(), cases, 1, spec.name,
                                                                 draw_design_samples(spec, path, design, cases, 1), path));
    }
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Runs runs;
  static const std::string path = "/tmp/sptune-fuzz-checkpoint-" + std::to_string(::getpid()) + ".json";
  const std::string_view text = fuzz::as_text(data, size);
  ga::Checkpoint c;
  try {
    c = ga::parse_checkpoint(text, path);
  } catch (const ga::CheckpointError&) {
    return 0;  // the answer for a bad checkpoint (exit status 2 in the CLI)
  }
  const auto run = runs.by_name.find(c.problem_name);
  if (run == runs.by_name.end()) return 0;  // no such design: `design --resume` would name the mismatch
  const ga::Problem& problem = *run->second;
  ga::Nsga2Options o;
  o.population = c.population_size;
  o.crossover_probability = c.crossover_probability;
  o.eta_c = c.eta_c;
  o.mutation_probability = c.mutation_probability;
  o.eta_m = c.eta_m;
  o.seed = c.seed;
  o.reference_point = c.reference_point;
  o.termination.max_generations = c.generation < 1000 ? c.generation + 1 : 0;
  o.resume_from = path;
  try {
    o.validate(problem);
  } catch (const ga::ConfigError&) {
    return 0;  // settings no design section passes; its run would refuse the checkpoint as another run's
  }
  try {
    ga::check_checkpoint_matches(c, problem, o);
  } catch (const ga::CheckpointError&) {
    return 0;
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(text.data(), static_cast<std::streamsize>(text.size()));
  ga::SerialEvaluator evaluator;
  return fuzz::only_input_errors([&] {
    try {
      (void)ga::run_nsga2(problem, evaluator, o);
    } catch (const ga::CheckpointError&) {
    }
  });
}
