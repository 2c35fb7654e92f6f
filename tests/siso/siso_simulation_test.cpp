// The SISO ISMC benchmark loop: physics and discretisation properties.
#include <cmath>
#include <iostream>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "lib/config/input_error.hpp"
#include "lib/siso/ideal_sliding_motion.hpp"
#include "lib/siso/siso_simulation.hpp"

namespace sptune::siso {
namespace {

// Thesis LQR gain, and its published surface and switching gain.
const Row3 kLqr(0.117620107, 1.296593455, 1.895570339);
const Row3 kThesisG(1.12, 0.188, 0.577);

SisoIsmcParams lqr_only() {
  SisoIsmcParams p;
  p.K = kLqr;
  p.switching = false;
  return p;
}

SisoIsmcParams thesis_ismc() {
  SisoIsmcParams p;
  p.K = kLqr;
  p.G = kThesisG;
  p.K1 = 6.9109;
  return p;
}

TEST(SisoLoop, LqrIntegralCostsBarelyMoveWhenTsIsHalved) {
  SisoSimOptions o;
  o.sample_period = 1e-3;
  const SisoMetrics a = simulate_siso(lqr_only(), o).metrics;
  o.sample_period = 5e-4;
  const SisoMetrics b = simulate_siso(lqr_only(), o).metrics;
  EXPECT_LT(std::abs(a.ise - b.ise) / b.ise, 5e-3);
  EXPECT_LT(std::abs(a.iae - b.iae) / b.iae, 5e-3);
}

TEST(SisoLoop, NominalLqrLoopMatchesTheExactZeroOrderHoldRecursion) {
  // Without uncertainty the sampled loop is x_{k+1} = Phi x_k + Gamma u_k,
  // [Phi Gamma] from the matrix exponential of [[A B],[0 0]] Ts.
  SisoSimOptions o;
  o.uncertain = false;
  o.record = true;
  o.horizon = 2.0;
  const SisoRun run = simulate_siso(lqr_only(), o);
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M.topLeftCorner<3, 3>() = ChoiPlant::A() * o.sample_period;
  M.topRightCorner<3, 1>() = ChoiPlant::B() * o.sample_period;
  // exp(M) by scaling and squaring of a Taylor series (M is small).
  Eigen::Matrix4d E = Eigen::Matrix4d::Identity(), term = Eigen::Matrix4d::Identity();
  for (int i = 1; i < 20; ++i) {
    term = term * M / i;
    E += term;
  }
  Vec3 x = ChoiPlant::x0();
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < run.trace.t.size(); ++k) {
    const double u = -(kLqr * x).value();
    x = E.topLeftCorner<3, 3>() * x + E.topRightCorner<3, 1>() * u;
    worst = std::max(worst, (x - run.trace.x[k + 1]).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-10);
}

TEST(SisoLoop, Rk4AgreesWithTightCvode) {
  SisoSimOptions o;
  const SisoMetrics r = simulate_siso(thesis_ismc(), o).metrics;
  o.integrator = SisoIntegrator::cvode;
  const SisoMetrics c = simulate_siso(thesis_ismc(), o).metrics;
  EXPECT_LT(std::abs(r.ise - c.ise) / c.ise, 1e-4);
  EXPECT_LT(std::abs(r.iae - c.iae) / c.iae, 1e-4);
  EXPECT_LT(std::abs(r.max_abs_x_after_1s - c.max_abs_x_after_1s), 1e-5);
}

TEST(SisoLoop, IdealSlidingMotionMatchesSampledIsmcAtTenthOfAMillisecond) {
  for (const SwitchingGain gain : {SwitchingGain::constant, SwitchingGain::bound}) {
    SisoIsmcParams p = thesis_ismc();
    p.gain = gain;
    SisoSimOptions o;
    o.sample_period = 1e-4;
    o.record = true;
    const SisoRun run = simulate_siso(p, o);
    const std::vector<Vec3> ideal = ideal_sliding_trajectory(p.K, p.G, o.sample_period, o.horizon);
    ASSERT_EQ(ideal.size(), run.trace.x.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < ideal.size(); ++k)
      worst = std::max(worst, (ideal[k] - run.trace.x[k]).cwiseAbs().maxCoeff());
    EXPECT_LT(worst, 1e-3) << (gain == SwitchingGain::bound ? "bound" : "constant");
    // and the nominal loop alone is visibly different: the test can fail.
    SisoSimOptions o2 = o;
    const SisoRun plain = simulate_siso(lqr_only(), o2);
    double gap = 0.0;
    for (std::size_t k = 0; k < ideal.size(); ++k)
      gap = std::max(gap, (ideal[k] - plain.trace.x[k]).cwiseAbs().maxCoeff());
    EXPECT_GT(gap, 5 * worst);
    std::cout << (gain == SwitchingGain::bound ? "bound" : "constant") << " gain: max |x - x_ideal| = " << worst
              << ", nominal loop " << gap << "\n";
  }
}

TEST(SisoIsmc, BoundGainMakesTheSurfaceAttractiveForEveryAdmissibleState) {
  // s s' <= -eta |s| at random t, x, u0 and both signs of s, with the true
  // uncertainty of the plant: the worked form of (6.21) is a real bound.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-2.0, 2.0), T(0.0, 5.0);
  const ChoiPlant plant;
  const double eta = 0.1;
  for (int trial = 0; trial < 2000; ++trial) {
    const Row3 G(U(rng), U(rng), 1.0 + 0.5 * U(rng));
    if (!(std::abs(G(2)) > 0.1 * std::abs(G(1)))) continue;
    const Vec3 x(U(rng), U(rng), U(rng));
    const double t = T(rng), u0 = U(rng);
    const double rho = SisoIsmc::bound_gain(G, x, u0, eta);
    for (double s : {-1.0, 1.0}) {
      const double u1 = -rho * (G(2) > 0 ? 1.0 : -1.0) * s;
      const Vec3 xdot = plant.derivative(t, x, u0 + u1);
      const double sdot = (G * (xdot - ChoiPlant::A() * x - ChoiPlant::B() * u0)).value();
      EXPECT_LE(s * sdot, -eta * std::abs(s) + 1e-12) << "trial " << trial;
    }
  }
}

TEST(SisoIsmc, ProjectionNormIsScaleInvariantAndOneOnlyForTheOrthogonalSurface) {
  EXPECT_NEAR(projection_norm(Row3(0, 0, 1)), 1.0, 1e-12);
  EXPECT_NEAR(projection_norm_as_printed(Row3(0, 0, 1)), 2.0, 1e-12);
  EXPECT_NEAR(projection_norm(kThesisG), projection_norm(0.01 * kThesisG), 1e-12);
  EXPECT_GT(projection_norm(kThesisG), 1.5);
  EXPECT_GE(projection_norm_as_printed(kThesisG), projection_norm(kThesisG));
}

TEST(SisoIsmc, SurfaceStartsAtZero) {
  SisoIsmc c(thesis_ismc(), 1e-3);
  c.reset(ChoiPlant::x0());
  EXPECT_EQ(c.compute(ChoiPlant::x0()).s, 0.0);
}

TEST(SisoLoop, UnstableGainDivergesCleanly) {
  SisoIsmcParams p = lqr_only();
  p.K = Row3(0, 0, -5);
  const SisoMetrics m = simulate_siso(p, SisoSimOptions{}).metrics;
  EXPECT_TRUE(m.diverged);
  EXPECT_FALSE(std::isfinite(m.ise));
  EXPECT_LT(m.stop_time, 5.0);
  EXPECT_FALSE(m.failure.empty());
}

TEST(SisoLoop, BadParametersAreInputErrors) {
  SisoIsmcParams p = thesis_ismc();
  p.G = Row3(1, 1, 0);
  EXPECT_THROW(simulate_siso(p, SisoSimOptions{}), InputError);
  p = thesis_ismc();
  p.gain = SwitchingGain::bound;
  p.G = Row3(0, 20, 1);  // |G3| <= 0.1 |G2|
  EXPECT_THROW(simulate_siso(p, SisoSimOptions{}), InputError);
  SisoSimOptions o;
  o.sample_period = 0.0;
  EXPECT_THROW(simulate_siso(thesis_ismc(), o), InputError);
}

}  // namespace
}  // namespace sptune::siso
