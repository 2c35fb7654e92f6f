#pragma once
// Forward kinematics with a trained network (thesis 3.4) alone, or as the
// start of Newton-Raphson ("hybrid", the cascade of Fig. 5.4): the network
// lands within a fraction of a millimetre of the right assembly mode, from
// where two Newton steps reach machine precision without any previous
// estimate.
#include <string_view>

#include "lib/model/forward_kinematics.hpp"
#include "lib/nn/fk_network.hpp"

namespace sptune {

enum class FkMethod { newton, network, hybrid };
std::string_view to_string(FkMethod m);

struct NetworkFkResult {
  FkResult fk;               // the pose and, for hybrid, Newton's status and iterations
  Vec6 network_pose = Vec6::Zero();
  int leg_out_of_range = -1;  // the first leg outside the network's training range, or -1
  bool ok() const { return leg_out_of_range < 0 && fk.ok(); }
};

// network: the network's pose as the answer (status converged unless a leg
// is out of range; residual NaN: computing it would double the cost of an
// estimate in the sample loop, so a caller that wants it evaluates q(pose)). hybrid: Newton-Raphson
// from the network's pose with `options`. Nothing is estimated when a leg is
// out of range (status degenerate).
NetworkFkResult network_forward_kinematics(const Platform& platform, const FkNetwork& net, FkMethod method,
                                           const Vec6& legs, const FkOptions& options, LegKinematics& scratch,
                                           MlpWorkspace& ws);

}  // namespace sptune
