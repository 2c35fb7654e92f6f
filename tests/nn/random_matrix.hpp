#pragma once
// A matrix of uniform values in [-1, 1] from `seed` (column by column): the
// data of the network tests.
#include <Eigen/Core>
#include <cstdint>

#include "lib/model/random_stream.hpp"

namespace sptune::test {

inline Eigen::MatrixXd random_matrix(int rows, int cols, std::uint64_t seed) {
  RandomStream rng(seed);
  Eigen::MatrixXd m(rows, cols);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r) m(r, c) = 2.0 * rng.uniform() - 1.0;
  return m;
}

}  // namespace sptune::test
