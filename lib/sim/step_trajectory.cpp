#include "lib/sim/step_trajectory.hpp"

#include <cmath>

#include "lib/config/json_loader.hpp"

namespace sptune {

void StepParams::check(const FieldChecker& c) const {
  if (!(dof >= kX && dof <= kGamma)) c.fail("dof", "must be one of x, y, z, alpha, beta, gamma");
  if (!std::isfinite(size)) c.fail("size", "must be a finite number (m or rad)");
  if (!(start >= 0.0 && std::isfinite(start))) c.fail("start", "must be >= 0 s");
  if (!(filter_time_constant >= 0.0 && std::isfinite(filter_time_constant)))
    c.fail("filter_time_constant", "must be >= 0 s");
}

void StepParams::validate() const { check(FieldChecker(JsonPath{})); }

StepTrajectory::StepTrajectory(const StepParams& params, const Vec6& home_pose) : p_(params), home_(home_pose) {}

Reference StepTrajectory::at(double t) const {
  Reference ref;
  ref.pose = home_;
  if (!(t > p_.start)) return ref;
  const double tau = p_.filter_time_constant;
  if (tau == 0.0) {
    ref.pose(p_.dof) += p_.size;
    return ref;
  }
  const double u = (t - p_.start) / tau;
  const double e = std::exp(-u);
  // 1 − (1 + u)e^{−u} written with expm1 so small u does not cancel against 1.
  ref.pose(p_.dof) += p_.size * (-std::expm1(-u) - u * e);
  ref.rate(p_.dof) = p_.size * u * e / tau;
  ref.acc(p_.dof) = p_.size * (1.0 - u) * e / (tau * tau);
  return ref;
}

}  // namespace sptune
