#include "optim/verify/distribution.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <numeric>

#include "lib/config/name_choice.hpp"
#include "lib/config/number_text.hpp"

namespace sptune {

namespace {
std::string num(double v) { return sig(v, 6); }
}  // namespace

void DistributionSpec::check(const FieldChecker& c) const {
  check_choice(c, "distribution", distribution, {"uniform", "normal", "choice"});
  auto forbid = [&](bool present, const char* key) {
    if (present) c.fail(key, std::string("not a parameter of a ") + distribution + " distribution");
  };
  if (distribution == "uniform") {
    if (!min || !max) c.fail(min ? "max" : "min", "a uniform distribution needs \"min\" and \"max\"");
    forbid(mean.has_value(), "mean");
    forbid(std.has_value(), "std");
  } else if (distribution == "normal") {
    if (!mean || !std) c.fail(mean ? "std" : "mean", "a normal distribution needs \"mean\" and \"std\"");
    if (min && *mean < *min) c.fail("mean", "the mean " + num(*mean) + " lies below the truncation min " + num(*min));
    if (max && *mean > *max) c.fail("mean", "the mean " + num(*mean) + " lies above the truncation max " + num(*max));
  } else {
    if (!values || values->empty()) c.fail("values", "a choice needs at least one value");
    forbid(min.has_value(), "min");
    forbid(max.has_value(), "max");
    if (weights) {
      if (weights->size() != values->size())
        c.fail("weights", "give one weight per value (" + std::to_string(values->size()) + ")");
      if (std::accumulate(weights->begin(), weights->end(), 0.0) <= 0.0) c.fail("weights", "the weights sum to 0");
    }
  }
  if (distribution != "choice") {
    forbid(values.has_value(), "values");
    forbid(weights.has_value(), "weights");
  }
  if (min && max && *min > *max) c.fail("min", "min " + num(*min) + " exceeds max " + num(*max));
}

void DistributionSpec::fit_into(const FieldChecker& c, double lower, double upper, bool integer) {
  if (distribution == "normal") {
    if (!min && std::isfinite(lower)) min = lower;
    if (!max && std::isfinite(upper)) max = upper;
    if (min && max && *min > *max) c.fail("min", "the truncation is empty");
  }
  const std::string range = "[" + num(lower) + ", " + num(upper) + "]";
  if (distribution == "choice") {
    for (std::size_t i = 0; i < values->size(); ++i) {
      const double v = (*values)[i];
      if (!std::isfinite(v) || v < lower || v > upper)
        c.fail("values", "value " + num(v) + " lies outside the parameter's range " + range);
      if (integer && v != std::round(v)) c.fail("values", "value " + num(v) + " is not a whole number");
    }
    return;
  }
  if (integer) c.fail("distribution", "this parameter takes whole numbers: use a choice");
  if (min && *min < lower) c.fail("min", "min " + num(*min) + " lies below the parameter's range " + range);
  if (max && *max > upper) c.fail("max", "max " + num(*max) + " lies above the parameter's range " + range);
}

double DistributionSpec::lowest() const {
  if (distribution == "choice") return *std::min_element(values->begin(), values->end());
  return min.value_or(-HUGE_VAL);
}

double DistributionSpec::highest() const {
  if (distribution == "choice") return *std::max_element(values->begin(), values->end());
  return max.value_or(HUGE_VAL);
}

double DistributionSpec::draw(RandomStream& random) const {
  const double u = random.uniform();  // one number per draw, whatever the kind
  if (distribution == "uniform") return *min + u * (*max - *min);
  if (distribution == "normal") {
    if (*std == 0.0) return *mean;
    const boost::math::normal_distribution<double> n(*mean, *std);
    const double lo = min ? boost::math::cdf(n, *min) : 0.0;
    const double hi = max ? boost::math::cdf(n, *max) : 1.0;
    const double p = std::clamp(lo + u * (hi - lo), 1e-300, 1.0 - 1e-16);
    double x = boost::math::quantile(n, p);
    if (min) x = std::max(x, *min);
    if (max) x = std::min(x, *max);
    return x;
  }
  const std::size_t n = values->size();
  if (!weights) return (*values)[std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)))];
  const double total = std::accumulate(weights->begin(), weights->end(), 0.0);
  double acc = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    acc += (*weights)[i];
    if (u * total < acc) return (*values)[i];
  }
  return values->back();
}

}  // namespace sptune
