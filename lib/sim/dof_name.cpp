#include "lib/sim/dof_name.hpp"

#include <vector>

#include "lib/config/did_you_mean.hpp"

namespace sptune {

std::optional<Dof> find_dof(std::string_view name) {
  for (int i = 0; i < 6; ++i)
    if (name == kDofNames[i]) return static_cast<Dof>(i);
  return std::nullopt;
}

std::string unknown_dof_message(std::string_view name) {
  const std::vector<std::string> names(std::begin(kDofNames), std::end(kDofNames));
  std::string msg = "unknown DOF \"" + std::string(name) + "\"";
  const std::string guess = closest_name(name, names);
  if (!guess.empty()) msg += " (did you mean \"" + guess + "\"?)";
  return msg + "; allowed: x, y, z, alpha, beta, gamma";
}

}  // namespace sptune
