#pragma once
// Sampled integral sliding mode controller for the SISO benchmark (thesis
// (6.2)-(6.4), (6.20), (6.21)):
//   u = u0 + u1,  u0 = -K x,
//   s = G [x - x(0) - int_0^t (A x + B u0) dtau],
//   u1 = -rho sign(G B) sign(s),  u1 = 0 at s = 0.
// The integral is updated at each sample k from the samples only, as a
// digital controller must: the held u0 is integrated exactly over the
// sample (it is constant there) and A x by the trapezoidal rule,
//   z_k = z_{k-1} + Ts B u0_{k-1} + Ts/2 A (x_{k-1} + x_k),
// so s_k has an O(Ts^2) local error against the continuous surface.
// rho is either a constant K1 or the bound-based gain of (6.21) worked out
// for this plant (docs/siso-lmi.md):
//   rho = (|G1| p1m |x2| + |G2| (p2m |x1| + p3m (|u0| + hm)) + hm |G3| + eta)
//         / (|G3| - p3m |G2|),
// which makes s s' <= -eta |s| for every admissible uncertainty.
#include "lib/siso/choi_plant.hpp"

namespace sptune::siso {

enum class SwitchingGain { constant, bound };

struct SisoIsmcParams {
  Row3 K = Row3::Zero();  // nominal gain, u0 = -K x
  Row3 G = Row3::Zero();  // surface gain
  bool switching = true;  // false: the nominal loop u = u0 alone (s is still computed)
  SwitchingGain gain = SwitchingGain::constant;
  double K1 = 0.0;   // constant rho
  double eta = 0.1;  // reaching margin of the bound-based rho

  // Throws InputError when G B = 0, or when the bound-based gain cannot
  // dominate the input uncertainty (|G3| <= p3m |G2|), or a gain is not finite.
  void validate() const;
};

class SisoIsmc {
 public:
  struct Output {
    double u = 0, u0 = 0, u1 = 0, s = 0, rho = 0;
  };

  SisoIsmc(const SisoIsmcParams& params, double sample_period);
  void reset(const Vec3& x0);
  Output compute(const Vec3& x);

  // The bound-based gain at state x with nominal control u0.
  static double bound_gain(const Row3& G, const Vec3& x, double u0, double eta);

 private:
  SisoIsmcParams p_;
  double ts_;
  Vec3 x0_ = Vec3::Zero(), x_prev_ = Vec3::Zero(), z_ = Vec3::Zero();
  double u0_prev_ = 0.0;
  bool first_ = true;
};

// u_m of thesis (6.13): the 2-norm of the projection of the uncertainty onto
// the sliding motion in (6.9), I - B (G B)^-1 G, and of the expression the
// thesis prints, I + B (G B)^-1 G.
double projection_norm(const Row3& G);
double projection_norm_as_printed(const Row3& G);

}  // namespace sptune::siso
