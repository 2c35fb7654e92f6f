#pragma once
// Scenario files compiled into the binary, by name: "platform" (the thesis
// platform, scenarios/thesis/platform.json), "simulate" (the default of
// `sptune simulate`), ...; see lib/CMakeLists.txt for the list.
#include <string>
#include <string_view>
#include <vector>

namespace sptune {

std::string_view embedded_scenario_text(std::string_view name);  // throws InputError if unknown
std::string_view embedded_scenario_file(std::string_view name);  // its source path in the repository
std::vector<std::string> embedded_scenario_names();

}  // namespace sptune
