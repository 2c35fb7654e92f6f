#include "lib/sim/ch5_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/sim/trajectory_checks.hpp"

namespace sptune {
namespace {

constexpr double kPi = std::numbers::pi;

Vec6 thesis_home() { return (Vec6() << 0, 0, 1.563, 0, 0, 0).finished(); }

// (5.16) as printed in section 5.3.3, typed in again independently of the library.
Vec6 fast_formula(double t) {
  const double xy = 0.10 * (1 - std::exp(-3 * kPi * t / 10));
  const double ang = 0.15 * (1 - std::exp(-kPi * t));
  Vec6 p;
  p << xy * std::cos(1.88 * kPi * t), xy * std::sin(1.88 * kPi * t),
      1.563 + 0.15 / (1 + 0.9 * t) * std::sin(0.2 * kPi * t * (0.1 + 5.9 * t) / 10.5 + kPi / 24),
      ang * std::sin(0.86 * kPi * t), 0.0, ang * std::sin(0.74 * kPi * t);
  return p;
}

TEST(Ch5Fast, InitialPoseRateAndAcceleration) {
  const Ch5Trajectory tr(ch5_fast_shape(), thesis_home());
  const Reference r = tr.at(0.0);
  EXPECT_EQ(r.pose(kX), 0.0);
  EXPECT_EQ(r.pose(kY), 0.0);
  EXPECT_NEAR(r.pose(kZ), 1.563 + 0.15 * std::sin(kPi / 24), 1e-15);  // z(0) is not z_home
  EXPECT_EQ(r.pose(kAlpha), 0.0);
  EXPECT_EQ(r.pose(kBeta), 0.0);
  EXPECT_EQ(r.pose(kGamma), 0.0);
  // The thesis says the motion starts at rest; by the formula only y, alpha,
  // (beta) and gamma do. x' = A k cos 0 and z' = 0.15(−0.9 sin φ0 + φ'(0) cos φ0).
  EXPECT_NEAR(r.rate(kX), 0.10 * 3 * kPi / 10, 1e-15);
  EXPECT_EQ(r.rate(kY), 0.0);
  EXPECT_NEAR(r.rate(kZ), 0.15 * (-0.9 * std::sin(kPi / 24) + 0.2 * kPi * 0.1 / 10.5 * std::cos(kPi / 24)), 1e-15);
  EXPECT_EQ(r.rate(kAlpha), 0.0);
  EXPECT_EQ(r.rate(kBeta), 0.0);
  EXPECT_EQ(r.rate(kGamma), 0.0);
  // Accelerations: x'' = −A k², y'' = 2 A k ω, angle'' = 2 A_i k_i ω_i (none is zero).
  EXPECT_NEAR(r.acc(kX), -0.10 * std::pow(3 * kPi / 10, 2), 1e-14);
  EXPECT_NEAR(r.acc(kY), 2 * 0.10 * (3 * kPi / 10) * 1.88 * kPi, 1e-14);
  EXPECT_NEAR(r.acc(kAlpha), 2 * 0.15 * kPi * 0.86 * kPi, 1e-14);
  EXPECT_NEAR(r.acc(kGamma), 2 * 0.15 * kPi * 0.74 * kPi, 1e-14);
}

TEST(Ch5Fast, MatchesTheFormula) {
  const Ch5Trajectory tr(ch5_fast_shape(), thesis_home());
  for (double t : {0.0, 0.13, 0.5, 1.0, 2.7, 9.9}) {
    const Vec6 expected = fast_formula(t);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(tr.at(t).pose(i), expected(i), 1e-15) << "t = " << t << " dof " << i;
  }
  // Two times evaluated outside sptune (Python, straight from (5.16)).
  const Vec6 p05 = tr.at(0.5).pose, p1 = tr.at(1.0).pose;
  EXPECT_NEAR(p05(kX), -0.0369115618813359, 1e-15);
  EXPECT_NEAR(p05(kY), 0.0070412570086868, 1e-15);
  EXPECT_NEAR(p05(kZ), 1.58579303197449, 1e-14);
  EXPECT_NEAR(p05(kAlpha), 0.115956539836997, 1e-15);
  EXPECT_NEAR(p05(kGamma), 0.109045827435426, 1e-15);
  EXPECT_NEAR(p1(kX), 0.0567478722892182, 1e-15);
  EXPECT_NEAR(p1(kZ), 1.60015041603472, 1e-14);
  EXPECT_NEAR(p1(kGamma), 0.104620055510875, 1e-15);
}

TEST(Ch5Fast, OffsetsFromTheHomePose) {
  Vec6 home;
  home << 0.01, -0.02, 1.5, 0.001, -0.002, 0.003;
  const Ch5Trajectory a(ch5_fast_shape(), home), b(ch5_fast_shape(), Vec6::Zero());
  EXPECT_LT((a.at(0.8).pose - b.at(0.8).pose - home).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(a.at(0.8).rate, b.at(0.8).rate);
}

TEST(Ch5Fast, DerivativesAreAnalytic) {
  const Ch5Trajectory tr(ch5_fast_shape(), thesis_home());
  for (double t = 1e-4; t < 10.0; t += 0.0731) testing::expect_derivatives_match(tr, t);
}

TEST(Ch5Circle, MatchesTheFormulaWithTenDegreeAngles) {
  const Ch5Trajectory tr(ch5_circle_shape(Ch5CircleParams{}), thesis_home());
  for (double t : {0.0, 0.37, 1.25, 4.0}) {
    const double xy = 0.15 * (1 - std::exp(-kPi * t));
    const double env = (kPi / 18) * (1 - std::exp(-kPi * t));
    const Reference r = tr.at(t);
    EXPECT_NEAR(r.pose(kX), xy * std::cos(1.88 * kPi * t), 1e-15);
    EXPECT_NEAR(r.pose(kY), xy * std::sin(1.88 * kPi * t), 1e-15);
    EXPECT_NEAR(r.pose(kZ), 1.563 + 0.02 / (1 + 0.9 * t) * std::sin(0.2 * kPi * t * (0.1 + 5.9 * t) / 10.5 + kPi / 24),
                1e-15);
    EXPECT_EQ(r.pose(kAlpha), 0.0);
    EXPECT_EQ(r.rate(kAlpha), 0.0);
    EXPECT_NEAR(r.pose(kBeta), env * std::sin(0.86 * kPi * t), 1e-15);
    EXPECT_NEAR(r.pose(kGamma), env * std::sin(0.74 * kPi * t), 1e-15);
  }
  const Ch5Trajectory half(ch5_circle_shape({.beta0 = 0.05, .gamma0 = 0.02}), thesis_home());
  EXPECT_NEAR(half.at(1.1).pose(kBeta), 0.05 * (1 - std::exp(-kPi * 1.1)) * std::sin(0.86 * kPi * 1.1), 1e-15);
}

TEST(Ch5Circle, DerivativesAreAnalytic) {
  const Ch5Trajectory tr(ch5_circle_shape(Ch5CircleParams{}), thesis_home());
  for (double t = 1e-4; t < 8.0; t += 0.0917) testing::expect_derivatives_match(tr, t);
}

TEST(Ch5, HoldsTheInitialPoseBeforeTimeZero) {
  const Ch5Trajectory tr(ch5_fast_shape(), thesis_home());
  EXPECT_EQ(tr.at(-1.0).pose, tr.at(0.0).pose);
  EXPECT_EQ(tr.at(-1.0).rate, Vec6::Zero());
  EXPECT_EQ(tr.at(-1.0).acc, Vec6::Zero());
}

}  // namespace
}  // namespace sptune
