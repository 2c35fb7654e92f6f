#include "lib/siso/choi_plant.hpp"

#include <cmath>
#include <numbers>

namespace sptune::siso {

namespace {
constexpr double pi = std::numbers::pi;
}

Mat3 ChoiPlant::A() {
  static const Mat3 a = (Mat3() << -1, 1, 0, 0, 0, 1, 0, 0, 0).finished();  // built once: the RHS asks often
  return a;
}
Vec3 ChoiPlant::B() { return Vec3(0, 0, 1); }
Vec3 ChoiPlant::x0() { return Vec3(0, 0, 1); }

Mat3 ChoiPlant::D() {
  Mat3 d;
  d << 0.2, 0, 0, 0, 0.2, 0.1, 0, 0, 0;
  return d;
}
Mat3 ChoiPlant::E_A() {
  Mat3 e;
  e << 0, 1, 0, 1, 0, 0, 0, 0, 0;
  return e;
}
Vec3 ChoiPlant::E_B() { return Vec3(0, 0, 1); }

Vec3 ChoiPlant::uncertainty_bound(const Vec3& x, double u) {
  return Vec3(p1_max * std::abs(x(1)), p2_max * std::abs(x(0)) + p3_max * (std::abs(u) + h_max), h_max);
}

Mat3 ChoiPlant::delta_A(double t, const Vec3& x) const {
  Mat3 d = Mat3::Zero();
  if (!uncertain) return d;
  d(0, 1) = 0.2 * std::sin(10 * pi * t) * std::cos(x(1));
  d(1, 0) = 0.2 * std::sin(20 * pi * t) * std::cos(x(0));
  return d;
}

Vec3 ChoiPlant::delta_B(double t, const Vec3& x) const {
  if (!uncertain) return Vec3::Zero();
  return Vec3(0, 0.1 * std::sin(30 * pi * t) * std::cos(x(0)), 0);
}

double ChoiPlant::h(double t) const { return uncertain ? 0.6 * std::sin(60 * pi * t) : 0.0; }

Vec3 ChoiPlant::derivative(double t, const Vec3& x, double u) const {
  return (A() + delta_A(t, x)) * x + (B() + delta_B(t, x)) * (u + h(t));
}

}  // namespace sptune::siso
