#pragma once
// Training settings for a network that trains in a fraction of a second: for
// tests of the training's determinism and file handling, not of its accuracy.
#include "lib/nn/fk_training.hpp"

namespace sptune::test {

inline FkTrainingOptions tiny_fk_training() {
  FkTrainingOptions o;
  o.hidden = {8};
  o.samples = 300;
  o.test_samples = 100;
  o.max_evaluations = 80;
  return o;
}

}  // namespace sptune::test
