// Picking and refining the chosen design: the knee is taken in log10 for an
// objective whose front spans more than two decades (and only then), and a
// refinement is kept only when no weighted objective gets worse.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "optim/front_choice.hpp"
#include "optim/refinement.hpp"
#include "tests/optim/design_scenario.hpp"

namespace sptune {
namespace {

// f1 = 10^(-6 + 4t) spans four decades, f2 = 1 - t one unit, t = 0, 0.1, ..., 1.
std::vector<std::vector<double>> decades_front(double decades) {
  std::vector<std::vector<double>> front;
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.1 * k;
    front.push_back({std::pow(10.0, -6.0 + decades * t), 1.0 - t});
  }
  return front;
}

TEST(FrontChoice, AnObjectiveSpanningDecadesIsNormalisedInLog10) {
  const auto front = decades_front(4.0);
  const FrontScale s = front_scale(front);
  ASSERT_EQ(s.log.size(), 2u);
  EXPECT_TRUE(s.log[0]);
  EXPECT_FALSE(s.log[1]);
  EXPECT_NEAR(s.normalised(0, 1e-4), 0.5, 1e-12);  // halfway in decades
  EXPECT_NEAR(s.normalised(1, 0.25), 0.25, 1e-12);
  // In log10 both objectives fall linearly in t: the knee is t = 0.5. On
  // linear scales f1 stays near 0 until t ~ 0.8, which the knee would be.
  EXPECT_EQ(choose_point(front, std::nullopt), 5u);
  FrontScale linear = s;
  linear.log = {false, false};
  std::size_t best = 0;
  double best_d = 1e300;
  for (std::size_t k = 0; k < front.size(); ++k) {
    const double d = std::pow(linear.normalised(0, front[k][0]), 2) + std::pow(linear.normalised(1, front[k][1]), 2);
    if (d < best_d) best_d = d, best = k;
  }
  EXPECT_EQ(best, 8u) << "the linear knee this test contrasts with";
}

TEST(FrontChoice, TwoDecadesOrLessStayLinear) {
  const FrontScale s = front_scale(decades_front(1.99));  // nadir/ideal just under 100
  EXPECT_FALSE(s.log[0]);
  const FrontScale with_zero = front_scale({{0.0, 1.0}, {1.0, 0.0}, {1e3, -1.0}});  // no log of 0
  EXPECT_FALSE(with_zero.log[0]);
  EXPECT_FALSE(with_zero.log[1]);
  // A refined point beyond the ideal stays finite and below 0.
  const FrontScale l = front_scale(decades_front(4.0));
  EXPECT_LT(l.normalised(0, 1e-7), 0.0);
  EXPECT_TRUE(std::isfinite(l.normalised(0, 0.0)));
}

TEST(Refinement, AKeptPointWorsensNoWeightedObjective) {
  test::DesignScenario s = test::load_design_scenario("examples/robust_task_ismc.json", 0.2);
  s.design.refine.max_evaluations = 30;
  const DesignProblem problem(s.design, s.prepared, s.cases, 3, s.spec.name);
  ClosedLoopSimulator sim;
  std::vector<double> start;  // the search box's centre (geometric for log genes)
  for (const auto& g : problem.genes())
    start.push_back(g.kind == ga::GeneKind::log ? std::sqrt(g.lower * g.upper) : 0.5 * (g.lower + g.upper));
  const CandidateResult at_start = problem.evaluate_candidate(start, sim);
  ASSERT_EQ(at_start.violation(), 0.0);
  // A scale on which the base design sits at the nadir of every objective:
  // trading one objective for another would lower the scalarisation.
  FrontScale scale;
  for (double f : at_start.objectives) {
    scale.ideal.push_back(0.5 * f);
    scale.nadir.push_back(f);
  }
  scale.log.assign(at_start.objectives.size(), false);
  for (const std::vector<double>& weights :
       {std::vector<double>(at_start.objectives.size(), 1.0), [&] {
          std::vector<double> w(at_start.objectives.size(), 0.0);
          w[0] = 1.0;  // only the first objective is traded
          return w;
        }()}) {
    const RefineResult r = refine_design(problem, {.start = start, .start_result = at_start, .scale = scale, .weights = weights}, sim);
    EXPECT_GT(r.evaluations, 0);
    EXPECT_LE(r.scalar_after, r.scalar_before);
    for (std::size_t i = 0; i < weights.size(); ++i)
      if (weights[i] > 0.0) EXPECT_LE(r.result.objectives[i], at_start.objectives[i]) << "objective " << i;
    if (r.improved) {
      EXPECT_LT(r.scalar_after, r.scalar_before);
      const CandidateResult again = problem.evaluate_candidate(r.x, sim);
      for (std::size_t i = 0; i < weights.size(); ++i)
        if (weights[i] > 0.0) EXPECT_LE(again.objectives[i], at_start.objectives[i]) << "objective " << i;
    }
    std::cout << "refinement: improved " << r.improved << ", s " << r.scalar_before << " -> " << r.scalar_after << "\n";
  }
}

}  // namespace
}  // namespace sptune
