#pragma once
// Second-order training of an Mlp, as the thesis trained its networks
// (Levenberg-Marquardt): the residuals are the network's outputs minus the
// targets, every sample and output, with their Jacobian by
// back-propagation; Ceres Solver takes the steps (dense normal equations,
// its trust-region Levenberg-Marquardt), in a plugin loaded on first use
// (lib/nn/lm_plugin.hpp). Residual blocks are fixed chunks of samples and
// Ceres runs on one thread, so the result is the same for any thread count
// (the normal equations, where the time goes, are one dense product either
// way).
#include <Eigen/Core>

#include "lib/nn/mlp.hpp"
#include "lib/nn/mlp_training.hpp"

namespace sptune {

// The residuals (outputs x N, sample-major: r[s * outputs + o]) of `net`'s
// normalised map on (U, V) at `parameters`, and, unless null, their
// Jacobian (row-major, residuals x parameters).
void mlp_residuals(const Mlp& net, const double* parameters, const Eigen::MatrixXd& U, const Eigen::MatrixXd& V,
                   double* residuals, double* jacobian);

// Initialises `net` from options.seed and trains it on (U, V) for at most
// options.max_evaluations Levenberg-Marquardt iterations (one Jacobian
// each); `net` ends with the best parameters seen. summary.evaluations
// counts the iterations. Throws std::runtime_error when the plugin cannot
// be loaded (naming where it was looked for) or the solver fails.
MlpTrainingSummary train_mlp_levenberg_marquardt(Mlp& net, const Eigen::MatrixXd& U, const Eigen::MatrixXd& V,
                                                 const MlpTrainingOptions& options);

}  // namespace sptune
