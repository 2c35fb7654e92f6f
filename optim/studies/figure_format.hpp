#pragma once
// How the studies print numbers in tables and evidence: a few significant
// digits, the same on every machine (printf %g rounding of a double).
#include <cstdio>
#include <string>

namespace sptune {

inline std::string sig(double v, int digits = 3) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace sptune
