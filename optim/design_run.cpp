#include "optim/design_run.hpp"

#include <cmath>

#include "ga/checkpoint_error.hpp"
#include "ga/openmp_evaluator.hpp"
#include "lib/config/input_error.hpp"
#include "optim/front_choice.hpp"

namespace sptune {
namespace {

ga::Initialisation initialisation_of(const std::string& name) {
  return name == "uniform" ? ga::Initialisation::uniform : ga::Initialisation::latin_hypercube;
}

// Twice the base design's objectives (or the box centre's), so the front of
// any useful design lies inside; empty when that design fails. `source`
// says which, or why there is none.
std::vector<double> default_reference(const DesignProblem& problem, std::string& source) {
  std::string why_not_base;
  std::vector<double> x = problem.layout().from_base(&why_not_base);
  std::string of = "the base design's";
  if (x.empty()) {
    for (const auto& g : problem.genes())
      x.push_back(g.kind == ga::GeneKind::log ? std::sqrt(g.lower * g.upper) : 0.5 * (g.lower + g.upper));
    of = "the search box centre's (the base design is not in the search space: " + why_not_base + ")";
  }
  ClosedLoopSimulator sim;
  const CandidateResult r = problem.evaluate_candidate(x, sim);
  std::vector<double> ref;
  for (double f : r.objectives) {
    if (!std::isfinite(f) || r.violation() > 0.0) {
      source = "none: " + of.substr(0, of.find(" (")) + " objectives are " +
               (r.violation() > 0.0 ? "infeasible" : "not finite") +
               ", so no hypervolume is recorded; give design.reference_point";
      return {};
    }
    ref.push_back(2.0 * f + 1e-12);
  }
  source = "twice " + of + " objectives";
  return ref;
}

}  // namespace

DesignResult run_design(const DesignProblem& problem, const DesignRunOptions& o) {
  const DesignSpec& spec = problem.spec();
  ga::Nsga2Options opt;
  opt.population = static_cast<std::size_t>(spec.ga.population);
  opt.termination.max_generations = static_cast<std::size_t>(spec.ga.generations);
  opt.crossover_probability = spec.ga.crossover;
  opt.mutation_probability = spec.ga.mutation;
  opt.eta_c = spec.ga.eta_c;
  opt.eta_m = spec.ga.eta_m;
  opt.seed = o.seed;
  opt.initialisation = initialisation_of(spec.ga.initialisation);
  if (spec.ga.seed_with_base) {
    const auto base = problem.layout().from_base();
    if (!base.empty()) opt.seed_individuals.push_back(base);
  }
  DesignResult out;
  if (spec.reference_point) {
    out.reference_point = *spec.reference_point;
    out.reference_source = "design.reference_point";
  } else {
    out.reference_point = default_reference(problem, out.reference_source);
  }
  opt.reference_point = out.reference_point;
  opt.checkpoint_path = o.checkpoint_path;
  opt.resume_from = o.resume_from;
  opt.stop_flag = o.stop_flag;
  opt.on_generation = o.on_generation;
  ga::OpenMpEvaluator openmp(o.threads);
  try {
    out.ga = ga::run_nsga2(problem, o.evaluator ? *o.evaluator : openmp, opt);
  } catch (const ga::CheckpointError& e) {  // the --resume file, or a checkpoint the disk refused: exit 2
    throw InputError(e.file(), e.reason());
  }

  out.front = out.ga.population.front();
  out.weights = spec.prefer ? *spec.prefer : std::vector<double>(spec.objectives.size(), 1.0);
  if (out.front.empty()) return out;
  std::vector<std::vector<double>> fronts;
  for (std::size_t i : out.front) {
    const auto f = out.ga.population.f(i);
    fronts.emplace_back(f.begin(), f.end());
  }
  out.scale = front_scale(fronts);
  out.chosen = out.front[choose_point(fronts, spec.prefer)];
  const auto x = out.ga.population.x(out.chosen);
  out.final_x.assign(x.begin(), x.end());
  ClosedLoopSimulator sim;
  out.chosen_result = problem.evaluate_candidate(out.final_x, sim);
  out.final_result = out.chosen_result;
  // A run stopped by the user ends with the GA's point: refining it would
  // keep the user waiting after asking to stop.
  if (spec.refine.enabled && out.ga.summary.reason != ga::TerminationReason::stopped_by_user) {
    out.refined = refine_design(problem,
                                {.start = out.final_x,
                                 .start_result = out.chosen_result,
                                 .scale = out.scale,
                                 .weights = out.weights},
                                sim);
    if (out.refined->improved) {
      out.final_x = out.refined->x;
      out.final_result = out.refined->result;
    }
  }
  return out;
}

}  // namespace sptune
