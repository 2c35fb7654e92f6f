#pragma once
// The parts of a fuzzy system a design may search, as plain numbers:
//  - breakpoints of one variable: the distinct Triangle/Trapezoid vertices
//    strictly inside its range move; they are given as positive gap weights
//    w_0..w_n between the range ends, so the vertices stay ordered and inside
//    the range by construction (never by rejecting a candidate):
//      v_j = min + (max - min) (w_0 + ... + w_j) / (w_0 + ... + w_n).
//    Symmetric: only the upper half is given and the lower half mirrors it
//    about the middle of the range (an odd switching system stays odd).
//    Vertices at or beyond the ends (shoulders) stay where they are.
//  - rule conclusions: one integer per (rule, conclusion), the index of the
//    output term it names.
#include <span>
#include <string>
#include <vector>

#include "lib/fuzzy/compiled_fuzzy.hpp"
#include "lib/fuzzy/fuzzy_system.hpp"

namespace sptune {

class FuzzyBreakpoints {
 public:
  // Throws InputError naming `where` if the variable is unknown, has no
  // vertex inside its range or (symmetric) is not symmetric.
  FuzzyBreakpoints(const FuzzySystem& system, const std::string& variable, bool symmetric, const std::string& where);

  std::size_t weight_count() const { return weight_count_; }
  // The weights that give the system's own breakpoints.
  std::vector<double> weights() const;
  // A copy of `system` with the breakpoints the weights give.
  FuzzySystem apply(const FuzzySystem& system, std::span<const double> weights) const;
  // The same edit on a compiled copy of that system (no fuzzylite).
  void apply(CompiledFuzzy& compiled, std::span<const double> weights) const;

 private:
  std::vector<double> positions(std::span<const double> weights) const;

  std::string variable_;
  bool symmetric_;
  bool output_ = false;    // the variable is an output
  std::size_t index_ = 0;  // among the inputs or outputs
  double lo_, hi_;
  std::vector<double> moving_;  // sorted distinct vertices inside (lo, hi)
  std::size_t weight_count_;
};

class FuzzyRuleConclusions {
 public:
  FuzzyRuleConclusions(const FuzzySystem& system, const std::string& where);
  std::size_t count() const { return term_counts_.size(); }
  // Number of terms of the output each conclusion names (indices 0..n-1).
  const std::vector<std::size_t>& term_counts() const { return term_counts_; }
  std::vector<double> indices() const { return indices_; }
  // A copy of `system` whose conclusions name the given term indices
  // (rounded, clamped to the terms there are).
  FuzzySystem apply(const FuzzySystem& system, std::span<const double> indices) const;
  // The same edit on a compiled copy of that system (no fuzzylite).
  void apply(CompiledFuzzy& compiled, std::span<const double> indices) const;

 private:
  std::vector<std::size_t> term_counts_;
  std::vector<double> indices_;
};

}  // namespace sptune
