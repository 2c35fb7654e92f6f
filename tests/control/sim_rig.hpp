#pragma once
// A closed-loop test rig: thesis platform as nominal model, a plant that is
// either the same (perfect model) or loaded, a trajectory, and a controller
// built by name from JSON parameters.
#include <memory>
#include <nlohmann/json.hpp>

#include "lib/config/json_loader.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "lib/sim/closed_loop.hpp"
#include "lib/sim/trajectory_spec.hpp"

namespace sptune::test {

struct SimRig {
  Platform nominal;
  Platform plant;
  std::unique_ptr<const Trajectory> trajectory;
  SimulationSetup setup;

  explicit SimRig(const nlohmann::json& trajectory_json, double payload_mass = 0.0)
      : nominal(Platform::from_spec(default_scenario().platform)), plant(make_plant(payload_mass)) {
    trajectory = make_trajectory(load_from_json<TrajectorySpec>(trajectory_json, {}), nominal.home_pose());
    setup.plant = &plant;
    setup.geometry = &nominal;
    setup.trajectory = trajectory.get();
    setup.friction = FrictionSpec{0.0, 0.0, 1e-3};  // perfect model unless a test adds friction
  }

  static Platform make_plant(double payload_mass) {
    std::optional<RigidBodySpec> load;
    if (payload_mass > 0.0) {
      load = RigidBodySpec{};
      load->mass = payload_mass;
      load->inertia = Vec3(12.5, 12.5, 25.0).asDiagonal() * (payload_mass / 200.0);
    }
    return Platform::from_spec(default_scenario().platform, load);
  }

  // `at` names the document the parameters come from (files they refer to
  // are found next to it).
  SimSummary run(const std::string& type, const nlohmann::json& params, std::uint64_t seed = 1,
                 TraceRecorder* trace = nullptr, const JsonPath& at = {}) {
    ControllerSpec spec{type, params};
    auto controller = make_controller(spec, nominal, at);
    ClosedLoopSimulator sim;
    return sim.run(setup, *controller, seed, trace);
  }
};

inline nlohmann::json thesis_task_ismc() {
  return {{"g1", {117, 113, 87, 155, 157, 150}},
          {"k", {7983, 7218, 13074, 6563, 8468, 6739}},
          {"kp", 4e4},
          {"kd", 200},
          {"phi", 0.01}};
}

}  // namespace sptune::test
