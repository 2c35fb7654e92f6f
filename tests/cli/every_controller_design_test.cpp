// Every controller type sptune knows is designed end to end from the CLI
// with a tiny GA (population 4, one generation, one searched gain), and the
// gains file it writes, simulated again, gives the objectives it records: the
// gene-to-law path and the file path agree for every type. A type added to
// the registry without an entry here fails the first test.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>

#include "lib/control/controller_registry.hpp"
#include "tests/cli/case_metrics.hpp"
#include "tests/cli/run_command.hpp"

namespace sptune::test {
namespace {

using nlohmann::json;

const std::string kPresets = std::string(SPTUNE_SOURCE_DIR) + "/scenarios/thesis/controllers/";

struct TypeDesign {
  json params;
  std::string gene;  // the one searched gain
  double lower, upper;
};

const std::map<std::string, TypeDesign>& designs() {
  static const std::map<std::string, TypeDesign> kDesigns = {
      {"pid", {{{"kp", 1e6}, {"kd", 1e4}, {"ki", 1e3}}, "kp", 1e5, 1e7}},
      {"task_smc", {{{"lambda", 200}, {"k", 1000}, {"psi", 0.5}}, "k", 200, 5000}},
      {"task_ismc", {{{"g1", 117}, {"k", 7983}, {"kp", 4e4}, {"kd", 200}, {"phi", 1.0}}, "k", 1000, 2e4}},
      {"joint_ismc", {{{"gs1", 500}, {"kp", 4e4}, {"kd", 400}, {"k", 6000}, {"phi", 1.0}}, "k", 1000, 1e4}},
      {"computed_torque_pd", {{{"kp", 1e4}, {"kd", 200}}, "kp", 1e3, 1e5}},
      {"hybrid_sync_smc", {{{"lambda1", 300}, {"lambda3", 30}, {"k", 1000}, {"psi", 0.3}}, "k", 400, 4000}},
      {"fuzzy_pid",
       {{{"kp0", 3e5},
         {"kd0", 3e3},
         {"ki0", 1e3},
         {"error_scale", 2e-5},
         {"rate_scale", 2e-4},
         {"alpha_scale", 10},
         {"tuner", {{"file", kPresets + "fuzzy_pid_tuner.fis"}}}},
        "kp0",
        5e4,
        5e5}},
      {"task_fsmc",
       {{{"lambda", 6}, {"k", 6000}, {"s_scale", 0.5}, {"switching", {{"file", kPresets + "task_fsmc_switching.fis"}}}},
        "k",
        1000,
        1e4}},
      {"task_fsmc_pi",
       {{{"lambda", 6},
         {"k", 6000},
         {"ki", 5000},
         {"s_scale", 0.5},
         {"switching", {{"file", kPresets + "task_fsmc_switching.fis"}}}},
        "ki",
        1000,
        1e4}},
      {"task_nfsmc",
       {{{"lambda", 100},
         {"k", 3000},
         {"s_scale", 0.02},
         {"network_scale", 300},
         {"switching", {{"file", kPresets + "task_fsmc_switching.fis"}}}},
        "k",
        1000,
        6000}},
  };
  return kDesigns;
}

json tiny_design(const std::string& type, const TypeDesign& d) {
  return {{"schema_version", 1},
          {"name", "every-" + type},
          {"simulation", {{"sample_period", 0.001}, {"horizon", 0.1}}},
          {"cases", {{{"name", "no_load"}, {"trajectory", {{"type", "ch5_fast"}}}}}},
          {"design",
           {{"controller", type},
            {"params", d.params},
            {"search", {{d.gene, {{"lower", d.lower}, {"upper", d.upper}, {"log", true}}}}},
            {"objectives", {{{"metric", "rms_error"}}, {{"metric", "chattering"}}}},
            {"ga", {{"population", 4}, {"generations", 1}}},
            {"refine", {{"enabled", false}}}}}};
}

TEST(EveryControllerDesign, EveryRegisteredTypeHasADesignHere) {
  for (const auto& type : controller_types())
    EXPECT_TRUE(designs().count(std::string(type))) << type << " is never designed end to end";
}

TEST(EveryControllerDesign, EachTypeDesignsAndItsGainsReproduceTheirObjectives) {
  const auto dir = make_temp_dir("every-design");
  for (const auto& [type, d] : designs()) {
    const auto scenario = dir / (type + ".json");
    write_file(scenario, tiny_design(type, d).dump(2));
    const auto out = dir / type;
    const auto r = run_sptune("design -q " + scenario.string() + " --threads 2 --no-certificate --out " + out.string());
    ASSERT_EQ(r.exit_status, 0) << type << ": " << r.err;
    ASSERT_TRUE(std::filesystem::exists(out / "gains.json")) << type << ": no feasible design\n" << r.out << r.err;
    const json gains = json::parse(read_file(out / "gains.json"));
    EXPECT_EQ(gains["controller"]["type"], type);
    const auto sim = run_sptune("simulate -q " + scenario.string() + " -c " + (out / "gains.json").string() +
                                " --out " + (dir / (type + "-sim")).string());
    ASSERT_EQ(sim.exit_status, 0) << type << ": " << sim.err;
    const json m = json::parse(read_file(dir / (type + "-sim") / "metrics.json"));
    EXPECT_EQ(worst_translation_rms(m["cases"][0]), gains["objectives_per_case"]["no_load"]["worst rms_error[x,y,z]"].get<double>()) << type;
    EXPECT_EQ(m["cases"][0]["metrics"]["effort"]["chattering"].get<double>(),
              gains["objectives_per_case"]["no_load"]["worst chattering"].get<double>())
        << type;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sptune::test
