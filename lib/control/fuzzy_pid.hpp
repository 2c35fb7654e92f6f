#pragma once
// Fuzzy-tuned independent-leg PID (thesis chapter 4, (4.2)-(4.5)). Each leg
// is a PID on its own length error, f_i = Kp_i e_i + Kd_i de_i/dt +
// Ki_i int(e_i), whose gains a Mamdani system adapts at every sample:
//   E  = (C e)_i / error_scale,  ER = (C de/dt)_i / rate_scale  (held in the
//        system's input ranges), with C the coupling matrix that lets each
//        leg's tuner see the others' errors (the synchronisation idea),
//   alpha_i = alpha_scale f(E, ER),
//   Kp(k+1) = Kp(k) + alpha e Kp(0),  Kd(k+1) = Kd(k) + alpha de/dt Kd(0),
//   Ki(k+1) = Ki(k) + alpha e de/dt Ki(0),
// each clamped to [min_factor, max_factor] times its initial value (the
// bounds of the thesis' S-function, Report B). alpha_scale = 0 is the plain
// `pid` controller, sample for sample.
#include "lib/config/field_doc.hpp"
#include "lib/config/gains6.hpp"
#include "lib/control/controller.hpp"
#include "lib/fuzzy/compiled_fuzzy.hpp"
#include "lib/fuzzy/fuzzy_system_spec.hpp"

namespace sptune {

class Platform;

struct FuzzyPidParams {
  Gains6 kp0, kd0, ki0;
  double min_factor = 0.5, max_factor = 1.5;
  Mat6 coupling = Mat6::Identity();
  double error_scale = 2e-5, rate_scale = 2e-4, alpha_scale = 10.0;
  FuzzySystemSpec tuner;

  template <class V>
  void visit_fields(V& v) {
    v.field("kp0", kp0, {.description = "initial proportional gain per leg", .unit = "N/m", .bounds = Bounds::non_negative()});
    v.field("kd0", kd0, {.description = "initial derivative gain per leg", .unit = "N*s/m", .bounds = Bounds::non_negative()});
    v.field("ki0", ki0, {.description = "initial integral gain per leg", .unit = "N/(m*s)", .bounds = Bounds::non_negative(),
                         .required = false});
    v.field("min_factor", min_factor,
            {.description = "lower gain bound as a multiple of the initial gain", .bounds = Bounds::closed(0, 1),
             .required = false});
    v.field("max_factor", max_factor,
            {.description = "upper gain bound as a multiple of the initial gain", .bounds = Bounds::closed(1, 1e6),
             .required = false});
    v.field("coupling", coupling,
            {.description = "C: the tuner of leg i sees (C e)_i (6x6, rows of weights)", .required = false});
    v.field("error_scale", error_scale,
            {.description = "weighted error mapped to the end of the E universe", .unit = "m", .bounds = Bounds::positive(),
             .required = false});
    v.field("rate_scale", rate_scale,
            {.description = "weighted error rate mapped to the end of the ER universe", .unit = "m/s",
             .bounds = Bounds::positive(), .required = false});
    v.field("alpha_scale", alpha_scale,
            {.description = "alpha_f per unit tuner output (0: plain PID)", .unit = "1/m", .bounds = Bounds::non_negative(),
             .required = false});
    v.field("tuner", tuner, {.description = "Mamdani gain tuner (E, ER -> alpha)"});
  }
  void check(const FieldChecker& c) const;
};

class FuzzyPid final : public Controller {
 public:
  using Params = FuzzyPidParams;
  static constexpr std::string_view kType = "fuzzy_pid";
  FuzzyPid(const Params& p, const Platform&);
  std::string_view type() const override { return kType; }
  bool uses_measured_pose() const override { return false; }  // leg errors only

  // The adapted gains after the last sample (for tests and traces).
  const Vec6& kp() const { return kp_; }
  const Vec6& kd() const { return kd_; }
  const Vec6& ki() const { return ki_; }

 private:
  void do_reset(const ControllerInput&) override;
  ControlStatus do_compute(const ControllerInput& in, ControllerOutput& out) override;

  Params p_;
  std::shared_ptr<const CompiledFuzzy> tuner_;  // shared by every controller of a candidate
  CompiledFuzzy::Workspace ws_;
  double e_lo_, e_hi_, r_lo_, r_hi_;
  Vec6 kp_, kd_, ki_;
  Vec6 integral_ = Vec6::Zero();
};

}  // namespace sptune
