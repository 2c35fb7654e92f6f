#include "optim/siso/siso_design_problems.hpp"

#include <algorithm>
#include <cmath>

#include "optim/siso/sliding_decay_rate.hpp"

namespace sptune {

namespace {
// A finite "very bad" value: such candidates lose every comparison without
// being counted as numerical failures by the engine.
constexpr double kBad = 1e30;

void write_candidate(const SisoCandidate& c, std::span<double> objectives, std::span<double> constraints) {
  std::copy(c.objectives.begin(), c.objectives.end(), objectives.begin());
  std::copy(c.constraints.begin(), c.constraints.end(), constraints.begin());
}
}  // namespace

double thesis_neg_log_fitness(double c_s, double u_m_printed, double w1, double w2) {
  return std::pow(c_s / w1, 2) + std::pow(u_m_printed / w2, 2);
}

double SisoCandidate::violation() const {
  double v = 0.0;
  for (double g : constraints) v += std::max(0.0, g);
  return v;
}

ThesisSisoFitness::ThesisSisoFitness(siso::Row3 K, siso::SisoSimOptions sim, double w1, double w2, double d_max)
    : K_(K), sim_(sim), w1_(w1), w2_(w2), d_max_(d_max) {
  sim_.record = false;
}

std::vector<ga::Gene> ThesisSisoFitness::genes() const {
  return {{-2, 2, ga::GeneKind::real}, {-2, 2, ga::GeneKind::real}, {-2, 2, ga::GeneKind::real},
          {1, 20, ga::GeneKind::real}};
}

SisoCandidate ThesisSisoFitness::evaluate_candidate(std::span<const double> x) const {
  SisoCandidate c;
  c.params.K = K_;
  c.params.G = siso::Row3(x[0], x[1], x[2]);
  c.params.gain = siso::SwitchingGain::constant;
  c.params.K1 = x[3];
  c.constraints = {1e-6 - std::abs(x[2]), c.params.G.norm() * d_max_ - c.params.K1};
  c.objectives = {kBad};
  if (c.violation() > 0.0) return c;  // rejected before simulating, as in the thesis
  c.u_m = siso::projection_norm(c.params.G);
  c.u_m_printed = siso::projection_norm_as_printed(c.params.G);
  c.metrics = siso::simulate_siso(c.params, sim_).metrics;
  if (!c.metrics.diverged) c.objectives[0] = thesis_neg_log_fitness(c.metrics.c_s, c.u_m_printed, w1_, w2_);
  return c;
}

void ThesisSisoFitness::do_evaluate(std::span<const double> x, const ga::EvaluationContext&,
                                    std::span<double> objectives, std::span<double> constraints) const {
  write_candidate(evaluate_candidate(x), objectives, constraints);
}

SptuneSisoProblem::SptuneSisoProblem(SptuneSisoSettings settings, siso::SisoSimOptions sim)
    : s_(settings), sim_(sim) {
  sim_.record = false;
}

std::vector<ga::Gene> SptuneSisoProblem::genes() const {
  std::vector<ga::Gene> g{{-s_.g_range, s_.g_range, ga::GeneKind::real},
                          {-s_.g_range, s_.g_range, ga::GeneKind::real},
                          {s_.K1_min, s_.K1_max, ga::GeneKind::log}};
  if (s_.optimise_K)
    for (int i = 0; i < 3; ++i) g.push_back({0.0, 10.0, ga::GeneKind::real});
  return g;
}

siso::SisoIsmcParams SptuneSisoProblem::params_of(std::span<const double> x) const {
  siso::SisoIsmcParams p;
  p.G = siso::Row3(x[0], x[1], 1.0);
  p.K1 = x[2];
  p.gain = siso::SwitchingGain::constant;
  p.K = s_.optimise_K ? siso::Row3(x[3], x[4], x[5]) : s_.K;
  return p;
}

SisoCandidate SptuneSisoProblem::evaluate_candidate(std::span<const double> x) const {
  SisoCandidate c;
  c.params = params_of(x);
  c.u_m = siso::projection_norm(c.params.G);
  c.u_m_printed = siso::projection_norm_as_printed(c.params.G);
  c.metrics = siso::simulate_siso(c.params, sim_).metrics;
  c.constraints = {c.metrics.diverged ? 1.0 : 0.0, 0.0, 0.0, 0.0};
  c.objectives = {kBad, kBad, kBad};
  if (c.metrics.diverged) return c;
  c.constraints[1] = (c.metrics.max_rho_bound - c.params.K1) / c.params.K1;
  if (s_.u_max > 0.0) c.constraints[3] = c.metrics.max_abs_u / s_.u_max - 1.0;
  c.constraints[2] = decay_rate_certified(c.params.K, c.params.G, s_.alpha_min) ? 0.0 : 1.0;
  c.objectives = {c.metrics.ise, c.metrics.tv_u, c.u_m};
  return c;
}

void SptuneSisoProblem::do_evaluate(std::span<const double> x, const ga::EvaluationContext&,
                                    std::span<double> objectives, std::span<double> constraints) const {
  write_candidate(evaluate_candidate(x), objectives, constraints);
}

}  // namespace sptune
