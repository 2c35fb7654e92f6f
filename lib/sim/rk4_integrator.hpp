#pragma once
// Fixed-step classical Runge-Kutta for the 12-state plant: the fast
// integrator of design runs. Steps are at most `max_step` long and evenly
// divide each advance() interval, so sample instants are hit exactly.
// Its deviation from tight-tolerance CVODE is bounded by a test.
#include <Eigen/Core>

#include "lib/sim/plant_integrator.hpp"

namespace sptune {

class Rk4Integrator final : public PlantIntegrator {
 public:
  static constexpr int kSize = 12;
  explicit Rk4Integrator(double max_step);

  void reset(OdeSystem& system, double t0, const double* y0) override;
  bool advance(double t_out, double* y) override;
  const std::string& last_error() const override { return error_; }
  long rhs_evaluations() const override { return rhs_evals_; }

 private:
  using State = Eigen::Matrix<double, kSize, 1>;
  bool eval(double t, const State& y, State& dy);

  double max_step_;
  OdeSystem* system_ = nullptr;
  double t_ = 0.0;
  State y_ = State::Zero();
  State k1_, k2_, k3_, k4_, tmp_;
  long rhs_evals_ = 0;
  std::string error_;
};

}  // namespace sptune
