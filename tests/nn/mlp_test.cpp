// The multilayer perceptron and its batch loss: back-propagation against
// finite differences, the batch loss against one-sample evaluation, and the
// same loss for any thread count.
#include <gtest/gtest.h>

#include "lib/model/random_stream.hpp"
#include "lib/nn/mlp.hpp"
#include "tests/nn/random_matrix.hpp"
#include "lib/nn/mlp_training.hpp"

namespace sptune {
namespace {

using test::random_matrix;

TEST(Mlp, BackPropagatedGradientEqualsCentralDifferences) {
  Mlp net({6, 5, 4, 6});  // two hidden layers: the chain rule through both
  initialise_mlp(net, 3);
  // Non-zero biases too, so their gradient is not tested at a special point.
  Eigen::VectorXd p = net.parameters() + 0.1 * random_matrix(int(net.parameter_count()), 1, 9);
  MlpBatchLoss loss(net, random_matrix(6, 40, 1), random_matrix(6, 40, 2));
  Eigen::VectorXd g;
  loss(p, &g);
  ASSERT_EQ(g.size(), p.size());
  Eigen::VectorXd fd(p.size());
  const double h = 1e-5;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    Eigen::VectorXd a = p, b = p;
    a(i) += h;
    b(i) -= h;
    fd(i) = (loss(a, nullptr) - loss(b, nullptr)) / (2 * h);
  }
  EXPECT_LT((g - fd).norm() / g.norm(), 1e-6);
  for (Eigen::Index i = 0; i < p.size(); ++i) EXPECT_NEAR(g(i), fd(i), 1e-6 * g.norm() + 1e-12) << "parameter " << i;
}

TEST(Mlp, BatchLossIsTheMeanSquaredErrorOfSingleEvaluations) {
  Mlp net({6, 7, 6});
  initialise_mlp(net, 5);
  const Eigen::MatrixXd U = random_matrix(6, 30, 3), V = random_matrix(6, 30, 4);
  MlpBatchLoss loss(net, U, V);
  MlpWorkspace ws(net);
  double sum = 0.0;
  for (int k = 0; k < 30; ++k) {
    Eigen::VectorXd v(6);
    net.evaluate_normalised(U.col(k).data(), v.data(), ws);
    sum += (v - V.col(k)).squaredNorm();
  }
  EXPECT_NEAR(loss(net.parameters(), nullptr), sum / (6 * 30), 1e-14);
}

TEST(Mlp, NormalisationAndLinearPathWrapTheNetwork) {
  Mlp net({2, 3, 2});
  initialise_mlp(net, 1);
  Eigen::Vector2d in_off(1.0, -2.0), in_scale(2.0, 0.5), out_off(3.0, 4.0), out_scale(10.0, 0.1);
  net.set_normalisation(in_off, in_scale, out_off, out_scale);
  Eigen::Matrix2d linear;
  linear << 1.0, 2.0, -3.0, 0.5;
  net.set_output_linear(linear);
  MlpWorkspace ws(net);
  const Eigen::Vector2d x(2.0, -1.0), u = (x - in_off).cwiseQuotient(in_scale);
  Eigen::Vector2d v, y;
  net.evaluate_normalised(u.data(), v.data(), ws);
  net.evaluate(x.data(), y.data(), ws);
  const Eigen::Vector2d expected = out_off + linear * u + out_scale.cwiseProduct(v);
  EXPECT_NEAR((y - expected).norm(), 0.0, 1e-14);
  EXPECT_THROW(net.set_normalisation(in_off, Eigen::Vector2d(1.0, 0.0), out_off, out_scale), std::invalid_argument);
}

TEST(Mlp, LossAndGradientAreTheSameForAnyThreadCount) {
  Mlp net({6, 8, 6});
  initialise_mlp(net, 2);
  const Eigen::MatrixXd U = random_matrix(6, 1700, 5), V = random_matrix(6, 1700, 6);  // four chunks
  MlpBatchLoss one(net, U, V, 1), two(net, U, V, 2);
  Eigen::VectorXd g1, g2;
  EXPECT_EQ(one(net.parameters(), &g1), two(net.parameters(), &g2));
  EXPECT_EQ(g1, g2);
}

TEST(Mlp, ALargeNetworksLossIsTheSameForAnyThreadCount) {
  // 6-25-35-6 on 1200 samples: products large enough that a threaded Eigen
  // product would split its sums differently by thread count.
  Mlp net({6, 25, 35, 6});
  initialise_mlp(net, 4);
  const Eigen::MatrixXd U = random_matrix(6, 1200, 8), V = random_matrix(6, 1200, 9);
  MlpBatchLoss one(net, U, V, 1), two(net, U, V, 2);
  Eigen::VectorXd g1, g2;
  EXPECT_EQ(one(net.parameters(), &g1), two(net.parameters(), &g2));
  EXPECT_EQ(g1, g2);
}

TEST(Mlp, TrainingReducesTheLossAndIsDeterministic) {
  Mlp a({6, 6, 6}), b({6, 6, 6});
  const Eigen::MatrixXd U = random_matrix(6, 200, 7);
  const Eigen::MatrixXd V = U.array().sin().matrix();  // a smooth map to fit
  MlpTrainingOptions o;
  o.max_evaluations = 150;
  o.seed = 11;
  const MlpTrainingSummary sa = train_mlp(a, U, V, o);
  o.threads = 2;
  train_mlp(b, U, V, o);
  EXPECT_LT(sa.final_mse, 0.1 * sa.initial_mse);
  EXPECT_EQ(a.parameters(), b.parameters());
  EXPECT_LE(sa.evaluations, 150);
  o.seed = 12;
  train_mlp(b, U, V, o);
  EXPECT_NE(a.parameters(), b.parameters());
}

}  // namespace
}  // namespace sptune
