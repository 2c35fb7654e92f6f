#pragma once
// The fixed-step certificate of a design run: the chosen design (refined or
// not), the knee and each objective's extreme of the final front are
// re-simulated with tight CVODE and their objectives compared.
#include <optional>

#include "optim/design_run.hpp"
#include "optim/fixed_step_certificate.hpp"

namespace sptune {

// nullopt when the design does not integrate with RK4 (CVODE needs no
// certificate) or the front is empty.
std::optional<FixedStepCertificate> certify_design(const DesignProblem& problem, const DesignResult& result, int threads);

// The same for given parameter sets (e.g. a committed gains.json), with
// their roles; the fixed-step values are simulated too. Throws InputError
// when the design does not integrate with RK4.
FixedStepCertificate certify_design_params(const DesignProblem& problem, const std::vector<nlohmann::json>& params,
                                           const std::vector<std::string>& roles, int threads);

}  // namespace sptune
