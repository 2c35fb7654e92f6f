#pragma once
// The `design` section of a scenario (docs/design.md): which controller, which
// of its gains are searched (bounds, log scale, shared or per axis/leg) and
// which are fixed, the cases, the objectives and constraints, the GA
// settings, how the chosen point is picked and refined.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lib/config/field_doc.hpp"
#include "lib/config/json_loader.hpp"

namespace sptune {

// One searched gain: a scalar parameter, or a six-vector searched either as
// one shared value or as six values (per_axis).
struct GainRange {
  double lower = 0.0;
  double upper = 0.0;
  bool log = false;
  bool per_axis = false;
  bool symmetric = false;  // breakpoints: mirror the lower half of the universe
  bool integer = false;    // gains: whole numbers only (a network's size)

  template <class V>
  void visit_fields(V& v) {
    v.field("lower", lower, {.description = "lower bound"});
    v.field("upper", upper, {.description = "upper bound"});
    v.field("log", log, {.description = "search ln(gain): for gains spanning decades", .required = false});
    v.field("per_axis", per_axis,
            {.description = "six independent genes (one per axis or leg) instead of one shared", .required = false});
    v.field("symmetric", symmetric,
            {.description = "fuzzy breakpoints: search the upper half, mirror the lower (keeps an odd system odd)",
             .required = false});
    v.field("integer", integer,
            {.description = "a gain that takes whole numbers only (written as an integer), e.g. network.hidden",
             .required = false});
  }
  void check(const FieldChecker& c) const;
};

// An objective from the catalogue, reduced over DOFs by the max and
// aggregated over the simulations of a candidate (the cases, or the cases
// under each design sample): worst case by default (objective_aggregate.hpp).
struct ObjectiveSpec {
  std::string metric;  // see objective_catalogue.hpp
  std::string aggregate = "worst";
  std::vector<std::string> dofs = {"x", "y", "z"};
  std::optional<double> p;      // quantile: its probability, in (0, 1)
  std::optional<double> alpha;  // cvar: the worst fraction averaged, in (0, 1]

  template <class V>
  void visit_fields(V& v) {
    v.field("metric", metric, {.description = "objective from the catalogue (docs/design.md)"});
    v.field("aggregate", aggregate,
            {.description = "worst | mean | quantile | cvar over the cases (and design samples)", .required = false});
    v.field("dofs", dofs, {.description = "DOFs or sliding axes the metric is taken over (max)", .required = false});
    v.field("p", p, {.description = "quantile: its probability, e.g. 0.95 (linear interpolation, as verify's P95)",
                     .bounds = {0.0, 1.0, true, true}});
    v.field("alpha", alpha, {.description = "cvar: the mean of the worst fraction alpha of the values",
                             .bounds = {0.0, 1.0, true, false}});
  }
  void check(const FieldChecker& c) const;
};

// g <= 0 constraints: a gain floor (e.g. the Lyapunov bound of the switching
// gain from the uncertainty bounds, (5.15)/(6.56)), a limit on the worst
// simulation's force, chattering or step response, or the largest fraction
// of design samples allowed to fail (docs/design.md).
struct ConstraintSpec {
  std::string type;                    // see constraint_types()
  std::optional<std::string> param;    // min_gain: the gain
  std::optional<std::vector<double>> bound;  // min_gain: one value or six
  std::optional<double> limit;         // max_*: in the metric's unit; max_failure_rate: a fraction
  std::vector<std::string> cases;      // step limits: the cases they apply to (default every design case)

  template <class V>
  void visit_fields(V& v) {
    v.field("type", type,
            {.description = "min_gain | max_peak_force | max_rms_force | max_chattering | max_overshoot | "
                            "max_settling_time | max_rise_time | max_failure_rate"});
    v.field("param", param, {.description = "min_gain: controller parameter"});
    v.field("bound", bound, {.description = "min_gain: lower bound (one value or one per axis)"});
    v.field("limit", limit,
            {.description = "max_*: largest allowed worst-case value (N, N, N/s, %, s, s); max_failure_rate: the "
                            "largest fraction of design samples that may fail, in [0, 1)",
             .bounds = Bounds::non_negative()});
    v.field("cases", cases,
            {.description = "step limits: the design cases with step analysis they apply to (default all)",
             .required = false});
  }
  void check(const FieldChecker& c) const;
  bool step_limit() const { return type == "max_overshoot" || type == "max_settling_time" || type == "max_rise_time"; }
};

const std::vector<std::string>& constraint_types();

// Sampled conditions (docs/design.md): every candidate is simulated on each
// design case under each of `samples` draws from the scenario's
// `uncertainty` section, drawn once before the run; the chosen design is then
// verified on `verify_samples` fresh draws from a disjoint seed stream.
//
// `extra_samples` follow the N draws: each pins some parameters (the lightest
// platform, say, where a delayed loop is least stable) and draws the rest, so
// a corner that N uniform draws would rarely reach is always in the design.
struct DesignUncertaintySpec {
  int samples = 0;
  std::vector<std::map<std::string, double>> extra_samples;
  int verify_samples = 1000;

