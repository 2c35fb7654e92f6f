// Every OpenMP region a user's run goes through, on two threads: the design
// run's evaluator over the design problem (task ISMC on sampled uncertainty,
// and the fuzzy-tuned PID), the fixed-step certificate, the out-of-sample
// proof, verification with its sensitivities (the simulation batch), and the
// network training. Built for ThreadSanitizer (preset tsan), where a data race
// in any of them fails the test (halt_on_error); each region's result must
// also equal its one-thread result bit for bit.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lib/config/json_loader.hpp"
#include "lib/model/platform.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/design_certificate.hpp"
#include "optim/design_proof.hpp"
#include "optim/design_run.hpp"
#include "optim/verify/verification_run.hpp"
#include "tests/optim/design_scenario.hpp"
#include "tests/nn/tiny_fk_training.hpp"
#include "tests/optim/same_bits.hpp"

namespace sptune {
namespace {

using test::same_bits;

// A small version of a committed scenario: 0.2 s; a design of population 8 over two generations.
test::DesignScenario load(const std::string& file) {
  test::DesignScenario s = test::load_design_scenario(file, 0.2);
  s.design.ga.population = 8;
  s.design.ga.generations = 2;
  s.design.refine.max_evaluations = 6;
  if (s.design.uncertainty) {
    s.design.uncertainty->samples = 2;
    s.design.uncertainty->verify_samples = 4;
  }
  return s;
}

void expect_same_population(const DesignResult& a, const DesignResult& b) {
  ASSERT_EQ(a.ga.population.size(), b.ga.population.size());
  for (std::size_t i = 0; i < a.ga.population.size(); ++i) {
    EXPECT_TRUE(same_bits(a.ga.population.x(i), b.ga.population.x(i))) << i;
    EXPECT_TRUE(same_bits(a.ga.population.f(i), b.ga.population.f(i))) << i;
  }
  EXPECT_EQ(a.final_x, b.final_x);
}

TEST(ParallelRegions, SampledTaskIsmcDesignWithItsCertificateAndProof) {
  test::DesignScenario s = load("examples/sampled_task_ismc.json");
  // Eight candidates over two generations rarely meet the chattering limit,
  // and the certificate and proof need a front.
  std::erase_if(s.design.constraints, [](const ConstraintSpec& c) { return c.type == "max_chattering"; });
  const DesignProblem problem(s.design, s.prepared, s.cases, 1, s.spec.name,
                              draw_design_samples(s.spec, s.path, s.design, s.cases, 1), s.path);
  const DesignResult two = run_design(problem, {.seed = 1, .threads = 2});
  expect_same_population(run_design(problem, {.seed = 1, .threads = 1}), two);
  ASSERT_FALSE(two.front.empty());
  const auto certificate = certify_design(problem, two, 2);
  ASSERT_TRUE(certificate.has_value());
  const auto proofs = prove_design(problem, s.spec, s.path, two, {.seed = 1, .threads = 2});
  const auto proofs_one = prove_design(problem, s.spec, s.path, two, {.seed = 1, .threads = 1});
  ASSERT_FALSE(proofs.empty());
  ASSERT_EQ(proofs.size(), proofs_one.size());
  EXPECT_EQ(proofs.front().failures, proofs_one.front().failures);
}

TEST(ParallelRegions, FuzzyPidDesignWithRefinement) {
  const test::DesignScenario s = load("examples/robust_fuzzy_pid.json");
  const DesignProblem problem(s.design, s.prepared, s.cases, 1, s.spec.name);
  const DesignResult two = run_design(problem, {.seed = 3, .threads = 2});
  expect_same_population(run_design(problem, {.seed = 3, .threads = 1}), two);
}

TEST(ParallelRegions, VerificationAndItsSensitivities) {
  const test::DesignScenario s = load("thesis/verify_task_ismc.json");
  const auto u = load_from_json<UncertaintySpec>(*s.spec.uncertainty, JsonPath{s.path, "/uncertainty"});
  const VerificationProblem problem(s.spec, s.path, u, s.cases, *s.spec.controller);
  const VerifyOptions base{.samples = 6, .seed = 5, .threads = 2, .batch = 3, .sensitivity = true};
  VerifyOptions one = base;
  one.threads = 1;
  const VerificationResult a = run_verification(problem, base);
  const VerificationResult b = run_verification(problem, one);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) EXPECT_EQ(a.samples[i].metrics, b.samples[i].metrics) << i;
  ASSERT_EQ(a.sensitivity.size(), b.sensitivity.size());
  ASSERT_FALSE(a.sensitivity.empty());
  for (std::size_t i = 0; i < a.sensitivity.size(); ++i) EXPECT_EQ(a.sensitivity[i].rank_key, b.sensitivity[i].rank_key) << i;
}

TEST(ParallelRegions, ForwardKinematicsNetworkTraining) {
  const Platform platform = Platform::from_spec(default_scenario().platform);
  FkTrainingOptions o = test::tiny_fk_training();
  o.threads = 2;
  const FkNetwork two = train_fk_network(platform, o);
  o.threads = 1;
  EXPECT_EQ(two.mlp().parameters(), train_fk_network(platform, o).mlp().parameters());
}

}  // namespace
}  // namespace sptune
