#pragma once
// A gain with one value per axis or leg. In JSON it is either one number
// (shared by all six) or an array of six, so "kp": 4e4 and
// "kp": [4e4, 4e4, 4e4, 4e4, 4e4, 4e4] mean the same. Saved as an array.
#include <initializer_list>

#include "lib/config/fixed_size_types.hpp"

namespace sptune {

struct Gains6 {
  Vec6 value = Vec6::Zero();

  Gains6() = default;
  explicit Gains6(double shared) : value(Vec6::Constant(shared)) {}
  explicit Gains6(const Vec6& v) : value(v) {}
  static Gains6 of(std::initializer_list<double> six) {
    Gains6 g;
    int i = 0;
    for (double x : six) g.value(i++) = x;
    return g;
  }
  double operator()(int i) const { return value(i); }
  auto asDiagonal() const { return value.asDiagonal(); }
};

}  // namespace sptune
