#pragma once
// Hypervolume indicator: the measure of the region dominated by a point set
// and bounded by a reference point (all objectives minimised). Exact methods:
//   m = 1, 2   sort and sweep                          O(n log n)
//   m = 3      dimension sweep with a balanced tree    O(n log n)  (Beume et al. 2009)
//   m >= 4     exclusive-contribution recursion (WFG, While et al. 2012): points
//              sorted by the last objective, each one's exclusive volume is
//              (r_m - p_m) x [its (m-1)-D box - HV(limit set)], recursing down to
//              the 3-D sweep: O(n^(m-2) log n) worst case — fine for fronts of
//              a few hundred points in 4-5 objectives, slow beyond that.
// A point contributes only if it is finite and strictly better than the
// reference in every objective; the others are dropped first.
#include <cstddef>
#include <span>
#include <vector>

namespace sptune::ga {

// points: rows of m = reference.size() values. Throws std::invalid_argument if
// points.size() is not a multiple of m or the reference is empty/non-finite.
double hypervolume(std::span<const double> points, std::span<const double> reference);

// The methods themselves, for tests and for callers that know m. They expect
// filtered input (every point strictly inside the reference box).
double hypervolume_2d(std::vector<double> points, std::span<const double> reference);
double hypervolume_3d(std::vector<double> points, std::span<const double> reference);
double hypervolume_wfg(std::vector<double> points, std::span<const double> reference);

// Rows that are finite and strictly dominate the reference.
std::vector<double> points_inside(std::span<const double> points, std::span<const double> reference);

}  // namespace sptune::ga
