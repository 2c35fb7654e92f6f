#pragma once
// Solves an LmiProblem with SDPA (GPL-2+, Debian libsdpa-dev) and checks the
// answer independently: the smallest eigenvalue of every constraint at the
// returned point, computed with Eigen. A design is accepted only when the
// solver reports success and every block is verified positive semidefinite.
#include <string>
#include <vector>

#include "optim/lmi/lmi_problem.hpp"

namespace sptune::lmi {

enum class SdpStatus { optimal, feasible, infeasible, unbounded, failed };
const char* to_string(SdpStatus status);

struct SdpSettings {
  double epsilon = 1e-7;        // SDPA's relative duality-gap tolerance (epsilonStar)
  int max_iterations = 200;
  double verify_tolerance = 1e-7;  // min eigenvalue accepted as >= 0, relative to the block's size
};

struct SdpResult {
  SdpStatus status = SdpStatus::failed;
  std::string solver_phase;  // SDPA's own phase string
  Eigen::VectorXd x;
  double objective = 0.0;
  int iterations = 0;
  std::vector<double> min_eigenvalues;  // per constraint, at x
  bool verified = false;                // status optimal/feasible and every block >= -tolerance
  bool solved() const { return verified; }
};

// Thread-safe (calls into SDPA are serialised).
SdpResult solve_sdp(const LmiProblem& problem, const SdpSettings& settings = {});

}  // namespace sptune::lmi
