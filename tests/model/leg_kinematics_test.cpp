#include "lib/model/leg_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/model/test_platform.hpp"

namespace sptune {
namespace {

TEST(LegKinematics, HomeLegLengthsMatchHandComputation) {
  // Every base joint delta_i and its platform joint phi_i differ by 15 degrees,
  // so by the law of cosines the horizontal offset is
  // d^2 = 0.8^2 + 0.5^2 - 2*0.8*0.5*cos(15 deg) and q = sqrt(d^2 + 1.563^2).
  const double d2 = 0.64 + 0.25 - 0.8 * std::cos(std::numbers::pi / 12);
  const double expected = std::sqrt(d2 + 1.563 * 1.563);
  EXPECT_NEAR(expected, 1.600, 1e-3);
  const Platform p = test::thesis_platform();
  const Vec6 q = leg_lengths(p, p.home_pose());
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(q(i), expected, 1e-12) << "leg " << i + 1;
}

TEST(LegKinematics, JacobianMatchesCentralDifferences) {
  const Platform p = test::thesis_platform();
  std::mt19937_64 rng(3);
  LegKinematics k;
  for (int n = 0; n < 500; ++n) {
    const Vec6 x = test::random_workspace_pose(p, rng);
    ASSERT_TRUE(compute_leg_kinematics(p, x, k));
    Mat6 fd;
    const double h = 1e-5;
    for (int j = 0; j < 6; ++j) {
      Vec6 xp = x, xm = x;
      xp(j) += h;
      xm(j) -= h;
      fd.col(j) = (leg_lengths(p, xp) - leg_lengths(p, xm)) / (2 * h);
    }
    const double rel = (k.jacobian - fd).norm() / k.jacobian.norm();
    EXPECT_LT(rel, 1e-7) << "pose " << x.transpose();
    EXPECT_LT((k.lengths - leg_lengths(p, x)).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(LegKinematics, AxesAreUnitVectorsAlongLegs) {
  const Platform p = test::thesis_platform();
  std::mt19937_64 rng(4);
  LegKinematics k;
  for (int n = 0; n < 100; ++n) {
    const Vec6 x = test::random_workspace_pose(p, rng);
    ASSERT_TRUE(compute_leg_kinematics(p, x, k));
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(k.axes.col(i).norm(), 1.0, 1e-14);
      const Vec3 leg = k.joints.col(i) - p.base_joints().col(i);
      EXPECT_LT((leg - k.lengths(i) * k.axes.col(i)).norm(), 1e-14);
    }
  }
}

TEST(LegKinematics, ConditionNumberFiniteInWorkspaceAndInfiniteWhenSingular) {
  const Platform p = test::thesis_platform();
  LegKinematics k;
  ASSERT_TRUE(compute_leg_kinematics(p, p.home_pose(), k));
  const double c = jacobian_condition(k.jacobian);
  EXPECT_GT(c, 1.0);
  EXPECT_LT(c, 100.0);
  Mat6 singular = k.jacobian;
  singular.row(5) = singular.row(4);
  EXPECT_GT(jacobian_condition(singular), 1e12);
}

TEST(LegKinematics, ZeroLengthLegIsReported) {
  // Put platform joint 1 exactly on base joint 1: that leg has no direction.
  const Platform p = test::thesis_platform();
  LegKinematics k;
  Vec6 x = Vec6::Zero();
  x.head<3>() = p.base_joints().col(0) - p.platform_joints().col(0);
  EXPECT_FALSE(compute_leg_kinematics(p, x, k));
}

}  // namespace
}  // namespace sptune

namespace sptune {
namespace {

TEST(LegKinematics, LegAccelerationsMatchDifferencesOfLegRates) {
  // qdd = J Xdd + Jdot Xd; check against d/dt of qdot = J(X) Xd along X(t) = X + t Xd + t^2/2 Xdd.
  const Platform p = test::thesis_platform();
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  LegKinematics k, kp, km;
  for (int n = 0; n < 200; ++n) {
    const Vec6 x = test::random_workspace_pose(p, rng);
    Vec6 xd, xdd;
    for (int i = 0; i < 6; ++i) {
      xd(i) = 0.5 * u(rng);
      xdd(i) = 3.0 * u(rng);
    }
    ASSERT_TRUE(compute_leg_kinematics(p, x, k));
    const Vec6 qdd = k.jacobian * xdd + leg_bias_accelerations(k, x, xd);
    const double h = 1e-5;
    compute_leg_kinematics(p, x + h * xd + 0.5 * h * h * xdd, kp);
    compute_leg_kinematics(p, x - h * xd + 0.5 * h * h * xdd, km);
    const Vec6 fd = (kp.jacobian * (xd + h * xdd) - km.jacobian * (xd - h * xdd)) / (2 * h);
    EXPECT_LT((qdd - fd).norm(), 1e-6 * (1.0 + qdd.norm()));
  }
}

}  // namespace
}  // namespace sptune
