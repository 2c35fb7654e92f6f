#include "lib/sim/helix_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lib/config/input_error.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "tests/sim/trajectory_checks.hpp"

namespace sptune {
namespace {

Vec6 thesis_home() { return (Vec6() << 0, 0, 1.563, 0, 0, 0).finished(); }

TEST(Helix, StartsAtHomeAtRest) {
  const HelixTrajectory tr(HelixParams{}, thesis_home());
  EXPECT_EQ(tr.at(0.0).pose, thesis_home());
  EXPECT_EQ(tr.at(0.0).rate, Vec6::Zero());
  EXPECT_EQ(tr.at(0.0).acc, Vec6::Zero());
  EXPECT_EQ(tr.at(-0.5).pose, thesis_home());
}

TEST(Helix, HeaveFollowsTheQuinticBlend) {
  const HelixParams p;  // 0.2 m in 1 s
  const HelixTrajectory tr(p, thesis_home());
  // s(1/2) = 1/2, s'(1/2) = 30/16, s''(1/2) = 0.
  EXPECT_NEAR(tr.at(0.5).pose(kZ), 1.563 + 0.1, 1e-15);
  EXPECT_NEAR(tr.at(0.5).rate(kZ), 0.2 * 30.0 / 16.0, 1e-14);
  EXPECT_NEAR(tr.at(0.5).acc(kZ), 0.0, 1e-13);
  // s(1/4) = 10/64 − 15/256 + 6/1024 = 0.103515625.
  EXPECT_NEAR(tr.at(0.25).pose(kZ), 1.563 + 0.2 * 0.103515625, 1e-15);
  EXPECT_NEAR(tr.at(1.0).pose(kZ), 1.763, 1e-15);
  EXPECT_NEAR(tr.at(7.0).pose(kZ), 1.763, 1e-15);
  // No x-y motion during the heave.
  EXPECT_EQ(tr.at(0.7).pose(kX), 0.0);
  EXPECT_EQ(tr.at(0.7).pose(kY), 0.0);
}

TEST(Helix, CircleReachesItsRadiusAndSpeed) {
  const HelixParams p{.radius = 0.12, .omega = 5.0};
  const HelixTrajectory tr(p, thesis_home());
  for (double t : {2.0, 2.5, 3.3, 10.0}) {  // after heave (1 s) and ramp (1 s)
    const Reference r = tr.at(t);
    EXPECT_NEAR(std::hypot(r.pose(kX), r.pose(kY)), 0.12, 1e-15);
    EXPECT_NEAR(std::hypot(r.rate(kX), r.rate(kY)), 0.12 * 5.0, 1e-14);
    EXPECT_NEAR(std::hypot(r.acc(kX), r.acc(kY)), 0.12 * 25.0, 1e-13);
    // (4.6)-(4.7): x = r sin θ, y = r cos θ with θ = ω(t − T_h).
    EXPECT_NEAR(r.pose(kX), 0.12 * std::sin(5.0 * (t - 1.0)), 1e-15);
    EXPECT_NEAR(r.pose(kY), 0.12 * std::cos(5.0 * (t - 1.0)), 1e-15);
  }
}

TEST(Helix, C2AtEveryJoint) {
  const HelixParams p{.heave_duration = 0.8, .ramp_duration = 0.6};
  const HelixTrajectory tr(p, thesis_home());
  for (double t : {0.0, 0.8, 1.4}) testing::expect_continuous_at(tr, t);
}

TEST(Helix, DerivativesAreAnalytic) {
  const HelixTrajectory tr(HelixParams{}, thesis_home());
  for (double t = 0.013; t < 6.0; t += 0.0731) testing::expect_derivatives_match(tr, t);
}

TEST(Helix, DefaultsStayInsideTheThesisWorkspace) {
  const WorkspaceSpec ws = default_scenario().platform.workspace;  // Table 3.2
  const HelixTrajectory tr(HelixParams{}, default_scenario().platform.home_pose);
  const Vec6 slack = Vec6::Constant(1e-12);  // the radius sits on the |x|, |y| <= 0.15 limit
  double max_r = 0.0;
  for (double t = 0.0; t <= 20.0; t += 1e-3) {
    const Vec6 pose = tr.at(t).pose;
    ASSERT_TRUE((pose.array() >= (ws.lower - slack).array()).all() && (pose.array() <= (ws.upper + slack).array()).all())
        << "t = " << t << " pose " << pose.transpose();
    max_r = std::max(max_r, std::hypot(pose(kX), pose(kY)));
  }
  EXPECT_NEAR(max_r, 0.15, 1e-6);  // and it really uses the circle
}

TEST(Helix, ParamsValidateNamesTheField) {
  HelixParams p;
  p.ramp_duration = 0.0;
  try {
    p.validate();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/ramp_duration: must be > 0 s");
  }
}

}  // namespace
}  // namespace sptune
