#include "lib/sim/leg_sensor.hpp"

#include <cmath>
#include <limits>

namespace sptune {

LegSensor::LegSensor(const MeasurementSpec& spec, const Platform& geometry, double sample_period,
                     std::uint64_t seed, bool estimate_pose)
    : spec_(spec),
      geometry_(geometry),
      ts_(sample_period),
      ideal_(spec.mode == "ideal"),
      estimate_pose_(estimate_pose),
      rng_(seed) {
  // A real estimator runs a few Newton steps per sample; leg noise makes a
  // 1e-12 residual unreachable, so the tolerance follows the sensor.
  fk_options_.max_iterations = 20;
  fk_options_.tolerance = std::max(1e-12, 1e-3 * std::max(spec.noise_std, spec.quantum));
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
  if (first) estimate_ = pose;  // the estimator is initialised at the known start pose
  const FkResult fk = solve_forward_kinematics(geometry_, q, estimate_, fk_options_, k_);
  fk_iterations_ += fk.iterations;
  if (!fk.ok()) {
    error_ = "forward kinematics failed (" + std::string(to_string(fk.status)) + ", residual " +
             std::to_string(fk.residual) + " m)";
    return false;
  }
  estimate_ = fk.pose;
  in.pose = fk.pose;
  in.rate = differentiate(fk.pose, prev_pose_, pose_rate_, first);
  return true;
}

}  // namespace sptune
