// The neuro-fuzzy SMC benchmark of thesis 7.6: the online back-propagation
// is the gradient of J = 1/2 s'^2, the NFSMC with a frozen zero network is
// the fuzzy SMC, and the thesis' claims are checked on the benchmark as
// sptune runs it (not tuned to pass).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lib/config/input_error.hpp"
#include "lib/fuzzy/fuzzy_system.hpp"
#include "lib/nn/sliding_network.hpp"
#include "lib/nn/two_layer_network.hpp"
#include "lib/siso/pendulum_simulation.hpp"

namespace sptune::siso {
namespace {

std::shared_ptr<const FuzzySystem> ch7_switching() {
  const std::filesystem::path p =
      std::filesystem::path(SPTUNE_SCENARIO_DIR) / "thesis/controllers/ch7_fsmc_switching.fis";
  std::ifstream in(p);
  std::stringstream text;
  text << in.rdbuf();
  return std::make_shared<const FuzzySystem>(FuzzySystem::parse(text.str(), FuzzyFormat::fis, p.string()));
}

PendulumControlParams law(PendulumLaw l) {
  PendulumControlParams p;
  p.law = l;
  if (l != PendulumLaw::smc) p.switching = ch7_switching();
  return p;
}

TEST(TwoLayerNetwork, DescentStepIsMinusTheFiniteDifferenceGradientOfHalfSdotSquared) {
  // J(W) = 1/2 s'(W)^2 with s' linear in the network output, s' = c - g y(W)
  // (the sensitivity the training assumes); one step with rate r must move
  // every weight by -r dJ/dW.
  TwoLayerNetwork net(3, 4);
  RandomStream rng(7);
  net.initialise(rng, 0.8);
  Eigen::VectorXd w = net.weights();
  for (Eigen::Index i = 0; i < w.size(); ++i) w(i) = 2.0 * rng.uniform() - 1.0;  // a trained-looking network
  net.set_weights(w);
  const double x[3] = {0.3, -1.2, 0.7};
  const double c = 0.9, g = 1.7;
  const auto J = [&](const Eigen::VectorXd& v) {
    TwoLayerNetwork n(3, 4);
    n.set_weights(v);
    const double sdot = c - g * n.forward(x);
    return 0.5 * sdot * sdot;
  };
  const double y = net.forward(x);
  const double sdot = c - g * y;
  const double rate = 0.37;
  net.descend(rate, -g * sdot);  // dJ/dy = s' ds'/dy
  const Eigen::VectorXd step = (net.weights() - w) / rate;
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(w(i)));
    Eigen::VectorXd wp = w, wm = w;
    wp(i) += h;
    wm(i) -= h;
    const double fd = (J(wp) - J(wm)) / (2.0 * h);
    EXPECT_NEAR(-step(i), fd, 1e-6 * std::max(std::abs(fd), 1e-3)) << "weight " << i;
  }
}

TEST(TwoLayerNetwork, StartsAtZeroOutputAndTheSameSeedGivesTheSameWeights) {
  SlidingNetworkParams p;
  SlidingNetwork a(p, 2), b(p, 2);
  a.reset(11, 1e-3);
  b.reset(11, 1e-3);
  EXPECT_EQ(a.network().weights(), b.network().weights());
  const double x[2] = {0.4, -0.2};
  EXPECT_EQ(a.step(0.1, x), 0.0);
  b.reset(12, 1e-3);
  EXPECT_NE(a.network().weights(), b.network().weights());
}

TEST(SlidingNetwork, ARisingSlidingVariableRaisesTheOutput) {
  // s' > 0 asks for more control (ds'/du < 0): after one training step the
  // output at the same input is larger, and smaller for s' < 0.
  for (double sign : {1.0, -1.0}) {
    SlidingNetworkParams p;
    p.learning_rate = 50.0;
    SlidingNetwork net(p, 2);
    net.reset(3, 1e-3);
    const double x[2] = {0.3, -0.4};
    net.step(0.0, x);
    const double y1 = net.step(sign * 1e-3, x);  // trains on the first sample's output (0), s' = sign
    const double y2 = net.step(sign * 2e-3, x);  // now the hidden layer learns too
    EXPECT_GT(sign * y1, 0.0);
    EXPECT_GT(sign * y2, sign * y1);
  }
}

