#pragma once
// What a digital controller reads, computed from what the machine measures
// (docs/simulation.md): in `ideal` mode the pose and rate, with the legs by
// inverse kinematics; in the leg modes the leg lengths, their filtered
// differences for the rates, and the pose by forward kinematics (`legs`
// Newton-Raphson warm-started from the previous estimate, `legs_nn` the
// trained network, `legs_hybrid` Newton-Raphson from the network's estimate;
// where the network cannot serve, the warm-started Newton-Raphson, and the
// reason is counted), its rate by the same filtered differences.
//
// The simulator's sensor (LegSensor) and the controller runtime both run
// this, so a machine estimates its pose exactly as the design simulated it.
// Nothing here allocates after construction. For a controller that does not
// read the pose (Controller::uses_measured_pose) no pose is estimated: pose
// and rate are NaN.
#include <optional>

#include "lib/control/controller.hpp"
#include "lib/model/forward_kinematics.hpp"
#include "lib/nn/network_forward_kinematics.hpp"
#include "lib/sim/sim_metrics.hpp"
#include "lib/sim/sim_options.hpp"

namespace sptune {

class StateEstimator {
 public:
  // Throws InputError when a network mode has no loaded network, or one
  // trained for another platform.
  StateEstimator(const MeasurementSpec& spec, const Platform& geometry, double sample_period, bool estimate_pose);

  bool ideal() const { return ideal_; }
  bool estimates_pose() const { return estimate_pose_; }

  // `ideal` mode: pose, rate, legs, leg_rates of `in` from the pose and rate.
  void from_pose(const Vec6& pose, const Vec6& rate, ControllerInput& in);
  // Leg modes: from the measured leg lengths. At the first sample the rates
  // are zero (the machine starts at rest) and Newton-Raphson starts from
  // `start_pose`, the known pose the machine starts at. False when forward
  // kinematics fails (last_failure() says how).
  bool from_legs(const Vec6& legs, bool first_sample, const Vec6& start_pose, ControllerInput& in);

  const FkResult& last_failure() const { return failure_; }
  // Counts of the estimates so far (the error fields are left at zero: the
  // estimator does not know the true pose).
  const SensingMetrics& counts() const { return counts_; }

 private:
  Vec6 differentiate(const Vec6& now, Vec6& previous, Vec6& filtered, bool first) const;
  bool estimate(const Vec6& legs);

  MeasurementSpec spec_;
  const Platform& geometry_;
  double ts_;
  bool ideal_;
  bool estimate_pose_;
  FkOptions fk_options_;
  LegKinematics k_;
  FkMethod method_ = FkMethod::newton;
  std::optional<MlpWorkspace> net_ws_;
  Vec6 estimate_ = Vec6::Zero();
  Vec6 prev_pose_ = Vec6::Zero(), pose_rate_ = Vec6::Zero();
  Vec6 prev_legs_ = Vec6::Zero(), leg_rate_ = Vec6::Zero();
  SensingMetrics counts_;
  FkResult failure_;
};

}  // namespace sptune
