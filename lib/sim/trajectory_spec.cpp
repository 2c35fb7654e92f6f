#include "lib/sim/trajectory_spec.hpp"

#include <algorithm>
#include <sstream>

#include "lib/config/name_choice.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/config/referenced_file.hpp"
#include "lib/sim/pose_table.hpp"
#include "lib/sim/dof_name.hpp"

namespace sptune {
namespace {

enum class Kind { ch5_fast, ch5_circle, helix, step, custom, circle, csv };
constexpr int kKindCount = 7;

std::optional<Kind> find_kind(std::string_view type) {
  for (int i = 0; i < kKindCount; ++i)
    if (type == kTrajectoryTypes[i]) return static_cast<Kind>(i);
  return std::nullopt;
}

// Walks the parameter list of one type (ch5_fast has none).
template <class V>
void visit_kind_fields(TrajectorySpec& s, Kind kind, V& v) {
  switch (kind) {
    case Kind::ch5_fast: return;
    case Kind::ch5_circle: return s.visit_ch5_circle_fields(v);
    case Kind::helix: return s.visit_helix_fields(v);
    case Kind::step: return s.visit_step_fields(v);
    case Kind::custom: return s.visit_custom_fields(v);
    case Kind::circle: return s.visit_circle_fields(v);
    case Kind::csv: return s.visit_csv_fields(v);
  }
}

// Collects the keys of a field list; with `given_only`, just those with a value.
struct KeyCollector {
  bool given_only = false;
  std::vector<std::string> keys;
  template <class T>
  void field(std::string_view key, const std::optional<T>& v, const FieldDoc& = {}) {
    if (!given_only || v) keys.emplace_back(key);
  }
  template <class T>
  void field(std::string_view key, const T&, const FieldDoc& = {}) {
    if (!given_only) keys.emplace_back(key);
  }
};

// Re-applies each field's bounds, for specs built in code rather than loaded
// (the loader applies the same bounds to JSON input).
class BoundsChecker {
 public:
  explicit BoundsChecker(const FieldChecker& c) : c_(c) {}
  template <class T>
  void field(std::string_view key, const T& v, const FieldDoc& doc = {}) {
    if constexpr (is_optional<T>::value) {
      if (v) check(key, *v, doc);
    } else {
      check(key, v, doc);
    }
  }

 private:
  void check(std::string_view key, double x, const FieldDoc& doc) const {
    if (doc.bounds.contains(x)) return;
    std::ostringstream s;
    s.precision(12);
    s << "value " << x << " out of range: must be " << doc.bounds.describe();
    if (!doc.unit.empty()) s << " " << doc.unit;
    c_.fail(key, s.str());
  }
  void check(std::string_view key, const std::vector<double>& xs, const FieldDoc& doc) const {
    for (double x : xs) check(key, x, doc);
  }
  void check(std::string_view key, const std::vector<std::array<double, 6>>& ps, const FieldDoc& doc) const {
    for (const auto& p : ps)
      for (double x : p) check(key, x, doc);
  }
  void check(std::string_view, const std::string&, const FieldDoc&) const {}

