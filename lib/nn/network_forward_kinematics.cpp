#include "lib/nn/network_forward_kinematics.hpp"

#include <limits>

namespace sptune {

std::string_view to_string(FkMethod m) {
  switch (m) {
    case FkMethod::newton: return "nr";
    case FkMethod::network: return "nn";
    case FkMethod::hybrid: return "hybrid";
  }
  return "?";
}

NetworkFkResult network_forward_kinematics(const Platform& platform, const FkNetwork& net, FkMethod method,
                                           const Vec6& legs, const FkOptions& options, LegKinematics& scratch,
                                           MlpWorkspace& ws) {
  NetworkFkResult r;
  r.leg_out_of_range = net.leg_out_of_range(legs);
  if (r.leg_out_of_range >= 0) {
    r.fk.status = FkStatus::degenerate;
    return r;
  }
  r.network_pose = net.estimate(legs, ws);
  if (method == FkMethod::hybrid) {
    r.fk = solve_forward_kinematics(platform, legs, r.network_pose, options, scratch);
    return r;
  }
  r.fk.pose = r.network_pose;
  r.fk.iterations = 0;
  r.fk.residual = std::numeric_limits<double>::quiet_NaN();  // not computed: a loop has no use for it
  r.fk.status = FkStatus::converged;  // the network's answer, at its accuracy
  return r;
}

}  // namespace sptune
