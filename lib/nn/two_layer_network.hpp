#pragma once
// The two-layer feed-forward network of the neuro-fuzzy SMC (thesis (7.19)-
// (7.20)), trained online by steepest descent ((7.23)-(7.25)):
//   y = w_o . tanh(W_h x + b_h) + b_o      (tanh hidden layer, linear output)
// The thesis names neither activation: tanh keeps the hidden layer bounded,
// a linear output lets y reach any equivalent control.
//
// Sizes are fixed at construction, where all storage is allocated; forward()
// and descend() allocate nothing, so one network per simulation can run in
// the sample loop.
#include <Eigen/Core>

#include "lib/model/random_stream.hpp"

namespace sptune {

class TwoLayerNetwork {
 public:
  TwoLayerNetwork(int inputs, int hidden);

  int inputs() const { return static_cast<int>(w_h_.cols()); }
  int hidden() const { return static_cast<int>(w_h_.rows()); }
  int weight_count() const { return hidden() * (inputs() + 2) + 1; }

  // Hidden weights and biases uniform in (-scale, scale) from `rng`; the
  // output layer zero, so the untrained network outputs exactly 0.
  void initialise(RandomStream& rng, double scale);

  // y for input x (inputs() values); remembers x and the hidden layer for
  // the next descend().
  double forward(const double* x);

  // One steepest-descent step on J at the last forward():
  //   W <- W - rate * dJ/dy * dy/dW   for every weight,
  // with dy/dW by back-propagation through the *old* output weights:
  //   dy/dw_o = h,  dy/db_o = 1,  dy/dW_h(j,i) = w_o(j) (1 - h_j^2) x_i,  dy/db_h(j) = w_o(j) (1 - h_j^2).
  void descend(double rate, double dj_dy);

  // All weights as one vector: W_h (column-major), b_h, w_o, b_o (tests).
  Eigen::VectorXd weights() const;
  void set_weights(const Eigen::VectorXd& w);

 private:
  Eigen::MatrixXd w_h_;
  Eigen::VectorXd b_h_, w_o_;
  double b_o_ = 0.0;
  Eigen::VectorXd x_, h_, delta_;  // the last forward()'s input and hidden layer; scratch
};

}  // namespace sptune
