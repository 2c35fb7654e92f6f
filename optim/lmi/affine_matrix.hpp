#pragma once
// A matrix that is affine in scalar decision variables, C + sum_k x_k M_k:
// the building block of linear matrix inequalities. Matrix variables (a
// symmetric X, a full L, a diagonal Lambda) are such expressions in their
// entries, and products with constant matrices, sums, transposes and block
// assembly keep them affine — enough to write an LMI as on paper.
#include <map>
#include <vector>

#include <Eigen/Core>

namespace sptune::lmi {

class AffineMatrix {
 public:
  AffineMatrix() = default;
  explicit AffineMatrix(Eigen::MatrixXd constant);
  static AffineMatrix zero(Eigen::Index rows, Eigen::Index cols);
  static AffineMatrix identity(Eigen::Index n);
  // The single variable `index` times `coefficient`.
  static AffineMatrix variable(int index, Eigen::MatrixXd coefficient);

  Eigen::Index rows() const { return constant_.rows(); }
  Eigen::Index cols() const { return constant_.cols(); }
  const Eigen::MatrixXd& constant() const { return constant_; }
  const std::map<int, Eigen::MatrixXd>& terms() const { return terms_; }

  Eigen::MatrixXd value(const Eigen::VectorXd& x) const;
  AffineMatrix transpose() const;

  AffineMatrix& operator+=(const AffineMatrix& other);
  AffineMatrix& operator-=(const AffineMatrix& other);

  // Rows of blocks; heights agree along a row, widths down a column.
  // Throws std::invalid_argument when they do not.
  static AffineMatrix blocks(const std::vector<std::vector<AffineMatrix>>& rows);

 private:
  Eigen::MatrixXd constant_;
  std::map<int, Eigen::MatrixXd> terms_;
  friend AffineMatrix operator*(const Eigen::MatrixXd& m, const AffineMatrix& a);
  friend AffineMatrix operator*(const AffineMatrix& a, const Eigen::MatrixXd& m);
};

AffineMatrix operator+(AffineMatrix a, const AffineMatrix& b);
AffineMatrix operator-(AffineMatrix a, const AffineMatrix& b);
AffineMatrix operator-(const AffineMatrix& a);
AffineMatrix operator*(const Eigen::MatrixXd& m, const AffineMatrix& a);
AffineMatrix operator*(const AffineMatrix& a, const Eigen::MatrixXd& m);
AffineMatrix operator*(double c, const AffineMatrix& a);
// Sum of the diagonal, as a 1x1 expression.
AffineMatrix trace(const AffineMatrix& a);

}  // namespace sptune::lmi
