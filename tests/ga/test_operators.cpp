#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ga/polynomial_mutation.hpp"
#include "ga/sbx_crossover.hpp"

namespace sptune::ga {
namespace {

// Moments of the SBX spread factor beta = |c2 - c1| / |p2 - p1| without
// bounds: density 0.5 (eta+1) beta^eta on [0,1] and 0.5 (eta+1) beta^-(eta+2)
// beyond, so P(beta <= 1) = 1/2,
//   E[beta]   = 0.5 (eta+1)/(eta+2) + 0.5 (eta+1)/eta,
//   E[beta^2] = 0.5 (eta+1)/(eta+3) + 0.5 (eta+1)/(eta-1).
TEST(GaOperators, SbxSpreadFactorHasTheoreticalDistribution) {
  const double eta = 20.0;
  // Bounds far away: the bounded form's correction is below double precision.
  const SearchSpace space({Gene{-1000.0, 1000.0}});
  Rng rng(2024);
  const std::vector<double> p1 = {0.4}, p2 = {0.6};
  std::vector<double> c1(1), c2(1);
  int crossed = 0, below_one = 0;
  double sum = 0.0, sum2 = 0.0, child_sum = 0.0;
  const int trials = 200000;
  for (int t = 0; t < trials; ++t) {
    sbx_crossover(space, 1.0, eta, p1, p2, c1, c2, rng);
    if (c1[0] == p1[0] && c2[0] == p2[0]) continue;  // gene not crossed (probability 1/2)
    ++crossed;
    child_sum += c1[0];
    EXPECT_NEAR(0.5 * (c1[0] + c2[0]), 0.5, 1e-12);  // children centred on the parents
    const double beta = std::fabs(c2[0] - c1[0]) / 0.2;
    below_one += beta <= 1.0;
    sum += beta;
    sum2 += beta * beta;
  }
  const double mean = 0.5 * (eta + 1) / (eta + 2) + 0.5 * (eta + 1) / eta;  // 1.0022727
  const double second = 0.5 * (eta + 1) / (eta + 3) + 0.5 * (eta + 1) / (eta - 1);
  const double sd = std::sqrt(second - mean * mean);  // 0.06784
  const double n = crossed;
  EXPECT_NEAR(crossed / double(trials), 0.5, 4 * std::sqrt(0.25 / trials));
  EXPECT_NEAR(below_one / n, 0.5, 4 * std::sqrt(0.25 / n));
  EXPECT_NEAR(sum / n, mean, 4 * sd / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n - (sum / n) * (sum / n)), sd, 0.02 * sd);
  // Swapping crossed children at random makes child 1 unbiased too; its
  // spread is about sd * gap / 2 ~ 0.1 around the parents' mean.
  EXPECT_NEAR(child_sum / n, 0.5, 4 * 0.1 / std::sqrt(n));
}

TEST(GaOperators, SbxChildrenStayInBoundsNearTheBounds) {
  // Small eta spreads children widely; parents hug the bounds.
  const SearchSpace space({Gene{0.0, 1.0}, Gene{-2.0, 3.0}, Gene{1e-4, 1e2, GeneKind::log},
                           Gene{-3.0, 3.0, GeneKind::integer}});
  Rng rng(9);
  std::vector<double> c1(4), c2(4);
  for (int t = 0; t < 50000; ++t) {
    const std::vector<double> p1 = {rng.uniform() * 1e-3, 3.0 - rng.uniform() * 1e-3, 1e-4 * (1 + rng.uniform()), -3};
    const std::vector<double> p2 = {1.0 - rng.uniform() * 1e-3, -2.0, 1e2 * (1 - 0.5 * rng.uniform()), 3};
    sbx_crossover(space, 1.0, 0.5, p1, p2, c1, c2, rng);
    for (const auto* c : {&c1, &c2}) {
      for (std::size_t i = 0; i < 4; ++i) {
        ASSERT_GE((*c)[i], space.gene(i).lower);
        ASSERT_LE((*c)[i], space.gene(i).upper);
      }
      ASSERT_EQ((*c)[3], std::round((*c)[3]));
    }
  }
}

TEST(GaOperators, SbxWithZeroProbabilityCopiesParents) {
  const SearchSpace space({Gene{0.0, 1.0}, Gene{0.0, 1.0}});
  Rng rng(1);
  const std::vector<double> p1 = {0.1, 0.2}, p2 = {0.7, 0.9};
  std::vector<double> c1(2), c2(2);
  for (int t = 0; t < 100; ++t) {
    sbx_crossover(space, 0.0, 20.0, p1, p2, c1, c2, rng);
    EXPECT_EQ(c1, p1);
    EXPECT_EQ(c2, p2);
  }
}

// Polynomial mutation at the centre of [0,1] is, to 5e-7, the unbounded
// operator: delta has density 0.5 (eta+1) (1-|delta|)^eta on [-1,1], so
// E[delta] = 0, E|delta| = 1/(eta+2), E[delta^2] = 2/((eta+2)(eta+3)).
TEST(GaOperators, PolynomialMutationHasTheoreticalSpread) {
  const double eta = 20.0;
  const SearchSpace space({Gene{0.0, 1.0}});
  Rng rng(77);
  const int trials = 200000;
  double sum = 0.0, sum_abs = 0.0, sum2 = 0.0;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> x = {0.5};
    polynomial_mutation(space, 1.0, eta, x, rng);
    const double d = x[0] - 0.5;
    sum += d;
    sum_abs += std::fabs(d);
    sum2 += d * d;
  }
  const double mean_abs = 1.0 / (eta + 2.0);                     // 0.04545
  const double second = 2.0 / ((eta + 2.0) * (eta + 3.0));       // 0.003953
  const double sd_abs = std::sqrt(second - mean_abs * mean_abs);  // 0.04343
  EXPECT_NEAR(sum / trials, 0.0, 4 * std::sqrt(second / trials));
  EXPECT_NEAR(sum_abs / trials, mean_abs, 4 * sd_abs / std::sqrt(trials));
  EXPECT_NEAR(sum2 / trials, second, 0.03 * second);
}

