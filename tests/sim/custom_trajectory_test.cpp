#include "lib/sim/custom_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/config/input_error.hpp"
#include "tests/sim/trajectory_checks.hpp"

namespace sptune {
namespace {

Vec6 pose_of(double a) { return (Vec6() << a, -a, 1.5 + 0.1 * a, 0.01 * a, 0.0, a * a).finished(); }

CustomParams zigzag() {
  CustomParams p;
  p.times = {0.5, 0.7, 1.3, 1.4, 2.0};
  for (double a : {0.0, 0.3, -0.2, 0.1, 0.05}) p.poses.push_back(pose_of(a));
  return p;
}

TEST(Custom, InterpolatesItsPoints) {
  const CustomParams p = zigzag();
  const CustomTrajectory tr(p);
  for (std::size_t i = 0; i < p.times.size(); ++i)
    EXPECT_LT((tr.at(p.times[i]).pose - p.poses[i]).cwiseAbs().maxCoeff(), 1e-15) << "point " << i;
}

TEST(Custom, HoldsTheEndPosesAtRest) {
  const CustomParams p = zigzag();
  const CustomTrajectory tr(p);
  EXPECT_EQ(tr.at(0.0).pose, p.poses.front());
  EXPECT_EQ(tr.at(9.0).pose, p.poses.back());
  EXPECT_EQ(tr.at(9.0).rate, Vec6::Zero());
  // Clamped ends: the velocity is continuous (zero) at both ends; the
  // acceleration may jump there.
  testing::expect_continuous_at(tr, 0.5, /*acc=*/false);
  testing::expect_continuous_at(tr, 2.0, /*acc=*/false);
}

TEST(Custom, C2AtInteriorKnotsAndAnalyticDerivatives) {
  const CustomTrajectory tr(zigzag());
  for (double t : {0.7, 1.3, 1.4}) testing::expect_continuous_at(tr, t);
  for (double t = 0.5123; t < 2.0; t += 0.0371) testing::expect_derivatives_match(tr, t);
}

TEST(Custom, ReproducesACubicWithZeroEndSlopes) {
  // p(t) = c + k(t³/3 − (t0 + tn)t²/2 + t0 tn t) has p' = k(t − t0)(t − tn):
  // zero slope at both ends, so the clamped spline must reproduce it exactly.
  const double t0 = 0.2, tn = 1.7;
  const Vec6 k = (Vec6() << 1.0, -2.0, 0.5, 0.03, -0.01, 4.0).finished();
  const Vec6 c = (Vec6() << 0.0, 0.1, 1.5, 0.0, 0.02, -0.3).finished();
  auto p = [&](double t) -> Vec6 { return c + k * (t * t * t / 3 - (t0 + tn) * t * t / 2 + t0 * tn * t); };
  CustomParams params;
  params.times = {t0, 0.25, 0.6, 0.65, 1.1, 1.6, tn};  // deliberately uneven
  for (double t : params.times) params.poses.push_back(p(t));
  const CustomTrajectory tr(params);
  for (double t = t0; t <= tn; t += 0.01) {
    const Reference r = tr.at(t);
    EXPECT_LT((r.pose - p(t)).cwiseAbs().maxCoeff(), 1e-13) << "t = " << t;
    EXPECT_LT((r.rate - k * ((t - t0) * (t - tn))).cwiseAbs().maxCoeff(), 1e-12) << "t = " << t;
    if (t > t0) {  // at t0 itself the hold (acc 0) applies
      EXPECT_LT((r.acc - k * (2 * t - t0 - tn)).cwiseAbs().maxCoeff(), 1e-11) << "t = " << t;
    }
  }
}

TEST(Custom, TwoPointsGiveTheSmoothCubic) {
  CustomParams p;
  p.times = {1.0, 3.0};
  p.poses = {Vec6::Zero(), Vec6::Constant(2.0)};
  const CustomTrajectory tr(p);
  // 3s² − 2s³ scaled by 2: at s = 1/4, 2(3/16 − 2/64) = 0.3125; slope at the middle 2·1.5/2 = 1.5.
  EXPECT_NEAR(tr.at(1.5).pose(0), 0.3125, 1e-15);
  EXPECT_NEAR(tr.at(2.0).rate(3), 1.5, 1e-15);
}

TEST(Custom, RejectsBadPoints) {
  auto error = [](const CustomParams& p) -> std::string {
    try {
      CustomTrajectory tr(p);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  CustomParams p = zigzag();
  p.times[2] = 0.7;
  EXPECT_EQ(error(p), "/times: times must be strictly increasing: times[2] = 0.7 is not after "
                      "times[1] = 0.7");
  p = zigzag();
  p.poses.pop_back();
  EXPECT_EQ(error(p), "/poses: need one pose per time: 5 times but 4 poses");
  p.times = {0.0};
  p.poses = {Vec6::Zero()};
  EXPECT_EQ(error(p), "/times: need at least 2 points, got 1");
  p = zigzag();
  p.poses[1](2) = std::nan("");
  EXPECT_EQ(error(p), "/poses: poses[1] has a non-finite number");
}

}  // namespace
}  // namespace sptune
