#pragma once
// The quintic smoothstep s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ on [0, 1]: it goes from 0 to
// 1 with zero first and second derivatives at both ends, so a motion blended
// with it is C² at both joints (only the jerk jumps).
#include "lib/sim/curve_point.hpp"

namespace sptune {

// s((t − t0)/duration) and its time derivatives; 0 before t0, 1 after
// t0 + duration. Requires duration > 0.
inline CurvePoint quintic_blend(double t, double t0, double duration) {
  const double tau = (t - t0) / duration;
  if (tau <= 0.0) return {0.0, 0.0, 0.0};
  if (tau >= 1.0) return {1.0, 0.0, 0.0};
  const double t2 = tau * tau;
  const double t3 = t2 * tau;
  const double v = t3 * (10.0 - 15.0 * tau + 6.0 * t2);
  const double d1 = 30.0 * t2 * (1.0 - 2.0 * tau + t2);  // 30τ²(1 − τ)²
  const double d2 = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2);  // 60τ(1 − τ)(1 − 2τ)
  return {v, d1 / duration, d2 / (duration * duration)};
}

}  // namespace sptune
