#pragma once
// Shared input plumbing of the subcommands: the scenario (a file or the
// embedded default) and JSON requests read from a file or stdin.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lib/scenario/scenario_spec.hpp"
#include "optim/scenario_check.hpp"

namespace sptune::cli {

// A scenario and the name its errors and outputs use for it.
struct ScenarioInput {
  ScenarioSpec spec;
  std::string source;
};

// Loads `path`, or the embedded scenario `embedded` ("platform", "simulate",
// "design") when `path` is empty, and runs every check `validate` runs on it
// (InputError before anything simulates); its warnings go to stderr unless
// `quiet`.
ScenarioInput load_scenario_input(const std::string& path, std::string_view embedded, bool quiet = false);

// The check of load_scenario_input, for a scenario read otherwise: every
// check `validate` runs (optim/scenario_check.hpp), its warnings printed.
ScenarioCheck check_scenario_input(const ScenarioSpec& spec, const std::string& source, bool quiet);

// "sptune: warning: ..." on stderr for each, unless `quiet`.
void print_warnings(const std::vector<std::string>& warnings, bool quiet);

// Reads a JSON document from `path`, or from stdin when `path` is empty or "-".
// Returns the document and sets `source` to the name used in error messages.
nlohmann::json read_json_input(const std::string& path, std::string& source);

// Prints a JSON document on stdout, indented, with full double precision.
void print_json(const nlohmann::json& doc);

}  // namespace sptune::cli
