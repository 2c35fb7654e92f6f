#pragma once
// A recorded trajectory as CSV text: one row per sample, seven numbers
//   t, x, y, z, alpha, beta, gamma      (s, m, rad; absolute poses)
// with an optional header row naming those columns (t or time first), and
// blank lines and lines starting with # ignored. Times strictly increasing.
#include <string>
#include <string_view>

#include "lib/sim/custom_trajectory.hpp"

namespace sptune {

// Throws InputError naming `origin` and the line for a row that is not seven
// finite numbers, a header that names other columns, fewer than two rows or
// times that do not increase.
CustomParams read_pose_table(std::string_view text, const std::string& origin);

}  // namespace sptune
