#include "lib/model/forward_kinematics.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "lib/config/input_error.hpp"

namespace sptune {

void FkOptions::validate() const {
  if (max_iterations < 1) throw InputError("fk options: max_iterations", "must be >= 1");
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) throw InputError("fk options: tolerance", "must be > 0");
  if (!(max_step > 0.0) || !std::isfinite(max_step)) throw InputError("fk options: max_step", "must be > 0");
  if (!(workspace_margin >= 0.0) || !std::isfinite(workspace_margin))
    throw InputError("fk options: workspace_margin", "must be >= 0");
  if (plausible_lower.has_value() != plausible_upper.has_value())
    throw InputError("fk options: plausible_lower", "give plausible_lower and plausible_upper together");
  if (plausible_lower && !(plausible_lower->array() < plausible_upper->array()).all())
    throw InputError("fk options: plausible_lower", "must be below plausible_upper in every coordinate");
}

std::string_view to_string(FkStatus s) {
  switch (s) {
    case FkStatus::converged: return "converged";
    case FkStatus::max_iterations: return "max_iterations";
    case FkStatus::stalled: return "stalled";
    case FkStatus::implausible: return "implausible";
    case FkStatus::degenerate: return "degenerate";
  }
  return "unknown";
}

namespace {

bool inside_plausible_box(const Platform& platform, const FkOptions& o, const Vec6& pose) {
  const WorkspaceSpec& w = platform.workspace();
  const Vec6 span = w.upper - w.lower;
  const Vec6 lo = o.plausible_lower.value_or(w.lower - o.workspace_margin * span);
  const Vec6 hi = o.plausible_upper.value_or(w.upper + o.workspace_margin * span);
  return (pose.array() >= lo.array()).all() && (pose.array() <= hi.array()).all();
}

}  // namespace

FkResult solve_forward_kinematics(const Platform& platform, const Vec6& measured, const Vec6& start,
                                  const FkOptions& options, LegKinematics& k) {
  FkResult res;
  res.pose = start;
  if (!measured.allFinite() || !start.allFinite() || (measured.array() <= 0.0).any()) {
    res.status = FkStatus::degenerate;
    res.residual = std::numeric_limits<double>::infinity();
    return res;
  }
  if (!compute_leg_kinematics(platform, res.pose, k)) {
    res.status = FkStatus::degenerate;
    return res;
  }
  Vec6 r = measured - k.lengths;
  double err = r.cwiseAbs().maxCoeff();
  double lambda = 0.0;  // Levenberg-Marquardt damping, raised only when a full Newton step fails
  for (res.iterations = 0; res.iterations < options.max_iterations && err > options.tolerance;) {
    ++res.iterations;
    const Mat6 jtj = k.jacobian.transpose() * k.jacobian;
    const Vec6 g = k.jacobian.transpose() * r;
    const double scale = jtj.diagonal().maxCoeff();
    bool accepted = false;
    for (int attempt = 0; attempt < 30 && !accepted; ++attempt) {
      const Mat6 a = jtj + Mat6::Identity() * (lambda * scale);
      const Eigen::LDLT<Mat6> ldlt(a);
      Vec6 step = ldlt.solve(g);
      if (ldlt.info() != Eigen::Success || !step.allFinite()) {
        lambda = std::max(1e-12, lambda * 10.0);
        continue;
      }
      const double big = step.cwiseAbs().maxCoeff();
      if (big > options.max_step) step *= options.max_step / big;
      const Vec6 trial = res.pose + step;
      const Vec6 trial_r = measured - leg_lengths(platform, trial);
      const double trial_err = trial_r.cwiseAbs().maxCoeff();
      if (trial_err < err) {
        res.pose = trial;
        accepted = true;
        lambda *= 0.1;
        if (lambda < 1e-15) lambda = 0.0;
      } else {
        lambda = std::max(1e-12, lambda * 10.0);
      }
    }
    if (!accepted || !compute_leg_kinematics(platform, res.pose, k)) {
      res.residual = err;
      res.status = accepted ? FkStatus::degenerate : FkStatus::stalled;
      return res;
    }
    r = measured - k.lengths;
    err = r.cwiseAbs().maxCoeff();
  }
  res.residual = err;
  if (err > options.tolerance) {
    res.status = FkStatus::max_iterations;
  } else if (!inside_plausible_box(platform, options, res.pose)) {
    res.status = FkStatus::implausible;
  } else {
    res.status = FkStatus::converged;
  }
  return res;
}

}  // namespace sptune
