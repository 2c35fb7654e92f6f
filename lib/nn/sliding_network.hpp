#pragma once
// The neural half of the neuro-fuzzy SMC (thesis 7.4-7.5): a two-layer
// network that learns the equivalent control online, trained at every sample
// on the error s' (J = 1/2 s'^2, (7.22)) with the learning rate
// eta = 1/(|s| + 1) of (7.23), so it learns slowly far from the surface
// (where the fuzzy term acts) and fast near it.
//
// Sampled-data decisions (docs/nfsmc.md):
//  - s' is the difference of the sampled s, low-pass filtered with time
//    constant `sdot_filter` (0 = unfiltered);
//  - the s' seen at sample k is the effect of the output held since k-1, so
//    the step at k descends the gradient at the forward pass of k-1, then the
//    network is evaluated at the inputs of k;
//  - the gradient of J needs ds'/dy = -g (g > 0: more control, lower s').
//    Its sign is what the thesis' (7.24) uses; its size is folded into the
//    learning rate, a gradient flow dW/dt = -learning_rate eta dJ/dW
//    discretised with Ts:
//      W <- W + learning_rate Ts eta s' dy/dW.
// One object per simulation; nothing is allocated after construction.
#include <cstdint>

#include "lib/config/field_doc.hpp"
#include "lib/nn/two_layer_network.hpp"

namespace sptune {

struct SlidingNetworkParams {
  int hidden = 5;
  double learning_rate = 0.1;
  double init_scale = 0.5;
  double sdot_filter = 0.0;

  template <class V>
  void visit_fields(V& v) {
    v.field("hidden", hidden, {.description = "hidden-layer neurons", .bounds = Bounds::closed(1, 64), .required = false});
    v.field("learning_rate", learning_rate,
            {.description = "scale of the learning rate eta = 1/(|s|+1): dW/dt = -learning_rate eta dJ/dW (0 freezes "
                            "the network)",
             .unit = "1/s", .bounds = Bounds::non_negative(), .required = false});
    v.field("init_scale", init_scale,
            {.description = "hidden weights and biases start uniform in (-init_scale, init_scale); the output layer "
                            "starts at zero",
             .bounds = Bounds::non_negative(), .required = false});
    v.field("sdot_filter", sdot_filter,
            {.description = "time constant of the low-pass filter on the differenced s (0 = none)", .unit = "s",
             .bounds = Bounds::non_negative(), .required = false});
  }
};

class SlidingNetwork {
 public:
  SlidingNetwork(const SlidingNetworkParams& p, int inputs);

  // Fresh weights from `seed` (the same seed gives the same network), for a
  // loop sampled every `sample_period`.
  void reset(std::uint64_t seed, double sample_period);

  // One sample: trains on the s' observed since the last call, then returns
  // the network output at inputs x (inputs() values).
  double step(double s, const double* x);

  double sdot() const { return sdot_; }  // the filtered s' of the last step
  const TwoLayerNetwork& network() const { return net_; }

 private:
  SlidingNetworkParams p_;
  double ts_ = 1.0, alpha_ = 1.0;
  TwoLayerNetwork net_;
  double s_prev_ = 0.0, sdot_ = 0.0;
  long k_ = 0;
};

}  // namespace sptune
