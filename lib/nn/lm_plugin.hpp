#pragma once
// The Levenberg-Marquardt plugin (lib/nn/lm_plugin_abi.h), loaded once per
// process on first use and kept loaded. Looked for, in order: the file named
// by SPTUNE_LM_PLUGIN; sptune_ceres_lm.so in <executable>/../lib/sptune and
// in the installed library folder; the build tree's.
#include <string>
#include <vector>

#include "lib/nn/lm_plugin_abi.h"

namespace sptune {

// Throws std::runtime_error naming every place looked at and why each failed.
sptune_lm_minimise_fn lm_plugin();
// Where lm_plugin() looks, in order (for messages and docs).
std::vector<std::string> lm_plugin_candidates();

}  // namespace sptune
