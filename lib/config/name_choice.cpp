#include "lib/config/name_choice.hpp"

#include <algorithm>

#include "lib/config/did_you_mean.hpp"

namespace sptune {

void check_choice(const FieldChecker& c, std::string_view key, const std::string& value,
                  const std::vector<std::string>& allowed) {
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end())
    c.fail(key, unknown_name_message("value", value, allowed));
}

}  // namespace sptune
