#include "lib/sim/metrics_options.hpp"

#include <cmath>

#include "lib/config/json_loader.hpp"
#include "lib/sim/dof_name.hpp"

namespace sptune {

void StepAnalysisOptions::check(const FieldChecker& c) const {
  if (!find_dof(dof)) c.fail("dof", unknown_dof_message(dof));
  if (!(std::isfinite(size) && size != 0.0)) c.fail("size", "must be a finite, non-zero step size (m or rad)");
  if (!(start >= 0.0 && std::isfinite(start))) c.fail("start", "must be >= 0 s");
  if (!(settling_band > 0.0 && settling_band < 1.0)) c.fail("settling_band", "must be in (0, 1)");
  if (!(steady_state_window > 0.0 && std::isfinite(steady_state_window)))
    c.fail("steady_state_window", "must be > 0 s");
}

void MetricsOptions::check(const FieldChecker& c) const {
  if (!(settle_time >= 0.0 && std::isfinite(settle_time))) c.fail("settle_time", "must be >= 0 s");
  if (!(min_reference_range > 0.0 && std::isfinite(min_reference_range)))
    c.fail("min_reference_range", "must be > 0 (m or rad)");
  for (const auto& name : absolute_dofs)
    if (!find_dof(name)) c.fail("absolute_dofs", unknown_dof_message(name));
  if (step) step->check(FieldChecker(c.path().key("step")));
}

void MetricsOptions::validate() const { check(FieldChecker(JsonPath{})); }

}  // namespace sptune
