#include "optim/lmi/sdp_solver.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <mutex>

#include <fcntl.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <sdpa_call.h>

namespace sptune::lmi {

const char* to_string(SdpStatus status) {
  switch (status) {
    case SdpStatus::optimal: return "optimal";
    case SdpStatus::feasible: return "feasible";
    case SdpStatus::infeasible: return "infeasible";
    case SdpStatus::unbounded: return "unbounded";
    case SdpStatus::failed: return "failed";
  }
  return "failed";
}

namespace {

// SDPA keeps global state in its BLAS/MUMPS back ends; one solve at a time.
std::mutex& sdpa_mutex() {
  static std::mutex m;
  return m;
}

// SDPA solves  min c'x  s.t.  sum_k F_k x_k - F_0 >= 0  (its primal "P" in
// the x-form), which is our  C + sum_k x_k M_k >= 0  with F_0 = -C. Its phase
// string speaks of that primal ("pINF_dFEAS": no feasible x; "dUNBD": the
// dual is unbounded, so no feasible x either); the enum behind it uses the
// opposite naming internally, so the string is what is mapped.
SdpStatus status_of(const std::string& phase) {
  if (phase == "pdOPT") return SdpStatus::optimal;
  if (phase == "pFEAS" || phase == "pdFEAS") return SdpStatus::feasible;
  if (phase == "pINF_dFEAS" || phase == "dUNBD" || phase == "pdINF") return SdpStatus::infeasible;
  if (phase == "pUNBD" || phase == "pFEAS_dINF") return SdpStatus::unbounded;
  return SdpStatus::failed;
}

// SDPA prints its diagnostics ("pdINF criteria :: line ...") straight to
// standard output whatever its display setting; they are silenced while it
// runs (callers hold the SDPA lock, and the loop prints nothing meanwhile).
class SilencedStdout {
 public:
  SilencedStdout() {
    std::cout.flush();
    std::fflush(stdout);
    saved_ = ::dup(STDOUT_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) ::dup2(null, STDOUT_FILENO);
    if (null >= 0) ::close(null);
  }
  ~SilencedStdout() {
    std::cout.flush();
    std::fflush(stdout);
    if (saved_ >= 0) {
      ::dup2(saved_, STDOUT_FILENO);
      ::close(saved_);
    }
  }
  SilencedStdout(const SilencedStdout&) = delete;
  SilencedStdout& operator=(const SilencedStdout&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace

SdpResult solve_sdp(const LmiProblem& problem, const SdpSettings& settings) {
  const int m = problem.num_variables();
  const auto& cons = problem.constraints();
  SdpResult out;
  out.x = Eigen::VectorXd::Zero(m);
  if (m == 0 || cons.empty()) {
    out.solver_phase = "empty problem";
    return out;
  }
  {
    std::lock_guard lock(sdpa_mutex());
    const SilencedStdout quiet;
    SDPA sdpa;
    sdpa.setParameterType(SDPA::PARAMETER_DEFAULT);
    sdpa.setParameterEpsilonStar(settings.epsilon);
    sdpa.setParameterEpsilonDash(settings.epsilon);
    sdpa.setParameterMaxIteration(settings.max_iterations);
    sdpa.setDisplay(nullptr);
    sdpa.setNumThreads(1);
    sdpa.inputConstraintNumber(m);
    sdpa.inputBlockNumber(static_cast<int>(cons.size()));
    for (std::size_t l = 0; l < cons.size(); ++l) {
      sdpa.inputBlockSize(static_cast<int>(l + 1), static_cast<int>(cons[l].F.rows()));
      sdpa.inputBlockType(static_cast<int>(l + 1), SDPA::SDP);
    }
    sdpa.initializeUpperTriangleSpace();
    const Eigen::VectorXd c = problem.objective();
    for (int k = 0; k < m; ++k) sdpa.inputCVec(k + 1, c(k));
    for (std::size_t l = 0; l < cons.size(); ++l) {
      const int block = static_cast<int>(l + 1);
      auto put = [&](int k, const Eigen::MatrixXd& M, double sign) {
        for (Eigen::Index i = 0; i < M.rows(); ++i)
          for (Eigen::Index j = i; j < M.cols(); ++j)
            if (M(i, j) != 0.0)
              sdpa.inputElement(k, block, static_cast<int>(i + 1), static_cast<int>(j + 1), sign * M(i, j));
      };
      put(0, cons[l].F.constant(), -1.0);
      for (const auto& [k, M] : cons[l].F.terms()) put(k + 1, M, 1.0);
    }
    sdpa.initializeUpperTriangle();
    sdpa.initializeSolve();
    sdpa.solve();
    char phase[64] = {0};
    sdpa.getPhaseString(phase);
    out.solver_phase = phase;
    while (!out.solver_phase.empty() && out.solver_phase.back() == ' ') out.solver_phase.pop_back();
    out.status = status_of(out.solver_phase);
    out.iterations = sdpa.getIteration();
    out.objective = sdpa.getPrimalObj();
    const double* xv = sdpa.getResultXVec();
    for (int k = 0; k < m; ++k) out.x(k) = xv[k];
    sdpa.terminate();
  }
  bool all_psd = out.x.allFinite();
  for (const auto& con : cons) {
    const Eigen::MatrixXd F = con.F.value(out.x);
    const double lam = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (F + F.transpose()),
                                                                       Eigen::EigenvaluesOnly)
                           .eigenvalues()(0);
    out.min_eigenvalues.push_back(lam);
    const double scale = 1.0 + F.cwiseAbs().maxCoeff();
    if (!(lam >= -settings.verify_tolerance * scale)) all_psd = false;
  }
  out.verified = (out.status == SdpStatus::optimal || out.status == SdpStatus::feasible) && all_psd;
  return out;
}

}  // namespace sptune::lmi
