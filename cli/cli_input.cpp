#include "cli/cli_input.hpp"

#include <iostream>
#include <iterator>

#include "lib/scenario/scenario_file.hpp"

namespace sptune::cli {

ScenarioInput load_scenario_input(const std::string& path, std::string_view embedded, bool quiet) {
  ScenarioInput in = path.empty() ? ScenarioInput{embedded_scenario(embedded), embedded_scenario_source(embedded)}
                                  : ScenarioInput{load_scenario_file(path), path};
  (void)check_scenario_input(in.spec, in.source, quiet);
  return in;
}

ScenarioCheck check_scenario_input(const ScenarioSpec& spec, const std::string& source, bool quiet) {
  ScenarioCheck check = check_scenario(spec, source);
  print_warnings(check.warnings, quiet);
  return check;
}

void print_warnings(const std::vector<std::string>& warnings, bool quiet) {
  if (quiet) return;
  for (const std::string& w : warnings) std::cerr << "sptune: warning: " << w << "\n";
}

nlohmann::json read_json_input(const std::string& path, std::string& source) {
  if (!path.empty() && path != "-") {
    source = path;
    return read_json_file(path);
  }
  source = "<stdin>";
  const std::string text((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
  return parse_json_text(text, source);
}

void print_json(const nlohmann::json& doc) { std::cout << doc.dump(2) << '\n'; }

}  // namespace sptune::cli
