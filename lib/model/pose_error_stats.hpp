#pragma once
// Running statistics of pose errors (estimate - truth), split into position
// (x, y, z) and angles: max |component| and the sums for RMS and MSE. One
// definition for the FK network's held-out errors, the loop's sensing
// metrics and the FK study.
#include <algorithm>
#include <cmath>

#include "lib/model/types.hpp"

namespace sptune {

struct PoseErrorStats {
  long count = 0;
  double max_position = 0.0;  // m, max over samples and x, y, z
  double max_angle = 0.0;     // rad
  double sum_sq_position = 0.0, sum_sq_angle = 0.0;

  void add(const Vec6& error) {
    ++count;
    max_position = std::max(max_position, error.head<3>().cwiseAbs().maxCoeff());
    max_angle = std::max(max_angle, error.tail<3>().cwiseAbs().maxCoeff());
    sum_sq_position += error.head<3>().squaredNorm();
    sum_sq_angle += error.tail<3>().squaredNorm();
  }
  double rms_position() const { return count ? std::sqrt(sum_sq_position / (3.0 * count)) : 0.0; }
  double rms_angle() const { return count ? std::sqrt(sum_sq_angle / (3.0 * count)) : 0.0; }
  // Mean over samples and all six coordinates of the squared error (m², rad² mixed).
  double mse() const { return count ? (sum_sq_position + sum_sq_angle) / (6.0 * count) : 0.0; }
};

}  // namespace sptune
