// The leg sensor's network modes: legs_nn gives the network's estimate,
// legs_hybrid the exact pose, and a leg outside the network's range falls
// back to warm-started Newton-Raphson with the reason counted.
#include <gtest/gtest.h>

#include <memory>

#include "lib/config/input_error.hpp"
#include "lib/model/leg_kinematics.hpp"
#include "lib/nn/fk_training.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "lib/sim/leg_sensor.hpp"

namespace sptune {
namespace {

const Platform& platform() {
  static const Platform p = Platform::from_spec(default_scenario().platform);
  return p;
}

std::shared_ptr<const FkNetwork> network() {
  static const auto net = [] {
    FkTrainingOptions o;
    o.hidden = {10};
    o.samples = 800;
    o.test_samples = 100;
    o.max_evaluations = 400;
    o.widen = 0.0;  // the range ends at the workspace
    return std::make_shared<const FkNetwork>(train_fk_network(platform(), o));
  }();
  return net;
}

MeasurementSpec network_mode(MeasurementMode mode) {
  MeasurementSpec m;
  m.mode = mode;
  m.network = "net.json";
  m.fk_network = network();
  return m;
}

TEST(LegSensorNetwork, NetworkModeGivesTheNetworkEstimateAndHybridTheExactPose) {
  LegSensor nn(network_mode(MeasurementMode::legs_nn), platform(), 1e-3, 1), hybrid(network_mode(MeasurementMode::legs_hybrid), platform(), 1e-3, 1);
  ControllerInput a, b;
  Vec6 pose = platform().home_pose();
  for (int k = 0; k < 20; ++k) {
    pose(0) = 0.05 * std::sin(0.1 * k);
    pose(4) = 0.08 * std::cos(0.1 * k);
    ASSERT_TRUE(nn.measure(pose, Vec6::Zero(), k == 0, a)) << nn.error();
    ASSERT_TRUE(hybrid.measure(pose, Vec6::Zero(), k == 0, b)) << hybrid.error();
    MlpWorkspace ws(network()->mlp());
    EXPECT_EQ(a.pose, network()->estimate(leg_lengths(platform(), pose), ws));
    EXPECT_LT((b.pose - pose).cwiseAbs().maxCoeff(), 1e-9);
  }
  const auto m = hybrid.sensing_metrics();
  ASSERT_TRUE(m);
  EXPECT_EQ(m->method, "hybrid");
  EXPECT_EQ(m->estimates, 20);
  EXPECT_EQ(m->fallbacks, 0);
  EXPECT_GT(m->newton_iterations, 0);
  EXPECT_EQ(nn.sensing_metrics()->newton_iterations, 0);
  EXPECT_GT(nn.sensing_metrics()->max_position_error, 1e-7);  // a network alone is not exact
}

TEST(LegSensorNetwork, LegsOutsideTheNetworksRangeFallBackToNewtonAndAreCounted) {
  LegSensor s(network_mode(MeasurementMode::legs_hybrid), platform(), 1e-3, 1);
  ControllerInput in;
  Vec6 pose = platform().home_pose();
  ASSERT_TRUE(s.measure(pose, Vec6::Zero(), true, in));
  for (int k = 1; k <= 80; ++k) {  // up to 40 cm above the workspace: outside the training range
    pose(2) = platform().workspace().upper(2) + 5e-3 * k;
    ASSERT_TRUE(s.measure(pose, Vec6::Zero(), false, in)) << s.error();
    EXPECT_LT((in.pose - pose).cwiseAbs().maxCoeff(), 1e-9);
  }
  const auto m = s.sensing_metrics();
  ASSERT_TRUE(m);
  EXPECT_GT(m->fallbacks, 0);
  EXPECT_EQ(m->fallbacks, m->fallback_out_of_range);
  EXPECT_EQ(m->fallback_newton_failed, 0);
  EXPECT_LT(m->max_position_error, 1e-9);
}

TEST(LegSensorNetwork, ANetworkForAnotherPlatformIsRefused) {
  PlatformSpec other = default_scenario().platform;
  other.platform_joints.radius = 0.45;
  const Platform p = Platform::from_spec(other);
  EXPECT_THROW(LegSensor(network_mode(MeasurementMode::legs_hybrid), p, 1e-3, 1), InputError);
  MeasurementSpec missing = network_mode(MeasurementMode::legs_nn);
  missing.fk_network.reset();
  EXPECT_THROW(LegSensor(missing, platform(), 1e-3, 1), InputError);
}

}  // namespace
}  // namespace sptune
