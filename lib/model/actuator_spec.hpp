#pragma once
// Actuator parameters of a scenario (thesis (5.64), section 5.3.3): friction,
// optional force saturation and command backlash.
#include <optional>

#include "lib/config/field_doc.hpp"

namespace sptune {

// f_fric = viscous * qdot + coulomb * tanh(qdot / smoothing_velocity)
struct FrictionSpec {
  double viscous = 50.0;
  double coulomb = 20.0;
  double smoothing_velocity = 1e-3;

  template <class V>
  void visit_fields(V& v) {
    v.field("viscous", viscous, {.unit = "N*s/m", .bounds = Bounds::non_negative(), .required = false});
    v.field("coulomb", coulomb, {.unit = "N", .bounds = Bounds::non_negative(), .required = false});
    v.field("smoothing_velocity", smoothing_velocity,
            {.description = "velocity scale of the tanh that smooths Coulomb friction", .unit = "m/s",
             .bounds = Bounds::positive(), .required = false});
  }
};

struct ActuatorSpec {
  FrictionSpec friction;
  std::optional<double> force_limit;  // |f_i| <= force_limit when given
  double backlash_width = 0.0;        // play-operator deadband on the force command

  template <class V>
  void visit_fields(V& v) {
    v.field("friction", friction, {.required = false});
    v.field("force_limit", force_limit,
            {.description = "actuator force saturation |f_i|", .unit = "N", .bounds = Bounds::positive()});
    v.field("backlash_width", backlash_width,
            {.description = "deadband width of the backlash on each leg's force command (0 = off)", .unit = "N",
             .bounds = Bounds::non_negative(), .required = false});
  }
};

}  // namespace sptune
