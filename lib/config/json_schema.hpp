#pragma once
// Writes a JSON Schema (draft 2020-12) for a config struct from its
// `visit_fields` list. The committed files in scenarios/schema/ are generated
// by `sptune schema`, and a test checks they are up to date.
#include <nlohmann/json.hpp>

#include "lib/config/json_loader.hpp"

namespace sptune {

template <class T>
nlohmann::json schema_of(const FieldDoc& doc);

class JsonSchemaWriter {
 public:
  template <class T>
  void field(std::string_view key, T&, const FieldDoc& doc = {}) {
    nlohmann::json s = schema_of<T>(doc);
    if (!doc.description.empty()) s["description"] = std::string(doc.description);
    if (!doc.unit.empty()) s["x-unit"] = std::string(doc.unit);
    properties_[std::string(key)] = s;
    if (doc.required && !is_optional<T>::value) required_.push_back(std::string(key));
  }
  nlohmann::json take() {
    nlohmann::json s = {{"type", "object"}, {"additionalProperties", false}, {"properties", properties_}};
    if (!required_.empty()) s["required"] = required_;
    return s;
  }

 private:
  nlohmann::json properties_ = nlohmann::json::object();
  nlohmann::json required_ = nlohmann::json::array();
};

inline nlohmann::json number_schema(const FieldDoc& doc, const char* type = "number") {
  nlohmann::json s = {{"type", type}};
  const Bounds& b = doc.bounds;
  if (std::isfinite(b.lo)) s[b.lo_open ? "exclusiveMinimum" : "minimum"] = b.lo;
  if (std::isfinite(b.hi)) s[b.hi_open ? "exclusiveMaximum" : "maximum"] = b.hi;
  return s;
}

inline nlohmann::json fixed_array_schema(nlohmann::json items, std::size_t n) {
  return {{"type", "array"}, {"items", std::move(items)}, {"minItems", n}, {"maxItems", n}};
}

template <class T>
nlohmann::json schema_of(const FieldDoc& doc) {
  if constexpr (std::is_same_v<T, double>) {
    return number_schema(doc);
  } else if constexpr (std::is_same_v<T, int>) {
    return number_schema(doc, "integer");
  } else if constexpr (std::is_same_v<T, bool>) {
    return {{"type", "boolean"}};
  } else if constexpr (std::is_same_v<T, std::string>) {
    return {{"type", "string"}};
  } else if constexpr (std::is_same_v<T, nlohmann::json>) {
    return nlohmann::json::object();
  } else if constexpr (NamedEnum<T>) {
    return {{"type", "string"}, {"enum", enum_name_list<T>()}};
  } else if constexpr (std::is_same_v<T, Gains6>) {
    return {{"oneOf", {number_schema(doc), fixed_array_schema(number_schema(doc), 6)}}};
  } else if constexpr (is_optional<T>::value) {
    return schema_of<typename T::value_type>(doc);
  } else if constexpr (is_fixed_matrix<T>::value) {
    nlohmann::json row = fixed_array_schema(number_schema(doc), T::ColsAtCompileTime);
    if constexpr (T::ColsAtCompileTime == 1) return fixed_array_schema(number_schema(doc), T::RowsAtCompileTime);
    else return fixed_array_schema(row, T::RowsAtCompileTime);
  } else if constexpr (is_std_array<T>::value) {
    return fixed_array_schema(schema_of<typename T::value_type>(doc), std::tuple_size_v<T>);
  } else if constexpr (is_std_vector<T>::value) {
    return {{"type", "array"}, {"items", schema_of<typename T::value_type>(doc)}};
  } else if constexpr (is_string_map<T>::value) {
    return {{"type", "object"}, {"additionalProperties", schema_of<typename T::mapped_type>(doc)}};
  } else if constexpr (HasFields<T>) {
    JsonSchemaWriter w;
    T tmp{};
    tmp.visit_fields(w);
    return w.take();
  } else {
    static_assert(sizeof(T) == 0, "schema_of: unsupported field type");
  }
}

}  // namespace sptune
