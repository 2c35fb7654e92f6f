#pragma once
// The objectives a design can minimise, read from one simulation's metrics.
// Per-DOF metrics are reduced by the max over the objective's DOFs (or
// sliding axes); every value is "smaller is better".
#include <string>
#include <vector>

#include "lib/sim/sim_metrics.hpp"
#include "optim/design_spec.hpp"

namespace sptune {

// max_error, rms_error, percent_error, iae, ise, max_error_fine, chattering,
// peak_force, rms_force, sum_abs_s, sum_abs_sdot, step_overshoot, step_settling_time.
const std::vector<std::string>& objective_metric_names();

// The objective's value for one case; +inf when the metric does not exist
// for this run (e.g. no sliding variable, no step).
double objective_value(const ObjectiveSpec& objective, const SimMetrics& metrics);

// Display name, e.g. "worst rms_error[x,y,z]".
std::string objective_label(const ObjectiveSpec& objective);

// The unit of its values: "m", "rad", "m|rad" (DOFs of both kinds), "N",
// "N/s", "%", "s", "m*s", "m^2*s"; "-" for the sliding sums (their unit is
// the controller's).
std::string metric_unit(const ObjectiveSpec& objective);

}  // namespace sptune
