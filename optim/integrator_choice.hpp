#pragma once
// The fixed-step certificate of plain simulations (a controller on a
// scenario's cases) and the choice behind `"method": "auto"`: RK4 at the
// largest step whose certificate passes, else CVODE (docs/simulation.md).
#include <cstdint>
#include <functional>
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

struct SimulationCertificateOptions {
  std::vector<std::size_t> cases;  // indices into the scenario's cases; empty: every case
  std::uint64_t seed = 1;          // the runs' seed, as `sptune simulate --seed`
  IntegratorSpec checked;          // the fixed-step integrator certified: RK4 (the default), as the runs used it
  int threads = 0;                 // 0: all cores
  // The runs' own metrics, one per case in `cases` order, when the caller has
  // just simulated them with `checked` (not simulated again); null: simulated here.
  const std::vector<SimMetrics>* fixed_step = nullptr;
};

// `controller` on the cases of `prepared`, seeded as `sptune simulate` seeds
// them; the candidate is the controller itself. Throws InputError naming the
// option that does not fit (a case out of range, fixed_step of another size,
// `checked` not RK4).
FixedStepCertificate certify_simulations(const PreparedScenario& prepared, const ControllerSpec& controller,
                                         const SimulationCertificateOptions& options = {});

// Indices of every case of `prepared`.
std::vector<std::size_t> all_cases(const PreparedScenario& prepared);

struct IntegratorChoice {
  IntegratorSpec chosen;
  FixedStepCertificate certificate;  // of RK4 at the requested rk4_max_step, with the finer steps tried
  // When no RK4 step passed: arkode_erk's (Bogacki-Shampine at the spec's
  // tolerances), chosen when it passes, else cvode_adams.
  std::optional<FixedStepCertificate> adaptive_certificate;
};

// The rule of "auto": RK4 at `requested`'s rk4_max_step when its
// certificate passes, else at the finer step that passed, else arkode_erk
// (Bogacki-Shampine at `requested`'s tolerances) when its certificate passes,
// else cvode_adams. `certify` certifies one integrator on the cases.
IntegratorChoice choose_integrator(const IntegratorSpec& requested,
                                   const std::function<FixedStepCertificate(const IntegratorSpec&)>& certify);

// When the cases integrate with "auto": certify RK4 (at the spec's
// rk4_max_step, then halvings), then arkode_erk, on `controller` and write
// the first that passes (cvode_adams when neither does) into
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
