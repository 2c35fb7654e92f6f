#pragma once
// Independent closed-loop simulations run in parallel (OpenMP, one simulator
// per worker), results stored by job index so they do not depend on the
// thread count. Each job's seed is fixed by the caller before dispatch.
#include <cstdint>
#include <optional>
#include <vector>

#include "lib/scenario/prepared_scenario.hpp"

namespace sptune {

struct SimulationJob {
  const PreparedScenario* scenario = nullptr;
  std::size_t case_index = 0;
  ControllerSpec controller;
  std::uint64_t seed = 1;
  std::optional<Vec6> initial_pose;  // default: the trajectory's start, at rest
  std::optional<TraceOptions> trace;  // record a trace with these options
  double horizon = 0.0;               // > 0: stop there instead of the case's horizon (quick runs)
  int intersample_points = -1;        // >= 0: instead of the case's (the *_fine error maxima)
  bool force_spectrum = false;        // also the leg forces' dominant frequency
};

struct SimulationOutcome {
  SimSummary summary;
  std::optional<TraceRecorder> trace;
};

// Throws InputError when a controller cannot be built (before any simulation).
std::vector<SimulationOutcome> run_simulations(const std::vector<SimulationJob>& jobs, int threads);

}  // namespace sptune