TEST(PendulumNfsmc, WithTheNetworkFrozenAtZeroIsTheFuzzySmcSampleForSample) {
  PendulumSimOptions o;
  o.horizon = 3.0;
  o.record = true;
  PendulumControlParams nf = law(PendulumLaw::nfsmc);
  nf.network.learning_rate = 0.0;
  const PendulumRun a = simulate_pendulum(nf, o);
  const PendulumRun b = simulate_pendulum(law(PendulumLaw::fsmc), o);
  ASSERT_EQ(a.trace.u.size(), b.trace.u.size());
  for (std::size_t k = 0; k < a.trace.u.size(); ++k) {
    ASSERT_EQ(a.trace.u[k], b.trace.u[k]) << "sample " << k;
    ASSERT_EQ(a.trace.x1[k], b.trace.x1[k]) << "sample " << k;
    ASSERT_EQ(a.trace.u_nn[k], 0.0);
  }
  // ... and a training network changes the loop.
  const PendulumRun c = simulate_pendulum(law(PendulumLaw::nfsmc), o);
  EXPECT_NE(c.trace.u.back(), b.trace.u.back());
}

TEST(PendulumNfsmc, ThesisClaimsAtThePreset) {
  // Thesis 7.6, Figs. 7.6-7.8, with the switching of docs/nfsmc.md (ZERO
  // spans the boundary layer, s_scale = 0.1): the NFSMC tracks no worse than
  // the classical SMC after the transient. Its chattering cannot be shown
  // *below* the FSMC's here, since this FSMC does not chatter (its index is
  // the smooth variation of u); it must not add any.
  PendulumSimOptions o;
  const PendulumMetrics smc = simulate_pendulum(law(PendulumLaw::smc), o).metrics;
  const PendulumMetrics fsmc = simulate_pendulum(law(PendulumLaw::fsmc), o).metrics;
  const PendulumMetrics nfsmc = simulate_pendulum(law(PendulumLaw::nfsmc), o).metrics;
  for (const auto* m : {&smc, &fsmc, &nfsmc}) ASSERT_FALSE(m->diverged) << m->failure;
  EXPECT_LE(nfsmc.max_abs_e_after, smc.max_abs_e_after);
  EXPECT_LT(fsmc.chattering, 2.0 * smc.chattering);  // no chatter to remove
  EXPECT_LE(nfsmc.chattering, 1.01 * fsmc.chattering);
}

TEST(PendulumNfsmc, SuppressesTheChatterOfASteepFuzzySwitching) {
  // The mechanism the thesis claims: with a switching ten times steeper
  // (s_scale = 0.01) the sampled FSMC chatters; the same fuzzy system with
  // the network trained on s' does not, and tracks better than the SMC.
  PendulumSimOptions o;
  PendulumControlParams f = law(PendulumLaw::fsmc), nf = law(PendulumLaw::nfsmc);
  f.s_scale = nf.s_scale = 0.01;
  const PendulumMetrics smc = simulate_pendulum(law(PendulumLaw::smc), o).metrics;
  const PendulumMetrics fsmc = simulate_pendulum(f, o).metrics;
  const PendulumMetrics nfsmc = simulate_pendulum(nf, o).metrics;
  for (const auto* m : {&smc, &fsmc, &nfsmc}) ASSERT_FALSE(m->diverged) << m->failure;
  EXPECT_GT(fsmc.chattering, 100.0 * smc.chattering);
  EXPECT_LT(nfsmc.chattering, 0.01 * fsmc.chattering);
  EXPECT_LE(nfsmc.max_abs_e_after, smc.max_abs_e_after);
}

TEST(PendulumNfsmc, BadParametersNameTheirKey) {
  PendulumControlParams p = law(PendulumLaw::nfsmc);
  p.lambda = 0.0;
  try {
    PendulumSlidingControl c(p, 1e-3);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lambda"), std::string::npos) << e.what();
  }
  p = law(PendulumLaw::nfsmc);
  p.network.hidden = 0;
  EXPECT_THROW(PendulumSlidingControl(p, 1e-3), InputError);
  p = law(PendulumLaw::nfsmc);
  p.network.learning_rate = std::nan("");
  EXPECT_THROW(PendulumSlidingControl(p, 1e-3), InputError);
}

}  // namespace
}  // namespace sptune::siso
