// The discrete stability margin of the boundary-layer laws against the
// sampled loop itself: the limit is where the roots of z^(d+1) - z^d + a
// leave the unit circle, and a task-space ISMC whose loop gain lies below
// it tracks smoothly while one above it turns its leg forces every sample --
// with a one-sample delay at a gain that is stable without one (then in a
// limit cycle of a few samples rather than every sample).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "lib/control/switching_margin.hpp"
#include "tests/control/sim_rig.hpp"

namespace sptune {
namespace {

using nlohmann::json;

// Largest |root| of z^(d+1) - z^d + a (the companion matrix' eigenvalues).
double spectral_radius(double a, int d) {
  const int n = d + 1;
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
  c(0, 0) = 1.0;       // z^(d+1) = z^d - a
  c(0, n - 1) -= a;
  for (int i = 1; i < n; ++i) c(i, i - 1) = 1.0;
  return c.eigenvalues().cwiseAbs().maxCoeff();
}

TEST(SwitchingMargin, TheLimitIsWhereTheSampledLoopLosesStability) {
  EXPECT_DOUBLE_EQ(switching_gain_limit(0), 2.0);
  EXPECT_NEAR(switching_gain_limit(1), 1.0, 1e-12);
  for (int d = 0; d <= 3; ++d) {
    const double a = switching_gain_limit(d);
    EXPECT_LT(spectral_radius(0.99 * a, d), 1.0) << d;
    EXPECT_GT(spectral_radius(1.01 * a, d), 1.0) << d;
  }
}

// The task ISMC with k on every axis and phi chosen for a loop gain `ratio`
// times the limit of `delay` on the worst axis, on a perfect model.
struct LoopRun {
  SwitchingMargin margin;
  SimSummary summary;
};

LoopRun run_at(double ratio, int delay) {
  test::SimRig rig(json{{"type", "ch5_fast"}});
  rig.setup.options.sample_period = 1e-3;
  rig.setup.options.horizon = 0.5;
  rig.setup.options.computation_delay = delay;
  json params = test::thesis_task_ismc();
  const auto margin_at = [&](double phi) {
    params["phi"] = phi;
    const auto typed = load_controller_parameters(ControllerSpec{"task_ismc", params}, {});
    return *switching_margin(*typed, rig.plant, rig.setup.options.sample_period, delay);
  };
  const SwitchingMargin first = margin_at(1.0);
  const SwitchingMargin m = margin_at(first.loop_gain / (ratio * first.limit));
  EXPECT_NEAR(m.loop_gain / m.limit, ratio, 1e-9);
  return {m, rig.run("task_ismc", params)};
}

TEST(SwitchingMargin, BelowTheLimitTheLoopTracksAboveItTheForcesTurnEverySample) {
  const LoopRun below = run_at(0.5, 0), above = run_at(1.5, 0);
  EXPECT_TRUE(below.margin.stable());
  EXPECT_FALSE(above.margin.stable());
  EXPECT_STREQ(kDofNames[above.margin.axis], "beta") << "the rotational axes have the least inertia";
  ASSERT_TRUE(below.summary.ok()) << below.summary.reason;
  EXPECT_LT(below.summary.metrics.effort.force_reversal_rate, 0.05);
  EXPECT_GT(above.summary.metrics.effort.force_reversal_rate, 0.8) << above.summary.reason;
  EXPECT_NE(switching_margin_text(above.margin).find("phi > "), std::string::npos);
}

TEST(SwitchingMargin, AOneSampleDelayHalvesTheStableGain) {
  // a = 1.5: stable without delay (limit 2), unstable with one sample (limit 1).
  const LoopRun no_delay = run_at(0.75, 0), delayed = run_at(1.5, 1);
  EXPECT_NEAR(no_delay.margin.loop_gain, delayed.margin.loop_gain, 1e-9);
  ASSERT_TRUE(no_delay.summary.ok()) << no_delay.summary.reason;
  EXPECT_LT(no_delay.summary.metrics.effort.force_reversal_rate, 0.05);
  // Roots at |z| = 1.22, 66 degrees: a limit cycle of about 5.5 samples.
  EXPECT_GT(delayed.summary.metrics.effort.force_reversal_rate, 0.2) << delayed.summary.reason;
}

TEST(SwitchingMargin, LawsWithoutABoundaryLayerHaveNone) {
  test::SimRig rig(json{{"type", "ch5_fast"}});
  const auto pid = load_controller_parameters(
      ControllerSpec{"pid", {{"kp", 1e5}, {"ki", 0}, {"kd", 1e3}}}, {});
  EXPECT_FALSE(switching_margin(*pid, rig.plant, 1e-3, 0).has_value());
}

}  // namespace
}  // namespace sptune
