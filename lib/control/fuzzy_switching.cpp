#include "lib/control/fuzzy_switching.hpp"

#include <algorithm>
#include <cmath>

#include "lib/config/json_loader.hpp"

namespace sptune {

void check_finite_default(const FuzzySystem& s, const FieldChecker& c, std::string_view key) {
  for (std::size_t i = 0; i < s.output_count(); ++i)
    if (!std::isfinite(s.output_default(i)))
      c.fail(key, "output \"" + s.output_name(i) + "\" of " + s.origin() +
                      " has no default: where no rule fires the controller would get NaN (give it one, e.g. "
                      "`default: 0.0` in FLL; a .fis output gets the middle of its range)");
}

void check_siso_switching(const FuzzySystemSpec& spec, const FieldChecker& c, std::string_view key) {
  const FuzzySystem& s = *spec.system;
  if (s.input_count() != 1 || s.output_count() != 1)
    c.fail(key, "the switching system (" + s.origin() + ") must have 1 input (s) and 1 output, it has " +
                    std::to_string(s.input_count()) + " and " + std::to_string(s.output_count()));
  check_finite_default(s, c, key);
}

FuzzySwitching::FuzzySwitching(std::shared_ptr<const CompiledFuzzy> system, const Gains6& scale, const Gains6& gain)
    : f_(std::move(system)), ws_(f_->workspace()), inv_scale_(scale.value.cwiseInverse()), gain_(gain.value),
      lo_(f_->input_range(0).min), hi_(f_->input_range(0).max), f_lo_(f_->evaluate(lo_, ws_)),
      f_hi_(f_->evaluate(hi_, ws_)) {}

Vec6 FuzzySwitching::operator()(const Vec6& s) {
  Vec6 u;
  for (int i = 0; i < 6; ++i) {
    const double x = s(i) * inv_scale_(i);
    // Compared as the clamp would: NaN falls through to evaluate() (NaN out).
    const double f = x <= lo_ ? f_lo_ : x >= hi_ ? f_hi_ : f_->evaluate(x, ws_);
    u(i) = gain_(i) * f;
  }
  return u;
}

}  // namespace sptune
