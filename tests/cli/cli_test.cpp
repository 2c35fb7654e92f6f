// The command line as users meet it: outputs, and a clear message with exit
// status 2 for every class of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "lib/version.hpp"
#include "tests/cli/run_command.hpp"

namespace sptune::test {
namespace {

using nlohmann::json;

json thesis_scenario() {
  std::ifstream in(std::string(SPTUNE_SOURCE_DIR) + "/scenarios/thesis/platform.json");
  return json::parse(in);
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("cli"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    write_file(dir_ / name, text);
    return (dir_ / name).string();
  }
  // Validates a mutated thesis scenario; expects exit 2 and all `needles` in stderr.
  void expect_rejected(const json& doc, const std::vector<std::string>& needles) {
    const std::string path = write("bad.json", doc.dump(2));
    const CommandResult r = run_sptune("validate " + path);
    EXPECT_EQ(r.exit_status, 2) << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << "message does not name the file: " << r.err;
    for (const auto& n : needles) EXPECT_NE(r.err.find(n), std::string::npos) << "missing \"" << n << "\" in: " << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  std::filesystem::path dir_;
};

TEST_F(CliTest, VersionAndDefaultRun) {
  const CommandResult v = run_sptune("--version");
  EXPECT_EQ(v.exit_status, 0);
  EXPECT_NE(v.out.find(std::string("sptune ") + kVersion), std::string::npos);

  const CommandResult d = run_sptune("");
  EXPECT_EQ(d.exit_status, 0) << d.err;
  EXPECT_NE(d.out.find("thesis-platform"), std::string::npos);
  EXPECT_NE(d.out.find("1.600071"), std::string::npos) << d.out;  // home leg length, see leg_kinematics_test
  EXPECT_NE(d.out.find("condition number of J"), std::string::npos);
}

TEST_F(CliTest, ValidateAcceptsThesisPreset) {
  const CommandResult r = run_sptune("validate " + std::string(SPTUNE_SOURCE_DIR) + "/scenarios/thesis/platform.json");
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("valid scenario"), std::string::npos);
}

TEST_F(CliTest, UnknownKeyWithSuggestion) {
  json d = thesis_scenario();
  d["platform"]["body"]["masss"] = 3;
  expect_rejected(d, {"/platform/body", "unknown key \"masss\"", "did you mean \"mass\""});
  d = thesis_scenario();
  d["paylod"] = json::object();
  expect_rejected(d, {"did you mean \"payload\""});
}

TEST_F(CliTest, WrongType) {
  json d = thesis_scenario();
  d["platform"]["body"]["mass"] = "32";
  expect_rejected(d, {"/platform/body/mass", "expected a number, got a string"});
  d = thesis_scenario();
  d["platform"]["home_pose"] = json::array({0, 0, 1.5});
  expect_rejected(d, {"/platform/home_pose", "array of 6 numbers"});
}

TEST_F(CliTest, MissingRequiredKey) {
  json d = thesis_scenario();
  d["platform"]["legs"].erase("upper");
  expect_rejected(d, {"/platform/legs", "missing required key \"upper\""});
}

TEST_F(CliTest, NonFiniteNumber) {
  // JSON has no NaN/Inf literals; a literal that overflows a double is the way
  // a non-finite number reaches the parser. (Bounds reject non-finite values
  // of structs built in code as well, see json_fields_test.)
  json d = thesis_scenario();
  std::string text = d.dump();
  const std::string key = "\"viscous\":50.0";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), "\"viscous\":1e999");
  const std::string path = write("inf.json", text);
  const CommandResult r = run_sptune("validate " + path);
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("numbers must be finite"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1e999"), std::string::npos) << r.err;
}

TEST_F(CliTest, NegativeMass) {
  json d = thesis_scenario();
  d["platform"]["body"]["mass"] = -32;
  expect_rejected(d, {"/platform/body/mass", "must be > 0 kg"});
  d = thesis_scenario();
  d["platform"]["legs"]["lower"]["mass"] = -1;
  expect_rejected(d, {"/platform/legs/lower/mass", "must be >= 0 kg"});
}

TEST_F(CliTest, BadInertia) {
  json d = thesis_scenario();
  d["platform"]["body"]["inertia"][0][1] = 0.5;
  expect_rejected(d, {"/platform/body/inertia", "symmetric"});
  d = thesis_scenario();
  d["platform"]["body"]["inertia"] = json::array({json::array({2, 0, 0}), json::array({0, -2, 0}),
                                                  json::array({0, 0, 4})});
  expect_rejected(d, {"/platform/body/inertia", "positive definite"});
  d = thesis_scenario();
  d["payload"] = {{"mass", 200}, {"inertia", json::array({json::array({1, 0, 0}), json::array({0, 1, 0}),
                                                          json::array({0, 0, 0})})}};
  expect_rejected(d, {"/payload/inertia", "positive definite"});
}

TEST_F(CliTest, CoincidentJoints) {
  json d = thesis_scenario();
  d["platform"]["base_joints"]["angles"][3] = d["platform"]["base_joints"]["angles"][1];
  expect_rejected(d, {"/platform/base_joints", "joints 2 and 4 coincide"});
}

TEST_F(CliTest, OutOfRangeWorkspaceAndHome) {
  json d = thesis_scenario();
  d["platform"]["home_pose"][2] = 2.5;
  expect_rejected(d, {"/platform/home_pose", "outside the workspace"});
  d = thesis_scenario();
  d["schema_version"] = 7;
  expect_rejected(d, {"/schema_version", "must be in [1, 1]"});
}

TEST_F(CliTest, MalformedJsonAndMissingFile) {
  const std::string path = write("broken.json", "{\n  \"name\": \"x\",\n  \"platform\": {\n}");
  const CommandResult r = run_sptune("validate " + path);
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("malformed JSON at line 4"), std::string::npos) << r.err;

