// The hybrid synchronisation SMC (thesis 5.3): on a perfect model it tracks
// and stays near its surface; the synchronisation terms act only through
// lambda3 and only on unequal leg errors; it never reads the measured pose;
// the thesis presets survive the loaded case.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "lib/control/hybrid_sync_smc.hpp"
#include "lib/model/leg_kinematics.hpp"
#include "tests/control/sim_rig.hpp"

namespace sptune {
namespace {

using nlohmann::json;

json preset(const std::string& name) {
  return read_json_file(std::filesystem::path(SPTUNE_SCENARIO_DIR) / "thesis/controllers" / (name + ".json"));
}

struct TraceMaxima {
  double leg_error = 0.0;  // max |q(X_d) - q(X)| over legs, t >= from
  double sliding = 0.0;    // max |S_i|, t >= from
};

// Leg errors from the traced poses (the trace holds task-space columns).
TraceMaxima trace_maxima(const TraceRecorder& trace, const Platform& geometry, double from) {
  std::istringstream csv(trace.csv());
  std::string line;
  std::getline(csv, line);  // t, 6 ref, 6 pose, 6 e, 6 f, 6 s
  TraceMaxima m;
  while (std::getline(csv, line)) {
    std::vector<double> v;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) v.push_back(cell.empty() ? 0.0 : std::stod(cell));
    if (v[0] < from) continue;
    Vec6 ref, pose, s;
    for (int i = 0; i < 6; ++i) {
      ref(i) = v[static_cast<std::size_t>(1 + i)];
      pose(i) = v[static_cast<std::size_t>(7 + i)];
      s(i) = v[static_cast<std::size_t>(25 + i)];
    }
    const Vec6 leg_error = leg_lengths(geometry, ref) - leg_lengths(geometry, pose);
    m.leg_error = std::max(m.leg_error, leg_error.cwiseAbs().maxCoeff());
    m.sliding = std::max(m.sliding, s.cwiseAbs().maxCoeff());
  }
  return m;
}

// Controller inputs along ch5_fast from t0: the exact joint reference, legs
// offset from it by `leg_offset` (so e = leg_offset up to rounding), rates on
// the reference.
struct InputSequence {
  Platform nominal = Platform::from_spec(default_scenario().platform);
  std::unique_ptr<const Trajectory> trajectory =
      make_trajectory(load_from_json<TrajectorySpec>(json{{"type", "ch5_fast"}}, {}), nominal.home_pose());
  LegKinematics k;

