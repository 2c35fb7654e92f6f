#include "lib/nn/mlp_training.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "lib/model/random_stream.hpp"

namespace sptune {

MlpBatchLoss::MlpBatchLoss(const Mlp& shape, Eigen::MatrixXd U, Eigen::MatrixXd V, int threads)
    : shape_(shape), u_(std::move(U)), v_(std::move(V)), threads_(std::max(1, threads)) {
  if (u_.rows() != shape.inputs() || v_.rows() != shape.outputs() || u_.cols() != v_.cols() || u_.cols() == 0)
    throw std::invalid_argument("MlpBatchLoss: data do not match the network");
  const std::vector<int>& sizes = shape.layer_sizes();
  for (Eigen::Index first = 0; first < u_.cols(); first += kMlpChunkSamples) {
    Chunk c;
    c.first = first;
    c.count = std::min(kMlpChunkSamples, u_.cols() - first);
    c.a.resize(sizes.size());
    c.delta.resize(sizes.size() - 1);
    for (std::size_t l = 1; l < sizes.size(); ++l) {
      c.a[l].resize(sizes[l], c.count);
      c.delta[l - 1].resize(sizes[l], c.count);
    }
    c.gradient.resize(shape.parameter_count());
    chunks_.push_back(std::move(c));
  }
}

double MlpBatchLoss::chunk_loss(Chunk& c, const double* p, bool with_gradient) const {
  const int layers = shape_.layer_count();
  const std::vector<int>& sizes = shape_.layer_sizes();
  const auto input = u_.middleCols(c.first, c.count);
  shape_.propagate_batch(p, input, c.a);
  const double scale = 1.0 / static_cast<double>(u_.cols() * v_.rows());
  Eigen::MatrixXd& d = c.delta[layers - 1];
  d = c.a[layers] - v_.middleCols(c.first, c.count);
  const double loss = scale * d.squaredNorm();
  if (!with_gradient) return loss;
  d *= 2.0 * scale;
  for (int l = layers - 1; l >= 0; --l) {
    const Eigen::MatrixXd& dl = c.delta[l];
    const Eigen::Index offset = shape_.weight_offset(l);
    Eigen::Map<Eigen::MatrixXd> gw(c.gradient.data() + offset, sizes[l + 1], sizes[l]);
    if (l == 0)
      gw.noalias() = dl * input.transpose();
    else
      gw.noalias() = dl * c.a[l].transpose();
    Eigen::Map<Eigen::VectorXd>(c.gradient.data() + offset + Eigen::Index(sizes[l + 1]) * sizes[l], sizes[l + 1]) =
        dl.rowwise().sum();
    if (l > 0) {
      c.delta[l - 1].noalias() = shape_.weight(l, p).transpose() * dl;
      c.delta[l - 1].array() *= 1.0 - c.a[l].array().square();
    }
  }
  return loss;
}

double MlpBatchLoss::operator()(const Eigen::VectorXd& parameters, Eigen::VectorXd* gradient) {
  const bool with_gradient = gradient != nullptr;
  const int n = static_cast<int>(chunks_.size());
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (int i = 0; i < n; ++i) chunks_[i].loss = chunk_loss(chunks_[i], parameters.data(), with_gradient);
  double loss = 0.0;
  if (with_gradient) gradient->setZero(parameters.size());
  for (const Chunk& c : chunks_) {  // in order: the same sum for any thread count
    loss += c.loss;
    if (with_gradient) *gradient += c.gradient;
  }
  return loss;
}

void initialise_mlp(Mlp& net, std::uint64_t seed) {
  RandomStream rng(seed);
  Eigen::VectorXd p = Eigen::VectorXd::Zero(net.parameter_count());
  for (int l = 0; l < net.layer_count(); ++l) {
    const int n_in = net.layer_sizes()[l], n_out = net.layer_sizes()[l + 1];
    const double limit = std::sqrt(6.0 / (n_in + n_out));
    for (Eigen::Index k = 0; k < Eigen::Index(n_in) * n_out; ++k)
      p(net.weight_offset(l) + k) = limit * (2.0 * rng.uniform() - 1.0);
  }
  net.set_parameters(p);
}

namespace {

struct Objective {
  MlpBatchLoss* loss;
  const MlpTrainingOptions* options;
  Eigen::VectorXd best;
  nlopt_opt opt = nullptr;
  double best_value = std::numeric_limits<double>::infinity();
  int evaluations = 0;
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto& o = *static_cast<Objective*>(data);
  if (o.evaluations >= o.options->max_evaluations) {
    // The budget is used up: a stop was asked for, but a line search may call once more.
    nlopt_force_stop(o.opt);
    if (grad) std::fill(grad, grad + n, 0.0);
    return o.best_value;
  }
  const Eigen::Map<const Eigen::VectorXd> p(x, n);
  Eigen::VectorXd g;
  const double value = (*o.loss)(p, grad ? &g : nullptr);
  if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = g;
  ++o.evaluations;
  if (value < o.best_value) {
    o.best_value = value;
    o.best = p;
  }
  if (o.evaluations >= o.options->max_evaluations) nlopt_force_stop(o.opt);  // the budget is exact
  if (o.options->progress && o.options->progress_every > 0 && o.evaluations % o.options->progress_every == 0)
    o.options->progress(o.evaluations, o.best_value);
  return value;
}

std::string result_name(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS: return "success";
    case NLOPT_STOPVAL_REACHED: return "stopval reached";
    case NLOPT_FTOL_REACHED: return "ftol reached";
    case NLOPT_XTOL_REACHED: return "xtol reached";
    case NLOPT_MAXEVAL_REACHED: return "evaluation budget used";
    case NLOPT_MAXTIME_REACHED: return "time limit";
    case NLOPT_ROUNDOFF_LIMITED: return "round-off limited";
    case NLOPT_FORCED_STOP: return "forced stop";
    case NLOPT_OUT_OF_MEMORY: return "out of memory";
    case NLOPT_INVALID_ARGS: return "invalid arguments";
    default: return "failure";
  }
}

}  // namespace

