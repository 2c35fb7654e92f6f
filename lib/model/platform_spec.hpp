#pragma once
// The platform as a scenario describes it (thesis Table 3.1): joint layout,
// inertial parameters of the platform and of both parts of each leg, home pose
// and workspace (Table 3.2). Plain data, loaded and checked by the field list;
// `Platform` (platform.hpp) is the immutable model built from it.
#include <array>
#include <optional>

#include "lib/config/field_checker.hpp"
#include "lib/config/field_doc.hpp"
#include "lib/model/types.hpp"

namespace sptune {

// Six joints on a circle (radius, angles, height) or given point by point.
struct JointLayoutSpec {
  std::optional<double> radius;
  std::optional<std::array<double, 6>> angles;
  double height = 0.0;
  std::optional<std::array<Vec3, 6>> points;

  template <class V>
  void visit_fields(V& v) {
    v.field("radius", radius, {.description = "circle radius", .unit = "m", .bounds = Bounds::positive()});
    v.field("angles", angles,
            {.description = "angle of each joint on the circle, from the x axis", .unit = "rad",
             .bounds = Bounds::closed(-7.0, 7.0)});
    v.field("height", height, {.description = "z of the circle in its frame", .unit = "m", .required = false});
    v.field("points", points, {.description = "explicit joint positions (instead of radius/angles)", .unit = "m"});
  }
  void check(const FieldChecker& c) const;
  std::array<Vec3, 6> positions() const;
};

// A rigid body's mass, centre of gravity and inertia about the CG.
struct RigidBodySpec {
  double mass = 0.0;
  Vec3 com = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();

  template <class V>
  void visit_fields(V& v) {
    v.field("mass", mass, {.unit = "kg", .bounds = Bounds::positive()});
    v.field("com", com, {.description = "centre of gravity in the platform frame", .unit = "m", .required = false});
    v.field("inertia", inertia,
            {.description = "inertia tensor about the CG, platform-frame axes (symmetric positive definite)",
             .unit = "kg*m^2"});
  }
  void check(const FieldChecker& c) const;
};

// One part of a leg; its CG lies on the leg axis, `com_distance` from its joint.
struct LegPartSpec {
  double mass = 0.0;
  double com_distance = 0.0;
  double transverse_inertia = 0.0;
  double axial_inertia = 0.0;

  template <class V>
  void visit_fields(V& v) {
    v.field("mass", mass, {.unit = "kg", .bounds = Bounds::non_negative()});
    v.field("com_distance", com_distance,
            {.description = "distance of the CG from the part's joint along the leg axis", .unit = "m",
             .bounds = Bounds::non_negative()});
    v.field("transverse_inertia", transverse_inertia,
            {.description = "inertia about a transverse axis through the CG", .unit = "kg*m^2",
             .bounds = Bounds::non_negative()});
    v.field("axial_inertia", axial_inertia,
            {.description = "inertia about the leg axis (does not enter: the U-joint stops leg spin)",
             .unit = "kg*m^2", .bounds = Bounds::non_negative(), .required = false});
  }
};

// The actuators' travel: a leg (joint to joint) can be no shorter than
// min_length and no longer than max_length. Optional: without it the legs
// are limited only by the workspace box.
struct StrokeSpec {
  double min_length = 0.0;
  double max_length = 0.0;

  template <class V>
  void visit_fields(V& v) {
    v.field("min_length", min_length, {.description = "shortest leg, joint to joint", .unit = "m",
                                       .bounds = Bounds::positive()});
    v.field("max_length", max_length, {.description = "longest leg, joint to joint", .unit = "m",
                                       .bounds = Bounds::positive()});
  }
  void check(const FieldChecker& c) const;
  // The first leg (0-based) whose length lies outside, or -1.
  int first_outside(const Vec6& lengths) const {
    for (int i = 0; i < 6; ++i)
      if (!(lengths(i) >= min_length && lengths(i) <= max_length)) return i;
    return -1;
  }
  // "leg 3 length 1.95 m above max_length 1.9 m"
  std::string describe_outside(int leg, double length) const;
};

struct LegSpec {
  LegPartSpec lower;  // cylinder, on the universal joint at the base
  LegPartSpec upper;  // piston, on the spherical joint at the platform
  std::optional<StrokeSpec> stroke;

  template <class V>
  void visit_fields(V& v) {
    v.field("lower", lower, {.description = "cylinder on the base U-joint; com_distance from b_i"});
    v.field("upper", upper, {.description = "piston on the platform joint; com_distance from P_i"});
    v.field("stroke", stroke,
            {.description = "actuator travel: leg lengths IK, FK and the safety box allow (optional)"});
  }
};

// Table 3.2: box limits on the pose.
struct WorkspaceSpec {
  Vec6 lower = Vec6::Zero();
  Vec6 upper = Vec6::Zero();

  template <class V>
  void visit_fields(V& v) {
    v.field("lower", lower, {.description = "lower pose limits [x y z alpha beta gamma]", .unit = "m, rad"});
    v.field("upper", upper, {.description = "upper pose limits [x y z alpha beta gamma]", .unit = "m, rad"});
  }
  void check(const FieldChecker& c) const;
  bool contains(const Vec6& pose) const {
    return (pose.array() >= lower.array()).all() && (pose.array() <= upper.array()).all();
  }
};

struct PlatformSpec {
  JointLayoutSpec base_joints;
  JointLayoutSpec platform_joints;
  Vec6 home_pose = Vec6::Zero();
  RigidBodySpec body;
  LegSpec legs;
  WorkspaceSpec workspace;

  template <class V>
  void visit_fields(V& v) {
    v.field("base_joints", base_joints, {.description = "b_i, base frame"});
    v.field("platform_joints", platform_joints, {.description = "p_i, platform frame"});
    v.field("home_pose", home_pose, {.description = "[x y z alpha beta gamma]", .unit = "m, rad"});
    v.field("body", body, {.description = "moving platform"});
    v.field("legs", legs);
    v.field("workspace", workspace);
  }
  void check(const FieldChecker& c) const;
};

}  // namespace sptune
