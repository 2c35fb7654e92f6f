#pragma once
// Crowding distance (Deb et al. 2002): per objective, the normalised gap
// between a point's two neighbours in its front, summed; the extremes of every
// objective get +inf so the front's span is kept. An objective with zero range
// adds nothing. Ties in an objective are ordered by position in `front`, so the
// result is a function of the front's sequence alone.
#include <cstddef>
#include <span>
#include <vector>

namespace sptune::ga {

// objectives: population rows of m values; front: member indices; writes
// crowding[front[i]] for each member (other entries untouched).
void crowding_distance(std::span<const double> objectives, std::size_t m, std::span<const std::size_t> front,
                       std::span<double> crowding);

}  // namespace sptune::ga
