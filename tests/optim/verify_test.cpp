// The pieces of `sptune verify` against known values: the Clopper-Pearson
// interval, the percentile definition, the distributions' draws and checks,
// and what each uncertain parameter does to a case.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/config/input_error.hpp"
#include "lib/model/platform_dynamics.hpp"
#include "lib/scenario/prepared_scenario.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/verify/clopper_pearson.hpp"
#include "optim/verify/sample_statistics.hpp"
#include "optim/verify/uncertain_parameter.hpp"
#include "optim/verify/uncertainty_spec.hpp"

namespace sptune {
namespace {

using nlohmann::json;

TEST(ClopperPearson, MatchesKnownIntervals) {
  // 0 of n: [0, 1 - (a/2)^(1/n)]; 0 in 1000 -> 0.00368.
  const auto none = clopper_pearson(0, 1000);
  EXPECT_EQ(none[0], 0.0);
  EXPECT_NEAR(none[1], 1.0 - std::pow(0.025, 1.0 / 1000.0), 1e-12);
  EXPECT_NEAR(none[1], 0.00368, 5e-6);
  // n of n mirrors it.
  const auto all = clopper_pearson(1000, 1000);
  EXPECT_NEAR(all[0], std::pow(0.025, 1.0 / 1000.0), 1e-12);
  EXPECT_EQ(all[1], 1.0);
  // 5 of 100: [0.01643, 0.11284] (exact binomial tables).
  const auto five = clopper_pearson(5, 100);
  EXPECT_NEAR(five[0], 0.016431, 2e-6);
  EXPECT_NEAR(five[1], 0.112835, 2e-6);
  // The ends are where the binomial tail probabilities equal 2.5 %: 1 of 10.
  const auto one = clopper_pearson(1, 10);
  auto tail_at_least_1 = [](double p) { return 1.0 - std::pow(1.0 - p, 10); };
  auto tail_at_most_1 = [](double p) { return std::pow(1.0 - p, 10) + 10 * p * std::pow(1.0 - p, 9); };
  EXPECT_NEAR(tail_at_least_1(one[0]), 0.025, 1e-10);
  EXPECT_NEAR(tail_at_most_1(one[1]), 0.025, 1e-10);
  EXPECT_THROW(clopper_pearson(3, 2), std::invalid_argument);
}

TEST(SampleStatistics, PercentilesInterpolateLikeNumpy) {
  // numpy.percentile([1, 2, 3, 4, 5], [50, 95, 99]) = 3, 4.8, 4.96
  const SampleStatistics s = summarise({5, 3, 1, 4, 2, NAN});
  EXPECT_EQ(s.count, 5);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.p50, 3.0);
  EXPECT_DOUBLE_EQ(s.p95, 4.8);
  EXPECT_DOUBLE_EQ(s.p99, 4.96);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  EXPECT_TRUE(std::isnan(summarise({}).p95));
}

UncertaintySpec load_uncertainty(const json& doc) { return load_from_json<UncertaintySpec>(doc, JsonPath{"u.json", ""}); }

TEST(Distribution, DrawsStayInTheSupportWithTheRightMoments) {
  const auto u = load_uncertainty({{"parameters",
                                    {{"payload_com_x", {{"distribution", "normal"}, {"mean", 0.01}, {"std", 0.02},
                                                        {"min", -0.02}, {"max", 0.04}}},
                                     {"payload_mass", {{"distribution", "uniform"}, {"min", 100}, {"max", 300}}},
                                     {"computation_delay", {{"distribution", "choice"}, {"values", {0, 1}},
                                                            {"weights", {1, 3}}}}}}});
  RandomStream random(7);
  double sum_n = 0, sum_u = 0, ones = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double a = u.parameters.at("payload_com_x").draw(random);
    const double b = u.parameters.at("payload_mass").draw(random);
    const double c = u.parameters.at("computation_delay").draw(random);
    ASSERT_GE(a, -0.02);
    ASSERT_LE(a, 0.04);
    ASSERT_GE(b, 100);
    ASSERT_LE(b, 300);
    ASSERT_TRUE(c == 0 || c == 1);
    sum_n += a;
    sum_u += b;
    ones += c;
  }
  EXPECT_NEAR(sum_n / n, 0.01, 5e-4);  // truncated symmetrically about the mean
  EXPECT_NEAR(sum_u / n, 200, 2.0);
  EXPECT_NEAR(ones / n, 0.75, 0.015);
}

TEST(Distribution, NormalIsTruncatedToTheParametersRange) {
  auto u = load_uncertainty({{"parameters", {{"viscous_friction", {{"distribution", "normal"}, {"mean", 5}, {"std", 50}}}}}});
  EXPECT_EQ(u.parameters.at("viscous_friction").min, 0.0);  // friction cannot be negative
  RandomStream random(3);
  for (int i = 0; i < 5000; ++i) ASSERT_GE(u.parameters.at("viscous_friction").draw(random), 0.0);
}

