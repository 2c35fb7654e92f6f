#include "optim/chattering_check.hpp"

#include <algorithm>

#include "lib/config/number_text.hpp"

namespace sptune {
namespace {

// "case loaded" or "case loaded, design sample 17"
std::string simulation_name(const DesignProblem& problem, std::size_t i) {
  const std::size_t nc = problem.cases().size();
  std::string s = "case " + problem.scenario().cases[problem.cases()[i % nc]].name;
  return problem.samples() ? s + ", design sample " + std::to_string(i / nc) : s;
}

}  // namespace

ChatteringCheck check_chattering(const DesignProblem& problem, std::span<const double> x, const CandidateResult& result) {
  ChatteringCheck out;
  const auto params = problem.typed_at(x);
  for (std::size_t i = 0; i < result.summaries.size(); ++i) {
    const PreparedCase& c = problem.simulated_case(i);
    const auto m = switching_margin(*params, c.plant, c.options.sample_period, c.options.computation_delay);
    if (m && (!out.margin || m->loop_gain / m->limit > out.margin->loop_gain / out.margin->limit)) {
      out.margin = m;
      out.margin_where = simulation_name(problem, i);
    }
    const EffortMetrics& e = result.summaries[i].metrics.effort;
    if (e.force_reversal_rate > out.reversal_rate) {
      out.reversal_rate = e.force_reversal_rate;
      out.reversal_where = simulation_name(problem, i);
      out.swing = 0.0;
      for (std::size_t leg = 0; leg < 6; ++leg)
        if (e.rms_force_leg[leg] > 0.0)
          out.swing = std::max(out.swing, e.chattering_leg[leg] * c.options.sample_period / e.rms_force_leg[leg]);
    }
  }
  if (out.margin && !out.margin->stable())
    out.warnings.push_back("the chosen design's sampled switching loop is unstable on " + out.margin_where + ": " +
                           switching_margin_text(*out.margin) + "; it chatters (docs/simulation.md)");
  if (out.reversal_rate > kChatterReversalRate && out.swing > kChatterSwing)
    out.warnings.push_back("the chosen design chatters: on " + out.reversal_where + " a leg force turns at " +
                           sig(100 * out.reversal_rate, 3) + " % of the samples (more than " +
                           sig(100 * kChatterReversalRate, 3) + " %), changing by " + sig(100 * out.swing, 3) +
                           " % of its RMS value per sample; bound it with a max_chattering "
                           "constraint or search wider boundary layers (docs/design.md)");
  return out;
}

}  // namespace sptune
