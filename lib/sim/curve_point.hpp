#pragma once
// A scalar function of time sampled with its first two derivatives, and the
// rules the trajectories combine them with. Every elementary piece (exp, sin,
// 1/(1+bt), the quintic blend) states its own derivatives by hand; these
// operators only apply the sum and Leibniz product rules, so pose, rate and
// acceleration stay analytic.
namespace sptune {

struct CurvePoint {
  double v = 0.0;   // f(t)
  double d1 = 0.0;  // f'(t)
  double d2 = 0.0;  // f''(t)
};

inline CurvePoint operator+(const CurvePoint& a, const CurvePoint& b) {
  return {a.v + b.v, a.d1 + b.d1, a.d2 + b.d2};
}

inline CurvePoint operator*(double c, const CurvePoint& a) { return {c * a.v, c * a.d1, c * a.d2}; }

// (ab)' = a'b + ab', (ab)'' = a''b + 2a'b' + ab''.
inline CurvePoint operator*(const CurvePoint& a, const CurvePoint& b) {
  return {a.v * b.v, a.d1 * b.v + a.v * b.d1, a.d2 * b.v + 2.0 * a.d1 * b.d1 + a.v * b.d2};
}

}  // namespace sptune