  const CommandResult m = run_sptune("validate " + (dir_ / "nope.json").string());
  EXPECT_EQ(m.exit_status, 2);
  EXPECT_NE(m.err.find("cannot open"), std::string::npos);

  const CommandResult u = run_sptune("frobnicate");
  EXPECT_EQ(u.exit_status, 2);
}

TEST_F(CliTest, ModelPrintsKinematicsFromStdin) {
  const CommandResult r = run_sptune("model", R"({"pose":[0.01,0,1.6,0,0.05,0],"rate":[0,0,0.1,0,0,0]})");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const json out = json::parse(r.out);
  ASSERT_EQ(out["q"].size(), 6u);
  ASSERT_EQ(out["J"].size(), 6u);
  // leg_rates = J * rate = 0.1 * column z of J
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(out["leg_rates"][i].get<double>(), 0.1 * out["J"][i][2].get<double>(), 1e-15);
  EXPECT_TRUE(out["in_workspace"].get<bool>());
}

TEST_F(CliTest, ModelRejectsBadRequests) {
  CommandResult r = run_sptune("model", R"({"pose":[0,0,1.6,0,0]})");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("<stdin>: /pose"), std::string::npos) << r.err;
  r = run_sptune("model", R"({"pose":[0,0,1.6,0,0,0],"speed":[0,0,0,0,0,0]})");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("unknown key \"speed\""), std::string::npos);
  // Platform joint 1 placed on base joint 1: a zero-length leg.
  r = run_sptune("model", R"({"pose":[0.20985740988301688, 0.2705904774487396, 0, 0, 0, 0]})");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("not reachable"), std::string::npos) << r.err;
}

TEST_F(CliTest, HugeOrDeepRequestsAreBadInputNotAnswers) {
  // Forces of 1e308 N overflow the accelerations: once printed as nulls with exit 0.
  CommandResult r = run_sptune("model", R"({"pose":[0,0,1.6,0,0,0],"forces":[1e308,1e308,1e308,1e308,1e308,1e308]})");
  EXPECT_EQ(r.exit_status, 2) << r.out;
  EXPECT_NE(r.err.find("not finite"), std::string::npos) << r.err;
  // A tolerance so loose that the start pose itself would pass: once "converged" at any lengths.
  r = run_sptune("fk", R"({"lengths":[1.7,1.8,1.75,1.72,1.78,1.9],"tolerance":1e308})");
  EXPECT_EQ(r.exit_status, 2) << r.out;
  EXPECT_NE(r.err.find("<stdin>: /tolerance"), std::string::npos) << r.err;
  // 10^6 nested arrays once overflowed the stack (SIGSEGV) where the document was copied.
  const std::string deep = std::string(1000000, '[') + std::string(1000000, ']');
  for (const char* command : {"model", "fk"}) {
    r = run_sptune(command, "{\"pose\": " + deep + "}");
    EXPECT_EQ(r.exit_status, 2) << command;
    EXPECT_NE(r.err.find("<stdin>: JSON nested deeper than 256 levels"), std::string::npos) << r.err;
  }
  r = run_sptune("validate " + write("deep.json", "{\"description\": " + deep + "}"));
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("deep.json: JSON nested deeper than 256 levels"), std::string::npos) << r.err;
}

