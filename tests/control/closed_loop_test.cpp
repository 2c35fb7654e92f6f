// The sampled closed loop against exact references: a perfect-model
// computed-torque PD must follow the linear error dynamics, its tracking
// error must be first order in Ts (the zero-order hold), the ISMC must stay
// on its surface, and the fast integrator must agree with tight CVODE.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "lib/config/json_saver.hpp"
#include "tests/control/sim_rig.hpp"

namespace sptune {
namespace {

using nlohmann::json;

double rel_diff(double a, double b) { return std::abs(a - b) / std::max(std::abs(a), std::abs(b)); }

TEST(ClosedLoop, ComputedTorquePdFollowsLinearSecondOrderErrorDynamics) {
  // Reference held at home, start at rest 1 mm off in x; perfect model:
  // e'' + kd e' + kp e = 0 with e(0) = 1 mm, e'(0) = 0.
  const json home = {0, 0, 1.563, 0, 0, 0};
  test::SimRig rig(json{{"type", "custom"}, {"times", {0, 10}}, {"poses", {home, home}}});
  rig.setup.initial_pose = rig.nominal.home_pose() - 1e-3 * Vec6::Unit(kX);
  rig.setup.options.sample_period = 1e-3;
  rig.setup.options.horizon = 1.0;
  const double w = 10.0, zeta = 0.7;
  TraceRecorder trace;
  const SimSummary r = rig.run("computed_torque_pd", {{"kp", w * w}, {"kd", 2 * zeta * w}}, 1, &trace);
  ASSERT_TRUE(r.ok()) << r.reason;
  const double wd = w * std::sqrt(1 - zeta * zeta);
  std::istringstream csv(trace.csv());
  std::string line;
  std::getline(csv, line);  // header: t, 6 ref, 6 pose, ...
  int checked = 0;
  while (std::getline(csv, line)) {
    std::vector<double> v;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) v.push_back(cell.empty() ? 0.0 : std::stod(cell));
    const double t = v[0], e = v[1] - v[7];
    const double predicted = 1e-3 * std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta * w / wd * std::sin(wd * t));
    EXPECT_NEAR(e, predicted, 0.02 * 1e-3) << "t = " << t;
    // Decoupled up to the zero-order hold's nonlinear coupling (1e-4 of the motion).
    for (int i = 1; i < 6; ++i) EXPECT_NEAR(v[1 + i] - v[7 + i], 0.0, 1e-7) << "coupling into dof " << i;
    ++checked;
  }
  EXPECT_EQ(checked, 1000);
}

// The perfect-model PD's error e = x_d - x per DOF, sampled exactly: the
// held force gives a constant acceleration a over each period (up to the
// model's variation over 1 mm), e_{k+1} = e_k + Ts e'_k - Ts^2/2 a,
// e'_{k+1} = e'_k - Ts a, with a = kp e_j + kd e'_j from the sample j the
// acting command was computed at: j = k without delay, j = max(k - d, 0)
// with d samples of computation delay (docs/simulation.md).
std::vector<double> delayed_pd_error(double e0, double kp, double kd, double ts, int delay, int samples) {
  std::vector<double> e(samples), de(samples);
  e[0] = e0;
  de[0] = 0.0;
  for (int k = 0; k + 1 < samples; ++k) {
    const int j = std::max(k - delay, 0);
    const double a = kp * e[j] + kd * de[j];
    e[k + 1] = e[k] + ts * de[k] - 0.5 * ts * ts * a;
    de[k + 1] = de[k] - ts * a;
  }
  return e;
}

TEST(ClosedLoop, OneSampleComputationDelayGivesTheDelayedErrorDynamics) {
  const json home = {0, 0, 1.563, 0, 0, 0};
  const double ts = 0.01, w = 20.0, zeta = 0.7, e0 = 1e-3;
  const int samples = 100;
  const auto undelayed = delayed_pd_error(e0, w * w, 2 * zeta * w, ts, 0, samples);
  const auto delayed = delayed_pd_error(e0, w * w, 2 * zeta * w, ts, 1, samples);
  double separation = 0.0;
  for (int k = 0; k < samples; ++k) separation = std::max(separation, std::abs(delayed[k] - undelayed[k]));
  ASSERT_GT(separation, 0.1 * e0);  // the delay matters at these gains: the test can tell
  for (int delay : {0, 1}) {
    test::SimRig rig(json{{"type", "custom"}, {"times", {0, 10}}, {"poses", {home, home}}});
    rig.setup.initial_pose = rig.nominal.home_pose() - e0 * Vec6::Unit(kY);
    rig.setup.options.sample_period = ts;
    rig.setup.options.horizon = samples * ts;
    rig.setup.options.computation_delay = delay;
    TraceRecorder trace;
    const SimSummary r = rig.run("computed_torque_pd", {{"kp", w * w}, {"kd", 2 * zeta * w}}, 1, &trace);
    ASSERT_TRUE(r.ok()) << r.reason;
    const auto& predicted = delay ? delayed : undelayed;
    std::istringstream csv(trace.csv());
    std::string line;
    std::getline(csv, line);
    int k = 0;
    for (; std::getline(csv, line); ++k) {
      std::vector<double> v;
      std::stringstream ls(line);
      for (std::string cell; std::getline(ls, cell, ',');) v.push_back(cell.empty() ? 0.0 : std::stod(cell));
      EXPECT_NEAR(v[1 + kY] - v[7 + kY], predicted[k], 0.005 * e0) << "delay " << delay << ", sample " << k;
    }
    EXPECT_EQ(k, samples);
  }
}

