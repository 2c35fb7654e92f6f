#pragma once
// What the controller measures (docs/simulation.md): in `ideal` mode the true
// pose and rate; in the leg modes leg lengths (+ seeded noise, quantisation),
// forward kinematics, and filtered differences for the rates. Forward
// kinematics: `legs` Newton-Raphson warm-started from the previous estimate;
// `legs_nn` the trained network; `legs_hybrid` Newton-Raphson from the
// network's estimate. Where the network cannot serve (a leg outside its
// training range, or Newton-Raphson from its pose failing) the estimate
// falls back to the warm-started Newton-Raphson, and the reason is counted. One per simulation. For a controller that does
// not read the pose (Controller::uses_measured_pose) no pose is estimated:
// pose and rate are NaN, the legs are measured exactly as otherwise.
#include <cstdint>
#include <string>

#include "lib/control/controller.hpp"
#include "lib/model/forward_kinematics.hpp"
#include "lib/model/pose_error_stats.hpp"
#include "lib/model/random_stream.hpp"
#include "lib/nn/network_forward_kinematics.hpp"
#include "lib/sim/sim_metrics.hpp"
#include "lib/sim/sim_options.hpp"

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
  long fk_iterations() const { return sensing_.newton_iterations; }
  // The estimate's record so far; nullopt when no pose is estimated from legs.
  std::optional<SensingMetrics> sensing_metrics() const;

 private:
  Vec6 differentiate(const Vec6& now, Vec6& previous, Vec6& filtered, bool first) const;
  // Forward kinematics of the mode; false (error_ set) when no estimate.
  bool estimate_pose(const Vec6& legs);

  MeasurementSpec spec_;
  const Platform& geometry_;
  double ts_;
  bool ideal_;
  bool estimate_pose_;
  RandomStream rng_;
  FkOptions fk_options_;
  LegKinematics k_;
  FkMethod method_ = FkMethod::newton;
  std::optional<MlpWorkspace> net_ws_;
  Vec6 estimate_ = Vec6::Zero();
  Vec6 prev_pose_ = Vec6::Zero(), pose_rate_ = Vec6::Zero();
  Vec6 prev_legs_ = Vec6::Zero(), leg_rate_ = Vec6::Zero();
  SensingMetrics sensing_;
  PoseErrorStats errors_;  // of the estimate against the true pose
  std::string error_;
};

}  // namespace sptune
