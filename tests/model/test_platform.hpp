#pragma once
// The thesis platform and random workspace poses, shared by the model tests.
#include <random>

#include "lib/model/platform.hpp"
#include "lib/scenario/scenario_file.hpp"

namespace sptune::test {

inline Platform thesis_platform() {
  const ScenarioSpec s = default_scenario();
  return Platform::from_spec(s.platform, s.payload);
}

// Uniform pose inside the Table 3.2 workspace.
inline Vec6 random_workspace_pose(const Platform& p, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vec6 x;
  for (int i = 0; i < 6; ++i)
    x(i) = p.workspace().lower(i) + u(rng) * (p.workspace().upper(i) - p.workspace().lower(i));
  return x;
}

}  // namespace sptune::test
