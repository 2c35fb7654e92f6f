#include "lib/sim/custom_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "lib/config/json_loader.hpp"

namespace sptune {

void CustomParams::check(const FieldChecker& c) const {
  if (times.size() < 2) c.fail("times", "need at least 2 points, got " + std::to_string(times.size()));
  if (poses.size() != times.size())
    c.fail("poses", "need one pose per time: " + std::to_string(times.size()) + " times but " +
                        std::to_string(poses.size()) + " poses");
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times[i])) c.fail("times", "times[" + std::to_string(i) + "] is not a finite number");
    if (i > 0 && !(times[i] > times[i - 1])) {
      std::ostringstream s;
      s.precision(15);
      s << "times must be strictly increasing: times[" << i << "] = " << times[i] << " is not after times["
        << i - 1 << "] = " << times[i - 1];
      c.fail("times", s.str());
    }
  }
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (!poses[i].allFinite()) c.fail("poses", "poses[" + std::to_string(i) + "] has a non-finite number");
}

void CustomParams::validate() const { check(FieldChecker(JsonPath{})); }

// Second derivatives M_i of the clamped spline from the tridiagonal system
//   h_{i-1} M_{i-1} + 2(h_{i-1} + h_i) M_i + h_i M_{i+1} = 6(d_i − d_{i-1}),
// d_i = (y_{i+1} − y_i)/h_i, with ends 2h_0 M_0 + h_0 M_1 = 6 d_0 and
// h_{n-1} M_{n-1} + 2h_{n-1} M_n = −6 d_{n-1} (zero end slopes). Strictly
// diagonally dominant, so the Thomas algorithm needs no pivoting.
CustomTrajectory::CustomTrajectory(const CustomParams& params)
    : times_(params.times), poses_(params.poses), linear_(params.linear) {
  params.validate();
  const std::size_t n = times_.size() - 1;
  if (linear_) {
    second_derivatives_.assign(n + 1, Vec6::Zero());
    return;
  }
  std::vector<double> diag(n + 1), upper(n + 1, 0.0);
  std::vector<Vec6> rhs(n + 1);
  auto h = [&](std::size_t i) { return times_[i + 1] - times_[i]; };
  auto slope = [&](std::size_t i) -> Vec6 { return (poses_[i + 1] - poses_[i]) / h(i); };
  diag[0] = 2.0 * h(0);
  upper[0] = h(0);
  rhs[0] = 6.0 * slope(0);
  for (std::size_t i = 1; i < n; ++i) {
    diag[i] = 2.0 * (h(i - 1) + h(i));
    upper[i] = h(i);
    rhs[i] = 6.0 * (slope(i) - slope(i - 1));
  }
  diag[n] = 2.0 * h(n - 1);
  rhs[n] = -6.0 * slope(n - 1);
  // Forward elimination; the sub-diagonal of row i is h_{i-1}.
  for (std::size_t i = 1; i <= n; ++i) {
    const double m = h(i - 1) / diag[i - 1];
    diag[i] -= m * upper[i - 1];
    rhs[i] -= m * rhs[i - 1];
  }
  second_derivatives_.assign(n + 1, Vec6::Zero());
  second_derivatives_[n] = rhs[n] / diag[n];
  for (std::size_t i = n; i-- > 0;) second_derivatives_[i] = (rhs[i] - upper[i] * second_derivatives_[i + 1]) / diag[i];
}

Reference CustomTrajectory::at(double t) const {
  Reference ref;
  if (t <= times_.front()) {
    ref.pose = poses_.front();
    return ref;
  }
  if (t >= times_.back()) {
    ref.pose = poses_.back();
    return ref;
  }
  // Interval i with times_[i] <= t < times_[i+1].
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - times_.begin()) - 1;
  const double h = times_[i + 1] - times_[i];
  const double b = (t - times_[i]) / h;
  const double a = 1.0 - b;
  if (linear_) {
    ref.pose = a * poses_[i] + b * poses_[i + 1];
    ref.rate = (poses_[i + 1] - poses_[i]) / h;
    return ref;
  }
  const Vec6& m0 = second_derivatives_[i];
  const Vec6& m1 = second_derivatives_[i + 1];
  ref.pose = a * poses_[i] + b * poses_[i + 1] + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * (h * h / 6.0);
  ref.rate = (poses_[i + 1] - poses_[i]) / h + (h / 6.0) * ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1);
  ref.acc = a * m0 + b * m1;
  return ref;
}

}  // namespace sptune
