#include "lib/control/switching_margin.hpp"

#include <cmath>
#include <numbers>
#include <string_view>

#include "lib/config/number_text.hpp"
#include "lib/model/platform_dynamics.hpp"

namespace sptune {
namespace {

struct BoundaryLaw {
  std::string_view type, width;  // the width parameter: "phi" or "psi"
  bool leg_space;
};

constexpr BoundaryLaw kLaws[] = {{"task_ismc", "phi", false},
                                 {"task_smc", "psi", false},
                                 {"joint_ismc", "phi", true},
                                 {"hybrid_sync_smc", "psi", true}};

// One value or six, per axis.
double per_axis(const std::vector<double>& v, int i) { return v.size() == 6 ? v[static_cast<std::size_t>(i)] : v.at(0); }

}  // namespace

double switching_gain_limit(int delay) {
  return 2.0 * std::sin(std::numbers::pi / (2.0 * (2.0 * delay + 1.0)));
}

std::optional<SwitchingMargin> switching_margin(const ControllerParameters& params, const Platform& plant,
                                                double sample_period, int delay) {
  const BoundaryLaw* law = nullptr;
  for (const BoundaryLaw& l : kLaws)
    if (l.type == params.type()) law = &l;
  if (!law) return std::nullopt;
  const auto k = params.numbers("k"), width = params.numbers(law->width);
  if (!k || !width) return std::nullopt;
  DynamicsData d;
  if (compute_dynamics(plant, plant.home_pose(), Vec6::Zero(), d) != DynamicsStatus::ok) return std::nullopt;
  const Mat6 inverse_mass = d.mass_ldlt.solve(Mat6::Identity());
  const Mat6 compliance = law->leg_space ? Mat6(d.kin.jacobian * inverse_mass * d.kin.jacobian.transpose()) : inverse_mass;
  if (!compliance.allFinite()) return std::nullopt;
  SwitchingMargin m{law->leg_space, 0, -1.0, switching_gain_limit(delay), std::string(law->width), 0.0};
  for (int i = 0; i < 6; ++i) {
    const double a = sample_period * per_axis(*k, i) / per_axis(*width, i) * compliance(i, i);
    if (a > m.loop_gain) m.loop_gain = a, m.axis = i, m.width = per_axis(*width, i);
  }
  return m;
}

std::string switching_axis_name(const SwitchingMargin& m) {
  return m.leg_space ? "leg " + std::to_string(m.axis + 1) : std::string(kDofNames[m.axis]);
}

std::string switching_margin_text(const SwitchingMargin& m) {
  return "switching loop gain Ts*K/(" + m.width_name + "*m) = " + sig(m.loop_gain, 3) + " on " + switching_axis_name(m) +
         ", stable below " + sig(m.limit, 3) +
         (m.stable() ? "" : " (" + m.width_name + " > " + sig(m.width_at_limit(), 3) + " or a shorter sample period would be)");
}

}  // namespace sptune
