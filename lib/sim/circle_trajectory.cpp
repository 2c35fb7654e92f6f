#include "lib/sim/circle_trajectory.hpp"

#include <cmath>
#include <numbers>

#include "lib/config/json_loader.hpp"
#include "lib/sim/quintic_blend.hpp"
#include "lib/sim/spiral_point.hpp"

namespace sptune {

void CircleParams::check(const FieldChecker& c) const {
  if (!(radius >= 0.0 && std::isfinite(radius))) c.fail("radius", "must be >= 0 m");
  if (!std::isfinite(frequency)) c.fail("frequency", "must be a finite number (Hz)");
  if (plane != "xy" && plane != "xz" && plane != "yz")
    c.fail("plane", "unknown plane \"" + plane + "\"; allowed: xy, xz, yz");
  if (!(ramp_duration > 0.0 && std::isfinite(ramp_duration))) c.fail("ramp_duration", "must be > 0 s");
}

CircleTrajectory::CircleTrajectory(const CircleParams& params, const Vec6& home_pose) : p_(params), home_(home_pose) {
  params.check(FieldChecker(JsonPath{}));
  if (p_.plane == "xz") b_ = kZ;
  if (p_.plane == "yz") a_ = kY, b_ = kZ;
}

Reference CircleTrajectory::at(double t) const {
  Reference ref;
  ref.pose = home_;
  if (t <= 0.0) return ref;
  const CurvePoint r = p_.radius * quintic_blend(t, 0.0, p_.ramp_duration);
  const auto [a, b] = spiral_point(r, 2.0 * std::numbers::pi * p_.frequency, t);
  add_motion(ref, a_, a);
  add_motion(ref, b_, b);
  return ref;
}

}  // namespace sptune
