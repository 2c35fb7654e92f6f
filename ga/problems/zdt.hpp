#pragma once
// The ZDT suite (Zitzler, Deb & Thiele 2000), two objectives, box bounds:
//   ZDT1 convex, ZDT2 concave, ZDT3 disconnected (30 genes in [0,1]);
//   ZDT4 21^9 local fronts (x1 in [0,1], 9 genes in [-5,5]);
//   ZDT6 biased and non-uniform (10 genes in [0,1]).
// The front is where g = 1, i.e. x2..xn = 0.
#include "ga/problems/test_problem.hpp"

namespace sptune::ga {

class Zdt final : public TestProblem {
 public:
  // id in {1, 2, 3, 4, 6}; dimension 0 = the standard one (30, or 10 for ZDT4/6).
  explicit Zdt(int id, std::size_t dimension = 0);

  std::string name() const override { return "zdt" + std::to_string(id_); }
  std::vector<Gene> genes() const override;
  std::size_t num_objectives() const override { return 2; }
  std::vector<double> pareto_front(std::size_t n) const override;
  // (1.1, 1.1), the usual choice for ZDT: 1.1 x the nadir (1, 1) of ZDT1, 2, 4;
  // kept for ZDT3 (nadir (0.852, 1)) and ZDT6 ((1, 0.921)) for comparability.
  std::vector<double> reference_point() const override { return {1.1, 1.1}; }

 private:
  void do_evaluate(std::span<const double> x, const EvaluationContext& context, std::span<double> objectives,
                   std::span<double> constraints) const override;

  int id_;
  std::size_t dimension_;
};

}  // namespace sptune::ga
