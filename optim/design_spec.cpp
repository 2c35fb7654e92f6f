#include "optim/design_spec.hpp"

#include <algorithm>
#include <cmath>

#include "lib/config/name_choice.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/fuzzy/fuzzy_system_spec.hpp"
#include "optim/objective_catalogue.hpp"

namespace sptune {

void GainRange::check(const FieldChecker& c) const {
  if (!std::isfinite(lower) || !std::isfinite(upper)) c.fail("lower", "bounds must be finite");
  if (!(lower < upper))
    c.fail("lower", "empty or inverted range: lower " + nlohmann::json(lower).dump() + " must be below upper " +
                        nlohmann::json(upper).dump());
  if (log && !(lower > 0.0)) c.fail("lower", "a log-scaled gain needs lower > 0");
}

void ObjectiveSpec::check(const FieldChecker& c) const {
  check_choice(c, "metric", metric, objective_metric_names());
  check_choice(c, "aggregate", aggregate, {"worst", "mean", "quantile", "cvar"});
  if (aggregate == "quantile" && !p) c.fail("p", "a quantile needs \"p\", its probability in (0, 1)");
  if (aggregate == "cvar" && !alpha) c.fail("alpha", "a cvar needs \"alpha\", the worst fraction in (0, 1]");
  if (p && aggregate != "quantile") c.fail("p", "\"p\" belongs to the quantile aggregate");
  if (alpha && aggregate != "cvar") c.fail("alpha", "\"alpha\" belongs to the cvar aggregate");
  if (dofs.empty()) c.fail("dofs", "give at least one DOF");
  for (std::size_t i = 0; i < dofs.size(); ++i)
    check_choice(FieldChecker(c.path().key("dofs")), std::to_string(i), dofs[i],
                 {"x", "y", "z", "alpha", "beta", "gamma"});
}

const std::vector<std::string>& constraint_types() {
  static const std::vector<std::string> types = {"min_gain",      "max_peak_force",    "max_rms_force",
                                                 "max_chattering", "max_overshoot",     "max_settling_time",
                                                 "max_rise_time",  "max_failure_rate"};
  return types;
}

void ConstraintSpec::check(const FieldChecker& c) const {
  check_choice(c, "type", type, constraint_types());
  if (type == "min_gain") {
    if (!param) c.fail("param", "min_gain needs \"param\"");
    if (!bound || (bound->size() != 1 && bound->size() != 6))
      c.fail("bound", "min_gain needs \"bound\": one number or six");
    for (double b : *bound)
      if (!(b > 0.0) || !std::isfinite(b)) c.fail("bound", "bounds must be finite and > 0");
  } else if (!limit) {
    c.fail("limit", type + " needs \"limit\"");
  } else if (type == "max_failure_rate") {
    if (!(*limit < 1.0)) c.fail("limit", "a failure rate limit lies in [0, 1)");
  } else if (!(*limit > 0.0)) {
    c.fail("limit", type + ": the limit must be > 0");
  }
  if (!cases.empty() && !step_limit()) c.fail("cases", "\"cases\" belongs to the step limits");
}

void DesignSpec::resolve(const FieldChecker& c) { inline_fuzzy_files(params, c.path().key("params")); }

void DesignSpec::check(const FieldChecker& c) const {
  check_choice(c, "controller", controller, controller_types());
  if (search.empty()) c.fail("search", "search at least one parameter");
  if (objectives.empty()) c.fail("objectives", "give at least one objective");
  if (ga.population % 2 != 0) c.fail("ga", "population must be even (parents are paired)");
  check_choice(FieldChecker(c.path().key("ga")), "initialisation", ga.initialisation, {"uniform", "latin_hypercube"});
  check_choice(FieldChecker(c.path().key("refine")), "algorithm", refine.algorithm, {"bobyqa", "cobyla"});
  if (prefer && prefer->size() != objectives.size())
    c.fail("prefer", "give one weight per objective (" + std::to_string(objectives.size()) + ")");
  if (reference_point && reference_point->size() != objectives.size())
    c.fail("reference_point", "give one value per objective (" + std::to_string(objectives.size()) + ")");
  for (std::size_t i = 0; i < constraints.size(); ++i)
    if (constraints[i].type == "max_failure_rate" && !uncertainty)
      FieldChecker(c.path().key("constraints")).fail(std::to_string(i),
                                                     "max_failure_rate counts failed design samples: add "
                                                     "design.uncertainty {\"samples\": N}");
  if (prefer) {
    for (double w : *prefer)
      if (!(w >= 0.0) || !std::isfinite(w)) c.fail("prefer", "weights must be finite and >= 0");
    if (std::none_of(prefer->begin(), prefer->end(), [](double w) { return w > 0.0; }))
      c.fail("prefer", "give at least one weight > 0 (all zero leaves nothing to prefer)");
  }
}

}  // namespace sptune
