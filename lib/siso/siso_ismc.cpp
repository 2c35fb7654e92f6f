#include "lib/siso/siso_ismc.hpp"

#include <cmath>

#include <Eigen/SVD>

#include "lib/config/input_error.hpp"

namespace sptune::siso {

namespace {
double sign(double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); }

double norm2(const Mat3& m) { return Eigen::JacobiSVD<Mat3>(m).singularValues()(0); }
}  // namespace

void SisoIsmcParams::validate() const {
  if (!K.allFinite()) throw InputError("K", "must be finite");
  if (!G.allFinite()) throw InputError("G", "must be finite");
  if (!switching) return;
  if ((G * ChoiPlant::B()).value() == 0.0) throw InputError("G", "G B = 0: the surface does not see the input");
  if (gain == SwitchingGain::constant) {
    if (!(K1 >= 0.0) || !std::isfinite(K1)) throw InputError("K1", "must be a finite number >= 0");
  } else {
    if (!(eta >= 0.0) || !std::isfinite(eta)) throw InputError("eta", "must be a finite number >= 0");
    if (!(std::abs(G(2)) > ChoiPlant::p3_max * std::abs(G(1))))
      throw InputError("G", "the bound-based gain needs |G3| > 0.1 |G2| (input uncertainty dominated)");
  }
}

SisoIsmc::SisoIsmc(const SisoIsmcParams& params, double sample_period) : p_(params), ts_(sample_period) {
  p_.validate();
  if (!(sample_period > 0.0)) throw InputError("ts", "must be > 0");
}

void SisoIsmc::reset(const Vec3& x0) {
  x0_ = x0;
  x_prev_ = x0;
  z_.setZero();
  u0_prev_ = 0.0;
  first_ = true;
}

double SisoIsmc::bound_gain(const Row3& G, const Vec3& x, double u0, double eta) {
  const Vec3 d = ChoiPlant::uncertainty_bound(x, u0);
  const double num = std::abs(G(0)) * d(0) + std::abs(G(1)) * d(1) + std::abs(G(2)) * d(2) + eta;
  return num / (std::abs(G(2)) - ChoiPlant::p3_max * std::abs(G(1)));
}

SisoIsmc::Output SisoIsmc::compute(const Vec3& x) {
  const Mat3 A = ChoiPlant::A();
  const Vec3 B = ChoiPlant::B();
  if (!first_) z_ += ts_ * B * u0_prev_ + 0.5 * ts_ * A * (x_prev_ + x);
  first_ = false;
  Output out;
  out.s = (p_.G * (x - x0_ - z_)).value();
  out.u0 = -(p_.K * x).value();
  if (p_.switching) {
    out.rho = p_.gain == SwitchingGain::constant ? p_.K1 : bound_gain(p_.G, x, out.u0, p_.eta);
    out.u1 = -out.rho * sign(p_.G(2)) * sign(out.s);
  }
  out.u = out.u0 + out.u1;
  x_prev_ = x;
  u0_prev_ = out.u0;
  return out;
}

double projection_norm(const Row3& G) {
  const Vec3 B = ChoiPlant::B();
  return norm2(Mat3::Identity() - B * G / (G * B).value());
}

double projection_norm_as_printed(const Row3& G) {
  const Vec3 B = ChoiPlant::B();
  return norm2(Mat3::Identity() + B * G / (G * B).value());
}

}  // namespace sptune::siso
