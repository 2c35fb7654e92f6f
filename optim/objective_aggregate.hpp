#pragma once
// How an objective folds the values of a candidate's simulations (its cases,
// or its cases under each design sample) into one number, smaller is better:
//   worst     the largest value (0 when every value is below 0 or NaN)
//   mean      the average, summed in the order given
//   quantile  the p-quantile, linear interpolation between order statistics
//             (the definition of verify's P95)
//   cvar      the mean of the ceil(alpha n) largest values (conditional
//             value at risk: alpha = 1 is the mean, alpha -> 0 the worst)
// A NaN counts as +inf in the quantile and the CVaR (a value that could not
// be computed is the worst there is).
#include <vector>

#include "optim/design_spec.hpp"

namespace sptune {

double aggregate_values(const ObjectiveSpec& objective, std::vector<double> values);
// Each objective aggregated over `rows` (one row of values per simulation,
// one column per objective).
std::vector<double> aggregate_rows(const std::vector<ObjectiveSpec>& objectives,
                                   const std::vector<std::vector<double>>& rows);

// The mean of the ceil(alpha n) largest of `values` (alpha in (0, 1]).
double conditional_value_at_risk(std::vector<double> values, double alpha);

}  // namespace sptune
