#include "lib/sim/trace_recorder.hpp"

#include <algorithm>
#include <charconv>
#include <string_view>

#include "lib/config/atomic_file.hpp"
#include "lib/config/csv_field.hpp"
#include "lib/config/json_loader.hpp"

namespace sptune {
namespace {

// Shortest text that reads back as the same double (17 significant digits at most).
void append_number(std::string& out, double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

void append_vec(std::string& out, const Vec6& v) {
  for (int i = 0; i < 6; ++i) {
    out += ',';
    append_number(out, v(i));
  }
}

}  // namespace

void TraceOptions::check(const FieldChecker& c) const {
  if (decimation < 1) c.fail("decimation", "must be >= 1");
}

void TraceOptions::validate() const { check(FieldChecker(JsonPath{})); }

TraceRecorder::TraceRecorder(const TraceOptions& options) : options_(options) { options_.validate(); }

void TraceRecorder::reset(std::size_t expected_samples) {
  rows_.clear();
  seen_ = 0;
  last_kept_ = false;
  const auto n = static_cast<std::size_t>(options_.decimation);
  rows_.reserve((expected_samples + n - 1) / n + 1);  // +1: the final sample, if the engine adds one
}

void TraceRecorder::add_sample(double t, const Reference& ref, const Vec6& pose, const Vec6& leg_forces,
                               const Vec6* sliding) {
  const bool keep = seen_ % static_cast<std::size_t>(options_.decimation) == 0;
  ++seen_;
  last_kept_ = keep;
  if (!keep) return;
  Row& r = rows_.emplace_back();
  r.t = t;
  r.ref = ref.pose;
  r.pose = pose;
  r.forces = leg_forces;
  if (sliding) {
    r.sliding = *sliding;
    r.has_sliding = true;
  }
}

void TraceRecorder::add_estimate(const Vec6& estimated_pose) {
  if (!last_kept_ || rows_.empty()) return;
  rows_.back().estimate = estimated_pose;
  rows_.back().has_estimate = true;
}

std::string TraceRecorder::csv() const {
  const bool with_sliding = std::any_of(rows_.begin(), rows_.end(), [](const Row& r) { return r.has_sliding; });
  const bool with_estimate = std::any_of(rows_.begin(), rows_.end(), [](const Row& r) { return r.has_estimate; });
  std::vector<std::string> header{"t"};
  auto add = [&header](std::string_view prefix, std::string_view name, std::string_view suffix) {
    std::string& h = header.emplace_back(prefix);
    h.append(name).append(suffix);
  };
  for (const char* n : kDofNames) add("", n, "_ref");
  for (const char* n : kDofNames) add("", n, "");
  for (const char* n : kDofNames) add("e_", n, "");
  for (const char* n : {"1", "2", "3", "4", "5", "6"}) add("f", n, "");
  if (with_sliding)
    for (const char* n : kDofNames) add("s_", n, "");
  if (with_estimate)
    for (const char* n : kDofNames) add("", n, "_est");
  // The rows are numbers only (never quoted), so they are appended directly.
  std::string out = csv_line(header);
  out.reserve(out.size() + rows_.size() * 24 * (25 + (with_sliding ? 6 : 0) + (with_estimate ? 6 : 0)));
  for (const Row& r : rows_) {
    append_number(out, r.t);
    append_vec(out, r.ref);
    append_vec(out, r.pose);
    append_vec(out, r.ref - r.pose);  // the same e = reference − actual as the metrics
    append_vec(out, r.forces);
    if (with_sliding) {
      if (r.has_sliding) append_vec(out, r.sliding);
      else out += ",,,,,,";
    }
    if (with_estimate) {
      if (r.has_estimate) append_vec(out, r.estimate);
      else out += ",,,,,,";
    }
    out += '\n';
  }
  return out;
}

void TraceRecorder::write_csv(const std::filesystem::path& path) const { write_file_atomically(path, csv()); }

}  // namespace sptune
