// Forward-kinematics networks: deterministic training, a file that loads
// back bit for bit and refuses another platform or a damaged copy, the
// range check, and the hybrid estimate from a cold start.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <unistd.h>

#include "lib/config/input_error.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/model/leg_kinematics.hpp"
#include "lib/model/random_stream.hpp"
#include "lib/nn/fk_training.hpp"
#include "lib/nn/network_forward_kinematics.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "tests/nn/tiny_fk_training.hpp"

namespace sptune {
namespace {

Platform thesis_platform() { return Platform::from_spec(default_scenario().platform); }

// Trained once for the tests that need a usable network (about a second).
const FkNetwork& small_network() {
  static const FkNetwork net = [] {
    FkTrainingOptions o;
    o.hidden = {12};
    o.samples = 1500;
    o.test_samples = 300;
    o.max_evaluations = 1500;
    o.memory = 100;
    return train_fk_network(thesis_platform(), o);
  }();
  return net;
}

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("sptune-fk-" + std::to_string(::getpid()) + "-" + name);
}

TEST(FkNetwork, TrainingTwiceWithOneSeedGivesTheSameNetworkForAnyThreadCount) {
  const Platform p = thesis_platform();
  FkTrainingOptions o = test::tiny_fk_training();
  const FkNetwork a = train_fk_network(p, o);
  o.threads = 2;
  const FkNetwork b = train_fk_network(p, o);
  EXPECT_EQ(a.mlp().parameters(), b.mlp().parameters());
  EXPECT_EQ(a.legs_lower(), b.legs_lower());
  o.seed = 2;
  EXPECT_NE(a.mlp().parameters(), train_fk_network(p, o).mlp().parameters());
}

TEST(FkNetwork, SavedAndLoadedNetworkGivesBitIdenticalEstimates) {
  const FkNetwork& net = small_network();
  const auto path = temp_file("roundtrip.json");
  save_fk_network_file(net, path);
  const FkNetwork back = load_fk_network_file(path);
  std::filesystem::remove(path);
  EXPECT_EQ(back.mlp().parameters(), net.mlp().parameters());
  EXPECT_EQ(save_value(back.to_file()), save_value(net.to_file()));
  MlpWorkspace w1(net.mlp()), w2(back.mlp());
  RandomStream rng(4);
  const Platform p = thesis_platform();
  for (int k = 0; k < 50; ++k) {
    Vec6 pose;
    for (int i = 0; i < 6; ++i)
      pose(i) = p.workspace().lower(i) + (p.workspace().upper(i) - p.workspace().lower(i)) * rng.uniform();
    const Vec6 q = leg_lengths(p, pose);
    const Vec6 e1 = net.estimate(q, w1), e2 = back.estimate(q, w2);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(e1(i), e2(i));  // bit for bit
  }
}

TEST(FkNetwork, RefusesAPlatformWithAnotherGeometry) {
  const FkNetwork& net = small_network();
  EXPECT_NO_THROW(net.check_platform(thesis_platform(), "net.json"));
  PlatformSpec other = default_scenario().platform;
  other.base_joints.radius = 0.81;  // optional: set
  try {
    net.check_platform(Platform::from_spec(other), "net.json");
    FAIL() << "a network for another platform was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("net.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("another platform"), std::string::npos);
  }
  // Masses do not change forward kinematics: the same network serves.
  PlatformSpec heavier = default_scenario().platform;
  heavier.body.mass *= 2;
  EXPECT_NO_THROW(net.check_platform(Platform::from_spec(heavier), "net.json"));
}