TEST_F(CliTest, ExportRefusesWronglyTypedGainsAsBadInput) {
  // Each once ended in "internal error", exit 1.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"schema_version": "1", "controller": {"type": "task_ismc"}})", "/schema_version"},
      {R"({"schema_version": 1, "controller": [1, 2]})", "/controller"},
      {R"({"schema_version": 1, "controller": {"type": 7}})", "/controller/type"},
      {R"({"schema_version": 1, "controller": {"type": "task_ismc", "params": 3}})", "/controller/params"},
      {R"({"schema_version": 1, "controller": {"type": "task_ismc"}, "seed": "one"})", "/seed"},
      {R"({"schema_version": 1, "controller": {"type": "task_ismc"}, "scenario": 5})", "/scenario"},
  };
  for (const auto& [text, where] : cases) {
    const std::string path = write("gains.json", text);
    for (const char* format : {"json", "header"}) {
      const CommandResult r = run_sptune("export " + path + " --format " + format);
      EXPECT_EQ(r.exit_status, 2) << text << "\n" << r.err;
      EXPECT_NE(r.err.find(path + ": " + where), std::string::npos) << text << "\n" << r.err;
      EXPECT_TRUE(r.out.empty()) << r.out;
    }
  }
}

TEST_F(CliTest, ModelPrintsDynamicsAndStaticForcesHold) {
  const std::string state = R"("pose":[0.02,-0.01,1.65,0.05,-0.03,0.02],"rate":[0.1,0,-0.05,0.2,0,0.1])";
  const CommandResult r = run_sptune("model", "{" + state + "}");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const json out = json::parse(r.out);
  for (const char* key : {"M", "Cv", "G", "acc", "static_forces"}) EXPECT_TRUE(out.contains(key)) << key;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) EXPECT_DOUBLE_EQ(out["M"][i][j].get<double>(), out["M"][j][i].get<double>());
  // Static forces at rest give zero acceleration.
  const CommandResult rest = run_sptune("model", R"({"pose":[0.02,-0.01,1.65,0.05,-0.03,0.02]})");
  ASSERT_EQ(rest.exit_status, 0) << rest.err;
  const json f = json::parse(rest.out)["static_forces"];
  const CommandResult held =
      run_sptune("model", json{{"pose", {0.02, -0.01, 1.65, 0.05, -0.03, 0.02}}, {"forces", f}}.dump());
  ASSERT_EQ(held.exit_status, 0) << held.err;
  const json held_out = json::parse(held.out);  // range-for over a temporary's member would dangle
  for (const auto& a : held_out["acc"]) EXPECT_LT(std::abs(a.get<double>()), 1e-9);
}

TEST_F(CliTest, ModelPayloadChangesTheStaticForces) {
  const CommandResult bare = run_sptune("model", R"({"pose":[0,0,1.563,0,0,0]})");
  const CommandResult loaded = run_sptune(
      "model", R"({"pose":[0,0,1.563,0,0,0],"payload":{"mass":200,"inertia":[[12.5,0,0],[0,12.5,0],[0,0,25]]}})");
  ASSERT_EQ(bare.exit_status, 0) << bare.err;
  ASSERT_EQ(loaded.exit_status, 0) << loaded.err;
  const json a = json::parse(bare.out), b = json::parse(loaded.out);
  EXPECT_DOUBLE_EQ(b["moving_mass"].get<double>() - a["moving_mass"].get<double>(), 200.0);
  // 200 kg more on six symmetric legs: each carries 200 g / (6 a_z) more, a_z = 1.563 / q.
  const double per_leg = 200 * 9.81 / (6 * 1.563 / a["q"][0].get<double>());
  EXPECT_NEAR(b["static_forces"][0].get<double>() - a["static_forces"][0].get<double>(), per_leg, 1e-6);
}

