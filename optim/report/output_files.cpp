#include "optim/report/output_files.hpp"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include "lib/config/input_error.hpp"

namespace sptune::report {

std::string json_text(const nlohmann::json& j, const char* key, const std::string& fallback) {
  if (!j.is_object() || !j.contains(key)) return fallback;
  const nlohmann::json& v = j.at(key);
  return v.is_string() ? v.get<std::string>() : v.dump();
}

std::vector<double> json_numbers(const nlohmann::json& array) {
  std::vector<double> v;
  for (const nlohmann::json& x : array) v.push_back(x.is_number() ? x.get<double>() : std::numeric_limits<double>::quiet_NaN());
  return v;
}

std::string read_output_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot read the file");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(file.string(), "read error");
  return text;
}

namespace {

// RFC 4180 records; a quoted field may hold commas, quotes and line breaks.
std::vector<std::vector<std::string>> parse_csv(const std::string& text, const std::filesystem::path& file) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
      else if (c == '"') quoted = false;
      else field += c;
      continue;
    }
    if (c == '"') quoted = true, any = true;
    else if (c == ',') record.push_back(std::move(field)), field.clear(), any = true;
    else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !field.empty()) record.push_back(std::move(field));
      if (!record.empty()) records.push_back(std::move(record));
      record.clear(), field.clear(), any = false;
    } else {
      field += c, any = true;
    }
  }
  if (quoted) throw InputError(file.string(), "a quoted field is not closed (a truncated file?)");
  if (any || !field.empty()) record.push_back(std::move(field));
  if (!record.empty()) records.push_back(std::move(record));
  return records;
}

}  // namespace

CsvTable::CsvTable(const std::filesystem::path& file) : file_(file) {
  const std::string text = read_output_text(file);
  // sptune ends every line, the last too: a file cut anywhere else is caught.
  if (!text.empty() && text.back() != '\n') throw InputError(file.string(), "the last line is not whole (a truncated file?)");
  auto records = parse_csv(text, file);
  if (records.empty()) throw InputError(file.string(), "empty file: no header line");
  header_ = std::move(records.front());
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != header_.size())
      throw InputError(file.string() + ": line " + std::to_string(r + 1),
                       std::to_string(records[r].size()) + " fields where the header has " +
                           std::to_string(header_.size()) + " (a truncated file?)");
    cells_.push_back(std::move(records[r]));
  }
}

bool CsvTable::has(const std::string& column) const {
  for (const auto& h : header_)
    if (h == column) return true;
  return false;
}

std::size_t CsvTable::index(const std::string& column) const {
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == column) return i;
  throw InputError(file_.string(), "no column \"" + column + "\"");
}

std::vector<double> CsvTable::numbers(const std::string& column) const {
  const std::size_t k = index(column);
  std::vector<double> v;
  v.reserve(cells_.size());
  for (const auto& row : cells_) {
    const std::string& cell = row[k];
    char* end = nullptr;
    const double x = cell.empty() ? 0.0 : std::strtod(cell.c_str(), &end);
    v.push_back(cell.empty() || end != cell.c_str() + cell.size() ? std::numeric_limits<double>::quiet_NaN() : x);
  }
  return v;
}

std::vector<std::string> CsvTable::text(const std::string& column) const {
  const std::size_t k = index(column);
  std::vector<std::string> v;
  v.reserve(cells_.size());
  for (const auto& row : cells_) v.push_back(row[k]);
  return v;
}

}  // namespace sptune::report
