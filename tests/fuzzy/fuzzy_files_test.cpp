// Reading and writing fuzzy systems: .fis/.fll round trips through sptune and
// through a fresh fuzzylite engine, MATLAB's meaning of a .fis file, and the
// errors for bad files (file, line, what was expected).
#include <fl/Headers.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lib/config/input_error.hpp"
#include "lib/fuzzy/compiled_fuzzy.hpp"
#include "tests/fuzzy/fuzzy_test_systems.hpp"

namespace sptune {
namespace {

// Outputs of two systems on the same random inputs (inside and around the
// ranges) agree to 1e-9; both NaN counts as agreeing.
void expect_same_outputs(const FuzzySystem& a, const FuzzySystem& b, int samples = 2000) {
  ASSERT_EQ(a.input_count(), b.input_count());
  ASSERT_EQ(a.output_count(), b.output_count());
  FuzzyReference ra(a), rb(b);
  std::mt19937_64 rng(7);
  std::vector<double> in(a.input_count()), ya(a.output_count()), yb(b.output_count());
  for (int k = 0; k < samples; ++k) {
    for (std::size_t i = 0; i < in.size(); ++i) {
      const auto r = a.input_range(i);
      const double w = r.max - r.min;
      in[i] = std::uniform_real_distribution<double>(r.min - 0.2 * w, r.max + 0.2 * w)(rng);
    }
    ra.process(in, ya);
    rb.process(in, yb);
    for (std::size_t o = 0; o < ya.size(); ++o) {
      if (std::isnan(ya[o])) {
        EXPECT_TRUE(std::isnan(yb[o]));
      } else {
        ASSERT_NEAR(ya[o], yb[o], 1e-9) << "sample " << k;
      }
    }
  }
}

std::string shipped(const char* name) {
  return test::read_text(std::filesystem::path(SPTUNE_SCENARIO_DIR) / "thesis/controllers" / name);
}

TEST(FuzzyFiles, FisRoundTripThroughSptuneAndFuzzylite) {
  for (const char* name : {"task_fsmc_switching.fis", "fuzzy_pid_tuner.fis"}) {
    SCOPED_TRACE(name);
    const auto original = FuzzySystem::parse(shipped(name), FuzzyFormat::fis, name);
    // .fis -> sptune -> .fis -> sptune
    const auto via_fis = FuzzySystem::parse(original.to_fis(), FuzzyFormat::fis, "written.fis");
    expect_same_outputs(original, via_fis);
    // .fis -> sptune -> .fll -> sptune
    const auto via_fll = FuzzySystem::parse(original.to_fll(), FuzzyFormat::fll, "written.fll");
    expect_same_outputs(original, via_fll);
    // .fll read by fuzzylite itself, with nothing of sptune in between.
    std::unique_ptr<fl::Engine> plain(fl::FllImporter().fromString(original.to_fll()));
    const auto plain_system = FuzzySystem::from_engine(std::move(plain), "fuzzylite");
    expect_same_outputs(original, plain_system);
    EXPECT_TRUE(original.fis_differences().empty());
  }
}

TEST(FuzzyFiles, ShippedFllIsItsFisInFuzzylitesLanguage) {
  for (const char* name : {"task_fsmc_switching", "fuzzy_pid_tuner"}) {
    SCOPED_TRACE(name);
    const auto fis = FuzzySystem::parse(shipped((std::string(name) + ".fis").c_str()), FuzzyFormat::fis, "fis");
    const auto fll = FuzzySystem::parse(shipped((std::string(name) + ".fll").c_str()), FuzzyFormat::fll, "fll");
    expect_same_outputs(fis, fll);
  }
}

TEST(FuzzyFiles, FllRoundTripKeepsEveryFeature) {
  for (const char* text : {test::kSugenoFll, test::kMamdaniFll}) {
    const auto original = FuzzySystem::parse(text, FuzzyFormat::fll, "inline");
    expect_same_outputs(original, FuzzySystem::parse(original.to_fll(), FuzzyFormat::fll, "written.fll"));
  }
}

// MATLAB: centroid = sum(x mu(x)) / sum(mu(x)) over linspace(min, max, 101).
TEST(FuzzyFiles, FisCentroidIsMatlabs101PointRule) {
  const auto sys = FuzzySystem::parse(shipped("task_fsmc_switching.fis"), FuzzyFormat::fis, "sw");
  FuzzyReference ref(sys);
  for (double s : {-0.9, -0.41, 0.05, 0.2, 0.5, 0.77}) {
    // Two rules fire: the terms whose peaks bracket s, with degrees from the
    // input triangles; output terms are the same triangles.
    auto tri = [](double x, double a, double b, double c) {
      if (x <= a || x >= c) return 0.0;
      return x < b ? (x - a) / (b - a) : (c - x) / (c - b);
    };
    const double step = 1.0 / 3.0;
    double num = 0, den = 0;
    for (int i = 0; i <= 100; ++i) {
      const double x = -1.0 + 2.0 * i / 100.0;
      double mu = 0;
      for (int t = 0; t < 7; ++t) {
        const double peak = -1.0 + t * step;
        const double degree = tri(s, peak - step, peak, peak + step);
        mu = std::max(mu, std::min(degree, tri(x, peak - step, peak, peak + step)));
      }
      num += x * mu;
      den += mu;
    }
    double y = 0;
    ref.process(std::span<const double>(&s, 1), std::span<double>(&y, 1));
    EXPECT_NEAR(y, num / den, 1e-12) << "s = " << s;
  }
}

TEST(FuzzyFiles, FisWithNoRuleFiredGivesTheRangeMiddle) {
  const char* fis = R"([System]
Name='gap'
Type='mamdani'
NumInputs=1
NumOutputs=1
NumRules=1
AndMethod='min'
OrMethod='max'
ImpMethod='min'
AggMethod='max'
DefuzzMethod='centroid'

[Input1]
Name='x'
Range=[0 10]
NumMFs=1
MF1='low':'trimf',[0 1 2]

[Output1]
Name='y'
Range=[2 6]
NumMFs=1
MF1='a':'trimf',[2 3 4]

[Rules]
1, 1 (1) : 1
)";
  const auto sys = FuzzySystem::parse(fis, FuzzyFormat::fis, "gap.fis");
  const CompiledFuzzy compiled(sys);
  auto ws = compiled.workspace();
  EXPECT_DOUBLE_EQ(compiled.evaluate(7.0, ws), 4.0);  // no rule fires at x = 7
  EXPECT_NEAR(compiled.evaluate(1.0, ws), 3.0, 1e-12);
}

TEST(FuzzyFiles, FisRuleWeightsKeepEveryDigit) {
  // fuzzylite's .fis reader passes weights through text at its 3 default
  // decimals; sptune reads 0.12345 as 0.12345.
  std::string fis = shipped("task_fsmc_switching.fis");
  const std::string from = "4, 4 (1) : 1";
  fis.replace(fis.find(from), from.size(), "4, 4 (0.12345) : 1");
  const auto sys = FuzzySystem::parse(fis, FuzzyFormat::fis, "w.fis");
  EXPECT_DOUBLE_EQ(sys.engine().getRuleBlock(0)->getRule(3)->getWeight(), 0.12345);
  const auto again = FuzzySystem::parse(sys.to_fis(), FuzzyFormat::fis, "again.fis");
  EXPECT_DOUBLE_EQ(again.engine().getRuleBlock(0)->getRule(3)->getWeight(), 0.12345);
}

TEST(FuzzyFiles, WrittenFisNamesEveryDifferenceFromFuzzyliteMeaning) {
  // An FLL system with a 57-point centroid, an off-middle default and
  // clamped ranges cannot be said in .fis: each difference is named.
  const auto sys = FuzzySystem::parse(test::kMamdaniFll, FuzzyFormat::fll, "m");
  const auto notes = sys.fis_differences();
  auto has = [&](const std::string& needle) {
    for (const auto& n : notes)
      if (n.find(needle) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has("57 cell midpoints"));
  EXPECT_TRUE(has("no rule fired"));
  EXPECT_TRUE(has("input \"d\" is clamped"));
}

// --- bad files ---------------------------------------------------------

std::string expect_input_error(const std::string& text, FuzzyFormat format) {
  try {
    (void)FuzzySystem::parse(text, format, "bad.file");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

std::size_t line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  if (pos == std::string::npos) return 0;
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

TEST(FuzzyFiles, BadFisNamesFileLineAndWhatWasExpected) {
  const std::string good = shipped("fuzzy_pid_tuner.fis");
  const std::size_t mf_line = line_of(good, "MF2='NS':'trimf',[-1 -0.5 0]");
  ASSERT_GT(mf_line, 0u);
  const std::string line = "line " + std::to_string(mf_line) + ":";

  std::string msg = expect_input_error(replaced(good, "MF2='NS':'trimf',[-1 -0.5 0]", "MF2='NS':'bellmf',[-1 -0.5 0]"),
                                       FuzzyFormat::fis);
  EXPECT_NE(msg.find("bad.file"), std::string::npos) << msg;
  EXPECT_NE(msg.find(line), std::string::npos) << msg;
  EXPECT_NE(msg.find("'bellmf'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("trimf"), std::string::npos) << msg;  // the list of what is expected

  msg = expect_input_error(replaced(good, "MF2='NS':'trimf',[-1 -0.5 0]", "MF2='NS':'trimf',[-1 -0.5]"), FuzzyFormat::fis);
  EXPECT_NE(msg.find(line), std::string::npos) << msg;
  EXPECT_NE(msg.find("takes 3 parameters, got 2"), std::string::npos) << msg;

  const std::size_t rule_line = line_of(good, "1 1, 1 (1) : 1");
  msg = expect_input_error(replaced(good, "1 1, 1 (1) : 1", "1 6, 1 (1) : 1"), FuzzyFormat::fis);
  EXPECT_NE(msg.find("line " + std::to_string(rule_line) + ":"), std::string::npos) << msg;
  EXPECT_NE(msg.find("term index 6"), std::string::npos) << msg;

  msg = expect_input_error(replaced(good, "1 1, 1 (1) : 1", "1, 1 (1) : 1"), FuzzyFormat::fis);
  EXPECT_NE(msg.find("expected NumInputs = 2"), std::string::npos) << msg;
}

TEST(FuzzyFiles, BadFllNamesFileLineAndWhatWasExpected) {
  const std::string good = test::kMamdaniFll;
  const std::size_t term_line = line_of(good, "term: p Triangle 0.0 0.7 1.2");
  std::string msg = expect_input_error(replaced(good, "term: p Triangle 0.0 0.7 1.2", "term: p Bell 0.0 0.7 1.2"),
                                       FuzzyFormat::fll);
  EXPECT_NE(msg.find("line " + std::to_string(term_line) + ":"), std::string::npos) << msg;
  EXPECT_NE(msg.find("\"Bell\""), std::string::npos) << msg;

  msg = expect_input_error(replaced(good, "term: p Triangle 0.0 0.7 1.2", "term: p Triangle 0.0 0.7"), FuzzyFormat::fll);
  EXPECT_NE(msg.find("Triangle takes 3 parameters"), std::string::npos) << msg;

  const std::size_t rule_line = line_of(good, "rule: if e is p then u is p");
  msg = expect_input_error(replaced(good, "rule: if e is p then u is p", "rule: if q is p then u is p"), FuzzyFormat::fll);
  EXPECT_NE(msg.find("line " + std::to_string(rule_line) + ":"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown variable \"q\""), std::string::npos) << msg;

  msg = expect_input_error(replaced(good, "rule: if e is p then u is p", "rule: if e is pp then u is p"), FuzzyFormat::fll);
  EXPECT_NE(msg.find("unknown term \"pp\""), std::string::npos) << msg;
}

TEST(FuzzyFiles, UnsupportedFeaturesAreRefusedWhenLoading) {
  const std::string good = test::kMamdaniFll;
  auto msg = expect_input_error(replaced(good, "defuzzifier: Centroid 57", "defuzzifier: Bisector 57"), FuzzyFormat::fll);
  EXPECT_NE(msg.find("Bisector is not supported"), std::string::npos) << msg;
  msg = expect_input_error(replaced(good, "lock-previous: false", "lock-previous: true"), FuzzyFormat::fll);
  EXPECT_NE(msg.find("lock-previous"), std::string::npos) << msg;
  msg = expect_input_error(replaced(good, "rule: if e is p then u is p", "rule: if e is very p then u is p"), FuzzyFormat::fll);
  EXPECT_NE(msg.find("hedges are not supported"), std::string::npos) << msg;
}

}  // namespace
}  // namespace sptune
