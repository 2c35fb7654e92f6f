#include "optim/objective_aggregate.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "optim/verify/sample_statistics.hpp"

namespace sptune {
namespace {

void nan_to_inf(std::vector<double>& values) {
  for (double& v : values)
    if (std::isnan(v)) v = std::numeric_limits<double>::infinity();
}

}  // namespace

double conditional_value_at_risk(std::vector<double> values, double alpha) {
  if (values.empty()) return NAN;
  nan_to_inf(values);
  std::sort(values.begin(), values.end(), std::greater<>());
  const auto k = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::ceil(alpha * static_cast<double>(values.size()) - 1e-12)), 1, values.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < k; ++i) sum += values[i];
  return sum / static_cast<double>(k);
}

double aggregate_values(const ObjectiveSpec& o, std::vector<double> values) {
  if (o.aggregate == "mean") {
    double into = 0.0;
    for (double v : values) into += v / static_cast<double>(values.size());
    return into;
  }
  if (o.aggregate == "quantile") {
    if (values.empty()) return NAN;
    nan_to_inf(values);
    std::sort(values.begin(), values.end());
    return quantile_of_sorted(values, *o.p);
  }
  if (o.aggregate == "cvar") return conditional_value_at_risk(std::move(values), *o.alpha);
  double into = 0.0;
  for (double v : values) into = std::max(into, v);
  return into;
}

std::vector<double> aggregate_rows(const std::vector<ObjectiveSpec>& objectives,
                                   const std::vector<std::vector<double>>& rows) {
  std::vector<double> out;
  for (std::size_t i = 0; i < objectives.size(); ++i) {
    std::vector<double> column;
    column.reserve(rows.size());
    for (const auto& row : rows) column.push_back(row[i]);
    out.push_back(aggregate_values(objectives[i], std::move(column)));
  }
  return out;
}

}  // namespace sptune
