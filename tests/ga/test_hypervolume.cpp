#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "ga/hypervolume.hpp"
#include "ga/random.hpp"

namespace sptune::ga {
namespace {

// Independent exact reference: inclusion-exclusion over all non-empty subsets
// (the intersection of boxes [p, r] is the box at their component-wise max).
// Exponential, so only for small sets.
double inclusion_exclusion(const std::vector<double>& pts, const std::vector<double>& ref) {
  const std::size_t m = ref.size(), n = pts.size() / m;
  double total = 0.0;
  for (unsigned mask = 1; mask < (1u << n); ++mask) {
    std::vector<double> corner(m, -std::numeric_limits<double>::infinity());
    int bits = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!(mask & (1u << i))) continue;
      ++bits;
      for (std::size_t k = 0; k < m; ++k) corner[k] = std::max(corner[k], pts[i * m + k]);
    }
    double vol = 1.0;
    for (std::size_t k = 0; k < m; ++k) vol *= std::max(0.0, ref[k] - corner[k]);
    total += (bits % 2 ? 1.0 : -1.0) * vol;
  }
  return total;
}

std::vector<double> random_points(Rng& rng, std::size_t n, std::size_t m, bool on_sphere) {
  std::vector<double> p;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> v(m);
    double norm = 0.0;
    for (auto& x : v) {
      x = rng.uniform();
      norm += x * x;
    }
    for (auto& x : v) p.push_back(on_sphere ? x / std::sqrt(norm) : x);
  }
  return p;
}

TEST(GaHypervolume, TwoDimensionalHandExample) {
  // Reference (4,4); staircase (1,3) (2,2) (3,1): strips of width 1 with
  // heights 1, 2, 3 (sweeping f1 upward: (4-1)(4-3) + (4-2)(3-2) + (4-3)(2-1)
  // = 3 + 2 + 1) = 6.
  const std::vector<double> ref = {4, 4};
  EXPECT_DOUBLE_EQ(hypervolume(std::vector<double>{1, 3, 2, 2, 3, 1}, ref), 6.0);
  // A dominated point (2,3), a duplicate (2,2), a point on the reference
  // boundary (4,1) and one beyond it (5,0) change nothing.
  EXPECT_DOUBLE_EQ(hypervolume(std::vector<double>{1, 3, 2, 2, 3, 1, 2, 3, 2, 2, 4, 1, 5, 0}, ref), 6.0);
}

