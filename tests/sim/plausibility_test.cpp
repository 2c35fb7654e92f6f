// The plausibility checks of a scenario (lib/scenario/plausibility.hpp): each
// implausible input of a new user's first hour is refused naming the key and
// the reason, or noted; the thesis presets pass without a note.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "lib/config/input_error.hpp"
#include "lib/config/json_file.hpp"
#include "lib/scenario/plausibility.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/scenario/scenario_file.hpp"

namespace sptune {
namespace {

using nlohmann::json;

json scenario_file(const std::string& relative) {
  return read_json_file(std::filesystem::path(SPTUNE_SCENARIO_DIR) / relative);
}

// ch5_fast with 200 kg, the thesis platform written out.
json loaded() {
  json s = scenario_file("thesis/ch5_fast_loaded.json");
  s["platform"] = scenario_file("thesis/platform.json")["platform"];
  return s;
}

std::vector<PlausibilityNote> notes_of(const json& s) {
  const ScenarioSpec spec = load_scenario(s, "s.json");
  return check_plausibility(prepare_scenario(spec, "s.json"), "s.json");
}

// The InputError's text, or "" when none is thrown.
std::string error_of(const json& s) {
  try {
    (void)notes_of(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Plausibility, APlatformInMillimetresIsRefused) {
  json s = loaded();
  json& p = s["platform"];
  p["base_joints"]["radius"] = 800;
  p["platform_joints"]["radius"] = 500;
  p["home_pose"][2] = 1563;
  for (int i : {0, 1}) {
    p["workspace"]["lower"][i] = -150;
    p["workspace"]["upper"][i] = 150;
  }
  p["workspace"]["lower"][2] = 1300;
  p["workspace"]["upper"][2] = 1830;
  const std::string e = error_of(s);
  EXPECT_NE(e.find("s.json: /platform: the platform spans 1563 m: it looks written in millimetres"), std::string::npos) << e;
}

TEST(Plausibility, ActuatorsThatCannotHoldThePayloadAtHomeAreRefused) {
  json s = loaded();
  s["cases"][0]["payload"]["mass"] = 2000;
  s["actuators"] = {{"force_limit", 500}};
  const std::string e = error_of(s);
  EXPECT_NE(e.find("s.json: /cases/0: case \"loaded_200kg\": holding the platform still at home takes"), std::string::npos)
      << e;
  EXPECT_NE(e.find("beyond the actuator limit of 500 N"), std::string::npos) << e;
  // The same actuators hold it at 2000 N.
  s["actuators"]["force_limit"] = 8000;
  EXPECT_EQ(error_of(s), "");
}

TEST(Plausibility, ALegCentreOfMassBeyondTheLegIsRefused) {
  json s = loaded();
  s["platform"]["legs"]["upper"]["com_distance"] = 5.0;
  const std::string e = error_of(s);
  EXPECT_NE(e.find("/platform/legs/upper/com_distance: the upper leg part's centre of mass lies 5 m along a leg 1.6 m "
                   "long at home"),
            std::string::npos)
      << e;
}

TEST(Plausibility, ASingularHomePoseIsRefused) {
  // Platform joints over the base joints, the platform almost on the base:
  // the legs stand vertical and nothing holds a sideways force.
  json s = loaded();
  json& p = s["platform"];
  p["platform_joints"] = p["base_joints"];
  p["home_pose"][2] = 1e-3;
  p["workspace"]["lower"][2] = 0.0;
  const std::string e = error_of(s);
  EXPECT_NE(e.find("/platform/home_pose: the home pose is singular"), std::string::npos) << e;
}

TEST(Plausibility, AReferenceLeavingTheSafetyBoxIsRefusedAtTheTimeAndDofItLeaves) {
  // A 0.35 m circle: the safety box ends at 0.15 + 0.5 * 0.3 = 0.3 m in x and y.
  json s = loaded();
  s["cases"][0]["trajectory"] = {{"type", "helix"}, {"radius", 0.35}, {"omega", 6.28}, {"heave_height", 0}};
  const std::string e = error_of(s);
  EXPECT_NE(e.find("/cases/0/trajectory: case \"loaded_200kg\": the reference leaves the safety box at t = "),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("every run would stop there"), std::string::npos) << e;
  // 0.2 m stays in the box but leaves the workspace: a note, with its time and DOF.
  s["cases"][0]["trajectory"]["radius"] = 0.2;
  const auto notes = notes_of(s);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0].where, "s.json: /cases/0/trajectory");
  EXPECT_NE(notes[0].message.find("the reference leaves the workspace at t = "), std::string::npos) << notes[0].message;
  EXPECT_NE(notes[0].message.find("(x = -0.1501 m, limit -0.15)"), std::string::npos) << notes[0].message;
}

TEST(Plausibility, StrokeLimitsBoundTheHomePoseAndTheReferenceAndStopARun) {
  // Every leg is 1.6001 m at home; ch5_fast heaves 0.15 m and tilts 0.15 rad.
  json s = loaded();
  s["platform"]["legs"]["stroke"] = {{"min_length", 1.2}, {"max_length", 1.59}};
  std::string e = error_of(s);
  EXPECT_NE(e.find("s.json: /platform/legs/stroke: the home pose is outside the stroke: leg 1 length 1.60007 m above "
                   "max_length 1.59 m"),
            std::string::npos)
      << e;
  s["platform"]["legs"]["stroke"] = {{"min_length", 1.7}, {"max_length", 1.2}};
  EXPECT_NE(error_of(s).find("min_length must be below its max_length"), std::string::npos) << error_of(s);
  // Room at home, not for the whole reference: refused at the time and leg it leaves.
  s["platform"]["legs"]["stroke"] = {{"min_length", 1.5}, {"max_length", 1.65}};
  e = error_of(s);
  EXPECT_NE(e.find("/cases/0/trajectory: case \"loaded_200kg\": the reference takes a leg out of its stroke at t = "),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("above max_length 1.65 m): every run would stop there"), std::string::npos) << e;
  // The run itself stops there, by the same limit (prepared without the check).
  const ScenarioSpec spec = load_scenario(s, "s.json");
  const PreparedScenario p = prepare_scenario(spec, "s.json");
  ClosedLoopSimulator sim;
  auto controller = make_controller(
      ControllerSpec{"computed_torque_pd", {{"kp", 400}, {"kd", 40}}}, p.nominal, {});
  const SimSummary r = sim.run(p.cases[0].setup(p.nominal), *controller, 1);
  EXPECT_EQ(r.status, SimStatus::left_safety_box);
  EXPECT_EQ(r.reason.rfind("a leg left its stroke: leg ", 0), 0u) << r.reason;
  EXPECT_TRUE(r.reason.find("above max_length 1.65 m") != std::string::npos ||
              r.reason.find("below min_length 1.5 m") != std::string::npos)
      << r.reason;
  EXPECT_LT(r.stop_time, 3.0);
  // A stroke wide enough for the reference: no error, no note.
  s["platform"]["legs"]["stroke"] = {{"min_length", 1.3}, {"max_length", 1.9}};
  EXPECT_TRUE(notes_of(s).empty());
}

TEST(Plausibility, ThesisPresetsPassWithoutANote) {
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(SPTUNE_SCENARIO_DIR) / "thesis")) {
    if (entry.path().extension() != ".json") continue;
    const json doc = read_json_file(entry.path());
    if (!doc.contains("cases")) continue;  // the platform file
    const ScenarioSpec spec = load_scenario_file(entry.path());
    const auto notes = check_plausibility(prepare_scenario(spec, entry.path().string()), entry.path().string());
    EXPECT_TRUE(notes.empty()) << entry.path() << ": " << notes.front().where << ": " << notes.front().message;
  }
}

}  // namespace
}  // namespace sptune
