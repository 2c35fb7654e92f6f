#include "lib/siso/pendulum_sliding_control.hpp"

#include <algorithm>
#include <cmath>

#include "lib/config/input_error.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/control/fuzzy_switching.hpp"

namespace sptune::siso {

const char* to_string(PendulumLaw law) {
  switch (law) {
    case PendulumLaw::smc: return "smc";
    case PendulumLaw::fsmc: return "fsmc";
    case PendulumLaw::nfsmc: return "nfsmc";
  }
  return "?";
}

void PendulumControlParams::validate() const {
  const auto positive = [](const char* key, double v) {
    if (!(std::isfinite(v) && v > 0.0)) throw InputError(key, "must be a finite number > 0");
  };
  const auto non_negative = [](const char* key, double v) {
    if (!(std::isfinite(v) && v >= 0.0)) throw InputError(key, "must be a finite number >= 0");
  };
  positive("lambda", lambda);
  non_negative("k", k);
  positive("psi", psi);
  positive("s_scale", s_scale);
  if (law == PendulumLaw::smc) return;
  if (!switching) throw InputError("switching", "the fuzzy laws need a switching system");
  FuzzySystemSpec spec;
  spec.system = switching;
  check_siso_switching(spec, FieldChecker(JsonPath{}), "switching");  // the platform FSMC's check
  if (law != PendulumLaw::nfsmc) return;
  // The network's bounds as its field list declares them (a round trip through the loader).
  load_from_json<SlidingNetworkParams>(save_value(network), JsonPath{"", "/network"});
  non_negative("network_scale", network_scale);
}

PendulumSlidingControl::PendulumSlidingControl(const PendulumControlParams& p, double sample_period)
    : p_(p), ts_(sample_period) {
  p_.validate();
  if (p_.law != PendulumLaw::smc) {
    fuzzy_.emplace(*p_.switching);
    ws_.emplace(fuzzy_->workspace());
    lo_ = p_.switching->input_range(0).min;
    hi_ = p_.switching->input_range(0).max;
  }
  if (p_.law == PendulumLaw::nfsmc) net_.emplace(p_.network, 2);
  reset();
}

void PendulumSlidingControl::reset() {
  if (net_) net_->reset(p_.seed, ts_);
}

PendulumSlidingControl::Output PendulumSlidingControl::compute(const Vec2& x, const Eigen::Vector3d& ref) {
  Output o;
  const double e = ref(0) - x(0), ed = ref(1) - x(1);
  o.s = p_.lambda * e + ed;
  if (p_.law == PendulumLaw::smc) {
    o.u = p_.k * std::clamp(o.s / p_.psi, -1.0, 1.0);
    return o;
  }
  o.u_f = p_.k * fuzzy_->evaluate(std::clamp(o.s / p_.s_scale, lo_, hi_), *ws_);
  if (net_) {
    const double in[2] = {p_.lambda * e / p_.s_scale, ed / p_.s_scale};
    o.u_nn = p_.network_scale * net_->step(o.s / p_.s_scale, in);
    o.sdot = net_->sdot() * p_.s_scale;
  }
  o.u = o.u_f + o.u_nn;
  return o;
}

}  // namespace sptune::siso
