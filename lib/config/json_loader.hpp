#pragma once
// Loads config structs from JSON by walking their `visit_fields` list.
// Every error names the file, the JSON path and the allowed range; unknown
// keys are errors with a "did you mean" suggestion.
#include <Eigen/Core>
#include <array>
#include <climits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "lib/config/did_you_mean.hpp"
#include "lib/config/field_checker.hpp"
#include "lib/config/field_doc.hpp"
#include "lib/config/gains6.hpp"
#include "lib/config/input_error.hpp"
#include "lib/config/json_path.hpp"
#include "lib/config/named_enum.hpp"

namespace sptune {

class JsonLoader;

template <class T>
concept HasFields = requires(T& t, JsonLoader& v) { t.visit_fields(v); };
// Semantic checks after loading (field_checker.hpp).
template <class T>
concept HasCheck = requires(const T& t, const FieldChecker& c) { t.check(c); };
// Derived members computed once after loading and checking (e.g. a file the
// struct refers to, read and parsed): `void resolve(const FieldChecker&)`.
template <class T>
concept HasResolve = requires(T& t, const FieldChecker& c) { t.resolve(c); };

template <class T> struct is_optional : std::false_type {};
template <class T> struct is_optional<std::optional<T>> : std::true_type {};
template <class T> struct is_std_array : std::false_type {};
template <class T, std::size_t N> struct is_std_array<std::array<T, N>> : std::true_type {};
template <class T> struct is_std_vector : std::false_type {};
template <class T, class A> struct is_std_vector<std::vector<T, A>> : std::true_type {};
template <class T> struct is_string_map : std::false_type {};
template <class T, class C, class A> struct is_string_map<std::map<std::string, T, C, A>> : std::true_type {};
template <class T> struct is_fixed_matrix : std::false_type {};
template <int R, int C, int O, int MR, int MC>
struct is_fixed_matrix<Eigen::Matrix<double, R, C, O, MR, MC>> : std::bool_constant<(R > 0 && C > 0)> {};

std::string json_type_name(const nlohmann::json& j);

template <class T>
void load_value(const nlohmann::json& j, const JsonPath& at, T& out, const FieldDoc& doc);

class JsonLoader {
 public:
  JsonLoader(const nlohmann::json& j, JsonPath path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) throw InputError(path_.where(), "expected an object, got " + json_type_name(j_));
  }

  template <class T>
  void field(std::string_view key, T& out, const FieldDoc& doc = {}) {
    known_.emplace_back(key);
    const auto it = j_.find(std::string(key));
    if (it == j_.end()) {
      if constexpr (is_optional<T>::value) {
        out.reset();
      } else if (doc.required && !missing_) {
        // Reported by finish(), once every field is known: a misspelt required
        // key is then told apart from another field that is merely similar.
        missing_ = std::string(key);
        missing_doc_ = std::string(doc.description);
      }
      return;
    }
    load_value(*it, path_.key(key), out, doc);
  }

  // Rejects keys no field claimed. Called once all fields are visited.
  void finish() const {
    if (missing_) {
      // A misspelt required key is one mistake, not two: name the spelling.
      for (auto it = j_.begin(); it != j_.end(); ++it)
        if (std::find(known_.begin(), known_.end(), it.key()) == known_.end() &&
            closest_name(it.key(), {*missing_}) == *missing_)
          throw InputError(path_.where(), "unknown key \"" + it.key() + "\" (did you mean \"" + *missing_ +
                                              "\"?): the required key \"" + *missing_ + "\" is missing");
      throw InputError(path_.where(), "missing required key \"" + *missing_ + "\"" +
                                          (missing_doc_.empty() ? "" : " (" + missing_doc_ + ")"));
    }
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (std::find(known_.begin(), known_.end(), it.key()) != known_.end()) continue;
      std::string msg = "unknown key \"" + it.key() + "\"";
      const std::string guess = closest_name(it.key(), known_);
      if (!guess.empty()) msg += " (did you mean \"" + guess + "\"?)";
      std::string allowed;
      for (const auto& k : known_) allowed += (allowed.empty() ? "" : ", ") + k;
      msg += "; allowed keys: " + allowed;
      throw InputError(path_.where(), msg);
    }
  }

 private:
  const nlohmann::json& j_;
  JsonPath path_;
  std::vector<std::string> known_;
  std::optional<std::string> missing_;  // the first required key not given
  std::string missing_doc_;
};

