#pragma once
// Two controllers timed on the same 5 s of ch5_fast (the embedded `simulate`
// scenario: 200 kg + friction + 50 N, rk4) at Ts = 0.1 ms, alternately in each
// benchmark iteration, so their ratio is not skewed by machine load. Sets the
// counters <a>_s, <b>_s and <a>_over_<b>.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "lib/config/json_loader.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/scenario/prepared_scenario.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "lib/sim/closed_loop.hpp"

namespace sptune {

// A controller preset of scenarios/thesis/controllers (SPTUNE_SCENARIO_DIR).
inline ControllerSpec thesis_preset(const std::string& name) {
  const auto file = std::filesystem::path(SPTUNE_SCENARIO_DIR) / "thesis/controllers" / (name + ".json");
  return load_from_json<ControllerSpec>(read_json_file(file), JsonPath{file.string(), ""});
}

inline void time_ch5_fast_pair(benchmark::State& state, const ControllerSpec& a, const std::string& a_name,
                               const ControllerSpec& b, const std::string& b_name) {
  ScenarioSpec spec = embedded_scenario("simulate");
  spec.cases[0].sample_period = 1e-4;
  const PreparedScenario prepared = prepare_scenario(spec, "bench");
  const PreparedCase& c = prepared.cases[0];
  ClosedLoopSimulator sim;
  double wall[2] = {0.0, 0.0};
  for (auto _ : state) {
    for (int i = 0; i < 2; ++i) {
      auto ctrl = make_controller(i == 0 ? a : b, prepared.nominal, {});
      const SimSummary r = sim.run(c.setup(prepared.nominal), *ctrl, 1);
      if (!r.ok()) state.SkipWithError(r.reason.c_str());
      wall[i] += r.wall_seconds;
    }
  }
  const double n = static_cast<double>(state.iterations());
  state.counters[a_name + "_s"] = wall[0] / n;
  state.counters[b_name + "_s"] = wall[1] / n;
  state.counters[a_name + "_over_" + b_name] = wall[0] / wall[1];
  state.SetLabel("5 s ch5_fast, rk4, Ts=0.1ms");
}

}  // namespace sptune
