#include "lib/scenario/scenario_file.hpp"

#include "lib/config/input_error.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/config/json_schema.hpp"
#include "lib/scenario/embedded_scenarios.hpp"

namespace sptune {
namespace {
constexpr const char* kDefaultSource = "<embedded default scenario>";
}  // namespace

ScenarioSpec load_scenario(const nlohmann::json& doc, const std::string& source) {
  // A scenario without a platform runs on the thesis platform (the embedded default).
  if (doc.is_object() && !doc.contains("platform")) {
    nlohmann::json full = doc;
    full["platform"] = parse_json_text(default_scenario_text(), kDefaultSource)["platform"];
    return load_from_json<ScenarioSpec>(full, JsonPath{source, ""});
  }
  return load_from_json<ScenarioSpec>(doc, JsonPath{source, ""});
}

ScenarioSpec load_scenario_file(const std::filesystem::path& path) {
  return load_scenario(read_json_file(path), path.string());
}

std::string_view default_scenario_text() { return embedded_scenario_text("platform"); }

std::string embedded_scenario_source(std::string_view name) {
  return "<embedded " + std::string(embedded_scenario_file(name)) + ">";
}

ScenarioSpec embedded_scenario(std::string_view name) {
  const std::string source = embedded_scenario_source(name);
  return load_scenario(parse_json_text(embedded_scenario_text(name), source), source);
}

ScenarioSpec default_scenario() {
  return load_scenario(parse_json_text(default_scenario_text(), kDefaultSource), kDefaultSource);
}

void ScenarioSpec::check(const FieldChecker& c) const {
  for (std::size_t i = 0; i < cases.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (cases[i].name == cases[j].name)
        c.fail("cases", "case name \"" + cases[i].name + "\" is used twice (cases " + std::to_string(j) + " and " +
                            std::to_string(i) + ")");
}

nlohmann::json scenario_schema() {
  nlohmann::json s = schema_of<ScenarioSpec>(FieldDoc{});
  s["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  s["title"] = "sptune scenario";
  return s;
}

}  // namespace sptune