template <class T>
void load_value(const nlohmann::json& j, const JsonPath& at, T& out, const FieldDoc& doc) {
  auto type_error = [&](const std::string& expected) {
    throw InputError(at.where(), "expected " + expected + ", got " + json_type_name(j));
  };
  if constexpr (std::is_same_v<T, double>) {
    if (!j.is_number()) type_error("a number");
    const double v = j.get<double>();
    if (!doc.bounds.contains(v)) throw InputError(at.where(), out_of_range_text(v, doc));
    out = v;
  } else if constexpr (std::is_same_v<T, int>) {
    if (!j.is_number_integer()) type_error("an integer");
    // An unsigned value beyond long long, or any beyond int, is out of range (never wrapped).
    if (j.is_number_unsigned() && j.get<unsigned long long>() > static_cast<unsigned long long>(INT_MAX))
      throw InputError(at.where(), "value out of range: must be an int (at most " + std::to_string(INT_MAX) + ")");
    const long long n = j.get<long long>();
    if (n < INT_MIN || n > INT_MAX)
      throw InputError(at.where(), "value out of range: must be an int (" + std::to_string(INT_MIN) + " to " +
                                       std::to_string(INT_MAX) + ")");
    const double v = static_cast<double>(n);
    if (!doc.bounds.contains(v)) throw InputError(at.where(), "value out of range: must be " + doc.bounds.describe());
    out = static_cast<int>(n);
  } else if constexpr (std::is_same_v<T, bool>) {
    if (!j.is_boolean()) type_error("true or false");
    out = j.get<bool>();
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!j.is_string()) type_error("a string");
    out = j.get<std::string>();
  } else if constexpr (std::is_same_v<T, nlohmann::json>) {
    out = j;
  } else if constexpr (NamedEnum<T>) {
    if (!j.is_string()) type_error("a string");
    const std::string name = j.get<std::string>();
    const std::optional<T> v = enum_from_name<T>(name);
    if (!v) throw InputError(at.where(), unknown_name_message("value", name, enum_name_list<T>()));
    out = *v;
  } else if constexpr (std::is_same_v<T, Gains6>) {
    if (j.is_number()) {
      double v = 0.0;
      load_value(j, at, v, doc);
      out = Gains6(v);
    } else {
      if (!j.is_array() || j.size() != 6) type_error("a number or an array of 6 numbers");
      load_value(j, at, out.value, doc);
    }
  } else if constexpr (is_optional<T>::value) {
    typename T::value_type v{};
    load_value(j, at, v, doc);
    out = std::move(v);
  } else if constexpr (is_fixed_matrix<T>::value) {
    constexpr int R = T::RowsAtCompileTime, C = T::ColsAtCompileTime;
    if constexpr (C == 1) {
      if (!j.is_array() || j.size() != R) type_error("an array of " + std::to_string(R) + " numbers");
      for (int r = 0; r < R; ++r) load_value(j[r], at.index(r), out(r), doc);
    } else {
      const std::string shape = std::to_string(R) + "x" + std::to_string(C) + " matrix (array of rows)";
      if (!j.is_array() || j.size() != R) type_error("a " + shape);
      for (int r = 0; r < R; ++r) {
        if (!j[r].is_array() || j[r].size() != C)
          throw InputError(at.index(r).where(), "expected a row of " + std::to_string(C) + " numbers");
        for (int c = 0; c < C; ++c) load_value(j[r][c], at.index(r).index(c), out(r, c), doc);
      }
    }
  } else if constexpr (is_std_array<T>::value) {
    if (!j.is_array() || j.size() != std::tuple_size_v<T>)
      type_error("an array of " + std::to_string(std::tuple_size_v<T>) + " items");
    for (std::size_t i = 0; i < out.size(); ++i) load_value(j[i], at.index(i), out[i], doc);
  } else if constexpr (is_std_vector<T>::value) {
    if (!j.is_array()) type_error("an array");
    using Item = typename T::value_type;
    if constexpr (is_fixed_matrix<Item>::value) {
      out.assign(j.size(), Item::Zero());  // Eigen leaves {} uninitialised
    } else {
      out.assign(j.size(), Item{});
    }
    for (std::size_t i = 0; i < out.size(); ++i) load_value(j[i], at.index(i), out[i], doc);
  } else if constexpr (is_string_map<T>::value) {
    if (!j.is_object()) type_error("an object");
    out.clear();
    for (auto it = j.begin(); it != j.end(); ++it) load_value(it.value(), at.key(it.key()), out[it.key()], doc);
  } else if constexpr (HasFields<T>) {
    JsonLoader loader(j, at);
    out.visit_fields(loader);
    loader.finish();
    if constexpr (HasCheck<T>) out.check(FieldChecker(at));
    if constexpr (HasResolve<T>) out.resolve(FieldChecker(at));
  } else {
    static_assert(sizeof(T) == 0, "load_value: unsupported field type");
  }
}

// Loads a whole struct from a document.
template <class T>
T load_from_json(const nlohmann::json& j, const JsonPath& at) {
  T out{};
  load_value(j, at, out, FieldDoc{});
  return out;
}

}  // namespace sptune
