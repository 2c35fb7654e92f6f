// Physics checks of M, Cv, G over random workspace states, with and without
// payload (docs/model.md): no snapshots, only identities the model must obey.
#include "lib/model/platform_dynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "tests/model/independent_energy.hpp"
#include "tests/model/test_platform.hpp"

namespace sptune {
namespace {

Platform loaded_platform() {
  const ScenarioSpec s = default_scenario();
  RigidBodySpec load;
  load.mass = 200.0;
  load.com = Vec3(0.03, -0.02, 0.1);  // off-centre, so the merge is exercised
  load.inertia << 12.5, 0.3, -0.2, 0.3, 12.0, 0.1, -0.2, 0.1, 24.0;
  return Platform::from_spec(s.platform, load);
}

struct State {
  Vec6 x, xd;
};

std::vector<State> random_states(const Platform& p, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<State> out;
  for (int k = 0; k < n; ++k) {
    State s;
    s.x = test::random_workspace_pose(p, rng);
    for (int i = 0; i < 6; ++i) s.xd(i) = (i < 3 ? 0.5 : 1.0) * u(rng);  // m/s, rad/s
    out.push_back(s);
  }
  return out;
}

class Dynamics : public ::testing::TestWithParam<bool> {
 protected:
  Platform platform() const { return GetParam() ? loaded_platform() : test::thesis_platform(); }
};

Mat6 mass_at(const Platform& p, const Vec6& x) {
  DynamicsData d;
  EXPECT_EQ(compute_dynamics(p, x, Vec6::Zero(), d), DynamicsStatus::ok);
  return d.mass;
}

TEST_P(Dynamics, MassMatrixSymmetricPositiveDefinite) {
  const Platform p = platform();
  DynamicsData d;
  for (const State& s : random_states(p, 200, 21)) {
    ASSERT_EQ(compute_dynamics(p, s.x, s.xd, d), DynamicsStatus::ok);
    EXPECT_LT((d.mass - d.mass.transpose()).cwiseAbs().maxCoeff(), 1e-12 * d.mass.cwiseAbs().maxCoeff());
    const Eigen::SelfAdjointEigenSolver<Mat6> eig(d.mass);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  }
}

TEST_P(Dynamics, MassMatrixIsHessianOfIndependentKineticEnergy) {
  const Platform p = platform();
  DynamicsData d;
  for (const State& s : random_states(p, 200, 22)) {
    ASSERT_EQ(compute_dynamics(p, s.x, s.xd, d), DynamicsStatus::ok);
    // T is quadratic in Xd: M_jk = T(e_j + e_k) - T(e_j) - T(e_k) (polarisation), M_jj = 2 T(e_j).
    Mat6 hess;
    Vec6 tj;
    for (int j = 0; j < 6; ++j) tj(j) = test::independent_kinetic_energy(p, s.x, Vec6::Unit(j));
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k)
        hess(j, k) = j == k ? 2 * tj(j)
                            : test::independent_kinetic_energy(p, s.x, Vec6::Unit(j) + Vec6::Unit(k)) - tj(j) - tj(k);
    EXPECT_LT((hess - d.mass).norm(), 1e-7 * d.mass.norm());
    EXPECT_NEAR(kinetic_energy(d, s.xd), test::independent_kinetic_energy(p, s.x, s.xd),
                1e-8 * (1.0 + kinetic_energy(d, s.xd)));
  }
}

TEST_P(Dynamics, GravityIsGradientOfIndependentPotential) {
  const Platform p = platform();
  DynamicsData d;
  for (const State& s : random_states(p, 200, 23)) {
    ASSERT_EQ(compute_dynamics(p, s.x, s.xd, d), DynamicsStatus::ok);
    Vec6 fd;
    const double h = 1e-6;
    for (int j = 0; j < 6; ++j)
      fd(j) = (test::independent_potential_energy(p, s.x + h * Vec6::Unit(j)) -
               test::independent_potential_energy(p, s.x - h * Vec6::Unit(j))) /
              (2 * h);
    EXPECT_LT((fd - d.gravity).norm(), 1e-6 * d.gravity.norm());
    EXPECT_NEAR(potential_energy(p, s.x), test::independent_potential_energy(p, s.x), 1e-9 * std::abs(potential_energy(p, s.x)));
  }
}

TEST_P(Dynamics, CoriolisVanishesAtRest) {
  const Platform p = platform();
  DynamicsData d;
  for (const State& s : random_states(p, 200, 24)) {
    ASSERT_EQ(compute_dynamics(p, s.x, Vec6::Zero(), d), DynamicsStatus::ok);
    EXPECT_EQ(d.coriolis.cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST_P(Dynamics, CoriolisMatchesLagrangeEquations) {
  // Cv = Mdot Xd - 1/2 d/dX (Xd^T M Xd), every derivative by central differences of M.
  const Platform p = platform();
  DynamicsData d;
  for (const State& s : random_states(p, 200, 25)) {
    ASSERT_EQ(compute_dynamics(p, s.x, s.xd, d), DynamicsStatus::ok);
    const double h = 1e-6;
    const Mat6 mdot = (mass_at(p, s.x + h * s.xd) - mass_at(p, s.x - h * s.xd)) / (2 * h);
    Vec6 grad;
    for (int j = 0; j < 6; ++j) {
      const Mat6 dm = (mass_at(p, s.x + h * Vec6::Unit(j)) - mass_at(p, s.x - h * Vec6::Unit(j))) / (2 * h);
      grad(j) = 0.5 * s.xd.dot(dm * s.xd);
    }
    const Vec6 lagrange = mdot * s.xd - grad;
    const double scale = (mdot * s.xd).norm() + grad.norm();
    EXPECT_LT((lagrange - d.coriolis).norm(), 1e-6 * scale) << "state " << s.x.transpose() << " / " << s.xd.transpose();
    // Power identity: Xd^T (1/2 Mdot Xd - Cv) = 0 (Mdot - 2C skew-symmetric).
    EXPECT_NEAR(s.xd.dot(0.5 * mdot * s.xd - d.coriolis), 0.0, 1e-6 * scale * s.xd.norm());
  }
}

TEST_P(Dynamics, StaticLegForcesHoldThePlatform) {
  const Platform p = platform();
  DynamicsData d;
  for (const State& s : random_states(p, 200, 26)) {
    ASSERT_EQ(compute_dynamics(p, s.x, Vec6::Zero(), d), DynamicsStatus::ok);
    Vec6 f, acc;
    ASSERT_TRUE(static_leg_forces(d, f));
    ASSERT_EQ(forward_dynamics(p, s.x, Vec6::Zero(), f, d, acc), DynamicsStatus::ok);
    EXPECT_LT(acc.cwiseAbs().maxCoeff(), 1e-10);
  }
}

TEST(StaticForces, EqualAndExtendingAtTheSymmetricHomePose) {
  // The thesis layout is symmetric under 120-degree turns and a mirror, so at
  // home all six legs carry the same, extending, force.
  const Platform p = test::thesis_platform();
  DynamicsData d;
  ASSERT_EQ(compute_dynamics(p, p.home_pose(), Vec6::Zero(), d), DynamicsStatus::ok);
  Vec6 f;
  ASSERT_TRUE(static_leg_forces(d, f));
  EXPECT_GT(f.minCoeff(), 0.0);
  EXPECT_LT(f.maxCoeff() - f.minCoeff(), 1e-9 * f.maxCoeff());
}

TEST_P(Dynamics, ForwardDynamicsInvertsTheEquationOfMotion) {
  const Platform p = platform();
  DynamicsData d;
  std::mt19937_64 rng(27);
  std::uniform_real_distribution<double> u(-2000.0, 2000.0);
  for (const State& s : random_states(p, 200, 28)) {
    Vec6 f, acc;
    for (int i = 0; i < 6; ++i) f(i) = u(rng);
    ASSERT_EQ(forward_dynamics(p, s.x, s.xd, f, d, acc), DynamicsStatus::ok);
    const Vec6 residual = d.mass * acc + d.coriolis + d.gravity - d.kin.jacobian.transpose() * f;
    EXPECT_LT(residual.norm(), 1e-9 * (d.kin.jacobian.transpose() * f).norm() + 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutPayload, Dynamics, ::testing::Values(false, true),
                         [](const auto& param_info) { return param_info.param ? "payload200kg" : "noPayload"; });

TEST(DynamicsStatus, BadStatesAreReportedNotNaN) {
  const Platform p = test::thesis_platform();
  DynamicsData d;
  Vec6 acc;
  Vec6 x = p.home_pose();
  x(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(compute_dynamics(p, x, Vec6::Zero(), d), DynamicsStatus::non_finite);
  x = Vec6::Zero();
  x.head<3>() = p.base_joints().col(0) - p.platform_joints().col(0);  // leg 1 has zero length
  EXPECT_EQ(compute_dynamics(p, x, Vec6::Zero(), d), DynamicsStatus::degenerate_leg);
  Vec6 f = Vec6::Zero();
  f(2) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(forward_dynamics(p, p.home_pose(), Vec6::Zero(), f, d, acc), DynamicsStatus::non_finite);
}

TEST(DynamicsModels, NominalAndTrueModelsAreDistinct) {
  // A controller's nominal model (no payload) and the plant (200 kg) differ.
  const Platform nominal = test::thesis_platform();
  const Platform plant = loaded_platform();
  EXPECT_GT(plant.moving_body().mass - nominal.moving_body().mass, 199.0);
  DynamicsData a, b;
  ASSERT_EQ(compute_dynamics(nominal, nominal.home_pose(), Vec6::Zero(), a), DynamicsStatus::ok);
  ASSERT_EQ(compute_dynamics(plant, plant.home_pose(), Vec6::Zero(), b), DynamicsStatus::ok);
  EXPECT_GT((b.mass - a.mass).norm(), 100.0);
}

}  // namespace
}  // namespace sptune
