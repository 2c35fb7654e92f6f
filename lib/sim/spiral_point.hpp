#pragma once
// A point on a circle of time-varying radius r(t), at angle w t:
//   a = r sin(w t),  b = r cos(w t),
// with both derivatives by the product rule, and the step that adds such a
// motion to a reference. The helix and the circle
// trajectories share it (thesis (4.6)-(4.7)).
#include <cmath>

#include "lib/model/reference.hpp"
#include "lib/sim/curve_point.hpp"

namespace sptune {

struct SpiralPoint {
  CurvePoint a, b;
};

inline SpiralPoint spiral_point(const CurvePoint& r, double w, double t) {
  const double s = std::sin(w * t), c = std::cos(w * t);
  return {r * CurvePoint{s, w * c, -w * w * s}, r * CurvePoint{c, -w * s, -w * w * c}};
}

// Moves DOF `dof` of a reference at rest by `p`: its offset, rate and acceleration.
inline void add_motion(Reference& ref, int dof, const CurvePoint& p) {
  ref.pose(dof) += p.v;
  ref.rate(dof) = p.d1;
  ref.acc(dof) = p.d2;
}

}  // namespace sptune