TEST_F(CliTest, ModelRejectsBadPayloadAndSingularPose) {
  CommandResult r = run_sptune("model", R"({"pose":[0,0,1.563,0,0,0],"payload":{"mass":-5,"inertia":[[1,0,0],[0,1,0],[0,0,1]]}})");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("/payload/mass"), std::string::npos) << r.err;
  r = run_sptune("model", R"({"pose":[0,0,1.563,0,0,0],"payload":{"mass":5,"inertia":[[1,2,0],[2,1,0],[0,0,1]]}})");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("/payload/inertia"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("positive definite"), std::string::npos) << r.err;
  // Platform in the base plane: every leg horizontal, J has a zero z column.
  r = run_sptune("model", R"({"pose":[0,0,0,0,0,0]})");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("singular"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST_F(CliTest, FkRoundTripThroughModel) {
  const CommandResult m = run_sptune("model", R"({"pose":[0.05,-0.03,1.7,0.1,-0.05,0.08]})");
  ASSERT_EQ(m.exit_status, 0) << m.err;
  const json q = json::parse(m.out)["q"];
  const CommandResult f = run_sptune("fk", json{{"lengths", q}}.dump());
  ASSERT_EQ(f.exit_status, 0) << f.err;
  const json out = json::parse(f.out);
  EXPECT_EQ(out["status"], "converged");
  EXPECT_EQ(out["converged"], true);
  EXPECT_EQ(out["in_workspace"], true);
  const double expected[6] = {0.05, -0.03, 1.7, 0.1, -0.05, 0.08};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(out["pose"][i].get<double>(), expected[i], 1e-9);
  EXPECT_LE(out["residual"].get<double>(), 1e-12);
}

TEST_F(CliTest, FkReportsFailureWithStatus1) {
  const CommandResult f = run_sptune("fk", R"({"lengths":[1.6,1.6,1.6,1.6,1.6,3.5]})");
  EXPECT_EQ(f.exit_status, 1) << f.err;
  const json out = json::parse(f.out);
  EXPECT_NE(out["status"], "converged");
  EXPECT_EQ(out["converged"], false);
}

TEST_F(CliTest, FkThatDidNotConvergePresentsNoPose) {
  // Impossible lengths stall at the start pose; that pose must not read as the answer.
  for (const char* lengths : {"[1e308,1.6,1.6,1.6,1.6,1.6]", "[1.6,1.6,1.6,1.6,1.6,3.5]"}) {
    const CommandResult f = run_sptune("fk", std::string(R"({"lengths":)") + lengths + "}");
    EXPECT_EQ(f.exit_status, 1) << f.err;
    const json out = json::parse(f.out);
    EXPECT_EQ(out["converged"], false) << out.dump();
    EXPECT_NE(out["status"], "converged") << out.dump();
    EXPECT_FALSE(out.contains("pose")) << out.dump();
    EXPECT_FALSE(out.contains("in_workspace")) << out.dump();
    EXPECT_EQ(out["last_iterate"].size(), 6u) << out.dump();
    EXPECT_NE(out["message"].get<std::string>().find("no pose"), std::string::npos) << out.dump();
  }
}

TEST_F(CliTest, FkRejectsNonPositiveOrNonFiniteLengthsAsBadInput) {
  for (const char* lengths : {"[-1.6,1.6,1.6,1.6,1.6,1.6]", "[0,1.6,1.6,1.6,1.6,1.6]"}) {
    const CommandResult f = run_sptune("fk", std::string(R"({"lengths":)") + lengths + "}");
    EXPECT_EQ(f.exit_status, 2) << lengths << ": " << f.out;
    EXPECT_NE(f.err.find("<stdin>: /lengths/0"), std::string::npos) << f.err;
    EXPECT_TRUE(f.out.empty()) << f.out;
  }
  // An overflowing number is refused by the JSON reader already.
  const CommandResult f = run_sptune("fk", R"({"lengths":[1e999,1.6,1.6,1.6,1.6,1.6]})");
  EXPECT_EQ(f.exit_status, 2) << f.out;
  EXPECT_NE(f.err.find("<stdin>: invalid JSON value (numbers must be finite"), std::string::npos) << f.err;
  EXPECT_TRUE(f.out.empty()) << f.out;
}


TEST_F(CliTest, SimulateWritesMetricsTraceAndReportsDivergence) {
  const std::string out = (dir_ / "sim").string();
  CommandResult r = run_sptune("simulate --horizon 0.2 --ts 1e-3 -q --out " + out);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const json m = json::parse(std::ifstream(out + "/metrics.json"));
  ASSERT_EQ(m["cases"].size(), 1u);
  EXPECT_EQ(m["cases"][0]["status"], "completed");
  EXPECT_EQ(m["controller"]["type"], "task_ismc");
  EXPECT_EQ(m["cases"][0]["metrics"]["samples"], 200);
  EXPECT_TRUE(std::filesystem::exists(out + "/trace.csv"));
  // Same seed: identical metrics, run again into another folder.
  r = run_sptune("simulate --horizon 0.2 --ts 1e-3 -q --out " + out + "2");
  const json m2 = json::parse(std::ifstream(out + "2/metrics.json"));
  EXPECT_EQ(m["cases"][0]["metrics"].dump(), m2["cases"][0]["metrics"].dump());

  // An unstable controller: a finished run whose metrics say it diverged, and when; exit 1.
  const std::string ctrl = write("wild.json", R"({"type":"computed_torque_pd","params":{"kp":1e8,"kd":100}})");
  r = run_sptune("simulate --horizon 1 --ts 1e-3 -q -c " + ctrl + " --out " + out + "3");
  EXPECT_EQ(r.exit_status, 1) << r.err;
  const json m3 = json::parse(std::ifstream(out + "3/metrics.json"));
  EXPECT_NE(m3["cases"][0]["status"], "completed");
  EXPECT_LT(m3["cases"][0]["stop_time"].get<double>(), 1.0);
  EXPECT_FALSE(m3["cases"][0]["reason"].get<std::string>().empty());
}

TEST_F(CliTest, SimulateCertifiesOnRequestAndResolvesAuto) {
  const std::string out = (dir_ / "cert").string();
  CommandResult r = run_sptune("simulate --horizon 0.3 --ts 1e-3 --certify --out " + out);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("fixed-step certificate:"), std::string::npos) << r.out;
  const json m = json::parse(std::ifstream(out + "/metrics.json"));
  const json& c = m.at("fixed_step_certificate");
  EXPECT_EQ(c["candidates"].size(), 1u);
  EXPECT_EQ(c["quantities"].size(), 7u);  // one case, seven quantities
  EXPECT_EQ(c["step"], 1e-3);
  EXPECT_FALSE(m.contains("integrator_choice"));

  // auto: the choice is printed and recorded; the metrics are those of the RK4 it chose.
  r = run_sptune("simulate --horizon 0.3 --ts 1e-3 --integrator auto --out " + out + "-auto");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("integrator auto:"), std::string::npos) << r.out;
  const json a = json::parse(std::ifstream(out + "-auto/metrics.json"));
  const json& chosen = a.at("integrator_choice").at("chosen");
  ASSERT_EQ(chosen["method"], "rk4") << a["integrator_choice"].dump();
  EXPECT_LE(chosen["rk4_max_step"].get<double>(), 1e-3);
  // The same scenario with that RK4 step given explicitly simulates identically.
  json scenario = json::parse(std::ifstream(std::string(SPTUNE_SOURCE_DIR) + "/scenarios/thesis/ch5_fast_loaded.json"));
  scenario["simulation"]["integrator"] = {{"method", "rk4"}, {"rk4_max_step", chosen["rk4_max_step"]}};
  const std::string explicit_rk4 = write("explicit_rk4.json", scenario.dump());
  r = run_sptune("simulate " + explicit_rk4 + " --horizon 0.3 --ts 1e-3 -q --out " + out + "-rk4");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const json e = json::parse(std::ifstream(out + "-rk4/metrics.json"));
  EXPECT_EQ(a["cases"][0]["metrics"].dump(), e["cases"][0]["metrics"].dump());

  // A certificate of a CVODE run is not made: it says why.
  r = run_sptune("simulate --horizon 0.05 --ts 1e-3 --integrator cvode_adams --certify -q --out " + out + "-cvode");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const json v = json::parse(std::ifstream(out + "-cvode/metrics.json"));
  EXPECT_TRUE(v.at("fixed_step_certificate").contains("skipped"));
}

