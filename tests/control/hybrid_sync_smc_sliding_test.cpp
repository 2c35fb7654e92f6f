// Closed-loop error dynamics of the hybrid synchronisation SMC (thesis 5.3):
// on a perfect model its equivalent control imposes the sliding dynamics
// exactly, and the synchronisation surface shrinks the differences between
// neighbouring legs' errors.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lib/control/hybrid_sync_smc.hpp"
#include "tests/control/sim_rig.hpp"

namespace sptune {
namespace {

using nlohmann::json;

// The leg errors the law was given at each sample: e = q_d - q and
// de/dt = qdot_d - qdot.
struct LegErrors {
  std::vector<double> t;
  std::vector<Vec6> e, ed;
};

// Passes every sample to the controller under test, keeping its leg errors.
class ErrorRecorder final : public Controller {
 public:
  ErrorRecorder(Controller& inner, LegErrors& log) : inner_(inner), log_(log) {}
  std::string_view type() const override { return inner_.type(); }
  bool uses_joint_reference() const override { return inner_.uses_joint_reference(); }
  bool uses_measured_pose() const override { return inner_.uses_measured_pose(); }

 private:
  void do_reset(const ControllerInput& in) override { inner_.reset(in); }
  ControlStatus do_compute(const ControllerInput& in, ControllerOutput& out) override {
    log_.t.push_back(in.t);
    log_.e.push_back(in.legs_ref - in.legs);
    log_.ed.push_back(in.leg_rates_ref - in.leg_rates);
    return inner_.compute(in, out);
  }
  Controller& inner_;
  LegErrors& log_;
};

LegErrors run_recorded(test::SimRig& rig, const json& params) {
  auto controller = make_controller({"hybrid_sync_smc", params}, rig.nominal, {});
  LegErrors log;
  ErrorRecorder rec(*controller, log);
  ClosedLoopSimulator sim;
  const SimSummary r = sim.run(rig.setup, rec, 1);
  EXPECT_TRUE(r.ok()) << r.reason;
  return log;
}

// Constant-velocity motion (zero acceleration) in every DOF from the home
// pose: the plant starts at rest, so the legs start with a rate error
// de/dt(0) = -J(X_0) Xdot_d, different on each leg.
class ConstantVelocity final : public Trajectory {
 public:
  ConstantVelocity(const Vec6& start, const Vec6& rate) : start_(start), rate_(rate) {}
  Reference at(double t) const override { return {start_ + t * rate_, rate_, Vec6::Zero()}; }

