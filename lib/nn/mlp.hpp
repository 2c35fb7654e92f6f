#pragma once
// A multilayer perceptron: tanh hidden layers, a linear output layer, and an
// affine normalisation on both sides (thesis section 3.4, "normalisation and
// other preprocessing of the data improve the training performance"):
//   u = (x - input_offset) ./ input_scale
//   a_0 = u,  a_l = tanh(W_l a_{l-1} + b_l)  (hidden),  v = W_L a_{L-1} + b_L
//   y = output_offset + output_linear u + output_scale .* v
// The linear term (zero unless set) is a skip path fitted before training,
// so the hidden layers learn only what a linear map cannot: on a nearly
// linear map such as forward kinematics in a small workspace that is worth
// an order of magnitude in accuracy for the same training effort.
//
// The network is immutable once built; evaluate() writes into a caller's
// MlpWorkspace (one per thread), so an estimate allocates nothing. All
// weights live in one vector (per layer: W_l column-major, then b_l), which
// is what an optimiser sees.
#include <vector>

#include <Eigen/Core>

namespace sptune {

class MlpWorkspace;

class Mlp {
 public:
  // layer_sizes: inputs, hidden..., outputs (at least two entries, all > 0).
  explicit Mlp(std::vector<int> layer_sizes);

  const std::vector<int>& layer_sizes() const { return sizes_; }
  int inputs() const { return sizes_.front(); }
  int outputs() const { return sizes_.back(); }
  int layer_count() const { return static_cast<int>(sizes_.size()) - 1; }  // weight layers
  int widest_layer() const;
  Eigen::Index parameter_count() const { return parameters_.size(); }
  // Offset of W_l (l = 0 .. layer_count()-1) in parameters(); b_l follows W_l.
  Eigen::Index weight_offset(int layer) const { return offsets_[layer]; }

  const Eigen::VectorXd& parameters() const { return parameters_; }
  void set_parameters(const Eigen::VectorXd& p);  // size must match

  const Eigen::VectorXd& input_offset() const { return in_offset_; }
  const Eigen::VectorXd& input_scale() const { return in_scale_; }
  const Eigen::VectorXd& output_offset() const { return out_offset_; }
  const Eigen::VectorXd& output_scale() const { return out_scale_; }
  const Eigen::MatrixXd& output_linear() const { return out_linear_; }
  // Scales must be positive.
  void set_normalisation(const Eigen::VectorXd& in_offset, const Eigen::VectorXd& in_scale,
                         const Eigen::VectorXd& out_offset, const Eigen::VectorXd& out_scale);
  void set_output_linear(const Eigen::MatrixXd& linear);  // outputs() x inputs()

  // y (outputs() values) for x (inputs() values), in physical units.
  void evaluate(const double* x, double* y, MlpWorkspace& ws) const;

  // The network between the normalisations: v for u (both normalised).
  void evaluate_normalised(const double* u, double* v, MlpWorkspace& ws) const;

  Eigen::Map<const Eigen::MatrixXd> weight(int layer) const;
  Eigen::Map<const Eigen::VectorXd> bias(int layer) const;
  // The same views into another parameter vector of this shape (training).
  Eigen::Map<const Eigen::MatrixXd> weight(int layer, const double* parameters) const;
  Eigen::Map<const Eigen::VectorXd> bias(int layer, const double* parameters) const;
  // The forward pass at `parameters` over the columns of `input`: a[l + 1]
  // gets weight layer l's values (a must have layer_count() + 1 entries;
  // a[0] is left alone).
  void propagate_batch(const double* parameters, const Eigen::Ref<const Eigen::MatrixXd>& input,
                       std::vector<Eigen::MatrixXd>& a) const;

 private:
  // a_0 in ws.a_ -> network output in ws.a_.
  void propagate(MlpWorkspace& ws) const;

  std::vector<int> sizes_;
  std::vector<Eigen::Index> offsets_;
  Eigen::VectorXd parameters_;
  Eigen::VectorXd in_offset_, in_scale_, out_offset_, out_scale_;
  Eigen::MatrixXd out_linear_;
};

// Per-thread scratch of Mlp::evaluate: two vectors of the widest layer and the normalised input.
class MlpWorkspace {
 public:
  explicit MlpWorkspace(const Mlp& net) : a_(net.widest_layer()), b_(net.widest_layer()), u_(net.inputs()) {}

 private:
  friend class Mlp;
  Eigen::VectorXd a_, b_, u_;
};

}  // namespace sptune
