#pragma once
// A digital controller, evaluated once per control sample. Controllers own
// their internal state (integrals, previous values) and are built per
// simulation; the immutable nominal model they use is shared.
//
// The public calls check their inputs and outputs once (non-virtual
// wrappers); a controller implements only do_reset/do_compute.
#include <cstdint>
#include <string_view>

#include "lib/model/reference.hpp"
#include "lib/model/types.hpp"

namespace sptune {

enum class ControlSpace { task, joint };

// What the controller sees at one sample.
struct ControllerInput {
  double t = 0.0;
  double ts = 0.0;               // sample period
  Reference ref;                 // task-space reference
  Vec6 pose = Vec6::Zero();      // measured or estimated pose (NaN when not used)
  Vec6 rate = Vec6::Zero();      // its Euler-rate velocity (NaN when not used)
  Vec6 legs = Vec6::Zero();      // measured leg lengths
  Vec6 leg_rates = Vec6::Zero(); // their rates
  Vec6 legs_ref = Vec6::Zero();  // q_d = q(X_d)
  Vec6 leg_rates_ref = Vec6::Zero();
  Vec6 leg_acc_ref = Vec6::Zero();
  // A seed of this simulation's own, for controllers with a random initial
  // state (network weights): same case and seed, same controller.
  std::uint64_t seed = 0;
};

struct ControllerOutput {
  Vec6 forces = Vec6::Zero();   // leg force command, N
  Vec6 sliding = Vec6::Zero();  // sliding variable, when the law has one
  bool has_sliding = false;
};

enum class ControlStatus { ok, singular_jacobian, model_failure, non_finite };
std::string_view to_string(ControlStatus s);

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string_view type() const = 0;
  // Whether compute() reads the joint-space reference (legs_ref, ...); the
  // loop skips its inverse kinematics for controllers that do not.
  virtual bool uses_joint_reference() const { return true; }
  // Whether compute() reads the pose and rate; for controllers that do not,
  // the loop skips forward kinematics in `legs` mode and passes NaN instead,
  // so a controller that reads them anyway fails at once.
  virtual bool uses_measured_pose() const { return true; }

  // Called at the first sample, before compute(); resets internal state.
  ControlStatus reset(const ControllerInput& in);
  ControlStatus compute(const ControllerInput& in, ControllerOutput& out);

 protected:
  virtual void do_reset(const ControllerInput& in) = 0;
  virtual ControlStatus do_compute(const ControllerInput& in, ControllerOutput& out) = 0;
};

}  // namespace sptune
