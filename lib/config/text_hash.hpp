#pragma once
// A short, stable fingerprint of a text: what gains.json records of the
// scenario and platform it was designed on, so a runtime or a later run can
// tell whether gains meet the platform they were tuned for.
#include <string>
#include <string_view>

namespace sptune {

// 16 hex digits of FNV-1a 64 over `text`.
std::string fnv1a_hex(std::string_view text);

}  // namespace sptune
