// Same seed, same result, whatever evaluates the batches: the serial
// evaluator and OpenMP teams of 1, 2 and 8 threads give bit-identical
// populations on a problem whose results depend on each evaluation's seed and
// whose evaluation times vary (so the threads finish out of order).
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>

#include "ga/nsga2.hpp"
#include "ga/openmp_evaluator.hpp"
#include "ga/serial_evaluator.hpp"
#include "test_helpers.hpp"

namespace sptune::ga {
namespace {

Nsga2Options options() {
  Nsga2Options o;
  o.population = 40;
  o.termination.max_generations = 25;
  o.seed = 2718;
  o.initialisation = Initialisation::latin_hypercube;
  o.reference_point = {1.1, 1.1};
  return o;
}

TEST(GaDeterminism, IdenticalPopulationsForSerialAnd1_2_8Threads) {
  const testing::NoisyZdt1 problem;
  SerialEvaluator serial;
  const auto reference = run_nsga2(problem, serial, options());
  for (int threads : {1, 2, 8}) {
    OpenMpEvaluator evaluator(threads);
    EXPECT_EQ(evaluator.threads(), threads);
    const auto r = run_nsga2(problem, evaluator, options());
    SCOPED_TRACE("threads = " + std::to_string(threads));
    testing::expect_same_population(reference.population, r.population);
    EXPECT_EQ(r.summary.evaluations, reference.summary.evaluations);
    for (std::size_t g = 0; g < r.summary.history.size(); ++g)
      EXPECT_EQ(r.summary.history[g].hypervolume, reference.summary.history[g].hypervolume);
  }
}

TEST(GaDeterminism, DifferentSeedsGiveDifferentRuns) {
  const testing::NoisyZdt1 problem;
  SerialEvaluator serial;
  auto other = options();
  other.seed = 2719;
  EXPECT_NE(run_nsga2(problem, serial, options()).population.decisions,
            run_nsga2(problem, serial, other).population.decisions);
}

// Records which thread evaluated what and how many workspaces were made.
class Recording final : public Problem {
 public:
  struct Workspace final : ProblemWorkspace {
    std::thread::id owner = std::this_thread::get_id();
  };
  std::string name() const override { return "recording"; }
  std::vector<Gene> genes() const override { return {Gene{0, 1}}; }
  std::size_t num_objectives() const override { return 1; }
  std::unique_ptr<ProblemWorkspace> make_workspace() const override {
    ++workspaces;
    return std::make_unique<Workspace>();
  }
  mutable std::atomic<int> workspaces{0};
  mutable std::atomic<int> foreign_workspace{0};
  mutable std::mutex mutex;
  mutable std::set<std::thread::id> threads;

 private:
  void do_evaluate(std::span<const double> x, const EvaluationContext& c, std::span<double> f,
                   std::span<double>) const override {
    const auto* ws = dynamic_cast<const Workspace*>(c.workspace);
    if (ws == nullptr || ws->owner != std::this_thread::get_id()) ++foreign_workspace;
    {
      const std::lock_guard lock(mutex);
      threads.insert(std::this_thread::get_id());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    f[0] = x[0] + static_cast<double>(c.index);
  }
};

TEST(GaDeterminism, OpenMpUsesOneWorkspacePerThreadAndKeepsRowsInPlace) {
  const Recording problem;
  EvaluationBatch batch;
  batch.dimension = 1;
  for (int i = 0; i < 16; ++i) {
    batch.decisions.push_back(0.5);
    batch.seeds.push_back(static_cast<std::uint64_t>(i));
  }
  EvaluationResults results;
  results.resize(16, 1, 0);
  OpenMpEvaluator evaluator(2);
  evaluator.evaluate(problem, batch, results);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(results.objectives[static_cast<std::size_t>(i)], 0.5 + i);
  EXPECT_LE(problem.workspaces.load(), 2);
  EXPECT_EQ(problem.foreign_workspace.load(), 0);
  EXPECT_EQ(problem.threads.size(), 2u);  // 16 sleeps of 1 ms: both threads get work
}

class FailsAt final : public Problem {
 public:
  std::string name() const override { return "fails"; }
  std::vector<Gene> genes() const override { return {Gene{0, 1}}; }
  std::size_t num_objectives() const override { return 1; }

 private:
  void do_evaluate(std::span<const double>, const EvaluationContext& c, std::span<double> f,
                   std::span<double>) const override {
    if (c.index == 3 || c.index == 11) throw std::runtime_error("failed at " + std::to_string(c.index));
    f[0] = 0.0;
  }
};

TEST(GaDeterminism, OpenMpReportsTheLowestIndexFailure) {
  EvaluationBatch batch;
  batch.dimension = 1;
  batch.decisions.assign(16, 0.5);
  batch.seeds.assign(16, 0);
  EvaluationResults results;
  results.resize(16, 1, 0);
  OpenMpEvaluator evaluator(2);
  try {
    evaluator.evaluate(FailsAt{}, batch, results);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "failed at 3");
  }
}

}  // namespace
}  // namespace sptune::ga
