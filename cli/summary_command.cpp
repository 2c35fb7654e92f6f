// `sptune summary [SCENARIO]`: the platform and its kinematics at the home pose.
#include <iomanip>
#include <iostream>

#include "cli/cli_input.hpp"
#include "cli/commands.hpp"
#include "lib/model/leg_kinematics.hpp"
#include "lib/model/platform.hpp"

namespace sptune::cli {
namespace {

void print_summary(const ScenarioSpec& s) {
  const Platform p = Platform::from_spec(s.platform, s.payload);
  LegKinematics k;
  compute_leg_kinematics(p, p.home_pose(), k);
  std::ostream& o = std::cout;
  o << std::fixed << std::setprecision(4);
  o << "scenario  " << s.name << "\n";
  const auto& legs = p.legs();
  o << "platform  mass " << p.body().mass << " kg, inertia diag(" << p.body().inertia(0, 0) << ", "
    << p.body().inertia(1, 1) << ", " << p.body().inertia(2, 2) << ") kg*m^2\n";
  o << "legs      lower " << legs.lower.mass << " kg (CG " << legs.lower.com_distance << " m from b_i), upper "
    << legs.upper.mass << " kg (CG " << legs.upper.com_distance << " m from P_i)\n";
  if (p.payload())
    o << "payload   " << p.payload()->mass << " kg\n";
  else
    o << "payload   none\n";
  if (legs.stroke)
    o << "stroke    " << legs.stroke->min_length << " m to " << legs.stroke->max_length << " m\n";
  o << "home pose [x y z alpha beta gamma] = [" << p.home_pose().transpose() << "] (m, rad)\n\n";
  o << "leg   b_i (base frame, m)            p_i (platform frame, m)       q_i at home (m)\n";
  for (int i = 0; i < 6; ++i) {
    o << "  " << i + 1 << "   " << std::setw(8) << p.base_joints()(0, i) << std::setw(8) << p.base_joints()(1, i)
      << std::setw(8) << p.base_joints()(2, i) << "        " << std::setw(8) << p.platform_joints()(0, i)
      << std::setw(8) << p.platform_joints()(1, i) << std::setw(8) << p.platform_joints()(2, i) << "      "
      << std::setprecision(6) << k.lengths(i) << std::setprecision(4) << "\n";
  }
  o << "\nJacobian J = dq/dX at home (rows: legs; columns: x y z in m/m, alpha beta gamma in m/rad)\n";
  for (int i = 0; i < 6; ++i) {
    o << "  ";
    for (int j = 0; j < 6; ++j) o << std::setw(9) << k.jacobian(i, j);
    o << "\n";
  }
  o << "\ncondition number of J: " << std::setprecision(3) << jacobian_condition(k.jacobian) << "\n";
  o << "workspace lower: [" << std::setprecision(4) << p.workspace().lower.transpose() << "] (m, rad)\n";
  o << "workspace upper: [" << p.workspace().upper.transpose() << "] (m, rad)\n";
}

}  // namespace

void add_summary_command(CLI::App& app, GlobalOptions&) {
  auto* cmd = app.add_subcommand("summary", "print the platform and its kinematics at the home pose");
  auto path = std::make_shared<std::string>();
  cmd->add_option("scenario", *path, "scenario JSON (default: the embedded thesis platform)");
  cmd->callback([path] { print_summary(load_scenario_input(*path, "platform").spec); });
}

void run_default(GlobalOptions&) { print_summary(load_scenario_input("", "platform").spec); }

}  // namespace sptune::cli
