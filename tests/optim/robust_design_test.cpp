// Designs over sampled uncertainty (design.uncertainty): the aggregates over
// samples against independent computations on known data, point
// distributions reproduce the plain design exactly, the design samples and
// the out-of-sample proof's share no draw, and a failure-rate constraint
// leads the GA from an infeasible population to feasible designs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <set>

#include "lib/config/json_loader.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/design_proof.hpp"
#include "optim/design_run.hpp"
#include "optim/objective_aggregate.hpp"
#include "optim/verify/verification_problem.hpp"
#include "tests/optim/design_scenario.hpp"
#include "tests/optim/same_bits.hpp"

namespace sptune {
namespace {

ObjectiveSpec aggregate(const std::string& kind, std::optional<double> p = {}, std::optional<double> alpha = {}) {
  ObjectiveSpec o;
  o.metric = "rms_error";
  o.aggregate = kind;
  o.p = p;
  o.alpha = alpha;
  return o;
}

TEST(ObjectiveAggregate, QuantileAndCvarOfKnownData) {
  // 1..20 shuffled. R-7 quantile: h = p (n - 1); CVaR: the mean of the ceil(alpha n) largest.
  std::vector<double> v(20);
  for (int i = 0; i < 20; ++i) v[static_cast<std::size_t>(i)] = i + 1;
  std::shuffle(v.begin(), v.end(), std::mt19937(3));
  EXPECT_DOUBLE_EQ(aggregate_values(aggregate("quantile", 0.95), v), 19.05);  // h = 18.05: 19 + 0.05 (20 - 19)
  EXPECT_DOUBLE_EQ(aggregate_values(aggregate("quantile", 0.5), v), 10.5);
  EXPECT_DOUBLE_EQ(aggregate_values(aggregate("cvar", {}, 0.1), v), 19.5);   // (20 + 19) / 2
  EXPECT_DOUBLE_EQ(aggregate_values(aggregate("cvar", {}, 0.25), v), 18.0);  // (20 + ... + 16) / 5
  EXPECT_DOUBLE_EQ(aggregate_values(aggregate("cvar", {}, 0.01), v), 20.0);  // at least one value: the worst
  EXPECT_DOUBLE_EQ(aggregate_values(aggregate("cvar", {}, 1.0), v), 10.5);   // all: the mean
  EXPECT_DOUBLE_EQ(aggregate_values(aggregate("worst"), v), 20.0);
  EXPECT_DOUBLE_EQ(aggregate_values(aggregate("mean"), v), 10.5);
  // A value that could not be computed is the worst there is.
  v.push_back(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(aggregate_values(aggregate("cvar", {}, 0.01), v), std::numeric_limits<double>::infinity());
  EXPECT_EQ(aggregate_values(aggregate("quantile", 0.99), v), std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(aggregate_values(aggregate("quantile", 0.5), v), 11.0);
}

TEST(ObjectiveAggregate, QuantileAndCvarAgreeWithABruteForceOnRandomData) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const std::size_t n = 1 + rng() % 40;
    std::vector<double> v(n);
    for (double& x : v) x = std::lognormal_distribution<double>(0.0, 2.0)(rng);
    const double p = std::uniform_real_distribution<double>(0.01, 0.99)(rng);
    const double alpha = std::uniform_real_distribution<double>(0.01, 1.0)(rng);
    // Independent: the quantile by counting, the CVaR by repeated removal of the maximum.
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    const double h = p * static_cast<double>(n - 1);
    const std::size_t below = static_cast<std::size_t>(h);
    const double q = n == 1 ? sorted[0] : sorted[below] + (h - below) * (sorted[std::min(below + 1, n - 1)] - sorted[below]);
    std::vector<double> left = v;
    double sum = 0.0;
    std::size_t k = 0;
    while (static_cast<double>(k) < alpha * static_cast<double>(n) - 1e-12 || k == 0) {
      const auto it = std::max_element(left.begin(), left.end());
      sum += *it;
      left.erase(it);
      ++k;
    }
    EXPECT_NEAR(aggregate_values(aggregate("quantile", p), v), q, 1e-12 * std::abs(q)) << trial;
    EXPECT_NEAR(aggregate_values(aggregate("cvar", {}, alpha), v), sum / static_cast<double>(k), 1e-12 * sum) << trial;
  }
}

using test::same_bits;

TEST(RobustDesign, PointDistributionsGiveThePlainTwoCaseDesignExactly) {
  // Every uncertain parameter fixed at what both cases have: no delay, the
  // plant's masses as the model's.
  test::DesignScenario s = test::load_design_scenario("examples/robust_task_ismc.json", 0.2);
  s.design.ga.population = 8;
  s.design.ga.generations = 2;
  const DesignProblem plain(s.design, s.prepared, s.cases, 4, s.spec.name);
  s.spec.uncertainty = nlohmann::json::parse(R"({"parameters": {
      "computation_delay": {"distribution": "choice", "values": [0]},
      "leg_mass_scale": {"distribution": "uniform", "min": 1, "max": 1},
      "platform_mass_scale": {"distribution": "choice", "values": [1]}}})");
  DesignSpec sampled_design = s.design;
  sampled_design.uncertainty = DesignUncertaintySpec{.samples = 3, .verify_samples = 10};
  const DesignProblem sampled(sampled_design, s.prepared, s.cases, 4, s.spec.name,
                              draw_design_samples(s.spec, s.path, sampled_design, s.cases, 4), s.path);
  ASSERT_EQ(sampled.samples()->count(), 3u);
  const DesignResult a = run_design(plain, {.seed = 4, .threads = 1});
  const DesignResult b = run_design(sampled, {.seed = 4, .threads = 2});
  ASSERT_EQ(a.ga.population.size(), b.ga.population.size());
  for (std::size_t i = 0; i < a.ga.population.size(); ++i) {
    EXPECT_TRUE(same_bits(a.ga.population.x(i), b.ga.population.x(i))) << i;
    EXPECT_TRUE(same_bits(a.ga.population.f(i), b.ga.population.f(i))) << i;
    EXPECT_TRUE(same_bits(a.ga.population.g(i), b.ga.population.g(i))) << i;
  }
  // The mean over 3 x 2 equal values is the mean over 2 to the rounding of
  // the sum (it adds six terms instead of two).
  s.design.objectives[0].aggregate = sampled_design.objectives[0].aggregate = "mean";
  const DesignProblem plain_mean(s.design, s.prepared, s.cases, 4, s.spec.name);
  const DesignProblem sampled_mean(sampled_design, s.prepared, s.cases, 4, s.spec.name,
                                   draw_design_samples(s.spec, s.path, sampled_design, s.cases, 4), s.path);
  ClosedLoopSimulator sim;
  const std::vector<double> x = a.final_x;
  const CandidateResult pm = plain_mean.score_candidate(x, sim), sm = sampled_mean.score_candidate(x, sim);
  EXPECT_NEAR(pm.objectives[0], sm.objectives[0], 1e-14 * pm.objectives[0]);
  EXPECT_EQ(pm.objectives[1], sm.objectives[1]);
  EXPECT_EQ(sm.per_case.size(), 6u);
}