void expect_input_error(const json& doc, const std::string& needle) {
  try {
    (void)load_uncertainty(doc);
    ADD_FAILURE() << "accepted " << doc.dump();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(Distribution, BadSpecificationsNameTheKey) {
  expect_input_error({{"parameters", {{"payload_mass", {{"distribution", "uniform"}, {"min", 250}, {"max", 100}}}}}},
                     "/parameters/payload_mass/min");
  expect_input_error({{"parameters", {{"payload_mass", {{"distribution", "normal"}, {"mean", 200}, {"std", -1}}}}}},
                     "/parameters/payload_mass/std");
  expect_input_error({{"parameters", {{"payload_mas", {{"distribution", "uniform"}, {"min", 1}, {"max", 2}}}}}},
                     "did you mean \"payload_mass\"");
  expect_input_error({{"parameters", {{"payload_mass", {{"distribution", "uniform"}, {"min", -5}, {"max", 2}}}}}},
                     "below the parameter's range");
  expect_input_error({{"parameters", {{"computation_delay", {{"distribution", "choice"}, {"values", {0, 0.5}}}}}}},
                     "not a whole number");
  expect_input_error({{"parameters", {{"payload_mass", {{"distribution", "gamma"}}}}}}, "unknown value \"gamma\"");
  expect_input_error({{"parameters", {{"payload_mass", {{"distribution", "choice"}, {"values", {1, 2}}, {"weights", {1}}}}}}},
                     "one weight per value");
}

TEST(UncertainParameter, PayloadMassKeepsTheRadiiOfGyrationAndZeroRemovesIt) {
  const ScenarioSpec s = embedded_scenario("verify");
  CaseSpec c = s.cases.at(0);
  ASSERT_TRUE(c.payload);
  apply_uncertain_value(s, c, "payload_mass", 100.0);
  EXPECT_DOUBLE_EQ(c.payload->mass, 100.0);
  EXPECT_DOUBLE_EQ(c.payload->inertia(0, 0), 12.5 / 2);
  apply_uncertain_value(s, c, "payload_com_y", 0.03);
  EXPECT_DOUBLE_EQ(c.payload->com.y(), 0.03);
  apply_uncertain_value(s, c, "payload_inertia_scale", 2.0);
  EXPECT_DOUBLE_EQ(c.payload->inertia(2, 2), 25.0);
  apply_uncertain_value(s, c, "payload_mass", 0.0);
  EXPECT_FALSE(c.payload);
  apply_uncertain_value(s, c, "payload_com_x", 0.03);  // no payload: nothing to move
  EXPECT_FALSE(c.payload);
  apply_uncertain_value(s, c, "viscous_friction", 80.0);
  EXPECT_DOUBLE_EQ(c.friction->viscous, 80.0);
  EXPECT_DOUBLE_EQ(c.friction->coulomb, s.actuators.friction.coulomb);  // the rest inherited
  apply_uncertain_value(s, c, "computation_delay", 1.0);
  EXPECT_EQ(c.computation_delay, 1);
}

TEST(UncertainParameter, MassScalesMakeThePlantHeavierThanTheModel) {
  const ScenarioSpec s = embedded_scenario("verify");
  CaseSpec c = s.cases.at(0);
  c.payload.reset();
  const PreparedCase model = prepare_case(s, c, JsonPath{"", "/cases/0"});
  apply_uncertain_value(s, c, "platform_mass_scale", 1.1);
  apply_uncertain_value(s, c, "leg_mass_scale", 1.1);
  const PreparedCase heavier = prepare_case(s, c, JsonPath{"", "/cases/0"});
  // At rest the leg forces hold the weight: 10 % more of every mass, 10 % more force.
  const Vec6 home = model.plant.home_pose();
  DynamicsData d0, d1;
  ASSERT_EQ(compute_dynamics(model.plant, home, Vec6::Zero(), d0), DynamicsStatus::ok);
  ASSERT_EQ(compute_dynamics(heavier.plant, home, Vec6::Zero(), d1), DynamicsStatus::ok);
  Vec6 f0, f1;
  ASSERT_TRUE(static_leg_forces(d0, f0));
  ASSERT_TRUE(static_leg_forces(d1, f1));
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(f1(i) / f0(i), 1.1, 1e-9) << "leg " << i;
  EXPECT_NEAR((d1.mass.diagonal().array() / d0.mass.diagonal().array()).maxCoeff(), 1.1, 1e-9);
}

}  // namespace
}  // namespace sptune
