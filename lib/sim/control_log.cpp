#include "lib/sim/control_log.hpp"

#include <cstdio>

#include "lib/config/atomic_file.hpp"

namespace sptune {

void ControlLog::reset(std::uint64_t controller_seed, std::size_t expected_samples) {
  seed_ = controller_seed;
  rows_.clear();
  rows_.reserve(expected_samples);
}

void ControlLog::add(const ControllerInput& in, const Vec6& true_pose, const Vec6& true_rate, const Vec6& forces) {
  rows_.push_back({in.t, in.ref, true_pose, true_rate, in.legs, forces});
}

namespace {

void append_columns(std::string& out, const char* prefix) {
  static const char* const dof[] = {"x", "y", "z", "alpha", "beta", "gamma"};
  for (const char* d : dof) out += std::string(",") + prefix + d;
}

void append_values(std::string& out, const Vec6& v) {
  char buf[32];
  for (int i = 0; i < 6; ++i) {
    // %.17g: every double reads back to the same bits.
    std::snprintf(buf, sizeof buf, ",%.17g", v(i));
    out += buf;
  }
}

}  // namespace

std::string ControlLog::csv(const std::vector<std::string>& header) const {
  std::string out;
  for (const std::string& line : header) out += "# " + line + "\n";
  out += "# controller_seed " + std::to_string(seed_) + "\n";
  out += "t";
  append_columns(out, "ref_");
  append_columns(out, "ref_rate_");
  append_columns(out, "ref_acc_");
  append_columns(out, "pose_");
  append_columns(out, "rate_");
  for (int i = 1; i <= 6; ++i) out += ",leg" + std::to_string(i);
  for (int i = 1; i <= 6; ++i) out += ",force" + std::to_string(i);
  out += "\n";
  char buf[32];
  for (const Row& r : rows_) {
    std::snprintf(buf, sizeof buf, "%.17g", r.t);
    out += buf;
    for (const Vec6* v : {&r.ref.pose, &r.ref.rate, &r.ref.acc, &r.pose, &r.rate, &r.legs, &r.forces})
      append_values(out, *v);
    out += "\n";
  }
  return out;
}

void ControlLog::write_csv(const std::filesystem::path& path, const std::vector<std::string>& header) const {
  write_file_atomically(path, csv(header));
}

}  // namespace sptune
