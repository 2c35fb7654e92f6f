#pragma once
// Task-space integral sliding mode control (thesis (6.50)-(6.58)):
//   s = G1 (e - e0) + (de - de0) + I,   I = integral(-G1 de + Kp e + Kd de) dt,
//   F = M_N (Xdd_d + Kp e + Kd de) + Cv_N + G_N + K s / (||s|| + phi),   f = J^-T F,
// with e = X_d - X, ||s|| the Euclidean norm of the 6-vector. In continuous
// time ds/dt = de_dd + Kp e + Kd de: G1 cancels and acts only through
// sampling and measurement error (docs/simulation.md). I is a forward-Euler sum.
#include "lib/config/field_doc.hpp"
#include "lib/config/gains6.hpp"
#include "lib/control/controller.hpp"
#include "lib/model/platform_dynamics.hpp"

namespace sptune {

struct TaskIsmcParams {
  Gains6 g1, k, kp, kd;
  double phi = 0.01;

  template <class V>
  void visit_fields(V& v) {
    v.field("g1", g1, {.description = "integral surface gain G1 (diagonal)", .unit = "1/s", .bounds = Bounds::non_negative()});
    v.field("k", k, {.description = "switching gain (diagonal)", .unit = "N, N*m", .bounds = Bounds::non_negative()});
    v.field("kp", kp, {.description = "nominal proportional gain", .unit = "1/s^2", .bounds = Bounds::non_negative()});
    v.field("kd", kd, {.description = "nominal derivative gain", .unit = "1/s", .bounds = Bounds::non_negative()});
    v.field("phi", phi,
            {.description = "smoothing of K s/(||s|| + phi)", .unit = "m/s", .bounds = Bounds::positive(),
             .required = false});
  }
};

class TaskIsmc final : public Controller {
 public:
  using Params = TaskIsmcParams;
  static constexpr std::string_view kType = "task_ismc";
  TaskIsmc(const Params& p, const Platform& nominal) : p_(p), nominal_(nominal) {}
  std::string_view type() const override { return kType; }
  bool uses_joint_reference() const override { return false; }

 private:
  void do_reset(const ControllerInput& in) override;
  ControlStatus do_compute(const ControllerInput& in, ControllerOutput& out) override;

  Params p_;
  const Platform& nominal_;
  DynamicsData d_;
  Vec6 e0_ = Vec6::Zero(), ed0_ = Vec6::Zero(), integral_ = Vec6::Zero();
};

}  // namespace sptune
