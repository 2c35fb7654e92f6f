#include "lib/sim/helix_trajectory.hpp"

#include <cmath>

#include "lib/config/json_loader.hpp"
#include "lib/sim/quintic_blend.hpp"
#include "lib/sim/spiral_point.hpp"

namespace sptune {

void HelixParams::check(const FieldChecker& c) const {
  if (!std::isfinite(heave_height)) c.fail("heave_height", "must be a finite number (m)");
  if (!(heave_duration > 0.0 && std::isfinite(heave_duration))) c.fail("heave_duration", "must be > 0 s");
  if (!(radius >= 0.0 && std::isfinite(radius))) c.fail("radius", "must be >= 0 m");
  if (!std::isfinite(omega)) c.fail("omega", "must be a finite number (rad/s)");
  if (!(ramp_duration > 0.0 && std::isfinite(ramp_duration))) c.fail("ramp_duration", "must be > 0 s");
}

void HelixParams::validate() const { check(FieldChecker(JsonPath{})); }

HelixTrajectory::HelixTrajectory(const HelixParams& params, const Vec6& home_pose) : p_(params), home_(home_pose) {}

Reference HelixTrajectory::at(double t) const {
  Reference ref;
  ref.pose = home_;
  const CurvePoint heave = p_.heave_height * quintic_blend(t, 0.0, p_.heave_duration);
  add_motion(ref, kZ, heave);

  const double tc = t - p_.heave_duration;
  if (tc <= 0.0) return ref;  // the radius and its derivatives are zero before the circle starts
  const CurvePoint r = p_.radius * quintic_blend(tc, 0.0, p_.ramp_duration);
  const auto [x, y] = spiral_point(r, p_.omega, tc);
  add_motion(ref, kX, x);
  add_motion(ref, kY, y);
  return ref;
}

}  // namespace sptune
