#pragma once
// Picking one design from a Pareto front. Objectives are normalised over the
// front to [0, 1] (ideal = 0, nadir = 1); the default is the knee, taken as
// the point closest (Euclidean) to the ideal point; with preference weights
// it is the point of smallest weighted sum of normalised objectives.
#include <optional>
#include <vector>

namespace sptune {

struct FrontScale {
  std::vector<double> ideal, nadir;  // per objective, over the front
  double normalised(std::size_t i, double f) const;
};

FrontScale front_scale(const std::vector<std::vector<double>>& front);

// Index into `front` (non-empty).
std::size_t choose_point(const std::vector<std::vector<double>>& front, const std::optional<std::vector<double>>& weights);

}  // namespace sptune
