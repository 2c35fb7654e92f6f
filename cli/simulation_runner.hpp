#pragma once
// What `simulate` and `step` share: choosing the controller and cases of a
// scenario, running them, and the JSON record of a run.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lib/scenario/case_selection.hpp"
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

// One case's summary as JSON: status, reason, stop_time, counts, metrics.
nlohmann::json summary_json(const std::string& case_name, const SimSummary& r);

// After a run that did not finish: the discrete stability margin of the
// controller's switching law on that case, when it has one (a thin boundary
// layer or a long sample period is a common cause).
std::optional<std::string> stability_hint(const ControllerSpec& controller, const PreparedCase& c, const SimSummary& r,
                                          const JsonPath& at);

// Human summary line per case on stdout: status and max errors (mm, mrad).
void print_summary_line(const std::string& case_name, const SimSummary& r);

}  // namespace sptune::cli
