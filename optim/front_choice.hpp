#pragma once
// Picking one design from a Pareto front. Objectives are normalised over the
// front to [0, 1] (ideal = 0, nadir = 1) -- in log10 for an objective whose
// front spans more than two decades, so that a front drawn on log axes has
// its knee where the eye finds it; the default is the knee, taken as the
// point closest (Euclidean) to the ideal point; with preference weights it
// is the point of smallest weighted sum of normalised objectives.
#include <optional>
#include <vector>

namespace sptune {

// The span (nadir/ideal) beyond which an objective is normalised in log10.
inline constexpr double kLogScaleSpan = 100.0;

struct FrontScale {
  std::vector<double> ideal, nadir;  // per objective, over the front
  std::vector<bool> log;             // normalised in log10 (empty: none)
  double normalised(std::size_t i, double f) const;
};

// Throws std::invalid_argument for an empty front.
FrontScale front_scale(const std::vector<std::vector<double>>& front);

// Index into `front` (non-empty).
std::size_t choose_point(const std::vector<std::vector<double>>& front, const std::optional<std::vector<double>>& weights);

}  // namespace sptune
