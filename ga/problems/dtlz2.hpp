#pragma once
// DTLZ2 (Deb, Thiele, Laumanns & Zitzler 2002): M objectives, n = M + k - 1
// genes in [0,1]; the front is the unit sphere's positive orthant, reached
// when x_M..x_n = 1/2.
#include "ga/problems/test_problem.hpp"

namespace sptune::ga {

class Dtlz2 final : public TestProblem {
 public:
  explicit Dtlz2(std::size_t objectives = 3, std::size_t k = 10);

  std::string name() const override { return "dtlz2"; }
  std::vector<Gene> genes() const override { return std::vector<Gene>(m_ + k_ - 1, Gene{0.0, 1.0}); }
  std::size_t num_objectives() const override { return m_; }
  // Das-Dennis lattice points (the fewest >= n) projected onto the sphere.
  std::vector<double> pareto_front(std::size_t n) const override;
  // 1.1 x the front's nadir (1, ..., 1).
  std::vector<double> reference_point() const override { return std::vector<double>(m_, 1.1); }

 private:
  void do_evaluate(std::span<const double> x, const EvaluationContext& context, std::span<double> objectives,
                   std::span<double> constraints) const override;

  std::size_t m_, k_;
};

}  // namespace sptune::ga
