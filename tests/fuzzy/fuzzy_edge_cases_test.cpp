// Edge cases of the fuzzy loaders, the evaluator and the tuning genes: each
// was a way to crash, read out of bounds or give a silently different
// answer, and is now refused with an InputError or handled as fuzzylite does.
#include <fl/Headers.h>
#include <gtest/gtest.h>

#include <cmath>

#include "lib/config/input_error.hpp"
#include "lib/fuzzy/compiled_fuzzy.hpp"
#include "lib/fuzzy/fuzzy_tuning.hpp"
#include "tests/fuzzy/fuzzy_test_systems.hpp"

namespace sptune {
namespace {

std::string shipped(const char* name) {
  return test::read_text(std::filesystem::path(SPTUNE_SCENARIO_DIR) / "thesis/controllers" / name);
}

std::string edited(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return pos == std::string::npos ? text : text.replace(pos, from.size(), to);
}

std::string refusal(const std::string& text, FuzzyFormat f) {
  try {
    (void)FuzzySystem::parse(text, f, "edge");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kOneInFll = R"(Engine: one
InputVariable: s
  enabled: true
  range: -1.0 1.0
  lock-range: false
  term: n Triangle -2.0 -1.0 0.0
  term: p Triangle 0.0 1.0 2.0
OutputVariable: u
  enabled: true
  range: 0.0 1.0
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: 0.5
  lock-previous: false
  term: near Triangle 0.2 0.5 0.8
  term: far Triangle 1e10 2e10 3e10
RuleBlock: rules
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if s is n then u is near
  rule: if s is p then u is far
)";

TEST(FuzzyEdgeCases, BreakpointsOfAFisCentroidOutputKeepTheUniverseEnds) {
  // The output is held over [-1.01, 1.01]; its universe is [-1, 1], so the
  // vertices at +-1 stay and the base weights are those of the input.
  const auto sys = FuzzySystem::parse(shipped("task_fsmc_switching.fis"), FuzzyFormat::fis, "sw");
  const FuzzyBreakpoints s(sys, "S", true, "s"), u(sys, "U", true, "u");
  ASSERT_EQ(u.weight_count(), s.weight_count());
  EXPECT_EQ(u.weights(), s.weights());
  const FuzzySystem same = u.apply(sys, u.weights());
  const auto* pb = dynamic_cast<const fl::Triangle*>(same.engine().getOutputVariable(0)->getTerm("PB"));
  ASSERT_NE(pb, nullptr);
  EXPECT_DOUBLE_EQ(pb->getVertexB(), 1.0);
  FuzzyReference a(sys), b(same);
  for (double x : {-0.9, -0.3, 0.1, 0.55, 0.99}) {
    double ya = 0, yb = 0;
    a.process(std::span<const double>(&x, 1), std::span<double>(&ya, 1));
    b.process(std::span<const double>(&x, 1), std::span<double>(&yb, 1));
    EXPECT_NEAR(ya, yb, 1e-12) << x;
  }
}

TEST(FuzzyEdgeCases, SymmetricBreakpointsNeedEveryVertexMirrored) {
  // Only the outer (fixed) vertex of PB differs: not symmetric.
  const std::string fis = edited(shipped("task_fsmc_switching.fis"), "MF7='PB':'trimf',[0.6666666666666666 1 1.3333333333333333]",
                                 "MF7='PB':'trimf',[0.6666666666666666 1 1.2]");
  const auto sys = FuzzySystem::parse(fis, FuzzyFormat::fis, "sw");
  EXPECT_THROW(FuzzyBreakpoints(sys, "S", true, "s"), InputError);
  EXPECT_NO_THROW(FuzzyBreakpoints(sys, "S", false, "s"));
}

TEST(FuzzyEdgeCases, ATermFarOutsideTheRangeIsSkippedLikeFuzzyliteDoes) {
  const auto sys = FuzzySystem::parse(kOneInFll, FuzzyFormat::fll, "one");
  const CompiledFuzzy c(sys);
  auto ws = c.workspace();
  FuzzyReference ref(sys);
  for (double x : {-0.7, -0.2, 0.0, 0.3, 0.9}) {
    double y = 0;
    ref.process(std::span<const double>(&x, 1), std::span<double>(&y, 1));
    const double z = c.evaluate(x, ws);
    if (std::isnan(y)) {
      EXPECT_TRUE(std::isnan(z)) << x;
    } else {
      EXPECT_NEAR(z, y, 1e-9) << x;
    }
  }
}

TEST(FuzzyEdgeCases, WrittenNumbersReadBackToTheSameDouble) {
  const double v = std::nextafter(0.01, 1.0);  // fixed 17 decimals would print it as 0.01
  const std::string fll = edited(kOneInFll, "term: near Triangle 0.2 0.5 0.8", "term: near Triangle 0.2 0.5 0.8") ;
  auto engine = FuzzySystem::parse(fll, FuzzyFormat::fll, "one").clone_engine();
  dynamic_cast<fl::Triangle*>(engine->getOutputVariable(0)->getTerm("near"))->setVertexA(v);
  const FuzzySystem sys = FuzzySystem::from_engine(std::move(engine), "one");
  for (const auto& [text, format] : {std::pair{sys.to_fll(), FuzzyFormat::fll}}) {
    const auto back = FuzzySystem::parse(text, format, "back");
    EXPECT_EQ(dynamic_cast<const fl::Triangle*>(back.engine().getOutputVariable(0)->getTerm("near"))->getVertexA(), v);
  }
}

TEST(FuzzyEdgeCases, TermsTheEvaluatorCannotTakeAreRefused) {
  const std::string fll = kOneInFll;
  EXPECT_NE(refusal(edited(fll, "term: near Triangle 0.2 0.5 0.8", "term: near Triangle 0.2 0.8 0.5"), FuzzyFormat::fll)
                .find("increasing order"),
            std::string::npos);
  EXPECT_NE(refusal(edited(fll, "term: near Triangle 0.2 0.5 0.8", "term: near Triangle 0.2 nan 0.8"), FuzzyFormat::fll)
                .find("NaN"),
            std::string::npos);
  EXPECT_NE(refusal(edited(fll, "term: n Triangle -2.0 -1.0 0.0", "term: n Gaussian 0.0 0.0"), FuzzyFormat::fll)
                .find("standard deviation > 0"),
            std::string::npos);
  EXPECT_NE(refusal(edited(fll, "Centroid 100", "Centroid 2000000000"), FuzzyFormat::fll).find("resolution must be in"),
            std::string::npos);
  EXPECT_NE(refusal(edited(fll, "conjunction: Minimum", "conjunction: none") + "  rule: if s is n and s is p then u is near\n",
                    FuzzyFormat::fll)
                .find("has no conjunction"),
            std::string::npos);
  // A Linear term with fewer coefficients than inputs is refused, naming its line.
  const std::string sugeno = edited(test::kSugenoFll, "term: l1 Linear 2.0 -1.0 0.5", "term: l1 Linear 2.0");
  EXPECT_NE(refusal(sugeno, FuzzyFormat::fll).find("line 25: Linear takes 2 or 3 coefficients"), std::string::npos)
      << refusal(sugeno, FuzzyFormat::fll);
  // FLL may give the outputs before the inputs: a Linear term there is
  // counted against every input.
  std::string outputs_first = test::kSugenoFll;
  const auto out_at = outputs_first.find("OutputVariable: y"), rules_at = outputs_first.find("RuleBlock:");
  const std::string outputs = outputs_first.substr(out_at, rules_at - out_at);
  outputs_first.erase(out_at, rules_at - out_at);
  outputs_first.insert(outputs_first.find("InputVariable: a"), outputs);
  EXPECT_EQ(refusal(outputs_first, FuzzyFormat::fll), "");
}

TEST(FuzzyEdgeCases, FisCountsAndSectionsAreChecked) {
  const std::string fis = shipped("task_fsmc_switching.fis");
  EXPECT_NE(refusal(edited(fis, "NumInputs=1", "NumInputs=1e10"), FuzzyFormat::fis).find("positive integer"),
            std::string::npos);
  EXPECT_NE(refusal(edited(fis, "[Input1]", "[Input1e300]"), FuzzyFormat::fis).find("[InputN]"), std::string::npos);
  EXPECT_NE(refusal(edited(fis, "1, 1 (1) : 1", "1e20, 1 (1) : 1"), FuzzyFormat::fis).find("term index"),
            std::string::npos);
  EXPECT_NE(refusal(edited(fis, "[Output1]", "[Input1]"), FuzzyFormat::fis).find("appears twice"), std::string::npos);
}

TEST(FuzzyEdgeCases, UnknownMethodNamesAreRefusedBeforeFuzzyliteBuildsAnything) {
  // fuzzylite's importers leak the norms they built when a later method name
  // or parameter is wrong (found by tests/fuzz, corpus regression-fis-*,
  // regression-fll-*): these are refused first, naming the line. The ASan
  // suite's leak check fails this test if any reaches fuzzylite again.
  const std::string fis = shipped("ch7_fsmc_switching.fis");
  EXPECT_NE(refusal(edited(fis, "AggMethod='max'", "AggMethod='nope'"), FuzzyFormat::fis).find("unknown AggMethod 'nope'"),
            std::string::npos);
  EXPECT_NE(refusal(edited(fis, "ImpMethod='min'", "ImpMethod='max'"), FuzzyFormat::fis).find("unknown ImpMethod"),
            std::string::npos);
  EXPECT_NE(refusal(edited(fis, "DefuzzMethod='centroid'", "DefuzzMethod='middle'"), FuzzyFormat::fis)
                .find("unknown DefuzzMethod"),
            std::string::npos);
  EXPECT_EQ(refusal(edited(fis, "AndMethod='min'", "AndMethod='prod'"), FuzzyFormat::fis), "");
  const std::string fll = kOneInFll;
  EXPECT_NE(refusal(edited(fll, "Centroid 100", "Centroid 10conjunction1"), FuzzyFormat::fll)
                .find("defuzzifier takes a name and a resolution or a type"),
            std::string::npos);
  EXPECT_NE(refusal(edited(fll, "conjunction: Minimum", "conjunction: Minimal"), FuzzyFormat::fll)
                .find("unknown conjunction \"Minimal\""),
            std::string::npos);
  EXPECT_NE(refusal(edited(fll, "conjunction: Minimum", "conjunction: Minimum 3"), FuzzyFormat::fll)
                .find("takes a name only"),
            std::string::npos);
}

TEST(FuzzyEdgeCases, VariablesOfOneNameAreRefused) {
  // Found by fuzzing: an input and an output both named U made the rules
  // ambiguous, and the evaluator and fuzzylite read them differently.
  const std::string fis = edited(shipped("task_fsmc_switching.fis"), "Name='S'", "Name='U'");
  EXPECT_NE(refusal(fis, FuzzyFormat::fis).find("two variables are named \"U\""), std::string::npos)
      << refusal(fis, FuzzyFormat::fis);
}

TEST(FuzzyEdgeCases, ARuleFisCannotSayIsAnInputErrorWhenWriting) {
  // and and or in one rule: fuzzylite's .fis writer refuses it.
  const std::string fll = edited(test::kMamdaniFll, "rule: if e is p then u is p", "rule: if e is p and d is n or e is z then u is p");
  const auto sys = FuzzySystem::parse(fll, FuzzyFormat::fll, "mixed");
  EXPECT_THROW((void)sys.to_fis(), InputError);
  // A rule that tests one input twice is written with the first test only: named.
  const auto twice = FuzzySystem::parse(
      edited(test::kMamdaniFll, "rule: if e is p then u is p", "rule: if e is p or e is n then u is p"), FuzzyFormat::fll,
      "twice");
  bool named = false;
  for (const auto& n : twice.fis_differences()) named = named || n.find("tests \"e\" twice") != std::string::npos;
  EXPECT_TRUE(named);
}

}  // namespace
}  // namespace sptune
