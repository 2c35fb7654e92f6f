#pragma once
// Reading scenarios from files, text, or the embedded default (the thesis
// platform, scenarios/thesis/platform.json compiled into the binary).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "lib/config/json_file.hpp"  // parse_json_text, read_json_file
#include "lib/scenario/scenario_spec.hpp"

namespace sptune {

ScenarioSpec load_scenario(const nlohmann::json& doc, const std::string& source);
ScenarioSpec load_scenario_file(const std::filesystem::path& path);

// The embedded default scenario (the thesis platform) and its text.
std::string_view default_scenario_text();
ScenarioSpec default_scenario();
// Any embedded scenario by name (lib/scenario/embedded_scenarios.hpp).
ScenarioSpec embedded_scenario(std::string_view name);
// The name an embedded scenario goes by in messages: "<embedded scenarios/...json>".
std::string embedded_scenario_source(std::string_view name);

// JSON Schema of the scenario format, generated from the field lists.
nlohmann::json scenario_schema();

}  // namespace sptune
