#pragma once
// Writes config structs to JSON by walking the same `visit_fields` list the
// loader reads, so a saved document always loads back.
#include <nlohmann/json.hpp>

#include "lib/config/json_loader.hpp"

namespace sptune {

template <class T>
nlohmann::json save_value(const T& v);

class JsonSaver {
 public:
  template <class T>
  void field(std::string_view key, const T& v, const FieldDoc& = {}) {
    if constexpr (is_optional<T>::value) {
      if (!v) return;
      out_[std::string(key)] = save_value(*v);
    } else {
      out_[std::string(key)] = save_value(v);
    }
  }
  nlohmann::json take() { return std::move(out_); }

 private:
  nlohmann::json out_ = nlohmann::json::object();
};

template <class T>
nlohmann::json save_value(const T& v) {
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, int> || std::is_same_v<T, bool> ||
                std::is_same_v<T, std::string> || std::is_same_v<T, nlohmann::json>) {
    return nlohmann::json(v);
  } else if constexpr (NamedEnum<T>) {
    return nlohmann::json(std::string(enum_name(v)));
  } else if constexpr (std::is_same_v<T, Gains6>) {
    return save_value(v.value);
  } else if constexpr (is_fixed_matrix<T>::value) {
    nlohmann::json a = nlohmann::json::array();
    if constexpr (T::ColsAtCompileTime == 1) {
      for (int r = 0; r < v.rows(); ++r) a.push_back(v(r));
    } else {
      for (int r = 0; r < v.rows(); ++r) {
        nlohmann::json row = nlohmann::json::array();
        for (int c = 0; c < v.cols(); ++c) row.push_back(v(r, c));
        a.push_back(row);
      }
    }
    return a;
  } else if constexpr (is_std_array<T>::value || is_std_vector<T>::value) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& x : v) a.push_back(save_value(x));
    return a;
  } else if constexpr (is_string_map<T>::value) {
    nlohmann::json o = nlohmann::json::object();
    for (const auto& [k, x] : v) o[k] = save_value(x);
    return o;
  } else if constexpr (HasFields<T>) {
    JsonSaver saver;
    T copy = v;  // visit_fields is one non-const list for all visitors
    copy.visit_fields(saver);
    return saver.take();
  } else {
    static_assert(sizeof(T) == 0, "save_value: unsupported field type");
  }
}

}  // namespace sptune
