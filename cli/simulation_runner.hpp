#pragma once
// What `simulate` and `step` share: choosing the controller and cases of a
// scenario, running them, and the JSON record of a run.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lib/scenario/prepared_scenario.hpp"

namespace sptune::cli {

// A controller file's document, or a gains.json of `sptune design` (its
// controller); `at` is set to where the controller spec lies in `source`.
ControllerSpec load_controller_document(const nlohmann::json& doc, const std::string& source, JsonPath& at);

// --controller FILE if given, else the scenario's controller.
ControllerSpec choose_controller(const ScenarioSpec& s, const std::string& source, const std::string& controller_file,
                                 JsonPath& controller_at);

// The case named `name` (with a suggestion when unknown), or all cases.
std::vector<const PreparedCase*> choose_cases(const PreparedScenario& p, const std::string& name,
                                              const std::string& source);

// Indices of the cases named in `names` (at `at`/0, `at`/1, ...; unknown
// names fail with a suggestion), all cases when `names` is empty; throws
// `empty_message` at the scenario's /cases when that leaves none.
std::vector<std::size_t> case_indices(const ScenarioSpec& s, const std::vector<std::string>& names, const JsonPath& at,
                                      const std::string& empty_message);

// One case's summary as JSON: status, reason, stop_time, counts, metrics.
nlohmann::json summary_json(const std::string& case_name, const SimSummary& r);

// Human summary line per case on stdout: status and max errors (mm, mrad).
void print_summary_line(const std::string& case_name, const SimSummary& r);

}  // namespace sptune::cli
