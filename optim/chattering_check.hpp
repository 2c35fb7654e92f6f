#pragma once
// Does the chosen design chatter? Two signs, each a warning: the discrete
// stability margin of its switching law (lib/control/switching_margin.hpp)
// exceeded on a simulated case, or leg forces that turn at more than
// kChatterReversalRate of the samples by more than kChatterSwing of their
// RMS value each sample (a random disturbance makes a small force jitter;
// a chattering law swings it by its own size). A design run's objectives may still
// rank such a design best -- the RMS error at the samples looks perfect
// while the forces swing by kilonewtons every sample (docs/design.md).
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "lib/control/switching_margin.hpp"
#include "optim/design_problem.hpp"

namespace sptune {

// Turns in more than this fraction of samples: a limit cycle of at most ten
// samples; smooth tracking at a millisecond turns a few times per second.
inline constexpr double kChatterReversalRate = 0.2;
// Mean force change per sample over the RMS force, on the same leg.
inline constexpr double kChatterSwing = 0.25;

struct ChatteringCheck {
  std::optional<SwitchingMargin> margin;  // the worst over the simulations, if the law has one
  std::string margin_where;               // the simulation it is on
  double reversal_rate = 0.0;             // the largest over the simulations
  double swing = 0.0;                     // on that simulation, the largest leg's change per sample / its RMS
  std::string reversal_where;
  std::vector<std::string> warnings;
};

// `result` is the evaluation of the design x (its summaries).
ChatteringCheck check_chattering(const DesignProblem& problem, std::span<const double> x, const CandidateResult& result);

}  // namespace sptune