TEST(ClosedLoop, HalvingTsHalvesComputedTorqueTrackingError) {
  // The perfect-model PD's steady error is the zero-order-hold error: O(Ts).
  std::vector<double> err;
  for (double ts : {2e-3, 1e-3, 5e-4}) {
    test::SimRig rig(json{{"type", "ch5_fast"}});
    rig.setup.options.sample_period = ts;
    rig.setup.options.horizon = 3.0;
    rig.setup.options.metrics.settle_time = 1.5;
    const SimSummary r = rig.run("computed_torque_pd", {{"kp", 400}, {"kd", 28}});
    ASSERT_TRUE(r.ok()) << r.reason;
    err.push_back(r.metrics.max_abs_error[kX]);
  }
  EXPECT_NEAR(err[0] / err[1], 2.0, 0.15);
  EXPECT_NEAR(err[1] / err[2], 2.0, 0.15);
}

TEST(ClosedLoop, TaskIsmcOnPerfectModelStaysOnSurfaceAndTracks) {
  // Thesis G1, K, Kp, Kd with a boundary phi wide enough that the sampled
  // switching loop is stable (Ts K / (phi m) < 2 on every axis).
  test::SimRig rig(json{{"type", "ch5_fast"}});
  rig.setup.options.sample_period = 1e-4;
  rig.setup.options.horizon = 1.0;
  json params = test::thesis_task_ismc();
  params["phi"] = 1.0;
  const SimSummary r = rig.run("task_ismc", params);
  ASSERT_TRUE(r.ok()) << r.reason;
  for (int i = 0; i < 3; ++i) EXPECT_LT(r.metrics.max_abs_error[i], 1e-5) << kDofNames[i];
  ASSERT_TRUE(r.metrics.sliding.has_value());
  // s starts at 0 (integral surface) and only discretisation moves it: mean |s| < 1e-5.
  for (int i = 0; i < 6; ++i) EXPECT_LT(r.metrics.sliding->abs_integral[i], 1e-5) << kDofNames[i];
}

TEST(ClosedLoop, ThesisBoundaryLayerChattersAtHalfTheSampleRate) {
  // With phi = 0.01 the switching term is a gain K/phi on s, whose sampled
  // loop gain Ts K/(phi m) exceeds 2 on the rotational axes even at Ts =
  // 0.1 ms: s flips sign every sample with an amplitude far above phi, while
  // the pose error at the samples still looks perfect.
  test::SimRig rig(json{{"type", "ch5_fast"}});
  rig.setup.options.sample_period = 1e-4;
  rig.setup.options.horizon = 0.2;
  rig.setup.options.metrics.settle_time = 0.1;
  TraceRecorder trace;
  const SimSummary r = rig.run("task_ismc", test::thesis_task_ismc(), 1, &trace);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_LT(r.metrics.max_abs_error[kBeta], 1e-6);
  std::istringstream csv(trace.csv());
  std::string line;
  std::getline(csv, line);
  double prev = 0.0;
  int flips = 0, rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    const double t = std::stod(cells[0]), s_beta = std::stod(cells[29]);  // t, 6 ref, 6 pose, 6 e, 6 f, s_x..
    if (t > 0.1) {
      ++rows;
      EXPECT_GT(std::abs(s_beta), 5 * 0.01);  // phi = 0.01
      if (s_beta * prev < 0) ++flips;
    }
    prev = s_beta;
  }
  EXPECT_EQ(flips, rows);
  EXPECT_GT(r.metrics.effort.chattering, 1e8);  // N/s
}

