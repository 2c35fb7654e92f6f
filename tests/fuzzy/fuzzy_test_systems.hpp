#pragma once
// Fuzzy systems for the tests: every system shipped under scenarios/, and
// small inline systems that reach what the shipped ones do not (Takagi-
// Sugeno outputs, trapezoids and Gaussians, product/probabilistic-or norms,
// rule weights, or-rules, lock-range).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lib/fuzzy/fuzzy_system.hpp"

namespace sptune::test {

struct NamedSystem {
  std::string name;
  FuzzySystem system;
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<std::filesystem::path> shipped_fuzzy_files() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(SPTUNE_SCENARIO_DIR)) {
    const auto ext = e.path().extension();
    if (ext == ".fis" || ext == ".fll") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

inline const char* kSugenoFll = R"(Engine: sugeno
InputVariable: a
  enabled: true
  range: -2.0 2.0
  lock-range: true
  term: low Trapezoid -3.0 -2.0 -0.5 0.25
  term: mid Gaussian 0.0 0.4
  term: high Triangle -0.25 1.0 2.5 0.8
InputVariable: b
  enabled: true
  range: 0.0 1.0
  lock-range: false
  term: small Triangle -0.5 0.0 0.6
  term: big Trapezoid 0.3 0.7 1.0 1.5
OutputVariable: y
  enabled: true
  range: -10.0 10.0
  lock-range: false
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: 0.0
  lock-previous: false
  term: c1 Constant -3.0
  term: c2 Constant 4.5
  term: l1 Linear 2.0 -1.0 0.5
OutputVariable: z
  enabled: true
  range: -10.0 10.0
  lock-range: true
  aggregation: none
  defuzzifier: WeightedSum TakagiSugeno
  default: nan
  lock-previous: false
  term: k Constant 2.0
  term: l Linear -1.0 3.0 0.0
RuleBlock: rules
  enabled: true
  conjunction: AlgebraicProduct
  disjunction: AlgebraicSum
  implication: none
  activation: General
  rule: if a is low and b is small then y is c1 and z is k
  rule: if a is mid or b is big then y is l1
  rule: if (a is high and b is small) or a is low then y is c2 and z is l with 0.7
  rule: if a is high and b is big then y is l1 and z is k with 0.25
)";

inline const char* kMamdaniFll = R"(Engine: mamdani
InputVariable: e
  enabled: true
  range: -1.0 1.0
  lock-range: false
  term: n Trapezoid -2.0 -1.5 -0.6 0.0
  term: z Gaussian 0.0 0.3
  term: p Triangle 0.0 0.7 1.2
InputVariable: d
  enabled: true
  range: -5.0 5.0
  lock-range: true
  term: n Triangle -10.0 -5.0 0.0
  term: p Triangle 0.0 5.0 10.0
OutputVariable: u
  enabled: true
  range: -1.0 1.0
  lock-range: true
  aggregation: AlgebraicSum
  defuzzifier: Centroid 57
  default: 0.25
  lock-previous: false
  term: n Triangle -1.0 -0.6 0.1
  term: z Gaussian 0.0 0.2 0.9
  term: p Trapezoid -0.1 0.4 0.8 1.0
RuleBlock: rules
  enabled: true
  conjunction: AlgebraicProduct
  disjunction: Maximum
  implication: AlgebraicProduct
  activation: General
  rule: if e is n and d is n then u is n
  rule: if e is z or d is p then u is z with 0.6
  rule: if e is p then u is p
  rule: if e is n and d is p then u is z with 0.3
)";

// Minimum conjunctions, the rules the evaluator leaves out while one of
// their terms has membership <= 0: three-term conjunctions, weights 0 and
// 0.5, a disjunction beside them (never left out), a Gaussian term (never
// zero), a term that is zero on half the range.
inline const char* kMinimumFll = R"(Engine: minimum
InputVariable: a
  enabled: true
  range: -1.0 1.0
  lock-range: false
  term: n Triangle -1.5 -1.0 0.0
  term: z Triangle -0.5 0.0 0.5
  term: p Trapezoid 0.0 0.5 1.0 1.5
InputVariable: b
  enabled: true
  range: -1.0 1.0
  lock-range: true
  term: n Triangle -2.0 -1.0 0.2
  term: g Gaussian 0.3 0.4
  term: p Triangle -0.2 1.0 2.0
InputVariable: c
  enabled: true
  range: 0.0 1.0
  lock-range: false
  term: lo Triangle 0.0 0.0 0.6
  term: hi Triangle 0.4 1.0 1.0
OutputVariable: y
  enabled: true
  range: -1.0 1.0
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: nan
  lock-previous: false
  term: n Triangle -1.0 -0.5 0.0
  term: z Triangle -0.5 0.0 0.5
  term: p Triangle 0.0 0.5 1.0
RuleBlock: rules
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if a is n and b is n and c is lo then y is n
  rule: if a is z and b is g then y is z with 0.5
  rule: if a is p and c is hi then y is p
  rule: if a is p and b is p and c is lo then y is z with 0.0
  rule: if a is n or c is hi then y is z
  rule: if b is p then y is p with 0.5
  rule: if a is z and b is n and c is hi then y is n
)";

inline std::vector<NamedSystem> all_test_systems() {
  std::vector<NamedSystem> out;
  for (const auto& p : shipped_fuzzy_files())
    out.push_back({p.filename().string(), FuzzySystem::parse(read_text(p), fuzzy_format_of_path(p.string()), p.string())});
  out.push_back({"inline sugeno", FuzzySystem::parse(kSugenoFll, FuzzyFormat::fll, "sugeno")});
  out.push_back({"inline mamdani", FuzzySystem::parse(kMamdaniFll, FuzzyFormat::fll, "mamdani")});
  out.push_back({"inline minimum", FuzzySystem::parse(kMinimumFll, FuzzyFormat::fll, "minimum")});
  return out;
}

}  // namespace sptune::test
