#include "lib/scenario/prepared_scenario.hpp"

#include "lib/config/did_you_mean.hpp"
#include "lib/config/input_error.hpp"
#include "lib/model/random_stream.hpp"

namespace sptune {

SimulationSetup PreparedCase::setup(const Platform& nominal) const {
  SimulationSetup s;
  s.plant = &plant;
  s.geometry = &nominal;
  s.trajectory = trajectory.get();
  s.friction = friction;
  s.disturbance_max = disturbance_max;
  s.backlash_width = backlash_width;
  s.force_limit = force_limit;
  s.options = options;
  return s;
}

const PreparedCase* PreparedScenario::find(const std::string& name) const {
  for (const auto& c : cases)
    if (c.name == name) return &c;
  return nullptr;
}

const PreparedCase& PreparedScenario::at(const std::string& name, const std::string& where) const {
  if (const PreparedCase* c = find(name)) return *c;
  std::vector<std::string> names;
  for (const auto& c : cases) names.push_back(c.name);
  throw InputError(where, unknown_name_message("case", name, names));
}

namespace {

PlatformSpec true_platform(const PlatformSpec& model, const std::optional<PlantMassScale>& scale) {
  if (!scale) return model;
  PlatformSpec p = model;
  auto scale_part = [](LegPartSpec& part, double f) {
    part.mass *= f;
    part.transverse_inertia *= f;
    part.axial_inertia *= f;
  };
  scale_part(p.legs.lower, scale->legs);  // the six legs are alike
  scale_part(p.legs.upper, scale->legs);
  p.body.mass *= scale->platform;
  p.body.inertia *= scale->platform;
  return p;
}

}  // namespace

PreparedCase prepare_case(const ScenarioSpec& spec, const CaseSpec& c, const JsonPath& at) {
  PreparedCase p{c.name, Platform::from_spec(true_platform(spec.platform, c.plant_mass_scale), c.payload), nullptr,
                 {}, 0.0, 0.0, {}, {}};
  try {
    p.trajectory = make_trajectory(c.trajectory, spec.platform.home_pose, at.key("trajectory"));
  } catch (const InputError& e) {
    throw InputError(at.key("trajectory").where(), e.what());
  }
  p.friction = c.friction.value_or(spec.actuators.friction);
  p.disturbance_max = c.disturbance_max;
  p.backlash_width = c.backlash_width.value_or(spec.actuators.backlash_width);
  p.force_limit = c.force_limit ? c.force_limit : spec.actuators.force_limit;
  p.options = spec.simulation;
  if (c.sample_period) p.options.sample_period = *c.sample_period;
  if (c.horizon) p.options.horizon = *c.horizon;
  if (c.computation_delay) p.options.computation_delay = *c.computation_delay;
  if (c.measurement) p.options.measurement = *c.measurement;
  if (const MeasurementSpec& m = p.options.measurement; m.uses_network() && m.fk_network) {
    // The sensor's geometry is the nominal platform (no payload): refused here, before any simulation.
    const JsonPath where = c.measurement ? at.key("measurement") : JsonPath{at.file, "/simulation/measurement"};
    m.fk_network->check_platform(Platform::from_spec(spec.platform), where.key("network").where());
  }
  if (p.options.sample_period > p.options.horizon)
    throw InputError(at.where(), "sample_period " + std::to_string(p.options.sample_period) +
                                     " s exceeds the horizon " + std::to_string(p.options.horizon) + " s");
  return p;
}

PreparedScenario prepare_scenario(const ScenarioSpec& spec, const std::string& source) {
  PreparedScenario out{Platform::from_spec(spec.platform), {}};
  out.cases.reserve(spec.cases.size());
  for (std::size_t i = 0; i < spec.cases.size(); ++i)
    out.cases.push_back(prepare_case(spec, spec.cases[i], JsonPath{source, "/cases/" + std::to_string(i)}));
  return out;
}

std::uint64_t case_seed(std::uint64_t seed, std::size_t index) {
  std::uint64_t x = seed ^ (0x9e3779b97f4a7c15ULL * (index + 1));
  return RandomStream::splitmix64(x);
}

}  // namespace sptune
