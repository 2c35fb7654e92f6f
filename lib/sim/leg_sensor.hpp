#pragma once
// What the controller measures (SPEC section 4): in `ideal` mode the true
// pose and rate; in `legs` mode leg lengths (+ seeded noise, quantisation),
// forward kinematics warm-started from the previous estimate, and filtered
// differences for the rates. One per simulation. For a controller that does
// not read the pose (Controller::uses_measured_pose) no pose is estimated:
// pose and rate are NaN, the legs are measured exactly as otherwise.
#include <cstdint>
#include <string>

#include "lib/control/controller.hpp"
#include "lib/model/forward_kinematics.hpp"
#include "lib/model/random_stream.hpp"
#include "lib/sim/sim_options.hpp"

namespace sptune {

class LegSensor {
 public:
  LegSensor(const MeasurementSpec& spec, const Platform& geometry, double sample_period, std::uint64_t seed,
            bool estimate_pose = true);

  // Fills pose, rate, legs, leg_rates of `in` from the true state. Returns
  // false when forward kinematics fails; `error()` says why.
  bool measure(const Vec6& pose, const Vec6& rate, bool first_sample, ControllerInput& in);
  const std::string& error() const { return error_; }
  long fk_iterations() const { return fk_iterations_; }

 private:
  Vec6 differentiate(const Vec6& now, Vec6& previous, Vec6& filtered, bool first) const;

  MeasurementSpec spec_;
  const Platform& geometry_;
  double ts_;
  bool ideal_;
  bool estimate_pose_;
  RandomStream rng_;
  FkOptions fk_options_;
  LegKinematics k_;
  Vec6 estimate_ = Vec6::Zero();
  Vec6 prev_pose_ = Vec6::Zero(), pose_rate_ = Vec6::Zero();
  Vec6 prev_legs_ = Vec6::Zero(), leg_rate_ = Vec6::Zero();
  long fk_iterations_ = 0;
  std::string error_;
};

}  // namespace sptune
