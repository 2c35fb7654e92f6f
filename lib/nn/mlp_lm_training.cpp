#include "lib/nn/mlp_lm_training.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/nn/lm_plugin.hpp"

namespace sptune {

void mlp_residuals(const Mlp& net, const double* parameters, const Eigen::MatrixXd& U, const Eigen::MatrixXd& V,
                   double* residuals, double* jacobian) {
  const std::vector<int>& sizes = net.layer_sizes();
  const int layers = net.layer_count(), m = net.outputs();
  const Eigen::Index n = U.cols(), P = net.parameter_count();
  // a[l]: layer l's values for every sample (a[0] the inputs).
  std::vector<Eigen::MatrixXd> a(static_cast<std::size_t>(layers) + 1);
  a[0] = U;
  net.propagate_batch(parameters, U, a);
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
        previous.noalias() = net.weight(l, parameters).transpose() * delta;
        previous.array() *= 1.0 - a[l].array().square();
        delta.swap(previous);
      }
    }
  }
}

namespace {

// The residual blocks the plugin asks for: fixed chunks of samples.
struct Chunks {
  const Mlp& shape;
  std::vector<Eigen::MatrixXd> u, v;
  std::vector<int> residuals;
  const MlpTrainingOptions& options;
  double scale;  // cost = 0.5 sum r^2; MSE = 2 cost scale
  double best = std::numeric_limits<double>::infinity();
  std::string error;  // of the first block that threw
};

int evaluate_chunk(void* context, int block, const double* parameters, double* residuals, double* jacobian) {
  auto& c = *static_cast<Chunks*>(context);
  try {
    const auto b = static_cast<std::size_t>(block);
    mlp_residuals(c.shape, parameters, c.u[b], c.v[b], residuals, jacobian);
    return 0;
  } catch (const std::exception& e) {
    if (c.error.empty()) c.error = e.what();
    return 1;
  }
}

void after_iteration(void* context, int iteration, double cost) {
  auto& c = *static_cast<Chunks*>(context);
  c.best = std::min(c.best, 2.0 * cost * c.scale);
  if (iteration > 0 && c.options.progress) c.options.progress(iteration, c.best);
}

}  // namespace

MlpTrainingSummary train_mlp_levenberg_marquardt(Mlp& net, const Eigen::MatrixXd& U, const Eigen::MatrixXd& V,
                                                 const MlpTrainingOptions& options) {
  if (options.max_evaluations < 1) throw std::invalid_argument("train_mlp_levenberg_marquardt: max_evaluations must be positive");
  if (U.rows() != net.inputs() || V.rows() != net.outputs() || U.cols() != V.cols() || U.cols() == 0)
    throw std::invalid_argument("train_mlp_levenberg_marquardt: data do not match the network");
  const sptune_lm_minimise_fn minimise = lm_plugin();  // before any work: a missing plugin is said at once
  initialise_mlp(net, options.seed);
  Eigen::VectorXd p = net.parameters();
  Chunks chunks{net, {}, {}, {}, options, 1.0 / static_cast<double>(U.cols() * V.rows())};
  for (Eigen::Index first = 0; first < U.cols(); first += kMlpChunkSamples) {
    const Eigen::Index count = std::min(kMlpChunkSamples, U.cols() - first);
    chunks.u.emplace_back(U.middleCols(first, count));
    chunks.v.emplace_back(V.middleCols(first, count));
    chunks.residuals.push_back(static_cast<int>(count * V.rows()));
  }
  const sptune_lm_problem problem{static_cast<int>(p.size()), static_cast<int>(chunks.u.size()),
                                  chunks.residuals.data(), &chunks, evaluate_chunk, after_iteration};
  const sptune_lm_options lm_options{options.max_evaluations};
  sptune_lm_summary s{};
  if (minimise(&problem, &lm_options, p.data(), &s) != 0)
    throw std::runtime_error("train_mlp_levenberg_marquardt: " + (chunks.error.empty() ? std::string(s.message) : chunks.error));
  net.set_parameters(p);  // the best accepted point
  MlpTrainingSummary summary;
  summary.initial_mse = 2.0 * s.initial_cost * chunks.scale;
  summary.final_mse = 2.0 * s.final_cost * chunks.scale;
  summary.evaluations = s.iterations;
  summary.stop_reason = s.termination == SPTUNE_LM_BUDGET ? "iteration budget used" : "converged: " + std::string(s.message);
  return summary;
}

}  // namespace sptune
