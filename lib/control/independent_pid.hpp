#pragma once
// Independent-leg PID (thesis (4.2)): each leg's force from its own length
// error, f_i = kp e_i + kd de_i/dt + ki integral(e_i), e = q_d - q.
// No model, no gravity compensation (the integral removes the static sag).
#include "lib/config/field_doc.hpp"
#include "lib/config/gains6.hpp"
#include "lib/control/controller.hpp"

namespace sptune {

class Platform;

struct IndependentPidParams {
  Gains6 kp, kd, ki;

  template <class V>
  void visit_fields(V& v) {
    v.field("kp", kp, {.description = "proportional gain per leg", .unit = "N/m", .bounds = Bounds::non_negative()});
    v.field("kd", kd, {.description = "derivative gain per leg", .unit = "N*s/m", .bounds = Bounds::non_negative()});
    v.field("ki", ki,
            {.description = "integral gain per leg", .unit = "N/(m*s)", .bounds = Bounds::non_negative(),
             .required = false});
  }
};

class IndependentPid final : public Controller {
 public:
  using Params = IndependentPidParams;
  static constexpr std::string_view kType = "pid";
  IndependentPid(const Params& p, const Platform&) : p_(p) {}
  std::string_view type() const override { return kType; }
  bool uses_measured_pose() const override { return false; }  // leg errors only

 private:
  void do_reset(const ControllerInput&) override { integral_.setZero(); }
  ControlStatus do_compute(const ControllerInput& in, ControllerOutput& out) override;

  Params p_;
  Vec6 integral_ = Vec6::Zero();
};

}  // namespace sptune
