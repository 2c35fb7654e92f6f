#pragma once
// A reference trajectory: pose, Euler-rate velocity and acceleration at any
// time, analytic (C2 or better). Immutable after construction and shared by
// all worker threads (at() is const and touches no state).
#include "lib/model/reference.hpp"

namespace sptune {

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual Reference at(double t) const = 0;
};

}  // namespace sptune
