#pragma once
// What the design and verify pages share: the folder, where links point, the
// prefix of every id, and the file being read, so that an error names it.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "lib/config/input_error.hpp"
#include "lib/config/json_file.hpp"
#include "optim/report/html_text.hpp"

namespace sptune::report {

class OutputPage {
 public:
  OutputPage(const std::filesystem::path& dir, const std::filesystem::path& link_base, const std::string& anchor)
      : dir_(dir), link_base_(link_base), anchor_(anchor) {}

 protected:

  // The folder's `name`, which errors then name until another file is read.
  nlohmann::json read(const char* name) {
    file_ = dir_ / name;
    return read_json_file(file_);
  }
  // `body()` wrapped in the page's <div>; content that is not what `command`
  // writes is an InputError naming the file being read.
  template <class Body>
  std::string page(const char* css_class, const char* command, Body body) {
    try {
      return "<div class=\"" + std::string(css_class) + "\" id=\"" + escape(anchor_) + "\">\n" + body() + "</div>\n";
    } catch (const nlohmann::json::exception& e) {
      throw InputError(file_.string(), std::string("not as sptune ") + command + " writes it: " + e.what());
    }
  }
  std::string id(const std::string& part) const { return anchor_ + "-" + part; }

  std::filesystem::path dir_, link_base_;
  std::string anchor_;
  mutable std::filesystem::path file_;
};

}  // namespace sptune::report
