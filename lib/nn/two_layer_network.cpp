#include "lib/nn/two_layer_network.hpp"

#include <cassert>

namespace sptune {

TwoLayerNetwork::TwoLayerNetwork(int inputs, int hidden)
    : w_h_(Eigen::MatrixXd::Zero(hidden, inputs)), b_h_(Eigen::VectorXd::Zero(hidden)),
      w_o_(Eigen::VectorXd::Zero(hidden)), x_(Eigen::VectorXd::Zero(inputs)), h_(Eigen::VectorXd::Zero(hidden)),
      delta_(Eigen::VectorXd::Zero(hidden)) {
  assert(inputs > 0 && hidden > 0);
}

void TwoLayerNetwork::initialise(RandomStream& rng, double scale) {
  for (Eigen::Index c = 0; c < w_h_.cols(); ++c)
    for (Eigen::Index r = 0; r < w_h_.rows(); ++r) w_h_(r, c) = scale * (2.0 * rng.uniform() - 1.0);
  for (Eigen::Index r = 0; r < b_h_.size(); ++r) b_h_(r) = scale * (2.0 * rng.uniform() - 1.0);
  w_o_.setZero();
  b_o_ = 0.0;
  x_.setZero();
  h_.setZero();
}

double TwoLayerNetwork::forward(const double* x) {
  x_ = Eigen::Map<const Eigen::VectorXd>(x, x_.size());
  h_.noalias() = w_h_ * x_;
  h_ = (h_ + b_h_).array().tanh().matrix();
  return w_o_.dot(h_) + b_o_;
}

void TwoLayerNetwork::descend(double rate, double dj_dy) {
  const double r = rate * dj_dy;
  // Hidden-layer sensitivities with the output weights of the forward pass.
  delta_ = w_o_.cwiseProduct((1.0 - h_.array().square()).matrix());
  delta_ *= r;
  w_o_ -= r * h_;
  b_o_ -= r;
  w_h_.noalias() -= delta_ * x_.transpose();
  b_h_ -= delta_;
}

Eigen::VectorXd TwoLayerNetwork::weights() const {
  Eigen::VectorXd w(weight_count());
  const Eigen::Index nh = w_h_.size(), n = hidden();
  w.head(nh) = Eigen::Map<const Eigen::VectorXd>(w_h_.data(), nh);
  w.segment(nh, n) = b_h_;
  w.segment(nh + n, n) = w_o_;
  w(nh + 2 * n) = b_o_;
  return w;
}

void TwoLayerNetwork::set_weights(const Eigen::VectorXd& w) {
  assert(w.size() == weight_count());
  const Eigen::Index nh = w_h_.size(), n = hidden();
  Eigen::Map<Eigen::VectorXd>(w_h_.data(), nh) = w.head(nh);
  b_h_ = w.segment(nh, n);
  w_o_ = w.segment(nh + n, n);
  b_o_ = w(nh + 2 * n);
}

}  // namespace sptune
