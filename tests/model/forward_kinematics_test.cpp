#include "lib/model/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include "tests/model/test_platform.hpp"

namespace sptune {
namespace {

TEST(ForwardKinematics, RoundTripOnRandomWorkspacePoses) {
  const Platform p = test::thesis_platform();
  std::mt19937_64 rng(5);
  LegKinematics k;
  const FkOptions opt;
  int max_iter = 0;
  for (int n = 0; n < 1000; ++n) {
    const Vec6 x = test::random_workspace_pose(p, rng);
    const FkResult r = solve_forward_kinematics(p, leg_lengths(p, x), p.home_pose(), opt, k);
    ASSERT_TRUE(r.ok()) << to_string(r.status) << " at " << x.transpose();
    EXPECT_LT((r.pose.head<3>() - x.head<3>()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((r.pose.tail<3>() - x.tail<3>()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LE(r.residual, opt.tolerance);
    max_iter = std::max(max_iter, r.iterations);
  }
  EXPECT_LE(max_iter, 10);  // Newton from home converges quadratically here
}

TEST(ForwardKinematics, WarmStartNeedsFewIterations) {
  const Platform p = test::thesis_platform();
  std::mt19937_64 rng(6);
  LegKinematics k;
  for (int n = 0; n < 200; ++n) {
    const Vec6 x = test::random_workspace_pose(p, rng);
    Vec6 near = x;
    near(kX) += 1e-4;
    near(kGamma) -= 1e-4;  // a previous sample's estimate
    const FkResult r = solve_forward_kinematics(p, leg_lengths(p, x), near, FkOptions{}, k);
    ASSERT_TRUE(r.ok());
    EXPECT_LE(r.iterations, 3);
  }
}

TEST(ForwardKinematics, FarOffStartConvergesCorrectlyOrReportsFailure) {
  const Platform p = test::thesis_platform();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-2.0, 2.0), ang(-3.0, 3.0), height(-1.0, 4.0);
  LegKinematics k;
  int converged = 0, failed = 0;
  for (int n = 0; n < 1000; ++n) {
    const Vec6 x = test::random_workspace_pose(p, rng);
    const Vec6 start = (Vec6() << pos(rng), pos(rng), height(rng), ang(rng), ang(rng), ang(rng)).finished();
    const FkResult r = solve_forward_kinematics(p, leg_lengths(p, x), start, FkOptions{}, k);
    if (r.ok()) {
      ++converged;
      EXPECT_LT((r.pose - x).cwiseAbs().maxCoeff(), 1e-9) << "wrong pose reported as converged from "
                                                          << start.transpose();
    } else {
      ++failed;
      EXPECT_NE(r.status, FkStatus::converged);
    }
  }
  // Both outcomes occur: the test exercises the failure reporting too.
  EXPECT_GT(converged, 0);
  EXPECT_GT(failed, 0);
}

TEST(ForwardKinematics, UnreachableLengthsAreNotConverged) {
  const Platform p = test::thesis_platform();
  LegKinematics k;
  Vec6 q = leg_lengths(p, p.home_pose());
  q(0) += 1.5;  // one leg far longer than the others can follow
  const FkResult r = solve_forward_kinematics(p, q, p.home_pose(), FkOptions{}, k);
  EXPECT_FALSE(r.ok());
  EXPECT_GT(r.residual, 1e-6);

  Vec6 bad = q;
  bad(2) = -1.0;
  EXPECT_EQ(solve_forward_kinematics(p, bad, p.home_pose(), FkOptions{}, k).status, FkStatus::degenerate);
}

TEST(ForwardKinematics, OptionsValidateNamesTheField) {
  FkOptions o;
  o.tolerance = -1;
  try {
    o.validate();
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("tolerance"), std::string::npos);
  }
}

}  // namespace
}  // namespace sptune
