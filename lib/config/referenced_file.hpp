#pragma once
// A file that a document names by path (a fuzzy system, a trained network):
// relative to the naming document's folder; a document compiled into the
// binary names files compiled with it.
#include <string>
#include <string_view>

#include "lib/config/field_checker.hpp"

namespace sptune {

struct ReferencedFile {
  std::string text;
  std::string origin;  // the path read, or "<embedded PATH>"
};

// `c` is the naming document's checker, `key` the key holding `name` (errors
// name it); `what` says what the file is ("fuzzy system file").
ReferencedFile read_referenced_file(const FieldChecker& c, std::string_view key, const std::string& name,
                                    std::string_view what);

}  // namespace sptune
