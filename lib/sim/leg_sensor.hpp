#pragma once
// The simulated sensor: what the machine measures from the true state (in
// the leg modes the leg lengths + seeded noise and quantisation), turned by
// the StateEstimator into what the controller reads, exactly as the
// controller runtime does on the machine. One per simulation; it also keeps
// the estimate's error against the true pose.
#include <cstdint>
#include <string>

#include "lib/control/controller.hpp"
#include "lib/model/pose_error_stats.hpp"
#include "lib/model/random_stream.hpp"
#include "lib/sim/sim_metrics.hpp"
#include "lib/sim/sim_options.hpp"
#include "lib/sim/state_estimator.hpp"

namespace sptune {

class LegSensor {
 public:
  // Throws InputError when a network mode has no loaded network, or one
  // trained for another platform.
  LegSensor(const MeasurementSpec& spec, const Platform& geometry, double sample_period, std::uint64_t seed,
            bool estimate_pose = true);

  // Fills pose, rate, legs, leg_rates of `in` from the true state. Returns
  // false when forward kinematics fails; `error()` says why.
  bool measure(const Vec6& pose, const Vec6& rate, bool first_sample, ControllerInput& in);
  const std::string& error() const { return error_; }
  long fk_iterations() const { return estimator_.counts().newton_iterations; }
  // The estimate's record so far; nullopt when no pose is estimated from legs.
  std::optional<SensingMetrics> sensing_metrics() const;

 private:
  MeasurementSpec spec_;
  const Platform& geometry_;
  RandomStream rng_;
  StateEstimator estimator_;
  LegKinematics k_;
  PoseErrorStats errors_;  // of the estimate against the true pose
  std::string error_;
};

}  // namespace sptune
