#pragma once
// Classical task-space sliding mode control (thesis (5.7)-(5.9)) with a
// boundary layer instead of the fuzzy switching term:
//   s = Lambda e + de/dt,  F = M_N (Xdd_d + Lambda de/dt) + Cv_N + G_N + K sat(s / Psi),
//   f = J^-T F.
#include "lib/config/field_doc.hpp"
#include "lib/config/gains6.hpp"
#include "lib/control/controller.hpp"
#include "lib/model/platform_dynamics.hpp"

namespace sptune {

struct TaskSmcParams {
  Gains6 lambda, k;
  Gains6 psi{0.05};

  template <class V>
  void visit_fields(V& v) {
    v.field("lambda", lambda, {.description = "sliding surface slope", .unit = "1/s", .bounds = Bounds::positive()});
    v.field("k", k, {.description = "switching gain per axis", .unit = "N, N*m", .bounds = Bounds::non_negative()});
    v.field("psi", psi,
            {.description = "boundary layer width of sat(s/psi)", .unit = "m/s, rad/s", .bounds = Bounds::positive(),
             .required = false});
  }
};

class TaskSmc final : public Controller {
 public:
  using Params = TaskSmcParams;
  static constexpr std::string_view kType = "task_smc";
  TaskSmc(const Params& p, const Platform& nominal) : p_(p), nominal_(nominal) {}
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
