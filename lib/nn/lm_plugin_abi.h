/* The C interface between sptune and its Levenberg-Marquardt plugin
 * (lib/nn/ceres_lm/, Ceres Solver). The plugin is a module loaded with
 * dlopen by the one command that trains with it (sptune fk-train --trainer
 * lm), so that Ceres and what it links (glog, gflags, SuiteSparse, ATLAS, a
 * reference BLAS) load into that process only, not into every sptune
 * process (docs/neural_fk.md). The plugin knows nothing of networks: it
 * minimises 0.5 * sum of squared residuals over one parameter vector, the
 * residuals in blocks that the caller evaluates with their Jacobian. */
#ifndef SPTUNE_LM_PLUGIN_ABI_H
#define SPTUNE_LM_PLUGIN_ABI_H

#ifdef __cplusplus
extern "C" {
#endif

#define SPTUNE_LM_PLUGIN_ABI_VERSION 1

typedef struct sptune_lm_problem {
  int num_parameters;
  int num_blocks;
  const int* block_residuals; /* residuals of each block */
  void* context;
  /* The residuals of `block` at `parameters` and, unless null, their
   * Jacobian (row-major, block_residuals[block] x num_parameters). 0 on
   * success. Called from one thread. */
  int (*evaluate)(void* context, int block, const double* parameters, double* residuals, double* jacobian);
  /* After each iteration (0 = the start) with the cost then; may be null. */
  void (*iteration)(void* context, int iteration, double cost);
} sptune_lm_problem;

typedef struct sptune_lm_options {
  int max_iterations;
} sptune_lm_options;

enum sptune_lm_termination {
  SPTUNE_LM_CONVERGED = 0,   /* a tolerance was met */
  SPTUNE_LM_BUDGET = 1,      /* max_iterations used */
  SPTUNE_LM_FAILURE = 2      /* the solver failed; see message */
};

typedef struct sptune_lm_summary {
  double initial_cost;
  double final_cost; /* at the parameters returned: the best accepted point */
  int iterations;
  int termination; /* sptune_lm_termination */
  char message[256];
} sptune_lm_summary;

/* The plugin's one function, by this name: minimises from `parameters`
 * (overwritten with the best point). 0 on success, otherwise see
 * summary->message. */
typedef int (*sptune_lm_minimise_fn)(const sptune_lm_problem* problem, const sptune_lm_options* options,
                                     double* parameters, sptune_lm_summary* summary);
#define SPTUNE_LM_MINIMISE_SYMBOL "sptune_lm_minimise_v1"

#ifdef __cplusplus
}
#endif

#endif
