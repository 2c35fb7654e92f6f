#pragma once
// The fuzzy switching term of the task-space FSMC laws (thesis 5.1.3): per
// axis, the sliding variable is normalised by its scale and held inside the
// system's input range (a larger |s| acts like the end of the universe,
// never as "no rule fired"), passed through one SISO fuzzy system shared by
// the six axes, and scaled by the axis' gain:
//   u_i = k_i f(clamp(s_i / scale_i, range)).
#include <memory>

#include "lib/config/gains6.hpp"
#include "lib/fuzzy/compiled_fuzzy.hpp"
#include "lib/fuzzy/fuzzy_system_spec.hpp"

namespace sptune {

class FieldChecker;

// Throws (via c) when an output's default (its value where no rule fires) is
// not finite: a controller must never receive NaN from its fuzzy part.
void check_finite_default(const FuzzySystem& s, const FieldChecker& c, std::string_view key);

// Throws (via c) unless the system has one input and one output (and a
// finite default).
void check_siso_switching(const FuzzySystemSpec& spec, const FieldChecker& c, std::string_view key);

class FuzzySwitching {
 public:
  FuzzySwitching(std::shared_ptr<const CompiledFuzzy> system, const Gains6& scale, const Gains6& gain);
  Vec6 operator()(const Vec6& s);

 private:
  std::shared_ptr<const CompiledFuzzy> f_;  // shared by every controller of a candidate
  CompiledFuzzy::Workspace ws_;
  Vec6 inv_scale_, gain_;
  double lo_, hi_;
  // f at the ends of the input range, computed once: a sliding variable
  // beyond the boundary layer is held there, and a poorly tuned candidate
  // spends most of its samples at an end.
  double f_lo_, f_hi_;
};

}  // namespace sptune
