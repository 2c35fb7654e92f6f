#include "lib/sim/metrics_accumulator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lib/sim/dof_name.hpp"
#include "lib/sim/force_spectrum.hpp"

namespace sptune {

MetricsAccumulator::MetricsAccumulator(const MetricsOptions& options) : options_(options) {
  options_.validate();
  for (const auto& name : options_.absolute_dofs) absolute_[static_cast<std::size_t>(*find_dof(name))] = true;
  if (options_.step) step_dof_ = *find_dof(options_.step->dof);
  reset(Vec6::Zero(), 1.0);  // usable (empty) before the caller's first reset()
}

void MetricsAccumulator::reset(const Vec6& home_pose, double sample_period) {
  if (!(sample_period > 0.0 && std::isfinite(sample_period)))
    throw std::invalid_argument("MetricsAccumulator::reset: sample_period must be > 0");
  if (!home_pose.allFinite()) throw std::invalid_argument("MetricsAccumulator::reset: home pose is not finite");
  home_ = home_pose;
  ts_ = sample_period;
  n_ = n_settled_ = 0;
  sum_abs_e_.setZero();
  sum_sq_e_.setZero();
  max_e_settled_.setZero();
  max_e_all_.setZero();
  max_fine_settled_.setZero();
  max_fine_all_.setZero();
  ref_range_.setZero();
  f_peak_.setZero();
  f_sum_sq_.setZero();
  f_variation_.setZero();
  f_prev_.setZero();
  df_prev_.setZero();
  f_reversals_.setZero();
  forces_.clear();
  n_sliding_ = 0;
  has_prev_sliding_ = false;
  s_abs_.setZero();
  s_variation_.setZero();
  s_prev_.setZero();

  std::vector<double> window = std::move(step_.window);  // keep its capacity
  step_ = StepState{};
  if (options_.step) {
    const long n = std::max(1L, std::lround(options_.step->steady_state_window / ts_));
    window.assign(static_cast<std::size_t>(n), 0.0);
  }
  step_.window = std::move(window);
}

void MetricsAccumulator::reserve(std::size_t samples) {
  if (options_.force_spectrum) forces_.reserve(6 * samples);
}

void MetricsAccumulator::add_sample(double t, const Reference& ref, const Vec6& pose, const Vec6& leg_forces,
                                    const Vec6* sliding) {
  const Vec6 e = ref.pose - pose;
  const Vec6 abs_e = e.cwiseAbs();
  ++n_;
  sum_abs_e_ += abs_e;
  sum_sq_e_ += e.cwiseAbs2();
  max_e_all_ = max_e_all_.cwiseMax(abs_e);
  max_fine_all_ = max_fine_all_.cwiseMax(abs_e);
  if (t >= options_.settle_time) {
    ++n_settled_;
    max_e_settled_ = max_e_settled_.cwiseMax(abs_e);
    max_fine_settled_ = max_fine_settled_.cwiseMax(abs_e);
  }
  ref_range_ = ref_range_.cwiseMax((ref.pose - home_).cwiseAbs());

  f_peak_ = f_peak_.cwiseMax(leg_forces.cwiseAbs());
  f_sum_sq_ += leg_forces.cwiseAbs2();
  if (n_ > 1) {
    const Vec6 df = leg_forces - f_prev_;
    f_variation_ += df.cwiseAbs();
    // A turn of the force by more than kReversalStep both ways: a period-2
    // chatter turns at every sample, a tracking force rarely.
    if (n_ > 2)
      f_reversals_ += ((df.array() * df_prev_.array() < 0.0) && (df.array().abs() > kReversalStep) &&
                       (df_prev_.array().abs() > kReversalStep))
                          .cast<double>()
                          .matrix();
    df_prev_ = df;
  }
  f_prev_ = leg_forces;
  if (options_.force_spectrum) forces_.insert(forces_.end(), leg_forces.data(), leg_forces.data() + 6);

  if (sliding) {
    ++n_sliding_;
    s_abs_ += sliding->cwiseAbs();
    if (has_prev_sliding_) s_variation_ += (*sliding - s_prev_).cwiseAbs();
    s_prev_ = *sliding;
  }
  has_prev_sliding_ = sliding != nullptr;

  if (step_dof_ >= 0) add_step_sample(t, e, pose);
}

void MetricsAccumulator::add_intersample(double t, const Vec6& ref_pose, const Vec6& pose) {
  const Vec6 abs_e = (ref_pose - pose).cwiseAbs();
  max_fine_all_ = max_fine_all_.cwiseMax(abs_e);
  if (t >= options_.settle_time) max_fine_settled_ = max_fine_settled_.cwiseMax(abs_e);
}

void MetricsAccumulator::add_step_sample(double t, const Vec6& error, const Vec6& pose) {
  const StepAnalysisOptions& so = *options_.step;
  StepState& s = step_;
  const double r = (pose(step_dof_) - home_(step_dof_)) / so.size;
  if (t >= so.start) {
    // Time r crossed `level`, interpolated linearly from the previous sample.
    auto crossing = [&](double level) {
      if (!s.has_prev || s.prev_r >= level) return t;
      return std::max(so.start, s.prev_t + (level - s.prev_r) / (r - s.prev_r) * (t - s.prev_t));
    };
    if (!s.has_t10 && r >= 0.1) {
      s.t10 = crossing(0.1);
      s.has_t10 = true;
    }
    if (!s.has_t90 && r >= 0.9) {
      s.t90 = crossing(0.9);
      s.has_t90 = true;
    }
    s.max_r = s.seen ? std::max(s.max_r, r) : r;
    s.seen = true;
    if (std::abs(r - 1.0) <= so.settling_band) {
      if (!s.inside) s.inside_since = t;
      s.inside = true;
    } else {
      s.inside = false;
    }
    s.window[s.head] = std::abs(error(step_dof_));
    s.head = (s.head + 1) % s.window.size();
    s.count = std::min(s.count + 1, s.window.size());
  }
  s.prev_t = t;
  s.prev_r = r;
  s.has_prev = true;
}

SimMetrics MetricsAccumulator::result() const {
  SimMetrics m;
  m.samples = static_cast<int>(n_);
  m.duration = static_cast<double>(n_) * ts_;
  const double n = static_cast<double>(std::max(n_, 1L));
  // A run that ends before settle_time (e.g. stopped early) must not score 0.
  const Vec6& max_e = n_settled_ > 0 ? max_e_settled_ : max_e_all_;
  const Vec6& max_fine = n_settled_ > 0 ? max_fine_settled_ : max_fine_all_;
  for (int i = 0; i < 6; ++i) {
    m.max_abs_error[i] = max_e(i);
    m.max_abs_error_fine[i] = max_fine(i);
    m.rms_error[i] = std::sqrt(sum_sq_e_(i) / n);
    m.iae[i] = sum_abs_e_(i) * ts_;
    m.ise[i] = sum_sq_e_(i) * ts_;
    m.reference_range[i] = ref_range_(i);
    const bool percent = !absolute_[static_cast<std::size_t>(i)] && ref_range_(i) >= options_.min_reference_range;
    m.thesis_error[i] = percent ? 100.0 * max_e(i) / ref_range_(i) : max_e(i);
    m.thesis_error_unit[i] = percent ? "%" : (i < 3 ? "m" : "rad");
  }

  if (options_.step) {
    const StepState& s = step_;
    StepMetrics st;
    st.dof = options_.step->dof;
    st.overshoot_percent = s.seen ? std::max(0.0, (s.max_r - 1.0) * 100.0) : 0.0;
    if (s.has_t10 && s.has_t90) st.rise_time = s.t90 - s.t10;
    if (s.seen && s.inside) st.settling_time = s.inside_since - options_.step->start;
    double sum = 0.0;
    for (std::size_t k = 0; k < s.count; ++k) sum += s.window[k];  // the ring's first `count` slots are filled
    st.steady_state_error = s.count > 0 ? sum / static_cast<double>(s.count) : 0.0;
    m.step = st;
  }

  EffortMetrics& ef = m.effort;
  const double duration = std::max(m.duration, ts_);  // a single sample has no variation anyway
  ef.peak_force = f_peak_.maxCoeff();
  ef.rms_force = std::sqrt(f_sum_sq_.sum() / (6.0 * n));
  ef.chattering = f_variation_.sum() / duration;
  ef.force_reversal_rate = n > 2 ? f_reversals_.maxCoeff() / static_cast<double>(n - 2) : 0.0;
  for (int i = 0; i < 6; ++i) {
    const auto k = static_cast<std::size_t>(i);
    ef.peak_force_leg[k] = f_peak_(i);
    ef.rms_force_leg[k] = std::sqrt(f_sum_sq_(i) / n);
    ef.chattering_leg[k] = f_variation_(i) / duration;
  }
  if (options_.force_spectrum) ef.dominant_frequency = dominant_force_frequency(forces_, forces_.size() / 6, ts_);

  if (n_sliding_ > 0) {
    SlidingMetrics sl;
    for (int i = 0; i < 6; ++i) {
      sl.abs_integral[static_cast<std::size_t>(i)] = s_abs_(i) * ts_;
      sl.abs_rate_integral[static_cast<std::size_t>(i)] = s_variation_(i);
    }
    m.sliding = sl;
  }
  return m;
}

}  // namespace sptune
