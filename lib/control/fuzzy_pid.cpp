#include "lib/control/fuzzy_pid.hpp"

#include <algorithm>

#include "lib/config/json_loader.hpp"
#include "lib/control/fuzzy_switching.hpp"

namespace sptune {

void FuzzyPidParams::check(const FieldChecker& c) const {
  const FuzzySystem& s = *tuner.system;
  if (s.input_count() != 2 || s.output_count() != 1)
    c.fail("tuner", "the tuner (" + s.origin() + ") must have 2 inputs (E, ER) and 1 output (alpha), it has " +
                        std::to_string(s.input_count()) + " and " + std::to_string(s.output_count()));
  check_finite_default(s, c, "tuner");
  if (!coupling.allFinite()) c.fail("coupling", "must be finite");
}

FuzzyPid::FuzzyPid(const Params& p, const Platform&)
    : p_(p), tuner_(p.tuner.compiled), ws_(tuner_->workspace()), e_lo_(tuner_->input_range(0).min),
      e_hi_(tuner_->input_range(0).max), r_lo_(tuner_->input_range(1).min), r_hi_(tuner_->input_range(1).max) {
  do_reset(ControllerInput{});
}

void FuzzyPid::do_reset(const ControllerInput&) {
  kp_ = p_.kp0.value;
  kd_ = p_.kd0.value;
  ki_ = p_.ki0.value;
  integral_.setZero();
}

ControlStatus FuzzyPid::do_compute(const ControllerInput& in, ControllerOutput& out) {
  const Vec6 e = in.legs_ref - in.legs;
  const Vec6 ed = in.leg_rates_ref - in.leg_rates;
  out.forces = kp_.cwiseProduct(e) + kd_.cwiseProduct(ed) + ki_.cwiseProduct(integral_);
  out.has_sliding = false;
  integral_ += in.ts * e;  // forward Euler, as the plain PID

  // Gains for the next sample, (4.3)-(4.5).
  if (p_.alpha_scale == 0.0) return ControlStatus::ok;
  const Vec6 ew = p_.coupling * e, edw = p_.coupling * ed;
  for (int i = 0; i < 6; ++i) {
    const double x[2] = {std::clamp(ew(i) / p_.error_scale, e_lo_, e_hi_),
                         std::clamp(edw(i) / p_.rate_scale, r_lo_, r_hi_)};
    double f = 0.0;
    tuner_->evaluate(x, std::span<double>(&f, 1), ws_);
    const double alpha = p_.alpha_scale * f;
    kp_(i) = std::clamp(kp_(i) + alpha * e(i) * p_.kp0(i), p_.min_factor * p_.kp0(i), p_.max_factor * p_.kp0(i));
    kd_(i) = std::clamp(kd_(i) + alpha * ed(i) * p_.kd0(i), p_.min_factor * p_.kd0(i), p_.max_factor * p_.kd0(i));
    ki_(i) = std::clamp(ki_(i) + alpha * e(i) * ed(i) * p_.ki0(i), p_.min_factor * p_.ki0(i), p_.max_factor * p_.ki0(i));
  }
  return ControlStatus::ok;
}

}  // namespace sptune
