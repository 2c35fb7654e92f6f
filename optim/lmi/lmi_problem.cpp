#include "optim/lmi/lmi_problem.hpp"

#include <stdexcept>

namespace sptune::lmi {

int LmiProblem::add_variable() { return num_variables_++; }

AffineMatrix LmiProblem::symmetric(int n) {
  AffineMatrix m = AffineMatrix::zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) {
      Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n, n);
      e(i, j) = e(j, i) = 1.0;
      m += AffineMatrix::variable(add_variable(), e);
    }
  return m;
}

AffineMatrix LmiProblem::full(int rows, int cols) {
  AffineMatrix m = AffineMatrix::zero(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      Eigen::MatrixXd e = Eigen::MatrixXd::Zero(rows, cols);
      e(i, j) = 1.0;
      m += AffineMatrix::variable(add_variable(), e);
    }
  return m;
}

AffineMatrix LmiProblem::diagonal(int n) {
  AffineMatrix m = AffineMatrix::zero(n, n);
  for (int i = 0; i < n; ++i) {
    Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n, n);
    e(i, i) = 1.0;
    m += AffineMatrix::variable(add_variable(), e);
  }
  return m;
}

AffineMatrix LmiProblem::scalar() { return full(1, 1); }

void LmiProblem::require_psd(std::string name, const AffineMatrix& F) {
  if (F.rows() != F.cols()) throw std::invalid_argument("lmi '" + name + "': not square");
  auto symmetric_enough = [](const Eigen::MatrixXd& m) {
    return (m - m.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + m.cwiseAbs().maxCoeff());
  };
  bool ok = symmetric_enough(F.constant());
  for (const auto& [k, m] : F.terms()) ok = ok && symmetric_enough(m);
  if (!ok) throw std::invalid_argument("lmi '" + name + "': not symmetric");
  constraints_.push_back({std::move(name), F});
}

void LmiProblem::minimise(const AffineMatrix& objective) {
  if (objective.rows() != 1 || objective.cols() != 1) throw std::invalid_argument("lmi objective: not a scalar");
  objective_ = objective;
}

Eigen::VectorXd LmiProblem::objective() const {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(num_variables_);
  for (const auto& [k, m] : objective_.terms()) c(k) = m(0, 0);
  return c;
}

}  // namespace sptune::lmi
