#pragma once
// A circle about the home pose in one plane of the workspace, reached on a
// spiral so that it starts at rest (the helix of thesis (4.6)-(4.7) without
// its heave, in any of three planes):
//   r = R s(t/T_r),  theta = 2 pi f t,
//   a = a_home + r sin theta,  b = b_home + r cos theta,
// (a, b) = (x, y), (x, z) or (y, z); s the quintic smoothstep, C^2 everywhere
// (docs/trajectories.md).
#include <string>

#include "lib/sim/trajectory.hpp"

namespace sptune {

class FieldChecker;

struct CircleParams {
  double radius = 0.02;        // R, m
  double frequency = 1.0;      // f, Hz (negative: the other way round)
  std::string plane = "xy";    // xy, xz or yz
  double ramp_duration = 1.0;  // T_r, s: radius ramp 0 -> R

  void check(const FieldChecker& c) const;  // names keys as the trajectory JSON does
};

class CircleTrajectory final : public Trajectory {
 public:
  CircleTrajectory(const CircleParams& params, const Vec6& home_pose);  // throws InputError on bad params
  Reference at(double t) const override;

 private:
  CircleParams p_;
  Vec6 home_;
  int a_ = kX, b_ = kY;  // the plane's two axes
};

}  // namespace sptune
