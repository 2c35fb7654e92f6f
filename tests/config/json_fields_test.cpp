// The field-list machinery: load, save and schema walk one list.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "lib/config/json_loader.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/config/json_schema.hpp"
#include "lib/scenario/scenario_file.hpp"

namespace sptune {
namespace {

struct Sample {
  double gain = 1.0;
  std::optional<double> limit;
  Vec3 v = Vec3::Zero();
  std::vector<int> n;

  template <class V>
  void visit_fields(V& f) {
    f.field("gain", gain, {.unit = "N/m", .bounds = Bounds::positive(), .required = false});
    f.field("limit", limit, {.bounds = Bounds::closed(0, 10)});
    f.field("v", v);
    f.field("n", n, {.required = false});
  }
};

std::string load_error(const char* text) {
  try {
    load_from_json<Sample>(nlohmann::json::parse(text), JsonPath{"s.json", ""});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonFields, LoadsDefaultsAndOptionals) {
  const auto s = load_from_json<Sample>(nlohmann::json::parse(R"({"v":[1,2,3]})"), {});
  EXPECT_EQ(s.gain, 1.0);
  EXPECT_FALSE(s.limit.has_value());
  EXPECT_EQ(s.v, Vec3(1, 2, 3));
}

TEST(JsonFields, ErrorsNameFilePathAndRange) {
  EXPECT_EQ(load_error(R"({"v":[1,2,3],"gain":-1})"),
            "s.json: /gain: value -1 out of range: must be > 0 N/m");
  EXPECT_EQ(load_error(R"({"v":[1,2,3],"limit":11})"), "s.json: /limit: value 11 out of range: must be in [0, 10]");
  EXPECT_EQ(load_error(R"({"v":[1,2]})"), "s.json: /v: expected an array of 3 numbers, got an array of 2 items");
  EXPECT_EQ(load_error(R"({"v":[1,"2",3]})"), "s.json: /v/1: expected a number, got a string");
  EXPECT_EQ(load_error(R"({})"), "s.json: /: missing required key \"v\"");
  EXPECT_NE(load_error(R"({"v":[1,2,3],"gian":2})").find("unknown key \"gian\" (did you mean \"gain\"?)"),
            std::string::npos);
  EXPECT_NE(load_error(R"({"v":[1,2,3],"n":[1.5]})").find("/n/0: expected an integer"), std::string::npos);
  // Integers beyond int are refused, not wrapped (4294967308 would wrap to 12).
  EXPECT_NE(load_error(R"({"v":[1,2,3],"n":[4294967308]})").find("/n/0: value out of range: must be an int"),
            std::string::npos);
  EXPECT_NE(load_error(R"({"v":[1,2,3],"n":[-4294967308]})").find("/n/0: value out of range"), std::string::npos);
  EXPECT_NE(load_error(R"({"v":[1,2,3],"n":[18446744073709551615]})").find("/n/0: value out of range"),
            std::string::npos);
}

TEST(JsonFields, BoundsRejectNonFiniteValues) {
  EXPECT_FALSE(Bounds::any().contains(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(Bounds::any().contains(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(Bounds::non_negative().contains(-1e-300));
  EXPECT_TRUE(Bounds::non_negative().contains(0.0));
  EXPECT_FALSE(Bounds::positive().contains(0.0));
  EXPECT_EQ(Bounds::closed(1, 2).describe(), "in [1, 2]");
}

TEST(JsonFields, SaveThenLoadRoundTrips) {
  Sample s;
  s.gain = 2.5;
  s.limit = 3.0;
  s.v = Vec3(0.1, -0.2, 1e-17);
  s.n = {4, 5};
  const nlohmann::json j = save_value(s);
  const auto back = load_from_json<Sample>(j, {});
  EXPECT_EQ(back.gain, s.gain);
  EXPECT_EQ(back.limit, s.limit);
  EXPECT_EQ(back.v, s.v);
  EXPECT_EQ(back.n, s.n);
}

TEST(JsonFields, SchemaFollowsFieldList) {
  const nlohmann::json sch = schema_of<Sample>(FieldDoc{});
  EXPECT_EQ(sch["additionalProperties"], false);
  EXPECT_EQ(sch["required"], nlohmann::json::array({"v"}));
  EXPECT_EQ(sch["properties"]["gain"]["exclusiveMinimum"], 0.0);
  EXPECT_EQ(sch["properties"]["limit"]["maximum"], 10.0);
  EXPECT_EQ(sch["properties"]["v"]["minItems"], 3);
}

TEST(JsonFields, DefaultScenarioRoundTripsThroughSave) {
  const ScenarioSpec s = default_scenario();
  const ScenarioSpec back = load_scenario(save_value(s), "saved");
  EXPECT_EQ(save_value(back), save_value(s));
}

TEST(JsonFields, ThesisPresetFileEqualsEmbeddedDefault) {
  const ScenarioSpec file = load_scenario_file(std::filesystem::path(SPTUNE_SCENARIO_DIR) / "thesis/platform.json");
  EXPECT_EQ(save_value(file), save_value(default_scenario()));
}

TEST(JsonFields, CommittedSchemaIsUpToDate) {
  // Regenerate with: sptune schema > scenarios/schema/scenario.schema.json
  const nlohmann::json committed =
      read_json_file(std::filesystem::path(SPTUNE_SCHEMA_DIR) / "scenario.schema.json");
  EXPECT_EQ(committed, scenario_schema());
}

}  // namespace
}  // namespace sptune

namespace sptune {
namespace {

TEST(JsonFile, DeepNestingIsRefusedWhileParsingNamingTheLimit) {
  // 10^6 levels once overflowed the stack where the document was copied;
  // now the parser refuses it at the limit, and documents below it still load.
  const std::string deep = "{\"a\": " + std::string(1000000, '[') + std::string(1000000, ']') + "}";
  try {
    (void)parse_json_text(deep, "deep.json");
    FAIL() << "a document nested a million levels deep was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("deep.json: JSON nested deeper than 256 levels"), std::string::npos) << e.what();
  }
  const std::string ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  const nlohmann::json doc = parse_json_text(ok, "ok.json");
  const nlohmann::json copy = doc;  // copies recurse: fine at this depth
  EXPECT_EQ(copy, doc);
  EXPECT_THROW((void)parse_json_text("[" + ok + "]", "over.json"), InputError);
}

}  // namespace
}  // namespace sptune
