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
  std::vector<std::vector<double>> front;  // objective vectors of the feasible first front, sorted
  std::vector<double> chosen_objectives;  // the knee of the final front
  bool found = false;                     // a feasible front exists
  ControllerSpec chosen;                  // the knee's controller
  std::size_t front_size = 0, evaluations = 0;
  nlohmann::json certificate;             // the fixed-step certificate when asked (no timing), else null
};

// What a quick run (CI) keeps of the design: a small GA on short cases.
struct QuickDesign {
  int population = 4;
  int generations = 1;
  double horizon = 0.3;  // s, every case
};

// The preset's NLopt refinement is switched off: a study compares the GA's own knee.
StudyDesign run_study_design(const StudyContext& ctx, StudyResult& result, const std::string& preset,
                             const std::string& folder, const QuickDesign& quick = {});

nlohmann::json study_design_json(const StudyDesign& d);

// The design's knee and the hand tuning on its objectives, as measured values
// "<key>.ga.<i>" and "<key>.hand.<i>" (nothing when the GA found no feasible
// design, so the comparisons below fail), and the comparisons of the claim
// "the GA does at least as well as the hand tuning": no objective worse.
void measure_design_objectives(const StudyDesign& d, const std::string& key, StudyResult& result);
std::vector<ClaimComparison> ga_at_least_hand_rules(const std::string& key, const std::vector<std::string>& objectives);

}  // namespace sptune
