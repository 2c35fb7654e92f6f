#pragma once
// What the design objectives read from a case of `simulate`'s metrics.json,
// for the tests that compare a re-simulation with a gains file's record.
#include <algorithm>
#include <nlohmann/json.hpp>

namespace sptune::test {

// "worst rms_error[x,y,z]" of one case: its largest translational RMS error.
inline double worst_translation_rms(const nlohmann::json& case_entry) {
  const nlohmann::json& e = case_entry["metrics"]["rms_error"];
  return std::max({e["x"].get<double>(), e["y"].get<double>(), e["z"].get<double>()});
}

}  // namespace sptune::test
