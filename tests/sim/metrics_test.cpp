#include "lib/sim/metrics_accumulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lib/config/json_loader.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/sim/force_spectrum.hpp"

namespace sptune {
namespace {

const Vec6 kHome = (Vec6() << 0.0, 0.0, 1.5, 0.0, 0.0, 0.0).finished();

Reference ref_at(const Vec6& pose) {
  Reference r;
  r.pose = pose;
  return r;
}

MetricsOptions no_settle() {
  MetricsOptions o;
  o.settle_time = 0.0;
  return o;
}

TEST(Metrics, ConstantError) {
  MetricsAccumulator acc(no_settle());
  acc.reset(kHome, 0.01);
  const Vec6 c = (Vec6() << 1, 2, 3, 4, 5, 6).finished() * 1e-3;
  for (int k = 0; k < 50; ++k) acc.add_sample(0.01 * k, ref_at(kHome + c), kHome, Vec6::Zero(), nullptr);
  const SimMetrics m = acc.result();
  EXPECT_EQ(m.samples, 50);
  EXPECT_NEAR(m.duration, 0.5, 1e-15);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(m.max_abs_error[i], c(i), 1e-15);
    EXPECT_NEAR(m.max_abs_error_fine[i], c(i), 1e-15);
    EXPECT_NEAR(m.rms_error[i], c(i), 1e-15);
    EXPECT_NEAR(m.iae[i], c(i) * 0.5, 1e-15);
    EXPECT_NEAR(m.ise[i], c(i) * c(i) * 0.5, 1e-15);
    EXPECT_NEAR(m.reference_range[i], c(i), 1e-15);
  }
  // The error equals the whole motion: 100 %, except yaw, reported in rad.
  EXPECT_NEAR(m.thesis_error[kX], 100.0, 1e-10);
  EXPECT_EQ(m.thesis_error_unit[kX], "%");
  EXPECT_NEAR(m.thesis_error[kBeta], 100.0, 1e-10);
  EXPECT_NEAR(m.thesis_error[kGamma], 6e-3, 1e-15);
  EXPECT_EQ(m.thesis_error_unit[kGamma], "rad");
  EXPECT_FALSE(m.step.has_value());
  EXPECT_FALSE(m.sliding.has_value());
}

TEST(Metrics, RampError) {
  MetricsAccumulator acc(no_settle());
  const double a = 1e-4, ts = 0.002;
  const int n = 40;
  acc.reset(kHome, ts);
  for (int k = 0; k < n; ++k) {
    Vec6 ref = kHome;
    ref(kY) += a * k;
    acc.add_sample(ts * k, ref_at(ref), kHome, Vec6::Zero(), nullptr);
  }
  const SimMetrics m = acc.result();
  // Σk = n(n−1)/2, Σk² = (n−1)n(2n−1)/6.
  EXPECT_NEAR(m.max_abs_error[kY], a * (n - 1), 1e-16);
  EXPECT_NEAR(m.rms_error[kY], a * std::sqrt((n - 1) * (2.0 * n - 1) / 6.0), 1e-15);
  EXPECT_NEAR(m.iae[kY], a * ts * n * (n - 1) / 2.0, 1e-15);
  EXPECT_NEAR(m.ise[kY], a * a * ts * (n - 1) * n * (2.0 * n - 1) / 6.0, 1e-18);
  EXPECT_EQ(m.max_abs_error[kX], 0.0);
}

TEST(Metrics, SinusoidHasRmsAmplitudeOverRootTwo) {
  MetricsAccumulator acc(no_settle());
  const double amp = 0.003;
  const int per_period = 16;
  acc.reset(kHome, 1.0 / per_period);
  for (int k = 0; k < 4 * per_period; ++k) {
    Vec6 pose = kHome;
    pose(kAlpha) -= amp * std::sin(2 * std::numbers::pi * k / per_period);  // e = +amp sin
    acc.add_sample(static_cast<double>(k) / per_period, ref_at(kHome), pose, Vec6::Zero(), nullptr);
  }
  const SimMetrics m = acc.result();
  EXPECT_NEAR(m.rms_error[kAlpha], amp / std::sqrt(2.0), 1e-17);
  EXPECT_NEAR(m.max_abs_error[kAlpha], amp, 1e-18);
  EXPECT_NEAR(m.ise[kAlpha], amp * amp / 2 * 4.0, 1e-18);  // 4 s of mean square amp²/2
  // The reference never leaves home: the percent error is undefined, so absolute.
  EXPECT_EQ(m.thesis_error_unit[kAlpha], "rad");
  EXPECT_NEAR(m.thesis_error[kAlpha], amp, 1e-18);
}

TEST(Metrics, MaxErrorSkipsTheSettlingWindowButIntegralsDoNot) {
  MetricsOptions o;
  o.settle_time = 0.25;
  MetricsAccumulator acc(o);
  acc.reset(kHome, 0.125);
  const double errors[] = {0.5, 0.4, 0.01, 0.02, 0.01};  // t = 0, 0.125 skipped by the max
  for (int k = 0; k < 5; ++k) {
    Vec6 ref = kHome;
    ref(kX) = errors[k];
    acc.add_sample(0.125 * k, ref_at(ref), kHome, Vec6::Zero(), nullptr);
  }
  const SimMetrics m = acc.result();
  EXPECT_EQ(m.max_abs_error[kX], 0.02);
  EXPECT_NEAR(m.iae[kX], 0.94 * 0.125, 1e-15);
  EXPECT_EQ(m.reference_range[kX], 0.5);
  EXPECT_NEAR(m.thesis_error[kX], 100 * 0.02 / 0.5, 1e-12);
}

TEST(Metrics, RunShorterThanTheSettlingWindowUsesAllSamples) {
  MetricsOptions o;
  o.settle_time = 1.0;
  MetricsAccumulator acc(o);
  acc.reset(kHome, 0.1);
  Vec6 ref = kHome;
  ref(kZ) += 0.03;
  acc.add_sample(0.0, ref_at(ref), kHome, Vec6::Zero(), nullptr);
  acc.add_sample(0.1, ref_at(kHome), kHome, Vec6::Zero(), nullptr);
  EXPECT_NEAR(acc.result().max_abs_error[kZ], 0.03, 1e-15);  // stopped early: never scores 0
}

TEST(Metrics, IntersamplesFeedOnlyTheFineMaximum) {
  MetricsAccumulator acc(MetricsOptions{});  // settle_time 0.2
  acc.reset(kHome, 0.1);
  Vec6 off = kHome;
  off(kY) += 0.001;
  for (int k = 0; k < 5; ++k) acc.add_sample(0.1 * k, ref_at(off), kHome, Vec6::Zero(), nullptr);
  Vec6 ripple = kHome;
  ripple(kY) -= 0.004;  // e = 0.005 halfway between samples
  acc.add_intersample(0.35, off, ripple);
  Vec6 early = kHome;
  early(kY) -= 0.1;
  acc.add_intersample(0.05, off, early);  // before settle_time: ignored
  const SimMetrics m = acc.result();
  EXPECT_NEAR(m.max_abs_error[kY], 0.001, 1e-15);
  EXPECT_NEAR(m.max_abs_error_fine[kY], 0.005, 1e-15);
  EXPECT_NEAR(m.rms_error[kY], 0.001, 1e-15);
  EXPECT_EQ(m.samples, 5);
}

// A step of 0.5 m on z, sampled every 1/8 s, with normalised response r_k.
SimMetrics step_response(const std::vector<double>& r, double size = 0.5) {
  MetricsOptions o;
  o.step = StepAnalysisOptions{.dof = "z", .size = size, .start = 0.0, .steady_state_window = 0.375};
  MetricsAccumulator acc(o);
  acc.reset(kHome, 0.125);
  Vec6 target = kHome;
  target(kZ) += size;
  for (std::size_t k = 0; k < r.size(); ++k) {
    Vec6 pose = kHome;
    pose(kZ) += size * r[k];
    acc.add_sample(0.125 * static_cast<double>(k), ref_at(target), pose, Vec6::Zero(), nullptr);
  }
  return acc.result();
}

TEST(Metrics, StepResponse) {
  const std::vector<double> r = {0, 0.2, 0.6, 1.0, 1.3, 1.1, 1.05, 0.99, 1.01, 1.0, 1.0, 1.0, 1.004};
  for (double size : {0.5, -0.5}) {
    const SimMetrics m = step_response(r, size);
    ASSERT_TRUE(m.step.has_value());
    const StepMetrics& s = *m.step;
    EXPECT_EQ(s.dof, "z");
    EXPECT_NEAR(s.overshoot_percent, 30.0, 1e-9);
    // 10 % halfway between t = 0 and 1/8; 90 % three quarters of the way from 2/8 to 3/8.
    ASSERT_TRUE(s.rise_time.has_value());
    EXPECT_NEAR(*s.rise_time, (0.25 + 0.75 * 0.125) - 0.0625, 1e-12);
    // Last sample outside the 2 % band is k = 6 (1.05): settled from k = 7.
    ASSERT_TRUE(s.settling_time.has_value());
    EXPECT_NEAR(*s.settling_time, 7 * 0.125, 1e-15);
    // Last 0.375 s = 3 samples: |e| = 0, 0, 0.004·|size|.
    EXPECT_NEAR(s.steady_state_error, 0.004 * 0.5 / 3, 1e-12);
  }
}

TEST(Metrics, StepThatNeverRisesOrSettles) {
  const SimMetrics slow = step_response({0, 0.3, 0.5, 0.7, 0.8, 0.85});
  EXPECT_FALSE(slow.step->rise_time.has_value());
  EXPECT_FALSE(slow.step->settling_time.has_value());
  EXPECT_EQ(slow.step->overshoot_percent, 0.0);
  const SimMetrics ringing = step_response({0, 1.0, 1.0, 1.0, 1.03});
  EXPECT_FALSE(ringing.step->settling_time.has_value());  // left the band at the end
}

TEST(Metrics, ControlEffortAndChattering) {
  MetricsAccumulator acc(no_settle());
  acc.reset(kHome, 0.5);
  const double leg1[] = {0, 1, -1, 2};
  for (int k = 0; k < 4; ++k) {
    Vec6 f = Vec6::Zero();
    f(0) = leg1[k];
    f(1) = 3.0;
    acc.add_sample(0.5 * k, ref_at(kHome), kHome, f, nullptr);
  }
  const EffortMetrics e = acc.result().effort;
  // Total variation of leg 1: 1 + 2 + 3 = 6 N over 4 samples · 0.5 s = 2 s.
  EXPECT_NEAR(e.chattering_leg[0], 3.0, 1e-15);
  EXPECT_EQ(e.chattering_leg[1], 0.0);
  EXPECT_NEAR(e.chattering, 3.0, 1e-15);
  EXPECT_EQ(e.peak_force, 3.0);
  EXPECT_EQ(e.peak_force_leg[0], 2.0);
  EXPECT_NEAR(e.rms_force_leg[0], std::sqrt(6.0 / 4), 1e-15);
  EXPECT_NEAR(e.rms_force_leg[1], 3.0, 1e-15);
  EXPECT_NEAR(e.rms_force, std::sqrt((6.0 + 36.0) / 24), 1e-15);
}

TEST(Metrics, SlidingVariable) {
  MetricsAccumulator acc(no_settle());
  const double ts = 0.25;
  acc.reset(kHome, ts);
  const double sx[] = {1, -1, 2};
  for (int k = 0; k < 3; ++k) {
    Vec6 s = Vec6::Zero();
    s(0) = sx[k];
    s(5) = -0.5;
    acc.add_sample(ts * k, ref_at(kHome), kHome, Vec6::Zero(), &s);
  }
  const SimMetrics m = acc.result();
  ASSERT_TRUE(m.sliding.has_value());
  EXPECT_NEAR(m.sliding->abs_integral[0], 4 * ts, 1e-15);
  EXPECT_NEAR(m.sliding->abs_rate_integral[0], 2 + 3, 1e-15);  // Σ|ṡ|·Ts = Σ|Δs|
  EXPECT_NEAR(m.sliding->abs_integral[5], 1.5 * ts, 1e-15);
  EXPECT_EQ(m.sliding->abs_rate_integral[5], 0.0);

  // A sample without s breaks the backward difference: 1, (none), 3 has no ṡ.
  acc.reset(kHome, ts);
  const Vec6 one = Vec6::Constant(1.0), three = Vec6::Constant(3.0);
  acc.add_sample(0.0, ref_at(kHome), kHome, Vec6::Zero(), &one);
  acc.add_sample(ts, ref_at(kHome), kHome, Vec6::Zero(), nullptr);
  acc.add_sample(2 * ts, ref_at(kHome), kHome, Vec6::Zero(), &three);
  const SimMetrics gap = acc.result();
  EXPECT_NEAR(gap.sliding->abs_integral[2], 4 * ts, 1e-15);
  EXPECT_EQ(gap.sliding->abs_rate_integral[2], 0.0);
}

TEST(Metrics, ResetStartsAfreshAndResultWorksMidRun) {
  MetricsAccumulator acc(no_settle());
  acc.reset(kHome, 0.1);
  Vec6 ref = kHome;
  ref(kX) = 0.2;
  acc.add_sample(0.0, ref_at(ref), kHome, Vec6::Constant(5.0), nullptr);
  EXPECT_NEAR(acc.result().max_abs_error[kX], 0.2, 1e-15);
  acc.add_sample(0.1, ref_at(ref), kHome, Vec6::Constant(5.0), nullptr);
  EXPECT_EQ(acc.result().samples, 2);
  acc.reset(kHome, 0.1);
  const SimMetrics m = acc.result();
  EXPECT_EQ(m.samples, 0);
  EXPECT_EQ(m.max_abs_error[kX], 0.0);
  EXPECT_EQ(m.effort.peak_force, 0.0);
  EXPECT_THROW(acc.reset(kHome, 0.0), std::invalid_argument);
}

TEST(Metrics, OptionsLoadAndCheck) {
  auto error = [](const char* text) -> std::string {
    try {
      MetricsAccumulator acc(load_from_json<MetricsOptions>(nlohmann::json::parse(text), JsonPath{"m.json", ""}));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const auto o = load_from_json<MetricsOptions>(
      nlohmann::json::parse(R"({"settle_time":0.5,"absolute_dofs":[],"step":{"dof":"beta","size":0.01}})"), {});
  EXPECT_EQ(o.settle_time, 0.5);
  EXPECT_TRUE(o.absolute_dofs.empty());
  EXPECT_EQ(o.step->settling_band, 0.02);
  EXPECT_EQ(MetricsOptions{}.settle_time, 0.2);
  EXPECT_EQ(error(R"({"settle_time":-1})"), "m.json: /settle_time: value -1 out of range: must be >= 0 s");
  EXPECT_EQ(error(R"({"absolute_dofs":["gamm"]})"),
            "m.json: /absolute_dofs: unknown DOF \"gamm\" (did you mean \"gamma\"?); allowed: x, y, z, alpha, beta, "
            "gamma");
  EXPECT_EQ(error(R"({"step":{"dof":"z","size":0}})"),
            "m.json: /step/size: must be a finite, non-zero step size (m or rad)");
  MetricsOptions bad;
  bad.settle_time = -1.0;
  EXPECT_THROW(MetricsAccumulator{bad}, InputError);
}

TEST(Metrics, SavesWithNamedKeys) {
  MetricsOptions o = no_settle();
  o.step = StepAnalysisOptions{.dof = "x", .size = 0.1};
  MetricsAccumulator acc(o);
  acc.reset(kHome, 0.1);
  Vec6 ref = kHome;
  ref(kX) = 0.1;
  acc.add_sample(0.0, ref_at(ref), kHome, Vec6::Constant(2.0), nullptr);
  const nlohmann::json j = save_value(acc.result());
  EXPECT_EQ(j["samples"], 1);
  EXPECT_DOUBLE_EQ(j["max_abs_error"]["x"].get<double>(), 0.1);
  EXPECT_EQ(j["thesis_error_unit"]["gamma"], "rad");
  EXPECT_EQ(j["effort"]["peak_force_leg"].size(), 6u);
  EXPECT_EQ(j["step"]["dof"], "x");
  EXPECT_FALSE(j["step"].contains("rise_time"));  // never reached: left out
  EXPECT_FALSE(j.contains("sliding"));
}

}  // namespace
}  // namespace sptune

namespace sptune {
namespace {

// Forces of six legs: leg i carries a_i sin(2 pi f_i t) on an offset.
std::vector<double> sine_forces(std::size_t n, double ts, const std::vector<std::pair<double, double>>& tones) {
  std::vector<double> f(6 * n);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t leg = 0; leg < 6; ++leg) {
      double v = 500.0 + 10.0 * static_cast<double>(leg);  // the mean is removed
      for (const auto& [amplitude, hz] : tones)
        v += amplitude * std::sin(2.0 * std::numbers::pi * hz * static_cast<double>(k) * ts + 0.3 * static_cast<double>(leg));
      f[6 * k + leg] = v;
    }
  return f;
}

TEST(ForceSpectrum, FindsTheStrongestToneWithinOneBin) {
  const double ts = 1e-4;
  const std::size_t n = 30000;  // padded to 32768: bins of 1/(32768 Ts) = 0.305 Hz
  const double bin = 1.0 / (32768 * ts);
  for (double hz : {2.0, 37.0, 480.0}) {
    const auto f = sine_forces(n, ts, {{100.0, hz}, {30.0, 3.0 * hz + 11.0}});
    EXPECT_NEAR(dominant_force_frequency(f, n, ts), hz, bin) << hz;
  }
  // The weaker tone wins when it is the stronger one.
  const auto f = sine_forces(n, ts, {{30.0, 5.0}, {100.0, 120.0}});
  EXPECT_NEAR(dominant_force_frequency(f, n, ts), 120.0, bin);
}

TEST(ForceSpectrum, APeriodTwoChatterIsAtHalfTheSampleRate) {
  const double ts = 1e-3;
  const std::size_t n = 1024;
  std::vector<double> f(6 * n);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t leg = 0; leg < 6; ++leg) f[6 * k + leg] = 1000.0 + (k % 2 ? 50.0 : -50.0) + std::sin(0.01 * k);
  EXPECT_DOUBLE_EQ(dominant_force_frequency(f, n, ts), 500.0);
}

TEST(ForceSpectrum, ConstantOrTooShortGivesZero) {
  EXPECT_EQ(dominant_force_frequency(std::vector<double>(6 * 100, 42.0), 100, 1e-3), 0.0);
  EXPECT_EQ(dominant_force_frequency(std::vector<double>(6 * 3, 1.0), 3, 1e-3), 0.0);
}

TEST(ForceSpectrum, TheAccumulatorReportsItOnlyWhenAsked) {
  const double ts = 1e-3;
  const std::size_t n = 2000;
  const auto f = sine_forces(n, ts, {{100.0, 25.0}});
  for (bool asked : {false, true}) {
    MetricsOptions o = no_settle();
    o.force_spectrum = asked;
    MetricsAccumulator acc(o);
    acc.reset(kHome, ts);
    acc.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
      Vec6 legs;
      for (int i = 0; i < 6; ++i) legs(i) = f[6 * k + static_cast<std::size_t>(i)];
      acc.add_sample(ts * static_cast<double>(k), ref_at(kHome), kHome, legs, nullptr);
    }
    const SimMetrics m = acc.result();
    ASSERT_EQ(m.effort.dominant_frequency.has_value(), asked);
    if (asked) EXPECT_NEAR(*m.effort.dominant_frequency, 25.0, 1.0 / (2048 * ts));
  }
}

}  // namespace
}  // namespace sptune
