#include "ga/nsga2.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "ga/checkpoint.hpp"
#include "ga/elitist_survival.hpp"
#include "ga/hypervolume.hpp"
#include "ga/initialisation.hpp"
#include "ga/polynomial_mutation.hpp"
#include "ga/random.hpp"
#include "ga/sbx_crossover.hpp"
#include "ga/tournament_selection.hpp"

namespace sptune::ga {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The state of one run; run_nsga2 drives it generation by generation.
class Run {
 public:
  Run(const Problem& problem, Evaluator& evaluator, const Nsga2Options& options)
      : problem_(problem),
        evaluator_(evaluator),
        options_(options),
        space_(problem.genes()),
        n_(options.population),
        m_(problem.num_objectives()),
        k_(problem.num_constraints()),
        pm_(options.mutation_probability_for(space_.size())),
        rng_(options.seed),
        parents_(space_.size(), m_, k_, n_),
        offspring_(space_.size(), m_, k_, n_),
        merged_(space_.size(), m_, k_, 2 * n_) {
    summary_.mutation_probability = pm_;
  }

  void start() {
    if (!options_.resume_from.empty()) {
      resume(load_checkpoint(options_.resume_from));
      return;
    }
    const auto x = initial_decisions(space_, n_, options_.initialisation, options_.seed_individuals, rng_);
    std::copy(x.begin(), x.end(), parents_.decisions.begin());
    evaluate(parents_, 0);
    rank_population(parents_, sorter_);
    finish_generation();
  }

  // The reason to stop now, if any.
  std::optional<TerminationReason> should_stop() const {
    const Termination& t = options_.termination;
    if (t.max_generations > 0 && generation_ >= t.max_generations) return TerminationReason::max_generations;
    if (t.max_evaluations > 0 && summary_.evaluations + n_ > t.max_evaluations)
      return TerminationReason::max_evaluations;
    if (options_.stop_flag && options_.stop_flag->load()) return TerminationReason::stopped_by_user;
    if (t.max_wall_seconds > 0.0 && wall_seconds() >= t.max_wall_seconds) return TerminationReason::max_wall_time;
    if (t.stagnation_generations > 0 && stagnated(t)) return TerminationReason::hypervolume_stagnation;
    return std::nullopt;
  }

  void step() {
    ++generation_;
    const auto mates = select_parents(parents_, n_, rng_);
    for (std::size_t i = 0; i < n_; i += 2) {
      sbx_crossover(space_, options_.crossover_probability, options_.eta_c, parents_.x(mates[i]),
                    parents_.x(mates[i + 1]), offspring_.x(i), offspring_.x(i + 1), rng_);
      polynomial_mutation(space_, pm_, options_.eta_m, offspring_.x(i), rng_);
      polynomial_mutation(space_, pm_, options_.eta_m, offspring_.x(i + 1), rng_);
    }
    evaluate(offspring_, generation_);
    for (std::size_t i = 0; i < n_; ++i) {
      merged_.copy_row(i, parents_, i);
      merged_.copy_row(n_ + i, offspring_, i);
    }
    elitist_survival(merged_, sorter_, parents_);
    finish_generation();
  }

  Nsga2Result finish(TerminationReason reason) {
    summary_.reason = reason;
    summary_.generations = generation_;
    summary_.wall_seconds = wall_seconds();
    summary_.evaluation_seconds = evaluation_seconds_;
    summary_.engine_seconds = summary_.wall_seconds - summary_.evaluation_seconds;
    return {std::move(parents_), std::move(summary_)};
  }

 private:
  double wall_seconds() const { return previous_wall_ + seconds_since(started_); }

  void evaluate(Population& pop, std::size_t generation) {
    batch_.dimension = space_.size();
    batch_.generation = generation;
    batch_.decisions = pop.decisions;
    batch_.seeds.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) batch_.seeds[i] = evaluation_seed(options_.seed, generation, i);
    results_.resize(n_, m_, k_);
    const auto t0 = Clock::now();
    evaluator_.evaluate(problem_, batch_, results_);
    evaluation_seconds_ += seconds_since(t0);
    pop.objectives = results_.objectives;
    pop.constraints = results_.constraints;
    for (std::size_t i = 0; i < n_; ++i)
      if (!pop.update_violation(i)) ++summary_.non_finite_evaluations;
    summary_.evaluations += n_;
  }

