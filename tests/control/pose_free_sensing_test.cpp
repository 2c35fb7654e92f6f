// Controllers that do not read the pose (Controller::uses_measured_pose) run
// on leg sensors without forward kinematics: in `legs` mode the loop passes
// NaN for the pose and the forces are the same as with the FK estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/control/sim_rig.hpp"

namespace sptune {
namespace {

using nlohmann::json;

// What the wrapped controller was given and what it commanded, per sample.
struct SampleLog {
  std::vector<Vec6> forces;
  long finite_poses = 0, nan_poses = 0;
};

// Forwards to `inner` but reports `uses_pose` as its need for the pose.
class PoseNeed final : public Controller {
 public:
  PoseNeed(Controller& inner, bool uses_pose, SampleLog& log) : inner_(inner), uses_pose_(uses_pose), log_(log) {}
  std::string_view type() const override { return inner_.type(); }
  bool uses_joint_reference() const override { return inner_.uses_joint_reference(); }
  bool uses_measured_pose() const override { return uses_pose_; }

 private:
  void do_reset(const ControllerInput& in) override { inner_.reset(in); }
  ControlStatus do_compute(const ControllerInput& in, ControllerOutput& out) override {
    const bool finite = in.pose.allFinite() && in.rate.allFinite();
    const bool nan = in.pose.array().isNaN().all() && in.rate.array().isNaN().all();
    log_.finite_poses += finite;
    log_.nan_poses += nan;
    // The inner controller checks its own inputs; a NaN pose is what it
    // declared it can take.
    const ControlStatus s = inner_.compute(in, out);
    log_.forces.push_back(out.forces);
    return s;
  }
  Controller& inner_;
  bool uses_pose_;
  SampleLog& log_;
};

// The loaded ch5_fast case on noisy, quantised leg sensors at Ts = 1 ms.
struct LegsRun {
  SimSummary summary;
  SampleLog log;
};

LegsRun run_legs(const std::string& type, const json& params, bool report_uses_pose) {
  test::SimRig rig(json{{"type", "ch5_fast"}}, 200.0);
  rig.setup.options.sample_period = 1e-3;
  rig.setup.options.horizon = 1.0;
  rig.setup.options.measurement = {.mode = MeasurementMode::legs, .noise_std = 2e-6, .quantum = 1e-6, .derivative_filter = 2e-3};
  auto inner = make_controller({type, params}, rig.nominal, {});
  LegsRun r;
  PoseNeed wrapped(*inner, report_uses_pose, r.log);
  ClosedLoopSimulator sim;
  r.summary = sim.run(rig.setup, wrapped, 7);
  return r;
}

const json kHybrid = {{"lambda1", 100}, {"lambda3", 50}, {"k", 500}, {"psi", 0.05}, {"c", 1}, {"mu", 1}};

TEST(PoseFreeSensing, HybridForcesBitIdenticalWithAndWithoutForwardKinematics) {
  const LegsRun with_fk = run_legs("hybrid_sync_smc", kHybrid, true);
  const LegsRun without_fk = run_legs("hybrid_sync_smc", kHybrid, false);
  ASSERT_TRUE(with_fk.summary.ok()) << with_fk.summary.reason;
  ASSERT_TRUE(without_fk.summary.ok()) << without_fk.summary.reason;
  // The first run did estimate the pose, the second never did.
  EXPECT_EQ(with_fk.log.finite_poses, with_fk.summary.samples);
  EXPECT_EQ(without_fk.log.nan_poses, without_fk.summary.samples);
  ASSERT_EQ(with_fk.log.forces.size(), without_fk.log.forces.size());
  for (std::size_t i = 0; i < with_fk.log.forces.size(); ++i)
    ASSERT_EQ(with_fk.log.forces[i], without_fk.log.forces[i]) << "sample " << i;
  // Metrics come from the true pose either way.
  for (int d = 0; d < 6; ++d)
    EXPECT_EQ(with_fk.summary.metrics.max_abs_error[d], without_fk.summary.metrics.max_abs_error[d]);
}

TEST(PoseFreeSensing, ControllersThatDeclareNoPoseGetNoEstimate) {
  // For each controller that declares it does not read the pose, the loop must
  // give it NaN (no FK ran), and it must still complete on NaN.
  const struct {
    const char* type;
    json params;
  } cases[] = {{"hybrid_sync_smc", kHybrid}, {"pid", {{"kp", 2e5}, {"kd", 4e3}, {"ki", 1e5}}}};
  for (const auto& c : cases) {
    test::SimRig rig(json{{"type", "ch5_fast"}});
    auto controller = make_controller({c.type, c.params}, rig.nominal, {});
    ASSERT_FALSE(controller->uses_measured_pose()) << c.type;
    const LegsRun r = run_legs(c.type, c.params, false);
    EXPECT_TRUE(r.summary.ok()) << c.type << ": " << r.summary.reason;
    EXPECT_GT(r.summary.samples, 0);
    EXPECT_EQ(r.log.nan_poses, r.summary.samples) << c.type;
    EXPECT_EQ(r.log.finite_poses, 0) << c.type;
  }
}

TEST(PoseFreeSensing, AControllerThatReadsThePoseCannotDeclareOtherwise) {
  // The NaN makes a wrong declaration fail at the first sample instead of
  // silently using a stale or fake pose; the controllers whose model runs at
  // the pose (task-space laws, joint ISMC) therefore declare they read it.
  const struct {
    const char* type;
    json params;
  } cases[] = {{"task_ismc", test::thesis_task_ismc()},
               {"joint_ismc", {{"gs1", 100}, {"kp", 4e4}, {"kd", 400}, {"k", 500}}},
               {"computed_torque_pd", {{"kp", 400}, {"kd", 40}}}};
  for (const auto& c : cases) {
    test::SimRig rig(json{{"type", "ch5_fast"}});
    EXPECT_TRUE(make_controller({c.type, c.params}, rig.nominal, {})->uses_measured_pose()) << c.type;
    const LegsRun lying = run_legs(c.type, c.params, false);
    EXPECT_EQ(lying.summary.status, SimStatus::controller_failure) << c.type;
    EXPECT_EQ(lying.summary.samples, 0) << c.type;
    const LegsRun honest = run_legs(c.type, c.params, true);
    EXPECT_GT(honest.summary.samples, 0) << c.type;
  }
}

}  // namespace
}  // namespace sptune
