#pragma once
// One simulation case of a scenario: a trajectory and the plant conditions
// it runs under (payload, friction, disturbance, backlash, saturation,
// measurement, Ts, horizon). Design runs aggregate objectives over cases.
#include <optional>
#include <string>

#include "lib/model/actuator_spec.hpp"
#include "lib/model/platform_spec.hpp"
#include "lib/sim/sim_options.hpp"
#include "lib/sim/trajectory_spec.hpp"

namespace sptune {

// The true plant's masses relative to the scenario platform, which stays
// the model that model-based controllers know: a nominal-model mismatch.
// Each scale multiplies the part's mass and inertias (the same shape, denser).
struct PlantMassScale {
  double legs = 1.0;      // both parts of every leg
  double platform = 1.0;  // the moving platform's body (not the payload)

  template <class V>
  void visit_fields(V& v) {
    v.field("legs", legs, {.description = "true leg masses / modelled", .bounds = Bounds::closed(0.01, 100), .required = false});
    v.field("platform", platform,
            {.description = "true platform mass / modelled", .bounds = Bounds::closed(0.01, 100), .required = false});
  }
  bool operator==(const PlantMassScale&) const = default;
};

struct CaseSpec {
  std::string name;
  TrajectorySpec trajectory;
  std::optional<RigidBodySpec> payload;    // absent: no payload
  std::optional<FrictionSpec> friction;    // absent: the scenario's actuators.friction
  double disturbance_max = 0.0;            // N per leg
  std::optional<double> backlash_width;    // absent: the scenario's
  std::optional<double> force_limit;       // absent: the scenario's
  std::optional<MeasurementSpec> measurement;
  std::optional<double> sample_period;     // absent: the scenario's simulation settings
  std::optional<double> horizon;
  std::optional<int> computation_delay;   // absent: the scenario's simulation settings
  std::optional<PlantMassScale> plant_mass_scale;  // absent: the plant is the model

  template <class V>
  void visit_fields(V& v) {
    v.field("name", name, {.description = "case name, unique in the scenario"});
    v.field("trajectory", trajectory);
    v.field("payload", payload, {.description = "payload of the plant in this case (absent = none)"});
    v.field("friction", friction, {.description = "actuator friction (absent = the scenario's actuators.friction)"});
    v.field("disturbance_max", disturbance_max,
            {.description = "uniform leg-force disturbance bound, drawn per control period", .unit = "N",
             .bounds = Bounds::non_negative(), .required = false});
    v.field("backlash_width", backlash_width, {.unit = "N", .bounds = Bounds::non_negative()});
    v.field("force_limit", force_limit, {.unit = "N", .bounds = Bounds::positive()});
    v.field("measurement", measurement);
    v.field("sample_period", sample_period, {.unit = "s", .bounds = Bounds::closed(1e-6, 0.1)});
    v.field("horizon", horizon, {.unit = "s", .bounds = Bounds::closed(1e-6, 3600)});
    v.field("computation_delay", computation_delay,
            {.description = "samples between measurement and actuation (absent = the scenario's)", .unit = "samples",
             .bounds = Bounds::closed(0, kMaxComputationDelay)});
    v.field("plant_mass_scale", plant_mass_scale,
            {.description = "true leg and platform masses relative to the modelled ones (a model mismatch)"});
  }
};

}  // namespace sptune
