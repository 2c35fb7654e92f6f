// The LMI layer (AffineMatrix + SDPA) on problems with known answers.
#include <cmath>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "optim/lmi/sdp_solver.hpp"

namespace sptune::lmi {
namespace {

TEST(AffineMatrix, ValueOfExpressionsMatchesDirectComputation) {
  LmiProblem p;
  const AffineMatrix X = p.symmetric(2);
  const AffineMatrix L = p.full(1, 2);
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, -2, -3;
  B << 0, 1;
  const AffineMatrix E = A * X + X * A.transpose() + B * L + L.transpose() * B.transpose();
  Eigen::VectorXd x(5);
  x << 1.0, 0.2, 3.0, -0.5, 0.7;  // X = [[1,.2],[.2,3]], L = [-.5,.7]
  Eigen::MatrixXd Xv(2, 2), Lv(1, 2);
  Xv << 1.0, 0.2, 0.2, 3.0;
  Lv << -0.5, 0.7;
  const Eigen::MatrixXd expect = A * Xv + Xv * A.transpose() + B * Lv + Lv.transpose() * B.transpose();
  EXPECT_LT((E.value(x) - expect).cwiseAbs().maxCoeff(), 1e-14);
  const AffineMatrix big = AffineMatrix::blocks({{X, L.transpose()}, {L, AffineMatrix::identity(1)}});
  EXPECT_EQ(big.rows(), 3);
  EXPECT_DOUBLE_EQ(big.value(x)(2, 1), 0.7);
  EXPECT_DOUBLE_EQ(big.value(x)(2, 2), 1.0);
  EXPECT_THROW(AffineMatrix::blocks({{X, L}}), std::invalid_argument);
}

TEST(Sdp, ScalarBoundsGiveTheirMinimum) {
  // min x s.t. x - 2 >= 0: x* = 2.
  LmiProblem p;
  const AffineMatrix x = p.scalar();
  p.require_psd("x >= 2", x - AffineMatrix(Eigen::MatrixXd::Constant(1, 1, 2.0)));
  p.minimise(x);
  const SdpResult r = solve_sdp(p);
  ASSERT_TRUE(r.solved()) << r.solver_phase;
  EXPECT_NEAR(r.x(0), 2.0, 1e-6) << r.solver_phase;
}

TEST(Sdp, LyapunovInequalityGivesTheLyapunovSolution) {
  // min trace(P) s.t. A'P + PA + I <= 0, P >= 0. For Hurwitz A the optimum is
  // the solution of A'P + PA + I = 0 (any feasible P dominates it), here in
  // closed form for A = [[0,1],[-2,-3]]: P = [[5/4, 1/4], [1/4, 1/4]].
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, -2, -3;
  LmiProblem p;
  const AffineMatrix P = p.symmetric(2);
  p.require_psd("P >= 0", P);
  p.require_psd("-(A'P + PA + I) >= 0", -(A.transpose() * P + P * A + AffineMatrix::identity(2)));
  p.minimise(trace(P));
  const SdpResult r = solve_sdp(p);
  ASSERT_TRUE(r.solved()) << r.solver_phase;
  Eigen::VectorXd x = r.x;
  const Eigen::MatrixXd Pv = P.value(x);
  EXPECT_NEAR(Pv(0, 0), 1.25, 1e-5);
  EXPECT_NEAR(Pv(0, 1), 0.25, 1e-5);
  EXPECT_NEAR(Pv(1, 1), 0.25, 1e-5);
  EXPECT_NEAR(r.objective, 1.5, 1e-5);
  ASSERT_EQ(r.min_eigenvalues.size(), 2u);
  EXPECT_GT(r.min_eigenvalues[0], 0.0);
}

TEST(Sdp, UnstableSystemHasNoLyapunovCertificate) {
  // A with an eigenvalue +1: no P >= I with A'P + PA <= -I exists.
  Eigen::MatrixXd A(2, 2);
  A << 1, 0, 0, -1;
  LmiProblem p;
  const AffineMatrix P = p.symmetric(2);
  p.require_psd("P >= I", P - AffineMatrix::identity(2));
  p.require_psd("-(A'P + PA) - I >= 0", -(A.transpose() * P + P * A) - AffineMatrix::identity(2));
  const SdpResult r = solve_sdp(p);
  EXPECT_FALSE(r.solved());
  EXPECT_EQ(r.status, SdpStatus::infeasible) << r.solver_phase;
}

TEST(Sdp, ContradictoryBoundsAreInfeasible) {
  LmiProblem p;
  const AffineMatrix x = p.scalar();
  p.require_psd("x >= 1", x - AffineMatrix::identity(1));
  p.require_psd("x <= 0", -x);
  p.minimise(x);
  const SdpResult r = solve_sdp(p);
  EXPECT_FALSE(r.solved());
  EXPECT_EQ(r.status, SdpStatus::infeasible) << r.solver_phase;
}

TEST(Sdp, NonSymmetricConstraintIsRejected) {
  LmiProblem p;
  const AffineMatrix L = p.full(2, 2);
  EXPECT_THROW(p.require_psd("L", L), std::invalid_argument);
}

}  // namespace
}  // namespace sptune::lmi