  template <class V>
  void visit_fields(V& v) {
    v.field("samples", samples,
            {.description = "draws of the scenario's uncertainty section every candidate is simulated on",
             .bounds = Bounds::closed(1, 100000)});
    v.field("extra_samples", extra_samples,
            {.description = "more design samples, each {parameter: value} pinning some uncertain parameters "
                            "within their distributions; the others are drawn",
             .required = false});
    v.field("verify_samples", verify_samples,
            {.description = "fresh draws the chosen design (and the knee) is verified on after the run",
             .bounds = Bounds::closed(1, 10000000), .required = false});
  }
};

struct GaSettings {
  int population = 20;
  int generations = 20;
  double crossover = 0.9;
  std::optional<double> mutation;  // per gene; default 1/n
  double eta_c = 20.0, eta_m = 20.0;
  std::string initialisation = "latin_hypercube";
  bool seed_with_base = true;  // put the base parameters in the initial population

  template <class V>
  void visit_fields(V& v) {
    v.field("population", population, {.bounds = Bounds::closed(4, 100000), .required = false});
    v.field("generations", generations, {.bounds = Bounds::closed(1, 1000000), .required = false});
    v.field("crossover", crossover, {.bounds = Bounds::closed(0, 1), .required = false});
    v.field("mutation", mutation, {.description = "per-gene mutation probability (default 1/n)",
                                   .bounds = Bounds::closed(0, 1)});
    v.field("eta_c", eta_c, {.bounds = Bounds::non_negative(), .required = false});
    v.field("eta_m", eta_m, {.bounds = Bounds::non_negative(), .required = false});
    v.field("initialisation", initialisation, {.description = "uniform | latin_hypercube", .required = false});
    v.field("seed_with_base", seed_with_base,
            {.description = "start with the base parameters as one individual (when inside the bounds)",
             .required = false});
  }
};

struct RefineSpec {
  bool enabled = true;
  std::string algorithm = "bobyqa";  // bobyqa | cobyla
  int max_evaluations = 40;

  template <class V>
  void visit_fields(V& v) {
    v.field("enabled", enabled, {.required = false});
    v.field("algorithm", algorithm, {.description = "bobyqa | cobyla (NLopt)", .required = false});
    v.field("max_evaluations", max_evaluations, {.bounds = Bounds::closed(1, 100000), .required = false});
  }
};

struct DesignSpec {
  std::string controller;                  // controller type
  nlohmann::json params = nlohmann::json::object();  // base (fixed) parameters
  std::map<std::string, GainRange> search;  // searched parameters
  std::vector<std::string> cases;           // scenario case names (empty = all)
  std::optional<DesignUncertaintySpec> uncertainty;  // sampled conditions; absent: the cases as given
  std::vector<ObjectiveSpec> objectives;
  std::vector<ConstraintSpec> constraints;
  GaSettings ga;
  std::optional<std::vector<double>> prefer;  // weights of the objectives for the chosen point
  RefineSpec refine;
  std::optional<std::vector<double>> reference_point;  // hypervolume; default from the base design

  template <class V>
  void visit_fields(V& v) {
    v.field("controller", controller, {.description = "controller type"});
    v.field("params", params, {.description = "fixed parameters (and defaults of the searched ones)", .required = false});
    v.field("search", search, {.description = "searched parameters: name -> range"});
    v.field("cases", cases, {.description = "cases of the scenario to design over (default all)", .required = false});
    v.field("uncertainty", uncertainty,
            {.description = "design over samples of the scenario's uncertainty section (docs/design.md)"});
    v.field("objectives", objectives);
    v.field("constraints", constraints, {.required = false});
    v.field("ga", ga, {.required = false});
    v.field("prefer", prefer, {.description = "objective weights for the chosen point (default: the knee)"});
    v.field("refine", refine, {.required = false});
    v.field("reference_point", reference_point,
            {.description = "hypervolume reference point (default: twice the base design's objectives)"});
  }
  void check(const FieldChecker& c) const;
  // Fuzzy system files in `params` are read now, relative to the scenario.
  void resolve(const FieldChecker& c);
};

}  // namespace sptune