TEST_F(CliTest, SimulateLeavingTheWorkspaceIsReported) {
  // Legs far too soft to hold the platform: it sinks out of the safety box.
  const std::string scen = write("out.json", R"({"schema_version":1,"name":"escape",
    "controller":{"type":"pid","params":{"kp":1,"kd":1}},
    "simulation":{"sample_period":0.001,"horizon":2},
    "cases":[{"name":"hold","trajectory":{"type":"step","dof":"z","size":0.01}}]})");
  const CommandResult r = run_sptune("simulate " + scen + " -q --out " + (dir_ / "esc").string());
  EXPECT_EQ(r.exit_status, 1) << r.err;
  const json m = json::parse(std::ifstream((dir_ / "esc/metrics.json").string()));
  EXPECT_EQ(m["cases"][0]["status"], "left_safety_box");
  // A reference that itself leaves the box is refused before the run, naming where.
  const std::string up = write("up.json", R"({"schema_version":1,"name":"escape",
    "controller":{"type":"computed_torque_pd","params":{"kp":400,"kd":40}},
    "simulation":{"sample_period":0.001,"horizon":2},
    "cases":[{"name":"up","trajectory":{"type":"step","dof":"z","size":0.8}}]})");
  const CommandResult refused = run_sptune("simulate " + up + " -q --out " + (dir_ / "up").string());
  EXPECT_EQ(refused.exit_status, 2) << refused.err;
  EXPECT_NE(refused.err.find("/cases/0/trajectory: case \"up\": the reference leaves the safety box at t = "),
            std::string::npos)
      << refused.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "up"));
}