  ControllerInput at(int sample, const Vec6& leg_offset, double ts = 1e-4, double t0 = 0.5) {
    ControllerInput in;
    in.ts = ts;
    in.t = t0 + sample * ts;
    in.ref = trajectory->at(in.t);
    compute_leg_kinematics(nominal, in.ref.pose, k);
    in.legs_ref = k.lengths;
    in.leg_rates_ref = k.jacobian * in.ref.rate;
    in.leg_acc_ref = k.jacobian * in.ref.acc + leg_bias_accelerations(k, in.ref.pose, in.ref.rate);
    in.legs = in.legs_ref - leg_offset;
    in.leg_rates = in.leg_rates_ref;
    in.pose = in.ref.pose;
    in.rate = in.ref.rate;
    return in;
  }
};

json params(double lambda3, double mu = 1.0, json c = 1.0) {
  return {{"lambda1", 1000}, {"lambda3", lambda3}, {"k", 1000}, {"psi", 0.05}, {"c", c}, {"mu", mu}};
}

// Forces over `samples` samples of one controller fed the same inputs.
std::vector<Vec6> forces_over(const json& p, InputSequence& seq, const Vec6& leg_offset, int samples,
                              bool garbage_pose = false) {
  auto c = make_controller({"hybrid_sync_smc", p}, seq.nominal, {});
  std::vector<Vec6> out;
  for (int i = 0; i < samples; ++i) {
    ControllerInput in = seq.at(i, leg_offset);
    if (garbage_pose) {
      in.pose = Vec6::Constant(1e3 * (i + 1)) - in.pose;
      in.rate = Vec6::LinSpaced(-7e2, 9e2 * (i + 1));
    }
    if (i == 0) {
      EXPECT_EQ(c->reset(in), ControlStatus::ok);
    }
    ControllerOutput o;
    EXPECT_EQ(c->compute(in, o), ControlStatus::ok);
    EXPECT_TRUE(o.has_sliding);
    out.push_back(o.forces);
  }
  return out;
}

TEST(HybridSyncSmc, NeighbourOfLegOneIsLegSix) {
  const Vec6 e = (Vec6() << 1, 2, 4, 8, 16, 32).finished();
  const Vec6 expected = (Vec6() << 1 - 32, 2 - 1, 4 - 2, 8 - 4, 16 - 8, 32 - 16).finished();
  EXPECT_EQ(neighbour_difference(e), expected);
  EXPECT_EQ(neighbour_difference(Vec6::Constant(0.3)), Vec6::Zero());
}

TEST(HybridSyncSmc, PerfectModelTracksAndStaysNearTheSurface) {
  // Plant = nominal, no friction or disturbance, ideal measurement. The
  // surface is only left by the zero-order hold and the feed-forward's use of
  // the reference instead of the actual pose (an error of order e itself).
  for (double lambda3 : {0.0, 500.0}) {
    test::SimRig rig(json{{"type", "ch5_fast"}});
    rig.setup.options.sample_period = 1e-4;
    rig.setup.options.horizon = 1.5;
    TraceRecorder trace;
    const SimSummary r = rig.run("hybrid_sync_smc", params(lambda3), 1, &trace);
    ASSERT_TRUE(r.ok()) << r.reason;
    const TraceMaxima m = trace_maxima(trace, rig.nominal, 0.2);
    // Measured: 1.0e-7 / 1.5e-7 m and 9.7e-5 / 9.4e-5 m/s (|S| peaks at 0.029 at the start).
    EXPECT_LT(m.leg_error, 1e-6) << "lambda3 = " << lambda3;
    EXPECT_LT(m.sliding, 1e-3) << "lambda3 = " << lambda3;  // psi = 0.05
    for (int i = 0; i < 3; ++i) EXPECT_LT(r.metrics.max_abs_error[i], 5e-6) << kDofNames[i];
    ASSERT_TRUE(r.metrics.sliding.has_value());
  }
}

TEST(HybridSyncSmc, WithoutLambda3TheCouplingParametersDoNothing) {
  // c and mu enter only through Lambda3: with lambda3 = 0 the law is the
  // simple SMC bit for bit, whatever they are.
  InputSequence seq;
  const Vec6 offset = (Vec6() << 1e-4, -2e-4, 3e-5, 0, 5e-5, -1e-4).finished();
  const json c = {0.3, 1.7, 2.0, 0.5, 1.1, 4.0};
  const auto simple = forces_over(params(0.0), seq, offset, 5);
  const auto coupled = forces_over(params(0.0, 3.5, c), seq, offset, 5);
  for (std::size_t i = 0; i < simple.size(); ++i) EXPECT_EQ(simple[i], coupled[i]) << i;
  // ... while with lambda3 > 0 they do matter (the comparison can fail).
  const auto a = forces_over(params(500.0), seq, offset, 5);
  const auto b = forces_over(params(500.0, 3.5, c), seq, offset, 5);
  EXPECT_GT((a.back() - b.back()).cwiseAbs().maxCoeff(), 1.0);
}

TEST(HybridSyncSmc, NeverReadsTheMeasuredPose) {
  // Runs on leg sensors alone: garbage in pose/rate changes nothing.
  InputSequence seq;
  const Vec6 offset = (Vec6() << 2e-4, -1e-4, 0, 3e-5, -5e-5, 1e-4).finished();
  for (double lambda3 : {0.0, 500.0}) {
    const auto clean = forces_over(params(lambda3), seq, offset, 5);
    const auto garbage = forces_over(params(lambda3), seq, offset, 5, true);
    for (std::size_t i = 0; i < clean.size(); ++i) EXPECT_EQ(clean[i], garbage[i]) << i;
  }
}

TEST(HybridSyncSmc, EqualLegErrorsHaveNoSynchronisationError) {
  // f(e) = 0 when all legs lag equally, so mu has no effect; unequal errors
  // make it act at once (mu f(e) in the equivalent control) and grow (its integral in S).
  InputSequence seq;
  const Vec6 equal = Vec6::Constant(std::ldexp(1.0, -12));  // exact: q - 2^-12 is representable for q in [1, 2)
  const auto mu0 = forces_over(params(500.0, 0.0), seq, equal, 5);
  const auto mu5 = forces_over(params(500.0, 5.0), seq, equal, 5);
  for (std::size_t i = 0; i < mu0.size(); ++i) EXPECT_EQ(mu0[i], mu5[i]) << i;

  const Vec6 unequal = equal + 1e-5 * Vec6::Unit(2);
  const auto u0 = forces_over(params(500.0, 0.0), seq, unequal, 5);
  const auto u5 = forces_over(params(500.0, 5.0), seq, unequal, 5);
  EXPECT_GT((u0.front() - u5.front()).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_GT((u0.back() - u5.back()).cwiseAbs().maxCoeff(), (u0.front() - u5.front()).cwiseAbs().maxCoeff());
}

TEST(HybridSyncSmc, ThesisPresetsCompleteTheLoadedCaseNewSurfaceAhead) {
  // 200 kg + friction + 50 N disturbance on ch5_fast (ch5_fast_cases.json):
  // both presets finish without diverging, and the new surface beats the
  // simple one on every DOF (thesis 5.3.3). Measured max |e|: 2.0 / 3.2 mm in
  // x, 2.5 / 4.2 mrad in gamma.
  std::vector<SimSummary> runs;
  for (const char* name : {"hybrid_sync_smc", "joint_smc_simple"}) {
    const json spec = preset(name);
    ASSERT_EQ(spec.at("type"), "hybrid_sync_smc");
    test::SimRig rig(json{{"type", "ch5_fast"}}, 200.0);
    rig.setup.options.sample_period = 1e-4;
    rig.setup.options.horizon = 5.0;
    rig.setup.friction = FrictionSpec{};
    rig.setup.disturbance_max = 50.0;
    runs.push_back(rig.run("hybrid_sync_smc", spec.at("params")));
    ASSERT_TRUE(runs.back().ok()) << name << ": " << runs.back().reason;
    for (int i = 0; i < 3; ++i) EXPECT_LT(runs.back().metrics.max_abs_error[i], 5e-3) << name << " " << kDofNames[i];
    for (int i = 3; i < 6; ++i) EXPECT_LT(runs.back().metrics.max_abs_error[i], 1e-2) << name << " " << kDofNames[i];
  }
  for (int i = 0; i < 6; ++i)
    EXPECT_LT(runs[0].metrics.max_abs_error[i], runs[1].metrics.max_abs_error[i]) << kDofNames[i];
}

TEST(HybridSyncSmc, SingularJacobianAtTheReferenceIsReported) {
  // Platform in the base plane: every leg horizontal, J has zero z, alpha, beta columns.
  InputSequence seq;
  ControllerInput in = seq.at(0, Vec6::Zero());
  in.ref.pose = Vec6::Zero();
  auto c = make_controller({"hybrid_sync_smc", params(500.0)}, seq.nominal, {});
  ASSERT_EQ(c->reset(in), ControlStatus::ok);
  ControllerOutput o;
  EXPECT_EQ(c->compute(in, o), ControlStatus::singular_jacobian);
}

TEST(HybridSyncSmc, UnknownSwitchingFunctionIsAnInputError) {
  json p = params(500.0);
  p["switching"] = "fuzy";
  const Platform nominal = Platform::from_spec(default_scenario().platform);
  EXPECT_THROW(make_controller({"hybrid_sync_smc", p}, nominal, {}), InputError);
}

}  // namespace
}  // namespace sptune
