#include "lib/sim/leg_sensor.hpp"

#include <cmath>

namespace sptune {

LegSensor::LegSensor(const MeasurementSpec& spec, const Platform& geometry, double sample_period,
                     std::uint64_t seed, bool estimate_pose)
    : spec_(spec), geometry_(geometry), rng_(seed), estimator_(spec, geometry, sample_period, estimate_pose) {}

std::optional<SensingMetrics> LegSensor::sensing_metrics() const {
  const SensingMetrics& counts = estimator_.counts();
  if (estimator_.ideal() || !estimator_.estimates_pose() || counts.estimates == 0) return std::nullopt;
  SensingMetrics m = counts;
  m.max_position_error = errors_.max_position;
  m.max_angle_error = errors_.max_angle;
  m.rms_position_error = errors_.rms_position();
  m.rms_angle_error = errors_.rms_angle();
  return m;
}

bool LegSensor::measure(const Vec6& pose, const Vec6& rate, bool first, ControllerInput& in) {
  if (estimator_.ideal()) {
    estimator_.from_pose(pose, rate, in);
    return true;
  }
  compute_leg_kinematics(geometry_, pose, k_);
  Vec6 q = k_.lengths;
  if (spec_.noise_std > 0.0)
    for (int i = 0; i < 6; ++i) q(i) += spec_.noise_std * rng_.normal();
  if (spec_.quantum > 0.0)
    for (int i = 0; i < 6; ++i) q(i) = spec_.quantum * std::round(q(i) / spec_.quantum);
  // Newton-Raphson is initialised at the known start pose.
  if (!estimator_.from_legs(q, first, pose, in)) {
    const FkResult& f = estimator_.last_failure();
    error_ = "forward kinematics failed (" + std::string(to_string(f.status)) + ", residual " +
             std::to_string(f.residual) + " m)";
    return false;
  }
  if (estimator_.estimates_pose()) errors_.add(in.pose - pose);
  return true;
}

}  // namespace sptune
