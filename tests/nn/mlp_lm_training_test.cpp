// Levenberg-Marquardt training of the multilayer perceptron: the residual
// Jacobian against central differences, its consistency with the batch
// loss's gradient (2/(N m) J^T r), and training that converges on a smooth
// map, further than L-BFGS in as many Jacobians as L-BFGS has gradients,
// the same for any thread count; Ceres (a plugin) loads only into a
// process that trains with it.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "lib/config/input_error.hpp"
#include "lib/model/random_stream.hpp"
#include "lib/nn/fk_training.hpp"
#include "lib/nn/mlp.hpp"
#include "tests/nn/random_matrix.hpp"
#include "lib/nn/mlp_lm_training.hpp"
#include "lib/nn/mlp_training.hpp"
#include "lib/scenario/scenario_file.hpp"

namespace sptune {
namespace {

using test::random_matrix;

TEST(MlpLevenbergMarquardt, ResidualJacobianEqualsCentralDifferences) {
  Mlp net({4, 5, 3, 2});  // two hidden layers: the chain rule through both
  initialise_mlp(net, 3);
  const Eigen::VectorXd p = net.parameters() + 0.1 * random_matrix(int(net.parameter_count()), 1, 9);
  const Eigen::MatrixXd U = random_matrix(4, 7, 1), V = random_matrix(2, 7, 2);
  const Eigen::Index rows = 7 * 2, P = net.parameter_count();
  Eigen::VectorXd r(rows);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J(rows, P);
  mlp_residuals(net, p.data(), U, V, r.data(), J.data());
  const double h = 1e-6;
  Eigen::VectorXd ra(rows), rb(rows);
  for (Eigen::Index i = 0; i < P; ++i) {
    Eigen::VectorXd a = p, b = p;
    a(i) += h;
    b(i) -= h;
    mlp_residuals(net, a.data(), U, V, ra.data(), nullptr);
    mlp_residuals(net, b.data(), U, V, rb.data(), nullptr);
    const Eigen::VectorXd fd = (ra - rb) / (2 * h);
    for (Eigen::Index k = 0; k < rows; ++k) EXPECT_NEAR(J(k, i), fd(k), 1e-8) << "residual " << k << ", parameter " << i;
  }
  // The residuals are the network's outputs minus the targets, sample-major.
  MlpWorkspace ws(net);
  Mlp at_p = net;
  at_p.set_parameters(p);
  Eigen::VectorXd v(2);
  at_p.evaluate_normalised(U.col(3).data(), v.data(), ws);
  EXPECT_NEAR(r(3 * 2 + 1), v(1) - V(1, 3), 1e-14);
  // And the batch loss's gradient is 2/(N m) J^T r.
  MlpBatchLoss loss(net, U, V);
  Eigen::VectorXd g;
  EXPECT_NEAR(loss(p, &g), r.squaredNorm() / rows, 1e-15);
  EXPECT_LT((g - 2.0 / rows * J.transpose() * r).norm(), 1e-12 * g.norm());
}

TEST(MlpLevenbergMarquardt, TrainsFurtherThanLbfgsPerDerivativeAndIsDeterministic) {
  const Eigen::MatrixXd U = random_matrix(3, 600, 7);
  const Eigen::MatrixXd V = U.array().sin().matrix().topRows(2);  // a smooth map to fit
  MlpTrainingOptions o;
  o.max_evaluations = 40;
  o.seed = 11;
  Mlp lm({3, 8, 2}), lm_threads({3, 8, 2}), lbfgs({3, 8, 2});
  const MlpTrainingSummary s = train_mlp_levenberg_marquardt(lm, U, V, o);
  const MlpTrainingSummary q = train_mlp(lbfgs, U, V, o);
  EXPECT_LT(s.final_mse, 1e-3 * s.initial_mse);
  EXPECT_LT(s.final_mse, 0.1 * q.final_mse) << "L-BFGS " << q.final_mse << " in " << q.evaluations << " evaluations";
  EXPECT_LE(s.evaluations, 40);
  // The loss the network ends with is the one reported.
  Eigen::VectorXd r(2 * 600);
  mlp_residuals(lm, lm.parameters().data(), U, V, r.data(), nullptr);
  EXPECT_NEAR(r.squaredNorm() / r.size(), s.final_mse, 1e-12 * s.final_mse);
  o.threads = 2;
  train_mlp_levenberg_marquardt(lm_threads, U, V, o);
  EXPECT_EQ(lm.parameters(), lm_threads.parameters());
}

TEST(MlpLevenbergMarquardt, FkTrainingRecordsTheTrainer) {
  const Platform platform = Platform::from_spec(default_scenario().platform);
  FkTrainingOptions o;
  o.hidden = {6};
  o.samples = 300;
  o.test_samples = 100;
  o.max_evaluations = 15;
  o.trainer = "lm";
  const FkNetwork net = train_fk_network(platform, o);
  ASSERT_TRUE(net.training().has_value());
  EXPECT_EQ(net.training()->trainer, "lm");
  EXPECT_LE(net.training()->evaluations, 15);
  o.trainer = "newton";
  EXPECT_THROW(o.validate(), InputError);
}

}  // namespace
}  // namespace sptune

namespace sptune {
namespace {

bool mapped(const std::string& name) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
    if (line.find(name) != std::string::npos) return true;
  return false;
}

TEST(MlpLevenbergMarquardt, CeresLoadsOnlyIntoAProcessThatTrainsWithIt) {
  // Meaningful in a process of its own (ctest runs each test alone); in a
  // whole-program run an earlier test has loaded the plugin already.
  if (mapped("sptune_ceres_lm.so")) GTEST_SKIP() << "the plugin was loaded by an earlier test of this process";
  EXPECT_FALSE(mapped("libglog")) << "Ceres' logging library is linked into the test program";
  const Eigen::MatrixXd U = random_matrix(2, 50, 3), V = U.array().cos().matrix().topRows(1);
  MlpTrainingOptions o;
  o.max_evaluations = 3;
  Mlp net({2, 4, 1});
  train_mlp_levenberg_marquardt(net, U, V, o);
  EXPECT_TRUE(mapped("sptune_ceres_lm.so"));
  EXPECT_TRUE(mapped("libglog"));
}

}  // namespace
}  // namespace sptune
