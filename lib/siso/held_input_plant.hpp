#pragma once
// A SISO plant with its input held over one sample (zero-order hold), as the
// ODE the integrators advance between samples. `Plant` has
// `State derivative(double t, const State& x, double u) const`.
#include <Eigen/Core>

#include "lib/sim/plant_integrator.hpp"

namespace sptune::siso {

template <class Plant, int N>
class HeldInputPlant final : public OdeSystem {
 public:
  using State = Eigen::Matrix<double, N, 1>;
  explicit HeldInputPlant(const Plant& plant) : plant_(plant) {}
  void hold(double u) { u_ = u; }
  int rhs(double t, const double* y, double* ydot) override {
    Eigen::Map<State> out(ydot);
    out = plant_.derivative(t, Eigen::Map<const State>(y), u_);
    return 0;
  }

 private:
  const Plant& plant_;
  double u_ = 0.0;
};

}  // namespace sptune::siso
