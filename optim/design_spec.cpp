#include "optim/design_spec.hpp"

#include <cmath>

#include "lib/config/name_choice.hpp"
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
  check_choice(c, "aggregate", aggregate, {"worst", "mean"});
  if (dofs.empty()) c.fail("dofs", "give at least one DOF");
  for (std::size_t i = 0; i < dofs.size(); ++i)
    check_choice(FieldChecker(c.path().key("dofs")), std::to_string(i), dofs[i],
                 {"x", "y", "z", "alpha", "beta", "gamma"});
}

void ConstraintSpec::check(const FieldChecker& c) const {
  check_choice(c, "type", type, {"min_gain", "max_peak_force"});
  if (type == "min_gain") {
    if (!param) c.fail("param", "min_gain needs \"param\"");
    if (!bound || (bound->size() != 1 && bound->size() != 6))
      c.fail("bound", "min_gain needs \"bound\": one number or six");
    for (double b : *bound)
      if (!(b > 0.0) || !std::isfinite(b)) c.fail("bound", "bounds must be finite and > 0");
  } else if (!limit) {
    c.fail("limit", "max_peak_force needs \"limit\"");
  }
}

void DesignSpec::resolve(const FieldChecker& c) { inline_fuzzy_files(params, c.path().key("params")); }

void DesignSpec::check(const FieldChecker& c) const {
  if (search.empty()) c.fail("search", "search at least one parameter");
  if (objectives.empty()) c.fail("objectives", "give at least one objective");
  if (ga.population % 2 != 0) c.fail("ga", "population must be even (parents are paired)");
  check_choice(FieldChecker(c.path().key("ga")), "initialisation", ga.initialisation, {"uniform", "latin_hypercube"});
  check_choice(FieldChecker(c.path().key("refine")), "algorithm", refine.algorithm, {"bobyqa", "cobyla"});
  if (prefer && prefer->size() != objectives.size())
    c.fail("prefer", "give one weight per objective (" + std::to_string(objectives.size()) + ")");
  if (reference_point && reference_point->size() != objectives.size())
    c.fail("reference_point", "give one value per objective (" + std::to_string(objectives.size()) + ")");
  if (prefer)
    for (double w : *prefer)
      if (!(w >= 0.0) || !std::isfinite(w)) c.fail("prefer", "weights must be finite and >= 0");
}

}  // namespace sptune
