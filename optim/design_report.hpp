#pragma once
// The files of a design run (all written atomically): pareto.csv and
// pareto.json (genes, objectives, constraint violation of the final
// population's first front), gains.json (the chosen design, schema-versioned,
// scenarios/schema/gains.schema.json) and history.csv.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "optim/design_run.hpp"

namespace sptune {

struct GainsContext {
  std::string scenario_name;
  std::string scenario_hash;  // FNV-1a of the scenario as loaded (canonical JSON)
  std::string platform_hash;  // the same of its platform alone: the geometry the gains belong to
  std::string sptune_version;
  std::uint64_t seed = 0;
  bool interrupted = false;  // stopped by the user: the outputs are of the last whole generation
};

void write_pareto_csv(const std::filesystem::path& path, const DesignProblem& problem, const DesignResult& r);
nlohmann::json pareto_json(const DesignProblem& problem, const DesignResult& r);
nlohmann::json gains_json(const DesignProblem& problem, const DesignResult& r, const PreparedScenario& scenario,
                          const GainsContext& context);
void write_history_csv(const std::filesystem::path& path, const DesignResult& r);

}  // namespace sptune
