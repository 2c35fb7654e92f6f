#include "lib/sim/closed_loop.hpp"

#include <array>
#include <cmath>

#include "lib/config/input_error.hpp"
#include "lib/control/joint_reference.hpp"
#include "lib/model/backlash.hpp"
#include "lib/model/disturbance.hpp"
#include "lib/model/saturation.hpp"
#include "lib/sim/arkode_erk_integrator.hpp"
#include "lib/sim/cvode_integrator.hpp"
#include "lib/sim/leg_sensor.hpp"
#include "lib/sim/metrics_accumulator.hpp"
#include "lib/sim/plant_ode.hpp"
#include "lib/sim/rk4_integrator.hpp"

namespace sptune {

std::string_view to_string(SimStatus s) {
  switch (s) {
    case SimStatus::completed: return "completed";
    case SimStatus::diverged: return "diverged";
    case SimStatus::integrator_failure: return "integrator_failure";
    case SimStatus::left_safety_box: return "left_safety_box";
    case SimStatus::singular_jacobian: return "singular_jacobian";
    case SimStatus::fk_failure: return "fk_failure";
    case SimStatus::controller_failure: return "controller_failure";
  }
  return "unknown";
}

ClosedLoopSimulator::ClosedLoopSimulator() = default;
ClosedLoopSimulator::~ClosedLoopSimulator() = default;

PlantIntegrator& ClosedLoopSimulator::integrator_for(const IntegratorSpec& spec, bool dense_output) {
  if (!integrator_ || !(spec == integrator_spec_) || dense_output != integrator_dense_) {
    if (spec.method == IntegratorMethod::rk4) {
      integrator_ = std::make_unique<Rk4Integrator>(spec.rk4_max_step);
    } else if (spec.is_cvode()) {
      CvodeOptions o;
      o.method = spec.method == IntegratorMethod::cvode_bdf ? CvodeMethod::bdf : CvodeMethod::adams;
      o.rtol = spec.rtol;
      o.atol_per_state = spec.atol_per_state();
      o.first_step = spec.first_step == "estimate" ? CvodeFirstStep::estimate : CvodeFirstStep::learnt;
      integrator_ = std::make_unique<CvodeIntegrator>(12, o);
    } else if (spec.method == IntegratorMethod::arkode_erk) {
      ArkodeErkOptions o;
      o.table = spec.erk_table == "bogacki_shampine" ? ErkTable::bogacki_shampine : ErkTable::dormand_prince;
      o.rtol = spec.rtol;
      o.atol_per_state = spec.atol_per_state();
      o.dense_output = dense_output;
      integrator_ = std::make_unique<ArkodeErkIntegrator>(12, o);
    } else {
      throw InputError("simulation.integrator.method",
                       "\"" + std::string(enum_name(spec.method)) +
                           "\" must be resolved to an integrator before a simulation runs "
                       "(the sptune commands choose one for \"auto\")");
    }
    integrator_spec_ = spec;
    integrator_dense_ = dense_output;
  }
  return *integrator_;
}

namespace {

bool inside_box(const Platform& p, double margin, const Vec6& x) {
  const Vec6 span = p.workspace().upper - p.workspace().lower;
  return (x.array() >= (p.workspace().lower - margin * span).array()).all() &&
         (x.array() <= (p.workspace().upper + margin * span).array()).all();
}

}  // namespace

SimSummary ClosedLoopSimulator::run(const SimulationSetup& setup, Controller& controller, std::uint64_t seed,
                                    TraceRecorder* trace, ControlLog* control_log) {
  if (!setup.plant || !setup.geometry || !setup.trajectory)
    throw InputError("simulation setup", "plant, geometry and trajectory are required");
  const SimOptions& opt = setup.options;
  opt.validate();
  const auto wall_start = std::chrono::steady_clock::now();
  const double ts = opt.sample_period;
  const long n_samples = std::lround(opt.horizon / ts);

  // Independent streams for the disturbance, the sensor noise and the controller.
  std::uint64_t s = seed;
  DisturbanceSequence disturbance(setup.disturbance_max, RandomStream::splitmix64(s));
  LegSensor sensor(opt.measurement, *setup.geometry, ts, RandomStream::splitmix64(s), controller.uses_measured_pose());
  const std::uint64_t controller_seed = RandomStream::splitmix64(s);
  Backlash backlash(setup.backlash_width);
  MetricsAccumulator metrics(opt.metrics);
  metrics.reset(setup.geometry->home_pose(), ts);
  metrics.reserve(static_cast<std::size_t>(n_samples));
  if (trace) trace->reset(static_cast<std::size_t>(n_samples));
  if (control_log) control_log->reset(controller_seed, static_cast<std::size_t>(n_samples));
  PlantOde plant(*setup.plant, setup.friction);
  PlantIntegrator& integrator = integrator_for(override_ ? *override_ : opt.integrator, opt.intersample_points > 0);
  integrator.begin_run();
  const IntegratorStats stats_before = integrator.stats();

  Eigen::Matrix<double, 12, 1> y = Eigen::Matrix<double, 12, 1>::Zero();
  y.head<6>() = setup.initial_pose.value_or(setup.trajectory->at(0.0).pose);

  SimSummary out;
  LegKinematics ref_kin;
  ControllerInput in;
  ControllerOutput cmd;
  in.ts = ts;
  in.seed = controller_seed;
  const bool joint_ref = controller.uses_joint_reference();
  const bool estimated_pose = opt.measurement.mode != MeasurementMode::ideal && controller.uses_measured_pose();
  // Commands in flight: slot k mod (d+1) holds the command computed at k, and
  // slot (k+1) mod (d+1) the one computed at k-d. Before d samples have passed
  // the first command acts (the loop starts as if it had been holding it).
  const int delay = opt.computation_delay;
  std::array<Vec6, kMaxComputationDelay + 1> in_flight;
  // The input of the interval being integrated: where the next one is the
  // same, the integrator goes on without a restart.
  Vec6 held_force = Vec6::Zero(), held_disturbance = Vec6::Zero();
  auto stop = [&](SimStatus status, std::string reason, double t) {
    out.status = status;
    out.reason = std::move(reason);
    out.stop_time = t;
  };

  const std::optional<StrokeSpec>& stroke = setup.geometry->legs().stroke;
  long k = 0;
  for (; k < n_samples; ++k) {
    const double t = k * ts;
    const Vec6 pose = y.head<6>(), rate = y.tail<6>();
    if (!y.allFinite()) {
      stop(SimStatus::diverged, "plant state became non-finite", t);
      break;
    }
    if (!inside_box(*setup.geometry, opt.safety_margin, pose)) {
      stop(SimStatus::left_safety_box, "pose left the safety box (workspace widened by " +
                                           std::to_string(opt.safety_margin) + " of its span)", t);
      break;
    }
    // A leg at its end stop: the actuator cannot follow, the run ends there.
    if (stroke) {
      const Vec6 q = leg_lengths(*setup.geometry, pose);
      if (const int leg = stroke->first_outside(q); leg >= 0) {
        stop(SimStatus::left_safety_box, "a leg left its stroke: " + stroke->describe_outside(leg, q(leg)), t);
        break;
      }
    }
    in.t = t;
    in.ref = setup.trajectory->at(t);
    if (joint_ref) set_joint_reference(*setup.geometry, in.ref, ref_kin, in);
    if (!sensor.measure(pose, rate, k == 0, in)) {
      stop(SimStatus::fk_failure, sensor.error(), t);
      break;
    }
    if (k == 0) controller.reset(in);
    const ControlStatus cs = controller.compute(in, cmd);
    if (cs != ControlStatus::ok) {
      stop(cs == ControlStatus::singular_jacobian ? SimStatus::singular_jacobian : SimStatus::controller_failure,
           "controller: " + std::string(to_string(cs)), t);
      break;
    }
    if (control_log) control_log->add(in, pose, rate, cmd.forces);
    const std::size_t slots = static_cast<std::size_t>(delay) + 1;
    if (k == 0) in_flight.fill(cmd.forces);
    in_flight[static_cast<std::size_t>(k) % slots] = cmd.forces;
    const Vec6& acting = in_flight[static_cast<std::size_t>(k + 1) % slots];
    const Vec6 applied = saturate(backlash.apply(acting), setup.force_limit);
    const Vec6 dist = setup.disturbance_max > 0.0 ? disturbance.next() : Vec6::Zero();
    metrics.add_sample(t, in.ref, pose, applied, cmd.has_sliding ? &cmd.sliding : nullptr);
    if (trace) {
      trace->add_sample(t, in.ref, pose, applied, cmd.has_sliding ? &cmd.sliding : nullptr);
      if (estimated_pose) trace->add_estimate(in.pose);
    }

    const double t_next = (k + 1) * ts;
    if (k > 0 && applied == held_force && dist == held_disturbance) {
      integrator.extend(t_next);
    } else {
      plant.hold(applied, dist);
      integrator.reset(plant, t, y.data(), t_next);
      held_force = applied;
      held_disturbance = dist;
    }
    bool ok = true;
    for (int j = 1; j <= opt.intersample_points && ok; ++j) {
      const double tj = t + ts * j / (opt.intersample_points + 1);
      ok = integrator.advance(tj, y.data());
      if (ok) metrics.add_intersample(tj, setup.trajectory->at(tj).pose, y.head<6>());
    }
    if (ok) ok = integrator.advance(t_next, y.data());
    if (!ok) {
      const DynamicsStatus ds = plant.last_status();
      stop(ds == DynamicsStatus::ok ? SimStatus::integrator_failure : SimStatus::diverged,
           integrator.last_error() + (ds == DynamicsStatus::ok ? "" : " (plant: " + std::string(to_string(ds)) + ")"),
           t);
      break;
    }
  }
  out.samples = k;
  if (out.status == SimStatus::completed) out.stop_time = n_samples * ts;
  out.integrator = integrator.stats() - stats_before;
  out.rhs_evaluations = out.integrator.rhs_evals;
  out.metrics = metrics.result();
  out.metrics.sensing = sensor.sensing_metrics();
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace sptune
