#include "optim/simulation_batch.hpp"

#include <omp.h>

#include <algorithm>
#include <exception>
#include <memory>

#include "lib/config/input_error.hpp"

namespace sptune {

std::vector<SimulationOutcome> run_simulations(const std::vector<SimulationJob>& jobs, int threads) {
  // Build every controller first: a bad parameter is bad input, reported
  // before any work starts and never from inside a worker.
  std::vector<std::unique_ptr<Controller>> controllers;
  controllers.reserve(jobs.size());
  for (const SimulationJob& j : jobs) {
    if (j.scenario == nullptr || j.case_index >= j.scenario->cases.size())
      throw InputError("simulation batch", "a job names no scenario case");
    controllers.push_back(make_controller(j.controller, j.scenario->nominal, JsonPath{"<study controller>", ""}));
  }
  std::vector<SimulationOutcome> out(jobs.size());
  std::exception_ptr error;
  const int n = static_cast<int>(jobs.size());
#pragma omp parallel num_threads(threads > 0 ? threads : omp_get_max_threads())
  {
    ClosedLoopSimulator sim;
#pragma omp for schedule(dynamic, 1)
    for (int i = 0; i < n; ++i) {
      try {
        const SimulationJob& j = jobs[static_cast<std::size_t>(i)];
        const PreparedCase& c = j.scenario->cases[j.case_index];
        SimulationSetup setup = c.setup(j.scenario->nominal);
        if (j.initial_pose) setup.initial_pose = *j.initial_pose;
        if (j.horizon > 0) setup.options.horizon = std::min(j.horizon, setup.options.horizon);
        if (j.intersample_points >= 0) setup.options.intersample_points = j.intersample_points;
        if (j.force_spectrum) setup.options.metrics.force_spectrum = true;
        SimulationOutcome& o = out[static_cast<std::size_t>(i)];
        if (j.trace) o.trace.emplace(*j.trace);
        o.summary = sim.run(setup, *controllers[static_cast<std::size_t>(i)], j.seed, o.trace ? &*o.trace : nullptr);
      } catch (...) {
#pragma omp critical(sptune_simulation_batch_error)
        if (!error) error = std::current_exception();
      }
    }
  }
  if (error) std::rethrow_exception(error);
  return out;
}

}  // namespace sptune
