#include "lib/scenario/plausibility.hpp"

#include <algorithm>
#include <cmath>

#include "lib/config/input_error.hpp"
#include "lib/config/number_text.hpp"
#include "lib/model/leg_kinematics.hpp"
#include "lib/model/platform_dynamics.hpp"

namespace sptune {
namespace {

constexpr double kLargestPlatform = 50.0;    // m: beyond this the numbers are millimetres
constexpr double kSingularCondition = 1e6;   // cond(J): no usable force or motion in some direction
constexpr double kIllConditioned = 1e3;      // cond(J): a small force error is a large pose error

std::string dof_text(int i, double v) {
  return std::string(kDofNames[i]) + " = " + sig(v, 4) + (i < 3 ? " m" : " rad");
}

// Where a reference first leaves a box: t = -1 when it never does.
struct Exit {
  double t = -1.0;
  int dof = 0;
  double value = 0.0, limit = 0.0;
};

// `at` set to the first exit of pose x from [lo, hi] at time t, if not set yet.
void note_exit(Exit& at, double t, const Vec6& x, const Vec6& lo, const Vec6& hi) {
  if (at.t >= 0.0) return;
  for (int i = 0; i < 6; ++i) {
    if (x(i) < lo(i)) at = {t, i, x(i), lo(i)};
    if (x(i) > hi(i)) at = {t, i, x(i), hi(i)};
    if (at.t >= 0.0) return;
  }
}

// The first exits of the case's reference from the workspace, from the
// safety box (the workspace widened by the case's safety margin) and, with
// stroke limits, of a leg from its stroke (dof = the leg), in one sweep.
struct Exits {
  Exit workspace, box, stroke;
};

Exits first_exits(const PreparedCase& c, const Platform& p) {
  const WorkspaceSpec& w = p.workspace();
  const std::optional<StrokeSpec>& stroke = p.legs().stroke;
  const Vec6 span = w.upper - w.lower;
  const double margin = c.options.safety_margin;
  const Vec6 box_lo = w.lower - margin * span, box_hi = w.upper + margin * span;
  const double horizon = c.options.horizon;
  const double step = std::max(c.options.sample_period, horizon / 20000.0);
  Exits e;
  for (long k = 0; e.box.t < 0.0 && e.stroke.t < 0.0; ++k) {
    const double t = std::min(horizon, static_cast<double>(k) * step);
    const Vec6 x = c.trajectory->at(t).pose;
    note_exit(e.workspace, t, x, w.lower, w.upper);
    note_exit(e.box, t, x, box_lo, box_hi);
    if (stroke) {
      const Vec6 q = leg_lengths(p, x);
      if (const int leg = stroke->first_outside(q); leg >= 0) e.stroke = {t, leg, q(leg), 0.0};
    }
    if (t >= horizon) break;
  }
  return e;
}

}  // namespace

std::vector<PlausibilityNote> check_plausibility(const PreparedScenario& prepared, const std::string& source) {
  std::vector<PlausibilityNote> notes;
  const Platform& p = prepared.nominal;
  const JsonPath platform_at{source, "/platform"};

  // Millimetres: the joints and the home height in metres are a few metres at most.
  double reach = 0.0, largest = std::abs(p.home_pose()(kZ));  // reach: the platform joints' radius
  for (int i = 0; i < 6; ++i) {
    reach = std::max(reach, p.platform_joints().col(i).norm());
    largest = std::max({largest, reach, p.base_joints().col(i).norm()});
  }
  if (largest > kLargestPlatform)
    throw InputError(platform_at.where(), "the platform spans " + sig(largest, 4) + " m: it looks written in millimetres "
                                          "(sptune works in metres, kilograms and seconds)");

  // The home pose: J regular and well conditioned.
  LegKinematics home;
  compute_leg_kinematics(p, p.home_pose(), home);
  const double condition = jacobian_condition(home.jacobian);
  if (!std::isfinite(condition) || condition > kSingularCondition)
    throw InputError(platform_at.key("home_pose").where(),
                     "the home pose is singular (condition number of J " + sig(condition, 3) +
                         "): the legs cannot move or hold the platform in some direction");
  if (condition > kIllConditioned)
    notes.push_back({platform_at.key("home_pose").where(),
                     "the home pose is ill-conditioned (condition number of J " + sig(condition, 3) + ", above " +
                         sig(kIllConditioned, 3) + "): small leg-force errors move the platform far"});

  // The home pose inside the stroke.
  if (const auto& stroke = p.legs().stroke)
    if (const int leg = stroke->first_outside(home.lengths); leg >= 0)
      throw InputError(platform_at.key("legs").key("stroke").where(),
                       "the home pose is outside the stroke: " + stroke->describe_outside(leg, home.lengths(leg)));

  // Centres of mass inside their bodies.
  const double shortest = home.lengths.minCoeff();
  const std::pair<const char*, double> parts[2] = {{"lower", p.legs().lower.com_distance},
                                                   {"upper", p.legs().upper.com_distance}};
  for (const auto& [part, distance] : parts)
    if (distance > shortest)
      throw InputError(platform_at.key("legs").key(part).key("com_distance").where(),
                       "the " + std::string(part) + " leg part's centre of mass lies " + sig(distance, 4) +
                           " m along a leg " + sig(shortest, 4) + " m long at home");
  auto far_from_platform = [&](const Vec3& com, const JsonPath& at, const std::string& what) {
    if (com.norm() > 2.0 * reach)
      notes.push_back({at.key("com").where(), what + "'s centre of mass lies " + sig(com.norm(), 4) +
                                                  " m from the platform's centre, more than twice the joints' radius " +
                                                  sig(reach, 4) + " m"});
  };
  far_from_platform(p.body().com, platform_at.key("body"), "the platform");

  for (std::size_t k = 0; k < prepared.cases.size(); ++k) {
    const PreparedCase& c = prepared.cases[k];
    const JsonPath case_at{source, "/cases/" + std::to_string(k)};
    if (c.plant.payload()) far_from_platform(c.plant.payload()->com, case_at.key("payload"), "the payload");
    // Holding still at home within the actuator limit.
    if (c.force_limit) {
      DynamicsData d;
      Vec6 f;
      if (compute_dynamics(c.plant, c.plant.home_pose(), Vec6::Zero(), d) == DynamicsStatus::ok &&
          static_leg_forces(d, f) && f.cwiseAbs().maxCoeff() > *c.force_limit) {
        Eigen::Index leg = 0;
        f.cwiseAbs().maxCoeff(&leg);
        throw InputError(case_at.where(), "case \"" + c.name + "\": holding the platform still at home takes " +
                                              sig(std::abs(f(leg)), 4) + " N on leg " + std::to_string(leg + 1) +
                                              ", beyond the actuator limit of " + sig(*c.force_limit, 4) + " N");
      }
    }
    // The reference inside the safety box (else the run stops), and the workspace.
    const auto [ws, box, leg] = first_exits(c, p);
    if (leg.t >= 0.0)
      throw InputError(case_at.key("trajectory").where(),
                       "case \"" + c.name + "\": the reference takes a leg out of its stroke at t = " + sig(leg.t, 4) +
                           " s (" + p.legs().stroke->describe_outside(leg.dof, leg.value) +
                           "): every run would stop there");
    if (box.t >= 0.0)
      throw InputError(case_at.key("trajectory").where(),
                       "case \"" + c.name + "\": the reference leaves the safety box at t = " + sig(box.t, 4) +
                           " s (" + dof_text(box.dof, box.value) + ", limit " + sig(box.limit, 4) +
                           "): every run would stop there; the box is the workspace widened by safety_margin " +
                           sig(c.options.safety_margin, 3) + " of its span");
    if (ws.t >= 0.0)
      notes.push_back({case_at.key("trajectory").where(),
                       "case \"" + c.name + "\": the reference leaves the workspace at t = " + sig(ws.t, 4) + " s (" +
                           dof_text(ws.dof, ws.value) + ", limit " + sig(ws.limit, 4) + ")"});
  }
  return notes;
}

}  // namespace sptune