  void finish_generation() {
    GenerationRecord r;
    r.generation = generation_;
    r.evaluations = summary_.evaluations;
    const std::vector<std::size_t> front = parents_.front();
    r.front_size = front.size();
    r.hypervolume = options_.reference_point.empty()
                        ? std::numeric_limits<double>::quiet_NaN()
                        : hypervolume(parents_.front_objectives(), options_.reference_point);
    for (std::size_t i : front) {
      const auto f = parents_.f(i);
      if (r.best_objectives.empty()) r.best_objectives.assign(f.begin(), f.end());
      for (std::size_t k = 0; k < f.size(); ++k) r.best_objectives[k] = std::min(r.best_objectives[k], f[k]);
    }
    r.wall_seconds = wall_seconds();
    r.engine_seconds = r.wall_seconds - evaluation_seconds_;
    summary_.history.push_back(r);
    if (!options_.checkpoint_path.empty()) save_checkpoint(options_.checkpoint_path, checkpoint());
    if (options_.on_generation) options_.on_generation(r);
  }

  bool stagnated(const Termination& t) const {
    const auto& h = summary_.history;
    const std::size_t window = t.stagnation_generations;
    if (h.size() <= window) return false;
    double before = -std::numeric_limits<double>::infinity(), recent = before;
    for (std::size_t i = 0; i < h.size(); ++i) {
      double& best = i + window < h.size() ? before : recent;
      best = std::max(best, h[i].hypervolume);
    }
    return recent <= before + t.stagnation_tolerance * std::fabs(before);
  }

  Checkpoint checkpoint() const {
    Checkpoint c;
    c.problem_name = problem_.name();
    for (std::size_t i = 0; i < space_.size(); ++i) c.genes.push_back(space_.gene(i));
    c.num_objectives = m_;
    c.num_constraints = k_;
    c.population_size = n_;
    c.crossover_probability = options_.crossover_probability;
    c.eta_c = options_.eta_c;
    c.mutation_probability = pm_;
    c.eta_m = options_.eta_m;
    c.seed = options_.seed;
    c.reference_point = options_.reference_point;
    c.generation = generation_;
    c.evaluations = summary_.evaluations;
    c.non_finite_evaluations = summary_.non_finite_evaluations;
    c.wall_seconds = wall_seconds();
    c.evaluation_seconds = evaluation_seconds_;
    c.rng = rng_;
    c.population = parents_;
    c.history = summary_.history;
    return c;
  }

  void resume(Checkpoint c) {
    check_checkpoint_matches(c, problem_, options_);
    generation_ = c.generation;
    summary_.evaluations = c.evaluations;
    summary_.non_finite_evaluations = c.non_finite_evaluations;
    summary_.history = std::move(c.history);
    summary_.resumed = true;
    summary_.resumed_from_generation = c.generation;
    previous_wall_ = c.wall_seconds;
    evaluation_seconds_ = c.evaluation_seconds;
    rng_ = c.rng;
    parents_ = std::move(c.population);
    for (std::size_t i = 0; i < n_; ++i) parents_.update_violation(i);
    rank_population(parents_, sorter_);
  }

  const Problem& problem_;
  Evaluator& evaluator_;
  const Nsga2Options& options_;
  SearchSpace space_;
  std::size_t n_, m_, k_;
  double pm_;
  Rng rng_;
  Population parents_, offspring_, merged_;
  NonDominatedSorter sorter_;
  EvaluationBatch batch_;
  EvaluationResults results_;
  Nsga2Summary summary_;
  std::size_t generation_ = 0;
  Clock::time_point started_ = Clock::now();
  double previous_wall_ = 0.0;
  double evaluation_seconds_ = 0.0;
};

}  // namespace

Nsga2Result run_nsga2(const Problem& problem, Evaluator& evaluator, const Nsga2Options& options) {
  options.validate(problem);
  Run run(problem, evaluator, options);
  run.start();
  while (true) {
    if (const auto reason = run.should_stop()) return run.finish(*reason);
    run.step();
  }
}

}  // namespace sptune::ga
