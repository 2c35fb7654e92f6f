#pragma once
// Settings of one closed-loop simulation (docs/simulation.md), loadable from JSON.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lib/config/field_checker.hpp"
#include "lib/config/field_doc.hpp"
#include "lib/config/named_enum.hpp"
#include "lib/nn/fk_network.hpp"
#include "lib/sim/metrics_options.hpp"

namespace sptune {

// How the controller sees the plant: `ideal` (true pose and rate) or from
// leg-length sensors (optional seeded noise and quantisation), forward
// kinematics and filtered differentiation. The forward kinematics of `legs`
// is Newton-Raphson warm-started from the last estimate; `legs_nn` a trained
// network alone; `legs_hybrid` Newton-Raphson from the network's estimate
// (thesis Fig. 5.4). The last two name the network file in `network`.
enum class MeasurementMode { ideal, legs, legs_nn, legs_hybrid };
constexpr std::array<EnumName<MeasurementMode>, 4> enum_names(MeasurementMode) {
  return {{{MeasurementMode::ideal, "ideal"},
           {MeasurementMode::legs, "legs"},
           {MeasurementMode::legs_nn, "legs_nn"},
           {MeasurementMode::legs_hybrid, "legs_hybrid"}}};
}

struct MeasurementSpec {
  MeasurementMode mode = MeasurementMode::ideal;
  std::optional<std::string> network;  // file, relative to the document naming it
  double noise_std = 0.0;          // m, Gaussian, per leg and sample
  double quantum = 0.0;            // m, 0 = no quantisation
  double derivative_filter = 0.0;  // s, first-order low-pass time constant on differences (0 = none)

  template <class V>
  void visit_fields(V& v) {
    v.field("mode", mode, {.description = "ideal | legs | legs_nn | legs_hybrid", .required = false});
    v.field("network", network,
            {.description = "forward-kinematics network file (sptune fk-train) of legs_nn and legs_hybrid, relative to this document"});
    v.field("noise_std", noise_std,
            {.description = "leg-length sensor noise (std)", .unit = "m", .bounds = Bounds::non_negative(), .required = false});
    v.field("quantum", quantum,
            {.description = "leg-length sensor resolution", .unit = "m", .bounds = Bounds::non_negative(), .required = false});
    v.field("derivative_filter", derivative_filter,
            {.description = "time constant of the low-pass on differentiated signals", .unit = "s",
             .bounds = Bounds::non_negative(), .required = false});
  }
  void check(const FieldChecker& c) const;
  void resolve(const FieldChecker& c);
  bool uses_network() const { return mode == MeasurementMode::legs_nn || mode == MeasurementMode::legs_hybrid; }

  // The loaded network (set by resolve). Shared: networks are immutable.
  std::shared_ptr<const FkNetwork> fk_network;
};

// The plant integrator: fixed-step RK4 (fast, the design default), CVODE,
// ARKODE's adaptive explicit Runge-Kutta, or `auto`: RK4 at the largest step
// whose certificate against tight CVODE passes, else arkode_erk when its
// certificate passes, else CVODE (resolved by the commands before any run;
// docs/simulation.md). The adaptive ones' absolute tolerances are per state
// kind, in the units of the metrics; an absent one is `atol`.
enum class IntegratorMethod { rk4, cvode_adams, cvode_bdf, arkode_erk, automatic };
constexpr std::array<EnumName<IntegratorMethod>, 5> enum_names(IntegratorMethod) {
  return {{{IntegratorMethod::rk4, "rk4"},
           {IntegratorMethod::cvode_adams, "cvode_adams"},
           {IntegratorMethod::cvode_bdf, "cvode_bdf"},
           {IntegratorMethod::arkode_erk, "arkode_erk"},
           {IntegratorMethod::automatic, "auto"}}};
}

struct IntegratorSpec {
  IntegratorMethod method = IntegratorMethod::rk4;
  double rk4_max_step = 1e-3;  // s; one step per sample at Ts <= 1 ms (docs/simulation.md)
  // CVODE tolerances. rtol applies to the change of the state within a
  // sample; the absolute ones are set to the size of the tracking errors
  // (micrometres) and of their rates: docs/simulation.md for the measurements.
  double rtol = 1e-4;
  double atol_position = 1e-11, atol_angle = 1e-11, atol_velocity = 1e-7, atol_angular_velocity = 1e-7;
  std::optional<double> atol;  // given: the absolute tolerance of every state instead of the four
  std::string first_step = "learnt";  // CVODE's first step of each interval: learnt | estimate
  std::string erk_table = "dormand_prince";  // arkode_erk's method: dormand_prince | bogacki_shampine
  double certificate_threshold = 0.01;  // largest relative deviation from tight CVODE that passes

