// Every class of bad input is refused with a ConfigError (a
// std::invalid_argument) whose message names the field and what is allowed.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "ga/config_error.hpp"
#include "ga/nsga2.hpp"
#include "ga/problems/zdt.hpp"
#include "ga/serial_evaluator.hpp"

namespace sptune::ga {
namespace {

// Runs with `change` applied to otherwise good options; returns the message.
std::string error_for(const std::function<void(Nsga2Options&)>& change, const Problem& problem = Zdt(1, 4)) {
  Nsga2Options o;
  o.population = 8;
  o.termination.max_generations = 2;
  change(o);
  SerialEvaluator evaluator;
  try {
    run_nsga2(problem, evaluator, o);
  } catch (const ConfigError& e) {
    const std::invalid_argument& base = e;  // callers may catch the standard type
    return base.what();
  }
  return "";
}

void expect_error(const std::function<void(Nsga2Options&)>& change, const std::string& field,
                  const std::string& allowed) {
  const std::string msg = error_for(change);
  EXPECT_NE(msg.find(field), std::string::npos) << msg;
  EXPECT_NE(msg.find(allowed), std::string::npos) << msg;
}

TEST(GaBadInput, GoodOptionsPass) { EXPECT_EQ(error_for([](Nsga2Options&) {}), ""); }

TEST(GaBadInput, PopulationTooSmallOrOdd) {
  for (std::size_t n : {0u, 2u, 3u, 7u, 21u})
    expect_error([n](Nsga2Options& o) { o.population = n; }, "population = " + std::to_string(n),
                 "even number >= 4");
}

TEST(GaBadInput, OperatorSettingsOutOfRange) {
  expect_error([](Nsga2Options& o) { o.crossover_probability = 1.5; }, "crossover_probability = 1.5", "[0, 1]");
  expect_error([](Nsga2Options& o) { o.crossover_probability = NAN; }, "crossover_probability", "[0, 1]");
  expect_error([](Nsga2Options& o) { o.mutation_probability = -0.1; }, "mutation_probability = -0.1", "[0, 1]");
  expect_error([](Nsga2Options& o) { o.eta_c = -1; }, "eta_c = -1", "[0, inf)");
  expect_error([](Nsga2Options& o) { o.eta_m = INFINITY; }, "eta_m", "[0, inf)");
}

TEST(GaBadInput, TerminationSettings) {
  expect_error([](Nsga2Options& o) { o.termination.max_generations = 0; }, "termination", "every criterion is 0");
  expect_error([](Nsga2Options& o) { o.termination.max_evaluations = 5; }, "termination.max_evaluations = 5",
               ">= population (8)");
  expect_error([](Nsga2Options& o) { o.termination.max_wall_seconds = -1; }, "termination.max_wall_seconds",
               "[0, inf)");
  expect_error([](Nsga2Options& o) { o.termination.stagnation_generations = 5; }, "stagnation_generations = 5",
               "needs a reference_point");
  expect_error([](Nsga2Options& o) { o.termination.stagnation_tolerance = -1e-3; }, "stagnation_tolerance",
               "[0, inf)");
}

TEST(GaBadInput, ReferencePointMustMatchTheObjectives) {
  expect_error([](Nsga2Options& o) { o.reference_point = {1.0}; }, "reference_point", "has 1 values");
  expect_error([](Nsga2Options& o) { o.reference_point = {1.0, NAN}; }, "reference_point[1]", "finite");
}

TEST(GaBadInput, SeedIndividuals) {
  expect_error([](Nsga2Options& o) { o.seed_individuals.assign(9, std::vector<double>(4, 0.0)); },
               "seed_individuals", "at most population (8)");
  expect_error([](Nsga2Options& o) { o.seed_individuals = {{0.1, 0.2}}; }, "seed_individuals[0]", "has 2 genes");
  expect_error([](Nsga2Options& o) { o.seed_individuals = {{0.1, 0.2, 2.0, 0.0}}; }, "seed_individuals[0][2] = 2",
               "outside the gene's bounds [0, 1]");
}

class BadBounds final : public Problem {
 public:
  std::string name() const override { return "bad_bounds"; }
  std::vector<Gene> genes() const override { return {Gene{0, 1}, Gene{3, 2}}; }
  std::size_t num_objectives() const override { return 2; }

 private:
  void do_evaluate(std::span<const double>, const EvaluationContext&, std::span<double>,
                   std::span<double>) const override {}
};

class NoObjectives final : public Problem {
 public:
  std::string name() const override { return "none"; }
  std::vector<Gene> genes() const override { return {Gene{0, 1}}; }
  std::size_t num_objectives() const override { return 0; }

 private:
  void do_evaluate(std::span<const double>, const EvaluationContext&, std::span<double>,
                   std::span<double>) const override {}
};

TEST(GaBadInput, ProblemWithLowerBoundAboveUpper) {
  const std::string msg = error_for([](Nsga2Options&) {}, BadBounds{});
  EXPECT_NE(msg.find("genes[1]: lower bound 3 > upper bound 2"), std::string::npos) << msg;
}

TEST(GaBadInput, ProblemWithoutObjectives) {
  const std::string msg = error_for([](Nsga2Options&) {}, NoObjectives{});
  EXPECT_NE(msg.find("num_objectives = 0"), std::string::npos) << msg;
}

}  // namespace
}  // namespace sptune::ga
