#pragma once
// Forward kinematics by damped Newton-Raphson (Levenberg-Marquardt) on
// q(X) - q_measured = 0 with the analytic Jacobian, warm-started from a given
// pose. It never returns a silently wrong pose: anything but `converged` says
// why, and a converged pose outside the plausible box (another assembly mode)
// is reported as such.
#include <optional>
#include <string_view>

#include "lib/model/leg_kinematics.hpp"

namespace sptune {

struct FkOptions {
  int max_iterations = 50;
  double tolerance = 1e-12;  // max |q(X) - q_measured| accepted, m
  double max_step = 0.2;     // largest change of any pose coordinate per iteration (m or rad)
  // A solution outside the plausible box is another assembly mode (the leg
  // lengths have up to 40 real solutions) or garbage. The box is the
  // platform's workspace widened by `workspace_margin` times its span on each
  // side, unless given explicitly.
  double workspace_margin = 1.0;
  std::optional<Vec6> plausible_lower;
  std::optional<Vec6> plausible_upper;

  void validate() const;  // throws InputError naming the bad field
};

enum class FkStatus { converged, max_iterations, stalled, implausible, degenerate };
std::string_view to_string(FkStatus s);

struct FkResult {
  Vec6 pose = Vec6::Zero();
  FkStatus status = FkStatus::degenerate;
  int iterations = 0;
  double residual = 0.0;  // max |q(pose) - q_measured|, m
  bool ok() const { return status == FkStatus::converged; }
};

// `scratch` is the caller's per-thread kinematics data (no allocation here).
FkResult solve_forward_kinematics(const Platform& platform, const Vec6& measured_lengths, const Vec6& start,
                                  const FkOptions& options, LegKinematics& scratch);

}  // namespace sptune