 private:
  Vec6 start_, rate_;
};

TEST(HybridSyncSmcSliding, PerfectModelFollowsTheSlidingDynamicsExactly) {
  // Lambda3 = 0, K = 0: the law is the equivalent control alone,
  //   f = J^-T (M_N (Xdd_d + J^-1 Lambda1 de/dt) + Cv_N + G_N)  at X_d,
  // which on the true model gives qdd = qdd_d + Lambda1 de/dt, i.e. on each leg
  //   e'' + Lambda1 e' = 0:  e'(t) = e'(0) exp(-Lambda1 t),  e -> e(0) + e'(0)/Lambda1.
  // Sampled with the force held over Ts, e'' = -Lambda1 e'_k on [t_k, t_k+1), so
  //   e'_k = (1 - Ts Lambda1)^k e'(0),  e_inf = e(0) + e'(0) (1/Lambda1 - Ts/2).
  // Departures: the model is taken at X_d instead of X (5.49), so
  // e'' = -Lambda1 e' + (Jdot Xdot)(X_d) - (Jdot Xdot)(X) + O(e), relative size
  // ~ 2|Xdot_d| / (q Lambda1) = 3e-5 here; the continuous exp(-Lambda1 t) would
  // differ from the sampled law by up to Ts Lambda1 / (2e) = 1.8e-3.
  const double lambda1 = 1000.0, ts = 1e-5;
  test::SimRig rig(json{{"type", "ch5_fast"}});
  const Vec6 rate = (Vec6() << 0.01, -0.006, 0.008, 0.02, -0.015, 0.025).finished();
  const ConstantVelocity trajectory(rig.nominal.home_pose(), rate);
  rig.setup.trajectory = &trajectory;
  rig.setup.options.sample_period = ts;
  rig.setup.options.horizon = 0.008;  // 8 time constants
  const LegErrors rec = run_recorded(rig, {{"lambda1", lambda1}, {"lambda3", 0}, {"k", 0}});

  const Vec6 ed0 = rec.ed.front();
  ASSERT_GT(ed0.cwiseAbs().minCoeff(), 5e-4);  // every leg starts with a rate error
  ASSERT_LT(rec.e.front().cwiseAbs().maxCoeff(), 1e-12);
  double worst_rate = 0.0;
  for (std::size_t k = 0; k < rec.ed.size(); ++k) {
    const Vec6 predicted = std::pow(1.0 - ts * lambda1, static_cast<double>(k)) * ed0;
    worst_rate = std::max(worst_rate, (rec.ed[k] - predicted).cwiseAbs().maxCoeff() / ed0.cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_rate, 5e-5);  // measured 1.25e-5
  const Vec6 e_inf = ed0 * (1.0 / lambda1 - ts / 2);
  const Vec6 e_end = rec.e.back();
  // Compared with the discrete sum up to the last sample, so the rest of the
  // decay (exp(-8) = 3.4e-4 of e'(0)/Lambda1) is not counted as an error.
  const double left = std::pow(1.0 - ts * lambda1, static_cast<double>(rec.e.size() - 1));
  const Vec6 e_last_predicted = e_inf * (1.0 - left);
  EXPECT_LT((e_end - e_last_predicted).cwiseAbs().maxCoeff() / e_inf.cwiseAbs().maxCoeff(), 2e-4);  // measured 4.8e-5
  // And e has settled to a constant: its last-step change is e'(end) Ts.
  // Measured 3.3e-4 Ts |e'(0)|, the exp(-8) left of the decay.
  EXPECT_LT((rec.e.back() - rec.e[rec.e.size() - 2]).cwiseAbs().maxCoeff(), 1e-3 * ts * ed0.cwiseAbs().maxCoeff());
}

// RMS over t >= from and over the six legs of eps_i = c e_i - c e_{i+1}
// (equal c, so c = 1; leg 6's neighbour is leg 1, (5.39)).
double synchronisation_rms(const LegErrors& rec, double from) {
  double sum = 0.0;
  long n = 0;
  for (std::size_t k = 0; k < rec.e.size(); ++k) {
    if (rec.t[k] < from) continue;
    const Vec6& e = rec.e[k];
    for (int i = 0; i < 6; ++i) {
      const double eps = e(i) - e((i + 1) % 6);
      sum += eps * eps;
      ++n;
    }
  }
  return std::sqrt(sum / static_cast<double>(n));
}

TEST(HybridSyncSmcSliding, SynchronisationSurfaceShrinksLegToLegErrors) {
  // Friction is one model for all legs (no per-leg friction exists), so the
  // asymmetry is a 200 kg payload whose centre of mass sits 0.15 m off the
  // platform axis, towards legs 1-2: those legs carry more of it and lag more
  // than the others, which is a synchronisation error. The model is nominal
  // (no payload); no friction or disturbance, so the asymmetry is the only one.
  auto rig = [] {
    auto r = std::make_unique<test::SimRig>(json{{"type", "ch5_fast"}});
    RigidBodySpec load;
    load.mass = 200.0;
    load.com = Vec3(0.15 * std::cos(M_PI / 3), 0.15 * std::sin(M_PI / 3), 0.0);
    load.inertia = Vec3(12.5, 12.5, 25.0).asDiagonal();
    r->plant = Platform::from_spec(default_scenario().platform, load);
    r->setup.options.sample_period = 1e-4;
    r->setup.options.horizon = 2.0;
    return r;
  };
  auto rms = [&](double lambda1, double lambda3, double mu) {
    auto r = rig();
    const LegErrors rec = run_recorded(
        *r, {{"lambda1", lambda1}, {"lambda3", lambda3}, {"k", 1000}, {"psi", 0.05}, {"c", 1.0}, {"mu", mu}});
    return synchronisation_rms(rec, 0.2);
  };
  const double simple = rms(1000, 0, 1);         // thesis simple SMC
  const double thesis = rms(1000, 500, 1);       // thesis new SMC
  const double steep = rms(1500, 0, 1);          // simple SMC with the new SMC's slope Lambda1 + Lambda3 c
  const double strong = rms(1000, 500, 50);      // a heavier synchronisation integral
  // Measured RMS eps: simple 334 um, thesis 199 um (0.60x), steep 222 um
  // (thesis/steep 0.90), strong 65 um (0.29x steep).
  EXPECT_LT(thesis, 0.75 * simple);
  // The integral of f(e) itself helps, beyond the steeper slope that C e adds.
  EXPECT_LT(thesis, 0.95 * steep);
  EXPECT_LT(strong, 0.4 * steep);
}

}  // namespace
}  // namespace sptune
