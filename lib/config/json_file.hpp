#pragma once
// Reading JSON documents: syntax errors become InputError naming the source,
// line and column; a number that overflows a double is refused; so is a
// document nested deeper than kMaxJsonDepth, since copying and visiting a
// document recurse once per level (no sptune file needs more than a dozen).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace sptune {

inline constexpr int kMaxJsonDepth = 256;

nlohmann::json parse_json_text(std::string_view text, const std::string& source);
nlohmann::json read_json_file(const std::filesystem::path& path);

}  // namespace sptune
