#pragma once
// Backlash on each leg's force command (thesis 5.3.3), the play operator of
// Simulink's Backlash block: the output follows the input only once the
// input has crossed the dead band of width w centred on the output; inside
// the band the output holds. w = 0 passes the input through.
#include "lib/model/types.hpp"

namespace sptune {

class Backlash {
 public:
  explicit Backlash(double width = 0.0, const Vec6& initial_output = Vec6::Zero())
      : half_(0.5 * width), out_(initial_output) {}

  void reset(const Vec6& initial_output) { out_ = initial_output; }

  const Vec6& apply(const Vec6& input) {
    for (int i = 0; i < 6; ++i) {
      if (input(i) > out_(i) + half_) {
        out_(i) = input(i) - half_;
      } else if (input(i) < out_(i) - half_) {
        out_(i) = input(i) + half_;
      }
    }
    return out_;
  }
  const Vec6& output() const { return out_; }
  double width() const { return 2.0 * half_; }

 private:
  double half_;
  Vec6 out_;
};

}  // namespace sptune
