#include "lib/nn/mlp.hpp"

#include <algorithm>
#include <cassert>
#include <stdexcept>

namespace sptune {

Mlp::Mlp(std::vector<int> layer_sizes) : sizes_(std::move(layer_sizes)) {
  if (sizes_.size() < 2) throw std::invalid_argument("Mlp: at least an input and an output layer");
  for (int s : sizes_)
    if (s <= 0) throw std::invalid_argument("Mlp: every layer needs at least one neuron");
  Eigen::Index n = 0;
  for (int l = 0; l < layer_count(); ++l) {
    offsets_.push_back(n);
    n += static_cast<Eigen::Index>(sizes_[l + 1]) * (sizes_[l] + 1);
  }
  parameters_ = Eigen::VectorXd::Zero(n);
  in_offset_ = Eigen::VectorXd::Zero(inputs());
  in_scale_ = Eigen::VectorXd::Ones(inputs());
  out_offset_ = Eigen::VectorXd::Zero(outputs());
  out_scale_ = Eigen::VectorXd::Ones(outputs());
  out_linear_ = Eigen::MatrixXd::Zero(outputs(), inputs());
}

int Mlp::widest_layer() const { return *std::max_element(sizes_.begin(), sizes_.end()); }

void Mlp::set_parameters(const Eigen::VectorXd& p) {
  if (p.size() != parameters_.size()) throw std::invalid_argument("Mlp: wrong number of parameters");
  parameters_ = p;
}

void Mlp::set_normalisation(const Eigen::VectorXd& in_offset, const Eigen::VectorXd& in_scale,
                            const Eigen::VectorXd& out_offset, const Eigen::VectorXd& out_scale) {
  if (in_offset.size() != inputs() || in_scale.size() != inputs() || out_offset.size() != outputs() ||
      out_scale.size() != outputs())
    throw std::invalid_argument("Mlp: normalisation of the wrong size");
  if ((in_scale.array() <= 0.0).any() || (out_scale.array() <= 0.0).any())
    throw std::invalid_argument("Mlp: normalisation scales must be positive");
  in_offset_ = in_offset;
  in_scale_ = in_scale;
  out_offset_ = out_offset;
  out_scale_ = out_scale;
}

void Mlp::set_output_linear(const Eigen::MatrixXd& linear) {
  if (linear.rows() != outputs() || linear.cols() != inputs())
    throw std::invalid_argument("Mlp: output_linear must be outputs x inputs");
  out_linear_ = linear;
}

Eigen::Map<const Eigen::MatrixXd> Mlp::weight(int l) const { return weight(l, parameters_.data()); }

Eigen::Map<const Eigen::VectorXd> Mlp::bias(int l) const { return bias(l, parameters_.data()); }

Eigen::Map<const Eigen::MatrixXd> Mlp::weight(int l, const double* p) const {
  return {p + offsets_[l], sizes_[l + 1], sizes_[l]};
}

Eigen::Map<const Eigen::VectorXd> Mlp::bias(int l, const double* p) const {
  return {p + offsets_[l] + static_cast<Eigen::Index>(sizes_[l + 1]) * sizes_[l], sizes_[l + 1]};
}

void Mlp::propagate_batch(const double* p, const Eigen::Ref<const Eigen::MatrixXd>& input,
                          std::vector<Eigen::MatrixXd>& a) const {
  const int layers = layer_count();
  for (int l = 0; l < layers; ++l) {
    Eigen::MatrixXd& out = a[static_cast<std::size_t>(l) + 1];
    if (l == 0)
      out.noalias() = weight(l, p) * input;
    else
      out.noalias() = weight(l, p) * a[static_cast<std::size_t>(l)];
    out.colwise() += bias(l, p);
    if (l + 1 < layers) out = out.array().tanh().matrix();
  }
}

void Mlp::propagate(MlpWorkspace& ws) const {
  assert(ws.a_.size() >= widest_layer() && ws.b_.size() >= widest_layer());
  for (int l = 0; l < layer_count(); ++l) {
    auto out = ws.b_.head(sizes_[l + 1]);
    out.noalias() = weight(l) * ws.a_.head(sizes_[l]);
    out += bias(l);
    if (l + 1 < layer_count()) out = out.array().tanh().matrix();
    ws.a_.swap(ws.b_);  // swaps the buffers' pointers: no copy, no allocation
  }
}

void Mlp::evaluate_normalised(const double* u, double* v, MlpWorkspace& ws) const {
  ws.a_.head(inputs()) = Eigen::Map<const Eigen::VectorXd>(u, inputs());
  propagate(ws);
  Eigen::Map<Eigen::VectorXd>(v, outputs()) = ws.a_.head(outputs());
}

void Mlp::evaluate(const double* x, double* y, MlpWorkspace& ws) const {
  ws.u_ = (Eigen::Map<const Eigen::VectorXd>(x, inputs()) - in_offset_).cwiseQuotient(in_scale_);
  ws.a_.head(inputs()) = ws.u_;
  propagate(ws);
  auto y_out = Eigen::Map<Eigen::VectorXd>(y, outputs());
  y_out.noalias() = out_linear_ * ws.u_;
  y_out += out_offset_ + out_scale_.cwiseProduct(ws.a_.head(outputs()));
}

}  // namespace sptune
