#pragma once
// Evidence that the fixed-step (RK4) results of a run are accurate enough:
// a few candidates are re-simulated with CVODE at tight tolerances and each
// checked quantity (a design's objectives, or a simulation's tracking and
// effort metrics) is compared. Above the threshold the certificate fails and
// says which smaller `rk4_max_step` would pass, trying halvings of the step.
// The same machinery chooses the integrator of `"method": "auto"`.
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lib/scenario/prepared_scenario.hpp"
#include "lib/sim/closed_loop.hpp"

namespace sptune {

// The values of part `part` (a case) of candidate `i`, simulated on `sim`
// (whose integrator the certificate sets); nullopt when the simulation did
// not finish. Called from several threads at once, each with its own
// simulator. The parts of a candidate are then combined into its quantities.
using PartEvaluation =
    std::function<std::optional<std::vector<double>>(std::size_t i, std::size_t part, ClosedLoopSimulator& sim)>;
using PartCombination = std::function<std::vector<double>(std::size_t i, const std::vector<std::vector<double>>& parts)>;

struct CertificateRequest {
  std::vector<std::string> quantity_names;
  std::vector<std::string> roles;  // one per candidate, e.g. "chosen", "extreme: worst chattering"
  // The run's own values of each candidate, when it has them (a design's
  // front); candidates without are simulated with `checked`.
  std::vector<std::optional<std::vector<double>>> fixed_step;
  IntegratorSpec checked;      // RK4, as the run used it
  double sample_period = 0.0;  // the smallest Ts of the cases (the RK4 step never exceeds it)
  std::size_t parts = 1;       // simulations per candidate (its cases), run in parallel
  int threads = 0;             // 0: all cores
  int max_halvings = 3;        // finer steps tried when the certificate fails
};

struct CertifiedCandidate {
  std::string role;
  std::optional<std::vector<double>> fixed_step, reference;  // nullopt: did not finish
  std::vector<double> deviation;  // relative, per quantity (+inf where one finished and the other did not)
  // Where the fixed step failed: how far a second CVODE run, as accurate but
  // on other steps, moves the reference. A quantity that moves more than a tenth of the threshold
  // is ill-conditioned (a chattering loop amplifies any perturbation): no
  // integrator setting decides it, so it does not count for pass or fail.
  std::vector<double> reference_spread;  // empty: not needed
  std::vector<bool> ill_conditioned;     // per quantity
};

struct StepTrial {
  double rk4_max_step = 0.0;  // s
  double step = 0.0;          // the RK4 step at the smallest Ts, s
  double worst_deviation = 0.0;
  bool passes = false;
};

struct FixedStepCertificate {
  IntegratorSpec checked, reference;
  double threshold = 0.01;
  double step = 0.0;  // the checked RK4 step at the smallest Ts, s
  std::vector<std::string> quantity_names;
  std::vector<CertifiedCandidate> candidates;
  std::vector<double> worst_deviation;  // per quantity, over the candidates, ill-conditioned ones left out
  double worst = 0.0;
  std::size_t ill_conditioned = 0;      // (candidate, quantity) pairs left out
  bool passed = false;
  std::vector<StepTrial> finer;               // tried only when it failed
  std::optional<double> passing_rk4_max_step;  // the largest tried that passed
  double wall_seconds = 0.0;
};

// The tight CVODE setting the fixed step is judged against, and the second
// one (as tight, other steps) that tells whether a reference is decided.
IntegratorSpec certificate_reference();
IntegratorSpec certificate_second_reference();
// The RK4 step taken at sample period `ts` with `rk4_max_step`.
double rk4_step(double rk4_max_step, double ts);
// The smallest Ts of `cases` (non-empty): where the RK4 step is smallest.
double smallest_sample_period(const PreparedScenario& prepared, const std::vector<std::size_t>& cases);
// What a record says where no certificate is made because `method` is adaptive.
nlohmann::json skipped_certificate_json(IntegratorMethod method);

// Throws InputError when `checked` is not RK4.
FixedStepCertificate certify_fixed_step(const CertificateRequest& request, const PartEvaluation& evaluate,
                                        const PartCombination& combine);

nlohmann::json certificate_json(const FixedStepCertificate& c);
// Two or three lines for the console: passed/failed, the worst quantity, the
// advice.
std::string certificate_summary(const FixedStepCertificate& c);

}  // namespace sptune
