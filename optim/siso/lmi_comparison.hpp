#pragma once
// The SISO ISMC benchmark study (thesis 6.3.5, docs/siso-lmi.md): LQR alone, the
// Choi-type LMI design, the thesis' published GA design, a rerun of the
// thesis GA as stated, and sptune's well-posed multi-objective GA design,
// all simulated the same way and certified by the same decay-rate LMI.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lib/siso/siso_simulation.hpp"
#include "optim/lqr.hpp"
#include "optim/siso/choi_lmi_design.hpp"
#include "optim/siso/sliding_decay_rate.hpp"

namespace sptune {

struct LmiComparisonOptions {
  double sample_period = 1e-3;
  double horizon = 5.0;
  std::uint64_t seed = 1;
  int threads = 0;  // 0 = all cores
  // Thesis GA as stated: population 20, 100 generations, pc 0.8, pm 0.2.
  std::size_t thesis_population = 20, thesis_generations = 100;
  // sptune's GA.
  std::size_t population = 40, generations = 40;
  bool optimise_K = true;  // tune the nominal gain K too (false: keep the LQR K, as the thesis)
  // Required certified decay rate of sptune's design = this x that of the
  // plain LQR loop: the sliding mode must not weaken the nominal loop's
  // proven robustness (a surface can, by amplifying unmatched uncertainty).
  double alpha_fraction = 0.95;
  int refine_evaluations = 120;
  // Weights of (ISE, TV(u), u_m) for the chosen point of sptune's front and
  // its refinement; empty = the knee (front_choice.hpp).
  std::vector<double> prefer;
  double eta = 0.1;             // reaching margin of the bound-based gains
  double u_max = 0.0;           // actuator limit |u| <= u_max for sptune's design; 0 = none
  std::function<void(const std::string&)> progress;  // one line per stage
  void validate() const;       // throws InputError naming the option
};

struct ComparedDesign {
  std::string name, description;
  siso::SisoIsmcParams params;
  bool has_surface = true;
  siso::SisoMetrics metrics;
  siso::SisoTrace trace;
  double u_m = 0, u_m_printed = 0;
  double thesis_fitness = 0, thesis_neg_log_fitness = 0;  // (6.11) with the study's weights
  DecayCertificate decay;
};

struct LmiComparison {
  LmiComparisonOptions options;
  LqrSolution lqr;
  ChoiLmiDesign lmi;
  double w1 = 0, w2 = 0;  // fitness weights: c_s and u_m (as printed) of the published thesis design
  double d_max = 0;       // lumped-uncertainty bound of (6.21) along the nominal loop
  double alpha_min = 0;   // decay rate required of sptune's design
  std::vector<ComparedDesign> designs;  // lqr, lmi, thesis_ga, thesis_ga_rerun, sptune_ga
  struct GaRun {
    std::size_t evaluations = 0, front_size = 0;
    double seconds = 0;
    std::string refine_status;
    int refine_evaluations = 0;
    bool refined = false;
  } thesis_run, sptune_run;
  struct FrontPoint {
    std::vector<double> x, objectives;
  };
  std::vector<FrontPoint> sptune_front;  // sptune's final feasible first front
  double seconds = 0;
  const ComparedDesign& design(const std::string& name) const;
};

// Throws InputError for bad options, std::runtime_error when the LMI or LQR
// has no solution.
LmiComparison run_lmi_comparison(const LmiComparisonOptions& options);

nlohmann::json comparison_json(const LmiComparison& c);
std::string comparison_markdown(const LmiComparison& c);

}  // namespace sptune
