#pragma once
// How the engine sees an optimisation problem: genes (bounds and kinds), the
// number of objectives (all minimised) and constraints (g(x) <= 0 satisfied),
// and the evaluation of one individual. Whole populations are evaluated as a
// batch by an Evaluator (serial, OpenMP, MPI), which calls evaluate()
// for each member, possibly concurrently: implementations must be const-safe
// and keep per-thread scratch in a ProblemWorkspace, never in members.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ga/gene.hpp"

namespace sptune::ga {

// Scratch space one worker owns for the length of a batch (e.g. an integrator).
class ProblemWorkspace {
 public:
  virtual ~ProblemWorkspace() = default;
};

struct EvaluationContext {
  std::uint64_t seed = 0;  // for random disturbances; see evaluation_seed()
  std::uint64_t generation = 0;
  std::size_t index = 0;  // position in the batch
  ProblemWorkspace* workspace = nullptr;
};

class Problem {
 public:
  virtual ~Problem() = default;

  virtual std::string name() const = 0;
  virtual std::vector<Gene> genes() const = 0;
  virtual std::size_t num_objectives() const = 0;
  virtual std::size_t num_constraints() const { return 0; }
  // One per worker and batch; nullptr when the problem needs no scratch.
  virtual std::unique_ptr<ProblemWorkspace> make_workspace() const { return nullptr; }

  // Checks the span sizes once, then calls do_evaluate. Non-finite outputs are
  // allowed (an expected numerical failure): the engine marks such an
  // individual infeasible and counts it.
  void evaluate(std::span<const double> x, const EvaluationContext& context, std::span<double> objectives,
                std::span<double> constraints) const;

  // A candidate's evaluation as independent parts (a design: one simulation
  // per case and sample), so that an evaluator can spread one candidate over
  // several workers when a generation has fewer candidates than workers.
  // evaluate_part(x, context, p, values) fills part_size() values for part
  // p < num_parts(); combine_parts turns the values of every part (part-major)
  // into the objectives and constraints. Together they must give exactly what
  // evaluate() gives, bit for bit. Default: one part, the whole evaluation.
  virtual std::size_t num_parts() const { return 1; }
  virtual std::size_t part_size() const { return num_objectives() + num_constraints(); }
  void evaluate_part(std::span<const double> x, const EvaluationContext& context, std::size_t part,
                     std::span<double> values) const;
  void combine_parts(std::span<const double> x, std::span<const double> values, std::span<double> objectives,
                     std::span<double> constraints) const;

 private:
  virtual void do_evaluate(std::span<const double> x, const EvaluationContext& context,
                           std::span<double> objectives, std::span<double> constraints) const = 0;
  virtual void do_evaluate_part(std::span<const double> x, const EvaluationContext& context, std::size_t part,
                                std::span<double> values) const;
  virtual void do_combine_parts(std::span<const double> x, std::span<const double> values,
                                std::span<double> objectives, std::span<double> constraints) const;
};

}  // namespace sptune::ga
