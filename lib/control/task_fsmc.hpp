#pragma once
// Task-space fuzzy sliding mode control (thesis 5.1, (5.7)-(5.9)):
//   s = Lambda e + de/dt,
//   F = M_N (Xdd_d + Lambda de/dt) + Cv_N + G_N + K f_f(s / s_scale),  f = J^-T F,
// with f_f a 7-term SISO fuzzy system per axis on a normalised universe
// (fuzzy_switching.hpp). K is the output scale; (5.15) asks
// K max|f_f| >= the uncertainty bound.
#include "lib/config/field_doc.hpp"
#include "lib/config/gains6.hpp"
#include "lib/control/controller.hpp"
#include "lib/control/fuzzy_switching.hpp"
#include "lib/model/platform_dynamics.hpp"

namespace sptune {

struct TaskFsmcParams {
  Gains6 lambda, k, s_scale;
  FuzzySystemSpec switching;

  template <class V>
  void visit_fields(V& v) {
    v.field("lambda", lambda, {.description = "sliding surface slope", .unit = "1/s", .bounds = Bounds::positive()});
    v.field("k", k, {.description = "switching output scale per axis", .unit = "N, N*m", .bounds = Bounds::non_negative()});
    v.field("s_scale", s_scale,
            {.description = "sliding value mapped to the end of the fuzzy input universe", .unit = "m/s, rad/s",
             .bounds = Bounds::positive()});
    v.field("switching", switching, {.description = "SISO fuzzy switching system (s -> u)"});
  }
  void check(const FieldChecker& c) const { check_siso_switching(switching, c, "switching"); }
};

class TaskFsmc final : public Controller {
 public:
  using Params = TaskFsmcParams;
  static constexpr std::string_view kType = "task_fsmc";
  TaskFsmc(const Params& p, const Platform& nominal);
  std::string_view type() const override { return kType; }
  bool uses_joint_reference() const override { return false; }

 private:
  void do_reset(const ControllerInput&) override {}
  ControlStatus do_compute(const ControllerInput& in, ControllerOutput& out) override;

  Params p_;
  const Platform& nominal_;
  FuzzySwitching switching_;
  DynamicsData d_;
};

}  // namespace sptune
