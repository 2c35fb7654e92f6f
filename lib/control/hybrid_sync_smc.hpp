#pragma once
// Hybrid sliding mode control with the synchronisation sliding surface
// (thesis 5.3, (5.37)-(5.52)): task-space model feed-forward on the
// reference, joint-space sliding-mode feedback on the leg errors e = q_d - q.
//   f(e)_i = e_i - e_{i-1}   (leg 1's neighbour is leg 6, (5.40))
//   X1 = e, X2 = de/dt, X3 = C e + mu integral(f(e))            (5.41)-(5.42)
//   S  = Lambda1 X1 + X2 + Lambda3 X3                              (5.43)
//   f  = J^-T tau_f + A_N (Lambda1 X2 + Lambda3 (C X2 + mu f(X1))) + K sat(S / Psi)
// with tau_f = M_N Xdd_d + Cv_N(X_d, Xd_d) + G_N (5.49) and the nominal leg-space
// inertia A_N = J^-T M_N J^-1, all evaluated at the reference pose X_d.
// The controller reads only leg lengths, their rates and the reference: it
// never needs the platform pose (no forward kinematics), which is the point
// of the thesis' hybrid scheme. With lambda3 = 0 it is the thesis' "simple
// SMC" (s = Lambda1 e + de/dt with model feed-forward).
#include <string>

#include "lib/config/field_checker.hpp"
#include "lib/config/field_doc.hpp"
#include "lib/config/gains6.hpp"
#include "lib/control/controller.hpp"
#include "lib/model/platform_dynamics.hpp"

namespace sptune {

// The switching function f_s of (5.52). Only the boundary layer exists now;
// the fuzzy switching of the thesis is meant to be another value here.
enum class SyncSmcSwitching { sat };

struct HybridSyncSmcParams {
  Gains6 lambda1, lambda3, k;
  double psi = 0.05;
  Gains6 c{1.0};
  double mu = 1.0;
  std::string switching = "sat";

  template <class V>
  void visit_fields(V& v) {
    v.field("lambda1", lambda1,
            {.description = "surface gain on the leg error", .unit = "1/s", .bounds = Bounds::positive()});
    v.field("lambda3", lambda3,
            {.description = "surface gain on the cross-coupling error (0 = simple SMC)", .unit = "1/s",
             .bounds = Bounds::non_negative()});
    v.field("k", k, {.description = "switching gain per leg", .unit = "N", .bounds = Bounds::non_negative()});
    v.field("psi", psi,
            {.description = "boundary layer width of sat(S/psi)", .unit = "m/s", .bounds = Bounds::positive(),
             .required = false});
    v.field("c", c,
            {.description = "coupling factor per leg in C e", .bounds = Bounds::positive(), .required = false});
    v.field("mu", mu,
            {.description = "weight of the integrated neighbour difference", .unit = "1/s",
             .bounds = Bounds::non_negative(), .required = false});
    v.field("switching", switching, {.description = "switching function: sat", .required = false});
  }
  void check(const FieldChecker& checker) const;
};

// f(e)_i = e_i - e_{i-1}, leg 1 (index 0) compared with leg 6 (index 5).
Vec6 neighbour_difference(const Vec6& e);

class HybridSyncSmc final : public Controller {
 public:
  using Params = HybridSyncSmcParams;
  static constexpr std::string_view kType = "hybrid_sync_smc";
  HybridSyncSmc(const Params& p, const Platform& nominal);
  std::string_view type() const override { return kType; }
  bool uses_measured_pose() const override { return false; }  // leg errors only

 private:
  void do_reset(const ControllerInput&) override { sync_integral_.setZero(); }
  ControlStatus do_compute(const ControllerInput& in, ControllerOutput& out) override;
  Vec6 switching_term(const Vec6& s) const;

  Params p_;
  SyncSmcSwitching switching_;
  const Platform& nominal_;
  DynamicsData d_;
  Vec6 sync_integral_ = Vec6::Zero();  // integral of f(e), m*s
};

}  // namespace sptune
