#pragma once
// Shared input plumbing of the subcommands: the scenario (a file or the
// embedded default) and JSON requests read from a file or stdin.
#include <nlohmann/json.hpp>
#include <string>

#include "lib/scenario/scenario_spec.hpp"

namespace sptune::cli {

// Loads `path`, or the embedded default scenario when `path` is empty.
ScenarioSpec load_scenario_or_default(const std::string& path);

// Reads a JSON document from `path`, or from stdin when `path` is empty or "-".
// Returns the document and sets `source` to the name used in error messages.
nlohmann::json read_json_input(const std::string& path, std::string& source);

// Prints a JSON document on stdout, indented, with full double precision.
void print_json(const nlohmann::json& doc);

}  // namespace sptune::cli
