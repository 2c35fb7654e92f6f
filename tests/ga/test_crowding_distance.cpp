#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "ga/crowding_distance.hpp"
#include "ga/elitist_survival.hpp"

namespace sptune::ga {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

TEST(GaCrowding, HandWorkedFourPointFront) {
  // Front (0,5) (1,3) (3,1) (4,0); f1 range 4, f2 range 5.
  // (0,5) and (4,0) are extremes -> inf.
  // (1,3): f1 neighbours 0 and 3 -> 3/4 = 0.75; f2 neighbours 1 and 5 -> 4/5 = 0.8; total 1.55.
  // (3,1): f1 neighbours 1 and 4 -> 3/4 = 0.75; f2 neighbours 0 and 3 -> 3/5 = 0.6; total 1.35.
  // Stored in a scrambled order to check the result does not depend on it.
  const std::vector<double> f = {3, 1, 0, 5, 4, 0, 1, 3};
  const std::vector<std::size_t> front = {0, 1, 2, 3};
  std::vector<double> cd(4, -1.0);
  crowding_distance(f, 2, front, cd);
  EXPECT_DOUBLE_EQ(cd[0], 1.35);
  EXPECT_EQ(cd[1], inf);
  EXPECT_EQ(cd[2], inf);
  EXPECT_DOUBLE_EQ(cd[3], 1.55);
}

TEST(GaCrowding, OnlyFrontMembersAreWritten) {
  // Front {1, 3, 4} of a 5-point population: (0,2) (1,1) (2,0).
  // Middle point: f1 gap (2-0)/2 = 1, f2 gap (2-0)/2 = 1 -> 2.
  const std::vector<double> f = {9, 9, 0, 2, 9, 9, 1, 1, 2, 0};
  std::vector<double> cd(5, -7.0);
  crowding_distance(f, 2, std::vector<std::size_t>{1, 3, 4}, cd);
  EXPECT_EQ(cd[0], -7.0);
  EXPECT_EQ(cd[2], -7.0);
  EXPECT_EQ(cd[1], inf);
  EXPECT_DOUBLE_EQ(cd[3], 2.0);
  EXPECT_EQ(cd[4], inf);
}

TEST(GaCrowding, ObjectiveWithZeroRangeAddsNothing) {
  // f2 is constant: only f1 counts. Points f1 = 0, 1, 3, 4: interior
  // (1): (3-0)/4 = 0.75, (3): (4-1)/4 = 0.75. The f2 sort (ties by position)
  // makes positions 0 and 3 its extremes, which are f1's extremes too.
  const std::vector<double> f = {0, 7, 1, 7, 3, 7, 4, 7};
  std::vector<double> cd(4);
  crowding_distance(f, 2, std::vector<std::size_t>{0, 1, 2, 3}, cd);
  EXPECT_EQ(cd[0], inf);
  EXPECT_DOUBLE_EQ(cd[1], 0.75);
  EXPECT_DOUBLE_EQ(cd[2], 0.75);
  EXPECT_EQ(cd[3], inf);
}

TEST(GaCrowding, FrontsOfOneOrTwoAreAllExtremes) {
  const std::vector<double> f = {0, 1, 1, 0};
  std::vector<double> cd(2);
  crowding_distance(f, 2, std::vector<std::size_t>{0, 1}, cd);
  EXPECT_EQ(cd[0], inf);
  EXPECT_EQ(cd[1], inf);
}

TEST(GaCrowding, InvalidFrontGetsZero) {
  Population p(1, 2, 0, 3);
  p.objectives = {std::numeric_limits<double>::quiet_NaN(), 0, 1, 2, 3, 4};
  p.violation = {inf, inf, inf};
  assign_crowding(p, {0, 1, 2});
  EXPECT_EQ(p.crowding, (std::vector<double>{0, 0, 0}));
}

TEST(GaSurvival, KeepsWholeFrontsThenTheLeastCrowded) {
  // Six points, keep four. Front 0: (0,4) (1,2) (2,1) (4,0) -> all fit.
  // Front 1: (3,3) (5,5)... would not be reached. Make front 0 too big:
  // keep 3 of it. Its crowding (ranges 4 and 4): extremes (0,4), (4,0) inf;
  // (1,2): f1 (2-0)/4 + f2 (4-1)/4 = 0.5 + 0.75 = 1.25;
  // (2,1): f1 (4-1)/4 + f2 (2-0)/4 = 0.75 + 0.5 = 1.25; the tie goes to
  // the lower index, so (1,2) at index 1 survives.
  Population merged(1, 2, 0, 6);
  merged.objectives = {0, 4, 1, 2, 2, 1, 4, 0, 3, 3, 5, 5};
  for (std::size_t i = 0; i < 6; ++i) merged.decisions[i] = static_cast<double>(i);
  Population next(1, 2, 0, 3);
  NonDominatedSorter sorter;
  elitist_survival(merged, sorter, next);
  // Survivors in crowding order: the two extremes (inf, by index), then index 1.
  EXPECT_EQ(next.decisions, (std::vector<double>{0, 3, 1}));
  // Their crowding is recomputed among themselves: (0,4) (4,0) (1,2):
  // middle point f1 (4-0)/4 = 1, f2 (4-0)/4 = 1 -> 2.
  EXPECT_EQ(next.crowding[0], inf);
  EXPECT_EQ(next.crowding[1], inf);
  EXPECT_DOUBLE_EQ(next.crowding[2], 2.0);
  EXPECT_EQ(next.rank, (std::vector<int>{0, 0, 0}));
}

TEST(GaSurvival, SurvivorsRankAndCrowdingEqualAFreshRanking) {
  // Whatever survival leaves must be what rank_population computes from the
  // population alone — a checkpoint relies on it.
  Population merged(1, 2, 0, 12);
  const std::vector<double> f = {0, 9, 1, 7, 2, 8, 3, 3, 4, 4, 5, 1, 6, 6, 7, 0, 8, 8, 2, 5, 5, 2, 9, 9};
  merged.objectives = f;
  for (std::size_t i = 0; i < 12; ++i) merged.decisions[i] = static_cast<double>(i);
  Population next(1, 2, 0, 7);
  NonDominatedSorter sorter;
  elitist_survival(merged, sorter, next);
  Population fresh = next;
  rank_population(fresh, sorter);
  EXPECT_EQ(fresh.rank, next.rank);
  EXPECT_EQ(fresh.crowding, next.crowding);
}

}  // namespace
}  // namespace sptune::ga
