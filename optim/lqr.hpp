#pragma once
// Continuous-time LQR: minimise int x'Qx + u'Ru dt for x' = A x + B u with
// u = -K x. The algebraic Riccati equation A'P + PA - P B R^-1 B' P + Q = 0
// is solved by SLICOT's SB02MD (Laub's Schur method), K = R^-1 B' P.
#include <string>

#include <Eigen/Core>

namespace sptune {

struct LqrSolution {
  Eigen::MatrixXd K;                       // m x n, u = -K x
  Eigen::MatrixXd P;                       // n x n stabilising solution
  Eigen::VectorXcd closed_loop_poles;      // eig(A - B K)
  double rcond = 0.0;                      // SB02MD's condition estimate of the Schur basis
  double residual = 0.0;                   // max |A'P + PA - PBR^-1B'P + Q|
};

// Throws std::invalid_argument on mismatched sizes or R not positive definite,
// std::runtime_error with SLICOT's reason when no stabilising solution exists.
LqrSolution solve_lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                      const Eigen::MatrixXd& R);

}  // namespace sptune
