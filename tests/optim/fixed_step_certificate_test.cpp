// The fixed-step certificate against tight CVODE: it must flag a step that
// is too coarse (and name one that passes), pass the default design's
// settings, and `"method": "auto"` must pick RK4 where RK4 is accurate and
// then simulate exactly as an explicit RK4 run.
#include <gtest/gtest.h>

#include <filesystem>

#include "lib/config/json_file.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/design_certificate.hpp"
#include "optim/integrator_choice.hpp"

namespace sptune {
namespace {

// The two-case design's scenario reduced to its loaded case (200 kg +
// friction + 50 N) at Ts = 5 ms, one RK4 step per sample, thesis gains.
ScenarioSpec coarse_loaded_case() {
  ScenarioSpec spec = embedded_scenario("examples/robust_task_ismc");
  std::erase_if(spec.cases, [](const CaseSpec& c) { return c.name != "loaded_200kg"; });
  spec.simulation.sample_period = 5e-3;
  spec.simulation.integrator.method = IntegratorMethod::rk4;
  spec.simulation.integrator.rk4_max_step = 5e-3;
  return spec;
}

TEST(FixedStepCertificate, FlagsOneRk4StepPerSampleAt5msAndNamesAStepThatPasses) {
  const ScenarioSpec spec = coarse_loaded_case();
  ASSERT_EQ(spec.cases.size(), 1u);
  const PreparedScenario prepared = prepare_scenario(spec, "test");
  const FixedStepCertificate c =
      certify_simulations(prepared, *spec.controller, {.cases = {0}, .checked = spec.simulation.integrator, .threads = 2});
  EXPECT_FALSE(c.passed);
  EXPECT_GT(c.worst, c.threshold);
  EXPECT_DOUBLE_EQ(c.step, 5e-3);
  ASSERT_TRUE(c.passing_rk4_max_step.has_value()) << certificate_summary(c);
  EXPECT_LT(*c.passing_rk4_max_step, 5e-3);
  EXPECT_NE(certificate_summary(c).find("rk4_max_step"), std::string::npos);
  // The advice holds: certified again at the suggested step, it passes.
  IntegratorSpec finer = spec.simulation.integrator;
  finer.rk4_max_step = *c.passing_rk4_max_step;
  const FixedStepCertificate again =
      certify_simulations(prepared, *spec.controller, {.cases = {0}, .checked = finer, .threads = 2});
  EXPECT_TRUE(again.passed) << certificate_summary(again);
  EXPECT_LE(again.worst, again.threshold);
}

TEST(FixedStepCertificate, PassesTheDefaultDesignSettingsWithItsCommittedGains) {
  // The default design's objectives, at its settings and over its design
  // samples, for the gains it committed.
  const std::filesystem::path root = SPTUNE_SOURCE_DIR;
  const nlohmann::json gains = read_json_file(root / "results/default-design/gains.json");
  const ScenarioSpec spec = embedded_scenario("design");
  ASSERT_TRUE(spec.design.has_value());
  const DesignSpec design = load_from_json<DesignSpec>(*spec.design, JsonPath{"design", "/design"});
  const PreparedScenario prepared = prepare_scenario(spec, "design");
  const DesignProblem problem(design, prepared, all_cases(prepared), 1, spec.name,
                              draw_design_samples(spec, "design", design, all_cases(prepared), 1), "design");
  const FixedStepCertificate c =
      certify_design_params(problem, {gains.at("controller").at("params")}, {"committed gains"}, 2);
  EXPECT_TRUE(c.passed) << certificate_summary(c);
  EXPECT_EQ(c.candidates.size(), 1u);
  EXPECT_DOUBLE_EQ(c.step, spec.simulation.integrator.rk4_max_step);
  // And the committed run says the same of its candidates.
  const nlohmann::json run = read_json_file(root / "results/default-design/run.json");
  ASSERT_TRUE(run.contains("fixed_step_certificate"));
  EXPECT_TRUE(run["fixed_step_certificate"].at("passed").get<bool>());
  EXPECT_GE(run["fixed_step_certificate"].at("candidates").size(), 2u);
}

TEST(FixedStepCertificate, ReferenceAgreesWithAMuchTighterCvodeRun) {
  // The certificate is only as good as its reference: on the default
  // design's loaded case the reference must sit far inside the threshold
  // of a CVODE run at rtol 1e-11.
  const std::filesystem::path root = SPTUNE_SOURCE_DIR;
  const nlohmann::json gains = read_json_file(root / "results/default-design/gains.json");
  const ControllerSpec controller =
      load_from_json<ControllerSpec>(gains.at("controller"), JsonPath{"gains.json", "/controller"});
  const ScenarioSpec spec = embedded_scenario("design");
  const PreparedScenario prepared = prepare_scenario(spec, "design");
  ClosedLoopSimulator sim;
  IntegratorSpec tight = certificate_reference();
  tight.rtol = 1e-11;
  tight.atol = 1e-15;
  for (std::size_t k = 0; k < prepared.cases.size(); ++k) {
    std::vector<double> q[2];
    for (int i = 0; i < 2; ++i) {
      sim.override_integrator(i == 0 ? certificate_reference() : tight);
      auto ctrl = make_controller(controller, prepared.nominal, {});
      const SimSummary r = sim.run(prepared.cases[k].setup(prepared.nominal), *ctrl, case_seed(1, k));
      ASSERT_TRUE(r.ok()) << r.reason;
      q[i] = tracking_quantities(r.metrics);
    }
    for (std::size_t j = 0; j < q[0].size(); ++j)
      EXPECT_LT(std::abs(q[0][j] - q[1][j]), 1e-3 * std::abs(q[1][j])) << prepared.cases[k].name << " "
                                                                       << tracking_quantity_names()[j];
  }
}

// The default scenario of `sptune simulate` (Ts = 0.1 ms), its first second.
ScenarioSpec default_simulation(double horizon = 1.0) {
  ScenarioSpec spec = embedded_scenario("simulate");
  spec.simulation.horizon = horizon;
  for (auto& c : spec.cases) c.horizon.reset();
  return spec;
}

TEST(IntegratorChoice, AutoPicksRk4ForTheDefaultScenarioAndSimulatesAsExplicitRk4) {
  ScenarioSpec spec = default_simulation();
  spec.simulation.integrator.method = IntegratorMethod::automatic;
  PreparedScenario prepared = prepare_scenario(spec, "default");
  const auto choice = resolve_auto_integrator(prepared, all_cases(prepared), *spec.controller, 1, 2);
  ASSERT_TRUE(choice.has_value());
  EXPECT_EQ(choice->chosen.method, IntegratorMethod::rk4) << integrator_choice_summary(*choice);
  for (const PreparedCase& c : prepared.cases) EXPECT_EQ(c.options.integrator.method, IntegratorMethod::rk4);

  ScenarioSpec explicit_rk4 = default_simulation();
  explicit_rk4.simulation.integrator = choice->chosen;
  const PreparedScenario plain = prepare_scenario(explicit_rk4, "default");
  ClosedLoopSimulator sim;
  for (std::size_t k = 0; k < prepared.cases.size(); ++k) {
    auto a = make_controller(*spec.controller, prepared.nominal, {});
    auto b = make_controller(*spec.controller, plain.nominal, {});
    const SimSummary ra = sim.run(prepared.cases[k].setup(prepared.nominal), *a, case_seed(1, k));
    const SimSummary rb = sim.run(plain.cases[k].setup(plain.nominal), *b, case_seed(1, k));
    ASSERT_TRUE(ra.ok() && rb.ok());
    for (int i = 0; i < 6; ++i) {
      EXPECT_EQ(ra.metrics.rms_error[i], rb.metrics.rms_error[i]);
      EXPECT_EQ(ra.metrics.max_abs_error[i], rb.metrics.max_abs_error[i]);
    }
    EXPECT_EQ(ra.metrics.effort.chattering, rb.metrics.effort.chattering);
    EXPECT_EQ(ra.rhs_evaluations, rb.rhs_evaluations);
  }
}

// The rule of auto on given certificate outcomes: RK4, a finer RK4 step,
// arkode_erk, cvode_adams, each only when the ones before did not pass.
TEST(IntegratorChoice, TheRuleTakesTheFirstIntegratorThatPasses) {
  struct Outcome {
    bool rk4_passes, finer_passes, erk_passes;
    IntegratorMethod chosen;
  };
  for (const Outcome o : {Outcome{true, false, false, IntegratorMethod::rk4}, Outcome{false, true, false, IntegratorMethod::rk4},
                          Outcome{false, false, true, IntegratorMethod::arkode_erk},
                          Outcome{false, false, false, IntegratorMethod::cvode_adams}}) {
    std::vector<IntegratorMethod> asked;
    IntegratorSpec requested;
    requested.rtol = 3e-5;
    const IntegratorChoice c = choose_integrator(requested, [&](const IntegratorSpec& s) {
      asked.push_back(s.method);
      FixedStepCertificate f;
      f.checked = s;
      f.passed = s.method == IntegratorMethod::rk4 ? o.rk4_passes : o.erk_passes;
      if (s.method == IntegratorMethod::rk4 && o.finer_passes) f.passing_rk4_max_step = 2.5e-4;
      return f;
    });
    EXPECT_EQ(c.chosen.method, o.chosen);
    const bool erk_tried = !o.rk4_passes && !o.finer_passes;
    EXPECT_EQ(asked.size(), erk_tried ? 2u : 1u);
    EXPECT_EQ(c.adaptive_certificate.has_value(), erk_tried);
    if (o.finer_passes) EXPECT_EQ(c.chosen.rk4_max_step, 2.5e-4);
    if (erk_tried) {
      EXPECT_EQ(asked[1], IntegratorMethod::arkode_erk);
      EXPECT_EQ(c.adaptive_certificate->checked.erk_table, "bogacki_shampine");
      EXPECT_EQ(c.chosen.rtol, 3e-5);  // the scenario's tolerances
    }
  }
}

// The certificate checks arkode_erk as it checks RK4 (no step to halve): on
// the two-case design's no-load case at Ts = 1 ms with the gains it once
// refined to, where one RK4 step per sample is 45 % off tight CVODE on the
// chattering index, Bogacki-Shampine at rtol 1e-4 passes.
TEST(FixedStepCertificate, ChecksTheAdaptiveOneStepPath) {
  ScenarioSpec spec = embedded_scenario("examples/robust_task_ismc");
  std::erase_if(spec.cases, [](const CaseSpec& c) { return c.name != "no_load"; });
  spec.simulation.sample_period = 1e-3;
  spec.controller->params = {{"g1", {117.0, 113.0, 87.0, 155.0, 157.0, 150.0}}, {"k", 5781.276039495067},
                             {"kd", 1169.7138879105241}, {"kp", 75837.63655843599}, {"phi", 0.7008070661340566}};
  const PreparedScenario prepared = prepare_scenario(spec, "test");
  IntegratorSpec rk4 = spec.simulation.integrator, erk = rk4;
  rk4.method = IntegratorMethod::rk4;
  erk.method = IntegratorMethod::arkode_erk;
  erk.erk_table = "bogacki_shampine";
  const FixedStepCertificate fixed = certify_simulations(prepared, *spec.controller, {.checked = rk4, .threads = 2});
  EXPECT_FALSE(fixed.passed) << certificate_summary(fixed);
  const FixedStepCertificate adaptive = certify_simulations(prepared, *spec.controller, {.checked = erk, .threads = 2});
  EXPECT_TRUE(adaptive.passed) << certificate_summary(adaptive);
  EXPECT_TRUE(adaptive.finer.empty());
  EXPECT_LT(adaptive.worst, 0.1 * fixed.worst);
  EXPECT_NE(certificate_summary(adaptive).find("arkode_erk (bogacki_shampine, rtol 0.0001)"), std::string::npos)
      << certificate_summary(adaptive);
}

TEST(IntegratorChoice, AutoMustBeResolvedBeforeASimulationRuns) {
  ScenarioSpec spec = default_simulation(0.01);
  spec.simulation.integrator.method = IntegratorMethod::automatic;
  const PreparedScenario prepared = prepare_scenario(spec, "default");
  ClosedLoopSimulator sim;
  auto ctrl = make_controller(*spec.controller, prepared.nominal, {});
  EXPECT_THROW(sim.run(prepared.cases[0].setup(prepared.nominal), *ctrl, 1), InputError);
}

}  // namespace
}  // namespace sptune
