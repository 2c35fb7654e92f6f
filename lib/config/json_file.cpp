#include "lib/config/json_file.hpp"

#include <fstream>
#include <sstream>

#include "lib/config/input_error.hpp"

namespace sptune {

nlohmann::json parse_json_text(std::string_view text, const std::string& source) {
  // The parser itself keeps its own stack; the depth is checked as it goes so
  // that a hostile document is refused before anything recurses over it.
  using Event = nlohmann::json::parse_event_t;
  const nlohmann::json::parser_callback_t depth_check = [&](int depth, Event event, nlohmann::json&) {
    // `depth` of a container's start is the number of containers around it.
    if ((event == Event::object_start || event == Event::array_start) && depth >= kMaxJsonDepth)
      throw InputError(source, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    return true;
  };
  try {
    return nlohmann::json::parse(text.begin(), text.end(), depth_check);
  } catch (const nlohmann::json::parse_error& e) {
    // Turn nlohmann's byte offset into line:column for the user.
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    if (pos != std::string::npos) what = what.substr(pos);
    throw InputError(source, "malformed JSON at line " + std::to_string(line) + ", column " + std::to_string(col) +
                                 ": " + what);
  } catch (const nlohmann::json::exception& e) {
    // e.g. a number literal that overflows a double: not a finite number.
    std::string what = e.what();
    const auto pos = what.find("] ");
    throw InputError(source, "invalid JSON value (numbers must be finite doubles): " +
                                 (pos == std::string::npos ? what : what.substr(pos + 2)));
  }
}

nlohmann::json read_json_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open file for reading");
  std::ostringstream buf;
  buf << in.rdbuf();
  return parse_json_text(buf.str(), path.string());
}

}  // namespace sptune
