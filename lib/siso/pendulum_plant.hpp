#pragma once
// The uncertain second-order plant of the neuro-fuzzy SMC benchmark (thesis
// 7.6, (7.27)-(7.30); the caption of Fig. 7.6 calls it an inverted pendulum):
//   x1' = x2,
//   x2' = -b(t) x2 - a(t) cos(x1) + u + d(t),
//   b = 0.5 + 0.2 sin t,  a = 3.5 + 0.5 sin t,  d = sin 3t.
// The thesis gives no reference; sptune tracks x_d = amplitude sin(omega t)
// from x(0) = x0 (docs/nfsmc.md).
#include <Eigen/Core>

namespace sptune::siso {

using Vec2 = Eigen::Vector2d;

struct PendulumPlant {
  bool uncertain = true;  // false: b = 0.5, a = 3.5, d = 0

  double b(double t) const;
  double a(double t) const;
  double d(double t) const;
  Vec2 derivative(double t, const Vec2& x, double u) const;
};

struct PendulumReference {
  double amplitude = 1.0;  // rad
  double omega = 1.0;      // rad/s
  // x_d, x_d', x_d''
  Eigen::Vector3d at(double t) const;
};

}  // namespace sptune::siso
