// LQR through SLICOT's Riccati solver, against closed-form answers.
#include <cmath>

#include <gtest/gtest.h>

#include "optim/lqr.hpp"

namespace sptune {
namespace {

TEST(Lqr, ScalarPlantMatchesClosedForm) {
  // x' = a x + b u: p = r (a + sqrt(a^2 + b^2 q / r)) / b^2, k = b p / r.
  for (double a : {-2.0, 0.0, 1.5}) {
    const double b = 2.0, q = 3.0, r = 0.5;
    const double p = r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b);
    const LqrSolution s = solve_lqr(Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b),
                                    Eigen::MatrixXd::Constant(1, 1, q), Eigen::MatrixXd::Constant(1, 1, r));
    EXPECT_NEAR(s.P(0, 0), p, 1e-12 * (1 + p)) << "a = " << a;
    EXPECT_NEAR(s.K(0, 0), b * p / r, 1e-11) << "a = " << a;
    EXPECT_LT(s.closed_loop_poles(0).real(), 0.0);
  }
}

TEST(Lqr, DoubleIntegratorMatchesClosedForm) {
  // x'' = u with Q = I, R = 1: K = [1, sqrt(3)], P = [[sqrt3, 1], [1, sqrt3]].
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const LqrSolution s = solve_lqr(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1));
  EXPECT_NEAR(s.K(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(s.K(0, 1), std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(s.P(0, 0), std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(s.P(0, 1), 1.0, 1e-12);
  EXPECT_LT(s.residual, 1e-12);
}

TEST(Lqr, ThesisSisoGainToFourDecimals) {
  // Thesis 6.3.5: A = [[-1,1,0],[0,0,1],[0,0,0]], B = e3, Q = I, R = 1.
  Eigen::MatrixXd A(3, 3), B(3, 1);
  A << -1, 1, 0, 0, 0, 1, 0, 0, 0;
  B << 0, 0, 1;
  const LqrSolution s = solve_lqr(A, B, Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Identity(1, 1));
  EXPECT_NEAR(s.K(0, 0), 0.1176, 5e-5);
  EXPECT_NEAR(s.K(0, 1), 1.2966, 5e-5);
  EXPECT_NEAR(s.K(0, 2), 1.8956, 5e-5);
  EXPECT_LT(s.residual, 1e-10);
  for (Eigen::Index i = 0; i < 3; ++i) EXPECT_LT(s.closed_loop_poles(i).real(), 0.0);
}

TEST(Lqr, UnstabilisablePlantIsAnError) {
  // An unstable mode the input cannot reach: no stabilising solution.
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -1;
  B << 0, 1;
  EXPECT_THROW(solve_lqr(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1)),
               std::runtime_error);
}

TEST(Lqr, BadSizesAndIndefiniteRAreErrors) {
  const Eigen::MatrixXd I2 = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_THROW(solve_lqr(I2, Eigen::MatrixXd::Ones(3, 1), I2, Eigen::MatrixXd::Identity(1, 1)),
               std::invalid_argument);
  EXPECT_THROW(solve_lqr(I2, Eigen::MatrixXd::Ones(2, 1), I2, -Eigen::MatrixXd::Identity(1, 1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace sptune
