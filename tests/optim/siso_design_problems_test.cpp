// The two GA formulations of the SISO benchmark: the thesis' stated fitness
// is degenerate in the scale of G; sptune's constraints mean what they say.
#include <gtest/gtest.h>

#include "optim/siso/siso_design_problems.hpp"
#include "optim/siso/sliding_decay_rate.hpp"

namespace sptune {
namespace {

const siso::Row3 kLqr(0.117620107, 1.296593455, 1.895570339);

TEST(ThesisSisoFitness, ShrinkingGImprovesTheFitnessWithoutChangingTheLoop) {
  const ThesisSisoFitness p(kLqr, siso::SisoSimOptions{}, 10.0, 3.0, 0.65);
  const std::vector<double> published{1.12, 0.188, 0.577, 6.9109};
  const std::vector<double> halved{0.56, 0.094, 0.2885, 6.9109};
  const SisoCandidate a = p.evaluate_candidate(published), b = p.evaluate_candidate(halved);
  ASSERT_EQ(a.violation(), 0.0);
  ASSERT_EQ(b.violation(), 0.0);
  // u1 depends on sign(s) only: the same controller, the same states ...
  EXPECT_DOUBLE_EQ(a.metrics.ise, b.metrics.ise);
  EXPECT_DOUBLE_EQ(a.metrics.tv_u, b.metrics.tv_u);
  EXPECT_NEAR(a.u_m_printed, b.u_m_printed, 1e-12);
  // ... but half the c_s, so a strictly better stated fitness.
  EXPECT_NEAR(b.metrics.c_s, 0.5 * a.metrics.c_s, 1e-9 * a.metrics.c_s);
  EXPECT_LT(b.objectives[0], a.objectives[0]);
}

TEST(ThesisSisoFitness, SwitchingGainBelowTheBoundIsRejectedBeforeSimulating) {
  const ThesisSisoFitness p(kLqr, siso::SisoSimOptions{}, 10.0, 3.0, 0.65);
  const SisoCandidate c = p.evaluate_candidate(std::vector<double>{2.0, 2.0, 2.0, 1.0});  // K1 < |G| d_m = 2.25
  EXPECT_GT(c.constraints[1], 0.0);
  EXPECT_EQ(c.metrics.stop_time, 0.0);  // never simulated
}

TEST(SptuneSisoProblem, DecayConstraintSeparatesSurfaces) {
  SptuneSisoSettings s;
  s.K = kLqr;
  s.alpha_min = 0.95 * certified_decay_rate(kLqr, std::nullopt).alpha;
  const SptuneSisoProblem p(s, siso::SisoSimOptions{});
  // The orthogonal surface G = B' keeps the LQR loop's certified rate ...
  const SisoCandidate ortho = p.evaluate_candidate(std::vector<double>{0.0, 0.0, 1.5});
  EXPECT_EQ(ortho.violation(), 0.0);
  EXPECT_NEAR(ortho.u_m, 1.0, 1e-12);
  // ... the thesis' oblique surface (normalised) amplifies the unmatched
  // uncertainty and loses the certificate.
  const SisoCandidate thesis = p.evaluate_candidate(std::vector<double>{1.12 / 0.577, 0.188 / 0.577, 6.9109});
  EXPECT_GT(thesis.constraints[2], 0.0);
  // A switching gain below the bound-based gain along the run is infeasible.
  const SisoCandidate weak = p.evaluate_candidate(std::vector<double>{0.0, 0.0, 0.3});
  EXPECT_GT(weak.constraints[1], 0.0);
  EXPECT_EQ(ortho.constraints[3], 0.0);  // no actuator limit set
}

TEST(SptuneSisoProblem, ActuatorLimitBindsOnTheControlAmplitude) {
  SptuneSisoSettings s;
  s.optimise_K = true;
  s.u_max = 5.0;
  const SptuneSisoProblem p(s, siso::SisoSimOptions{});
  // |u0(0)| = K3 x3(0) = 10 already exceeds 5 (u1 = 0 at s = 0, the start) ...
  const SisoCandidate hot = p.evaluate_candidate(std::vector<double>{0.0, 0.0, 1.5, 3.0, 9.0, 10.0});
  EXPECT_GE(hot.metrics.max_abs_u, 10.0);
  EXPECT_NEAR(hot.constraints[3], hot.metrics.max_abs_u / 5.0 - 1.0, 1e-12);
  EXPECT_GT(hot.violation(), 0.0);
  // ... and the LQR gain with a small K1 stays inside it.
  const SisoCandidate mild =
      p.evaluate_candidate(std::vector<double>{0.0, 0.0, 1.5, kLqr(0), kLqr(1), kLqr(2)});
  EXPECT_LT(mild.constraints[3], 0.0);
}

}  // namespace
}  // namespace sptune
