#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "ga/dominance.hpp"
#include "ga/non_dominated_sort.hpp"

namespace sptune::ga {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

TEST(GaSort, HandWorkedTwoObjectiveExample) {
  // Minimising both:         index  f1 f2
  //   A(1,5) B(2,3) C(4,1)     0-2   mutually non-dominated -> front 0
  //   D(3,4): B=(2,3) is better in both                      -> front 1
  //   E(5,5): A=(1,5) is no worse anywhere and better in f1; D also
  //           dominates E, and D is in front 1               -> front 2
  //   F(2,3): a duplicate of B; equal points do not dominate -> front 0
  const std::vector<double> f = {1, 5, 2, 3, 4, 1, 3, 4, 5, 5, 2, 3};
  const std::vector<double> feasible(6, 0.0);
  const Fronts fronts = non_dominated_sort(f, 2, feasible);
  ASSERT_EQ(fronts.size(), 3u);
  EXPECT_EQ(fronts[0], (std::vector<std::size_t>{0, 1, 2, 5}));
  EXPECT_EQ(fronts[1], (std::vector<std::size_t>{3}));
  EXPECT_EQ(fronts[2], (std::vector<std::size_t>{4}));
}

TEST(GaSort, HandWorkedThreeObjectiveExample) {
  // P0(1,2,3) P1(3,2,1) P2(2,2,2): no one dominates another (each pair
  // trades off) -> front 0. P3(2,3,3) is dominated by P0 (1<=2, 2<=3, 3<=3,
  // strictly in two) and by P2 -> front 1. P4(3,3,3) is dominated by P3
  // (better in f1) -> front 2.
  const std::vector<double> f = {1, 2, 3, 3, 2, 1, 2, 2, 2, 2, 3, 3, 3, 3, 3};
  std::vector<int> rank(5);
  NonDominatedSorter sorter;
  const std::vector<double> feasible(5, 0.0);
  sorter.sort(f, 3, feasible, rank);
  EXPECT_EQ(rank, (std::vector<int>{0, 0, 0, 1, 2}));
}

TEST(GaSort, ConstraintDominationFeasibleFirstThenSmallerViolation) {
  // Objectives alone would put index 2 (0,0) first. But:
  //   0: (1,1) feasible   1: (2,0.5) feasible   -> front 0 (trade-off)
  //   3: (3,3) feasible, dominated by 0         -> front 1
  //   2: (0,0) violation 0.5  — any feasible point beats it
  //   4: (0,0) violation 2.0  — loses to 2 (smaller violation)
  //   5: (0,0) invalid (inf)  — loses to every valid point
  const std::vector<double> f = {1, 1, 2, 0.5, 0, 0, 3, 3, 0, 0, 0, 0};
  const std::vector<double> violation = {0, 0, 0.5, 0, 2.0, inf};
  std::vector<int> rank(6);
  NonDominatedSorter sorter;
  sorter.sort(f, 2, violation, rank);
  EXPECT_EQ(rank, (std::vector<int>{0, 0, 2, 1, 3, 4}));
}

TEST(GaSort, InvalidPointsTieAmongThemselvesWithoutReadingObjectives) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> f = {nan, nan, 0, 1, nan, 0};
  const std::vector<double> violation = {inf, inf, inf};
  const Fronts fronts = non_dominated_sort(f, 2, violation);
  ASSERT_EQ(fronts.size(), 1u);
  EXPECT_EQ(fronts[0].size(), 3u);
}

TEST(GaSort, EqualViolationInfeasiblePointsShareAFront) {
  const std::vector<double> f = {0, 0, 5, 5};
  const std::vector<double> violation = {1.0, 1.0};
  EXPECT_EQ(non_dominated_sort(f, 2, violation).size(), 1u);
}

TEST(GaSort, DominanceRelations) {
  const std::vector<double> a = {1, 2}, b = {2, 2}, c = {1, 2};
  EXPECT_TRUE(pareto_dominates(a, b));
  EXPECT_FALSE(pareto_dominates(b, a));
  EXPECT_FALSE(pareto_dominates(a, c));  // equal: neither
  EXPECT_TRUE(constraint_dominates(b, 0.0, a, 0.1));
  EXPECT_TRUE(constraint_dominates(b, 0.1, a, 0.2));
  EXPECT_FALSE(constraint_dominates(a, 0.2, b, 0.2));
  EXPECT_EQ(compare_dominance(a, 0.0, b, 0.0), 1);
  EXPECT_EQ(compare_dominance(b, 0.0, a, 0.0), -1);
  EXPECT_EQ(compare_dominance(a, 0.0, c, 0.0), 0);
}

TEST(GaSort, EmptyAndSingleton) {
  EXPECT_TRUE(non_dominated_sort({}, 2, {}).empty());
  const std::vector<double> f = {3, 4};
  const std::vector<double> v = {0};
  const auto fronts = non_dominated_sort(f, 2, v);
  ASSERT_EQ(fronts.size(), 1u);
  EXPECT_EQ(fronts[0], (std::vector<std::size_t>{0}));
}

}  // namespace
}  // namespace sptune::ga
