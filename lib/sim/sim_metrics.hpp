#pragma once
// The metrics of one closed-loop simulation, saved to JSON by the field list.
// Per-DOF values are objects keyed x ... gamma; per-leg and per-axis values
// are arrays of 6 (leg 1 first). Definitions: docs/metrics.md.
#include <array>
#include <optional>
#include <string>

#include "lib/model/types.hpp"

namespace sptune {

template <class T>
struct PerDof {
  std::array<T, 6> values{};

  T& operator[](int i) { return values[static_cast<std::size_t>(i)]; }
  const T& operator[](int i) const { return values[static_cast<std::size_t>(i)]; }
  template <class V>
  void visit_fields(V& v) {
    for (int i = 0; i < 6; ++i) v.field(kDofNames[i], values[static_cast<std::size_t>(i)]);
  }
};

struct StepMetrics {
  std::string dof;
  double overshoot_percent = 0.0;
  std::optional<double> rise_time;      // 10 % -> 90 %; absent: 90 % never reached
  std::optional<double> settling_time;  // from the step; absent: outside the band at the end
  double steady_state_error = 0.0;      // mean |e| over the last window, m or rad

  template <class V>
  void visit_fields(V& v) {
    v.field("dof", dof);
    v.field("overshoot_percent", overshoot_percent, {.unit = "%"});
    v.field("rise_time", rise_time, {.unit = "s"});
    v.field("settling_time", settling_time, {.unit = "s"});
    v.field("steady_state_error", steady_state_error, {.unit = "m or rad"});
  }
};

// A force step below this is not a turn of the force (N).
inline constexpr double kReversalStep = 1.0;

struct EffortMetrics {
  double peak_force = 0.0;    // max |f_i| over legs and samples, N
  double rms_force = 0.0;     // over legs and samples, N
  double chattering = 0.0;    // total variation of f per second, summed over legs, N/s
  std::array<double, 6> peak_force_leg{}, rms_force_leg{}, chattering_leg{};
  // Fraction of samples at which a leg's force turned around by more than
  // kReversalStep both ways (the leg with most): ~1 for a period-2 chatter.
  double force_reversal_rate = 0.0;
  // Where the spectrum of the forces peaks (lib/sim/force_spectrum.hpp); only
  // when metrics.force_spectrum is set.
  std::optional<double> dominant_frequency;

  template <class V>
  void visit_fields(V& v) {
    v.field("peak_force", peak_force, {.unit = "N"});
    v.field("rms_force", rms_force, {.unit = "N"});
    v.field("chattering", chattering, {.unit = "N/s"});
    v.field("peak_force_leg", peak_force_leg, {.unit = "N"});
    v.field("rms_force_leg", rms_force_leg, {.unit = "N"});
    v.field("chattering_leg", chattering_leg, {.unit = "N/s"});
    v.field("force_reversal_rate", force_reversal_rate, {.unit = "1"});
    v.field("dominant_frequency", dominant_frequency, {.unit = "Hz"});
  }
};

// Thesis (6.23)/(6.25) with absolute values (a project decision), per sliding-variable axis.
struct SlidingMetrics {
  std::array<double, 6> abs_integral{};       // Σ|s_k|·Ts
  std::array<double, 6> abs_rate_integral{};  // Σ|ṡ_k|·Ts = Σ|s_k − s_{k−1}|

  template <class V>
  void visit_fields(V& v) {
    v.field("abs_integral", abs_integral);
    v.field("abs_rate_integral", abs_rate_integral);
  }
};

// How well the loop's pose estimate from leg lengths did (modes legs,
// legs_nn, legs_hybrid, when the controller reads the pose).
struct SensingMetrics {
  std::string method;            // nr | nn | hybrid
  int estimates = 0;
  int newton_iterations = 0;     // over all estimates
  int max_newton_iterations = 0; // in one estimate
  int fallbacks = 0;             // estimates made by Newton-Raphson from the last estimate instead
  int fallback_out_of_range = 0; // ... because a leg was outside the network's training range
  int fallback_newton_failed = 0;// ... because Newton-Raphson from the network's pose failed (hybrid)
  double max_position_error = 0.0;  // |estimate - true pose|, max over samples and x, y, z, m
  double max_angle_error = 0.0;     // rad
  double rms_position_error = 0.0;  // over samples and x, y, z, m
  double rms_angle_error = 0.0;     // rad

  template <class V>
  void visit_fields(V& v) {
    v.field("method", method);
    v.field("estimates", estimates);
    v.field("newton_iterations", newton_iterations);
    v.field("max_newton_iterations", max_newton_iterations);
    v.field("fallbacks", fallbacks);
    v.field("fallback_out_of_range", fallback_out_of_range);
    v.field("fallback_newton_failed", fallback_newton_failed);
    v.field("max_position_error", max_position_error, {.unit = "m"});
    v.field("max_angle_error", max_angle_error, {.unit = "rad"});
    v.field("rms_position_error", rms_position_error, {.unit = "m"});
    v.field("rms_angle_error", rms_angle_error, {.unit = "rad"});
  }
};

struct SimMetrics {
  int samples = 0;
  double duration = 0.0;  // samples · Ts, s
  PerDof<double> max_abs_error;       // t >= settle_time
  PerDof<double> max_abs_error_fine;  // same, control samples and intersamples
  PerDof<double> rms_error, iae, ise;
  PerDof<double> reference_range;     // max |reference − home|
  PerDof<double> thesis_error;        // % of reference_range, or absolute
  PerDof<std::string> thesis_error_unit;  // "%", "m" or "rad"
  std::optional<StepMetrics> step;
  EffortMetrics effort;
  std::optional<SlidingMetrics> sliding;  // absent: the controller has none
  std::optional<SensingMetrics> sensing;  // absent: ideal measurement, or no pose estimated

  template <class V>
  void visit_fields(V& v) {
    v.field("samples", samples);
    v.field("duration", duration, {.unit = "s"});
    v.field("max_abs_error", max_abs_error, {.unit = "m, rad"});
    v.field("max_abs_error_fine", max_abs_error_fine, {.unit = "m, rad"});
    v.field("rms_error", rms_error, {.unit = "m, rad"});
    v.field("iae", iae, {.unit = "m*s, rad*s"});
    v.field("ise", ise, {.unit = "m^2*s, rad^2*s"});
    v.field("reference_range", reference_range, {.unit = "m, rad"});
    v.field("thesis_error", thesis_error, {.description = "unit in thesis_error_unit"});
    v.field("thesis_error_unit", thesis_error_unit);
    v.field("step", step);
    v.field("effort", effort);
    v.field("sliding", sliding);
    v.field("sensing", sensing);
  }
};

}  // namespace sptune
