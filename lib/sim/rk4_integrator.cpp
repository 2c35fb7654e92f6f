#include "lib/sim/rk4_integrator.hpp"

#include <cmath>

#include "lib/config/input_error.hpp"

namespace sptune {

template <int N>
FixedStepRk4<N>::FixedStepRk4(double max_step) : max_step_(max_step) {
  if (!(max_step > 0.0) || !std::isfinite(max_step)) throw InputError("integrator: rk4_max_step", "must be > 0");
}

template <int N>
void FixedStepRk4<N>::reset(OdeSystem& system, double t0, const double* y0, double) {
  ++restarts_;
  system_ = &system;
  t_ = t0;
  y_ = Eigen::Map<const State>(y0);
  error_.clear();
}

template <int N>
bool FixedStepRk4<N>::eval(double t, const State& y, State& dy) {
  ++rhs_evals_;
  if (system_->rhs(t, y.data(), dy.data()) != 0) {
    error_ = "plant right-hand side failed";
    return false;
  }
  return true;
}

template <int N>
bool FixedStepRk4<N>::advance(double t_out, double* y) {
  const double span = t_out - t_;
  const int n = rk4_steps(span, max_step_);
  const double h = span / n;
  for (int i = 0; i < n; ++i) {
    const double t = t_ + i * h;
    if (!eval(t, y_, k1_)) return false;
    tmp_ = y_ + 0.5 * h * k1_;
    if (!eval(t + 0.5 * h, tmp_, k2_)) return false;
    tmp_ = y_ + 0.5 * h * k2_;
    if (!eval(t + 0.5 * h, tmp_, k3_)) return false;
    tmp_ = y_ + h * k3_;
    if (!eval(t + h, tmp_, k4_)) return false;
    y_ += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  }
  steps_ += n;
  t_ = t_out;
  Eigen::Map<State> out(y);
  out = y_;
  if (!y_.allFinite()) {
    error_ = "plant state became non-finite";
    return false;
  }
  return true;
}

template <int N>
IntegratorStats FixedStepRk4<N>::stats() const {
  IntegratorStats s;
  s.rhs_evals = rhs_evals_;
  s.steps = steps_;
  s.restarts = restarts_;
  s.continued = continued_;
  s.order_sum = 4 * (restarts_ + continued_);
  return s;
}

template class FixedStepRk4<12>;
template class FixedStepRk4<3>;
template class FixedStepRk4<2>;

}  // namespace sptune
