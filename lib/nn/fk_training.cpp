#include "lib/nn/fk_training.hpp"

#include <chrono>
#include <cmath>
#include <numeric>

#include "lib/config/input_error.hpp"
#include "lib/model/leg_kinematics.hpp"
#include "lib/model/pose_error_stats.hpp"
#include "lib/model/random_stream.hpp"
#include "lib/nn/mlp_lm_training.hpp"
#include "lib/nn/mlp_training.hpp"

namespace sptune {

FkDataSet sample_fk_data(const Platform& platform, const Vec6& lower, const Vec6& upper, int n,
                         const std::string& sampling, std::uint64_t seed) {
  if (n < 1) throw InputError("", "the number of samples must be positive");
  if (sampling != "uniform" && sampling != "latin_hypercube")
    throw InputError("", "sampling must be uniform or latin_hypercube, not \"" + sampling + "\"");
  RandomStream rng(seed);
  FkDataSet d;
  d.poses.resize(6, n);
  d.legs.resize(6, n);
  if (sampling == "uniform") {
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < 6; ++i) d.poses(i, k) = lower(i) + (upper(i) - lower(i)) * rng.uniform();
  } else {
    std::vector<int> order(n);
    for (int i = 0; i < 6; ++i) {
      std::iota(order.begin(), order.end(), 0);
      for (int k = n - 1; k > 0; --k) {  // Fisher-Yates with our own stream: the same on every platform
        const int j = static_cast<int>(rng.next_u64() % static_cast<std::uint64_t>(k + 1));
        std::swap(order[k], order[j]);
      }
      for (int k = 0; k < n; ++k)
        d.poses(i, k) = lower(i) + (upper(i) - lower(i)) * ((order[k] + rng.uniform()) / n);
    }
  }
  for (int k = 0; k < n; ++k) d.legs.col(k) = leg_lengths(platform, d.poses.col(k));
  return d;
}

void FkTrainingOptions::validate() const {
  if (hidden.empty()) throw InputError("--layers", "give at least one hidden layer, e.g. 25,35");
  for (int h : hidden)
    if (h < 1 || h > 1024) throw InputError("--layers", "every hidden layer needs 1 to 1024 neurons");
  if (samples < 10 || samples > 10'000'000) throw InputError("--samples", "must be in [10, 10000000]");
  if (test_samples < 1 || test_samples > 10'000'000) throw InputError("--test-samples", "must be in [1, 10000000]");
  if (sampling != "uniform" && sampling != "latin_hypercube")
    throw InputError("--sampling", "must be uniform or latin_hypercube");
  if (!(widen >= 0.0 && widen <= 1.0)) throw InputError("--widen", "must be in [0, 1]");
  if (max_evaluations < 1) throw InputError("--evaluations", "must be positive");
  if (trainer != "lbfgs" && trainer != "lm") throw InputError("--trainer", "must be lbfgs or lm");
  if (memory < 1 || memory > 1000) throw InputError("--memory", "must be in [1, 1000]");
  if (seed > 2147483647ULL) throw InputError("--seed", "must be in [0, 2147483647] (it is saved with the network)");
}

FkErrors fk_network_errors(const FkNetwork& net, const FkDataSet& data) {
  FkErrors e;
  MlpWorkspace ws(net.mlp());
  const Vec6& scale = net.mlp().output_scale();
  PoseErrorStats stats;
  double sq_norm = 0.0;
  const auto n = data.poses.cols();
  for (Eigen::Index k = 0; k < n; ++k) {
    const Vec6 err = net.estimate(data.legs.col(k), ws) - data.poses.col(k);
    sq_norm += err.cwiseQuotient(scale).squaredNorm();
    stats.add(err);
  }
  e.mse = sq_norm / (6.0 * n);
  e.physical_mse = stats.mse();
  e.max_position_error = stats.max_position;
  e.max_angle_error = stats.max_angle;
  e.rms_position_error = stats.rms_position();
  e.rms_angle_error = stats.rms_angle();
  return e;
}

