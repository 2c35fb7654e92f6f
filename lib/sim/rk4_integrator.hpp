#pragma once
// Fixed-step classical Runge-Kutta for a plant of N states: the fast
// integrator of design runs (N = 12, the platform) and of the SISO
// benchmarks (N = 3, N = 2). Steps are at most `max_step` long and evenly divide
// each advance() interval, so sample instants are hit exactly. Its deviation
// from tight-tolerance CVODE is bounded by tests.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "lib/sim/plant_integrator.hpp"

namespace sptune {

// Steps RK4 takes over `span`: the fewest of at most `max_step` that divide
// it evenly.
inline int rk4_steps(double span, double max_step) {
  return std::max(1, static_cast<int>(std::ceil(span / max_step - 1e-9)));
}

template <int N>
class FixedStepRk4 final : public PlantIntegrator {
 public:
  static constexpr int kSize = N;
  explicit FixedStepRk4(double max_step);

  void reset(OdeSystem& system, double t0, const double* y0, double t_stop) override;
  // A one-step method carries nothing across an interval: nothing to do.
  void extend(double) override { ++continued_; }
  bool advance(double t_out, double* y) override;
  const std::string& last_error() const override { return error_; }
  IntegratorStats stats() const override;

 private:
  using State = Eigen::Matrix<double, N, 1>;
  bool eval(double t, const State& y, State& dy);

  double max_step_;
  OdeSystem* system_ = nullptr;
  double t_ = 0.0;
  State y_ = State::Zero();
  State k1_, k2_, k3_, k4_, tmp_;
  long rhs_evals_ = 0, steps_ = 0, restarts_ = 0, continued_ = 0;
  std::string error_;
};

// Instantiated in rk4_integrator.cpp for the sizes the project uses.
extern template class FixedStepRk4<12>;
extern template class FixedStepRk4<3>;
extern template class FixedStepRk4<2>;

using Rk4Integrator = FixedStepRk4<12>;

}  // namespace sptune
