#include "lib/model/platform.hpp"

namespace sptune {

Platform Platform::from_spec(const PlatformSpec& spec, const std::optional<RigidBodySpec>& payload) {
  spec.check(FieldChecker(JsonPath{"", "/platform"}));
  spec.base_joints.check(FieldChecker(JsonPath{"", "/platform/base_joints"}));
  spec.platform_joints.check(FieldChecker(JsonPath{"", "/platform/platform_joints"}));
  spec.body.check(FieldChecker(JsonPath{"", "/platform/body"}));
  if (payload) payload->check(FieldChecker(JsonPath{"", "/payload"}));
  Platform p;
  p.spec_ = spec;
  p.payload_ = payload;
  const auto b = spec.base_joints.positions();
  const auto q = spec.platform_joints.positions();
  for (int i = 0; i < 6; ++i) {
    p.base_.col(i) = b[i];
    p.platform_.col(i) = q[i];
  }
  return p;
}

}  // namespace sptune
