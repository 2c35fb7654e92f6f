#pragma once
// Task-space computed-torque PD on the nominal model:
//   F = M_N (Xdd_d + Kp e + Kd de) + Cv_N + G_N,  f = J^-T F.
// With a perfect model the error obeys e_dd + Kd e_d + Kp e = 0 (up to the
// zero-order hold), which the simulation tests use as an exact reference.
#include "lib/config/field_doc.hpp"
#include "lib/config/gains6.hpp"
#include "lib/control/controller.hpp"
#include "lib/model/platform_dynamics.hpp"

namespace sptune {

struct ComputedTorquePdParams {
  Gains6 kp, kd;

  template <class V>
  void visit_fields(V& v) {
    v.field("kp", kp, {.description = "proportional gain (omega^2)", .unit = "1/s^2", .bounds = Bounds::non_negative()});
    v.field("kd", kd, {.description = "derivative gain (2 zeta omega)", .unit = "1/s", .bounds = Bounds::non_negative()});
  }
};

class ComputedTorquePd final : public Controller {
 public:
  using Params = ComputedTorquePdParams;
  static constexpr std::string_view kType = "computed_torque_pd";
  ComputedTorquePd(const Params& p, const Platform& nominal) : p_(p), nominal_(nominal) {}
  std::string_view type() const override { return kType; }
  bool uses_joint_reference() const override { return false; }

 private:
  void do_reset(const ControllerInput&) override {}
  ControlStatus do_compute(const ControllerInput& in, ControllerOutput& out) override;

  Params p_;
  const Platform& nominal_;
  DynamicsData d_;
};

}  // namespace sptune
