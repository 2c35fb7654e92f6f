#pragma once
// A reference trajectory as a scenario describes it: `type` and that type's
// parameters, flat in one JSON object, e.g.
//   {"type": "helix", "radius": 0.12, "omega": 5.0}
// Parameters left out take the defaults written in the type's params struct
// (Ch5CircleParams, HelixParams, StepParams, CustomParams); a parameter of
// another type is an error. Formulas and defaults: docs/trajectories.md.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lib/config/field_doc.hpp"
#include "lib/config/json_path.hpp"
#include "lib/model/types.hpp"
#include "lib/sim/ch5_trajectory.hpp"
#include "lib/sim/circle_trajectory.hpp"
#include "lib/sim/custom_trajectory.hpp"
#include "lib/sim/helix_trajectory.hpp"
#include "lib/sim/step_trajectory.hpp"
#include "lib/sim/trajectory.hpp"

namespace sptune {

class FieldChecker;

// The allowed values of `type`.
inline constexpr const char* kTrajectoryTypes[] = {"ch5_fast", "ch5_circle", "helix", "step", "custom", "circle", "csv"};

struct TrajectorySpec {
  std::string type;
  // ch5_circle
  std::optional<double> beta0, gamma0;
  // helix (radius and ramp_duration also circle)
  std::optional<double> heave_height, heave_duration, radius, omega, ramp_duration;
  // circle
  std::optional<double> frequency;
  std::optional<std::string> plane;
  // csv (interpolation also custom)
  std::optional<std::string> file, interpolation;
  // step
  std::optional<std::string> dof;
  std::optional<double> size, start, filter_time_constant;
  // custom
  std::optional<std::vector<double>> times;
  // Plain arrays, not Vec6: Eigen's Vec6{} would leave the loader's elements uninitialised.
  std::optional<std::vector<std::array<double, 6>>> poses;

  template <class V>
  void visit_fields(V& v) {
    v.field("type", type, {.description = "ch5_fast, ch5_circle, helix, step, custom, circle or csv"});
    visit_ch5_circle_fields(v);
    visit_helix_fields(v);
    visit_step_fields(v);
    visit_custom_fields(v);  // with interpolation
    visit_circle_own_fields(v);
    visit_csv_own_fields(v);
  }
  // One list per type, so check() can tell which type a given key belongs to.
  template <class V>
  void visit_ch5_circle_fields(V& v) {
    const Bounds angle = Bounds::closed(-Ch5CircleParams::kMaxAmplitude, Ch5CircleParams::kMaxAmplitude);
    v.field("beta0", beta0, {.description = "ch5_circle: pitch amplitude", .unit = "rad", .bounds = angle});
    v.field("gamma0", gamma0, {.description = "ch5_circle: yaw amplitude", .unit = "rad", .bounds = angle});
  }
  template <class V>
  void visit_helix_fields(V& v) {
    v.field("heave_height", heave_height,
            {.description = "helix: heave rise", .unit = "m", .bounds = Bounds::closed(-1.0, 1.0)});
    v.field("heave_duration", heave_duration,
            {.description = "helix: duration of the quintic heave blend", .unit = "s",
             .bounds = Bounds::positive()});
    visit_radius_field(v);
    v.field("omega", omega, {.description = "helix: circle angular rate", .unit = "rad/s"});
    visit_ramp_field(v);
  }
  template <class V>
  void visit_radius_field(V& v) {
    v.field("radius", radius,
            {.description = "helix, circle: circle radius", .unit = "m", .bounds = Bounds::closed(0.0, 1.0)});
  }
  template <class V>
  void visit_ramp_field(V& v) {
    v.field("ramp_duration", ramp_duration,
            {.description = "helix, circle: duration of the quintic radius ramp 0 -> radius", .unit = "s",
             .bounds = Bounds::positive()});
  }
  template <class V>
  void visit_interpolation_field(V& v) {
    v.field("interpolation", interpolation,
            {.description = "custom, csv: spline (clamped cubic, default) or linear"});
  }
  template <class V>
  void visit_circle_own_fields(V& v) {
    v.field("frequency", frequency, {.description = "circle: revolutions per second", .unit = "Hz"});
    v.field("plane", plane, {.description = "circle: xy (default), xz or yz"});
  }
  template <class V>
  void visit_csv_own_fields(V& v) {
    v.field("file", file,
            {.description = "csv: CSV file of t, x, y, z, alpha, beta, gamma rows (absolute poses), relative to the "
                            "scenario"});
  }
  template <class V>
  void visit_circle_fields(V& v) {
    visit_radius_field(v);
    visit_ramp_field(v);
    visit_circle_own_fields(v);
  }
  template <class V>
  void visit_csv_fields(V& v) {
    visit_csv_own_fields(v);
    visit_interpolation_field(v);
  }
  template <class V>
  void visit_step_fields(V& v) {
    v.field("dof", dof, {.description = "step: x, y, z, alpha, beta or gamma"});
    v.field("size", size, {.description = "step: step size", .unit = "m or rad",
                           .bounds = Bounds::closed(-1.0, 1.0)});
    v.field("start", start,
            {.description = "step: time of the step", .unit = "s", .bounds = Bounds::non_negative()});
    v.field("filter_time_constant", filter_time_constant,
            {.description = "step: time constant of the critically damped prefilter 1/(tau s + 1)^2; 0 = ideal step",
             .unit = "s", .bounds = Bounds::non_negative()});
  }
  template <class V>
  void visit_custom_fields(V& v) {
    v.field("times", times, {.description = "custom: strictly increasing sample times", .unit = "s"});
    v.field("poses", poses, {.description = "custom: one absolute pose [x y z alpha beta gamma] per time",
                             .unit = "m, rad"});
    visit_interpolation_field(v);
  }

  // Unknown type (with a suggestion), parameters of another type, values out
  // of range, and the chosen type's own checks.
  void check(const FieldChecker& c) const;

  // A type's parameters, absent ones taking the params struct's defaults.
  Ch5CircleParams ch5_circle_params() const;
  HelixParams helix_params() const;
  StepParams step_params() const;  // throws InputError on an unknown dof name
  CustomParams custom_params() const;
  CircleParams circle_params() const;
  bool linear() const;  // interpolation "linear"
};

// Builds the trajectory; offsets are taken from `home_pose` (custom and csv
// poses are absolute). `at` is where the spec was read: a csv file is found
// relative to its document. Throws InputError on a bad spec or file.
std::unique_ptr<const Trajectory> make_trajectory(const TrajectorySpec& spec, const Vec6& home_pose,
                                                  const JsonPath& at = {});

}  // namespace sptune
