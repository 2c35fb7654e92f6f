#pragma once
// The two GA formulations of the SISO ISMC benchmark, as ga::Problems.
//
// ThesisSisoFitness — thesis 6.3.2-6.3.5 as stated: genes G in [-2,2]^3 and
// K1 in [1,20], one objective: maximise f = exp(-(c_s/w1)^2) exp(-(u_m/w2)^2)
// ((6.11)-(6.13), u_m as printed, with "I +"). The engine minimises, and
// since exp is monotone it minimises -ln f = (c_s/w1)^2 + (u_m/w2)^2, which
// orders candidates exactly as f does without underflowing. Constraints:
// G B nonsingular and K1 >= ||G|| d_m ((6.21), checked before simulating).
//
// SptuneSisoProblem — well-posed: G = [g1, g2, 1] (so G B = 1 and s is not
// scaled away), genes g1, g2, K1 (and optionally the nominal gain K);
// objectives ISE, total variation of u and u_m (the projection of (6.9));
// constraints: no divergence, K1 >= the bound-based gain (6.21) everywhere
// along the run, a certified robust decay rate >= alpha_min, and optionally
// |u| <= u_max along the run (actuator limit).
#include <optional>

#include "ga/problem.hpp"
#include "lib/siso/siso_simulation.hpp"

namespace sptune {

struct SisoCandidate {
  siso::SisoIsmcParams params;
  siso::SisoMetrics metrics;
  double u_m = 0.0, u_m_printed = 0.0;
  std::vector<double> objectives, constraints;
  double violation() const;
};

// -ln f of the thesis fitness (6.11): (c_s / w1)^2 + (u_m / w2)^2.
double thesis_neg_log_fitness(double c_s, double u_m_printed, double w1, double w2);

class ThesisSisoFitness final : public ga::Problem {
 public:
  // w1, w2: the fitness weights (the thesis gives none; docs/siso-lmi.md).
  // d_max: the lumped-uncertainty bound d_m of (6.21).
  ThesisSisoFitness(siso::Row3 K, siso::SisoSimOptions sim, double w1, double w2, double d_max);

  std::string name() const override { return "thesis-siso-ismc"; }
  std::vector<ga::Gene> genes() const override;
  std::size_t num_objectives() const override { return 1; }
  std::size_t num_constraints() const override { return 2; }

  SisoCandidate evaluate_candidate(std::span<const double> x) const;

 private:
  void do_evaluate(std::span<const double> x, const ga::EvaluationContext& context, std::span<double> objectives,
                   std::span<double> constraints) const override;
  siso::Row3 K_;
  siso::SisoSimOptions sim_;
  double w1_, w2_, d_max_;
};

struct SptuneSisoSettings {
  siso::Row3 K = siso::Row3::Zero();  // nominal gain when it is not optimised
  bool optimise_K = false;            // add k1, k2, k3 in [0, 10] as genes
  double g_range = 3.0;               // g1, g2 in [-g_range, g_range]
  double K1_min = 0.05, K1_max = 20.0;  // log gene
  double alpha_min = 0.0;             // certified decay rate required (1/s)
  double u_max = 0.0;                 // max |u| allowed along the run; 0 = no limit
};

class SptuneSisoProblem final : public ga::Problem {
 public:
  SptuneSisoProblem(SptuneSisoSettings settings, siso::SisoSimOptions sim);

  std::string name() const override { return "sptune-siso-ismc"; }
  std::vector<ga::Gene> genes() const override;
  std::size_t num_objectives() const override { return 3; }
  std::size_t num_constraints() const override { return 4; }

  SisoCandidate evaluate_candidate(std::span<const double> x) const;
  siso::SisoIsmcParams params_of(std::span<const double> x) const;

 private:
  void do_evaluate(std::span<const double> x, const ga::EvaluationContext& context, std::span<double> objectives,
                   std::span<double> constraints) const override;
  SptuneSisoSettings s_;
  siso::SisoSimOptions sim_;
};

}  // namespace sptune
