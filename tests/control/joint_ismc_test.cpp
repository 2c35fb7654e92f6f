// The joint-space ISMC's friction compensation: it adds exactly the friction
// (5.64) of the measured leg rates, in the plant's smoothed form, and
// nothing when its coefficients are zero.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/config/input_error.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/model/friction.hpp"
#include "lib/model/leg_kinematics.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "lib/sim/trajectory_spec.hpp"

namespace sptune {
namespace {

using nlohmann::json;

ControllerInput input_on(const Platform& p, const Trajectory& trajectory, double t, const Vec6& leg_rates) {
  LegKinematics k;
  ControllerInput in;
  in.ts = 1e-4;
  in.t = t;
  in.ref = trajectory.at(t);
  compute_leg_kinematics(p, in.ref.pose, k);
  in.legs_ref = k.lengths;
  in.leg_rates_ref = k.jacobian * in.ref.rate;
  in.leg_acc_ref = k.jacobian * in.ref.acc + leg_bias_accelerations(k, in.ref.pose, in.ref.rate);
  in.legs = in.legs_ref - Vec6::Constant(1e-4);
  in.leg_rates = leg_rates;
  in.pose = in.ref.pose;
  in.rate = in.ref.rate;
  return in;
}

Vec6 first_forces(const json& params, const Platform& p, const ControllerInput& in) {
  auto c = make_controller({"joint_ismc", params}, p, {});
  EXPECT_EQ(c->reset(in), ControlStatus::ok);
  ControllerOutput out;
  EXPECT_EQ(c->compute(in, out), ControlStatus::ok);
  return out.forces;
}

TEST(JointIsmc, FrictionCompensationAddsThePlantFrictionOfTheMeasuredLegRates) {
  const Platform p = Platform::from_spec(default_scenario().platform);
  const auto trajectory = make_trajectory(load_from_json<TrajectorySpec>(json{{"type", "ch5_fast"}}, {}), p.home_pose());
  const json plain = {{"gs1", 1000}, {"kp", 4e4}, {"kd", 400}, {"k", 6000}, {"phi", 0.01}};
  json compensated = plain;
  compensated["friction_viscous"] = 50.0;
  compensated["friction_coulomb"] = 20.0;
  // Rates from creeping (inside the Coulomb smoothing) to fast, both signs.
  const Vec6 rates = (Vec6() << 0.3, -0.3, 2e-4, -5e-4, 0.0, 1.2).finished();
  const ControllerInput in = input_on(p, *trajectory, 0.7, rates);
  const Vec6 added = first_forces(compensated, p, in) - first_forces(plain, p, in);
  const Vec6 expected = friction_forces(FrictionSpec{50.0, 20.0}, rates);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(added(i), expected(i), 1e-9 * (1.0 + std::abs(expected(i)))) << "leg " << i;
  for (int i : {0, 1, 2, 3, 5}) EXPECT_GT(std::abs(added(i)), 0.0) << "leg " << i;
  EXPECT_EQ(added(4), 0.0);  // a leg at rest gets no compensation

  json zero = plain;
  zero["friction_viscous"] = 0.0;
  zero["friction_coulomb"] = 0.0;
  EXPECT_EQ(first_forces(zero, p, in), first_forces(plain, p, in));
}

TEST(JointIsmc, NegativeFrictionCompensationIsAnInputError) {
  const Platform p = Platform::from_spec(default_scenario().platform);
  const json bad = {{"gs1", 1000}, {"kp", 4e4}, {"kd", 400}, {"k", 6000}, {"friction_coulomb", -1.0}};
  try {
    (void)make_controller({"joint_ismc", bad}, p, {});
    FAIL() << "accepted a negative Coulomb coefficient";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("friction_coulomb"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sptune
