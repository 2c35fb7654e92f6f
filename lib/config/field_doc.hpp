#pragma once
// What a config field is: a description, a unit, the allowed range of its
// numbers, and whether it may be left out. Config structs list each field once,
// in `visit_fields`, and the loader, the saver and the JSON-Schema writer all
// walk that one list, so the three can never disagree.
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>

namespace sptune {

struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  // lo itself not allowed
  bool hi_open = false;

  static Bounds any() { return {}; }
  static Bounds positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Bounds non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Bounds closed(double a, double b) { return {a, b, false, false}; }

  bool contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (lo_open ? !(v > lo) : !(v >= lo)) return false;
    if (hi_open ? !(v < hi) : !(v <= hi)) return false;
    return true;
  }
  std::string describe() const {
    std::ostringstream s;
    s.precision(12);
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    if (has_lo && has_hi) {
      s << "in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
    } else if (has_lo) {
      s << (lo_open ? "> " : ">= ") << lo;
    } else if (has_hi) {
      s << (hi_open ? "< " : "<= ") << hi;
    } else {
      s << "a finite number";
    }
    return s.str();
  }
};

struct FieldDoc {
  std::string_view description;
  std::string_view unit;
  Bounds bounds;
  bool required = true;  // false: the struct's default is kept when absent
};

// What is wrong with a value outside a field's bounds, as loading and
// setting a field both say it.
inline std::string out_of_range_text(double v, const FieldDoc& doc) {
  std::ostringstream got;
  got.precision(12);
  got << v;
  return "value " + got.str() + " out of range: must be " + doc.bounds.describe() +
         (doc.unit.empty() ? "" : " " + std::string(doc.unit));
}

}  // namespace sptune
