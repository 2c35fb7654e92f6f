#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ga/elitist_survival.hpp"
#include "ga/hypervolume.hpp"
#include "ga/igd.hpp"
#include "ga/nsga2.hpp"
#include "ga/problems/binh_korn.hpp"
#include "ga/problems/constr_ex.hpp"
#include "ga/problems/test_problem.hpp"
#include "ga/problems/zdt.hpp"
#include "ga/serial_evaluator.hpp"
#include "test_helpers.hpp"

namespace sptune::ga {
namespace {

TEST(GaNsga2, Zdt1ConvergesToTheFront) {
  // Population 100, 250 generations (Deb et al. 2002's setting). The best
  // 100 points can reach HV ~0.8721 for reference (1.1, 1.1); pagmo2 reaches
  // ~0.869; a random population scores ~0.2 and an NSGA-II with a broken
  // operator or crowding stalls well below 0.86.
  const Zdt problem(1);
  std::vector<double> hv;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Nsga2Options o;
    o.population = 100;
    o.termination.max_generations = 250;
    o.seed = seed;
    SerialEvaluator evaluator;
    const auto r = run_nsga2(problem, evaluator, o);
    hv.push_back(hypervolume(r.population.front_objectives(), problem.reference_point()));
    EXPECT_EQ(r.summary.evaluations, 100u * 251u);
  }
  std::sort(hv.begin(), hv.end());
  EXPECT_GE(hv[2], 0.86) << "median of 5 seeds";
  EXPECT_LE(hv[4], 0.8721);  // no run may beat what 100 points can reach
}

// Objectives divided by the front's ranges, so distances are comparable.
std::vector<double> scaled(std::vector<double> f, double s1, double s2) {
  for (std::size_t i = 0; i < f.size(); i += 2) {
    f[i] /= s1;
    f[i + 1] /= s2;
  }
  return f;
}

// Runs a constrained problem and checks: everybody feasible and on the first
// front; IGD (spread and closeness) and GD (mean distance of the points to
// the front), in objectives scaled by (s1, s2). A random population of 60
// scores IGD 0.03-0.14 and GD 0.006-0.07 on these problems; with 60 points
// the spacing alone keeps IGD near 0.007.
Nsga2Result expect_feasible_front(const TestProblem& problem, double s1, double s2) {
  Nsga2Options o;
  o.population = 60;
  o.termination.max_generations = 100;
  o.seed = 3;
  SerialEvaluator evaluator;
  auto r = run_nsga2(problem, evaluator, o);
  for (std::size_t i = 0; i < r.population.size(); ++i) EXPECT_TRUE(r.population.feasible(i)) << i;
  EXPECT_EQ(r.population.front().size(), 60u);
  const auto front = scaled(problem.pareto_front(2000), s1, s2);
  const auto found = scaled(r.population.front_objectives(), s1, s2);
  EXPECT_LT(inverted_generational_distance(front, found, 2), 0.015);
  EXPECT_LT(inverted_generational_distance(found, front, 2), 0.004);
  return r;
}

TEST(GaNsga2, ConstrainedBinhKornEndsFeasibleAndOnTheFront) {
  // f1 spans 0..136 and f2 4..50 on the front.
  expect_feasible_front(BinhKorn{}, 136.0, 50.0);
}

TEST(GaNsga2, ConstrainedFrontOnAConstraintBoundaryIsFound) {
  // CONSTR: for f1 in [7/18, 2/3] the front lies on g1 = 0; the
  // unconstrained minimum of f2 there (x2 = 0, f2 = 1/x1) is infeasible and
  // far below the front, so a run that let infeasible points win would not
  // end on it.
  const auto r = expect_feasible_front(ConstrEx{}, 1.0, 9.0);
  int on_boundary_part = 0;
  for (std::size_t i = 0; i < r.population.size(); ++i) on_boundary_part += r.population.f(i)[0] < 0.6;
  EXPECT_GT(on_boundary_part, 10);
}

TEST(GaNsga2, HistoryAndCallbackCoverEveryGeneration) {
  const Zdt problem(1, 6);
  Nsga2Options o;
  o.population = 12;
  o.termination.max_generations = 15;
  o.reference_point = {1.1, 1.1};
  std::vector<GenerationRecord> seen;
  o.on_generation = [&](const GenerationRecord& r) { seen.push_back(r); };
  SerialEvaluator evaluator;
  const auto r = run_nsga2(problem, evaluator, o);
  ASSERT_EQ(r.summary.history.size(), 16u);
  EXPECT_EQ(seen, r.summary.history);
  for (std::size_t g = 0; g < 16; ++g) {
    const auto& h = r.summary.history[g];
    EXPECT_EQ(h.generation, g);
    EXPECT_EQ(h.evaluations, 12 * (g + 1));
    EXPECT_GT(h.front_size, 0u);
    EXPECT_GE(h.hypervolume, 0.0);  // 0 while no point is inside the reference box
    EXPECT_LE(h.engine_seconds, h.wall_seconds);
    if (g > 0) {
      EXPECT_GE(h.wall_seconds, r.summary.history[g - 1].wall_seconds);
    }
  }
  EXPECT_GT(r.summary.history.back().hypervolume, r.summary.history.front().hypervolume);
  EXPECT_EQ(r.summary.history.back().hypervolume, hypervolume(r.population.front_objectives(), o.reference_point));
  EXPECT_EQ(r.summary.reason, TerminationReason::max_generations);
  EXPECT_EQ(r.summary.generations, 15u);
  EXPECT_DOUBLE_EQ(r.summary.mutation_probability, 1.0 / 6.0);
}

TEST(GaNsga2, TerminationByEvaluations) {
  const Zdt problem(1, 6);
  Nsga2Options o;
  o.population = 10;
  o.termination.max_generations = 0;
  o.termination.max_evaluations = 55;  // 10 initial + 4 generations of 10 = 50; a 5th would exceed 55
  SerialEvaluator evaluator;
  const auto r = run_nsga2(problem, evaluator, o);
  EXPECT_EQ(r.summary.reason, TerminationReason::max_evaluations);
  EXPECT_EQ(r.summary.evaluations, 50u);
  EXPECT_EQ(r.summary.generations, 4u);
}

TEST(GaNsga2, TerminationByWallTime) {
  const Zdt problem(1, 6);
  Nsga2Options o;
  o.population = 10;
  o.termination.max_generations = 0;
  o.termination.max_wall_seconds = 0.05;
  SerialEvaluator evaluator;
  const auto r = run_nsga2(problem, evaluator, o);
  EXPECT_EQ(r.summary.reason, TerminationReason::max_wall_time);
  EXPECT_GE(r.summary.wall_seconds, 0.05);
  EXPECT_GT(r.summary.generations, 1u);
}

TEST(GaNsga2, TerminationByHypervolumeStagnation) {
  // Two genes, the second irrelevant at 0: the front is reached quickly and
  // the hypervolume then stops growing by more than 1e-3 relative.
  const Zdt problem(1, 2);
  Nsga2Options o;
  o.population = 20;
  o.termination.max_generations = 2000;
  o.termination.stagnation_generations = 10;
  o.termination.stagnation_tolerance = 1e-3;
  o.reference_point = {1.1, 1.1};
  SerialEvaluator evaluator;
  const auto r = run_nsga2(problem, evaluator, o);
  EXPECT_EQ(r.summary.reason, TerminationReason::hypervolume_stagnation);
  EXPECT_LT(r.summary.generations, 2000u);
  const auto& h = r.summary.history;
  double before = 0.0, recent = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    double& best = i + 10 < h.size() ? before : recent;
    best = std::max(best, h[i].hypervolume);
  }
  EXPECT_LE(recent, before * (1 + 1e-3));
  // ... and it had not stagnated one generation earlier (if it could have).
  if (h.size() <= 11) return;
  double before_prev = 0.0, recent_prev = 0.0;
  for (std::size_t i = 0; i + 1 < h.size(); ++i) {
    double& best = i + 11 < h.size() ? before_prev : recent_prev;
    best = std::max(best, h[i].hypervolume);
  }
  EXPECT_GT(recent_prev, before_prev * (1 + 1e-3));
}

