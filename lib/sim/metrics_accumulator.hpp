#pragma once
// Tracking, step, effort and sliding-variable metrics computed on the fly,
// sample by sample, without storing the trace. One accumulator per
// simulation (per worker thread, reused across simulations): reset() sizes
// its only buffer, add_sample() never allocates. Definitions: docs/metrics.md.
#include <vector>

#include "lib/model/types.hpp"
#include "lib/sim/metrics_options.hpp"
#include "lib/sim/sim_metrics.hpp"
#include "lib/sim/trajectory.hpp"

namespace sptune {

class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(const MetricsOptions& options);  // validates

  // Starts a simulation. Throws std::invalid_argument unless sample_period > 0
  // and home_pose is finite.
  void reset(const Vec6& home_pose, double sample_period);
  // With metrics.force_spectrum: room for this many samples' forces, so that
  // add_sample() does not allocate.
  void reserve(std::size_t samples);

  // One control sample at time t (increasing): reference, actual pose, applied
  // leg forces (after the actuator chain), and the controller's sliding
  // variable (nullptr when the controller has none).
  void add_sample(double t, const Reference& ref, const Vec6& pose, const Vec6& leg_forces, const Vec6* sliding);

  // An extra error sample between control samples (fine grid); it feeds only
  // max_abs_error_fine.
  void add_intersample(double t, const Vec6& ref_pose, const Vec6& pose);

  // The metrics so far; may be called at any time (e.g. after an early stop).
  SimMetrics result() const;

 private:
  void add_step_sample(double t, const Vec6& error, const Vec6& pose);

  MetricsOptions options_;
  std::array<bool, 6> absolute_{};
  int step_dof_ = -1;  // -1: no step analysis

  Vec6 home_ = Vec6::Zero();
  double ts_ = 0.0;
  long n_ = 0;
  long n_settled_ = 0;
  // Error sums and maxima per DOF; "settled" ones only over t >= settle_time.
  Vec6 sum_abs_e_ = Vec6::Zero(), sum_sq_e_ = Vec6::Zero();
  Vec6 max_e_settled_ = Vec6::Zero(), max_e_all_ = Vec6::Zero();
  Vec6 max_fine_settled_ = Vec6::Zero(), max_fine_all_ = Vec6::Zero();
  Vec6 ref_range_ = Vec6::Zero();
  // Leg forces, per leg.
  Vec6 f_peak_ = Vec6::Zero(), f_sum_sq_ = Vec6::Zero(), f_variation_ = Vec6::Zero(), f_prev_ = Vec6::Zero();
  Vec6 df_prev_ = Vec6::Zero(), f_reversals_ = Vec6::Zero();  // last increment; turns of the force
  std::vector<double> forces_;  // metrics.force_spectrum: six per sample
  // Sliding variable, per axis.
  long n_sliding_ = 0;
  bool has_prev_sliding_ = false;
  Vec6 s_abs_ = Vec6::Zero(), s_variation_ = Vec6::Zero(), s_prev_ = Vec6::Zero();

  // Step analysis: r = (pose − home)/size along the step DOF.
  struct StepState {
    bool has_prev = false;
    double prev_t = 0.0, prev_r = 0.0;
    bool seen = false;  // any sample at t >= start
    double max_r = 0.0;
    bool has_t10 = false, has_t90 = false;
    double t10 = 0.0, t90 = 0.0;
    bool inside = false;  // inside the band since `inside_since`
    double inside_since = 0.0;
    std::vector<double> window;  // ring of the last |e| values (t >= start)
    std::size_t head = 0, count = 0;
  } step_;
};

}  // namespace sptune
