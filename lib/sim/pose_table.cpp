#include "lib/sim/pose_table.hpp"

#include <charconv>
#include <cmath>
#include <vector>

#include "lib/config/input_error.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/model/types.hpp"

namespace sptune {
namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> cells_of(std::string_view line) {
  std::vector<std::string_view> cells;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trimmed(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

bool parse_number(std::string_view s, double& x) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  return ec == std::errc{} && end == s.data() + s.size() && std::isfinite(x);
}

const char* const kColumns = "t, x, y, z, alpha, beta, gamma";

}  // namespace

CustomParams read_pose_table(std::string_view text, const std::string& origin) {
  CustomParams p;
  std::size_t line_no = 0;
  bool first_row = true;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    const std::string_view line = trimmed(text.substr(0, nl));
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    ++line_no;
    if (line.empty() || line.front() == '#') continue;
    const std::string where = origin + ":" + std::to_string(line_no);
    const auto cells = cells_of(line);
    double x = 0.0;
    if (first_row && !cells.empty() && !parse_number(cells[0], x)) {  // a header
      first_row = false;
      bool names_ok = cells.size() == 7 && (cells[0] == "t" || cells[0] == "time");
      for (int i = 0; names_ok && i < 6; ++i) names_ok = cells[static_cast<std::size_t>(i) + 1] == kDofNames[i];
      if (!names_ok)
        throw InputError(where, "the header must name the columns " + std::string(kColumns) + " (or time first)");
      continue;
    }
    first_row = false;
    if (cells.size() != 7)
      throw InputError(where, "expected 7 numbers (" + std::string(kColumns) + "), got " +
                                  std::to_string(cells.size()) + " cells");
    double row[7];
    for (std::size_t i = 0; i < 7; ++i)
      if (!parse_number(cells[i], row[i]))
        throw InputError(where, "column " + std::to_string(i + 1) + " (" + (i == 0 ? "t" : kDofNames[i - 1]) +
                                    "): \"" + std::string(cells[i]) + "\" is not a finite number");
    if (!p.times.empty() && !(row[0] > p.times.back()))
      throw InputError(where, "times must be strictly increasing: t = " + std::to_string(row[0]) +
                                  " is not after " + std::to_string(p.times.back()));
    p.times.push_back(row[0]);
    Vec6 pose;
    for (int i = 0; i < 6; ++i) pose(i) = row[i + 1];
    p.poses.push_back(pose);
  }
  if (p.times.size() < 2)
    throw InputError(origin, "need at least 2 rows of " + std::string(kColumns) + ", got " + std::to_string(p.times.size()));
  return p;
}

}  // namespace sptune
