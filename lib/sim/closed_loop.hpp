#pragma once
// The sampled-data closed loop (docs/simulation.md): every Ts the controller
// sees a measurement and commands leg forces; backlash and saturation act on
// the command, a seeded disturbance is drawn for the period, and the plant is
// integrated to the next sample with the input held (restarting the
// integrator there, since the input jumps). Metrics are accumulated on the
// fly; a simulation that diverges stops early and says why.
//
// One ClosedLoopSimulator per worker thread, reused across simulations (it
// owns the integrator). The setup's models and trajectory are immutable and
// shared; controllers are per simulation.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "lib/control/controller.hpp"
#include "lib/model/actuator_spec.hpp"
#include "lib/model/platform.hpp"
#include "lib/sim/control_log.hpp"
#include "lib/sim/plant_integrator.hpp"
#include "lib/sim/sim_metrics.hpp"
#include "lib/sim/sim_options.hpp"
#include "lib/sim/trace_recorder.hpp"
#include "lib/sim/trajectory.hpp"

namespace sptune {

struct SimulationSetup {
  const Platform* plant = nullptr;     // the case's true model (payload, ...)
  const Platform* geometry = nullptr;  // nominal: sensor FK and reference IK
  const Trajectory* trajectory = nullptr;
  FrictionSpec friction;
  double disturbance_max = 0.0;  // N per leg, uniform, held per period
  double backlash_width = 0.0;   // N
  std::optional<double> force_limit;
  SimOptions options;
  std::optional<Vec6> initial_pose;  // default: the trajectory's pose at t = 0 (at rest)
};

enum class SimStatus {
  completed,
  diverged,            // non-finite state
  integrator_failure,  // CVODE error / plant model failure
  left_safety_box,
  singular_jacobian,
  fk_failure,
  controller_failure,
};
std::string_view to_string(SimStatus s);

struct SimSummary {
  SimStatus status = SimStatus::completed;
  std::string reason;      // empty when completed
  double stop_time = 0.0;  // time reached
  long samples = 0;
  long rhs_evaluations = 0;
  IntegratorStats integrator;  // where the integration work went
  double wall_seconds = 0.0;
  SimMetrics metrics;
  bool ok() const { return status == SimStatus::completed; }
};

class ClosedLoopSimulator {
 public:
  ClosedLoopSimulator();
  ~ClosedLoopSimulator();

  // Throws InputError for an invalid setup (missing models, bad options).
  // `trace` keeps samples for plots, `control_log` every controller input
  // and output (for replay against the controller runtime).
  SimSummary run(const SimulationSetup& setup, Controller& controller, std::uint64_t seed,
                 TraceRecorder* trace = nullptr, ControlLog* control_log = nullptr);

  // Integrate every following run with `spec` instead of the setup's own
  // (the fixed-step certificate re-simulates designs with tight CVODE);
  // nullopt goes back to the setup's.
  void override_integrator(std::optional<IntegratorSpec> spec) { override_ = std::move(spec); }

 private:
  // dense_output: the run reads the state inside an interval.
  PlantIntegrator& integrator_for(const IntegratorSpec& spec, bool dense_output);
  std::unique_ptr<PlantIntegrator> integrator_;
  IntegratorSpec integrator_spec_;
  bool integrator_dense_ = false;
  std::optional<IntegratorSpec> override_;
};

}  // namespace sptune
