// The bad-input matrix of docs/reliability.md, row by row through the CLI:
// every input kind (scenario, controller file, gains.json, fuzzy system,
// network, uncertainty file, checkpoint, model and fk requests) against every
// class of bad input that applies to it (malformed, truncated, wrong type,
// unknown key, out of range, non-finite, huge, deeply nested, wrong version,
// another platform). Each must end with exit status 2 and a message that
// names the file and, for JSON, where in it; the fuzz harnesses (tests/fuzz/)
// check the same loaders on inputs nobody wrote by hand.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/cli/run_command.hpp"

namespace sptune::test {
namespace {

using nlohmann::json;

struct Row {
  const char* kind;
  const char* bad;                     // the class of bad input
  std::string file;                    // written as <dir>/<name>, named {file} in `command`
  std::string text;
  std::string command;                 // sptune arguments; {file} and {dir} are replaced
  std::vector<std::string> expected;   // every one in stderr; {file} replaced
  std::string input = "";              // stdin
};

std::string replaced(std::string s, const std::string& key, const std::string& value) {
  for (std::size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size()))
    s.replace(at, key.size(), value);
  return s;
}

std::string deep(int levels) { return std::string(levels, '[') + std::string(levels, ']'); }

std::string text_of(const std::filesystem::path& p) { return read_file(p); }

class BadInputMatrix : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("matrix"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  void check(const std::vector<Row>& rows) {
    for (const Row& row : rows) {
      const std::string file = (dir_ / row.file).string();
      write_file(file, row.text);
      const std::string command = replaced(replaced(row.command, "{file}", file), "{dir}", dir_.string());
      const CommandResult r = run_sptune(command, row.input);
      const std::string what = std::string(row.kind) + ", " + row.bad + ": sptune " + command;
      EXPECT_EQ(r.exit_status, 2) << what << "\n" << r.err;
      for (const std::string& e : row.expected)
        EXPECT_NE(r.err.find(replaced(e, "{file}", file)), std::string::npos)
            << what << "\nexpected \"" << replaced(e, "{file}", file) << "\" in:\n" << r.err;
      EXPECT_EQ(r.err.find("internal error"), std::string::npos) << what << "\n" << r.err;
      EXPECT_FALSE(std::filesystem::exists(dir_ / "out")) << what << ": an output folder was made";
    }
  }
  std::filesystem::path dir_;
};

json thesis_file(const std::string& relative) {
  return json::parse(read_file(std::filesystem::path(SPTUNE_SOURCE_DIR) / "scenarios" / relative));
}

TEST_F(BadInputMatrix, Scenario) {
  const std::string good = thesis_file("thesis/ch5_fast_loaded.json").dump(1);
  json wrong_type = json::parse(good), unknown = json::parse(good), range = json::parse(good),
       huge = thesis_file("thesis/platform.json"), version = json::parse(good), version_text = json::parse(good);
  wrong_type["simulation"]["horizon"] = "long";
  unknown["simulaton"] = json::object();
  range["simulation"]["sample_period"] = -1;
  huge["platform"]["home_pose"][2] = 1e308;
  version["schema_version"] = 7;
  version_text["schema_version"] = "1";
  const std::string cmd = "simulate {file} --out {dir}/out";
  check({
      {"scenario", "malformed", "s.json", "{\"name\": \"x\",, }", cmd, {"{file}: malformed JSON at line 1"}},
      {"scenario", "truncated", "s.json", good.substr(0, good.size() / 2), cmd, {"{file}: malformed JSON"}},
      {"scenario", "empty", "s.json", "", cmd, {"{file}: malformed JSON at line 1, column 1"}},
      {"scenario", "wrong type", "s.json", wrong_type.dump(), cmd, {"{file}: /simulation/horizon: expected a number"}},
      {"scenario", "top level not an object", "s.json", "[1, 2]", cmd, {"{file}: /: expected an object"}},
      {"scenario", "unknown key", "s.json", unknown.dump(), cmd, {"{file}: /: unknown key \"simulaton\"", "did you mean"}},
      {"scenario", "out of range", "s.json", range.dump(), cmd, {"{file}: /simulation/sample_period", "out of range"}},
      {"scenario", "non-finite", "s.json", replaced(good, "\"mass\": 200", "\"mass\": 1e999"), cmd,
       {"{file}: invalid JSON value (numbers must be finite doubles)"}},
      {"scenario", "huge", "s.json", huge.dump(), cmd, {"{file}", "home pose lies outside the workspace"}},
      {"scenario", "deeply nested", "s.json", "{\"description\": " + deep(1000000) + "}", cmd,
       {"{file}: JSON nested deeper than 256 levels"}},
      {"scenario", "wrong version", "s.json", version.dump(), cmd, {"{file}: /schema_version", "[1, 1]"}},
      {"scenario", "wrong version type", "s.json", version_text.dump(), cmd, {"{file}: /schema_version: expected an integer"}},
  });
}

TEST_F(BadInputMatrix, ControllerFile) {
  const std::string cmd = "simulate -c {file} --horizon 0.01 --out {dir}/out";
  const std::string fsmc = thesis_file("thesis/controllers/task_fsmc.json").dump();
  const json ismc = thesis_file("thesis/controllers/task_ismc.json");
  json wrong_type = ismc, unknown = ismc, range = ismc;
  wrong_type["params"]["kp"] = "high";
  unknown["params"]["kx"] = 1;
  range["params"]["phi"] = -1;
  check({
      {"controller", "malformed", "c.json", "{\"type\": \"task_ismc\" \"params\": {}}", cmd, {"{file}: malformed JSON"}},
      {"controller", "truncated", "c.json", "{\"type\": \"task_ismc\", \"params\": {\"kp\": 4", cmd, {"{file}: malformed JSON"}},
      {"controller", "wrong type", "c.json", wrong_type.dump(), cmd, {"{file}: /params/kp"}},
      {"controller", "unknown key", "c.json", unknown.dump(), cmd, {"{file}: /params: unknown key \"kx\""}},
      {"controller", "unknown type", "c.json", R"({"type": "task_ismcc"})", cmd, {"{file}: /type", "did you mean \"task_ismc\""}},
      {"controller", "out of range", "c.json", range.dump(), cmd, {"{file}: /params/phi"}},
      {"controller", "non-finite", "c.json", R"({"type": "task_ismc", "params": {"kp": 1e999}})", cmd,
       {"{file}: invalid JSON value"}},
      {"controller", "deeply nested", "c.json", "{\"type\": \"task_ismc\", \"params\": {\"kp\": " + deep(1000000) + "}}",
       cmd, {"{file}: JSON nested deeper than 256 levels"}},
      {"controller", "a fuzzy system file that is missing", "c.json",
       replaced(fsmc, "task_fsmc_switching.fis", "nope.fis"), cmd, {"{file}: /params/switching", "nope.fis"}},
  });
}

TEST_F(BadInputMatrix, GainsFile) {
  json g = json::parse(R"({"schema_version": 1, "scenario": "s", "scenario_hash": "0123456789abcdef", "seed": 1})");
  g["controller"] = thesis_file("thesis/controllers/task_ismc.json");  // kp 40000.0
  json version = g, unknown = g, range = g;
  version["schema_version"] = 99;
  unknown["controller"]["params"]["kx"] = 1;
  range["controller"]["params"]["kd"] = -5;
  const std::string text = g.dump();
  for (const char* cmd : {"export {file}", "simulate -c {file} --horizon 0.01 --out {dir}/out"})
    check({
        {"gains", "malformed", "g.json", "{\"schema_version\": 1,, }", cmd, {"{file}: malformed JSON"}},
        {"gains", "truncated", "g.json", text.substr(0, text.size() / 2), cmd, {"{file}: malformed JSON"}},
        {"gains", "wrong type", "g.json", replaced(text, "\"seed\":1", "\"seed\":\"one\""), cmd, {"{file}: /seed"}},
        {"gains", "unknown key", "g.json", unknown.dump(), cmd, {"{file}: /controller/params: unknown key \"kx\""}},
        {"gains", "out of range", "g.json", range.dump(), cmd, {"{file}: /controller/params/kd"}},
        {"gains", "non-finite", "g.json", replaced(text, "40000.0", "1e999"), cmd, {"{file}: invalid JSON value"}},
        {"gains", "deeply nested", "g.json", replaced(text, "40000.0", deep(1000000)), cmd,
         {"{file}: JSON nested deeper than 256 levels"}},
        {"gains", "wrong version", "g.json", version.dump(), cmd, {"{file}: /schema_version: version 99 is not supported"}},
    });
}

TEST_F(BadInputMatrix, FuzzySystemFile) {
  // Named by a controller file beside it, as the thesis presets do.
  const std::string fis = read_file(std::filesystem::path(SPTUNE_SOURCE_DIR) / "scenarios/thesis/controllers/task_fsmc_switching.fis");
  const std::string controller = replaced(thesis_file("thesis/controllers/task_fsmc.json").dump(), "task_fsmc_switching.fis",
                                          "s.fis");
  write_file(dir_ / "c.json", controller);
  const std::string cmd = "simulate -c {dir}/c.json --horizon 0.01 --out {dir}/out";
  check({
      {"fuzzy", "malformed", "s.fis", "this is not a fuzzy system\n", cmd, {"{file}"}},
      {"fuzzy", "truncated", "s.fis", fis.substr(0, fis.size() / 2), cmd, {"{file}"}},
      {"fuzzy", "wrong type", "s.fis", replaced(fis, "NumInputs=1", "NumInputs=one"), cmd, {"{file}: line", "NumInputs"}},
      {"fuzzy", "unknown key", "s.fis", replaced(fis, "NumRules=", "NumRulez="), cmd, {"{file}: line", "unknown key \"NumRulez\""}},
      {"fuzzy", "unknown method", "s.fis", replaced(fis, "AggMethod='max'", "AggMethod='most'"), cmd,
       {"{file}: line", "unknown AggMethod 'most'"}},
      {"fuzzy", "out of range", "s.fis", replaced(fis, "NumInputs=1", "NumInputs=0"), cmd, {"{file}: line", "NumInputs"}},
      {"fuzzy", "non-finite", "s.fis", replaced(fis, "Range=[-1 1]", "Range=[-1 nan]"), cmd, {"{file}"}},
      {"fuzzy", "huge", "s.fis", replaced(fis, "NumInputs=1", "NumInputs=1e10"), cmd, {"{file}: line", "positive integer"}},
  });
}

TEST_F(BadInputMatrix, NetworkFile) {
  const json net = json::parse(read_file(std::filesystem::path(SPTUNE_SOURCE_DIR) / "tests/fuzz/seeds/fk_network_small.json"));
  json wrong_type = net, unknown = net, range = net, version = net, platform = net;
  wrong_type["layers"] = "6-3-6";
  unknown["layer"] = 3;
  range["input_scale"][0] = 0;
  version["schema_version"] = 2;
  platform["platform_hash"] = "fnv1a64:0000000000000000";
  const std::string text = net.dump();
  const std::string cmd = "fk --method hybrid --net {file}";
  const std::string request = R"({"lengths": [1.75, 1.75, 1.75, 1.75, 1.75, 1.75]})";
  check({
      {"network", "malformed", "n.json", "{\"layers\": [6 3 6]}", cmd, {"{file}: malformed JSON"}, request},
      {"network", "truncated", "n.json", text.substr(0, text.size() / 2), cmd, {"{file}: malformed JSON"}, request},
      {"network", "wrong type", "n.json", wrong_type.dump(), cmd, {"{file}: /layers"}, request},
      {"network", "unknown key", "n.json", unknown.dump(), cmd, {"{file}", "unknown key \"layer\""}, request},
      {"network", "out of range", "n.json", range.dump(), cmd, {"{file}: /input_scale/0"}, request},
      {"network", "non-finite", "n.json", replaced(text, "\"input_scale\":[", "\"input_scale\":[1e999,"), cmd,
       {"{file}: invalid JSON value"}, request},
      {"network", "deeply nested", "n.json", "{\"layers\": " + deep(1000000) + "}", cmd,
       {"{file}: JSON nested deeper than 256 levels"}, request},
      {"network", "wrong version", "n.json", version.dump(), cmd, {"{file}: /schema_version"}, request},
      {"network", "another platform", "n.json", platform.dump(), cmd, {"{file}", "trained for another platform"}, request},
  });
}

TEST_F(BadInputMatrix, UncertaintyFile) {
  const std::string good = read_file(std::filesystem::path(SPTUNE_SOURCE_DIR) / "tests/fuzz/seeds/uncertainty_choice_delay.json");
  const std::string cmd = "verify --uncertainty {file} -n 2 --no-sensitivity -o {dir}/out";
  check({
      {"uncertainty", "malformed", "u.json", "{\"samples\": 10,, }", cmd, {"{file}: malformed JSON"}},
      {"uncertainty", "truncated", "u.json", good.substr(0, good.size() / 2), cmd, {"{file}: malformed JSON"}},
      {"uncertainty", "wrong type", "u.json", replaced(good, "\"samples\": 20", "\"samples\": \"many\""), cmd, {"{file}: /samples"}},
      {"uncertainty", "unknown key", "u.json", replaced(good, "\"samples\"", "\"sample\""), cmd, {"{file}", "unknown key \"sample\""}},
      {"uncertainty", "unknown parameter", "u.json", replaced(good, "leg_mass_scale", "leg_mass_scal"), cmd,
       {"{file}: /parameters", "did you mean \"leg_mass_scale\""}},
      {"uncertainty", "out of range", "u.json", replaced(good, "\"std\": 0.05", "\"std\": -1"), cmd,
       {"{file}: /parameters/leg_mass_scale/std"}},
      {"uncertainty", "non-finite", "u.json", replaced(good, "\"std\": 0.05", "\"std\": 1e999"), cmd, {"{file}: invalid JSON value"}},
      {"uncertainty", "huge", "u.json", replaced(good, "[0, 100, 250]", "[0, 100, 1e308]"), cmd,
       {"{file}: /parameters/payload_mass"}},
      {"uncertainty", "deeply nested", "u.json", "{\"cases\": " + deep(1000000) + "}", cmd,
       {"{file}: JSON nested deeper than 256 levels"}},
  });
}

TEST_F(BadInputMatrix, Requests) {
  const std::string home = R"("pose": [0, 0, 1.6, 0, 0, 0])";
  check({
      {"model", "malformed", "r.json", "{" + home + ",}", "model {file}", {"{file}: malformed JSON"}},
      {"model", "truncated", "r.json", "{\"pose\": [0, 0, 1.6", "model {file}", {"{file}: malformed JSON"}},
      {"model", "wrong type", "r.json", R"({"pose": "home"})", "model {file}", {"{file}: /pose: expected an array of 6 numbers"}},
      {"model", "unknown key", "r.json", "{" + home + ", \"speed\": 1}", "model {file}", {"{file}", "unknown key \"speed\""}},
      {"model", "out of range", "r.json", R"({"pose": [0, 0, 1.6, 0, 0, 0], "payload": {"mass": -1}})", "model {file}",
       {"{file}: /payload/mass"}},
      {"model", "non-finite", "r.json", R"({"pose": [0, 0, 1e999, 0, 0, 0]})", "model {file}", {"{file}: invalid JSON value"}},
      {"model", "huge", "r.json", "{" + home + R"(, "forces": [1e308, 1e308, 1e308, 1e308, 1e308, 1e308]})", "model {file}",
       {"{file}", "not finite"}},
      {"model", "deeply nested", "r.json", "{\"pose\": " + deep(1000000) + "}", "model {file}",
       {"{file}: JSON nested deeper than 256 levels"}},
      {"fk", "malformed", "r.json", R"({"lengths": [1.7 1.7]})", "fk {file}", {"{file}: malformed JSON"}},
      {"fk", "truncated", "r.json", R"({"lengths": [1.7, 1.7)", "fk {file}", {"{file}: malformed JSON"}},
      {"fk", "wrong type", "r.json", R"({"lengths": [1.7, 1.7, 1.7, 1.7, 1.7, 1.7], "max_iterations": 2.5})", "fk {file}",
       {"{file}: /max_iterations"}},
      {"fk", "unknown key", "r.json", R"({"lenghts": [1.7, 1.7, 1.7, 1.7, 1.7, 1.7]})", "fk {file}",
       {"{file}", "unknown key \"lenghts\"", "did you mean \"lengths\""}},
      {"fk", "out of range", "r.json", R"({"lengths": [1.7, 1.7, 1.7, 1.7, 1.7, 1.7], "max_iterations": 0})", "fk {file}",
       {"{file}: /max_iterations"}},
      {"fk", "non-finite", "r.json", R"({"lengths": [1.7, 1.7, 1e999, 1.7, 1.7, 1.7]})", "fk {file}", {"{file}: invalid JSON value"}},
      {"fk", "huge tolerance", "r.json", R"({"lengths": [1.7, 1.7, 1.7, 1.7, 1.7, 1.7], "tolerance": 1e308})", "fk {file}",
       {"{file}: /tolerance"}},
      {"fk", "deeply nested", "r.json", "{\"lengths\": " + deep(1000000) + "}", "fk {file}",
       {"{file}: JSON nested deeper than 256 levels"}},
  });
}

TEST_F(BadInputMatrix, Checkpoint) {
  // A one-generation run of a small design writes the checkpoint the rows damage.
  const json design = json::parse(R"({
    "schema_version": 1, "name": "small",
    "controller": {"type": "task_ismc", "params": {"g1": 117, "k": 7983, "kp": 4e4, "kd": 200, "phi": 0.01}},
    "simulation": {"sample_period": 0.001, "horizon": 0.1},
    "cases": [{"name": "no_load", "trajectory": {"type": "ch5_fast"}}],
    "design": {"controller": "task_ismc", "params": {"g1": 117, "k": 7983, "kp": 4e4, "kd": 200, "phi": 0.01},
      "search": {"kp": {"lower": 1e3, "upper": 1e5, "log": true}, "phi": {"lower": 0.001, "upper": 2, "log": true}},
      "objectives": [{"metric": "rms_error"}, {"metric": "chattering"}],
      "ga": {"population": 4, "generations": 1}}})");
  write_file(dir_ / "d.json", design.dump());
  ASSERT_EQ(run_sptune("design " + (dir_ / "d.json").string() + " -q --no-refine --out " + (dir_ / "first").string())
                .exit_status,
            0);
  const std::string good = read_file(dir_ / "first/checkpoint.json");
  const json c = json::parse(good);
  json wrong_type = c, range = c, outside = c, huge = c, version = c, other = c;
  wrong_type["state"]["generation"] = "one";
  range["state"]["generation"] = -3;
  outside["state"]["population"]["decisions"][0][0] = 1e308;
  huge["state"]["generation"] = 1000000000000;
  version["version"] = 99;
  other["settings"]["seed"] = 2;
  const std::string cmd = "design {dir}/d.json -q --no-refine --resume {file} --out {dir}/out";
  check({
      {"checkpoint", "malformed", "c.json", "{\"format\": ,}", cmd, {"{file}: truncated or not valid JSON"}},
      {"checkpoint", "truncated", "c.json", good.substr(0, good.size() / 2), cmd, {"{file}: truncated or not valid JSON"}},
      {"checkpoint", "not a checkpoint", "c.json", design.dump(), cmd, {"{file}: not an sptune GA checkpoint"}},
      {"checkpoint", "wrong type", "c.json", wrong_type.dump(), cmd, {"{file}: /state/generation"}},
      {"checkpoint", "out of range", "c.json", range.dump(), cmd, {"{file}: /state/generation"}},
      {"checkpoint", "decision outside its gene", "c.json", outside.dump(), cmd,
       {"{file}: /state/population/decisions/0/0", "outside its gene"}},
      {"checkpoint", "non-finite", "c.json", replaced(good, "\"generation\": 1", "\"generation\": 1e999"), cmd,
       {"{file}: truncated or not valid JSON"}},
      {"checkpoint", "huge", "c.json", huge.dump(), cmd, {"{file}: /state/history"}},
      {"checkpoint", "deeply nested", "c.json", "{\"format\": " + deep(1000000) + "}", cmd, {"{file}", "nested deeper"}},
      {"checkpoint", "wrong version", "c.json", version.dump(), cmd, {"{file}: /version: version 99 is not supported"}},
      {"checkpoint", "another run", "c.json", other.dump(), cmd, {"{file}: written by another run: seed is 2"}},
  });
}

}  // namespace
}  // namespace sptune::test
