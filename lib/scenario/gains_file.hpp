#pragma once
// Reading a gains.json of `sptune design` (scenarios/schema/gains.schema.json)
// back: `export` and `simulate -c` take the chosen controller from it. Only
// what they use is read; the rest of the file (objectives, parameter table)
// is a record for people and is not checked here.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "lib/control/controller_registry.hpp"
#include "lib/scenario/scenario_spec.hpp"

namespace sptune {

// The gains.json format this reader and `sptune design`'s writer share.
inline constexpr int kGainsSchemaVersion = 1;

struct GainsFile {
  ControllerSpec controller;  // loaded and resolved like a controller file
  std::string scenario;       // "" when absent
  std::string scenario_hash;  // "" when absent
  std::string platform_hash;  // "" when absent (files written before it was recorded)
  std::uint64_t seed = 0;
};

// FNV-1a of the scenario, and of its platform alone, as loaded (canonical
// JSON): what gains.json records as scenario_hash and platform_hash.
std::string scenario_hash(const ScenarioSpec& spec);
std::string platform_hash(const ScenarioSpec& spec);

// How a gains file belongs to the scenario it is about to run on.
enum class GainsScenarioMatch {
  same,            // designed on this scenario, or the file records no hash
  other_scenario,  // another scenario (or version of it) on the same platform, or platform unknown
  other_platform,  // another platform geometry: the gains do not belong to it
};
struct GainsScenarioComparison {
  GainsScenarioMatch match = GainsScenarioMatch::same;
  std::string scenario_hash, platform_hash;  // of the scenario the gains meet
};
GainsScenarioComparison compare_gains_to_scenario(const GainsFile& gains, const ScenarioSpec& spec);

// The warning or error text for a mismatch: both scenarios by name and hash.
std::string gains_mismatch_message(const GainsFile& gains, const GainsScenarioComparison& comparison,
                                   const ScenarioSpec& spec, const std::string& scenario_source);

// A document that is a gains file rather than a controller file: an object
// with "schema_version" and "controller".
bool is_gains_document(const nlohmann::json& doc);

// Throws InputError naming `source` and the JSON path: not an object, another
// schema_version, a controller that does not load, a wrongly typed record.
GainsFile load_gains(const nlohmann::json& doc, const std::string& source);

// The controller of a controller document ({"type", "params"}) or of a gains
// file (its controller, and the whole file in `gains` when asked); `at` is
// set to where the controller spec lies in `source`.
ControllerSpec load_controller_document(const nlohmann::json& doc, const std::string& source, JsonPath& at,
                                        std::optional<GainsFile>* gains = nullptr);

}  // namespace sptune
