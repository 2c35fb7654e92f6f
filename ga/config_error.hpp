#pragma once
// Misuse of the GA engine (bad options, bad bounds, a checkpoint that does not
// match) is reported by throwing ConfigError at the API boundary. The message
// names the bad field and the allowed range, so a caller can print it as is.
#include <sstream>
#include <stdexcept>
#include <string>

namespace sptune::ga {

class ConfigError : public std::invalid_argument {
 public:
  explicit ConfigError(const std::string& what) : std::invalid_argument(what) {}
};

// A number as a message shows it: shortest form that still tells values apart.
inline std::string format_number(double value) {
  std::ostringstream out;
  out.precision(15);
  out << value;
  return out.str();
}

}  // namespace sptune::ga