FkNetwork train_fk_network(const Platform& platform, const FkTrainingOptions& options) {
  options.validate();
  const Vec6 lo = platform.workspace().lower, hi = platform.workspace().upper;
  const Vec6 margin = options.widen * (hi - lo);
  // Separate streams of one seed: the held-out set is not a slice of the training set.
  std::uint64_t state = options.seed;
  const std::uint64_t train_seed = RandomStream::splitmix64(state), test_seed = RandomStream::splitmix64(state),
                      weight_seed = RandomStream::splitmix64(state);
  const FkDataSet train = sample_fk_data(platform, lo - margin, hi + margin, options.samples, options.sampling, train_seed);
  const FkDataSet test = sample_fk_data(platform, lo, hi, options.test_samples, "uniform", test_seed);

  // Inputs: the training leg ranges onto [-1, 1]. Outputs: an affine
  // least-squares fit of the poses on the normalised legs is the skip path;
  // the network is trained on what it leaves, scaled to about unit size.
  // The leg range the network answers for: the training data's, and the 64
  // corners of the training box (where leg lengths are extreme, and which
  // random samples in six dimensions rarely come near).
  Vec6 legs_lo = train.legs.rowwise().minCoeff(), legs_hi = train.legs.rowwise().maxCoeff();
  for (int corner = 0; corner < 64; ++corner) {
    Vec6 pose;
    for (int i = 0; i < 6; ++i) pose(i) = (corner >> i & 1) ? hi(i) + margin(i) : lo(i) - margin(i);
    const Vec6 q = leg_lengths(platform, pose);
    legs_lo = legs_lo.cwiseMin(q);
    legs_hi = legs_hi.cwiseMax(q);
  }
  const Vec6 in_offset = 0.5 * (legs_lo + legs_hi), in_scale = (0.5 * (legs_hi - legs_lo)).cwiseMax(1e-12);
  const Eigen::MatrixXd U = (train.legs.colwise() - in_offset).array().colwise() / in_scale.array();
  Eigen::MatrixXd A(U.cols(), 7);
  A.leftCols<6>() = U.transpose();
  A.col(6).setOnes();
  const Eigen::MatrixXd fit = A.colPivHouseholderQr().solve(Eigen::MatrixXd(train.poses.transpose()));  // 7 x 6
  const Eigen::MatrixXd linear = fit.topRows<6>().transpose();
  const Vec6 affine_offset = fit.row(6).transpose();
  const Eigen::MatrixXd residual = (train.poses - linear * U).colwise() - affine_offset;
  const Vec6 res_lo = residual.rowwise().minCoeff(), res_hi = residual.rowwise().maxCoeff();
  const Vec6 out_scale = (0.5 * (res_hi - res_lo)).cwiseMax(1e-12);
  const Vec6 out_offset = affine_offset + 0.5 * (res_lo + res_hi);
  const Eigen::MatrixXd V = (residual.colwise() - 0.5 * (res_lo + res_hi)).array().colwise() / out_scale.array();

  std::vector<int> sizes{6};
  sizes.insert(sizes.end(), options.hidden.begin(), options.hidden.end());
  sizes.push_back(6);
  Mlp mlp(sizes);
  mlp.set_normalisation(in_offset, in_scale, out_offset, out_scale);
  mlp.set_output_linear(linear);
  MlpTrainingOptions t;
  t.max_evaluations = options.max_evaluations;
  t.memory = options.memory;
  t.seed = weight_seed;
  t.threads = options.threads;
  t.progress = options.progress;
  const auto start = std::chrono::steady_clock::now();
  const MlpTrainingSummary s =
      options.trainer == "lm" ? train_mlp_levenberg_marquardt(mlp, U, V, t) : train_mlp(mlp, U, V, t);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  FkTrainingRecord r;
  r.sampling = options.sampling;
  r.samples = options.samples;
  r.test_samples = options.test_samples;
  r.widen = options.widen;
  r.seed = static_cast<int>(options.seed);
  r.trainer = options.trainer;
  r.evaluations = s.evaluations;
  r.seconds = seconds;
  r.train_mse = s.final_mse;
  r.stop_reason = s.stop_reason;
  FkNetwork net(std::move(mlp), platform_geometry_hash(platform), legs_lo, legs_hi, r);
  const FkErrors e = fk_network_errors(net, test);
  r.test_mse = e.mse;
  r.test_max_position_error = e.max_position_error;
  r.test_max_angle_error = e.max_angle_error;
  return FkNetwork(net.mlp(), net.platform_hash(), legs_lo, legs_hi, r);
}

}  // namespace sptune
