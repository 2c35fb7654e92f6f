// A design candidate evaluated part by part -- one simulation of one case
// under one design sample each, on workspaces of their own, in any order --
// and combined gives the bits of the whole candidate's evaluation: what lets
// the MPI farm spread a candidate's simulations over workers and still give
// the results of one thread. Checked on a sampled design with failure
// limits, a failure-rate, chattering and min_gain constraint, and on a
// two-case step design with step limits, at points across the search box
// (its corners included, where some simulations do not finish); an OpenMP
// team gives the same bits by parts (a small batch) and by candidates.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "ga/openmp_evaluator.hpp"
#include "optim/design_problem.hpp"
#include "optim/design_samples.hpp"
#include "tests/optim/design_scenario.hpp"
#include "tests/optim/same_bits.hpp"

namespace sptune {
namespace {

using test::same_bits;

std::vector<std::vector<double>> points_across(const DesignProblem& p, std::size_t random_points) {
  std::vector<std::vector<double>> xs{p.layout().lower_corner(), p.layout().upper_corner()};
  std::mt19937_64 rng(5);
  const auto genes = p.genes();
  for (std::size_t i = 0; i < random_points; ++i) {
    std::vector<double> x;
    for (const auto& g : genes) x.push_back(std::uniform_real_distribution<double>(g.lower, g.upper)(rng));
    xs.push_back(std::move(x));
  }
  return xs;
}

// Whole against parts for each point; returns how many points had a simulation that did not finish.
std::size_t expect_parts_combine_to_the_whole(const DesignProblem& p, const std::vector<std::vector<double>>& xs) {
  const std::size_t parts = p.num_parts(), width = p.part_size(), m = p.num_objectives(), k = p.num_constraints();
  std::size_t unfinished = 0;
  std::mt19937_64 rng(9);
  for (std::size_t c = 0; c < xs.size(); ++c) {
    const auto ws = p.make_workspace();
    std::vector<double> f(m), g(k);
    p.evaluate(xs[c], {1, 0, c, ws.get()}, f, g);
    // Each part on its own workspace, in a shuffled order.
    std::vector<std::size_t> order(parts);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<double> values(parts * width);
    for (std::size_t part : order) {
      const auto own = p.make_workspace();
      p.evaluate_part(xs[c], {1, 0, c, own.get()}, part, std::span<double>(values).subspan(part * width, width));
    }
    std::vector<double> fc(m), gc(k);
    p.combine_parts(xs[c], values, fc, gc);
    EXPECT_TRUE(same_bits(f, fc)) << "point " << c;
    EXPECT_TRUE(same_bits(g, gc)) << "point " << c;
    for (std::size_t part = 0; part < parts; ++part) unfinished += values[part * width] == 0.0 ? 1 : 0;
  }
  return unfinished;
}

TEST(DesignParts, ASampledCandidateCombinedFromItsSimulationsIsTheWholeCandidate) {
  test::DesignScenario s = test::load_design_scenario("examples/sampled_task_ismc.json", 0.15);
  s.design.uncertainty->samples = 3;
  s.design.constraints.push_back(ConstraintSpec{.type = "min_gain", .param = "kd", .bound = std::vector<double>{150}});
  const DesignProblem p(s.design, s.prepared, s.cases, 1, s.spec.name,
                        draw_design_samples(s.spec, s.path, s.design, s.cases, 1), s.path);
  ASSERT_EQ(p.num_parts(), p.samples()->cases.size());
  ASSERT_GE(p.num_parts(), 4u);  // 3 samples and the design's extra ones, per case
  ASSERT_FALSE(p.samples()->uncertainty.limits.empty());
  const std::size_t unfinished = expect_parts_combine_to_the_whole(p, points_across(p, 4));
  RecordProperty("unfinished_simulations", static_cast<int>(unfinished));
}

TEST(DesignParts, AStepDesignCombinedFromItsCasesIsTheWholeCandidate) {
  test::DesignScenario s = test::load_design_scenario("thesis/ch5_step.json", 0.3);
  s.design = load_from_json<DesignSpec>(nlohmann::json::parse(R"({
    "controller": "task_ismc", "params": {"g1": 117, "k": 7983, "kp": 4e4, "kd": 200, "phi": 0.01},
    "search": {"kp": {"lower": 1e2, "upper": 1e7, "log": true}, "k": {"lower": 10, "upper": 1e6, "log": true}},
    "objectives": [{"metric": "rms_error"}, {"metric": "chattering", "aggregate": "mean"}],
    "constraints": [{"type": "max_overshoot", "limit": 2},
                    {"type": "max_settling_time", "limit": 0.05, "cases": ["loaded_200kg"]},
                    {"type": "max_rise_time", "limit": 0.01}, {"type": "max_peak_force", "limit": 5000}]})"),
                                        JsonPath{s.path, "/design"});
  const DesignProblem p(s.design, s.prepared, s.cases, 1, s.spec.name, std::nullopt, s.path);
  ASSERT_EQ(p.num_parts(), 2u);
  const std::size_t unfinished = expect_parts_combine_to_the_whole(p, points_across(p, 6));
  EXPECT_GT(unfinished, 0u) << "no point of the box has a simulation that does not finish: the divergence path is "
                               "not exercised";
}

TEST(DesignParts, AnOpenMpTeamGivesTheWholeCandidatesBitsByPartsOrByCandidates) {
  test::DesignScenario s = test::load_design_scenario("examples/sampled_task_ismc.json", 0.1);
  s.design.uncertainty->samples = 2;
  const DesignProblem p(s.design, s.prepared, s.cases, 1, s.spec.name,
                        draw_design_samples(s.spec, s.path, s.design, s.cases, 1), s.path);
  const auto xs = points_across(p, 3);
  ga::EvaluationBatch batch;
  batch.dimension = xs[0].size();
  batch.first_index = 7;  // a chunk of a larger batch
  for (const auto& x : xs) {
    batch.decisions.insert(batch.decisions.end(), x.begin(), x.end());
    batch.seeds.push_back(batch.seeds.size() + 1);
  }
  const std::size_t m = p.num_objectives(), k = p.num_constraints();
  std::vector<std::vector<double>> f(xs.size(), std::vector<double>(m)), g(xs.size(), std::vector<double>(k));
  for (std::size_t c = 0; c < xs.size(); ++c) p.evaluate(xs[c], {}, f[c], g[c]);  // whole, one by one
  // Five candidates: by candidates on one thread (5 >= 4 per thread), by parts on two (5 < 8).
  for (int threads : {1, 2}) {
    ga::EvaluationResults r;
    r.resize(xs.size(), m, k);
    ga::OpenMpEvaluator(threads).evaluate(p, batch, r);
    for (std::size_t c = 0; c < xs.size(); ++c) {
      EXPECT_TRUE(same_bits(f[c], r.f(c))) << threads << " threads, candidate " << c;
      EXPECT_TRUE(same_bits(g[c], r.g(c))) << threads << " threads, candidate " << c;
    }
  }
  // Units in two ranges cut inside the first candidate, as a farm's chunks are.
  ga::OpenMpEvaluator team(2);
  const std::size_t parts = p.num_parts(), width = p.part_size(), units = xs.size() * parts, cut = parts / 2;
  std::vector<double> values(units * width);
  team.evaluate_parts(p, batch, cut, units - cut, std::span<double>(values).subspan(cut * width));
  team.evaluate_parts(p, batch, 0, cut, std::span<double>(values).first(cut * width));
  for (std::size_t c = 0; c < xs.size(); ++c) {
    std::vector<double> fc(m), gc(k);
    p.combine_parts(batch.x(c), std::span<const double>(values).subspan(c * parts * width, parts * width), fc, gc);
    EXPECT_TRUE(same_bits(f[c], fc)) << c;
    EXPECT_TRUE(same_bits(g[c], gc)) << c;
  }
}

TEST(DesignParts, APartOutOfRangeOrTheWrongSizeIsRefused) {
  test::DesignScenario s = test::load_design_scenario("examples/sampled_task_ismc.json", 0.05);
  s.design.uncertainty->samples = 1;
  const DesignProblem p(s.design, s.prepared, s.cases, 1, s.spec.name,
                        draw_design_samples(s.spec, s.path, s.design, s.cases, 1), s.path);
  const auto x = p.layout().lower_corner();
  std::vector<double> values(p.part_size());
  EXPECT_THROW(p.evaluate_part(x, {}, p.num_parts(), values), std::invalid_argument);
  std::vector<double> short_values(p.part_size() - 1);
  EXPECT_THROW(p.evaluate_part(x, {}, 0, short_values), std::invalid_argument);
  std::vector<double> f(p.num_objectives()), g(p.num_constraints());
  EXPECT_THROW(p.combine_parts(x, values, f, g), std::invalid_argument);  // one part's values for all of them
}

}  // namespace
}  // namespace sptune
