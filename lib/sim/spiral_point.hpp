#pragma once
// A point on a circle of time-varying radius r(t), at angle w t:
//   a = r sin(w t),  b = r cos(w t),
// with both derivatives by the product rule. The helix and the circle
// trajectories share it (thesis (4.6)-(4.7)).
#include <cmath>

#include "lib/sim/curve_point.hpp"

namespace sptune {

struct SpiralPoint {
  CurvePoint a, b;
};

inline SpiralPoint spiral_point(const CurvePoint& r, double w, double t) {
  const double s = std::sin(w * t), c = std::cos(w * t);
  return {r * CurvePoint{s, w * c, -w * w * s}, r * CurvePoint{c, -w * s, -w * w * c}};
}

}  // namespace sptune
