#pragma once
// One sample of a reference motion: pose, Euler-rate velocity and
// acceleration. Trajectories (lib/sim/trajectory.hpp) produce it; controllers
// (lib/control/controller.hpp) track it.
#include "lib/model/types.hpp"

namespace sptune {

struct Reference {
  Vec6 pose = Vec6::Zero();
  Vec6 rate = Vec6::Zero();
  Vec6 acc = Vec6::Zero();
};

}  // namespace sptune
