#include "optim/lqr.hpp"

#include <stdexcept>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

extern "C" {
// SLICOT SB02MD (Fortran 77); character lengths are the trailing hidden arguments.
void sb02md_(const char* dico, const char* hinv, const char* uplo, const char* scal, const char* sort, const int* n,
             double* a, const int* lda, double* g, const int* ldg, double* q, const int* ldq, double* rcond,
             double* wr, double* wi, double* s, const int* lds, double* u, const int* ldu, int* iwork, double* dwork,
             const int* ldwork, int* bwork, int* info, std::size_t, std::size_t, std::size_t, std::size_t,
             std::size_t);
}

namespace sptune {

namespace {
std::string sb02md_reason(int info) {
  switch (info) {
    case 1: return "the Hamiltonian matrix is singular";
    case 2: return "the Hamiltonian matrix could not be reduced to Schur form";
    case 3: return "the Schur form could not be reordered";
    case 4: return "the Hamiltonian has fewer than n stable eigenvalues (not stabilisable or detectable)";
    case 5: return "the Schur basis is singular: no stabilising solution";
    default: return "SB02MD failed with INFO = " + std::to_string(info);
  }
}
}  // namespace

LqrSolution solve_lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                      const Eigen::MatrixXd& R) {
  const int n = static_cast<int>(A.rows());
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != B.cols() ||
      R.cols() != B.cols() || n == 0)
    throw std::invalid_argument("lqr: A (n x n), B (n x m), Q (n x n), R (m x m) do not fit together");
  Eigen::LLT<Eigen::MatrixXd> rllt(R);
  if (rllt.info() != Eigen::Success) throw std::invalid_argument("lqr: R is not positive definite");
  const Eigen::MatrixXd Rinv_Bt = rllt.solve(B.transpose());

  Eigen::MatrixXd a = A, g = B * Rinv_Bt, x = 0.5 * (Q + Q.transpose());
  const int n2 = 2 * n, ldwork = std::max(2, 6 * n) * 4;
  std::vector<double> wr(n2), wi(n2), s(n2 * n2), u(n2 * n2), dwork(ldwork);
  std::vector<int> iwork(n2), bwork(n2);
  double rcond = 0.0;
  int info = 0;
  sb02md_("C", "D", "U", "N", "S", &n, a.data(), &n, g.data(), &n, x.data(), &n, &rcond, wr.data(), wi.data(),
          s.data(), &n2, u.data(), &n2, iwork.data(), dwork.data(), &ldwork, bwork.data(), &info, 1, 1, 1, 1, 1);
  if (info != 0) throw std::runtime_error("lqr: " + sb02md_reason(info));

  LqrSolution out;
  out.P = 0.5 * (x + x.transpose());
  out.K = rllt.solve(B.transpose() * out.P);
  out.rcond = rcond;
  out.closed_loop_poles = (A - B * out.K).eigenvalues();
  out.residual = (A.transpose() * out.P + out.P * A - out.P * B * Rinv_Bt * out.P + Q).cwiseAbs().maxCoeff();
  return out;
}

}  // namespace sptune
