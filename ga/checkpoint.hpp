#pragma once
// The state of a run after a completed generation, enough to continue it
// bit for bit: the population (decisions, objectives, constraints), the
// engine's RNG state, the counters and the history, plus what identifies the
// run (problem signature and settings) so a mismatched resume is refused.
//
// File format: JSON, {"format": "sptune-ga-checkpoint", "version": 1,
// "problem": {...}, "settings": {...}, "state": {...}}. Finite doubles are
// JSON numbers printed shortest-round-trip (exact when read back);
// non-finite ones are the strings "nan", "inf", "-inf". Written to
// "<path>.tmp" and renamed over <path>, so a crash never leaves half a file.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ga/checkpoint_error.hpp"
#include "ga/gene.hpp"
#include "ga/nsga2_summary.hpp"
#include "ga/population.hpp"
#include "ga/random.hpp"

namespace sptune::ga {

class Problem;
struct Nsga2Options;

inline constexpr int kCheckpointVersion = 1;

struct Checkpoint {
  // Identity of the run.
  std::string problem_name;
  std::vector<Gene> genes;
  std::size_t num_objectives = 0;
  std::size_t num_constraints = 0;
  std::size_t population_size = 0;
  double crossover_probability = 0.0;
  double eta_c = 0.0;
  double mutation_probability = 0.0;
  double eta_m = 0.0;
  std::uint64_t seed = 0;
  std::vector<double> reference_point;

  // State after `generation`.
  std::size_t generation = 0;
  std::size_t evaluations = 0;
  std::size_t non_finite_evaluations = 0;
  double wall_seconds = 0.0;
  double evaluation_seconds = 0.0;
  Rng rng;
  Population population;  // rank/crowding are not stored: they follow from it
  std::vector<GenerationRecord> history;
};

// Throws CheckpointError (a ConfigError) when the file cannot be written;
// the file at `path` is then what it was before.
void save_checkpoint(const std::string& path, const Checkpoint& checkpoint);
// Throws CheckpointError for a missing, unreadable, truncated, foreign or
// unsupported file, naming the JSON field at fault.
Checkpoint load_checkpoint(const std::string& path);
// The same for a checkpoint's text; `path` names it in the errors.
Checkpoint parse_checkpoint(std::string_view text, const std::string& path);
// Throws CheckpointError (on options.resume_from) naming the first field where
// the checkpoint and this problem/options differ (problem name, dimensions,
// genes, operator settings, seed, ...).
void check_checkpoint_matches(const Checkpoint& checkpoint, const Problem& problem, const Nsga2Options& options);

}  // namespace sptune::ga
