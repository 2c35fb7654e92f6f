// Our NSGA-II against pagmo2's nsga2 on ZDT1-4, ZDT6 and DTLZ2, same
// population, generations and operator settings (pc 0.9, eta_c 20, pm 1/n,
// eta_m 20), over several seeds, in one run. Prints a markdown table:
// median [min, max] final hypervolume and median engine time for both.
//
// Time: ours = run wall time minus time spent inside the evaluator
// (Nsga2Summary::engine_seconds; includes building and evaluating the initial
// population's bookkeeping, no per-generation HV since no reference point is
// set during the run). pagmo = wall time of algorithm::evolve (its cheap test
// functions included; its initial population is built before the clock).
// HV of both final first fronts is computed by the same function, and
// cross-checked against pagmo::hypervolume.
//
// usage: ga_vs_pagmo [seeds=11] [population=100] [generations=250]
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/problems/dtlz.hpp>
#include <pagmo/problems/zdt.hpp>
#include <pagmo/utils/hypervolume.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ga/config_error.hpp"
#include "ga/hypervolume.hpp"
#include "ga/non_dominated_sort.hpp"
#include "ga/nsga2.hpp"
#include "ga/problems/registry.hpp"
#include "ga/random.hpp"
#include "ga/serial_evaluator.hpp"

namespace {

using namespace sptune;

struct Case {
  std::string name;
  pagmo::problem pagmo_problem;
};

struct Stats {
  double median, min, max;
};

Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  const double median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  return {median, v.front(), v.back()};
}

// First front of a pagmo population's objective vectors, flattened.
std::vector<double> first_front(const std::vector<pagmo::vector_double>& f) {
  std::vector<double> flat;
  for (const auto& row : f) flat.insert(flat.end(), row.begin(), row.end());
  const std::size_t m = f.front().size();
  const std::vector<double> feasible(f.size(), 0.0);
  const auto fronts = ga::non_dominated_sort(flat, m, feasible);
  std::vector<double> out;
  for (std::size_t i : fronts.front()) out.insert(out.end(), f[i].begin(), f[i].end());
  return out;
}

double pagmo_hv(const std::vector<double>& flat, const std::vector<double>& ref) {
  const auto inside = ga::points_inside(flat, ref);
  if (inside.empty()) return 0.0;
  std::vector<pagmo::vector_double> pts;
  for (std::size_t i = 0; i < inside.size(); i += ref.size())
    pts.emplace_back(inside.begin() + static_cast<long>(i), inside.begin() + static_cast<long>(i + ref.size()));
  return pagmo::hypervolume(pts, false).compute(ref);
}

// Both implementations must define the same functions.
double max_definition_gap(const ga::TestProblem& ours, const pagmo::problem& theirs) {
  const auto genes = ours.genes();
  ga::Rng rng(99);
  double gap = 0.0;
  std::vector<double> f(ours.num_objectives());
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> x;
    for (const auto& g : genes) x.push_back(g.lower + rng.uniform() * (g.upper - g.lower));
    ours.evaluate(x, {}, f, {});
    const auto pf = theirs.fitness(x);
    for (std::size_t j = 0; j < f.size(); ++j) gap = std::max(gap, std::fabs(f[j] - pf[j]) / (1.0 + std::fabs(f[j])));
  }
  return gap;
}

}  // namespace

int main(int argc, char** argv) {
  const unsigned seeds = argc > 1 ? static_cast<unsigned>(std::atoi(argv[1])) : 11u;
  const std::size_t population = argc > 2 ? static_cast<std::size_t>(std::atoi(argv[2])) : 100u;
  const unsigned generations = argc > 3 ? static_cast<unsigned>(std::atoi(argv[3])) : 250u;

  std::vector<Case> cases;
  for (unsigned id : {1u, 2u, 3u, 4u, 6u})
    cases.push_back({"zdt" + std::to_string(id), pagmo::problem{pagmo::zdt{id, id == 4 || id == 6 ? 10u : 30u}}});
  cases.push_back({"dtlz2", pagmo::problem{pagmo::dtlz{2u, 12u, 3u}}});

  std::printf("# ours vs pagmo2 %s nsga2: population %zu, %u generations, %u seeds (1..%u)\n",
              "2.18", population, generations, seeds, seeds);
  std::printf("| problem | ref point | ours HV median [min, max] | pagmo HV median [min, max] | dHV median "
              "| ours engine ms | pagmo evolve ms | time ratio | ours total ms |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  double worst_hv_gap = 0.0, worst_definition_gap = 0.0;
  for (const auto& c : cases) {
    const auto ours = ga::make_test_problem(c.name);
    const auto ref = ours->reference_point();
    const std::size_t n = ours->genes().size();
    worst_definition_gap = std::max(worst_definition_gap, max_definition_gap(*ours, c.pagmo_problem));

    std::vector<double> hv_ours, hv_pagmo, t_ours, t_ours_total, t_pagmo;
    for (unsigned seed = 1; seed <= seeds; ++seed) {
      ga::Nsga2Options o;
      o.population = population;
      o.termination.max_generations = generations;
      o.crossover_probability = 0.9;
      o.eta_c = 20.0;
      o.mutation_probability = 1.0 / static_cast<double>(n);
      o.eta_m = 20.0;
      o.seed = seed;
      ga::SerialEvaluator evaluator;
      const auto r = ga::run_nsga2(*ours, evaluator, o);
      const auto front = r.population.front_objectives();
      hv_ours.push_back(ga::hypervolume(front, ref));
      worst_hv_gap = std::max(worst_hv_gap, std::fabs(hv_ours.back() - pagmo_hv(front, ref)));
      t_ours.push_back(r.summary.engine_seconds * 1e3);
      t_ours_total.push_back(r.summary.wall_seconds * 1e3);

      pagmo::population pop{c.pagmo_problem, population, seed};
      pagmo::algorithm algo{pagmo::nsga2{generations, 0.9, 20.0, 1.0 / static_cast<double>(n), 20.0, seed}};
      const auto t0 = std::chrono::steady_clock::now();
      pop = algo.evolve(pop);
      t_pagmo.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      const auto pf = first_front(pop.get_f());
      hv_pagmo.push_back(ga::hypervolume(pf, ref));
      worst_hv_gap = std::max(worst_hv_gap, std::fabs(hv_pagmo.back() - pagmo_hv(pf, ref)));
    }
    const Stats a = stats(hv_ours), b = stats(hv_pagmo), ta = stats(t_ours), tb = stats(t_pagmo),
                tt = stats(t_ours_total);
    std::string ref_text = "(";
    for (std::size_t j = 0; j < ref.size(); ++j) ref_text += (j ? ", " : "") + ga::format_number(ref[j]);
    ref_text += ")";
    std::printf("| %s | %s | %.4f [%.4f, %.4f] | %.4f [%.4f, %.4f] | %+.4f | %.1f | %.1f | %.2f | %.1f |\n",
                c.name.c_str(), ref_text.c_str(), a.median, a.min, a.max, b.median, b.min, b.max,
                a.median - b.median, ta.median, tb.median, ta.median / tb.median, tt.median);
  }
  std::printf("\nlargest |our HV - pagmo::hypervolume| on the same fronts: %.3g\n", worst_hv_gap);
  std::printf("largest relative difference between our and pagmo's test functions: %.3g\n", worst_definition_gap);
  return 0;
}
