// Evaluation throughput of a whole NSGA-II run with expensive evaluations,
// OpenMP evaluator on 1 vs 2 threads. Each evaluation burns 2 ms of its
// thread's CPU time (CLOCK_THREAD_CPUTIME_ID, so two threads sharing one core
// would not look parallel), either exactly ("even") or 1-3 ms drawn from the
// evaluation's seed ("uneven", mean 2 ms) — the case dynamic scheduling is for.
// Prints evaluations per second (best of `repeats` runs, to discount other
// load on the machine) and the 2-thread / 1-thread ratio.
//
// usage: ga_throughput_bench [generations=10] [population=20] [repeats=3]
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "ga/nsga2.hpp"
#include "ga/openmp_evaluator.hpp"
#include "ga/random.hpp"

namespace {

using namespace sptune::ga;

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Sphere-like two-objective problem whose evaluation costs what we say.
class SlowProblem final : public Problem {
 public:
  explicit SlowProblem(bool uneven) : uneven_(uneven) {}
  std::string name() const override { return uneven_ ? "slow_uneven" : "slow_even"; }
  std::vector<Gene> genes() const override { return std::vector<Gene>(6, Gene{-1.0, 1.0}); }
  std::size_t num_objectives() const override { return 2; }

 private:
  void do_evaluate(std::span<const double> x, const EvaluationContext& c, std::span<double> f,
                   std::span<double>) const override {
    const double cost = uneven_ ? 1e-3 + 2e-3 * Rng(c.seed).uniform() : 2e-3;
    const double start = thread_cpu_seconds();
    volatile double sink = 0.0;
    while (thread_cpu_seconds() - start < cost) sink = sink + 1.0;
    double a = 0.0, b = 0.0;
    for (double v : x) {
      a += (v - 0.5) * (v - 0.5);
      b += (v + 0.5) * (v + 0.5);
    }
    f[0] = a;
    f[1] = b;
  }
  bool uneven_;
};

double evaluations_per_second(bool uneven, int threads, std::size_t population, std::size_t generations) {
  SlowProblem problem(uneven);
  Nsga2Options o;
  o.population = population;
  o.termination.max_generations = generations;
  o.seed = 3;
  OpenMpEvaluator evaluator(threads);
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = run_nsga2(problem, evaluator, o);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return static_cast<double>(r.summary.evaluations) / s;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t generations = argc > 1 ? static_cast<std::size_t>(std::atoi(argv[1])) : 10u;
  const std::size_t population = argc > 2 ? static_cast<std::size_t>(std::atoi(argv[2])) : 20u;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 3;
  auto best = [&](bool uneven, int threads) {
    double b = 0.0;
    for (int r = 0; r < repeats; ++r) b = std::max(b, evaluations_per_second(uneven, threads, population, generations));
    return b;
  };
  std::printf("NSGA-II, population %zu, %zu generations, 2 ms CPU per evaluation\n", population, generations);
  std::printf("| evaluation | 1 thread eval/s | 2 threads eval/s | ratio |\n|---|---|---|---|\n");
  for (bool uneven : {false, true}) {
    const double one = best(uneven, 1);
    const double two = best(uneven, 2);
    std::printf("| %s | %.1f | %.1f | %.3f |\n", uneven ? "uneven 1-3 ms" : "even 2 ms", one, two, two / one);
  }
  return 0;
}
