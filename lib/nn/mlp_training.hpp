#pragma once
// Offline, full-batch training of an Mlp on normalised data: the mean
// squared error over all samples and outputs, its gradient by
// back-propagation, minimised by NLopt's L-BFGS (the optimiser is a library's,
// not ours). The loss is summed over fixed chunks of samples in a fixed
// order, so the result is the same for any thread count.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lib/nn/mlp.hpp"

namespace sptune {

// Samples per chunk of a batch loss or a Levenberg-Marquardt residual block:
// fixed, so that no sum depends on the thread count.
inline constexpr Eigen::Index kMlpChunkSamples = 500;

// MSE and gradient of a network on a data set (columns are samples).
class MlpBatchLoss {
 public:
  // U: inputs x N, V: outputs x N, both normalised (the network's inner units).
  MlpBatchLoss(const Mlp& shape, Eigen::MatrixXd U, Eigen::MatrixXd V, int threads = 1);

  Eigen::Index sample_count() const { return u_.cols(); }
  // Loss at `parameters`; fills `gradient` (same size) unless null.
  double operator()(const Eigen::VectorXd& parameters, Eigen::VectorXd* gradient);

 private:
  // One fixed slice of the samples with its own activations and gradient.
  struct Chunk {
    Eigen::Index first = 0, count = 0;
    std::vector<Eigen::MatrixXd> a;      // a[l]: layer l's activations (a[0] unused: the inputs)
    std::vector<Eigen::MatrixXd> delta;  // back-propagated sensitivities per weight layer
    Eigen::VectorXd gradient;
    double loss = 0.0;
  };
  double chunk_loss(Chunk& c, const double* p, bool with_gradient) const;

  Mlp shape_;
  Eigen::MatrixXd u_, v_;
  std::vector<Chunk> chunks_;
  int threads_;
};

struct MlpTrainingOptions {
  int max_evaluations = 4000;  // loss + gradient evaluations, over all L-BFGS restarts
  int memory = 20;             // L-BFGS correction pairs (NLopt's vector storage)
  std::uint64_t seed = 1;      // initial weights
  int threads = 1;
  // Called every `progress_every` evaluations with (evaluations, best MSE).
  std::function<void(int, double)> progress;
  int progress_every = 200;
};

struct MlpTrainingSummary {
  int evaluations = 0;
  int restarts = 0;            // L-BFGS restarts after a round-off stop
  double initial_mse = 0.0;    // normalised units
  double final_mse = 0.0;
  std::string stop_reason;     // NLopt's last result
};

// Xavier-uniform weights from `seed`, zero biases.
void initialise_mlp(Mlp& net, std::uint64_t seed);

// Initialises `net` from options.seed and trains it on (U, V); `net` ends
// with the best parameters seen.
MlpTrainingSummary train_mlp(Mlp& net, const Eigen::MatrixXd& U, const Eigen::MatrixXd& V,
                             const MlpTrainingOptions& options);

}  // namespace sptune
