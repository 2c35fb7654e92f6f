// Integrates the passive platform on conservative leg springs with CVODE and
// checks that T + V is conserved, and that with viscous leg friction it drops
// by exactly the dissipated work (docs/model.md).
#include <gtest/gtest.h>

#include <sstream>

#include "lib/model/platform_dynamics.hpp"
#include "lib/sim/cvode_integrator.hpp"
#include "tests/model/test_platform.hpp"

namespace sptune {
namespace {

// State [X, Xd, W]: W is the work dissipated by friction so far.
class SpringPlatform : public OdeSystem {
 public:
  SpringPlatform(const Platform& p, double stiffness, double damping) : p_(p), k_(stiffness), c_(damping) {
    DynamicsData d;
    compute_dynamics(p_, p_.home_pose(), Vec6::Zero(), d);
    static_leg_forces(d, f_home_);  // springs pre-loaded to hold the platform at home
    q_home_ = d.kin.lengths;
  }
  int rhs(double, const double* y, double* ydot) override {
    const Eigen::Map<const Vec6> x(y), xd(y + 6);
    const Vec6 f = leg_forces(x, xd);
    Vec6 acc;
    if (forward_dynamics(p_, x, xd, f, d_, acc) != DynamicsStatus::ok) return -1;
    Eigen::Map<Vec6> vel_out(ydot), acc_out(ydot + 6);
    vel_out = xd;
    acc_out = acc;
    ydot[12] = c_ * d_.leg_rates.squaredNorm();
    return 0;
  }
  // T + V of the mechanism plus the springs' energy.
  double energy(const double* y) {
    const Eigen::Map<const Vec6> x(y), xd(y + 6);
    compute_dynamics(p_, x, xd, d_);
    const Vec6 dq = d_.kin.lengths - q_home_;
    return kinetic_energy(d_, xd) + potential_energy(p_, x) - f_home_.dot(dq) + 0.5 * k_ * dq.squaredNorm();
  }
  double kinetic(const double* y) {
    const Eigen::Map<const Vec6> x(y), xd(y + 6);
    compute_dynamics(p_, x, xd, d_);
    return kinetic_energy(d_, xd);
  }

 private:
  Vec6 leg_forces(const Vec6& x, const Vec6& xd) {
    LegKinematics& k = d_.kin;
    compute_leg_kinematics(p_, x, k);
    return f_home_ - k_ * (k.lengths - q_home_) - c_ * (k.jacobian * xd);
  }
  const Platform& p_;
  double k_, c_;
  Vec6 f_home_, q_home_;
  DynamicsData d_;
};

std::array<double, 13> moving_start(const Platform& p) {
  std::array<double, 13> y{};
  for (int i = 0; i < 6; ++i) y[i] = p.home_pose()(i);
  const double v[6] = {0.05, -0.04, 0.03, 0.1, -0.08, 0.12};
  for (int i = 0; i < 6; ++i) y[6 + i] = v[i];
  return y;
}

TEST(EnergyConservation, PassiveSpringPlatformConservesTPlusV) {
  const Platform p = test::thesis_platform();
  SpringPlatform sys(p, 2e5, 0.0);
  CvodeOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  CvodeIntegrator cv(13, opt);
  auto y = moving_start(p);
  const double e0 = sys.energy(y.data());
  const double t0 = sys.kinetic(y.data());
  ASSERT_GT(t0, 0.01);
  cv.reset(sys, 0.0, y.data(), 2.0);  // smooth: one interval to the end
  double worst = 0.0;
  for (int k = 1; k <= 200; ++k) {
    ASSERT_TRUE(cv.advance(0.01 * k, y.data())) << cv.last_error();
    worst = std::max(worst, std::abs(sys.energy(y.data()) - e0));
  }
  // The platform stayed near home, and energy sloshed between T and V.
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(y[i] - p.home_pose()(i)), 0.05);
  EXPECT_LT(worst / std::abs(e0), 1e-7);
  EXPECT_LT(worst / t0, 1e-6);  // also tight against the energy that moves
  std::ostringstream drift;
  drift << worst / std::abs(e0);
  RecordProperty("relative_energy_drift", drift.str());
}

TEST(EnergyConservation, ViscousFrictionDissipatesExactlyTheWorkDone) {
  const Platform p = test::thesis_platform();
  SpringPlatform sys(p, 2e5, 50.0);  // the thesis' viscous coefficient
  CvodeOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  CvodeIntegrator cv(13, opt);
  auto y = moving_start(p);
  const double e0 = sys.energy(y.data());
  cv.reset(sys, 0.0, y.data(), 2.0);  // smooth: one interval to the end
  double previous = e0, worst = 0.0;
  for (int k = 1; k <= 200; ++k) {
    ASSERT_TRUE(cv.advance(0.01 * k, y.data())) << cv.last_error();
    const double e = sys.energy(y.data());
    EXPECT_LE(e, previous + 1e-9 * std::abs(e0)) << "energy rose at t = " << 0.01 * k;
    previous = e;
    worst = std::max(worst, std::abs(e + y[12] - e0));
  }
  EXPECT_GT(y[12], 1e-3);  // friction really did work
  EXPECT_LT(worst / std::abs(e0), 1e-6);
}

}  // namespace
}  // namespace sptune
