#pragma once
// Small problems and comparisons shared by the GA tests.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "ga/population.hpp"
#include "ga/problem.hpp"
#include "ga/random.hpp"

namespace sptune::ga::testing {

// ZDT1 in `n` genes plus noise drawn from the evaluation seed, with an
// evaluation cost that varies with the seed (so threads finish out of
// order). Results depend on the seed: any mix-up of seeds between
// individuals would show.
class NoisyZdt1 final : public Problem {
 public:
  explicit NoisyZdt1(std::size_t n = 8) : n_(n) {}
  std::string name() const override { return "noisy_zdt1"; }
  std::vector<Gene> genes() const override { return std::vector<Gene>(n_, Gene{0.0, 1.0}); }
  std::size_t num_objectives() const override { return 2; }

 private:
  void do_evaluate(std::span<const double> x, const EvaluationContext& c, std::span<double> f,
                   std::span<double>) const override {
    Rng rng(c.seed);
    volatile double spin = 0.0;
    for (std::size_t i = 0, work = rng.index(20000); i < work; ++i) spin = spin + 1.0;
    double sum = 0.0;
    for (std::size_t i = 1; i < x.size(); ++i) sum += x[i];
    const double g = 1.0 + 9.0 * sum / static_cast<double>(x.size() - 1) + 0.01 * rng.uniform();
    f[0] = x[0];
    f[1] = g * (1.0 - std::sqrt(x[0] / g));
  }
  std::size_t n_;
};

// Two objectives; returns NaN objectives whenever x0 > 0.7 (an "expected
// numerical failure" region) and +inf constraint when x1 > 0.9.
class PartlyNan final : public Problem {
 public:
  std::string name() const override { return "partly_nan"; }
  std::vector<Gene> genes() const override { return std::vector<Gene>(4, Gene{0.0, 1.0}); }
  std::size_t num_objectives() const override { return 2; }
  std::size_t num_constraints() const override { return 1; }

 private:
  void do_evaluate(std::span<const double> x, const EvaluationContext&, std::span<double> f,
                   std::span<double> g) const override {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    f[0] = x[0] > 0.7 ? nan : x[0];
    f[1] = x[0] > 0.7 ? nan : 1.0 - x[0] + x[2] + x[3];
    g[0] = x[1] > 0.9 ? std::numeric_limits<double>::infinity() : -1.0;
  }
};

inline void expect_same_population(const Population& a, const Population& b) {
  ASSERT_EQ(a.size(), b.size());
  // Exact equality on purpose: determinism means the same bits. NaN never
  // equals itself, so compare objectives bitwise via their representation.
  EXPECT_EQ(a.decisions, b.decisions);
  ASSERT_EQ(a.objectives.size(), b.objectives.size());
  for (std::size_t i = 0; i < a.objectives.size(); ++i) {
    if (std::isnan(a.objectives[i])) EXPECT_TRUE(std::isnan(b.objectives[i])) << i;
    else EXPECT_EQ(a.objectives[i], b.objectives[i]) << i;
  }
  EXPECT_EQ(a.violation, b.violation);
  EXPECT_EQ(a.rank, b.rank);
  EXPECT_EQ(a.crowding, b.crowding);
}

}  // namespace sptune::ga::testing