TEST(GaNsga2, SeedIndividualsStartTheRun) {
  const Zdt problem(1, 4);
  Nsga2Options o;
  o.population = 8;
  o.termination.max_generations = 0;
  o.termination.max_evaluations = 8;  // stop right after the initial population
  o.seed_individuals = {{0.0, 0.0, 0.0, 0.0}, {1.0, 0.0, 0.0, 0.0}};
  SerialEvaluator evaluator;
  const auto r = run_nsga2(problem, evaluator, o);
  EXPECT_EQ(r.summary.generations, 0u);
  EXPECT_EQ(std::vector<double>(r.population.x(0).begin(), r.population.x(0).end()), o.seed_individuals[0]);
  EXPECT_EQ(std::vector<double>(r.population.x(1).begin(), r.population.x(1).end()), o.seed_individuals[1]);
  // Both seeds are on the front (f = (0,1) and (1,0)) and survive a run.
  o.termination.max_evaluations = 0;
  o.termination.max_generations = 20;
  const auto later = run_nsga2(problem, evaluator, o);
  int extremes = 0;
  for (std::size_t i : later.population.front()) {
    const auto f = later.population.f(i);
    extremes += (f[0] == 0.0 && f[1] == 1.0) || (f[0] == 1.0 && f[1] == 0.0);
  }
  EXPECT_GE(extremes, 2);
}

