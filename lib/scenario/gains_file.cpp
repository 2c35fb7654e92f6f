#include "lib/scenario/gains_file.hpp"

#include "lib/config/input_error.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/config/text_hash.hpp"

namespace sptune {
namespace {

std::string optional_text(const nlohmann::json& doc, const char* key, const std::string& source) {
  const auto it = doc.find(key);
  if (it == doc.end()) return "";
  if (!it->is_string()) throw InputError(JsonPath{source, std::string("/") + key}.where(), "expected a string");
  return it->get<std::string>();
}

// What identifies a scenario is its content, made canonical in one walk:
// - a fuzzy system saved inline keeps the path it was read from, for
//   messages: that path changes with the folder a scenario is read from, its
//   content does not;
// - settings added to the format after designs were committed, at the
//   default that reproduces what a scenario meant before them, are left out,
//   so a scenario that does not use them keeps its hash (a deployed design
//   stays valid on it); away from its default a setting counts as any does.
void drop_what_does_not_identify(nlohmann::json& j) {
  static const std::pair<const char*, const char*> kLater[] = {
      {"erk_table", "dormand_prince"},  // simulation.integrator, with arkode_erk
  };
  if (j.is_object()) {
    if (j.contains("source") && (j.contains("fll") || j.contains("fis"))) j.erase("source");
    for (const auto& [key, value] : kLater)
      if (const auto it = j.find(key); it != j.end() && *it == value) j.erase(it);
    for (auto& [key, value] : j.items()) drop_what_does_not_identify(value);
  } else if (j.is_array()) {
    for (auto& value : j) drop_what_does_not_identify(value);
  }
}

}  // namespace

bool is_gains_document(const nlohmann::json& doc) {
  return doc.is_object() && doc.contains("schema_version") && doc.contains("controller");
}

GainsFile load_gains(const nlohmann::json& doc, const std::string& source) {
  const std::string what =
      "not an sptune gains file (schema_version " + std::to_string(kGainsSchemaVersion) + " with a controller)";
  if (!is_gains_document(doc)) throw InputError(source, what);
  const nlohmann::json& version = doc["schema_version"];
  if (!version.is_number_integer() || version.get<long long>() != kGainsSchemaVersion)
    throw InputError(JsonPath{source, "/schema_version"}.where(),
                     (version.is_number_integer() ? "version " + version.dump()
                                                  : std::string("a version of type ") + version.type_name()) +
                         " is not supported: " + what);
  GainsFile g;
  g.controller = load_from_json<ControllerSpec>(doc["controller"], JsonPath{source, "/controller"});
  g.scenario = optional_text(doc, "scenario", source);
  g.scenario_hash = optional_text(doc, "scenario_hash", source);
  g.platform_hash = optional_text(doc, "platform_hash", source);
  if (const auto it = doc.find("seed"); it != doc.end()) {
    if (!it->is_number_unsigned()) throw InputError(JsonPath{source, "/seed"}.where(), "expected a non-negative integer");
    g.seed = it->get<std::uint64_t>();
  }
  return g;
}

std::string scenario_hash(const ScenarioSpec& spec) {
  nlohmann::json saved = save_value(spec);
  drop_what_does_not_identify(saved);
  return fnv1a_hex(saved.dump());
}
std::string platform_hash(const ScenarioSpec& spec) { return fnv1a_hex(save_value(spec.platform).dump()); }

GainsScenarioComparison compare_gains_to_scenario(const GainsFile& gains, const ScenarioSpec& spec) {
  GainsScenarioComparison c{GainsScenarioMatch::same, scenario_hash(spec), platform_hash(spec)};
  if (gains.scenario_hash.empty() || gains.scenario_hash == c.scenario_hash) return c;
  const bool other_platform = !gains.platform_hash.empty() && gains.platform_hash != c.platform_hash;
  c.match = other_platform ? GainsScenarioMatch::other_platform : GainsScenarioMatch::other_scenario;
  return c;
}

std::string gains_mismatch_message(const GainsFile& gains, const GainsScenarioComparison& comparison,
                                   const ScenarioSpec& spec, const std::string& scenario_source) {
  const auto name = [](const std::string& n) { return n.empty() ? std::string("(unnamed)") : "\"" + n + "\""; };
  std::string text = "designed on scenario " + name(gains.scenario) + " (hash " + gains.scenario_hash + "), not on " +
                     scenario_source + ", scenario " + name(spec.name) + " (hash " + comparison.scenario_hash + ")";
  if (gains.scenario == spec.name) text += ": another version of it, or the same one as another sptune version reads it (the hash covers every setting, defaults included)";
  if (comparison.match == GainsScenarioMatch::other_platform)
    text += ", and for another platform geometry (platform hash " + gains.platform_hash + ", here " +
            comparison.platform_hash + "): the gains do not belong to this platform; design for it with sptune design";
  return text;
}

ControllerSpec load_controller_document(const nlohmann::json& doc, const std::string& source, JsonPath& at,
                                        std::optional<GainsFile>* gains) {
  if (is_gains_document(doc)) {
    at = JsonPath{source, "/controller"};
    GainsFile g = load_gains(doc, source);
    ControllerSpec controller = g.controller;
    if (gains) *gains = std::move(g);
    return controller;
  }
  at = JsonPath{source, ""};
  return load_from_json<ControllerSpec>(doc, at);
}

}  // namespace sptune
