#pragma once
// Actuator force saturation |f_i| <= limit (no limit: pass through).
#include <optional>

#include "lib/model/types.hpp"

namespace sptune {

inline Vec6 saturate(const Vec6& f, const std::optional<double>& limit) {
  if (!limit) return f;
  return f.cwiseMax(-*limit).cwiseMin(*limit);
}

}  // namespace sptune