  template <class V>
  void visit_fields(V& v) {
    v.field("method", method, {.description = "rk4 | cvode_adams | cvode_bdf | arkode_erk | auto", .required = false});
    v.field("rk4_max_step", rk4_max_step,
            {.description = "largest RK4 step", .unit = "s", .bounds = Bounds::positive(), .required = false});
    v.field("rtol", rtol, {.description = "relative tolerance of CVODE and arkode_erk (of the motion within a sample)", .bounds = Bounds::closed(1e-14, 1e-2), .required = false});
    v.field("atol_position", atol_position,
            {.description = "absolute tolerance (CVODE, arkode_erk) of x, y, z", .unit = "m", .bounds = Bounds::closed(1e-16, 1e-2),
             .required = false});
    v.field("atol_angle", atol_angle,
            {.description = "absolute tolerance (CVODE, arkode_erk) of alpha, beta, gamma", .unit = "rad",
             .bounds = Bounds::closed(1e-16, 1e-2), .required = false});
    v.field("atol_velocity", atol_velocity,
            {.description = "absolute tolerance (CVODE, arkode_erk) of the translational rates", .unit = "m/s",
             .bounds = Bounds::closed(1e-16, 1), .required = false});
    v.field("atol_angular_velocity", atol_angular_velocity,
            {.description = "absolute tolerance (CVODE, arkode_erk) of the angle rates", .unit = "rad/s",
             .bounds = Bounds::closed(1e-16, 1), .required = false});
    v.field("atol", atol,
            {.description = "one absolute tolerance (CVODE, arkode_erk) for every state, in place of the four above",
             .bounds = Bounds::closed(1e-16, 1e-2)});
    v.field("first_step", first_step,
            {.description = "CVODE's first step after each restart: learnt (the first step the previous interval "
                            "succeeded with) | estimate (CVODE's own estimate, every interval)",
             .required = false});
    v.field("erk_table", erk_table,
            {.description = "the Runge-Kutta pair of arkode_erk (adaptive, one-step: a restart each sample costs no more than a step): "
                            "dormand_prince (5(4)) | bogacki_shampine (3(2)); rtol and the absolute tolerances as for CVODE",
             .required = false});
    v.field("certificate_threshold", certificate_threshold,
            {.description = "largest relative deviation of a checked quantity from tight CVODE that the fixed-step "
                            "certificate (and method auto) accepts",
             .bounds = Bounds::closed(1e-6, 1), .required = false});
  }
  void check(const FieldChecker& c) const;
  bool operator==(const IntegratorSpec&) const = default;
  bool is_cvode() const { return method == IntegratorMethod::cvode_adams || method == IntegratorMethod::cvode_bdf; }
  // An error-controlled integrator, whose tolerances the fields above set.
  bool is_adaptive() const { return is_cvode() || method == IntegratorMethod::arkode_erk; }
  // Absolute tolerance of each of the 12 plant states (pose, then its rate).
  std::vector<double> atol_per_state() const;
};

inline constexpr int kMaxComputationDelay = 8;

struct SimOptions {
  double sample_period = 1e-4;  // Ts, s
  double horizon = 5.0;         // s
  IntegratorSpec integrator;
  MeasurementSpec measurement;
  MetricsOptions metrics;
  double safety_margin = 0.5;  // stop when the pose leaves the workspace widened by this x its span
  int intersample_points = 0;  // extra error evaluations between samples (fine grid)
  // Samples between measuring and applying: 1 = the command computed from
  // sample k acts from k+1 on (a controller that needs its whole period).
  int computation_delay = 0;

  template <class V>
  void visit_fields(V& v) {
    v.field("sample_period", sample_period,
            {.description = "controller period Ts", .unit = "s", .bounds = Bounds::closed(1e-6, 0.1), .required = false});
    v.field("horizon", horizon, {.description = "simulated time", .unit = "s", .bounds = Bounds::closed(1e-6, 3600), .required = false});
    v.field("integrator", integrator, {.required = false});
    v.field("measurement", measurement, {.required = false});
    v.field("metrics", metrics, {.required = false});
    v.field("safety_margin", safety_margin,
            {.description = "safety box = workspace widened by this fraction of its span", .bounds = Bounds::closed(0, 10),
             .required = false});
    v.field("intersample_points", intersample_points,
            {.description = "error evaluations between control samples", .bounds = Bounds::closed(0, 100), .required = false});
    v.field("computation_delay", computation_delay,
            {.description = "control samples between a measurement and the command computed from it acting "
                            "(1: computed at k, applied from k+1; docs/simulation.md)",
             .unit = "samples", .bounds = Bounds::closed(0, kMaxComputationDelay), .required = false});
  }
  void check(const FieldChecker& c) const;
  // Runs every check of the field lists on options built in code; throws InputError.
  void validate() const;
};

}  // namespace sptune
