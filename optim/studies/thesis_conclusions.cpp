#include "optim/studies/thesis_conclusions.hpp"

#include <algorithm>

namespace sptune {

const std::vector<ThesisConclusion>& thesis_conclusions() {
  static const std::vector<ThesisConclusion> kConclusions = {
      {1,
       "For a Stewart platform in low-speed, low-precision use, improving the individual legs' joint-space "
       "controllers is effective, and the fuzzy-tuned PID works well.",
       {{"ch4-fuzzy-pid", "fuzzy_better"}, {"ch4-fuzzy-pid", "similar_forces"}},
       ""},
      {2,
       "For high speed or high precision, task-space control has to be used, and sliding mode control in task "
       "space gives a better result (fuzzy SMC, integral SMC).",
       {{"ch5-controllers", "ordering"}, {"ch6-joint-vs-task", "task_tracks_better"}},
       ""},
      {3,
       "Feed-forward neural networks estimate the forward kinematics better and can be used for task-space "
       "control.",
       {{"ch3-fk", "nn_uniform"}, {"ch3-fk", "nr_worse_with_pitch"}, {"ch3-fk", "nn_faster"},
        {"ch3-fk", "hybrid_cold"}, {"ch3-fk", "legs_hybrid_like_ideal"}},
       "The network alone is never as accurate as Newton-Raphson here; what holds is the network as the start "
       "of Newton-Raphson (the hybrid) and its use in the loop."},
      {4,
       "The GA solves the design problem of the ISMC, and it is a better and easier design method.",
       {{"ch6-moga", "thesis_point_optimal"}, {"ch6-moga", "reposed_dominates"}, {"ch6-siso", "ga_beats_lmi"}},
       "Both claims about the thesis' own GA designs are not reproduced; what holds is sptune's re-posed problem, "
       "whose GA beats the thesis design at Ts = 1 ms, where that design chatters. 'Easier' is not measured."},
      {5,
       "The independent-leg joint-space PID can be improved at low cost by the hybrid SMC with the new sliding "
       "surface.",
       {{"ch5-hybrid", "ordering"}, {"ch5-hybrid", "ten_percent"}, {"ch5-hybrid", "sync_to_zero"}},
       "'Low cost' is not measured."},
      {6,
       "The task-space fuzzy SMC performs better than the joint-space SMC or PID, and the fuzzy SMC with an "
       "integral loop much better.",
       {{"ch5-controllers", "ordering"}, {"ch5-fsmc", "fsmcip_tracks_better"}, {"ch5-fsmc", "fsmcip_smoother"}},
       "ch5-controllers runs the fuzzy SMC (5.9) with the thesis' switching gain, the crisp SMC beside it. 'Much "
       "better' for the integral loop is not reproduced: FSMCIP tracks 1-2 % better (5.2.3 itself says "
       "'slightly') and is not smoother."},
      {7,
       "The ISMC designed with the proposed GA method performs best: micrometre precision for a large platform "
       "carrying 200 kg.",
       {{"ch6-joint-vs-task", "micro_errors"},
        {"ch6-tables", "ismc_15x_pid"},
        {"ch6-tables", "ismc_12x_smc"},
        {"ch6-tables", "task_ismc_beats_simple_smc"},
        {"ch6-tables", "load_growth"},
        {"ch6-moga", "thesis_point_optimal"}},
       ""},
      {8,
       "A hybrid implementation that avoids the forward kinematics is an alternative that can perform better.",
       {{"ch6-joint-vs-task", "joint_forces_smaller"}},
       "Tested as the joint-space ISMC (task-space feed-forward, joint-space switching, no forward kinematics in "
       "the loop) against the task-space ISMC. Only its forces can make it better: in tracking the task-space "
       "ISMC is better in three of the four cases and 1.4 % behind in the fourth, no load with leg sensors "
       "(ch6-joint-vs-task task_tracks_better)."},
      {9,
       "The neuro-fuzzy SMC can reduce chattering and give better sliding dynamics; combining it with the "
       "GA-designed ISMC may give the best controller.",
       {{"ch7-nfsmc", "nfsmc_suppresses_chattering"},
        {"ch7-nfsmc", "tracking_improves"},
        {"ch7-nfsmc", "nfsmc_error_like_fsmc_later"},
        {"ch7-nfsmc", "platform_network_smooths"}},
       "The combination with the GA-designed ISMC is proposed, not shown, in the thesis; it is not tested."},
      {10,
       "The problems of classical SMC are addressed by soft computing: the reaching phase by the GA-designed ISMC, "
       "the unmatched uncertainty by the GA, the chattering by the neuro-fuzzy SMC.",
       {{"ch7-nfsmc", "nfsmc_suppresses_chattering"}, {"ch7-nfsmc", "platform_network_smooths"}},
       "The reaching phase and the unmatched uncertainty have no study of their own."},
  };
  return kConclusions;
}

std::string conclusion_verdict(const std::vector<std::string>& claim_verdicts) {
  if (claim_verdicts.empty()) return "not tested";
  const auto holds = std::count(claim_verdicts.begin(), claim_verdicts.end(), std::string("holds"));
  const auto partly = std::count(claim_verdicts.begin(), claim_verdicts.end(), std::string("partly"));
  if (holds == static_cast<long>(claim_verdicts.size())) return "holds";
  if (holds == 0 && partly == 0) return "not reproduced";
  return "partly";
}

const std::vector<ThesisContradiction>& thesis_contradictions() {
  static const std::vector<ThesisContradiction> kContradictions = {
      {"5.3.3 text against Tables 5.2 and 5.3",
       "With the load, the new SMC's errors in x, y and z grow 'only' 8, 6 and 2.66 times (the simple SMC's 10, "
       "10 and 5.34 times).",
       {{"new SMC, Ex, 200 kg / no load", "ch5-hybrid", "new_smc.loaded_200kg.x", "new_smc.no_load.x"},
        {"new SMC, Ey, 200 kg / no load", "ch5-hybrid", "new_smc.loaded_200kg.y", "new_smc.no_load.y"},
        {"new SMC, Ez, 200 kg / no load", "ch5-hybrid", "new_smc.loaded_200kg.z", "new_smc.no_load.z"},
        {"simple SMC, Ex, 200 kg / no load", "ch5-hybrid", "simple_smc.loaded_200kg.x", "simple_smc.no_load.x"}}},
      {"5.1.4.1 text against Table 5.1",
       "As Λ increases, overshoot and settling time decrease.",
       {{"settling time, no load, Λ = 300 / Λ = 250", "ch5-step", "settling.no_load.lambda300",
         "settling.no_load.lambda250"},
        {"settling time, 200 kg, Λ = 300 / Λ = 250", "ch5-step", "settling.loaded_200kg.lambda300",
         "settling.loaded_200kg.lambda250"}}},
  };
  return kContradictions;
}

}  // namespace sptune
