#include "lib/control/task_nfsmc.hpp"

#include "lib/control/task_space_law.hpp"

namespace sptune {

TaskNfsmc::TaskNfsmc(const Params& p, const Platform& nominal)
    : p_(p), nominal_(nominal), switching_(p.switching.compiled, p.s_scale, p.k),
      inv_scale_(p.s_scale.value.cwiseInverse()) {
  nets_.reserve(6);
  for (int i = 0; i < 6; ++i) nets_.emplace_back(p.network, 2);
}

void TaskNfsmc::do_reset(const ControllerInput& in) {
  std::uint64_t seed = in.seed;
  for (auto& net : nets_) net.reset(RandomStream::splitmix64(seed), in.ts);
}

ControlStatus TaskNfsmc::do_compute(const ControllerInput& in, ControllerOutput& out) {
  Vec6 s, force;
  if (auto st = sliding_equivalent_control(nominal_, in, p_.lambda.value, d_, s, force); st != ControlStatus::ok)
    return st;
  force += switching_(s);
  const Vec6 e = in.ref.pose - in.pose, ed = in.ref.rate - in.rate;
  for (int i = 0; i < 6; ++i) {
    const double x[2] = {p_.lambda(i) * e(i) * inv_scale_(i), ed(i) * inv_scale_(i)};
    force(i) += p_.network_scale(i) * nets_[i].step(s(i) * inv_scale_(i), x);
  }
  out.sliding = s;
  out.has_sliding = true;
  return task_to_leg_forces(d_, force, out.forces);
}

}  // namespace sptune