TEST_F(CliTest, SimulateBadInputFailsBeforeRunning) {
  CommandResult r = run_sptune("simulate -q -c " + write("c.json", R"({"type":"task_ismx"})"));
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("did you mean \"task_ismc\""), std::string::npos) << r.err;
  r = run_sptune("simulate -q -c " + write("c2.json", R"({"type":"pid","params":{"kp":1,"kd":1,"kx":1}})"));
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("/params: unknown key \"kx\""), std::string::npos) << r.err;
  r = run_sptune("simulate -q --ts 0");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("sample_period"), std::string::npos) << r.err;
  r = run_sptune("simulate -q --ts 0.01 --horizon 0.005");
  EXPECT_EQ(r.exit_status, 2);
  r = run_sptune("simulate -q -c " + write("c3.json", R"({"type":"pid","params":{"kp":1e999,"kd":1}})"));
  EXPECT_EQ(r.exit_status, 2);
  r = run_sptune("simulate -q --case nope");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("unknown case \"nope\""), std::string::npos);
  r = run_sptune("simulate -q --out /proc/forbidden/x");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("output folder"), std::string::npos) << r.err;
  const std::string scen = write("bt.json", R"({"schema_version":1,"name":"b","cases":[{"name":"a","trajectory":{"type":"ch5_fastt"}}]})");
  r = run_sptune("validate " + scen);
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("/cases/0/trajectory"), std::string::npos) << r.err;
}