TEST(FkNetwork, DamagedFilesAreRefusedWithTheirPlace) {
  const auto good = save_value(small_network().to_file());
  const std::string text = good.dump();
  const auto path = temp_file("damaged.json");
  auto refused = [&](const std::string& contents, const std::string& expected) {
    { std::ofstream(path, std::ios::binary) << contents; }
    try {
      load_fk_network_file(path);
      ADD_FAILURE() << "accepted: " << expected;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  refused(text.substr(0, text.size() / 2), "malformed JSON");  // truncated
  auto j = good;
  j["parameters"].erase(j["parameters"].begin());
  refused(j.dump(), "/parameters");
  j = good;
  j["layers"] = {6, 12, 5};
  refused(j.dump(), "/layers");
  j = good;
  j["schema_version"] = 2;
  refused(j.dump(), "/schema_version");
  j = good;
  j["input_scale"][0] = 0.0;
  refused(j.dump(), "/input_scale");
  j = good;
  j["weights"] = 1;
  refused(j.dump(), "weights");
  std::filesystem::remove(path);
  EXPECT_THROW(load_fk_network_file(path), InputError);  // missing
}

TEST(FkNetwork, LegsOutsideTheTrainingRangeAreFlaggedNotEstimated) {
  const FkNetwork& net = small_network();
  const Platform p = thesis_platform();
  Vec6 q = leg_lengths(p, p.home_pose());
  EXPECT_EQ(net.leg_out_of_range(q), -1);
  q(3) = net.legs_upper()(3) + 1e-3;
  EXPECT_EQ(net.leg_out_of_range(q), 3);
  q(3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(net.leg_out_of_range(q), 3);
  LegKinematics k;
  MlpWorkspace ws(net.mlp());
  const NetworkFkResult r = network_forward_kinematics(p, net, FkMethod::hybrid, q, FkOptions{}, k, ws);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.leg_out_of_range, 3);
  // The whole workspace, corners included, is inside the range.
  for (int corner = 0; corner < 64; ++corner) {
    Vec6 pose;
    for (int i = 0; i < 6; ++i) pose(i) = (corner >> i & 1) ? p.workspace().upper(i) : p.workspace().lower(i);
    EXPECT_EQ(net.leg_out_of_range(leg_lengths(p, pose)), -1) << "corner " << corner;
  }
}

TEST(FkNetwork, HybridReachesTheTruePoseFromAColdStart) {
  // Even a small, briefly trained network lands close enough for Newton's
  // quadratic convergence; from the home pose Newton needs more steps.
  const FkNetwork& net = small_network();
  const Platform p = thesis_platform();
  ASSERT_LT(net.training()->test_max_position_error, 0.02);
  LegKinematics k;
  MlpWorkspace ws(net.mlp());
  RandomStream rng(8);
  FkOptions o;
  o.max_iterations = 4;
  int hybrid_iterations = 0, home_iterations = 0;
  for (int n = 0; n < 200; ++n) {
    Vec6 pose;
    for (int i = 0; i < 6; ++i)
      pose(i) = p.workspace().lower(i) + (p.workspace().upper(i) - p.workspace().lower(i)) * rng.uniform();
    const Vec6 q = leg_lengths(p, pose);
    const NetworkFkResult r = network_forward_kinematics(p, net, FkMethod::hybrid, q, o, k, ws);
    ASSERT_TRUE(r.ok()) << "pose " << n << ": " << to_string(r.fk.status);
    EXPECT_LT((r.fk.pose - pose).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_GT((r.network_pose - pose).cwiseAbs().maxCoeff(), 1e-7);  // the network alone is not exact
    hybrid_iterations += r.fk.iterations;
    home_iterations += solve_forward_kinematics(p, q, p.home_pose(), FkOptions{}, k).iterations;
  }
  EXPECT_LT(hybrid_iterations, home_iterations);
}

TEST(FkNetwork, TrainingOptionsOutOfRangeAreRefusedByName) {
  FkTrainingOptions o = test::tiny_fk_training();
  o.hidden = {0};
  EXPECT_THROW(o.validate(), InputError);
  o = test::tiny_fk_training();
  o.sampling = "sobol";
  EXPECT_THROW(o.validate(), InputError);
  o = test::tiny_fk_training();
  o.samples = 3;
  EXPECT_THROW(train_fk_network(thesis_platform(), o), InputError);
}

TEST(FkDataSet, LatinHypercubeHasOneSamplePerStratumInEveryCoordinate) {
  const Platform p = thesis_platform();
  const Vec6 lo = p.workspace().lower, hi = p.workspace().upper;
  const int n = 97;
  const FkDataSet d = sample_fk_data(p, lo, hi, n, "latin_hypercube", 5);
  for (int i = 0; i < 6; ++i) {
    std::vector<int> count(n, 0);
    for (int k = 0; k < n; ++k) ++count[static_cast<std::size_t>((d.poses(i, k) - lo(i)) / (hi(i) - lo(i)) * n)];
    for (int s = 0; s < n; ++s) EXPECT_EQ(count[static_cast<std::size_t>(s)], 1) << "coordinate " << i;
  }
  for (int k = 0; k < n; ++k) EXPECT_EQ(d.legs.col(k), leg_lengths(p, d.poses.col(k)));
}

}  // namespace
}  // namespace sptune
