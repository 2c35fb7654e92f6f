#pragma once
// The uncertain third-order SISO plant of Choi (IEEE TAC 2007), the ISMC
// benchmark of thesis section 6.3.5:
//   x' = (A + dA(x,t)) x + (B + dB(x,t)) (u + h(t)),
//   A = [[-1,1,0],[0,0,1],[0,0,0]], B = [0,0,1]^T,
//   dA = [[0, p1 cos x2, 0], [p2 cos x1, 0, 0], 0],  dB = [0, p3 cos x1, 0]^T,
//   p1 = 0.2 sin 10 pi t, p2 = 0.2 sin 20 pi t, p3 = 0.1 sin 30 pi t,
//   h = 0.6 sin 60 pi t,  x(0) = [0, 0, 1].
// dA(1,2) follows the paper (cos x2); the thesis prints cos(u) (a project decision).
// The same uncertainty in norm-bounded form, [dA dB] = D F(t) [E_A E_B] with
// F = diag(f1, f2, f3), |fi| <= 1, is what the LMI designs use.
#include <Eigen/Core>

namespace sptune::siso {

using Vec3 = Eigen::Vector3d;
using Row3 = Eigen::RowVector3d;
using Mat3 = Eigen::Matrix3d;

struct ChoiPlant {
  // false: the nominal plant x' = A x + B u (no uncertainty, no h).
  bool uncertain = true;

  static Mat3 A();
  static Vec3 B();
  static Vec3 x0();
  // Norm-bounded form of the uncertainty.
  static Mat3 D();
  static Mat3 E_A();
  static Vec3 E_B();

  // Bounds of the time-varying parameters, used by the bound-based gain.
  static constexpr double p1_max = 0.2, p2_max = 0.2, p3_max = 0.1, h_max = 0.6;

  // Componentwise bound of the lumped uncertainty d = dA x + dB (u + h) + B h
  // at state x and input u, from the parameter bounds:
  //   [p1m |x2|,  p2m |x1| + p3m (|u| + hm),  hm].
  static Vec3 uncertainty_bound(const Vec3& x, double u);

  Mat3 delta_A(double t, const Vec3& x) const;
  Vec3 delta_B(double t, const Vec3& x) const;
  double h(double t) const;
  Vec3 derivative(double t, const Vec3& x, double u) const;
};

}  // namespace sptune::siso
