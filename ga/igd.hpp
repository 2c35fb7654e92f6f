#pragma once
// Inverted generational distance: the mean Euclidean distance from each point
// of a reference front to its nearest point of an approximation. Small means
// the approximation is both close to and spread along the front.
#include <cstddef>
#include <span>

namespace sptune::ga {

// Both sets are rows of m values; the approximation must not be empty.
double inverted_generational_distance(std::span<const double> reference_front, std::span<const double> approximation,
                                      std::size_t m);

}  // namespace sptune::ga
