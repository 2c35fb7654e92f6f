#pragma once
// Joint-space integral sliding mode control (thesis (6.37)-(6.40)), errors
// in leg lengths e = q_d - q:
//   s = Gs1 (e - e0 - integral(de)) + Gs2 (de - de0 + integral(Kp e + Kd de)),
//   f = f0 + K s / (||s|| + phi),
// where f0 realises qdd* = qdd_d + Kp e + Kd de on the nominal model:
//   Xdd* = J^-1 (qdd* - Jdot Xd), F = M_N Xdd* + Cv_N + G_N, f0 = J^-T F,
// plus, when its coefficients are set, a friction compensation
// k_v qdot + k_c tanh(qdot / 1 mm/s) on the measured leg rates: the thesis
// adds a "fuzzy friction estimator" (6.5.1) it does not specify; a
// compensation with the plant's own coefficients bounds what any estimator
// can add (docs/reproduce.md).
#include "lib/config/field_doc.hpp"
#include "lib/config/gains6.hpp"
#include "lib/control/controller.hpp"
#include "lib/model/actuator_spec.hpp"
#include "lib/model/platform_dynamics.hpp"

namespace sptune {

struct JointIsmcParams {
  Gains6 gs1;
  Gains6 gs2{1.0};
  Gains6 kp, kd, k;
  double phi = 0.01;
  double friction_viscous = 0.0, friction_coulomb = 0.0;  // compensation, 0 = none

  template <class V>
  void visit_fields(V& v) {
    v.field("gs1", gs1, {.description = "surface gain on the position part", .unit = "1/s", .bounds = Bounds::non_negative()});
    v.field("gs2", gs2,
            {.description = "surface gain on the velocity part", .bounds = Bounds::positive(), .required = false});
    v.field("kp", kp, {.description = "nominal proportional gain", .unit = "1/s^2", .bounds = Bounds::non_negative()});
    v.field("kd", kd, {.description = "nominal derivative gain", .unit = "1/s", .bounds = Bounds::non_negative()});
    v.field("k", k, {.description = "switching gain per leg", .unit = "N", .bounds = Bounds::non_negative()});
    v.field("phi", phi,
            {.description = "smoothing of K s/(||s|| + phi)", .unit = "m/s", .bounds = Bounds::positive(),
             .required = false});
    v.field("friction_viscous", friction_viscous,
            {.description = "friction compensation: viscous coefficient (0 = none)", .unit = "N*s/m",
             .bounds = Bounds::non_negative(), .required = false});
    v.field("friction_coulomb", friction_coulomb,
            {.description = "friction compensation: Coulomb force, smoothed as the plant's (0 = none)", .unit = "N",
             .bounds = Bounds::non_negative(), .required = false});
  }
};

class JointIsmc final : public Controller {
 public:
  using Params = JointIsmcParams;
  static constexpr std::string_view kType = "joint_ismc";
  JointIsmc(const Params& p, const Platform& nominal)
      : p_(p),
        nominal_(nominal),
        compensation_{p.friction_viscous, p.friction_coulomb, FrictionSpec{}.smoothing_velocity},
        compensates_(p.friction_viscous > 0 || p.friction_coulomb > 0) {}
  std::string_view type() const override { return kType; }

 private:
  void do_reset(const ControllerInput& in) override;
  ControlStatus do_compute(const ControllerInput& in, ControllerOutput& out) override;

  Params p_;
  const Platform& nominal_;
  FrictionSpec compensation_;  // (5.64) with the plant's smoothing, from the two coefficients
  bool compensates_;
  DynamicsData d_;
  Vec6 e0_ = Vec6::Zero(), ed0_ = Vec6::Zero();
  Vec6 int_ed_ = Vec6::Zero(), int_nominal_ = Vec6::Zero();
};

}  // namespace sptune
