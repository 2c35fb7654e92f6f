#include "lib/siso/ideal_sliding_motion.hpp"

#include <cmath>
#include <stdexcept>

#include "lib/sim/cvode_integrator.hpp"

namespace sptune::siso {

Vec3 ideal_sliding_derivative(const ChoiPlant& plant, const Row3& K, const Row3& G, double t, const Vec3& x) {
  const Mat3 dA = plant.delta_A(t, x);
  const Vec3 Bt = ChoiPlant::B() + plant.delta_B(t, x);
  const double u0 = -(K * x).value();
  const double gb = (G * Bt).value();
  if (gb == 0.0) return Vec3::Constant(std::nan(""));  // no equivalent control exists
  const double u_eq = ((G * ChoiPlant::B()).value() * u0 - (G * dA * x).value()) / gb - plant.h(t);
  return (ChoiPlant::A() + dA) * x + Bt * (u_eq + plant.h(t));
}

std::vector<Vec3> ideal_sliding_trajectory(const Row3& K, const Row3& G, double dt, double horizon, double rtol) {
  struct Ode final : OdeSystem {
    ChoiPlant plant;
    Row3 K, G;
    int rhs(double t, const double* y, double* ydot) override {
      const Vec3 d = ideal_sliding_derivative(plant, K, G, t, Eigen::Map<const Vec3>(y));
      Eigen::Map<Vec3> out(ydot);
      out = d;
      return d.allFinite() ? 0 : -1;
    }
  } ode;
  ode.K = K;
  ode.G = G;
  CvodeOptions options;
  options.rtol = rtol;
  options.atol = rtol * 1e-2;
  CvodeIntegrator cvode(3, options);
  Vec3 x = ChoiPlant::x0();
  const long steps = std::lround(horizon / dt);
  cvode.reset(ode, 0.0, x.data(), steps * dt);  // smooth: one interval, outputs interpolated
  std::vector<Vec3> out{x};
  for (long k = 1; k <= steps; ++k) {
    if (!cvode.advance(k * dt, x.data())) throw std::runtime_error("ideal sliding motion: " + cvode.last_error());
    out.push_back(x);
  }
  return out;
}

}  // namespace sptune::siso
