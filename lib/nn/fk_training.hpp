#pragma once
// Offline training of a forward-kinematics network (thesis section 3.5.2):
// random poses in a box, their leg lengths by inverse kinematics (3.3), an
// Mlp fitted from legs to poses by L-BFGS (lib/nn/mlp_training.hpp) or
// Levenberg-Marquardt (lib/nn/mlp_lm_training.hpp), and its
// errors on a held-out set drawn separately inside the workspace itself.
// Deterministic for a seed, for any thread count.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lib/model/platform.hpp"
#include "lib/nn/fk_network.hpp"

namespace sptune {

// Poses (columns) and their leg lengths.
struct FkDataSet {
  Eigen::Matrix<double, 6, Eigen::Dynamic> poses;
  Eigen::Matrix<double, 6, Eigen::Dynamic> legs;
};

// `n` poses in [lower, upper]: "uniform" (independent draws) or
// "latin_hypercube" (each coordinate's range cut into n strata, one sample
// per stratum, strata paired at random).
FkDataSet sample_fk_data(const Platform& platform, const Vec6& lower, const Vec6& upper, int n,
                         const std::string& sampling, std::uint64_t seed);

struct FkTrainingOptions {
  std::vector<int> hidden{25, 35};
  int samples = 6000;       // the thesis' training set size
  int test_samples = 2000;
  std::string sampling = "latin_hypercube";
  double widen = 0.05;      // of the workspace span per side: the edges are not extrapolation
  // About a minute for 6-25-35-6 on two cores. L-BFGS with a long memory:
  // 300 correction pairs reach about half the error of 20 for the same
  // evaluations here (docs/neural_fk.md).
  int max_evaluations = 10000;
  int memory = 300;
  // lbfgs, or lm: Levenberg-Marquardt (Ceres, dense normal equations), for
  // at most max_evaluations iterations, each one Jacobian of every residual.
  std::string trainer = "lbfgs";
  std::uint64_t seed = 1;
  int threads = 1;
  std::function<void(int, double)> progress;  // (evaluations, best training MSE)

  void validate() const;  // throws InputError naming the bad option
};

struct FkErrors {
  double mse = 0.0;                 // normalised outputs (as training sees them)
  double physical_mse = 0.0;        // m² and rad², mean over samples and the six coordinates
  double max_position_error = 0.0;  // m, max over samples and x, y, z
  double max_angle_error = 0.0;     // rad
  double rms_position_error = 0.0;  // m, over samples and x, y, z
  double rms_angle_error = 0.0;     // rad
};

FkErrors fk_network_errors(const FkNetwork& net, const FkDataSet& data);

// Trains on the platform's workspace (Table 3.2). The record in the result
// holds the test errors and the wall time.
FkNetwork train_fk_network(const Platform& platform, const FkTrainingOptions& options);

}  // namespace sptune
