#pragma once
// CONSTR (Deb 2001, "Constr-Ex"): two objectives, two genes, two constraints,
// part of the front lies on a constraint boundary, so an engine that lets
// infeasible points win would drift off it.
//   f1 = x1,  f2 = (1 + x2) / x1,        x1 in [0.1, 1], x2 in [0, 5]
//   g1 = 6 - (x2 + 9 x1) <= 0,  g2 = 1 + x2 - 9 x1 <= 0
// Front: x2 = 6 - 9 x1 for x1 in [7/18, 2/3] (g1 active), x2 = 0 for x1 in [2/3, 1].
#include "ga/problems/test_problem.hpp"

namespace sptune::ga {

class ConstrEx final : public TestProblem {
 public:
  std::string name() const override { return "constr_ex"; }
  std::vector<Gene> genes() const override { return {Gene{0.1, 1.0}, Gene{0.0, 5.0}}; }
  std::size_t num_objectives() const override { return 2; }
  std::size_t num_constraints() const override { return 2; }
  std::vector<double> pareto_front(std::size_t n) const override;
  // 1.1 x the front's nadir (1, 9).
  std::vector<double> reference_point() const override { return {1.1, 9.9}; }

 private:
  void do_evaluate(std::span<const double> x, const EvaluationContext& context, std::span<double> objectives,
                   std::span<double> constraints) const override;
};

}  // namespace sptune::ga
