#include "lib/scenario/scenario_file.hpp"

#include <fstream>
#include <sstream>

#include "lib/config/input_error.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/config/json_schema.hpp"
#include "lib/scenario/embedded_scenarios.hpp"

namespace sptune {
namespace {
constexpr const char* kDefaultSource = "<embedded default scenario>";
}  // namespace

nlohmann::json parse_json_text(std::string_view text, const std::string& source) {
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    // Turn nlohmann's byte offset into line:column for the user.
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    if (pos != std::string::npos) what = what.substr(pos);
    throw InputError(source, "malformed JSON at line " + std::to_string(line) + ", column " + std::to_string(col) +
                                 ": " + what);
  } catch (const nlohmann::json::exception& e) {
    // e.g. a number literal that overflows a double: not a finite number.
    std::string what = e.what();
    const auto pos = what.find("] ");
    throw InputError(source, "invalid JSON value (numbers must be finite doubles): " +
                                 (pos == std::string::npos ? what : what.substr(pos + 2)));
  }
}

nlohmann::json read_json_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open file for reading");
  std::ostringstream buf;
  buf << in.rdbuf();
  return parse_json_text(buf.str(), path.string());
}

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
