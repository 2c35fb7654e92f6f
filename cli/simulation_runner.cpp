#include "cli/simulation_runner.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "lib/config/name_choice.hpp"
#include "lib/config/input_error.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/control/switching_margin.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "lib/scenario/gains_file.hpp"

namespace sptune::cli {

void check_gains_against_scenario(const GainsFile& gains, const std::string& gains_source, const ScenarioSpec& s,
                                  const std::string& source, const GainsCheck& check) {
  const GainsScenarioComparison c = compare_gains_to_scenario(gains, s);
  switch (c.match) {
    case GainsScenarioMatch::same:
      return;
    case GainsScenarioMatch::other_platform:
      throw InputError(gains_source, gains_mismatch_message(gains, c, s, source));
    case GainsScenarioMatch::other_scenario:
      if (!check.allow_other_scenario && !check.quiet)
        std::cerr << "sptune: warning: " << gains_source << ": " << gains_mismatch_message(gains, c, s, source)
                  << "; --allow-other-scenario silences this\n";
      return;
  }
}

ControllerSpec choose_controller(const ScenarioSpec& s, const std::string& source, const std::string& controller_file,
                                 JsonPath& at, const GainsCheck& check) {
  if (!controller_file.empty()) {
    std::optional<GainsFile> gains;
    ControllerSpec controller = load_controller_document(read_json_file(controller_file), controller_file, at, &gains);
    if (gains) check_gains_against_scenario(*gains, controller_file, s, source, check);
    return controller;
  }
  if (!s.controller)
    throw InputError(JsonPath{source, ""}.where(), "the scenario has no \"controller\"; give one with --controller FILE");
  at = JsonPath{source, "/controller"};
  return *s.controller;
}

std::vector<const PreparedCase*> choose_cases(const PreparedScenario& p, const std::string& name,
                                              const std::string& source) {
  if (p.cases.empty()) throw InputError(JsonPath{source, ""}.where(), "the scenario has no \"cases\" to simulate");
  std::vector<const PreparedCase*> out;
  if (name.empty()) {
    for (const auto& c : p.cases) out.push_back(&c);
    return out;
  }
  return {&p.at(name, "--case")};
}

nlohmann::json summary_json(const std::string& case_name, const SimSummary& r) {
  return {{"name", case_name},
          {"status", std::string(to_string(r.status))},
          {"reason", r.reason},
          {"stop_time", r.stop_time},
          {"samples", r.samples},
          {"rhs_evaluations", r.rhs_evaluations},
          {"wall_seconds", r.wall_seconds},
          {"metrics", save_value(r.metrics)}};
}

void print_summary_line(const std::string& case_name, const SimSummary& r) {
  char buf[512];
  const auto& e = r.metrics.max_abs_error;
  std::snprintf(buf, sizeof buf,
                "%-16s %-18s max|e| x %.4g y %.4g z %.4g mm  alpha %.4g beta %.4g gamma %.4g mrad  "
                "peak |f| %.4g N  chattering %.3g N/s",
                case_name.c_str(), std::string(to_string(r.status)).c_str(), e[0] * 1e3, e[1] * 1e3, e[2] * 1e3,
                e[3] * 1e3, e[4] * 1e3, e[5] * 1e3, r.metrics.effort.peak_force, r.metrics.effort.chattering);
  std::cout << buf << "\n";
  if (!r.ok()) std::cout << "                 stopped at t = " << r.stop_time << " s: " << r.reason << "\n";
}

std::optional<std::string> stability_hint(const ControllerSpec& controller, const PreparedCase& c, const SimSummary& r,
                                          const JsonPath& at) {
  if (r.ok()) return std::nullopt;
  const auto params = load_controller_parameters(controller, at);
  const auto m = switching_margin(*params, c.plant, c.options.sample_period, c.options.computation_delay);
  if (!m) return std::nullopt;
  return switching_margin_text(*m) + (m->stable() ? ": the sampled switching loop is stable, not the cause"
                                                  : ": the sampled switching loop is unstable (docs/simulation.md)");
}

}  // namespace sptune::cli