MlpTrainingSummary train_mlp(Mlp& net, const Eigen::MatrixXd& U, const Eigen::MatrixXd& V,
                             const MlpTrainingOptions& options) {
  if (options.max_evaluations < 1 || options.memory < 1)
    throw std::invalid_argument("train_mlp: max_evaluations and memory must be positive");
  initialise_mlp(net, options.seed);
  MlpBatchLoss loss(net, U, V, options.threads);
  Objective o{&loss, &options, net.parameters(), nullptr, std::numeric_limits<double>::infinity(), 0};
  MlpTrainingSummary summary;
  summary.initial_mse = loss(net.parameters(), nullptr);
  const auto n = static_cast<unsigned>(net.parameter_count());
  std::vector<double> x(net.parameters().data(), net.parameters().data() + n);
  // L-BFGS stops early on round-off now and then; it is restarted from the
  // best point (fresh curvature memory) until the budget is used, which makes
  // the evaluation count, not luck, decide the training length.
  while (o.evaluations < options.max_evaluations) {
    nlopt_opt opt = nlopt_create(NLOPT_LD_LBFGS, n);
    if (opt == nullptr) throw std::runtime_error("train_mlp: NLopt could not create the L-BFGS optimiser");
    o.opt = opt;
    nlopt_set_min_objective(opt, objective, &o);
    nlopt_set_vector_storage(opt, static_cast<unsigned>(options.memory));
    nlopt_set_maxeval(opt, options.max_evaluations - o.evaluations);
    nlopt_set_ftol_rel(opt, 1e-15);
    nlopt_set_xtol_rel(opt, 0.0);
    double f = 0.0;
    const int before = o.evaluations;
    const nlopt_result r = nlopt_optimize(opt, x.data(), &f);
    nlopt_destroy(opt);
    summary.stop_reason = result_name(r);
    if (r == NLOPT_FORCED_STOP) summary.stop_reason = result_name(NLOPT_MAXEVAL_REACHED);
    if (r < 0 && r != NLOPT_ROUNDOFF_LIMITED && r != NLOPT_FORCED_STOP)
      throw std::runtime_error("train_mlp: L-BFGS failed (" + summary.stop_reason + ")");
    if (r == NLOPT_MAXEVAL_REACHED || r == NLOPT_FORCED_STOP || o.evaluations - before < 5 || (r < 0 && r != NLOPT_ROUNDOFF_LIMITED)) break;
    ++summary.restarts;
    std::copy(o.best.data(), o.best.data() + n, x.begin());
  }
  if (o.evaluations == 0) throw std::runtime_error("train_mlp: L-BFGS made no evaluation");
  net.set_parameters(o.best);
  summary.evaluations = o.evaluations;
  summary.final_mse = o.best_value;
  return summary;
}

}  // namespace sptune
