// The controller runtime's C ABI on bad input: every refusal has its status
// and a message naming what is wrong, and nothing crashes; a failed step
// leaves the handle refusing until reset; handles share nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include <sptune/control.h>  // as a program includes it

namespace {

using nlohmann::json;
const std::filesystem::path kRoot(SPTUNE_SOURCE_DIR);

std::string read(const std::filesystem::path& p) {
  std::ifstream in(kRoot / p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A handle that is closed however the test ends.
struct Opened {
  sptune_controller* c = nullptr;
  sptune_status status = SPTUNE_ERROR_INTERNAL;
  ~Opened() { sptune_controller_close(c); }
  std::string error() const { return sptune_controller_last_error(c); }
};

struct Request {
  std::string gains, scenario, gains_path = "gains.json", scenario_path;
  bool has_gains = true, has_scenario = true, allow_other = false;
};

void open(const Request& r, Opened& o) {
  sptune_open_options options;
  sptune_open_options_init(&options);
  options.gains_json = r.has_gains ? r.gains.c_str() : nullptr;
  options.gains_path = r.gains_path.c_str();
  options.scenario_json = r.has_scenario ? r.scenario.c_str() : nullptr;
  options.scenario_path = r.scenario_path.empty() ? nullptr : r.scenario_path.c_str();
  options.allow_other_scenario = r.allow_other ? 1 : 0;
  o.status = sptune_controller_open(&options, &o.c);
}

Request default_design() {
  return {read("results/default-design/gains.json"), read("scenarios/examples/sampled_task_ismc.json"),
          "gains.json", (kRoot / "scenarios/examples/sampled_task_ismc.json").string()};
}

sptune_reference home_reference() {
  sptune_reference r{};
  r.pose[2] = 1.0;  // overwritten below with the platform's home height
  return r;
}

TEST(RuntimeOpen, TheDefaultDesignOpensOnItsScenarioAndOnTheBuiltInOneItNames) {
  Opened a, b;
  open(default_design(), a);
  ASSERT_EQ(a.status, SPTUNE_OK) << a.error();
  EXPECT_STREQ(sptune_controller_type(a.c), "task_ismc");
  EXPECT_EQ(sptune_controller_sample_period(a.c), 1e-3);
  EXPECT_EQ(sptune_controller_computation_delay(a.c), 1);
  EXPECT_EQ(sptune_controller_measurement_kind(a.c), SPTUNE_MEASURE_POSE);
  EXPECT_STREQ(a.error().c_str(), "");
  Request r = default_design();
  r.has_scenario = false;
  open(r, b);
  EXPECT_EQ(b.status, SPTUNE_OK) << b.error();
}

TEST(RuntimeOpen, GainsForAnotherPlatformAreRefusedNamingBothHashes) {
  Request r = default_design();
  json scenario = json::parse(r.scenario);
  json platform = json::parse(read("scenarios/thesis/platform.json"))["platform"];
  platform["base_joints"]["radius"] = 0.81;
  scenario["platform"] = platform;
  r.scenario = scenario.dump();
  Opened o;
  open(r, o);
  EXPECT_EQ(o.status, SPTUNE_ERROR_OTHER_PLATFORM);
  EXPECT_NE(o.error().find("another platform geometry"), std::string::npos) << o.error();
  EXPECT_NE(o.error().find("062fb9904e35fec4"), std::string::npos) << o.error();  // the design's platform_hash
  EXPECT_NE(o.error().find("gains.json"), std::string::npos) << o.error();
}

TEST(RuntimeOpen, GainsForAnotherScenarioOnThisPlatformNeedAllowOtherScenario) {
  Request r = default_design();
  r.scenario = read("scenarios/examples/robust_task_ismc.json");
  r.scenario_path = "robust_task_ismc.json";
  Opened refused, allowed;
  open(r, refused);
  EXPECT_EQ(refused.status, SPTUNE_ERROR_OTHER_SCENARIO);
  EXPECT_NE(refused.error().find("sampled-task-ismc"), std::string::npos) << refused.error();
  EXPECT_NE(refused.error().find("allow_other_scenario"), std::string::npos) << refused.error();
  r.allow_other = true;
  open(r, allowed);
  EXPECT_EQ(allowed.status, SPTUNE_OK) << allowed.error();
}

TEST(RuntimeOpen, AnUnknownControllerTypeIsNamedWithASuggestion) {
  Request r = default_design();
  json gains = json::parse(r.gains);
  gains["controller"]["type"] = "task_ismx";
  r.gains = gains.dump();
  Opened o;
  open(r, o);
  EXPECT_EQ(o.status, SPTUNE_ERROR_UNKNOWN_CONTROLLER);
  EXPECT_NE(o.error().find("gains.json: /controller/type"), std::string::npos) << o.error();
  EXPECT_NE(o.error().find("task_ismx"), std::string::npos) << o.error();
  EXPECT_NE(o.error().find("task_ismc"), std::string::npos) << o.error();
}

TEST(RuntimeOpen, TruncatedOrMalformedTextIsAParseErrorWithItsPlace) {
  for (const double fraction : {0.0, 0.1, 0.5, 0.99}) {
    Request r = default_design();
    r.gains = r.gains.substr(0, static_cast<std::size_t>(fraction * static_cast<double>(r.gains.size())));
    Opened o;
    open(r, o);
    EXPECT_EQ(o.status, SPTUNE_ERROR_PARSE) << fraction << ": " << o.error();
    EXPECT_NE(o.error().find("gains.json"), std::string::npos) << o.error();
  }
  Request r = default_design();
  r.scenario = "{\"schema_version\": 1,";
  Opened o;
  open(r, o);
  EXPECT_EQ(o.status, SPTUNE_ERROR_PARSE);
  EXPECT_NE(o.error().find("sampled_task_ismc.json"), std::string::npos) << o.error();
}

TEST(RuntimeOpen, WrongDocumentsAndMissingInputsAreRefused) {
  struct Case {
    std::string what;
    Request request;
    sptune_status status;
    std::string message;
  };
  Request version = default_design(), params = default_design(), neither = default_design(),
          unnamed = default_design();
  json g = json::parse(version.gains);
  g["schema_version"] = 99;
  version.gains = g.dump();
  g = json::parse(params.gains);
  g["controller"]["params"]["phi"] = -1;
  params.gains = g.dump();
  neither.has_gains = neither.has_scenario = false;
  g = json::parse(unnamed.gains);
  g.erase("scenario");
  unnamed.gains = g.dump();
  unnamed.has_scenario = false;
  Request not_built_in{read("results/nfsmc-design/gains.json"), "", "gains.json", "", true, false};
  for (const Case& c : {Case{"a scenario not built in", not_built_in, SPTUNE_ERROR_ARGUMENT,
                             "\"robust-nfsmc\", which is not one of the scenarios built into sptune"},
                        Case{"schema_version 99", version, SPTUNE_ERROR_FORMAT, "/schema_version"},
                        Case{"a negative phi", params, SPTUNE_ERROR_FORMAT, "/controller/params/phi"},
                        Case{"no gains, no scenario", neither, SPTUNE_ERROR_ARGUMENT, "nothing names a controller"},
                        Case{"a gains file naming no scenario", unnamed, SPTUNE_ERROR_ARGUMENT, "names no scenario"}}) {
    Opened o;
    open(c.request, o);
    EXPECT_EQ(o.status, c.status) << c.what << ": " << o.error();
    EXPECT_NE(o.error().find(c.message), std::string::npos) << c.what << ": " << o.error();
  }
  {  // a case the scenario does not have
    const Request d = default_design();
    sptune_open_options options;
    sptune_open_options_init(&options);
    options.gains_json = d.gains.c_str();
    options.case_name = "uncertian";
    Opened o;
    o.status = sptune_controller_open(&options, &o.c);
    EXPECT_EQ(o.status, SPTUNE_ERROR_ARGUMENT) << o.error();
    EXPECT_NE(o.error().find("case_name"), std::string::npos) << o.error();
    EXPECT_NE(o.error().find("uncertain"), std::string::npos) << o.error();  // the suggestion
  }
  sptune_controller* c = nullptr;
  EXPECT_EQ(sptune_controller_open(nullptr, &c), SPTUNE_ERROR_ARGUMENT);
  EXPECT_NE(c, nullptr);
  EXPECT_STREQ(sptune_controller_last_error(c), "no options given");
  sptune_controller_close(c);
  sptune_open_options options;
  sptune_open_options_init(&options);
  EXPECT_EQ(sptune_controller_open(&options, nullptr), SPTUNE_ERROR_ARGUMENT);
}

TEST(RuntimeStep, AMeasurementOfTheWrongKindOrNotFiniteIsRefusedAndTheLoopGoesOn) {
  Opened o;
  open(default_design(), o);
  ASSERT_EQ(o.status, SPTUNE_OK) << o.error();
  sptune_reference ref = home_reference();
  ref.pose[2] = 1.0;
  sptune_measurement m{};
  m.kind = SPTUNE_MEASURE_LEGS;
  sptune_output out{};
  EXPECT_EQ(sptune_controller_step(o.c, 0.0, &ref, &m, &out), SPTUNE_ERROR_MEASUREMENT);
  EXPECT_NE(o.error().find("measurement mode \"ideal\" takes the pose"), std::string::npos) << o.error();
  // A kind no enumerator names, as a C caller may write it (the bytes of an int).
  const int garbage = 99;
  std::memcpy(&m.kind, &garbage, sizeof garbage);
  EXPECT_EQ(sptune_controller_step(o.c, 0.0, &ref, &m, &out), SPTUNE_ERROR_MEASUREMENT);
  EXPECT_NE(o.error().find("not an unknown kind"), std::string::npos) << o.error();
  m.kind = SPTUNE_MEASURE_POSE;
  m.pose[2] = 1.0;
  m.rate[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(sptune_controller_step(o.c, 0.0, &ref, &m, &out), SPTUNE_ERROR_MEASUREMENT);
  m.rate[0] = 0.0;
  ref.acc[3] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(sptune_controller_step(o.c, 0.0, &ref, &m, &out), SPTUNE_ERROR_ARGUMENT);
  ref.acc[3] = 0.0;
  EXPECT_EQ(sptune_controller_step(o.c, std::nan(""), &ref, &m, &out), SPTUNE_ERROR_ARGUMENT);
  // Refused inputs changed nothing: the loop steps on.
  EXPECT_EQ(sptune_controller_step(o.c, 0.0, &ref, &m, &out), SPTUNE_OK) << o.error();
  EXPECT_STREQ(o.error().c_str(), "");
  for (double f : out.forces) EXPECT_TRUE(std::isfinite(f));
  EXPECT_EQ(sptune_controller_step(o.c, 0.0, nullptr, &m, &out), SPTUNE_ERROR_ARGUMENT);
  EXPECT_EQ(sptune_controller_step(nullptr, 0.0, &ref, &m, &out), SPTUNE_ERROR_ARGUMENT);
  EXPECT_EQ(sptune_controller_reset(nullptr, nullptr), SPTUNE_ERROR_ARGUMENT);
  EXPECT_NE(std::string(sptune_controller_last_error(nullptr)), "");
  sptune_controller_close(nullptr);
}

TEST(RuntimeStep, AFailedPoseEstimateStopsTheHandleUntilReset) {
  Request r{"", read("scenarios/examples/ch5_fast_legs_hybrid.json"), "", "", false, true};
  r.scenario_path = (kRoot / "scenarios/examples/ch5_fast_legs_hybrid.json").string();
  Opened o;
  open(r, o);
  ASSERT_EQ(o.status, SPTUNE_OK) << o.error();
  ASSERT_EQ(sptune_controller_measurement_kind(o.c), SPTUNE_MEASURE_LEGS);
  sptune_reference ref{};
  ref.pose[2] = 1.0;
  sptune_measurement m{};
  m.kind = SPTUNE_MEASURE_POSE;
  sptune_output out{};
  EXPECT_EQ(sptune_controller_step(o.c, 0.0, &ref, &m, &out), SPTUNE_ERROR_MEASUREMENT);
  EXPECT_NE(o.error().find("legs_hybrid"), std::string::npos) << o.error();
  m.kind = SPTUNE_MEASURE_LEGS;
  for (double& q : m.legs) q = 1e-3;  // no pose has legs of 1 mm
  EXPECT_EQ(sptune_controller_step(o.c, 0.0, &ref, &m, &out), SPTUNE_ERROR_ESTIMATE);
  EXPECT_NE(o.error().find("pose estimate from the leg lengths failed"), std::string::npos) << o.error();
  EXPECT_EQ(sptune_controller_step(o.c, 1e-4, &ref, &m, &out), SPTUNE_ERROR_STATE);
  EXPECT_NE(o.error().find("reset"), std::string::npos) << o.error();
  EXPECT_EQ(sptune_controller_reset(o.c, nullptr), SPTUNE_OK);
  EXPECT_STREQ(o.error().c_str(), "");
}

TEST(RuntimeStep, HandlesShareNothingAndResetStartsTheLawAgain) {
  // The controller's path: its fuzzy system file is read relative to it.
  Request r{read("scenarios/thesis/controllers/task_nfsmc.json"), read("scenarios/thesis/ch5_fast_loaded.json"),
            (kRoot / "scenarios/thesis/controllers/task_nfsmc.json").string(),
            (kRoot / "scenarios/thesis/ch5_fast_loaded.json").string()};
  Opened a, b;
  open(r, a);
  open(r, b);
  ASSERT_EQ(a.status, SPTUNE_OK) << a.error();
  ASSERT_EQ(b.status, SPTUNE_OK) << b.error();
  auto run = [](sptune_controller* c, int k) {
    sptune_reference ref{};
    ref.pose[2] = 1.0 + 1e-3 * k;
    ref.rate[2] = 1e-3;
    sptune_measurement m{};
    m.kind = SPTUNE_MEASURE_POSE;
    m.pose[2] = 1.0 + 0.9e-3 * k;
    sptune_output out{};
    EXPECT_EQ(sptune_controller_step(c, 1e-4 * k, &ref, &m, &out), SPTUNE_OK) << sptune_controller_last_error(c);
    return std::vector<double>(out.forces, out.forces + 6);
  };
  std::vector<std::vector<double>> first;
  for (int k = 0; k < 50; ++k) {
    first.push_back(run(a.c, k));
    if (k % 2 == 0) run(b.c, k / 2);  // b runs on other inputs, interleaved
  }
  ASSERT_EQ(sptune_controller_reset(a.c, nullptr), SPTUNE_OK);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(run(a.c, k), first[static_cast<std::size_t>(k)]) << "sample " << k;
}

TEST(RuntimeStep, AHandleWhoseOpenFailedRefusesEveryCall) {
  Request r = default_design();
  r.gains = "[";
  Opened o;
  open(r, o);
  ASSERT_EQ(o.status, SPTUNE_ERROR_PARSE);
  sptune_reference ref{};
  sptune_measurement m{};
  m.kind = SPTUNE_MEASURE_POSE;
  sptune_output out{};
  EXPECT_EQ(sptune_controller_step(o.c, 0.0, &ref, &m, &out), SPTUNE_ERROR_STATE);
  EXPECT_EQ(sptune_controller_reset(o.c, nullptr), SPTUNE_ERROR_STATE);
  EXPECT_STREQ(sptune_controller_type(o.c), "");
  EXPECT_STREQ(sptune_status_name(SPTUNE_ERROR_STATE), "state");
  // 15: inside the enumeration's range in C++ (0..15), named by no status.
  EXPECT_STREQ(sptune_status_name(static_cast<sptune_status>(15)), "unknown status");
}

}  // namespace
