// The typed parameter path of a design (genes written into the controller's
// typed parameters, fuzzy genes as edited compiled evaluators, one
// controller per candidate reset per case) must simulate exactly what the
// JSON edge describes: the parameters written for the candidate, read back,
// with a fresh controller for every case. Bit for bit, on every example
// design and the fuzzy-rule design of the thesis.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "lib/config/json_loader.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/design_problem.hpp"
#include "optim/objective_catalogue.hpp"
#include "tests/optim/same_bits.hpp"

namespace sptune {
namespace {

using test::same_bits;

struct Design {
  ScenarioSpec spec;
  DesignSpec design;
  PreparedScenario prepared;
  std::vector<std::size_t> cases;
};

// A design's scenario with its cases cut to their first `horizon` seconds,
// or to their first `max_samples` samples where that is shorter (the ch4
// design samples at 10 us: 500 samples are enough to compare bits, and keep
// the sanitizer suite inside its time).
Design load_design(const std::string& file, double horizon, long max_samples = 500) {
  const ScenarioSpec spec = load_scenario_file(std::string(SPTUNE_SOURCE_DIR) + "/scenarios/" + file);
  const std::string path = std::string(SPTUNE_SOURCE_DIR) + "/scenarios/" + file;
  Design d{spec, load_from_json<DesignSpec>(*spec.design, JsonPath{path, "/design"}), prepare_scenario(spec, path), {}};
  for (std::size_t i = 0; i < d.prepared.cases.size(); ++i) {
    SimOptions& o = d.prepared.cases[i].options;
    o.horizon = std::min(horizon, static_cast<double>(max_samples) * o.sample_period);
    const auto& names = d.design.cases;  // none named: every case
    if (names.empty() || std::find(names.begin(), names.end(), d.prepared.cases[i].name) != names.end())
      d.cases.push_back(i);
  }
  return d;
}

class DesignParameterPath : public ::testing::TestWithParam<const char*> {};

TEST_P(DesignParameterPath, TypedGenesSimulateWhatTheWrittenParametersDescribe) {
  const Design d = load_design(GetParam(), 0.05);
  ASSERT_FALSE(d.cases.empty());
  const DesignProblem problem(d.design, d.prepared, d.cases, 3, d.spec.name);
  std::mt19937_64 rng(5);
  std::vector<std::vector<double>> xs;
  for (int i = 0; i < 3; ++i) {
    std::vector<double> x;
    for (const ga::Gene& g : problem.genes()) {
      const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
      double v = g.kind == ga::GeneKind::log ? g.lower * std::pow(g.upper / g.lower, u) : g.lower + u * (g.upper - g.lower);
      if (g.kind == ga::GeneKind::integer) v = std::round(v);
      x.push_back(v);
    }
    xs.push_back(x);
  }
  // The GA's path: one workspace, its typed parameters overwritten by each candidate in turn.
  const auto ws = problem.make_workspace();
  ClosedLoopSimulator sim;
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& x : xs) {
      const CandidateResult typed = problem.evaluate_candidate(x, sim);
      ASSERT_EQ(typed.summaries.size(), d.cases.size());
      EXPECT_GT(typed.summaries[0].stop_time, 0.0);
      // The JSON edge: the candidate's written parameters, read back.
      const CandidateResult json = problem.evaluate_params(problem.layout().parameters(x), sim);
      EXPECT_TRUE(same_bits(typed.objectives, json.objectives));
      EXPECT_TRUE(same_bits(typed.constraints, json.constraints));
      std::vector<double> objectives(problem.num_objectives()), constraints(problem.num_constraints());
      ga::EvaluationContext context;
      context.workspace = ws.get();
      problem.evaluate(x, context, objectives, constraints);
      EXPECT_TRUE(same_bits(typed.objectives, objectives));
      EXPECT_TRUE(same_bits(typed.constraints, constraints));
      // A fresh controller per case, as before one controller served all cases.
      for (std::size_t k = 0; k < d.cases.size(); ++k) {
        const auto controller = make_controller({d.design.controller, typed.params}, d.prepared.nominal, JsonPath{});
        const SimSummary s =
            sim.run(d.prepared.cases[d.cases[k]].setup(d.prepared.nominal), *controller, problem.case_seed_of(k));
        std::vector<double> values;
        for (const auto& o : d.design.objectives) values.push_back(objective_value(o, s.metrics));
        EXPECT_TRUE(same_bits(values, typed.per_case[k])) << "case " << k;
        EXPECT_EQ(s.status, typed.summaries[k].status);
      }
    }
}

INSTANTIATE_TEST_SUITE_P(ExampleDesigns, DesignParameterPath,
                         ::testing::Values("examples/robust_task_ismc.json", "examples/robust_fsmc_pi.json",
                                           "examples/robust_fuzzy_pid.json", "examples/robust_nfsmc.json",
                                           "examples/robust_hybrid_sync_smc.json", "examples/robust_pid.json",
                                           "examples/robust_joint_ismc.json", "thesis/ch4_fuzzy_pid_design.json",
                                           "thesis/ch5_task_fsmc_pi_design.json"));

TEST(DesignParameterPath, AGeneOutsideItsParameterBoundsIsRefusedNamingTheSearchKey) {
  Design d = load_design("examples/robust_task_ismc.json", 0.1);
  const DesignProblem problem(d.design, d.prepared, d.cases, 1, d.spec.name);
  auto params = problem.layout().typed_parameters();
  std::vector<double> x(problem.genes().size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = problem.genes()[i].lower;
  const auto names = problem.layout().gene_names();
  const auto it = std::find(names.begin(), names.end(), "phi");
  ASSERT_NE(it, names.end());
  x[static_cast<std::size_t>(it - names.begin())] = -1.0;  // phi must be > 0
  try {
    problem.layout().apply(x, *params);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/design/search/phi"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sptune
