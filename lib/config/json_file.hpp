#pragma once
// Reading JSON documents: syntax errors become InputError naming the source,
// line and column; a number that overflows a double is refused.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace sptune {

nlohmann::json parse_json_text(std::string_view text, const std::string& source);
nlohmann::json read_json_file(const std::filesystem::path& path);

}  // namespace sptune