TEST(GaHypervolume, PointsNotDominatingTheReferenceContributeNothing) {
  const std::vector<double> ref = {1, 1};
  EXPECT_EQ(hypervolume(std::vector<double>{1.5, 0.0, 0.0, 1.0, 2, 2}, ref), 0.0);
  EXPECT_EQ(hypervolume(std::vector<double>{}, ref), 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_DOUBLE_EQ(hypervolume(std::vector<double>{nan, 0.0, 0.5, 0.5}, ref), 0.25);
}

TEST(GaHypervolume, ThreeDimensionalHandExample) {
  // Reference (3,3,3); A(1,1,2) box 2*2*1 = 4, B(2,2,1) 1*1*2 = 2, C(0,2,2) 3*1*1 = 3.
  // Pairwise intersections (boxes at the component-wise max):
  //   A^B (2,2,2) = 1, A^C (1,2,2) = 2*1*1 = 2, B^C (2,2,2) = 1; A^B^C (2,2,2) = 1.
  // Union = 4 + 2 + 3 - 1 - 2 - 1 + 1 = 6.
  const std::vector<double> ref = {3, 3, 3};
  const std::vector<double> pts = {1, 1, 2, 2, 2, 1, 0, 2, 2};
  EXPECT_DOUBLE_EQ(hypervolume(pts, ref), 6.0);
  EXPECT_DOUBLE_EQ(hypervolume_3d(pts, ref), 6.0);
}

TEST(GaHypervolume, FourDimensionalHandExample) {
  // Reference (1,1,1,1); P(0,0,0,.5) box .5, Q(.5,0,0,0) box .5, their
  // intersection (.5,0,0,.5) = .25: union .75. R(.5,.5,.5,.5) is dominated
  // by P and adds nothing.
  const std::vector<double> ref = {1, 1, 1, 1};
  EXPECT_DOUBLE_EQ(hypervolume(std::vector<double>{0, 0, 0, .5, .5, 0, 0, 0}, ref), 0.75);
  EXPECT_DOUBLE_EQ(hypervolume(std::vector<double>{0, 0, 0, .5, .5, 0, 0, 0, .5, .5, .5, .5}, ref), 0.75);
}

TEST(GaHypervolume, TwoAndThreeDimensionsAgreeWithInclusionExclusion) {
  Rng rng(31);
  for (std::size_t m : {2u, 3u}) {
    for (int trial = 0; trial < 40; ++trial) {
      const auto pts = random_points(rng, 1 + trial % 10, m, trial % 2 == 0);
      const std::vector<double> ref(m, 1.05);
      EXPECT_NEAR(hypervolume(pts, ref), inclusion_exclusion(pts, ref), 1e-12) << "m=" << m << " trial " << trial;
    }
  }
}

TEST(GaHypervolume, FourAndFiveDimensionsAgreeWithInclusionExclusion) {
  Rng rng(47);
  for (std::size_t m : {4u, 5u}) {
    for (int trial = 0; trial < 30; ++trial) {
      const auto pts = random_points(rng, 1 + trial % 11, m, trial % 2 == 0);
      const std::vector<double> ref(m, 1.1);
      EXPECT_NEAR(hypervolume(pts, ref), inclusion_exclusion(pts, ref), 1e-12) << "m=" << m << " trial " << trial;
    }
  }
}

TEST(GaHypervolume, ThreeDimensionalSweepHandlesTiesAndDuplicates) {
  // Points on a 3x3x3 integer grid force equal coordinates everywhere.
  Rng rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<double> pts;
    for (int i = 0; i < 9; ++i)
      for (int k = 0; k < 3; ++k) pts.push_back(static_cast<double>(rng.index(3)));
    const std::vector<double> ref = {3, 3, 3};
    EXPECT_DOUBLE_EQ(hypervolume(pts, ref), inclusion_exclusion(pts, ref)) << trial;
  }
}

TEST(GaHypervolume, WfgAgreesWithTheSweepsOnLargerSets) {
  // 3-D by the sweep vs the recursion seeded one level higher: a 4th
  // objective that is constant adds a slab of known height.
  Rng rng(12);
  const auto pts3 = random_points(rng, 60, 3, true);
  std::vector<double> pts4;
  for (std::size_t i = 0; i < 60; ++i) {
    pts4.insert(pts4.end(), pts3.begin() + 3 * i, pts3.begin() + 3 * i + 3);
    pts4.push_back(0.5);
  }
  const std::vector<double> ref3 = {1.1, 1.1, 1.1}, ref4 = {1.1, 1.1, 1.1, 2.0};
  EXPECT_NEAR(hypervolume(pts4, ref4), 1.5 * hypervolume(pts3, ref3), 1e-12);
}

TEST(GaHypervolume, OneObjective) {
  EXPECT_DOUBLE_EQ(hypervolume(std::vector<double>{3, 1, 2}, std::vector<double>{5}), 4.0);
}

TEST(GaHypervolume, BadInputThrows) {
  EXPECT_THROW(hypervolume(std::vector<double>{1, 2, 3}, std::vector<double>{4, 4}), std::invalid_argument);
  EXPECT_THROW(hypervolume(std::vector<double>{1, 2}, std::vector<double>{}), std::invalid_argument);
  EXPECT_THROW(hypervolume(std::vector<double>{1, 2}, std::vector<double>{1, INFINITY}), std::invalid_argument);
}

}  // namespace
}  // namespace sptune::ga
