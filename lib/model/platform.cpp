#include "lib/model/platform.hpp"

namespace sptune {
namespace {

// Inertia of `b` about the point `about` (same axes): I_cg + m (|d|^2 I - d d^T).
Mat3 inertia_about(const RigidBodySpec& b, const Vec3& about) {
  const Vec3 d = b.com - about;
  return b.inertia + b.mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}

RigidBodySpec combine(const RigidBodySpec& a, const RigidBodySpec& b) {
  RigidBodySpec c;
  c.mass = a.mass + b.mass;
  c.com = (a.mass * a.com + b.mass * b.com) / c.mass;
  c.inertia = inertia_about(a, c.com) + inertia_about(b, c.com);
  return c;
}

}  // namespace

Platform Platform::from_spec(const PlatformSpec& spec, const std::optional<RigidBodySpec>& payload) {
  spec.check(FieldChecker(JsonPath{"", "/platform"}));
  spec.base_joints.check(FieldChecker(JsonPath{"", "/platform/base_joints"}));
  spec.platform_joints.check(FieldChecker(JsonPath{"", "/platform/platform_joints"}));
  spec.body.check(FieldChecker(JsonPath{"", "/platform/body"}));
  if (payload) payload->check(FieldChecker(JsonPath{"", "/payload"}));
  Platform p;
  p.spec_ = spec;
  p.payload_ = payload;
  p.moving_ = payload ? combine(spec.body, *payload) : spec.body;
  const auto b = spec.base_joints.positions();
  const auto q = spec.platform_joints.positions();
  for (int i = 0; i < 6; ++i) {
    p.base_.col(i) = b[i];
    p.platform_.col(i) = q[i];
  }
  return p;
}

}  // namespace sptune
