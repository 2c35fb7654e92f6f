#pragma once
// A trajectory through user-given poses: a cubic spline per DOF through
// (times[i], poses[i]), clamped with zero velocity at both ends, holding the
// first pose before times[0] and the last after times[n]. Clamped (not natural)
// ends make the hold joints C¹ — position and velocity continuous, the
// platform starts and ends at rest — where natural ends would put a velocity
// jump there; the acceleration jumps at the two end points only. Inside it is
// C². It reproduces exactly any cubic whose slope is zero at both ends.
// With `linear`, straight segments instead: the rate is each segment's slope
// and the acceleration zero (the rate jumps at every knot) -- for recorded
// trajectories sampled densely enough that the jumps are small.
#include <vector>

#include "lib/sim/trajectory.hpp"

namespace sptune {

class FieldChecker;

struct CustomParams {
  std::vector<double> times;  // s, strictly increasing, at least 2
  std::vector<Vec6> poses;    // absolute poses [x y z alpha beta gamma], one per time
  bool linear = false;        // straight segments instead of the spline

  void check(const FieldChecker& c) const;  // names keys as the trajectory JSON does
  void validate() const;
};

class CustomTrajectory final : public Trajectory {
 public:
  explicit CustomTrajectory(const CustomParams& params);  // validates
  Reference at(double t) const override;

 private:
  std::vector<double> times_;
  std::vector<Vec6> poses_;
  std::vector<Vec6> second_derivatives_;  // spline's pose'' at each knot (zero when linear)
  bool linear_ = false;
};

}  // namespace sptune
