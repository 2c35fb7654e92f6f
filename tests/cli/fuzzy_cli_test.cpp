// Fuzzy controllers through the CLI: bad .fis/.fll files stop a run with the
// file, the line and what was expected, and write nothing; a design that
// tunes a fuzzy system carries it in gains.json, and `export --fuzzy-dir`
// writes .fis and .fll that load back as the same system.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "lib/fuzzy/fuzzy_system.hpp"
#include "lib/fuzzy/fuzzy_system_spec.hpp"
#include "tests/cli/run_command.hpp"

namespace sptune::test {
namespace {

using nlohmann::json;

const std::filesystem::path kPresets = std::filesystem::path(SPTUNE_SOURCE_DIR) / "scenarios/thesis/controllers";

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class FuzzyCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("fuzzy"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // A FSMCIP controller file next to a switching system with `text`.
  std::string controller_with(const std::string& system_name, const std::string& text) {
    write_file(dir_ / system_name, text);
    const json c = {{"type", "task_fsmc_pi"},
                    {"params", {{"lambda", 6}, {"k", 6000}, {"ki", 5000}, {"s_scale", 0.05},
                                {"switching", {{"file", system_name}}}}}};
    write_file(dir_ / "c.json", c.dump());
    return (dir_ / "c.json").string();
  }
  CommandResult simulate(const std::string& controller) {
    return run_sptune("simulate -q --horizon 0.01 -c " + controller + " --out " + (dir_ / "run").string());
  }
  std::filesystem::path dir_;
};

TEST_F(FuzzyCli, BadFuzzySystemFilesStopTheRunNamingFileAndLine) {
  const std::string fis = slurp(kPresets / "task_fsmc_switching.fis");
  const std::string fll = slurp(kPresets / "task_fsmc_switching.fll");
  struct Case {
    std::string file, text, needle;
  };
  auto edit = [](std::string text, const std::string& from, const std::string& to) {
    const auto pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    return text.replace(pos, from.size(), to);
  };
  const std::vector<Case> cases = {
      {"a.fis", edit(fis, "MF4='ZE':'trimf'", "MF4='ZE':'zmf'"), "unknown or unsupported membership function type 'zmf'"},
      {"b.fis", edit(fis, "MF4='ZE':'trimf',[-0.3333333333333333 0 0.3333333333333333]", "MF4='ZE':'trimf',[0 1]"),
       "'trimf' takes 3 parameters, got 2"},
      {"c.fis", edit(fis, "4, 4 (1) : 1", "4, 9 (1) : 1"), "term index 9 but the variable has 7 terms"},
      {"d.fll", edit(fll, "then U is PB", "then U is PX"), "rule names unknown term \"PX\""},
      {"e.fll", edit(fll, "if S is PB", "if Q is PB"), "rule names unknown variable \"Q\""},
      {"f.fis", slurp(kPresets / "fuzzy_pid_tuner.fis"), "must have 1 input (s) and 1 output, it has 2 and 1"},
  };
  for (const auto& c : cases) {
    const CommandResult r = simulate(controller_with(c.file, c.text));
    EXPECT_EQ(r.exit_status, 2) << c.file << ": " << r.err;
    EXPECT_NE(r.err.find(c.file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.file << ": " << r.err;
    if (c.file != "f.fis") EXPECT_NE(r.err.find(": line "), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "run")) << c.file;
  }
}

TEST_F(FuzzyCli, TunedFuzzySystemIsInTheGainsAndExportsAsFisAndFll) {
  const json scenario = {
      {"schema_version", 1},
      {"name", "fuzzy-small"},
      {"simulation", {{"sample_period", 1e-3}, {"horizon", 0.3}}},
      {"cases", {{{"name", "no_load"}, {"trajectory", {{"type", "ch5_fast"}}}}}},
      {"design",
       {{"controller", "task_fsmc_pi"},
        {"params", {{"lambda", 6}, {"k", 6000}, {"ki", 5000}, {"s_scale", 0.05},
                    {"switching", {{"file", (kPresets / "task_fsmc_switching.fis").string()}}}}},
        {"search", {{"s_scale", {{"lower", 0.01}, {"upper", 1}, {"log", true}}},
                    {"switching.S.breakpoints", {{"lower", 0.25}, {"upper", 4}, {"symmetric", true}}},
                    {"switching.rules", {{"lower", 0}, {"upper", 6}}}}},
        {"objectives", {{{"metric", "rms_error"}}, {{"metric", "chattering"}}}},
        {"ga", {{"population", 6}, {"generations", 2}}},
        {"refine", {{"enabled", false}}}}}};
  write_file(dir_ / "s.json", scenario.dump());
  CommandResult r = run_sptune("design -q " + (dir_ / "s.json").string() + " --out " + (dir_ / "d").string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const json gains = json::parse(slurp(dir_ / "d" / "gains.json"));
  const json& sw = gains["controller"]["params"]["switching"];
  ASSERT_TRUE(sw.contains("fll")) << sw.dump();
  const FuzzySystem tuned = FuzzySystem::parse(sw["fll"].get<std::string>(), FuzzyFormat::fll, "gains");

  r = run_sptune("export -q " + (dir_ / "d" / "gains.json").string() + " --fuzzy-dir " + (dir_ / "x").string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  for (const char* name : {"switching.fis", "switching.fll"}) {
    const std::filesystem::path p = dir_ / "x" / name;
    ASSERT_TRUE(std::filesystem::exists(p)) << name;
    const FuzzySystem back = FuzzySystem::parse(slurp(p), fuzzy_format_of_path(p.string()), p.string());
    FuzzyReference a(tuned), b(back);
    std::mt19937_64 rng(5);
    for (int k = 0; k < 2000; ++k) {
      const double s = std::uniform_real_distribution<double>(-1.2, 1.2)(rng);
      double ya = 0, yb = 0;
      a.process(std::span<const double>(&s, 1), std::span<double>(&ya, 1));
      b.process(std::span<const double>(&s, 1), std::span<double>(&yb, 1));
      ASSERT_NEAR(ya, yb, 1e-9) << name << " at s = " << s;
    }
  }
  // The exported .fis runs as a controller's switching system.
  const json c = {{"type", "task_fsmc_pi"},
                  {"params", {{"lambda", 6}, {"k", 6000}, {"ki", 5000}, {"s_scale", 0.05},
                              {"switching", {{"file", "x/switching.fis"}}}}}};
  write_file(dir_ / "c.json", c.dump());
  EXPECT_EQ(simulate((dir_ / "c.json").string()).exit_status, 0);

  // The header names the fuzzy system instead of failing on it.
  r = run_sptune("export " + (dir_ / "d" / "gains.json").string() + " -f header");
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("switching: a fuzzy system"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace sptune::test
