#pragma once
// Task-space neuro-fuzzy sliding mode control: the NFSMC of thesis chapter 7
// (7.4) carried to the platform, as its conclusion 9 proposes. Per axis i,
//   s = Lambda e + de/dt,   sigma_i = s_i / s_scale_i,
//   F = M_N (Xdd_d + Lambda de/dt) + Cv_N + G_N        (nominal equivalent control)
//       + K f_f(sigma)                                  (fuzzy reaching term, as task_fsmc)
//       + network_scale_i y_i,                          (learned residual)
// y_i the output of a SlidingNetwork of its own, fed (Lambda_i e_i, de_i/dt)
// / s_scale_i and trained every sample on sigma_i' with the rate
// 1/(|sigma_i| + 1): it learns what the nominal model misses (payload,
// friction, disturbance). The networks restart at every simulation from
// weights drawn from the simulation's seed (one stream per axis) with a
// zero output layer, so the controller starts as task_fsmc.
#include <vector>

#include "lib/config/field_doc.hpp"
#include "lib/config/gains6.hpp"
#include "lib/control/controller.hpp"
#include "lib/control/fuzzy_switching.hpp"
#include "lib/model/platform_dynamics.hpp"
#include "lib/nn/sliding_network.hpp"

namespace sptune {

struct TaskNfsmcParams {
  Gains6 lambda, k, s_scale, network_scale;
  FuzzySystemSpec switching;
  SlidingNetworkParams network;

  template <class V>
  void visit_fields(V& v) {
    v.field("lambda", lambda, {.description = "sliding surface slope", .unit = "1/s", .bounds = Bounds::positive()});
    v.field("k", k, {.description = "fuzzy switching output scale per axis", .unit = "N, N*m", .bounds = Bounds::non_negative()});
    v.field("s_scale", s_scale,
            {.description = "sliding value mapped to the end of the fuzzy input universe", .unit = "m/s, rad/s",
             .bounds = Bounds::positive()});
    v.field("switching", switching, {.description = "SISO fuzzy switching system (s -> u)"});
    v.field("network_scale", network_scale,
            {.description = "force per unit of network output, per axis", .unit = "N, N*m",
             .bounds = Bounds::non_negative()});
    v.field("network", network, {.description = "the per-axis networks and their online training", .required = false});
  }
  void check(const FieldChecker& c) const { check_siso_switching(switching, c, "switching"); }
};

class TaskNfsmc final : public Controller {
 public:
  using Params = TaskNfsmcParams;
  static constexpr std::string_view kType = "task_nfsmc";
  TaskNfsmc(const Params& p, const Platform& nominal);
  std::string_view type() const override { return kType; }
  bool uses_joint_reference() const override { return false; }

 private:
  void do_reset(const ControllerInput& in) override;
  ControlStatus do_compute(const ControllerInput& in, ControllerOutput& out) override;

  Params p_;
  const Platform& nominal_;
  FuzzySwitching switching_;
  Vec6 inv_scale_;  // 1 / s_scale
  std::vector<SlidingNetwork> nets_;
  DynamicsData d_;
};

}  // namespace sptune
