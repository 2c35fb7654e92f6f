// The circle trajectory (radius, speed, plane, analytic derivatives, C² at
// its start), the recorded-trajectory CSV reader (rows, header, errors that
// name the line), linear interpolation, and both types through a scenario.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "lib/config/input_error.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/scenario/prepared_scenario.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "lib/sim/circle_trajectory.hpp"
#include "lib/sim/pose_table.hpp"
#include "lib/sim/trajectory_spec.hpp"
#include "tests/sim/trajectory_checks.hpp"

namespace sptune {
namespace {

Vec6 home() { return (Vec6() << 0, 0, 1.563, 0, 0, 0).finished(); }

TEST(Circle, ReachesItsRadiusAndSpeedInItsPlane) {
  const double w = 2 * std::numbers::pi * 1.0;
  for (const auto& [plane, a, b] : {std::tuple{"xy", kX, kY}, std::tuple{"xz", kX, kZ}, std::tuple{"yz", kY, kZ}}) {
    const CircleTrajectory tr({.radius = 0.02, .frequency = 1.0, .plane = plane, .ramp_duration = 0.5}, home());
    for (double t : {0.5, 0.77, 1.9, 4.0}) {
      const Reference r = tr.at(t);
      const Vec6 d = r.pose - home();
      EXPECT_NEAR(std::hypot(d(a), d(b)), 0.02, 1e-15) << plane;
      EXPECT_NEAR(std::hypot(r.rate(a), r.rate(b)), 0.02 * w, 1e-14) << plane;
      EXPECT_NEAR(std::hypot(r.acc(a), r.acc(b)), 0.02 * w * w, 1e-12) << plane;
      EXPECT_NEAR(d(a), 0.02 * std::sin(w * t), 1e-15);
      for (int i = 0; i < 6; ++i)
        if (i != a && i != b) EXPECT_EQ(d(i), 0.0) << plane << " dof " << i;
    }
  }
}

TEST(Circle, StartsAtHomeAtRestC2AndAnalytic) {
  const CircleTrajectory tr({.radius = 0.05, .frequency = -0.7, .plane = "xy", .ramp_duration = 0.8}, home());
  EXPECT_EQ(tr.at(0.0).pose, home());
  EXPECT_EQ(tr.at(0.0).rate, Vec6::Zero());
  for (double t : {0.0, 0.8}) testing::expect_continuous_at(tr, t);
  for (double t = 0.013; t < 4.0; t += 0.0731) testing::expect_derivatives_match(tr, t);
}

TEST(Circle, BadParametersNameTheKey) {
  for (const auto& [json, key] : {std::pair{R"({"type": "circle", "plane": "xw"})", "plane"},
                                  std::pair{R"({"type": "circle", "ramp_duration": 0})", "ramp_duration"},
                                  std::pair{R"({"type": "circle", "heave_height": 0.1})", "heave_height"}}) {
    try {
      (void)make_trajectory(load_from_json<TrajectorySpec>(nlohmann::json::parse(json), JsonPath{"s.json", "/t"}), home());
      ADD_FAILURE() << json;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  // radius and ramp_duration are shared with helix: accepted for a circle.
  EXPECT_NO_THROW((void)make_trajectory(
      load_from_json<TrajectorySpec>(nlohmann::json::parse(R"({"type": "circle", "radius": 0.02, "ramp_duration": 1})"), {}),
      home()));
}

TEST(PoseTable, ReadsRowsWithOrWithoutAHeader) {
  const CustomParams p = read_pose_table("# recorded\nt,x,y,z,alpha,beta,gamma\n0, 0,0,1.5,0,0,0\n\n0.5,0.01,0,1.5,0,0,0.1\r\n", "r.csv");
  ASSERT_EQ(p.times.size(), 2u);
  EXPECT_EQ(p.times[1], 0.5);
  EXPECT_EQ(p.poses[1](kGamma), 0.1);
  EXPECT_EQ(read_pose_table("0,0,0,1.5,0,0,0\n1,0,0,1.6,0,0,0", "r.csv").poses[1](kZ), 1.6);
}

TEST(PoseTable, ErrorsNameTheFileAndLine) {
  const auto message = [](const char* text) {
    try {
      (void)read_pose_table(text, "r.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("0,0,0,1.5,0,0,0\n1,0,0,1.5,0,0\n"),
            "r.csv:2: expected 7 numbers (t, x, y, z, alpha, beta, gamma), got 6 cells");
  EXPECT_EQ(message("0,0,0,1.5,0,0,0\n1,0,0,abc,0,0,0\n"), "r.csv:2: column 4 (z): \"abc\" is not a finite number");
  EXPECT_NE(message("0,0,0,1.5,0,0,0\n0,0,0,1.5,0,0,0\n").find("r.csv:2: times must be strictly increasing"),
            std::string::npos);
  EXPECT_NE(message("t,x,y,z,roll,pitch,yaw\n").find("r.csv:1: the header must name"), std::string::npos);
  EXPECT_EQ(message("0,0,0,1.5,0,0,0\n"), "r.csv: need at least 2 rows of t, x, y, z, alpha, beta, gamma, got 1");
  EXPECT_NE(message("0,0,0,1.5,0,0,nan\n1,0,0,1.5,0,0,0").find("not a finite number"), std::string::npos);
}

TEST(Custom, LinearInterpolationHasTheSegmentSlopes) {
  CustomParams p;
  p.times = {0.0, 1.0, 3.0};
  p.poses = {home(), home() + 0.1 * Vec6::Unit(kX), home()};
  p.linear = true;
  const CustomTrajectory tr(p);
  EXPECT_NEAR(tr.at(0.25).pose(kX), 0.025, 1e-15);
  EXPECT_NEAR(tr.at(0.25).rate(kX), 0.1, 1e-15);
  EXPECT_NEAR(tr.at(2.0).pose(kX), 0.05, 1e-15);
  EXPECT_NEAR(tr.at(2.0).rate(kX), -0.05, 1e-15);
  EXPECT_EQ(tr.at(2.0).acc, Vec6::Zero());
  EXPECT_EQ(tr.at(5.0).pose, home());
}

TEST(CsvTrajectory, AScenarioReadsItsFileRelativeToItselfAndAgreesWithTheInlineSpline) {
  const auto dir = std::filesystem::temp_directory_path() / "sptune-csv-trajectory";
  std::filesystem::create_directories(dir / "data");
  std::ofstream(dir / "data/poses.csv") << "t,x,y,z,alpha,beta,gamma\n0,0,0,1.563,0,0,0\n0.4,0.01,0,1.57,0,0.02,0\n"
                                            "1,0,0.01,1.563,0,0,0\n";
  const nlohmann::json inline_spline = {{"type", "custom"},
                                        {"times", {0, 0.4, 1}},
                                        {"poses", {{0, 0, 1.563, 0, 0, 0}, {0.01, 0, 1.57, 0, 0.02, 0}, {0, 0.01, 1.563, 0, 0, 0}}}};
  nlohmann::json s = {{"schema_version", 1},
                      {"name", "csv"},
                      {"simulation", {{"horizon", 1.0}}},
                      {"cases", {{{"name", "recorded"}, {"trajectory", {{"type", "csv"}, {"file", "data/poses.csv"}}}},
                                 {{"name", "inline"}, {"trajectory", inline_spline}}}}};
  std::ofstream(dir / "s.json") << s.dump();
  const std::string path = (dir / "s.json").string();
  const PreparedScenario p = prepare_scenario(load_scenario_file(path), path);
  for (double t = 0.0; t <= 1.2; t += 0.037) {
    const Reference a = p.cases[0].trajectory->at(t), b = p.cases[1].trajectory->at(t);
    EXPECT_EQ(a.pose, b.pose);
    EXPECT_EQ(a.acc, b.acc);
  }
  // A missing file: the error names the scenario, the key and the path.
  s["cases"][0]["trajectory"]["file"] = "data/none.csv";
  std::ofstream(dir / "s.json", std::ios::trunc) << s.dump();
  try {
    (void)prepare_scenario(load_scenario_file(path), path);
    ADD_FAILURE() << "a missing csv file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/cases/0/trajectory"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("none.csv"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sptune
