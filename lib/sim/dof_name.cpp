#include "lib/sim/dof_name.hpp"

#include <vector>

#include "lib/config/name_choice.hpp"

namespace sptune {

std::optional<Dof> find_dof(std::string_view name) {
  for (int i = 0; i < 6; ++i)
    if (name == kDofNames[i]) return static_cast<Dof>(i);
  return std::nullopt;
}

std::string unknown_dof_message(std::string_view name) {
  const std::vector<std::string> names(std::begin(kDofNames), std::end(kDofNames));
  return unknown_name_message("DOF", name, names);
}

}  // namespace sptune
