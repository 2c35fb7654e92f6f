#pragma once
// DOF names in input files ("x" ... "gamma", kDofNames) and the error for a
// misspelt one, shared by trajectory and metrics options.
#include <optional>
#include <string>
#include <string_view>

#include "lib/model/types.hpp"

namespace sptune {

std::optional<Dof> find_dof(std::string_view name);

// `unknown DOF "zz" (did you mean "z"?); allowed: x, y, z, alpha, beta, gamma`
std::string unknown_dof_message(std::string_view name);

}  // namespace sptune
