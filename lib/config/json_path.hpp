#pragma once
// Where a value sits in an input document: the file name and a JSON Pointer
// (RFC 6901) such as /platform/legs/lower/mass. Every input error names both.
#include <string>
#include <string_view>

namespace sptune {

struct JsonPath {
  std::string file;     // "" for stdin or built-in documents
  std::string pointer;  // "" is the document root

  JsonPath key(std::string_view k) const { return {file, pointer + "/" + std::string(k)}; }
  JsonPath index(std::size_t i) const { return {file, pointer + "/" + std::to_string(i)}; }
  std::string where() const {
    std::string p = pointer.empty() ? "/" : pointer;
    return file.empty() ? p : file + ": " + p;
  }
};

}  // namespace sptune
