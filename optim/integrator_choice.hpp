#pragma once
// The fixed-step certificate of plain simulations (a controller on a
// scenario's cases) and the choice behind `"method": "auto"`: RK4 at the
// largest step whose certificate passes, else CVODE (docs/simulation.md).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lib/control/controller_registry.hpp"
#include "lib/scenario/prepared_scenario.hpp"
#include "optim/fixed_step_certificate.hpp"

namespace sptune {

// What a simulation is certified on, per case: the tracking error (RMS and
// peak, translations and rotations grouped: a group's norm does not hinge on
// one tiny component) and the effort (RMS force, peak force, chattering).
std::vector<std::string> tracking_quantity_names();
std::vector<double> tracking_quantities(const SimMetrics& m);

// `controller` on `cases` of `prepared`, seeded as `sptune simulate` seeds
// them; the candidate is the controller itself. `checked` must be RK4.
// `fixed_step`: the runs' own metrics, one per case, when the caller has just
// simulated them with `checked` (not simulated again).
FixedStepCertificate certify_simulations(const PreparedScenario& prepared, const std::vector<std::size_t>& cases,
                                         const ControllerSpec& controller, std::uint64_t seed,
                                         const IntegratorSpec& checked, int threads,
                                         const std::vector<SimMetrics>* fixed_step = nullptr);

// Indices of every case of `prepared`.
std::vector<std::size_t> all_cases(const PreparedScenario& prepared);

struct IntegratorChoice {
  IntegratorSpec chosen;
  FixedStepCertificate certificate;  // of RK4 at the requested rk4_max_step, with the finer steps tried
};

// When the cases integrate with "auto": certify RK4 (at the spec's
// rk4_max_step, then halvings) on `controller` and write the choice into
// every case of `prepared`. nullopt when no case asks for "auto".
std::optional<IntegratorChoice> resolve_auto_integrator(PreparedScenario& prepared, const std::vector<std::size_t>& cases,
                                                        const ControllerSpec& controller, std::uint64_t seed, int threads);

// The same on a scenario (all its cases): the choice is written into
// spec.simulation.integrator, for commands that prepare the scenario again
// and again (verify's samples).
std::optional<IntegratorChoice> resolve_auto_integrator(ScenarioSpec& spec, const std::string& source,
                                                        const ControllerSpec& controller, std::uint64_t seed, int threads);

// "integrator auto: ..." for the console, and the record's `integrator_choice`.
std::string integrator_choice_summary(const IntegratorChoice& choice);
nlohmann::json integrator_choice_json(const IntegratorChoice& choice);

}  // namespace sptune
