// The actuator pieces, each on its own: friction, backlash, saturation, disturbance.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/model/backlash.hpp"
#include "lib/model/disturbance.hpp"
#include "lib/model/friction.hpp"
#include "lib/model/saturation.hpp"

namespace sptune {
namespace {

TEST(Friction, ViscousPlusSmoothedCoulomb) {
  const FrictionSpec f;  // 50 N s/m, 20 N, 1e-3 m/s
  Vec6 v;
  v << 0.0, 1e-3, -1e-3, 0.1, -0.2, 1e-6;
  const Vec6 out = friction_forces(f, v);
  EXPECT_EQ(out(0), 0.0);
  EXPECT_NEAR(out(1), 50 * 1e-3 + 20 * std::tanh(1.0), 1e-12);
  EXPECT_NEAR(out(2), -out(1), 1e-12);
  EXPECT_NEAR(out(3), 5.0 + 20.0, 1e-9);  // tanh(100) = 1 to double precision
  EXPECT_NEAR(out(4), -10.0 - 20.0, 1e-9);
  EXPECT_NEAR(out(5), 50 * 1e-6 + 20 * 1e-3, 1e-8);  // linear in the smoothing band: 20 N * (1e-6 / 1e-3)
}

TEST(Backlash, PlayOperatorOnScriptedInput) {
  // Width 2 (half-band 1), output starts at 0. Hand-worked sequence:
  // in:   0.5  2.0  2.5  1.8  0.0 -1.0  0.5
  // out:  0    1.0  1.5  1.5  1.0  0.0  0.0
  // (0.5 inside the band; 2.0 pushes the upper edge; 1.8 is back inside
  // [0.5, 2.5]; 0.0 drags the lower edge; -1.0 drags it further; 0.5 is inside [-1, 1].)
  Backlash b(2.0);
  const double in[] = {0.5, 2.0, 2.5, 1.8, 0.0, -1.0, 0.5};
  const double expected[] = {0.0, 1.0, 1.5, 1.5, 1.0, 0.0, 0.0};
  for (int k = 0; k < 7; ++k) {
    const Vec6 out = b.apply(Vec6::Constant(in[k]));
    EXPECT_DOUBLE_EQ(out(0), expected[k]) << "step " << k;
    EXPECT_DOUBLE_EQ(out(5), expected[k]);
  }
}

TEST(Backlash, ZeroWidthPassesThrough) {
  Backlash b(0.0);
  Vec6 u;
  u << 1, -2, 3, -4, 5, -6;
  EXPECT_EQ(b.apply(u), u);
  EXPECT_EQ(b.apply(-u), -u);
}

TEST(Saturation, ClampsOnlyWhenLimited) {
  Vec6 f;
  f << 10, -10, 3, -3, 0, 7;
  EXPECT_EQ(saturate(f, std::nullopt), f);
  Vec6 expected;
  expected << 5, -5, 3, -3, 0, 5;
  EXPECT_EQ(saturate(f, 5.0), expected);
}

TEST(Disturbance, SameSeedSameSequenceOtherSeedDiffers) {
  DisturbanceSequence a(50.0, 42), b(50.0, 42), c(50.0, 43);
  bool differs = false;
  for (int k = 0; k < 1000; ++k) {
    const Vec6 da = a.next(), db = b.next(), dc = c.next();
    EXPECT_EQ(da, db);
    differs = differs || da != dc;
  }
  EXPECT_TRUE(differs);
}

TEST(Disturbance, UniformWithinBounds) {
  DisturbanceSequence d(50.0, 7);
  double sum = 0.0, sum2 = 0.0, lo = 1e9, hi = -1e9;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const Vec6 v = d.next();
    sum += v.sum();
    sum2 += v.squaredNorm();
    lo = std::min(lo, v.minCoeff());
    hi = std::max(hi, v.maxCoeff());
  }
  const double mean = sum / (6.0 * n), var = sum2 / (6.0 * n) - mean * mean;
  EXPECT_GE(lo, -50.0);
  EXPECT_LE(hi, 50.0);
  EXPECT_LT(std::abs(mean), 0.5);                   // sd of the mean = 50/sqrt(3*120000) = 0.08
  EXPECT_NEAR(var, 50.0 * 50.0 / 3.0, 0.02 * 833);  // uniform variance d^2/3
  EXPECT_LT(lo, -49.9);
  EXPECT_GT(hi, 49.9);
}

}  // namespace
}  // namespace sptune