  const FieldChecker& c_;
};

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

void TrajectorySpec::check(const FieldChecker& c) const {
  const std::optional<Kind> kind = find_kind(type);
  const std::vector<std::string> types(std::begin(kTrajectoryTypes), std::end(kTrajectoryTypes));
  if (!kind) {
    c.fail("type", unknown_name_message("trajectory type", type, types));
  }
  TrajectorySpec self = *this;  // visit_fields is one non-const list for all visitors
  BoundsChecker bounds(c);
  self.visit_fields(bounds);

  KeyCollector own;
  visit_kind_fields(self, *kind, own);
  for (int k = 0; k < kKindCount; ++k) {
    if (static_cast<Kind>(k) == *kind) continue;
    KeyCollector given{.given_only = true};
    visit_kind_fields(self, static_cast<Kind>(k), given);
    // A key this type shares with the other (radius, interpolation) is its own.
    std::erase_if(given.keys, [&](const std::string& k) { return std::find(own.keys.begin(), own.keys.end(), k) != own.keys.end(); });
    if (given.keys.empty()) continue;
    const std::string& key = given.keys.front();
    c.fail(key, "\"" + key + "\" is a parameter of trajectory type \"" + types[k] + "\", not of \"" + type +
                    "\" (" + (own.keys.empty() ? type + " takes no parameters" : "its parameters: " + joined(own.keys)) +
                    ")");
  }

  switch (*kind) {
    case Kind::ch5_fast: break;
    case Kind::ch5_circle: ch5_circle_params().check(c); break;
    case Kind::helix: helix_params().check(c); break;
    case Kind::step:
      if (dof && !find_dof(*dof)) c.fail("dof", unknown_dof_message(*dof));
      step_params().check(c);
      break;
    case Kind::custom:
      if (!times) c.fail("", "trajectory type \"custom\" needs \"times\"");
      if (!poses) c.fail("", "trajectory type \"custom\" needs \"poses\"");
      custom_params().check(c);
      break;
    case Kind::circle: circle_params().check(c); break;
    case Kind::csv:
      if (!file) c.fail("", "trajectory type \"csv\" needs \"file\"");
      break;
  }
  if (interpolation && *interpolation != "spline" && *interpolation != "linear")
    c.fail("interpolation", "unknown interpolation \"" + *interpolation + "\"; allowed: spline, linear");
}

bool TrajectorySpec::linear() const { return interpolation && *interpolation == "linear"; }

CircleParams TrajectorySpec::circle_params() const {
  const CircleParams d;
  return {.radius = radius.value_or(d.radius),
          .frequency = frequency.value_or(d.frequency),
          .plane = plane.value_or(d.plane),
          .ramp_duration = ramp_duration.value_or(d.ramp_duration)};
}

Ch5CircleParams TrajectorySpec::ch5_circle_params() const {
  const Ch5CircleParams d;
  return {.beta0 = beta0.value_or(d.beta0), .gamma0 = gamma0.value_or(d.gamma0)};
}

HelixParams TrajectorySpec::helix_params() const {
  const HelixParams d;
  return {.heave_height = heave_height.value_or(d.heave_height),
          .heave_duration = heave_duration.value_or(d.heave_duration),
          .radius = radius.value_or(d.radius),
          .omega = omega.value_or(d.omega),
          .ramp_duration = ramp_duration.value_or(d.ramp_duration)};
}

StepParams TrajectorySpec::step_params() const {
  const StepParams d;
  Dof axis = d.dof;
  if (dof) {
    const auto found = find_dof(*dof);
    if (!found) throw InputError("", unknown_dof_message(*dof));
    axis = *found;
  }
  return {.dof = axis,
          .size = size.value_or(d.size),
          .start = start.value_or(d.start),
          .filter_time_constant = filter_time_constant.value_or(d.filter_time_constant)};
}

CustomParams TrajectorySpec::custom_params() const {
  CustomParams p{.times = times.value_or(std::vector<double>{}), .poses = {}, .linear = linear()};
  if (poses)
    for (const auto& a : *poses) p.poses.push_back(Eigen::Map<const Vec6>(a.data()));
  return p;
}

std::unique_ptr<const Trajectory> make_trajectory(const TrajectorySpec& spec, const Vec6& home_pose,
                                                  const JsonPath& at) {
  spec.check(FieldChecker(JsonPath{}));
  if (!home_pose.allFinite()) throw InputError("", "home pose has a non-finite number");
  switch (*find_kind(spec.type)) {
    case Kind::ch5_fast: return std::make_unique<Ch5Trajectory>(ch5_fast_shape(), home_pose);
    case Kind::ch5_circle: return std::make_unique<Ch5Trajectory>(ch5_circle_shape(spec.ch5_circle_params()), home_pose);
    case Kind::helix: return std::make_unique<HelixTrajectory>(spec.helix_params(), home_pose);
    case Kind::step: return std::make_unique<StepTrajectory>(spec.step_params(), home_pose);
    case Kind::custom: return std::make_unique<CustomTrajectory>(spec.custom_params());
    case Kind::circle: return std::make_unique<CircleTrajectory>(spec.circle_params(), home_pose);
    case Kind::csv: {
      const ReferencedFile f = read_referenced_file(FieldChecker(at), "file", *spec.file, "trajectory CSV file");
      CustomParams p = read_pose_table(f.text, f.origin);
      p.linear = spec.linear();
      return std::make_unique<CustomTrajectory>(p);
    }
  }
  return nullptr;  // unreachable: check() accepted the type
}

}  // namespace sptune
