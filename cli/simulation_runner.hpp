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
#include "lib/scenario/gains_file.hpp"

namespace sptune::cli {

// --controller FILE if given, else the scenario's controller. A gains file
// designed on another scenario is checked against `s` as loaded (call this
// before any command-line override changes it): another platform geometry
// is an InputError, another scenario a warning on stderr unless
// `allow_other_scenario` (or quiet).
struct GainsCheck {
  bool allow_other_scenario = false;
  bool quiet = false;
};
ControllerSpec choose_controller(const ScenarioSpec& s, const std::string& source, const std::string& controller_file,
                                 JsonPath& controller_at, const GainsCheck& check = {});

// That check on its own, for a gains file read elsewhere (verify).
void check_gains_against_scenario(const GainsFile& gains, const std::string& gains_source, const ScenarioSpec& s,
                                  const std::string& source, const GainsCheck& check);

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
