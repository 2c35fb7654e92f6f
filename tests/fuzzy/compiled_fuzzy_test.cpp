// The compiled evaluator against fuzzylite's own Engine::process(), on every
// system shipped under scenarios/ and on inline systems covering the rest of
// what it supports: 10^5 inputs each, a third at the edges (the range ends,
// every term vertex, and points within fuzzylite's 1e-6 comparison tolerance
// of them), a sixth outside the range.
#include <fl/Headers.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "lib/fuzzy/compiled_fuzzy.hpp"
#include "tests/fuzzy/fuzzy_test_systems.hpp"

namespace sptune {
namespace {

// The values where an input's terms change shape, and the range ends.
std::vector<double> edges_of(const fl::InputVariable& v) {
  std::vector<double> out = {v.getMinimum(), v.getMaximum()};
  for (const fl::Term* t : v.terms()) {
    std::istringstream in(t->parameters());
    for (double x; in >> x;) out.push_back(x);
  }
  return out;
}

double draw(std::mt19937_64& rng, const fl::InputVariable& v, const std::vector<double>& edges) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double lo = v.getMinimum(), hi = v.getMaximum(), w = hi - lo;
  const double kind = u(rng);
  if (kind < 1.0 / 3.0) {
    const double e = edges[std::uniform_int_distribution<std::size_t>(0, edges.size() - 1)(rng)];
    static const double offsets[] = {0.0, 1e-7, -1e-7, 9.9e-7, -9.9e-7, 1e-6, -1e-6, 1.1e-6, -1.1e-6, 1e-12, -1e-12};
    return e + offsets[std::uniform_int_distribution<std::size_t>(0, std::size(offsets) - 1)(rng)];
  }
  if (kind < 0.5) return u(rng) < 0.5 ? lo - w * u(rng) : hi + w * u(rng);  // outside the range
  return lo + w * u(rng);
}

void expect_same(double compiled, double reference, const std::string& what) {
  if (std::isnan(reference)) {
    EXPECT_TRUE(std::isnan(compiled)) << what << ": fuzzylite NaN, compiled " << compiled;
  } else {
    EXPECT_NEAR(compiled, reference, 1e-9) << what;
  }
}

TEST(CompiledFuzzy, EqualsFuzzyliteProcessOnEveryShippedAndTestSystem) {
  const auto systems = test::all_test_systems();
  ASSERT_GE(systems.size(), 4u);  // two shipped thesis systems at least, plus the inline ones
  constexpr int kSamples = 100000;
  for (const auto& [name, system] : systems) {
    SCOPED_TRACE(name);
    const CompiledFuzzy compiled(system);
    auto ws = compiled.workspace();
    FuzzyReference reference(system);
    std::mt19937_64 rng(12345);
    std::vector<std::vector<double>> edges;
    for (std::size_t i = 0; i < system.input_count(); ++i) edges.push_back(edges_of(*system.engine().getInputVariable(i)));
    std::vector<double> in(system.input_count()), a(system.output_count()), b(system.output_count());
    int failures = 0, nan_outputs = 0;
    for (int k = 0; k < kSamples && failures < 10; ++k) {
      for (std::size_t i = 0; i < in.size(); ++i) in[i] = draw(rng, *system.engine().getInputVariable(i), edges[i]);
      compiled.evaluate(in, a, ws);
      reference.process(in, b);
      for (std::size_t o = 0; o < a.size(); ++o) {
        nan_outputs += std::isnan(b[o]);
        const bool same = std::isnan(b[o]) ? std::isnan(a[o]) : std::abs(a[o] - b[o]) <= 1e-9;
        if (!same) {
          ++failures;
          std::ostringstream what;
          what.precision(17);
          what << "sample " << k << " output " << o << " inputs";
          for (double x : in) what << " " << x;
          expect_same(a[o], b[o], what.str());
        }
      }
    }
    EXPECT_EQ(failures, 0);
    EXPECT_LT(nan_outputs, kSamples / 10) << "too few defined outputs for the comparison to mean much";
  }
}

// More rules than one 64-bit word of the rule mask holds: a 9 x 9 grid of
// Minimum conjunctions.
TEST(CompiledFuzzy, AGridOfEightyOneRulesEqualsFuzzylite) {
  std::ostringstream fll;
  fll.precision(17);
  fll << "Engine: grid\n";
  for (const char* name : {"a", "b"}) {
    fll << "InputVariable: " << name << "\n  enabled: true\n  range: -1.0 1.0\n  lock-range: false\n";
    for (int k = 0; k < 9; ++k) fll << "  term: t" << k << " Triangle " << -1.25 + 0.25 * k << " " << -1.0 + 0.25 * k << " " << -0.75 + 0.25 * k << "\n";
  }
  fll << "OutputVariable: y\n  enabled: true\n  range: -1.0 1.0\n  lock-range: false\n  aggregation: Maximum\n"
         "  defuzzifier: Centroid 100\n  default: nan\n  lock-previous: false\n";
  for (int k = 0; k < 9; ++k) fll << "  term: t" << k << " Triangle " << -1.25 + 0.25 * k << " " << -1.0 + 0.25 * k << " " << -0.75 + 0.25 * k << "\n";
  fll << "RuleBlock: rules\n  enabled: true\n  conjunction: Minimum\n  disjunction: Maximum\n  implication: Minimum\n  activation: General\n";
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j) fll << "  rule: if a is t" << i << " and b is t" << j << " then y is t" << (i + j) / 2 << "\n";
  const auto system = FuzzySystem::parse(fll.str(), FuzzyFormat::fll, "grid");
  const CompiledFuzzy compiled(system);
  auto ws = compiled.workspace();
  FuzzyReference reference(system);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int failures = 0;
  for (int k = 0; k < 20000 && failures < 10; ++k) {
    const double in[2] = {u(rng), u(rng)};
    double a[1] = {0.0}, b[1] = {0.0};
    compiled.evaluate(in, a, ws);
    reference.process(in, b);
    if (!(std::abs(a[0] - b[0]) <= 1e-9)) {
      ++failures;
      ADD_FAILURE() << in[0] << " " << in[1] << ": compiled " << a[0] << ", fuzzylite " << b[0];
    }
  }
  EXPECT_EQ(failures, 0);
}

TEST(CompiledFuzzy, NanInputGivesNanOutputs) {
  const auto system = FuzzySystem::parse(test::kMamdaniFll, FuzzyFormat::fll, "m");
  const CompiledFuzzy compiled(system);
  auto ws = compiled.workspace();
  const double in[2] = {std::nan(""), 0.0};
  double out[1] = {0.0};
  compiled.evaluate(in, out, ws);
  EXPECT_TRUE(std::isnan(out[0]));
}

}  // namespace
}  // namespace sptune
