#include "ga/nsga2_summary.hpp"

namespace sptune::ga {

std::string_view to_string(TerminationReason reason) {
  switch (reason) {
    case TerminationReason::max_generations: return "max_generations";
    case TerminationReason::max_evaluations: return "max_evaluations";
    case TerminationReason::max_wall_time: return "max_wall_time";
    case TerminationReason::hypervolume_stagnation: return "hypervolume_stagnation";
    case TerminationReason::stopped_by_user: return "stopped_by_user";
  }
  return "?";
}

}  // namespace sptune::ga
