#pragma once
// study.json: everything a study measured, next to the thesis figures and
// claims it was compared with. Deterministic for a seed (no timings: those go
// to timing.json), so two runs can be compared byte for byte.
#include <nlohmann/json.hpp>

#include "optim/studies/study.hpp"

namespace sptune {

inline constexpr int kStudyRecordVersion = 1;

nlohmann::json study_record(const StudyDefinition& study, const StudyResult& result, const StudyContext& context);

// sptune / thesis, or NaN when either is missing or the thesis value is 0.
double figure_ratio(double thesis, double sptune);
// Outside [1/2, 2], or missing: the report must say why.
bool figure_differs(double thesis, const double* sptune);

}  // namespace sptune
