#include "lib/sim/state_estimator.hpp"

#include <cmath>
#include <limits>

#include "lib/config/input_error.hpp"

namespace sptune {

StateEstimator::StateEstimator(const MeasurementSpec& spec, const Platform& geometry, double sample_period,
                               bool estimate_pose)
    : spec_(spec),
      geometry_(geometry),
      ts_(sample_period),
      ideal_(spec.mode == MeasurementMode::ideal),
      estimate_pose_(estimate_pose) {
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
  counts_.method = std::string(to_string(method_));
}

void StateEstimator::from_pose(const Vec6& pose, const Vec6& rate, ControllerInput& in) {
  compute_leg_kinematics(geometry_, pose, k_);
  if (estimate_pose_) {
    in.pose = pose;
    in.rate = rate;
  } else {
    // NaN, not the pose: so a controller that claims not to read the pose
    // but does fails in every test.
    in.pose.setConstant(std::numeric_limits<double>::quiet_NaN());
    in.rate.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  in.legs = k_.lengths;
  in.leg_rates = k_.jacobian * rate;
}

bool StateEstimator::estimate(const Vec6& q) {
  if (method_ != FkMethod::newton) {
    const NetworkFkResult r =
        network_forward_kinematics(geometry_, *spec_.fk_network, method_, q, fk_options_, k_, *net_ws_);
    counts_.newton_iterations += r.fk.iterations;  // a failed hybrid's iterations count too
    if (r.ok()) {
      estimate_ = r.fk.pose;
      counts_.max_newton_iterations = std::max(counts_.max_newton_iterations, r.fk.iterations);
      return true;
    }
    ++counts_.fallbacks;
    ++(r.leg_out_of_range >= 0 ? counts_.fallback_out_of_range : counts_.fallback_newton_failed);
  }
  const FkResult fk = solve_forward_kinematics(geometry_, q, estimate_, fk_options_, k_);
  counts_.newton_iterations += fk.iterations;
  counts_.max_newton_iterations = std::max(counts_.max_newton_iterations, fk.iterations);
  if (!fk.ok()) {
    failure_ = fk;
    return false;
  }
  estimate_ = fk.pose;
  return true;
}

Vec6 StateEstimator::differentiate(const Vec6& now, Vec6& previous, Vec6& filtered, bool first) const {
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

bool StateEstimator::from_legs(const Vec6& q, bool first, const Vec6& start_pose, ControllerInput& in) {
  in.legs = q;
  in.leg_rates = differentiate(q, prev_legs_, leg_rate_, first);
  if (!estimate_pose_) {
    in.pose.setConstant(std::numeric_limits<double>::quiet_NaN());
    in.rate.setConstant(std::numeric_limits<double>::quiet_NaN());
    return true;
  }
  if (first) estimate_ = start_pose;
  if (!estimate(q)) return false;
  ++counts_.estimates;
  in.pose = estimate_;
  in.rate = differentiate(estimate_, prev_pose_, pose_rate_, first);
  return true;
}

}  // namespace sptune
