#pragma once
// Kinetic and potential energy computed body by body from positions alone
// (velocities by central differences of the bodies' positions and
// orientations along the motion), sharing no code with the dynamics under
// test beyond the geometry of the platform. The payload is treated as its
// own body, so the composite-body merge is checked too.
#include <optional>

#include "lib/model/platform.hpp"
#include "lib/model/rotation.hpp"

namespace sptune::test {

struct BodyPositions {
  Vec3 platform_com, payload_com;
  Mat3 rotation;
  std::array<Vec3, 6> lower_com, upper_com, axis;
};

inline BodyPositions body_positions(const Platform& p, const Vec6& x) {
  BodyPositions b;
  b.rotation = rotation_zyx(x(3), x(4), x(5));
  const Vec3 r = x.head<3>();
  b.platform_com = r + b.rotation * p.body().com;
  b.payload_com = p.payload() ? Vec3(r + b.rotation * p.payload()->com) : r;
  for (int i = 0; i < 6; ++i) {
    const Vec3 top = r + b.rotation * p.platform_joints().col(i);
    const Vec3 bottom = p.base_joints().col(i);
    b.axis[i] = (top - bottom).normalized();
    b.lower_com[i] = bottom + p.legs().lower.com_distance * b.axis[i];
    b.upper_com[i] = top - p.legs().upper.com_distance * b.axis[i];
  }
  return b;
}

inline double independent_kinetic_energy(const Platform& p, const Vec6& x, const Vec6& xd) {
  const double h = 1e-6;
  const BodyPositions a = body_positions(p, x + h * xd), b = body_positions(p, x - h * xd),
                      c = body_positions(p, x);
  auto vel = [&](const Vec3& plus, const Vec3& minus) { return Vec3((plus - minus) / (2 * h)); };
  const Mat3 w_skew = (a.rotation - b.rotation) / (2 * h) * c.rotation.transpose();
  const Vec3 w(w_skew(2, 1), w_skew(0, 2), w_skew(1, 0));
  const Mat3 rot = c.rotation;
  double t = 0.5 * p.body().mass * vel(a.platform_com, b.platform_com).squaredNorm() +
             0.5 * w.dot(rot * p.body().inertia * rot.transpose() * w);
  if (p.payload()) {
    t += 0.5 * p.payload()->mass * vel(a.payload_com, b.payload_com).squaredNorm() +
         0.5 * w.dot(rot * p.payload()->inertia * rot.transpose() * w);
  }
  const auto& lo = p.legs().lower;
  const auto& up = p.legs().upper;
  for (int i = 0; i < 6; ++i) {
    const Vec3 leg_w = c.axis[i].cross(vel(a.axis[i], b.axis[i]));  // no spin about the axis
    t += 0.5 * lo.mass * vel(a.lower_com[i], b.lower_com[i]).squaredNorm() +
         0.5 * up.mass * vel(a.upper_com[i], b.upper_com[i]).squaredNorm() +
         0.5 * (lo.transverse_inertia + up.transverse_inertia) * leg_w.squaredNorm();
  }
  return t;
}

inline double independent_potential_energy(const Platform& p, const Vec6& x) {
  const BodyPositions b = body_positions(p, x);
  double mz = p.body().mass * b.platform_com(2);
  if (p.payload()) mz += p.payload()->mass * b.payload_com(2);
  for (int i = 0; i < 6; ++i) mz += p.legs().lower.mass * b.lower_com[i](2) + p.legs().upper.mass * b.upper_com[i](2);
  return 9.81 * mz;
}

}  // namespace sptune::test
