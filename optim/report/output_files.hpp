#pragma once
// Reading what a design, verify or reproduce run wrote, for its report: each
// file's errors name it (a truncated run.json, a CSV whose rows do not match
// its header), since the report may be built long after the run.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sptune::report {

// A CSV file as sptune writes it (RFC 4180, a header line).
class CsvTable {
 public:
  explicit CsvTable(const std::filesystem::path& file);
  const std::vector<std::string>& header() const { return header_; }
  std::size_t rows() const { return cells_.size(); }
  bool has(const std::string& column) const;
  // The column's values as numbers (NaN where a cell is not one); throws
  // InputError naming the file when there is no such column.
  std::vector<double> numbers(const std::string& column) const;
  std::vector<std::string> text(const std::string& column) const;

 private:
  std::size_t index(const std::string& column) const;
  std::filesystem::path file_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> cells_;
};

// A member as text for a page: a string as it is, anything else as JSON;
// `fallback` when absent.
std::string json_text(const nlohmann::json& j, const char* key, const std::string& fallback = "");
// An array's numbers (NaN for an element that is not one).
std::vector<double> json_numbers(const nlohmann::json& array);

// The file's bytes; InputError naming it when it cannot be read.
std::string read_output_text(const std::filesystem::path& file);

}  // namespace sptune::report
