#pragma once
// Checks every trajectory test uses: the analytic rate and acceleration
// against central differences, and continuity across a joint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "lib/sim/trajectory.hpp"

namespace sptune::testing {

// rate ≈ (pose(t+h) − pose(t−h))/2h and acc ≈ (rate(t+h) − rate(t−h))/2h,
// to `rel` relative to max(1, |value|). t must be farther than h from any
// joint where the third derivative jumps.
inline void expect_derivatives_match(const Trajectory& tr, double t, double h = 1e-5, double rel = 1e-6) {
  const Reference r = tr.at(t), p = tr.at(t + h), m = tr.at(t - h);
  for (int i = 0; i < 6; ++i) {
    const double rate = (p.pose(i) - m.pose(i)) / (2 * h);
    const double acc = (p.rate(i) - m.rate(i)) / (2 * h);
    EXPECT_NEAR(r.rate(i), rate, rel * std::max(1.0, std::abs(r.rate(i)))) << "rate, t = " << t << ", dof " << i;
    EXPECT_NEAR(r.acc(i), acc, rel * std::max(1.0, std::abs(r.acc(i)))) << "acc, t = " << t << ", dof " << i;
  }
}

// Pose, rate and (when `acc` is true) acceleration agree just before and just
// after t: a C² joint (or C¹ with acc = false).
inline void expect_continuous_at(const Trajectory& tr, double t, bool acc = true, double eps = 1e-9,
                                 double tol = 1e-6) {
  const Reference a = tr.at(t - eps), b = tr.at(t + eps);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(a.pose(i), b.pose(i), tol) << "pose jumps at t = " << t << ", dof " << i;
    EXPECT_NEAR(a.rate(i), b.rate(i), tol) << "rate jumps at t = " << t << ", dof " << i;
    if (acc) {
      EXPECT_NEAR(a.acc(i), b.acc(i), tol) << "acc jumps at t = " << t << ", dof " << i;
    }
  }
}

}  // namespace sptune::testing
