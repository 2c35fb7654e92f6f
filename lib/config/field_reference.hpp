#pragma once
// Typed access to one field of a config struct, found by its dotted key
// ("kp", "network.hidden") in the struct's `visit_fields` list: the same list
// that loading, saving and the schema walk, so a key that loads is a key that
// can be set. A design's genes write searched parameters through this, with
// the field's own bounds, instead of through a JSON document.
#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "lib/config/field_doc.hpp"
#include "lib/config/gains6.hpp"

namespace sptune {

namespace detail {

// Visits the fields of a struct and hands the one `key` names to `found`
// (a callable on (field&, const FieldDoc&)); descends into nested structs.
template <class Found>
class FieldLookup {
 public:
  FieldLookup(std::string_view key, Found& found) : key_(key), found_(found) {}

  template <class T>
  void field(std::string_view name, T& out, const FieldDoc& doc = {}) {
    const auto dot = key_.find('.');
    if (name != key_.substr(0, dot)) return;
    if (dot == std::string_view::npos) {
      found_(out, doc);
    } else if constexpr (requires(T& t, FieldLookup& v) { t.visit_fields(v); }) {
      FieldLookup inner(key_.substr(dot + 1), found_);
      out.visit_fields(inner);
    }
  }

 private:
  std::string_view key_;
  Found& found_;
};

}  // namespace detail

// The field of type U that `key` names in `s`, or null (no such field, or of
// another type).
template <class U, class T>
U* find_field(T& s, std::string_view key) {
  U* result = nullptr;
  auto found = [&result](auto& field, const FieldDoc&) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, U>) result = &field;
  };
  detail::FieldLookup lookup(key, found);
  s.visit_fields(lookup);
  return result;
}

// Writes numbers into the numeric field `key` names: a double or an int
// takes one value (an int's rounded), a per-axis gain one value for all six
// or six values. Returns what is wrong ("" when written): no numeric field of
// that name, the wrong count, or a value outside the field's bounds (then
// the field is left unchanged).
template <class T>
std::string set_number_field(T& s, std::string_view key, std::span<const double> values) {
  std::string error = "no number parameter \"" + std::string(key) + "\"";
  auto in_bounds = [&](const FieldDoc& doc, double v) {
    if (doc.bounds.contains(v)) return true;
    error = out_of_range_text(v, doc);
    return false;
  };
  auto found = [&](auto& field, const FieldDoc& doc) {
    using F = std::remove_cvref_t<decltype(field)>;
    if constexpr (std::is_same_v<F, double> || std::is_same_v<F, int>) {
      if (values.size() != 1) {
        error = "\"" + std::string(key) + "\" takes one number";
        return;
      }
      const double v = std::is_same_v<F, int> ? static_cast<double>(std::llround(values[0])) : values[0];
      if (!in_bounds(doc, v)) return;
      field = static_cast<F>(v);
      error.clear();
    } else if constexpr (std::is_same_v<F, Gains6>) {
      if (values.size() != 1 && values.size() != 6) {
        error = "\"" + std::string(key) + "\" takes one number or six";
        return;
      }
      for (double v : values)
        if (!in_bounds(doc, v)) return;
      field = values.size() == 1 ? Gains6(values[0]) : Gains6(Vec6(Eigen::Map<const Vec6>(values.data())));
      error.clear();
    }
  };
  detail::FieldLookup lookup(key, found);
  s.visit_fields(lookup);
  return error;
}

// The numeric field `key` names as numbers (one, or six for a per-axis
// gain); nullopt when there is none.
template <class T>
std::optional<std::vector<double>> number_field(T& s, std::string_view key) {
  std::optional<std::vector<double>> out;
  auto found = [&out](auto& field, const FieldDoc&) {
    using F = std::remove_cvref_t<decltype(field)>;
    if constexpr (std::is_same_v<F, double> || std::is_same_v<F, int>) {
      out = std::vector<double>{static_cast<double>(field)};
    } else if constexpr (std::is_same_v<F, Gains6>) {
      out = std::vector<double>(field.value.data(), field.value.data() + 6);
    }
  };
  detail::FieldLookup lookup(key, found);
  s.visit_fields(lookup);
  return out;
}

}  // namespace sptune
