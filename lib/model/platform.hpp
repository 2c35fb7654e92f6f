#pragma once
// The immutable platform model built from a PlatformSpec (and an optional
// payload). Every computation takes `const Platform&` plus per-thread scratch
// data, so one Platform serves all worker threads.
#include <optional>

#include "lib/model/platform_spec.hpp"
#include "lib/model/types.hpp"

namespace sptune {

class Platform {
 public:
  // Throws InputError if the spec is inconsistent (it is normally already
  // checked when loaded).
  static Platform from_spec(const PlatformSpec& spec, const std::optional<RigidBodySpec>& payload = std::nullopt);

  const Mat36& base_joints() const { return base_; }          // b_i as columns, base frame
  const Mat36& platform_joints() const { return platform_; }  // p_i as columns, platform frame
  const Vec6& home_pose() const { return spec_.home_pose; }
  const RigidBodySpec& body() const { return spec_.body; }
  const LegSpec& legs() const { return spec_.legs; }
  const WorkspaceSpec& workspace() const { return spec_.workspace; }
  const std::optional<RigidBodySpec>& payload() const { return payload_; }
  const PlatformSpec& spec() const { return spec_; }

  // Platform plus payload as one rigid body: total mass, composite CG
  // (platform frame) and inertia about that CG (parallel-axis theorem).
  const RigidBodySpec& moving_body() const { return moving_; }
  double gravity() const { return 9.81; }  // m/s^2 along -z of the base frame

 private:
  Platform() = default;
  PlatformSpec spec_;
  std::optional<RigidBodySpec> payload_;
  RigidBodySpec moving_;
  Mat36 base_ = Mat36::Zero();
  Mat36 platform_ = Mat36::Zero();
};

}  // namespace sptune
