#pragma once
// The three sliding mode controllers that thesis 7.6 compares on the
// pendulum benchmark, all on the surface s = lambda e + e', e = x_d - x1 (7.6):
//   smc    u = K sat(s / Psi)                          (7.31)
//   fsmc   u = u_f = K f(s / s_scale)                  (7.6 ii)
//   nfsmc  u = u_NN + u_f,  u_NN = network_scale y     (7.4)
// f is a SISO fuzzy system on a normalised universe (held inside it, as the
// platform FSMC does), y the output of a SlidingNetwork fed the two parts of
// s, (lambda e, e') / s_scale, and trained on s'. None uses the plant model:
// (7.31) and the fuzzy law have no equivalent-control term; the NFSMC's
// network learns one.
#include <cstdint>
#include <memory>
#include <optional>

#include "lib/fuzzy/compiled_fuzzy.hpp"
#include "lib/fuzzy/fuzzy_system.hpp"
#include "lib/nn/sliding_network.hpp"
#include "lib/siso/pendulum_plant.hpp"

namespace sptune::siso {

enum class PendulumLaw { smc, fsmc, nfsmc };
const char* to_string(PendulumLaw law);

struct PendulumControlParams {
  PendulumLaw law = PendulumLaw::smc;
  double lambda = 5.0;   // 1/s
  double k = 40.0;       // SMC gain, and the fuzzy output scale
  double psi = 0.05;     // SMC boundary layer
  double s_scale = 0.1;  // s at the end of the fuzzy input universe
  std::shared_ptr<const FuzzySystem> switching;  // fsmc, nfsmc
  SlidingNetworkParams network;
  double network_scale = 1.0;
  std::uint64_t seed = 1;  // initial network weights

  // Throws InputError naming the field (lambda <= 0, hidden <= 0, a
  // non-finite rate, a fuzzy law without a 1-in/1-out system, ...).
  void validate() const;
};

class PendulumSlidingControl {
 public:
  struct Output {
    double u = 0, u_f = 0, u_nn = 0, s = 0, sdot = 0;
  };

  PendulumSlidingControl(const PendulumControlParams& p, double sample_period);
  void reset();
  // x: measured state; ref: x_d, x_d', x_d''.
  Output compute(const Vec2& x, const Eigen::Vector3d& ref);

 private:
  PendulumControlParams p_;
  double ts_;
  std::optional<CompiledFuzzy> fuzzy_;
  std::optional<CompiledFuzzy::Workspace> ws_;
  double lo_ = -1, hi_ = 1;
  std::optional<SlidingNetwork> net_;
};

}  // namespace sptune::siso
