#include "lib/model/platform_spec.hpp"

#include <gtest/gtest.h>

#include "lib/config/input_error.hpp"
#include "lib/model/platform.hpp"
#include "lib/scenario/scenario_file.hpp"

namespace sptune {
namespace {

std::string check_error(const RigidBodySpec& b) {
  try {
    b.check(FieldChecker(JsonPath{"f.json", "/body"}));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlatformSpec, ThesisJointLayout) {
  const Platform p = Platform::from_spec(default_scenario().platform);
  // b_1 at pi/6 on the 0.8 m circle, p_1 at pi/12 on the 0.5 m circle.
  EXPECT_NEAR(p.base_joints()(0, 0), 0.8 * std::sqrt(3.0) / 2, 1e-15);
  EXPECT_NEAR(p.base_joints()(1, 0), 0.4, 1e-15);
  EXPECT_NEAR(p.platform_joints().col(0).norm(), 0.5, 1e-15);
  EXPECT_NEAR(p.platform_joints()(1, 2), 0.5 * std::sqrt(0.5), 1e-15);  // 3pi/4
  EXPECT_FALSE(p.payload().has_value());
}

TEST(PlatformSpec, InertiaChecks) {
  RigidBodySpec b{.mass = 1.0, .com = Vec3::Zero(), .inertia = Vec3(1, 1, 1).asDiagonal()};
  EXPECT_EQ(check_error(b), "");
  b.inertia(0, 1) = 0.1;
  EXPECT_NE(check_error(b).find("symmetric"), std::string::npos);
  b.inertia = Vec3(1, -1, 1).asDiagonal();
  EXPECT_NE(check_error(b).find("positive definite"), std::string::npos);
  b.inertia = Vec3(1, 1, 3).asDiagonal();
  EXPECT_NE(check_error(b).find("triangle"), std::string::npos);
  b.inertia = Vec3(12.5, 12.5, 25).asDiagonal();  // a flat disc is the limiting case
  EXPECT_EQ(check_error(b), "");
  EXPECT_NE(check_error(b).find("f.json"), 0u);
}

TEST(PlatformSpec, JointLayoutNeedsExactlyOneForm) {
  JointLayoutSpec j;
  EXPECT_THROW(j.check(FieldChecker({})), InputError);
  j.radius = 1.0;
  EXPECT_THROW(j.check(FieldChecker({})), InputError);  // angles missing
  j.angles = std::array<double, 6>{0, 1, 2, 3, 4, 5};
  EXPECT_NO_THROW(j.check(FieldChecker({})));
  std::array<Vec3, 6> same;
  same.fill(Vec3::Zero());
  j.points = same;
  EXPECT_THROW(j.check(FieldChecker({})), InputError);  // both forms
  j.radius.reset();
  j.angles.reset();
  EXPECT_THROW(j.check(FieldChecker({})), InputError);  // six coincident points
}

}  // namespace
}  // namespace sptune
