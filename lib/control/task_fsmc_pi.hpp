#pragma once
// Fuzzy sliding mode control with an integral loop, FSMCIP (thesis 5.2,
// (5.25)-(5.26)): the task-space FSMC plus K_I times the running integral of
// s, the "long-term average" that holds the state on the surface where the
// fuzzy term alone lets it wander:
//   F = M_N (Xdd_d + Lambda de/dt) + Cv_N + G_N + K f_f(s / s_scale) + K_I int(s) dt.
// The integral is a forward-Euler sum at the samples, like the PID's.
#include "lib/config/field_doc.hpp"
#include "lib/config/gains6.hpp"
#include "lib/control/controller.hpp"
#include "lib/control/fuzzy_switching.hpp"
#include "lib/model/platform_dynamics.hpp"

namespace sptune {

struct TaskFsmcPiParams {
  Gains6 lambda, k, ki, s_scale;
  FuzzySystemSpec switching;

  template <class V>
  void visit_fields(V& v) {
    v.field("lambda", lambda, {.description = "sliding surface slope", .unit = "1/s", .bounds = Bounds::positive()});
    v.field("k", k, {.description = "switching output scale per axis", .unit = "N, N*m", .bounds = Bounds::non_negative()});
    v.field("ki", ki, {.description = "gain on the integral of s", .unit = "N/m, N*m/rad", .bounds = Bounds::non_negative()});
    v.field("s_scale", s_scale,
            {.description = "sliding value mapped to the end of the fuzzy input universe", .unit = "m/s, rad/s",
             .bounds = Bounds::positive()});
    v.field("switching", switching, {.description = "SISO fuzzy switching system (s -> u)"});
  }
  void check(const FieldChecker& c) const { check_siso_switching(switching, c, "switching"); }
};

class TaskFsmcPi final : public Controller {
 public:
  using Params = TaskFsmcPiParams;
  static constexpr std::string_view kType = "task_fsmc_pi";
  TaskFsmcPi(const Params& p, const Platform& nominal);
  std::string_view type() const override { return kType; }
  bool uses_joint_reference() const override { return false; }

 private:
  void do_reset(const ControllerInput&) override { integral_.setZero(); }
  ControlStatus do_compute(const ControllerInput& in, ControllerOutput& out) override;

  Params p_;
  const Platform& nominal_;
  FuzzySwitching switching_;
  DynamicsData d_;
  Vec6 integral_ = Vec6::Zero();
};

}  // namespace sptune
