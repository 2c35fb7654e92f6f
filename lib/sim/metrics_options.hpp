#pragma once
// What the on-the-fly tracking metrics measure (definitions: docs/metrics.md).
#include <optional>
#include <string>
#include <vector>

#include "lib/config/field_doc.hpp"

namespace sptune {

class FieldChecker;

// Step-response analysis of one DOF: a step of `size` from the home pose at
// `start` (normally the step trajectory's own parameters).
struct StepAnalysisOptions {
  std::string dof = "z";
  double size = 0.01;                // m or rad, non-zero
  double start = 0.0;                // s
  double settling_band = 0.02;       // fraction of |size|
  double steady_state_window = 0.1;  // s: steady-state error is the mean |e| over the run's last window

  template <class V>
  void visit_fields(V& v) {
    v.field("dof", dof, {.description = "x, y, z, alpha, beta or gamma", .required = false});
    v.field("size", size, {.description = "step size (non-zero)", .unit = "m or rad", .required = false});
    v.field("start", start, {.unit = "s", .bounds = Bounds::non_negative(), .required = false});
    v.field("settling_band", settling_band,
            {.description = "settling band, fraction of |size|", .bounds = {0.0, 1.0, true, true}, .required = false});
    v.field("steady_state_window", steady_state_window,
            {.description = "steady-state error = mean |e| over this last part of the run", .unit = "s",
             .bounds = Bounds::positive(), .required = false});
  }
  void check(const FieldChecker& c) const;
};

struct MetricsOptions {
  double settle_time = 0.2;  // s: the max-error metrics skip t < settle_time
  // Below this max |reference − home| (m or rad) a DOF "does not move" and its
  // thesis-style error is reported absolute instead of in percent.
  double min_reference_range = 1e-9;
  // DOFs whose thesis-style error is absolute (the thesis tables give yaw so).
  std::vector<std::string> absolute_dofs = {"gamma"};
  std::optional<StepAnalysisOptions> step;
  // Also the leg forces' dominant frequency (effort.dominant_frequency): the
  // run's forces are kept for one FFT at the end.
  bool force_spectrum = false;

  template <class V>
  void visit_fields(V& v) {
    v.field("settle_time", settle_time,
            {.description = "max |e| is taken over t >= settle_time", .unit = "s", .bounds = Bounds::non_negative(),
             .required = false});
    v.field("min_reference_range", min_reference_range,
            {.description = "a DOF whose reference moves less than this from home gets an absolute error",
             .unit = "m or rad", .bounds = Bounds::positive(), .required = false});
    v.field("absolute_dofs", absolute_dofs,
            {.description = "DOFs whose thesis-style error is absolute, not percent", .required = false});
    v.field("step", step, {.description = "step-response analysis (absent = none)"});
    v.field("force_spectrum", force_spectrum,
            {.description = "also the dominant frequency of the leg forces (keeps the run's forces)", .required = false});
  }
  void check(const FieldChecker& c) const;
  void validate() const;  // check() with no file, for code-built options
};

}  // namespace sptune