TEST(ClosedLoop, Rk4AgreesWithTightCvode) {
  // Non-chattering cases (a chattering loop is sensitive to any perturbation).
  for (double load : {0.0, 200.0}) {
    test::SimRig rig(json{{"type", "ch5_fast"}}, load);
    rig.setup.options.sample_period = 1e-3;
    rig.setup.options.horizon = 2.0;
    rig.setup.friction = FrictionSpec{};
    rig.setup.disturbance_max = load > 0 ? 50.0 : 0.0;
    const json params = {{"kp", 4e4}, {"kd", 400}};
    const SimSummary fast = rig.run("computed_torque_pd", params, 3);
    rig.setup.options.integrator.method = IntegratorMethod::cvode_adams;
    rig.setup.options.integrator.rtol = 1e-11;
    rig.setup.options.integrator.atol = 1e-13;
    const SimSummary ref = rig.run("computed_torque_pd", params, 3);
    ASSERT_TRUE(fast.ok() && ref.ok());
    for (int i = 0; i < 6; ++i) {
      EXPECT_LT(rel_diff(fast.metrics.max_abs_error[i], ref.metrics.max_abs_error[i]), 1e-3) << kDofNames[i];
      EXPECT_LT(rel_diff(fast.metrics.rms_error[i], ref.metrics.rms_error[i]), 1e-3) << kDofNames[i];
    }
    EXPECT_LT(rel_diff(fast.metrics.effort.peak_force, ref.metrics.effort.peak_force), 1e-3);
    EXPECT_LT(rel_diff(fast.metrics.effort.chattering, ref.metrics.effort.chattering), 1e-3);
  }
}

TEST(ClosedLoop, TighterCvodeToleranceChangesMetricsByLessThanPointOnePercent) {
  test::SimRig rig(json{{"type", "ch5_fast"}}, 200.0);
  rig.setup.options.sample_period = 1e-3;
  rig.setup.options.horizon = 1.0;
  rig.setup.friction = FrictionSpec{};
  rig.setup.options.integrator.method = IntegratorMethod::cvode_adams;
  const json params = {{"g1", 200}, {"k", 2000}, {"kp", 4e4}, {"kd", 400}, {"phi", 0.5}};
  rig.setup.options.integrator.rtol = 1e-7;
  rig.setup.options.integrator.atol = 1e-9;
  const SimSummary a = rig.run("task_ismc", params);
  rig.setup.options.integrator.rtol = 1e-8;
  rig.setup.options.integrator.atol = 1e-10;
  const SimSummary b = rig.run("task_ismc", params);
  ASSERT_TRUE(a.ok() && b.ok());
  for (int i = 0; i < 6; ++i) EXPECT_LT(rel_diff(a.metrics.rms_error[i], b.metrics.rms_error[i]), 1e-3);
  EXPECT_LT(rel_diff(a.metrics.effort.rms_force, b.metrics.effort.rms_force), 1e-3);
}

TEST(ClosedLoop, SameSeedBitIdenticalOtherSeedDiffers) {
  test::SimRig rig(json{{"type", "ch5_fast"}}, 200.0);
  rig.setup.options.sample_period = 1e-3;
  rig.setup.options.horizon = 0.5;
  rig.setup.friction = FrictionSpec{};
  rig.setup.disturbance_max = 50.0;
  rig.setup.options.measurement.mode = MeasurementMode::legs;
  rig.setup.options.measurement.noise_std = 1e-6;
  const json a = save_value(rig.run("task_ismc", test::thesis_task_ismc(), 11).metrics);
  const json b = save_value(rig.run("task_ismc", test::thesis_task_ismc(), 11).metrics);
  const json c = save_value(rig.run("task_ismc", test::thesis_task_ismc(), 12).metrics);
  EXPECT_EQ(a.dump(), b.dump());
  EXPECT_NE(a.dump(), c.dump());
}

TEST(ClosedLoop, LegSensorModeConvergesToIdealAsTsShrinks) {
  // Without noise the FK estimate is exact; only the backward-difference
  // rates differ from the true ones, an O(Ts) effect.
  std::vector<double> gap;
  for (double ts : {1e-3, 5e-4}) {
    test::SimRig rig(json{{"type", "ch5_fast"}});
    rig.setup.options.sample_period = ts;
    rig.setup.options.horizon = 2.0;
    rig.setup.options.metrics.settle_time = 1.0;  // past the start-up transient
    const json params = {{"kp", 400}, {"kd", 40}};
    const SimSummary ideal = rig.run("computed_torque_pd", params);
    rig.setup.options.measurement.mode = MeasurementMode::legs;
    const SimSummary legs = rig.run("computed_torque_pd", params);
    ASSERT_TRUE(ideal.ok() && legs.ok()) << legs.reason;
    gap.push_back(std::abs(legs.metrics.max_abs_error[kX] - ideal.metrics.max_abs_error[kX]));
  }
  EXPECT_GT(gap[1], 0.0);
  EXPECT_NEAR(gap[0] / gap[1], 2.0, 0.4);
}

