#include "optim/studies/study_record.hpp"

#include <cmath>
#include <limits>

#include "lib/version.hpp"

namespace sptune {

double figure_ratio(double thesis, double sptune) {
  if (thesis == 0.0 || !std::isfinite(thesis) || !std::isfinite(sptune)) return std::numeric_limits<double>::quiet_NaN();
  return sptune / thesis;
}

bool figure_differs(double thesis, const double* sptune) {
  if (sptune == nullptr) return true;
  if (thesis == 0.0) return std::abs(*sptune) > 0.0;
  const double r = figure_ratio(thesis, *sptune);
  return !(r >= 0.5 && r <= 2.0);
}

nlohmann::json study_record(const StudyDefinition& study, const StudyResult& result, const StudyContext& context) {
  nlohmann::json figures = nlohmann::json::array();
  for (const ThesisFigure& f : study.figures) {
    nlohmann::json row = {{"id", f.id}, {"quantity", f.quantity}, {"source", f.source}, {"thesis", f.thesis},
                          {"unit", f.unit}};
    const auto it = result.measured.find(f.id);
    if (it != result.measured.end()) {
      row["sptune"] = it->second;
      const double r = figure_ratio(f.thesis, it->second);
      row["ratio"] = std::isfinite(r) ? nlohmann::json(r) : nlohmann::json();
    } else {
      row["sptune"] = nullptr;
      row["ratio"] = nullptr;
    }
    figures.push_back(row);
  }
  nlohmann::json claims = nlohmann::json::array();
  for (const ThesisClaim& c : study.claims) {
    nlohmann::json row = {{"id", c.id}, {"source", c.source}, {"claim", c.claim}};
    const auto it = result.verdicts.find(c.id);
    row["verdict"] = it != result.verdicts.end() ? it->second.verdict : "not measured";
    row["evidence"] = it != result.verdicts.end() ? it->second.evidence : "";
    if (!c.rules.empty()) {  // the declared comparisons decide, whatever the study's code said
      const RuledVerdict v = decide_claim(c.rules, result.measured);
      row["verdict"] = v.verdict;
      row["rule"] = v.outcomes;
    }
    claims.push_back(row);
  }
  nlohmann::json tables = nlohmann::json::array();
  for (const StudyTable& t : result.tables)
    tables.push_back({{"title", t.title}, {"columns", t.columns}, {"rows", t.rows}});
  return {{"schema_version", kStudyRecordVersion},
          {"study", study.name},
          {"section", study.section},
          {"title", study.title},
          {"quick", context.quick},
          {"seed", context.seed},
          {"sptune_version", kVersion},
          {"figures", figures},
          {"claims", claims},
          {"tables", tables},
          {"files", result.files},
          {"details", result.details}};
}

}  // namespace sptune
