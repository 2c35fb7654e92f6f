#include "optim/verify/uncertain_parameter.hpp"

#include <cmath>
#include <limits>

namespace sptune {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A payload created where a case has none: the thesis payload's radii of
// gyration (12.5 / 200 and 25 / 200 m^2), scaled to the drawn mass.
RigidBodySpec payload_of_mass(double mass) {
  RigidBodySpec p;
  p.mass = mass;
  p.inertia = (mass * Vec3(0.0625, 0.0625, 0.125)).asDiagonal();
  return p;
}

MeasurementSpec& measurement_of(const ScenarioSpec& s, CaseSpec& c) {
  if (!c.measurement) c.measurement = s.simulation.measurement;
  return *c.measurement;
}

FrictionSpec& friction_of(const ScenarioSpec& s, CaseSpec& c) {
  if (!c.friction) c.friction = s.actuators.friction;
  return *c.friction;
}

PlantMassScale& mass_scale_of(CaseSpec& c) {
  if (!c.plant_mass_scale) c.plant_mass_scale = PlantMassScale{};
  return *c.plant_mass_scale;
}

}  // namespace

const std::vector<UncertainParameter>& uncertain_parameters() {
  static const std::vector<UncertainParameter> list = {
      {"payload_mass", "kg", "payload mass (0 = none); an existing payload keeps its radii of gyration", 0.0, 1e5},
      {"payload_com_x", "m", "offset added to the payload's CG, platform frame x", -10.0, 10.0},
      {"payload_com_y", "m", "offset added to the payload's CG, platform frame y", -10.0, 10.0},
      {"payload_com_z", "m", "offset added to the payload's CG, platform frame z", -10.0, 10.0},
      {"payload_inertia_scale", "-", "factor on the payload's inertia tensor", 0.01, 100.0},
      {"viscous_friction", "N*s/m", "actuator viscous friction coefficient", 0.0, kInf},
      {"coulomb_friction", "N", "actuator Coulomb friction force", 0.0, kInf},
      {"disturbance_max", "N", "bound of the uniform leg-force disturbance", 0.0, kInf},
      {"noise_std", "m", "leg-length sensor noise (std); leg-sensor measurement modes only", 0.0, kInf},
      {"quantum", "m", "leg-length sensor resolution; leg-sensor measurement modes only", 0.0, kInf},
      {"leg_mass_scale", "-", "true leg masses / the controller's model", 0.01, 100.0},
      {"platform_mass_scale", "-", "true platform mass / the controller's model", 0.01, 100.0},
      {"computation_delay", "samples", "samples between measurement and actuation", 0.0,
       static_cast<double>(kMaxComputationDelay), true},
  };
  return list;
}

const UncertainParameter* find_uncertain_parameter(const std::string& name) {
  for (const auto& p : uncertain_parameters())
    if (p.name == name) return &p;
  return nullptr;
}

void apply_uncertain_value(const ScenarioSpec& s, CaseSpec& c, const std::string& name, double value) {
  const bool com = name == "payload_com_x" || name == "payload_com_y" || name == "payload_com_z";
  if (name == "payload_mass") {
    if (value <= 0.0) {
      c.payload.reset();
    } else if (c.payload) {
      c.payload->inertia *= value / c.payload->mass;
      c.payload->mass = value;
    } else {
      c.payload = payload_of_mass(value);
    }
  } else if (com) {
    if (c.payload) c.payload->com[name.back() - 'x'] += value;  // no payload, no CG to move
  } else if (name == "payload_inertia_scale") {
    if (c.payload) c.payload->inertia *= value;
  } else if (name == "viscous_friction") {
    friction_of(s, c).viscous = value;
  } else if (name == "coulomb_friction") {
    friction_of(s, c).coulomb = value;
  } else if (name == "disturbance_max") {
    c.disturbance_max = value;
  } else if (name == "noise_std") {
    measurement_of(s, c).noise_std = value;
  } else if (name == "quantum") {
    measurement_of(s, c).quantum = value;
  } else if (name == "leg_mass_scale") {
    mass_scale_of(c).legs = value;
  } else if (name == "platform_mass_scale") {
    mass_scale_of(c).platform = value;
  } else if (name == "computation_delay") {
    c.computation_delay = static_cast<int>(std::lround(value));
  }
}

}  // namespace sptune
