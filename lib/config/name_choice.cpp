#include "lib/config/name_choice.hpp"

#include <algorithm>

#include "lib/config/did_you_mean.hpp"

namespace sptune {

std::string unknown_name_message(std::string_view what, std::string_view value, const std::vector<std::string>& allowed) {
  std::string msg = "unknown " + std::string(what) + " \"" + std::string(value) + "\"";
  const std::string guess = closest_name(value, allowed);
  if (!guess.empty()) msg += " (did you mean \"" + guess + "\"?)";
  std::string all;
  for (const auto& a : allowed) all += (all.empty() ? "" : ", ") + a;
  return msg + "; allowed: " + all;
}

void check_choice(const FieldChecker& c, std::string_view key, const std::string& value,
                  const std::vector<std::string>& allowed) {
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end())
    c.fail(key, unknown_name_message("value", value, allowed));
}

}  // namespace sptune
