// Properties of the thesis' switching system (section 5.1.3): odd and
// monotone in the sliding variable, saturating at the ends.
#include <gtest/gtest.h>

#include "lib/fuzzy/compiled_fuzzy.hpp"
#include "tests/fuzzy/fuzzy_test_systems.hpp"

namespace sptune {
namespace {

FuzzySystem switching() {
  const auto path = std::filesystem::path(SPTUNE_SCENARIO_DIR) / "thesis/controllers/task_fsmc_switching.fis";
  return FuzzySystem::parse(test::read_text(path), FuzzyFormat::fis, path.string());
}

TEST(SwitchingFuzzySystem, IsOddInS) {
  const CompiledFuzzy f(switching());
  auto ws = f.workspace();
  for (int i = 0; i <= 2000; ++i) {
    const double s = -1.0 + i * 1e-3;
    EXPECT_NEAR(f.evaluate(s, ws), -f.evaluate(-s, ws), 1e-12) << "s = " << s;
  }
  EXPECT_NEAR(f.evaluate(0.0, ws), 0.0, 1e-12);
}

TEST(SwitchingFuzzySystem, IsMonotoneInS) {
  const CompiledFuzzy f(switching());
  auto ws = f.workspace();
  double previous = f.evaluate(-1.0, ws);
  for (int i = 1; i <= 20000; ++i) {
    const double s = -1.0 + i * 1e-4;
    const double y = f.evaluate(s, ws);
    EXPECT_GE(y, previous - 1e-12) << "s = " << s;
    previous = y;
  }
  EXPECT_GT(f.evaluate(1.0, ws), 0.8);  // the outermost term gives most of the range
  EXPECT_GT(f.evaluate(0.5, ws), f.evaluate(0.1, ws) + 0.2);  // and it is not flat
}

}  // namespace
}  // namespace sptune
