#pragma once
// Binh & Korn (1997): two objectives, two genes, two inequality constraints.
//   f1 = 4x^2 + 4y^2,  f2 = (x-5)^2 + (y-5)^2,   x in [0,5], y in [0,3]
//   g1 = (x-5)^2 + y^2 - 25 <= 0,  g2 = 7.7 - (x-8)^2 - (y+3)^2 <= 0
// g1 cuts off the corner near (0, 3) of the box. Front: x = y in [0, 3],
// then y = 3, x in [3, 5].
#include "ga/problems/test_problem.hpp"

namespace sptune::ga {

class BinhKorn final : public TestProblem {
 public:
  std::string name() const override { return "binh_korn"; }
  std::vector<Gene> genes() const override { return {Gene{0.0, 5.0}, Gene{0.0, 3.0}}; }
  std::size_t num_objectives() const override { return 2; }
  std::size_t num_constraints() const override { return 2; }
  std::vector<double> pareto_front(std::size_t n) const override;
  // 1.1 x the front's nadir (136, 50).
  std::vector<double> reference_point() const override { return {149.6, 55.0}; }

 private:
  void do_evaluate(std::span<const double> x, const EvaluationContext& context, std::span<double> objectives,
                   std::span<double> constraints) const override;
};

}  // namespace sptune::ga
