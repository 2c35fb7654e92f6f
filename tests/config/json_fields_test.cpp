// The field-list machinery: load, save and schema walk one list.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <set>

#include "lib/config/json_loader.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/config/json_schema.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "lib/sim/sim_options.hpp"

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

enum class Shade { dark, light_blue };
constexpr std::array<EnumName<Shade>, 2> enum_names(Shade) { return {{{Shade::dark, "dark"}, {Shade::light_blue, "light_blue"}}}; }

struct Painted {
  Shade shade = Shade::dark;
  std::optional<Shade> trim;

  template <class V>
  void visit_fields(V& f) {
    f.field("shade", shade, {.description = "the colour", .required = false});
    f.field("trim", trim);
  }
};

std::string painted_error(const char* text) {
  try {
    load_from_json<Painted>(nlohmann::json::parse(text), JsonPath{"p.json", "/paint"});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonFields, NamedEnumsLoadSaveAndListTheirNames) {
  const auto p = load_from_json<Painted>(nlohmann::json::parse(R"({"shade":"light_blue","trim":"dark"})"), {});
  EXPECT_EQ(p.shade, Shade::light_blue);
  EXPECT_EQ(p.trim, Shade::dark);
  EXPECT_EQ(save_value(p), nlohmann::json::parse(R"({"shade":"light_blue","trim":"dark"})"));
  EXPECT_EQ(load_from_json<Painted>(nlohmann::json::object(), {}).shade, Shade::dark);
  EXPECT_EQ(enum_name(Shade::light_blue), "light_blue");
  EXPECT_EQ(enum_from_name<Shade>("dark"), Shade::dark);
  EXPECT_FALSE(enum_from_name<Shade>("Dark").has_value());
  const nlohmann::json sch = schema_of<Painted>(FieldDoc{});
  EXPECT_EQ(sch["properties"]["shade"]["type"], "string");
  EXPECT_EQ(sch["properties"]["shade"]["enum"], nlohmann::json::array({"dark", "light_blue"}));
  EXPECT_EQ(sch["properties"]["trim"]["enum"], nlohmann::json::array({"dark", "light_blue"}));
}

TEST(JsonFields, NamedEnumsAreParsedOnceAndRefusedAtTheirKey) {
  EXPECT_EQ(painted_error(R"({"shade":"light_bleu"})"),
            "p.json: /paint/shade: unknown value \"light_bleu\" (did you mean \"light_blue\"?); allowed: dark, light_blue");
  EXPECT_EQ(painted_error(R"({"trim":"red"})"), "p.json: /paint/trim: unknown value \"red\"; allowed: dark, light_blue");
  EXPECT_EQ(painted_error(R"({"shade":1})"), "p.json: /paint/shade: expected a string, got a number");
  // The integrator and the measurement, as a scenario names them.
  try {
    load_from_json<SimOptions>(nlohmann::json::parse(R"({"integrator":{"method":"rk5"}})"), JsonPath{"s.json", "/simulation"});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "s.json: /simulation/integrator/method: unknown value \"rk5\" (did you mean \"rk4\"?); "
                           "allowed: rk4, cvode_adams, cvode_bdf, arkode_erk, auto");
  }
  try {
    load_from_json<SimOptions>(nlohmann::json::parse(R"({"measurement":{"mode":"leg"}})"), JsonPath{"s.json", "/simulation"});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "s.json: /simulation/measurement/mode: unknown value \"leg\" (did you mean \"legs\"?); "
                           "allowed: ideal, legs, legs_nn, legs_hybrid");
  }
  const SimOptions automatic = load_from_json<SimOptions>(nlohmann::json::parse(R"({"integrator":{"method":"auto"}})"), {});
  EXPECT_EQ(automatic.integrator.method, IntegratorMethod::automatic);
  EXPECT_EQ(save_value(automatic)["integrator"]["method"], "auto");
}

// `saved` with only the keys `committed` has, and the keys it added: the
// fields newer than the committed file (saved with their defaults).
nlohmann::json restricted_to(const nlohmann::json& saved, const nlohmann::json& committed, std::set<std::string>& added) {
  if (saved.is_object() && committed.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, value] : saved.items()) {
      if (committed.contains(key))
        out[key] = restricted_to(value, committed.at(key), added);
      else
        added.insert(key);
    }
    return out;
  }
  if (saved.is_array() && committed.is_array() && saved.size() == committed.size()) {
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t i = 0; i < saved.size(); ++i) out.push_back(restricted_to(saved[i], committed[i], added));
    return out;
  }
  return saved;
}

TEST(JsonFields, CommittedResultsSaveTheirNamedEnumsAsTheyRead) {
  // The integrators of the default design's certificate and the worst samples
  // of the verification study (whole scenarios) save to the very same JSON,
  // but for the fields added since (arkode_erk's table), saved at their defaults.
  std::set<std::string> added;
  const std::filesystem::path results = std::filesystem::path(SPTUNE_SCENARIO_DIR) / "../results";
  const nlohmann::json run = read_json_file(results / "default-design/run.json");
  for (const char* key : {"checked", "reference", "second_reference"}) {
    const nlohmann::json& j = run.at("fixed_step_certificate").at(key);
    EXPECT_EQ(restricted_to(save_value(load_from_json<IntegratorSpec>(j, {})), j, added).dump(2), j.dump(2)) << key;
  }
  for (const char* study : {"design-delay0", "thesis-delay1"}) {
    const std::filesystem::path file = results / "verify-task-ismc" / study / "worst-sample.json";
    const nlohmann::json j = read_json_file(file);
    EXPECT_EQ(restricted_to(save_value(load_scenario(j, file.string())), j, added).dump(2), j.dump(2)) << file;
  }
  EXPECT_EQ(added, std::set<std::string>{"erk_table"});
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
