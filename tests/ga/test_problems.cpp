#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "ga/config_error.hpp"
#include "ga/hypervolume.hpp"
#include "ga/non_dominated_sort.hpp"
#include "ga/problems/binh_korn.hpp"
#include "ga/problems/constr_ex.hpp"
#include "ga/problems/dtlz2.hpp"
#include "ga/problems/registry.hpp"
#include "ga/problems/zdt.hpp"

namespace sptune::ga {
namespace {

std::vector<double> eval(const Problem& p, const std::vector<double>& x, std::vector<double>* g = nullptr) {
  std::vector<double> f(p.num_objectives()), c(p.num_constraints());
  p.evaluate(x, {}, f, c);
  if (g) *g = c;
  return f;
}

TEST(GaProblems, ZdtOptimaLieOnTheirSampledFront) {
  // On the front x2..xn = 0 (g = 1): f = (x1, 1 - sqrt x1) for ZDT1/4,
  // (x1, 1 - x1^2) for ZDT2, (x1, 1 - sqrt x1 - x1 sin(10 pi x1)) for ZDT3.
  for (int id : {1, 2, 3, 4}) {
    const Zdt p(id);
    std::vector<double> x(p.genes().size(), 0.0);
    x[0] = 0.25;
    const auto f = eval(p, x);
    EXPECT_DOUBLE_EQ(f[0], 0.25);
    const double expected = id == 2 ? 1 - 0.0625 : id == 3 ? 1 - 0.5 - 0.25 * std::sin(2.5 * std::numbers::pi) : 0.5;
    EXPECT_NEAR(f[1], expected, 1e-12) << "zdt" << id;
  }
  // ZDT6 at x1 = 0.5: f1 = 1 - exp(-2) sin^6(3 pi) = 1, f2 = 1 - 1 = 0.
  const Zdt z6(6);
  std::vector<double> x(10, 0.0);
  x[0] = 0.5;
  const auto f = eval(z6, x);
  EXPECT_NEAR(f[0], 1.0, 1e-12);
  EXPECT_NEAR(f[1], 0.0, 1e-12);
}

TEST(GaProblems, ZdtSampledFrontsMatchKnownHypervolumes) {
  // Reference (1.1, 1.1): of the box [0, 1.1]^2 only the region under the
  // front is not dominated, so HV = 1.21 - integral_0^1 (1 - sqrt t) dt
  // = 1.21 - 1/3 for ZDT1. A 5000-point sample falls short by its staircase
  // error, well under 1e-3.
  EXPECT_NEAR(hypervolume(Zdt(1).pareto_front(5000), std::vector<double>{1.1, 1.1}), 1.21 - 1.0 / 3.0, 1e-3);
  // ZDT2: 1.21 - integral_0^1 (1 - t^2) dt = 1.21 - 2/3.
  EXPECT_NEAR(hypervolume(Zdt(2).pareto_front(5000), std::vector<double>{1.1, 1.1}), 1.21 - 2.0 / 3.0, 1e-3);
  // ZDT4's front is ZDT1's.
  EXPECT_EQ(Zdt(4).pareto_front(50), Zdt(1).pareto_front(50));
}

TEST(GaProblems, DisconnectedAndBiasedFrontsAreNonDominatedSamples) {
  for (int id : {3, 6}) {
    const auto front = Zdt(id).pareto_front(1000);
    ASSERT_GT(front.size(), 100u);
    const std::vector<double> feasible(front.size() / 2, 0.0);
    EXPECT_EQ(non_dominated_sort(front, 2, feasible).size(), 1u) << "zdt" << id;
  }
  // ZDT6's front starts at f1 = 1 - max exp(-4x) sin^6(6 pi x) = 0.2807753191.
  EXPECT_NEAR(Zdt(6).pareto_front(10)[0], 0.2807753191, 1e-9);
}

TEST(GaProblems, Dtlz2FrontIsTheUnitSphere) {
  const Dtlz2 p;
  EXPECT_EQ(p.genes().size(), 12u);
  const auto front = p.pareto_front(100);
  EXPECT_GE(front.size() / 3, 100u);
  for (std::size_t i = 0; i < front.size(); i += 3)
    EXPECT_NEAR(front[i] * front[i] + front[i + 1] * front[i + 1] + front[i + 2] * front[i + 2], 1.0, 1e-12);
  // Any x with x3..x12 = 1/2 is on the sphere.
  std::vector<double> x(12, 0.5);
  x[0] = 0.3;
  x[1] = 0.8;
  const auto f = eval(p, x);
  EXPECT_NEAR(f[0] * f[0] + f[1] * f[1] + f[2] * f[2], 1.0, 1e-12);
}

TEST(GaProblems, ConstrainedFrontsAreFeasibleAndFollowTheirParametrisation) {
  const BinhKorn bk;
  std::vector<double> g;
  for (double t : {0.0, 1.5, 3.0}) {  // diagonal x = y = t
    const auto f = eval(bk, {t, t}, &g);
    EXPECT_LE(g[0], 1e-12);
    EXPECT_LE(g[1], 0.0);
    EXPECT_NEAR(f[0], 8 * t * t, 1e-12);
  }
  const auto bk_front = bk.pareto_front(11);
  EXPECT_NEAR(bk_front[0], 0.0, 1e-12);
  EXPECT_NEAR(bk_front[1], 50.0, 1e-12);
  EXPECT_NEAR(bk_front[20], 136.0, 1e-12);  // x = 5, y = 3: 100 + 36
  EXPECT_NEAR(bk_front[21], 4.0, 1e-12);

  const ConstrEx ce;
  // x1 = 0.5 on the g1 boundary: x2 = 6 - 4.5 = 1.5, f2 = 2.5 / 0.5 = 5.
  const auto f = eval(ce, {0.5, 1.5}, &g);
  EXPECT_NEAR(g[0], 0.0, 1e-12);
  EXPECT_LE(g[1], 0.0);
  EXPECT_NEAR(f[1], 5.0, 1e-12);
  // Each sampled front point is the image of x = (f1, max(0, 6 - 9 f1)),
  // which is feasible.
  const auto front = ce.pareto_front(101);
  ASSERT_EQ(front.size(), 202u);
  for (std::size_t i = 0; i < front.size(); i += 2) {
    const double x1 = front[i];
    const auto fi = eval(ce, {x1, std::max(0.0, 6.0 - 9.0 * x1)}, &g);
    EXPECT_NEAR(fi[1], front[i + 1], 1e-9) << x1;
    EXPECT_LE(std::max(g[0], g[1]), 1e-12) << x1;
  }
}

TEST(GaProblems, RegistryKnowsEveryNameAndRejectsOthers) {
  for (const auto& name : test_problem_names()) EXPECT_EQ(make_test_problem(name)->name(), name);
  try {
    make_test_problem("zdt5");
    FAIL() << "zdt5 accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("zdt1, zdt2"), std::string::npos);
  }
  EXPECT_THROW(Zdt(5), ConfigError);
}

TEST(GaProblems, EvaluateChecksSpanSizes) {
  const Zdt p(1);
  std::vector<double> x(30, 0.1), f(3), g;
  EXPECT_THROW(p.evaluate(x, {}, f, g), std::invalid_argument);
}

}  // namespace
}  // namespace sptune::ga
