#include "optim/verify/uncertainty_spec.hpp"

#include <algorithm>

#include "lib/config/name_choice.hpp"
#include "optim/objective_catalogue.hpp"
#include "optim/verify/uncertain_parameter.hpp"

namespace sptune {

void LimitSpec::check(const FieldChecker& c) const { objective().check(c); }

void UncertaintySpec::check(const FieldChecker& c) const {
  if (metrics && metrics->empty()) c.fail("metrics", "give at least one metric");
}

void UncertaintySpec::resolve(const FieldChecker& c) {
  std::vector<std::string> names;
  for (const auto& p : uncertain_parameters()) names.push_back(p.name);
  const FieldChecker at(c.path().key("parameters"));
  for (auto& [name, dist] : parameters) {
    const UncertainParameter* p = find_uncertain_parameter(name);
    if (!p) at.fail(name, unknown_name_message("uncertain parameter", name, names));
    dist.fit_into(FieldChecker(at.path().key(name)), p->lower, p->upper, p->integer);
  }
}

std::vector<ObjectiveSpec> default_verify_metrics() {
  const std::vector<std::string> position = {"x", "y", "z"}, orientation = {"alpha", "beta", "gamma"};
  return {{"rms_error", "worst", position},   {"max_error", "worst", position}, {"rms_error", "worst", orientation},
          {"max_error", "worst", orientation}, {"chattering", "worst", position}, {"peak_force", "worst", position}};
}

std::vector<std::string> UncertaintySpec::parameter_names() const {
  std::vector<std::string> names;
  for (const auto& p : uncertain_parameters())
    if (parameters.count(p.name)) names.push_back(p.name);
  return names;
}

std::vector<double> UncertaintySpec::draw(std::uint64_t sample_seed) const {
  RandomStream random(sample_seed);
  std::vector<double> v;
  for (const std::string& n : parameter_names()) v.push_back(parameters.at(n).draw(random));
  return v;
}

std::vector<ObjectiveSpec> UncertaintySpec::evaluated_metrics() const {
  std::vector<ObjectiveSpec> out = metrics.value_or(default_verify_metrics());
  for (const LimitSpec& l : limits) {
    const ObjectiveSpec o = l.objective();
    const bool seen = std::any_of(out.begin(), out.end(),
                                  [&](const ObjectiveSpec& m) { return objective_label(m) == objective_label(o); });
    if (!seen) out.push_back(o);
  }
  return out;
}

}  // namespace sptune
