#include "lib/control/hybrid_sync_smc.hpp"

#include <Eigen/LU>
#include <stdexcept>

#include "lib/config/name_choice.hpp"
#include "lib/control/task_space_law.hpp"

namespace sptune {

void HybridSyncSmcParams::check(const FieldChecker& checker) const {
  check_choice(checker, "switching", switching, {"sat"});
}

Vec6 neighbour_difference(const Vec6& e) {
  Vec6 d;
  d(0) = e(0) - e(5);
  d.tail<5>() = e.tail<5>() - e.head<5>();
  return d;
}

namespace {

SyncSmcSwitching switching_named(const std::string& name) {
  if (name == "sat") return SyncSmcSwitching::sat;
  throw std::invalid_argument("unknown switching function \"" + name + "\"");  // check() reports it first
}

}  // namespace

HybridSyncSmc::HybridSyncSmc(const Params& p, const Platform& nominal)
    : p_(p), switching_(switching_named(p.switching)), nominal_(nominal) {}

Vec6 HybridSyncSmc::switching_term(const Vec6& s) const {
  switch (switching_) {
    case SyncSmcSwitching::sat: return saturate_unit(s / p_.psi);
  }
  return Vec6::Zero();  // not reached: every enumerator is handled above
}

ControlStatus HybridSyncSmc::do_compute(const ControllerInput& in, ControllerOutput& out) {
  const Vec6 e = in.legs_ref - in.legs;
  const Vec6 ed = in.leg_rates_ref - in.leg_rates;
  const Vec6 sync = neighbour_difference(e);
  const Vec6 cross_coupling = p_.c.value.cwiseProduct(e) + p_.mu * sync_integral_;
  const Vec6 s = p_.lambda1.value.cwiseProduct(e) + ed + p_.lambda3.value.cwiseProduct(cross_coupling);

  // Model terms at the reference pose only: the measured pose is unknown here.
  if (compute_dynamics(nominal_, in.ref.pose, in.ref.rate, d_) != DynamicsStatus::ok)
    return ControlStatus::model_failure;
  const Eigen::PartialPivLU<Mat6> lu(d_.kin.jacobian);
  if (!(std::abs(lu.determinant()) > 1e-10)) return ControlStatus::singular_jacobian;
  // Leg acceleration that makes dS/dt = 0 on the nominal model, beyond qdd_d.
  const Vec6 leg_acc = p_.lambda1.value.cwiseProduct(ed) +
                       p_.lambda3.value.cwiseProduct(p_.c.value.cwiseProduct(ed) + p_.mu * sync);
  // J^-T (tau_f + M_N J^-1 leg_acc) = J^-T tau_f + A_N leg_acc: solves, no inverse.
  const Vec6 acc = in.ref.acc + lu.solve(leg_acc);
  Vec6 force = d_.mass * acc;
  force += d_.coriolis + d_.gravity;
  if (auto st = task_to_leg_forces(d_, force, out.forces); st != ControlStatus::ok) return st;
  out.forces += p_.k.value.cwiseProduct(switching_term(s));

  // Left-rectangle (forward Euler) sum, updated after the output like the other
  // controllers' integrators: f(e) varies on the motion's time scale, far
  // slower than Ts, so a higher-order rule would change nothing measurable.
  sync_integral_ += in.ts * sync;
  out.sliding = s;
  out.has_sliding = true;
  return ControlStatus::ok;
}

}  // namespace sptune
