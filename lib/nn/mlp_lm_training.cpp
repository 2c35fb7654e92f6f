#include "lib/nn/mlp_lm_training.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <vector>

namespace sptune {

void mlp_residuals(const Mlp& net, const double* parameters, const Eigen::MatrixXd& U, const Eigen::MatrixXd& V,
                   double* residuals, double* jacobian) {
  const std::vector<int>& sizes = net.layer_sizes();
  const int layers = net.layer_count(), m = net.outputs();
  const Eigen::Index n = U.cols(), P = net.parameter_count();
  const auto weight = [&](int l) {
    return Eigen::Map<const Eigen::MatrixXd>(parameters + net.weight_offset(l), sizes[l + 1], sizes[l]);
  };
  const auto bias = [&](int l) {
    return Eigen::Map<const Eigen::VectorXd>(parameters + net.weight_offset(l) + Eigen::Index(sizes[l + 1]) * sizes[l],
                                             sizes[l + 1]);
  };
  // a[l]: layer l's values for every sample (a[0] the inputs).
  std::vector<Eigen::MatrixXd> a(static_cast<std::size_t>(layers) + 1);
  a[0] = U;
  for (int l = 0; l < layers; ++l) {
    a[l + 1].noalias() = weight(l) * a[l];
    a[l + 1].colwise() += bias(l);
    if (l + 1 < layers) a[l + 1] = a[l + 1].array().tanh().matrix();
  }
  Eigen::Map<Eigen::MatrixXd>(residuals, m, n) = a[layers] - V;
  if (jacobian == nullptr) return;
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(jacobian, n * m, P);
  J.setZero();
  // d r(o, s) / d parameters: back-propagate the unit vector e_o of the
  // linear output layer; W_l's entry (i, j) moves r(o, s) by
  // delta_l(i, s) a_l(j, s), b_l's entry i by delta_l(i, s).
  Eigen::MatrixXd delta, previous;
  for (int o = 0; o < m; ++o) {
    delta = Eigen::MatrixXd::Zero(m, n);
    delta.row(o).setOnes();
    for (int l = layers - 1; l >= 0; --l) {
      const int out = sizes[l + 1], in = sizes[l];
      const Eigen::Index w0 = net.weight_offset(l), b0 = w0 + Eigen::Index(out) * in;
      for (Eigen::Index s = 0; s < n; ++s) {
        double* row = J.row(s * m + o).data();
        for (int j = 0; j < in; ++j) {
          const double aj = a[l](j, s);
          for (int i = 0; i < out; ++i) row[w0 + Eigen::Index(j) * out + i] = delta(i, s) * aj;
        }
        for (int i = 0; i < out; ++i) row[b0 + i] = delta(i, s);
      }
      if (l > 0) {
        previous.noalias() = weight(l).transpose() * delta;
        previous.array() *= 1.0 - a[l].array().square();
        delta.swap(previous);
      }
    }
  }
}

namespace {

constexpr Eigen::Index kChunkSamples = 500;  // fixed: the blocks do not depend on threads

// One chunk of samples: its outputs x count residuals against the one
// parameter block.
class ChunkResiduals final : public ceres::CostFunction {
 public:
  ChunkResiduals(const Mlp& shape, Eigen::MatrixXd U, Eigen::MatrixXd V) : shape_(shape), u_(std::move(U)), v_(std::move(V)) {
    set_num_residuals(static_cast<int>(u_.cols() * v_.rows()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(shape.parameter_count()));
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    mlp_residuals(shape_, parameters[0], u_, v_, residuals, jacobians != nullptr ? jacobians[0] : nullptr);
    return true;
  }

 private:
  const Mlp& shape_;
  Eigen::MatrixXd u_, v_;
};

// Keeps the best parameters of the iterations (Ceres' last is its best
// accepted one; the progress line wants each).
class Progress final : public ceres::IterationCallback {
 public:
  Progress(const MlpTrainingOptions& o, double scale) : options_(o), scale_(scale) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    best_ = std::min(best_, 2.0 * s.cost * scale_);
    if (s.iteration > 0 && options_.progress) options_.progress(s.iteration, best_);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const MlpTrainingOptions& options_;
  double scale_, best_ = 1e300;
};

}  // namespace

MlpTrainingSummary train_mlp_levenberg_marquardt(Mlp& net, const Eigen::MatrixXd& U, const Eigen::MatrixXd& V,
                                                 const MlpTrainingOptions& options) {
  if (options.max_evaluations < 1) throw std::invalid_argument("train_mlp_levenberg_marquardt: max_evaluations must be positive");
  if (U.rows() != net.inputs() || V.rows() != net.outputs() || U.cols() != V.cols() || U.cols() == 0)
    throw std::invalid_argument("train_mlp_levenberg_marquardt: data do not match the network");
  initialise_mlp(net, options.seed);
  Eigen::VectorXd p = net.parameters();
  // Ceres keeps the cost functions and the problem; the problem does not own
  // the parameter vector.
  ceres::Problem problem;
  for (Eigen::Index first = 0; first < U.cols(); first += kChunkSamples) {
    const Eigen::Index count = std::min(kChunkSamples, U.cols() - first);
    problem.AddResidualBlock(new ChunkResiduals(net, U.middleCols(first, count), V.middleCols(first, count)), nullptr,
                             p.data());
  }
  const double scale = 1.0 / static_cast<double>(U.cols() * V.rows());  // cost = 0.5 sum r^2; MSE = 2 cost scale
  MlpTrainingSummary summary;
  {
    double cost = 0.0;
    problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
    summary.initial_mse = 2.0 * cost * scale;
  }
  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  o.max_num_iterations = options.max_evaluations;
  o.num_threads = 1;
  o.function_tolerance = 1e-15;
  o.gradient_tolerance = 1e-15;
  o.parameter_tolerance = 1e-15;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  Progress progress(options, scale);
  o.callbacks.push_back(&progress);
  ceres::Solver::Summary s;
  ceres::Solve(o, &problem, &s);
  if (s.termination_type == ceres::FAILURE) throw std::runtime_error("train_mlp_levenberg_marquardt: " + s.message);
  net.set_parameters(p);  // Ceres leaves the best accepted point
  summary.evaluations = static_cast<int>(s.iterations.empty() ? 0 : s.iterations.back().iteration);
  summary.final_mse = 2.0 * s.final_cost * scale;
  summary.stop_reason = s.termination_type == ceres::NO_CONVERGENCE ? "iteration budget used"
                                                                    : ceres::TerminationTypeToString(s.termination_type);
  return summary;
}

}  // namespace sptune
