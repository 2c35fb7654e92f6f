#pragma once
// What a verification can make uncertain, and how a drawn value changes a
// case: the payload, friction, disturbance, sensor, the plant's masses
// against the controller's model, and the computation delay. Values replace
// the case's own, except the centre-of-mass offsets (added to the payload's
// CG) and the scales (multiplying). Applied in catalogue order, so the
// payload's mass is set before its inertia is scaled.
#include <string>
#include <vector>

#include "lib/scenario/scenario_spec.hpp"

namespace sptune {

struct UncertainParameter {
  std::string name;
  std::string unit;
  std::string description;
  double lower, upper;  // the values it may take
  bool integer = false;
};

// In application order.
const std::vector<UncertainParameter>& uncertain_parameters();
const UncertainParameter* find_uncertain_parameter(const std::string& name);

// Sets parameter `name` to `value` in case `c` of scenario `s` (whose
// actuators and simulation settings give the values a case inherits).
void apply_uncertain_value(const ScenarioSpec& s, CaseSpec& c, const std::string& name, double value);

}  // namespace sptune
