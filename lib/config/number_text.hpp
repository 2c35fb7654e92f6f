#pragma once
// Numbers as text, the same on every machine: the shortest text that reads
// back as the same double (files others parse: CSV, reports), or a few
// significant digits (messages, tables).
#include <charconv>
#include <cstdio>
#include <string>

namespace sptune {

inline std::string exact_number(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

inline std::string sig(double v, int digits = 3) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace sptune
