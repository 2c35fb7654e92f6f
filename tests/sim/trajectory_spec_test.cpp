#include "lib/sim/trajectory_spec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lib/config/json_loader.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/config/json_schema.hpp"

namespace sptune {
namespace {

Vec6 thesis_home() { return (Vec6() << 0, 0, 1.563, 0, 0, 0).finished(); }

TrajectorySpec load(const char* text) {
  return load_from_json<TrajectorySpec>(nlohmann::json::parse(text), JsonPath{"t.json", "/trajectory"});
}

std::string load_error(const char* text) {
  try {
    load(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string make_error(const TrajectorySpec& spec) {
  try {
    make_trajectory(spec, thesis_home());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TrajectorySpec, EveryTypeLoadsWithDefaults) {
  for (const char* text : {R"({"type":"ch5_fast"})", R"({"type":"ch5_circle"})", R"({"type":"helix"})",
                           R"({"type":"step"})", R"({"type":"custom","times":[0,1],"poses":[[0,0,1.5,0,0,0],[0,0,1.6,0,0,0]]})"}) {
    const auto tr = make_trajectory(load(text), thesis_home());
    ASSERT_NE(tr, nullptr) << text;
    EXPECT_TRUE(tr->at(0.5).pose.allFinite()) << text;
  }
  // The factory builds what the type names.
  const auto fast = make_trajectory(load(R"({"type":"ch5_fast"})"), thesis_home());
  EXPECT_EQ(fast->at(0.7).pose, Ch5Trajectory(ch5_fast_shape(), thesis_home()).at(0.7).pose);
  const auto step = make_trajectory(load(R"({"type":"step"})"), thesis_home());
  EXPECT_NEAR(step->at(1.0).pose(kZ), 1.563 + StepParams{}.size, 1e-15);
}

TEST(TrajectorySpec, ParametersReachTheTrajectory) {
  const TrajectorySpec s = load(R"({"type":"helix","radius":0.1,"omega":4,"heave_height":-0.1})");
  const HelixParams p = s.helix_params();
  EXPECT_EQ(p.radius, 0.1);
  EXPECT_EQ(p.omega, 4.0);
  EXPECT_EQ(p.heave_duration, HelixParams{}.heave_duration);
  const auto tr = make_trajectory(s, thesis_home());
  EXPECT_NEAR(std::hypot(tr->at(5.0).pose(kX), tr->at(5.0).pose(kY)), 0.1, 1e-15);
  EXPECT_NEAR(tr->at(5.0).pose(kZ), 1.463, 1e-15);

  const auto step = make_trajectory(
      load(R"({"type":"step","dof":"gamma","size":-0.02,"start":0.5,"filter_time_constant":0.01})"), thesis_home());
  EXPECT_EQ(step->at(0.4).pose(kGamma), 0.0);
  EXPECT_NEAR(step->at(0.5 + 0.01).pose(kGamma), -0.02 * (1 - 2 / std::exp(1.0)), 1e-15);

  const TrajectorySpec c = load(R"({"type":"ch5_circle","beta0":0.1})");
  EXPECT_EQ(c.ch5_circle_params().beta0, 0.1);
  EXPECT_EQ(c.ch5_circle_params().gamma0, std::numbers::pi / 18);
}

TEST(TrajectorySpec, UnknownTypeSuggestsTheClosest) {
  EXPECT_EQ(load_error(R"({"type":"helx"})"),
            "t.json: /trajectory/type: unknown trajectory type \"helx\" (did you mean \"helix\"?); allowed: "
            "ch5_fast, ch5_circle, helix, step, custom, circle, csv");
  EXPECT_EQ(load_error(R"({"type":"spiral"})"),
            "t.json: /trajectory/type: unknown trajectory type \"spiral\"; allowed: ch5_fast, ch5_circle, helix, step, "
            "custom, circle, csv");
  EXPECT_EQ(load_error(R"({"radius":1})"), "t.json: /trajectory: missing required key \"type\" (ch5_fast, ch5_circle, "
                                            "helix, step, custom, circle or csv)");
}

TEST(TrajectorySpec, RejectsParametersOfAnotherType) {
  EXPECT_EQ(load_error(R"({"type":"step","size":0.01,"radius":0.1})"),
            "t.json: /trajectory/radius: \"radius\" is a parameter of trajectory type \"helix\", not of \"step\" "
            "(its parameters: dof, size, start, filter_time_constant)");
  EXPECT_EQ(load_error(R"({"type":"ch5_fast","beta0":0.1})"),
            "t.json: /trajectory/beta0: \"beta0\" is a parameter of trajectory type \"ch5_circle\", not of "
            "\"ch5_fast\" (ch5_fast takes no parameters)");
  EXPECT_NE(load_error(R"({"type":"helix","times":[0,1]})").find("\"times\" is a parameter of trajectory type \"custom\""),
            std::string::npos);
  // A key no type has is the loader's unknown-key error, with its suggestion.
  EXPECT_NE(load_error(R"({"type":"helix","radus":0.1})").find("unknown key \"radus\" (did you mean \"radius\"?)"),
            std::string::npos);
}

TEST(TrajectorySpec, RejectsOutOfRangeValues) {
  EXPECT_EQ(load_error(R"({"type":"helix","radius":-0.1})"),
            "t.json: /trajectory/radius: value -0.1 out of range: must be in [0, 1] m");
  EXPECT_EQ(load_error(R"({"type":"helix","heave_duration":0})"),
            "t.json: /trajectory/heave_duration: value 0 out of range: must be > 0 s");
  EXPECT_NE(load_error(R"({"type":"ch5_circle","gamma0":1.0})").find("/trajectory/gamma0: value 1 out of range"),
            std::string::npos);
  EXPECT_EQ(load_error(R"({"type":"step","dof":"zz"})"),
            "t.json: /trajectory/dof: unknown DOF \"zz\" (did you mean \"z\"?); allowed: x, y, z, alpha, beta, gamma");
  // Specs built in code get the same checks from the factory.
  TrajectorySpec s;
  s.type = "helix";
  s.ramp_duration = -1.0;
  EXPECT_EQ(make_error(s), "/ramp_duration: value -1 out of range: must be > 0 s");
  s.ramp_duration.reset();
  s.omega = std::nan("");
  EXPECT_EQ(make_error(s), "/omega: value nan out of range: must be a finite number rad/s");
}

TEST(TrajectorySpec, CustomPointsAreChecked) {
  EXPECT_EQ(load_error(R"({"type":"custom","times":[0,0.2,0.1],"poses":[[0,0,1,0,0,0],[0,0,1,0,0,0],[0,0,1,0,0,0]]})"),
            "t.json: /trajectory/times: times must be strictly increasing: times[2] = 0.1 is not after times[1] = 0.2");
  EXPECT_EQ(load_error(R"({"type":"custom","times":[0,1,2],"poses":[[0,0,1,0,0,0],[0,0,1,0,0,0]]})"),
            "t.json: /trajectory/poses: need one pose per time: 3 times but 2 poses");
  EXPECT_EQ(load_error(R"({"type":"custom","times":[0,1],"poses":[[0,0,1,0,0,0],[0,0,1,0,0]]})"),
            "t.json: /trajectory/poses/1: expected an array of 6 items, got an array of 5 items");
  EXPECT_EQ(load_error(R"({"type":"custom","times":[0],"poses":[[0,0,1,0,0,0]]})"),
            "t.json: /trajectory/times: need at least 2 points, got 1");
  EXPECT_EQ(load_error(R"({"type":"custom","times":[0,1]})"),
            "t.json: /trajectory: trajectory type \"custom\" needs \"poses\"");
  EXPECT_EQ(load_error(R"({"type":"custom","times":[0,"1"],"poses":[]})"),
            "t.json: /trajectory/times/1: expected a number, got a string");
}

TEST(TrajectorySpec, SavesAndLoadsBack) {
  const TrajectorySpec s = load(R"({"type":"custom","times":[0,0.5],"poses":[[0,0,1.5,0,0,0],[0.1,0,1.5,0,0,0.01]]})");
  const nlohmann::json j = save_value(s);
  EXPECT_EQ(j, nlohmann::json::parse(R"({"type":"custom","times":[0.0,0.5],"poses":[[0,0,1.5,0,0,0],[0.1,0,1.5,0,0,0.01]]})"));
  const TrajectorySpec back = load_from_json<TrajectorySpec>(j, {});
  EXPECT_EQ(back.times, s.times);
  EXPECT_EQ(back.poses, s.poses);
  EXPECT_EQ(back.custom_params().poses[1], (Vec6() << 0.1, 0, 1.5, 0, 0, 0.01).finished());
  const nlohmann::json schema = schema_of<TrajectorySpec>({});
  EXPECT_EQ(schema["required"], nlohmann::json::array({"type"}));
  EXPECT_EQ(schema["properties"]["radius"]["maximum"], 1.0);
  EXPECT_EQ(schema["properties"]["poses"]["items"]["maxItems"], 6);
}

}  // namespace
}  // namespace sptune
