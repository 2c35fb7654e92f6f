#include "lib/sim/ch5_trajectory.hpp"

#include <cmath>

#include "lib/config/json_loader.hpp"
#include "lib/sim/curve_point.hpp"

namespace sptune {
namespace {

constexpr double kPi = std::numbers::pi;

// A(1 − e^{−kt}): the amplitude envelope that starts at 0.
CurvePoint onset(double amplitude, double decay, double t) {
  const double e = std::exp(-decay * t);
  return {amplitude * (1.0 - e), amplitude * decay * e, -amplitude * decay * decay * e};
}

CurvePoint sine(double w, double t) {
  const double s = std::sin(w * t), c = std::cos(w * t);
  return {s, w * c, -w * w * s};
}

CurvePoint cosine(double w, double t) {
  const double s = std::sin(w * t), c = std::cos(w * t);
  return {c, -w * s, -w * w * c};
}

// a/(1 + 0.9t) · sin φ(t), φ = c(0.1t + 5.9t²) + π/24 with c = 0.2π/10.5.
CurvePoint heave_chirp(double amplitude, double t) {
  constexpr double b = 0.9;
  const double g = 1.0 / (1.0 + b * t);
  const CurvePoint envelope{amplitude * g, -amplitude * b * g * g, 2.0 * amplitude * b * b * g * g * g};
  constexpr double c = 0.2 * kPi / 10.5;
  const double phi = c * (0.1 * t + 5.9 * t * t) + kPi / 24.0;
  const double dphi = c * (0.1 + 11.8 * t);
  const double ddphi = c * 11.8;
  const double s = std::sin(phi), co = std::cos(phi);
  const CurvePoint wave{s, dphi * co, ddphi * co - dphi * dphi * s};
  return envelope * wave;
}

}  // namespace

Ch5Shape ch5_fast_shape() {
  Ch5Shape s;
  s.xy_amplitude = 0.10;
  s.xy_decay = 3.0 * kPi / 10.0;
  s.z_amplitude = 0.15;
  s.angle_amplitude = {0.15, 0.0, 0.15};
  s.angle_decay = {kPi, 0.0, kPi};
  s.angle_frequency = {0.86 * kPi, 0.0, 0.74 * kPi};
  return s;
}

Ch5Shape ch5_circle_shape(const Ch5CircleParams& p) {
  Ch5Shape s;
  s.xy_amplitude = 0.15;
  s.xy_decay = kPi;
  s.z_amplitude = 0.02;
  s.angle_amplitude = {0.0, p.beta0, p.gamma0};
  s.angle_decay = {0.0, kPi, kPi};
  s.angle_frequency = {0.0, 0.86 * kPi, 0.74 * kPi};
  return s;
}

void Ch5CircleParams::check(const FieldChecker& c) const {
  if (!(std::abs(beta0) <= kMaxAmplitude)) c.fail("beta0", "must be a finite angle with |beta0| <= pi/4 rad");
  if (!(std::abs(gamma0) <= kMaxAmplitude)) c.fail("gamma0", "must be a finite angle with |gamma0| <= pi/4 rad");
}

void Ch5CircleParams::validate() const { check(FieldChecker(JsonPath{})); }

Ch5Trajectory::Ch5Trajectory(const Ch5Shape& shape, const Vec6& home_pose) : shape_(shape), home_(home_pose) {}

Reference Ch5Trajectory::at(double t) const {
  const bool before_start = t < 0.0;
  if (before_start) t = 0.0;
  const CurvePoint envelope = onset(shape_.xy_amplitude, shape_.xy_decay, t);
  CurvePoint dof[6];
  dof[kX] = envelope * cosine(shape_.xy_frequency, t);
  dof[kY] = envelope * sine(shape_.xy_frequency, t);
  dof[kZ] = heave_chirp(shape_.z_amplitude, t);
  for (int i = 0; i < 3; ++i)
    dof[kAlpha + i] = onset(shape_.angle_amplitude[i], shape_.angle_decay[i], t) * sine(shape_.angle_frequency[i], t);
  Reference r;
  for (int i = 0; i < 6; ++i) {
    r.pose(i) = home_(i) + dof[i].v;
    r.rate(i) = before_start ? 0.0 : dof[i].d1;
    r.acc(i) = before_start ? 0.0 : dof[i].d2;
  }
  return r;
}

}  // namespace sptune
