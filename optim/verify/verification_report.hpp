#pragma once
// The files of `sptune verify`: verify.json (schema-versioned; no timing or
// thread count, so the same seed gives the same bytes on any schedule) and
// samples.csv (RFC 4180, one row per sample: seed, drawn values, metrics,
// status). Both are written by the CLI through write_file_atomically.
#include <nlohmann/json.hpp>
#include <string>

#include "optim/verify/verification_run.hpp"

namespace sptune {

inline constexpr int kVerifySchemaVersion = 1;

struct VerifyContext {
  std::string scenario_name, scenario_source, controller_source, version;
  std::uint64_t seed = 1;
  std::string worst_scenario_file;  // as written beside verify.json
};

nlohmann::json verification_json(const VerificationProblem& problem, const VerificationResult& result,
                                 const VerifyContext& context);
std::string samples_csv(const VerificationProblem& problem, const VerificationResult& result);

}  // namespace sptune