TEST(ClosedLoop, LeavingTheWorkspaceStopsEarlyWithReason) {
  test::SimRig rig(json{{"type", "step"}, {"dof", "z"}, {"size", 0.8}});
  rig.setup.initial_pose = rig.nominal.home_pose();
  rig.setup.options.sample_period = 1e-3;
  rig.setup.options.horizon = 2.0;
  const SimSummary r = rig.run("computed_torque_pd", {{"kp", 400}, {"kd", 40}});
  EXPECT_EQ(r.status, SimStatus::left_safety_box);
  EXPECT_LT(r.stop_time, 1.0);
  EXPECT_NE(r.reason.find("safety box"), std::string::npos);
  EXPECT_EQ(r.metrics.samples, r.samples);
}

TEST(ClosedLoop, UnstableGainsDivergeIntoAFinishedRun) {
  // kp Ts^2 >> 4: the sampled loop is unstable.
  test::SimRig rig(json{{"type", "ch5_fast"}});
  rig.setup.options.sample_period = 1e-3;
  rig.setup.options.horizon = 5.0;
  const SimSummary r = rig.run("computed_torque_pd", {{"kp", 1e8}, {"kd", 100}});
  EXPECT_FALSE(r.ok());
  EXPECT_LT(r.stop_time, 1.0);
  EXPECT_FALSE(r.reason.empty());
}

TEST(ClosedLoop, ThesisPresetsOrderedLikeTheThesisUnderLoad) {
  // ch5_fast, 200 kg + friction + 50 N disturbance: task-space ISMC better than
  // classical SMC better than PID on every axis (thesis ch. 5/6 comparisons).
  test::SimRig rig(json{{"type", "ch5_fast"}}, 200.0);
  rig.setup.options.sample_period = 1e-4;
  rig.setup.options.horizon = 1.5;
  rig.setup.friction = FrictionSpec{};
  rig.setup.disturbance_max = 50.0;
  const SimSummary ismc = rig.run("task_ismc", test::thesis_task_ismc());
  const SimSummary smc = rig.run("task_smc", {{"lambda", 200}, {"k", {3e5, 9e3, 3e5, 9e3, 9e3, 9e3}}, {"psi", 0.05}});
  const SimSummary pid = rig.run("pid", {{"kp", 1e6}, {"kd", 1e4}, {"ki", 1e3}});
  ASSERT_TRUE(ismc.ok() && smc.ok() && pid.ok());
  for (int i = 0; i < 6; ++i) {
    EXPECT_LT(ismc.metrics.max_abs_error[i], smc.metrics.max_abs_error[i]) << kDofNames[i];
    EXPECT_LT(smc.metrics.max_abs_error[i], pid.metrics.max_abs_error[i]) << kDofNames[i];
  }
}

TEST(ClosedLoop, IsmcG1ActsOnlyThroughDiscretisation) {
  // In continuous time G1 cancels from ds/dt (docs/simulation.md): with ideal
  // measurement its effect on the tracking error is a sampling effect and
  // shrinks with Ts. Compare G1 = 100 and 400 at Ts = 1 ms and 0.25 ms.
  std::vector<double> effect;
  for (double ts : {1e-3, 2.5e-4}) {
    test::SimRig rig(json{{"type", "ch5_fast"}}, 200.0);
    rig.setup.options.sample_period = ts;
    rig.setup.options.horizon = 1.0;
    rig.setup.friction = FrictionSpec{};
    json params = {{"k", 2000}, {"kp", 4e4}, {"kd", 400}, {"phi", 1.0}};
    params["g1"] = 100;
    const SimSummary low = rig.run("task_ismc", params);
    params["g1"] = 400;
    const SimSummary high = rig.run("task_ismc", params);
    ASSERT_TRUE(low.ok() && high.ok());
    effect.push_back(rel_diff(low.metrics.rms_error[kX], high.metrics.rms_error[kX]));
  }
  EXPECT_LT(effect[1], 0.5 * effect[0]);  // at least first order in Ts
}

TEST(ClosedLoop, BadOptionsAreInputErrors) {
  test::SimRig rig(json{{"type", "ch5_fast"}});
  rig.setup.options.sample_period = 0.0;
  EXPECT_THROW(rig.run("pid", {{"kp", 1}, {"kd", 1}}), InputError);
  rig.setup.options.sample_period = 0.01;
  rig.setup.options.horizon = 0.005;
  EXPECT_THROW(rig.run("pid", {{"kp", 1}, {"kd", 1}}), InputError);
  // A misspelt integrator cannot reach a simulation: it is refused where the
  // document is read (JsonFields.NamedEnumsAreParsedOnceAndRefusedAtTheirKey).
}

}  // namespace
}  // namespace sptune
