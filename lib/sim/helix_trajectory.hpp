#pragma once
// Thesis (4.6)–(4.8): a heave, then a circle in the x–y plane. The thesis'
// blend intervals and coefficients are inconsistent (and not given), so the
// joints are our own quintic blends, C² everywhere (docs/trajectories.md):
//   z = z_home + H·s(t/T_h)                                     (heave)
//   r = R·s((t − T_h)/T_r),  θ = ω(t − T_h)                      (radius ramp)
//   x = x_home + r sin θ,    y = y_home + r cos θ               ((4.6), (4.7))
// with s the quintic smoothstep. The circle starts at the centre and spirals
// out to radius R, so it leaves the heave at rest.
#include <numbers>

#include "lib/sim/trajectory.hpp"

namespace sptune {

class FieldChecker;

struct HelixParams {
  double heave_height = 0.2;    // H, m: z_home 1.563 -> 1.763, inside z <= 1.83
  double heave_duration = 1.0;  // T_h, s
  double radius = 0.15;         // R, m: the thesis circle, on the |x|, |y| <= 0.15 limit
  double omega = 1.88 * std::numbers::pi;  // ω, rad/s (0.94 Hz, as in (5.16))
  double ramp_duration = 1.0;   // T_r, s: radius ramp 0 -> R

  void check(const FieldChecker& c) const;  // names keys as the trajectory JSON does
  void validate() const;
};

class HelixTrajectory final : public Trajectory {
 public:
  HelixTrajectory(const HelixParams& params, const Vec6& home_pose);
  Reference at(double t) const override;

 private:
  HelixParams p_;
  Vec6 home_;
};

}  // namespace sptune
