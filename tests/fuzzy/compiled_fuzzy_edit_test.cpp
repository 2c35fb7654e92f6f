// A design's fuzzy genes edit the compiled evaluator directly. The edited
// evaluator must compute exactly what the edited system does after the text
// round trip the outputs make (FLL written with 17 digits, read back by
// fuzzylite, compiled): bit for bit, on every shipped and test system.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fuzzy_test_systems.hpp"
#include "lib/config/input_error.hpp"
#include "lib/fuzzy/compiled_fuzzy.hpp"
#include "lib/fuzzy/fuzzy_tuning.hpp"

namespace sptune {
namespace {

CompiledFuzzy through_text(const FuzzySystem& s) {
  return CompiledFuzzy(FuzzySystem::parse(s.to_fll(), FuzzyFormat::fll, "edited"));
}

// Bitwise equal outputs (NaN equal to NaN) on random inputs over (and a
// little beyond) the input ranges; returns the number of inputs compared.
int expect_identical(const CompiledFuzzy& a, const CompiledFuzzy& b, std::mt19937_64& rng) {
  auto wa = a.workspace();
  auto wb = b.workspace();
  std::vector<double> in(a.input_count()), ya(a.output_count()), yb(b.output_count());
  int mismatches = 0;
  constexpr int kInputs = 2000;
  for (int k = 0; k < kInputs; ++k) {
    for (std::size_t i = 0; i < in.size(); ++i) {
      const FuzzyRange r = a.input_range(i);
      std::uniform_real_distribution<double> u(r.min - 0.1 * (r.max - r.min), r.max + 0.1 * (r.max - r.min));
      in[i] = u(rng);
    }
    a.evaluate(in, ya, wa);
    b.evaluate(in, yb, wb);
    for (std::size_t o = 0; o < ya.size(); ++o)
      if (!(ya[o] == yb[o] || (std::isnan(ya[o]) && std::isnan(yb[o])))) ++mismatches;
  }
  EXPECT_EQ(mismatches, 0);
  return kInputs;
}

TEST(CompiledFuzzyEdit, BreakpointsEqualTheEditedSystemReadBackFromText) {
  std::mt19937_64 rng(7);
  int variables = 0;
  for (const auto& [name, system] : test::all_test_systems()) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < system.input_count(); ++i) names.push_back(system.input_name(i));
    for (std::size_t i = 0; i < system.output_count(); ++i) names.push_back(system.output_name(i));
    for (const std::string& v : names)
      for (bool symmetric : {false, true}) {
        SCOPED_TRACE(name + " " + v + (symmetric ? " symmetric" : ""));
        std::optional<FuzzyBreakpoints> bp;
        try {
          bp.emplace(system, v, symmetric, "test");
        } catch (const InputError&) {
          continue;  // nothing to move, or not symmetric
        }
        ++variables;
        const CompiledFuzzy base(system);
        for (int trial = 0; trial < 5; ++trial) {
          std::vector<double> w(bp->weight_count());
          std::uniform_real_distribution<double> u(0.2, 5.0);
          for (double& x : w) x = u(rng);
          CompiledFuzzy edited = base;
          bp->apply(edited, w);
          expect_identical(edited, through_text(bp->apply(system, w)), rng);
        }
      }
  }
  EXPECT_GE(variables, 4) << "too few variables with moving breakpoints for the comparison to mean much";
}

TEST(CompiledFuzzyEdit, RuleConclusionsEqualTheEditedSystemReadBackFromText) {
  std::mt19937_64 rng(11);
  int systems = 0;
  for (const auto& [name, system] : test::all_test_systems()) {
    SCOPED_TRACE(name);
    const FuzzyRuleConclusions rules(system, "test");
    ++systems;
    const CompiledFuzzy base(system);
    ASSERT_EQ(base.conclusion_count(), rules.count());
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<double> idx(rules.count());
      for (std::size_t k = 0; k < idx.size(); ++k) {
        ASSERT_EQ(base.conclusion_term_count(k), rules.term_counts()[k]);
        std::uniform_int_distribution<int> u(0, static_cast<int>(rules.term_counts()[k]) - 1);
        idx[k] = u(rng);
      }
      CompiledFuzzy edited = base;
      rules.apply(edited, idx);
      expect_identical(edited, through_text(rules.apply(system, idx)), rng);
    }
  }
  EXPECT_GE(systems, 4);
}

TEST(CompiledFuzzyEdit, AnEditChangesTheOutputAndLeavesTheBaseAlone) {
  const auto systems = test::all_test_systems();
  const FuzzySystem& system = systems.front().system;
  const FuzzyRuleConclusions rules(system, "test");
  const CompiledFuzzy base(system);
  CompiledFuzzy edited = base;
  std::vector<double> idx(rules.count(), 0.0);  // every rule concludes the first term
  rules.apply(edited, idx);
  std::mt19937_64 rng(3);
  auto wa = base.workspace();
  auto wb = edited.workspace();
  std::vector<double> in(base.input_count()), ya(base.output_count()), yb(base.output_count());
  int differ = 0;
  for (int k = 0; k < 200; ++k) {
    for (std::size_t i = 0; i < in.size(); ++i) {
      const FuzzyRange r = base.input_range(i);
      in[i] = std::uniform_real_distribution<double>(r.min, r.max)(rng);
    }
    base.evaluate(in, ya, wa);
    edited.evaluate(in, yb, wb);
    differ += ya[0] != yb[0];
  }
  EXPECT_GT(differ, 0) << "the edit had no effect";
  CompiledFuzzy again(system);
  expect_identical(base, again, rng);  // the copy edited, the base not
}

}  // namespace
}  // namespace sptune
