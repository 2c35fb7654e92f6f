#include "optim/lmi/affine_matrix.hpp"

#include <stdexcept>
#include <string>

namespace sptune::lmi {

namespace {
void check_same_size(const AffineMatrix& a, const AffineMatrix& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    throw std::invalid_argument("affine matrix: " + std::to_string(a.rows()) + "x" + std::to_string(a.cols()) +
                                " and " + std::to_string(b.rows()) + "x" + std::to_string(b.cols()) +
                                " do not add");
}
}  // namespace

AffineMatrix::AffineMatrix(Eigen::MatrixXd constant) : constant_(std::move(constant)) {}

AffineMatrix AffineMatrix::zero(Eigen::Index rows, Eigen::Index cols) {
  return AffineMatrix(Eigen::MatrixXd::Zero(rows, cols));
}

AffineMatrix AffineMatrix::identity(Eigen::Index n) { return AffineMatrix(Eigen::MatrixXd::Identity(n, n)); }

AffineMatrix AffineMatrix::variable(int index, Eigen::MatrixXd coefficient) {
  AffineMatrix a = zero(coefficient.rows(), coefficient.cols());
  a.terms_.emplace(index, std::move(coefficient));
  return a;
}

Eigen::MatrixXd AffineMatrix::value(const Eigen::VectorXd& x) const {
  Eigen::MatrixXd v = constant_;
  for (const auto& [k, m] : terms_) v += x(k) * m;
  return v;
}

AffineMatrix AffineMatrix::transpose() const {
  AffineMatrix t(constant_.transpose());
  for (const auto& [k, m] : terms_) t.terms_.emplace(k, m.transpose());
  return t;
}

AffineMatrix& AffineMatrix::operator+=(const AffineMatrix& other) {
  check_same_size(*this, other);
  constant_ += other.constant_;
  for (const auto& [k, m] : other.terms_) {
    auto [it, inserted] = terms_.emplace(k, m);
    if (!inserted) it->second += m;
  }
  return *this;
}

AffineMatrix& AffineMatrix::operator-=(const AffineMatrix& other) { return *this += -other; }

AffineMatrix AffineMatrix::blocks(const std::vector<std::vector<AffineMatrix>>& rows) {
  if (rows.empty() || rows.front().empty()) throw std::invalid_argument("affine matrix: no blocks");
  const std::size_t nc = rows.front().size();
  std::vector<Eigen::Index> heights, widths;
  for (const auto& row : rows) {
    if (row.size() != nc) throw std::invalid_argument("affine matrix: block rows differ in length");
    heights.push_back(row.front().rows());
  }
  for (const auto& b : rows.front()) widths.push_back(b.cols());
  Eigen::Index total_r = 0, total_c = 0;
  for (auto h : heights) total_r += h;
  for (auto w : widths) total_c += w;
  AffineMatrix out = zero(total_r, total_c);
  Eigen::Index r0 = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    Eigen::Index c0 = 0;
    for (std::size_t j = 0; j < nc; ++j) {
      const AffineMatrix& b = rows[i][j];
      if (b.rows() != heights[i] || b.cols() != widths[j])
        throw std::invalid_argument("affine matrix: block (" + std::to_string(i) + ", " + std::to_string(j) +
                                    ") has the wrong size");
      out.constant_.block(r0, c0, b.rows(), b.cols()) = b.constant_;
      for (const auto& [k, m] : b.terms_) {
        auto [it, inserted] = out.terms_.emplace(k, Eigen::MatrixXd::Zero(total_r, total_c));
        it->second.block(r0, c0, b.rows(), b.cols()) += m;
      }
      c0 += widths[j];
    }
    r0 += heights[i];
  }
  return out;
}

AffineMatrix operator+(AffineMatrix a, const AffineMatrix& b) { return a += b; }
AffineMatrix operator-(AffineMatrix a, const AffineMatrix& b) { return a -= b; }
AffineMatrix operator-(const AffineMatrix& a) { return -1.0 * a; }

AffineMatrix operator*(const Eigen::MatrixXd& m, const AffineMatrix& a) {
  if (m.cols() != a.rows()) throw std::invalid_argument("affine matrix: product sizes do not match");
  AffineMatrix out(m * a.constant_);
  for (const auto& [k, c] : a.terms_) out.terms_.emplace(k, m * c);
  return out;
}

AffineMatrix operator*(const AffineMatrix& a, const Eigen::MatrixXd& m) {
  if (a.cols() != m.rows()) throw std::invalid_argument("affine matrix: product sizes do not match");
  AffineMatrix out(a.constant_ * m);
  for (const auto& [k, c] : a.terms_) out.terms_.emplace(k, c * m);
  return out;
}

AffineMatrix operator*(double c, const AffineMatrix& a) {
  const Eigen::MatrixXd scale = c * Eigen::MatrixXd::Identity(a.rows(), a.rows());
  return scale * a;
}

AffineMatrix trace(const AffineMatrix& a) {
  if (a.rows() != a.cols()) throw std::invalid_argument("affine matrix: trace of a non-square matrix");
  AffineMatrix t(Eigen::MatrixXd::Constant(1, 1, a.constant().trace()));
  for (const auto& [k, m] : a.terms()) t += AffineMatrix::variable(k, Eigen::MatrixXd::Constant(1, 1, m.trace()));
  return t;
}

}  // namespace sptune::lmi
