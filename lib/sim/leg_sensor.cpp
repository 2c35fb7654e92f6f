#include "lib/sim/leg_sensor.hpp"

#include <cmath>
#include <limits>

#include "lib/config/input_error.hpp"

namespace sptune {

LegSensor::LegSensor(const MeasurementSpec& spec, const Platform& geometry, double sample_period,
                     std::uint64_t seed, bool estimate_pose)
    : spec_(spec),
      geometry_(geometry),
      ts_(sample_period),
      ideal_(spec.mode == MeasurementMode::ideal),
      estimate_pose_(estimate_pose),
      rng_(seed) {
  // A real estimator runs a few Newton steps per sample; leg noise makes a
  // 1e-12 residual unreachable, so the tolerance follows the sensor.
  fk_options_.max_iterations = 20;
  fk_options_.tolerance = std::max(1e-12, 1e-3 * std::max(spec.noise_std, spec.quantum));
  if (spec.uses_network()) {
    if (!spec.fk_network)
      throw InputError("measurement/network", "mode " + std::string(enum_name(spec.mode)) + " needs a loaded network");
    spec.fk_network->check_platform(geometry, spec.network.value_or("measurement/network"));
    method_ = spec.mode == MeasurementMode::legs_nn ? FkMethod::network : FkMethod::hybrid;
    net_ws_.emplace(spec.fk_network->mlp());
  }
  sensing_.method = std::string(to_string(method_));
}

std::optional<SensingMetrics> LegSensor::sensing_metrics() const {
  if (ideal_ || !estimate_pose_ || sensing_.estimates == 0) return std::nullopt;
  SensingMetrics m = sensing_;
  m.max_position_error = errors_.max_position;
  m.max_angle_error = errors_.max_angle;
  m.rms_position_error = errors_.rms_position();
  m.rms_angle_error = errors_.rms_angle();
  return m;
}

bool LegSensor::estimate_pose(const Vec6& q) {
  if (method_ != FkMethod::newton) {
    const NetworkFkResult r =
        network_forward_kinematics(geometry_, *spec_.fk_network, method_, q, fk_options_, k_, *net_ws_);
    sensing_.newton_iterations += r.fk.iterations;  // a failed hybrid's iterations count too
    if (r.ok()) {
      estimate_ = r.fk.pose;
      sensing_.max_newton_iterations = std::max(sensing_.max_newton_iterations, r.fk.iterations);
      return true;
    }
    ++sensing_.fallbacks;
    ++(r.leg_out_of_range >= 0 ? sensing_.fallback_out_of_range : sensing_.fallback_newton_failed);
  }
  const FkResult fk = solve_forward_kinematics(geometry_, q, estimate_, fk_options_, k_);
  sensing_.newton_iterations += fk.iterations;
  sensing_.max_newton_iterations = std::max(sensing_.max_newton_iterations, fk.iterations);
  if (!fk.ok()) {
    error_ = "forward kinematics failed (" + std::string(to_string(fk.status)) + ", residual " +
             std::to_string(fk.residual) + " m)";
    return false;
  }
  estimate_ = fk.pose;
  return true;
}

Vec6 LegSensor::differentiate(const Vec6& now, Vec6& previous, Vec6& filtered, bool first) const {
  if (first) {
    previous = now;
    filtered.setZero();  // the plant starts at rest
    return filtered;
  }
  const Vec6 raw = (now - previous) / ts_;
  previous = now;
  const double tau = spec_.derivative_filter;
  filtered = tau > 0.0 ? Vec6(filtered + (ts_ / (tau + ts_)) * (raw - filtered)) : raw;
  return filtered;
}

bool LegSensor::measure(const Vec6& pose, const Vec6& rate, bool first, ControllerInput& in) {
  compute_leg_kinematics(geometry_, pose, k_);
  if (!estimate_pose_) {
    // NaN, not the true pose: in `ideal` mode too, so a controller that
    // claims not to read the pose but does fails in every test.
    in.pose.setConstant(std::numeric_limits<double>::quiet_NaN());
    in.rate.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  if (ideal_) {
    if (estimate_pose_) {
      in.pose = pose;
      in.rate = rate;
    }
    in.legs = k_.lengths;
    in.leg_rates = k_.jacobian * rate;
    return true;
  }
  Vec6 q = k_.lengths;
  if (spec_.noise_std > 0.0)
    for (int i = 0; i < 6; ++i) q(i) += spec_.noise_std * rng_.normal();
  if (spec_.quantum > 0.0)
    for (int i = 0; i < 6; ++i) q(i) = spec_.quantum * std::round(q(i) / spec_.quantum);
  in.legs = q;
  in.leg_rates = differentiate(q, prev_legs_, leg_rate_, first);
  if (!estimate_pose_) return true;
  if (first) estimate_ = pose;  // Newton-Raphson is initialised at the known start pose
  if (!estimate_pose(q)) return false;
  ++sensing_.estimates;
  errors_.add(estimate_ - pose);
  in.pose = estimate_;
  in.rate = differentiate(estimate_, prev_pose_, pose_rate_, first);
  return true;
}

}  // namespace sptune