TEST(RobustDesign, DesignSamplesAndTheOutOfSampleProofShareNoDraw) {
  const test::DesignScenario s = test::load_design_scenario("examples/sampled_task_ismc.json", 0.1);
  DesignSpec design = s.design;
  design.uncertainty->samples = 200;
  for (std::uint64_t seed : {1u, 2u, 77u}) {
    const auto samples = draw_design_samples(s.spec, s.path, design, s.cases, seed);
    ASSERT_TRUE(samples);
    const std::size_t n = 200 + design.uncertainty->extra_samples.size();  // the corners draw too
    ASSERT_EQ(samples->count(), n);
    std::set<std::vector<double>> design_draws(samples->values.begin(), samples->values.end());
    EXPECT_EQ(design_draws.size(), n);  // and they vary
    std::set<std::uint64_t> design_seeds;
    for (std::size_t j = 0; j < n; ++j) design_seeds.insert(design_sample_seed(seed, j));
    for (std::size_t i = 0; i < 1000; ++i) {
      const std::uint64_t proof = sample_seed(proof_seed(seed), i);  // what the proof's verify draws with
      EXPECT_FALSE(design_seeds.count(proof)) << "seed " << seed << ", sample " << i;
      EXPECT_FALSE(design_draws.count(samples->uncertainty.draw(proof))) << "seed " << seed << ", sample " << i;
    }
  }
}

TEST(RobustDesign, ExtraSamplesPinTheirParametersAndDrawTheRestAfterTheRandomOnes) {
  const test::DesignScenario s = test::load_design_scenario("examples/sampled_task_ismc.json", 0.1);
  DesignSpec plain = s.design;
  plain.uncertainty->samples = 5;
  plain.uncertainty->extra_samples.clear();
  DesignSpec pinned = plain;
  pinned.uncertainty->extra_samples = {{{"payload_mass", 0.0}, {"leg_mass_scale", 0.9}}, {{"payload_mass", 250.0}}};
  const auto a = draw_design_samples(s.spec, s.path, plain, s.cases, 3);
  const auto b = draw_design_samples(s.spec, s.path, pinned, s.cases, 3);
  ASSERT_TRUE(a && b);
  ASSERT_EQ(b->count(), 7u);
  ASSERT_EQ(b->cases.size(), 7u * s.cases.size());
  for (std::size_t j = 0; j < 5; ++j) EXPECT_EQ(a->values[j], b->values[j]) << j;  // the random draws unchanged
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(b->names.begin(), b->names.end(), name) - b->names.begin());
  };
  for (std::size_t e = 0; e < 2; ++e) {
    const std::vector<double> drawn = b->uncertainty.draw(design_sample_seed(3, 5 + e));
    for (std::size_t i = 0; i < b->names.size(); ++i) {
      const auto& pins = pinned.uncertainty->extra_samples[e];
      const auto pin = pins.find(b->names[i]);
      EXPECT_EQ(b->values[5 + e][i], pin == pins.end() ? drawn[i] : pin->second) << e << " " << b->names[i];
    }
  }
  EXPECT_EQ(b->values[5][column("payload_mass")], 0.0);
  EXPECT_EQ(b->values[6][column("payload_mass")], 250.0);
}

