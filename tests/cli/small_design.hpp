#pragma once
// The small design the CLI tests run: task ISMC on two ch5_fast cases (no load,
// 200 kg with a disturbance), three searched gains, two objectives,
// population 8, at Ts = 1 ms.
#include <nlohmann/json.hpp>

namespace sptune::test {

inline nlohmann::json small_design(double horizon = 0.3, int generations = 3) {
  nlohmann::json s = nlohmann::json::parse(R"({
    "schema_version": 1, "name": "small",
    "controller": {"type": "task_ismc", "params": {"g1": 117, "k": 7983, "kp": 4e4, "kd": 200, "phi": 0.01}},
    "simulation": {"sample_period": 0.001, "horizon": 0.3},
    "cases": [{"name": "no_load", "trajectory": {"type": "ch5_fast"}},
              {"name": "loaded", "trajectory": {"type": "ch5_fast"},
               "payload": {"mass": 200, "inertia": [[12.5,0,0],[0,12.5,0],[0,0,25]]}, "disturbance_max": 50}],
    "design": {"controller": "task_ismc", "params": {"g1": 117, "k": 7983, "kp": 4e4, "kd": 200, "phi": 0.01},
      "search": {"kp": {"lower": 1e3, "upper": 1e5, "log": true}, "k": {"lower": 100, "upper": 2e4, "log": true},
                 "phi": {"lower": 0.001, "upper": 2, "log": true}},
      "objectives": [{"metric": "rms_error"}, {"metric": "chattering"}],
      "ga": {"population": 8, "generations": 3},
      "refine": {"max_evaluations": 5}}})");
  s["simulation"]["horizon"] = horizon;
  s["design"]["ga"]["generations"] = generations;
  return s;
}

}  // namespace sptune::test
