#pragma once
// The seven test trajectories of the forward-kinematics study (thesis Table
// 3.4), read from scenarios/thesis/fk/ch3_test_paths.json: pose paths over
// s in [0, 1], with no dynamics (forward kinematics sees only leg lengths).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "lib/config/field_doc.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/model/types.hpp"

namespace sptune {

struct FkTestPath {
  std::string name;
  std::string shape;  // circle | helix | line
  std::optional<double> radius, z, rise;
  std::optional<std::array<double, 3>> from, to;
  std::array<double, 3> angle_offset{}, angle_amplitude{};
  double angle_cycles = 1.0;

  template <class V>
  void visit_fields(V& v) {
    v.field("name", name);
    v.field("shape", shape, {.description = "circle | helix | line"});
    v.field("radius", radius, {.description = "circle, helix", .unit = "m", .bounds = Bounds::positive()});
    v.field("z", z, {.description = "circle: height; helix: start height", .unit = "m"});
    v.field("rise", rise, {.description = "helix: height gained over the path", .unit = "m"});
    v.field("from", from, {.description = "line: start position", .unit = "m"});
    v.field("to", to, {.description = "line: end position", .unit = "m"});
    v.field("angle_offset", angle_offset, {.unit = "rad"});
    v.field("angle_amplitude", angle_amplitude, {.unit = "rad"});
    v.field("angle_cycles", angle_cycles, {.bounds = Bounds::non_negative()});
  }
  void check(const FieldChecker& c) const;

  Vec6 pose(double s) const;  // s in [0, 1]
  bool pitches() const { return angle_amplitude[1] != 0.0; }
};

struct FkTestPaths {
  int schema_version = 1;
  std::string description;
  int samples = 1000;
  std::vector<FkTestPath> paths;

  template <class V>
  void visit_fields(V& v) {
    v.field("schema_version", schema_version, {.bounds = Bounds::closed(1, 1)});
    v.field("description", description);
    v.field("samples", samples, {.description = "poses per path", .bounds = Bounds::closed(2, 1e7)});
    v.field("paths", paths);
  }
};

// The committed paths (compiled into the binary).
FkTestPaths thesis_fk_test_paths();

}  // namespace sptune
