// The Choi-type LMI design and the decay-rate certificate, checked against
// the inequalities they claim, at sampled admissible uncertainties.
#include <random>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "optim/lqr.hpp"
#include "optim/siso/choi_lmi_design.hpp"
#include "optim/siso/sliding_decay_rate.hpp"

namespace sptune {
namespace {

using siso::ChoiPlant;

double max_eig(const Eigen::MatrixXd& m) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (m + m.transpose())).eigenvalues().maxCoeff();
}

siso::Row3 lqr_gain() {
  const LqrSolution s = solve_lqr(ChoiPlant::A(), ChoiPlant::B(), Eigen::MatrixXd::Identity(3, 3),
                                  Eigen::MatrixXd::Identity(1, 1));
  return s.K.row(0);
}

TEST(ChoiLmi, SolutionIsFeasibleAndVerified) {
  const ChoiLmiDesign d = design_choi_lmi();
  ASSERT_TRUE(d.feasible) << d.sdp.solver_phase;
  ASSERT_EQ(d.sdp.min_eigenvalues.size(), d.block_names.size());
  for (double lam : d.sdp.min_eigenvalues) EXPECT_GE(lam, -1e-7);
  EXPECT_NEAR((d.G * ChoiPlant::B()).value(), 1.0, 1e-12);
}

TEST(ChoiLmi, InfeasibleLmiIsReportedNotTurnedIntoADesign) {
  // A margin of 2 asks for Q^-1 - 2I >= 0 in the Schur block with Q = I:
  // impossible, whatever X, L, Lambda.
  ChoiLmiOptions o;
  o.margin = 2.0;
  const ChoiLmiDesign d = design_choi_lmi(o);
  EXPECT_FALSE(d.feasible);
  EXPECT_EQ(d.sdp.status, lmi::SdpStatus::infeasible) << d.sdp.solver_phase;
  EXPECT_EQ(d.K, siso::Row3::Zero());
  EXPECT_EQ(d.G, siso::Row3::Zero());
}

TEST(ChoiLmi, GuaranteedCostInequalityHoldsForSampledUncertainty) {
  const ChoiLmiDesign d = design_choi_lmi();
  ASSERT_TRUE(d.feasible);
  const siso::Mat3 P = d.X.inverse();
  const siso::Row3 Ku = -d.K;  // u = Ku x
  const Eigen::MatrixXd EK = ChoiPlant::E_A() + ChoiPlant::E_B() * Ku;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> f(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    siso::Mat3 F = siso::Mat3::Zero();
    for (int i = 0; i < 3; ++i) F(i, i) = trial < 8 ? ((trial >> i) & 1 ? 1.0 : -1.0) : f(rng);  // vertices first
    const Eigen::MatrixXd Acl = ChoiPlant::A() + ChoiPlant::B() * Ku + ChoiPlant::D() * F * EK;
    const Eigen::MatrixXd lhs = Acl.transpose() * P + P * Acl + siso::Mat3::Identity() + Ku.transpose() * Ku;
    EXPECT_LT(max_eig(lhs), 0.0) << "trial " << trial;
  }
}

TEST(DecayRate, LqrCertificateIsBelowTheNominalRateAndTight) {
  const siso::Row3 K = lqr_gain();
  const DecayCertificate c = certified_decay_rate(K, std::nullopt);
  ASSERT_TRUE(c.certified);
  EXPECT_GT(c.alpha, 0.0);
  EXPECT_LT(c.alpha, c.nominal_bound);
  EXPECT_TRUE(decay_rate_certified(K, std::nullopt, c.alpha - 1e-3));
  EXPECT_FALSE(decay_rate_certified(K, std::nullopt, c.alpha + 1e-2));
}

TEST(DecayRate, NominalRateIsCertifiedWithoutUncertaintyDirections) {
  // A surface whose projection annihilates D's range cannot exist here, but
  // the bound itself is exact for the nominal part: just above it nothing
  // can be certified, whatever the surface.
  const siso::Row3 K = lqr_gain();
  const DecayCertificate c = certified_decay_rate(K, siso::Row3(0, 0, 1));
  EXPECT_FALSE(decay_rate_certified(K, siso::Row3(0, 0, 1), c.nominal_bound + 1e-3));
}

TEST(DecayRate, UnstableGainIsNotCertified) {
  const DecayCertificate c = certified_decay_rate(siso::Row3(0, 0, -1), std::nullopt, 0.0);
  EXPECT_FALSE(c.certified);
}

}  // namespace
}  // namespace sptune
