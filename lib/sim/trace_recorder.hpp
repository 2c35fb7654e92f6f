#pragma once
// Keeps every N-th control sample of a simulation for plots and inspection,
// and writes them as CSV (SI units, full precision, atomically). The metrics
// never need it: they are computed on the fly (metrics_accumulator.hpp).
#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "lib/model/types.hpp"
#include "lib/sim/trajectory.hpp"

namespace sptune {

class FieldChecker;

struct TraceOptions {
  int decimation = 1;  // keep samples 0, N, 2N, ...

  template <class V>
  void visit_fields(V& v) {
    v.field("decimation", decimation,
            {.description = "keep every N-th control sample", .bounds = {1.0, 1e9}, .required = false});
  }
  void check(const FieldChecker& c) const;
  void validate() const;
};

// Every how many samples to keep about `rows` of `samples`: odd, so that a
// period-2 chatter of the sampled loop shows in the trace instead of being
// aliased away.
inline int odd_decimation(long samples, long rows) {
  return static_cast<int>(std::max<long>(1, samples / rows) | 1);
}

class TraceRecorder {
 public:
  explicit TraceRecorder(const TraceOptions& options = {});  // validates

  // Clears the trace and reserves room for the kept part of `expected_samples`
  // control samples, so add_sample() does not reallocate in the common case.
  void reset(std::size_t expected_samples);

  // Same arguments as MetricsAccumulator::add_sample.
  void add_sample(double t, const Reference& ref, const Vec6& pose, const Vec6& leg_forces, const Vec6* sliding);
  // The pose the controller was given at the last add_sample (an estimate from leg lengths).
  void add_estimate(const Vec6& estimated_pose);

  struct Row {
    double t = 0.0;
    Vec6 ref = Vec6::Zero(), pose = Vec6::Zero(), forces = Vec6::Zero(), sliding = Vec6::Zero();
    Vec6 estimate = Vec6::Zero();
    bool has_sliding = false, has_estimate = false;
  };

  std::size_t size() const { return rows_.size(); }
  const std::vector<Row>& rows() const { return rows_; }
  std::size_t capacity() const { return rows_.capacity(); }

  // Header `t,x_ref..gamma_ref,x..gamma,e_x..e_gamma,f1..f6[,s_x..s_gamma]`;
  // the s columns appear when any kept sample has a sliding variable (empty
  // cells where one has none); then `x_est..gamma_est` likewise when the
  // pose was estimated from leg lengths. Numbers in shortest round-trip form.
  std::string csv() const;
  void write_csv(const std::filesystem::path& path) const;  // atomic; throws InputError

 private:
  TraceOptions options_;
  std::size_t seen_ = 0;  // samples offered since reset()
  bool last_kept_ = false;
  std::vector<Row> rows_;
};

}  // namespace sptune