TEST_F(CliTest, SimulateRejectsBadHybridSmcParameters) {
  // Each bad value of the hybrid SMC's parameters stops `simulate` before it
  // runs, naming the key (the bounds are in HybridSyncSmcParams).
  const std::string base = R"("lambda1":1000,"lambda3":500,"k":1000)";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"("c":0)", "/params/c: value 0 out of range: must be > 0"},
      {R"("c":-1)", "/params/c: value -1 out of range"},
      {R"("c":[1,1,0,1,1,1])", "/params/c/2: value 0 out of range"},
      {R"("mu":-0.1)", "/params/mu: value -0.1 out of range: must be >= 0"},
      {R"("psi":0)", "/params/psi: value 0 out of range: must be > 0"},
      {R"("psi":-0.05)", "/params/psi: value -0.05 out of range"},
      {R"("c":[1,1,1])", "/params/c: expected a number or an array of 6 numbers, got an array of 3 items"},
      {R"("lambda3":[500,500,500])", "/params/lambda3: expected a number or an array of 6"},
      {R"("lambda1":-5)", "/params/lambda1: value -5 out of range"},
      {R"("k":-1)", "/params/k: value -1 out of range"},
      // JSON has no NaN/Inf: an overflowing literal is rejected by the parser,
      // which names the literal (it has not reached a key yet).
      {R"("c":1e999)", "number overflow parsing '1e999'"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& [value, needle] = cases[i];
    std::string p = base;
    const std::string key = value.substr(0, value.find(':'));
    if (const auto at = p.find(key + ":"); at != std::string::npos)  // replace, never duplicate a key
      p.erase(at, p.find(',', at) == std::string::npos ? std::string::npos : p.find(',', at) - at + 1);
    if (!p.empty() && p.back() == ',') p.pop_back();
    const std::string ctrl = write("h" + std::to_string(i) + ".json",
                                   R"({"type":"hybrid_sync_smc","params":{)" + p + "," + value + "}}");
    const CommandResult r = run_sptune("simulate -q --horizon 0.01 -c " + ctrl + " --out " + (dir_ / "h").string());
    EXPECT_EQ(r.exit_status, 2) << value << ": " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << value << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "h" / "metrics.json")) << value;
  }
}

TEST_F(CliTest, StepReportsStepMetrics) {
  const CommandResult r = run_sptune("step " + std::string(SPTUNE_SOURCE_DIR) +
                                     "/scenarios/thesis/ch5_fast_cases.json --case no_load --dof z --size 0.01 "
                                     "--horizon 0.5 --ts 1e-3 --filter 0.02");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const json out = json::parse(r.out);
  EXPECT_EQ(out["status"], "completed");
  EXPECT_EQ(out["step"]["dof"], "z");
  EXPECT_LT(out["step"]["overshoot_percent"].get<double>(), 5.0);  // prefiltered step
  EXPECT_GT(out["step"]["rise_time"].get<double>(), 0.02);
  EXPECT_LT(out["step"]["steady_state_error"].get<double>(), 1e-4);
}

}  // namespace
}  // namespace sptune::test

namespace sptune::test {
namespace {

TEST(StepCli, AStepThatDrivesTheActuatorsToTheirLimitSaysTheySaturated) {
  const auto dir = make_temp_dir("step-saturation");
  auto scenario = [&](double limit) {
    nlohmann::json s = nlohmann::json::parse(R"({"schema_version":1,"name":"sat",
      "controller":{"type":"task_ismc","params":{"g1":117,"k":7983,"kp":4e4,"kd":200,"phi":0.01}},
      "simulation":{"sample_period":0.001,"horizon":0.3},
      "cases":[{"name":"no_load","trajectory":{"type":"step","dof":"x","size":0.01}}]})");
    s["actuators"] = {{"force_limit", limit}};
    const auto file = dir / ("s" + std::to_string(static_cast<int>(limit)) + ".json");
    write_file(file, s.dump());
    return file.string();
  };
  const CommandResult low = run_sptune("step " + scenario(400) + " --dof x --size 0.05");
  const nlohmann::json a = nlohmann::json::parse(low.out);
  EXPECT_TRUE(a["saturated"].get<bool>()) << low.out;
  EXPECT_EQ(a["peak_force"].get<double>(), 400.0);
  EXPECT_NE(low.err.find("the actuators saturated"), std::string::npos) << low.err;
  const CommandResult high = run_sptune("step " + scenario(50000) + " --dof x --size 0.001");
  const nlohmann::json b = nlohmann::json::parse(high.out);
  EXPECT_FALSE(b["saturated"].get<bool>()) << high.out;
  EXPECT_LT(b["peak_force"].get<double>(), 50000.0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sptune::test
