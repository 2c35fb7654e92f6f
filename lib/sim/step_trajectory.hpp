#pragma once
// A step of `size` on one DOF at time `start`, from the home pose, for the
// step-response studies (thesis Table 5.1). Optionally smoothed by the
// critically damped prefilter 1/(τs + 1)², whose step response is analytic:
//   u = (t − start)/τ,  Δ = size·(1 − (1 + u)e^{−u}),
//   Δ' = size·u e^{−u}/τ,  Δ'' = size·(1 − u)e^{−u}/τ².
// That response is C¹: the acceleration jumps from 0 to size/τ² at `start`.
// τ = 0 is the ideal step (rate and acceleration 0; the jump has no impulse).
// The pose is the home pose for t <= start (left-continuous), so the initial
// pose at t = 0 is home even when start = 0.
#include "lib/model/types.hpp"
#include "lib/sim/trajectory.hpp"

namespace sptune {

class FieldChecker;

struct StepParams {
  Dof dof = kZ;
  double size = 0.01;                 // m or rad
  double start = 0.0;                 // s
  double filter_time_constant = 0.0;  // τ, s; 0 = ideal step

  void check(const FieldChecker& c) const;  // names keys as the trajectory JSON does
  void validate() const;
};

class StepTrajectory final : public Trajectory {
 public:
  StepTrajectory(const StepParams& params, const Vec6& home_pose);
  Reference at(double t) const override;

 private:
  StepParams p_;
  Vec6 home_;
};

}  // namespace sptune