// Gains spanning decades and an integer count: minimise
// f1 = (log10 k - 2)^2 + (n - 3)^2,  f2 = (log10 k - 1)^2 + (n - 3)^2.
class MixedGenes final : public Problem {
 public:
  std::string name() const override { return "mixed"; }
  std::vector<Gene> genes() const override { return {Gene{1e-3, 1e5, GeneKind::log}, Gene{0, 9, GeneKind::integer}}; }
  std::size_t num_objectives() const override { return 2; }

 private:
  void do_evaluate(std::span<const double> x, const EvaluationContext&, std::span<double> f,
                   std::span<double>) const override {
    const double l = std::log10(x[0]), n = (x[1] - 3) * (x[1] - 3);
    f[0] = (l - 2) * (l - 2) + n;
    f[1] = (l - 1) * (l - 1) + n;
  }
};

TEST(GaNsga2, LogAndIntegerGenesAreRespectedAndOptimised) {
  const MixedGenes problem;
  Nsga2Options o;
  o.population = 20;
  o.termination.max_generations = 40;
  SerialEvaluator evaluator;
  const auto r = run_nsga2(problem, evaluator, o);
  for (std::size_t i = 0; i < r.population.size(); ++i) {
    const auto x = r.population.x(i);
    EXPECT_GE(x[0], 1e-3);
    EXPECT_LE(x[0], 1e5);
    EXPECT_EQ(x[1], std::round(x[1]));
  }
  for (std::size_t i : r.population.front()) {
    EXPECT_EQ(r.population.x(i)[1], 3.0);
    EXPECT_GE(r.population.x(i)[0], 9.0);    // the front is k in [10, 100]
    EXPECT_LE(r.population.x(i)[0], 110.0);
  }
}

TEST(GaNsga2, NonFiniteResultsAreInfeasibleAndCounted) {
  const testing::PartlyNan problem;
  Nsga2Options o;
  o.population = 20;
  o.termination.max_generations = 20;
  o.reference_point = {2.0, 4.0};
  SerialEvaluator evaluator;
  const auto r = run_nsga2(problem, evaluator, o);
  EXPECT_GT(r.summary.non_finite_evaluations, 0u);
  for (std::size_t i : r.population.front())
    for (double v : r.population.f(i)) EXPECT_TRUE(std::isfinite(v));
  for (const auto& h : r.summary.history) EXPECT_TRUE(std::isfinite(h.hypervolume));
  // Valid points take over: at the end nobody is invalid.
  for (std::size_t i = 0; i < r.population.size(); ++i) EXPECT_TRUE(std::isfinite(r.population.violation[i]));
}

TEST(GaNsga2, FinalRankingEqualsAFreshRanking) {
  const Zdt problem(3, 5);
  Nsga2Options o;
  o.population = 16;
  o.termination.max_generations = 30;
  SerialEvaluator evaluator;
  const auto r = run_nsga2(problem, evaluator, o);
  Population fresh = r.population;
  NonDominatedSorter sorter;
  rank_population(fresh, sorter);
  EXPECT_EQ(fresh.rank, r.population.rank);
  EXPECT_EQ(fresh.crowding, r.population.crowding);
}

class Throwing final : public Problem {
 public:
  std::string name() const override { return "throwing"; }
  std::vector<Gene> genes() const override { return {Gene{0, 1}}; }
  std::size_t num_objectives() const override { return 2; }

 private:
  void do_evaluate(std::span<const double>, const EvaluationContext& c, std::span<double>,
                   std::span<double>) const override {
    if (c.generation == 2) throw std::runtime_error("model failure");
  }
};

TEST(GaNsga2, ProblemExceptionsPropagate) {
  Nsga2Options o;
  o.population = 4;
  o.termination.max_generations = 5;
  SerialEvaluator evaluator;
  EXPECT_THROW(run_nsga2(Throwing{}, evaluator, o), std::runtime_error);
}

TEST(GaNsga2, ThesisPreset) {
  const auto o = Nsga2Options::thesis(0.2, 20);
  EXPECT_EQ(o.population, 20u);
  EXPECT_EQ(o.crossover_probability, 0.8);
  EXPECT_EQ(o.mutation_probability_for(7), 0.2);
  EXPECT_EQ(o.termination.max_generations, 20u);
  EXPECT_EQ(Nsga2Options::thesis().mutation_probability_for(7), 0.01);
  const Nsga2Options d;
  EXPECT_EQ(d.crossover_probability, 0.9);
  EXPECT_EQ(d.eta_c, 20.0);
  EXPECT_EQ(d.eta_m, 20.0);
  EXPECT_DOUBLE_EQ(d.mutation_probability_for(8), 0.125);
}

}  // namespace
}  // namespace sptune::ga
