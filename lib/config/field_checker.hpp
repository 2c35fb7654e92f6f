#pragma once
// Semantic checks after loading (e.g. inertia positive definite): a config
// struct may define `void check(const FieldChecker&) const`, and
// `void resolve(const FieldChecker&)` for what it derives once checked. The
// checker knows where the struct sits in its document, so an error names
// the file and the JSON path; it needs no JSON itself, so the structs that
// declare these do not include the loader (json_loader.hpp).
#include <string>
#include <string_view>
#include <utility>

#include "lib/config/input_error.hpp"
#include "lib/config/json_path.hpp"

namespace sptune {

class FieldChecker {
 public:
  explicit FieldChecker(JsonPath path) : path_(std::move(path)) {}
  [[noreturn]] void fail(std::string_view key, const std::string& what) const {
    throw InputError(key.empty() ? path_.where() : path_.key(key).where(), what);
  }
  const JsonPath& path() const { return path_; }

 private:
  JsonPath path_;
};

}  // namespace sptune
