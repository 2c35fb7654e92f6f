// `sptune validate` and the commands that read a scenario agree: on every
// row of a bad-scenario matrix, validate and simulate, step, design and
// verify all exit 2 with the same message (file and JSON pointer) before
// anything runs; on the good scenario validate passes and so do they.
#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>

#include "tests/cli/run_command.hpp"
#include "tests/cli/small_design.hpp"

namespace sptune::test {
namespace {

using nlohmann::json;

// A small design over sampled uncertainty, with a controller: every section
// each command reads.
json good_scenario() {
  json s = small_design(0.1, 1);
  s["uncertainty"] = json::parse(R"({
    "samples": 4,
    "parameters": {"payload_mass": {"distribution": "uniform", "min": 0, "max": 250},
                   "computation_delay": {"distribution": "choice", "values": [0, 1]}},
    "limits": [{"metric": "max_error", "max": 0.005}]})");
  s["design"]["uncertainty"] = {{"samples", 2}, {"verify_samples", 4}};
  s["design"]["refine"]["enabled"] = false;
  return s;
}

struct Row {
  std::string what;
  std::function<void(json&)> spoil;
  std::string message;  // in every command's stderr
};

class ValidateAgreement : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("validate-agreement"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(ValidateAgreement, ValidateFailsExactlyWhereEveryCommandFailsBeforeRunning) {
  const std::vector<Row> rows = {
      {"misspelt controller type", [](json& s) { s["controller"]["type"] = "task_ismcc"; },
       "/controller/type: unknown controller type \"task_ismcc\""},
      {"unknown search key", [](json& s) { s["design"]["search"]["kpp"] = {{"lower", 1}, {"upper", 2}}; },
       "/design/search/kpp: unknown parameter of task_ismc \"kpp\" (did you mean \"kp\"?)"},
      {"inverted search range", [](json& s) { s["design"]["search"]["kp"]["lower"] = 2e5; },
       "/design/search/kp/lower: empty or inverted range"},
      {"misspelt design case", [](json& s) { s["design"]["cases"] = {"no_lod"}; },
       "/design/cases/0: unknown case \"no_lod\""},
      {"misspelt uncertain parameter",
       [](json& s) { s["uncertainty"]["parameters"]["payload_mas"] = s["uncertainty"]["parameters"]["payload_mass"]; },
       "/uncertainty/parameters/payload_mas: unknown uncertain parameter"},
      {"misspelt design controller", [](json& s) { s["design"]["controller"] = "task_smcc"; },
       "/design/controller: unknown value \"task_smcc\""},
      {"fixed design gain of the wrong type", [](json& s) { s["design"]["params"]["kd"] = "soft"; }, "/design/params/kd"},
      {"step limit on a tracking case",
       [](json& s) { s["design"]["constraints"] = json::array({{{"type", "max_overshoot"}, {"limit", 5}}}); },
       "which has no step analysis"},
      {"design samples without a scenario uncertainty", [](json& s) { s.erase("uncertainty"); },
       "/design/uncertainty: the design samples the scenario's \"uncertainty\" section"},
      {"uncertainty limit on an unknown metric", [](json& s) { s["uncertainty"]["limits"][0]["metric"] = "max_eror"; },
       "/uncertainty/limits/0/metric"},
      {"negative payload mass", [](json& s) { s["cases"][0]["payload"] = {{"mass", -5}}; }, "/cases/0/payload/mass"},
      {"unknown trajectory", [](json& s) { s["cases"][0]["trajectory"]["type"] = "spiral"; }, "/cases/0/trajectory"},
      {"circle in an unknown plane", [](json& s) { s["cases"][0]["trajectory"] = {{"type", "circle"}, {"plane", "xw"}}; },
       "/cases/0/trajectory/plane: unknown plane \"xw\""},
      {"recorded trajectory file missing",
       [](json& s) { s["cases"][0]["trajectory"] = {{"type", "csv"}, {"file", "recorded/none.csv"}}; },
       "/cases/0/trajectory"},
  };
  const std::vector<std::string> commands = {"validate {file}", "simulate {file} --out {out}",
                                             "step {file} --dof x --size 0.001",
                                             "design {file} --threads 2 --out {out}",
                                             "verify {file} -n 4 --threads 2 --out {out}"};
  for (const Row& row : rows) {
    json s = good_scenario();
    row.spoil(s);
    const std::string file = (dir_ / "bad.json").string();
    write_file(file, s.dump(2));
    for (std::string command : commands) {
      command.replace(command.find("{file}"), 6, file);
      if (const auto at = command.find("{out}"); at != std::string::npos) command.replace(at, 5, (dir_ / "out").string());
      const CommandResult r = run_sptune("-q " + command);
      EXPECT_EQ(r.exit_status, 2) << row.what << ": sptune " << command << "\n" << r.err;
      EXPECT_NE(r.err.find(file + ": "), std::string::npos) << row.what << ": sptune " << command << "\n" << r.err;
      EXPECT_NE(r.err.find(row.message), std::string::npos) << row.what << ": sptune " << command << "\n" << r.err;
      EXPECT_FALSE(std::filesystem::exists(dir_ / "out")) << row.what << ": sptune " << command;
    }
  }
  // The good scenario: validate passes, and every command runs.
  const std::string file = (dir_ / "good.json").string();
  write_file(file, good_scenario().dump(2));
  for (std::string command : commands) {
    command.replace(command.find("{file}"), 6, file);
    if (const auto at = command.find("{out}"); at != std::string::npos) command.replace(at, 5, (dir_ / "ok").string());
    const CommandResult r = run_sptune("-q " + command);
    EXPECT_NE(r.exit_status, 2) << "sptune " << command << "\n" << r.err;
    std::filesystem::remove_all(dir_ / "ok");
  }
}

}  // namespace
}  // namespace sptune::test

namespace sptune::test {
namespace {

TEST(ValidateDesignOnly, ADesignWhoseParamsLeaveASearchedGainOutValidatesWithoutAController) {
  // No controller: verify's check uses the design's parameters, searched gains filled in.
  json s = good_scenario();
  s.erase("controller");
  s["design"]["params"].erase("kp");
  const auto dir = make_temp_dir("validate-design-only");
  write_file(dir / "s.json", s.dump());
  const CommandResult r = run_sptune("validate " + (dir / "s.json").string());
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("uncertainty: 2 parameter(s)"), std::string::npos) << r.out;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sptune::test