TEST(RobustDesign, AFailureRateConstraintLeadsFromAnInfeasiblePopulationToFeasibleDesigns) {
  // A 0.2 mm limit over 0-250 kg of payload with a one-sample delay, in the
  // first 0.6 s of ch5_fast: no member of the initial population meets it on
  // three of four samples; at most one of four may fail.
  test::DesignScenario s = test::load_design_scenario("examples/sampled_task_ismc.json", 0.6);
  s.design.ga.population = 12;
  s.design.ga.generations = 6;
  s.design.uncertainty->samples = 4;
  s.design.constraints = {ConstraintSpec{.type = "max_failure_rate", .limit = 0.25}};
  s.design.search.at("kp") = GainRange{.lower = 1e3, .upper = 1e6, .log = true};
  s.design.search.at("kd") = GainRange{.lower = 20, .upper = 5000, .log = true};
  s.design.ga.seed_with_base = false;
  (*s.spec.uncertainty)["limits"][0]["max"] = 0.0002;
  const DesignProblem problem(s.design, s.prepared, s.cases, 1, s.spec.name,
                              draw_design_samples(s.spec, s.path, s.design, s.cases, 1), s.path);
  const DesignResult r = run_design(problem, {.seed = 1, .threads = 2});
  ASSERT_FALSE(r.ga.summary.history.empty());
  EXPECT_EQ(r.ga.summary.history.front().front_size, 0u) << "the initial population has a feasible member";
  ASSERT_FALSE(r.front.empty()) << "no feasible design after " << s.design.ga.generations << " generations";
  EXPECT_LE(r.final_result.failures(), 1u);
  EXPECT_LE(r.final_result.violation(), 0.0);
}

}  // namespace
}  // namespace sptune

namespace sptune {
namespace {

TEST(RobustDesign, StepLimitsAreTheWorstStepMetricsOfTheirCases) {
  // The thesis step scenario (10 mm in x, no load and 200 kg) with a task
  // ISMC design limiting overshoot, settling and rise time.
  const std::string path = std::string(SPTUNE_SOURCE_DIR) + "/scenarios/thesis/ch5_step.json";
  ScenarioSpec spec = load_scenario_file(path);
  spec.simulation.horizon = 0.3;
  const nlohmann::json design_json = nlohmann::json::parse(R"({
    "controller": "task_ismc", "params": {"g1": 117, "k": 7983, "kp": 4e4, "kd": 200, "phi": 0.01},
    "search": {"kp": {"lower": 1e3, "upper": 1e5, "log": true}},
    "objectives": [{"metric": "rms_error"}],
    "constraints": [{"type": "max_overshoot", "limit": 2},
                    {"type": "max_settling_time", "limit": 0.05, "cases": ["loaded_200kg"]},
                    {"type": "max_rise_time", "limit": 0.01}]})");
  const DesignSpec design = load_from_json<DesignSpec>(design_json, JsonPath{path, "/design"});
  const PreparedScenario prepared = prepare_scenario(spec, path);
  const DesignProblem problem(design, prepared, {0, 1}, 1, spec.name, std::nullopt, path);
  ClosedLoopSimulator sim;
  for (double kp : {3e3, 4e4, 9e4}) {
    const CandidateResult r = problem.score_candidate(std::vector<double>{kp}, sim);
    ASSERT_EQ(r.summaries.size(), 2u);
    ASSERT_TRUE(r.summaries[0].metrics.step && r.summaries[1].metrics.step);
    const StepMetrics& a = *r.summaries[0].metrics.step;
    const StepMetrics& b = *r.summaries[1].metrics.step;
    const double inf = std::numeric_limits<double>::infinity();
    const auto excess = [](double v, double limit) { return std::min((v - limit) / limit, 10.0); };
    EXPECT_DOUBLE_EQ(r.constraints[1], excess(std::max(a.overshoot_percent, b.overshoot_percent), 2.0)) << kp;
    EXPECT_DOUBLE_EQ(r.constraints[2], excess(b.settling_time.value_or(inf), 0.05)) << kp;  // the loaded case only
    EXPECT_DOUBLE_EQ(r.constraints[3], excess(std::max(a.rise_time.value_or(inf), b.rise_time.value_or(inf)), 0.01))
        << kp;
  }
}

}  // namespace
}  // namespace sptune
