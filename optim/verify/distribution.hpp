#pragma once
// One uncertain quantity's distribution: uniform on [min, max], normal
// truncated to [min, max] (drawn by inverting the CDF, so every draw takes one
// uniform number and none is rejected), or a discrete choice among values
// with optional weights. A point is any of them with zero width.
#include <optional>
#include <string>
#include <vector>

#include "lib/config/field_doc.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/model/random_stream.hpp"

namespace sptune {

struct DistributionSpec {
  std::string distribution;       // uniform | normal | choice
  std::optional<double> min, max;  // uniform: required; normal: truncation (default: the parameter's range)
  std::optional<double> mean, std;  // normal
  std::optional<std::vector<double>> values, weights;  // choice

  template <class V>
  void visit_fields(V& v) {
    v.field("distribution", distribution, {.description = "uniform | normal | choice"});
    v.field("min", min, {.description = "uniform: lower end; normal: truncation (default: the parameter's range)"});
    v.field("max", max, {.description = "uniform: upper end; normal: truncation (default: the parameter's range)"});
    v.field("mean", mean, {.description = "normal: mean"});
    v.field("std", std, {.description = "normal: standard deviation (before truncation)", .bounds = Bounds::non_negative()});
    v.field("values", values, {.description = "choice: the values"});
    v.field("weights", weights, {.description = "choice: relative probabilities (default equal)", .bounds = Bounds::non_negative()});
  }
  void check(const FieldChecker& c) const;
  // Fails at `c` unless every value it can draw lies in [lower, upper], and
  // sets a normal's missing truncation to that range.
  void fit_into(const FieldChecker& c, double lower, double upper, bool integer);
  double lowest() const;   // the support's ends
  double highest() const;
  double draw(RandomStream& random) const;
  bool operator==(const DistributionSpec&) const = default;
};

}  // namespace sptune
