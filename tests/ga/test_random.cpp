#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numeric>
#include <set>

#include "ga/config_error.hpp"
#include "ga/random.hpp"

namespace sptune::ga {
namespace {

TEST(GaRandom, MatchesXoshiroReferenceOutput) {
  // xoshiro256** from state {1, 2, 3, 4}: the first output is
  // rotl(2 * 5, 7) * 9 = 1280 * 9 = 11520; the state update then makes
  // s[1] = 2 ^ (3 ^ 1) = 0, so the second output is 0.
  Rng rng = Rng::from_text("xoshiro256** 0000000000000001 0000000000000002 0000000000000003 0000000000000004");
  EXPECT_EQ(rng.next(), 11520u);
  EXPECT_EQ(rng.next(), 0u);
}

TEST(GaRandom, SameSeedSameStreamDifferentSeedDifferentStream) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const auto va = a.next();
    EXPECT_EQ(va, b.next());
    EXPECT_NE(va, c.next());
  }
}

TEST(GaRandom, UniformHasMeanHalfAndVarianceOneTwelfth) {
  Rng rng(7);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // Standard error of the mean: sqrt(1/12 / n) = 6.5e-4; allow 4 of them.
  EXPECT_NEAR(mean, 0.5, 4 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(var, 1.0 / 12.0, 2e-3);
}

TEST(GaRandom, IndexIsUniformOverItsRange) {
  Rng rng(11);
  std::array<int, 7> counts{};
  const int n = 70000;
  for (int i = 0; i < n; ++i) {
    const auto k = rng.index(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  // Chi-square with 6 degrees of freedom; its 99.9% quantile is 22.46.
  double chi2 = 0.0;
  for (int c : counts) chi2 += (c - n / 7.0) * (c - n / 7.0) / (n / 7.0);
  EXPECT_LT(chi2, 22.46);
}

TEST(GaRandom, ShuffleIsAPermutation) {
  Rng rng(5);
  std::vector<std::size_t> v(50);
  std::iota(v.begin(), v.end(), std::size_t{0});
  rng.shuffle(v);
  EXPECT_EQ(std::set<std::size_t>(v.begin(), v.end()).size(), 50u);
  std::vector<std::size_t> sorted(50);
  std::iota(sorted.begin(), sorted.end(), std::size_t{0});
  EXPECT_NE(v, sorted);  // 1 / 50! chance of a false failure
}

TEST(GaRandom, TextStateRoundTripContinuesTheStream) {
  Rng a(123);
  for (int i = 0; i < 10; ++i) a.next();
  Rng b = Rng::from_text(a.to_text());
  EXPECT_EQ(a, b);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.next(), b.next());
}

TEST(GaRandom, MalformedStateTextIsRejected) {
  EXPECT_THROW(Rng::from_text(""), ConfigError);
  EXPECT_THROW(Rng::from_text("mt19937 1 2 3 4"), ConfigError);
  EXPECT_THROW(Rng::from_text("xoshiro256** 0000000000000001 0000000000000002 0000000000000003"), ConfigError);
  EXPECT_THROW(Rng::from_text("xoshiro256** 000000000000000g 0000000000000002 0000000000000003 0000000000000004"),
               ConfigError);
  EXPECT_THROW(Rng::from_text("xoshiro256** 0000000000000000 0000000000000000 0000000000000000 0000000000000000"),
               ConfigError);
  EXPECT_THROW(
      Rng::from_text("xoshiro256** 0000000000000001 0000000000000002 0000000000000003 0000000000000004 extra"),
      ConfigError);
}

TEST(GaRandom, EvaluationSeedIsAPureFunctionOfRunGenerationAndIndex) {
  EXPECT_EQ(evaluation_seed(1, 2, 3), evaluation_seed(1, 2, 3));
  std::set<std::uint64_t> seen;
  for (std::uint64_t run = 0; run < 4; ++run)
    for (std::uint64_t gen = 0; gen < 10; ++gen)
      for (std::uint64_t i = 0; i < 50; ++i) seen.insert(evaluation_seed(run, gen, i));
  EXPECT_EQ(seen.size(), 4u * 10u * 50u);
  // Swapping generation and index must not collide.
  EXPECT_NE(evaluation_seed(1, 2, 3), evaluation_seed(1, 3, 2));
}

}  // namespace
}  // namespace sptune::ga