TEST(GaOperators, PolynomialMutationRateIsPerGene) {
  const SearchSpace space(std::vector<Gene>(10, Gene{0.0, 1.0}));
  Rng rng(3);
  int changed = 0;
  const int trials = 20000;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> x(10, 0.5);
    polynomial_mutation(space, 0.1, 20.0, x, rng);
    for (double v : x) changed += v != 0.5;
  }
  // 10 genes x 20000 trials x 0.1; a mutated gene keeps 0.5 with probability ~0.
  const double n = 10.0 * trials;
  EXPECT_NEAR(changed / n, 0.1, 4 * std::sqrt(0.1 * 0.9 / n));
}

TEST(GaOperators, PolynomialMutationStaysInBoundsForEveryKind) {
  const SearchSpace space({Gene{0.0, 1.0}, Gene{1e-3, 1e3, GeneKind::log}, Gene{0.0, 5.0, GeneKind::integer}});
  Rng rng(5);
  int integer_moves = 0;
  for (int t = 0; t < 50000; ++t) {
    std::vector<double> x = {t % 2 ? 0.0 : 1.0, t % 2 ? 1e-3 : 1e3, t % 2 ? 0.0 : 5.0};
    polynomial_mutation(space, 1.0, 1.0, x, rng);
    for (std::size_t i = 0; i < 3; ++i) {
      ASSERT_GE(x[i], space.gene(i).lower);
      ASSERT_LE(x[i], space.gene(i).upper);
    }
    ASSERT_EQ(x[2], std::round(x[2]));
    integer_moves += x[2] != (t % 2 ? 0.0 : 5.0);
  }
  EXPECT_GT(integer_moves, 10000);  // eta = 1 moves integers often
}

TEST(GaOperators, LogGenesMutateOnALogScale) {
  // In ln-coordinates x = 1 sits at the centre of [1e-3, 1e3]; the median
  // child is then x = 1 and the spread is symmetric in decades.
  const SearchSpace space({Gene{1e-3, 1e3, GeneKind::log}});
  Rng rng(8);
  int above = 0, decade_up = 0, decade_down = 0;
  const int trials = 40000;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> x = {1.0};
    polynomial_mutation(space, 1.0, 5.0, x, rng);
    above += x[0] > 1.0;
    decade_up += x[0] > 10.0;
    decade_down += x[0] < 0.1;
  }
  EXPECT_NEAR(above / double(trials), 0.5, 4 * std::sqrt(0.25 / trials));
  EXPECT_NEAR(decade_up, decade_down, 4 * std::sqrt(decade_up + decade_down + 1.0));
  EXPECT_GT(decade_up, 100);
}

}  // namespace
}  // namespace sptune::ga
