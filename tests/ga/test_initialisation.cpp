#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>
#include <string>

#include "ga/config_error.hpp"
#include "ga/initialisation.hpp"

namespace sptune::ga {
namespace {

TEST(GaInit, LatinHypercubePutsOnePointInEveryStratumOfEveryGene) {
  const SearchSpace space({Gene{0.0, 1.0}, Gene{-5.0, 5.0}, Gene{1e-2, 1e2, GeneKind::log}});
  Rng rng(4);
  const std::size_t n = 25;
  const auto x = initial_decisions(space, n, Initialisation::latin_hypercube, {}, rng);
  for (std::size_t j = 0; j < 3; ++j) {
    std::set<long> strata;
    for (std::size_t i = 0; i < n; ++i) {
      const double u = space.encode(j, x[i * 3 + j]);
      strata.insert(static_cast<long>(std::floor((u - space.lower(j)) / (space.upper(j) - space.lower(j)) * n)));
    }
    EXPECT_EQ(strata.size(), n) << "gene " << j;
  }
}

TEST(GaInit, UniformIsLogUniformForLogGenesAndFairForIntegers) {
  const SearchSpace space({Gene{1e-3, 1e3, GeneKind::log}, Gene{1.0, 4.0, GeneKind::integer}});
  Rng rng(6);
  const std::size_t n = 40000;
  const auto x = initial_decisions(space, n, Initialisation::uniform, {}, rng);
  int below_one = 0;
  std::array<int, 5> counts{};
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_GE(x[2 * i], 1e-3);
    ASSERT_LE(x[2 * i], 1e3);
    below_one += x[2 * i] < 1.0;  // half the decades lie below 1
    ASSERT_EQ(x[2 * i + 1], std::round(x[2 * i + 1]));
    ++counts.at(static_cast<std::size_t>(x[2 * i + 1]));
  }
  EXPECT_NEAR(below_one / double(n), 0.5, 4 * std::sqrt(0.25 / n));
  EXPECT_EQ(counts[0], 0);
  for (int k = 1; k <= 4; ++k) EXPECT_NEAR(counts[k] / double(n), 0.25, 4 * std::sqrt(0.25 * 0.75 / n)) << k;
}

TEST(GaInit, SeedIndividualsComeFirstUnchanged) {
  const SearchSpace space({Gene{0.0, 1.0}, Gene{0.0, 10.0, GeneKind::integer}});
  Rng rng(1);
  const std::vector<std::vector<double>> seeds = {{0.25, 3.0}, {1.0, 10.0}};
  const auto x = initial_decisions(space, 6, Initialisation::latin_hypercube, seeds, rng);
  EXPECT_EQ(std::vector<double>(x.begin(), x.begin() + 4), (std::vector<double>{0.25, 3.0, 1.0, 10.0}));
}

std::string seed_error(const SearchSpace& space, const std::vector<std::vector<double>>& seeds) {
  try {
    validate_seed_individuals(space, seeds);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(GaInit, BadSeedIndividualsAreRejectedNamingTheEntry) {
  const SearchSpace space({Gene{0.0, 1.0}, Gene{0.0, 10.0, GeneKind::integer}});
  EXPECT_NE(seed_error(space, {{0.5}}).find("seed_individuals[0]: has 1 genes"), std::string::npos);
  EXPECT_NE(seed_error(space, {{0.5, 2.0}, {1.5, 2.0}}).find("seed_individuals[1][0] = 1.5"), std::string::npos);
  EXPECT_NE(seed_error(space, {{0.5, 2.5}}).find("integer"), std::string::npos);
  EXPECT_NE(seed_error(space, {{NAN, 2.0}}).find("bounds"), std::string::npos);
  EXPECT_EQ(seed_error(space, {{0.0, 10.0}}), "");
}

TEST(GaInit, MethodNamesRoundTrip) {
  for (auto m : {Initialisation::uniform, Initialisation::latin_hypercube})
    EXPECT_EQ(initialisation_from_string(to_string(m)), m);
  EXPECT_THROW(initialisation_from_string("sobol"), ConfigError);
}

}  // namespace
}  // namespace sptune::ga
