#include "optim/siso/sliding_decay_rate.hpp"

#include <Eigen/Eigenvalues>

#include "optim/lmi/sdp_solver.hpp"

namespace sptune {

using lmi::AffineMatrix;
using siso::ChoiPlant;

namespace {

Eigen::MatrixXd projection(const std::optional<siso::Row3>& G) {
  if (!G) return Eigen::MatrixXd::Identity(3, 3);
  const siso::Vec3 B = ChoiPlant::B();
  return siso::Mat3::Identity() - B * (*G) / ((*G) * B).value();
}

}  // namespace

bool decay_rate_certified(const siso::Row3& K, const std::optional<siso::Row3>& G, double alpha) {
  const Eigen::MatrixXd Ac = ChoiPlant::A() - ChoiPlant::B() * K;
  const Eigen::MatrixXd Ec = ChoiPlant::E_A() - ChoiPlant::E_B() * K;
  const Eigen::MatrixXd PiD = projection(G) * ChoiPlant::D();
  constexpr double margin = 1e-7;
  lmi::LmiProblem p;
  const AffineMatrix P = p.symmetric(3);
  const AffineMatrix Lam = p.diagonal(3);
  const AffineMatrix top = Ac.transpose() * P + P * Ac + 2.0 * alpha * P + Ec.transpose() * Lam * Ec;
  const AffineMatrix off = P * PiD;
  const AffineMatrix M = AffineMatrix::blocks({{top, off}, {off.transpose(), -Lam}});
  p.require_psd("P >= I", P - AffineMatrix::identity(3));
  p.require_psd("Lambda >= 0", Lam);
  p.require_psd("-(decay LMI) - margin I >= 0", -M - margin * AffineMatrix::identity(6));
  p.minimise(trace(P));
  return lmi::solve_sdp(p).solved();
}

DecayCertificate certified_decay_rate(const siso::Row3& K, const std::optional<siso::Row3>& G, double lower,
                                      double tolerance) {
  DecayCertificate c;
  const Eigen::MatrixXd Ac = ChoiPlant::A() - ChoiPlant::B() * K;
  c.nominal_bound = -Ac.eigenvalues().real().maxCoeff();
  double lo = lower, hi = c.nominal_bound;
  ++c.solves;
  if (hi <= lo || !decay_rate_certified(K, G, lo)) return c;
  c.certified = true;
  while (hi - lo > tolerance) {
    const double mid = 0.5 * (lo + hi);
    ++c.solves;
    (decay_rate_certified(K, G, mid) ? lo : hi) = mid;
  }
  c.alpha = lo;
  return c;
}

}  // namespace sptune
