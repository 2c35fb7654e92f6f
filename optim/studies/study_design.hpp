#pragma once
// A GA design inside a study: the design section of a thesis preset run as
// `sptune design` would (same engine, seed and threads), its front written
// to <folder>/pareto.csv, and the preset's own (hand-tuned) parameters scored
// on the same objectives, so the study can set the two side by side.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lib/control/controller_registry.hpp"
#include "optim/studies/study.hpp"

namespace sptune {

struct StudyDesign {
  std::vector<std::string> objective_labels;
  std::vector<double> hand_objectives;    // design.params on the design's objectives
  bool hand_feasible = false;
  std::vector<double> chosen_objectives;  // the knee of the final front
  bool found = false;                     // a feasible front exists
  ControllerSpec chosen;                  // the knee's controller
  std::size_t front_size = 0, evaluations = 0;
};

// Quick runs (CI): population 4, one generation, horizons cut to 0.3 s.
StudyDesign run_study_design(const StudyContext& ctx, StudyResult& result, const std::string& preset,
                             const std::string& folder);

nlohmann::json study_design_json(const StudyDesign& d);

}  // namespace sptune
