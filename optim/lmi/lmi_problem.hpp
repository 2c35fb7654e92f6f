#pragma once
// An LMI problem written as on paper: declare matrix variables, state
// constraints F(x) >= 0 (positive semidefinite) with AffineMatrix
// expressions, and a linear objective to minimise. Strict inequalities are
// stated with an explicit margin (F - eps I >= 0) so that what the solver
// returns can be checked. Solved by solve_sdp (sdp_solver.hpp).
#include <string>
#include <vector>

#include "optim/lmi/affine_matrix.hpp"

namespace sptune::lmi {

struct LmiConstraint {
  std::string name;
  AffineMatrix F;  // required F(x) >= 0, symmetric
};

class LmiProblem {
 public:
  // Matrix variables; their entries become scalar decision variables.
  AffineMatrix symmetric(int n);
  AffineMatrix full(int rows, int cols);
  AffineMatrix diagonal(int n);
  AffineMatrix scalar();

  // Throws std::invalid_argument when F is not square or not symmetric.
  void require_psd(std::string name, const AffineMatrix& F);
  // Minimise the 1x1 affine expression (its constant is dropped). Without it
  // the problem is a feasibility problem.
  void minimise(const AffineMatrix& objective);

  int num_variables() const { return num_variables_; }
  const std::vector<LmiConstraint>& constraints() const { return constraints_; }
  // c of min c'x, one entry per variable (variables declared after
  // minimise() get 0).
  Eigen::VectorXd objective() const;

 private:
  int add_variable();
  int num_variables_ = 0;
  std::vector<LmiConstraint> constraints_;
  AffineMatrix objective_ = AffineMatrix::zero(1, 1);
};

}  // namespace sptune::lmi
