#include "lib/sim/step_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/sim/trajectory_checks.hpp"

namespace sptune {
namespace {

Vec6 home() { return (Vec6() << 0.01, 0.0, 1.563, 0.0, 0.0, 0.0).finished(); }

TEST(Step, IdealStepJumpsAfterStart) {
  const StepTrajectory tr({.dof = kY, .size = 0.004, .start = 0.3}, home());
  EXPECT_EQ(tr.at(0.0).pose, home());
  EXPECT_EQ(tr.at(0.3).pose, home());  // left-continuous: still home at `start`
  Vec6 after = home();
  after(kY) += 0.004;
  EXPECT_EQ(tr.at(0.3000001).pose, after);
  EXPECT_EQ(tr.at(5.0).pose, after);
  EXPECT_EQ(tr.at(5.0).rate, Vec6::Zero());
  EXPECT_EQ(tr.at(5.0).acc, Vec6::Zero());
}

TEST(Step, StartAtZeroKeepsTheInitialPoseAtHome) {
  const StepTrajectory tr({.dof = kZ, .size = 0.01}, home());
  EXPECT_EQ(tr.at(0.0).pose, home());
  EXPECT_NEAR(tr.at(1e-4).pose(kZ), 1.573, 1e-15);
}

TEST(Step, FilteredStepHasTheCriticallyDampedResponse) {
  const double tau = 0.02, size = -0.05, start = 0.1;
  const StepTrajectory tr({.dof = kAlpha, .size = size, .start = start, .filter_time_constant = tau}, home());
  // One time constant in: 1 − 2/e of the step, rate size/(eτ), acceleration 0.
  const Reference r1 = tr.at(start + tau);
  EXPECT_NEAR(r1.pose(kAlpha), size * (1 - 2 / std::exp(1.0)), 1e-15);
  EXPECT_NEAR(r1.rate(kAlpha), size / (std::exp(1.0) * tau), 1e-13);
  EXPECT_NEAR(r1.acc(kAlpha), 0.0, 1e-12);
  // Two: 1 − 3/e², acceleration −size/(e² τ²).
  const Reference r2 = tr.at(start + 2 * tau);
  EXPECT_NEAR(r2.pose(kAlpha), size * (1 - 3 / std::exp(2.0)), 1e-15);
  EXPECT_NEAR(r2.acc(kAlpha), -size / (std::exp(2.0) * tau * tau), 1e-11);
  // It reaches the final value, and only the stepped DOF moves.
  EXPECT_NEAR(tr.at(start + 60 * tau).pose(kAlpha), size, 1e-17);
  EXPECT_EQ(tr.at(start + 3 * tau).pose(kZ), 1.563);
  EXPECT_EQ(tr.at(start + 3 * tau).rate(kZ), 0.0);
}

TEST(Step, FilteredStepDerivativesAndJoint) {
  const double tau = 0.05, start = 0.2;
  const StepTrajectory tr({.dof = kZ, .size = 0.02, .start = start, .filter_time_constant = tau}, home());
  for (double t = 0.0013; t < 1.0; t += 0.0173)
    if (std::abs(t - start) > 1e-4) testing::expect_derivatives_match(tr, t);
  // C¹ at the start; the acceleration jumps from 0 to size/τ² there (documented).
  testing::expect_continuous_at(tr, start, /*acc=*/false);
  EXPECT_EQ(tr.at(start).acc(kZ), 0.0);
  EXPECT_NEAR(tr.at(start + 1e-12).acc(kZ), 0.02 / (tau * tau), 1e-6);
}

}  // namespace
}  // namespace sptune
