#include "lib/siso/pendulum_plant.hpp"

#include <cmath>

namespace sptune::siso {

double PendulumPlant::b(double t) const { return 0.5 + (uncertain ? 0.2 * std::sin(t) : 0.0); }
double PendulumPlant::a(double t) const { return 3.5 + (uncertain ? 0.5 * std::sin(t) : 0.0); }
double PendulumPlant::d(double t) const { return uncertain ? std::sin(3.0 * t) : 0.0; }

Vec2 PendulumPlant::derivative(double t, const Vec2& x, double u) const {
  return {x(1), -b(t) * x(1) - a(t) * std::cos(x(0)) + u + d(t)};
}

Eigen::Vector3d PendulumReference::at(double t) const {
  const double s = std::sin(omega * t), c = std::cos(omega * t);
  return {amplitude * s, amplitude * omega * c, -amplitude * omega * omega * s};
}

}  // namespace sptune::siso
