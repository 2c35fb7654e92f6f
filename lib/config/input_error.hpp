#pragma once
// Bad user input (a scenario, a gains file, a command-line value) is reported by
// throwing InputError at the API boundary; the CLI turns it into a message and
// exit status 2. Expected numerical failures are values, never this exception.
#include <stdexcept>
#include <string>

namespace sptune {

class InputError : public std::runtime_error {
 public:
  // `where` is "file: /json/path" (either part may be empty).
  InputError(const std::string& where, const std::string& what)
      : std::runtime_error(where.empty() ? what : where + ": " + what) {}
};

}  // namespace sptune
