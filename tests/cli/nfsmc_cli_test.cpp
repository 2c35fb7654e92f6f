// The platform NFSMC through the CLI: bad network parameters stop a run with
// exit 2 naming the key and write nothing; a design searching the network's
// size (an integer gene) and learning rate (nested keys) writes them back as
// parameters, and gives the same front for any --threads.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli/run_command.hpp"

namespace sptune::test {
namespace {

using nlohmann::json;

const std::string kFis = std::string(SPTUNE_SOURCE_DIR) + "/scenarios/thesis/controllers/task_fsmc_switching.fis";

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

json nfsmc() {
  return {{"lambda", 200}, {"k", 3e4}, {"s_scale", 0.01}, {"network_scale", 3000}, {"switching", {{"file", kFis}}},
          {"network", {{"hidden", 5}, {"learning_rate", 0.1}}}};
}

class NfsmcCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("nfsmc"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(NfsmcCli, BadNetworkParametersExitTwoNamingTheKey) {
  struct Case {
    std::string edit, key;
  };
  // Raw JSON text, so that a number too big for a double (read as infinity) can be written.
  const std::string base = nfsmc().dump();
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = base;
    const auto pos = t.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    return t.replace(pos, from.size(), to);
  };
  const std::vector<Case> cases = {{with("\"hidden\":5", "\"hidden\":0"), "/params/network/hidden"},
                                   {with("\"hidden\":5", "\"hidden\":-3"), "/params/network/hidden"},
                                   // JSON holds no infinity: the reader refuses the number itself
                                   // (a NaN from code is refused by key: tests/control/task_nfsmc_test.cpp)
                                   {with("\"learning_rate\":0.1", "\"learning_rate\":1e999"), "'1e999'"},
                                   {with("\"learning_rate\":0.1", "\"learning_rate\":-1"), "/params/network/learning_rate"},
                                   {with("\"lambda\":200", "\"lambda\":0"), "/params/lambda"},
                                   {with("\"lambda\":200", "\"lambda\":-5"), "/params/lambda"}};
  for (const Case& c : cases) {
    write_file(dir_ / "c.json", "{\"type\": \"task_nfsmc\", \"params\": " + c.edit + "}");
    const CommandResult r = run_sptune("simulate -q --horizon 0.01 -c " + (dir_ / "c.json").string() + " --out " +
                                       (dir_ / "run").string());
    EXPECT_EQ(r.exit_status, 2) << c.edit;
    EXPECT_NE(r.err.find(c.key), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "run")) << c.edit;
  }
}

TEST_F(NfsmcCli, DesignSearchesNetworkSizeAndLearningRateWithTheSameFrontForAnyThreads) {
  const json scenario = {
      {"schema_version", 1},
      {"name", "nfsmc-small"},
      {"simulation", {{"sample_period", 1e-3}, {"horizon", 0.3}}},
      {"cases", {{{"name", "loaded"}, {"trajectory", {{"type", "ch5_fast"}}},
                  {"payload", {{"mass", 200.0}, {"com", {0, 0, 0}},
                               {"inertia", {{12.5, 0, 0}, {0, 12.5, 0}, {0, 0, 25.0}}}}},
                  {"disturbance_max", 50.0}}}},
      {"design",
       {{"controller", "task_nfsmc"},
        {"params", nfsmc()},
        {"search", {{"lambda", {{"lower", 50}, {"upper", 400}, {"log", true}}},
                    {"network.hidden", {{"lower", 1}, {"upper", 12}, {"integer", true}}},
                    {"network.learning_rate", {{"lower", 0.001}, {"upper", 10}, {"log", true}}}}},
        {"objectives", {{{"metric", "rms_error"}}, {{"metric", "chattering"}}}},
        {"ga", {{"population", 6}, {"generations", 2}}},
        {"refine", {{"enabled", false}}}}}};
  write_file(dir_ / "s.json", scenario.dump());
  for (const char* threads : {"1", "2"}) {
    const CommandResult r = run_sptune("design -q " + (dir_ / "s.json").string() + " --threads " + threads +
                                       " --out " + (dir_ / ("d" + std::string(threads))).string());
    ASSERT_EQ(r.exit_status, 0) << r.err;
  }
  EXPECT_EQ(slurp(dir_ / "d1" / "pareto.csv"), slurp(dir_ / "d2" / "pareto.csv"));
  const json gains = json::parse(slurp(dir_ / "d1" / "gains.json"));
  const json& net = gains["controller"]["params"]["network"];
  ASSERT_TRUE(net["hidden"].is_number_integer()) << net.dump();
  EXPECT_GE(net["hidden"].get<int>(), 1);
  EXPECT_LE(net["hidden"].get<int>(), 12);
  EXPECT_GE(net["learning_rate"].get<double>(), 0.001);
  EXPECT_EQ(net["init_scale"].get<double>(), 0.5);  // unsearched fields keep the base value
}

TEST_F(NfsmcCli, BadNestedOrIntegerSearchKeysAreRefusedNamingTheKey) {
  struct Case {
    json search;
    std::string needle;
  };
  const json integer = {{"lower", 1}, {"upper", 12}, {"integer", true}};
  const std::vector<Case> cases = {
      {{{"network.hiden", integer}}, "hiden"},  // no such field: the loader names it
      {{{"lambda.x", {{"lower", 1}, {"upper", 2}}}}, "/design/search/lambda.x"},  // a number has no fields
      {{{"network.hidden", {{"lower", 0.6}, {"upper", 0.9}, {"integer", true}}}}, "no integer lies in"},
      {{{"network.hidden", {{"lower", 1}, {"upper", 9}, {"integer", true}, {"log", true}}}}, "log"},
      {{{"a~b", {{"lower", 1}, {"upper", 2}}}}, "/design/search/a~b"},
      {{{"switching.rules", {{"lower", 0}, {"upper", 6}}}, {"switching.foo", {{"lower", 1}, {"upper", 2}}}},
       "cannot be genes too"}};
  for (const Case& c : cases) {
    json scenario = {
        {"schema_version", 1},
        {"name", "nfsmc-bad"},
        {"simulation", {{"sample_period", 1e-3}, {"horizon", 0.1}}},
        {"cases", {{{"name", "c"}, {"trajectory", {{"type", "ch5_fast"}}}}}},
        {"design",
         {{"controller", "task_nfsmc"},
          {"params", nfsmc()},
          {"search", c.search},
          {"objectives", {{{"metric", "rms_error"}}}},
          {"ga", {{"population", 4}, {"generations", 1}}}}}};
    write_file(dir_ / "s.json", scenario.dump());
    const CommandResult r = run_sptune("design -q " + (dir_ / "s.json").string() + " --out " + (dir_ / "d").string());
    EXPECT_EQ(r.exit_status, 2) << c.search.dump() << "\n" << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "d"));
  }
}

}  // namespace
}  // namespace sptune::test
