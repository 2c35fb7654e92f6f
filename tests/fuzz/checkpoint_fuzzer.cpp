// A design checkpoint as `design --resume` reads it: the file, the comparison
// with the run it would continue, and the resumed run itself. The run is a
// 30-gene ZDT1 whose settings are taken from the checkpoint, so a fuzzed file
// that names ZDT1 reaches the engine's resume (a design's check and resume
// are the same code with a platform problem).
#include <unistd.h>

#include <fstream>

#include "ga/checkpoint.hpp"
#include "ga/nsga2.hpp"
#include "ga/nsga2_options.hpp"
#include "ga/problems/registry.hpp"
#include "ga/serial_evaluator.hpp"
#include "tests/fuzz/only_input_errors.hpp"

using namespace sptune;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto problem = ga::make_test_problem("zdt1");
  static const std::string path = "/tmp/sptune-fuzz-checkpoint-" + std::to_string(::getpid()) + ".json";
  const std::string_view text = fuzz::as_text(data, size);
  ga::Checkpoint c;
  try {
    c = ga::parse_checkpoint(text, path);
  } catch (const ga::CheckpointError&) {
    return 0;  // the answer for a bad checkpoint (exit status 2 in the CLI)
  }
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
    o.validate(*problem);
  } catch (const ga::ConfigError&) {
    return 0;  // settings no design section passes; its run would refuse the checkpoint as another run's
  }
  try {
    ga::check_checkpoint_matches(c, *problem, o);
  } catch (const ga::CheckpointError&) {
    return 0;
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(text.data(), static_cast<std::streamsize>(text.size()));
  ga::SerialEvaluator evaluator;
  try {
    (void)ga::run_nsga2(*problem, evaluator, o);
  } catch (const ga::CheckpointError&) {
  }
  return 0;
}
